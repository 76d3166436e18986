# Shared set-up steps for scripts/serve and scripts/test. Each step is skipped when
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

# The wasm core and its glue (www/pkg), the bundled page (www/app.js) and the single-file
# offline copy. Needs setup_rust and setup_node.
build_wasm() {
  echo "== building the wasm core and the page"
  cargo build --release --target wasm32-unknown-unknown --lib
  rm -rf www/pkg
  wasm-bindgen --target web --no-typescript --remove-name-section --remove-producers-section --out-dir www/pkg \
    target/wasm32-unknown-unknown/release/inclinocal.wasm
  # The glue imports the result decoder (src/wasm/tape.js) from a content-hashed
  # snippets path; give it a fixed one so index.html can preload it and sw.js cache it.
  local snippet
  snippet="$(cd www/pkg && ls snippets/*/src/wasm/tape.js)"
  grep -q "from './${snippet}'" www/pkg/inclinocal.js || { echo "wasm-bindgen glue: unexpected snippet import" >&2; exit 1; }
  mv "www/pkg/${snippet}" www/pkg/tape.js
  rm -rf www/pkg/snippets
  sed -i "s#from './${snippet}'#from './tape.js'#" www/pkg/inclinocal.js
  node scripts/bundle.mjs www
  node scripts/single.mjs www www/inclinocal-offline.html
}
