// The 3-D view: renderer, scene and lights, the camera framing the robot's first pose, orbit controls; it
// holds the robot, the world and the overlays and poses them per frame.
import { Box2, Color, DirectionalLight, HemisphereLight, PerspectiveCamera, Scene, Vector3, WebGLRenderer } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { COLOR } from './colors.js';
import { Overlays } from './overlays.js';
import { Robot } from './robot.js';
import { buildWorld } from './world.js';

// The initial fit: the share of the view's height that the robot's frame-0 box spans (the robot fills about 90 %
// of its box), and the most of the view's width it may span, a margin against cropping a wide robot.
const FIT_HEIGHT = 0.78;
const FIT_WIDTH = 0.9;

export class SceneView {
  constructor(canvas, d) {
    this.canvas = canvas;
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.scene = new Scene();
    this.scene.background = new Color(COLOR.background);
    this.camera = new PerspectiveCamera(40, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);

    this.robot = new Robot(d);
    this.scene.add(this.robot.group);
    this.robot.applyPoses(0);
    const box = this.robot.bounds();
    this.size = Math.max(box.getSize(new Vector3()).length(), 0.3); // the box's diagonal
    this.center = box.getCenter(new Vector3());
    this.box0 = box;

    this.buildLights();
    buildWorld(this.scene, d, box, this.size);
    this.overlays = new Overlays(this.scene, d, this.size);
    this.resize(canvas.clientWidth, canvas.clientHeight); // the fit depends on the view's aspect
    this.fitCamera();

    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.autoRotate = false;
    this.controls.target.copy(this.center);
    this.controls.update();
    this.onChange = null;
    this.controls.addEventListener('change', () => this.onChange && this.onChange());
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

  /**
   * The initial view: from the front diagonal, looking at the centre of the robot's frame-0 box, at the
   * distance where that box's projection spans FIT_HEIGHT of the view's height and at most FIT_WIDTH of its width.
   */
  fitCamera() {
    const cam = this.camera;
    const dir = new Vector3(1.6, -1.2, 0.6).normalize();
    const { min, max } = this.box0;
    const corners = [];
    for (const x of [min.x, max.x]) {
      for (const y of [min.y, max.y]) for (const z of [min.z, max.z]) corners.push(new Vector3(x, y, z));
    }
    const ndc = new Box2();
    const p = new Vector3();
    let dist = 2 * this.size; // a start near the answer for a humanoid's proportions
    // the projection's size goes about as 1 / distance: rescale by it and measure again, as the box's near
    // corners grow more than its far ones (converges in a few steps; the box's depth is small against dist)
    for (let k = 0; k < 6; k++) {
      cam.position.copy(this.center).addScaledVector(dir, dist);
      cam.lookAt(this.center);
      cam.updateMatrixWorld();
      ndc.makeEmpty();
      for (const c of corners) ndc.expandByPoint(p.copy(c).project(cam));
      const scale = Math.max((ndc.max.y - ndc.min.y) / 2 / FIT_HEIGHT, (ndc.max.x - ndc.min.x) / 2 / FIT_WIDTH);
      // never nearer than the box's diagonal: a box that projects small (a point, a rod seen end-on) would
      // otherwise pull the camera into it
      dist = Math.max(dist * scale, this.size);
    }
    cam.position.copy(this.center).addScaledVector(dir, dist);
    cam.near = Math.max(0.001, dist / 200);
    cam.far = dist * 60;
    cam.lookAt(this.center);
    cam.updateProjectionMatrix();
  }

  applyFrame(f) {
    this.robot.applyFrame(f);
    this.overlays.applyFrame(f);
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
    const v = this.robot.origin(i).clone().project(this.camera);
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    return { x: ((v.x + 1) / 2) * w, y: ((1 - v.y) / 2) * h };
  }
}
