// Figures of a polygon mesh that the page shows and colours by, computed in plain JavaScript so
// the input can be described before (and independently of) any remeshing:
// - the smallest corner angle of each face (for a triangle, its smallest angle),
// - the largest radius-edge ratio ρ = circumradius / shortest edge of the triangles
//   (the quantity Dey–Li–Ray's GeomRecov bounds by 1 + 8λ),
// - components, Euler characteristic χ = V − E + F and genus g = (2c − χ) / 2 of a closed
//   orientable surface,
// - a histogram of smallest angles.
// Faces are always {indices, sizes}: face k uses indices[offset_k .. offset_k + sizes[k]].

/** Brings any face layout the package accepts into flat polygons `{ indices, sizes }`. */
export function normalizeFaces(faces) {
  if (faces && faces.indices && faces.sizes) {
    return { indices: Uint32Array.from(faces.indices), sizes: Uint32Array.from(faces.sizes) };
  }
  if (Array.isArray(faces) && faces.length > 0 && Array.isArray(faces[0])) {
    const sizes = Uint32Array.from(faces, (f) => f.length);
    return { indices: Uint32Array.from(faces.flat()), sizes };
  }
  const indices = Uint32Array.from(faces ?? []);
  return { indices, sizes: new Uint32Array(indices.length / 3).fill(3) };
}

/** Fan triangulation of flat polygons: a Uint32Array of triangle corners, and each triangle's face. */
export function fanTriangles({ indices, sizes }) {
  let count = 0;
  for (const s of sizes) count += Math.max(0, s - 2);
  const triangles = new Uint32Array(count * 3);
  const faceOf = new Uint32Array(count);
  let t = 0;
  let offset = 0;
  for (let f = 0; f < sizes.length; f++) {
    for (let k = 1; k + 1 < sizes[f]; k++, t++) {
      triangles[3 * t] = indices[offset];
      triangles[3 * t + 1] = indices[offset + k];
      triangles[3 * t + 2] = indices[offset + k + 1];
      faceOf[t] = f;
    }
    offset += sizes[f];
  }
  return { triangles, faceOf };
}

function cornerAngle(p, a, b, c) {
  // Angle at b between b→a and b→c, in degrees; atan2 of |cross| and dot stays accurate near 0°.
  const ux = p[3 * a] - p[3 * b], uy = p[3 * a + 1] - p[3 * b + 1], uz = p[3 * a + 2] - p[3 * b + 2];
  const vx = p[3 * c] - p[3 * b], vy = p[3 * c + 1] - p[3 * b + 1], vz = p[3 * c + 2] - p[3 * b + 2];
  const cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  return (Math.atan2(Math.hypot(cx, cy, cz), ux * vx + uy * vy + uz * vz) * 180) / Math.PI;
}

/** Smallest corner angle (degrees) of every face. */
export function faceMinAngles(positions, { indices, sizes }) {
  const out = new Float32Array(sizes.length);
  let offset = 0;
  for (let f = 0; f < sizes.length; f++) {
    const n = sizes[f];
    let smallest = 180;
    for (let k = 0; k < n; k++) {
      const a = indices[offset + ((k + n - 1) % n)];
      const b = indices[offset + k];
      const c = indices[offset + ((k + 1) % n)];
      smallest = Math.min(smallest, cornerAngle(positions, a, b, c));
    }
    out[f] = smallest;
    offset += n;
  }
  return out;
}

/** Largest circumradius / shortest-edge ratio over the triangles (Infinity for a degenerate one). */
export function maxRadiusEdge(positions, triangles) {
  let worst = 0;
  const p = positions;
  for (let t = 0; t < triangles.length; t += 3) {
    const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]];
    const ab = Math.hypot(p[3 * b] - p[3 * a], p[3 * b + 1] - p[3 * a + 1], p[3 * b + 2] - p[3 * a + 2]);
    const bc = Math.hypot(p[3 * c] - p[3 * b], p[3 * c + 1] - p[3 * b + 1], p[3 * c + 2] - p[3 * b + 2]);
    const ca = Math.hypot(p[3 * a] - p[3 * c], p[3 * a + 1] - p[3 * c + 1], p[3 * a + 2] - p[3 * c + 2]);
    // Circumradius R = abc / (4 · area), area from Heron's formula in its stable ordering.
    const [x, y, z] = [ab, bc, ca].sort((m, n) => n - m);
    const area4 = Math.sqrt(Math.max(0, (x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z))));
    const ratio = area4 > 0 ? (ab * bc * ca) / area4 / z : Infinity;
    if (ratio > worst) worst = ratio;
  }
  return worst;
}

/** Components, Euler characteristic and genus of the surface the faces make (unused vertices ignored). */
export function topology(vertexCount, { indices, sizes }) {
  const parent = new Int32Array(vertexCount).map((_, i) => i);
  const find = (i) => {
    while (parent[i] !== i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const used = new Uint8Array(vertexCount);
  const edges = new Set();
  let offset = 0;
  for (let f = 0; f < sizes.length; f++) {
    const n = sizes[f];
    for (let k = 0; k < n; k++) {
      const a = indices[offset + k];
      const b = indices[offset + ((k + 1) % n)];
      used[a] = 1;
      edges.add(a < b ? a * vertexCount + b : b * vertexCount + a);
      parent[find(a)] = find(b);
    }
    offset += n;
  }
  let vertices = 0;
  let components = 0;
  for (let i = 0; i < vertexCount; i++) {
    if (!used[i]) continue;
    vertices++;
    if (find(i) === i) components++;
  }
  const euler = vertices - edges.size + sizes.length;
  return { components, euler, genus: (2 * components - euler) / 2, edges: edges.size };
}

/**
 * Share of faces per bin of `width` degrees over [0°, top°); larger angles count in the last bin.
 * `top` is 60° (a triangle's smallest angle is at most 60°) unless polygons need 90°.
 */
export function angleHistogram(minAngles, width = 3, top = minAngles.some((a) => a > 60) ? 90 : 60) {
  const bins = new Float64Array(Math.ceil(top / width));
  for (const a of minAngles) bins[Math.min(bins.length - 1, Math.floor(a / width))]++;
  return bins.map((c) => (minAngles.length ? c / minAngles.length : 0));
}

/** Smallest angle, mean smallest angle and share of faces whose smallest angle is below 30°. */
export function angleSummary(minAngles) {
  let smallest = Infinity;
  let below = 0;
  let sum = 0;
  for (const a of minAngles) {
    if (a < smallest) smallest = a;
    if (a < 30) below++;
    sum += a;
  }
  const n = minAngles.length;
  return { minAngleDeg: smallest, meanMinAngleDeg: n ? sum / n : NaN, below30Fraction: n ? below / n : 0 };
}

/** Everything the stats panel and the colour mode need about one mesh. */
export function describeMesh(positions, faces) {
  const vertexCount = positions.length / 3;
  const minAngles = faceMinAngles(positions, faces);
  const allTriangles = faces.sizes.every((s) => s === 3);
  return {
    vertices: vertexCount,
    faces: faces.sizes.length,
    allTriangles,
    ...topology(vertexCount, faces),
    ...angleSummary(minAngles),
    maxRadiusEdge: allTriangles ? maxRadiusEdge(positions, faces.indices) : null,
    histogram: angleHistogram(minAngles),
    minAngles,
  };
}
