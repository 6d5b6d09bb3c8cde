// Reads the validation report of the package's `inspect` (the Rust `MeshInfo`) and returns the
// first problem that makes a mesh unusable for remeshing, as `{ code, message }`, or null.
// The remesher needs a closed, oriented 2-manifold (Dey–Li–Ray, section 2): an open or
// non-manifold surface is refused here, before the page replaces the model it shows.
export function validationProblem(info) {
  if (!info || typeof info !== 'object') return null;
  const list = info.errors ?? info.problems ?? (info.error ? [info.error] : []);
  for (const entry of list) {
    if (!entry) continue;
    if (typeof entry === 'string') return { code: 'InvalidMesh', message: entry };
    return { code: entry.code ?? 'InvalidMesh', message: entry.message ?? entry.code ?? String(entry) };
  }
  if (info.valid === false || info.ok === false) {
    return { code: info.code ?? 'InvalidMesh', message: info.message ?? 'the mesh is not a closed manifold surface' };
  }
  return null;
}
