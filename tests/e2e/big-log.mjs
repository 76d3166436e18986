// A long sensor log for the benchmark (not a test): `samples` ASCII X/Y frames at 100 Hz
// with a clock, the 12 poses of tests/fixtures/logs/points.txt held in turn (noise 0.002°)
// with 2 s moves between them.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const FIXTURES = path.join(here, '../fixtures/logs');

export const LOG_POINTS = fs.readFileSync(path.join(FIXTURES, 'points.txt'), 'utf8');
const TRUTH = fs.readFileSync(path.join(FIXTURES, 'truth.txt'), 'utf8').split('\n')
  .filter((l) => l && !l.startsWith('#')).map((l) => l.split('\t').slice(1).map(Number));

export function bigLog(samples) {
  const move = 200;
  const hold = Math.floor(samples / TRUTH.length) - move;
  const lines = new Array(samples);
  let seed = 7;
  const noise = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return (seed / 2147483648 - 0.5) * 0.007; };
  const f = (v) => `${v < 0 ? '-' : '+'}${Math.abs(v).toFixed(3).padStart(6, '0')}`;
  let k = 0;
  let prev = [0, 0];
  const push = (v) => {
    if (k >= samples) return;
    const ms = 36_000_000 + k * 10;
    const d = new Date(Date.UTC(2026, 11, 16) + ms);
    lines[k] = `[${d.toISOString().slice(11, 23)}]X=${f(v[0])},Y=${f(v[1])}`;
    k += 1;
  };
  for (const target of TRUTH) {
    for (let j = 1; j <= move; j += 1) push(prev.map((a, i) => a + (j / (move + 1)) * (target[i] - a)));
    for (let j = 0; j < hold; j += 1) push(target.map((a) => a + noise()));
    prev = target;
  }
  while (k < samples) push(prev.map((a) => a + noise()));
  return lines.join('\n');
}
