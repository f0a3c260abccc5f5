// The eye section with a heat map of one field. Axes, ticks and the hover cursor come from
// uPlot; the heat map itself is rasterised here (barycentric interpolation over the solver's
// (r, φ) grid, drawn as ImageData) on a Layer over the plot, and the outline and labels on another
// above it, so a new field repaints the heat map only. The colour bar is a slim uPlot whose only
// axis is the value.
import { uPlot, Layer, flatten, theme, fmt, tickValues } from './charts.js';
import { makeScale } from './colormap.js';
import { compose, toCsv, toJson, download, downloadCanvas } from './export.js';

const fontPx = () => (theme.big ? 18 : 13);

export class EyeView {
  /** el: container; cfg: {title, filename} */
  constructor(el, cfg) {
    this.el = el;
    this.cfg = cfg;
    this.c = null;            // content
    this.u = null;            // eye plot
    this.heat = null;         // Layer over it: the heat map
    this.marks = null;        // Layer over that: arrows, outline, labels, probe
    this.bar = null;          // colour bar
    this.heatPut = null;      // where the heat layer's image is: {img, left, top}
    this.ramp = null;         // the bar's colours {kind, height, canvas}
    this.raster = null;       // {img, px, aff: the field per triangle, cov, W, H, left, top}
    this.dirty = true;        // values or colour scale changed since the last raster
    this.probe = null;        // keyboard probe {x, y} in mm
    this.scale = null;
    el.classList.add('eye-view');
    el.innerHTML = '';
    this.titleEl = document.createElement('div');
    this.titleEl.className = 'eye-title';
    const row = document.createElement('div');
    row.className = 'eye-row';
    this.plotEl = document.createElement('div');
    this.plotEl.className = 'eye-plot';
    this.plotEl.tabIndex = 0;
    this.plotEl.setAttribute('role', 'img');
    this.barEl = document.createElement('div');
    this.barEl.className = 'eye-bar';
    row.append(this.plotEl, this.barEl);
    this.readout = document.createElement('p');
    this.readout.className = 'readout';
    this.readout.setAttribute('aria-live', 'polite');
    this.note = document.createElement('p');
    this.note.className = 'eye-note';
    el.append(this.titleEl, row, this.readout, this.note);
    this.plotEl.addEventListener('keydown', e => this.onKey(e));
    this.plotEl.addEventListener('blur', () => { this.probe = null; this.drawMarks(); });
    this.ro = new ResizeObserver(() => { if (!this.rf) this.rf = requestAnimationFrame(() => { this.rf = 0; this.layout(); }); });
    this.ro.observe(el);
  }

  /**
   * content: {geometry, field, quantity, label, unit, limits: {min,max}|null, kind, arrows, title, note}
   * or {error: message, title}
   */
  set(content) {
    const prev = this.c;
    this.c = content;
    this.titleEl.textContent = content.title || '';
    if (content.error) {
      this.note.textContent = content.error;
      this.note.classList.add('error');
      return;
    }
    this.note.classList.remove('error');
    this.note.textContent = content.note || '';
    const f = content.field;
    const lim = content.limits || { min: f.min, max: f.max };
    this.scale = makeScale(content.kind, lim.min, lim.max);
    this.dirty = true;
    const ext = this.extents(content.geometry);
    const extKey = ext.join(',');
    if (!this.u || this.extKey !== extKey || this.big !== theme.big) {
      this.extKey = extKey;
      this.ext = ext;
      this.build();
    } else {
      this.drawHeat();
      // the outline and labels stay while the geometry does; arrows follow the field
      if (prev.geometry !== content.geometry || content.arrows || prev.arrows) this.drawMarks();
    }
    this.updateBar();
    this.plotEl.setAttribute('aria-label', `Eye section, heat map of ${content.label}${content.unit === '1' ? ' (normalised mode shape)' : ' in ' + content.unit}; range ${fmt(f.min)} to ${fmt(f.max)}. Arrow keys move a probe.`);
    if (!this.probe) this.readout.textContent = this.defaultReadout();
  }

  get unitText() { return this.c.unit === '1' ? '' : ' ' + this.c.unit; }

  defaultReadout() {
    const f = this.c.field;
    return `${this.c.label}: min ${fmt(f.min)}${this.unitText}, max ${fmt(f.max)}${this.unitText}${this.c.unit === '1' ? ' (normalised mode shape)' : ''}. Hover (or focus and use arrow keys) to read a value.`;
  }

  extents(g) {
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (let i = 0; i < g.outline.x_mm.length; i++) {
      x0 = Math.min(x0, g.outline.x_mm[i]); x1 = Math.max(x1, g.outline.x_mm[i]);
      y0 = Math.min(y0, g.outline.y_mm[i]); y1 = Math.max(y1, g.outline.y_mm[i]);
    }
    const px = 0.05 * (x1 - x0), py = 0.04 * (y1 - y0);
    return [x0 - px * 2, x1 + px, y0 - py, y1 + py].map(v => Math.round(v * 1000) / 1000);
  }

  sizes() {
    const f = fontPx();
    const barW = theme.big ? 150 : 118;
    const W = Math.max(260, this.el.clientWidth);
    const pw = W - barW;
    const xAxis = f * 2 + 22, yAxis = f * 3 + 26, pad = 12;
    const [x0, x1, y0, y1] = this.ext;
    let areaW = pw - yAxis - pad;
    let areaH = areaW * (y1 - y0) / (x1 - x0);
    const cap = Math.max(260, window.innerHeight * 0.75);
    if (areaH > cap) { areaH = cap; areaW = areaH * (x1 - x0) / (y1 - y0); }
    return { barW, pw: Math.round(areaW + yAxis + pad), h: Math.round(areaH + xAxis + pad), xAxis, yAxis, pad };
  }

  build() {
    if (this.u) this.u.destroy();
    if (this.bar) { this.bar.destroy(); this.bar = null; }
    this.big = theme.big;
    const s = this.sizes();
    const f = fontPx();
    const font = `${f}px system-ui, sans-serif`, labelFont = `bold ${f}px system-ui, sans-serif`;
    const [x0, x1, y0, y1] = this.ext;
    this.xr = [x0, x1]; this.yr = [y0, y1];
    const opts = {
      width: s.pw, height: s.h,
      padding: [s.pad, s.pad, 0, 0],
      scales: { x: { time: false, auto: false, range: () => this.xr }, y: { auto: false, range: () => this.yr } },
      axes: [
        { label: 'x (mm), eye axis → posterior pole', font, labelFont, size: s.xAxis, labelSize: f + 8, grid: { stroke: '#ececec' }, stroke: '#222' },
        { label: 'y (mm), lateral', font, labelFont, size: s.yAxis, labelSize: f + 8, grid: { stroke: '#ececec' }, stroke: '#222' },
      ],
      series: [{}, { label: 'field', show: false }],
      legend: { show: false },
      cursor: { drag: { x: false, y: false, setScale: false }, points: { show: false }, x: true, y: true },
      hooks: {
        // (setScale inside these hooks would re-enter uPlot's commit: defer it)
        ready: [u => queueMicrotask(() => this.fitAspect(u))],
        setSize: [u => queueMicrotask(() => this.fitAspect(u))],
        init: [u => { this.heat = new Layer(u); this.marks = new Layer(u); }],
        draw: [() => { this.drawHeat(); this.drawMarks(); }],
        setCursor: [u => this.hover(u)],
      },
    };
    this.plotEl.textContent = '';
    this.u = new uPlot(opts, [[x0, x1], [null, null]], this.plotEl);
    this.buildBar(s);
  }

  layout() {
    if (!this.u || !this.c || this.c.error) return;
    const s = this.sizes();
    if (Math.abs(this.u.width - s.pw) > 1 || Math.abs(this.u.height - s.h) > 1) {
      this.dirty = true;
      this.u.setSize({ width: s.pw, height: s.h });
      if (this.bar) this.bar.setSize({ width: s.barW, height: s.h });
    }
  }

  fitAspect(u) {
    const [x0, x1, y0, y1] = this.ext;
    const pw = u.bbox.width, ph = u.bbox.height;
    if (!(pw > 0 && ph > 0)) return;
    const k = Math.max((x1 - x0) / pw, (y1 - y0) / ph);
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    const xmin = cx - k * pw / 2, ymin = cy - k * ph / 2;
    if (Math.abs(u.scales.x.min - xmin) < 1e-9 && Math.abs(u.scales.y.min - ymin) < 1e-9) return;
    this.dirty = true;
    this.xr = [xmin, cx + k * pw / 2];
    this.yr = [ymin, cy + k * ph / 2];
    u.setScale('x', { min: this.xr[0], max: this.xr[1] });
    u.setScale('y', { min: this.yr[0], max: this.yr[1] });
  }

  // ---------- heat map ----------
  // Which triangle of the (r, φ) grid covers each pixel. It depends on the node positions and the
  // view only, not on the values, so a new time or amplitude only re-shades. Inside a triangle the
  // field is affine in the pixel position, so shading walks the triangle's row runs adding one
  // step per pixel instead of reading a triangle and weights for every pixel.
  coverage(u, f, W, H) {
    const xs = u.scales.x, ys = u.scales.y;
    const n = f.nr * f.nphi;
    const key = [W, H, xs.min, xs.max, ys.min, ys.max, f.nr, f.nphi, f.x_mm[n - 1], f.y_mm[n - 1], f.x_mm[(n >> 1) + 3], f.y_mm[(n >> 1) + 3]].join(',');
    if (this.cov && this.cov.key === key) return this.cov;
    const ax = W / (xs.max - xs.min), ay = H / (ys.max - ys.min);
    const px = new Float32Array(n), py = new Float32Array(n);
    for (let i = 0; i < n; i++) { px[i] = (f.x_mm[i] - xs.min) * ax; py[i] = (ys.max - f.y_mm[i]) * ay; }
    const ntri = 2 * (f.nr - 1) * (f.nphi - 1);
    const tri = new Int32Array(W * H).fill(-1);  // the triangle under each pixel, -1 outside
    const corners = new Int32Array(ntri * 3);
    // per triangle: corner 2 (x2, y2) and the barycentric weights' gradients (a0x, a0y, a1x, a1y)
    const geo = new Float64Array(ntri * 6);
    let nt = 0;
    const addTri = (a, b, c) => {
      const t = nt++;
      corners[t * 3] = a; corners[t * 3 + 1] = b; corners[t * 3 + 2] = c;
      const x0 = px[a], y0 = py[a], x1 = px[b], y1 = py[b], x2 = px[c], y2 = py[c];
      const det = (y1 - y2) * (x0 - x2) + (x2 - x1) * (y0 - y2);
      if (Math.abs(det) < 1e-9) return;
      const minX = Math.max(0, Math.floor(Math.min(x0, x1, x2))), maxX = Math.min(W - 1, Math.ceil(Math.max(x0, x1, x2)));
      const minY = Math.max(0, Math.floor(Math.min(y0, y1, y2))), maxY = Math.min(H - 1, Math.ceil(Math.max(y0, y1, y2)));
      const inv = 1 / det, eps = -1e-4;
      // w0, w1 are affine in the pixel position: step them by addition along a row
      const a0x = (y1 - y2) * inv, a0y = (x2 - x1) * inv, a1x = (y2 - y0) * inv, a1y = (x0 - x2) * inv;
      geo.set([x2, y2, a0x, a0y, a1x, a1y], t * 6);
      for (let yy = minY; yy <= maxY; yy++) {
        const cy = yy + 0.5 - y2, cx0 = minX + 0.5 - x2;
        let w0 = a0x * cx0 + a0y * cy, w1 = a1x * cx0 + a1y * cy;
        for (let xx = minX; xx <= maxX; xx++, w0 += a0x, w1 += a1x) {
          if (w0 < eps || w1 < eps || 1 - w0 - w1 < eps) continue;
          tri[yy * W + xx] = t;
        }
      }
    };
    const np = f.nphi;
    for (let i = 0; i + 1 < f.nr; i++) {
      for (let k = 0; k + 1 < np; k++) {
        const a = i * np + k, b = (i + 1) * np + k, c = (i + 1) * np + k + 1, d = i * np + k + 1;
        addTri(a, b, c); addTri(a, c, d);
      }
    }
    this.cov = { key, W, tri, corners, geo, ...rowRuns(tri, W, ntri), rim: this.rim(tri, W, H, xs, ys, ax, ay) };
    return this.cov;
  }

  // The grid's chords cut slightly inside the curved retina (most near the posterior pole, where
  // the rings shrink to a point): the pixels between the chords and the outline show their nearest
  // covered neighbour, so the colour reaches the drawn outline. Pairs [pixel, its neighbour, …].
  rim(tri, W, H, xs, ys, ax, ay) {
    const g = this.c.geometry;
    const mask = document.createElement('canvas');
    mask.width = W; mask.height = H;
    const mc = mask.getContext('2d');
    mc.beginPath();
    for (let i = 0; i < g.outline.x_mm.length; i++) {
      const x = (g.outline.x_mm[i] - xs.min) * ax, y = (ys.max - g.outline.y_mm[i]) * ay;
      i ? mc.lineTo(x, y) : mc.moveTo(x, y);
    }
    mc.closePath();
    mc.fill();
    const alpha = mc.getImageData(0, 0, W, H).data;
    const R = Math.ceil(10 * devicePixelRatio);
    const pairs = [];
    for (let y = 0; y < H; y++) {
      for (let x = 0; x < W; x++) {
        const p = y * W + x;
        if (tri[p] >= 0 || alpha[p * 4 + 3] < 100) continue;
        let best = -1;
        for (let d = 1; d <= R && best < 0; d++) {
          for (const [qx, qy] of [[x - d, y], [x + d, y], [x, y - d], [x, y + d], [x - d, y - d], [x + d, y - d], [x - d, y + d], [x + d, y + d]]) {
            if (qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
            const q = qy * W + qx;
            if (tri[q] >= 0) { best = q; break; }
          }
        }
        if (best >= 0) pairs.push(p, best);
      }
    }
    return Int32Array.from(pairs);
  }

  rasterize(u) {
    const { left, top, width, height } = u.bbox;
    const W = Math.max(1, Math.floor(width)), H = Math.max(1, Math.floor(height));
    const f = this.c.field;
    const cov = this.coverage(u, f, W, H);
    let r = this.raster;
    if (!r || r.cov !== cov) {
      // pixels outside the vitreous stay transparent: only covered ones are written below
      const img = new ImageData(W, H);
      r = { img, px: new Int32Array(img.data.buffer), aff: new Float64Array(cov.corners.length), cov, W, H };
    }
    r.left = left; r.top = top;
    const { corners, geo, start, runs, rim } = cov, { px, aff } = r, val = f.values;
    const { rgba, lo, hi } = this.scale, last = rgba.length - 1, k = last / (hi - lo);
    for (let t = 0, g = 0; t + 1 < start.length; t++, g += 6) {
      // the field in the triangle, affine in the pixel centre (x, y): c + bx·x + by·y
      const C = val[corners[t * 3 + 2]], dA = val[corners[t * 3]] - C, dB = val[corners[t * 3 + 1]] - C;
      const bx = dA * geo[g + 2] + dB * geo[g + 4], by = dA * geo[g + 3] + dB * geo[g + 5];
      const c = C - bx * geo[g] - by * geo[g + 1], step = bx * k;
      aff[t * 3] = c; aff[t * 3 + 1] = bx; aff[t * 3 + 2] = by;
      for (let j = start[t] * 3, e = start[t + 1] * 3; j < e; j += 3) {
        const x = runs[j], y = runs[j + 1], p0 = y * W + x;
        let ci = (c + bx * (x + 0.5) + by * (y + 0.5) - lo) * k;  // the colour index, unrounded
        for (let p = p0, end = p0 + runs[j + 2]; p < end; p++, ci += step) {
          // round(ci) clamped to the bar (Math.round is slow here)
          px[p] = rgba[ci > 0 ? (ci < last ? (ci + 0.5) | 0 : last) : 0];
        }
      }
    }
    for (let i = 0; i < rim.length; i += 2) px[rim[i]] = px[rim[i + 1]];
    this.raster = r;
  }

  drawHeat() {
    if (!this.heat || !this.c || this.c.error) return;
    const u = this.heat.u;
    if (this.dirty || !this.raster || this.raster.left !== u.bbox.left || this.raster.top !== u.bbox.top) { this.rasterize(u); this.dirty = false; }
    const { img, left, top } = this.raster, last = this.heatPut;
    // the image replaces every pixel of its rectangle: where it was put last time needs no clearing
    this.heat.begin(!!last && last.img === img && last.left === left && last.top === top).putImageData(img, left, top);
    this.heatPut = { img, left, top };
  }

  drawMarks() {
    if (!this.marks || !this.c || this.c.error) return;
    const u = this.marks.u;
    const ctx = this.marks.begin(), dpr = devicePixelRatio, big = theme.big ? 1.4 : 1;
    const { left, top, width, height } = u.bbox;
    ctx.save();
    ctx.beginPath(); ctx.rect(left, top, width, height); ctx.clip();
    const X = x => u.valToPos(x, 'x', true), Y = y => u.valToPos(y, 'y', true);
    const g = this.c.geometry;
    const path = (xs, ys) => { ctx.beginPath(); for (let i = 0; i < xs.length; i++) { const a = X(xs[i]), b = Y(ys[i]); i ? ctx.lineTo(a, b) : ctx.moveTo(a, b); } };
    const label = (text, x, y, { align = 'left', color = '#111', bold = true } = {}) => {
      ctx.font = `${bold ? 'bold ' : ''}${fontPx() * dpr}px system-ui, sans-serif`;
      ctx.textAlign = align; ctx.textBaseline = 'middle';
      ctx.lineWidth = 4 * dpr; ctx.strokeStyle = 'rgba(255,255,255,0.9)'; ctx.lineJoin = 'round';
      ctx.strokeText(text, x, y); ctx.fillStyle = color; ctx.fillText(text, x, y);
    };
    // displacement arrows
    if (this.c.arrows) this.drawArrows(u, ctx);
    // retina + lens plane outline
    path(g.outline.x_mm, g.outline.y_mm);
    ctx.strokeStyle = '#222'; ctx.lineWidth = 2.2 * dpr * big; ctx.setLineDash([]); ctx.stroke();
    // lens plane (x = 0 between the lens edges)
    const le = g.lens_edge_radius_mm;
    ctx.beginPath(); ctx.moveTo(X(0), Y(-le)); ctx.lineTo(X(0), Y(le));
    ctx.strokeStyle = '#5e3c99'; ctx.lineWidth = 4 * dpr * big; ctx.stroke();
    // interface C4
    path(g.interface.x_mm, g.interface.y_mm);
    ctx.strokeStyle = '#000'; ctx.lineWidth = 2.5 * dpr * big; ctx.setLineDash([7 * dpr, 4 * dpr]); ctx.stroke();
    ctx.setLineDash([]);
    // labels
    ctx.save();
    ctx.translate(X(0) - 12 * dpr * big, Y(0));
    ctx.rotate(-Math.PI / 2);
    label('lens plane', 0, 0, { align: 'center', color: '#5e3c99' });
    ctx.restore();
    const rd = g.detachment_radius_mm, r0 = g.max_radius_mm;
    const mid = Math.floor(g.interface.x_mm.length / 2);
    label('C4', X(g.interface.x_mm[mid]) - 8 * dpr, Y(g.interface.y_mm[mid]) - 14 * dpr * big, { align: 'right' });
    label('S1 attached', X(rd * 0.42), Y(0), { align: 'center', bold: false });
    if ((X(r0) - X(rd)) > 34 * dpr) label('S2', X((rd + r0) / 2), Y(0), { align: 'center', bold: false });
    for (const [p, name] of [[g.point_a, 'a'], [g.point_b, 'b']]) {
      ctx.beginPath(); ctx.arc(X(p.x_mm), Y(p.y_mm), 5.5 * dpr * big, 0, 2 * Math.PI);
      ctx.fillStyle = '#000'; ctx.fill(); ctx.lineWidth = 2 * dpr; ctx.strokeStyle = '#fff'; ctx.stroke();
      label(name, X(p.x_mm) + 10 * dpr * big, Y(p.y_mm) + (p.y_mm >= 0 ? -12 : 12) * dpr * big);
    }
    // origin O
    ctx.beginPath(); ctx.arc(X(0), Y(0), 3.5 * dpr * big, 0, 2 * Math.PI); ctx.fillStyle = '#000'; ctx.fill();
    label('O', X(0) + 8 * dpr, Y(0) + 14 * dpr * big);
    // keyboard probe
    if (this.probe) {
      const a = X(this.probe.x), b = Y(this.probe.y);
      ctx.strokeStyle = '#000'; ctx.lineWidth = 2 * dpr;
      ctx.beginPath(); ctx.moveTo(a - 10 * dpr, b); ctx.lineTo(a + 10 * dpr, b); ctx.moveTo(a, b - 10 * dpr); ctx.lineTo(a, b + 10 * dpr); ctx.stroke();
    }
    ctx.restore();
  }

  drawArrows(u, ctx) {
    const f = this.c.field, dpr = devicePixelRatio;
    const si = Math.max(1, Math.round((f.nr - 1) / 9)), sk = Math.max(1, Math.round((f.nphi - 1) / 14));
    let m = 0;
    const pts = [];
    for (let i = si; i < f.nr; i += si) {
      for (let k = 0; k < f.nphi; k += sk) {
        const id = i * f.nphi + k;
        const x = f.x_mm[id], y = f.y_mm[id];
        const ph = Math.atan2(y, x);
        const ur = f.u_um[id], vp = f.v_um[id];
        const dx = ur * Math.cos(ph) - vp * Math.sin(ph), dy = ur * Math.sin(ph) + vp * Math.cos(ph);
        m = Math.max(m, Math.hypot(dx, dy));
        pts.push([x, y, dx, dy]);
      }
    }
    this.arrowMax = m;
    if (!(m > 0)) return;
    const L = 24 * dpr * (theme.big ? 1.3 : 1);
    ctx.save();
    ctx.strokeStyle = '#111'; ctx.fillStyle = '#111'; ctx.lineWidth = 1.4 * dpr;
    for (const [x, y, dx, dy] of pts) {
      const ax = u.valToPos(x, 'x', true), ay = u.valToPos(y, 'y', true);
      const len = Math.hypot(dx, dy) / m * L;
      if (len < 1.5 * dpr) continue;
      const ux = dx / Math.hypot(dx, dy), uy = -dy / Math.hypot(dx, dy);
      const bx = ax + ux * len, by = ay + uy * len, h = Math.min(6 * dpr, len * 0.5);
      ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(bx, by);
      ctx.lineTo(bx - ux * h - uy * h * 0.5, by - uy * h + ux * h * 0.5);
      ctx.lineTo(bx - ux * h + uy * h * 0.5, by - uy * h - ux * h * 0.5);
      ctx.closePath(); ctx.fill();
    }
    ctx.restore();
  }

  /** value of the raster at (x, y) mm, NaN outside */
  valueAt(x, y) {
    if (!this.raster || !this.u) return NaN;
    const u = this.u;
    const cx = Math.floor(u.valToPos(x, 'x', true) - this.raster.left), cy = Math.floor(u.valToPos(y, 'y', true) - this.raster.top);
    if (cx < 0 || cy < 0 || cx >= this.raster.W || cy >= this.raster.H) return NaN;
    return pixelValue(this.raster, cy * this.raster.W + cx);
  }

  describe(x, y) {
    const val = this.valueAt(x, y);
    const pos = `x = ${x.toFixed(2)} mm, y = ${y.toFixed(2)} mm`;
    if (Number.isNaN(val)) return `${pos}: outside the vitreous`;
    const r = Math.hypot(x, y);
    const region = r > this.c.geometry.detachment_radius_mm ? 'S2, detached region' : 'S1, attached gel';
    return `${pos} (r = ${r.toFixed(2)} mm, ${region}): ${this.c.label} = ${fmt(val)}${this.unitText}`;
  }

  hover(u) {
    if (!this.c || this.c.error) return;
    const { left, top } = u.cursor;
    if (left == null || left < 0 || top < 0) {
      this.readout.textContent = this.probe ? this.describe(this.probe.x, this.probe.y) : this.defaultReadout();
      return;
    }
    this.readout.textContent = this.describe(u.posToVal(left, 'x'), u.posToVal(top, 'y'));
  }

  onKey(e) {
    if (!this.u || !this.c || this.c.error) return;
    const step = e.shiftKey ? 1 : 0.25;
    const d = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] }[e.key];
    if (!d) return;
    e.preventDefault();
    if (!this.probe) this.probe = { x: this.c.geometry.detachment_radius_mm * 0.6, y: 0 };
    this.probe.x += d[0]; this.probe.y += d[1];
    this.readout.textContent = this.describe(this.probe.x, this.probe.y);
    this.drawMarks();
  }

  // ---------- colour bar ----------
  buildBar(s) {
    const f = fontPx();
    const font = `${f}px system-ui, sans-serif`, labelFont = `bold ${f}px system-ui, sans-serif`;
    const opts = {
      width: s.barW, height: s.h,
      padding: [s.pad, 0, s.xAxis, 10],
      scales: { x: { time: false, auto: false, range: [0, 1] }, y: { auto: false, range: [this.scale.lo, this.scale.hi] } },
      axes: [
        { show: false },
        { scale: 'y', side: 1, font, labelFont, labelSize: f + 8, values: tickValues, size: s.barW - 10 - (theme.big ? 30 : 24) - (f + 8), grid: { show: false }, stroke: '#222', label: this.barLabel() },
      ],
      series: [{}],
      legend: { show: false },
      cursor: { show: false },
      hooks: { draw: [u => this.drawBar(u)] },
    };
    this.barEl.textContent = '';
    this.bar = new uPlot(opts, [[0, 1]], this.barEl);
  }

  barLabel() { return `${this.c.label} (${this.c.unit === '1' ? 'normalised' : this.c.unit})`; }

  updateBar() {
    if (!this.bar) return;
    const lab = this.barLabel();
    if (this.bar.axes[1].label !== lab) {
      this.bar.axes[1].label = lab;
      // axis labels are baked into the DOM at build time
      const el = this.barEl.querySelector('.u-label');
      if (el) el.textContent = lab;
    }
    this.bar.setScale('y', { min: this.scale.lo, max: this.scale.hi });
  }

  drawBar(u) {
    if (!this.scale) return;
    const { left, top, width, height } = u.bbox;
    const ctx = u.ctx, ramp = this.rampCanvas(height);
    ctx.save();
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(ramp, left, top, width, ramp.height);
    ctx.strokeStyle = '#222'; ctx.lineWidth = 1;
    ctx.strokeRect(left + 0.5, top + 0.5, width - 1, height - 1);
    ctx.restore();
  }

  // The bar's colours as a one-pixel column, top = hi to bottom = lo. The same for any limits
  // (they are the bar's own ends), so a new field reuses it.
  rampCanvas(height) {
    const { kind, rgba } = this.scale;
    if (this.ramp && this.ramp.kind === kind && this.ramp.height === height) return this.ramp.canvas;
    const canvas = document.createElement('canvas');
    canvas.width = 1; canvas.height = Math.ceil(height);
    const img = new ImageData(1, canvas.height), px = new Int32Array(img.data.buffer), last = rgba.length - 1;
    for (let row = 0; row < canvas.height; row++) px[row] = rgba[Math.round((1 - row / height) * last)];
    canvas.getContext('2d').putImageData(img, 0, 0);
    this.ramp = { kind, height, canvas };
    return canvas;
  }

  // ---------- export ----------
  canvases() { return this.u ? [flatten(this.u), this.bar.ctx.canvas] : []; }

  csvColumns() {
    const f = this.c.field;
    return [
      { name: 'x_mm', values: Array.from(f.x_mm) }, { name: 'y_mm', values: Array.from(f.y_mm) },
      { name: `${this.c.quantity}_${this.c.unit}`, values: Array.from(f.values) },
      { name: 'u_um', values: Array.from(f.u_um || []) }, { name: 'v_um', values: Array.from(f.v_um || []) },
    ];
  }
}

// A coverage's row runs grouped by triangle: triangle t's runs are j = start[t] … start[t+1] − 1,
// run j the pixels x = runs[3j] … runs[3j] + runs[3j+2] − 1 of row y = runs[3j+1].
function rowRuns(tri, W, ntri) {
  const start = new Int32Array(ntri + 1), list = [];
  for (let p = 0; p < tri.length; p++) {
    const t = tri[p];
    if (t < 0 || (p % W && tri[p - 1] === t)) continue;
    let n = 1;
    while ((p + n) % W && tri[p + n] === t) n++;
    start[t + 1]++;
    list.push(p, n);
  }
  for (let t = 0; t < ntri; t++) start[t + 1] += start[t];
  const runs = new Uint16Array(list.length / 2 * 3), next = start.slice(0, ntri);
  for (let i = 0; i < list.length; i += 2) {
    const p = list[i], j = next[tri[p]]++ * 3;
    runs[j] = p % W; runs[j + 1] = Math.floor(p / W); runs[j + 2] = list[i + 1];
  }
  return { start, runs };
}

/** The field at pixel p of a raster (a rim pixel shows its neighbour's), NaN outside the vitreous. */
function pixelValue({ cov, aff }, p) {
  if (cov.tri[p] < 0) {
    // the rim's pairs are in pixel order
    const rim = cov.rim;
    let lo = 0, hi = rim.length / 2;
    while (lo < hi) { const m = (lo + hi) >> 1; if (rim[m * 2] < p) lo = m + 1; else hi = m; }
    if (rim[lo * 2] !== p) return NaN;
    p = rim[lo * 2 + 1];
  }
  const t = cov.tri[p] * 3, y = Math.floor(p / cov.W);
  return aff[t] + aff[t + 1] * (p - y * cov.W + 0.5) + aff[t + 2] * (y + 0.5);
}

export function exportEyeViews(views, { title, subtitle, filename, kind, extra }) {
  const ok = views.filter(v => v.c && !v.c.error && v.u);
  if (!ok.length) return;
  if (kind === 'png') {
    downloadCanvas(filename + '.png', compose({ title, subtitle, rows: [ok.flatMap(v => v.canvases())] }));
  } else if (kind === 'csv') {
    const cols = [];
    for (const v of ok) for (const c of v.csvColumns()) cols.push({ name: (ok.length > 1 ? v.c.model + ':' : '') + c.name, values: c.values });
    download(filename + '.csv', toCsv(cols, subtitle + '\ngrid node (i, k) at row i*nphi + k'), 'text/csv');
  } else {
    download(filename + '.json', toJson({ title, context: subtitle, ...extra, views: ok.map(v => ({ model: v.c.model, label: v.c.label, unit: v.c.unit, field: v.c.field, geometry: v.c.geometry })) }), 'application/json');
  }
}
