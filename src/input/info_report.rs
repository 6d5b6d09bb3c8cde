//! The plain-text form of [`MeshInfo`] that `remesh info` prints without `--json`.

use super::info::MeshInfo;
use std::fmt;

impl fmt::Display for MeshInfo {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let sizes: Vec<String> = self
            .polygon_sizes
            .iter()
            .map(|(size, count)| format!("{size}-gons: {count}"))
            .collect();
        writeln!(
            f,
            "vertices:        {} ({} on the surface)",
            self.vertices, self.surface_vertices
        )?;
        writeln!(
            f,
            "polygons:        {} ({})",
            self.polygons,
            sizes.join(", ")
        )?;
        writeln!(f, "triangles:       {}", self.triangles)?;
        writeln!(
            f,
            "welding:         {} vertices welded, {} faces collapsed, {} unused vertices",
            self.welded_vertices, self.collapsed_faces, self.unused_vertices
        )?;
        writeln!(f, "components:      {}", self.components)?;
        // Genus is only a genus for manifold orientable components; `—` otherwise.
        let all_defined = self.per_component.iter().all(|c| c.genus_defined);
        writeln!(
            f,
            "euler / genus:   {} / {}",
            self.euler_characteristic,
            genus(self.genus, all_defined && !self.per_component.is_empty())
        )?;
        for (i, c) in self.per_component.iter().enumerate() {
            writeln!(
                f,
                "  component {}: {} vertices, {} triangles, {} boundary loops, euler {}, genus {}",
                i + 1,
                c.vertices,
                c.triangles,
                c.boundary_loops,
                c.euler,
                genus(c.genus, c.genus_defined)
            )?;
        }
        if let Some(b) = &self.bbox {
            writeln!(f, "bounding box:    {:?} .. {:?}", b.min, b.max)?;
        }
        writeln!(f, "diagonal:        {}", self.diagonal)?;
        writeln!(
            f,
            "closed:          {} ({} boundary edges in {} loops)",
            yes_no(self.closed),
            self.boundary_edges,
            self.boundary_loops
        )?;
        writeln!(
            f,
            "manifold:        {} ({} non-manifold edges, {} non-manifold vertices)",
            yes_no(self.manifold),
            self.non_manifold_edges,
            self.non_manifold_vertices
        )?;
        writeln!(
            f,
            "reoriented:      {} faces in {} components",
            self.reoriented_faces, self.reoriented_components
        )?;
        writeln!(
            f,
            "remeshable:      {}{}",
            yes_no(self.remeshable),
            if self.remeshable_with_features {
                " as it is, but yes with --features: its one problem is the open boundary, \
                 which feature protection keeps (as feature polylines)"
            } else {
                ""
            }
        )?;
        if self.holes > 0 {
            writeln!(
                f,
                "holes:           {} ({})",
                self.holes,
                if self.fill_holes_would_close {
                    "--fill-holes would close them"
                } else {
                    "--fill-holes cannot close them"
                }
            )?;
        }
        for p in &self.problems {
            // An open surface is a problem for a plain run only: say so on its line.
            let scope = match self.remeshable_with_features && p.code == "BoundaryEdges" {
                true => " (without --features only)",
                false => "",
            };
            writeln!(f, "problem {}{scope}: {}", p.code, p.message)?;
        }
        for p in &self.warnings {
            writeln!(f, "warning {}: {}", p.code, p.message)?;
        }
        Ok(())
    }
}

fn yes_no(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

fn genus(value: f64, defined: bool) -> String {
    match defined {
        true => value.to_string(),
        false => "—".into(),
    }
}
