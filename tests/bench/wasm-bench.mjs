#!/usr/bin/env node
// In-browser benchmark of the WebAssembly solver (www/pkg/vitreous.js) and of the page's redraw,
// in Debian's headless Chromium through playwright-core (same launch as tests/e2e/helpers.js).
//
//   node tests/bench/wasm-bench.mjs [--url http://127.0.0.1:8000/] [--www www] [--reps 15]
//                                   [--out target/bench/wasm.json] [--skip-page] [--skip-api] [--quick]
//                                   [--redraw-models physical,fe,constrained,full] [--whatifs nu=0.45] [--whatif-reps 2]
//
// Without --url (or BENCH_URL) it serves --www (default www/) itself on a free loopback port.
// Everything is timed inside the page with performance.now(); each operation is repeated and the
// median is reported (warm-up calls first, not counted). Prints the JSON to stdout and writes it
// to --out. Progress goes to stderr.
//
// Operations (names of the keys in "median_ms"; the native counterparts are in benches/solver.rs):
//   basis_<model>                    new Solver({...defaultInputs(), model})            (basis/<model>)
//   energy_release_<model>           solver.energyRelease(20) on a cached solver        (cached/energy_release_<model>)
//   traction_121x134_<model>         solver.traction(A, 121, 134) on a cached solver, the page's profile
//                                    (cached/traction_121x134_<model>); A is 20° and 20.5° in turn in these
//                                    rows, so the solver's last response is never what is timed
//   field_first_128_<model>          first solver.field(20, 0.03, "sigma_phiphi", 128, 128) on a fresh
//                                    solver: grid build + response + evaluation
//   field_repeat_128_<model>         the same call again at another time (the solver keeps the grid)
//   field_grid_build_128_<model>     field_first − field_repeat (derived, per-rep medians of the difference)
//   threshold_path_<model>           30 × thresholdRow(inputs, δ, [10,15,…,50]), δ = 0.036 … 0.436
//   basis_growth_full_<size>         new Solver, model "full", basis {v_n,v_j,u_n,u_j}, size = v_n·v_j + u_n·u_j
//   field_growth_evaluate_<n>        repeated solver.field(20, t, "v", n, n), full model (cached grid)
//   redraw_amplitude_<model>         (models of --redraw-models: by default the physical configuration, the page's own, fe and the seed's two)
//                                    the real page (index.html?model=<model>&n=5): amplitude slider
//                                    'input' event → the page's update() done incl. chart drawing
//                                    (window.vitreousTest.last.msWithDraw, the page's own measurement; www/README.md)
//   redraw_sync_<model>              … its synchronous part only (window.vitreousTest.last.ms); the cumulative
//                                    marks inside update() go to "redraw_breakdown_ms" in the JSON file
//   redraw_input_to_update_<model>   performance.now() before dispatching 'input' → first animation
//                                    frame callback after window.vitreousTest.count increments
//                                    (includes waiting for the frame the page schedules the update in)
//   redraw_input_to_frame_<model>    … → one more animation frame (the redrawn frame has been produced)
//                                    (these four: jumps of about 10°, which nothing has computed ahead)
//   redraw_step_<model>              the same for one slider step (+0.5°, an arrow key) after a still moment,
//   redraw_step_input_to_frame_<model>  which the shown workers computed ahead (WorkerBackend.speculate; only
//                                    for models in workers: "redraw_steps_computed_ahead" counts the hits)
//   page_basis_delta_physical        the default page (the physical configuration): apply('delta=…') → update()'s
//                                    "solver" mark (its new basis built, in two workers, one symmetry family each)
//   whatif_<query>_…                 (queries of --whatifs, each a share-link query that changes the converged
//                                    models' basis; --whatifs= skips them) the real default page (physical shown,
//                                    its 30-δ path from the precomputed table), then window.vitreousTest.apply(query),
//                                    polled every 25 ms in the page, from the apply to:
//     …_drawn                        the shown model's result for the new inputs drawn (its basis built)
//     …_first_row / …_last_row       the sweep's first and last row on screen (a live sweep: no table matches)
//     …_acr_first_<row>              the card's "A_cr here" of each converged row first shows a number
//                                    (an estimate from the nearest computed rows, or final)
//     …_acr_final_<row>              … is final (neither "computing…" nor "refining…")
//     …_row_ms                       the sweep worker's time per row (one basis and its G max row), all rows
//                                    (<row>: the card row's label less "Finite elements": physical_configuration,
//                                    converged (fe), u_0 (fe-vonly))
//                                    "whatif" in the JSON file: per run, the workers used and every row's arrival
//   sweep_row_memory_<model>_<δ>     (with the what-ifs) a sweep worker's wasm memory (bytes, in "growth") after one
//                                    thresholdRow at the ends and the middle of the model's δ range, fe and physical:
//                                    what each parallel worker adds to the page (the page caps their number by it)
import { chromium } from 'playwright-core';
import { createServer } from 'node:http';
import { mkdtempSync, mkdirSync, readFileSync, rmSync, statSync, writeFileSync, existsSync } from 'node:fs';
import { execSync } from 'node:child_process';
import { tmpdir, loadavg, cpus } from 'node:os';
import path from 'node:path';

// ------------------------------------------------------------------ options
const argv = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = argv.indexOf('--' + name);
  if (i >= 0 && i + 1 < argv.length) return argv[i + 1];
  const eq = argv.find(a => a.startsWith('--' + name + '='));
  return eq ? eq.slice(name.length + 3) : dflt;
};
const flag = name => argv.includes('--' + name);
if (flag('help')) {
  const lines = readFileSync(new URL(import.meta.url), 'utf8').split('\n').slice(1);
  console.error(lines.slice(0, lines.findIndex(l => !l.startsWith('//'))).map(l => l.slice(3)).join('\n'));
  process.exit(0);
}
const QUICK = flag('quick');
const REPS = Math.max(3, Number(opt('reps', QUICK ? 5 : 15)));
const SLOW_REPS = Math.max(3, Math.min(REPS, Number(opt('slow-reps', QUICK ? 3 : 5))));
const WWW = path.resolve(opt('www', 'www'));
const OUT = path.resolve(opt('out', 'target/bench/wasm.json'));
const SKIP_PAGE = flag('skip-page');
const SKIP_API = flag('skip-api');
const REDRAW_MODELS = opt('redraw-models', 'physical,fe,constrained,full').split(',').filter(Boolean);
const WHATIFS = opt('whatifs', 'nu=0.45').split(',').filter(Boolean);
const WHATIF_REPS = Math.max(1, Number(opt('whatif-reps', QUICK ? 1 : 2)));
let BASE = opt('url', process.env.BENCH_URL || '');
const log = (...a) => console.error('[wasm-bench]', ...a);

// ------------------------------------------------------------------ static server (when no URL given)
const MIME = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.wasm': 'application/wasm', '.svg': 'image/svg+xml',
  '.png': 'image/png', '.ico': 'image/x-icon', '.txt': 'text/plain; charset=utf-8', '.ts': 'text/plain; charset=utf-8',
};
function serve(root) {
  const server = createServer((req, res) => {
    let p = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    if (p.endsWith('/')) p += 'index.html';
    const file = path.join(root, path.normalize(p).replace(/^(\.\.[/\\])+/, ''));
    if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile()) { res.writeHead(404); res.end('not found'); return; }
    res.writeHead(200, { 'content-type': MIME[path.extname(file)] || 'application/octet-stream', 'cache-control': 'no-store' });
    res.end(readFileSync(file));
  });
  return new Promise(resolve => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// ------------------------------------------------------------------ helpers
const median = xs => { const s = [...xs].sort((a, b) => a - b); const n = s.length; return n ? (n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2) : NaN; };
const sh = cmd => { try { return execSync(cmd, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim(); } catch { return null; } };
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--no-first-run', '--disable-sync'];

/** A new page that collects its exceptions and console errors into `problems`. */
async function watchedPage(context) {
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', e => problems.push('pageerror: ' + e.message));
  page.on('console', m => { if (m.type() === 'error') problems.push('console.error: ' + m.text()); });
  return { page, problems };
}

// The in-page benchmark of the wasm API (runs on a blank page at BASE, so ./pkg/ resolves).
async function benchApi(page, { reps, slowReps }) {
  return page.evaluate(async ({ reps, slowReps }) => {
    const v = await import(new URL('./pkg/vitreous.js', location.href).href);
    const tInit = performance.now();
    const wasmMemory = (await v.default()).memory;
    const initMs = performance.now() - tInit;
    const samples = {};
    const batches = {};
    const med = xs => { const s = [...xs].sort((a, b) => a - b); const n = s.length; return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2; };
    // time fn() n times after `warm` untimed calls; setup()/teardown() run outside the timed part.
    // batch: 'auto' times calls shorter than 2 ms in batches (≥ ~4 ms per sample) and divides, so
    // the timer's resolution does not matter; a number fixes the batch size.
    const time = (name, n, fn, { warm = 2, setup = () => undefined, teardown = () => {}, batch = 1 } = {}) => {
      for (let i = 0; i < warm; i++) { const c = setup(i); teardown(fn(c, i), c); }
      let b = typeof batch === 'number' ? batch : 1;
      if (batch === 'auto') {
        const c = setup(-1); const t0 = performance.now(); const r = fn(c, -1); const dt = performance.now() - t0; teardown(r, c);
        b = dt < 2 ? Math.min(500, Math.ceil(4 / Math.max(dt, 0.01))) : 1;
      }
      const xs = [];
      for (let i = 0; i < n; i++) {
        const cs = Array.from({ length: b }, (_, j) => setup(i * b + j));
        const rs = new Array(b);
        const t0 = performance.now();
        for (let j = 0; j < b; j++) rs[j] = fn(cs[j], i * b + j);
        xs.push((performance.now() - t0) / b);
        for (let j = 0; j < b; j++) teardown(rs[j], cs[j]);
      }
      samples[name] = xs;
      if (b > 1) batches[name] = b;
      return med(xs);
    };
    // A model's inputs as the page runs them (www/js/catalog.js): the domain release rate for the
    // converged models.
    const CONVERGED = new Set(v.catalog().models.filter(m => m.converged).map(m => m.name));
    const inputsFor = (model, extra = {}) => ({ ...v.defaultInputs(), model, ...(CONVERGED.has(model) ? { release_rate: 'domain' } : {}), ...extra });
    const free = s => { try { s.free(); } catch { /* already freed */ } };
    // Every model of the catalog; the slow ones (FE: the basis takes 0.2–0.8 s) get fewer repetitions
    // and no live threshold path (the page ships their tables, scripts/converged_tables.py).
    const SLOW = new Set(v.catalog().models.filter(m => m.slow).map(m => m.name));
    const MODELS = v.catalog().models.map(m => m.name);
    const memoryBytes = () => wasmMemory.buffer.byteLength;
    // 20° and 20.5° in turn: every call a new amplitude (the solver keeps its last response)
    let turn = false;
    const amplitude = () => { turn = !turn; return turn ? 20.5 : 20; };

    // Warm-up round: V8 runs wasm first in its baseline compiler (Liftoff) and tiers hot functions
    // up to TurboFan in the background. Exercise every operation until the timings settle, so the
    // medians are the steady state a page reaches after a few interactions, whichever model is first.
    for (let round = 0; round < 3; round++) {
      for (const m of MODELS.filter(m => !SLOW.has(m))) {
        const inp = inputsFor(m);
        const t0 = performance.now();
        while (performance.now() - t0 < 400) {
          const s = new v.Solver(inp);
          s.energyRelease(20);
          s.field(20, 0.03, 'sigma_phiphi', 128, 128);
          s.field(20, 0.04, 'v', 64, 64);
          v.thresholdRow(inp, 0.236, [10, 30, 50]);
          free(s);
        }
      }
      await new Promise(resolve => setTimeout(resolve, 200)); // let background compilation finish
    }

    for (const m of MODELS) {
      const inp = inputsFor(m);
      const slow = SLOW.has(m);
      time(`basis_${m}`, slow ? slowReps : reps, () => new v.Solver(inp), { warm: slow ? 1 : 2, teardown: free, batch: 'auto' });

      const s = new v.Solver(inp);
      time(`energy_release_${m}`, Math.max(reps, 25), () => s.energyRelease(amplitude()), { warm: 3, batch: 'auto' });
      time(`traction_121x134_${m}`, Math.max(reps, 25), () => s.traction(amplitude(), 121, 134), { warm: 3, batch: 'auto' });

      // first field call on a fresh solver (grid build + evaluation), then repeats at other times
      const fresh = [];
      time(`field_first_128_${m}`, slow ? slowReps : reps, c => c.field(20, 0.03, 'sigma_phiphi', 128, 128),
        { warm: 1, setup: () => { const f = new v.Solver(inp); fresh.push(f); return f; } });
      let k = 0;
      time(`field_repeat_128_${m}`, reps, () => s.field(20, 0.04 + 0.001 * (k++ % 50), 'sigma_phiphi', 128, 128),
        { warm: 2, batch: 'auto', setup: () => { if (k === 0) s.field(20, 0.03, 'sigma_phiphi', 128, 128); } });
      // derived: grid build ≈ first − repeat, on the same fresh solvers (each: first, then a repeat)
      const build = [];
      for (const f of fresh.slice(-(slow ? slowReps : reps))) {
        const t0 = performance.now(); f.field(20, 0.035, 'sigma_phiphi', 128, 128); const rep = performance.now() - t0;
        build.push(rep);
      }
      const firsts = samples[`field_first_128_${m}`];
      samples[`field_grid_build_128_${m}`] = firsts.map((x, i) => x - build[i]);
      fresh.forEach(free);
      free(s);

      // threshold path: 30 detachment sizes × 9 amplitudes, on this (main) thread
      if (slow) continue;
      const amps = Float64Array.from({ length: 9 }, (_, i) => 10 + 5 * i);
      const ds = Array.from({ length: 30 }, (_, i) => 0.036 + 0.4 * i / 29);
      time(`threshold_path_${m}`, slowReps, () => { let n = 0; for (const d of ds) { v.thresholdRow(inp, d, amps); n++; } return n; }, { warm: 1 });
    }

    // cost growth: basis size (full model) and field grid size (full model, evaluation only)
    const growth = { basis: [], field: [] };
    for (const [v_n, v_j, u_n, u_j] of [[4, 2, 4, 3], [6, 3, 6, 4], [8, 4, 8, 6], [10, 5, 10, 8]]) {
      const size = v_n * v_j + u_n * u_j;
      const inp = inputsFor('full', { basis: { v_n, v_j, u_n, u_j } });
      try {
        time(`basis_growth_full_${size}`, size > 60 ? slowReps : reps, () => new v.Solver(inp), { warm: 1, teardown: free, batch: 'auto' });
        growth.basis.push({ size, basis: { v_n, v_j, u_n, u_j } });
      } catch (e) { growth.basis.push({ size, error: e.message }); }
    }
    {
      const s = new v.Solver(inputsFor('full'));
      for (const n of [32, 64, 128, 256]) {
        let k = 0;
        s.field(20, 0.3, 'v', n, n); // builds and caches the grid for this size
        time(`field_growth_evaluate_${n}`, n >= 256 ? Math.max(slowReps, 7) : reps, () => s.field(20, 0.1 + 0.001 * (k++ % 100), 'v', n, n), { warm: 2, batch: 'auto' });
        growth.field.push({ n });
      }
      free(s);
    }
    // The page's peak memory for one mesh: its solver worker holds one basis at a time, and wasm
    // memory only grows, so a fresh instance in a fresh worker, asked what the page asks of a
    // basis (build, G(t), a 128² field), ends at that session's peak.
    const pkgUrl = new URL('./pkg/vitreous.js', location.href).href;
    const workerSource = `import init, * as v from ${JSON.stringify(pkgUrl)};
      self.onmessage = async e => {
        try {
          const memory = (await init()).memory;
          const s = new v.Solver(e.data);
          s.energyRelease(20);
          s.field(20, 0.03, 'sigma_phiphi', 128, 128);
          self.postMessage({ bytes: memory.buffer.byteLength });
        } catch (err) { self.postMessage({ error: String(err && err.message ? err.message : err) }); }
      };`;
    const workerUrl = URL.createObjectURL(new Blob([workerSource], { type: 'text/javascript' }));
    const sessionMemory = inputs => new Promise(resolve => {
      const w = new Worker(workerUrl, { type: 'module' });
      w.onmessage = e => { w.terminate(); resolve(e.data); };
      w.onerror = e => { w.terminate(); resolve({ error: e.message || 'worker failed' }); };
      w.postMessage(inputs);
    });
    // The physical readings beside the default fe: C4 free, the liquid S2, G(t) under the standard linear solid.
    for (const [name, extra] of [['c4_free', { interface_radial: 'free' }], ['incompressible', { detached_law: 'incompressible' }]]) {
      time(`basis_fe_${name}`, slowReps, () => new v.Solver(inputsFor('fe', extra)), { warm: 1, teardown: free });
    }
    // the physical configuration, through the solver's own configure (the page's path)
    const physical = v.configure(inputsFor('fe', {}), 'physical');
    time('basis_physical', slowReps, () => new v.Solver(physical), { warm: 1, teardown: free });
    const sls = new v.Solver(inputsFor('fe', { damping_law: 'sls' }));
    time('energy_release_fe_sls', Math.max(reps, 25), () => sls.energyRelease(amplitude()), { warm: 3, batch: 'auto' });
    free(sls);
    // G(t) of the physical configuration: the liquid's own viscosity couples its modes
    const coupled = new v.Solver(physical);
    time('energy_release_physical', Math.max(reps, 25), () => coupled.energyRelease(amplitude()), { warm: 3, batch: 'auto' });
    // what the page's solver worker computes for an amplitude change (js/solver-worker.js)
    time('amplitude_change_physical', Math.max(reps, 25), () => { const A = amplitude(); return [coupled.saccade(A), coupled.response(A), coupled.energyRelease(A), coupled.traction(A, 121, 134)]; }, { warm: 3, batch: 'auto' });
    free(coupled);
    // FE cost and memory against the mesh size.
    growth.fe_mesh = [];
    for (const h of [0.12, 0.09, 0.06, 0.045, 0.03]) {
      const inp = inputsFor('fe', { mesh_size: h });
      try {
        time(`fe_mesh_${h}`, h < 0.05 ? Math.min(slowReps, 3) : slowReps, () => new v.Solver(inp), { warm: 0, teardown: free });
        const session = await sessionMemory(inp);
        growth.fe_mesh.push({ h, memory_bytes: session.bytes ?? null, memory_error: session.error });
      } catch (e) { growth.fe_mesh.push({ h, error: e.message }); }
    }
    const round = x => Math.round(x * 1e4) / 1e4;
    for (const k of Object.keys(samples)) samples[k] = samples[k].map(round);
    const median_ms = Object.fromEntries(Object.entries(samples).map(([k, xs]) => [k, round(med(xs))]));
    return { initMs, peakMemoryBytes: memoryBytes(), median_ms, samples_ms: samples, batches, crossOriginIsolated: self.crossOriginIsolated, growth, userAgent: navigator.userAgent, hardwareConcurrency: navigator.hardwareConcurrency };
  }, { reps, slowReps });
}

// The real page: amplitude slider → redraw.
async function benchRedraw(context, model, reps) {
  const { page, problems } = await watchedPage(context);
  await page.goto(BASE + `index.html?model=${model}&n=5&sw=0`);
  await page.waitForFunction(() => window.vitreousTest && window.vitreousTest.ready === true, null, { timeout: 120000 });
  // a quiet page: the (small) threshold sweep worker done, and the progression worker idle
  await page.waitForFunction(() => document.body.dataset.sweep === 'done', null, { timeout: 300000 }).catch(() => log(`redraw ${model}: sweep not done, measuring anyway`));
  const quiet = async () => {
    await page.waitForTimeout(600); // the page starts its progression worker 400 ms after an update
    await page.waitForFunction(() => !/Predicting/.test((document.getElementById('progression-text') || {}).textContent || ''), null, { timeout: 60000 }).catch(() => {});
    await page.waitForTimeout(200);
  };
  await quiet();
  const solvers0 = await page.evaluate(() => window.vitreousTest.stats.solversCreated);
  /** One amplitude change: input/change events on the slider, as a drag or an arrow key gives. */
  const change = A => page.evaluate(A => new Promise((resolve, reject) => {
    const hook = window.vitreousTest;
    const n = hook.count, hits = hook.stats.speculationHits;
    const el = document.getElementById('amp-range');
    const t0 = performance.now();
    el.value = String(A);
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
    const deadline = t0 + 30000;
    const poll = () => {
      if (hook.count > n) {
        const tUpdate = performance.now();
        requestAnimationFrame(() => {
          const tFrame = performance.now();
          const last = hook.last;
          resolve({ work: last.msWithDraw ?? last.ms, sync: last.ms, level: last.level, marks: last.marks || {}, toUpdate: tUpdate - t0, toFrame: tFrame - t0, ahead: hook.stats.speculationHits > hits });
        });
      } else if (performance.now() > deadline) reject(new Error('no update within 30 s'));
      else requestAnimationFrame(poll);
    };
    requestAnimationFrame(poll);
  }), A);
  // (1) jumps of about 10° (a click on the slider's track, a typed value): nothing computed ahead
  const xs = { work: [], sync: [], toUpdate: [], toFrame: [], level: [] };
  const marks = [];
  const amps = [];
  for (let i = 0; i < reps + 1; i++) amps.push(i % 2 ? 30 + 0.5 * i : 20 + 0.5 * i); // every value different
  let aheadInJumps = 0;
  for (let i = 0; i < amps.length; i++) {
    const r = await change(amps[i]);
    if (i > 0) { for (const k of Object.keys(xs)) xs[k].push(r[k]); marks.push(r.marks); aheadInJumps += r.ahead ? 1 : 0; } // the first one is a warm-up
    await quiet();
  }
  if (aheadInJumps) log(`redraw ${model}: ${aheadInJumps} jump(s) found their amplitude computed ahead (expected none)`);
  // (2) one slider step (0.5°, an arrow key) after a still moment: the shown workers computed it ahead
  const steps = { work: [], toFrame: [], ahead: [] };
  let A = amps[amps.length - 1];
  for (let i = 0; i < reps; i++) {
    A += 0.5;
    const r = await change(A);
    for (const k of Object.keys(steps)) steps[k].push(r[k]);
    await quiet();
  }
  const solvers1 = await page.evaluate(() => window.vitreousTest.stats.solversCreated);
  await page.close();
  if (solvers1 !== solvers0) log(`redraw ${model}: ${solvers1 - solvers0} new Solver(s) during amplitude changes (expected none)`);
  if (xs.level.some(l => l !== xs.level[0])) log(`redraw ${model}: mixed update levels ${xs.level}`);
  if (problems.length) log(`redraw ${model}: page problems: ${problems.join(' | ')}`);
  const r4 = x => Math.round(x * 1e4) / 1e4;
  for (const k of Object.keys(xs)) if (k !== 'level') xs[k] = xs[k].map(r4);
  for (const k of ['work', 'toFrame']) steps[k] = steps[k].map(r4);
  const aheadSteps = steps.ahead.filter(Boolean).length;
  const workerModel = aheadSteps > 0;
  return {
    median_ms: {
      ...(workerModel ? { [`redraw_step_${model}`]: median(steps.work), [`redraw_step_input_to_frame_${model}`]: median(steps.toFrame) } : {}),
      [`redraw_amplitude_${model}`]: median(xs.work),
      [`redraw_sync_${model}`]: median(xs.sync),
      [`redraw_input_to_update_${model}`]: median(xs.toUpdate),
      [`redraw_input_to_frame_${model}`]: median(xs.toFrame),
    },
    samples_ms: {
      ...(workerModel ? { [`redraw_step_${model}`]: steps.work, [`redraw_step_input_to_frame_${model}`]: steps.toFrame } : {}),
      [`redraw_amplitude_${model}`]: xs.work, [`redraw_sync_${model}`]: xs.sync,
      [`redraw_input_to_update_${model}`]: xs.toUpdate, [`redraw_input_to_frame_${model}`]: xs.toFrame,
    },
    // the page's cumulative marks inside update() (ms since its start), medians
    stepsComputedAhead: `${aheadSteps} of ${steps.ahead.length}`,
    breakdown: Object.fromEntries([...new Set(marks.flatMap(Object.keys))].map(k => [k, r4(median(marks.map(m => m[k]).filter(Number.isFinite)))])),
    problems,
  };
}

// The real page, its own model (the physical configuration): a change of δ → its new basis in
// the worker(s), update() up to the "solver" mark (the basis built and adopted).
async function benchBasisChange(context, reps) {
  const { page, problems } = await watchedPage(context);
  await page.goto(BASE + 'index.html?n=5&sw=0');
  await page.waitForFunction(() => window.vitreousTest && window.vitreousTest.ready === true, null, { timeout: 120000 });
  await page.waitForTimeout(3000);
  const xs = [];
  const handed0 = await page.evaluate(() => window.vitreousTest.stats.familiesHandedOver);
  for (let i = 0; i < reps; i++) {
    const d = [0.2, 0.3, 0.25, 0.35][i % 4] + 0.01 * Math.floor(i / 4); // every value different
    xs.push(await page.evaluate(d => new Promise(resolve => {
      const h = window.vitreousTest, n = h.count;
      h.apply('n=5&delta=' + d);
      const poll = () => (h.count > n && h.last.level === 3 ? resolve(h.last.marks.solver) : setTimeout(poll, 5));
      poll();
    }), d));
    await page.waitForTimeout(2500); // the card's other models and the sweep's first rows
  }
  const handed = await page.evaluate(() => window.vitreousTest.stats.familiesHandedOver) - handed0;
  await page.close();
  if (problems.length) log(`basis change: page problems: ${problems.join(' | ')}`);
  log(`  δ changes: ${handed} of ${reps} bases took their second family from another worker`);
  return { median_ms: { page_basis_delta_physical: median(xs) }, samples_ms: { page_basis_delta_physical: xs }, handed, problems };
}

// The real page: a basis-changing what-if → the converged threshold path and "A_cr here".
async function benchWhatIf(context, query) {
  const { page, problems } = await watchedPage(context);
  await page.goto(BASE + 'index.html?sw=0');
  await page.waitForFunction(() => window.vitreousTest && window.vitreousTest.ready === true, null, { timeout: 120000 });
  // a quiet page: the default path from its table, every card row's A_cr here in, the progression done
  await page.waitForFunction(() => window.vitreousTest.sweep.state === 'done'
    && !/computing|refining/.test(document.getElementById('summary').textContent)
    && !/Predicting/.test(document.getElementById('progression-text').textContent), null, { timeout: 300000 })
    .catch(() => log(`what-if ${query}: the default page not quiet, measuring anyway`));
  const r = await page.evaluate(q => new Promise(resolve => {
    const hook = window.vitreousTest, card = document.getElementById('summary');
    const started = hook.stats.sweepsStarted, old = JSON.stringify(hook.inputs());
    const out = { drawn: null, firstRow: null, lastRow: null, acrFirst: {}, acrFinal: {}, texts: {}, sweep: null, timedOut: false };
    const t0 = performance.now();
    hook.apply(q);
    const iv = setInterval(() => {
      const t = performance.now() - t0, sw = hook.sweep, now = JSON.stringify(hook.inputs());
      const live = hook.stats.sweepsStarted > started;
      if (out.drawn === null && now !== old) out.drawn = t;
      if (live && out.firstRow === null && sw.done > 0) out.firstRow = t;
      if (live && out.lastRow === null && sw.state === 'done') { out.lastRow = t; out.sweep = sw; }
      if (now !== old && card.dataset.inputs === now) {
        for (const s of card.querySelectorAll('section.answer')) {
          const h = s.querySelector('h3');
          if (!h || !/converged/.test(h.textContent)) continue;
          const name = h.textContent.replace(/\s*converged\s*$/, '').trim();
          const dd = [...s.querySelectorAll('dt')].find(dt => /A_cr/.test(dt.textContent))?.nextElementSibling;
          const text = dd ? dd.textContent : 'computing…';
          if (!(name in out.acrFirst)) out.acrFirst[name] = null;
          if (out.acrFirst[name] === null && /°/.test(text)) out.acrFirst[name] = t;
          if (!(name in out.acrFinal) || (out.acrFinal[name] === null && !/computing|refining/.test(text))) { out.acrFinal[name] = /computing|refining/.test(text) ? null : t; out.texts[name] = text; }
        }
      }
      const finals = Object.values(out.acrFinal);
      if ((out.lastRow !== null && finals.length && finals.every(x => x !== null)) || t > 180000) { out.timedOut = t > 180000; clearInterval(iv); resolve(out); }
    }, 25);
  }), query);
  await page.close();
  if (r.timedOut) log(`what-if ${query}: not finished within 180 s`);
  if (problems.length) log(`what-if ${query}: page problems: ${problems.join(' | ')}`);
  return { ...r, problems };
}

// A sweep worker's wasm memory after one row (fresh instance in a fresh worker: the linear memory
// never shrinks, so that is what it holds while the sweep runs).
async function benchSweepMemory(page) {
  return page.evaluate(async () => {
    const v = await import(new URL('./pkg/vitreous.js', location.href).href);
    await v.default();
    const pkgUrl = new URL('./pkg/vitreous.js', location.href).href;
    const source = `import init, * as v from ${JSON.stringify(pkgUrl)};
      self.onmessage = async e => {
        try {
          const memory = (await init()).memory;
          v.thresholdRow(e.data.inputs, e.data.detachment, [10, 15, 20, 25, 30, 35, 40, 45, 50]);
          self.postMessage({ bytes: memory.buffer.byteLength });
        } catch (err) { self.postMessage({ error: String(err && err.message ? err.message : err) }); }
      };`;
    const url = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
    const fe = { ...v.defaultInputs(), model: 'fe', release_rate: 'domain' };
    const out = [];
    for (const [model, inputs] of [['fe', fe], ['physical', v.configure(fe, 'physical')]]) {
      const range = v.detachmentRange(inputs);
      for (const detachment of [range.min, (range.min + range.max) / 2, range.max].map(d => Math.round(d * 1e6) / 1e6)) {
        const r = await new Promise(resolve => {
          const w = new Worker(url, { type: 'module' });
          w.onmessage = e => { w.terminate(); resolve(e.data); };
          w.onerror = e => { w.terminate(); resolve({ error: e.message || 'worker failed' }); };
          w.postMessage({ inputs, detachment: Math.min(range.max, Math.max(range.min, detachment)) });
        });
        out.push({ model, detachment, memory_bytes: r.bytes ?? null, error: r.error });
      }
    }
    return out;
  });
}

// ------------------------------------------------------------------ main
let server = null;
if (!BASE) {
  if (!existsSync(path.join(WWW, 'pkg/vitreous.js')) || !existsSync(path.join(WWW, 'pkg/vitreous_bg.wasm'))) {
    console.error(`[wasm-bench] ${WWW}/pkg/vitreous.js is missing: run scripts/build-wasm.sh first`);
    process.exit(1);
  }
  server = await serve(WWW);
  BASE = `http://127.0.0.1:${server.address().port}/`;
}
if (!BASE.endsWith('/')) BASE += '/';
log(`base ${BASE}; reps ${REPS} (slow operations ${SLOW_REPS})`);

const load0 = loadavg();
const t0 = Date.now();
const dir = mkdtempSync(path.join(tmpdir(), 'vitreous-bench-'));
let context;
let result;
try {
  context = await chromium.launchPersistentContext(dir, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ARGS,
    viewport: { width: 1400, height: 1000 },
    deviceScaleFactor: 1,
  });
  // a blank page at the served origin (so './pkg/vitreous.js' resolves), without touching www/
  const blank = BASE + '__wasm_bench_blank__.html';
  await context.route(blank, route => route.fulfill({
    status: 200, contentType: 'text/html; charset=utf-8',
    // cross-origin isolated: performance.now() at its fine resolution (same-origin subresources only)
    headers: { 'cross-origin-opener-policy': 'same-origin', 'cross-origin-embedder-policy': 'require-corp' },
    body: '<!doctype html><meta charset="utf-8"><title>vitreous wasm bench</title><body></body>' }));
  const { page, problems } = await watchedPage(context);
  await page.goto(blank);
  if (!SKIP_API) log('API benchmarks (blank page, main thread)…');
  const api = SKIP_API
    ? await page.evaluate(() => ({ median_ms: {}, samples_ms: {}, batches: {}, growth: {}, crossOriginIsolated: self.crossOriginIsolated, userAgent: navigator.userAgent, hardwareConcurrency: navigator.hardwareConcurrency }))
    : await benchApi(page, { reps: REPS, slowReps: SLOW_REPS });
  await page.close();
  log(`API done in ${((Date.now() - t0) / 1000).toFixed(0)} s`);

  const median_ms = { ...api.median_ms };
  const samples_ms = { ...api.samples_ms };
  const pageProblems = [...problems];
  const redrawBreakdown = {};
  const stepsAhead = {};
  if (!SKIP_PAGE) {
    for (const model of REDRAW_MODELS) {
      log(`page redraw after an amplitude change (model ${model})…`);
      const r = await benchRedraw(context, model, Math.max(3, Math.min(REPS, 9)));
      Object.assign(median_ms, r.median_ms);
      Object.assign(samples_ms, r.samples_ms);
      redrawBreakdown[model] = r.breakdown;
      stepsAhead[model] = r.stepsComputedAhead;
      log(`  ${model}: one-step changes found computed ahead: ${r.stepsComputedAhead}`);
      pageProblems.push(...r.problems);
    }
  }
  if (!SKIP_PAGE) {
    log('the page\'s basis after a change of δ (the physical configuration)…');
    const r = await benchBasisChange(context, Math.max(4, Math.min(REPS, 8)));
    Object.assign(median_ms, r.median_ms);
    Object.assign(samples_ms, r.samples_ms);
    pageProblems.push(...r.problems);
  }
  const whatif = {};
  if (!SKIP_PAGE && WHATIFS.length) {
    log('a sweep worker\'s memory after one row (fe, physical)…');
    const blankPage = await context.newPage();
    await blankPage.goto(blank);
    api.growth.sweep_row_memory = await benchSweepMemory(blankPage);
    await blankPage.close();
  }
  for (const q of SKIP_PAGE ? [] : WHATIFS) {
    const runs = [];
    for (let i = 0; i < WHATIF_REPS; i++) {
      log(`converged threshold path after the what-if ${q} (run ${i + 1} of ${WHATIF_REPS})…`);
      runs.push(await benchWhatIf(context, q));
    }
    const key = 'whatif_' + q.replace(/[^A-Za-z0-9.]+/g, '_');
    const put = (name, xs) => { const v = xs.filter(Number.isFinite); samples_ms[`${key}_${name}`] = v; median_ms[`${key}_${name}`] = median(v); };
    put('drawn', runs.map(r => r.drawn));
    put('first_row', runs.map(r => r.firstRow));
    put('last_row', runs.map(r => r.lastRow));
    for (const name of Object.keys(runs[0].acrFinal)) {
      // the row's label less the family's name: physical_configuration, converged (fe), u_0 (fe-vonly)
      const model = name.toLowerCase().replace(/^finite elements/, '').replace(/[^a-z0-9]+/g, '_').replace(/^_|_$/g, '');
      put(`acr_first_${model}`, runs.map(r => r.acrFirst[name]));
      put(`acr_final_${model}`, runs.map(r => r.acrFinal[name]));
    }
    put('row_ms', runs.flatMap(r => (r.sweep ? r.sweep.landed.map(l => l.ms) : [])));
    whatif[q] = runs.map(r => ({ workers: r.sweep && r.sweep.workers, rows: r.sweep && r.sweep.total, sweep_ms: r.sweep && r.sweep.ms, drawn_ms: r.drawn, first_row_ms: r.firstRow, last_row_ms: r.lastRow, acr_first_ms: r.acrFirst, acr_final_ms: r.acrFinal, acr_texts: r.texts, landed: r.sweep && r.sweep.landed }));
    pageProblems.push(...runs.flatMap(r => r.problems));
  }
  const wasmFile = path.join(WWW, 'pkg/vitreous_bg.wasm');
  result = {
    meta: {
      date: new Date().toISOString(),
      git: sh('git rev-parse --short HEAD') + (sh('git status --porcelain -- src Cargo.toml') ? ' (+ uncommitted changes in src/ or Cargo.toml)' : ''),
      browser: context.browser() ? context.browser().version() : sh('/usr/bin/chromium --version 2>/dev/null'),
      userAgent: api.userAgent,
      hardwareConcurrency: api.hardwareConcurrency,
      cpu: cpus()[0] ? cpus()[0].model : null,
      cores: cpus().length,
      loadavg_before: load0.map(x => +x.toFixed(2)),
      loadavg_after: loadavg().map(x => +x.toFixed(2)),
      uptime: sh('uptime'),
      wasm_bytes: existsSync(wasmFile) ? statSync(wasmFile).size : null,
      wasm_init_ms: api.initMs,
      wasm_peak_memory_bytes: api.peakMemoryBytes,
      cross_origin_isolated: api.crossOriginIsolated,
      batches: api.batches,
      reps: REPS, slow_reps: SLOW_REPS,
      wall_s: (Date.now() - t0) / 1000,
      problems: pageProblems,
      notes: [
        'All timings inside Chromium with performance.now() (its resolution is 0.1 ms or coarser in a non-isolated page); medians of the samples.',
        'field_grid_build_128_* = first field call on a fresh solver minus a repeat on that solver (derived).',
        'redraw_amplitude_* is the page\'s own window.vitreousTest.last.msWithDraw (update() incl. uPlot drawing); redraw_input_to_* include waiting for the animation frame in which the page runs the update.',
      ],
    },
    median_ms,
    samples_ms,
    growth: api.growth,
    redraw_breakdown_ms: redrawBreakdown,
    redraw_steps_computed_ahead: stepsAhead,
    whatif,
  };
} finally {
  if (context) await context.close().catch(() => {});
  rmSync(dir, { recursive: true, force: true });
  if (server) server.close();
}
mkdirSync(path.dirname(OUT), { recursive: true });
writeFileSync(OUT, JSON.stringify(result, null, 2) + '\n');
log(`wrote ${path.relative(process.cwd(), OUT)} (${result.meta.wall_s.toFixed(0)} s)`);
process.stdout.write(JSON.stringify(result.median_ms, null, 2) + '\n');
