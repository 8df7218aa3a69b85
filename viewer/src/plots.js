// The 2-D plots beside the 3-D view: one canvas per plot of the data, its axes, series and dashed limits drawn
// once into a cache, and the frame's time cursor with the series' values drawn over it.
import { clamp, isNum, lastLE, niceStep } from './util.js';

const PLOT_COLORS = [
  '#4fc3f7', '#ffb74d', '#81c784', '#e57373', '#ba68c8', '#fff176',
  '#4db6ac', '#f06292', '#a1887f', '#90a4ae', '#aed581', '#7986cb',
];

/** About n round tick values covering [lo, hi], and their step. */
function ticks(lo, hi, n) {
  const step = niceStep(hi - lo, n);
  const out = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return { values: out, step };
}
/** A tick label with as many decimals as the step needs (exponential for very large or small values). */
function fmt(v, step) {
  const a = Math.abs(v);
  if (a !== 0 && (a >= 1e5 || a < 1e-4)) return v.toExponential(1);
  const dec = clamp(-Math.floor(Math.log10(step) + 1e-9), 0, 6);
  return v.toFixed(dec);
}

export class Plot {
  constructor(canvas, spec, tRange) {
    this.canvas = canvas;
    this.spec = spec;
    const t = spec.t.filter(isNum);
    this.x0 = Math.min(tRange[0], t.length ? t[0] : tRange[0]);
    this.x1 = Math.max(tRange[1], t.length ? t[t.length - 1] : tRange[1]);
    if (!(this.x1 > this.x0)) this.x1 = this.x0 + 1;
    let lo = Infinity;
    let hi = -Infinity;
    for (const s of spec.series) {
      for (const v of s.values) if (isNum(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
      for (const v of [s.min, s.max]) if (isNum(v)) { if (v < lo) lo = v; if (v > hi) hi = v; }
    }
    if (!(hi >= lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-12) { const e = Math.max(1e-3, Math.abs(lo) * 0.1); lo -= e; hi += e; }
    const pad = 0.06 * (hi - lo);
    this.y0 = lo - pad;
    this.y1 = hi + pad;
    this.cache = document.createElement('canvas');
    this.cursorT = tRange[0];
  }

  layout(cssW, cssH) {
    const dpr = window.devicePixelRatio || 1;
    this.cssW = cssW;
    this.cssH = cssH;
    this.dpr = dpr;
    for (const c of [this.canvas, this.cache]) {
      c.width = Math.max(1, Math.round(cssW * dpr));
      c.height = Math.max(1, Math.round(cssH * dpr));
    }
    this.drawStatic();
  }

  drawStatic() {
    const ctx = this.cache.getContext('2d');
    const { cssW: W, cssH: H, spec } = this;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.clearRect(0, 0, W, H);
    ctx.textBaseline = 'middle';

    // title
    let title = spec.title || '';
    if (spec.unit && !title.includes(spec.unit)) title += ` [${spec.unit}]`;
    ctx.font = '600 12px system-ui, "DejaVu Sans", sans-serif';
    ctx.fillStyle = '#dde3ea';
    ctx.fillText(title, 10, 12);

    // legend, wrapped, at most 3 rows
    ctx.font = '11px system-ui, "DejaVu Sans", sans-serif';
    const series = spec.series;
    const maxRows = 3;
    const rows = series.length ? [[]] : [];
    let x = 10;
    let shown = 0;
    for (let k = 0; k < series.length; k++) {
      const w = 14 + ctx.measureText(series[k].name || `series ${k}`).width + 12;
      if (x + w > W - 8 && rows[rows.length - 1].length) {
        if (rows.length === maxRows) break;
        rows.push([]);
        x = 10;
      }
      rows[rows.length - 1].push({ k, x });
      x += w;
      shown++;
    }
    rows.forEach((r, ri) => {
      const y = 29 + ri * 15;
      for (const { k, x: lx } of r) {
        ctx.fillStyle = PLOT_COLORS[k % PLOT_COLORS.length];
        ctx.fillRect(lx, y - 1.5, 10, 3);
        ctx.fillStyle = '#b9c2cc';
        ctx.fillText(series[k].name || `series ${k}`, lx + 14, y);
      }
    });
    if (shown < series.length) {
      ctx.fillStyle = '#8e99a6';
      ctx.textAlign = 'right';
      ctx.fillText(`+${series.length - shown} more`, W - 8, 12);
      ctx.textAlign = 'left';
    }

    const top = 29 + rows.length * 15 + 2;
    const a = { x: 58, y: top, w: Math.max(10, W - 58 - 14), h: Math.max(10, H - top - 24) };
    this._area = a;
    const X = (t) => a.x + ((t - this.x0) / (this.x1 - this.x0)) * a.w;
    const Y = (v) => a.y + a.h - ((v - this.y0) / (this.y1 - this.y0)) * a.h;
    this.X = X;
    this.Y = Y;

    ctx.fillStyle = '#161a1f';
    ctx.fillRect(a.x, a.y, a.w, a.h);

    // grid and tick labels
    ctx.lineWidth = 1;
    ctx.font = '10px system-ui, "DejaVu Sans", sans-serif';
    const yt = ticks(this.y0, this.y1, Math.max(2, Math.min(6, Math.floor(a.h / 35))));
    ctx.textAlign = 'right';
    for (const v of yt.values) {
      const y = Math.round(Y(v)) + 0.5;
      ctx.strokeStyle = v === 0 ? '#46505b' : '#272d35';
      ctx.beginPath();
      ctx.moveTo(a.x, y);
      ctx.lineTo(a.x + a.w, y);
      ctx.stroke();
      ctx.fillStyle = '#9aa4af';
      ctx.fillText(fmt(v, yt.step), a.x - 6, y);
    }
    const xt = ticks(this.x0, this.x1, Math.max(2, Math.min(8, Math.floor(a.w / 70))));
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (const v of xt.values) {
      const x = Math.round(X(v)) + 0.5;
      ctx.strokeStyle = '#272d35';
      ctx.beginPath();
      ctx.moveTo(x, a.y);
      ctx.lineTo(x, a.y + a.h);
      ctx.stroke();
      ctx.fillStyle = '#9aa4af';
      ctx.fillText(fmt(v, xt.step), x, a.y + a.h + 5);
    }
    ctx.textAlign = 'right';
    ctx.fillStyle = '#7d8793';
    ctx.fillText('t [s]', a.x + a.w, a.y + a.h + 14 > H - 10 ? a.y + a.h + 5 : a.y + a.h + 14);
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.strokeStyle = '#56606c';
    ctx.strokeRect(a.x + 0.5, a.y + 0.5, a.w - 1, a.h - 1);

    // series, clipped to the area
    ctx.save();
    ctx.beginPath();
    ctx.rect(a.x, a.y, a.w, a.h);
    ctx.clip();
    const t = spec.t;
    series.forEach((s, k) => {
      const color = PLOT_COLORS[k % PLOT_COLORS.length];
      ctx.strokeStyle = color;
      ctx.lineWidth = 1;
      ctx.globalAlpha = 0.75;
      ctx.setLineDash([5, 4]);
      for (const v of [s.min, s.max]) {
        if (!isNum(v)) continue;
        const y = Math.round(Y(v)) + 0.5;
        ctx.beginPath();
        ctx.moveTo(a.x, y);
        ctx.lineTo(a.x + a.w, y);
        ctx.stroke();
      }
      ctx.setLineDash([]);
      ctx.globalAlpha = 1;
      ctx.lineWidth = 1.6;
      ctx.lineJoin = 'round';
      ctx.beginPath();
      let pen = false;
      for (let i = 0; i < t.length; i++) {
        const v = s.values[i];
        if (!isNum(v) || !isNum(t[i])) { pen = false; continue; }
        if (pen) ctx.lineTo(X(t[i]), Y(v));
        else ctx.moveTo(X(t[i]), Y(v));
        pen = true;
      }
      ctx.stroke();
    });
    ctx.restore();
  }

  cursorX() {
    return this.X(clamp(this.cursorT, this.x0, this.x1));
  }

  valueAt(s, tc) {
    const t = this.spec.t;
    if (!t.length) return NaN;
    const i = lastLE(t, tc);
    if (tc <= t[0] || i >= t.length - 1) return s.values[tc <= t[0] ? 0 : t.length - 1];
    const u = (tc - t[i]) / (t[i + 1] - t[i] || 1);
    return s.values[i] + u * (s.values[i + 1] - s.values[i]);
  }

  drawCursor(tc) {
    this.cursorT = tc;
    if (!this.X) return;
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.drawImage(this.cache, 0, 0);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    const a = this._area;
    const x = this.cursorX();
    ctx.strokeStyle = 'rgba(255,255,255,0.85)';
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(x, a.y);
    ctx.lineTo(x, a.y + a.h);
    ctx.stroke();
    this.spec.series.forEach((s, k) => {
      const v = this.valueAt(s, tc);
      if (!isNum(v)) return;
      const y = this.Y(v);
      if (y < a.y || y > a.y + a.h) return;
      ctx.fillStyle = PLOT_COLORS[k % PLOT_COLORS.length];
      ctx.strokeStyle = '#111';
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.arc(x, y, 3, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    });
  }

  /** Time at CSS x (relative to the canvas' left edge). */
  timeAt(x) {
    const a = this._area;
    return this.x0 + clamp((x - a.x) / a.w, 0, 1) * (this.x1 - this.x0);
  }
}
