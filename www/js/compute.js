// @ts-check
// The compute pipeline's back ends and caches. A modal basis depends on the inputs without the
// saccade, the bond energy and the damping (the solver's own rule: `basisKey`, `Solver.adopt`);
// the page keeps one per such input set (LRU), and a what-if in those inputs takes the cached
// basis instead of building one. A fast model (1–15 ms) is built on the
// main thread and answers synchronously; a slow one (ModelInfo.slow / converged, e.g. finite
// elements, up to ~1 s) is built in its own worker (solver-worker.js), with a progress line and
// cancel, and answers asynchronously. Callers `await` either kind.
import { makeWorker } from './platform.js';
import { clone } from './catalog.js';

/** @typedef {import('./catalog.js').Inputs} Inputs */
/** @typedef {import('../pkg/vitreous.js').GeometryReport} GeometryReport */
/** @typedef {import('../pkg/vitreous.js').ModeTable} ModeTable */
/** @typedef {import('../pkg/vitreous.js').FieldFrameWithPositions} FieldFrame */
/** @typedef {import('../pkg/vitreous.js').Quantity} Quantity */
/** @typedef {import('./messages.js').SolverWorkerRequest} SolverWorkerRequest */
/** @typedef {import('./messages.js').SolverWorkerMessage} SolverWorkerMessage */
/** The solver worker's reply to each kind of request. @typedef {{build: import('./messages.js').BuiltMessage, adopt: import('./messages.js').AdoptedMessage, results: import('./messages.js').ResultsMessage, field: import('./messages.js').FieldMessage, gmax: import('./messages.js').GMaxMessage, energy: import('./messages.js').EnergyMessage, 'other-family': import('./messages.js').OtherFamilyMessage, family: never}} Replies */
/** @typedef {{sac: import('../pkg/vitreous.js').SaccadeReport, resp: import('../pkg/vitreous.js').ResponseReport, energy: import('../pkg/vitreous.js').EnergyReleaseReport, traction: import('../pkg/vitreous.js').TractionReport}} Results */

/**
 * Wall points and instants of the page's traction profile (the CLI's defaults are 181 and 200):
 * 134 instants are every third of the 400 that G(t) samples, so the solver marches the modes'
 * states once for both (ModalResponse::along_window).
 */
export const TRACTION_POINTS = 121, TRACTION_SAMPLES = 134;

/**
 * A worker's answers kept per basis: the amplitude on screen, the two the slider steps to from
 * it (WorkerBackend.speculate) and the last ones left (≈ 0.6 MB each for the physical
 * configuration, its field included).
 */
const MEMO_AMPLITUDES = 6;
/**
 * How long the page must be still before a worker computes the neighbouring steps: longer than
 * the gaps between a drag's input events (one frame) and a held key's repeats (≈ 33 ms), so a
 * drag's own requests never queue behind a speculation.
 */
const SPECULATION_DELAY_MS = 150;

/**
 * @typedef {object} Backend
 * @property {'main' | 'worker'} where
 * @property {GeometryReport} geometry
 * @property {ModeTable} modes
 * @property {number} buildMs
 * @property {string} inputsKey  the inputs it has adopted (JSON): what its results are for
 * @property {(A: number, ask?: import('./messages.js').FieldAsk | null) => Results | Promise<Results>} results
 *   `ask`: the field the eye section will want next at A, if known (a worker sends it with the
 *   results, and `field` then answers it without a round trip; this thread ignores it)
 * @property {(A: number, ask: import('./messages.js').FieldAsk | null) => void} prefetch  asks for A's
 *   results at once where that overlaps other work (a worker computes while the page waits for its
 *   frame; the update then takes the same answer); this thread computes them in the update instead
 * @property {(amplitudes: number[], ask: import('./messages.js').FieldAsk | null) => void} speculate
 *   computes these amplitudes' results (the slider's neighbouring steps) once the page has been
 *   still a moment, so that a step there finds them in (a worker only: on this thread they would
 *   block the input they were meant to speed up)
 * @property {(A: number) => import('../pkg/vitreous.js').EnergyReleaseReport | Promise<import('../pkg/vitreous.js').EnergyReleaseReport>} energy  G(t) alone at A
 *   (from the results when they are in; the result card's other models need no more)
 * @property {(A: number, t: number, q: string, nr: number, nphi: number) => FieldFrame | Promise<FieldFrame>} field
 * @property {(k: number, q: string, nr: number, nphi: number) => FieldFrame | Promise<FieldFrame>} modeField
 * @property {(amplitudes: number[]) => number[] | Promise<number[]>} gMaxRow  G max (J/m²) at each
 *   amplitude: the threshold row at this basis's δ, a G(t) curve each (≈ 0.5 ms for fe), no new basis
 * @property {(inputs: Inputs) => void} adopt
 * @property {() => void} free
 */



/** A Solver on this thread. */
class MainBackend {
  /** @param {typeof import('../pkg/vitreous.js')} v @param {Inputs} inputs */
  constructor(v, inputs) {
    const t0 = performance.now();
    this.solver = new v.Solver(inputs);
    this.inputsKey = JSON.stringify(inputs);
    this.buildMs = performance.now() - t0;
    /** @type {'main'} */
    this.where = 'main';
    this.geometry = this.solver.geometry();
    this.modes = this.solver.modes();
    /** @type {Map<number, Results>} the last few amplitudes */
    this.memo = new Map();
  }
  /** @param {number} A @returns {Results} */
  results(A) {
    let r = this.memo.get(A);
    if (!r) {
      r = { sac: this.solver.saccade(A), resp: this.solver.response(A), energy: this.solver.energyRelease(A), traction: this.solver.traction(A, TRACTION_POINTS, TRACTION_SAMPLES) };
      this.memo.set(A, r);
      if (this.memo.size > 4) this.memo.delete(this.memo.keys().next().value);
    }
    return r;
  }
  prefetch() { /* computed in the update's frame: here it would only block the input event */ }
  speculate() { /* a few ms in the update's frame: ahead of time it would only block inputs */ }
  /** @param {number} A */
  energy(A) { const r = this.memo.get(A); return r ? r.energy : this.solver.energyRelease(A); }
  /** Takes inputs of the same basis (their saccade, bond energy or damping differ). @param {Inputs} inputs */
  adopt(inputs) {
    const key = JSON.stringify(inputs);
    if (key === this.inputsKey) return;
    if (!this.solver.adopt(inputs)) throw new Error('the cached basis cannot take these inputs (its key differs)');
    this.inputsKey = key;
    this.memo.clear();
  }
  /** @param {number} A @param {number} t @param {string} q @param {number} nr @param {number} nphi */
  field(A, t, q, nr, nphi) { return this.solver.field(A, t, /** @type {Quantity} */ (q), nr, nphi); }
  /** @param {number} k @param {string} q @param {number} nr @param {number} nphi */
  modeField(k, q, nr, nphi) { return this.solver.modeField(k, /** @type {Quantity} */ (q), nr, nphi); }
  /** @param {number[]} amplitudes */
  gMaxRow(amplitudes) { return amplitudes.map(A => this.solver.energyRelease(A).g_max_j_m2); }
  free() { try { this.solver.free(); } catch { /* freed */ } }
}

/** A Solver in a worker of its own. */
class WorkerBackend {
  /**
   * @param {WebAssembly.Module} module @param {Inputs} inputs @param {(stage: string, fraction: number | null) => void} onStage
   * @param {{speculated: number, speculationHits: number, familiesHandedOver: number}} stats  counts the amplitudes computed ahead and those the page then took, and the builds that took a family from a second worker
   * @param {boolean} split  the basis has two symmetry families: a second worker solves the other one meanwhile
   */
  constructor(module, inputs, onStage, stats, split) {
    /** @type {'worker'} */
    this.where = 'worker';
    this.worker = makeWorker('solver-worker');
    this.id = 0;
    /** @type {Map<number, {resolve: (m: SolverWorkerMessage) => void, reject: (e: Error) => void}>} */
    this.pending = new Map();
    this.worker.onmessage = (/** @type {MessageEvent<import('./messages.js').SolverWorkerMessage>} */ ev) => {
      const msg = ev.data;
      if (msg.type === 'stage') { onStage(msg.stage, msg.fraction); return; }
      const p = this.pending.get(msg.id);
      if (!p) return;
      this.pending.delete(msg.id);
      if (msg.type === 'error') p.reject(Object.assign(new Error(msg.error.message), { field: msg.error.field }));
      else if (msg.type === 'field' && msg.error) p.reject(Object.assign(new Error(msg.error.message), { field: msg.error.field }));
      else p.resolve(msg);
    };
    this.worker.onerror = e => { for (const p of this.pending.values()) p.reject(new Error('the solver worker failed: ' + (e.message || 'it could not load'))); this.pending.clear(); };
    const t0 = performance.now();
    this.inputsKey = JSON.stringify(inputs);
    /** @type {Worker | null} solves the second family of a split build, then goes */
    this.helper = split ? this.otherFamily(module, inputs) : null;
    /** @type {Promise<WorkerBackend>} */
    this.ready = this.ask({ type: 'build', id: 0, module, inputs, split }).then(m => {
      if (m.handedOver) stats.familiesHandedOver++;
      this.geometry = m.geometry;
      this.modes = m.modes;
      this.buildMs = performance.now() - t0;
      return this;
    });
    /**
     * The last few amplitudes' answers, each with the field that came with it (if asked), in
     * the order of their last use.
     * @type {Map<number, {results: Promise<Results>, field: import('./messages.js').SentField | null, speculative: boolean}>}
     */
    this.memo = new Map();
    this.speculation = 0;
    /** counts the calls of `speculate`: only the latest one goes on speculating */
    this.speculationRound = 0;
    this.stats = stats;
  }
  /**
   * A worker that solves the basis's second symmetry family while this one solves the first
   * (both families take about as long: the build then takes about half), hands it on and is
   * terminated, its memory with it. If it fails, the build solves that family itself.
   * @param {WebAssembly.Module} module @param {Inputs} inputs @returns {Worker}
   */
  otherFamily(module, inputs) {
    const helper = makeWorker('solver-worker');
    /** @param {Float64Array | null} other */
    const handOn = other => {
      helper.terminate();
      if (this.helper !== helper) return;
      this.helper = null;
      /** @type {import('./messages.js').FamilyRequest} */
      const req = { type: 'family', id: 0, other };
      this.worker.postMessage(req, other ? [other.buffer] : []);
    };
    helper.onmessage = (/** @type {MessageEvent<import('./messages.js').SolverWorkerMessage>} */ ev) => {
      const msg = ev.data;
      if (msg.type === 'other-family') handOn(msg.other);
      else if (msg.type === 'error') handOn(null);
    };
    helper.onerror = () => handOn(null);
    /** @type {import('./messages.js').OtherFamilyRequest} */
    const req = { type: 'other-family', id: 0, module, inputs };
    helper.postMessage(req);
    return helper;
  }
  /**
   * Sends a request (with a fresh id) and resolves with the worker's reply to it.
   * @template {SolverWorkerRequest} R
   * @param {R} req @returns {Promise<Replies[R['type']]>}
   */
  ask(req) {
    req.id = ++this.id;
    return new Promise((resolve, reject) => { this.pending.set(req.id, { resolve: m => resolve(/** @type {Replies[R['type']]} */ (m)), reject }); this.worker.postMessage(req); });
  }
  /**
   * A's memo entry (the most recently used one now), asked of the worker if there is none.
   * @param {number} A @param {import('./messages.js').FieldAsk | null} ask @param {boolean} speculative
   */
  entry(A, ask, speculative) {
    let e = this.memo.get(A);
    if (e) {
      this.memo.delete(A);
      if (e.speculative && !speculative) { e.speculative = false; this.stats.speculationHits++; }
    } else {
      const inputsKey = this.inputsKey;
      /** @type {{field: import('./messages.js').SentField | null}} */
      const sent = { field: null };
      const results = this.ask({ type: 'results', id: 0, amplitude_deg: A, points: TRACTION_POINTS, samples: TRACTION_SAMPLES, field: ask }).then(m => {
        // (not when other inputs were adopted while the worker computed it)
        if (inputsKey === this.inputsKey) sent.field = m.field;
        return { sac: m.sac, resp: m.resp, energy: m.energy, traction: m.traction };
      });
      e = Object.assign(sent, { results, speculative });
      if (this.memo.size >= MEMO_AMPLITUDES) this.memo.delete(/** @type {number} */ (this.memo.keys().next().value));
    }
    this.memo.set(A, e);
    return e;
  }
  /** @param {number} A @param {import('./messages.js').FieldAsk | null} [ask] @returns {Promise<Results>} */
  results(A, ask = null) { return this.entry(A, ask, false).results; }
  /** @param {number} A */
  energy(A) {
    const e = this.memo.get(A);
    return e ? e.results.then(x => x.energy) : this.ask({ type: 'energy', id: 0, amplitude_deg: A }).then(m => m.energy);
  }
  /**
   * Only while the worker is idle: during a drag the update's own request for the latest
   * amplitude must not queue behind requests for the ones passed over.
   * @param {number} A @param {import('./messages.js').FieldAsk | null} ask
   */
  prefetch(A, ask) {
    if (this.pending.size) return;
    this.results(A, ask).catch(() => { /* the update asks again and says why */ });
  }
  /**
   * After SPECULATION_DELAY_MS without another call, and one amplitude at a time while the worker
   * has nothing else to do (else it looks again after as long): a request of the page's then
   * waits for one amplitude's work at most.
   * @param {number[]} amplitudes @param {import('./messages.js').FieldAsk | null} ask
   */
  speculate(amplitudes, ask) {
    clearTimeout(this.speculation);
    const inputsKey = this.inputsKey, round = ++this.speculationRound;
    const next = () => {
      // (a later call, or other inputs, supersede this one)
      if (inputsKey !== this.inputsKey || round !== this.speculationRound) return;
      // busy with the page's own requests (the card's G max row, a field): ask again later
      if (this.pending.size) { this.speculation = window.setTimeout(next, SPECULATION_DELAY_MS); return; }
      const A = amplitudes.find(a => !this.memo.has(a));
      if (A === undefined) return;
      this.stats.speculated++;
      const e = this.entry(A, ask, true);
      e.results.then(next, () => { if (this.memo.get(A) === e) this.memo.delete(A); });
    };
    this.speculation = window.setTimeout(next, SPECULATION_DELAY_MS);
  }
  /**
   * Takes inputs of the same basis: the worker adopts them before any later request (it handles
   * its messages in order, and only after the build). @param {Inputs} inputs
   */
  adopt(inputs) {
    const key = JSON.stringify(inputs);
    if (key === this.inputsKey) return;
    this.inputsKey = key;
    this.memo.clear();
    this.ask({ type: 'adopt', id: 0, inputs: clone(inputs) }).catch(() => { /* the next request reports it */ });
  }
  /** @param {number} A @param {number} t @param {string} q @param {number} nr @param {number} nphi @returns {Promise<FieldFrame>} */
  field(A, t, q, nr, nphi) {
    const e = this.memo.get(A), f = e && e.field;
    if (f && f.time_s === t && f.quantity === q && f.nr === nr && f.nphi === nphi) return Promise.resolve(f.frame);
    return this.ask({ type: 'field', id: 0, amplitude_deg: A, time_s: t, mode: 0, quantity: q, nr, nphi }).then(m => m.field);
  }
  /** @param {number} k @param {string} q @param {number} nr @param {number} nphi */
  modeField(k, q, nr, nphi) { return this.ask({ type: 'field', id: 0, amplitude_deg: 0, time_s: null, mode: k, quantity: q, nr, nphi }).then(m => m.field); }
  /** @param {number[]} amplitudes */
  gMaxRow(amplitudes) { return this.ask({ type: 'gmax', id: 0, amplitudes }).then(m => m.g_max_j_m2); }
  cancel() {
    if (this.helper) { this.helper.terminate(); this.helper = null; }
    this.worker.terminate();
    for (const p of this.pending.values()) p.reject(Object.assign(new Error('cancelled'), { cancelled: true }));
    this.pending.clear();
  }
  free() { this.cancel(); }
}

export class Compute {
  /**
   * @param {typeof import('../pkg/vitreous.js')} v the instantiated wasm module
   * @param {WebAssembly.Module} module its compiled form, for the workers
   * @param {{slow: (model: string) => boolean, onStage?: (model: string, stage: string, fraction: number | null) => void, max?: number}} opts
   */
  constructor(v, module, opts) {
    this.v = v;
    this.module = module;
    this.opts = opts;
    /** @type {Map<string, Backend | WorkerBackend>} insertion order = LRU */
    this.cache = new Map();
    /** @type {Map<string, {promise: Promise<Backend>, worker: WorkerBackend}>} bases being built in workers, by key */
    this.building = new Map();
    this.stats = { solversCreated: 0, workerBuilds: 0, lastSolverMs: 0, speculated: 0, speculationHits: 0, familiesHandedOver: 0 };
    /** keys in use by the current view: never evicted */
    this.pinned = new Set();
  }

  /** The key of `inp`'s basis (the solver's rule), per thread kind. @param {Inputs} inp @param {boolean} forceWorker */
  key(inp, forceWorker = false) { return this.v.basisKey(inp) + (forceWorker ? '#w' : ''); }

  /** The symmetry families `inp`'s basis solves (1 when the inputs are refused: the build says why). @param {Inputs} inp */
  families(inp) { try { return this.v.familyCount(inp); } catch { return 1; } }

  /** @param {Inputs} inp @param {boolean} forceWorker */
  isCached(inp, forceWorker = false) { return this.cache.has(this.key(inp, forceWorker)); }

  /**
   * The basis for `inp`, built if needed (main thread, or a worker for slow models / forceWorker).
   * @param {Inputs} inp @param {boolean} forceWorker
   * @returns {Backend | Promise<Backend>}
   */
  basis(inp, forceWorker = false) {
    const inWorker = forceWorker || this.opts.slow(inp.model);
    const key = this.key(inp, forceWorker);
    const hit = this.cache.get(key);
    if (hit) {
      this.cache.delete(key); this.cache.set(key, hit);
      hit.adopt(inp);
      return /** @type {Backend} */ (hit);
    }
    if (!inWorker) {
      const b = new MainBackend(this.v, inp);
      this.stats.solversCreated++;
      this.stats.lastSolverMs = b.buildMs;
      this.store(key, b);
      return b;
    }
    const pending = this.building.get(key);
    if (pending) return pending.promise.then(b => { b.adopt(inp); return b; });
    const w = new WorkerBackend(this.module, clone(inp), (stage, f) => this.opts.onStage && this.opts.onStage(inp.model, stage, f), this.stats, this.families(inp) > 1);
    this.stats.workerBuilds++;
    const promise = w.ready.then(b => {
      this.building.delete(key);
      this.stats.solversCreated++;
      this.stats.lastSolverMs = b.buildMs;
      this.store(key, b);
      return /** @type {Backend} */ (/** @type {unknown} */ (b));
    }, e => { this.building.delete(key); w.cancel(); throw e; });
    this.building.set(key, { promise, worker: w });
    return promise;
  }

  /** Whether a worker build is under way. */
  get busy() { return this.building.size > 0; }

  /** Stops every worker build (their promises reject with `cancelled`). */
  cancelBuilds() {
    for (const { worker } of this.building.values()) worker.cancel();
    this.building.clear();
  }

  /** @param {string} key @param {Backend | WorkerBackend} b */
  store(key, b) {
    this.cache.set(key, b);
    const max = this.opts.max || 8;
    for (const [k, old] of this.cache) {
      if (this.cache.size <= max) break;
      if (this.pinned.has(k) || k === key) continue;
      this.cache.delete(k);
      old.free();
    }
  }

  /** Keeps these bases (the ones on screen) out of eviction. @param {Inputs[]} inputs @param {boolean} forceWorker */
  pin(inputs, forceWorker = false) { this.pinned = new Set(inputs.map(i => this.key(i, forceWorker))); }
}
