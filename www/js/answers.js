// @ts-check
// The result card's answers: every catalog model's verdict at the inputs on screen, shown or not
// (fast models here, slow ones in workers, "computing…" until they land), its A_cr at this δ
// (from the sweep's row, or an estimate until it is in) and the γ-free runaway statement; drawn by
// result-card.js. A converged model still computing at one of the presets' cases answers from
// www/data/verdicts.json meanwhile (the first visit's verdict waits for no basis). Also the saccade
// law's caveats, which the card and the amplitude control share.
import { SWEEP_AMPLITUDES, differingInputs } from './catalog.js';
import { rowClass, acrOf } from './sweeps.js';
import { fmt } from './charts.js';
import { renderResultCard, sameVerdict } from './result-card.js';
import { term } from './glossary.js';
import { byId, esc } from './dom.js';

/** @typedef {import('./app.js').App} App */
/** @typedef {import('./result-card.js').Answer} Answer */
/** @typedef {import('./compute.js').Results} Results */
/** @typedef {import('../pkg/vitreous.js').ModeTable} ModeTable */
/** @typedef {import('./catalog.js').Inputs} Inputs */
/** @typedef {import('./result-card.js').Verdict} Verdict */

/**
 * www/data/verdicts.json (scripts/converged_tables.py, format in www/README.md): per converged
 * model, the inputs its cases share but δ and A, and each case's verdict.
 * @typedef {Record<string, {inputs: Inputs, cases: (Verdict & {detachment: number, amplitude_deg: number})[]}>} Verdicts
 */

/**
 * The verdicts file's models whose inputs and cases are whole (anything else is left out: a
 * damaged file means only that the headline waits for the live answer).
 * @param {unknown} file @returns {Verdicts}
 */
export function readVerdicts(file) {
  const models = file && typeof file === 'object' ? /** @type {{models?: unknown}} */ (file).models : null;
  /** @type {Verdicts} */
  const out = {};
  if (!models || typeof models !== 'object') return out;
  for (const [m, t] of Object.entries(models)) {
    const cases = t && Array.isArray(t.cases) ? t.cases : [];
    const whole = cases.every((/** @type {Record<string, unknown>} */ c) => c && ['detachment', 'amplitude_deg', 'g_max_j_m2', 'critical_j_m2', 'critical_bond_energy_j_m2'].every(k => Number.isFinite(c[k])) && typeof c.propagates === 'boolean');
    if (t && t.inputs && typeof t.inputs === 'object' && cases.length && whole) out[m] = { inputs: t.inputs, cases };
  }
  return out;
}

/**
 * The saccade's caveats (the solver's own: outside the law's fitted range, or where its peak
 * velocity falls with the amplitude), the first with its glossary entry; '' when it has none.
 * @param {App} app @param {number} A
 */
export function fitWarning(app, A) {
  if (!Number.isFinite(A)) return '';
  let notes;
  try { notes = app.v.saccadeCaveats({ ...app.state.inputs, amplitude_deg: A }); } catch { return ''; }
  if (!notes.length) return '';
  const f = app.cat.fitRange();
  return `${term('fit', 'Saccade law')}: ${notes.map(esc).join('; ')}${A < f.min || A > f.max ? `; the threshold search stays inside ${f.min}°–${f.max}°` : ''}.`;
}

/** A computed answer. @param {string} m @param {ModeTable} modes @param {import('../pkg/vitreous.js').EnergyReleaseReport} energy @param {string} key the inputs' @returns {Answer} */
const answerOf = (m, modes, energy, key) => ({ model: m, status: 'ok', energy, modes, acr: '', runaway: null, key });
/** A model that cannot answer. @param {string} m @param {string} error @param {string} key @returns {Answer} */
const refusal = (m, error, key) => ({ model: m, status: 'error', error, acr: '', runaway: null, key });

export class CardAnswers {
  /** @param {App} app */
  constructor(app) {
    this.app = app;
    /** @type {Map<string, Answer>} every model's answer, by name */
    this.answers = new Map();
    /** the inputs the answers being computed are for */
    this.key = '';
    this.timer = 0;
    /** @type {Verdicts} the precomputed verdicts (start() loads them) */
    this.verdicts = {};
    /** @type {Set<string>} the cases whose precomputed verdict was found to differ from the live one (said once each) */
    this.disagreed = new Set();
  }

  /**
   * Model `m`'s precomputed verdict at `inputs`, when every input it computes with equals the
   * table's and (δ, A) is one of its cases; else null.
   * @param {string} m @param {Inputs} inputs @returns {Extract<Answer, {status: 'table'}> | null}
   */
  tableAnswer(m, inputs) {
    const t = this.verdicts[m];
    if (!t) return null;
    let mInp;
    try { mInp = this.app.inputsFor(m, inputs); } catch { return null; }
    if (differingInputs(this.app.cat, mInp, t.inputs, ['detachment', 'amplitude_deg']).length) return null;
    const c = t.cases.find(c => c.detachment === mInp.detachment && c.amplitude_deg === mInp.amplitude_deg);
    return c ? { model: m, status: 'table', energy: c, acr: '', runaway: null } : null;
  }

  /** The card's models: every one the catalog has, the converged ones first (Catalog.answerOrder). */
  models() { return this.app.cat.answerOrder(); }

  /** Every catalog model's verdict at the current inputs (fast ones here, slow ones in workers). */
  async compute() {
    const app = this.app, inp = app.cur.inputs, A = inp.amplitude_deg, key = JSON.stringify(inp);
    this.key = key;
    for (const m of this.models()) {
      const a = this.answers.get(m);
      if (a && a.key === key) continue;
      const shown = app.cur.shown.find(s => s.model === m);
      const mInp = app.inputsFor(m, inp);
      let problem = null;
      try { const e = app.v.checkInputs(mInp); if (e.length) problem = e[0].message; } catch (e) { problem = e.message; }
      if (problem) { this.answers.set(m, refusal(m, problem, key)); continue; }
      if (shown) { this.answers.set(m, answerOf(m, shown.backend.modes, shown.res.energy, key)); continue; }
      try {
        const b = app.compute.basis(mInp, false);
        // A worker's basis answers asynchronously even once built (its answers are messages).
        const energy = b instanceof Promise ? null : b.energy(A);
        if (b instanceof Promise || energy instanceof Promise || !energy) {
          this.answers.set(m, { model: m, status: 'pending', stage: 'queued', acr: '', runaway: null, key });
          Promise.resolve(b).then(async back => { if (this.key !== key) return; this.answers.set(m, answerOf(m, back.modes, await back.energy(A), key)); this.render(); })
            .catch(e => { if (this.key !== key) return; this.answers.set(m, refusal(m, e.cancelled ? 'cancelled' : e.message, key)); this.render(); });
        } else this.answers.set(m, answerOf(m, b.modes, energy, key));
      } catch (e) { this.answers.set(m, refusal(m, e.message, key)); }
    }
    this.render();
  }

  /** A worker build's progress, shown in its model's pending row. @param {string} model @param {string} stage */
  onStage(model, stage) {
    const a = this.answers.get(model);
    if (a && a.status === 'pending') { a.stage = stage; this.render(); }
  }

  /**
   * A_cr at the current δ, in words: the row there thresholded at the 4γ shown; until that row is
   * in, an estimate from the nearest computed rows (marked "refining…"), so the card never waits on
   * a whole sweep. @param {string} m
   */
  acrText(m) {
    const app = this.app, sw = app.sweeps;
    const p = sw.prog.rows[m];
    const crit = app.cur.shown[0].res.energy.critical_j_m2;
    const lo = SWEEP_AMPLITUDES[0], hi = SWEEP_AMPLITUDES[SWEEP_AMPLITUDES.length - 1];
    if (!p || p.key !== sw.rowKey(app.cur.inputs)) {
      const e = sw.hereEstimate(m, app.inputsFor(m, app.cur.inputs), crit);
      if (!e) return 'computing…';
      const what = e.cls === 'in' ? `≈ ${fmt(e.acr, 3)}°` : e.cls === 'below' ? `below ${lo}°` : e.cls === 'above' ? `above ${hi}°` : `none in ${lo}°–${hi}°`;
      return `${what} from the computed ${e.from.length > 1 ? 'sizes' : 'size'} nearest (δ = ${e.from.map(d => fmt(d, 3)).join(', ')}); refining…`;
    }
    if (p.error) return p.error.message;
    const row = p.row || null;
    switch (rowClass(row, crit)) {
      case 'in': return `${fmt(acrOf(row, crit), 3)}° (saccades larger than this make it grow)`;
      case 'below': return `below ${lo}°: even a ${lo}° saccade makes it grow`;
      case 'above': return `above ${hi}°: no saccade of ${lo}°–${hi}° makes it grow`;
      default: return `none in ${lo}°–${hi}°`;
    }
  }

  /** The card again after a sweep row landed (its "A_cr here" estimate), at most every 120 ms. */
  renderSoon() {
    if (this.timer) return;
    this.timer = window.setTimeout(() => { this.timer = 0; this.render(); }, 120);
  }

  /**
   * The card for the inputs on screen: the answers that are theirs, the shown models' meanwhile,
   * and a precomputed verdict for a model still computing. Before anything computed, the card of
   * the inputs set, if a precomputed verdict answers them (else the page still says it is loading).
   */
  render() {
    const app = this.app, cur = app.cur;
    const inputs = cur.ok ? cur.inputs : app.state.inputs, models = cur.ok ? cur.models : app.state.models;
    const key = JSON.stringify(inputs);
    const list = this.models().map(m => {
      const a = this.answers.get(m);
      const shown = cur.shown.find(s => s.model === m);
      const own = a && a.key === key ? a : null;
      const table = this.tableAnswer(m, inputs);
      /** @type {Answer} */
      const base = own && own.status !== 'pending' ? own : shown ? answerOf(m, shown.backend.modes, shown.res.energy, '') : table || own || { model: m, status: 'pending', acr: '', runaway: null };
      // the table must say what the solver says, to the digits shown: a stale table is a bug to report
      if (table && base.status === 'ok' && !sameVerdict(table.energy, base.energy) && !this.disagreed.has(m + key)) {
        this.disagreed.add(m + key);
        console.error(`www/data/verdicts.json disagrees with the solver for ${m} at δ ${inputs.detachment}, ${inputs.amplitude_deg}°: regenerate it (scripts/converged_tables.py --only verdicts.json)`);
      }
      return { ...base, acr: cur.ok ? this.acrText(m) : '', runaway: app.sweeps.models.includes(m) ? app.sweeps.risesEverywhere(m, inputs.detachment) : null };
    });
    if (!cur.ok && !list.some(a => a.status === 'table')) return;
    // shown models first, in their order
    /** @param {string} m */
    const rank = m => { const i = models.indexOf(m); return i < 0 ? 99 : i; };
    list.sort((a, b) => rank(a.model) - rank(b.model));
    const card = byId('summary');
    renderResultCard(card, { cat: app.cat, answers: list, inputs, extentMm: cur.ok ? extentMm(app) : null, uncertainty: app.uncertainty, fitWarning: fitWarning(app, inputs.amplitude_deg) });
    // which inputs the card's text is for (the e2e tests tell a stale card from a current one)
    card.dataset.inputs = key;
  }
}

/** The detachment's extent along the retina, edge a round the posterior pole to edge b (mm). @param {App} app */
export function extentMm(app) {
  const g = app.cur.shown[0].backend.geometry, a = g.point_a;
  return 2 * g.eye_radius_mm * Math.abs(Math.atan2(a.y_mm, a.x_mm - g.lens_distance_mm));
}
