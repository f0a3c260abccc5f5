#!/usr/bin/env bash
# Performance report in one command: native benchmarks (criterion, benches/solver.rs), the wasm
# build, the in-browser benchmarks (tests/bench/wasm-bench.mjs, headless Chromium), then
# docs/PERFORMANCE.md from both result sets.
#
#   bash scripts/bench.sh [extra args for `cargo bench --bench solver`, e.g. -- basis]
#
# Environment:
#   BENCH_SKIP_NATIVE=1   reuse the criterion results already in target/criterion/
#   BENCH_SKIP_BUILD=1    reuse www/pkg/ instead of running scripts/build-wasm.sh
#   BENCH_SKIP_WASM=1     reuse target/bench/wasm.json and target/bench/first-visit.json
#   BENCH_WASM_ARGS="…"   extra args for the wasm harness (e.g. "--reps 25", "--quick", "--skip-page")
# Order: wasm build, cargo bench, browser benchmarks, report (the wasm is built just before the native
# benchmarks compile so both see the same sources; a fingerprint of src/ is checked).
# Results: target/criterion/**/new/estimates.json, target/bench/{native,wasm-build,wasm,first-visit}.json.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

log() { printf '[bench] %s\n' "$*" >&2; }
mkdir -p target/bench
t0=$SECONDS

# Fingerprint of the code being measured (others may edit src/ while this runs): the wasm is built
# first, then the native benchmarks compile; the report warns when the two saw different sources.
src_hash() {
  { git ls-files -co --exclude-standard -- src benches Cargo.toml Cargo.lock 2>/dev/null | LC_ALL=C sort | while read -r f; do
      [ -f "$f" ] && printf '%s  %s\n' "$(sha1sum <"$f" | cut -c1-40)" "$f"; done; } | sha1sum | cut -c1-12
}
git_rev() { printf '%s%s' "$(git rev-parse --short HEAD)" "$(git status --porcelain -- src benches Cargo.toml Cargo.lock | grep -q . && echo ' + uncommitted changes' || true)"; }
write_meta() { # file key=value…
  local file="$1"; shift
  node --input-type=module -e '
    import { writeFileSync, existsSync, readFileSync } from "node:fs";
    const [file, ...kv] = process.argv.slice(1);
    const o = existsSync(file) ? JSON.parse(readFileSync(file, "utf8")) : {};
    for (const x of kv) { const i = x.indexOf("="); o[x.slice(0, i)] = x.slice(i + 1); }
    writeFileSync(file, JSON.stringify(o, null, 2) + "\n");' "$file" "$@"
}

# ---------------------------------------------------------------- wasm build
if [ "${BENCH_SKIP_WASM:-0}" != 1 ] && [ "${BENCH_SKIP_BUILD:-0}" != 1 ]; then
  h="$(src_hash)"
  bash scripts/build-wasm.sh
  rm -f target/bench/wasm-build.json
  write_meta target/bench/wasm-build.json date="$(date -u +%FT%TZ)" src_hash_before="$h" src_hash_after="$(src_hash)" git="$(git_rev)"
fi

# ---------------------------------------------------------------- native (criterion)
if [ "${BENCH_SKIP_NATIVE:-0}" != 1 ]; then
  h0="$(src_hash)"
  log "cargo bench --bench solver --no-run"
  cargo bench --bench solver --no-run
  h1="$(src_hash)"
  up_before="$(uptime)"
  log "uptime before cargo bench: $up_before"
  log "cargo bench --bench solver $*  (several minutes: the threshold paths are slow)"
  cargo bench --bench solver "$@" 2>&1 | tee target/bench/native.log
  up_after="$(uptime)"
  log "uptime after cargo bench: $up_after"
  rm -f target/bench/native.json
  write_meta target/bench/native.json date="$(date -u +%FT%TZ)" uptime_before="$up_before" uptime_after="$up_after" \
    cargo_bench_args="$*" rustc="$(rustc -V)" src_hash_before="$h0" src_hash_after="$h1" src_hash_end="$(src_hash)" git="$(git_rev)"
else
  log "BENCH_SKIP_NATIVE=1: reusing target/criterion/"
fi

# ---------------------------------------------------------------- in-browser benchmarks
if [ "${BENCH_SKIP_WASM:-0}" != 1 ]; then
  if [ ! -d node_modules/playwright-core ]; then
    log "node_modules missing, running npm ci"
    npm ci --no-audit --no-fund
  fi
  # shellcheck disable=SC2086
  node tests/bench/wasm-bench.mjs --out target/bench/wasm.json ${BENCH_WASM_ARGS:-}
  # the hosted bundle's first visit on a throttled 3G phone (dist/ from the wasm just built)
  SKIP_WASM_BUILD=1 bash scripts/dist.sh >/dev/null
  node tests/bench/first-visit.mjs --out target/bench/first-visit.json
else
  log "BENCH_SKIP_WASM=1: reusing target/bench/wasm.json"
fi

# ---------------------------------------------------------------- docs/PERFORMANCE.md
node --input-type=module - <<'EOF'
import { readFileSync, writeFileSync, existsSync, readdirSync } from 'node:fs';
import { execSync } from 'node:child_process';
import { cpus } from 'node:os';

const sh = c => { try { return execSync(c, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim(); } catch { return ''; } };
const readJson = p => (existsSync(p) ? JSON.parse(readFileSync(p, 'utf8')) : null);
const wasm = readJson('target/bench/wasm.json') || { median_ms: {}, meta: {} };
const nativeMeta = readJson('target/bench/native.json') || {};
const wasmBuild = readJson('target/bench/wasm-build.json') || {};
const hashes = [wasmBuild.src_hash_before, wasmBuild.src_hash_after, nativeMeta.src_hash_before, nativeMeta.src_hash_after];
const sameSource = hashes.every(Boolean) ? hashes.every(h => h === hashes[0]) : null;
const W = wasm.median_ms;
const visit = readJson('target/bench/first-visit.json');

// criterion median (ns) → ms
const crit = id => {
  const e = readJson(`target/criterion/${id}/new/estimates.json`);
  return e ? e.median.point_estimate / 1e6 : null;
};
const critIds = group => {
  const dir = `target/criterion/${group}`;
  return existsSync(dir) ? readdirSync(dir).filter(d => existsSync(`${dir}/${d}/new/estimates.json`)) : [];
};
const sum = (...xs) => (xs.every(x => x != null) ? xs.reduce((a, b) => a + b, 0) : null);
const fmt = ms => {
  if (ms == null || !Number.isFinite(ms)) return '—';
  if (ms >= 1000) return `${(ms / 1000).toFixed(2)} s`;
  if (ms >= 100) return `${ms.toFixed(0)} ms`;
  if (ms >= 10) return `${ms.toFixed(1)} ms`;
  if (ms >= 1) return `${ms.toFixed(2)} ms`;
  if (ms >= 0.01) return `${ms.toFixed(3)} ms`;
  return `${(ms * 1000).toFixed(2)} µs`;
};
const yes = ok => (ok == null ? '—' : ok ? '✓' : '✗');
// opt-level of a [profile.<name>] section of Cargo.toml (following `inherits`)
const cargoToml = readFileSync('Cargo.toml', 'utf8');
const optLevel = name => {
  const section = (cargoToml.split(`[profile.${name}]`)[1] || '').split(/\n\[/)[0];
  const level = (section.match(/^opt-level\s*=\s*(.+)$/m) || [])[1];
  const parent = (section.match(/^inherits\s*=\s*"(.+)"$/m) || [])[1];
  return level ? level.trim() : parent ? optLevel(parent) : '?';
};

// operation, native ms, wasm ms, budget ms (wasm), budget text
const rows = [
  ['Modal basis, constrained model (`new Solver`)', crit('basis/constrained'), W.basis_constrained, 2, '≤ 2 ms'],
  ['Modal basis, full model (seed size, 42 trials)', crit('basis/full'), W.basis_full, 20, '≤ 20 ms'],
  ['Modal basis, fe (finite elements, u and v; default mesh h = 0.06, 12 modes)', crit('basis/fe'), W.basis_fe, 800, '≤ 0.8 s (browser; ≤ 0.3 s native)'],
  ['Modal basis, fe-vonly (finite elements, v only; default mesh)', crit('basis/fe-vonly'), W['basis_fe-vonly'], 800, '≤ 0.8 s (browser)'],
  ['Modal basis, fe with C4 free (`--interface-radial free`)', crit('variants/basis_fe_c4_free'), W.basis_fe_c4_free, 800, '≤ 0.8 s (browser; ≤ 0.3 s native)'],
  ['Modal basis, fe with the liquid S2 (`--detached-law incompressible`)', crit('variants/basis_fe_incompressible'), W.basis_fe_incompressible, 800, '≤ 0.8 s (browser; ≤ 0.3 s native)'],
  ['Modal basis, the physical configuration (`--configuration physical`: both symmetry families)', crit('variants/basis_physical'), W.basis_physical, 800, '≤ 0.8 s (browser; ≤ 0.3 s native)'],
  ['Energy-release curve G(t), cached basis, fe (domain G)', crit('cached/energy_release_fe'), W.energy_release_fe, 5, '≤ 5 ms'],
  ['Energy-release curve G(t), cached basis, fe, standard linear solid (`--damping-law sls`)', crit('variants/energy_release_fe_sls'), W.energy_release_fe_sls, 5, '≤ 5 ms'],
  ['Energy-release curve G(t), cached basis, the physical configuration (modes coupled by the liquid’s viscosity)', crit('variants/energy_release_physical'), W.energy_release_physical, 5, '≤ 5 ms'],
  ['An amplitude change on a cached basis, the physical configuration: what the page’s solver worker computes (response, G(t), tractions 121 × 134)', crit('variants/amplitude_change_physical'), W.amplitude_change_physical, 5, '≤ 5 ms'],
  ['Tractions on the retina, 121 wall points × 134 instants, cached basis, fe (`traction(A, 121, 134)`)', crit('cached/traction_121x134_fe'), W.traction_121x134_fe, 5, '≤ 5 ms'],
  ['Field 128×128 first call, fe', sum(crit('cached/field_grid_build_128_fe'), crit('cached/field_evaluate_128_fe')), W.field_first_128_fe, 50, '≤ 50 ms'],
  ['Field 128×128 repeat, fe', crit('cached/field_evaluate_128_fe'), W.field_repeat_128_fe, 5, '≤ 5 ms'],
  ['Energy-release curve G(t), cached basis, constrained (`energyRelease(A)`, A = 20° and 20.5° in turn: a new response each call)', crit('cached/energy_release_constrained'), W.energy_release_constrained, 1, '≤ 1 ms'],
  ['Energy-release curve G(t), cached basis, full', crit('cached/energy_release_full'), W.energy_release_full, 1, '≤ 1 ms'],
  ['Tractions on the retina, 121 × 134, cached basis, constrained', crit('cached/traction_121x134_constrained'), W.traction_121x134_constrained, 5, '≤ 5 ms'],
  ['Tractions on the retina, 121 × 134, cached basis, full', crit('cached/traction_121x134_full'), W.traction_121x134_full, 5, '≤ 5 ms'],
  ['Field 128×128 first call (grid build + evaluation), constrained ¹', sum(crit('cached/field_grid_build_128_constrained'), crit('cached/field_evaluate_128_constrained')), W.field_first_128_constrained, 5, '≤ 5 ms'],
  ['Field 128×128 first call (grid build + evaluation), full ¹', sum(crit('cached/field_grid_build_128_full'), crit('cached/field_evaluate_128_full')), W.field_first_128_full, 5, '≤ 5 ms'],
  ['  … of which grid build, constrained ²', crit('cached/field_grid_build_128_constrained'), W.field_grid_build_128_constrained, 5, '≤ 5 ms'],
  ['  … of which grid build, full ²', crit('cached/field_grid_build_128_full'), W.field_grid_build_128_full, 5, '≤ 5 ms'],
  ['Field 128×128 repeat, other time (evaluation only, cached grid), constrained', crit('cached/field_evaluate_128_constrained'), W.field_repeat_128_constrained, 5, '≤ 5 ms'],
  ['Field 128×128 repeat, other time (evaluation only, cached grid), full', crit('cached/field_evaluate_128_full'), W.field_repeat_128_full, 5, '≤ 5 ms'],
  ['Threshold path 30 δ × 9 amplitudes, constrained (`thresholdRow` × 30)', crit('threshold_path_30x9/constrained'), W.threshold_path_constrained, null, '—'],
  ['Threshold path 30 δ × 9 amplitudes, full', crit('threshold_path_30x9/full'), W.threshold_path_full, 1500, '≤ 1.5 s (browser)'],
  ['Page redraw after an amplitude change, the physical configuration, the page\'s model (update + charts; its solver in a worker; a jump of ≈ 10°) ³', null, W.redraw_amplitude_physical, 16, '≤ 16 ms'],
  ['  … one slider step (0.5°, an arrow key), computed ahead by its worker ⁶', null, W.redraw_step_physical, 16, '≤ 16 ms'],
  ['Page redraw after an amplitude change, fe (its solver in a worker; a jump of ≈ 10°) ³', null, W.redraw_amplitude_fe, 16, '≤ 16 ms'],
  ['  … one slider step, computed ahead by its worker ⁶', null, W.redraw_step_fe, 16, '≤ 16 ms'],
  ['Page redraw after an amplitude change, constrained ³', null, W.redraw_amplitude_constrained, 16, '≤ 16 ms'],
  ['Page redraw after an amplitude change, full ³', null, W.redraw_amplitude_full, 16, '≤ 16 ms'],
  ['  … input event → redrawn frame produced, the physical configuration ⁴', null, W.redraw_input_to_frame_physical, null, '(latency, info)'],
  ['  … the same for one slider step, the physical configuration ⁴ ⁶', null, W.redraw_step_input_to_frame_physical, null, '(latency, info)'],
  ['  … input event → redrawn frame produced, fe ⁴', null, W.redraw_input_to_frame_fe, null, '(latency, info)'],
  ['  … input event → redrawn frame produced, constrained ⁴', null, W.redraw_input_to_frame_constrained, null, '(latency, info)'],
  ['  … input event → redrawn frame produced, full ⁴', null, W.redraw_input_to_frame_full, null, '(latency, info)'],
  ['Page: the physical configuration\'s new basis after a change of δ (update() to its "solver" mark; two workers, one symmetry family each)', null, W.page_basis_delta_physical, 800, '≤ 0.8 s (browser)'],
  ['Converged threshold path after a basis-changing what-if (ν = 0.45; the physical configuration shown, 30 δ, parallel sweep workers): the last row on screen ⁵', null, W['whatif_nu_0.45_last_row'], 1000, '≤ 1 s'],
  ['  … the first row on screen ⁵', null, W['whatif_nu_0.45_first_row'], null, '(info)'],
  ['  … one row in a sweep worker (one basis and its G max row; all rows of the runs) ⁵', null, W['whatif_nu_0.45_row_ms'], null, '(info)'],
  ['  … the card\'s A_cr here final, physical configuration ⁵', null, W['whatif_nu_0.45_acr_final_physical_configuration'], 1000, '≤ 1 s'],
  ['  … the card\'s A_cr here final, fe (not shown) ⁵', null, W['whatif_nu_0.45_acr_final_converged'], 1000, '≤ 1 s'],
];
const main = rows.map(([op, n, w, b, bt]) => {
  const ratio = n != null && w != null ? w / n : null;
  const met = b == null || w == null ? '—' : yes(w <= b);
  const rmet = ratio == null ? '—' : yes(ratio <= 1.5);
  return `| ${op} | ${fmt(n)} | ${fmt(w)} | ${ratio == null ? '—' : ratio.toFixed(2) + '×'} | ${bt} | ${met} | ${rmet} |`;
});

// cost growth
const basisIds = critIds('basis_growth').map(d => +d.replace('full_', '')).filter(Number.isFinite);
for (const k of Object.keys(W)) { const m = k.match(/^basis_growth_full_(\d+)$/); if (m && !basisIds.includes(+m[1])) basisIds.push(+m[1]); }
basisIds.sort((a, b) => a - b);
const basisSpec = Object.fromEntries(((wasm.growth || {}).basis || []).filter(b => b.basis).map(b => [b.size, b.basis]));
const growthBasis = basisIds.map((size, i) => {
  const n = crit(`basis_growth/full_${size}`), w = W[`basis_growth_full_${size}`];
  const prev = basisIds[i - 1];
  const slope = (t, t0) => (i > 0 && t != null && t0 != null ? (Math.log(t / t0) / Math.log(size / prev)).toFixed(1) : '—');
  const b = basisSpec[size];
  return `| ${size}${b ? ` (v ${b.v_n}×${b.v_j}, u ${b.u_n}×${b.u_j})` : ''} | ${fmt(n)} | ${slope(n, i > 0 ? crit(`basis_growth/full_${prev}`) : null)} | ${fmt(w)} | ${slope(w, i > 0 ? W[`basis_growth_full_${prev}`] : null)} | ${n != null && w != null ? (w / n).toFixed(2) + '×' : '—'} |`;
});
const gridNs = [...new Set([...critIds('field_growth').map(d => +d.replace('evaluate_', '')),
  ...Object.keys(W).map(k => (k.match(/^field_growth_evaluate_(\d+)$/) || [])[1]).filter(Boolean).map(Number)])].filter(Number.isFinite).sort((a, b) => a - b);
const growthField = gridNs.map(nn => {
  const n = crit(`field_growth/evaluate_${nn}`), w = W[`field_growth_evaluate_${nn}`];
  const nodes = nn * nn;
  const per = t => (t == null ? '—' : `${(t * 1e6 / nodes).toFixed(0)} ns`);
  return `| ${nn}×${nn} (${nodes.toLocaleString('en')} nodes) | ${fmt(n)} | ${per(n)} | ${fmt(w)} | ${per(w)} | ${n != null && w != null ? (w / n).toFixed(2) + '×' : '—'} |`;
});

const feMesh = ((wasm.growth || {}).fe_mesh || []);
const feHs = [...new Set([...critIds('fe_mesh').map(d => +d.replace('fe_', '')), ...feMesh.map(r => r.h)])].filter(Number.isFinite).sort((a, b) => b - a);
const growthFe = feHs.map((h, i) => {
  const n = crit(`fe_mesh/fe_${h}`), w = W[`fe_mesh_${h}`];
  const prev = feHs[i - 1];
  // cost ∝ h^(−p): p from consecutive sizes
  const slope = (t, t0) => (i > 0 && t != null && t0 != null ? (Math.log(t / t0) / Math.log(prev / h)).toFixed(1) : '—');
  const mem = (feMesh.find(r => r.h === h) || {}).memory_bytes;
  return `| ${h} | ${fmt(n)} | ${slope(n, i > 0 ? crit(`fe_mesh/fe_${prev}`) : null)} | ${fmt(w)} | ${slope(w, i > 0 ? W[`fe_mesh_${prev}`] : null)} | ${mem ? (mem / 2 ** 20).toFixed(0) + ' MiB' : '—'} |`;
});

// machine
const cpu = (cpus()[0] || {}).model || '?';
const m = wasm.meta || {};
const machine = [
  `- CPU: ${cpu}, ${cpus().length} cores (${m.hardwareConcurrency ?? '?'} seen by the browser); ${sh('uname -sr')}.`,
  `- Native: ${nativeMeta.rustc || sh('rustc -V')}, \`cargo bench\` (profile \`bench\` = release: opt-level ${optLevel('release')}, LTO, 1 codegen unit)${nativeMeta.cargo_bench_args ? `, args \`${nativeMeta.cargo_bench_args}\`` : ''}; run ${nativeMeta.date || '?'}.`,
  `- WebAssembly: profile \`wasm-release\` (opt-level ${optLevel('wasm-release')}) + wasm-bindgen${m.wasm_bytes ? `, ${(m.wasm_bytes / 1024).toFixed(0)} KiB .wasm` : ''}; Chromium ${m.browser || '?'} headless (\`--disable-gpu\`); run ${m.date || '?'}, ${m.reps ?? '?'} repetitions (${m.slow_reps ?? '?'} for the slow operations), wasm init ${fmt(m.wasm_init_ms)}, crossOriginIsolated ${m.cross_origin_isolated}.`,
  `- Load during the native run: before \`${nativeMeta.uptime_before || '?'}\`; after \`${nativeMeta.uptime_after || '?'}\`.`,
  `- Load during the wasm run: 1/5/15-min load average ${JSON.stringify(m.loadavg_before || [])} before, ${JSON.stringify(m.loadavg_after || [])} after (\`${m.uptime || '?'}\`).`,
  `- Source (fingerprint of src/, benches/, Cargo.toml, Cargo.lock): wasm built from ${wasmBuild.src_hash_before || '?'}${wasmBuild.src_hash_after && wasmBuild.src_hash_after !== wasmBuild.src_hash_before ? ` → ${wasmBuild.src_hash_after}` : ''} (git ${wasmBuild.git || '?'}, ${wasmBuild.date || '?'}); native benchmarks from ${nativeMeta.src_hash_before || '?'}${nativeMeta.src_hash_after && nativeMeta.src_hash_after !== nativeMeta.src_hash_before ? ` → ${nativeMeta.src_hash_after}` : ''} (git ${nativeMeta.git || '?'}).`,
  ...(sameSource === false ? ['- **Warning: the sources changed during this run** — the native and wasm numbers may come from different code; the wasm/native ratios are then not meaningful. Re-run `bash scripts/bench.sh` on a quiet tree.'] : []),
  ...(m.problems && m.problems.length ? [`- Page problems seen during the run: ${m.problems.join('; ')}`] : []),
];

const bd = wasm.redraw_breakdown_ms || {};
const breakdown = Object.keys(bd).length
  ? Object.entries(bd).map(([model, mk]) => `${model}: ` + Object.entries(mk).map(([k, x]) => `${k} ${x.toFixed(1)}`).join(', ')).join('; ')
  : '';

// keep the solver team's analysis when regenerating
const DOC = 'docs/PERFORMANCE.md';
const HEAD = '## What bounds the missed budgets';
let analysis = '(filled in by the solver team)';
if (existsSync(DOC)) {
  const old = readFileSync(DOC, 'utf8');
  const i = old.indexOf(HEAD);
  if (i >= 0) {
    const rest = old.slice(i + HEAD.length);
    const j = rest.search(/\n## /);
    const body = (j >= 0 ? rest.slice(0, j) : rest).trim();
    if (body) analysis = body;
  }
}

const doc = `# Performance

Generated by \`bash scripts/bench.sh\` — do not edit the tables by hand; the section
"What bounds the missed budgets" is kept when the file is regenerated.

## How to run

\`\`\`sh
bash scripts/bench.sh            # cargo bench --bench solver, scripts/build-wasm.sh, tests/bench/wasm-bench.mjs, this file
\`\`\`

- Native: \`cargo bench --bench solver\` (criterion, [benches/solver.rs](../benches/solver.rs)); extra arguments of
  \`scripts/bench.sh\` go to it (e.g. \`bash scripts/bench.sh -- basis\` runs only the matching benchmarks; the
  others keep their previous results). The medians are \`median.point_estimate\` of
  \`target/criterion/<group>/<id>/new/estimates.json\`. Takes several minutes (the threshold paths are slow).
- Browser: \`node tests/bench/wasm-bench.mjs [--url URL] [--reps N] [--quick] [--skip-page] [--skip-api]
  [--redraw-models physical,fe,constrained,full]\` serves \`www/\` on a
  loopback port (or uses \`--url\`), opens a blank page in headless Chromium (playwright-core,
  \`/usr/bin/chromium\`, the flags of the e2e tests) that imports \`./pkg/vitreous.js\`, and times each call
  with \`performance.now()\` inside the page: warm-up calls first, then N repetitions (at least 3 for the
  slow ones), medians; calls under 2 ms are timed in batches and divided. Then it loads the real page
  (\`index.html?model=…&n=5\`), waits for the page to be idle (threshold sweep and progression workers done),
  for each model of \`--redraw-models\` (default: the physical configuration, the page's own, fe and the seed's two), moves the amplitude slider (\`input\`/\`change\` events on \`#amp-range\`, as a drag does) and reads the
  page's own measurement of the redraw. Results: \`target/bench/wasm.json\` (medians and all samples).
- \`BENCH_SKIP_NATIVE=1\`, \`BENCH_SKIP_BUILD=1\`, \`BENCH_SKIP_WASM=1\` reuse earlier results;
  \`BENCH_WASM_ARGS="--reps 25"\` passes options to the browser harness.

The machine is shared (2 cores; other builds may run at the same time): the numbers are noisy, see
[Machine and load](#machine-and-load). Compare ratios and orders of magnitude, not the last digit.

## Budgets

"met?" compares the **wasm** (browser) median with the budget; "≤ 1.5×" is the budget wasm ≤ 1.5 × native.
${sameSource === false ? '\n**Warning: the sources changed while this was measured (see [Machine and load](#machine-and-load)); the native and wasm columns may come from different code.**\n' : ''}
| operation | native median | wasm median | wasm/native | budget | met? | ≤ 1.5×? |
|---|---:|---:|---:|---|:-:|:-:|
${main.join('\n')}
${visit ? `| first visit of dist/ (${visit.encoding}; ${visit.profile}): the verdict | — | ${visit.verdict_s.toFixed(1)} s | — | ≤ 6 s | ${yes(visit.verdict_s <= 6)} | — |
${visit.ready_s != null ? `| … the figures (the first results drawn, after the shown model's basis) | — | ${visit.ready_s.toFixed(1)} s | — | — | — | — |\n` : ''}| … bytes transferred until the service worker has cached the build | — | ${(visit.bytes_first_visit / 1e6).toFixed(2)} MB | — | ≤ 0.8 MB | ${yes(visit.bytes_first_visit <= 0.8e6)} | — |` : ''}

1. Native counterpart: \`cached/field_grid_build_128_*\` + \`cached/field_evaluate_128_*\` (criterion times them
   separately). The wasm call \`solver.field(20, 0.03, "sigma_phiphi", 128, 128)\` on a fresh solver also
   computes the modal response at A = 20° and copies the arrays (x, y, values, u, v) into JS typed arrays.
2. wasm: first call minus a repeated call on the same solver (derived, median of the per-solver differences).
3. The page's own measurement \`window.vitreousTest.last.msWithDraw\`: its \`update()\` for an amplitude-level
   change (saccade, response and G(t) for the new amplitude, 81×81 field, eye section and uPlot charts),
   including the charts' drawing microtasks; the frame's paint/composite is not included.${breakdown ? '\n   Cumulative marks inside \`update()\` (medians, ms since its start: validate the inputs, compute = the solver\'s results in,\n   charts = the charts given their data, drawn = uPlot has drawn them, eye = the eye section shaded; the rest up to the total is\n   the share link and the colour bar): ' + breakdown + '.' : ''}
4. From \`performance.now()\` just before the \`input\` event to one animation frame after the page's update
   counter (\`window.vitreousTest.count\`) moved. The page runs the update in the next animation frame after the
   input event (the models on this thread: up to one frame interval of waiting, ≈ 16.7 ms at 60 Hz, plus one
   more frame), or at the input event itself when every shown model computes in a worker (App.schedule).
5. \`whatif_nu=0.45_*\` of tests/bench/wasm-bench.mjs: the default page (its path from the precomputed table), then
   \`window.vitreousTest.apply('nu=0.45')\`, polled every 25 ms in the page, from the apply to the sweep's first and
   last row on screen and to the card's "A_cr here" final (neither "computing…" nor "refining…"); medians of the
   runs. The sweep runs in min(\`navigator.hardwareConcurrency\`, what the memory share allows) workers, one basis
   each at a time (per run in "whatif" of the JSON file, with every row's arrival).
6. The same measure for a change of one slider step (+0.5°) after the page has been still (the harness waits
   ≥ 0.8 s): a worker computes the amplitudes one step either side of the one on screen 150 ms after an update
   (\`WorkerBackend.speculate\`), so the update finds them in and the redraw is the main thread's work alone.
   \`redraw_steps_computed_ahead\` in the JSON file counts the steps that found their answer computed ahead${wasm.redraw_steps_computed_ahead ? ' (' + Object.entries(wasm.redraw_steps_computed_ahead).map(([k, v]) => `${k} ${v}`).join(', ') + ')' : ''}.
   The jumps of the rows above find nothing computed ahead (the harness checks it).

## Cost growth

Modal basis, full model (\`basis_growth/full_<size>\`; size = v_n·v_j + u_n·u_j trial functions). "slope" is the
local exponent log(t₂/t₁)/log(size₂/size₁).

| basis size | native | slope | wasm | slope | wasm/native |
|---|---:|---:|---:|---:|---:|
${growthBasis.join('\n')}

Field evaluation from a cached grid, full model, quantity v (\`field_growth/evaluate_<n>\`; wasm: repeated
\`solver.field(20, t, "v", n, n)\` at changing t, which also computes the state at t and copies the arrays out).

| grid | native | native per node | wasm | wasm per node | wasm/native |
|---|---:|---:|---:|---:|---:|
${growthField.join('\n')}

Finite-element basis against the mesh size (\`fe_mesh/fe_<h>\`: model fe, shear-only S2, excited family, 12
modes; h = target edge length / R̄). "slope" is p in cost ∝ h^(−p) (2 would be linear in the number of
unknowns); memory is the page's peak wasm memory for that mesh: the linear memory of a fresh instance in
a fresh worker after one basis, its G(t) and a 128² field (the page's solver worker holds one basis at a
time; wasm memory never shrinks).

| h | native | slope | wasm | slope | wasm memory |
|---|---:|---:|---:|---:|---:|
${growthFe.join('\n')}

Budget: peak memory in the browser ≤ 200 MB (≈ 191 MiB). For scale, the benchmark's own instance, which
holds up to six finite-element solvers at once (the fresh solvers of the first-field rows), reached
${m.wasm_peak_memory_bytes ? (m.wasm_peak_memory_bytes / 2 ** 20).toFixed(0) + ' MiB' : '?'}.

## Machine and load

${machine.join('\n')}

## What bounds the missed budgets

${analysis}
`;
writeFileSync(DOC, doc);
console.error(`[bench] wrote ${DOC}`);
EOF
log "done in $((SECONDS - t0)) s"
