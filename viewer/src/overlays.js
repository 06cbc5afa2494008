// Drawn on top of the body: the centre-of-mass trail (in 3D and projected on
// the ground) and the ground reaction force at each node in contact.
import * as THREE from "three";

export const TRAIL_COLOR = 0x7e3fa8;
export const FORCE_COLOR = 0x15803d;
// The longest arrow drawn, in reference lengths; longer ones are clipped.
const MAX_ARROW = 6;

export class Trail {
  /** markerRadius: of the centre-of-mass marker [m]; groundZ: where the path is projected */
  constructor(info, frames, groundZ, markerRadius) {
    this.group = new THREE.Group();
    const com = Float32Array.from(info.com);
    const line = new THREE.BufferGeometry();
    line.setAttribute("position", new THREE.BufferAttribute(com, 3));
    this.path = new THREE.Line(line, new THREE.LineBasicMaterial({ color: TRAIL_COLOR }));

    const flat = Float32Array.from(com);
    for (let f = 0; f < frames; ++f) flat[3 * f + 2] = groundZ;
    const shadow = new THREE.BufferGeometry();
    shadow.setAttribute("position", new THREE.BufferAttribute(flat, 3));
    this.shadow = new THREE.Line(shadow, new THREE.LineBasicMaterial({
      color: TRAIL_COLOR, transparent: true, opacity: 0.45, depthWrite: false }));

    // the centre of mass itself, visible through the translucent skin
    this.marker = new THREE.Mesh(new THREE.SphereGeometry(markerRadius, 16, 12),
      new THREE.MeshBasicMaterial({ color: TRAIL_COLOR, depthTest: false }));
    this.marker.renderOrder = 10;
    this.com = info.com;
    for (const o of [this.path, this.shadow]) o.frustumCulled = false;
    this.group.add(this.path, this.shadow, this.marker);
  }

  update(f) {
    this.path.geometry.setDrawRange(0, f + 1);
    this.shadow.geometry.setDrawRange(0, f + 1);
    this.marker.position.set(this.com[3 * f], this.com[3 * f + 1], this.com[3 * f + 2]);
  }
}

/**
 * Ground reaction K_G * depth, straight up, for every node below z = 0. The
 * arrow scale comes from the data: the median contact force over the run is
 * drawn half a mean spring length long.
 */
export class GroundForces {
  constructor(traj, info) {
    this.traj = traj;
    this.stiffness = traj.attrs.groundStiffness;
    this.group = new THREE.Group();
    this.arrows = [];
    this.refLength = 0.5 * info.springLength;
    this.refForce = niceNumber(medianContactForce(traj));
    this.material = new THREE.MeshStandardMaterial({ color: FORCE_COLOR, roughness: 0.5 });
    // unit shaft and head along +z, scaled per arrow
    this.shaft = new THREE.CylinderGeometry(1, 1, 1, 10).rotateX(Math.PI / 2).translate(0, 0, 0.5);
    this.head = new THREE.ConeGeometry(1, 1, 14).rotateX(Math.PI / 2).translate(0, 0, 0.5);
  }

  arrow(i) {
    while (this.arrows.length <= i) {
      const a = new THREE.Group();
      a.add(new THREE.Mesh(this.shaft, this.material), new THREE.Mesh(this.head, this.material));
      this.arrows.push(a);
      this.group.add(a);
    }
    return this.arrows[i];
  }

  /** Returns the total reaction force [N] at frame f. */
  update(f) {
    const { nodes, positions } = this.traj;
    const base = f * nodes * 3;
    const width = 0.06 * this.refLength;
    let used = 0, total = 0;
    for (let i = 0; i < nodes; ++i) {
      const z = positions[base + 3 * i + 2];
      if (z >= 0) continue;
      const force = this.stiffness * -z;
      total += force;
      const length = Math.min(MAX_ARROW * this.refLength, (force / this.refForce) * this.refLength);
      if (length < 0.02 * this.refLength) continue;
      const a = this.arrow(used++);
      a.visible = true;
      a.position.set(positions[base + 3 * i], positions[base + 3 * i + 1], 0);
      const headLength = Math.min(0.35 * length, 4 * width);
      const [shaft, head] = a.children;
      shaft.scale.set(width, width, length - headLength);
      head.scale.set(2.2 * width, 2.2 * width, headLength);
      head.position.z = length - headLength;
    }
    for (let j = used; j < this.arrows.length; ++j) this.arrows[j].visible = false;
    return total;
  }
}

function medianContactForce(traj) {
  const { frames, nodes, positions } = traj;
  const k = traj.attrs.groundStiffness;
  const forces = [];
  const stride = Math.max(1, Math.floor((frames * nodes) / 200000));
  for (let j = 2; j < frames * nodes * 3; j += 3 * stride) {
    if (positions[j] < 0) forces.push(-k * positions[j]);
  }
  if (!forces.length) return 1;
  forces.sort((a, b) => a - b);
  return forces[forces.length >> 1];
}

// 1, 2 or 5 times a power of ten, the nearest to v
function niceNumber(v) {
  if (!(v > 0)) return 1;
  const p = 10 ** Math.floor(Math.log10(v));
  return [1, 2, 5, 10].map((m) => m * p).reduce((a, b) => (Math.abs(b - v) < Math.abs(a - v) ? b : a));
}
