// Reads a springbok HDF5 trajectory (layout: io/trajectory_writer.cpp) into
// flat typed arrays. h5wasm is passed in so the same code serves its browser
// build and the Node one used by the tests.

const ENERGY_TERMS = ["kinetic", "gravity", "spring", "ground", "dissipated", "actuation"];

function dataset(file, path, required = true) {
  const d = file.get(path);
  if (!d || d.type !== "Dataset") {
    if (required) throw new Error(`not a springbok trajectory: no /${path} dataset`);
    return null;
  }
  return d;
}

function attribute(file, name, fallback) {
  const a = file.attrs[name];
  if (!a) return fallback;
  const v = a.value;
  return typeof v === "bigint" ? Number(v) : v;
}

function expectShape(d, shape, what) {
  const ok = d.shape.length === shape.length && d.shape.every((n, i) => shape[i] === undefined || n === shape[i]);
  if (!ok) throw new Error(`/${what} has shape [${d.shape}], expected [${shape.map((n) => n ?? "*")}]`);
}

// The HDF5 signature sits at byte 0 or a power of two from 512 on; h5wasm
// opens anything without complaint, so check first.
const SIGNATURE = [0x89, 0x48, 0x44, 0x46, 0x0d, 0x0a, 0x1a, 0x0a];
function isHdf5(bytes) {
  for (let at = 0; at + 8 <= bytes.length; at = at ? 2 * at : 512) {
    if (SIGNATURE.every((b, i) => bytes[at + i] === b)) return true;
  }
  return false;
}

function toFloat64(v) {
  return v instanceof Float64Array ? v : Float64Array.from(v);
}

/**
 * @param {{File: Function, FS: object}} h5  h5wasm's File class and the file
 *   system of its module (what `await h5wasm.ready` resolves to)
 * @param {Uint8Array} bytes  the whole .h5 file
 * @param {string} name  shown in messages
 */
export function readTrajectory({ File, FS }, bytes, name) {
  if (!isHdf5(bytes)) throw new Error(`${name} is not an HDF5 file`);
  const path = `/tmp-${Date.now()}-${Math.random().toString(36).slice(2)}.h5`;
  FS.writeFile(path, bytes);
  let file;
  try {
    file = new File(path, "r");
    const format = attribute(file, "format", "");
    if (format && format !== "springbok-trajectory") throw new Error(`${name}: format is "${format}"`);

    const positions = dataset(file, "positions");
    const [frames, nodes] = positions.shape;
    expectShape(positions, [frames, nodes, 3], "positions");
    const time = dataset(file, "time");
    expectShape(time, [frames], "time");
    const springs = dataset(file, "springs");
    expectShape(springs, [undefined, 2], "springs");
    const springCount = springs.shape[0];
    if (frames < 1) throw new Error(`${name}: the trajectory has no frames`);

    const tension = dataset(file, "tension", false);
    if (tension) expectShape(tension, [frames, springCount], "tension");
    const masses = dataset(file, "masses");
    expectShape(masses, [nodes], "masses");
    const cable = dataset(file, "cable", false);
    const stiffness = dataset(file, "stiffness", false); // used when a writer stores it
    if (stiffness) expectShape(stiffness, [springCount], "stiffness");

    const energy = {};
    for (const term of ENERGY_TERMS) {
      const d = dataset(file, `energy/${term}`, false);
      energy[term] = d && d.shape[0] === frames ? toFloat64(d.value) : null;
    }

    const ends = Int32Array.from(springs.value);
    for (const i of ends) {
      if (i < 0 || i >= nodes) throw new Error(`${name}: a spring names mass ${i} of ${nodes}`);
    }

    return {
      name,
      frames,
      nodes,
      springs: springCount,
      time: toFloat64(time.value),
      positions: toFloat64(positions.value),
      tension: tension ? toFloat64(tension.value) : null,
      ends,
      masses: toFloat64(masses.value),
      cable: cable ? Uint8Array.from(cable.value) : new Uint8Array(springCount),
      stiffness: stiffness ? toFloat64(stiffness.value) : null,
      energy,
      attrs: {
        scene: attribute(file, "scene", ""),
        sceneSource: attribute(file, "scene_source", ""),
        dt: attribute(file, "dt", NaN),
        every: attribute(file, "every", 1),
        integrator: attribute(file, "integrator", ""),
        gravity: Array.from(attribute(file, "gravity", [0, 0, -9.81])),
        groundEnabled: Boolean(attribute(file, "ground_enabled", 0)),
        groundStiffness: attribute(file, "ground_stiffness", 0),
      },
    };
  } finally {
    if (file) file.close();
    FS.unlink(path);
  }
}
