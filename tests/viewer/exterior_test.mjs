// The exterior-face rule (viewer/src/exterior.js) and the per-spring stiffness
// recovered from the scene text (viewer/src/materials.js), on trajectories
// made by springbok from the example scenes and from scenes written here.
import assert from "node:assert/strict";
import { writeFileSync } from "node:fs";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { test } from "node:test";
import { paths, readH5, springbok, work } from "./harness.mjs";

const { exteriorTriangles } = await import(pathToFileURL(join(paths.viewer, "src/exterior.js")).href);
const { sceneMaterials } = await import(pathToFileURL(join(paths.viewer, "src/materials.js")).href);

// frame 0 only: the rule and the materials need nothing else
function trajectory(sceneFile, name) {
  const out = work(`${name}.h5`);
  springbok(["simulate", sceneFile, "--out", out, "--duration", "0"]);
  return readH5(out);
}
const example = (name) => trajectory(join(paths.scenes, `${name}.toml`), name);
function written(name, text) {
  const file = work(`${name}.toml`);
  writeFileSync(file, text);
  return trajectory(file, name);
}

function faces(traj) {
  return exteriorTriangles(traj.nodes, traj.ends, traj.positions.subarray(0, traj.nodes * 3));
}

const p = (traj, i) => [0, 1, 2].map((c) => traj.positions[3 * i + c]);
const sub = (a, b) => a.map((v, i) => v - b[i]);
const cross = (u, v) => [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
const dot = (u, v) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];

function area(traj, triangles) {
  let sum = 0;
  for (let t = 0; t < triangles.length; t += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => p(traj, triangles[t + k]));
    sum += Math.hypot(...cross(sub(b, a), sub(c, a))) / 2;
  }
  return sum;
}

// every normal points away from the centre of the masses (convex bodies only)
function assertOutward(traj, triangles, first = 0, count = traj.nodes) {
  const centre = [0, 0, 0];
  for (let i = first; i < first + count; ++i) p(traj, i).forEach((v, c) => { centre[c] += v / count; });
  for (let t = 0; t < triangles.length; t += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => p(traj, triangles[t + k]));
    const n = cross(sub(b, a), sub(c, a));
    assert.ok(dot(n, sub(a, centre)) > 0, `triangle ${t / 3} faces inwards`);
  }
}

const close = (actual, expected, what) =>
  assert.ok(Math.abs(actual - expected) < 1e-9 + 1e-6 * expected, `${what}: ${actual} != ${expected}`);

test("a cube has two outward triangles per face, covering its surface once", () => {
  const t = example("bouncing_cube");
  const { triangles, sheet } = faces(t);
  assert.equal(triangles.length / 3, 12);
  assert.equal(sheet, false);
  close(area(t, triangles), 6 * 0.1 * 0.1, "surface area");
  assertOutward(t, triangles);
});

test("a 3x3x3 lattice shows only its boundary squares", () => {
  const t = example("lattice");
  const { triangles } = faces(t);
  assert.equal(triangles.length / 3, 6 * 9 * 2);
  close(area(t, triangles), 6 * 0.3 * 0.3, "surface area");
  assertOutward(t, triangles);
});

test("tetrahedra have their four faces each", () => {
  const t = example("tetrahedra");
  const { triangles } = faces(t);
  assert.equal(triangles.length / 3, 3 * 4);
  for (let body = 0; body < 3; ++body) assertOutward(t, triangles.subarray(12 * body, 12 * body + 12), 4 * body, 4);
});

test("a cable chain has no faces", () => {
  assert.equal(faces(example("cable")).triangles.length, 0);
});

test("a flat truss becomes a two-sided sheet without overlapping triangles", () => {
  const t = example("anchored");
  const { triangles, sheet } = faces(t);
  assert.equal(sheet, true);
  // 6 bays of 0.1 x 0.1 m: no more area than the truss itself
  assert.ok(area(t, triangles) <= 6 * 0.01 + 1e-9);
  assert.ok(triangles.length / 3 >= 10);
});

// three unit cells in an L, built from explicit masses: not convex, so a
// convex hull would be wrong; its surface is 3 * 6 - 2 * 2 = 14 squares
function lShapeScene() {
  const cells = [[0, 0, 0], [1, 0, 0], [0, 1, 0]];
  const index = new Map(), masses = [], springs = new Set();
  const node = (x, y, z) => {
    const key = `${x},${y},${z}`;
    if (!index.has(key)) { index.set(key, masses.length); masses.push([x, y, z]); }
    return index.get(key);
  };
  for (const [i, j, k] of cells) {
    const corners = [];
    for (let c = 0; c < 8; ++c) corners.push(node(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2)));
    for (let a = 0; a < 8; ++a) for (let b = a + 1; b < 8; ++b) {
      springs.add([Math.min(corners[a], corners[b]), Math.max(corners[a], corners[b])].join(","));
    }
  }
  const lines = ['[simulation]\ndt = 1e-4\nduration = 0.0\n'];
  for (const [x, y, z] of masses) lines.push(`[[mass]]\nposition = [${x * 0.1}, ${y * 0.1}, ${z * 0.1 + 0.5}]\nmass = 0.1\n`);
  for (const s of springs) lines.push(`[[spring]]\nends = [${s}]\nk = 1000.0\n`);
  return lines.join("\n");
}

test("a non-convex L of three cells shows its 14 boundary squares", () => {
  const t = written("l_shape", lShapeScene());
  const { triangles } = faces(t);
  assert.equal(triangles.length / 3, 28);
  close(area(t, triangles), 14 * 0.01, "surface area");
  assertOutward(t, triangles); // holds for this L: its centre sees every face from inside
});

test("stiffness per spring follows the scene, primitives in file order", () => {
  const t = written("materials", `
[simulation]
dt = 1e-4
duration = 0.0

[[mass]]
position = [0.0, 0.0, 1.0]
mass = 1.0
fixed = true

[[mass]]
position = [0.1, 0.0, 1.0]
mass = 0.1
locked = ["z"]

[[spring]]
ends = [0, 1]
k = 123.0

[[tetrahedron]]
center = [1.0, 0.0, 0.5]
k = 2000.0

[[cube]]
center = [0.0, 1.0, 0.5]

[[tetrahedron]]
center = [1.0, 1.0, 0.5]
k = 7000.0
`);
  const { k, fixed } = sceneMaterials(t.attrs.scene, t.nodes, t.ends);
  const expected = [123, ...Array(6).fill(2000), ...Array(28).fill(10000), ...Array(6).fill(7000)];
  assert.deepEqual([...k], expected);
  assert.deepEqual([...fixed.subarray(0, 3)], [2, 1, 0]);
});

test("the example scenes' stiffnesses", () => {
  const t = example("tetrahedra");
  const { k } = sceneMaterials(t.attrs.scene, t.nodes, t.ends);
  assert.deepEqual([...k], [...Array(6).fill(10000), ...Array(6).fill(20000), ...Array(6).fill(3000)]);
  const a = example("anchored");
  const m = sceneMaterials(a.attrs.scene, a.nodes, a.ends);
  assert.deepEqual([...m.fixed].map((v, i) => (v ? i : -1)).filter((i) => i >= 0), [0, 1, 12]);
});

test("a scene that does not match the trajectory is reported, not guessed", () => {
  const t = example("bouncing_cube");
  const other = example("tetrahedra");
  assert.throws(() => sceneMaterials(other.attrs.scene, t.nodes, t.ends), /masses/);
});
