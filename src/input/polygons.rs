//! The polygon mesh as read from a file, before any checking: positions and faces of any size.
//!
//! Faces are stored flat, as in rapier's and three.js's buffers: `face_indices` holds the
//! vertex ids of all faces one after the other, `face_sizes[f]` says how many belong to face
//! `f`. Nothing is guaranteed about the contents (indices may be out of range, coordinates may
//! be NaN): `input::validate` and `input::inspect` decide what is usable.

use crate::geom::DVec3;

/// A polygon mesh as read: flat face indices with per-face sizes (rapier/three.js-like layout).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PolygonMesh {
    /// Vertex positions, in file order.
    pub positions: Vec<DVec3>,
    /// Vertex ids (0-based) of all faces, face after face.
    pub face_indices: Vec<u32>,
    /// Number of vertices of each face; the sizes add up to `face_indices.len()`.
    pub face_sizes: Vec<u32>,
}

impl PolygonMesh {
    /// A mesh of triangles only.
    pub fn from_triangles(positions: Vec<DVec3>, triangles: &[[u32; 3]]) -> PolygonMesh {
        PolygonMesh {
            positions,
            face_indices: triangles.iter().flatten().copied().collect(),
            face_sizes: vec![3; triangles.len()],
        }
    }

    /// The faces, each as its slice of vertex ids. When the sizes add up to more than
    /// `face_indices.len()` (a malformed buffer), the iteration stops at the first face that
    /// does not fit; [`PolygonMesh::layout_is_consistent`] tells whether that happens.
    pub fn faces(&self) -> impl Iterator<Item = &[u32]> + Clone {
        faces(&self.face_indices, &self.face_sizes)
    }

    /// Number of faces (polygons).
    pub fn face_count(&self) -> usize {
        self.face_sizes.len()
    }

    /// True when the face sizes add up to exactly the number of face indices.
    pub fn layout_is_consistent(&self) -> bool {
        layout_is_consistent(&self.face_indices, &self.face_sizes)
    }
}

/// The faces of the flat layout `face_indices` / `face_sizes`, each as its slice of vertex
/// ids; the iteration stops at the first face that does not fit in `face_indices` (checked
/// arithmetic, so sizes from a caller cannot overflow on wasm32's 32-bit `usize`).
pub fn faces<'a>(
    face_indices: &'a [u32],
    face_sizes: &'a [u32],
) -> impl Iterator<Item = &'a [u32]> + Clone {
    let mut start = 0usize;
    face_sizes.iter().map_while(move |&size| {
        let end = start.checked_add(size as usize)?;
        let face = face_indices.get(start..end)?;
        start = end;
        Some(face)
    })
}

/// True when the sizes add up to exactly `face_indices.len()` (summed in `u64`).
pub fn layout_is_consistent(face_indices: &[u32], face_sizes: &[u32]) -> bool {
    let total: u64 = face_sizes.iter().map(|&s| s as u64).sum();
    total == face_indices.len() as u64
}
