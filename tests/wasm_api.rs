//! The wasm exports themselves (what `js/api.js` calls), in headless Chromium: typed arrays in
//! and out, plain-object reports, and errors that are real JS `Error`s with a `code`.
//! The input shapes and every error code through the public wrapper are in `wasm_api_js.rs`.
#![cfg(target_arch = "wasm32")]

use delaunay_remesh::wasm;
use js_sys::{Float64Array, Object, Reflect, Uint32Array};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

const CUBE: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n";

fn get(object: &JsValue, key: &str) -> JsValue {
    Reflect::get(object, &key.into()).unwrap()
}

/// The `code` of an error, after checking that it is a JS `Error` with a message.
fn code_of(error: JsValue) -> String {
    let error: js_sys::Error = error.dyn_into().expect("errors are JS Error objects");
    assert!(
        error.message().length() > 10,
        "message too short: {:?}",
        error.message()
    );
    get(&error, "code")
        .as_string()
        .expect("errors carry a string code")
}

#[wasm_bindgen_test]
fn parse_obj_gives_typed_arrays_and_face_lines() {
    let parsed = wasm::parse_obj(CUBE.as_bytes()).unwrap();
    let positions: Float64Array = get(&parsed, "positions").dyn_into().unwrap();
    let indices: Uint32Array = get(&parsed, "faceIndices").dyn_into().unwrap();
    let sizes: Uint32Array = get(&parsed, "faceSizes").dyn_into().unwrap();
    let lines: Uint32Array = get(&parsed, "faceLines").dyn_into().unwrap();
    assert_eq!(positions.length(), 24);
    assert_eq!(positions.get_index(3), 1.0);
    assert_eq!(indices.to_vec()[..4], [0, 3, 2, 1]);
    assert_eq!(sizes.to_vec(), vec![4; 6]);
    assert_eq!(lines.to_vec(), vec![9, 10, 11, 12, 13, 14]);
}

#[wasm_bindgen_test]
fn write_obj_round_trips_through_parse_obj() {
    let parsed = wasm::parse_obj(CUBE.as_bytes()).unwrap();
    let positions = Float64Array::new(&get(&parsed, "positions")).to_vec();
    let indices = Uint32Array::new(&get(&parsed, "faceIndices")).to_vec();
    let sizes = Uint32Array::new(&get(&parsed, "faceSizes")).to_vec();
    let text = wasm::write_obj_text(&positions, &indices, &sizes).unwrap();
    let again = wasm::parse_obj(text.as_bytes()).unwrap();
    assert_eq!(
        Float64Array::new(&get(&again, "positions")).to_vec(),
        positions
    );
    assert_eq!(
        Uint32Array::new(&get(&again, "faceIndices")).to_vec(),
        indices
    );
}

#[wasm_bindgen_test]
fn inspect_returns_a_plain_object_with_the_info_fields() {
    let parsed = wasm::parse_obj(CUBE.as_bytes()).unwrap();
    let positions = Float64Array::new(&get(&parsed, "positions")).to_vec();
    let indices = Uint32Array::new(&get(&parsed, "faceIndices")).to_vec();
    let sizes = Uint32Array::new(&get(&parsed, "faceSizes")).to_vec();
    let info = wasm::inspect(&positions, &indices, &sizes, None, true, None, None, None).unwrap();
    let prototype = Object::get_prototype_of(&info);
    assert!(
        Object::get_prototype_of(&prototype).is_null(),
        "not a plain object"
    );
    assert_eq!(get(&info, "remeshable"), JsValue::TRUE);
    assert_eq!(get(&info, "eulerCharacteristic").as_f64(), Some(2.0));
    // The polygon-size histogram is an object keyed by size, as in the CLI's JSON.
    assert_eq!(get(&get(&info, "polygonSizes"), "4").as_f64(), Some(6.0));
    assert!(get(&info, "bbox").is_object());
    assert!(js_sys::Array::is_array(&get(&info, "problems")));
    // A cube is not thin: inspect's warnings (a ThinComponent at the default size floor) are
    // an empty array.
    let warnings = get(&info, "warnings");
    assert!(js_sys::Array::is_array(&warnings));
    assert_eq!(js_sys::Array::from(&warnings).length(), 0);
    // The protecting balls of its 8 corners and 12 edges, centres and radii as typed arrays.
    let features = get(&info, "features");
    let balls = get(&features, "protectingBalls").as_f64().expect("a count");
    assert!(balls >= 20.0, "{balls}");
    assert!(get(&features, "protectionProblem").is_null());
    let centres = Float64Array::new(&get(&features, "ballCentres")).to_vec();
    let radii = Float64Array::new(&get(&features, "ballRadii")).to_vec();
    assert_eq!(
        (centres.len() as f64, radii.len() as f64),
        (3.0 * balls, balls)
    );
    assert!(radii.iter().all(|&r| r > 0.0 && r < 0.5));
}

#[wasm_bindgen_test]
fn errors_are_js_errors_with_codes() {
    let bad_obj = wasm::parse_obj(b"v 0 0 0\nf 1 2 x\n").unwrap_err();
    assert_eq!(get(&bad_obj, "line").as_f64(), Some(2.0));
    assert_eq!(code_of(bad_obj), "ObjSyntax");
    let seven = [0.0; 7];
    assert_eq!(
        code_of(wasm::inspect(&seven, &[], &[], None, true, None, None, None).unwrap_err()),
        "VertexLayout"
    );
    assert_eq!(
        code_of(wasm::write_obj_text(&seven, &[], &[]).unwrap_err()),
        "VertexLayout"
    );
}

#[wasm_bindgen_test]
fn no_panic_message_without_a_panic() {
    assert_eq!(wasm::take_panic_message(), None);
}

/// The cube's flat buffers.
fn cube() -> (Vec<f64>, Vec<u32>, Vec<u32>) {
    let parsed = wasm::parse_obj(CUBE.as_bytes()).unwrap();
    (
        Float64Array::new(&get(&parsed, "positions")).to_vec(),
        Uint32Array::new(&get(&parsed, "faceIndices")).to_vec(),
        Uint32Array::new(&get(&parsed, "faceSizes")).to_vec(),
    )
}

fn params(json: &str) -> JsValue {
    js_sys::JSON::parse(json).unwrap()
}

/// `json`'s parameters with `verify: true`: the export then checks its output with the tests'
/// invariant checker (`verify_remeshed`), converged or not.
fn verifying(json: &str) -> JsValue {
    let p = params(json);
    Reflect::set(&p, &"verify".into(), &JsValue::TRUE).unwrap();
    p
}

/// `out` after asserting that the export's own verification of it passed.
fn verified(out: JsValue) -> JsValue {
    let verification = get(&out, "verification");
    assert_eq!(
        get(&verification, "ok"),
        JsValue::TRUE,
        "verify failed: {:?}",
        get(&verification, "message").as_string()
    );
    out
}

#[wasm_bindgen_test]
fn remesh_returns_typed_arrays_and_a_plain_report() {
    let (p, i, s) = cube();
    let out = verified(wasm::remesh(&p, &i, &s, verifying(r#"{"lambda": 0.2}"#), None).unwrap());
    let positions: Float64Array = get(&out, "positions").dyn_into().unwrap();
    let triangles: Uint32Array = get(&out, "triangles").dyn_into().unwrap();
    let report = get(&out, "report");
    assert_eq!(
        get(&report, "outputVertices").as_f64(),
        Some(f64::from(positions.length() / 3))
    );
    assert_eq!(
        get(&report, "outputTriangles").as_f64(),
        Some(f64::from(triangles.length() / 3))
    );
    assert_eq!(get(&report, "lambda").as_f64(), Some(0.2));
    assert_eq!(get(&get(&report, "topology"), "preserved"), JsValue::TRUE);
    // Default parameters when none are given.
    let default = wasm::remesh(&p, &i, &s, JsValue::UNDEFINED, None).unwrap();
    assert_eq!(get(&get(&default, "report"), "lambda").as_f64(), Some(0.02));
    // Without `verify` there is no verdict; with it alone, the same defaults, checked.
    assert!(get(&default, "verification").is_undefined());
    let checked = verified(wasm::remesh(&p, &i, &s, verifying("{}"), None).unwrap());
    assert_eq!(
        get(&get(&checked, "report"), "outputVertices"),
        get(&get(&default, "report"), "outputVertices")
    );
}

#[wasm_bindgen_test]
fn progress_reaches_the_callback_and_false_stops_the_run() {
    let (p, i, s) = cube();
    let seen = js_sys::Array::new();
    let make_recorder =
        js_sys::Function::new_with_args("seen", "return (p) => { seen.push(p); return true; };");
    let record: js_sys::Function = make_recorder
        .call1(&JsValue::NULL, &seen)
        .unwrap()
        .dyn_into()
        .unwrap();
    let full =
        verified(wasm::remesh(&p, &i, &s, verifying(r#"{"lambda": 0.05}"#), Some(record)).unwrap());
    assert!(seen.length() > 0, "the callback was never called");
    let first = seen.get(0);
    assert!(get(&first, "phase").as_string().is_some());
    assert!(get(&first, "vertices").as_f64().unwrap() >= 1.0);

    let stop = js_sys::Function::new_no_args("return false;");
    // Stopped early, the output is unconverged and its report must still tell the truth.
    let stopped =
        verified(wasm::remesh(&p, &i, &s, verifying(r#"{"lambda": 0.05}"#), Some(stop)).unwrap());
    let report = get(&stopped, "report");
    assert_eq!(get(&report, "converged"), JsValue::FALSE);
    let vertices = |out: &JsValue| get(&get(out, "report"), "outputVertices").as_f64().unwrap();
    assert!(vertices(&stopped) < vertices(&full));
}

#[wasm_bindgen_test]
fn an_exception_in_the_callback_stops_the_run_and_is_rethrown() {
    let (p, i, s) = cube();
    let throw = js_sys::Function::new_no_args("throw new RangeError('from the callback');");
    let error = wasm::remesh(&p, &i, &s, JsValue::UNDEFINED, Some(throw)).unwrap_err();
    assert!(error.is_instance_of::<js_sys::RangeError>(), "{error:?}");
}

#[wasm_bindgen_test]
fn remesh_errors_carry_the_crate_codes() {
    let (p, i, s) = cube();
    let open = &i[4..];
    let open_sizes = &s[1..];
    let code = |r: Result<JsValue, JsValue>| code_of(r.unwrap_err());
    assert_eq!(
        code(wasm::remesh(&p, open, open_sizes, JsValue::UNDEFINED, None)),
        "BoundaryEdges"
    );
    assert_eq!(
        code(wasm::remesh(&p, &i, &s, params(r#"{"lambda": -1}"#), None)),
        "InvalidLambda"
    );
    assert_eq!(
        code(wasm::remesh(&p, &i, &s, params(r#"{"lambda": "x"}"#), None)),
        "InvalidOptions"
    );
    assert_eq!(
        code(wasm::remesh(
            &p,
            &i,
            &s,
            params(r#"{"stopAfter": "all"}"#),
            None
        )),
        "InvalidOptions"
    );
    assert_eq!(
        code(wasm::remesh(&p[..7], &i, &s, JsValue::UNDEFINED, None)),
        "VertexLayout"
    );
}

#[wasm_bindgen_test]
fn remesh_takes_feature_edges_as_typed_arrays_with_their_lines() {
    let (p, i, s) = cube();
    let with_edges = |edges: JsValue, lines: Option<&[u32]>| {
        let params = verifying(r#"{"lambda": 0.2, "features": true}"#);
        Reflect::set(&params, &"featureEdges".into(), &edges).unwrap();
        if let Some(lines) = lines {
            let lines: JsValue = Uint32Array::from(lines).into();
            Reflect::set(&params, &"featureEdgeLines".into(), &lines).unwrap();
        }
        wasm::remesh(&p, &i, &s, params, None)
    };
    // The diagonal 1–3 of the first quad (`f 1 4 3 2`, triangulated from its first corner):
    // an edge of the surface on a flat face; verified with it.
    let out = verified(with_edges(Uint32Array::from(&[0u32, 2][..]).into(), None).unwrap());
    let features = get(&get(&out, "report"), "features");
    assert_eq!(get(&features, "userEdges").as_f64(), Some(1.0));
    assert_eq!(get(&features, "featureEdges").as_f64(), Some(13.0));
    // A plain array works too; a pair off the surface names its OBJ line.
    let array: JsValue = js_sys::Array::of2(&0.into(), &6.into()).into();
    let error: js_sys::Error = with_edges(array, Some(&[21]))
        .unwrap_err()
        .dyn_into()
        .unwrap();
    assert_eq!(
        get(&error, "code").as_string().as_deref(),
        Some("FeatureEdgeNotOnSurface")
    );
    assert!(String::from(error.message()).contains("feature edge 1 (line 21)"));
    for bad in [
        JsValue::from_str("0 2"),
        Uint32Array::from(&[0u32][..]).into(),
    ] {
        assert_eq!(
            code_of(with_edges(bad, None).unwrap_err()),
            "InvalidFeatureEdges"
        );
    }
}
