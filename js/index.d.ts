// Type declarations of the `delaunay-remesh` package.
//
// Layouts: vertex positions are flat `x, y, z` triples; triangles are flat index triples
// (0-based); polygons are either an array of index arrays or flat `indices` with one entry of
// `sizes` per face. Output buffers drop straight into a three.js `BufferGeometry`
// (`position` attribute and index).

/**
 * Loads the WebAssembly module. In browsers and bundlers, `await init()` once before any other
 * call (it fetches the `.wasm` next to the module, or from `wasm` when given). In Node the
 * module is loaded at import and `init()` does nothing.
 */
export default function init(
    wasm?: RequestInfo | URL | Response | BufferSource | WebAssembly.Module,
): Promise<void>;

/** The default density parameter λ = 0.02 (the paper's setting). */
export const DEFAULT_LAMBDA: number;

/** The package version, e.g. `"0.1.0"`. */
export function version(): string;

/** Flat `x, y, z` vertex positions. */
export type Vertices = Float32Array | Float64Array | ArrayLike<number>;

/** Faces in one of the accepted shapes. */
export type Faces =
    /** Flat triangles: 3 vertex indices per triangle. */
    | Uint32Array
    | number[]
    /** Polygons of any size, each an array of vertex indices. */
    | ArrayLike<number>[]
    /** Flat polygons: the indices of all faces one after the other, and each face's size
     * (without `sizes`: triangles). */
    | FlatPolygons;

/** Polygons as flat buffers (what {@link parseObj} returns). */
export interface FlatPolygons {
    /** Vertex indices (0-based) of all faces, face after face. */
    indices: Uint32Array | ArrayLike<number>;
    /** Number of vertices of each face; they add up to `indices.length`. */
    sizes?: Uint32Array | ArrayLike<number>;
}

/** A mesh in any accepted shape, as {@link toObj} takes it. */
export interface MeshInput {
    vertices: Vertices;
    faces: Faces;
}

/** A mesh read from OBJ text. */
export interface ParsedObj {
    /** Flat `x, y, z` positions, in file order, exactly as written. */
    vertices: Float64Array;
    /** The faces, polygons kept. */
    faces: { indices: Uint32Array; sizes: Uint32Array };
    /** The 1-based line of each face in the file (pass it to `inspect` for messages naming lines). */
    faceLines: Uint32Array;
    /** The `l` lines (polylines) as flat vertex pairs, 0-based: pass them to `inspect` or `remesh` (with `features: 'auto'`) as `featureEdges`. */
    featureEdges: Uint32Array;
    /** The line of each pair of `featureEdges`: pass it to `inspect` or `remesh` as `featureEdgeLines`. */
    featureEdgeLines: Uint32Array;
}

/**
 * Reads Wavefront OBJ (`v` and `f` lines; polygons of any size; `v`, `v/vt`, `v//vn`,
 * `v/vt/vn` corners; negative indices; comments; CRLF). Other statements are skipped.
 * @throws {RemeshError} code `"ObjSyntax"` (with `line`) for an unreadable line,
 *   `"InvalidInput"` when `input` is not a string, Uint8Array or ArrayBuffer.
 */
export function parseObj(input: string | Uint8Array | ArrayBuffer): ParsedObj;

/**
 * OBJ text of a mesh in any accepted shape (the result of `parseObj` or `remesh` included).
 * Coordinates are written in shortest round-trip form: reading them back is exact.
 * @throws {RemeshError} `"InvalidInput"`, `"InvalidVertices"`, `"VertexLayout"`,
 *   `"InvalidFaces"` for a mesh of the wrong shape; `"FaceLayout"` when `faces.sizes` do not
 *   add up to `faces.indices.length`.
 */
export function toObj(mesh: MeshInput): string;

/** A mesh file format {@link parseMesh} reads. */
export type InputFormat = 'obj' | 'stl' | 'ply' | 'off' | 'gltf' | 'glb';
/** A format {@link writeMesh} writes. */
export type OutputFormat = 'obj' | 'stl' | 'ply' | 'off';
/** `['obj', 'stl', 'ply', 'off', 'gltf', 'glb']` */
export const INPUT_FORMATS: readonly InputFormat[];
/** `['obj', 'stl', 'ply', 'off']` */
export const OUTPUT_FORMATS: readonly OutputFormat[];

/** Options of {@link parseMesh}. */
export interface ParseMeshOptions {
    /** Read as this format, whatever the content and name (case-insensitive). */
    format?: InputFormat;
    /** The file name: its extension is used when the content does not tell the format, and
     * error messages name it. */
    name?: string;
}

/** A mesh read from a file of any format. */
export interface ParsedMesh {
    /** Flat `x, y, z` positions (glTF: with node transforms applied; STL: corners welded). */
    vertices: Float64Array;
    /** The faces, polygons kept. */
    faces: { indices: Uint32Array; sizes: Uint32Array };
    /** The 1-based line of each face, for text formats with one face per line (OBJ, OFF,
     * ASCII PLY and STL); pass it to `inspect`. */
    faceLines: Uint32Array | undefined;
    /** The format read. */
    format: InputFormat;
    /** What was read and what skipped, e.g. `"360 corners welded exactly to 60 vertices"`. */
    notes: string[];
    /** OBJ `l` lines as flat vertex pairs, 0-based (empty for other formats): `inspect`'s and `remesh`'s `featureEdges`. */
    featureEdges: Uint32Array;
    /** The line of each pair of `featureEdges`. */
    featureEdgeLines: Uint32Array;
}

/**
 * Reads a mesh file: OBJ, STL (binary or ASCII), PLY (ASCII or binary), OFF (COFF, NOFF, ...),
 * glTF 2.0 with embedded buffers, or GLB. The format is told by the content, then by the
 * extension of `options.name`, unless `options.format` names it.
 * @throws {RemeshError} a {@link ReadErrorCode} with the place (`line`, `byteOffset` or
 *   `object`), `format` and `file`; `"InvalidInput"`, `"InvalidOptions"`.
 */
export function parseMesh(input: Uint8Array | ArrayBuffer | ArrayBufferView | string, options?: ParseMeshOptions): ParsedMesh;

/**
 * The file bytes of a mesh in any accepted shape: OBJ text, binary STL (float32 corners,
 * polygons triangulated), binary PLY (exact doubles) or OFF text (exact).
 * @throws {RemeshError} `"InvalidOptions"` for another format; the codes of {@link toObj}
 *   for a mesh of the wrong shape.
 */
export function writeMesh(mesh: MeshInput, format: OutputFormat): Uint8Array;

/** The codes of file read errors ({@link parseMesh}). */
export type ReadErrorCode =
    | 'UnknownFormat'
    | 'ObjSyntax'
    | 'StlTruncated'
    | 'StlSyntax'
    | 'PlyHeader'
    | 'PlyData'
    | 'PlyTruncated'
    | 'OffHeader'
    | 'OffSyntax'
    | 'OffCountMismatch'
    | 'GltfJson'
    | 'GltfInvalid'
    | 'GltfExternalData'
    | 'GltfUnsupported'
    | 'GlbBadMagic'
    | 'GlbTruncated';

/** Options of {@link inspect}. */
export interface InspectOptions {
    /** Merge exactly coincident vertices first (default true; texture seams repeat vertices). */
    weld?: boolean;
    /** The OBJ line of each face (`parseObj(...).faceLines`), for messages that name lines. */
    faceLines?: Uint32Array | ArrayLike<number>;
    /** Normal angle in degrees from which an edge is sharp, in [0, 180] (default 60; edges within 1e-6° of it count as sharp). */
    featureAngle?: number;
    /** The user's feature edges: flat vertex pairs (0-based) or an array of `[a, b]`; each must be an edge of the surface. */
    featureEdges?: Uint32Array | ArrayLike<number> | ArrayLike<[number, number]>;
    /** The OBJ line of each pair of `featureEdges` (`parseObj(...).featureEdgeLines`), for messages. */
    featureEdgeLines?: Uint32Array | ArrayLike<number>;
}

/** The feature graph of the input (`inspect(...).features`): counts and, in input vertex ids, the edges, polylines and corners. */
export interface FeatureInfo {
    /** The `featureAngle` used, in degrees. */
    featureAngle: number;
    /** Feature edges of every kind (an edge of several kinds counts once). */
    featureEdges: number;
    /** Edges whose triangles' normals make an angle of at least `featureAngle`. */
    sharpEdges: number;
    /** Boundary edges (one triangle): every boundary loop is a feature. */
    boundaryEdges: number;
    /** Edges of three or more triangles. */
    nonManifoldEdges: number;
    /** `featureEdges` given that are edges of the surface. */
    userEdges: number;
    /** Chains of feature edges, corner to corner or closed loops. */
    polylines: number;
    /** Of these, loops without corners. */
    closedPolylines: number;
    /** Vertices where a number of feature edges other than two meet. */
    corners: number;
    /** Boundary loops of the surface. */
    boundaryLoops: number;
    /** Bad user edges, one per kind: codes `"FeatureEdgeIndex"`, `"FeatureEdgeCollapsed"`, `"FeatureEdgeNotOnSurface"`. */
    problems: { code: string; message: string }[];
    /** Protecting balls placed on the features (a ball at every corner and sharp turn, chains along every polyline; radii from the local feature size); `null` when protection failed. */
    protectingBalls: number | null;
    /** Why protection failed: code `"ProtectionFailed"` (features or sheets touching without sharing a vertex) or `"ProtectionTooDense"` (more than 10 000 balls plus 4 per feature edge); `null` otherwise. */
    protectionProblem: { code: string; message: string } | null;
    /** The protecting balls' centres, flat `x, y, z` (empty when protection failed). */
    ballCentres: Float64Array;
    /** The protecting balls' radii. */
    ballRadii: Float64Array;
    /** The feature edges as flat vertex pairs. */
    edges: Uint32Array;
    /** Per edge, bits: 1 sharp, 2 boundary, 4 non-manifold, 8 user. */
    edgeKinds: Uint8Array;
    /** The polylines' vertices, one after another. */
    polylineVertices: Uint32Array;
    /** Vertices of each polyline. */
    polylineSizes: Uint32Array;
    /** 1 for a loop without corners (its last vertex joins its first), 0 for a corner-to-corner chain. */
    polylineClosed: Uint8Array;
    /** The corners' vertex ids. */
    cornerVertices: Uint32Array;
}

/** One problem found by {@link inspect}. */
export interface Problem {
    /** Stable code, one of {@link InputErrorCode}. */
    code: InputErrorCode;
    /** What and where, e.g. `"open surface: 42 boundary edges in 4 loops, ..."`. */
    message: string;
}

/** Figures of one connected component. */
export interface ComponentInfo {
    /** Vertices of its triangles. */
    vertices: number;
    /** Edges of its triangles. */
    edges: number;
    /** Its triangles. */
    triangles: number;
    /** Its boundary loops. */
    boundaryLoops: number;
    /** `V - E + F`. */
    euler: number;
    /** `(2 - euler - boundaryLoops) / 2`. */
    genus: number;
}

/** An axis-aligned box as two corners. */
export interface BoxInfo {
    /** Lower corner `[x, y, z]`. */
    min: [number, number, number];
    /** Upper corner `[x, y, z]`. */
    max: [number, number, number];
}

/** What `remesh info` reports about a mesh (the same fields as its `--json` output). */
export interface MeshInfo {
    /** Vertices as given. */
    vertices: number;
    /** Vertices the triangulated surface uses (after welding). */
    surfaceVertices: number;
    /** Faces (polygons) as given. */
    polygons: number;
    /** Triangles after triangulating the usable polygons. */
    triangles: number;
    /** Number of polygons of each size, keyed by the size (`{ "3": 32, "4": 468 }`). */
    polygonSizes: Record<string, number>;
    /** Connected components (linked through shared edges). */
    components: number;
    /** `V - E + F` of the triangulated surface. */
    eulerCharacteristic: number;
    /** Sum of the components' genera. */
    genus: number;
    /** Figures of each component, in order of their first face. */
    perComponent: ComponentInfo[];
    /** Bounding box of the finite vertices, or null when there is none. */
    bbox: BoxInfo | null;
    /** Length of the bounding box diagonal (0 without a box). */
    diagonal: number;
    /** Exactly coincident vertices merged (0 with welding off). */
    weldedVertices: number;
    /** Faces dropped because welding merged their corners. */
    collapsedFaces: number;
    /** Vertices no usable face uses. */
    unusedVertices: number;
    /** Faces whose orientation was reversed to make components consistent and outward. */
    reorientedFaces: number;
    /** Components in which some face was reversed. */
    reorientedComponents: number;
    /** No boundary edges (and at least one face). */
    closed: boolean;
    /** No non-manifold edges or vertices. */
    manifold: boolean;
    /** Edges used by one triangle. */
    boundaryEdges: number;
    /** Loops the boundary edges form. */
    boundaryLoops: number;
    /** Edges used by three or more triangles. */
    nonManifoldEdges: number;
    /** Vertices whose triangles form more than one fan. */
    nonManifoldVertices: number;
    /** True when `remesh` accepts the mesh (no problems). */
    remeshable: boolean;
    /** Holes: boundary loops (the same number as `boundaryLoops`). */
    holes: number;
    /** True when the mesh is open and `remesh` with `fillHoles: true` would take it: holes are its only problem, each a simple loop of at most 1000 edges (the patches are not computed by `inspect`). */
    fillHolesWouldClose: boolean;
    /** The mesh is open and its boundary is its only problem: `features: 'auto'` remeshes it as it is, its boundary loops kept. */
    remeshableWithFeatures: boolean;
    /** Every problem found, one per kind, in validation order. */
    problems: Problem[];
    /** For a remeshable mesh, what would still refuse `remesh` at its default options: code `"ThinComponent"` at the default size floor (1e-4 of the diagonal). Empty otherwise. */
    warnings: Problem[];
    /** Sharp, boundary, non-manifold and user feature edges, chained into polylines. */
    features: FeatureInfo;
}

/**
 * Describes a mesh, remeshable or not: counts, polygon sizes, components, Euler
 * characteristic and genus, bounding box, welding, every problem found, and its features.
 * Never throws for a bad mesh, only for input of the wrong shape (`"InvalidVertices"`,
 * `"InvalidFaces"`, `"VertexLayout"`, `"InvalidOptions"`, `"InvalidFeatureEdges"`) or a
 * `featureAngle` outside [0, 180] (`"InvalidFeatureAngle"`).
 */
export function inspect(vertices: Vertices, faces: Faces, options?: InspectOptions): MeshInfo;

/** The three phases of the algorithm (MfldRecov, TopoRecov, GeomRecov). */
export type Phase = 'manifold' | 'topology' | 'geometry';

/** What `onProgress` receives. */
export interface Progress {
    /** The phase running. */
    phase: Phase;
    /** Samples so far. */
    vertices: number;
    /** Refinement insertions so far (not counting the initial sample). */
    inserted: number;
}

/** Options of {@link remesh}. */
export interface RemeshOptions {
    /** Hard bound on the number of samples; the run stops (not converged) there. Default 1,000,000; at least 8, at most 2,684,354 in wasm32 (its 4 GiB at about 1,600 bytes per sample). */
    maxVertices?: number;
    /** Time limit in seconds: refinement stops there and returns the mesh so far, `converged: false`, `stopReason: "time limit"`. Default none. With `targetVertices` it bounds the whole search, not each step: a step cut by it ends the search unconverged; a limit that runs out between steps returns the converged state so far (`converged: true`, `stopReason: "time limit"`, the count short of the target). */
    maxSeconds?: number | null;
    /** Absolute cap on the circumradius of output triangles (a uniform size bound on top of the graded one). */
    maxRadius?: number | null;
    /** Stop after this phase (the paper's intermediate meshes). Default `"geometry"` (all). */
    phase?: Phase;
    /** Merge exactly coincident input vertices first (default true). */
    weld?: boolean;
    /** Size floor as a fraction of the bounding-box diagonal: smaller bad elements are left as they are. Default 1e-4. */
    sizeFloor?: number;
    /** Resolution floor of the pole criterion r(t)/h_q, as a fraction of the local edge length of the input: smaller triangles are not refined for it (G is piecewise flat; below its own facets the Voronoi poles see its creases, not the shape). Default 0.5; range [0, 10]. */
    resolutionFloor?: number;
    /** Close every hole of an open mesh first (Liepa's minimum-weight patch, refined to the mesh's density and faired), then remesh the closed result. Default false: an open mesh is refused with `"BoundaryEdges"`. */
    fillHoles?: boolean;
    /** With `fillHoles`: refuse holes of more boundary edges than this (`"HoleTooLarge"`). Range [3, 1000]; default 1000. */
    maxHoleEdges?: number;
    /** Called regularly during the run; return `false` to stop early (the result then has `converged: false`). An exception it throws stops the run and is rethrown by `remesh`. */
    onProgress?: (progress: Progress) => boolean | void;
    /** Return vertices as a Float64Array instead of a Float32Array. */
    float64?: boolean;
    /** `'auto'`: keep sharp edges and corners — detect the edges whose normals are at least `featureAngle` apart, protect them with balls (weighted points) and refine in the power diagram; the report then has `features`. Default `'none'` (the remesher without features, unchanged). */
    features?: 'auto' | 'none';
    /** With `features: 'auto'`: the dihedral angle in degrees from which an edge is sharp. Range [0, 180]; default 60. */
    featureAngle?: number;
    /** With `features: 'auto'`: the user's feature edges, flat vertex pairs (0-based ids of `vertices`) or an array of `[a, b]` (`parseMesh(...).featureEdges`: an OBJ's `l` lines). They are merged with the detected sharp edges and kept as chains of output edges, flat or not; each must be an edge of the (welded, triangulated) surface, else `"FeatureEdgeIndex"`, `"FeatureEdgeCollapsed"` or `"FeatureEdgeNotOnSurface"` naming the pair (and its line). Without `features: 'auto'`: `"InvalidFeatureEdges"`. `featureAngle: 180` keeps (nearly) only these, the boundary and folds. `verify` checks the output against the same edges. */
    featureEdges?: Uint32Array | ArrayLike<number> | ArrayLike<[number, number]>;
    /** The OBJ line of each pair of `featureEdges` (`parseMesh(...).featureEdgeLines`), for messages. */
    featureEdgeLines?: Uint32Array | ArrayLike<number>;
    /** Distance bound, absolute (input units): output triangles are refined while they stray further than this from the input (circumcentre to surface Delaunay ball centre, centroid and edge midpoints, and the input's vertices near them). Positive. */
    maxDistance?: number | null;
    /** The distance bound as a fraction of the input's bounding-box diagonal (with `maxDistance` too, the smaller wins). Positive. */
    maxDistanceRelative?: number | null;
    /** Target output vertex count: the density is chosen by a first run aimed low and converged states refined further (a new run only after an overshoot) so the converged output has about this many vertices, spent where the input bends (the runs calibrate a distance bound, reported as `density.maxDistance`; `maxDistance` given as well caps it); λ still bounds the radius-edge ratio. Between 8 and `maxVertices`. */
    targetVertices?: number | null;
    /** Check the output after the run with the invariant checker the crate's tests call (the restricted Delaunay triangulation of the output's vertices, rebuilt from scratch, is the output; closed, oriented, manifold, the input's topology per component, ρ ≤ 1 + 8λ, the pole and size bounds — for a converged run; and for every run, that the report's figures are the output's own and that an unconverged run names what is left). Costs about as much again as the run. The verdict is the result's `verification`. Default false. */
    verify?: boolean;
}

/** Insertions per test of the paper. */
export interface Insertions {
    /** Initial samples (farthest-point sampling of the input's vertices per component). */
    initial: number;
    /** VEdge: a Voronoi edge met the surface tangentially or at least twice. */
    vedge: number;
    /** Disk: an umbrella was not a topological disk. */
    disk: number;
    /** FCycle: a Voronoi facet met the surface in a closed cycle. */
    fcycle: number;
    /** VCell: `#v - #e + #g != 1` for the surface inside a Voronoi cell. */
    vcell: number;
    /** GeomRecov (i): radius-edge ratio above `1 + 8λ`. */
    radiusEdge: number;
    /** GeomRecov (ii): `r(t) / h_q` above `12λ`. */
    poleRatio: number;
    /** The optional absolute size cap (`maxRadius`). */
    maxRadius: number;
    /** `r(t) / H(q)` above `12λ·s`, `H` the sizing field (local feature size) estimated from the input. */
    sizing: number;
    /** The deviation from the input above the distance bound (`maxDistance`). */
    maxDistance: number;
}

/** Which control set the density, and what it measured. */
export interface DensityReport {
    /** The control that set the density. */
    control: 'lambda' | 'targetVertices' | 'maxDistance';
    /** The size scale `s` of the density criteria (1 unless `targetVertices` chose it). */
    sizeScale: number;
    /** The density bound `12λ·s` on `r(t)/h_q` and `r(t)/H(q)`. */
    sizeBound: number;
    /** Largest `r(t) / H(q)` over output triangles (at most `sizeBound` when converged). */
    maxSizeRatio: number;
    /** The absolute distance bound used (given, or chosen by `targetVertices`), or null. */
    maxDistance: number | null;
    /** Largest deviation of an output triangle from the input, measured when a bound was given; or null. With `features: 'auto'` it includes the triangles at protecting balls, which the bound holds only while they are larger than their balls (a chord along a curved crease deviates by its sagitta; the balls are sized for the bound instead): it can then exceed `maxDistance` (fandisk at 30k: 2.8×). */
    maxDeviation: number | null;
    /** The target vertex count, or null. */
    targetVertices: number | null;
    /** Output vertex counts of the steps the target search made: whole runs, or converged states refined further under a tighter bound (the one chosen is the converged one closest to the target). */
    targetRuns: number[];
    /** Per entry of `targetRuns`: true when that step continued the state before it, false for a run from scratch. */
    targetContinued: boolean[];
    /** True when the count came from the sizing field's size scale: the distance bound could not be met above the size floor, or it moved no vertex (a model flat away from its protected creases, such as a box with `features: 'auto'`). */
    targetFallback: boolean;
}

/** Bad elements that were left as they are. */
export interface Skipped {
    /** The element was below the size floor. */
    belowSizeFloor: number;
    /** The point to insert coincided (within a tiny tolerance) with an existing sample. */
    tooClose: number;
    /** The test had no point to insert. */
    noPoint: number;
    /** With `features: 'auto'`: points that fell in a protecting ball and were not inserted (absent when 0). */
    insideBall?: number;
    /** Samples at which a test still fails at the end (distinct samples). */
    leftBad: number;
    /** Those samples per test, as `[testName, count]` pairs. */
    leftBadByTest: [string, number][];
    /** The position of one such sample, or null. */
    example: [number, number, number] | null;
    /** Every sample where a test still fails, once per failing test (a sample failing two tests is listed twice). Complete even when a bound stopped the run: the samples still queued are tested before the report is written. */
    leftBadSamples: LeftBadSample[];
    /** Tests whose phase never started (the run stopped before it, or `phase` skipped it): nothing is known about them. */
    testsNotRun: string[];
}

/** A sample where a test still fails at the end of the run. */
export interface LeftBadSample {
    /** "VEdge", "Disk", "FCycle", "VCell" or "GeomRecov". */
    test: string;
    /** Where the sample is (in the input's coordinates). */
    position: [number, number, number];
}

/** Seconds spent per phase. */
export interface PhaseSeconds {
    /** Validation of the input, building the surface index and the sizing field. */
    setup: number;
    /** MfldRecov. */
    manifold: number;
    /** TopoRecov. */
    topology: number;
    /** GeomRecov. */
    geometry: number;
    /** Extracting and measuring the output. */
    output: number;
    /** Everything. */
    total: number;
}

/** Seconds per step of the whole run, in run order (finer than `PhaseSeconds`). */
export interface Timings {
    /** Reading the input file (the CLI's; 0 here: the mesh comes parsed). */
    read: number;
    /** Closing holes (`fillHoles`). */
    fillHoles: number;
    /** Validation (frame, welding, triangulation, orientation, checks) without the self-crossing check. */
    validate: number;
    /** The self-intersection check of validation. */
    selfCrossing: number;
    /** Building the BVH of the input. */
    bvh: number;
    /** The sizing field (local feature size from the input's Voronoi poles). */
    sizing: number;
    /** The initial sample and the refiner's setup. */
    initialSample: number;
    /** MfldRecov, TopoRecov and GeomRecov. */
    refinement: number;
    /** Extracting the output from the restricted facets. */
    extract: number;
    /** Orienting the output consistently and outward. */
    orient: number;
    /** Angles and radius-edge ratios. */
    quality: number;
    /** `density.maxSizeRatio`. */
    sizeRatio: number;
    /** `quality.maxPoleRatio`. */
    poleRatio: number;
    /** `density.maxDeviation` (with a distance bound only). */
    deviation: number;
    /** Topology figures of input and output. */
    topology: number;
    /** The two-sided Hausdorff estimate. */
    hausdorff: number;
    /** Mapping the output back to the input's coordinates. */
    deliver: number;
    /** With `targetVertices`: the whole runs of the search other than the one returned. */
    otherRuns: number;
    /** Writing the output file (the CLI's; 0 here). */
    write: number;
    /** Everything from the input mesh to the report (`phaseSeconds.total`). */
    total: number;
}

/** Quality of the output triangles. */
export interface Quality {
    /** Number of triangles measured. */
    triangles: number;
    /** Smallest interior angle, degrees. */
    minAngleDeg: number;
    /** Largest interior angle, degrees. */
    maxAngleDeg: number;
    /** Mean of the smallest angle of each triangle, degrees. */
    meanMinAngleDeg: number;
    /** Largest radius-edge ratio (circumradius / shortest edge). */
    maxRadiusEdge: number;
    /** Largest `r(t) / h_q` (GeomRecov (ii)) over the triangles and vertices the resolution floor does not exempt; 0 when not computed. For a model far from the origin it describes the output in the working frame, before its coordinates were rounded on delivery. */
    maxPoleRatio: number;
    /** Triangles exempted from the pole criterion at one of their vertices by the resolution floor (`r(t) ≤ resolutionFloor ×` the local edge length of the input there). */
    exemptedByResolutionFloor: number;
    /** Share of triangles whose smallest angle is below 30°. */
    below30Fraction: number;
    /** Two-sided Hausdorff distance estimate between input and output, relative to the input's bounding-box diagonal (samples at triangle centroids, edge midpoints and input vertices); `null` when the output is not a closed oriented manifold. */
    hausdorffRelative: number | null;
}

/** Topological figures of a triangle mesh. */
export interface Topology {
    /** Vertices used by triangles. */
    vertices: number;
    /** Distinct undirected edges. */
    edges: number;
    /** Triangles. */
    triangles: number;
    /** Connected components. */
    components: number;
    /** `V - E + F`. */
    euler: number;
    /** `(2 · components - euler) / 2` (the total genus of a closed orientable surface). */
    genus: number;
    /** Every edge has exactly two triangles. */
    closed: boolean;
    /** No edge has more than two triangles and every vertex has a single fan. */
    manifold: boolean;
    /** Every edge with two triangles is traversed in opposite directions by them. */
    oriented: boolean;
    /** Euler characteristic, closedness and boundary loops of each component, sorted: two orientable surfaces are homeomorphic exactly when these agree. */
    perComponent: { euler: number; closed: boolean; boundaryLoops: number }[];
}

/** What a run did: counts, insertions per test, times, convergence, quality, topology. */
export interface Report {
    /** λ used. */
    lambda: number;
    /** Input vertices after welding. */
    inputVertices: number;
    /** Input triangles after triangulating polygons. */
    inputTriangles: number;
    /** Exactly coincident input vertices that were welded. */
    weldedVertices: number;
    /** Input components that were re-oriented. */
    reorientedComponents: number;
    /** Samples in the Delaunay tetrahedralization at the end. */
    samples: number;
    /** Output vertices. */
    outputVertices: number;
    /** Output triangles. */
    outputTriangles: number;
    /** Insertions per test. */
    insertions: Insertions;
    /** Elements left bad. */
    skipped: Skipped;
    /** Seconds per phase. */
    phaseSeconds: PhaseSeconds;
    /** The last phase that ran. */
    lastPhase: Phase;
    /**
     * True when every test of every phase that ran passes at every sample. Then (checked by the
     * crate's `verify` in the tests): every triangle's dual Voronoi edge meets the input exactly
     * once; the output is a closed, consistently and outward oriented 2-manifold; after the
     * topology phase its components have the input's Euler characteristics (it is homeomorphic
     * to the input); after the geometry phase every triangle has radius-edge ratio at most
     * 1 + 8λ (smallest angle at least 25.5° at λ = 0.02), circumradius at most `maxRadius`, and
     * r(t) ≤ 12λ·h_q at each vertex except the `quality.exemptedByResolutionFloor` triangles.
     * When false, `skipped.leftBadSamples` names every failing sample by test, or `stopReason`
     * names the bound; `topology.preserved: false` always comes with a failing or unrun
     * topology test.
     */
    converged: boolean;
    /** Why the run ended: "converged", "stopped after <phase>", "max vertices reached", "time limit", "cancelled", "bad elements left (see skipped)", or (a model far from the origin) that the output's coordinates, rounded at the input's position, break the radius-edge bound. */
    stopReason: string;
    /** Quality of the output triangles. */
    quality: Quality;
    /** Topology of input and output. */
    topology: {
        /** The input surface. */
        input: Topology;
        /** The output mesh. */
        output: Topology;
        /** The output is a closed oriented 2-manifold whose components have the input's Euler characteristics (`perComponent` agrees as a multiset); for an open input (with `features`), an oriented manifold with as many boundary loops per component. When false, a topology test is named in `skipped.leftBadSamples` or `skipped.testsNotRun`. */
        preserved: boolean;
    };
    /** The density and fidelity controls of the run. */
    density: DensityReport;
    /** The holes closed before remeshing (with `fillHoles`; empty otherwise). */
    holesFilled: HoleFilled[];
    /** Seconds per step of the whole run. */
    timings: Timings;
    /** With `features: 'auto'`: the feature counts of the input, the output's smallest angles at features and away from them, and what the protection did; absent when features are off. */
    features?: FeatureReport;
}

/** The feature figures of a run with features on (`report.features`). A triangle is at a feature when a vertex of it lies on a feature polyline (within 1e-9 of the diagonal), away otherwise. */
export interface FeatureFigures {
    /** The `featureAngle` the features were detected at, degrees. */
    featureAngle: number;
    /** Feature edges of the input (every kind). */
    featureEdges: number;
    /** Of these, sharp edges. */
    sharpEdges: number;
    /** Of these, boundary edges. */
    boundaryEdges: number;
    /** Of these, user feature edges (`featureEdges`). */
    userEdges: number;
    /** Feature polylines (corner to corner, or closed loops). */
    polylines: number;
    /** Corners (vertices where a number of feature edges other than two meet). */
    corners: number;
    /** Boundary loops of the input. */
    boundaryLoops: number;
    /** Patches of the input (its triangles cut along the feature edges). */
    patches: number;
    /** Output vertices on a feature polyline. */
    featureVertices: number;
    /** Output triangles with a vertex on a feature polyline. */
    trianglesAtFeatures: number;
    /** The other output triangles. */
    trianglesAway: number;
    /** Smallest angle of a triangle at features, degrees (null without one). */
    minAngleAtFeaturesDeg: number | null;
    /** Smallest angle of a triangle away from features, degrees (null without one). */
    minAngleAwayDeg: number | null;
}

/** One hole closed by `fillHoles`. */
export interface HoleFilled {
    /** Boundary edges of the hole. */
    boundaryEdges: number;
    /** The centroid of its boundary vertices, `[x, y, z]`. */
    position: [number, number, number];
    /** Area of the patch. */
    area: number;
    /** Vertices added inside the hole. */
    addedVertices: number;
    /** Triangles of the patch. */
    addedTriangles: number;
    /** Largest angle (degrees) between the normals of two triangles across an edge of the patch, its boundary included. */
    maxDihedralDeg: number;
    /** Whether the fairing solve reached its tolerance within its work bound. */
    fairingConverged: boolean;
}

/** The remeshed surface. */
export interface RemeshResult<V extends Float32Array | Float64Array = Float32Array> {
    /** Flat `x, y, z` positions of the output vertices (all on the input surface). */
    vertices: V;
    /** Flat triangles (3 indices each), oriented like the input (outward). */
    faces: Uint32Array;
    /** What happened. */
    report: Report;
    /** With `verify: true`: the invariant checker's verdict (`message` says what failed; empty when `ok`). */
    verification?: { ok: boolean; message: string };
}

/**
 * Remeshes a closed polygonal surface (one or more components) into an isotropic, graded
 * triangle mesh by Delaunay refinement (Dey, Li, Ray 2005). `lambda` (default 0.02) sets the
 * density: output triangles have radius-edge ratio at most `1 + 8λ` and size graded by the
 * local feature size. Running out of budget is not an error: `report.converged` says so.
 * @throws {RemeshError} for an input that is not a closed oriented 2-manifold (an
 *   {@link InputErrorCode}), bad parameters (`"InvalidLambda"`, `"InvalidMaxVertices"`,
 *   `"InvalidMaxRadius"`, `"InvalidSizeFloor"`, `"InvalidResolutionFloor"`, `"InvalidMaxSeconds"`,
 *   `"InvalidMaxHoleEdges"`, `"InvalidMaxDistance"`, `"InvalidTargetVertices"`, `"InvalidOptions"`;
 *   `"InvalidMaxVertices"` also when maxVertices exceeds what memory allows, about 1,600 bytes
 *   per sample: at most 2,684,354 in wasm32's 4 GiB), or input of the wrong
 *   shape (`"InvalidVertices"`, `"InvalidFaces"`, `"VertexLayout"`); a `featureEdges` pair
 *   that is no edge of the surface (`"FeatureEdgeIndex"`, `"FeatureEdgeCollapsed"`,
 *   `"FeatureEdgeNotOnSurface"`) or given without `features: 'auto'` (`"InvalidFeatureEdges"`); with features, a protection
 *   that cannot be made (`"ProtectionFailed"`, `"ProtectionTooDense"`; `"HiddenVertex"` is an
 *   internal error).
 */
export function remesh(
    vertices: Vertices,
    faces: Faces,
    lambda?: number,
    options?: RemeshOptions & { float64?: false },
): RemeshResult<Float32Array>;
export function remesh(
    vertices: Vertices,
    faces: Faces,
    lambda: number | undefined,
    options: RemeshOptions & { float64: true },
): RemeshResult<Float64Array>;

/** Why an input mesh cannot be remeshed. */
export type InputErrorCode =
    | 'Empty'
    | 'FaceLayout'
    | 'NonFiniteCoordinate'
    | 'IndexOutOfRange'
    | 'TooFewVertices'
    | 'ZeroAreaFace'
    | 'NonManifoldEdge'
    | 'NonManifoldVertex'
    | 'BoundaryEdges'
    | 'NonOrientable'
    /** A coordinate beyond ±1e40, a model under 1e-40 across, or a nonzero coordinate under 1e-30 of the model's diagonal. */
    | 'CoordinateRange'
    /** A closed component that bounds no volume: flat (the pillow `f 1 2 3` / `f 1 3 2`) or thinner than 1e-8 of the model's diagonal. */
    | 'DegenerateComponent'
    /** A closed component thinner than the run's `sizeFloor` (of the model's diagonal): the refinement could not resolve it. Checked by `remesh` with its options (not by `inspect`). */
    | 'ThinComponent'
    /** Welding coincident vertices collapsed every face. */
    | 'AllFacesCollapsed'
    /** Two faces cross or touch away from their shared vertices and edges, or a polygon's triangulation folds onto itself; the message names the first pair (OBJ lines when known) and how many more. */
    | 'SelfIntersection'
    /** The self-intersection check stopped at its work budget (faces whose bounding boxes overlap too much). */
    | 'TooManyOverlaps'
    | 'HoleNotSimple'
    | 'HoleTooLarge'
    | 'HoleNoPatch'
    | 'HoleEnclosesNothing';

/** Every `code` an error of this package may carry. */
export type ErrorCode =
    | InputErrorCode
    | ReadErrorCode
    | 'UnsupportedFormat'
    | 'InvalidInput'
    | 'InvalidVertices'
    | 'InvalidFaces'
    | 'VertexLayout'
    | 'InvalidOptions'
    | 'InvalidLambda'
    | 'InvalidMaxVertices'
    | 'InvalidMaxRadius'
    | 'InvalidSizeFloor'
    | 'InvalidResolutionFloor'
    | 'InvalidMaxSeconds'
    | 'InvalidMaxHoleEdges'
    | 'InvalidMaxDistance'
    | 'InvalidTargetVertices'
    | 'InvalidFeatureAngle'
    | 'InvalidFeatureEdges'
    | 'FeatureEdgeIndex'
    | 'FeatureEdgeCollapsed'
    | 'FeatureEdgeNotOnSurface'
    /** With `features: 'auto'`: a feature that must be kept (a boundary, non-manifold or given edge) where no protecting ball fits, or features touching without sharing a vertex. */
    | 'ProtectionFailed'
    /** With `features: 'auto'`: more than 10 000 protecting balls plus 4 per feature edge. */
    | 'ProtectionTooDense'
    /** With `features: 'auto'`: an internal error of the protected refinement (a vertex hidden by a weighted point); never expected, reported rather than panicking. */
    | 'HiddenVertex'
    | 'Panic'
    | 'Internal';

/** The errors this package throws: plain `Error`s with a stable `code`. */
export interface RemeshError extends Error {
    /** Stable machine-readable code. */
    code: ErrorCode;
    /** For `"ObjSyntax"` and text read errors: the 1-based line of the file. */
    line?: number;
    /** For binary read errors: the 0-based byte offset. */
    byteOffset?: number;
    /** For glTF read errors: the object, e.g. `"accessors[2]"` or `"buffers[0]"`. */
    object?: string;
    /** For read errors: the format the file was read as (absent for `"UnknownFormat"`). */
    format?: InputFormat;
    /** For read errors: the file name given (`options.name`), possibly empty. */
    file?: string;
}

/** The features of a protected run (`features: 'auto'`). */
export interface FeatureReport extends FeatureFigures {
    /** Protecting balls inserted. */
    protectingBalls: number;
    /** Largest radius-edge ratio of a triangle with no ball centre for a vertex (at most 1 + 8λ when converged). */
    maxRadiusEdgeAway: number;
    /** Ball centres whose triangles are not, on each bordering patch, fans ending at two other ball centres (one per sector of the patch at the centre) or a whole disk: the refinement's Disk test at ball centres, so 0 when converged; `verify` recomputes it. */
    brokenFans: number;
    /** Sharp feature edges left unprotected: their polylines would need balls below the size floor (a scan's folds); the counts above are of the graph without them. */
    unprotectedEdges: number;
    /** `[polyline, level]` for every polyline whose balls were shrunk (radius bound divided by 2^level) after a run left ball centres bad. */
    shrinkLevels: [number, number][];
    /** Whole runs made: 1, plus one per round of shrinking (at most 4). */
    shrinkRounds: number;
}
