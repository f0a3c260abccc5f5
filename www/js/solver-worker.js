// @ts-check
/// <reference lib="webworker" />
// Module worker that builds and keeps the modal basis of a model that is slow to build (the
// catalog's ModelInfo.slow, e.g. finite elements: up to about a second), so the page stays
// responsive; the page cancels a build by terminating the worker. Messages: js/messages.js.
import init, * as wasm from '../pkg/vitreous.js';
import { errInfo, shownTime } from './messages.js';

/** @type {Promise<unknown> | null} */
let ready = null;
/** @type {wasm.Solver | null} */
let solver = null;
/** Resolves with a split build's second family when the page sends it (FamilyRequest). @type {((other: Float64Array | null) => void) | null} */
let takeFamily = null;
/** A second family that came before its build waited for it. @type {{other: Float64Array | null} | null} */
let earlyFamily = null;

/** The basis built (a request before the build would be the page's error, said as one). */
function built() {
  if (!solver) throw new Error('the solver worker has no basis yet');
  return solver;
}

/** The wasm module instantiated (once), from the page's compiled one if it sent it. @param {WebAssembly.Module | null} module */
const started = module => {
  if (!ready) ready = init(module ? { module_or_path: module } : undefined);
  return ready;
};

/** @param {import('./messages.js').SolverWorkerMessage} msg @param {Transferable[]} [transfer] */
const post = (msg, transfer = []) => self.postMessage(msg, transfer);
/**
 * A field to post: the node positions are shared by every frame of the grid, so it gets copies.
 * @param {wasm.FieldFrameWithPositions} f
 * @returns {wasm.FieldFrameWithPositions}
 */
const sendable = f => ({ ...f, x_mm: f.x_mm.slice(), y_mm: f.y_mm.slice() });

self.onmessage = async (/** @type {MessageEvent<import('./messages.js').SolverWorkerRequest>} */ ev) => {
  const msg = ev.data;
  try {
    if (msg.type === 'build') {
      post({ type: 'stage', id: msg.id, stage: 'starting the solver', fraction: null });
      await started(msg.module);
      post({ type: 'stage', id: msg.id, stage: 'building the modal basis', fraction: null });
      const t0 = performance.now();
      if (solver) solver.free();
      solver = null;
      let handedOver = false;
      if (msg.split) {
        // this worker's family, then the other worker's (or, if that failed, this one solves it too)
        const build = new wasm.SolverBuild(msg.inputs);
        post({ type: 'stage', id: msg.id, stage: 'waiting for the second symmetry family', fraction: null });
        const arrived = earlyFamily ? earlyFamily.other : await new Promise(resolve => { takeFamily = resolve; });
        earlyFamily = null;
        solver = build.finish(arrived ?? undefined);
        handedOver = !!arrived;
      } else solver = new wasm.Solver(msg.inputs);
      post({ type: 'built', id: msg.id, ms: performance.now() - t0, geometry: solver.geometry(), modes: solver.modes(), handedOver });
    } else if (msg.type === 'family') {
      if (takeFamily) { const take = takeFamily; takeFamily = null; take(msg.other); } else earlyFamily = { other: msg.other };
    } else if (msg.type === 'other-family') {
      await started(msg.module);
      const other = wasm.otherFamily(msg.inputs);
      post({ type: 'other-family', id: msg.id, other }, [other.buffer]);
    } else if (msg.type === 'adopt') {
      if (!built().adopt(msg.inputs)) throw new Error('the cached basis cannot take these inputs (its key differs)');
      post({ type: 'adopted', id: msg.id });
    } else if (msg.type === 'results') {
      const A = msg.amplitude_deg, ask = msg.field, s = built();
      const sac = s.saccade(A), resp = s.response(A), energy = s.energyRelease(A), traction = s.traction(A, msg.points, msg.samples);
      /** @type {import('./messages.js').SentField | null} */
      let field = null;
      if (ask) {
        const t = shownTime({ resp, energy }, ask.time_s);
        try { field = { time_s: t, quantity: ask.quantity, nr: ask.nr, nphi: ask.nphi, frame: sendable(s.field(A, t, /** @type {wasm.Quantity} */ (ask.quantity), ask.nr, ask.nphi)) }; }
        catch { /* left out: the page asks for it on its own and shows the reason */ }
      }
      post({ type: 'results', id: msg.id, sac, resp, energy, traction, field });
    } else if (msg.type === 'field') {
      const s = built();
      const f = msg.time_s === null
        ? s.modeField(msg.mode, /** @type {wasm.Quantity} */ (msg.quantity), msg.nr, msg.nphi)
        : s.field(msg.amplitude_deg, msg.time_s, /** @type {wasm.Quantity} */ (msg.quantity), msg.nr, msg.nphi);
      post({ type: 'field', id: msg.id, field: sendable(f) });
    } else if (msg.type === 'energy') {
      post({ type: 'energy', id: msg.id, energy: built().energyRelease(msg.amplitude_deg) });
    } else if (msg.type === 'gmax') {
      const s = built();
      post({ type: 'gmax', id: msg.id, g_max_j_m2: msg.amplitudes.map(A => s.energyRelease(A).g_max_j_m2) });
    }
  } catch (e) {
    post(msg.type === 'field' ? { type: 'field', id: msg.id, error: errInfo(e) } : { type: 'error', id: msg.id, error: errInfo(e) });
  }
};
