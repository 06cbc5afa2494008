// Per-spring stiffness and per-mass anchoring, recovered from the scene text
// that every trajectory stores in its "scene" attribute.
//
// The numbering follows docs/SCENES.md: explicit [[mass]] / [[spring]] entries
// first, then each primitive's nodes and springs, primitives in file order.
// A primitive's springs join only its own nodes, so a spring's primitive is the
// one whose node range holds its first end.
import { parse } from "smol-toml";

const PRIMITIVES = ["cube", "lattice", "tetrahedron"];
const DEFAULT_K = 10000.0; // core/primitives.hpp SpringMaterial

function nodeCount(kind, params) {
  if (kind === "cube") return 8;
  if (kind === "tetrahedron") return 4;
  const [nx, ny, nz] = params.cells;
  return (nx + 1) * (ny + 1) * (nz + 1);
}

// Primitives in file order. TOML parsers keep no order across different arrays
// of tables, so the order comes from where each entry's header (or inline
// array key) stands in the text.
function orderedPrimitives(doc, text) {
  const found = [];
  for (const kind of PRIMITIVES) {
    const entries = doc[kind] || [];
    if (!entries.length) continue;
    const headers = [...text.matchAll(new RegExp(String.raw`^[ \t]*\[\[[ \t]*${kind}[ \t]*\]\]`, "gm"))];
    let at;
    if (headers.length === entries.length) {
      at = headers.map((m) => m.index);
    } else {
      const inline = new RegExp(String.raw`^[ \t]*${kind}[ \t]*=`, "m").exec(text);
      if (!inline) throw new Error(`cannot place the ${kind} entries in file order`);
      at = entries.map(() => inline.index);
    }
    entries.forEach((params, i) => found.push({ kind, params, at: at[i], index: found.length }));
  }
  found.sort((p, q) => p.at - q.at || p.index - q.index);
  return found;
}

/**
 * @param {string} sceneText  the TOML scene the trajectory was made from
 * @param {number} nodes      masses in the trajectory
 * @param {Int32Array} ends   spring endpoints, 2 per spring
 * @returns {{ k: Float64Array, fixed: Uint8Array }} stiffness [N/m] per spring;
 *   per mass 0 free, 1 locked along some axes, 2 fixed
 * @throws when the scene does not match the trajectory
 */
export function sceneMaterials(sceneText, nodes, ends) {
  const doc = parse(sceneText);
  const springs = ends.length / 2;
  const masses = doc.mass || [];
  const explicitSprings = doc.spring || [];
  const k = new Float64Array(springs);
  const fixed = new Uint8Array(nodes);

  masses.forEach((m, i) => {
    if (m.fixed || (m.locked && m.locked.length)) fixed[i] = m.fixed ? 2 : 1;
  });
  explicitSprings.forEach((s, i) => { k[i] = s.k; });

  const ranges = [];
  let next = masses.length;
  for (const p of orderedPrimitives(doc, sceneText)) {
    const count = nodeCount(p.kind, p.params);
    ranges.push({ first: next, end: next + count, k: p.params.k ?? DEFAULT_K });
    next += count;
  }
  if (next !== nodes) throw new Error(`the scene makes ${next} masses, the trajectory has ${nodes}`);

  for (let s = explicitSprings.length; s < springs; ++s) {
    const a = ends[2 * s];
    const range = ranges.find((r) => a >= r.first && a < r.end);
    if (!range) throw new Error(`spring ${s} belongs to no primitive`);
    k[s] = range.k;
  }
  return { k, fixed };
}

/** The scene's [meta] name, or "" when it has none or does not parse. */
export function sceneName(sceneText) {
  try {
    return parse(sceneText).meta?.name ?? "";
  } catch {
    return "";
  }
}
