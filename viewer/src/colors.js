// Colour maps, as sRGB stops in [0, 1]. The same stops drive the 3D colours
// and the CSS gradients of the legend, so the two always agree.

// Diverging: compression (blue) - unstressed (neutral grey) - tension (red).
// The neutral is a mid grey rather than white so that unstressed springs stay
// visible on the light background.
export const STRESS_STOPS = [
  [0.129, 0.400, 0.675], // -1  #2166ac
  [0.263, 0.576, 0.765], //     #4393c3
  [0.600, 0.690, 0.780], //
  [0.690, 0.690, 0.690], //  0  #b0b0b0
  [0.820, 0.620, 0.560], //
  [0.839, 0.376, 0.302], //     #d6604d
  [0.698, 0.094, 0.169], // +1  #b2182b
];

// Sequential, perceptually even (viridis, sampled), for stiffness; its last,
// palest yellow is left out, being hard to see on the light background.
export const STIFFNESS_STOPS = [
  [0.267, 0.005, 0.329],
  [0.283, 0.141, 0.458],
  [0.254, 0.265, 0.530],
  [0.207, 0.372, 0.553],
  [0.164, 0.471, 0.558],
  [0.128, 0.567, 0.551],
  [0.135, 0.659, 0.518],
  [0.267, 0.749, 0.441],
  [0.478, 0.821, 0.318],
  [0.741, 0.873, 0.150],
];

/** Colour at u in [0, 1] along the stops, written into out[offset..offset+2]. */
export function sample(stops, u, out, offset = 0) {
  const x = Math.min(1, Math.max(0, u)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x));
  const t = x - i;
  const a = stops[i], b = stops[i + 1];
  out[offset] = a[0] + (b[0] - a[0]) * t;
  out[offset + 1] = a[1] + (b[1] - a[1]) * t;
  out[offset + 2] = a[2] + (b[2] - a[2]) * t;
  return out;
}

/** Signed stress colour: value / scale in [-1, 1] maps across STRESS_STOPS. */
export function stressColor(value, scale, out, offset = 0) {
  return sample(STRESS_STOPS, 0.5 + 0.5 * (value / scale), out, offset);
}

/** CSS linear-gradient over the stops, left to right. */
export function cssGradient(stops) {
  const parts = stops.map((c, i) => {
    const [r, g, b] = c.map((v) => Math.round(v * 255));
    return `rgb(${r} ${g} ${b}) ${((100 * i) / (stops.length - 1)).toFixed(1)}%`;
  });
  return `linear-gradient(to right, ${parts.join(", ")})`;
}
