// The Web Worker that runs the wasm remesher off the main thread, so the tab stays responsive.
// Protocol (every message carries the `job` id it answers):
//   in:  { type: 'load', job, name, bytes: ArrayBuffer, maxInputVertices }   parse + validate a mesh
//                                            file (OBJ, STL, PLY, OFF, glTF, GLB; told by content/name)
//        { type: 'write', job, vertices: Float64Array, faces, format }   file bytes (stl, ply, obj, off)
//        { type: 'features', job, vertices, faces, featureAngle, featureEdges }   re-detect features
//        { type: 'remesh', job, vertices: Float64Array, faces: {indices, sizes}, lambda, maxVertices,
//          density: {} | { targetVertices } | { maxDistanceRelative } (and with features: 'auto',
//          featureAngle, featureEdges, featureEdgeLines: the file's l lines), fillHoles }
//   out: { type: 'loaded', job, vertices, faces, description, canRemesh, holes, features,
//          featureEdges, featureEdgeLines }   buffers transferred
//        (holes > 0: the mesh is open and fillHoles would close it; no other problem;
//        features: inspect's features at featureAngle, or null; featureEdges: the file's l lines,
//        featureEdgeLines: the line of each pair)
//        { type: 'features', job, features }
//        { type: 'progress', job, phase, vertices, inserted }      at most every PROGRESS_MS
//        { type: 'result', job, vertices, faces, report, description, obj, vertices64, seconds }
//        { type: 'written', job, bytes: Uint8Array, format }
//        { type: 'error', job, code, message }
// Like three-mesh-bvh's worker, it refuses a second job while one runs (code 'Busy'); the page
// cancels a run by terminating the worker and starting a fresh one.
// A namespace import: a package build without one of the functions still loads (the page then
// shows the input and says what is missing) instead of failing to link the whole worker.
import init, * as api from 'delaunay-remesh';
import { describeMesh, normalizeFaces } from './quality.js';
import { validationProblem } from './validation.js';

const PROGRESS_MS = 50;
// Instantiate the wasm as soon as the worker starts, so the first job does not wait for it.
const ready = init();
ready.catch(() => {}); // reported to the first job that awaits it
let busy = false;

self.onmessage = async ({ data }) => {
  if (busy) {
    post({ type: 'error', job: data.job, code: 'Busy', message: 'another job is still running' });
    return;
  }
  busy = true;
  try {
    await ready;
    if (data.type === 'load') load(data);
    else if (data.type === 'remesh') run(data);
    else if (data.type === 'write') write(data);
    else if (data.type === 'features') detect(data);
    else throw Object.assign(new Error(`unknown request ${data.type}`), { code: 'BadRequest' });
  } catch (error) {
    post({ type: 'error', job: data.job, code: error?.code ?? 'Error', message: messageOf(error) });
  } finally {
    busy = false;
  }
};

function load({ job, name, bytes, maxInputVertices, featureAngle }) {
  // parseMesh reads every format; a package without it still reads OBJ.
  const parsed = typeof api.parseMesh === 'function'
    ? api.parseMesh(new Uint8Array(bytes), { name })
    : api.parseObj(new Uint8Array(bytes));
  const vertices = Float64Array.from(parsed.vertices);
  if (vertices.length / 3 > maxInputVertices) {
    const count = (vertices.length / 3).toLocaleString('en');
    const message = `too many vertices: ${count} (the page takes at most ${maxInputVertices.toLocaleString('en')})`;
    throw Object.assign(new Error(message), { code: 'TooManyVertices' });
  }
  const faces = normalizeFaces(parsed.faces);
  // With the OBJ line of each face, the problems name lines of the file.
  const options = parsed.faceLines ? { faceLines: parsed.faceLines } : {};
  // The file's own feature edges (OBJ l lines) and the page's feature angle, when the
  // package knows features.
  const featureEdges = parsed.featureEdges?.length ? Uint32Array.from(parsed.featureEdges) : undefined;
  const featureEdgeLines = featureEdges ? Uint32Array.from(parsed.featureEdgeLines ?? []) : undefined;
  if (featureEdges) Object.assign(options, { featureEdges, featureEdgeLines });
  if (featureAngle !== undefined && parsed.featureEdges !== undefined) options.featureAngle = featureAngle;
  const info = typeof api.inspect === 'function' ? api.inspect(vertices, faces, options) : null;
  // An open mesh whose only problem is holes that fillHoles can close is loaded, not refused.
  const holes = info?.fillHolesWouldClose === true ? info.holes : 0;
  const problem = holes > 0 ? null : validationProblem(info);
  if (problem) throw Object.assign(new Error(problem.message), { code: problem.code });
  const description = { ...describeMesh(vertices, faces), ...topologyOf(info), format: parsed.format ?? 'obj' };
  const canRemesh = typeof api.remesh === 'function';
  const features = info?.features ?? null;
  post(
    { type: 'loaded', job, vertices, faces, description, canRemesh, holes, features, featureEdges, featureEdgeLines },
    transfers(vertices, faces, description),
  );
}

/** Features again at another angle (the page's slider). */
function detect({ job, vertices, faces, featureAngle, featureEdges }) {
  const options = { featureAngle, ...(featureEdges ? { featureEdges } : {}) };
  const features = api.inspect(vertices, faces, options).features;
  post({ type: 'features', job, features });
}

/** The package's own count of components, χ and genus (after welding) and the box diagonal, when it gave them. */
function topologyOf(info) {
  if (!info) return {};
  const figures = { components: info.components, euler: info.eulerCharacteristic, genus: info.genus, diagonal: info.diagonal };
  return Object.fromEntries(Object.entries(figures).filter(([, v]) => Number.isFinite(v)));
}

function run({ job, vertices, faces, lambda, maxVertices, density = {}, fillHoles, verify }) {
  const started = performance.now();
  let lastProgress = 0;
  const onProgress = ({ phase, vertices: count, inserted }) => {
    const now = performance.now();
    if (now - lastProgress >= PROGRESS_MS) {
      lastProgress = now;
      post({ type: 'progress', job, phase, vertices: count, inserted });
    }
    return true;
  };
  // Float64 positions for the OBJ (no precision lost on the way out), Float32 for the views.
  const options = {
    ...density, maxVertices, onProgress, float64: true, ...(fillHoles ? { fillHoles: true } : {}), ...(verify ? { verify: true } : {}),
  };
  const out = api.remesh(vertices, faces, lambda, options);
  const seconds = (performance.now() - started) / 1000;
  const outFaces = { indices: Uint32Array.from(out.faces), sizes: new Uint32Array(out.faces.length / 3).fill(3) };
  const outVertices = Float32Array.from(out.vertices);
  const description = describeMesh(outVertices, outFaces);
  const obj = api.toObj({ vertices: out.vertices, faces: out.faces });
  // The float64 positions go back too, so that a download in another format loses nothing.
  const vertices64 = Float64Array.from(out.vertices);
  post(
    {
      type: 'result', job, vertices: outVertices, faces: outFaces, report: out.report, description, obj, vertices64, seconds,
      verification: out.verification,
    },
    [...transfers(outVertices, outFaces, description), vertices64.buffer],
  );
}

function write({ job, vertices, faces, format }) {
  if (typeof api.writeMesh !== 'function') {
    throw Object.assign(new Error('this build of the package cannot write other formats'), { code: 'Unavailable' });
  }
  const bytes = api.writeMesh({ vertices, faces }, format);
  post({ type: 'written', job, bytes, format }, [bytes.buffer]);
}

function transfers(vertices, faces, description) {
  return [vertices.buffer, faces.indices.buffer, faces.sizes.buffer, description.minAngles.buffer];
}

function messageOf(error) {
  if (error instanceof Error) return error.message;
  return String(error);
}

function post(message, transfer = []) {
  self.postMessage(message, transfer);
}
