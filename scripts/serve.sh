#!/usr/bin/env bash
# Build the WebAssembly solver and serve the page on http://127.0.0.1:8000 (PORT to change).
# Python's http.server sends .wasm as application/wasm, which streaming instantiation needs.
set -euo pipefail
cd "$(dirname "$0")/.."
PORT="${PORT:-8000}"
if [ "${SKIP_WASM_BUILD:-0}" != 1 ]; then
  if [ ! -f scripts/build-wasm.sh ]; then echo "serve: scripts/build-wasm.sh not found" >&2; exit 1; fi
  bash scripts/build-wasm.sh
fi
echo "Serving www/ on http://127.0.0.1:$PORT/  (Ctrl-C to stop)"
exec python3 -m http.server "$PORT" --bind 127.0.0.1 --directory www
