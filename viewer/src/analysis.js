// Quantities derived once from a loaded trajectory: centre of mass per frame,
// extents, the stress colour scale, the energy ledger.

// The stress scale is this percentile of |tension| over the run, so that one
// impact spike does not wash every other frame out to grey.
const STRESS_PERCENTILE = 0.98;
const MAX_SAMPLES = 1 << 20;

function centreOfMass(traj) {
  const { frames, nodes, positions, masses } = traj;
  let total = 0;
  for (const m of masses) total += m;
  const com = new Float64Array(frames * 3);
  for (let f = 0; f < frames; ++f) {
    const base = f * nodes * 3;
    let x = 0, y = 0, z = 0;
    for (let i = 0; i < nodes; ++i) {
      const m = masses[i], p = base + 3 * i;
      x += m * positions[p];
      y += m * positions[p + 1];
      z += m * positions[p + 2];
    }
    com[3 * f] = x / total;
    com[3 * f + 1] = y / total;
    com[3 * f + 2] = z / total;
  }
  return { com, totalMass: total };
}

function bounds(positions, from, to) {
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let p = from; p < to; p += 3) {
    for (let c = 0; c < 3; ++c) {
      const v = positions[p + c];
      if (v < min[c]) min[c] = v;
      if (v > max[c]) max[c] = v;
    }
  }
  return { min, max };
}

function meanSpringLength(traj) {
  const { ends, positions } = traj;
  let sum = 0;
  for (let s = 0; s < ends.length; s += 2) {
    const a = 3 * ends[s], b = 3 * ends[s + 1];
    sum += Math.hypot(positions[a] - positions[b], positions[a + 1] - positions[b + 1],
                      positions[a + 2] - positions[b + 2]);
  }
  return ends.length ? sum / (ends.length / 2) : 0;
}

function stressScale(tension) {
  if (!tension || !tension.length) return 1;
  const stride = Math.max(1, Math.floor(tension.length / MAX_SAMPLES));
  const sample = new Float64Array(Math.ceil(tension.length / stride));
  for (let i = 0, j = 0; i < tension.length; i += stride) sample[j++] = Math.abs(tension[i]);
  sample.sort();
  const v = sample[Math.min(sample.length - 1, Math.floor(STRESS_PERCENTILE * sample.length))];
  return v > 0 ? v : sample[sample.length - 1] || 1;
}

export function analyse(traj) {
  const { frames, nodes, positions, energy } = traj;
  const { com, totalMass } = centreOfMass(traj);
  const all = bounds(positions, 0, frames * nodes * 3);
  const first = bounds(positions, 0, nodes * 3);
  const extent = Math.max(...first.max.map((v, c) => v - first.min[c]));
  const springLength = meanSpringLength(traj);
  // the body's size sets sphere radii, grid spacing and arrow lengths
  const size = extent > 0 ? extent : springLength > 0 ? springLength : 0.1;

  const e = energy;
  const terms = ["kinetic", "gravity", "spring", "ground"];
  let ledger = null;
  if (terms.every((t) => e[t]) && e.dissipated && e.actuation) {
    ledger = new Float64Array(frames);
    for (let f = 0; f < frames; ++f) {
      ledger[f] = e.kinetic[f] + e.gravity[f] + e.spring[f] + e.ground[f] + e.dissipated[f] - e.actuation[f];
    }
  }
  return {
    com,
    totalMass,
    bounds: all,
    size,
    springLength: springLength > 0 ? springLength : size,
    stressScale: stressScale(traj.tension),
    ledger,
  };
}

/** Bounding box {min, max} of the masses at one frame. */
export function frameBounds(traj, f) {
  const n = traj.nodes * 3;
  return bounds(traj.positions, f * n, (f + 1) * n);
}

/** Largest |tension| in one frame. */
export function frameStressMax(traj, frame) {
  if (!traj.tension) return 1;
  let m = 0;
  const base = frame * traj.springs;
  for (let s = 0; s < traj.springs; ++s) m = Math.max(m, Math.abs(traj.tension[base + s]));
  return m > 0 ? m : 1;
}

/** The frame shown at simulated time t: the last one at or before it. */
export function frameAt(time, t) {
  let lo = 0, hi = time.length - 1;
  if (t >= time[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (time[mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}
