// MoT replay viewer: reads the replay JSON (viewer/FORMAT.md) from #mot-data, draws the robot with three.js,
// the overlays (CoM, targets, contact wrenches, support polygon), the plots with a shared time cursor, and
// exposes window.motReplay for automated tests.
import {
  ArrowHelper,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  CapsuleGeometry,
  Box3,
  Color,
  CylinderGeometry,
  DirectionalLight,
  DoubleSide,
  GridHelper,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  PerspectiveCamera,
  PlaneGeometry,
  Quaternion,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

// ---------------------------------------------------------------------------------------------------------
// constants

const COLOR = {
  background: 0x20252b,
  link: 0x8c9db3,
  nearLimit: 0xff9a1f,
  atLimit: 0xe53935,
  worldBox: 0xc8a46e,
  plane: 0xc9ccd1,
  com: 0x3ddc6a,
  target: 0xff3df2,
  wrench: 0xffb020,
  support: 0x35c9e0,
  gridMajor: 0x5b6470,
  gridMinor: 0x363d46,
};
const CSS = (hex) => '#' + hex.toString(16).padStart(6, '0');
const FORCE_SCALE = 0.002; // m per N
const PLOT_COLORS = [
  '#4fc3f7', '#ffb74d', '#81c784', '#e57373', '#ba68c8', '#fff176',
  '#4db6ac', '#f06292', '#a1887f', '#90a4ae', '#aed581', '#7986cb',
];

// ---------------------------------------------------------------------------------------------------------
// errors

const api = { ready: false, error: null };
window.motReplay = api;

function showError(msg) {
  const text = String(msg && msg.message ? msg.message : msg);
  console.error('[mot-viewer] ' + text, msg && msg.stack ? msg : '');
  if (!api.error) api.error = text;
  const box = document.getElementById('error');
  if (box) box.textContent += (box.textContent ? '\n' : '') + text;
}

// ---------------------------------------------------------------------------------------------------------
// data reading and validation

class DataError extends Error {}

function fail(msg) {
  throw new DataError('replay data: ' + msg);
}
const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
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

function readData() {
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
    default: fail(`${what}.type "${s.type}" is not box, cylinder, sphere or capsule`);
  }
}

// ---------------------------------------------------------------------------------------------------------
// helpers

/** The last index i with arr[i] <= v (arr increasing); 0 if v < arr[0]. */
function lastLE(arr, v) {
  let lo = 0;
  let hi = arr.length - 1;
  if (v < arr[0]) return 0;
  if (v >= arr[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (arr[mid] <= v) lo = mid;
    else hi = mid;
  }
  return lo;
}
function nearestIndex(arr, v) {
  const i = lastLE(arr, v);
  if (i + 1 < arr.length && Math.abs(arr[i + 1] - v) < Math.abs(v - arr[i])) return i + 1;
  return i;
}
function setPose(obj, p, o = 0) {
  obj.position.set(p[o], p[o + 1], p[o + 2]);
  obj.quaternion.set(p[o + 4], p[o + 5], p[o + 6], p[o + 3]); // data: w, x, y, z
}
const clamp = (v, a, b) => Math.min(b, Math.max(a, v));

// ---------------------------------------------------------------------------------------------------------
// the 3-D scene

class SceneView {
  constructor(canvas, d) {
    this.d = d;
    this.canvas = canvas;
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.scene = new Scene();
    this.scene.background = new Color(COLOR.background);
    this.camera = new PerspectiveCamera(40, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);

    this.robot = new Group();
    this.scene.add(this.robot);
    this.buildLinks();
    this.applyPoses(0);

    // robot bounding box at frame 0 (falls back to the link origins, then to a unit box)
    const box = new Box3();
    this.robot.updateMatrixWorld(true);
    box.setFromObject(this.robot);
    if (box.isEmpty()) for (const g of this.linkGroups) box.expandByPoint(g.position);
    if (box.isEmpty()) box.setFromCenterAndSize(new Vector3(), new Vector3(1, 1, 1));
    this.size = Math.max(box.getSize(new Vector3()).length(), 0.3); // the box's diagonal
    this.center = box.getCenter(new Vector3());
    this.box0 = box;

    this.buildLights();
    this.buildWorld();
    this.buildOverlays();
    this.fitCamera();

    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.autoRotate = false;
    this.controls.target.copy(this.center);
    this.controls.update();
    this.onChange = null;
    this.controls.addEventListener('change', () => this.onChange && this.onChange());
  }

  buildLinks() {
    this.linkGroups = [];
    this.linkMaterials = [];
    this.linkStatus = [];
    for (const link of this.d.links) {
      const g = new Group();
      g.name = link.name;
      const mat = new MeshStandardMaterial({
        color: COLOR.link,
        roughness: 0.55,
        metalness: 0.1,
        transparent: !!link.fitted,
        opacity: link.fitted ? 0.72 : 1,
      });
      for (const s of link.shapes) {
        const mesh = new Mesh(shapeGeometry(s), mat);
        setPose(mesh, s.pose);
        g.add(mesh);
      }
      this.robot.add(g);
      this.linkGroups.push(g);
      this.linkMaterials.push(mat);
      this.linkStatus.push(0);
    }
  }

  buildLights() {
    const s = this.size;
    const c = this.center;
    this.scene.add(new HemisphereLight(0xf2f6ff, 0x4a4238, 1.7));
    const key = new DirectionalLight(0xffffff, 2.0);
    key.position.set(c.x + 2.5 * s, c.y - 2.0 * s, c.z + 4.0 * s);
    key.target.position.copy(c);
    this.scene.add(key, key.target);
    const fill = new DirectionalLight(0xdfe8ff, 0.6);
    fill.position.set(c.x - 3 * s, c.y + 2 * s, c.z + 1 * s);
    fill.target.position.copy(c);
    this.scene.add(fill, fill.target);
  }

  buildWorld() {
    const d = this.d;
    // the extent of everything over the whole run, for the ground's size
    const ext = this.box0.clone();
    for (const p of d.poses) {
      for (let i = 0; i < d.links.length; i++) ext.expandByPoint(new Vector3(p[7 * i], p[7 * i + 1], p[7 * i + 2]));
    }
    const worldMat = new MeshStandardMaterial({ color: COLOR.worldBox, roughness: 0.85, metalness: 0 });
    const planes = [];
    for (const w of d.world) {
      if (w.type === 'box') {
        const m = new Mesh(new BoxGeometry(w.size[0], w.size[1], w.size[2]), worldMat);
        setPose(m, w.pose);
        m.name = w.name || 'box';
        this.scene.add(m);
        m.updateMatrixWorld();
        ext.union(new Box3().setFromObject(m));
      } else {
        planes.push(w);
      }
    }
    const extSize = ext.getSize(new Vector3());
    const half = Math.max(extSize.x, extSize.y) / 2 + this.size;
    const step = niceStep(2 * half, 20); // grid spacing: 1, 2 or 5 x 10^n m, about 20 cells across
    const divisions = 2 * Math.ceil(half / step); // even: lines stay on multiples of step
    const gridSize = divisions * step;
    const mid = ext.getCenter(new Vector3());
    const snap = (v) => Math.round(v / step) * step;

    if (planes.length === 0) {
      const grid = new GridHelper(gridSize, divisions, COLOR.gridMajor, COLOR.gridMinor);
      grid.rotation.x = Math.PI / 2; // GridHelper lies in x-z: make it x-y
      grid.position.set(snap(mid.x), snap(mid.y), 0);
      this.scene.add(grid);
      this.groundZ = 0;
    }
    for (const w of planes) {
      const frame = new Group();
      setPose(frame, w.pose);
      frame.updateMatrixWorld();
      // centre the (finite) quad under the robot: the run's centre in the plane's frame
      const local = frame.worldToLocal(mid.clone());
      const quadSize = gridSize * 12;
      const quad = new Mesh(
        new PlaneGeometry(quadSize, quadSize),
        new MeshStandardMaterial({
          color: COLOR.plane,
          roughness: 1,
          metalness: 0,
          side: DoubleSide,
          polygonOffset: true,
          polygonOffsetFactor: 1,
          polygonOffsetUnits: 1,
        }),
      );
      quad.position.set(snap(local.x), snap(local.y), 0);
      frame.add(quad);
      const grid = new GridHelper(gridSize, divisions, 0x7d848c, 0xa4aab1);
      grid.rotation.x = Math.PI / 2;
      grid.position.set(snap(local.x), snap(local.y), 0.001);
      frame.add(grid);
      frame.name = w.name || 'plane';
      this.scene.add(frame);
    }
  }

  buildOverlays() {
    const d = this.d;
    const r = clamp(0.018 * this.size, 0.008, 0.06);
    this.overlayR = r;
    const solid = (color) =>
      new MeshBasicMaterial({ color, transparent: true, opacity: 0.95, depthTest: false, depthWrite: false });
    // a reference: a translucent sphere in a coarse wire cage (legible at small sizes)
    const refSphere = (radius, color) => {
      const m = new Mesh(
        new SphereGeometry(radius, 16, 10),
        new MeshBasicMaterial({ color, transparent: true, opacity: 0.2, depthTest: false, depthWrite: false }),
      );
      const cage = new Mesh(
        new SphereGeometry(radius, 10, 6),
        new MeshBasicMaterial({ color, wireframe: true, transparent: true, opacity: 0.9, depthTest: false, depthWrite: false }),
      );
      cage.renderOrder = 10;
      m.add(cage);
      return m;
    };
    const top = (o) => {
      o.renderOrder = 10;
      this.scene.add(o);
      return o;
    };

    if (d.com) {
      this.comMesh = top(new Mesh(new SphereGeometry(r, 20, 14), solid(COLOR.com)));
      if (d.com.ref) this.comRefMesh = top(refSphere(1.7 * r, COLOR.com));
      const g = new BufferGeometry();
      g.setAttribute('position', new BufferAttribute(new Float32Array(6), 3));
      this.comLine = top(
        new Line(g, new LineBasicMaterial({ color: COLOR.com, transparent: true, opacity: 0.8, depthTest: false })),
      );
    }
    this.targetMeshes = d.targets.map((tg) => ({
      pos: top(new Mesh(new SphereGeometry(0.7 * r, 16, 12), solid(COLOR.target))),
      ref: tg.ref ? top(refSphere(1.3 * r, COLOR.target)) : null,
    }));

    this.arrows = d.wrenches.map(() => {
      const a = new ArrowHelper(new Vector3(0, 0, 1), new Vector3(), 0.1, COLOR.wrench, 0.02, 0.01);
      for (const m of [a.line.material, a.cone.material]) {
        m.depthTest = false;
        m.transparent = true;
        m.opacity = 0.95;
      }
      a.line.renderOrder = 11;
      a.cone.renderOrder = 11;
      // a solid shaft: ArrowHelper's line is one pixel wide
      const shaftGeo = new CylinderGeometry(1, 1, 1, 10);
      shaftGeo.translate(0, 0.5, 0);
      a.shaft = new Mesh(shaftGeo, a.cone.material);
      a.shaft.renderOrder = 11;
      a.add(a.shaft);
      this.scene.add(a);
      return a;
    });

    if (d.support) {
      let maxN = 3;
      for (const poly of d.support) maxN = Math.max(maxN, poly.length);
      const lg = new BufferGeometry();
      lg.setAttribute('position', new BufferAttribute(new Float32Array(3 * maxN), 3));
      this.supportLine = new LineLoop(lg, new LineBasicMaterial({ color: COLOR.support }));
      this.supportLine.renderOrder = 5;
      const fg = new BufferGeometry();
      fg.setAttribute('position', new BufferAttribute(new Float32Array(9 * (maxN - 2)), 3));
      this.supportFill = new Mesh(
        fg,
        new MeshBasicMaterial({ color: COLOR.support, transparent: true, opacity: 0.22, side: DoubleSide, depthWrite: false }),
      );
      this.supportFill.renderOrder = 4;
      this.scene.add(this.supportLine, this.supportFill);
    }
  }

  fitCamera() {
    const dir = new Vector3(1.6, -1.2, 0.6).normalize();
    const dist = 2.2 * this.size;
    this.camera.position.copy(this.center).addScaledVector(dir, dist);
    this.camera.near = Math.max(0.001, dist / 200);
    this.camera.far = dist * 60;
    this.camera.lookAt(this.center);
    this.camera.updateProjectionMatrix();
  }

  applyPoses(f) {
    const p = this.d.poses[f];
    for (let i = 0; i < this.linkGroups.length; i++) setPose(this.linkGroups[i], p, 7 * i);
  }

  applyFrame(f) {
    const d = this.d;
    this.applyPoses(f);

    // joint limit colouring: a link takes the worst state of the joints it is the child of
    const status = this.linkStatus.map(() => 0);
    if (d.joints.length) {
      const q = d.q[f];
      d.joints.forEach((j, k) => {
        const v = q[k];
        if (!isNum(v) || !isNum(j.min) || !isNum(j.max)) return;
        const range = j.max - j.min;
        if (!(range > 0)) return;
        const m = Math.min(v - j.min, j.max - v);
        const s = m < 0.01 * range || m < 1e-3 ? 2 : m < 0.05 * range ? 1 : 0;
        if (s > status[j.link]) status[j.link] = s;
      });
    }
    status.forEach((s, i) => {
      if (s === this.linkStatus[i]) return;
      this.linkStatus[i] = s;
      this.linkMaterials[i].color.setHex(s === 2 ? COLOR.atLimit : s === 1 ? COLOR.nearLimit : COLOR.link);
    });

    const groundZ = d.support_z ? d.support_z[f] : 0;
    if (this.comMesh) {
      const c = d.com.pos[f];
      this.comMesh.position.set(c[0], c[1], c[2]);
      if (this.comRefMesh) this.comRefMesh.position.fromArray(d.com.ref[f]);
      const a = this.comLine.geometry.attributes.position;
      a.setXYZ(0, c[0], c[1], c[2]);
      a.setXYZ(1, c[0], c[1], groundZ);
      a.needsUpdate = true;
      this.comLine.geometry.computeBoundingSphere();
    }
    d.targets.forEach((tg, i) => {
      this.targetMeshes[i].pos.position.fromArray(tg.pos[f]);
      if (this.targetMeshes[i].ref) this.targetMeshes[i].ref.position.fromArray(tg.ref[f]);
    });
    d.wrenches.forEach((w, i) => {
      const a = this.arrows[i];
      const fv = new Vector3().fromArray(w.force[f]);
      const n = fv.length();
      if (n < 1e-6) {
        a.visible = false;
        return;
      }
      a.visible = true;
      const len = n * FORCE_SCALE;
      const head = Math.min(0.28 * len, 0.12 * this.size, 0.1);
      const width = 0.55 * head;
      a.position.fromArray(w.point[f]);
      a.setDirection(fv.divideScalar(n));
      a.setLength(len, head, width);
      const sr = Math.min(0.22 * width, 0.006 * this.size + 0.002);
      a.shaft.scale.set(sr, Math.max(1e-4, len - head), sr);
    });
    if (this.supportLine) {
      const poly = d.support[f];
      const z = groundZ + 0.001;
      const n = poly.length;
      const lp = this.supportLine.geometry.attributes.position;
      poly.forEach((p, k) => lp.setXYZ(k, p[0], p[1], z));
      lp.needsUpdate = true;
      this.supportLine.geometry.setDrawRange(0, n);
      this.supportLine.geometry.computeBoundingSphere();
      this.supportLine.visible = n >= 2;
      const fp = this.supportFill.geometry.attributes.position;
      for (let k = 1; k + 1 < n; k++) {
        const o = 3 * (k - 1);
        fp.setXYZ(o, poly[0][0], poly[0][1], z);
        fp.setXYZ(o + 1, poly[k][0], poly[k][1], z);
        fp.setXYZ(o + 2, poly[k + 1][0], poly[k + 1][1], z);
      }
      fp.needsUpdate = true;
      this.supportFill.geometry.setDrawRange(0, Math.max(0, 3 * (n - 2)));
      this.supportFill.geometry.computeBoundingSphere();
      this.supportFill.visible = n >= 3;
    }
  }

  resize(w, h) {
    if (w < 1 || h < 1) return false;
    if (w === this.w && h === this.h) return false;
    this.w = w;
    this.h = h;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    return true;
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  /** CSS pixel position, in the canvas, of link i's origin. */
  project(i) {
    this.camera.updateMatrixWorld();
    const v = this.linkGroups[i].position.clone().project(this.camera);
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    return { x: ((v.x + 1) / 2) * w, y: ((1 - v.y) / 2) * h };
  }
}

function shapeGeometry(s) {
  let g;
  switch (s.type) {
    case 'box':
      return new BoxGeometry(s.size[0], s.size[1], s.size[2]);
    case 'sphere':
      return new SphereGeometry(s.radius, 24, 16);
    case 'cylinder':
      g = new CylinderGeometry(s.radius, s.radius, s.length, 24);
      g.rotateX(Math.PI / 2); // three's axis is y, URDF's is z
      return g;
    case 'capsule':
      g = new CapsuleGeometry(s.radius, s.length, 6, 16);
      g.rotateX(Math.PI / 2);
      return g;
  }
  throw new DataError('unknown shape ' + s.type);
}

// ---------------------------------------------------------------------------------------------------------
// plots

function niceStep(range, n) {
  const raw = range / n;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3 ? 2 : m < 7 ? 5 : 10) * p;
}
function ticks(lo, hi, n) {
  const step = niceStep(hi - lo, n);
  const out = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return { values: out, step };
}
function fmt(v, step) {
  const a = Math.abs(v);
  if (a !== 0 && (a >= 1e5 || a < 1e-4)) return v.toExponential(1);
  const dec = clamp(-Math.floor(Math.log10(step) + 1e-9), 0, 6);
  return v.toFixed(dec);
}

class Plot {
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

// ---------------------------------------------------------------------------------------------------------
// the application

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
