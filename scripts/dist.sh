#!/usr/bin/env bash
# Produce dist/: a self-contained static bundle (page, vendored uPlot, built wasm) that works
# offline from any static file server.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${SKIP_WASM_BUILD:-0}" != 1 ] || [ ! -f www/pkg/vitreous.js ]; then
  if [ ! -f scripts/build-wasm.sh ]; then echo "dist: scripts/build-wasm.sh not found" >&2; exit 1; fi
  bash scripts/build-wasm.sh
fi
for f in www/index.html www/pkg/vitreous.js www/pkg/vitreous_bg.wasm www/vendor/uplot/uPlot.esm.js www/vendor/uplot/uPlot.min.css www/vendor/uplot/LICENSE; do
  [ -f "$f" ] || { echo "dist: missing $f" >&2; exit 1; }
done
rm -rf dist
mkdir -p dist
# -L: copy the files a symlinked pkg/ points at, not the link
cp -RL www/. dist/
# only what the page loads from pkg/
find dist/pkg -type f ! -name 'vitreous.js' ! -name 'vitreous_bg.wasm' ! -name '*.d.ts' -delete
find dist/pkg -name '.gitignore' -delete 2>/dev/null || true
rm -f dist/README.md
( cd dist && find . -type f | sort | xargs sha256sum > SHA256SUMS )
echo "dist/ ready: $(du -sh dist | cut -f1) in $(find dist -type f | wc -l) files"
echo "serve it with: python3 -m http.server 8000 --bind 127.0.0.1 --directory dist"
