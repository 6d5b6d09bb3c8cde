// Checks of the public JavaScript API, run three ways over the same code:
//   - in headless Chromium by wasm-bindgen-test (tests/wasm_api_js.rs), over js/api.js and the
//     Rust exports,
//   - in Node, by a script importing the packed and installed package (node_smoke.mjs),
//   - in headless Chromium again, by a vite-built page importing the installed package (page.js).
// This file imports nothing (wasm-bindgen copies it alone into its test bundle).
//
// run(api, fixtures) -> { ok, checks, failures: [string] }
//   api:      the module's exports (parseObj, toObj, parseMesh, writeMesh, inspect, remesh,
//             version, DEFAULT_LAMBDA)
//   fixtures: { suzanne: text of tests/data/suzanne.obj }

// A unit cube as six outward quads.
const CUBE_VERTICES = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1];
const CUBE_QUADS = [
    [0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [2, 3, 7, 6], [1, 2, 6, 5], [0, 4, 7, 3],
];
const CUBE_TRIANGLES = CUBE_QUADS.flatMap(([a, b, c, d]) => [a, b, c, a, c, d]);

// A tetrahedron, outward.
const TET_VERTICES = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1];
const TET = [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3];

// The 6-vertex real projective plane: closed, every edge twice, but not orientable.
const RP2_VERTICES = [
    0.1, 0.2, 0.3, 1.7, 0.1, 0.4, 0.9, 1.6, 0.2, 0.3, 0.8, 1.9, 1.4, 1.3, 1.1, 0.2, 1.5, 0.7,
];
const RP2 = [
    [1, 2, 3], [1, 3, 4], [1, 4, 5], [1, 5, 6], [1, 6, 2],
    [2, 3, 5], [3, 4, 6], [4, 5, 2], [5, 6, 3], [6, 2, 4],
].flatMap((t) => t.map((v) => v - 1));

// Two tetrahedra sharing only vertex 0: every edge is manifold, vertex 0 is not.
const BOWTIE_VERTICES = [...TET_VERTICES, -1, 0, 0, 0, -1, 0, 0, 0, -1];
const BOWTIE = [...TET, 0, 4, 5, 0, 6, 4, 0, 5, 6, 4, 6, 5];

// A UV sphere of radius 1: `rings` latitude bands, `segments` longitude steps; outward.
function uvSphere(rings, segments) {
    const vertices = [0, 0, 1];
    for (let r = 1; r < rings; r++) {
        const theta = (Math.PI * r) / rings;
        for (let s = 0; s < segments; s++) {
            const phi = (2 * Math.PI * s) / segments;
            vertices.push(Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta));
        }
    }
    vertices.push(0, 0, -1);
    const south = vertices.length / 3 - 1;
    const at = (r, s) => 1 + (r - 1) * segments + (s % segments);
    const faces = [];
    for (let s = 0; s < segments; s++) {
        faces.push(0, at(1, s), at(1, s + 1));
        for (let r = 1; r < rings - 1; r++) {
            faces.push(at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s), at(r + 1, s + 1), at(r, s + 1));
        }
        faces.push(south, at(rings - 1, s + 1), at(rings - 1, s));
    }
    return { vertices, faces };
}

// Each input error, as { code, vertices, faces } for inspect (problems) and remesh (thrown).
const BAD_INPUTS = [
    { code: 'Empty', vertices: [], faces: [] },
    { code: 'FaceLayout', vertices: TET_VERTICES, faces: { indices: TET, sizes: [3, 3, 3, 4] } },
    {
        code: 'NonFiniteCoordinate',
        vertices: [...TET_VERTICES.slice(0, 11), Number.NaN],
        faces: TET,
    },
    { code: 'IndexOutOfRange', vertices: TET_VERTICES, faces: [...TET.slice(0, 11), 9] },
    { code: 'TooFewVertices', vertices: TET_VERTICES, faces: [...TET, 0, 1, 1] },
    {
        code: 'ZeroAreaFace',
        // Vertex 3 on the segment 0-1: faces (0,1,3) has zero area.
        vertices: [0, 0, 0, 2, 0, 0, 0, 1, 0, 1, 0, 0],
        faces: TET,
    },
    { code: 'NonManifoldEdge', vertices: [...TET_VERTICES, 1, 1, 1], faces: [...TET, 0, 1, 4] },
    { code: 'NonManifoldVertex', vertices: BOWTIE_VERTICES, faces: BOWTIE },
    { code: 'BoundaryEdges', vertices: CUBE_VERTICES, faces: CUBE_QUADS.slice(1) },
    { code: 'NonOrientable', vertices: RP2_VERTICES, faces: RP2 },
];

// The directed edges of a triangle list, each `a,b`, counted.
function directedEdges(faces) {
    const edges = new Map();
    for (let t = 0; t < faces.length; t += 3) {
        for (let i = 0; i < 3; i++) {
            const key = `${faces[t + i]},${faces[t + ((i + 1) % 3)]}`;
            edges.set(key, (edges.get(key) ?? 0) + 1);
        }
    }
    return edges;
}

// A closed, consistently oriented triangle mesh: every directed edge once, its reverse once.
function closedOriented(faces) {
    const edges = directedEdges(faces);
    for (const [key, count] of edges) {
        const [a, b] = key.split(',');
        if (a === b) return `degenerate edge ${key}`;
        if (count !== 1) return `edge ${key} used ${count} times in one direction`;
        if (!edges.has(`${b},${a}`)) return `edge ${key} has no opposite (boundary)`;
    }
    return null;
}

// The largest circumradius (abc / 4·area) of a triangle list.
function maxCircumradius(vertices, faces) {
    const p = (i) => [vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]];
    const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    const len = (a) => Math.hypot(a[0], a[1], a[2]);
    let worst = 0;
    for (let t = 0; t < faces.length; t += 3) {
        const [a, b, c] = [p(faces[t]), p(faces[t + 1]), p(faces[t + 2])];
        const [u, v] = [sub(b, a), sub(c, a)];
        const cross = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        const area = len(cross) / 2;
        worst = Math.max(worst, (len(u) * len(v) * len(sub(c, b))) / (4 * area));
    }
    return worst;
}

function euler(vertexCount, faces) {
    return vertexCount - directedEdges(faces).size / 2 + faces.length / 3;
}

function sameNumbers(a, b) {
    if (a.length !== b.length) return false;
    for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
    return true;
}

function thrownBy(fn) {
    try {
        fn();
    } catch (e) {
        return e;
    }
    return null;
}

function expectError(fn, code) {
    const e = thrownBy(fn);
    if (e === null) throw new Error(`expected an error with code ${code}, nothing was thrown`);
    if (!(e instanceof Error)) throw new Error(`thrown value is not an Error: ${String(e)}`);
    if (e.code !== code) throw new Error(`expected code ${code}, got ${e.code}: ${e.message}`);
    if (typeof e.message !== 'string' || e.message.length < 10) {
        throw new Error(`message too short: ${JSON.stringify(e.message)}`);
    }
    return e;
}

function assert(condition, what) {
    if (!condition) throw new Error(what);
}

export function run(api, fixtures) {
    const failures = [];
    let checks = 0;
    const check = (name, fn) => {
        checks += 1;
        try {
            fn();
        } catch (e) {
            failures.push(`${name}: ${e && e.message}`);
        }
    };

    check('version is a semver string', () => assert(/^\d+\.\d+\.\d+/.test(api.version()), api.version()));
    check('DEFAULT_LAMBDA is the paper\'s 0.02', () => assert(api.DEFAULT_LAMBDA === 0.02, 'not 0.02'));

    // Every input shape gives the same inspection.
    const shapes = {
        'number[] + polygon arrays': [CUBE_VERTICES, CUBE_QUADS],
        'Float32Array + { indices, sizes }': [
            new Float32Array(CUBE_VERTICES),
            { indices: new Uint32Array(CUBE_QUADS.flat()), sizes: new Uint32Array([4, 4, 4, 4, 4, 4]) },
        ],
        'Float64Array + { indices, sizes: number[] }': [
            new Float64Array(CUBE_VERTICES),
            { indices: CUBE_QUADS.flat(), sizes: [4, 4, 4, 4, 4, 4] },
        ],
    };
    for (const [shape, [vertices, faces]] of Object.entries(shapes)) {
        check(`inspect, ${shape}: the cube of quads`, () => {
            const info = api.inspect(vertices, faces);
            assert(info.remeshable === true, `not remeshable: ${JSON.stringify(info.problems)}`);
            assert(info.vertices === 8 && info.polygons === 6 && info.triangles === 12,
                `counts ${info.vertices}/${info.polygons}/${info.triangles}`);
            assert(info.eulerCharacteristic === 2 && info.genus === 0 && info.components === 1,
                `chi ${info.eulerCharacteristic} genus ${info.genus}`);
            assert(info.polygonSizes[4] === 6, `polygonSizes ${JSON.stringify(info.polygonSizes)}`);
            assert(Array.isArray(info.problems) && info.problems.length === 0, 'problems');
            assert(Math.abs(info.diagonal - Math.sqrt(3)) < 1e-12, `diagonal ${info.diagonal}`);
        });
    }
    const triangleShapes = {
        'flat Uint32Array triangles': new Uint32Array(CUBE_TRIANGLES),
        'flat number[] triangles': CUBE_TRIANGLES,
        'triangle arrays': CUBE_QUADS.flatMap(([a, b, c, d]) => [[a, b, c], [a, c, d]]),
        '{ indices } without sizes': { indices: CUBE_TRIANGLES },
    };
    for (const [shape, faces] of Object.entries(triangleShapes)) {
        check(`inspect, ${shape}: the triangulated cube`, () => {
            const info = api.inspect(new Float64Array(CUBE_VERTICES), faces);
            assert(info.remeshable && info.polygons === 12 && info.triangles === 12,
                `${info.polygons} polygons, remeshable ${info.remeshable}`);
            assert(info.polygonSizes[3] === 12, 'sizes');
        });
    }

    // Each input problem is found by inspect (which never throws for a bad mesh).
    for (const bad of BAD_INPUTS) {
        check(`inspect finds ${bad.code}`, () => {
            const info = api.inspect(bad.vertices, bad.faces);
            assert(info.remeshable === false, 'remeshable');
            const codes = info.problems.map((p) => p.code);
            assert(codes.includes(bad.code), `problems ${codes.join(', ')}`);
        });
    }

    // Shapes the wrapper refuses, with their codes.
    const refused = [
        ['vertices as a string', 'InvalidVertices', () => api.inspect('1 2 3', TET)],
        ['a vertex that is not a number', 'InvalidVertices', () => api.inspect([0, 0, '0', ...TET_VERTICES.slice(3)], TET)],
        ['7 coordinates', 'VertexLayout', () => api.inspect([...TET_VERTICES, 5], TET)],
        ['faces as a number', 'InvalidFaces', () => api.inspect(TET_VERTICES, 3)],
        ['a negative index', 'InvalidFaces', () => api.inspect(TET_VERTICES, [...TET.slice(0, 11), -1])],
        ['a fractional index', 'InvalidFaces', () => api.inspect(TET_VERTICES, [...TET.slice(0, 11), 1.5])],
        ['flat triangles of 11 indices', 'InvalidFaces', () => api.inspect(TET_VERTICES, TET.slice(0, 11))],
        ['a polygon that is not an array', 'InvalidFaces', () => api.inspect(TET_VERTICES, [[0, 1, 2], 7])],
        ['an unknown option', 'InvalidOptions', () => api.inspect(TET_VERTICES, TET, { wled: false })],
        ['parseObj of a number', 'InvalidInput', () => api.parseObj(42)],
        ['toObj of nothing', 'InvalidInput', () => api.toObj(undefined)],
        // Sizes past the indices (their sum overflows a 32-bit usize): refused, never a panic.
        ['toObj with sizes past the indices', 'FaceLayout',
            () => api.toObj({ vertices: TET_VERTICES, faces: { indices: TET, sizes: [3, 4294967295, 4294967295] } })],
        ['writeMesh with sizes short of the indices', 'FaceLayout',
            () => api.writeMesh({ vertices: TET_VERTICES, faces: { indices: TET, sizes: [3, 3] } }, 'off')],
    ];
    for (const [what, code, fn] of refused) check(`refuses ${what} (${code})`, () => expectError(fn, code));

    // OBJ reading and writing.
    const obj = fixtures.suzanne;
    check('parseObj(string) keeps polygons and lines (suzanne)', () => {
        const mesh = api.parseObj(obj);
        assert(mesh.vertices instanceof Float64Array && mesh.vertices.length === 507 * 3,
            `vertices ${mesh.vertices.length}`);
        assert(mesh.faces.indices instanceof Uint32Array && mesh.faces.sizes.length === 500, 'faces');
        const quads = mesh.faces.sizes.filter((s) => s === 4).length;
        assert(quads === 468, `${quads} quads`);
        assert(mesh.faceLines.length === 500 && mesh.faceLines.every((l, i, a) => i === 0 || l > a[i - 1]),
            'face lines increasing');
    });
    check('parseObj(Uint8Array) and (ArrayBuffer) equal parseObj(string)', () => {
        const a = api.parseObj(obj);
        const bytes = new TextEncoder().encode(obj);
        for (const b of [api.parseObj(bytes), api.parseObj(bytes.buffer)]) {
            assert(sameNumbers(a.vertices, b.vertices) && sameNumbers(a.faces.indices, b.faces.indices), 'differ');
        }
    });
    check('parseObj error: code ObjSyntax, the line, and a message naming it', () => {
        const e = expectError(() => api.parseObj('v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n'), 'ObjSyntax');
        assert(e.line === 3, `line ${e.line}`);
        assert(e.message.includes('3'), e.message);
    });
    check('toObj -> parseObj round trip is exact (suzanne)', () => {
        const a = api.parseObj(obj);
        const b = api.parseObj(api.toObj(a));
        assert(sameNumbers(a.vertices, b.vertices), 'vertices differ');
        assert(sameNumbers(a.faces.indices, b.faces.indices) && sameNumbers(a.faces.sizes, b.faces.sizes),
            'faces differ');
    });
    check('inspect(suzanne) with faceLines: open, non-manifold, 3 components', () => {
        const mesh = api.parseObj(obj);
        const info = api.inspect(mesh.vertices, mesh.faces, { faceLines: mesh.faceLines, weld: false });
        const codes = info.problems.map((p) => p.code);
        assert(!info.remeshable && codes.includes('BoundaryEdges') && codes.includes('NonManifoldEdge'),
            codes.join(','));
        assert(info.components === 3 && info.boundaryLoops === 4, `${info.components} ${info.boundaryLoops}`);
        assert(info.problems.some((p) => /line \d+/.test(p.message)), 'no message names a line');
    });

    remeshChecks(api, check);
    formatChecks(api, check);
    featureChecks(api, check);
    return { ok: failures.length === 0, checks, failures };
}

// inspect's features: sharp edges by angle, boundary loops, user edges, OBJ l lines, errors.
function featureChecks(api, check) {
    const sum = (a) => a.reduce((x, y) => x + y, 0);
    check('inspect features: the cube has 12 sharp edges, 12 polylines, 8 corners', () => {
        const f = api.inspect(CUBE_VERTICES, CUBE_QUADS).features;
        assert(f.featureAngle === 60 && f.sharpEdges === 12 && f.featureEdges === 12, JSON.stringify(f));
        assert(f.polylines === 12 && f.corners === 8 && f.boundaryLoops === 0, JSON.stringify(f));
        assert(f.edges instanceof Uint32Array && f.edges.length === 24, 'edges: 12 pairs');
        assert(f.edgeKinds instanceof Uint8Array && f.edgeKinds.every((k) => k === 1), 'all sharp');
        assert(sum([...f.polylineSizes]) === f.polylineVertices.length && f.polylineSizes.length === 12, 'polylines');
        assert(f.cornerVertices.length === 8 && f.polylineClosed.every((c) => c === 0), 'corners');
    });
    check('inspect features: protecting balls at the corners and along the edges', () => {
        const f = api.inspect(CUBE_VERTICES, CUBE_QUADS).features;
        assert(f.protectingBalls >= 20 && f.protectionProblem === null, JSON.stringify(f.protectingBalls));
        assert(f.ballCentres instanceof Float64Array && f.ballCentres.length === 3 * f.protectingBalls, 'centres');
        assert(f.ballRadii instanceof Float64Array && f.ballRadii.length === f.protectingBalls, 'radii');
        assert(f.ballRadii.every((r) => r > 0), 'positive radii');
    });
    check('inspect features: featureAngle above 90° finds none on the cube', () => {
        const f = api.inspect(CUBE_VERTICES, CUBE_QUADS, { featureAngle: 90.001 }).features;
        assert(f.sharpEdges === 0 && f.polylines === 0, JSON.stringify(f));
        assert(api.inspect(CUBE_VERTICES, CUBE_QUADS, { featureAngle: 90 }).features.sharpEdges === 12, 'tie at 90');
    });
    check('inspect features: an open box has its rim as a boundary loop', () => {
        const f = api.inspect(CUBE_VERTICES, CUBE_QUADS.slice(1)).features;
        assert(f.boundaryLoops === 1 && f.boundaryEdges === 4 && f.sharpEdges === 8, JSON.stringify(f));
        assert(f.edgeKinds.filter((k) => k === 2).length === 4, 'four boundary edges');
    });
    check('inspect features: featureEdges as pairs or flat, checked against the surface', () => {
        const [a, , c] = CUBE_QUADS[0];
        const pairs = api.inspect(CUBE_VERTICES, CUBE_TRIANGLES, { featureEdges: [[a, c]] }).features;
        const flat = api.inspect(CUBE_VERTICES, CUBE_TRIANGLES, { featureEdges: new Uint32Array([c, a]) }).features;
        assert(pairs.userEdges === 1 && pairs.featureEdges === 13 && flat.featureEdges === 13, JSON.stringify(pairs));
        const off = api.inspect(CUBE_VERTICES, CUBE_QUADS, { featureEdges: [0, 6], featureEdgeLines: [9] }).features;
        assert(off.userEdges === 0 && off.problems[0].code === 'FeatureEdgeNotOnSurface', JSON.stringify(off.problems));
        assert(/line 9/.test(off.problems[0].message), off.problems[0].message);
    });
    check('parseObj and parseMesh keep l lines as featureEdges with their lines', () => {
        const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 2 3\n';
        for (const parsed of [api.parseObj(text), api.parseMesh(text)]) {
            assert(sameNumbers(parsed.featureEdges, [0, 1, 1, 2]), String(parsed.featureEdges));
            assert(sameNumbers(parsed.featureEdgeLines, [5, 5]), String(parsed.featureEdgeLines));
        }
    });
    // remesh with user feature edges: the diagonal of the cube's bottom face is flat (no
    // dihedral angle): kept as a chain of output edges when given, verified with it.
    const [a, , c] = CUBE_QUADS[0];
    const diagonalKept = (out) => {
        const p = out.vertices;
        const on = [];
        for (let v = 0; v < p.length / 3; v++) {
            const [x, y, z] = [p[3 * v], p[3 * v + 1], p[3 * v + 2]];
            if (Math.abs(z) <= 1e-9 && Math.abs(x - y) <= 1e-9) on.push([x, v]);
        }
        on.sort((u, w) => u[0] - w[0]);
        const edges = new Set();
        for (let t = 0; t < out.faces.length; t += 3) {
            for (let k = 0; k < 3; k++) {
                const [u, w] = [out.faces[t + k], out.faces[t + (k + 1) % 3]];
                edges.add(`${Math.min(u, w)} ${Math.max(u, w)}`);
            }
        }
        return on.length >= 2 && Math.abs(on[0][0]) <= 1e-9 && Math.abs(on[on.length - 1][0] - 1) <= 1e-9
            && on.slice(1).every(([, w], i) => edges.has(`${Math.min(on[i][1], w)} ${Math.max(on[i][1], w)}`));
    };
    for (const [shape, featureEdges] of [['[a, b] pairs', [[a, c]]], ['flat Uint32Array', new Uint32Array([c, a])]]) {
        check(`remesh features 'auto' with featureEdges as ${shape}: a flat diagonal kept, verified`, () => {
            const out = api.remesh(CUBE_VERTICES, CUBE_TRIANGLES, 0.2,
                { features: 'auto', featureEdges, float64: true, verify: true });
            assert(out.verification.ok, out.verification.message);
            const f = out.report.features;
            assert(out.report.converged && f.userEdges === 1 && f.featureEdges === 13 && f.corners === 8, JSON.stringify(f));
            assert(diagonalKept(out), 'the diagonal is no chain of output edges');
        });
    }
    check('remesh without featureEdges: the same cube has no user edge', () => {
        const out = api.remesh(CUBE_VERTICES, CUBE_TRIANGLES, 0.2, { features: 'auto', verify: true });
        assert(out.verification.ok, out.verification.message);
        assert(out.report.features.userEdges === 0 && out.report.features.featureEdges === 12, JSON.stringify(out.report.features));
    });
    check('remesh names a featureEdges pair off the surface by its line (FeatureEdgeNotOnSurface)', () => {
        const e = expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2,
            { features: 'auto', featureEdges: [0, 6], featureEdgeLines: [9] }), 'FeatureEdgeNotOnSurface');
        assert(/feature edge 1 \(line 9\)/.test(e.message), e.message);
    });
    for (const [what, code, fn] of [
        ['featureEdges without features', 'InvalidFeatureEdges', () => api.remesh(CUBE_VERTICES, CUBE_TRIANGLES, 0.2, { featureEdges: [[a, c]] })],
        ['remesh featureEdges of odd length', 'InvalidFeatureEdges', () => api.remesh(CUBE_VERTICES, CUBE_TRIANGLES, 0.2, { features: 'auto', featureEdges: [a, c, a] })],
        ['a featureEdges pair beyond the vertices', 'FeatureEdgeIndex', () => api.remesh(CUBE_VERTICES, CUBE_TRIANGLES, 0.2, { features: 'auto', featureEdges: [[a, 8]] })],
        ['a featureEdges pair of one vertex', 'FeatureEdgeCollapsed', () => api.remesh(CUBE_VERTICES, CUBE_TRIANGLES, 0.2, { features: 'auto', featureEdges: [[a, a]] })],
    ]) check(`refuses ${what} (${code})`, () => expectError(fn, code));
    for (const [what, code, fn] of [
        ['featureAngle 200', 'InvalidFeatureAngle', () => api.inspect(TET_VERTICES, TET, { featureAngle: 200 })],
        ['featureAngle "60"', 'InvalidFeatureAngle', () => api.inspect(TET_VERTICES, TET, { featureAngle: '60' })],
        ['featureEdges of odd length', 'InvalidFeatureEdges', () => api.inspect(TET_VERTICES, TET, { featureEdges: [0, 1, 2] })],
        ['a featureEdges triple', 'InvalidFeatureEdges', () => api.inspect(TET_VERTICES, TET, { featureEdges: [[0, 1, 2]] })],
    ]) check(`refuses ${what} (${code})`, () => expectError(fn, code));
}

// parseMesh / writeMesh: every output format round-trips the cube, the format is told by the
// content (and by `format`), and read errors carry their code and place.
function formatChecks(api, check) {
    const cube = { vertices: new Float64Array(CUBE_VERTICES.map((c) => c / 3)), faces: CUBE_QUADS };
    for (const format of ['obj', 'stl', 'ply', 'off']) {
        check(`writeMesh(${format}) -> parseMesh round trip`, () => {
            const bytes = api.writeMesh(cube, format);
            assert(bytes instanceof Uint8Array && bytes.length > 0, 'bytes');
            const back = api.parseMesh(bytes);
            assert(back.format === format, `read as ${back.format}`);
            assert(Array.isArray(back.notes) && back.notes.length > 0, 'notes');
            const info = api.inspect(back.vertices, back.faces);
            assert(info.remeshable && info.surfaceVertices === 8 && info.genus === 0,
                `${info.surfaceVertices} vertices, genus ${info.genus}`);
            if (format === 'stl') {
                const f32 = Float32Array.from(cube.vertices);
                assert(back.vertices.every((c) => f32.includes(c)), 'STL keeps float32 corners');
                assert(back.faces.sizes.length === 12, 'STL holds triangles');
            } else {
                assert(sameNumbers(back.vertices, cube.vertices), `${format} positions not exact`);
                assert(sameNumbers(back.faces.indices, CUBE_QUADS.flat()), `${format} polygons differ`);
            }
        });
    }
    check('parseMesh reads OFF text, with format and name options', () => {
        const off = 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n';
        const mesh = api.parseMesh(off, { name: 'tet.txt' });
        assert(mesh.format === 'off' && mesh.faces.sizes.length === 4, mesh.format);
        assert(sameNumbers(mesh.faceLines, [7, 8, 9, 10]), `faceLines ${mesh.faceLines}`);
        expectError(() => api.parseMesh(off, { format: 'ply' }), 'PlyHeader');
        assert(api.parseMesh(off, { format: 'OFF' }).format === 'off', 'format is case-insensitive');
    });
    check('parseMesh errors: code, place and file', () => {
        const stl = api.writeMesh({ vertices: TET_VERTICES, faces: TET }, 'stl');
        const e = expectError(() => api.parseMesh(stl.subarray(0, 150), { name: 'tet.stl' }), 'StlTruncated');
        assert(e.byteOffset === 134 && e.format === 'stl' && e.file === 'tet.stl', `${e.byteOffset} ${e.format} ${e.file}`);
        assert(e.message.startsWith('tet.stl: STL: byte 134: '), e.message);
        const o = expectError(() => api.parseMesh('OFF\n3 1 0\n0 0 0\n1 0 0\n'), 'OffCountMismatch');
        assert(o.line === 4, `line ${o.line}`);
        const g = expectError(() => api.parseMesh(
            '{"asset":{"version":"2.0"},"buffers":[{"uri":"a.bin","byteLength":4}],"bufferViews":[{"buffer":0,"byteLength":4}],'
            + '"accessors":[{"bufferView":0,"componentType":5126,"count":1,"type":"VEC3"}],'
            + '"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]}'),
        'GltfExternalData');
        assert(g.object === 'buffers[0]', `object ${g.object}`);
        const u = expectError(() => api.parseMesh(new Uint8Array([0, 1, 2, 250])), 'UnknownFormat');
        assert(u.format === undefined, 'no format');
    });
    check('parseMesh and writeMesh refuse bad arguments', () => {
        expectError(() => api.parseMesh(42), 'InvalidInput');
        expectError(() => api.parseMesh('', { format: '3ds' }), 'InvalidOptions');
        expectError(() => api.parseMesh('', { fromat: 'obj' }), 'InvalidOptions');
        expectError(() => api.writeMesh(cube, 'gltf'), 'InvalidOptions');
    });
}

function checkOutput(out, what) {
    assert(out.vertices instanceof Float32Array || out.vertices instanceof Float64Array, `${what}: vertices type`);
    assert(out.faces instanceof Uint32Array && out.faces.length % 3 === 0 && out.faces.length > 0,
        `${what}: faces`);
    const n = out.vertices.length / 3;
    assert(Number.isInteger(n) && out.faces.every((v) => v < n), `${what}: index out of range`);
    assert(out.vertices.every(Number.isFinite), `${what}: non-finite vertex`);
    assert(out.report.outputVertices === n, `${what}: report.outputVertices ${out.report.outputVertices} != ${n}`);
    assert(out.report.outputTriangles === out.faces.length / 3, `${what}: report.outputTriangles`);
    const problem = closedOriented(out.faces);
    assert(problem === null, `${what}: ${problem}`);
}

/**
 * `api` whose `remesh` asks for `verify: true` on every call and throws unless the output
 * passed the invariant checker: every output these checks make is verified, converged or not.
 */
function verifying(api) {
    return {
        ...api,
        remesh(vertices, faces, lambda, options) {
            const out = api.remesh(vertices, faces, lambda, { ...options, verify: true });
            assert(out.verification?.ok === true, `verify: ${out.verification?.message}`);
            return out;
        },
    };
}

function remeshChecks(plainApi, check) {
    const api = verifying(plainApi);
    const shapes = {
        'number[] + quads': [CUBE_VERTICES, CUBE_QUADS],
        'Float32Array + flat triangles': [new Float32Array(CUBE_VERTICES), new Uint32Array(CUBE_TRIANGLES)],
        'Float64Array + { indices, sizes }': [
            new Float64Array(CUBE_VERTICES),
            { indices: new Uint32Array(CUBE_QUADS.flat()), sizes: new Uint32Array(6).fill(4) },
        ],
    };
    const counts = [];
    for (const [shape, [vertices, faces]] of Object.entries(shapes)) {
        check(`remesh, ${shape}: closed, oriented, genus 0 output`, () => {
            const out = api.remesh(vertices, faces, 0.2, { maxVertices: 5000 });
            checkOutput(out, shape);
            assert(out.vertices instanceof Float32Array, 'default output is Float32Array');
            assert(euler(out.vertices.length / 3, out.faces) === 2, 'Euler characteristic is not 2');
            const r = out.report;
            assert(typeof r.converged === 'boolean' && typeof r.stopReason === 'string', 'converged/stopReason');
            assert(r.inputVertices === 8 && r.topology.preserved === true, 'report.inputVertices/topology');
            assert(r.quality.minAngleDeg > 0 && r.quality.minAngleDeg <= 60, `minAngle ${r.quality.minAngleDeg}`);
            assert(typeof r.insertions === 'object' && typeof r.phaseSeconds === 'object', 'insertions/phaseSeconds');
            assert(r.timings && r.timings.total === r.phaseSeconds.total && r.timings.read === 0, 'timings');
            counts.push(out.report.outputVertices);
        });
    }
    check('remesh: the shapes of one mesh give one result', () => {
        assert(counts.length === 3 && counts.every((c) => c === counts[0]), `vertex counts ${counts}`);
    });
    check('remesh { float64: true } returns Float64Array vertices', () => {
        const out = api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { maxVertices: 5000, float64: true });
        assert(out.vertices instanceof Float64Array, 'not Float64Array');
        checkOutput(out, 'float64');
    });
    check('remesh onProgress: called with { phase, vertices, inserted }', () => {
        const calls = [];
        api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.05, { onProgress: (p) => { calls.push(p); } });
        assert(calls.length > 0, 'never called');
        for (const p of calls) {
            assert(['manifold', 'topology', 'geometry'].includes(p.phase), `phase ${p.phase}`);
            assert(Number.isInteger(p.vertices) && Number.isInteger(p.inserted), 'counts');
        }
        for (let i = 1; i < calls.length; i++) {
            assert(calls[i].vertices >= calls[i - 1].vertices - 0, 'vertex count went down');
        }
    });
    check('remesh onProgress returning false stops early: converged false', () => {
        let calls = 0;
        const full = api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.05);
        const out = api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.05, { onProgress: () => (calls++, false) });
        assert(calls === 1, `called ${calls} times after returning false`);
        assert(out.report.converged === false, 'converged after an early stop');
        assert(out.report.outputVertices < full.report.outputVertices, 'early stop did not stop early');
    });
    check('remesh onProgress that throws: the exception comes out of remesh', () => {
        const boom = new Error('boom');
        const e = thrownBy(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.05, { onProgress: () => { throw boom; } }));
        assert(e === boom, `got ${e}`);
    });
    check('remesh { phase: "manifold" } stops after MfldRecov', () => {
        const out = api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.05, { phase: 'manifold' });
        const full = api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.05);
        assert(out.report.outputVertices <= full.report.outputVertices, 'manifold phase has more vertices');
    });
    check('remesh of a UV sphere: closed, genus 0, the sphere\'s size', () => {
        const sphere = uvSphere(8, 16);
        assert(api.inspect(sphere.vertices, sphere.faces).remeshable, 'test sphere not remeshable');
        const out = api.remesh(sphere.vertices, sphere.faces, 0.05, { float64: true });
        checkOutput(out, 'sphere');
        assert(euler(out.vertices.length / 3, out.faces) === 2, 'Euler characteristic is not 2');
        for (let i = 0; i < out.vertices.length; i += 3) {
            const r = Math.hypot(out.vertices[i], out.vertices[i + 1], out.vertices[i + 2]);
            assert(r <= 1 + 1e-9 && r > 0.85, `vertex at radius ${r}`);
        }
    });
    check('remesh { maxVertices } bounds the output and reports no convergence', () => {
        const sphere = uvSphere(8, 16);
        const full = api.remesh(sphere.vertices, sphere.faces, 0.02);
        assert(full.report.outputVertices >= 40, `the full run has only ${full.report.outputVertices} vertices`);
        const cap = Math.floor(full.report.outputVertices / 2);
        const out = api.remesh(sphere.vertices, sphere.faces, 0.02, { maxVertices: cap });
        assert(out.report.samples <= cap && out.report.outputVertices <= cap,
            `${out.report.samples} samples under a cap of ${cap}`);
        assert(out.report.converged === false, `converged under a cap of ${cap}`);
    });
    check('remesh { maxRadius }: more vertices, and no triangle circumradius above the cap', () => {
        const sphere = uvSphere(8, 16);
        const graded = api.remesh(sphere.vertices, sphere.faces, 0.05);
        const cap = 0.15;
        const out = api.remesh(sphere.vertices, sphere.faces, 0.05, { maxRadius: cap, float64: true });
        checkOutput(out, 'maxRadius');
        assert(out.report.outputVertices > graded.report.outputVertices,
            `${out.report.outputVertices} vertices with the cap, ${graded.report.outputVertices} without`);
        if (out.report.converged) {
            const worst = maxCircumradius(out.vertices, out.faces);
            assert(worst <= cap * (1 + 1e-6), `circumradius ${worst} above the cap ${cap}`);
        }
    });
    check('remesh { weld }: a cube with split corners is welded by default, open without welding', () => {
        // Each quad with four vertices of its own, as exporters write texture seams.
        const vertices = CUBE_QUADS.flatMap((q) => q.flatMap((v) => CUBE_VERTICES.slice(3 * v, 3 * v + 3)));
        const faces = CUBE_QUADS.map((_, f) => [4 * f, 4 * f + 1, 4 * f + 2, 4 * f + 3]);
        const out = api.remesh(vertices, faces, 0.2);
        assert(out.report.weldedVertices === 16, `welded ${out.report.weldedVertices}`);
        expectError(() => api.remesh(vertices, faces, 0.2, { weld: false }), 'BoundaryEdges');
    });
    check('remesh sizeFloor is passed on and range-checked', () => {
        expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { sizeFloor: 'x' }), 'InvalidSizeFloor');
        expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { sizeFloor: 0 }), 'InvalidSizeFloor');
        checkOutput(api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { sizeFloor: 0.01 }), 'sizeFloor');
    });
    check('remesh resolutionFloor is passed on and range-checked', () => {
        expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { resolutionFloor: 'x' }), 'InvalidResolutionFloor');
        expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { resolutionFloor: -1 }), 'InvalidResolutionFloor');
        checkOutput(api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { resolutionFloor: 1 }), 'resolutionFloor');
    });
    check('fillHoles: inspect counts the hole of an open cube; remesh closes it and reports it', () => {
        const open = CUBE_QUADS.slice(1);
        const info = api.inspect(CUBE_VERTICES, open);
        assert(info.holes === 1 && info.fillHolesWouldClose === true, `holes ${info.holes} ${info.fillHolesWouldClose}`);
        const closed = api.inspect(CUBE_VERTICES, CUBE_QUADS);
        assert(closed.holes === 0 && closed.fillHolesWouldClose === false, 'closed cube: no holes');
        assert(info.remeshableWithFeatures === true && closed.remeshableWithFeatures === false,
            `remeshableWithFeatures ${info.remeshableWithFeatures} ${closed.remeshableWithFeatures}`);
        const out = api.remesh(CUBE_VERTICES, open, 0.2, { fillHoles: true });
        checkOutput(out, 'fillHoles');
        assert(euler(out.vertices.length / 3, out.faces) === 2, 'Euler characteristic is not 2');
        const holes = out.report.holesFilled;
        assert(holes.length === 1 && holes[0].boundaryEdges === 4, `holesFilled ${JSON.stringify(holes)}`);
        assert(Math.abs(holes[0].area - 1) < 1e-9 && holes[0].position.length === 3, 'patch area 1 at the top');
        const plain = api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2);
        assert(plain.report.holesFilled.length === 0, 'no holes filled without holes');
        expectError(() => api.remesh(CUBE_VERTICES, open, 0.2), 'BoundaryEdges');
        expectError(() => api.remesh(CUBE_VERTICES, open, 0.2, { fillHoles: true, maxHoleEdges: 3 }), 'HoleTooLarge');
        expectError(() => api.remesh(CUBE_VERTICES, open, 0.2, { fillHoles: true, maxHoleEdges: 2 }), 'InvalidMaxHoleEdges');
        expectError(() => api.remesh(CUBE_VERTICES, open, 0.2, { fillHoles: true, maxHoleEdges: 'x' }), 'InvalidMaxHoleEdges');
    });
    check('remesh maxDistance / maxDistanceRelative: passed on, range-checked, bound met on the output', () => {
        expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { maxDistance: 'x' }), 'InvalidMaxDistance');
        expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { maxDistanceRelative: -1 }), 'InvalidMaxDistance');
        const sphere = uvSphere(8, 16);
        const coarse = api.remesh(sphere.vertices, sphere.faces, 0.1);
        const out = api.remesh(sphere.vertices, sphere.faces, 0.1, { maxDistanceRelative: 0.002 });
        checkOutput(out, 'maxDistanceRelative');
        const d = out.report.density;
        assert(d.control === 'maxDistance', `control ${d.control}`);
        assert(out.report.outputVertices > coarse.report.outputVertices,
            `${out.report.outputVertices} vertices with the bound, ${coarse.report.outputVertices} without`);
        if (out.report.converged) {
            assert(d.maxDeviation <= d.maxDistance * (1 + 1e-9), `deviation ${d.maxDeviation} above ${d.maxDistance}`);
        }
    });
    check('remesh targetVertices: passed on, range-checked, within 5 % on a sphere', () => {
        expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { targetVertices: 2.5 }), 'InvalidTargetVertices');
        expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, 0.2, { targetVertices: 3 }), 'InvalidTargetVertices');
        const sphere = uvSphere(8, 16);
        const out = api.remesh(sphere.vertices, sphere.faces, 0.02, { targetVertices: 1500 });
        checkOutput(out, 'targetVertices');
        const n = out.report.outputVertices;
        assert(out.report.density.control === 'targetVertices', `control ${out.report.density.control}`);
        assert(Math.abs(n / 1500 - 1) <= 0.05, `${n} vertices for a target of 1500 (runs ${out.report.density.targetRuns})`);
    });
    for (const bad of BAD_INPUTS) {
        check(`remesh throws ${bad.code}`, () => expectError(() => api.remesh(bad.vertices, bad.faces), bad.code));
    }
    const badParams = [
        ['InvalidLambda', -1, {}], ['InvalidLambda', 'fine', {}], ['InvalidLambda', Number.NaN, {}],
        ['InvalidMaxVertices', 0.02, { maxVertices: 1.5 }], ['InvalidMaxVertices', 0.02, { maxVertices: 0 }],
        ['InvalidMaxRadius', 0.02, { maxRadius: -1 }], ['InvalidOptions', 0.02, { phase: 'all' }],
        ['InvalidOptions', 0.02, { onProgress: 5 }], ['InvalidOptions', 0.02, { maxVerts: 5 }],
    ];
    for (const [code, lambda, options] of badParams) {
        check(`remesh(lambda ${String(lambda)}, ${JSON.stringify(options)}) throws ${code}`,
            () => expectError(() => api.remesh(CUBE_VERTICES, CUBE_QUADS, lambda, options), code));
    }
}
