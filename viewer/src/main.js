// MoT replay viewer, the bundle's entry: wires the page (title, legend, plots, play/seek controls) to the 3-D
// view, runs the animation loop, and exposes window.motReplay for automated tests.
import { COLOR } from './colors.js';
import { DataError, readData } from './data.js';
import { FORCE_SCALE } from './overlays.js';
import { Plot } from './plots.js';
import { clamp, lastLE, nearestIndex } from './util.js';
import { SceneView } from './view.js';

// set before anything can fail, so a test sees the error instead of a missing API
const api = { ready: false, error: null };
window.motReplay = api;

function showError(msg) {
  const text = String(msg && msg.message ? msg.message : msg);
  console.error('[mot-viewer] ' + text, msg && msg.stack ? msg : '');
  if (!api.error) api.error = text;
  const box = document.getElementById('error');
  if (box) box.textContent += (box.textContent ? '\n' : '') + text;
}

function main() {
  const d = readData();
  const F = d.t.length;
  const t = d.t;
  const title = d.title || 'MoT replay';
  document.title = title + ' - MoT replay';
  document.getElementById('title').textContent = title;
  const dur = t[F - 1] - t[0];
  document.getElementById('info').textContent =
    F === 1 ? `1 frame, ${d.links.length} links` : `${F} frames, ${dur.toFixed(2)} s, ${d.links.length} links`;

  const canvas = document.getElementById('view');
  const wrap = document.getElementById('viewwrap');
  const slider = document.getElementById('slider');
  const playBtn = document.getElementById('play');
  const speedSel = document.getElementById('speed');
  const timeLabel = document.getElementById('time');
  const plotsDiv = document.getElementById('plots');

  let view;
  try {
    view = new SceneView(canvas, d);
  } catch (e) {
    if (e instanceof DataError) throw e;
    throw new Error('could not create the 3-D view (WebGL unavailable?): ' + (e && e.message ? e.message : e));
  }
  buildLegend(d);

  const plots = d.plots.map((spec) => {
    const c = document.createElement('canvas');
    c.className = 'plot';
    plotsDiv.appendChild(c);
    return new Plot(c, spec, [t[0], t[F - 1]]);
  });
  if (!plots.length) {
    const e = document.createElement('div');
    e.className = 'empty';
    e.textContent = 'no plots in this replay';
    plotsDiv.appendChild(e);
  }

  // state
  let frame = 0;
  let curTime = t[0];
  let playing = false;
  let speed = 1;
  let dirty = true;
  const tEnd = F > 1 ? t[F - 1] + dur / (F - 1) : t[0];
  const digits = dur >= 100 ? 1 : dur >= 10 ? 2 : 3;

  slider.min = '0';
  slider.max = String(F - 1);
  slider.value = '0';
  if (F === 1) {
    slider.disabled = true;
    playBtn.disabled = true;
    speedSel.disabled = true;
  }

  function updateLabel() {
    const total = String(F);
    timeLabel.textContent =
      `t = ${t[frame].toFixed(digits)} / ${t[F - 1].toFixed(digits)} s   frame ${String(frame + 1).padStart(total.length)}/${total}`;
  }
  function setFrame(f) {
    frame = f;
    view.applyFrame(f);
    slider.value = String(f);
    updateLabel();
    for (const p of plots) p.drawCursor(t[f]);
    dirty = true;
  }
  function render() {
    view.render();
    dirty = false;
  }
  function setPlaying(p) {
    playing = p && F > 1;
    playBtn.textContent = playing ? '\u275a\u275a Pause' : '\u25b6 Play';
    last = null;
  }
  function seek(i) {
    setPlaying(false);
    const f = clamp(Math.round(Number(i)) || 0, 0, F - 1);
    curTime = t[f];
    setFrame(f);
    render();
  }

  function layout() {
    const r = wrap.getBoundingClientRect();
    const changed = view.resize(Math.round(r.width), Math.round(r.height));
    if (plots.length) {
      const cs = getComputedStyle(plotsDiv);
      const avail = plotsDiv.clientHeight - parseFloat(cs.paddingTop) - parseFloat(cs.paddingBottom);
      const h = Math.max(160, Math.floor((avail - 8 * (plots.length - 1)) / plots.length) - 2);
      const w = plotsDiv.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight) - 2;
      for (const p of plots) {
        if (p.cssW === w && p.cssH === h) continue;
        p.canvas.style.height = h + 'px';
        p.layout(w, h);
        p.drawCursor(t[frame]);
      }
    }
    if (changed) dirty = true;
  }

  // controls
  playBtn.addEventListener('click', () => {
    setPlaying(!playing);
    playBtn.blur();
  });
  slider.addEventListener('input', () => seek(slider.value));
  speedSel.addEventListener('change', () => {
    speed = Number(speedSel.value) || 1;
    speedSel.blur();
  });
  document.addEventListener('keydown', (e) => {
    if (e.code !== 'Space' && e.key !== ' ') return;
    if (e.target && e.target.tagName === 'SELECT') return;
    e.preventDefault();
    setPlaying(!playing);
  });
  plots.forEach((p) => {
    let down = false;
    const seekAt = (e) => {
      const r = p.canvas.getBoundingClientRect();
      seek(nearestIndex(t, p.timeAt(e.clientX - r.left)));
    };
    p.canvas.addEventListener('pointerdown', (e) => {
      down = true;
      p.canvas.setPointerCapture(e.pointerId);
      seekAt(e);
    });
    p.canvas.addEventListener('pointermove', (e) => down && seekAt(e));
    const up = () => (down = false);
    p.canvas.addEventListener('pointerup', up);
    p.canvas.addEventListener('pointercancel', up);
  });
  view.onChange = () => (dirty = true);
  if (typeof ResizeObserver !== 'undefined') {
    const ro = new ResizeObserver(() => layout());
    ro.observe(wrap);
    ro.observe(plotsDiv);
  }
  window.addEventListener('resize', layout);

  // animation loop
  let last = null;
  let errorShown = false;
  function tick(now) {
    requestAnimationFrame(tick);
    try {
      if (playing) {
        if (last !== null) {
          const dt = Math.min(0.1, (now - last) / 1000);
          curTime += dt * speed;
          if (curTime >= tEnd) curTime = t[0];
          const f = lastLE(t, curTime);
          if (f !== frame) setFrame(f);
        }
        last = now;
      }
      if (dirty) render();
    } catch (e) {
      if (!errorShown) showError(e);
      errorShown = true;
      playing = false;
    }
  }

  // API for tests and automation
  const linkIndex = new Map(d.links.map((l, i) => [l.name, i]));
  Object.assign(api, {
    frames: F,
    links: d.links.map((l) => l.name),
    plots: plots.length,
    frame: () => frame,
    time: () => t[frame],
    seek: (i) => {
      seek(i);
      return frame;
    },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    playing: () => playing,
    cursorX: (k) => (plots[k] ? plots[k].cursorX() : null),
    project: (name) => (linkIndex.has(name) ? view.project(linkIndex.get(name)) : null),
  });

  setPlaying(false);
  layout();
  setFrame(0);
  render();
  api.ready = true;
  requestAnimationFrame(tick);
}

const CSS = (hex) => '#' + hex.toString(16).padStart(6, '0');

/** Fills #legend with the items that this replay shows (none: the legend hides itself). */
function buildLegend(d) {
  const items = [];
  const add = (cls, color, text) => items.push(`<div><span class="sw ${cls}" style="background:${color};border-color:${color}"></span>${text}</div>`);
  if (d.com) {
    add('', CSS(COLOR.com), 'CoM');
    if (d.com.ref) add('ring', CSS(COLOR.com), 'CoM reference');
  }
  if (d.targets.length) {
    add('', CSS(COLOR.target), 'task position');
    if (d.targets.some((x) => x.ref)) add('ring', CSS(COLOR.target), 'task reference');
  }
  if (d.wrenches.length) add('bar', CSS(COLOR.wrench), `contact force (${(1 / FORCE_SCALE).toFixed(0)} N/m)`);
  if (d.support) add('sq', CSS(COLOR.support), 'support polygon');
  if (d.world.some((w) => w.type === 'box')) add('sq', CSS(COLOR.worldBox), 'world object');
  if (d.joints.length) {
    add('sq', CSS(COLOR.nearLimit), 'joint near limit (&lt; 5 %)');
    add('sq', CSS(COLOR.atLimit), 'joint at limit (&lt; 1 %)');
  }
  document.getElementById('legend').innerHTML = items.join('');
}

try {
  main();
} catch (e) {
  showError(e);
}
