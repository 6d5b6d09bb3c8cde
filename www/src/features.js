// The input's features (issue 14) as drawn over the input view: sharp, non-manifold and the
// file's own (OBJ `l`) feature edges in one colour, boundary loops in another, as wide screen-
// space lines (LineSegments2: WebGL's own lines are one pixel wide). The edges come from the
// package's inspect (`features.edges`, `features.edgeKinds`, and the protecting balls'
// `features.ballCentres`, drawn as points); nothing is computed here.
import * as THREE from 'three';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';

/** Bits of `edgeKinds` (see index.d.ts). */
export const BOUNDARY = 2;
export const FEATURE_COLOUR = 0xd62828;
export const BOUNDARY_COLOUR = 0x1565c0;
const WIDTH_PX = 3;

export const BALL_COLOUR = 0x2a9d8f;
const BALL_PX = 5;

/** Points at the protecting balls' centres (`features.ballCentres`, flat xyz), or null. */
function buildBallCentres(ballCentres) {
  if (!ballCentres || ballCentres.length === 0) return null;
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(Float32Array.from(ballCentres), 3));
  const material = new THREE.PointsMaterial({ color: BALL_COLOUR, size: BALL_PX, sizeAttenuation: false });
  const points = new THREE.Points(geometry, material);
  points.renderOrder = 2;
  return points;
}

/** Line segments for the feature edges of `positions` (flat xyz), coloured by kind, with the
 * protecting balls' centres as points (a child, shown and hidden with the lines). */
export function buildFeatureLines(positions, { edges, edgeKinds, ballCentres }) {
  const count = edgeKinds.length;
  const ends = new Float32Array(count * 6);
  const colours = new Float32Array(count * 6);
  const feature = new THREE.Color(FEATURE_COLOUR);
  const boundary = new THREE.Color(BOUNDARY_COLOUR);
  for (let e = 0; e < count; e++) {
    for (let k = 0; k < 2; k++) {
      const v = edges[2 * e + k];
      ends.set([positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]], 6 * e + 3 * k);
      const colour = edgeKinds[e] & BOUNDARY ? boundary : feature;
      colours.set([colour.r, colour.g, colour.b], 6 * e + 3 * k);
    }
  }
  const geometry = new LineSegmentsGeometry();
  geometry.setPositions(ends);
  geometry.setColors(colours);
  const material = new LineMaterial({ vertexColors: true, linewidth: WIDTH_PX, worldUnits: false });
  const lines = new LineSegments2(geometry, material);
  // Drawn after the surface, whose polygon offset keeps the lines on its edges visible.
  lines.renderOrder = 1;
  const centres = buildBallCentres(ballCentres);
  if (centres) lines.add(centres);
  return lines;
}

/** The summary line under the input view, e.g. "features at 60°: 700 sharp edges, 34 polylines, 24 corners". */
export function featureSummary(f) {
  if (!f) return '';
  const plural = (n, word) => `${n.toLocaleString('en')} ${word}${n === 1 ? '' : 's'}`;
  const parts = [plural(f.sharpEdges, 'sharp edge')];
  if (f.userEdges > 0) parts.push(`${plural(f.userEdges, 'given edge')}`);
  if (f.nonManifoldEdges > 0) parts.push(plural(f.nonManifoldEdges, 'non-manifold edge'));
  if (f.boundaryLoops > 0) parts.push(`${plural(f.boundaryLoops, 'boundary loop')} (${plural(f.boundaryEdges, 'edge')})`);
  parts.push(plural(f.polylines, 'polyline'), plural(f.corners, 'corner'));
  return `features at ${f.featureAngle}°: ${parts.join(', ')}`;
}
