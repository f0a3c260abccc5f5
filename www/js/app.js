// @ts-check
// The page's controller: state (state.js) → the compute pipeline (compute.js) → the views
// (views.js, eye-section.js, answers.js), one update at a time; a change asks for the cheapest
// level that covers it (state.js LEVEL): TIME (field only) < AMPLITUDE (saccade, response, G and
// the field) < SOLVER (a new basis). Also the busy bar, the share link and the exports. The
// controls (controls.js), present mode (present.js), playback (playback.js), the input problems
// (problems.js) and the dialogs (dialogs.js) each have a module of their own.
import { Catalog, clone, differingInputs, getPath, setPath, plainProblem } from './catalog.js';
import { readQuery, toQuery, LEVEL } from './state.js';
import { Compute } from './compute.js';
import { Sweeps } from './sweeps.js';
import { fmt } from './charts.js';
import { exportEyeViews } from './eye-view.js';
import { makeCharts, drawSaccade, drawModal, drawEnergy, drawTraction, drawSweepCharts, drawProgression, energyPrefix } from './views.js';
import { CardAnswers, readVerdicts } from './answers.js';
import { drawEye, eyeAsk, updateModeSelect } from './eye-section.js';
import { Playback } from './playback.js';
import { inputProblems, showProblems, showUrlProblems } from './problems.js';
import { buildControls, syncControls, wireControls, updateDeltaUi } from './controls.js';
import { applyPresent, fitPresent, refitPresentSoon, wirePresent } from './present.js';
import { buildGallery, buildBelieve, buildDeck } from './dialogs.js';
import { initGlossary, openGlossary } from './glossary.js';
import { loadData } from './platform.js';
import { installTestHook } from './test-hook.js';
import { byId, queryAll, copyLink } from './dom.js';

/** @typedef {typeof import('../pkg/vitreous.js')} Wasm */
/** @typedef {import('./catalog.js').Inputs} Inputs */
/** @typedef {import('./compute.js').Backend} Backend */
/** @typedef {import('./compute.js').Results} Results */
/** @typedef {import('./state.js').State} State */
/** @typedef {import('./state.js').UrlProblem} UrlProblem */
/** @typedef {import('./views.js').Charts} Charts */
/** @typedef {import('./eye-view.js').EyeView} EyeView */

/** One shown model: its basis and its results at the shown amplitude. @typedef {{model: string, backend: Backend, res: Results}} Shown */

/**
 * What is on screen: the last inputs that computed and their results.
 * @typedef {object} OnScreen
 * @property {boolean} ok                  whether anything computed yet
 * @property {Inputs} inputs
 * @property {string[]} models
 * @property {Shown[]} shown
 * @property {[number, Results[]][] | null} family   other amplitudes' results (the family curves), per shown model
 * @property {number[] | null} heldLimits  the held colour scale [lo, hi]
 */

/**
 * One update's timing, for the test hook and the benchmark.
 * @typedef {{level: number, ms: number, marks: Record<string, number>, msWithDraw?: number}} UpdateRecord
 */

export class App {
  /**
   * @param {Wasm} v the instantiated solver module
   * @param {WebAssembly.Module} module its compiled form (for the workers)
   */
  constructor(v, module) {
    this.v = v;
    this.cat = new Catalog(v.catalog(), v.configure);
    /** @type {{updates: UpdateRecord[], count: number, last: UpdateRecord | null, wasmInitMs: number, loadMs: number, firstUpdateMs: number, sweepMs: number}} */
    this.perf = { updates: [], count: 0, last: null, wasmInitMs: 0, loadMs: 0, firstUpdateMs: 0, sweepMs: 0 };
    /** @type {{fieldCalls: number, sweepsStarted: number}} */
    this.stats = { fieldCalls: 0, sweepsStarted: 0 };
    /** @type {string[]} uncaught errors and rejections (the test hook's) */
    this.errors = [];
    this.ready = false;
    /** @type {Map<string, string>} text that is not a number, per field */
    this.parseErrors = new Map();
    const { state, problems } = readQuery(this.cat, location.search, i => v.checkInputs(i), i => v.detachmentRange(i));
    /** @type {State} */
    this.state = state;
    /** the amplitude slider's end */
    this.ampMax = this.probeAmplitudeLimit();
    if (state.inputs.amplitude_deg > this.ampMax) {
      problems.push({ key: 'A', raw: String(state.inputs.amplitude_deg), message: `Saccade amplitude A: ${state.inputs.amplitude_deg}° is beyond ${this.ampMax}°, where the saccade law stops giving a saccade that moves one way.` });
      state.inputs.amplitude_deg = this.cat.defaults.amplitude_deg;
    }
    /** @type {UrlProblem[]} what the share link had that the page cannot use */
    this.urlProblems = problems;
    this.compute = new Compute(v, module, {
      slow: m => this.state.view.compute === 'worker' || this.cat.slow(m),
      onStage: (model, stage) => this.onStage(model, stage),
    });
    this.sweeps = new Sweeps({
      module, heavy: m => this.cat.slow(m), range: inp => v.detachmentRange(inp), stability: (ds, acr) => v.thresholdStability(ds, acr), stats: this.stats, inputsFor: (m, inp) => this.inputsFor(m, inp),
      basis: inp => this.compute.basis(inp, false),
      onRows: () => { this.drawSweepsSoon(); this.card.renderSoon(); },
      onDone: () => { this.perf.sweepMs = this.sweeps.ms; this.drawSweepsNow(); this.card.render(); refitPresentSoon(this); },
      onProgression: () => { drawProgression(this); this.charts.threshold.redrawOverlay(); this.card.render(); },
    });
    /** @type {OnScreen} */
    this.cur = { ok: false, inputs: clone(state.inputs), models: [], shown: [], family: null, heldLimits: null };
    this.card = new CardAnswers(this);
    this.playback = new Playback(this);
    /** @type {import('./result-card.js').UncertaintyFile | null} */
    this.uncertainty = null;
    /** @type {EyeView[]} */
    this.eyeViews = [];
    this.pending = 0; this.raf = 0; this.solveTimer = 0; this.running = false; this.urlTimer = 0; this.gen = 0; this.sweepTimer = 0;
    /** Whether a shown figure is waiting on a basis being built (the global busy bar's only reason). */
    this.waitingForBasis = false;
    /** the last worker build's progress line */
    this.stageText = '';
    /** @type {Map<string, number>} the last number each typed field held (for `follow`) */
    this.lastValid = new Map();
    this.charts = makeCharts(this);
  }

  // ---------------------------------------------------------------- start
  async start() {
    const state = this.state;
    showUrlProblems(this);
    this.uncertainty = /** @type {import('./result-card.js').UncertaintyFile | null} */ (await loadData('uncertainty.json'));
    this.card.verdicts = readVerdicts(await loadData('verdicts.json'));
    await this.sweeps.loadTables(this.cat.models.map(m => m.name));
    // the verdict now when a precomputed one answers these inputs: before the controls, the
    // figures and their basis (a first visit on a slow line waits for none of them)
    this.card.render();
    buildControls(this);
    syncControls(this);
    wireControls(this);
    wirePresent(this);
    this.wireToolbar();
    for (const [k, r] of Object.entries(state.view.zoom)) { const c = this.chart(k); if (c) c.zoom = r; }
    initGlossary();
    buildGallery(this);
    buildBelieve(this);
    buildDeck(this);
    installTestHook(this);
    applyPresent(this, state.view.present);
    await this.update(LEVEL.SOLVER);
    if (state.view.fig && !state.view.present) byId('card-' + state.view.fig).scrollIntoView({ block: 'start' });
  }

  /** The largest amplitude (0.5° steps) whose saccade the law can make: the slider's end. */
  probeAmplitudeLimit() {
    const spec = this.cat.byKey.get('amplitude_deg');
    const hi0 = spec && 'max' in spec && spec.max != null ? spec.max : 90;
    let s;
    try { s = new this.v.Solver(this.cat.defaults); } catch { return hi0; }
    const solver = s;
    /** @param {number} A */
    const ok = A => { try { solver.saccade(A); return true; } catch { return false; } };
    let lo = this.cat.fitRange().max, hi = hi0;
    if (ok(hi)) { s.free(); return hi; }
    while (hi - lo > 0.5) { const m = (lo + hi) / 2; if (ok(m)) lo = m; else hi = m; }
    s.free();
    return Math.floor(lo * 2) / 2;
  }

  /** The toolbar's buttons and the dialogs' open and close buttons. */
  wireToolbar() {
    byId('share').addEventListener('click', () => { this.writeUrl(true); copyLink(location.href, byId('share-status')); });
    for (const b of queryAll('[data-export]', HTMLElement)) b.addEventListener('click', () => { const [what, kind] = (b.dataset.export || '').split(':'); this.doExport(what, kind); });
    byId('build-cancel').addEventListener('click', () => { this.compute.cancelBuilds(); this.busy(''); });
    byId('glossary-btn').addEventListener('click', () => openGlossary());
    byId('gallery-btn').addEventListener('click', () => byId('gallery', HTMLDialogElement).showModal());
    byId('believe-btn').addEventListener('click', () => byId('believe', HTMLDialogElement).showModal());
    document.addEventListener('click', e => {
      const t = e.target instanceof Element ? e.target : null;
      if (!t) return;
      const c = t.closest('[data-close]'), d = c && c.closest('dialog'); if (d) d.close();
      const o = t.closest('[data-open]'); if (o instanceof HTMLElement && o.dataset.open) byId(o.dataset.open, HTMLDialogElement).showModal();
    });
  }

  // ---------------------------------------------------------------- helpers
  /** @param {string} m @param {Inputs} [base] */
  inputsFor(m, base = this.state.inputs) { return this.cat.inputsFor(m, base); }
  /** The figures' context line: the models a figure holds (default: every shown one) and the inputs. @param {string[]} [models] */
  subtitle(models = this.cur.models) {
    const i = this.cur.inputs;
    const damping = i.damping_law === 'sls' ? `standard linear solid τ = ${i.relaxation_time_s} s, g∞ = ${i.long_term_ratio}` : `μ = ${i.damping}`;
    return `${models.map(m => this.cat.modelLabel(m)).join(' & ')}; A = ${fmt(i.amplitude_deg, 4)}°, δ = ${fmt(i.detachment, 4)} (${(i.detachment * i.eye_radius_mm).toFixed(2)} mm); R̄ = ${i.eye_radius_mm} mm, d̄₀ = ${i.lens_distance_mm} mm, Ḡ₁ = ${i.shear_modulus_pa} Pa, Ḡ₂ = ${i.detached_shear_modulus_pa} Pa, ρ̄ = ${i.density_kg_m3} kg/m³, ν = ${i.poisson}, ${damping}, γ = ${i.bond_energy_j_m2} J/m²`;
  }

  // ---------------------------------------------------------------- scheduling
  /** Asks for an update at `level` (merged with pending ones; one frame later, or after a pause for a new basis). @param {number} level */
  schedule(level) {
    this.pending = Math.max(this.pending, level);
    const onWorkers = level === LEVEL.AMPLITUDE && this.prefetch();
    if (this.running) return;
    if (this.pending >= LEVEL.SOLVER && !this.parseErrors.size && !this.basesCached()) {
      // a new basis: wait until the slider has been still a moment (no stutter while dragging δ)
      if (this.raf) { cancelAnimationFrame(this.raf); this.raf = 0; }
      clearTimeout(this.solveTimer);
      this.busy('computing the modal basis…');
      this.solveTimer = window.setTimeout(() => { this.solveTimer = 0; this.raf = requestAnimationFrame(() => this.runPending()); }, 150);
      return;
    }
    if (this.raf || this.solveTimer) return;
    // An update that waits on workers only starts now: waiting for the next frame first would put
    // that frame's rendering between the worker's answer and its drawing (the update is one at a
    // time, so a drag still follows the workers' pace)
    if (onWorkers) this.runPending();
    else this.raf = requestAnimationFrame(() => this.runPending());
  }
  /**
   * A new amplitude's results asked of the shown models' workers at once (the update takes the
   * same answers), when only the amplitude differs from what is shown. True when every shown model
   * computes in a worker. @returns {boolean}
   */
  prefetch() {
    const cur = this.cur, inputs = this.state.inputs;
    if (!cur.ok || this.state.models.join() !== cur.models.join() || inputProblems(this).length) return false;
    if (differingInputs(this.cat, inputs, cur.inputs, ['amplitude_deg']).length) return false;
    cur.shown.forEach((s, i) => s.backend.prefetch(inputs.amplitude_deg, i === 0 ? eyeAsk(this, s.backend) : null));
    return cur.shown.every(s => s.backend.where === 'worker');
  }
  /**
   * The shown workers compute the amplitudes one slider step either side of the one on screen
   * ahead of time (Backend.speculate): the steps an arrow key or a slow drag takes next.
   */
  speculate() {
    const el = byId('amp-range', HTMLInputElement), A = this.cur.inputs.amplitude_deg;
    const step = Number(el.step), lo = Number(el.min), hi = Number(el.max), k = (A - lo) / step;
    const near = [lo + step * (Math.ceil(k - 1e-9) - 1), lo + step * (Math.floor(k + 1e-9) + 1)].filter(x => x >= lo && x <= hi);
    this.cur.shown.forEach((s, i) => s.backend.speculate(near, i === 0 ? eyeAsk(this, s.backend) : null));
  }
  runPending() { this.raf = 0; const l = this.pending; this.pending = 0; if (l) this.update(l); }
  basesCached() {
    try { return this.state.models.every(m => this.compute.isCached(this.inputsFor(m), this.state.view.compute === 'worker')); } catch { return false; }
  }
  /** The busy bar with `text`, or hidden (''). @param {string} text */
  busy(text) {
    const b = byId('busy');
    b.hidden = !text;
    if (text) byId('busy-text').textContent = text;
    byId('build-cancel').hidden = !this.compute.busy;
    document.body.classList.toggle('computing', !!text);
  }
  /**
   * The inputs that follow `field` (the catalog's `follows`: Ḡ₂ follows Ḡ₁) take its new value
   * while they still hold its old one, i.e. unless they were given a value of their own: the rule
   * the command line applies to its flags. Their controls show it.
   * @param {string} field @param {unknown} before @param {number} value
   */
  follow(field, before, value) {
    for (const spec of this.cat.inputs) {
      if (spec.follows !== field || getPath(this.state.inputs, spec.key) !== before) continue;
      setPath(this.state.inputs, spec.key, value);
      const el = document.querySelector(`#adv-fields [data-field="${spec.key}"]`);
      if (el instanceof HTMLInputElement) el.value = String(value);
    }
  }
  /** A worker build's progress. @param {string} model @param {string} stage */
  onStage(model, stage) {
    this.stageText = `${this.cat.modelLabel(model)}: ${stage}`;
    // The global bar is for a figure waiting on its basis; the card's own background builds show
    // "computing…" in their rows only (the bar stayed up after every answer had arrived).
    if (this.waitingForBasis && this.compute.busy) this.busy(this.stageText + '…');
    this.card.onStage(model, stage);
  }

  // ---------------------------------------------------------------- the update
  /** @param {number} level */
  async update(level) {
    if (this.running) { this.pending = Math.max(this.pending, level); return; }
    this.running = true;
    try { await this.updateOnce(level); }
    catch (e) { this.errors.push(String(e && e.stack || e)); console.error(e); }
    finally {
      this.running = false;
      if (this.pending) { const l = this.pending; this.pending = 0; this.schedule(l); }
    }
  }

  /** @param {number} level */
  async updateOnce(level) {
    const t0 = performance.now();
    const gen = ++this.gen;
    const problems = inputProblems(this);
    if (problems.length) { this.busy(''); showProblems(this, problems); this.writeUrl(); return; }
    showProblems(this, []);
    /** @type {Record<string, number>} */
    const marks = { validate: performance.now() - t0 };
    /** @param {string} name */
    const mark = name => { marks[name] = performance.now() - t0; };
    const first = !this.cur.ok;
    // the inputs this update computes: the controls may move while it waits on a worker (the
    // next update takes those), and what it shows must name the inputs of its own answers
    const inputs = clone(this.state.inputs);
    const models = this.state.models.slice();
    const solverChanged = level >= LEVEL.SOLVER || first || models.join() !== this.cur.models.join();
    const worker = this.state.view.compute === 'worker';
    /** @type {{model: string, backend: Backend, res?: Results}[]} */
    let shown = this.cur.shown;
    const A = inputs.amplitude_deg;
    if (solverChanged) {
      let backends;
      try {
        this.compute.pin(models.map(m => this.inputsFor(m, inputs)), worker);
        const got = models.map(m => this.compute.basis(this.inputsFor(m, inputs), worker));
        if (got.some(b => b instanceof Promise)) { this.busy(this.stageText ? this.stageText + '…' : 'building the modal basis in a worker…'); }
        this.waitingForBasis = true;
        try { backends = await Promise.all(got); } finally { this.waitingForBasis = false; }
      } catch (e) {
        this.busy('');
        if (e && e.cancelled) { this.revert('Cancelled: the new inputs were not computed.'); return; }
        showProblems(this, [plainProblem(this.cat, { field: e.field || null, message: e.message }, inputs)], 'The solver rejected these inputs');
        this.writeUrl();
        return;
      }
      if (gen !== this.gen) return;
      const built = backends;
      shown = models.map((m, i) => ({ model: m, backend: built[i] }));
      mark('solver');
    }
    this.busy('');
    if (solverChanged || level >= LEVEL.AMPLITUDE) {
      /** @type {Shown[]} */
      let withResults;
      try {
        const res = await Promise.all(shown.map((s, i) => s.backend.results(A, i === 0 ? eyeAsk(this, s.backend) : null)));
        withResults = shown.map((s, i) => ({ ...s, res: res[i] }));
        this.cur.family = this.state.view.family ? await Promise.all([10, 20, 30, 40, 50].filter(x => x !== A).map(async x => /** @type {[number, Results[]]} */ ([x, await Promise.all(withResults.map(s => s.backend.results(x)))]))) : null;
      } catch (e) {
        showProblems(this, [plainProblem(this.cat, { field: e.field || 'amplitude_deg', message: e.message }, inputs)]);
        return;
      }
      if (gen !== this.gen) return;
      this.cur.ok = true;
      this.cur.shown = withResults;
      this.cur.models = models;
      this.cur.inputs = inputs;
      this.playback.computeEnd();
      mark('compute');
      if (solverChanged) { updateModeSelect(this); updateDeltaUi(this); }
      drawSaccade(this); drawModal(this); drawEnergy(this); drawTraction(this);
      // the card's text follows in the next task (computeAnswers), outside the redraw budget
      if (first) this.card.render();
      const sw = this.sweeps;
      if (solverChanged || sw.drawnVersion !== sw.version || sw.drawnPrefix !== energyPrefix(this).unit) this.drawSweepsNow();
      else {  // the frequencies do not depend on A
        this.charts.gmax.redrawOverlay();
        this.charts.bond.redrawOverlay();
        const u = this.charts.threshold.u, y = u && u.scales.y;
        if (u && y && y.max != null && Math.max(55, A + 5) !== Math.max(55, y.max)) u.setData(u.data);
        else this.charts.threshold.redrawOverlay();
      }
      const cardModels = this.card.models();
      this.sweeps.scheduleProgression(this.cur.inputs, cardModels, cardModels.filter(m => !this.cat.slow(m) || models.includes(m)));
      mark('charts');
      // uPlot draws what setData gave it in microtasks: let them run here, so that the marks part
      // the charts' drawing from the eye section's work
      await null;
      mark('drawn');
    }
    this.playback.updateUi();
    await drawEye(this, gen);
    mark('eye');
    if (level < LEVEL.AMPLITUDE && !solverChanged) { this.charts.saccade.redrawOverlay(); this.charts.modal.redrawOverlay(); this.charts.energy.redrawOverlay(); }
    this.sweeps.schedule(this.cur.inputs, models, this.state.view.sweepN, this.state.view.freqSym !== 'all');
    this.writeUrl();
    // a caption that grew (e.g. the negative-G sentence) moves the figure down: fit it again
    if (this.state.view.present && level >= LEVEL.AMPLITUDE && fitPresent(this)) { this.resizeCharts(); refitPresentSoon(this); }
    const dt = performance.now() - t0;
    /** @type {UpdateRecord} */
    const rec = { level, ms: dt, marks, msWithDraw: undefined };
    // uPlot draws in a microtask after setData: this one runs after those, before the frame is painted
    queueMicrotask(() => { rec.msWithDraw = performance.now() - t0; });
    this.perf.last = rec;
    this.perf.updates.push(rec);
    this.perf.count++;
    if (this.perf.updates.length > 200) this.perf.updates.shift();
    if (solverChanged || level >= LEVEL.AMPLITUDE) { setTimeout(() => this.card.compute(), 0); if (!this.playback.playing) this.speculate(); }
    if (first && !this.ready) {
      this.perf.loadMs = performance.now();
      this.perf.firstUpdateMs = dt;
      this.ready = true;
      document.body.dataset.ready = '1';
    }
  }

  /** After a cancelled build: back to the inputs on screen. @param {string} why */
  revert(why) {
    if (this.cur.ok) { this.state.inputs = clone(this.cur.inputs); this.state.models = this.cur.models.slice(); syncControls(this); }
    const note = byId('stale-note');
    note.hidden = false;
    note.textContent = why + (this.cur.ok ? ' Showing the results for the inputs before the change; the controls are back to them.' : '');
    this.writeUrl();
  }

  /** The chart of that name (a link's zoom key, an export button's), if there is one. @param {string} name */
  chart(name) { return Object.hasOwn(this.charts, name) ? this.charts[/** @type {keyof Charts} */ (name)] : undefined; }

  /** Every chart to its container's size (after a change of the layout). */
  resizeCharts() { for (const c of Object.values(this.charts)) c.resize(); }

  drawSweepsSoon() {
    if (this.sweepTimer) return;
    this.sweepTimer = window.setTimeout(() => this.drawSweepsNow(), 120);
  }

  /** Draws the sweep charts now; a draw still pending from drawSweepsSoon would only repeat it
   * (and, fired after the sweep is done, repaint charts whose data did not change). */
  drawSweepsNow() {
    window.clearTimeout(this.sweepTimer);
    this.sweepTimer = 0;
    drawSweepCharts(this);
  }

  // ---------------------------------------------------------------- share link, export, zoom
  /** Sets the whole state from a share-link query without reloading (gallery links, the test hook). @param {string} q */
  applyQuery(q) {
    if (this.playback.playing) this.playback.toggle();
    const { state, problems } = readQuery(this.cat, '?' + q, i => this.v.checkInputs(i), i => this.v.detachmentRange(i));
    this.parseErrors.clear();
    this.state.inputs = state.inputs; this.state.models = state.models; this.state.view = state.view;
    this.urlProblems = problems; showUrlProblems(this);
    this.cur.heldLimits = null;
    for (const [k, c] of Object.entries(this.charts)) c.zoom = state.view.zoom[k] || null;
    history.replaceState(null, '', location.pathname + '?' + q);
    syncControls(this);
    applyPresent(this, state.view.present);
    this.schedule(LEVEL.SOLVER);
    const fig = state.view.fig;
    if (!state.view.present && fig) setTimeout(() => byId('card-' + fig).scrollIntoView({ block: 'start' }), 50);
  }
  /** Another case as a new history entry (Back returns to the one before), set in place. @param {string} q */
  visit(q) {
    try { history.pushState(null, '', location.pathname + '?' + q); } catch { /* file:// in some browsers */ }
    this.applyQuery(q);
  }
  /** A chart's zoom (null: back to its default range), kept in the link. @param {string} name @param {[number, number] | null} r */
  setZoom(name, r) { if (r) this.state.view.zoom[name] = r; else delete this.state.view.zoom[name]; this.writeUrl(); }
  /** The state into the address bar: now, or after the changes have paused. */
  writeUrl(now = false) {
    clearTimeout(this.urlTimer);
    const write = () => { try { history.replaceState(null, '', location.pathname + '?' + toQuery(this.cat, this.state) + location.hash); } catch { /* file:// in some browsers */ } };
    if (now) write(); else this.urlTimer = window.setTimeout(write, 150);
  }
  /** An export button: `what` a chart's name or 'eye', `kind` png, svg, csv or json. @param {string} what @param {string} kind */
  doExport(what, kind) {
    if (what === 'eye') {
      const q = this.state.view.quantity, t = this.playback.currentTime();
      const v0 = this.eyeViews[0], c0 = v0 && v0.c;
      const mode = !!(c0 && c0.field && c0.field.unit === '1');
      const qi = this.cat.quantity(q);
      exportEyeViews(this.eyeViews, { title: `Eye section: ${qi ? qi.label : q}, ${mode ? 'mode shape' : `t = ${(t * 1000).toFixed(1)} ms`}`, subtitle: this.subtitle(), filename: `eye-${q}`, kind, time_s: mode ? null : t, extra: { inputs: this.cur.inputs, show: this.state.view.show } });
      return;
    }
    const c = this.chart(what);
    if (!c) return;
    if (kind === 'png') c.exportPng(); else if (kind === 'svg') c.exportSvg(); else if (kind === 'csv') c.exportCsv(); else c.exportJson();
  }
}
