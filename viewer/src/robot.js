// The robot: one three.js group per link holding its shapes, posed per frame, each link coloured by how near
// the joints it is the child of are to their limits.
import {
  Box3,
  BoxGeometry,
  BufferGeometry,
  CapsuleGeometry,
  CylinderGeometry,
  Float32BufferAttribute,
  Group,
  Mesh,
  MeshStandardMaterial,
  SphereGeometry,
  Vector3,
} from 'three';
import { COLOR } from './colors.js';
import { DataError } from './data.js';
import { isNum, setPose } from './util.js';

export class Robot {
  constructor(d) {
    this.d = d;
    this.group = new Group();
    this.linkGroups = [];
    this.linkMaterials = [];
    this.linkStatus = [];
    for (const link of d.links) {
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
      this.group.add(g);
      this.linkGroups.push(g);
      this.linkMaterials.push(mat);
      this.linkStatus.push(0);
    }
  }

  applyPoses(f) {
    const p = this.d.poses[f];
    for (let i = 0; i < this.linkGroups.length; i++) setPose(this.linkGroups[i], p, 7 * i);
  }

  /** The bounding box of the robot as posed now; the link origins if no link has a shape, a unit box if none. */
  bounds() {
    const box = new Box3();
    this.group.updateMatrixWorld(true);
    box.setFromObject(this.group);
    if (box.isEmpty()) for (const g of this.linkGroups) box.expandByPoint(g.position);
    if (box.isEmpty()) box.setFromCenterAndSize(new Vector3(), new Vector3(1, 1, 1));
    return box;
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
  }

  /** Link i's origin (world). */
  origin(i) {
    return this.linkGroups[i].position;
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
    case 'mesh':
      g = new BufferGeometry();
      g.setAttribute('position', new Float32BufferAttribute(s.vertices, 3));
      g.setIndex(s.triangles);
      g.computeVertexNormals();
      return g;
  }
  throw new DataError('unknown shape ' + s.type);
}
