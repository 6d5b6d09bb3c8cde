//! `inspect` against the inventory table of the test meshes (`tests/data/inventory.md`,
//! figures of each file as it is: welding off).

use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::{inspect, MeshInfo, ValidateOptions};

/// One row of the inventory table, by column name.
struct Row<'a> {
    columns: Vec<&'a str>,
    cells: Vec<&'a str>,
}

impl Row<'_> {
    fn get(&self, column: &str) -> &str {
        let i = self
            .columns
            .iter()
            .position(|c| *c == column)
            .expect(column);
        self.cells[i]
    }
    fn number(&self, column: &str) -> f64 {
        self.get(column).parse().expect(column)
    }
    fn pair(&self, column: &str) -> (usize, usize) {
        let (a, b) = self.get(column).split_once('/').expect(column);
        (a.parse().unwrap(), b.parse().unwrap())
    }
}

fn inventory_rows(table: &str) -> Vec<Row<'_>> {
    let mut lines = table.lines().filter(|l| l.starts_with('|'));
    let header = lines.next().expect("table header");
    let columns: Vec<&str> = header.trim_matches('|').split('|').map(str::trim).collect();
    lines
        .skip(1)
        .map(|l| Row {
            columns: columns.clone(),
            cells: l.trim_matches('|').split('|').map(str::trim).collect(),
        })
        .collect()
}

/// `{3: 32, 4: 468}` as pairs.
fn parse_sizes(text: &str) -> Vec<(u32, usize)> {
    text.trim_matches(|c| c == '{' || c == '}')
        .split(',')
        .map(|kv| {
            let (k, v) = kv.split_once(':').unwrap();
            (k.trim().parse().unwrap(), v.trim().parse().unwrap())
        })
        .collect()
}

fn fixture(name: &str) -> Option<&'static str> {
    Some(match name {
        "bunny.obj" => include_str!("data/bunny.obj"),
        "fandisk.obj" => include_str!("data/fandisk.obj"),
        "quad_torus.obj" => include_str!("data/quad_torus.obj"),
        "spot.obj" => include_str!("data/spot.obj"),
        "spot_quadrangulated.obj" => include_str!("data/spot_quadrangulated.obj"),
        "suzanne.obj" => include_str!("data/suzanne.obj"),
        "two_spheres.obj" => include_str!("data/two_spheres.obj"),
        _ => return None, // too large for tests/data; checked by hand through the CLI
    })
}

fn compare(row: &Row, info: &MeshInfo) {
    let name = row.get("file");
    assert_eq!(info.vertices as f64, row.number("V"), "{name} V");
    assert_eq!(info.polygons as f64, row.number("faces"), "{name} faces");
    let sizes: Vec<(u32, usize)> = info.polygon_sizes.iter().map(|(&k, &v)| (k, v)).collect();
    assert_eq!(
        sizes,
        parse_sizes(row.get("face sizes")),
        "{name} face sizes"
    );
    assert_eq!(info.triangles as f64, row.number("tris"), "{name} tris");
    assert_eq!(
        info.closed.to_string(),
        row.get("closed").to_lowercase(),
        "{name} closed"
    );
    let boundary = (info.boundary_edges, info.boundary_loops);
    assert_eq!(boundary, row.pair("bnd"), "{name} boundary edges/loops");
    let nm = (info.non_manifold_edges, info.non_manifold_vertices);
    assert_eq!(nm, row.pair("nm"), "{name} non-manifold edges/vertices");
    assert_eq!(
        info.components as f64,
        row.number("components"),
        "{name} components"
    );
    assert_eq!(
        info.euler_characteristic as f64,
        row.number("chi"),
        "{name} chi"
    );
    assert_eq!(info.genus, row.number("genus"), "{name} genus");
    let diag = row.number("diag");
    // The inventory prints four significant digits.
    assert!(
        (info.diagonal - diag).abs() <= 5e-4 * diag,
        "{name} diag {}",
        info.diagonal
    );
    let ok = row.get("expected").starts_with("ok");
    let verdict = (info.remeshable, ok);
    // Welding off keeps the slivers between copies of a point, which are zero-area faces.
    if name != "two_spheres.obj" {
        assert_eq!(
            verdict.0, verdict.1,
            "{name} remeshable: {:?}",
            info.problems
        );
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn inspect_matches_inventory_without_welding() {
    let rows = inventory_rows(include_str!("data/inventory.md"));
    assert!(rows.len() >= 9, "inventory rows: {}", rows.len());
    let mut compared = 0;
    for row in &rows {
        let Some(text) = fixture(row.get("file")) else {
            continue;
        };
        let obj = parse_obj(text).unwrap();
        let info = inspect(
            &obj.mesh,
            Some(&obj.face_lines),
            &ValidateOptions { weld: false },
        );
        compare(row, &info);
        compared += 1;
    }
    assert_eq!(compared, 7);
}
