// The page's own mesh figures (www/src/quality.js: angles, radius-edge ratio, topology, histogram,
// face layouts) against closed forms and brute force, in Node, without a browser.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import {
  angleHistogram, describeMesh, fanTriangles, faceMinAngles, maxRadiusEdge, normalizeFaces, topology,
} from '../../www/src/quality.js';
import { openCubeObj, quadTorusObj } from './meshes.mjs';

function parse(text) {
  const v = [];
  const faces = [];
  for (const line of text.split('\n')) {
    const [tag, ...rest] = line.trim().split(/\s+/);
    if (tag === 'v') v.push(...rest.map(Number));
    if (tag === 'f') faces.push(rest.map((s) => Number(s) - 1));
  }
  return { positions: Float64Array.from(v), faces: normalizeFaces(faces) };
}

/** A small deterministic PRNG (splitmix64 reduced to 32-bit floats in [0, 1)). */
function splitmix(seed) {
  let s = BigInt(seed);
  return () => {
    s = (s + 0x9e3779b97f4a7c15n) & 0xffffffffffffffffn;
    let z = s;
    z = ((z ^ (z >> 30n)) * 0xbf58476d1ce4e5b9n) & 0xffffffffffffffffn;
    z = ((z ^ (z >> 27n)) * 0x94d049bb133111ebn) & 0xffffffffffffffffn;
    return Number((z ^ (z >> 31n)) >> 11n) / 2 ** 53;
  };
}

test('angles and radius-edge ratio of known triangles', () => {
  const h = Math.sqrt(3) / 2;
  const equilateral = Float64Array.of(0, 0, 0, 1, 0, 0, 0.5, h, 0);
  const right = Float64Array.of(0, 0, 0, 1, 0, 0, 0, 1, 0);
  const one = normalizeFaces(Uint32Array.of(0, 1, 2));
  assert.ok(Math.abs(faceMinAngles(equilateral, one)[0] - 60) < 1e-4);
  assert.ok(Math.abs(faceMinAngles(right, one)[0] - 45) < 1e-4);
  // R = a / √3 for the equilateral triangle; R = hypotenuse / 2 = √2 / 2 for the right one.
  assert.ok(Math.abs(maxRadiusEdge(equilateral, one.indices) - 1 / Math.sqrt(3)) < 1e-12);
  assert.ok(Math.abs(maxRadiusEdge(right, one.indices) - Math.SQRT2 / 2) < 1e-12);
  assert.equal(maxRadiusEdge(Float64Array.of(0, 0, 0, 1, 0, 0, 2, 0, 0), one.indices), Infinity);
});

test('smallest angles of random triangles match the law of cosines (seed 7)', () => {
  const random = splitmix(7);
  for (let k = 0; k < 200; k++) {
    const p = Float64Array.from({ length: 9 }, () => random() * 2 - 1);
    const side = (i, j) => Math.hypot(p[3 * i] - p[3 * j], p[3 * i + 1] - p[3 * j + 1], p[3 * i + 2] - p[3 * j + 2]);
    const [a, b, c] = [side(1, 2), side(0, 2), side(0, 1)];
    const angle = (x, y, z) => (Math.acos((y * y + z * z - x * x) / (2 * y * z)) * 180) / Math.PI;
    const expected = Math.min(angle(a, b, c), angle(b, a, c), angle(c, a, b));
    const got = faceMinAngles(p, normalizeFaces([[0, 1, 2]]))[0];
    // The figures are stored as Float32 (about 7 digits): 1e-4° is well above its rounding.
    assert.ok(Math.abs(got - expected) < 1e-4, `triangle ${k}: ${got} vs ${expected}`);
  }
});

test('topology of a quad torus, an open cube and two disjoint tetrahedra', () => {
  const torus = parse(quadTorusObj(24, 12));
  assert.deepEqual(topology(torus.positions.length / 3, torus.faces), { components: 1, euler: 0, genus: 1, edges: 576 });
  const cube = parse(openCubeObj());
  assert.equal(topology(8, cube.faces).euler, 1); // a disk
  const tetra = [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]];
  const two = normalizeFaces([...tetra, ...tetra.map((f) => f.map((i) => i + 4))]);
  assert.deepEqual(topology(8, two), { components: 2, euler: 4, genus: 0, edges: 12 });
});

test('face layouts normalise alike and fan triangulation covers every polygon', () => {
  const flat = normalizeFaces([0, 1, 2, 0, 2, 3]);
  const nested = normalizeFaces([[0, 1, 2], [0, 2, 3]]);
  const sized = normalizeFaces({ indices: [0, 1, 2, 0, 2, 3], sizes: [3, 3] });
  assert.deepEqual(flat, nested);
  assert.deepEqual(flat, sized);
  const { triangles, faceOf } = fanTriangles(normalizeFaces([[0, 1, 2, 3, 4], [4, 3, 5]]));
  assert.deepEqual([...triangles], [0, 1, 2, 0, 2, 3, 0, 3, 4, 4, 3, 5]);
  assert.deepEqual([...faceOf], [0, 0, 0, 1]);
});

test('histogram shares sum to one and agree with a direct count (seed 11)', () => {
  const random = splitmix(11);
  const angles = Float32Array.from({ length: 500 }, () => random() * 60);
  const bins = angleHistogram(angles, 3, 60);
  assert.equal(bins.length, 20);
  assert.ok(Math.abs(bins.reduce((s, x) => s + x, 0) - 1) < 1e-12);
  for (let b = 0; b < bins.length; b++) {
    const direct = angles.filter((a) => a >= 3 * b && a < 3 * (b + 1)).length / angles.length;
    assert.ok(Math.abs(bins[b] - direct) < 1e-12, `bin ${b}`);
  }
  // Quads need the 0–90° axis.
  assert.equal(angleHistogram(Float32Array.of(85, 40)).length, 30);
});

test('describeMesh of the quad torus', () => {
  const torus = parse(quadTorusObj(24, 12));
  const d = describeMesh(torus.positions, torus.faces);
  assert.equal(d.vertices, 288);
  assert.equal(d.faces, 288);
  assert.equal(d.allTriangles, false);
  assert.equal(d.maxRadiusEdge, null);
  assert.equal(d.below30Fraction, 0);
  assert.ok(d.minAngleDeg > 80 && d.minAngleDeg <= 90, `${d.minAngleDeg}`);
});
