// The colour ramp of the "smallest angle" mode: red for slivers, green for near-equilateral
// triangles (60° is the largest possible smallest angle of a triangle). The stops match the
// CSS gradient of the legend in style.css.
export const ANGLE_RAMP = [
  [0, [0xc0, 0x26, 0x2d]],
  [15, [0xf0, 0x7c, 0x2a]],
  [30, [0xf5, 0xd3, 0x3d]],
  [45, [0x8f, 0xcf, 0x5a]],
  [60, [0x2c, 0x9b, 0x6e]],
];

/** Linear RGB in [0, 1] (three.js colour space is linear) for an angle in degrees. */
export function angleColour(deg) {
  const d = Math.min(60, Math.max(0, deg));
  let i = 1;
  while (i < ANGLE_RAMP.length - 1 && ANGLE_RAMP[i][0] < d) i++;
  const [d0, c0] = ANGLE_RAMP[i - 1];
  const [d1, c1] = ANGLE_RAMP[i];
  const t = (d - d0) / (d1 - d0);
  return c0.map((v, k) => srgbToLinear((v + t * (c1[k] - v)) / 255));
}

function srgbToLinear(c) {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}
