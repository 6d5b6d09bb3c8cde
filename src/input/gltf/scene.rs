//! The node tree of the default scene: world transforms, and the triangles of each mesh
//! primitive it reaches (see the module docs of `gltf`).

use super::accessor::{read_accessor, Buffers};
use super::{invalid, Json};
use crate::input::format::ReadMesh;
use crate::input::read_error::ReadError;
use glam::{DMat4, DQuat, DVec3};
use serde_json::Value;

/// Reads every primitive the default scene reaches.
pub(super) fn read_scene(json: &Json, buffers: &Buffers) -> Result<ReadMesh, ReadError> {
    let mut out = ReadMesh::default();
    let nodes = json.array("nodes");
    let scenes = json.array("scenes");
    let mut instances: Vec<(usize, DMat4, String)> = Vec::new();
    if scenes.is_empty() {
        // No scene: nothing would be drawn, but the meshes are what the user wants.
        for m in 0..json.array("meshes").len() {
            instances.push((m, DMat4::IDENTITY, format!("meshes[{m}]")));
        }
        if !instances.is_empty() {
            out.notes
                .push("no scene: every mesh read untransformed".into());
        }
    } else {
        let scene_index = json
            .usize_field(json.root(), "scene", "scene")?
            .unwrap_or(0);
        let place = format!("scenes[{scene_index}]");
        let scene = scenes
            .get(scene_index)
            .ok_or_else(|| invalid("scene", format!("scene {scene_index} does not exist")))?;
        let mut visited = vec![false; nodes.len()];
        let mut stack: Vec<(usize, DMat4)> = Vec::new();
        for root in node_list(scene.get("nodes"), &place)?.into_iter().rev() {
            stack.push((root, DMat4::IDENTITY));
        }
        while let Some((n, parent)) = stack.pop() {
            let place = format!("nodes[{n}]");
            let node = nodes
                .get(n)
                .ok_or_else(|| invalid(&place, "does not exist".into()))?;
            if std::mem::replace(&mut visited[n], true) {
                return Err(invalid(
                    &place,
                    "is reached twice (the nodes must form trees)".into(),
                ));
            }
            let world = parent * local_transform(node, &place)?;
            if let Some(mesh) = json.usize_field(node, "mesh", &place)? {
                instances.push((mesh, world, place.clone()));
            }
            for child in node_list(node.get("children"), &place)?.into_iter().rev() {
                stack.push((child, world));
            }
        }
    }
    let mut skipped = 0usize;
    let mut strip_degenerate = 0usize;
    let mut primitives = 0usize;
    for (mesh_index, world, node_place) in &instances {
        let place = format!("meshes[{mesh_index}]");
        let mesh = json
            .array("meshes")
            .get(*mesh_index)
            .ok_or_else(|| invalid(node_place, format!("mesh {mesh_index} does not exist")))?;
        let list = mesh
            .get("primitives")
            .and_then(Value::as_array)
            .ok_or_else(|| invalid(&place, "has no primitives".into()))?;
        for (p, primitive) in list.iter().enumerate() {
            let place = format!("{place}.primitives[{p}]");
            let mode = primitive.get("mode").and_then(Value::as_u64).unwrap_or(4);
            if mode < 4 {
                skipped += 1;
                continue;
            }
            if mode > 6 {
                return Err(invalid(&place, format!("unknown mode {mode}")));
            }
            primitives += 1;
            strip_degenerate +=
                read_primitive(json, buffers, primitive, mode, world, &place, &mut out)?;
        }
    }
    out.notes.insert(
        0,
        format!(
            "{primitives} triangle primitives in {} mesh instances, {} vertices, {} triangles",
            instances.len(),
            out.mesh.positions.len(),
            out.mesh.face_sizes.len()
        ),
    );
    if skipped > 0 {
        out.notes
            .push(format!("{skipped} point or line primitives skipped"));
    }
    if strip_degenerate > 0 {
        out.notes.push(format!(
            "{strip_degenerate} degenerate strip or fan triangles (repeated vertex) skipped"
        ));
    }
    Ok(out)
}

/// A list of node indices (`scene.nodes`, `node.children`).
fn node_list(value: Option<&Value>, place: &str) -> Result<Vec<usize>, ReadError> {
    let Some(value) = value else {
        return Ok(Vec::new());
    };
    value
        .as_array()
        .ok_or_else(|| invalid(place, "node list is not an array".into()))?
        .iter()
        .map(|v| {
            let v = v.as_u64().ok_or_else(|| {
                invalid(place, "a node index is not a non-negative integer".into())
            })?;
            // try_from, not `as`: on wasm32 an index of 2^32 must not wrap to node 0.
            usize::try_from(v).map_err(|_| invalid(place, format!("node {v} does not exist")))
        })
        .collect()
}

/// `count` numbers from a JSON array, or an error naming the field.
fn numbers<const N: usize>(value: &Value, name: &str, place: &str) -> Result<[f64; N], ReadError> {
    let bad = || invalid(place, format!("{name} is not an array of {N} numbers"));
    let array = value.as_array().ok_or_else(bad)?;
    if array.len() != N {
        return Err(bad());
    }
    let mut out = [0.0; N];
    for (o, v) in out.iter_mut().zip(array) {
        *o = v.as_f64().filter(|x| x.is_finite()).ok_or_else(bad)?;
    }
    Ok(out)
}

/// The node's own transform: `matrix`, or `T · R · S`.
fn local_transform(node: &Value, place: &str) -> Result<DMat4, ReadError> {
    if let Some(matrix) = node.get("matrix") {
        return Ok(DMat4::from_cols_array(&numbers::<16>(
            matrix, "matrix", place,
        )?));
    }
    let translation = match node.get("translation") {
        Some(t) => DVec3::from_array(numbers::<3>(t, "translation", place)?),
        None => DVec3::ZERO,
    };
    let rotation = match node.get("rotation") {
        Some(r) => {
            let q = DQuat::from_array(numbers::<4>(r, "rotation", place)?);
            if q.length_squared() == 0.0 {
                return Err(invalid(place, "rotation is the zero quaternion".into()));
            }
            q.normalize()
        }
        None => DQuat::IDENTITY,
    };
    let scale = match node.get("scale") {
        Some(s) => DVec3::from_array(numbers::<3>(s, "scale", place)?),
        None => DVec3::ONE,
    };
    Ok(DMat4::from_scale_rotation_translation(
        scale,
        rotation,
        translation,
    ))
}

/// Appends one primitive's vertices (transformed) and triangles; returns how many degenerate
/// strip/fan triangles were skipped.
fn read_primitive(
    json: &Json,
    buffers: &Buffers,
    primitive: &Value,
    mode: u64,
    world: &DMat4,
    place: &str,
    out: &mut ReadMesh,
) -> Result<usize, ReadError> {
    let position = primitive
        .get("attributes")
        .and_then(|a| a.get("POSITION"))
        .and_then(Value::as_u64)
        .ok_or_else(|| invalid(place, "has no POSITION attribute".into()))?;
    let position = usize::try_from(position).map_err(|_| {
        invalid(
            place,
            format!("POSITION accessor {position} does not exist"),
        )
    })?;
    let flat = read_accessor(json, buffers, position, 3)?;
    let vertex_count = flat.len() / 3;
    let indices: Vec<u32> = match json.usize_field(primitive, "indices", place)? {
        Some(accessor) => {
            let values = read_accessor(json, buffers, accessor, 1)?;
            let mut indices = Vec::with_capacity(values.len());
            for v in values {
                if v >= vertex_count as f64 || v < 0.0 || v.fract() != 0.0 {
                    return Err(invalid(
                        &format!("accessors[{accessor}]"),
                        format!("index {v} is beyond the {vertex_count} positions of {place}"),
                    ));
                }
                indices.push(v as u32);
            }
            indices
        }
        None => (0..vertex_count as u32).collect(),
    };
    let base = out.mesh.positions.len() as u32;
    let flip = world.determinant() < 0.0;
    out.mesh.positions.extend(
        flat.chunks_exact(3)
            .map(|p| world.transform_point3(DVec3::new(p[0], p[1], p[2]))),
    );
    let n = indices.len();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut degenerate = 0usize;
    match mode {
        4 => triangles.extend(indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]])),
        5 => {
            for i in 0..n.saturating_sub(2) {
                let t = if i % 2 == 0 {
                    [indices[i], indices[i + 1], indices[i + 2]]
                } else {
                    [indices[i], indices[i + 2], indices[i + 1]]
                };
                triangles.push(t);
            }
        }
        _ => {
            for i in 0..n.saturating_sub(2) {
                triangles.push([indices[i + 1], indices[i + 2], indices[0]]);
            }
        }
    }
    for t in triangles {
        if mode != 4 && (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            degenerate += 1;
            continue;
        }
        let t = if flip { [t[0], t[2], t[1]] } else { t };
        out.mesh.face_indices.extend(t.map(|v| base + v));
        out.mesh.face_sizes.push(3);
    }
    Ok(degenerate)
}
