//! The JavaScript API as users call it, in headless Chromium: the package's real wrapper
//! (`js/api.js`) over this crate's wasm exports, driven by the shared JS checks
//! (`tests/npm/project/checks.js`, also run by the npm package test in Node and in a
//! vite-built page): every input shape, every error code, OBJ round trips, remesh output
//! invariants, progress and early stop.
#![cfg(target_arch = "wasm32")]

use delaunay_remesh::wasm;
use js_sys::{Float64Array, Object, Reflect, Uint32Array, Uint8Array};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen(module = "/js/api.js")]
extern "C" {
    #[wasm_bindgen(js_name = createApi)]
    fn create_api(core: &JsValue) -> JsValue;
}

#[wasm_bindgen(module = "/tests/npm/project/checks.js")]
extern "C" {
    fn run(api: &JsValue, fixtures: &JsValue) -> JsValue;
}

fn f64s(v: &JsValue) -> Vec<f64> {
    Float64Array::new(v).to_vec()
}

fn u32s(v: &JsValue) -> Vec<u32> {
    Uint32Array::new(v).to_vec()
}

fn set(object: &Object, name: &str, value: JsValue) {
    Reflect::set(object, &name.into(), &value).unwrap();
}

/// The wasm-bindgen exports as `js/index.js` sees them, rebuilt from the Rust functions.
fn core() -> JsValue {
    let core = Object::new();
    type Res<T> = Result<T, JsValue>;
    let parse =
        |bytes: JsValue| -> Res<JsValue> { wasm::parse_obj(&Uint8Array::new(&bytes).to_vec()) };
    set(
        &core,
        "parseObj",
        Closure::<dyn Fn(JsValue) -> Res<JsValue>>::new(parse).into_js_value(),
    );
    let write = |p: JsValue, i: JsValue, s: JsValue| -> Res<String> {
        wasm::write_obj_text(&f64s(&p), &u32s(&i), &u32s(&s))
    };
    set(
        &core,
        "writeObj",
        Closure::<dyn Fn(JsValue, JsValue, JsValue) -> Res<String>>::new(write).into_js_value(),
    );
    let inspect = |p: JsValue,
                   i: JsValue,
                   s: JsValue,
                   lines: JsValue,
                   weld: bool,
                   angle: JsValue,
                   edges: JsValue,
                   edge_lines: JsValue|
     -> Res<JsValue> {
        let given = |v: &JsValue| (!v.is_undefined() && !v.is_null()).then(|| u32s(v));
        let (p, i, s) = (f64s(&p), u32s(&i), u32s(&s));
        let (lines, edges, edge_lines) = (given(&lines), given(&edges), given(&edge_lines));
        wasm::inspect(&p, &i, &s, lines, weld, angle.as_f64(), edges, edge_lines)
    };
    type Inspect =
        dyn Fn(JsValue, JsValue, JsValue, JsValue, bool, JsValue, JsValue, JsValue) -> Res<JsValue>;
    set(
        &core,
        "inspect",
        Closure::<Inspect>::new(inspect).into_js_value(),
    );
    set(
        &core,
        "version",
        Closure::<dyn Fn() -> String>::new(wasm::version).into_js_value(),
    );
    set(
        &core,
        "takePanicMessage",
        Closure::<dyn Fn() -> Option<String>>::new(wasm::take_panic_message).into_js_value(),
    );
    add_remesh(&core);
    add_formats(&core);
    core.into()
}

/// `parseMesh` and `writeMesh` as wasm-bindgen exports them (optional strings as `undefined`).
fn add_formats(core: &Object) {
    type Res<T> = Result<T, JsValue>;
    let parse = |bytes: JsValue, format: JsValue, name: JsValue| -> Res<JsValue> {
        wasm::parse_mesh(
            &Uint8Array::new(&bytes).to_vec(),
            format.as_string(),
            name.as_string(),
        )
    };
    set(
        core,
        "parseMesh",
        Closure::<dyn Fn(JsValue, JsValue, JsValue) -> Res<JsValue>>::new(parse).into_js_value(),
    );
    let write = |p: JsValue, i: JsValue, s: JsValue, format: String| -> Res<Uint8Array> {
        wasm::write_mesh_bytes(&f64s(&p), &u32s(&i), &u32s(&s), &format)
    };
    type Write = dyn Fn(JsValue, JsValue, JsValue, String) -> Res<Uint8Array>;
    set(
        core,
        "writeMesh",
        Closure::<Write>::new(write).into_js_value(),
    );
}

/// `remesh` as wasm-bindgen exports it: the progress callback is any function or nothing.
fn add_remesh(core: &Object) {
    type Res<T> = Result<T, JsValue>;
    let remesh =
        |p: JsValue, i: JsValue, s: JsValue, params: JsValue, progress: JsValue| -> Res<JsValue> {
            let progress = progress.dyn_into::<js_sys::Function>().ok();
            wasm::remesh(&f64s(&p), &u32s(&i), &u32s(&s), params, progress)
        };
    type Remesh = dyn Fn(JsValue, JsValue, JsValue, JsValue, JsValue) -> Res<JsValue>;
    set(
        core,
        "remesh",
        Closure::<Remesh>::new(remesh).into_js_value(),
    );
}

#[wasm_bindgen_test]
fn the_js_api_passes_the_shared_checks() {
    let api = create_api(&core());
    let fixtures = Object::new();
    set(
        &fixtures,
        "suzanne",
        include_str!("data/suzanne.obj").into(),
    );
    let result = run(&api, &fixtures.into());
    let failures: Vec<String> =
        js_sys::Array::from(&Reflect::get(&result, &"failures".into()).unwrap())
            .iter()
            .filter_map(|f| f.as_string())
            .collect();
    let checks = Reflect::get(&result, &"checks".into())
        .unwrap()
        .as_f64()
        .unwrap();
    assert!(
        failures.is_empty(),
        "{} of {checks} checks failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(checks >= 60.0, "only {checks} checks ran");
}

/// A trap of the wasm instance (what a panic becomes) reaches the caller as an `Error` with
/// code `"Panic"` and the panic message the hook kept, not as a bare `RuntimeError`.
#[wasm_bindgen_test]
fn a_trap_becomes_an_error_with_code_panic_and_the_message() {
    let core = Object::new();
    let trap = js_sys::Function::new_no_args("throw new WebAssembly.RuntimeError('unreachable')");
    set(&core, "parseObj", trap.into());
    let message = js_sys::Function::new_no_args("return 'panicked at src/x.rs:1:1: oops'");
    set(&core, "takePanicMessage", message.into());
    let api = create_api(&core.into());
    let parse = js_sys::Function::from(Reflect::get(&api, &"parseObj".into()).unwrap());
    let error = parse.call1(&JsValue::NULL, &"v 0 0 0".into()).unwrap_err();
    let error: js_sys::Error = error.dyn_into().expect("an Error");
    assert_eq!(Reflect::get(&error, &"code".into()).unwrap(), "Panic");
    let text = String::from(error.message());
    assert!(text.contains("oops") && text.contains("bug"), "{text}");
}
