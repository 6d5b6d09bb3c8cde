//! The wasm test harness itself: these tests run in headless Chromium (not Node), with the
//! module's start function (the panic hook) run and its exports callable.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn runs_in_a_browser_page_with_a_document() {
    let global = js_sys::global();
    let has_document = js_sys::Reflect::has(&global, &"document".into()).unwrap();
    assert!(
        has_document,
        "the wasm tests must run in a browser page, not in Node"
    );
    let agent = js_sys::Reflect::get(&global, &"navigator".into())
        .and_then(|navigator| js_sys::Reflect::get(&navigator, &"userAgent".into()))
        .unwrap()
        .as_string()
        .unwrap();
    assert!(
        agent.contains("Chrome"),
        "user agent {agent:?} is not Chromium's"
    );
}

#[wasm_bindgen_test]
fn version_matches_the_crate() {
    assert_eq!(delaunay_remesh::wasm::version(), env!("CARGO_PKG_VERSION"));
}
