// @ts-check
// The page's test hook, window.vitreousTest: a small, documented surface for the end-to-end tests
// (tests/e2e/) and the benchmark (tests/bench/wasm-bench.mjs), so they need not reach into the
// page's internals. Read-only except `setTime` and `apply`. Documented in www/README.md.
import { buildId } from './platform.js';

/**
 * @typedef {object} TestHook
 * @property {number} version          1
 * @property {string} build            the build running (index.html's id, scripts/stamp-build.mjs; 'dev' unbuilt)
 * @property {boolean} ready           true once the first result is drawn (also body[data-ready="1"])
 * @property {number} count            results drawn so far (each update() that drew)
 * @property {{level: number, ms: number, msWithDraw?: number, marks: Record<string, number>} | null} last  the last update: level 1 time, 2 amplitude, 3 basis; ms synchronous, msWithDraw incl. the charts' drawing
 * @property {object[]} updates        the last 200 of those
 * @property {{wasmInitMs: number, loadMs: number, firstUpdateMs: number, lastSolverMs: number, sweepMs: number}} perf
 * @property {{solversCreated: number, workerBuilds: number, fieldCalls: number, sweepsStarted: number, speculated: number, speculationHits: number, familiesHandedOver: number}} stats  (speculated: amplitudes the workers computed ahead; speculationHits: those an update then took; familiesHandedOver: bases built with their second symmetry family from another worker)
 * @property {{state: string | undefined, done: number, total: number, workers: number, ms: number, landed: {model: string, detachment: number, ms: number, at: number, memoryBytes: number}[]}} sweep
 *   the threshold sweep: body[data-sweep], rows done of total, workers used, its time once done, and
 *   each row as it landed (the worker's time for it, when it landed after the sweep's start, and
 *   the worker's wasm memory then)
 * @property {string[]} errors         uncaught errors and rejections
 * @property {() => import('./state.js').State} state   a copy of {inputs, models, view}
 * @property {() => import('./catalog.js').Inputs} inputs   a copy of the inputs on screen
 * @property {(name: string) => ChartProbe | null} chart
 * @property {(i?: number) => EyeProbe | {error: string} | null} eye   the i-th eye panel
 * @property {() => {model: string, status: string, grows: boolean | null, g_max_j_m2: number | null, critical_j_m2: number | null}[]} answers  the result card's answers
 * @property {() => string} headline   the result card's headline text
 * @property {(t_s: number) => void} setTime
 * @property {(query: string) => void} apply  set the state from a share-link query (as a gallery link does)
 */

/**
 * A chart as the tests read it: its data, labels, draw count and zoom, its layer canvas, and uPlot's
 * pixel mapping (valToPx: device pixels of the chart's canvas; posToVal: CSS pixels of the plot).
 * @typedef {object} ChartProbe
 * @property {(number | null | undefined)[][]} data
 * @property {(string | HTMLElement | undefined)[]} labels   (strings: the page labels every series with text)
 * @property {number} draws
 * @property {[number, number] | null} zoom
 * @property {[number | undefined, number | undefined]} xRange
 * @property {number | undefined} yMax
 * @property {HTMLCanvasElement | null} layer
 * @property {(x: number, y: number, scale?: string) => [number, number]} valToPx
 * @property {(cssX: number) => number} posToVal
 * @property {{left: number, top: number, width: number, height: number}} bbox
 * @property {HTMLElement} over
 * @property {(scale?: number) => HTMLCanvasElement} pngCanvas
 * @property {() => {name: string, values: unknown[]}[]} columns
 */

/**
 * An eye panel as the tests read it (mm ↔ CSS pixels of its plot).
 * @typedef {object} EyeProbe
 * @property {number[]} values
 * @property {number} min
 * @property {number} max
 * @property {[number, number]} limits   the colour bar's ends
 * @property {string} title
 * @property {number} outline           points of the eye's outline
 * @property {string[]} placedLabels
 * @property {(x: number, y: number) => number} valueAt
 * @property {(x: number, y: number) => string} describe
 * @property {{width: number, height: number}} plotCss
 * @property {(cx: number, cy: number) => [number, number]} posToMm
 */

/** @param {import('./app.js').App} app */
export function installTestHook(app) {
  /** @type {TestHook} */
  const hook = {
    version: 1,
    build: buildId(),
    get ready() { return app.ready; },
    get count() { return app.perf.count; },
    get last() { return app.perf.last; },
    get updates() { return app.perf.updates; },
    get perf() { return { wasmInitMs: app.perf.wasmInitMs, loadMs: app.perf.loadMs, firstUpdateMs: app.perf.firstUpdateMs, lastSolverMs: app.compute.stats.lastSolverMs, sweepMs: app.perf.sweepMs }; },
    get stats() { return { solversCreated: app.compute.stats.solversCreated, workerBuilds: app.compute.stats.workerBuilds, fieldCalls: app.stats.fieldCalls, sweepsStarted: app.stats.sweepsStarted, speculated: app.compute.stats.speculated, speculationHits: app.compute.stats.speculationHits, familiesHandedOver: app.compute.stats.familiesHandedOver }; },
    get sweep() { const sw = app.sweeps; return { state: document.body.dataset.sweep, done: sw.done, total: sw.total, workers: sw.workerCountUsed, ms: sw.ms, landed: sw.landed.slice() }; },
    errors: app.errors,
    state: () => JSON.parse(JSON.stringify(app.state)),
    inputs: () => JSON.parse(JSON.stringify(app.cur.inputs)),
    chart(name) {
      const c = app.chart(name);
      if (!c || !c.u) return null;
      const u = c.u;
      return {
        data: u.data.map(col => Array.from(col)), labels: u.series.slice(1).map(s => s.label), draws: c.draws, zoom: c.zoom,
        xRange: [u.scales.x.min, u.scales.x.max], yMax: u.scales.y.max, layer: c.layer ? c.layer.canvas : null,
        valToPx: (x, y, scale = 'y') => [u.valToPos(x, 'x', true), u.valToPos(y, scale, true)],
        posToVal: (cssX) => u.posToVal(cssX, 'x'), bbox: { ...u.bbox }, over: u.over,
        pngCanvas: (scale) => c.pngCanvas(scale), columns: () => c.columns(),
      };
    },
    eye(i = 0) {
      const v = app.eyeViews[i];
      if (!v || !v.c) return null;
      const { field, geometry, error, title } = v.c, u = v.u, scale = v.scale;
      if (error) return { error };
      if (!field || !geometry || !u || !scale) return null;  // (a panel with a field has all of them)
      return {
        values: Array.from(field.values), min: field.min, max: field.max, limits: [scale.lo, scale.hi], title,
        outline: geometry.outline.x_mm.length, placedLabels: v.placedLabels || [],
        valueAt: (x, y) => v.valueAt(x, y), describe: (x, y) => v.describe(x, y),
        plotCss: { width: u.bbox.width / devicePixelRatio, height: u.bbox.height / devicePixelRatio },
        posToMm: (cx, cy) => [u.posToVal(cx, 'x'), u.posToVal(cy, 'y')],
      };
    },
    answers: () => [...app.card.answers.values()].map(a => ({ model: a.model, status: a.status, grows: a.status === 'ok' ? a.energy.propagates : null, g_max_j_m2: a.status === 'ok' ? a.energy.g_max_j_m2 : null, critical_j_m2: a.status === 'ok' ? a.energy.critical_j_m2 : null })),
    headline: () => (document.getElementById('headline') || { textContent: '' }).textContent,
    setTime: t => app.playback.setTime(t),
    apply: q => app.applyQuery(q),
  };
  // @ts-ignore: the documented global
  window.vitreousTest = hook;
}
