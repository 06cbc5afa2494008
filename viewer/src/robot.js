// The body drawn from one frame: masses as spheres, springs as lines coloured
// by stress or stiffness, and the translucent exterior skin.
import * as THREE from "three";
import { LineSegments2 } from "three/addons/lines/LineSegments2.js";
import { LineSegmentsGeometry } from "three/addons/lines/LineSegmentsGeometry.js";
import { LineMaterial } from "three/addons/lines/LineMaterial.js";
import { STIFFNESS_STOPS, sample, stressColor } from "./colors.js";
import { exteriorTriangles } from "./exterior.js";

const MASS_COLOR = 0x374151;
const FIXED_COLOR = 0x0b0f17;
const LOCKED_COLOR = 0x6b7280;
const SKIN_COLOR = 0xc9d3df;
const SKIN_OPACITY = 0.35;
const UNIFORM_SPRING = [0.35, 0.38, 0.42];
const SPRING_WIDTH_PX = 2.5;

// The colour maps are defined in sRGB; three.js shades in linear space.
function srgbToLinear(v) {
  return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
}

export class Robot {
  /**
   * @param {object} traj  from readTrajectory
   * @param {object} info  from analyse
   * @param {{k: Float64Array}|null} material  per-spring stiffness, or null
   */
  constructor(traj, info, material) {
    this.traj = traj;
    this.info = info;
    this.material = material;
    this.group = new THREE.Group();
    this.positions = new Float32Array(traj.nodes * 3);
    this.buildSprings();
    this.buildMasses();
    this.buildSkin();
  }

  buildSprings() {
    const S = this.traj.springs;
    this.springGeometry = new LineSegmentsGeometry();
    this.springGeometry.setPositions(new Float32Array(Math.max(1, S) * 6));
    this.springGeometry.setColors(new Float32Array(Math.max(1, S) * 6));
    this.springMaterial = new LineMaterial({ vertexColors: true, linewidth: SPRING_WIDTH_PX });
    this.springs = new LineSegments2(this.springGeometry, this.springMaterial);
    this.springs.frustumCulled = false; // the body moves; its bounds are not kept up to date
    this.springs.visible = S > 0;
    this.group.add(this.springs);
  }

  buildMasses() {
    const { nodes, masses } = this.traj;
    const sorted = Float64Array.from(masses).sort();
    const typical = sorted[sorted.length >> 1] || 1;
    const r0 = 0.055 * this.info.springLength;
    this.massRadius = r0;
    // radius grows with the cube root of the mass, within a factor of two
    this.radii = Float32Array.from(masses, (m) => r0 * Math.min(2, Math.max(0.5, Math.cbrt(m / typical))));
    const geometry = new THREE.SphereGeometry(1, 20, 14);
    const material = new THREE.MeshStandardMaterial({ roughness: 0.45, metalness: 0.0 });
    this.masses = new THREE.InstancedMesh(geometry, material, nodes);
    this.masses.castShadow = true;
    this.masses.frustumCulled = false;
    const color = new THREE.Color();
    const fixed = this.material ? this.material.fixed : null;
    for (let i = 0; i < nodes; ++i) {
      const kind = fixed ? fixed[i] : 0;
      color.set(kind === 2 ? FIXED_COLOR : kind === 1 ? LOCKED_COLOR : MASS_COLOR);
      this.masses.setColorAt(i, color);
    }
    this.group.add(this.masses);
  }

  buildSkin() {
    const { nodes, positions, ends } = this.traj;
    const { triangles } = exteriorTriangles(nodes, ends, positions.subarray(0, nodes * 3));
    this.faceCount = triangles.length / 3;
    this.skinGeometry = new THREE.BufferGeometry();
    this.skinGeometry.setAttribute("position", new THREE.BufferAttribute(this.positions, 3));
    this.skinGeometry.setIndex(new THREE.BufferAttribute(triangles, 1));
    const make = (side, order) => {
      const m = new THREE.Mesh(this.skinGeometry, new THREE.MeshStandardMaterial({
        color: SKIN_COLOR, roughness: 0.6, flatShading: true, side,
        transparent: true, opacity: SKIN_OPACITY, depthWrite: false,
      }));
      m.renderOrder = order; // inner side first, then the outer one over it
      m.frustumCulled = false;
      return m;
    };
    this.skinBack = make(THREE.BackSide, 1);
    this.skinFront = make(THREE.FrontSide, 2);
    this.skinFront.castShadow = true;
    this.skin = new THREE.Group();
    this.skin.add(this.skinBack, this.skinFront);
    this.skin.visible = this.faceCount > 0;
    this.group.add(this.skin);
  }

  setResolution(width, height) {
    this.springMaterial.resolution.set(width, height);
  }

  /**
   * Poses the body at a frame and colours its springs.
   * @param {number} f  frame index
   * @param {{mode: "stress"|"material", scale: number}} coloring
   */
  update(f, coloring) {
    const { nodes, springs, ends } = this.traj;
    const src = this.traj.positions.subarray(f * nodes * 3, (f + 1) * nodes * 3);
    this.positions.set(src);

    const m = new THREE.Matrix4();
    for (let i = 0; i < nodes; ++i) {
      const r = this.radii[i];
      m.makeScale(r, r, r).setPosition(src[3 * i], src[3 * i + 1], src[3 * i + 2]);
      this.masses.setMatrixAt(i, m);
    }
    this.masses.instanceMatrix.needsUpdate = true;

    const start = this.springGeometry.attributes.instanceStart.data;
    const seg = start.array;
    for (let s = 0; s < springs; ++s) {
      const a = 3 * ends[2 * s], b = 3 * ends[2 * s + 1];
      seg.set(src.subarray(a, a + 3), 6 * s);
      seg.set(src.subarray(b, b + 3), 6 * s + 3);
    }
    start.needsUpdate = true;
    this.colorSprings(f, coloring);

    this.skinGeometry.attributes.position.needsUpdate = true;
  }

  colorSprings(f, { mode, scale }) {
    const { springs, tension } = this.traj;
    const colorData = this.springGeometry.attributes.instanceColorStart.data;
    const col = colorData.array;
    const rgb = [0, 0, 0];
    const k = this.material ? this.material.k : null;
    const [kMin, kMax] = this.stiffnessRange();
    for (let s = 0; s < springs; ++s) {
      if (mode === "stress" && tension) {
        stressColor(tension[f * springs + s], scale, rgb);
      } else if (mode === "material" && k && kMax > kMin) {
        // log scale: stiffnesses in evolved bodies span orders of magnitude
        sample(STIFFNESS_STOPS, Math.log(k[s] / kMin) / Math.log(kMax / kMin), rgb);
      } else if (mode === "material" && k) {
        sample(STIFFNESS_STOPS, 0.5, rgb);
      } else {
        [rgb[0], rgb[1], rgb[2]] = UNIFORM_SPRING;
      }
      for (let c = 0; c < 3; ++c) col[6 * s + c] = col[6 * s + 3 + c] = srgbToLinear(rgb[c]);
    }
    colorData.needsUpdate = true;
  }

  /** [min, max] spring stiffness in N/m, or [NaN, NaN] when unknown. */
  stiffnessRange() {
    if (!this.kRange) {
      const k = this.material ? this.material.k : [];
      let lo = Infinity, hi = -Infinity;
      for (const v of k) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      this.kRange = k.length ? [lo, hi] : [NaN, NaN];
    }
    return this.kRange;
  }

  setSkinVisible(on) {
    this.skin.visible = on && this.faceCount > 0;
  }

  setMassesVisible(on) {
    this.masses.visible = on;
  }
}
