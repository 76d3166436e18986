# Shared set-up steps for scripts/build, scripts/serve and scripts/test. Each step is skipped when
# already done, so the commands work on a fresh machine and are quick on a warm one.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# The wasm-bindgen CLI must match the crate pinned in Cargo.toml.
WB_VERSION="$(sed -n 's/^wasm-bindgen = "=\(.*\)"/\1/p' Cargo.toml)"

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

setup_rust() {
  rustup target add wasm32-unknown-unknown >/dev/null
  if ! wasm-bindgen --version 2>/dev/null | grep -q " ${WB_VERSION}\$"; then
    echo "== installing wasm-bindgen-cli ${WB_VERSION} (a few minutes, once)"
    cargo install wasm-bindgen-cli --version "=${WB_VERSION}"
  fi
}

setup_node() {
  command -v node >/dev/null || { as_root apt-get update && as_root apt-get install -y nodejs npm; }
  if [ ! -d tests/e2e/node_modules/playwright-core ] || [ ! -d tests/e2e/node_modules/esbuild ] || [ ! -x tests/e2e/node_modules/.bin/wasm-opt ] || [ ! -x tests/e2e/node_modules/.bin/tsc ]; then
    echo "== installing npm packages (bundler, wasm-opt, TypeScript, browser tests)"
    (cd tests/e2e && (npm ci --no-audit --no-fund || npm install --no-audit --no-fund))
  fi
}

# Chromium for the browser tests; poppler's pdftoppm renders the printed report page by
# page; the Noto CJK fonts draw the Chinese page in screenshots and the PDF.
setup_chromium() {
  if [ ! -x /usr/bin/chromium ] || ! command -v pdftoppm >/dev/null || [ ! -d /usr/share/fonts/opentype/noto ]; then
    echo "== installing Debian's chromium, poppler-utils and fonts-noto-cjk"
    as_root apt-get update
    as_root apt-get install -y chromium poppler-utils fonts-noto-cjk
  fi
}

# wasm-bindgen's glue for a built core ($1) into a directory of dist ($2), the wasm then
# optimised by npm's binaryen (Debian's wasm-opt 108 breaks this output in the browser)
# with the passes $3 (-O3 by default: 2.7 % smaller gzipped; the first module, which
# computes only small angle tables, takes -Oz --converge, another 0.3 %, which keeps the
# first view within its budget: docs/performance.md). The features are the ones Rust's
# wasm32 target emits.
bindgen_into() {
  local wasm="$1" out="dist/$2" passes="${3:--O3}"
  rm -rf "$out"
  wasm-bindgen --target web --remove-name-section --remove-producers-section --out-dir "$out" "$wasm"
  # shellcheck disable=SC2086
  tests/e2e/node_modules/.bin/wasm-opt $passes --enable-bulk-memory --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
    "$out/inclinocal_bg.wasm" -o "$out/inclinocal_bg.wasm"
}

# The release build of the core for wasm (stable, the profile in Cargo.toml), into
# target dir $1 (its own per build, so that the builds do not rebuild each other); more
# cargo arguments after it. Tests, lints and the shipped module use the same toolchain.
wasm_build() {
  local dir="$1"
  shift
  cargo build --release --target wasm32-unknown-unknown --lib --target-dir "$dir" "$@"
}

# The site, built into dist/ (nothing under www/ is written): the page's sources copied
# from www/, the wasm core in its two builds with their glue, dist/pkg-core (what the
# page's first view needs: fit mode, examples, simulator, link checks;
# `--no-default-features`) and dist/pkg (the whole JS API, which the page loads for
# verify and apply); the bundled page (app.js and its lazily fetched app-*.js,
# index.html with boot.js inline) and the single-file offline copy. dist/ is what a
# static host serves. Needs setup_rust and setup_node.
build_wasm() {
  echo "== building the wasm core and the page into dist/"
  rm -rf dist
  mkdir -p dist
  cp -R www/. dist/
  wasm_build target/wasm-core --no-default-features
  bindgen_into target/wasm-core/wasm32-unknown-unknown/release/inclinocal.wasm pkg-core "-Oz --converge"
  wasm_build target/wasm
  bindgen_into target/wasm/wasm32-unknown-unknown/release/inclinocal.wasm pkg
  node scripts/bundle.mjs dist
  node scripts/single.mjs dist dist/inclinocal-offline.html
}

# The benchmark's build of the core: the shipped code plus `benchCalibrate` (the report
# timed inside wasm), in dist/bench-pkg (not shipped; its own target dir so the two
# builds do not rebuild each other).
build_bench_wasm() {
  wasm_build target/bench --features bench
  bindgen_into target/bench/wasm32-unknown-unknown/release/inclinocal.wasm bench-pkg
}
