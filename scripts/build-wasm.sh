#!/usr/bin/env bash
# Builds the crate for the browser: www/pkg/vitreous.js + www/pkg/vitreous_bg.wasm
# (wasm-bindgen --target web). Needs the tools of scripts/install-tools.sh.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

log() { printf '[build-wasm] %s\n' "$*"; }
size_of() { stat -c %s "$1"; }

OUT_DIR="www/pkg"
WASM_IN="target/wasm32-unknown-unknown/wasm-release/vitreous.wasm"
WASM_OUT="$OUT_DIR/vitreous_bg.wasm"

t0=$SECONDS
log "cargo build --lib --target wasm32-unknown-unknown --profile wasm-release"
cargo build --lib --target wasm32-unknown-unknown --profile wasm-release

log "wasm-bindgen --target web --out-dir $OUT_DIR --out-name vitreous $WASM_IN"
wasm-bindgen --target web --out-dir "$OUT_DIR" --out-name vitreous "$WASM_IN"

if command -v wasm-opt >/dev/null 2>&1; then
  before="$(size_of "$WASM_OUT")"
  log "wasm-opt -Os ($(wasm-opt --version 2>/dev/null || echo '?'))"
  wasm-opt -Os "$WASM_OUT" -o "$WASM_OUT.opt"
  mv "$WASM_OUT.opt" "$WASM_OUT"
  log "wasm-opt: $before -> $(size_of "$WASM_OUT") bytes"
else
  log "wasm-opt not found: skipped (optional; Debian package 'binaryen')"
fi

log "$WASM_IN: $(size_of "$WASM_IN") bytes (cargo output)"
log "$WASM_OUT: $(size_of "$WASM_OUT") bytes ($(( ($(size_of "$WASM_OUT") + 1023) / 1024 )) KiB)"
log "done in $((SECONDS - t0)) s: $(cd "$OUT_DIR" && ls | tr '\n' ' ')"
