// The friendly JavaScript API over the wasm exports (delaunay_remesh.js): input shapes are
// normalised here, options checked, output shaped for three.js, and errors given a `code`.
// Rust does the work; nothing here computes geometry.
//
// `createApi(core)` takes the wasm-bindgen exports (parseObj, writeObj, parseMesh, writeMesh,
// inspect, remesh, version, takePanicMessage) and returns the public functions. It imports nothing, so the
// wasm-bindgen tests (tests/wasm_api_js.rs) load this very file in headless Chromium and run
// it over the Rust exports.

/** Default refinement parameter λ (the paper's lambda; radius-edge bound 1 + 8λ). */
export const DEFAULT_LAMBDA = 0.02;

const PHASES = ['manifold', 'topology', 'geometry'];
const REMESH_OPTIONS = [
    'maxVertices', 'maxRadius', 'phase', 'weld', 'sizeFloor', 'resolutionFloor', 'onProgress',
    'float64', 'maxSeconds', 'fillHoles', 'maxHoleEdges', 'maxDistance', 'maxDistanceRelative', 'targetVertices',
    'verify', 'features', 'featureAngle', 'featureEdges', 'featureEdgeLines',
];
const INSPECT_OPTIONS = ['weld', 'faceLines', 'featureAngle', 'featureEdges', 'featureEdgeLines'];
const PARSE_MESH_OPTIONS = ['format', 'name'];
/** The formats parseMesh reads and writeMesh writes. */
export const INPUT_FORMATS = ['obj', 'stl', 'ply', 'off', 'gltf', 'glb'];
export const OUTPUT_FORMATS = ['obj', 'stl', 'ply', 'off'];

/**
 * The public API over `core`, the wasm-bindgen exports.
 * @returns {{ parseObj, toObj, inspect, remesh, version, DEFAULT_LAMBDA }}
 */
export function createApi(core) {
    const call = (fn) => callWasm(core, fn);
    return {
        DEFAULT_LAMBDA,
        parseObj: (input) => parseObj(core, call, input),
        toObj: (mesh) => toObj(core, call, mesh),
        parseMesh: (input, options) => parseMesh(core, call, input, options),
        writeMesh: (mesh, format) => writeMesh(core, call, mesh, format),
        inspect: (vertices, faces, options) => inspect(core, call, vertices, faces, options),
        remesh: (vertices, faces, lambda = DEFAULT_LAMBDA, options = undefined) =>
            remesh(core, call, vertices, faces, lambda, options),
        version: () => core.version(),
    };
}

/** An Error with a stable `code` (see index.d.ts for the list). */
function fail(code, message) {
    const error = new Error(message);
    error.code = code;
    return error;
}

function isArrayLike(value) {
    return ArrayBuffer.isView(value) || Array.isArray(value);
}

// Runs a wasm call; a trap (a panic, which is a bug) becomes an Error with code "Panic".
function callWasm(core, fn) {
    try {
        return fn();
    } catch (e) {
        if (e instanceof WebAssembly.RuntimeError) {
            let detail = null;
            try {
                detail = core.takePanicMessage();
            } catch {
                // The instance may be unusable after a trap; the console has the message.
            }
            const error = fail(
                'Panic',
                `delaunay-remesh hit an internal error (a bug; please report it with the input): ${
                    detail ?? e.message}`,
            );
            error.cause = e;
            throw error;
        }
        throw e;
    }
}

/**
 * Flat x, y, z positions as a Float64Array (what the wasm side takes).
 * Accepts Float64Array (passed through), Float32Array and number[].
 */
function normaliseVertices(vertices) {
    if (vertices instanceof Float64Array) return vertices;
    if (vertices instanceof Float32Array || Array.isArray(vertices)) {
        for (let i = 0; i < vertices.length; i++) {
            if (typeof vertices[i] !== 'number') {
                throw fail('InvalidVertices', `vertices[${i}] is ${typeof vertices[i]}, not a number`);
            }
        }
        return Float64Array.from(vertices);
    }
    throw fail(
        'InvalidVertices',
        'vertices must be a Float32Array, Float64Array or number[] of flat x, y, z coordinates',
    );
}

// Index arrays: Uint32Array passes through; other arrays are checked to hold integers >= 0.
function indexArray(values, what) {
    if (values instanceof Uint32Array) return values;
    if (!isArrayLike(values) || values instanceof Float32Array || values instanceof Float64Array) {
        throw fail('InvalidFaces', `${what} must be a Uint32Array or an array of integers`);
    }
    const out = new Uint32Array(values.length);
    for (let i = 0; i < values.length; i++) {
        const v = values[i];
        if (!Number.isInteger(v) || v < 0 || v > 0xffffffff) {
            throw fail('InvalidFaces', `${what}[${i}] is ${String(v)}, not an integer >= 0`);
        }
        out[i] = v;
    }
    return out;
}

/**
 * Faces as flat indices and per-face sizes. Accepts
 *  - a flat Uint32Array / number[] of triangles (3 indices each),
 *  - an array of index arrays (polygons of any size),
 *  - { indices, sizes } (flat polygons, as parseObj returns them).
 */
function normaliseFaces(faces) {
    if (faces && !isArrayLike(faces) && typeof faces === 'object' && 'indices' in faces) {
        const indices = indexArray(faces.indices, 'faces.indices');
        const sizes = faces.sizes === undefined
            ? new Uint32Array(indices.length / 3).fill(3)
            : indexArray(faces.sizes, 'faces.sizes');
        if (faces.sizes === undefined && indices.length % 3 !== 0) {
            throw fail('InvalidFaces', `faces.indices without sizes must be triangles: ${
                indices.length} indices is not a multiple of 3`);
        }
        return { indices, sizes };
    }
    if (!isArrayLike(faces)) {
        throw fail(
            'InvalidFaces',
            'faces must be a flat Uint32Array/number[] of triangles, an array of index arrays, or { indices, sizes }',
        );
    }
    if (faces.length > 0 && isArrayLike(faces[0])) {
        const sizes = new Uint32Array(faces.length);
        let total = 0;
        for (let f = 0; f < faces.length; f++) {
            if (!isArrayLike(faces[f])) {
                throw fail('InvalidFaces', `faces[${f}] is not an array of vertex indices`);
            }
            sizes[f] = faces[f].length;
            total += faces[f].length;
        }
        const indices = new Uint32Array(total);
        let at = 0;
        for (let f = 0; f < faces.length; f++) {
            indices.set(indexArray(faces[f], `faces[${f}]`), at);
            at += faces[f].length;
        }
        return { indices, sizes };
    }
    const indices = indexArray(faces, 'faces');
    if (indices.length % 3 !== 0) {
        throw fail('InvalidFaces', `a flat face array holds triangles: ${
            indices.length} indices is not a multiple of 3`);
    }
    return { indices, sizes: new Uint32Array(indices.length / 3).fill(3) };
}

function checkOptions(options, known, fn) {
    if (options === undefined || options === null) return {};
    if (typeof options !== 'object') throw fail('InvalidOptions', `${fn} options must be an object`);
    for (const key of Object.keys(options)) {
        if (!known.includes(key)) {
            throw fail('InvalidOptions', `unknown ${fn} option "${key}" (known: ${known.join(', ')})`);
        }
    }
    return options;
}

function faceLinesOf(options) {
    return options.faceLines === undefined ? undefined : indexArray(options.faceLines, 'faceLines');
}

// Feature edges as flat vertex pairs: a flat Uint32Array / number[] or an array of [a, b].
function featureEdgesOf(options) {
    const edges = options.featureEdges;
    if (edges === undefined || edges === null) return undefined;
    if (Array.isArray(edges) && edges.length > 0 && isArrayLike(edges[0])) {
        const flat = new Uint32Array(edges.length * 2);
        edges.forEach((pair, i) => {
            if (!isArrayLike(pair) || pair.length !== 2) {
                throw fail('InvalidFeatureEdges', `featureEdges[${i}] is not a pair of vertex indices`);
            }
            flat.set(indexArray(pair, `featureEdges[${i}]`), 2 * i);
        });
        return flat;
    }
    return indexArray(edges, 'featureEdges');
}

function featureAngleOf(options) {
    const angle = options.featureAngle;
    if (angle === undefined || angle === null) return undefined;
    if (typeof angle !== 'number') {
        throw fail('InvalidFeatureAngle', `featureAngle must be a number of degrees, got ${typeof angle}`);
    }
    return angle;
}

/**
 * Reads OBJ text (a string, or its bytes as Uint8Array/ArrayBuffer).
 * @returns {{ vertices: Float64Array, faces: { indices: Uint32Array, sizes: Uint32Array },
 *             faceLines: Uint32Array }}
 */
function parseObj(core, call, input) {
    let bytes;
    if (typeof input === 'string') bytes = new TextEncoder().encode(input);
    else if (input instanceof Uint8Array) bytes = input;
    else if (input instanceof ArrayBuffer) bytes = new Uint8Array(input);
    else throw fail('InvalidInput', 'parseObj takes OBJ text as a string, Uint8Array or ArrayBuffer');
    const parsed = call(() => core.parseObj(bytes));
    return {
        vertices: parsed.positions,
        faces: { indices: parsed.faceIndices, sizes: parsed.faceSizes },
        faceLines: parsed.faceLines,
        featureEdges: parsed.featureEdges,
        featureEdgeLines: parsed.featureEdgeLines,
    };
}

/**
 * Reads a mesh file of any format (OBJ, STL, PLY, OFF, glTF, GLB): told by the content, then
 * by the extension of `options.name`, unless `options.format` names it.
 * @returns {{ vertices: Float64Array, faces: { indices: Uint32Array, sizes: Uint32Array },
 *             faceLines: Uint32Array | undefined, format: string, notes: string[] }}
 */
function parseMesh(core, call, input, options) {
    const opts = checkOptions(options, PARSE_MESH_OPTIONS, 'parseMesh');
    let bytes;
    if (typeof input === 'string') bytes = new TextEncoder().encode(input);
    else if (input instanceof Uint8Array) bytes = input;
    else if (input instanceof ArrayBuffer) bytes = new Uint8Array(input);
    else if (ArrayBuffer.isView(input)) bytes = new Uint8Array(input.buffer, input.byteOffset, input.byteLength);
    else throw fail('InvalidInput', 'parseMesh takes the file as a Uint8Array, ArrayBuffer or string');
    if (opts.format !== undefined && !INPUT_FORMATS.includes(String(opts.format).toLowerCase())) {
        throw fail('InvalidOptions', `format must be one of ${INPUT_FORMATS.join(', ')}, got ${String(opts.format)}`);
    }
    if (opts.name !== undefined && typeof opts.name !== 'string') {
        throw fail('InvalidOptions', 'name must be a string (the file name)');
    }
    const parsed = call(() => core.parseMesh(bytes, opts.format, opts.name));
    return {
        vertices: parsed.positions,
        faces: { indices: parsed.faceIndices, sizes: parsed.faceSizes },
        faceLines: parsed.faceLines,
        format: parsed.format,
        notes: parsed.notes,
        featureEdges: parsed.featureEdges,
        featureEdgeLines: parsed.featureEdgeLines,
    };
}

/**
 * The bytes of a mesh (`{ vertices, faces }` in any input shape) as `format`: `'obj'`,
 * `'stl'` (binary), `'ply'` (binary) or `'off'`.
 * @returns {Uint8Array}
 */
function writeMesh(core, call, mesh, format) {
    if (!mesh || typeof mesh !== 'object') throw fail('InvalidInput', 'writeMesh takes { vertices, faces }');
    if (!OUTPUT_FORMATS.includes(String(format).toLowerCase())) {
        throw fail('InvalidOptions', `writeMesh format must be one of ${OUTPUT_FORMATS.join(', ')}, got ${String(format)}`);
    }
    const vertices = normaliseVertices(mesh.vertices);
    const { indices, sizes } = normaliseFaces(mesh.faces);
    return call(() => core.writeMesh(vertices, indices, sizes, String(format).toLowerCase()));
}

/**
 * OBJ text of a mesh: `{ vertices, faces }` in any input shape (the result of parseObj or
 * remesh included).
 */
function toObj(core, call, mesh) {
    if (!mesh || typeof mesh !== 'object') throw fail('InvalidInput', 'toObj takes { vertices, faces }');
    const vertices = normaliseVertices(mesh.vertices);
    const { indices, sizes } = normaliseFaces(mesh.faces);
    return call(() => core.writeObj(vertices, indices, sizes));
}

/**
 * What `remesh info` reports about a mesh, remeshable or not: counts, polygon sizes,
 * components, Euler characteristic and genus, bounding box, welding, every problem found,
 * and `features` (sharp edges from `featureAngle` degrees, boundary edges, `featureEdges`).
 * Never throws for a bad mesh (only for an input of the wrong shape or a bad feature angle).
 */
function inspect(core, call, vertices, faces, options) {
    const opts = checkOptions(options, INSPECT_OPTIONS, 'inspect');
    const positions = normaliseVertices(vertices);
    const { indices, sizes } = normaliseFaces(faces);
    const angle = featureAngleOf(opts);
    const edges = featureEdgesOf(opts);
    const edgeLines = opts.featureEdgeLines === undefined
        ? undefined : indexArray(opts.featureEdgeLines, 'featureEdgeLines');
    return call(() => core.inspect(
        positions, indices, sizes, faceLinesOf(opts), opts.weld ?? true, angle, edges, edgeLines,
    ));
}

function remeshParams(lambda, opts) {
    if (typeof lambda !== 'number') {
        throw fail('InvalidLambda', `lambda must be a number, got ${typeof lambda}`);
    }
    const params = { lambda };
    if (opts.maxVertices !== undefined) {
        if (!Number.isSafeInteger(opts.maxVertices) || opts.maxVertices < 0) {
            throw fail('InvalidMaxVertices', `maxVertices must be a positive integer, got ${opts.maxVertices}`);
        }
        params.maxVertices = opts.maxVertices;
    }
    if (opts.maxRadius !== undefined && opts.maxRadius !== null) {
        if (typeof opts.maxRadius !== 'number') {
            throw fail('InvalidMaxRadius', `maxRadius must be a number, got ${typeof opts.maxRadius}`);
        }
        params.maxRadius = opts.maxRadius;
    }
    if (opts.phase !== undefined) {
        if (!PHASES.includes(opts.phase)) {
            throw fail('InvalidOptions', `phase must be one of ${PHASES.join(', ')}, got ${String(opts.phase)}`);
        }
        params.stopAfter = opts.phase;
    }
    if (opts.sizeFloor !== undefined) {
        if (typeof opts.sizeFloor !== 'number') {
            throw fail('InvalidSizeFloor', `sizeFloor must be a number, got ${typeof opts.sizeFloor}`);
        }
        params.sizeFloor = opts.sizeFloor;
    }
    if (opts.resolutionFloor !== undefined) {
        if (typeof opts.resolutionFloor !== 'number') {
            throw fail('InvalidResolutionFloor',
                `resolutionFloor must be a number, got ${typeof opts.resolutionFloor}`);
        }
        params.resolutionFloor = opts.resolutionFloor;
    }
    if (opts.maxSeconds !== undefined && opts.maxSeconds !== null) {
        if (typeof opts.maxSeconds !== 'number') {
            throw fail('InvalidMaxSeconds', `maxSeconds must be a number, got ${typeof opts.maxSeconds}`);
        }
        params.maxSeconds = opts.maxSeconds;
    }
    for (const name of ['maxDistance', 'maxDistanceRelative']) {
        if (opts[name] !== undefined && opts[name] !== null) {
            if (typeof opts[name] !== 'number') {
                throw fail('InvalidMaxDistance', `${name} must be a number, got ${typeof opts[name]}`);
            }
            params[name] = opts[name];
        }
    }
    if (opts.targetVertices !== undefined && opts.targetVertices !== null) {
        if (!Number.isSafeInteger(opts.targetVertices) || opts.targetVertices < 0) {
            throw fail('InvalidTargetVertices',
                `targetVertices must be a positive integer, got ${opts.targetVertices}`);
        }
        params.targetVertices = opts.targetVertices;
    }
    if (opts.weld !== undefined) params.weld = Boolean(opts.weld);
    if (opts.fillHoles !== undefined) params.fillHoles = Boolean(opts.fillHoles);
    if (opts.maxHoleEdges !== undefined && opts.maxHoleEdges !== null) {
        if (!Number.isSafeInteger(opts.maxHoleEdges) || opts.maxHoleEdges < 0) {
            throw fail('InvalidMaxHoleEdges',
                `maxHoleEdges must be an integer in [3, 1000], got ${opts.maxHoleEdges}`);
        }
        params.maxHoleEdges = opts.maxHoleEdges;
    }
    if (opts.onProgress !== undefined && typeof opts.onProgress !== 'function') {
        throw fail('InvalidOptions', 'onProgress must be a function');
    }
    if (opts.verify) params.verify = true;
    if (opts.features !== undefined && opts.features !== null) {
        if (opts.features !== 'auto' && opts.features !== 'none') {
            throw fail('InvalidOptions', `features must be 'auto' or 'none', got ${String(opts.features)}`);
        }
        params.features = opts.features === 'auto';
    }
    const featureAngle = featureAngleOf(opts);
    if (featureAngle !== undefined) params.featureAngle = featureAngle;
    // User feature edges (with features: 'auto'; the Rust side checks that and each pair).
    const featureEdges = featureEdgesOf(opts);
    if (featureEdges !== undefined) params.featureEdges = featureEdges;
    if (opts.featureEdgeLines !== undefined && opts.featureEdgeLines !== null) {
        params.featureEdgeLines = indexArray(opts.featureEdgeLines, 'featureEdgeLines');
    }
    return params;
}

/**
 * Remeshes a closed polygonal surface by Delaunay refinement.
 * @returns {{ vertices: Float32Array | Float64Array, faces: Uint32Array, report: object }}
 */
function remesh(core, call, vertices, faces, lambda, options) {
    const opts = checkOptions(options, REMESH_OPTIONS, 'remesh');
    const params = remeshParams(lambda, opts);
    const positions = normaliseVertices(vertices);
    const { indices, sizes } = normaliseFaces(faces);
    const result = call(() => core.remesh(positions, indices, sizes, params, opts.onProgress ?? null));
    const out = {
        vertices: opts.float64 ? result.positions : new Float32Array(result.positions),
        faces: result.triangles,
        report: result.report,
    };
    if (result.verification) out.verification = result.verification;
    return out;
}
