// The per-frame markers over the robot: the CoM (its reference, a drop line to the ground), task targets,
// contact force arrows and the support polygon. Points and arrows skip the depth test: the robot never hides them.
import {
  ArrowHelper,
  BufferAttribute,
  BufferGeometry,
  CylinderGeometry,
  DoubleSide,
  Line,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshBasicMaterial,
  SphereGeometry,
  Vector3,
} from 'three';
import { COLOR } from './colors.js';
import { clamp } from './util.js';

export const FORCE_SCALE = 0.002; // m per N

export class Overlays {
  /** Adds the markers that d calls for to scene; size (the robot's diagonal) scales them. */
  constructor(scene, d, size) {
    this.d = d;
    this.size = size;
    const r = clamp(0.018 * size, 0.008, 0.06);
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
      scene.add(o);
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
      scene.add(a);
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
      scene.add(this.supportLine, this.supportFill);
    }
  }

  applyFrame(f) {
    const d = this.d;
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
}
