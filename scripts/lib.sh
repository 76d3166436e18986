# Shared set-up steps for scripts/serve and scripts/test. Each step is skipped when
# already done, so the commands work on a fresh machine and are quick on a warm one.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# The wasm-bindgen CLI must match the crate pinned in Cargo.toml.
WB_VERSION="$(sed -n 's/^wasm-bindgen = "=\(.*\)"/\1/p' Cargo.toml)"

# The shipped wasm (and the benchmark's build of it) is compiled with this pinned
# nightly: std is rebuilt with the crate (-Zbuild-std) and a panic aborts at once
# without formatting its message (-Cpanic=immediate-abort), which removes std's panic
# printing and most of core::fmt from the module (measured: 135.4 -> 126.8 KB gzipped,
# same speed), and std's smaller variants of its algorithms (sorting above all) are
# chosen (optimize_for_size: a further -1.6 KB on the first module, the 100,000-pose
# report as fast). `--cfg ship` turns on `#[optimize(size)]` on the code that runs once
# per call rather than per pose (parsing options, messages, the result writers, the JS
# entries: src/input, src/json, src/wasm, ...; README, "Size and speed"), and std's
# `alloc` crate is built at opt-level z. Tests and lints use stable.
# Pinned, so the build does not change under us.
SHIP_TOOLCHAIN="nightly-2026-05-19"
SHIP_RUSTFLAGS="-Zunstable-options -Cpanic=immediate-abort --cfg ship"

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

setup_rust() {
  rustup target add wasm32-unknown-unknown >/dev/null
  if ! rustup component list --toolchain "$SHIP_TOOLCHAIN" --installed 2>/dev/null | grep -q '^rust-src'; then
    echo "== installing the shipping toolchain ${SHIP_TOOLCHAIN} with rust-src (once)"
    rustup toolchain install "$SHIP_TOOLCHAIN" --profile minimal --component rust-src
  fi
  if ! wasm-bindgen --version 2>/dev/null | grep -q " ${WB_VERSION}\$"; then
    echo "== installing wasm-bindgen-cli ${WB_VERSION} (a few minutes, once)"
    cargo install wasm-bindgen-cli --version "=${WB_VERSION}"
  fi
}

setup_node() {
  command -v node >/dev/null || { as_root apt-get update && as_root apt-get install -y nodejs npm; }
  if [ ! -d tests/e2e/node_modules/playwright-core ] || [ ! -d tests/e2e/node_modules/esbuild ]; then
    echo "== installing npm packages (bundler, browser tests)"
    (cd tests/e2e && (npm ci --no-audit --no-fund || npm install --no-audit --no-fund))
  fi
}

setup_chromium() {
  if [ ! -x /usr/bin/chromium ]; then
    echo "== installing Debian's chromium"
    as_root apt-get update
    as_root apt-get install -y chromium
  fi
}

# wasm-bindgen's glue for a built core ($1) into a directory of www ($2), with the
# result decoder (src/wasm/tape.js) moved from its content-hashed snippets path to a
# fixed one next to the glue.
bindgen_into() {
  local wasm="$1" out="www/$2" snippet
  rm -rf "$out"
  wasm-bindgen --target web --no-typescript --remove-name-section --remove-producers-section --out-dir "$out" "$wasm"
  snippet="$(cd "$out" && ls snippets/*/src/wasm/tape.js)"
  grep -q "from './${snippet}'" "$out/inclinocal.js" || { echo "wasm-bindgen glue: unexpected snippet import" >&2; exit 1; }
  mv "$out/${snippet}" "$out/tape.js"
  rm -rf "$out/snippets"
  sed -i "s#from './${snippet}'#from './tape.js'#" "$out/inclinocal.js"
  node scripts/direct-math.mjs "$out/inclinocal.js"
}

# The release build of the core for wasm with the shipping toolchain, into target dir $1
# (its own, so that stable's builds and this one do not rebuild each other); more
# cargo arguments after it.
ship_build() {
  local dir="$1"
  shift
  RUSTFLAGS="$SHIP_RUSTFLAGS" cargo "+$SHIP_TOOLCHAIN" build --release --target wasm32-unknown-unknown --lib \
    -Zbuild-std=std,panic_abort -Zbuild-std-features=optimize_for_size --target-dir "$dir" \
    --config 'profile.release.package.alloc.opt-level="z"' "$@"
}

# The wasm core in its two builds with their glue: www/pkg-core (what the page's first
# view needs: fit mode, examples, simulator, link checks; `--no-default-features`) and
# www/pkg (the whole JS API, which the page loads for verify and apply); the bundled page
# (www/app.js, www/app-zh.js) and the single-file offline copy. Needs setup_rust and
# setup_node.
build_wasm() {
  echo "== building the wasm core and the page"
  ship_build target/ship --no-default-features
  bindgen_into target/ship/wasm32-unknown-unknown/release/inclinocal.wasm pkg-core
  ship_build target/ship
  bindgen_into target/ship/wasm32-unknown-unknown/release/inclinocal.wasm pkg
  node scripts/bundle.mjs www
  node scripts/single.mjs www www/inclinocal-offline.html
}

# The benchmark's build of the core: the shipped code plus `benchCalibrate` (the report
# timed inside wasm), in www/bench-pkg (not shipped; its own target dir so the two
# builds do not rebuild each other).
build_bench_wasm() {
  ship_build target/bench --features bench
  bindgen_into target/bench/wasm32-unknown-unknown/release/inclinocal.wasm bench-pkg
}
