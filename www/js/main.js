// The page: inputs ↔ URL, one cached Solver per (inputs without amplitude), charts and the
// eye section, sweeps in a module worker. Talks to the solver only through docs/API.md.
import { LineChart, PALETTE, DASHES, theme, fmt, siPrefix, vline, marker, arrow } from './charts.js';
import { EyeView, exportEyeViews } from './eye-view.js';
import { mapKindFor, MAPS } from './colormap.js';

const QUANT = {
  v: { sym: 'v', name: 'circumferential displacement v' },
  u: { sym: 'u', name: 'radial displacement u' },
  magnitude: { sym: '|d|', name: 'displacement magnitude |d|' },
  sigma_phiphi: { sym: 'σφφ', name: 'hoop stress σφφ' },
  sigma_rr: { sym: 'σrr', name: 'normal stress σrr' },
  sigma_rphi: { sym: 'σrφ', name: 'shear stress σrφ' },
  lambda: { sym: 'λ', name: 'constraint force λ' },
};
// Advanced inputs: key in the inputs object, URL key, label, unit.
const ADV = [
  { key: 'eye_radius_mm', url: 'R', label: 'Eye radius R̄', unit: 'mm' },
  { key: 'lens_distance_mm', url: 'd0', label: 'Lens distance d̄₀ (eye centre → posterior lens point O)', unit: 'mm' },
  { key: 'shear_modulus_pa', url: 'G1', label: 'Shear modulus Ḡ₁ (attached gel, S1)', unit: 'Pa' },
  { key: 'detached_shear_modulus_pa', url: 'G2', label: 'Shear modulus Ḡ₂ (detached region, S2)', unit: 'Pa' },
  { key: 'density_kg_m3', url: 'rho', label: 'Density ρ̄ (both regions)', unit: 'kg/m³' },
  { key: 'poisson', url: 'nu', label: 'Poisson ratio ν (0 ≤ ν < 0.5)', unit: '—' },
  { key: 'damping', url: 'mu', label: 'Damping μ (damping = μ × stiffness)', unit: '—' },
  { key: 'bond_energy_j_m2', url: 'gamma', label: 'Bond energy γ (critical level 4γ)', unit: 'J/m²' },
  { key: 'basis.v_n', url: 'vn', label: 'Basis: v functions in φ (v_n)', unit: 'count', int: true },
  { key: 'basis.v_j', url: 'vj', label: 'Basis: v functions in r (v_j)', unit: 'count', int: true },
  { key: 'basis.u_n', url: 'un', label: 'Basis: u functions in φ (u_n)', unit: 'count', int: true },
  { key: 'basis.u_j', url: 'uj', label: 'Basis: u functions in r (u_j)', unit: 'count', int: true },
  // Shown only when v.defaultInputs() has them (not in docs/API.md, but in the solver's Inputs):
  { key: 'peak_velocity_deg_s', url: 'vp', label: 'Peak saccade velocity Ω̄p (blank: the minimum-jerk saccade)', unit: '°/s', optional: true },
  { key: 'metric', url: 'metric', label: 'Ritz metric', unit: '', choices: [['true', 'true eye shape'], ['mapped', 'mapped half-disk']] },
  { key: 'detached_law', url: 'law', label: 'Law of the detached region S2', unit: '', choices: [['shear', 'shear only (Eq. 2.5)'], ['isotropic', 'plane-strain isotropic']] },
];
const AMPS = [10, 15, 20, 25, 30, 35, 40, 45, 50];
const MODEL_NAME = { constrained: 'Constrained', full: 'Full', vonly: 'v-only Ritz' };
const MODEL_COLOR = { constrained: PALETTE[0], full: PALETTE[3], vonly: PALETTE[2] };
const AMP_COLORS = ['#440154', '#472d7b', '#3b528b', '#2c728e', '#21918c', '#28ae80', '#5ec962', '#addc30', '#d8c800'];
const LEVEL = { TIME: 1, AMPLITUDE: 2, SOLVER: 3 };
const NR = 81, NPHI = 81, MAX_SOLVERS = 6;

const $ = id => document.getElementById(id);
const app = (window.__app = { ready: false, perf: { updates: [], count: 0 }, stats: { solversCreated: 0, fieldCalls: 0, sweepsStarted: 0 }, errors: [] });
window.addEventListener('error', e => app.errors.push(String(e.message)));
window.addEventListener('unhandledrejection', e => app.errors.push(String(e.reason && e.reason.message || e.reason)));

let v = null;          // the wasm module
let wasmModule = null; // its compiled WebAssembly.Module, shared with the workers
let defaults = null;   // v.defaultInputs()
const state = {
  model: 'constrained', inputs: null, t: null, quantity: 'v', show: 'response',
  arrows: false, hold: false, robust: false, big: false, explain: true, sweepN: 30, modalModel: null,
};
const parseErrors = new Map();  // field -> message (text that is not a number)
const cur = { ok: false, inputs: null, models: [], solvers: [], geometry: null, modes: [], results: [], fields: [], heldLimits: null };
const solverCache = new Map();  // key -> Solver (insertion order = LRU)

// ---------------------------------------------------------------- helpers
const clone = o => JSON.parse(JSON.stringify(o));
const getPath = (o, p) => p.split('.').reduce((a, k) => (a == null ? a : a[k]), o);
function setPath(o, p, val) { const ks = p.split('.'); let a = o; for (const k of ks.slice(0, -1)) a = a[k] = a[k] || {}; a[ks.at(-1)] = val; }
const models = () => (state.model === 'both' ? ['constrained', 'full'] : [state.model]);
const inputsFor = (m, base = state.inputs) => ({ ...clone(base), model: m });
function solverKey(inp) { const c = clone(inp); delete c.amplitude_deg; return JSON.stringify(c); }
const ms = s => s * 1000;
const fmtMs = s => `${(s * 1000).toFixed(1)} ms`;

function banner(msg, kind = 'error') {
  const b = $('banner');
  b.hidden = !msg;
  b.textContent = msg || '';
  b.className = kind === 'info' ? 'info' : '';
}

// ---------------------------------------------------------------- solver cache
function getSolver(inp) {
  const key = solverKey(inp);
  if (solverCache.has(key)) {
    const s = solverCache.get(key);
    solverCache.delete(key); solverCache.set(key, s);
    return s;
  }
  const t0 = performance.now();
  const s = new v.Solver(inp);
  app.stats.solversCreated++;
  app.perf.lastSolverMs = performance.now() - t0;
  solverCache.set(key, s);
  while (solverCache.size > MAX_SOLVERS) {
    const [k, old] = solverCache.entries().next().value;
    if (cur.solvers.includes(old)) break;
    solverCache.delete(k);
    try { old.free(); } catch { /* already freed */ }
  }
  return s;
}

// ---------------------------------------------------------------- URL state
function readUrl() {
  const p = new URLSearchParams(location.search);
  const num = k => { if (!p.has(k)) return undefined; const x = Number(p.get(k)); return p.get(k) === '' ? NaN : x; };
  const m = p.get('model');
  if (m && ['constrained', 'full', 'vonly', 'both'].includes(m)) state.model = m;
  const set = (path, val) => { if (val !== undefined) setPath(state.inputs, path, val); };
  set('amplitude_deg', num('A'));
  set('detachment', num('delta'));
  for (const a of advList()) {
    if (!p.has(a.url)) continue;
    const raw = p.get(a.url);
    if (a.choices) { if (a.choices.some(c => c[0] === raw)) setPath(state.inputs, a.key, raw); }
    else if (a.optional && raw === 'auto') setPath(state.inputs, a.key, null);
    else set(a.key, num(a.url));
  }
  const t = num('t'); if (t !== undefined && Number.isFinite(t)) state.t = t / 1000;
  const q = p.get('q'); if (q && QUANT[q]) state.quantity = q;
  const show = p.get('show'); if (show && /^mode\d+$/.test(show)) state.show = Number(show.slice(4)) - 1;
  state.arrows = p.get('arrows') === '1';
  state.robust = p.get('robust') === '1';
  state.big = p.get('big') === '1';
  state.explain = p.get('explain') !== '0';
  const n = num('n'); if (n !== undefined && Number.isInteger(n) && n >= 3 && n <= 200) state.sweepN = n;
  const mm = p.get('modal'); if (mm && MODEL_NAME[mm]) state.modalModel = mm;
}

let urlTimer = 0;
function writeUrl() {
  clearTimeout(urlTimer);
  urlTimer = setTimeout(() => {
    const p = new URLSearchParams();
    p.set('model', state.model);
    p.set('A', String(state.inputs.amplitude_deg));
    p.set('delta', String(state.inputs.detachment));
    if (state.t !== null) p.set('t', String(Math.round(state.t * 1e6) / 1e3));
    p.set('q', state.quantity);
    if (state.show !== 'response') p.set('show', 'mode' + (state.show + 1));
    if (state.arrows) p.set('arrows', '1');
    if (state.robust) p.set('robust', '1');
    for (const a of advList()) {
      const x = getPath(state.inputs, a.key), d = getPath(defaults, a.key);
      if (x !== d) p.set(a.url, x === null ? 'auto' : String(x));
    }
    if (state.sweepN !== 30) p.set('n', String(state.sweepN));
    if (state.big) p.set('big', '1');
    if (!state.explain) p.set('explain', '0');
    if (state.modalModel && state.model === 'both') p.set('modal', state.modalModel);
    const url = location.pathname + '?' + p.toString() + location.hash;
    history.replaceState(null, '', url);
  }, 150);
}

// ---------------------------------------------------------------- controls
// the advanced inputs this solver has (optional extras only when its defaults carry them)
const advList = () => ADV.filter(a => getPath(defaults, a.key) !== undefined);
const advId = a => 'adv-' + a.key.replace('.', '-');

function buildAdvanced() {
  const box = $('adv-fields');
  box.textContent = '';
  for (const a of advList()) {
    const id = advId(a);
    const d = getPath(defaults, a.key);
    const div = document.createElement('div');
    div.className = 'adv';
    const control = a.choices
      ? `<select id="${id}" data-field="${a.key}" aria-describedby="def-${id} err-${a.key}">${a.choices.map(c => `<option value="${c[0]}">${c[1]}</option>`).join('')}</select>`
      : `<input type="number" id="${id}" step="${a.int ? 1 : 'any'}" data-field="${a.key}" aria-describedby="def-${id} err-${a.key}"${a.optional ? ' placeholder="auto"' : ''}>`;
    div.innerHTML = `<label for="${id}"></label>${control}<span class="def" id="def-${id}"></span><span class="err" id="err-${a.key}" role="alert"></span>`;
    div.querySelector('label').textContent = a.label;
    const dtext = d === null ? 'auto' : a.choices ? (a.choices.find(c => c[0] === d) || [d, d])[1] : d;
    div.querySelector('.def').textContent = `${a.unit === '—' || a.unit === 'count' || !a.unit ? '' : a.unit + ' · '}default ${dtext}`;
    box.append(div);
    const el = div.querySelector(a.choices ? 'select' : 'input');
    if (a.choices) el.addEventListener('change', () => { setPath(state.inputs, a.key, el.value); schedule(LEVEL.SOLVER); });
    else if (a.optional) el.addEventListener('input', () => {
      if (el.value.trim() === '') { parseErrors.delete(a.key); setPath(state.inputs, a.key, null); schedule(LEVEL.SOLVER); }
      else onNumber(a.key, el, false, LEVEL.SOLVER);
    });
    else el.addEventListener('input', () => onNumber(a.key, el, a.int, LEVEL.SOLVER));
  }
  const basisErr = document.createElement('span');
  basisErr.className = 'err'; basisErr.id = 'err-basis'; basisErr.setAttribute('role', 'alert');
  box.append(basisErr);
}

function onNumber(field, el, int, level) {
  const raw = el.value.trim();
  const x = raw === '' ? NaN : Number(raw);
  if (!Number.isFinite(x)) parseErrors.set(field, 'Enter a number.');
  else if (int && !Number.isInteger(x)) parseErrors.set(field, 'Enter a whole number.');
  else parseErrors.delete(field);
  setPath(state.inputs, field, Number.isFinite(x) ? x : NaN);
  schedule(level);
}

function syncControls() {
  for (const r of document.querySelectorAll('input[name=model]')) r.checked = r.value === state.model;
  $('amp').value = state.inputs.amplitude_deg;
  $('amp-range').value = state.inputs.amplitude_deg;
  $('delta').value = state.inputs.detachment;
  $('delta-range').value = state.inputs.detachment;
  for (const a of advList()) { const x = getPath(state.inputs, a.key); $(advId(a)).value = x === null ? '' : x; }
  $('quantity').value = state.quantity;
  $('arrows').checked = state.arrows;
  $('hold').checked = state.hold;
  $('robust').checked = state.robust;
  $('big').checked = state.big;
  $('explain').checked = state.explain;
  $('sweep-n').value = state.sweepN;
  document.body.classList.toggle('big', state.big); document.documentElement.classList.toggle('big', state.big);
  document.body.classList.toggle('no-explain', !state.explain);
  theme.big = state.big;
  if (advList().some(a => getPath(state.inputs, a.key) !== getPath(defaults, a.key))) $('advanced').open = true;
}

function wireControls() {
  for (const r of document.querySelectorAll('input[name=model]')) {
    r.addEventListener('change', () => { state.model = r.value; cur.heldLimits = null; schedule(LEVEL.SOLVER); });
  }
  const pair = (rangeId, numId, field, level) => {
    $(rangeId).addEventListener('input', e => { $(numId).value = e.target.value; onNumber(field, $(numId), false, level); });
    $(numId).addEventListener('input', e => {
      onNumber(field, e.target, false, level);
      if (Number.isFinite(Number(e.target.value)) && e.target.value !== '') $(rangeId).value = e.target.value;
    });
  };
  pair('amp-range', 'amp', 'amplitude_deg', LEVEL.AMPLITUDE);
  pair('delta-range', 'delta', 'detachment', LEVEL.SOLVER);
  for (const b of document.querySelectorAll('[data-amp]')) b.addEventListener('click', () => {
    $('amp').value = b.dataset.amp; $('amp-range').value = b.dataset.amp; onNumber('amplitude_deg', $('amp'), false, LEVEL.AMPLITUDE);
  });
  for (const b of document.querySelectorAll('[data-delta]')) b.addEventListener('click', () => {
    $('delta').value = b.dataset.delta; $('delta-range').value = b.dataset.delta; onNumber('detachment', $('delta'), false, LEVEL.SOLVER);
  });
  $('time-range').addEventListener('input', e => {
    const [t0, t1] = timeRange();
    state.t = t0 + (t1 - t0) * Number(e.target.value) / 1000;
    schedule(LEVEL.TIME);
  });
  $('time').addEventListener('input', e => {
    const x = Number(e.target.value);
    if (e.target.value === '' || !Number.isFinite(x)) return;
    const [t0, t1] = timeRange();
    state.t = Math.min(t1, Math.max(t0, x / 1000));
    schedule(LEVEL.TIME);
  });
  $('to-peak').addEventListener('click', () => { state.t = null; schedule(LEVEL.TIME); });
  $('play').addEventListener('click', togglePlay);
  $('quantity').addEventListener('change', e => { state.quantity = e.target.value; cur.heldLimits = null; schedule(LEVEL.TIME); });
  $('show').addEventListener('change', e => { state.show = e.target.value === 'response' ? 'response' : Number(e.target.value); cur.heldLimits = null; schedule(LEVEL.TIME); });
  $('arrows').addEventListener('change', e => { state.arrows = e.target.checked; schedule(LEVEL.TIME); });
  $('hold').addEventListener('change', e => { state.hold = e.target.checked; cur.heldLimits = null; schedule(LEVEL.TIME); });
  $('robust').addEventListener('change', e => { state.robust = e.target.checked; cur.heldLimits = null; schedule(LEVEL.TIME); });
  $('big').addEventListener('change', e => {
    state.big = e.target.checked; theme.big = state.big;
    document.body.classList.toggle('big', state.big); document.documentElement.classList.toggle('big', state.big);
    schedule(LEVEL.AMPLITUDE); drawSweepCharts();
  });
  $('explain').addEventListener('change', e => { state.explain = e.target.checked; document.body.classList.toggle('no-explain', !state.explain); writeUrl(); });
  $('modal-model').addEventListener('change', e => { state.modalModel = e.target.value; drawModal(); writeUrl(); });
  $('reset-adv').addEventListener('click', () => {
    for (const a of advList()) { setPath(state.inputs, a.key, getPath(defaults, a.key)); parseErrors.delete(a.key); }
    syncControls(); schedule(LEVEL.SOLVER);
  });
  $('sweep-n').addEventListener('input', e => {
    const n = Number(e.target.value);
    if (!Number.isInteger(n) || n < 3 || n > 200) { showFieldError('sweep', 'Enter a whole number from 3 to 200.'); return; }
    clearFieldError('sweep');
    state.sweepN = n; writeUrl(); scheduleSweep();
  });
  $('sweep-run').addEventListener('click', () => startSweep());
  $('sweep-cancel').addEventListener('click', () => cancelSweep('cancelled'));
  $('share').addEventListener('click', async () => {
    writeUrl();
    await new Promise(r => setTimeout(r, 200));
    try { await navigator.clipboard.writeText(location.href); $('share-status').textContent = 'Link copied.'; }
    catch { $('share-status').textContent = location.href; }
  });
  for (const b of document.querySelectorAll('[data-export]')) b.addEventListener('click', () => doExport(...b.dataset.export.split(':')));
}

// ---------------------------------------------------------------- errors next to fields
function errEl(field) {
  if (!field) return null;
  for (const c of [field, 'basis.' + field, field.replace(/^basis\./, '')]) { const el = $('err-' + c); if (el) return el; }
  return null;
}
function showFieldError(field, message) {
  const el = errEl(field) || $('err-general');
  // the solver's messages may repeat the field's name ("poisson: must be …"): it sits next to the field already
  if (field && errEl(field)) message = String(message).replace(new RegExp('^' + field.replace(/[.]/g, '\\.') + ':\\s*'), '');
  el.textContent = el.textContent ? el.textContent + ' ' + message : message;
  for (const inp of document.querySelectorAll(`[data-field="${field}"], [data-field="basis.${field}"]`)) { inp.classList.add('invalid'); inp.setAttribute('aria-invalid', 'true'); }
  if (ADV.some(a => a.key === field || a.key === 'basis.' + field) || field === 'basis') $('advanced').open = true;
}
function clearFieldError(field) {
  const el = errEl(field); if (el) el.textContent = '';
  for (const inp of document.querySelectorAll(`[data-field="${field}"]`)) { inp.classList.remove('invalid'); inp.removeAttribute('aria-invalid'); }
}
function clearErrors() {
  for (const el of document.querySelectorAll('#controls .err')) if (el.id !== 'err-sweep') el.textContent = '';
  for (const el of document.querySelectorAll('#controls .invalid')) if (el.dataset.field !== 'sweep') { el.classList.remove('invalid'); el.removeAttribute('aria-invalid'); }
}
function markStale(stale, why) {
  for (const id of ['card-summary', 'card-eye', 'card-saccade', 'card-modal', 'card-energy']) $(id).classList.toggle('stale', stale);
  $('err-general').textContent = stale ? (why ? why + ' ' : '') + 'Showing the last valid result.' : '';
}

// ---------------------------------------------------------------- update pipeline
let pending = 0, raf = 0;
let solveTimer = 0;
function runPending() { raf = 0; const l = pending; pending = 0; update(l); }
function solversCached() {
  try { return models().every(m => solverCache.has(solverKey(inputsFor(m)))); } catch { return false; }
}
// A new modal basis takes a few hundred ms on the main thread: wait until the slider or field has
// been still for a moment (no stutter while dragging δ) and say so; cached bases are instant.
function schedule(level) {
  pending = Math.max(pending, level);
  if (pending >= LEVEL.SOLVER && !parseErrors.size && !solversCached()) {
    if (raf) { cancelAnimationFrame(raf); raf = 0; }
    clearTimeout(solveTimer);
    busy(true);
    solveTimer = setTimeout(() => { solveTimer = 0; raf = requestAnimationFrame(runPending); }, 150);
    return;
  }
  if (!raf && !solveTimer) raf = requestAnimationFrame(runPending);
}
function busy(on) {
  const b = $('busy');
  b.hidden = !on;
  document.body.classList.toggle('computing', on);
}

function timeRange() {
  const r = cur.results[0];
  if (!r) return [0, 0.3];
  const t = r.resp.time_s;
  return [t[0], t[t.length - 1]];
}
function currentTime() {
  if (!cur.results[0]) return 0;
  const [t0, t1] = timeRange();
  const t = state.t === null ? cur.results[0].energy.time_of_max_s : state.t;
  return Math.min(t1, Math.max(t0, t));
}

function update(level) {
  const t0 = performance.now();
  busy(false);
  clearErrors();
  if (parseErrors.size) {
    for (const [f, m] of parseErrors) showFieldError(f, m);
    markStale(true);
    writeUrl();
    return;
  }
  const ms_ = models();
  const errs = [];
  for (const m of ms_) {
    try { for (const e of v.checkInputs(inputsFor(m))) errs.push(e); }
    catch (e) { errs.push({ field: e.field || null, message: e.message }); }
  }
  const seen = new Set();
  const uniq = errs.filter(e => { const k = e.field + '|' + e.message; if (seen.has(k)) return false; seen.add(k); return true; });
  if (uniq.length) {
    for (const e of uniq) showFieldError(e.field, e.message);
    markStale(true);
    writeUrl();
    return;
  }
  const marks = { validate: performance.now() - t0 };
  const mark = name => { marks[name] = performance.now() - t0; };
  const firstSolve = !cur.ok;
  const solverChanged = level >= LEVEL.SOLVER || !cur.ok;
  if (solverChanged) {
    let solvers;
    try {
      updateDeltaRange();
      solvers = ms_.map(m => getSolver(inputsFor(m)));
      cur.geometry = solvers[0].geometry();
      cur.modes = solvers.map(s => s.modes());
    } catch (e) {
      showFieldError(e.field || null, e.message);
      markStale(true, 'The solver rejected these inputs.');
      writeUrl();
      return;
    }
    cur.solvers = solvers;
    cur.models = ms_;
    updateModeSelect();
    updateDeltaText();
    mark('solver');
  }
  if (solverChanged || level >= LEVEL.AMPLITUDE) {
    const A = state.inputs.amplitude_deg;
    try {
      cur.results = cur.solvers.map(s => ({ sac: s.saccade(A), resp: s.response(A), energy: s.energyRelease(A) }));
    } catch (e) {
      showFieldError(e.field || null, e.message);
      markStale(true);
      return;
    }
    cur.ok = true;
    cur.inputs = clone(state.inputs);
    mark('compute');
    drawSaccade(); drawModal(); drawEnergy(); drawSummary();
    if (solverChanged || sweep.drawnVersion !== sweep.version || sweep.drawnPrefix !== energyPrefix().unit) drawSweepCharts();
    else {  // the frequencies do not depend on A
      charts.gmax.redrawOverlay();
      // the threshold chart's y-range grows with A above 50° (its yRange): rescale when that changes it
      const y = charts.threshold.u && charts.threshold.u.scales.y;
      if (y && Math.max(55, state.inputs.amplitude_deg + 5) !== Math.max(55, y.max)) charts.threshold.u.setData(charts.threshold.u.data);
      else charts.threshold.redrawOverlay();
    }
    scheduleProgression();
    mark('charts');
  }
  updateTimeUi();
  drawEye();
  mark('eye');
  if (level < LEVEL.AMPLITUDE) { charts.saccade.redrawOverlay(); charts.modal.redrawOverlay(); charts.energy.redrawOverlay(); }
  markStale(false);
  scheduleSweep();
  writeUrl();
  const dt = performance.now() - t0;
  const rec = { level, ms: dt, marks };
  // uPlot draws in a microtask after setData: this one runs after those, before the frame is painted
  queueMicrotask(() => { rec.msWithDraw = performance.now() - t0; });
  app.perf.last = rec;
  app.perf.updates.push(rec);
  app.perf.count++;
  if (app.perf.updates.length > 200) app.perf.updates.shift();
  if (firstSolve && !app.ready) {
    app.perf.loadMs = performance.now();
    app.perf.firstUpdateMs = dt;
    app.ready = true;
    document.body.dataset.ready = '1';
  }
}

function updateDeltaRange() {
  const r = v.detachmentRange(inputsFor(models()[0]));
  cur.deltaRange = r;
  for (const id of ['delta', 'delta-range']) { $(id).min = r.min; $(id).max = r.max; }
  $('delta-range').value = state.inputs.detachment;
}
function updateDeltaText() {
  const g = cur.geometry;
  $('delta-mm').textContent = `length δ·R̄ = ${g.detachment_length_mm.toFixed(2)} mm; interface C4 at r = ${g.detachment_radius_mm.toFixed(2)} mm from O (valid δ ${fmt(cur.deltaRange.min, 3)}–${fmt(cur.deltaRange.max, 3)})`;
}

function updateModeSelect() {
  const sel = $('show');
  const m = cur.modes[0];
  const opts = ['<option value="response">response at time t</option>'];
  for (let k = 0; k < m.count; k++) {
    const r = m.modes[k];
    opts.push(`<option value="${k}">mode ${k + 1}: ${r.frequency_hz.toFixed(2)} Hz (n=${r.n}, j=${r.j}, ${r.dominant_field}, ${r.symmetric ? 'symmetric' : 'antisymmetric'})</option>`);
  }
  sel.innerHTML = opts.join('');
  if (state.show !== 'response' && !(state.show < m.count)) state.show = 'response';
  sel.value = String(state.show);
}

function updateTimeUi() {
  const [t0, t1] = timeRange();
  const t = currentTime();
  $('time-range').value = String(Math.round((t - t0) / (t1 - t0 || 1) * 1000));
  $('time').min = (t0 * 1000).toFixed(1); $('time').max = (t1 * 1000).toFixed(1);
  if (document.activeElement !== $('time')) $('time').value = (t * 1000).toFixed(1);
  const D = cur.results[0].sac.duration_s;
  $('time-phase').textContent = (t <= D ? `during the saccade (it lasts ${fmtMs(D)})` : `after the saccade: ${fmtMs(t - D)} since the eye stopped`)
    + (state.t === null ? ' — at the peak of G' : '');
}

// ---------------------------------------------------------------- play
let playing = false, lastTs = 0;
function togglePlay() {
  playing = !playing;
  $('play').setAttribute('aria-pressed', String(playing));
  $('play').textContent = playing ? '❚❚ Pause' : '▶ Play';
  if (playing) {
    const [t0, t1] = timeRange();
    if (currentTime() >= t1 - 1e-9) state.t = t0;
    else state.t = currentTime();
    lastTs = performance.now();
    requestAnimationFrame(tick);
  }
}
function tick(ts) {
  if (!playing) return;
  const dt = Math.max(0, Math.min(0.1, (ts - lastTs) / 1000));
  lastTs = ts;
  const [t0, t1] = timeRange();
  let t = currentTime() + dt * Number($('speed').value);
  if (t > t1) t = t0;
  state.t = t;
  if (cur.ok) update(LEVEL.TIME);
  requestAnimationFrame(tick);
}

// ---------------------------------------------------------------- charts
const subtitle = () => {
  const i = cur.inputs;
  return `${cur.models.map(m => MODEL_NAME[m]).join(' & ')} model; A = ${i.amplitude_deg}°, δ = ${i.detachment}; R̄ = ${i.eye_radius_mm} mm, d̄₀ = ${i.lens_distance_mm} mm, Ḡ₁ = ${i.shear_modulus_pa} Pa, Ḡ₂ = ${i.detached_shear_modulus_pa} Pa, ρ̄ = ${i.density_kg_m3} kg/m³, ν = ${i.poisson}, μ = ${i.damping}, γ = ${i.bond_energy_j_m2} J/m²`;
};
const charts = {};
app.charts = charts;
app.state = state;
app.sweep = null;
function makeCharts() {
  charts.saccade = new LineChart($('plot-saccade'), {
    title: 'Saccade: angle and angular velocity', filename: 'saccade', subtitle,
    xLabel: 't (ms)', yLabel: 'angle (°)', y2Label: 'velocity (°/s)', height: 250,
    overlay: (u, ctx) => {
      const r = cur.results[0]; if (!r) return;
      vline(ctx, u, ms(r.sac.duration_s), { color: '#888', dash: [2, 3], label: 'saccade ends' });
      vline(ctx, u, ms(currentTime()), { color: '#000', label: 't' });
    },
  });
  charts.modal = new LineChart($('plot-modal'), {
    title: 'Modal contributions η(t)', filename: 'modal-contributions', subtitle,
    xLabel: 't (ms)', yLabel: 'η (nondimensional)', height: 270,
    overlay: (u, ctx) => { if (cur.results[0]) vline(ctx, u, ms(currentTime()), { color: '#000', label: 't' }); },
  });
  charts.energy = new LineChart($('plot-energy'), {
    title: 'Energy release rate G(t)', filename: 'energy-release', subtitle,
    xLabel: 't (ms)', yLabel: 'G', height: 270,
    overlay: (u, ctx) => {
      if (!cur.results[0]) return;
      vline(ctx, u, ms(currentTime()), { color: '#000', label: 't' });
      const pf = energyPrefix();
      cur.results.forEach((r, i) => marker(ctx, u, ms(r.energy.time_of_max_s), r.energy.g_max_j_m2 * pf.factor,
        { color: MODEL_COLOR[cur.models[i]], size: 5, label: i === 0 ? 'G max' : '' }));
    },
  });
  charts.freq = new LineChart($('plot-freq'), {
    title: 'Natural frequencies against δ', filename: 'frequencies-vs-delta', subtitle,
    xLabel: 'δ', yLabel: 'f (Hz)', height: 280,
    overlay: (u, ctx) => {
      vline(ctx, u, cur.inputs.detachment, { color: '#000', label: 'now' });
      cur.modes.forEach((m, i) => { for (let k = 0; k < Math.min(m.count, 8); k++) marker(ctx, u, cur.inputs.detachment, m.modes[k].frequency_hz, { color: MODEL_COLOR[cur.models[i]], size: 4 }); });
    },
  });
  charts.gmax = new LineChart($('plot-gmax'), {
    title: 'Peak energy release rate against δ', filename: 'gmax-vs-delta', subtitle,
    xLabel: 'δ', yLabel: 'G max', height: 280,
    overlay: (u, ctx) => {
      vline(ctx, u, cur.inputs.detachment, { color: '#000', label: 'now' });
      const pf = energyPrefix();
      cur.results.forEach((r, i) => marker(ctx, u, cur.inputs.detachment, r.energy.g_max_j_m2 * pf.factor,
        { color: MODEL_COLOR[cur.models[i]], size: 6, fill: r.energy.propagates, label: i === 0 ? `${cur.inputs.amplitude_deg}°` : '' }));
    },
  });
  charts.threshold = new LineChart($('plot-threshold'), {
    title: 'Threshold path: critical saccade amplitude against detachment size', filename: 'threshold-path', subtitle,
    xLabel: 'δ (detachment size)', yLabel: 'A_cr (°)', height: 330,
    yRange: (u, lo, hi) => [0, Math.max(55, (cur.inputs.amplitude_deg || 0) + 5, Number.isFinite(hi) ? hi + 3 : 0)],
    overlay: drawThresholdOverlay,
    underlay: u => drawGrowthRegion(u),
  });
}

function energyPrefix() {
  const r = cur.results[0];
  const ref = r ? Math.max(r.energy.critical_j_m2, r.energy.g_max_j_m2 * 1e-3) : 1;
  const p = siPrefix(ref);
  return { factor: p.factor, unit: `${p.prefix}J/m²` };
}

function drawSaccade() {
  const s = cur.results[0].sac;
  charts.saccade.update({
    x: s.time_s.map(ms),
    series: [
      { label: 'angle (°)', color: PALETTE[0], values: s.angle_deg, width: 2.5 },
      { label: 'velocity (°/s)', color: PALETTE[3], values: s.velocity_deg_s, scale: 'y2', dash: [8, 4], width: 2 },
    ],
    meta: { duration_s: s.duration_s, peak_time_s: s.peak_time_s, peak_velocity_deg_s: s.peak_velocity_deg_s },
  });
}

function drawModal() {
  if (!cur.results.length) return;
  const row = $('modal-model-row');
  row.hidden = cur.models.length < 2;
  if (cur.models.length > 1) {
    const sel = $('modal-model');
    sel.innerHTML = cur.models.map(m => `<option value="${m}">${MODEL_NAME[m]}</option>`).join('');
    if (!cur.models.includes(state.modalModel)) state.modalModel = cur.models[0];
    sel.value = state.modalModel;
  }
  const mi = cur.models.length > 1 ? Math.max(0, cur.models.indexOf(state.modalModel)) : 0;
  const r = cur.results[mi].resp, m = cur.modes[mi];
  const nt = r.time_s.length;
  const peaks = [];
  for (let k = 0; k < r.n_modes; k++) {
    let p = 0; for (let i = 0; i < nt; i++) p = Math.max(p, Math.abs(r.eta[k * nt + i]));
    peaks.push([p, k]);
  }
  const LIMIT = 12;
  const chosen = (r.n_modes > 16 ? peaks.sort((a, b) => b[0] - a[0]).slice(0, LIMIT) : peaks).map(p => p[1]).sort((a, b) => a - b);
  charts.modal.cfg.yLabel = 'η (nondimensional)';
  charts.modal.update({
    x: r.time_s.map(ms),
    series: chosen.map((k, i) => ({
      label: `η${k + 1} (${m.modes[k] ? m.modes[k].frequency_hz.toFixed(2) + ' Hz' : ''})`,
      color: PALETTE[i % PALETTE.length], dash: DASHES[Math.floor(i / PALETTE.length) % DASHES.length],
      values: r.eta.subarray(k * nt, (k + 1) * nt),
    })),
    meta: { model: cur.models[mi], n_modes: r.n_modes, shown: chosen.map(k => k + 1) },
  });
  $('plot-modal').title = r.n_modes > 16 ? `showing the ${LIMIT} largest of ${r.n_modes} modes` : '';
}

function drawEnergy() {
  const pf = energyPrefix();
  const r0 = cur.results[0];
  const series = cur.results.map((r, i) => ({
    label: `G ${cur.models.length > 1 ? MODEL_NAME[cur.models[i]] : ''} (${pf.unit})`.replace('  ', ' '),
    color: MODEL_COLOR[cur.models[i]], width: 2.5, dash: DASHES[i],
    values: r.energy.g_j_m2.map(x => x * pf.factor),
  }));
  series.push({ label: `critical 4γ (${pf.unit})`, color: '#000', dash: [6, 4], width: 1.5, values: r0.energy.g_j_m2.map(() => r0.energy.critical_j_m2 * pf.factor) });
  charts.energy.update({
    x: r0.energy.time_s.map(ms), yLabel: `G (${pf.unit})`, series,
    meta: cur.results.map((r, i) => ({ model: cur.models[i], g_max_j_m2: r.energy.g_max_j_m2, time_of_max_s: r.energy.time_of_max_s, critical_j_m2: r.energy.critical_j_m2, propagates: r.energy.propagates })),
  });
}

function drawSummary() {
  const pf = energyPrefix();
  const i = cur.inputs;
  const parts = cur.models.map((m, k) => {
    const r = cur.results[k], md = cur.modes[k], e = r.energy;
    const acr = acrText(m);
    const verdict = e.propagates
      ? `Grows: G max ${fmt(e.g_max_j_m2 * pf.factor, 3)} ≥ 4γ = ${fmt(e.critical_j_m2 * pf.factor, 3)} ${pf.unit}`
      : `Does not grow: G max ${fmt(e.g_max_j_m2 * pf.factor, 3)} < 4γ = ${fmt(e.critical_j_m2 * pf.factor, 3)} ${pf.unit}`;
    return `<div><h3 class="sr">${MODEL_NAME[m]}</h3><p class="verdict ${e.propagates ? 'grows' : 'safe'}">${MODEL_NAME[m]} model, A = ${i.amplitude_deg}°, δ = ${i.detachment}: ${verdict}</p>
      <dl>
        <dt>saccade</dt><dd>${fmtMs(r.sac.duration_s)}, peak ${fmt(r.sac.peak_velocity_deg_s, 3)} °/s at ${fmtMs(r.sac.peak_time_s)}</dd>
        <dt>G max at</dt><dd>t = ${fmtMs(e.time_of_max_s)}</dd>
        <dt>modes</dt><dd>${md.count}; f₁ = ${fmt(md.modes[0].frequency_hz, 3)} Hz, ζ₁ = ${fmt(md.modes[0].zeta, 3)}</dd>
        <dt>detachment</dt><dd>${cur.geometry.detachment_length_mm.toFixed(2)} mm (δ·R̄)</dd>
        <dt>A_cr at this δ</dt><dd>${acr}</dd>
      </dl></div>`;
  });
  $('summary').innerHTML = parts.join('');
}

// ---------------------------------------------------------------- eye section
let eyeViews = [];
app.eyeViews = eyeViews;
function drawEye() {
  const box = $('eye-views');
  const n = cur.models.length;
  box.classList.toggle('two', n > 1);
  while (eyeViews.length < n) { const d = document.createElement('div'); box.append(d); eyeViews.push(new EyeView(d, {})); }
  while (eyeViews.length > n) { const e = eyeViews.pop(); e.ro.disconnect(); e.el.remove(); }
  const A = cur.inputs.amplitude_deg, t = currentTime(), q = state.quantity;
  const fields = cur.solvers.map((s, i) => {
    try {
      app.stats.fieldCalls++;
      if (state.show === 'response') return s.field(A, t, q, NR, NPHI);
      if (!(state.show < cur.modes[i].count)) throw new Error(`The ${MODEL_NAME[cur.models[i]]} model has only ${cur.modes[i].count} modes.`);
      return s.modeField(state.show, q, NR, NPHI);
    } catch (e) { return { error: e.message }; }
  });
  cur.fields = fields;
  const good = fields.filter(f => !f.error);
  let lim = null;
  const kind = mapKindFor(q);
  let clipped = 0;
  if (good.length) {
    lim = { min: Math.min(...good.map(f => f.min)), max: Math.max(...good.map(f => f.max)) };
    if (state.robust) {
      // the 99th percentile of |value| (diverging) or of value (sequential) over all shown nodes
      const all = [];
      for (const f of good) for (const x of f.values) all.push(kind === 'diverging' ? Math.abs(x) : x);
      all.sort((a, b) => a - b);
      const p99 = all[Math.min(all.length - 1, Math.floor(all.length * 0.99))];
      if (p99 > 0) {
        clipped = all.filter(x => x > p99).length / all.length;
        lim = kind === 'diverging' ? { min: -p99, max: p99 } : { min: Math.min(0, lim.min), max: p99 };
      }
    }
    if (state.hold) { if (!cur.heldLimits) cur.heldLimits = lim; lim = cur.heldLimits; }
  }
  fields.forEach((f, i) => {
    const m = cur.models[i];
    const when = state.show === 'response' ? `t = ${fmtMs(t)}` : `mode ${state.show + 1}, ${fmt(cur.modes[i].modes[state.show].frequency_hz, 3)} Hz (shape, normalised)`;
    const title = `${MODEL_NAME[m]} model — ${QUANT[q].name}, ${when}`;
    if (f.error) { eyeViews[i].set({ title, error: `Cannot show ${QUANT[q].name}: ${f.error}` }); return; }
    let note = `${MAPS[kind].name} colour map${state.hold ? ' (held)' : ''}${n > 1 ? ', shared by both panels' : ''}.`;
    if (state.robust && !state.hold) note += ` Colours clipped at the 99th percentile: ${(clipped * 100).toFixed(1)}% of the nodes lie beyond the bar (their values still show in the read-out).`;
    if (state.arrows) {
      let mx = 0; for (let j = 0; j < f.u_um.length; j++) mx = Math.max(mx, Math.hypot(f.u_um[j], f.v_um[j]));
      note += ` Arrows: displacement (u, v), longest ≈ ${fmt(mx, 3)} ${f.unit === '1' ? '(normalised)' : 'µm'}.`;
    }
    eyeViews[i].set({ title, geometry: cur.geometry, field: f, quantity: q, label: QUANT[q].sym, unit: f.unit, limits: lim, kind, arrows: state.arrows, note, model: m });
  });
}

// ---------------------------------------------------------------- sweeps (worker)
const sweep = { version: 0, drawnVersion: -1, drawnPrefix: '', key: null, worker: null, id: 0, detachments: [], rows: {}, stability: {}, models: [], done: 0, total: 0, running: false, errors: [] };
let sweepTimer = 0;
function sweepBase(inp = cur.inputs) {
  const c = clone(inp); delete c.amplitude_deg; delete c.detachment;
  return c;
}
function sweepKey() { return JSON.stringify([sweepBase(), cur.models, state.sweepN]); }
function scheduleSweep() {
  if (!cur.ok || parseErrors.size) return;
  const k = sweepKey();
  if (k === sweep.key || k === sweep.pendingKey) return;
  sweep.pendingKey = k;
  clearTimeout(sweepTimer);
  sweepTimer = setTimeout(() => startSweep(), sweep.key === null ? 50 : 500);
}
function linspace(a, b, n) { return Array.from({ length: n }, (_, i) => a + (b - a) * i / (n - 1)); }

function startSweep() {
  clearTimeout(sweepTimer);
  sweep.pendingKey = null;
  if (sweep.worker) { sweep.worker.terminate(); sweep.worker = null; }
  let range;
  if (!cur.ok) return;
  try { range = v.detachmentRange(inputsFor(cur.models[0], cur.inputs)); }
  catch (e) { $('sweep-status').textContent = 'Cannot sweep: ' + e.message; return; }
  const ds = linspace(range.min, range.max, state.sweepN).map(x => Math.round(x * 1e6) / 1e6);
  sweep.key = sweepKey();
  sweep.id++;
  sweep.detachments = ds;
  sweep.models = cur.models.slice();
  sweep.rows = Object.fromEntries(sweep.models.map(m => [m, new Array(ds.length).fill(null)]));
  sweep.stability = {};
  sweep.progression = {};
  sweep.errors = [];
  sweep.done = 0;
  sweep.version++;
  sweep.total = ds.length * sweep.models.length;
  sweep.running = true;
  sweep.t0 = performance.now();
  app.stats.sweepsStarted++;
  const pr = $('sweep-progress');
  pr.max = sweep.total; pr.value = 0;
  $('sweep-status').textContent = `running: 0 / ${sweep.total} rows`;
  $('sweep-cancel').disabled = false;
  const w = new Worker(new URL('./sweep-worker.js', import.meta.url), { type: 'module' });
  sweep.worker = w;
  const id = sweep.id;
  w.onmessage = ev => {
    const msg = ev.data;
    if (msg.id !== id) return;
    if (msg.type === 'row') {
      sweep.done = msg.done;
      sweep.version++;
      if (msg.row) sweep.rows[msg.model][msg.index] = msg.row;
      else sweep.errors.push(`δ = ${fmt(ds[msg.index], 3)}: ${msg.error.message}`);
      pr.value = msg.done;
      $('sweep-status').textContent = `running: ${msg.done} / ${msg.total} rows (last ${msg.ms.toFixed(0)} ms)`;
      drawSweepChartsThrottled();
    } else if (msg.type === 'stability') {
      sweep.version++;
      if (msg.stability) sweep.stability[msg.model] = msg.stability;
      else sweep.errors.push('stability: ' + msg.error.message);
    } else if (msg.type === 'done') {
      sweep.running = false;
      $('sweep-cancel').disabled = true;
      app.perf.sweepMs = performance.now() - sweep.t0;
      $('sweep-status').textContent = `done: ${sweep.total} rows in ${(app.perf.sweepMs / 1000).toFixed(1)} s` + (sweep.errors.length ? `; ${sweep.errors.length} failed (${sweep.errors[0]})` : '');
      w.terminate(); sweep.worker = null;
      drawSweepCharts(); drawSummary();
      document.body.dataset.sweep = 'done';
    } else if (msg.type === 'error') {
      sweep.running = false;
      $('sweep-status').textContent = 'Sweep failed: ' + msg.error.message;
      $('sweep-cancel').disabled = true;
    }
  };
  w.onerror = e => { $('sweep-status').textContent = 'Sweep worker failed: ' + (e.message || 'could not load'); sweep.running = false; $('sweep-cancel').disabled = true; };
  document.body.dataset.sweep = 'running';
  w.postMessage({ type: 'sweep', id, module: wasmModule, jobs: sweep.models.map(m => ({ model: m, inputs: inputsFor(m, cur.inputs) })), detachments: ds, amplitudes: AMPS });
}

function cancelSweep(why) {
  if (!sweep.worker) return;
  sweep.worker.terminate();
  sweep.worker = null;
  sweep.running = false;
  $('sweep-cancel').disabled = true;
  $('sweep-status').textContent = `${why} at ${sweep.done} / ${sweep.total} rows; press “Run sweep” to start again`;
  document.body.dataset.sweep = 'cancelled';
  drawSweepCharts();
}

let sweepDrawPending = false;
function drawSweepChartsThrottled() {
  if (sweepDrawPending) return;
  sweepDrawPending = true;
  setTimeout(() => { sweepDrawPending = false; drawSweepCharts(); }, 120);
}

// Where a threshold row has no critical amplitude in 10°–50°: below the range (every amplitude
// makes the detachment grow) or above it (none does).
function rowClass(row, crit) {
  if (!row) return null;
  if (Number.isFinite(row.critical_amplitude_deg)) return 'in';
  const g = row.g_max_j_m2;
  if (g.length && g[0] >= crit) return 'below';
  if (g.length && g[g.length - 1] < crit) return 'above';
  return 'none';
}
function acrText(m) {
  const p = progression.rows[m];
  if (!p || p.key !== progressionKey()) return 'computing…';
  if (p.error) return p.error.message;
  const crit = cur.results[0].energy.critical_j_m2;
  switch (rowClass(p.row, crit)) {
    case 'in': return `${fmt(p.row.critical_amplitude_deg, 3)}° (saccades larger than this make it grow)`;
    case 'below': return `below ${AMPS[0]}°: even a ${AMPS[0]}° saccade makes it grow`;
    case 'above': return `above ${AMPS.at(-1)}°: no saccade of ${AMPS[0]}°–${AMPS.at(-1)}° makes it grow`;
    default: return `none in ${AMPS[0]}°–${AMPS.at(-1)}°`;
  }
}

function drawSweepCharts() {
  if (!cur.ok) return;
  const pf = energyPrefix();
  sweep.drawnVersion = sweep.version;
  sweep.drawnPrefix = pf.unit;
  const ms_ = sweep.models.length ? sweep.models : cur.models;
  const haveRows = ms_.some(m => sweep.rows[m] && sweep.rows[m].some(r => r));
  const idx = haveRows ? sweep.detachments.map((_, i) => i).filter(i => ms_.some(m => sweep.rows[m][i])) : [];
  const X = idx.map(i => sweep.detachments[i]);
  const many = ms_.length > 1;
  // frequencies against δ
  {
    const series = [];
    ms_.forEach((m, mi) => {
      const K = Math.min(8, Math.max(0, ...idx.map(i => (sweep.rows[m][i] ? sweep.rows[m][i].frequency_hz.length : 0))));
      for (let k = 0; k < K; k++) series.push({
        label: `f${k + 1}${many ? ' ' + MODEL_NAME[m] : ''}`, color: PALETTE[k % PALETTE.length], dash: DASHES[mi], width: 2,
        values: idx.map(i => (sweep.rows[m][i] ? sweep.rows[m][i].frequency_hz[k] : NaN)),
      });
    });
    if (!idx.length) {
      charts.freq.update({ x: [cur.inputs.detachment], series: cur.modes[0] ? cur.modes[0].modes.slice(0, 8).map(r => r.frequency_hz).map((f, k) => ({ label: `f${k + 1}`, color: PALETTE[k % PALETTE.length], values: [f], points: true })) : [] });
    } else charts.freq.update({ x: X, series });
  }
  // G max against δ
  {
    const series = [];
    ms_.forEach((m, mi) => AMPS.forEach((A, a) => series.push({
      label: `${A}°${many ? ' ' + MODEL_NAME[m] : ''}`, color: AMP_COLORS[a], dash: DASHES[mi], width: 2,
      values: idx.map(i => (sweep.rows[m][i] ? sweep.rows[m][i].g_max_j_m2[a] * pf.factor : NaN)),
    })));
    const crit = cur.results[0].energy.critical_j_m2 * pf.factor;
    series.push({ label: `critical 4γ (${pf.unit})`, color: '#000', dash: [6, 4], width: 1.5, values: (idx.length ? X : [cur.inputs.detachment]).map(() => crit) });
    charts.gmax.update({ x: idx.length ? X : [cur.inputs.detachment], yLabel: `G max (${pf.unit})`, series });
  }
  // threshold path
  {
    const series = [];
    ms_.forEach((m, mi) => {
      const acr = idx.map(i => (sweep.rows[m][i] ? sweep.rows[m][i].critical_amplitude_deg : NaN));
      const stab = sweep.stability[m] ? idx.map(i => sweep.stability[m][i]) : null;
      const name = many ? MODEL_NAME[m] + ' ' : '';
      if (!stab) {
        series.push({ label: `${name}A_cr (sweep running)`, color: '#777', width: 2, values: acr, points: true, pointSize: 5 });
        return;
      }
      const seg = j => { let s = stab[j]; if (s === 'none' && j + 1 < stab.length) s = stab[j + 1]; return s; };
      const part = cls => acr.map((a, j) => ((j > 0 && seg(j - 1) === cls && !Number.isNaN(acr[j - 1])) || (j + 1 < acr.length && seg(j) === cls && !Number.isNaN(acr[j + 1])) || (stab[j] === cls) ? a : NaN));
      const st = part('stable'), un = part('unstable');
      series.push({ label: `${name}A_cr stable (A_cr rises with δ)`, color: mi ? '#56B4E9' : '#0072B2', width: 3.5, values: st, points: true, pointSize: 5 });
      series.push({ label: `${name}A_cr unstable (A_cr falls with δ)`, color: mi ? '#CC79A7' : '#D55E00', width: 3.5, dash: [9, 5], values: un, points: true, pointSize: 5 });
      // critical amplitudes the solver could not classify (e.g. no finite neighbour): still shown
      const other = acr.map((a, j) => (Number.isFinite(a) && !Number.isFinite(st[j]) && !Number.isFinite(un[j]) ? a : NaN));
      if (other.some(Number.isFinite)) series.push({ label: `${name}A_cr (stability not determined)`, color: mi ? '#999' : '#555', width: 2, values: other, points: true, pointSize: 7 });
    });
    const crit = cur.results[0].energy.critical_j_m2;
    ms_.forEach((m, mi) => {
      const name = many ? MODEL_NAME[m] + ' ' : '';
      const cls = idx.map(i => rowClass(sweep.rows[m][i], crit));
      if (cls.includes('below')) series.push({ label: `${name}A_cr < ${AMPS[0]}° (grows at every amplitude)`, color: mi ? '#CC79A7' : '#D55E00', pointsOnly: true, pointSize: 6, values: cls.map(c => (c === 'below' ? AMPS[0] : NaN)) });
      if (cls.includes('above')) series.push({ label: `${name}A_cr > ${AMPS.at(-1)}° (no growth up to ${AMPS.at(-1)}°)`, color: mi ? '#56B4E9' : '#0072B2', pointsOnly: true, pointSize: 6, values: cls.map(c => (c === 'above' ? AMPS.at(-1) : NaN)) });
    });
    charts.threshold.update({
      x: idx.length ? X : [cur.inputs.detachment], series: idx.length ? series : [{ label: 'A_cr (sweep pending)', color: '#777', values: [NaN] }],
      meta: { amplitudes_deg: AMPS, stability: sweep.stability, progression: sweep.progression, detachments: X },
    });
  }
  for (const [id, has] of [['plot-freq', idx.length], ['plot-gmax', idx.length], ['plot-threshold', idx.length]]) $(id).dataset.rows = String(has);
}

// Shade the region above the first model's A_cr curve: saccades there make the detachment grow.
function drawGrowthRegion(u) {
  if (u.data.length < 2 || u.data[0].length < 2) return;
  const xs = u.data[0];
  const ys = xs.map((_, i) => { for (let s = 1; s < u.data.length; s++) { const y = u.data[s][i]; if (y != null) return y; } return null; });
  const ctx = u.ctx, { top } = u.bbox, dpr = devicePixelRatio;
  ctx.save();
  ctx.fillStyle = 'rgba(213, 94, 0, 0.09)';
  let run = [];
  const flush = () => {
    if (run.length > 1) {
      ctx.beginPath();
      ctx.moveTo(u.valToPos(run[0][0], 'x', true), top);
      for (const [x, y] of run) ctx.lineTo(u.valToPos(x, 'x', true), u.valToPos(y, 'y', true));
      ctx.lineTo(u.valToPos(run.at(-1)[0], 'x', true), top);
      ctx.closePath(); ctx.fill();
    }
    run = [];
  };
  xs.forEach((x, i) => (ys[i] == null ? flush() : run.push([x, ys[i]])));
  flush();
  const valid = xs.map((x, i) => [x, ys[i]]).filter(p => p[1] != null);
  if (valid.length) {
    const [x, y] = valid[Math.floor(valid.length / 2)];
    ctx.fillStyle = '#8a3300';
    ctx.font = `italic ${(theme.big ? 18 : 13) * dpr}px system-ui, sans-serif`;
    ctx.textAlign = 'center';
    ctx.fillText('↑ detachment grows', u.valToPos(x, 'x', true), top + 18 * dpr);
    ctx.fillStyle = '#0a5d3a';
    ctx.fillText('↓ no growth', u.valToPos(x, 'x', true), u.bbox.top + u.bbox.height - 8 * dpr);
  }
  ctx.restore();
}

function drawThresholdOverlay(u, ctx) {
  const d = cur.inputs.detachment, A = cur.inputs.amplitude_deg;
  // predicted progression
  (sweep.models.length ? sweep.models : cur.models).forEach((m, i) => {
    const p = progression.results[m];
    if (!p || p.key !== progressionKey()) return;
    if (p.error) return;
    const r = p.result, yy = A + i * 1.2, col = i ? '#666' : '#222';
    if (r.reason !== 'no growth' && r.stopped_at !== d) {
      arrow(ctx, u, d, yy, r.stopped_at, yy, { color: col, width: 3, dash: i ? [6, 4] : [] });
      for (const x of r.detachment) marker(ctx, u, x, yy, { color: col, size: 2.5 });
      marker(ctx, u, r.stopped_at, yy, { color: col, size: 3, label: (sweep.models.length > 1 ? MODEL_NAME[m] + ': ' : '') + r.reason });
    }
  });
  const grows = cur.results.some(r => r.energy.propagates);
  marker(ctx, u, d, A, { color: '#000', fill: grows, size: 8, label: `now (δ ${fmt(d, 3)}, ${fmt(A, 3)}°)` });
}

// ---------------------------------------------------------------- progression (worker)
const progression = { worker: null, busy: false, id: 0, results: {}, rows: {}, timer: 0 };
function progressionKey() { return JSON.stringify([sweepBase(), cur.models, cur.inputs.detachment, cur.inputs.amplitude_deg]); }
function scheduleProgression() {
  clearTimeout(progression.timer);
  progression.timer = setTimeout(runProgression, 400);
}
function runProgression() {
  const key = progressionKey();
  if (progression.lastKey === key) return;
  progression.lastKey = key;
  if (progression.worker && progression.busy) { progression.worker.terminate(); progression.worker = null; }
  if (!progression.worker) progression.worker = new Worker(new URL('./sweep-worker.js', import.meta.url), { type: 'module' });
  const id = ++progression.id;
  progression.busy = true;
  $('progression-text').textContent = 'Predicting the progression from the current state…';
  const ms_ = cur.models.slice();
  progression.worker.onmessage = ev => {
    const msg = ev.data;
    if (msg.id !== id) return;
    if (msg.type === 'row-now') {
      progression.rows[msg.model] = { key, row: msg.row, error: msg.error };
      drawSummary();
    } else if (msg.type === 'progression') {
      progression.results[msg.model] = { key, result: msg.result, error: msg.error };
    } else if (msg.type === 'done' || msg.type === 'error') {
      progression.busy = false;
      progressionText(ms_, key, msg.type === 'error' ? msg.error.message : null);
      charts.threshold.redrawOverlay();
    }
  };
  progression.worker.onerror = e => { progression.busy = false; $('progression-text').textContent = 'Progression worker failed: ' + (e.message || 'could not load'); };
  progression.worker.postMessage({ type: 'progression', id, module: wasmModule, jobs: ms_.map(m => ({ model: m, inputs: inputsFor(m, cur.inputs) })), amplitudes: AMPS });
}
function progressionText(ms_, key, err) {
  if (err) { $('progression-text').textContent = 'Progression: ' + err; return; }
  const i = cur.inputs;
  const parts = ms_.map(m => {
    const p = progression.results[m];
    if (!p || p.key !== key) return '';
    if (p.error) return `${MODEL_NAME[m]}: ${p.error.message}`;
    const r = p.result;
    if (r.reason === 'no growth') return `${MODEL_NAME[m]}: at A = ${i.amplitude_deg}° a detachment of δ = ${i.detachment} does not grow.`;
    const why = r.reason === 'arrest' ? 'then stops (arrest: A_cr rises above the saccade amplitude)' : 'all the way to the vitreous base';
    return `${MODEL_NAME[m]}: repeated ${i.amplitude_deg}° saccades grow the detachment from δ = ${i.detachment} to δ = ${fmt(r.stopped_at, 3)} (${(r.stopped_at * i.eye_radius_mm).toFixed(2)} mm), ${why}.`;
  });
  $('progression-text').textContent = 'Predicted progression — ' + parts.filter(Boolean).join(' ');
}

// ---------------------------------------------------------------- export
function doExport(what, kind) {
  if (what === 'eye') {
    const q = state.quantity;
    const when = state.show === 'response' ? `t = ${fmtMs(currentTime())}` : `mode ${state.show + 1}`;
    exportEyeViews(eyeViews, { title: `Eye section: ${QUANT[q].name}, ${when}`, subtitle: subtitle(), filename: `eye-${q}`, kind, extra: { inputs: cur.inputs, time_s: currentTime(), show: state.show } });
    return;
  }
  const c = charts[what];
  if (!c) return;
  if (kind === 'png') c.exportPng(); else if (kind === 'csv') c.exportCsv(); else c.exportJson();
}

// ---------------------------------------------------------------- boot
async function boot() {
  const t0 = performance.now();
  try {
    const mod = await import('../pkg/vitreous.js');
    // compile once and hand the module to every worker (a worker then instantiates without compiling)
    const url = new URL('../pkg/vitreous_bg.wasm', import.meta.url);
    try { wasmModule = await WebAssembly.compileStreaming(fetch(url)); }
    catch { wasmModule = await WebAssembly.compile(await (await fetch(url)).arrayBuffer()); }
    await mod.default({ module_or_path: wasmModule });
    v = mod;
  } catch (e) {
    banner(`The solver could not be loaded (www/pkg/vitreous.js): ${e.message}. Build it with scripts/build-wasm.sh (or start the page with scripts/serve.sh).`);
    return;
  }
  app.perf.wasmInitMs = performance.now() - t0;
  for (const name of ['defaultInputs', 'checkInputs', 'Solver', 'thresholdRow', 'thresholdStability', 'progression', 'detachmentRange']) {
    if (typeof v[name] !== 'function') { banner(`The solver module lacks the export “${name}” that docs/API.md promises.`); return; }
  }
  defaults = v.defaultInputs();
  state.inputs = clone(defaults);
  readUrl();
  buildAdvanced();
  syncControls();
  wireControls();
  makeCharts();
  update(LEVEL.SOLVER);
}

boot();
