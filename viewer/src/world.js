// The static environment: the data's world boxes and planes, or a ground grid at z = 0 when there is no
// plane, sized to cover everything the run reaches.
import { Box3, BoxGeometry, DoubleSide, GridHelper, Group, Mesh, MeshStandardMaterial, PlaneGeometry, Vector3 } from 'three';
import { COLOR } from './colors.js';
import { niceStep, setPose } from './util.js';

/** Adds the world to scene; robotBox is the robot's frame-0 box, size its diagonal. */
export function buildWorld(scene, d, robotBox, size) {
  // the extent of everything over the whole run, for the ground's size
  const ext = robotBox.clone();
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
      scene.add(m);
      m.updateMatrixWorld();
      ext.union(new Box3().setFromObject(m));
    } else {
      planes.push(w);
    }
  }
  const extSize = ext.getSize(new Vector3());
  const half = Math.max(extSize.x, extSize.y) / 2 + size;
  const step = niceStep(2 * half, 20); // grid spacing: 1, 2 or 5 x 10^n m, about 20 cells across
  const divisions = 2 * Math.ceil(half / step); // even: lines stay on multiples of step
  const gridSize = divisions * step;
  const mid = ext.getCenter(new Vector3());
  const snap = (v) => Math.round(v / step) * step;

  if (planes.length === 0) {
    const grid = new GridHelper(gridSize, divisions, COLOR.gridMajor, COLOR.gridMinor);
    grid.rotation.x = Math.PI / 2; // GridHelper lies in x-z: make it x-y
    grid.position.set(snap(mid.x), snap(mid.y), 0);
    scene.add(grid);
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
    scene.add(frame);
  }
}
