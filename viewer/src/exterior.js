// Exterior faces of a spring-mass body, found from its spring graph alone.
//
// The rule (evaluated once, on the positions of frame 0):
//   1. A candidate face is a triangle of springs: three masses joined pairwise.
//   2. Its witnesses are the masses joined by springs to all three corners
//      (for a triangle with none, the masses joined to any corner).
//   3. It is exterior when all its witnesses lie on one side of its plane (or
//      in it): nothing of the body is on the other side. A triangle with
//      witnesses on both sides runs through the body or between two cells.
//   4. Coplanar candidates that overlap (a square with both diagonals gives
//      four triangles, two per diagonal) keep the first triangulation found.
// Witnesses must be joined to all three corners so that a concave corner (an
// L of cells) does not hide the faces next to it. The kept triangles are wound
// with their normal pointing away from the witnesses, i.e. out of the body. A
// flat truss, whose witnesses all lie in the triangle's plane, becomes a
// two-sided sheet.
//
// For a cube or lattice this gives two triangles per boundary square, for a
// tetrahedron its four faces, for a chain of cables none.

// Relative distance below which a point counts as lying in a plane.
const PLANE_TOLERANCE = 1e-6;

function neighbourSets(nodeCount, ends) {
  const sets = Array.from({ length: nodeCount }, () => new Set());
  for (let s = 0; s < ends.length; s += 2) {
    const a = ends[s], b = ends[s + 1];
    if (a === b) continue;
    sets[a].add(b);
    sets[b].add(a);
  }
  return sets;
}

function sub(p, i, j) {
  return [p[3 * i] - p[3 * j], p[3 * i + 1] - p[3 * j + 1], p[3 * i + 2] - p[3 * j + 2]];
}
function cross(u, v) {
  return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
}
function dot(u, v) {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}
function norm(u) {
  return Math.hypot(u[0], u[1], u[2]);
}

// Every triangle (a < b < c) whose three edges are springs.
function springTriangles(neighbours) {
  const triangles = [];
  for (let a = 0; a < neighbours.length; ++a) {
    for (const b of neighbours[a]) {
      if (b <= a) continue;
      for (const c of neighbours[b]) {
        if (c > b && neighbours[a].has(c)) triangles.push([a, b, c]);
      }
    }
  }
  return triangles;
}

// Masses joined to all three corners, or when there are none, to any corner.
function witnesses(tri, neighbours) {
  const [a, b, c] = tri;
  const common = [...neighbours[a]].filter((n) => n !== b && n !== c && neighbours[b].has(n) && neighbours[c].has(n));
  if (common.length) return common;
  const any = new Set([...neighbours[a], ...neighbours[b], ...neighbours[c]]);
  for (const corner of tri) any.delete(corner);
  return [...any];
}

// +1 / -1: all witnesses on the positive / negative side, 0: all in the plane
// (or none), null: witnesses on both sides (not an exterior triangle).
function witnessSide(tri, neighbours, p, normal, tolerance) {
  let positive = 0, negative = 0;
  for (const n of witnesses(tri, neighbours)) {
    const d = dot(normal, sub(p, n, tri[0]));
    if (d > tolerance) ++positive;
    else if (d < -tolerance) ++negative;
    if (positive && negative) return null;
  }
  return positive ? 1 : negative ? -1 : 0;
}

function edgeKey(u, v) {
  return u < v ? `${u},${v}` : `${v},${u}`;
}

// True when triangle (u, v, w) and an accepted triangle (u, v, x) lie in one
// plane and on the same side of their shared edge, i.e. cover the same area.
function overlaps(p, u, v, w, x, unitNormal, tolerance) {
  const ux = sub(p, x, u);
  if (Math.abs(dot(unitNormal, ux)) > tolerance) return false;
  const uv = sub(p, v, u);
  return dot(cross(uv, sub(p, w, u)), cross(uv, ux)) > 0;
}

/**
 * @param {number} nodeCount
 * @param {Int32Array|number[]} ends  spring endpoints, 2 per spring
 * @param {ArrayLike<number>} positions  frame-0 positions, 3 per node
 * @returns {{ triangles: Uint32Array, sheet: boolean }} outward-wound
 *   triangles; sheet is true when some faces are two-sided (flat structures)
 */
export function exteriorTriangles(nodeCount, ends, positions) {
  const neighbours = neighbourSets(nodeCount, ends);
  // tolerances scale with the body: the mean spring length
  let total = 0;
  for (let s = 0; s < ends.length; s += 2) total += norm(sub(positions, ends[s], ends[s + 1]));
  const scale = ends.length ? total / (ends.length / 2) : 1;
  const tolerance = PLANE_TOLERANCE * scale;

  const accepted = new Map(); // edge key -> third corners of accepted triangles
  const out = [];
  let sheet = false;
  for (const tri of springTriangles(neighbours)) {
    const [a, b, c] = tri;
    const n = cross(sub(positions, b, a), sub(positions, c, a));
    const area2 = norm(n);
    if (area2 <= tolerance * scale) continue; // collinear corners: no face
    const unit = [n[0] / area2, n[1] / area2, n[2] / area2];
    const side = witnessSide(tri, neighbours, positions, unit, tolerance);
    if (side === null) continue;

    const corners = [[a, b, c], [b, c, a], [c, a, b]];
    const covered = corners.some(([u, v, w]) =>
      (accepted.get(edgeKey(u, v)) || []).some((x) => overlaps(positions, u, v, w, x, unit, tolerance)));
    if (covered) continue;
    for (const [u, v, w] of corners) {
      const key = edgeKey(u, v);
      if (!accepted.has(key)) accepted.set(key, []);
      accepted.get(key).push(w);
    }
    // the body lies on the positive side: flip so the normal points away from it
    if (side > 0) out.push(a, c, b);
    else out.push(a, b, c);
    if (side === 0) sheet = true;
  }
  return { triangles: Uint32Array.from(out), sheet };
}
