// Turns flat polygon buffers into three.js objects: a flat-shaded, non-indexed triangle surface
// (one colour per face, so the angle mode can paint faces) and a wireframe of the polygons'
// own edges (a quad shows four edges, not its triangulation's diagonal).
import * as THREE from 'three';
import { angleColour } from './colours.js';
import { fanTriangles } from './quality.js';

/** The surface: three corners per triangle, each triangle coloured by its face's smallest angle. */
export function buildSurface(positions, faces, minAngles, baseColour) {
  const { triangles, faceOf } = fanTriangles(faces);
  const corners = new Float32Array(triangles.length * 3);
  const colours = new Float32Array(triangles.length * 3);
  for (let c = 0; c < triangles.length; c++) {
    const v = triangles[c];
    corners[3 * c] = positions[3 * v];
    corners[3 * c + 1] = positions[3 * v + 1];
    corners[3 * c + 2] = positions[3 * v + 2];
  }
  for (let t = 0; t < faceOf.length; t++) {
    const colour = angleColour(minAngles[faceOf[t]]);
    for (let k = 0; k < 3; k++) colours.set(colour, 9 * t + 3 * k);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(corners, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  geometry.computeBoundingSphere();
  const material = new THREE.MeshLambertMaterial({
    color: baseColour,
    flatShading: true,
    side: THREE.DoubleSide,
    // Push the faces back a little so the wireframe drawn at the same depth stays visible.
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
  });
  material.userData.baseColour = new THREE.Color(baseColour);
  return new THREE.Mesh(geometry, material);
}

/** Switches a surface between its plain colour and the per-face angle colours. */
export function paintSurface(surface, byAngle) {
  const material = surface.material;
  material.vertexColors = byAngle;
  material.color.copy(byAngle ? new THREE.Color(0xffffff) : material.userData.baseColour);
  material.needsUpdate = true;
}

/** Unique polygon edges as line segments. */
export function buildWireframe(positions, { indices, sizes }) {
  const seen = new Set();
  const vertexCount = positions.length / 3;
  const segments = [];
  let offset = 0;
  for (let f = 0; f < sizes.length; f++) {
    const n = sizes[f];
    for (let k = 0; k < n; k++) {
      const a = indices[offset + k];
      const b = indices[offset + ((k + 1) % n)];
      const key = a < b ? a * vertexCount + b : b * vertexCount + a;
      if (seen.has(key)) continue;
      seen.add(key);
      segments.push(a, b);
    }
    offset += n;
  }
  const lines = new Float32Array(segments.length * 3);
  segments.forEach((v, i) => lines.set([positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]], 3 * i));
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(lines, 3));
  const material = new THREE.LineBasicMaterial({ color: 0x1d2430, transparent: true, opacity: 0.35 });
  return new THREE.LineSegments(geometry, material);
}
