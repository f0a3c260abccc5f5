#!/usr/bin/env bash
# The first command on a fresh machine: installs the toolchain pieces the wasm build needs (the
# wasm32-unknown-unknown Rust target and wasm-bindgen-cli at the Cargo.lock version, via
# scripts/install-tools.sh --build; not the browser, not npm packages), builds the solver for the
# browser, serves www/ on http://127.0.0.1:8000 (PORT to change) and prints the URL.
# Python's http.server sends .wasm as application/wasm, which streaming instantiation needs.
#   SKIP_WASM_BUILD=1  serve the www/pkg already built (no install, no build)
set -euo pipefail
cd "$(dirname "$0")/.."
PORT="${PORT:-8000}"
if [ "${SKIP_WASM_BUILD:-0}" != 1 ]; then
  command -v cargo >/dev/null || { echo "serve: cargo not found: install Rust (rustup) first" >&2; exit 1; }
  command -v python3 >/dev/null || { echo "serve: python3 not found (it serves the page)" >&2; exit 1; }
  bash scripts/install-tools.sh --build
  bash scripts/build-wasm.sh
fi
[ -f www/pkg/vitreous.js ] || { echo "serve: www/pkg/vitreous.js is missing: run without SKIP_WASM_BUILD=1" >&2; exit 1; }
echo
echo "  The calculator:  http://127.0.0.1:$PORT/"
echo "  (serving www/; Ctrl-C to stop. For a file that opens without a server: scripts/dist.sh → dist/vitreous-standalone.html)"
echo
exec python3 -m http.server "$PORT" --bind 127.0.0.1 --directory www
