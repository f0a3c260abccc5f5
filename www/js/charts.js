// Line charts on uPlot (vendored in www/vendor/uplot): axes, ticks, legends with hover
// read-out, zoom by dragging (double-click resets) and PNG/CSV/JSON export. Marks that move while
// the data stay (the current time, amplitude, δ) sit on a Layer over the chart, so moving them
// repaints only that layer.
import uPlot from '../vendor/uplot/uPlot.esm.js';
import { compose, toCsv, toJson, download, downloadCanvas } from './export.js';

// Okabe–Ito palette (colour-blind safe), yellow left out (invisible on white).
export const PALETTE = ['#0072B2', '#E69F00', '#009E73', '#D55E00', '#CC79A7', '#56B4E9', '#000000', '#8C6D1F'];
export const DASHES = [[], [8, 4], [2, 3], [10, 3, 2, 3]];

export const theme = { big: false };
const fontPx = () => (theme.big ? 18 : 13);
const lineScale = () => (theme.big ? 1.6 : 1);

export function fmt(x, digits = 4) {
  if (x === null || x === undefined || Number.isNaN(x)) return '–';
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e5 || a < 1e-3) return x.toExponential(digits - 1);
  return String(Number(x.toPrecision(digits)));
}

/** An SI prefix so that |value| displays in [1, 1000). */
export function siPrefix(value) {
  const a = Math.abs(value);
  const table = [[1e-12, 'p'], [1e-9, 'n'], [1e-6, 'µ'], [1e-3, 'm'], [1, ''], [1e3, 'k'], [1e6, 'M']];
  if (!(a > 0) || !Number.isFinite(a)) return { factor: 1, prefix: '' };
  let best = table[4];
  for (const t of table) if (a >= t[0] * 0.9999) best = t;
  return { factor: 1 / best[0], prefix: best[1] };
}

/** Tick labels that tell neighbouring ticks apart at any magnitude (uPlot's axis `values`). */
export function tickValues(u, splits, axisIdx, space, incr) {
  const fin = splits.filter(Number.isFinite);
  if (!fin.length) return splits.map(() => '');
  const max = Math.max(...fin.map(Math.abs));
  const step = Math.abs(incr) || (fin.length > 1 ? Math.abs(fin[1] - fin[0]) : max) || 1;
  if (max === 0) return splits.map(() => '0');
  if (max >= 1e5 || max < 1e-3) {
    const digits = Math.max(0, Math.min(6, Math.ceil(Math.log10(max / step) - 1e-9)));
    return splits.map(v => (Math.abs(v) < step * 1e-6 ? '0' : v.toExponential(digits).replace('e+', 'e')));
  }
  const str = String(+step.toPrecision(6));
  const dec = str.includes('e') ? Math.min(12, Math.ceil(-Math.log10(step))) : (str.split('.')[1] || '').length;
  return splits.map(v => (Math.abs(v) < step * 1e-6 ? '0' : v.toFixed(dec)));
}

/**
 * A transparent canvas over a uPlot chart, with the same size and pixel grid as the chart's own
 * canvas (so valToPos(…, true) and u.bbox address it too). Layers stack in the order made.
 */
export class Layer {
  constructor(u) {
    this.u = u;
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'layer';
    this.ctx = this.canvas.getContext('2d');
    u.over.before(this.canvas);  // under u.over, which keeps the cursor and the mouse
  }

  /**
   * The layer's context, resized to the chart's canvas, and cleared unless `keep` (when the caller
   * paints over every pixel it painted last time: clearing costs a noticeable part of a frame).
   */
  begin(keep = false) {
    const { width, height } = this.u.ctx.canvas;
    if (this.canvas.width !== width || this.canvas.height !== height) { this.canvas.width = width; this.canvas.height = height; }
    else if (!keep) this.ctx.clearRect(0, 0, width, height);
    return this.ctx;
  }
}

/** Chart u with its layers on top, as one canvas (for export). */
export function flatten(u) {
  const base = u.ctx.canvas;
  const out = document.createElement('canvas');
  out.width = base.width; out.height = base.height;
  const ctx = out.getContext('2d');
  for (const c of base.parentNode.querySelectorAll(':scope > canvas')) ctx.drawImage(c, 0, 0);
  return out;
}

// A plain array for uPlot's data, gaps (NaN, undefined) as null. A loop: Array.from(typedArray, f)
// goes through the iterator protocol, several times slower, and this runs on every redraw.
function plotColumn(arr) {
  const out = new Array(arr.length);
  for (let i = 0; i < arr.length; i++) { const x = arr[i]; out[i] = x === null || x === undefined || Number.isNaN(x) ? null : x; }
  return out;
}

export class LineChart {
  /**
   * el: container; cfg: {title, xLabel, yLabel, y2Label, height, overlay(u, ctx) on the layer,
   * underlay(u) under the series, yRange, xRange, filename}
   */
  constructor(el, cfg) {
    this.el = el;
    this.cfg = cfg;
    this.u = null;
    this.layer = null;
    this.spec = null;
    this.sig = '';
    // resize on the next frame: resizing inside the observer's callback would re-trigger it
    this.ro = new ResizeObserver(() => { if (!this.rf) this.rf = requestAnimationFrame(() => { this.rf = 0; this.resize(); }); });
    this.ro.observe(el);
  }

  height() {
    const h = this.cfg.height || 260;
    return theme.big ? Math.round(h * 1.3) : h;
  }

  resize() {
    if (!this.u) return;
    const w = Math.max(200, this.el.clientWidth);
    if (Math.abs(w - this.u.width) > 1 || this.u.height !== this.height()) this.u.setSize({ width: w, height: this.height() });
  }

  /** spec: {x: Array, series: [{label, color, dash, width, scale, points, values}], xLabel?, yLabel?, meta} */
  update(spec) {
    this.spec = spec;
    const sig = JSON.stringify([spec.series.map(s => [s.label, s.color, s.dash, s.width, s.scale, !!s.points, !!s.pointsOnly]),
      spec.xLabel, spec.yLabel, spec.y2Label, theme.big]);
    const data = [plotColumn(spec.x), ...spec.series.map(s => plotColumn(s.values))];
    if (this.u && sig === this.sig) {
      this.u.setData(data);
      return;
    }
    this.sig = sig;
    if (this.u) this.u.destroy();
    this.el.textContent = '';
    this.u = new uPlot(this.options(spec), data, this.el);
  }

  /** Repaint the overlay only (its marks moved, the data and scales did not). */
  redrawOverlay() {
    if (!this.layer) return;
    const ctx = this.layer.begin();
    if (this.cfg.overlay) this.cfg.overlay(this.layer.u, ctx);
  }

  options(spec) {
    const f = fontPx(), ls = lineScale();
    const font = `${f}px system-ui, sans-serif`;
    const labelFont = `bold ${f}px system-ui, sans-serif`;
    const axis = (label, extra = {}) => ({
      label, font, labelFont, stroke: '#222', labelSize: f + 10,
      grid: { stroke: '#e3e3e3', width: 1 }, ticks: { stroke: '#999', width: 1, size: 6 }, values: tickValues,
      size: (u, values) => {
        if (!values) return 50;
        const longest = Math.max(...values.map(v => String(v).length));
        return Math.max(40, longest * f * 0.62 + 16);
      },
      ...extra,
    });
    const cfg = this.cfg;
    const scales = { x: { time: false } };
    if (cfg.xRange) scales.x.range = cfg.xRange;
    scales.y = cfg.yRange ? { range: cfg.yRange } : {};
    const axes = [axis(spec.xLabel || cfg.xLabel, { size: f * 2 + 20 }), axis(spec.yLabel || cfg.yLabel)];
    if (spec.y2Label || cfg.y2Label) {
      scales.y2 = cfg.y2Range ? { range: cfg.y2Range } : {};
      axes.push(axis(spec.y2Label || cfg.y2Label, { scale: 'y2', side: 1, grid: { show: false } }));
    }
    return {
      width: Math.max(200, this.el.clientWidth),
      height: this.height(),
      scales,
      axes,
      series: [
        { label: spec.xLabel || cfg.xLabel, value: (u, v) => fmt(v) },
        ...spec.series.map(s => ({
          label: s.label,
          stroke: s.color,
          width: (s.width || 2) * ls,
          dash: s.dash && s.dash.length ? s.dash.map(d => d * ls) : undefined,
          scale: s.scale || 'y',
          points: s.points || s.pointsOnly ? { show: true, size: (s.pointSize || 7) * ls, fill: s.color, stroke: s.color } : { show: false },
          ...(s.pointsOnly ? { paths: () => null } : {}),
          spanGaps: false,
          value: (u, v) => fmt(v),
        })),
      ],
      legend: { live: true },
      cursor: { drag: { x: true, y: false, setScale: true }, points: { size: 8 * ls } },
      hooks: {
        init: [u => { this.layer = new Layer(u); }],
        drawClear: [u => { if (cfg.underlay) cfg.underlay(u); }],
        draw: [() => this.redrawOverlay()],
      },
    };
  }

  // ---- export ----
  pngCanvas() {
    const s = this.spec;
    return compose({
      title: this.cfg.title,
      subtitle: this.cfg.subtitle ? this.cfg.subtitle() : '',
      rows: [[flatten(this.u)]],
      legend: s.series.map(x => ({ label: x.label, color: x.color, dash: x.dash })),
    });
  }
  exportPng() { if (this.u) downloadCanvas(this.cfg.filename + '.png', this.pngCanvas()); }
  exportCsv() {
    if (!this.spec) return;
    const s = this.spec;
    const cols = [{ name: s.xLabel || this.cfg.xLabel, values: Array.from(s.x) },
      ...s.series.map(x => ({ name: x.label, values: Array.from(x.values) }))];
    download(this.cfg.filename + '.csv', toCsv(cols, this.cfg.subtitle ? this.cfg.subtitle() : ''), 'text/csv');
  }
  exportJson() {
    if (!this.spec) return;
    const s = this.spec;
    const obj = {
      title: this.cfg.title,
      context: this.cfg.subtitle ? this.cfg.subtitle() : '',
      x: { label: s.xLabel || this.cfg.xLabel, values: s.x },
      series: s.series.map(x => ({ label: x.label, values: x.values })),
      ...(s.meta ? { meta: s.meta } : {}),
    };
    download(this.cfg.filename + '.json', toJson(obj), 'application/json');
  }
}

// ---- overlay drawing helpers: on ctx (a chart's canvas or its Layer), in canvas px of chart u ----

// Text beside canvas x `cx`, `gap` to its right, or to its left where it would leave the plot.
function sideLabel(ctx, u, text, cx, y, gap) {
  const tw = ctx.measureText(text).width;
  ctx.textAlign = 'left'; ctx.textBaseline = 'alphabetic';
  ctx.fillText(text, cx + gap + tw > u.bbox.left + u.bbox.width ? cx - gap - tw : cx + gap, y);
}

export function vline(ctx, u, x, { color = '#000', dash = [6, 4], width = 1.5, label } = {}) {
  if (x === null || x === undefined || !Number.isFinite(x)) return;
  const cx = u.valToPos(x, 'x', true);
  const { left, top, width: w, height: h } = u.bbox;
  if (cx < left - 1 || cx > left + w + 1) return;
  ctx.save();
  ctx.strokeStyle = color; ctx.lineWidth = width * devicePixelRatio * lineScale();
  ctx.setLineDash(dash.map(d => d * devicePixelRatio));
  ctx.beginPath(); ctx.moveTo(cx, top); ctx.lineTo(cx, top + h); ctx.stroke();
  if (label) {
    ctx.setLineDash([]);
    ctx.fillStyle = color;
    ctx.font = `${fontPx() * devicePixelRatio}px system-ui, sans-serif`;
    sideLabel(ctx, u, label, cx, top + (fontPx() + 2) * devicePixelRatio, 4 * devicePixelRatio);
  }
  ctx.restore();
}

export function marker(ctx, u, x, y, { color = '#000', fill = true, size = 8, scale = 'y', label } = {}) {
  if (![x, y].every(Number.isFinite)) return;
  const cx = u.valToPos(x, 'x', true), cy = u.valToPos(y, scale, true);
  const d = devicePixelRatio * lineScale();
  ctx.save();
  ctx.beginPath(); ctx.arc(cx, cy, size * d, 0, 2 * Math.PI);
  ctx.lineWidth = 2.5 * d; ctx.strokeStyle = color;
  if (fill) { ctx.fillStyle = color; ctx.fill(); } else { ctx.fillStyle = '#fff'; ctx.fill(); }
  ctx.stroke();
  if (label) {
    ctx.fillStyle = '#111';
    ctx.font = `bold ${fontPx() * devicePixelRatio}px system-ui, sans-serif`;
    sideLabel(ctx, u, label, cx, cy - (size + 2) * d, (size + 4) * d);
  }
  ctx.restore();
}

export function arrow(ctx, u, x0, y0, x1, y1, { color = '#000', width = 2.5, scale = 'y', dash = [] } = {}) {
  const ax = u.valToPos(x0, 'x', true), ay = u.valToPos(y0, scale, true);
  const bx = u.valToPos(x1, 'x', true), by = u.valToPos(y1, scale, true);
  const d = devicePixelRatio * lineScale();
  const len = Math.hypot(bx - ax, by - ay);
  if (!(len > 2)) return;
  const ux = (bx - ax) / len, uy = (by - ay) / len, hl = Math.min(14 * d, len * 0.6);
  ctx.save();
  ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = width * d;
  ctx.setLineDash(dash.map(q => q * d));
  ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx - ux * hl * 0.8, by - uy * hl * 0.8); ctx.stroke();
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.moveTo(bx, by);
  ctx.lineTo(bx - ux * hl - uy * hl * 0.45, by - uy * hl + ux * hl * 0.45);
  ctx.lineTo(bx - ux * hl + uy * hl * 0.45, by - uy * hl - ux * hl * 0.45);
  ctx.closePath(); ctx.fill();
  ctx.restore();
}

export { uPlot };
