// The 3D stage: renderer, z-up camera with orbit controls, lights with a
// shadow, and the ground grid. Knows nothing about trajectories beyond the
// box it is asked to frame.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

const BACKGROUND = 0xf3f4f6;
const GROUND = 0xe7e9ec;
// grid lines are translucent ink, so they darken with the shadow under them
const GRID_MINOR = 0.06;
const GRID_MAJOR = 0.16;
const GRID_AXIS = 0.45;
const SHADOW = 0.22;

// A power of ten no larger than the body, so a few major lines cross it.
function gridSpacing(size) {
  return 10 ** Math.floor(Math.log10(size));
}

function gridLines(x0, x1, y0, y1, step, z) {
  const pts = [];
  for (let x = Math.ceil(x0 / step) * step; x <= x1 + 1e-9 * step; x += step) pts.push(x, y0, z, x, y1, z);
  for (let y = Math.ceil(y0 / step) * step; y <= y1 + 1e-9 * step; y += step) pts.push(x0, y, z, x1, y, z);
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(pts, 3));
  return g;
}

export class Stage {
  constructor(container) {
    this.container = container;
    // preserveDrawingBuffer: a screenshot taken any time after a render sees it
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    container.appendChild(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);

    this.camera = new THREE.PerspectiveCamera(35, 1, 0.001, 1000);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(0.5, -0.8, 0.4);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false; // every change is rendered at once, so frames stay exact
    this.controls.addEventListener("change", () => this.render());

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0xb0b4bb, 1.6));
    this.sun = new THREE.DirectionalLight(0xffffff, 1.8);
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(2048, 2048);
    this.sun.shadow.bias = -0.0005;
    this.scene.add(this.sun, this.sun.target);

    this.ground = new THREE.Group();
    this.scene.add(this.ground);

    this.listeners = [];
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  /** Called with (width, height) in CSS pixels whenever the canvas resizes. */
  onResize(fn) {
    this.listeners.push(fn);
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.applyInsets();
    this.camera.updateProjectionMatrix();
    for (const fn of this.listeners) fn(w, h);
    this.render();
  }

  /**
   * Rebuilds the ground grid and shadow frustum for a trajectory occupying
   * box {min, max} with a body of the given size; draws a plane at z = 0
   * only when the scene has a ground.
   */
  setWorld(box, size, hasGround) {
    this.ground.clear();
    const step = gridSpacing(size);
    // wide enough that its edge is lost in the fog rather than seen
    const span = Math.max(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - box.min[2]);
    const margin = Math.max(3 * size, 3 * step, 2.5 * span);
    const x0 = Math.floor((box.min[0] - margin) / step) * step, x1 = Math.ceil((box.max[0] + margin) / step) * step;
    const y0 = Math.floor((box.min[1] - margin) / step) * step, y1 = Math.ceil((box.max[1] + margin) / step) * step;
    const z = hasGround ? 0 : Math.min(0, box.min[2]);
    // with a ground the camera stays above it; without, any side is fair
    this.controls.maxPolarAngle = hasGround ? 0.5 * Math.PI - 0.01 : Math.PI;

    if (hasGround) {
      // an unlit plane keeps one tone everywhere; the shadow is laid over it
      const geometry = new THREE.PlaneGeometry(x1 - x0, y1 - y0);
      const plane = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: GROUND }));
      const shadow = new THREE.Mesh(geometry, new THREE.ShadowMaterial({ opacity: SHADOW, depthWrite: false }));
      for (const m of [plane, shadow]) m.position.set((x0 + x1) / 2, (y0 + y1) / 2, z);
      shadow.receiveShadow = true;
      shadow.renderOrder = -1;
      plane.renderOrder = -2;
      this.ground.add(plane, shadow);
    }
    const ink = (opacity) => new THREE.LineBasicMaterial({ color: 0x000000, transparent: true, opacity, depthWrite: false });
    const minor = new THREE.LineSegments(gridLines(x0, x1, y0, y1, step / 10, z), ink(GRID_MINOR));
    const major = new THREE.LineSegments(gridLines(x0, x1, y0, y1, step, z), ink(GRID_MAJOR));
    // the x and y axes, drawn darker so the origin can be found
    const axesGeometry = new THREE.BufferGeometry();
    axesGeometry.setAttribute("position", new THREE.Float32BufferAttribute(
      [x0, 0, z, x1, 0, z, 0, y0, z, 0, y1, z], 3));
    const axes = new THREE.LineSegments(axesGeometry, ink(GRID_AXIS));
    for (const l of [minor, major, axes]) l.renderOrder = -1;
    this.ground.add(minor, major, axes);
    this.minorGrid = minor;
    this.gridStep = step;

    // the shadow camera covers everything the body ever reaches
    const cx = (box.min[0] + box.max[0]) / 2, cy = (box.min[1] + box.max[1]) / 2;
    const reach = Math.max(box.max[0] - box.min[0], box.max[1] - box.min[1], box.max[2] - z) / 2 + 2 * size;
    this.sun.position.set(cx + reach, cy - 0.6 * reach, z + 4 * reach);
    this.sun.target.position.set(cx, cy, z);
    const cam = this.sun.shadow.camera;
    cam.left = cam.bottom = -1.5 * reach;
    cam.right = cam.top = 1.5 * reach;
    cam.near = 0.01 * reach;
    cam.far = 10 * reach;
    cam.updateProjectionMatrix();
  }

  /**
   * Pixels along each edge covered by panels: the picture's centre moves to
   * the middle of what is left, and frame() fits the box into it.
   */
  setInsets({ left = 0, right = 0, top = 0, bottom = 0 }) {
    this.insets = { left, right, top, bottom };
    this.applyInsets();
  }

  applyInsets() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    const { left, right, top, bottom } = this.insets || { left: 0, right: 0, top: 0, bottom: 0 };
    this.camera.setViewOffset(w, h, -(left - right) / 2, -(top - bottom) / 2, w, h);
    this.free = { width: Math.max(1, w - left - right), height: Math.max(1, h - top - bottom), full: h };
  }

  /** Points the camera at a box from the front-right, above, and fits it in view. */
  frame(box) {
    this.applyInsets();
    const c = new THREE.Vector3(...box.min).add(new THREE.Vector3(...box.max)).multiplyScalar(0.5);
    const back = new THREE.Vector3(0.55, -1, 0.55).normalize(); // from the target towards the camera
    const right = new THREE.Vector3().crossVectors(this.camera.up, back).normalize();
    const up = new THREE.Vector3().crossVectors(back, right);
    // half-extents of the free area, as tangents of the view angle
    const tanFull = Math.tan(THREE.MathUtils.degToRad(this.camera.fov) / 2);
    const tanV = (tanFull * this.free.height) / this.free.full;
    const tanH = (tanFull * this.free.width) / this.free.full;
    // the nearest distance at which every corner of the box is inside the free area
    let distance = 0;
    const p = new THREE.Vector3();
    for (let i = 0; i < 8; ++i) {
      p.set(i & 1 ? box.max[0] : box.min[0], i & 2 ? box.max[1] : box.min[1], i & 4 ? box.max[2] : box.min[2]).sub(c);
      const need = p.dot(back) + Math.max(Math.abs(p.dot(right)) / tanH, Math.abs(p.dot(up)) / tanV);
      distance = Math.max(distance, need);
    }
    distance = Math.max(distance, 1e-3) * 1.1; // a margin around the box
    this.camera.position.copy(c).addScaledVector(back, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(c);
    this.controls.update();
    // minor lines only where they stay several pixels apart around the target
    if (this.minorGrid) {
      const pixels = (this.gridStep / 10 / (2 * distance * tanFull)) * this.free.full;
      this.minorGrid.visible = pixels >= 7;
    }
    // the grid fades out well beyond the body instead of ending in a hard edge
    this.scene.fog = new THREE.Fog(BACKGROUND, 1.6 * distance, 3.5 * distance);
  }

  /** Moves the orbit target (and the camera with it) by a vector. */
  pan(dx, dy, dz) {
    this.camera.position.x += dx; this.camera.position.y += dy; this.camera.position.z += dz;
    this.controls.target.x += dx; this.controls.target.y += dy; this.controls.target.z += dz;
    this.controls.update();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}
