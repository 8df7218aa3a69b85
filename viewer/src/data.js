// Reading the replay data (viewer/README.md) from the page's #mot-data element and validating it, so that
// a malformed file fails with a message naming the bad entry instead of drawing garbage.
import { isNum } from './util.js';

export class DataError extends Error {}

function fail(msg) {
  throw new DataError('replay data: ' + msg);
}
function checkVec(v, n, what) {
  if (!Array.isArray(v) || v.length !== n) fail(`${what} must be an array of ${n} numbers`);
  for (let i = 0; i < n; i++) if (!isNum(v[i])) fail(`${what}[${i}] is not a finite number`);
  return v;
}
function checkPerFrame(arr, F, what) {
  if (!Array.isArray(arr) || arr.length !== F) {
    fail(`${what} must have one entry per frame (${F}), has ${Array.isArray(arr) ? arr.length : typeof arr}`);
  }
  return arr;
}

/** The validated data, with the optional arrays (joints, targets, wrenches, world, plots) defaulted to []. */
export function readData() {
  const el = document.getElementById('mot-data');
  if (!el) fail('no element #mot-data in the page');
  const text = el.textContent.trim();
  if (text.startsWith('/*')) fail('the page holds no data (the data placeholder was not replaced)');
  let d;
  try {
    d = JSON.parse(text);
  } catch (e) {
    fail('invalid JSON: ' + e.message);
  }
  if (!d || typeof d !== 'object') fail('the top level must be an object');
  if (!Array.isArray(d.t) || d.t.length < 1) fail('"t" must be a non-empty array of frame times');
  const F = d.t.length;
  d.t.forEach((v, i) => {
    if (!isNum(v)) fail(`t[${i}] is not a finite number`);
    if (i > 0 && v < d.t[i - 1]) fail(`t is not increasing at frame ${i}`);
  });
  if (!Array.isArray(d.links)) fail('"links" must be an array');
  const L = d.links.length;
  d.links.forEach((l, i) => {
    if (!l || typeof l !== 'object') fail(`links[${i}] is not an object`);
    if (typeof l.name !== 'string') l.name = 'link' + i;
    if (l.shapes == null) l.shapes = [];
    if (!Array.isArray(l.shapes)) fail(`links[${i}].shapes must be an array`);
    l.shapes.forEach((s, k) => checkShape(s, `links[${i}] (${l.name}).shapes[${k}]`));
  });
  checkPerFrame(d.poses, F, 'poses');
  d.poses.forEach((p, f) => checkVec(p, 7 * L, `poses[${f}]`));

  d.joints = d.joints || [];
  if (!Array.isArray(d.joints)) fail('"joints" must be an array');
  d.joints.forEach((j, i) => {
    if (!j || !Number.isInteger(j.link) || j.link < 0 || j.link >= L) fail(`joints[${i}].link must be a link index`);
  });
  const J = d.joints.length;
  if (J > 0) {
    checkPerFrame(d.q, F, 'q');
    d.q.forEach((q, f) => {
      if (!Array.isArray(q) || q.length !== J) fail(`q[${f}] must have ${J} entries`);
    });
  }
  if (d.com) {
    checkPerFrame(d.com.pos, F, 'com.pos').forEach((p, f) => checkVec(p, 3, `com.pos[${f}]`));
    if (d.com.ref) checkPerFrame(d.com.ref, F, 'com.ref').forEach((p, f) => checkVec(p, 3, `com.ref[${f}]`));
  }
  d.targets = d.targets || [];
  d.targets.forEach((tg, i) => {
    checkPerFrame(tg.pos, F, `targets[${i}].pos`).forEach((p, f) => checkVec(p, 3, `targets[${i}].pos[${f}]`));
    if (tg.ref) checkPerFrame(tg.ref, F, `targets[${i}].ref`).forEach((p, f) => checkVec(p, 3, `targets[${i}].ref[${f}]`));
  });
  d.wrenches = d.wrenches || [];
  d.wrenches.forEach((w, i) => {
    checkPerFrame(w.point, F, `wrenches[${i}].point`).forEach((p, f) => checkVec(p, 3, `wrenches[${i}].point[${f}]`));
    checkPerFrame(w.force, F, `wrenches[${i}].force`).forEach((p, f) => checkVec(p, 3, `wrenches[${i}].force[${f}]`));
  });
  if (d.support) {
    checkPerFrame(d.support, F, 'support').forEach((poly, f) => {
      if (!Array.isArray(poly)) fail(`support[${f}] must be an array of [x, y]`);
      poly.forEach((p, k) => checkVec(p, 2, `support[${f}][${k}]`));
    });
    if (d.support_z != null) checkPerFrame(d.support_z, F, 'support_z');
  }
  d.world = d.world || [];
  d.world.forEach((w, i) => {
    if (!w || (w.type !== 'box' && w.type !== 'plane')) fail(`world[${i}].type must be "box" or "plane"`);
    checkVec(w.pose, 7, `world[${i}].pose`);
    if (w.type === 'box') checkVec(w.size, 3, `world[${i}].size`);
  });
  d.plots = d.plots || [];
  d.plots.forEach((p, i) => {
    if (!Array.isArray(p.t)) fail(`plots[${i}].t must be an array`);
    if (!Array.isArray(p.series)) fail(`plots[${i}].series must be an array`);
    p.series.forEach((s, k) => {
      if (!Array.isArray(s.values) || s.values.length !== p.t.length) {
        fail(`plots[${i}].series[${k}].values must have as many entries as plots[${i}].t (${p.t.length})`);
      }
    });
  });
  return d;
}

function checkShape(s, what) {
  if (!s || typeof s !== 'object') fail(`${what} is not an object`);
  checkVec(s.pose, 7, what + '.pose');
  switch (s.type) {
    case 'box': checkVec(s.size, 3, what + '.size'); break;
    case 'sphere': if (!isNum(s.radius)) fail(what + '.radius missing'); break;
    case 'cylinder':
    case 'capsule':
      if (!isNum(s.radius) || !isNum(s.length)) fail(what + '.radius/length missing');
      break;
    case 'mesh':
      if (!Array.isArray(s.vertices) || s.vertices.length % 3 || !s.vertices.every(isNum)) fail(what + '.vertices must be x y z triples');
      if (!Array.isArray(s.triangles) || s.triangles.length % 3 ||
          !s.triangles.every((i) => Number.isInteger(i) && i >= 0 && i < s.vertices.length / 3))
        fail(what + '.triangles must be index triples into the vertices');
      break;
    default: fail(`${what}.type "${s.type}" is not box, cylinder, sphere, capsule or mesh`);
  }
}
