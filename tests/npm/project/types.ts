// Type-checked (not run) by the package test with `tsc --strict`: the declarations accept
// every documented call and reject wrong ones (`@ts-expect-error` fails if no error).
import init, {
    DEFAULT_LAMBDA, inspect, parseObj, remesh, toObj, version,
    parseMesh, writeMesh, OUTPUT_FORMATS,
    type MeshInfo, type Progress, type RemeshError, type Report, type ParsedMesh, type InputFormat,
} from 'delaunay-remesh';

export function typesOfTheFormats(bytes: Uint8Array): number {
    const mesh: ParsedMesh = parseMesh(bytes, { name: 'scan.ply' });
    const format: InputFormat = parseMesh(bytes.buffer as ArrayBuffer, { format: 'glb' }).format;
    const notes: string[] = mesh.notes;
    const lines: number = mesh.faceLines?.length ?? 0;
    const stl: Uint8Array = writeMesh(mesh, 'stl');
    const all: number = OUTPUT_FORMATS.map((f) => writeMesh(mesh, f).length).reduce((a, b) => a + b, 0);
    try {
        parseMesh(bytes);
    } catch (e) {
        const error = e as RemeshError;
        if (error.code === 'StlTruncated') return (error.byteOffset ?? 0) + (error.line ?? 0);
        if (error.code === 'GltfExternalData') return (error.object ?? '').length + (error.file ?? '').length;
    }
    // @ts-expect-error glTF is not an output format
    writeMesh(mesh, 'gltf');
    // @ts-expect-error unknown input format
    parseMesh(bytes, { format: '3ds' });
    return format.length + notes.length + lines + stl.length + all;
}

export async function typesOfTheApi(text: string, bytes: Uint8Array): Promise<number> {
    await init();
    const v: string = version();
    const parsed = parseObj(text);
    const fromBytes = parseObj(bytes);
    const line: number = parsed.faceLines[0] + fromBytes.faceLines.length;
    const info: MeshInfo = inspect(parsed.vertices, parsed.faces, { faceLines: parsed.faceLines });
    const problems: string[] = info.problems.map((p) => `${p.code}: ${p.message}`);
    const quads = inspect([0, 0, 0, 1, 0, 0, 1, 1, 0], [[0, 1, 2]]);
    const flat = inspect(new Float32Array(9), new Uint32Array([0, 1, 2]));

    const out = remesh(parsed.vertices, parsed.faces, DEFAULT_LAMBDA, {
        maxVertices: 10_000,
        phase: 'topology',
        onProgress: (p: Progress) => p.vertices < 5000,
    });
    const positions: Float32Array = out.vertices;
    const faces: Uint32Array = out.faces;
    const report: Report = out.report;
    const exact: Float64Array = remesh(parsed.vertices, parsed.faces, 0.05, { float64: true }).vertices;
    const minAngle: number = report.quality.minAngleDeg + report.topology.output.genus;
    const preserved: boolean = report.topology.preserved && report.converged;
    const controlled = remesh(parsed.vertices, parsed.faces, 0.02, {
        maxDistanceRelative: 0.01, maxDistance: null, targetVertices: 500,
    }).report.density;
    const control: 'lambda' | 'targetVertices' | 'maxDistance' = controlled.control;
    const runs: number[] = controlled.targetRuns;
    const deviation: number | null = controlled.maxDeviation;
    const obj: string = toObj(out) + toObj({ vertices: [0, 0, 0], faces: { indices: [0, 0, 0] } });
    const kept = remesh(parsed.vertices, parsed.faces, 0.02, {
        features: 'auto', featureEdges: parsed.featureEdges, featureEdgeLines: parsed.featureEdgeLines,
    }).report.features;
    const given: number = (kept?.userEdges ?? 0)
        + remesh(parsed.vertices, parsed.faces, 0.02, { features: 'auto', featureEdges: [[0, 1]] }).faces.length;
    // @ts-expect-error feature edges are vertex ids, not text
    remesh(parsed.vertices, parsed.faces, 0.02, { features: 'auto', featureEdges: 'l 1 2' });
    try {
        remesh([], []);
    } catch (e) {
        const error = e as RemeshError;
        if (error.code === 'BoundaryEdges' || error.code === 'ObjSyntax') return error.line ?? 0;
    }
    // @ts-expect-error lambda is a number
    remesh(parsed.vertices, parsed.faces, '0.02');
    // @ts-expect-error unknown phase
    remesh(parsed.vertices, parsed.faces, 0.02, { phase: 'all' });
    // @ts-expect-error vertices are numbers
    inspect(['a'], [0, 1, 2]);
    // @ts-expect-error float64 output is not a Float32Array
    const wrong: Float32Array = remesh(parsed.vertices, parsed.faces, 0.02, { float64: true }).vertices;
    return v.length + line + problems.length + quads.triangles + flat.triangles + positions.length
        + faces.length + exact.length + minAngle + Number(preserved) + obj.length + wrong.length + given;
}
