#!/usr/bin/env bash
# End-to-end tests of the page: serve www/ on a free loopback port, run tests/e2e/ with
# node's test runner (playwright-core driving Debian's /usr/bin/chromium), stop the server.
set -euo pipefail
cd "$(dirname "$0")/.."

# E2E_WWW: serve another directory laid out like www/ (default www)
WWW_DIR="${E2E_WWW:-www}"
if [ ! -f "$WWW_DIR/pkg/vitreous.js" ] || [ ! -f "$WWW_DIR/pkg/vitreous_bg.wasm" ]; then
  if [ -f scripts/build-wasm.sh ]; then
    echo "e2e: www/pkg missing, building it with scripts/build-wasm.sh" >&2
    bash scripts/build-wasm.sh
  else
    echo "e2e: www/pkg is missing and scripts/build-wasm.sh does not exist" >&2
    exit 1
  fi
fi
if [ ! -d node_modules/playwright-core ]; then
  echo "e2e: node_modules missing, running npm ci" >&2
  npm ci --no-audit --no-fund
fi

# the hosted bundle and the single-file build (dist/): the offline and file:// tests open them
mkdir -p target
SKIP_WASM_BUILD=1 bash scripts/dist.sh >target/e2e-dist.log 2>&1 || { echo "e2e: scripts/dist.sh failed:" >&2; cat target/e2e-dist.log >&2; exit 1; }
export E2E_DIST="$PWD/dist"

mkdir -p target/e2e-screenshots
PORT="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')"
python3 -m http.server "$PORT" --bind 127.0.0.1 --directory "$WWW_DIR" >target/e2e-server.log 2>&1 &
SERVER_PID=$!
cleanup() { kill "$SERVER_PID" 2>/dev/null || true; wait "$SERVER_PID" 2>/dev/null || true; }
trap cleanup EXIT INT TERM

for _ in $(seq 1 100); do
  if python3 -c "import urllib.request, sys; urllib.request.urlopen('http://127.0.0.1:$PORT/index.html', timeout=1)" 2>/dev/null; then break; fi
  if ! kill -0 "$SERVER_PID" 2>/dev/null; then echo "e2e: static server died:" >&2; cat target/e2e-server.log >&2; exit 1; fi
  sleep 0.1
done

export E2E_BASE_URL="http://127.0.0.1:$PORT/"
export E2E_SCREENSHOTS="$PWD/target/e2e-screenshots"
node --test --test-concurrency=1 tests/e2e/
