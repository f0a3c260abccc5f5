#!/usr/bin/env bash
# Installs what this repository's tests need and a fresh machine lacks:
#   - the wasm32-unknown-unknown Rust target
#   - wasm-bindgen-cli (wasm-bindgen, wasm-bindgen-test-runner) at exactly the
#     wasm-bindgen version recorded in Cargo.lock
#   - Debian's chromium + chromium-driver (headless browser tests)
#   - the npm dependencies of the page tests (`npm ci`, if package-lock.json exists)
#   - numpy for python3 (scripts/validation_report.py --quick), if `import numpy` fails
# Idempotent: everything already present is skipped. Fails loudly on any error.
#   --build   only what building the page needs (the wasm32 target and wasm-bindgen-cli):
#             scripts/serve.sh uses this; no browser, npm packages or numpy
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
BUILD_ONLY=0
[[ "${1:-}" == "--build" ]] && BUILD_ONLY=1

log() { printf '[install-tools] %s\n' "$*"; }
die() { printf '[install-tools] ERROR: %s\n' "$*" >&2; exit 1; }
t_start=$SECONDS

# ---------------------------------------------------------------- rust target
command -v cargo >/dev/null || die "cargo not found (expected a rustup toolchain in $CARGO_HOME/bin)"
if rustup target list --installed | grep -qx 'wasm32-unknown-unknown'; then
  log "rust target wasm32-unknown-unknown: present, skipped"
else
  log "rust target wasm32-unknown-unknown: installing"
  rustup target add wasm32-unknown-unknown
fi

# ---------------------------------------------------------- wasm-bindgen-cli
# The CLI must match the wasm-bindgen crate in Cargo.lock exactly, or the test
# runner refuses to run the test binaries.
WB_VERSION="$(awk '
  /^\[\[package\]\]/ { in_wb = 0 }
  /^name = "wasm-bindgen"$/ { in_wb = 1; next }
  in_wb && /^version = / { gsub(/"/, "", $3); print $3; exit }
' Cargo.lock)"
[[ -n "$WB_VERSION" ]] || die "could not read the wasm-bindgen version from Cargo.lock"

wb_ok() {
  command -v wasm-bindgen >/dev/null 2>&1 \
    && command -v wasm-bindgen-test-runner >/dev/null 2>&1 \
    && [[ "$(wasm-bindgen --version 2>/dev/null)" == "wasm-bindgen $WB_VERSION" ]]
}

# Build wasm-bindgen-cli from its own source with its own Cargo.lock, but let cargo
# move the locked dependencies that the registry cannot serve (seen here: the lock
# pins webpki-roots 1.0.11, which the registry this machine reaches does not have;
# `cargo install --locked` then fails to resolve). Every other dependency stays locked.
install_wb_from_relocked_source() {
  local src="" crate="" work
  for d in "$CARGO_HOME"/registry/src/*/wasm-bindgen-cli-"$WB_VERSION"; do
    [[ -f "$d/Cargo.toml" ]] && { src="$d"; break; }
  done
  work="$(mktemp -d "${TMPDIR:-/tmp}/wasm-bindgen-cli-$WB_VERSION.XXXXXX")"
  if [[ -n "$src" ]]; then
    cp -r "$src" "$work/src"
  else
    for f in "$CARGO_HOME"/registry/cache/*/wasm-bindgen-cli-"$WB_VERSION".crate; do
      [[ -f "$f" ]] && { crate="$f"; break; }
    done
    [[ -n "$crate" ]] || die "source of wasm-bindgen-cli $WB_VERSION not found in $CARGO_HOME/registry"
    mkdir "$work/src"
    tar -xzf "$crate" -C "$work/src" --strip-components=1
  fi
  [[ -f "$work/src/Cargo.lock" ]] || die "wasm-bindgen-cli $WB_VERSION ships no Cargo.lock"
  local i out pkg
  for i in 1 2 3 4 5 6 7 8; do
    if out="$(cd "$work/src" && cargo fetch --locked 2>&1)"; then
      break
    fi
    pkg="$(printf '%s\n' "$out" | sed -n 's/.*failed to select a version for the requirement `\([A-Za-z0-9_-]*\) = .*/\1/p' | head -n1)"
    if [[ -z "$pkg" ]]; then
      printf '%s\n' "$out" >&2
      die "cannot resolve wasm-bindgen-cli $WB_VERSION dependencies"
    fi
    log "  locked $pkg is not available from the registry: cargo update -p $pkg"
    (cd "$work/src" && cargo update -p "$pkg")
  done
  (cd "$work/src" && cargo fetch --locked) || die "cannot resolve wasm-bindgen-cli $WB_VERSION dependencies"
  cargo install --path "$work/src" --locked --force
  rm -rf "$work"
}

if ! wb_ok && command -v flock >/dev/null 2>&1; then
  # Two runs of this script at once (two test runs on one machine) build it only once.
  mkdir -p "$CARGO_HOME"
  exec 9>"$CARGO_HOME/.wasm-bindgen-cli-install.lock"
  if ! flock -n 9; then
    log "wasm-bindgen-cli: another install-tools.sh is installing it; waiting for it"
    flock 9
  fi
fi
if wb_ok; then
  log "wasm-bindgen-cli $WB_VERSION: present ($(command -v wasm-bindgen)), skipped"
else
  # Someone (another script or a person) may be building it right now: wait for
  # that build instead of starting a second concurrent one.
  waited=0
  while pgrep -f "cargo install wasm-bindgen-cli" >/dev/null 2>&1 \
     || pgrep -f "cargo install --path .*wasm-bindgen-cli" >/dev/null 2>&1; do
    if (( waited == 0 )); then log "wasm-bindgen-cli: another cargo install of it is running; waiting for it"; fi
    sleep 10; waited=$((waited + 10))
    (( waited < 3600 )) || die "gave up waiting for the other wasm-bindgen-cli install"
  done
  if wb_ok; then
    log "wasm-bindgen-cli $WB_VERSION: installed by the other build, skipped"
  else
    have="$(wasm-bindgen --version 2>/dev/null || echo none)"
    log "wasm-bindgen-cli: have '$have', need $WB_VERSION: building from crates.io (several minutes)"
    t0=$SECONDS
    if ! cargo install wasm-bindgen-cli --version "$WB_VERSION" --locked --force; then
      log "wasm-bindgen-cli: 'cargo install --locked' failed; retrying from its source with unavailable locked deps updated"
      install_wb_from_relocked_source
    fi
    hash -r
    wb_ok || die "wasm-bindgen-cli install finished but 'wasm-bindgen --version' is '$(wasm-bindgen --version 2>&1 || true)', want $WB_VERSION"
    log "wasm-bindgen-cli $WB_VERSION: installed in $((SECONDS - t0)) s"
  fi
fi

if (( BUILD_ONLY )); then
  log "done (build tools only) in $((SECONDS - t_start)) s"
  exit 0
fi

# ------------------------------------------------------ chromium + chromedriver
if [[ -x /usr/bin/chromium && -x /usr/bin/chromedriver ]]; then
  log "chromium + chromium-driver: present, skipped"
else
  log "chromium + chromium-driver: installing from Debian"
  [[ "$(id -u)" == 0 ]] || die "need root for apt-get (install chromium chromium-driver by hand)"
  t0=$SECONDS
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y chromium chromium-driver
  log "chromium + chromium-driver: installed in $((SECONDS - t0)) s"
fi
cr_v="$(/usr/bin/chromium --version 2>/dev/null | grep -o '[0-9][0-9.]*' | head -n1 || true)"
cd_v="$(/usr/bin/chromedriver --version 2>/dev/null | grep -o '[0-9][0-9.]*' | head -n1 || true)"
log "  chromium $cr_v, chromedriver $cd_v"
[[ -n "$cr_v" && "$cr_v" == "$cd_v" ]] || die "chromium ($cr_v) and chromedriver ($cd_v) versions differ or are missing"

# ------------------------------------------------------------------ npm deps
if [[ ! -f package.json ]]; then
  log "npm: no package.json, skipped"
elif [[ ! -f package-lock.json ]]; then
  log "npm: package.json but no package-lock.json yet, skipped 'npm ci'"
else
  command -v npm >/dev/null || die "npm not found (Node.js 20 + npm expected on this machine)"
  if [[ "${CI:-}" != "true" && -d node_modules ]] && npm ls --all >/dev/null 2>&1; then
    log "npm: node_modules already satisfies package.json (npm ls), skipped 'npm ci'"
  else
    log "npm: npm ci"
    npm ci --no-audit --no-fund
  fi
fi

# -------------------------------------------------------------------- numpy
command -v python3 >/dev/null || die "python3 not found (scripts/validation_report.py needs python3 + numpy)"
if python3 -c 'import numpy' >/dev/null 2>&1; then
  log "numpy: present ($(python3 -c 'import numpy; print(numpy.__version__)')), skipped"
else
  log "numpy: installing with pip for $(command -v python3)"
  t0=$SECONDS
  if ! python3 -m pip install --quiet numpy; then
    # A distribution python3 may refuse pip (PEP 668); its own package then.
    [[ "$(id -u)" == 0 && "$(command -v python3)" == /usr/bin/python3 ]] \
      || die "pip could not install numpy (install it for $(command -v python3) by hand)"
    log "numpy: pip refused; installing Debian's python3-numpy"
    DEBIAN_FRONTEND=noninteractive apt-get install -y python3-numpy
  fi
  python3 -c 'import numpy' || die "numpy was installed but python3 cannot import it"
  log "numpy: installed in $((SECONDS - t0)) s"
fi

log "done in $((SECONDS - t_start)) s"
