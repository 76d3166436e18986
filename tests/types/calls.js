// @ts-check
// What the declarations refuse: each `@ts-expect-error` line must be an error, or tsc
// fails (so the check discriminates); the other lines must type-check.
import { Workbench } from '../../dist/pkg-core/inclinocal.js';
import { Workbench as WholeWorkbench } from '../../dist/pkg/inclinocal.js';

const bench = new Workbench();
const out = bench.update({ readings: 'P1 0.1 0.2', options: { tolerance_deg: 0.02, frame: 'four_point', reading_unit: 'gon' } });
/** @type {number} */
export const count = out.report.pose_count;
/** @type {string | null | undefined} */
export const firstId = bench.poses(0, 1)[0]?.id;
export const residuals = bench.column('residual_roll_deg', 'M2');
export const used = bench.column('used');
// Every name the core knows (tests/wasm_workbench.rs calls the same in the module).
for (const what of /** @type {const} */ (['reading_roll_deg', 'reading_pitch_deg', 'reference_roll_deg', 'reference_pitch_deg', 'reference_azimuth_deg', 'used'])) bench.column(what);
for (const what of /** @type {const} */ (['corrected_roll_deg', 'corrected_pitch_deg', 'residual_roll_deg', 'residual_pitch_deg', 'loo_residual_roll_deg', 'loo_residual_pitch_deg'])) bench.column(what, 'M4');
export const verified = new WholeWorkbench().verify({ readings: '' }, {});

// @ts-expect-error: not a column name
bench.column('residuals_roll_deg', 'M2');
// @ts-expect-error: not a model
bench.column('used', 'M7');
// @ts-expect-error: a text is a string
bench.update({ readings: 3 });
// @ts-expect-error: not a frame
bench.update({ options: { frame: 'five_point' } });
// @ts-expect-error: not an angle unit
bench.update({ options: { reading_unit: 'degrees' } });
// @ts-expect-error: the report has no such member
export const wrong = out.report.poses_count;
// @ts-expect-error: verify is in the whole module only
bench.verify({}, {});
