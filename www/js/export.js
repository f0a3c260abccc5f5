// Downloads: PNG of a canvas, CSV / JSON of a plot's data.

export function download(filename, blobOrText, type = 'text/plain') {
  const blob = blobOrText instanceof Blob ? blobOrText : new Blob([blobOrText], { type });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// Synchronous (toDataURL rather than toBlob) so the download stays inside the click's user
// gesture: browsers hold back later downloads once one arrives without a gesture.
export function downloadCanvas(filename, canvas) {
  const b64 = canvas.toDataURL('image/png').split(',')[1];
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  download(filename, new Blob([bytes], { type: 'image/png' }));
}

function csvCell(x) {
  if (x === null || x === undefined || (typeof x === 'number' && Number.isNaN(x))) return '';
  if (typeof x === 'number') return String(x);
  const s = String(x);
  return /[",\n]/.test(s) ? '"' + s.replace(/"/g, '""') + '"' : s;
}

/** columns: [{name, values}] of equal length (shorter columns are padded with blanks). */
export function toCsv(columns, comment) {
  const n = Math.max(0, ...columns.map(c => c.values.length));
  const lines = [];
  if (comment) for (const l of comment.split('\n')) lines.push('# ' + l);
  lines.push(columns.map(c => csvCell(c.name)).join(','));
  for (let i = 0; i < n; i++) lines.push(columns.map(c => csvCell(c.values[i])).join(','));
  return lines.join('\n') + '\n';
}

/** JSON with typed arrays as plain arrays and NaN as null. */
export function toJson(obj) {
  return JSON.stringify(obj, (k, val) => {
    if (ArrayBuffer.isView(val)) return Array.from(val, x => (Number.isFinite(x) ? x : null));
    if (typeof val === 'number' && !Number.isFinite(val)) return null;
    return val;
  }, 1);
}

/** Stack canvases vertically/horizontally on white, with a title line, into one PNG-ready canvas. */
export function compose({ title, subtitle, rows, legend }) {
  // rows: array of arrays of canvases, laid out left to right, rows top to bottom
  const pad = 12;
  const titleH = title ? 28 : 0;
  const subH = subtitle ? 20 : 0;
  const rowSizes = rows.map(r => ({ w: r.reduce((s, c) => s + c.width, 0) + pad * (r.length - 1), h: Math.max(...r.map(c => c.height)) }));
  const legendH = legend && legend.length ? 22 * Math.ceil(legend.length / 4) + 6 : 0;
  const W = Math.max(400, ...rowSizes.map(s => s.w)) + 2 * pad;
  const H = pad + titleH + subH + rowSizes.reduce((s, r) => s + r.h + pad, 0) + legendH + pad;
  const out = document.createElement('canvas');
  out.width = W; out.height = H;
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, W, H);
  ctx.fillStyle = '#111';
  let y = pad;
  if (title) { ctx.font = 'bold 18px system-ui, sans-serif'; ctx.fillText(title, pad, y + 18); y += titleH; }
  if (subtitle) { ctx.font = '13px system-ui, sans-serif'; ctx.fillStyle = '#333'; ctx.fillText(subtitle, pad, y + 13); y += subH; }
  rows.forEach((r, i) => {
    let x = pad;
    for (const c of r) { ctx.drawImage(c, x, y); x += c.width + pad; }
    y += rowSizes[i].h + pad;
  });
  if (legendH) {
    ctx.font = '13px system-ui, sans-serif';
    const colW = (W - 2 * pad) / 4;
    legend.forEach((l, i) => {
      const lx = pad + (i % 4) * colW, ly = y + 22 * Math.floor(i / 4) + 12;
      ctx.strokeStyle = l.color; ctx.lineWidth = 3;
      ctx.setLineDash(l.dash || []);
      ctx.beginPath(); ctx.moveTo(lx, ly); ctx.lineTo(lx + 24, ly); ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = '#111';
      ctx.fillText(l.label, lx + 30, ly + 4);
    });
  }
  return out;
}
