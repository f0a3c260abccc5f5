// @ts-check
// The messages between the page and its workers (their types, which `tsc --checkJs` checks on both
// sides; errInfo, the one way a worker reports an error; and shownTime, the one rule both sides of
// the solver worker apply).
//
// sweep-worker.js — threshold sweeps and the predicted progression (long loops, cancelled by
// terminating the worker):
//   page → worker  SweepRequest | ProgressionRequest
//   worker → page  RowMessage* DoneMessage                      (for a sweep; the page sends each
//                                                               worker one row at a time and the next on DoneMessage)
//                  ProgressionMessage* DoneMessage            (for a progression)
//                  ErrorMessage when the solver cannot start
// solver-worker.js — a modal basis that is slow to build (ModelInfo.slow, e.g. finite elements),
// kept in the worker and asked for results:
//   page → worker  BuildRequest, then ResultsRequest | FieldRequest | GMaxRequest | EnergyRequest (each with a fresh id)
//   worker → page  StageMessage* BuiltMessage | ErrorMessage; ResultsMessage; FieldMessage; GMaxMessage; EnergyMessage
// Every message carries the request's `id`; the page ignores answers to requests it has replaced.
// A ResultsRequest may ask for the eye section's field too (FieldAsk): it comes in the
// ResultsMessage, so an amplitude change costs one round trip to the worker, not two (each one
// waits for the page's frame in between).

/**
 * The time the eye section shows: the view's time `t`, or the peak of G when it has none, inside
 * the response's time range. The worker answers a FieldAsk at this time, so the page (which asks
 * for its field at the same time) finds it already there.
 * @param {{resp: import('../pkg/vitreous.js').ResponseReport, energy: import('../pkg/vitreous.js').EnergyReleaseReport}} res
 * @param {number | null} t seconds
 * @returns {number} seconds
 */
export function shownTime(res, t) {
  const ts = res.resp.time_s;
  return Math.min(ts[ts.length - 1], Math.max(ts[0], t === null ? res.energy.time_of_max_s : t));
}

/**
 * What a worker says about a thrown value: the solver's errors carry the input they belong to
 * (`field`); anything else thrown is said as text.
 * @param {{message?: string, field?: string | null} | string | null | undefined} e
 * @returns {ErrorInfo}
 */
export function errInfo(e) {
  const o = typeof e === 'object' && e ? e : null;
  return { message: o && o.message ? o.message : String(e), field: o && o.field ? o.field : null };
}

/** @typedef {import('./catalog.js').Inputs} Inputs */

/** @typedef {{message: string, field: string | null}} ErrorInfo */

/** @typedef {{model: string, inputs: Inputs}} Job */

/**
 * @typedef {object} SweepRequest
 * @property {'sweep'} type
 * @property {number} id
 * @property {WebAssembly.Module | null} module  the page's compiled solver (saves compiling it again)
 * @property {Job[]} jobs
 * @property {number[]} detachments
 * @property {number[]} [indices]  the page's index of each detachment, echoed in RowMessage.index (default: its position)
 * @property {number[]} amplitudes
 * @property {boolean} symmetry  also the symmetry of every frequency (builds each basis once more)
 */

/**
 * @typedef {object} ProgressionRequest
 * @property {'progression'} type
 * @property {number} id
 * @property {WebAssembly.Module | null} module
 * @property {Job[]} jobs  the models whose progression to predict
 */

/**
 * One detachment size of a threshold sweep, as the page keeps it (γ-free: no A_cr).
 * @typedef {object} SweepRow
 * @property {number} detachment
 * @property {number[]} g_max_j_m2              per amplitude
 * @property {number[]} frequency_hz            every mode, ascending
 * @property {boolean[] | null} symmetric       per frequency, when the worker could tell
 */

/**
 * @typedef {object} RowMessage
 * @property {'row'} type
 * @property {number} id
 * @property {string} model
 * @property {number} index
 * @property {SweepRow | null} row
 * @property {ErrorInfo | null} error
 * @property {number} done
 * @property {number} total
 * @property {number} ms
 * @property {number} memoryBytes  the worker's wasm memory after the row (it never shrinks)
 */

/**
 * @typedef {object} ProgressionResult
 * @property {number[]} detachment
 * @property {number} stopped_at
 * @property {string} reason
 */

/**
 * @typedef {object} ProgressionMessage
 * @property {'progression'} type
 * @property {number} id
 * @property {string} model
 * @property {ProgressionResult} [result]
 * @property {ErrorInfo} [error]
 */

/** @typedef {{type: 'done', id: number}} DoneMessage */
/** @typedef {{type: 'error', id: number, error: ErrorInfo}} ErrorMessage */

/** @typedef {RowMessage | ProgressionMessage | DoneMessage | ErrorMessage} SweepWorkerMessage */

/**
 * @typedef {object} BuildRequest
 * @property {'build'} type
 * @property {number} id
 * @property {WebAssembly.Module | null} module
 * @property {Inputs} inputs
 * @property {boolean} split  the page has another worker solve the basis's second symmetry
 *   family (OtherFamilyRequest) and sends it on (FamilyRequest): this one solves the first, then
 *   waits for it (`SolverBuild`)
 */

/**
 * The second symmetry family of `inputs`'s basis, solved by a worker of its own (`otherFamily`)
 * and answered with an OtherFamilyMessage.
 * @typedef {{type: 'other-family', id: number, module: WebAssembly.Module | null, inputs: Inputs}} OtherFamilyRequest
 */
/** @typedef {{type: 'other-family', id: number, other: Float64Array}} OtherFamilyMessage */
/**
 * The second family for a split build, from the other worker; null when it failed (the build
 * then solves it itself).
 * @typedef {{type: 'family', id: number, other: Float64Array | null}} FamilyRequest
 */

/**
 * A field of the response to send with the results.
 * @typedef {object} FieldAsk
 * @property {number | null} time_s  the view's time (s), null for the peak of G (see shownTime)
 * @property {string} quantity
 * @property {number} nr
 * @property {number} nphi
 */

/** @typedef {{type: 'results', id: number, amplitude_deg: number, points: number, samples: number, field: FieldAsk | null}} ResultsRequest */

/**
 * A field as the worker sends it: its own copy of the node positions, and the time it is at.
 * @typedef {{time_s: number, quantity: string, nr: number, nphi: number, frame: import('../pkg/vitreous.js').FieldFrameWithPositions}} SentField
 */

/**
 * @typedef {object} FieldRequest
 * @property {'field'} type
 * @property {number} id
 * @property {number} amplitude_deg
 * @property {number | null} time_s      null: a mode shape
 * @property {number} mode               mode index when time_s is null
 * @property {string} quantity
 * @property {number} nr
 * @property {number} nphi
 */

/** @typedef {{type: 'adopt', id: number, inputs: import('./catalog.js').Inputs}} AdoptRequest */
/** G max at each amplitude from the basis the worker holds (the threshold row at its δ). @typedef {{type: 'gmax', id: number, amplitudes: number[]}} GMaxRequest */
/** G(t) alone at one amplitude (what the result card's other models need). @typedef {{type: 'energy', id: number, amplitude_deg: number}} EnergyRequest */
/** @typedef {BuildRequest | OtherFamilyRequest | FamilyRequest | AdoptRequest | ResultsRequest | FieldRequest | GMaxRequest | EnergyRequest} SolverWorkerRequest */

/**
 * @typedef {object} StageMessage
 * @property {'stage'} type
 * @property {number} id
 * @property {string} stage       what the worker does now, for the progress line
 * @property {number | null} fraction  0…1 when the solver reports it, else null
 */

/**
 * @typedef {object} BuiltMessage
 * @property {'built'} type
 * @property {number} id
 * @property {number} ms
 * @property {import('../pkg/vitreous.js').GeometryReport} geometry
 * @property {import('../pkg/vitreous.js').ModeTable} modes
 * @property {boolean} handedOver  a split build took its second family from the other worker (false: solved here)
 */

/**
 * @typedef {object} ResultsMessage
 * @property {'results'} type
 * @property {number} id
 * @property {import('../pkg/vitreous.js').SaccadeReport} sac
 * @property {import('../pkg/vitreous.js').ResponseReport} resp
 * @property {import('../pkg/vitreous.js').EnergyReleaseReport} energy
 * @property {import('../pkg/vitreous.js').TractionReport} traction
 * @property {SentField | null} field  the FieldAsk's field at shownTime (null when none was asked, or it failed: the page asks again and hears why)
 */

/**
 * @typedef {object} FieldMessage
 * @property {'field'} type
 * @property {number} id
 * @property {import('../pkg/vitreous.js').FieldFrameWithPositions} [field]
 * @property {ErrorInfo} [error]
 */

/** @typedef {{type: 'adopted', id: number}} AdoptedMessage */
/** @typedef {{type: 'gmax', id: number, g_max_j_m2: number[]}} GMaxMessage */
/** @typedef {{type: 'energy', id: number, energy: import('../pkg/vitreous.js').EnergyReleaseReport}} EnergyMessage */
/** @typedef {StageMessage | BuiltMessage | OtherFamilyMessage | AdoptedMessage | ResultsMessage | FieldMessage | GMaxMessage | EnergyMessage | ErrorMessage} SolverWorkerMessage */
