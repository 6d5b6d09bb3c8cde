// Small OBJ fixtures made on the fly for the page tests, and a checker for OBJ files the page
// writes (independent of the package: plain text parsing and edge counting).

/** A torus of m × n quads (major radius 1, minor 0.4): closed, genus 1, χ = 0. */
export function quadTorusObj(m = 24, n = 12) {
  const lines = [`# quad torus ${m}x${n}`];
  for (let i = 0; i < m; i++) {
    for (let j = 0; j < n; j++) {
      const u = (2 * Math.PI * i) / m;
      const v = (2 * Math.PI * j) / n;
      const r = 1 + 0.4 * Math.cos(v);
      lines.push(`v ${(r * Math.cos(u)).toFixed(6)} ${(r * Math.sin(u)).toFixed(6)} ${(0.4 * Math.sin(v)).toFixed(6)}`);
    }
  }
  const id = (i, j) => (i % m) * n + (j % n) + 1;
  for (let i = 0; i < m; i++) {
    for (let j = 0; j < n; j++) lines.push(`f ${id(i, j)} ${id(i + 1, j)} ${id(i + 1, j + 1)} ${id(i, j + 1)}`);
  }
  return `${lines.join('\n')}\n`;
}

/** A unit cube with its top face missing: an open surface (4 boundary edges). */
export function openCubeObj() {
  const v = [];
  for (let k = 0; k < 8; k++) v.push(`v ${k & 1} ${(k >> 1) & 1} ${(k >> 2) & 1}`);
  const faces = ['1 3 4 2', '1 2 6 5', '2 4 8 6', '4 3 7 8', '3 1 5 7']; // no top 5 6 8 7
  return `${v.join('\n')}\n${faces.map((f) => `f ${f}`).join('\n')}\n`;
}

/** Parses OBJ text (v and f lines) and checks it is a closed, oriented triangle 2-manifold. */
export function checkClosedTriangleObj(text) {
  const vertices = [];
  const triangles = [];
  for (const line of text.split('\n')) {
    const [tag, ...rest] = line.trim().split(/\s+/);
    if (tag === 'v') vertices.push(rest.slice(0, 3).map(Number));
    if (tag === 'f') triangles.push(rest.map((s) => parseInt(s, 10) - 1));
  }
  const problems = [];
  if (vertices.some((p) => p.length !== 3 || p.some((x) => !Number.isFinite(x)))) problems.push('bad vertex');
  const directed = new Map();
  for (const t of triangles) {
    if (t.length !== 3) problems.push(`face of ${t.length} corners`);
    if (t.some((i) => !(i >= 0 && i < vertices.length))) problems.push(`index out of range in ${t}`);
    for (let k = 0; k < 3; k++) {
      const key = `${t[k]},${t[(k + 1) % 3]}`;
      directed.set(key, (directed.get(key) ?? 0) + 1);
    }
  }
  let edges = 0;
  for (const [key, uses] of directed) {
    const [a, b] = key.split(',');
    // Closed and consistently oriented: each directed edge once, and its reverse once.
    if (uses !== 1 || directed.get(`${b},${a}`) !== 1) problems.push(`edge ${key} used ${uses}×`);
    edges += 0.5;
  }
  return { vertices: vertices.length, faces: triangles.length, euler: vertices.length - edges + triangles.length, problems };
}

/** The quad torus with the quads (i, j) of `missing` left out: open, genus 1, one hole each. */
export function holedTorusObj(missing = [[0, 0], [12, 6]], m = 24, n = 12) {
  const lines = quadTorusObj(m, n).trimEnd().split('\n');
  const faceLine = (i, j) => 1 + m * n + i * n + j; // after the comment and the vertex lines
  const drop = new Set(missing.map(([i, j]) => faceLine(i, j)));
  return `${lines.filter((_, k) => !drop.has(k)).join('\n')}\n`;
}

/** A triangulated cube without two triangles that share only vertex 6: its boundary passes
 * twice through that vertex, so the holes cannot be filled. */
export function pinchedCubeObj() {
  const v = [];
  for (let k = 0; k < 8; k++) v.push(`v ${k & 1} ${(k >> 1) & 1} ${(k >> 2) & 1}`);
  const quads = ['1 3 4 2', '1 2 6 5', '2 4 8 6', '4 3 7 8', '3 1 5 7', '5 6 8 7'];
  const triangles = quads.flatMap((q) => {
    const [a, b, c, d] = q.split(' ');
    return [`${a} ${b} ${c}`, `${a} ${c} ${d}`];
  }).filter((t) => t !== '1 2 6' && t !== '5 6 8');
  return `${v.join('\n')}\n${triangles.map((f) => `f ${f}`).join('\n')}\n`;
}

/** The unit box of n × n quads per face, outward, with an `l` line across its top face
 * (z = 1) along y = 0.5 from x = 0 to x = 1: grid edges of a flat face, which no angle finds. */
export function boxWithLineObj(n = 4) {
  const ids = new Map();
  const vertices = [];
  const id = (p) => {
    const key = p.join(' ');
    if (!ids.has(key)) {
      vertices.push(`v ${key}`);
      ids.set(key, vertices.length);
    }
    return ids.get(key);
  };
  const faces = [];
  for (let axis = 0; axis < 3; axis++) {
    for (const side of [0, 1]) {
      const at = (i, j) => {
        const p = [0, 0, 0];
        p[axis] = side;
        p[(axis + 1) % 3] = i / n;
        p[(axis + 2) % 3] = j / n;
        return id(p);
      };
      for (let i = 0; i < n; i++) {
        for (let j = 0; j < n; j++) {
          const q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
          if (side === 0) q.reverse();
          faces.push(`f ${q.join(' ')}`);
        }
      }
    }
  }
  const line = Array.from({ length: n + 1 }, (_, i) => ids.get(`${i / n} 0.5 1`));
  return `${vertices.join('\n')}\n${faces.join('\n')}\nl ${line.join(' ')}\n`;
}

/** Whether the OBJ text has the segment y = 0.5, z = 1, 0 ≤ x ≤ 1 as a chain of its edges:
 * its vertices on it, in order of x, from x = 0 to x = 1, each joined to the next. */
export function keepsTopLine(text) {
  const vertices = [];
  const edges = new Set();
  for (const line of text.split('\n')) {
    const [tag, ...rest] = line.trim().split(/\s+/);
    if (tag === 'v') vertices.push(rest.slice(0, 3).map(Number));
    if (tag === 'f') {
      const t = rest.map((s) => parseInt(s, 10) - 1);
      t.forEach((a, k) => {
        const b = t[(k + 1) % t.length];
        edges.add(`${Math.min(a, b)} ${Math.max(a, b)}`);
      });
    }
  }
  const on = vertices.map((p, v) => [p, v])
    .filter(([[, y, z]]) => Math.abs(y - 0.5) <= 1e-9 && Math.abs(z - 1) <= 1e-9)
    .map(([[x], v]) => [x, v])
    .sort((a, b) => a[0] - b[0]);
  return on.length >= 2 && Math.abs(on[0][0]) <= 1e-9 && Math.abs(on[on.length - 1][0] - 1) <= 1e-9
    && on.slice(1).every(([, w], i) => edges.has(`${Math.min(on[i][1], w)} ${Math.max(on[i][1], w)}`));
}
