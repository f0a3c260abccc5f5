// The wasm API through its real JavaScript glue (www/pkg, as the page loads it), in Node: every
// argument of every export takes every hostile value below, the others staying valid. The promise of
// docs/RELIABILITY.md: each call returns an answer or throws an Error (never a TypeError of the
// glue, never a non-Error) whose `field` names the argument or the input at fault; values that are
// not numbers are never taken for numbers.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import * as api from '../../www/pkg/vitreous.js';

api.initSync({ module: readFileSync(new URL('../../www/pkg/vitreous_bg.wasm', import.meta.url)) });
console.warn = () => {}; // the answers' caveats, which the page logs, are not this test's subject

const notNumbers = [undefined, null, true, '20', '', 1n, Symbol('s'), {}, [], [20], () => 20, new Date(0)];
const badNumbers = [NaN, Infinity, -Infinity, -1, 0, 0.5, 2.5, 1e9 + 1, 1e308, -0];
const scalars = [...notNumbers, ...badNumbers];
const badInputs = [
  ...notNumbers.filter((v) => !(v && v.constructor === Object)), new Map(), Object.create({ inherited: 1 }),
];
// [inputs, the key the refusal must name]
const badKeys = [
  [{ poison: 1 }, 'inputs'] /* an unknown key is the object's fault; the message names it */, [{ amplitude_deg: 1n }, 'amplitude_deg'], [{ amplitude_deg: '20' }, 'amplitude_deg'],
  [{ amplitude_deg: NaN }, 'amplitude_deg'], [{ detachment: Infinity }, 'detachment'], [{ model: 'nope' }, 'model'],
  [{ eye_radius_mm: -1 }, 'eye_radius_mm'], [{ basis: { v_n: 'six' } }, 'basis.v_n'], [{ fe_modes: 2.5 }, 'fe_modes'],
  [{ damping: [] }, 'damping'], [{ model: 7 }, 'model'], [{ saccade_onset: 'jerky' }, 'saccade_onset'],
  [{ saccade_onset: 'smooth', peak_velocity_deg_s: 300 }, 'peak_velocity_deg_s'],
];

const census = { calls: 0, answered: 0, refused: 0 };

/** Calls `call`; an answer is counted, a throw must be an Error (not a TypeError) naming `key`. */
function probe(what, key, call, { mustRefuse = false } = {}) {
  census.calls += 1;
  let answer;
  try {
    answer = call();
  } catch (e) {
    census.refused += 1;
    assert.ok(e instanceof Error, `${what}: threw a ${typeof e}, not an Error`);
    assert.ok(!(e instanceof TypeError), `${what}: the glue's TypeError escaped: ${e.message}`);
    assert.equal(e.field, key, `${what}: refusal names '${e.field}' (message: ${e.message})`);
    return;
  }
  census.answered += 1;
  assert.ok(!mustRefuse, `${what}: a value that is not a number was taken as one`);
  assert.ok(answer !== undefined, `${what}: no answer and no error`);
}

const show = (v) => (typeof v === 'symbol' || typeof v === 'function' ? String(v) : JSON.stringify(v, (_, x) => (typeof x === 'bigint' ? `${x}n` : x)) ?? String(v));

test('every wasm export refuses every hostile argument with an Error naming it', (t) => {
  const solver = new api.Solver({});
  const valid = { amplitude_deg: 20, time_s: 0.03, quantity: 'v', nr: 9, nphi: 7, points: 9, samples: 5, mode_index: 0, detachment: 0.236 };
  // [name, the argument keys in order, the call]
  const methods = [
    ['saccade', ['amplitude_deg'], (a) => solver.saccade(...a)],
    ['response', ['amplitude_deg'], (a) => solver.response(...a)],
    ['energyRelease', ['amplitude_deg'], (a) => solver.energyRelease(...a)],
    ['field', ['amplitude_deg', 'time_s', 'quantity', 'nr', 'nphi'], (a) => solver.field(...a)],
    ['modeField', ['mode_index', 'quantity', 'nr', 'nphi'], (a) => solver.modeField(...a)],
    ['traction', ['amplitude_deg', 'points', 'samples'], (a) => solver.traction(...a)],
    ['thresholdRow', ['inputs', 'detachment', 'amplitudes'], (a) => api.thresholdRow(...a)],
  ];
  const validOf = (key) => (key === 'inputs' ? {} : key === 'amplitudes' ? [20] : valid[key]);
  for (const [name, keys, call] of methods) {
    keys.forEach((key, position) => {
      const hostile = key === 'inputs' ? badInputs : key === 'quantity' ? [...notNumbers, 5, 'sigma', 'V'] : key === 'amplitudes' ? [...notNumbers.filter((v) => !Array.isArray(v)), [1n], ['20'], [NaN], new Array(61).fill(20)] : scalars;
      for (const value of hostile) {
        const args = keys.map((k, i) => (i === position ? value : validOf(k)));
        const mustRefuse = notNumbers.includes(value) && key !== 'quantity' && key !== 'inputs' && key !== 'amplitudes';
        probe(`${name}(${key} = ${show(value)})`, key, () => call(args), { mustRefuse });
      }
    });
  }
  // The inputs object, wherever a function takes one.
  const takingInputs = [
    ['new Solver', (inputs) => new api.Solver(inputs)],
    ['checkInputs', (inputs) => { const problems = api.checkInputs(inputs); if (problems.length) { const e = new Error(problems[0].message); e.field = problems[0].field; throw e; } return problems; }],
    ['detachmentRange', (inputs) => api.detachmentRange(inputs)],
    ['progression', (inputs) => api.progression(inputs)],
    ['saccadeCaveats', (inputs) => api.saccadeCaveats(inputs)],
  ];
  for (const [name, call] of takingInputs) {
    for (const value of badInputs) probe(`${name}(${show(value)})`, 'inputs', () => call(value));
    for (const [inputs, key] of badKeys) {
      if (name === 'detachmentRange' && !['eye_radius_mm', 'inputs', 'amplitude_deg', 'model', 'basis.v_n', 'fe_modes', 'damping', 'detachment'].includes(key)) continue;
      probe(`${name}(${show(inputs)})`, key, () => call(inputs), { mustRefuse: name !== 'detachmentRange' || key === 'eye_radius_mm' });
    }
  }
  // thresholdStability's two lists.
  for (const [detachments, critical, key] of [
    ['0.1', [20], 'detachments'], [[0.1], 20, 'critical_amplitude_deg'], [[1n], [20], 'detachments'],
    [[0.1, 0.2], [20], 'critical_amplitude_deg'], [new Float64Array(1 << 20), new Float64Array(1 << 20), 'detachments'],
  ]) {
    probe(`thresholdStability(${show(detachments).slice(0, 20)}, …)`, key, () => api.thresholdStability(detachments, critical), { mustRefuse: true });
  }
  solver.free();
  t.diagnostic(`wasm census: ${census.calls} calls, ${census.answered} answered, ${census.refused} refused, every refusal an Error naming its argument`);
  assert.ok(census.calls > 300, `the census ran ${census.calls} calls`);
});
