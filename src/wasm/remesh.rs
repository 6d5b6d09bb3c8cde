//! The `remesh` export: typed arrays and a params object in, `{ positions, triangles, report }`
//! out, with progress reported to a JavaScript callback that may stop the run.
use super::arrays::{flat_positions, object, polygon_mesh, to_plain};
use super::error::js_error;
use crate::refine::{Params, Progress};
use js_sys::{Function, Uint32Array};
use wasm_bindgen::prelude::*;

/// Remeshes a closed polygonal surface given as flat buffers.
///
/// `params` is a plain object with the camelCase fields of `Params` (`lambda`, `maxVertices`,
/// `maxRadius`, `stopAfter`: `"manifold" | "topology" | "geometry"`, `weld`, `sizeFloor`,
/// `fillHoles`, `maxHoleEdges`, `maxSeconds`, `resolutionFloor`, `maxDistance`,
/// `maxDistanceRelative`, `targetVertices`, `features` (a boolean here; JS `'auto' | 'none'`),
/// `featureAngle`, and `featureEdges`: user feature edges as flat vertex pairs, a
/// `Uint32Array` or an array of ids, with `featureEdgeLines`, the OBJ line of each pair, when
/// known; read here like `inspect`'s, errors `"InvalidFeatureEdges"` and those of
/// `Params::feature_edges`);
/// missing fields take their defaults. `verify: true` (read here, not a `Params` field) checks
/// the output with the tests' invariant checker (`crate::verify_remeshed`) after the run and
/// adds `verification: { ok, message }` to the result. `on_progress`, when given, is called regularly with
/// `{ phase, vertices, inserted }`; returning `false` stops the run early (the report then
/// says `converged: false`), and an exception it throws stops the run and is rethrown.
///
/// Returns `{ positions: Float64Array, triangles: Uint32Array, report }`; errors carry the
/// codes of `Error::code` (input problems, `"InvalidLambda"`, ...) or `"InvalidOptions"`.
#[wasm_bindgen(js_name = remesh)]
pub fn remesh(
    positions: &[f64],
    face_indices: &[u32],
    face_sizes: &[u32],
    params: JsValue,
    on_progress: Option<Function>,
) -> Result<JsValue, JsValue> {
    let mesh = polygon_mesh(positions, face_indices, face_sizes)?;
    let verify = !params.is_undefined()
        && !params.is_null()
        && js_sys::Reflect::get(&params, &JsValue::from_str("verify")).is_ok_and(|v| v.is_truthy());
    let params = params_from_js(&params)?;
    let mut thrown: Option<JsValue> = None;
    let mut report_progress = |progress: &Progress| match &on_progress {
        None => true,
        Some(callback) => keep_going(callback, progress, &mut thrown),
    };
    let result = crate::remesh(&mesh, &params, &mut report_progress);
    if let Some(exception) = thrown {
        return Err(exception);
    }
    let out = result.map_err(|e| js_error(e.code(), &e.to_string()))?;
    let triangles: Vec<u32> = out.triangles.iter().flatten().copied().collect();
    let result = object(&[
        ("positions", flat_positions(&out.positions).into()),
        ("triangles", Uint32Array::from(&triangles[..]).into()),
        ("report", to_plain(&out.report)?),
    ]);
    if verify {
        let verdict = crate::verify_remeshed(&mesh, &params, &out);
        let verification = object(&[
            ("ok", verdict.is_ok().into()),
            ("message", verdict.err().unwrap_or_default().into()),
        ]);
        js_sys::Reflect::set(&result, &JsValue::from_str("verification"), &verification)?;
    }
    Ok(result)
}

/// `Params` from a plain object (`undefined`/`null`: all defaults), with its `featureEdges`
/// and `featureEdgeLines` (not serde fields: typed arrays).
fn params_from_js(params: &JsValue) -> Result<Params, JsValue> {
    if params.is_undefined() || params.is_null() {
        return Ok(Params::default());
    }
    let mut parsed: Params = serde_wasm_bindgen::from_value(params.clone())
        .map_err(|e| js_error("InvalidOptions", &format!("bad remesh parameters: {e}")))?;
    let ids = |name: &str| -> Result<Option<Vec<u32>>, JsValue> {
        let value = js_sys::Reflect::get(params, &JsValue::from_str(name))?;
        if value.is_undefined() || value.is_null() {
            return Ok(None);
        }
        if let Some(array) = value.dyn_ref::<Uint32Array>() {
            return Ok(Some(array.to_vec()));
        }
        if js_sys::Array::is_array(&value) {
            return Ok(Some(Uint32Array::new(&value).to_vec()));
        }
        Err(js_error(
            "InvalidFeatureEdges",
            &format!("{name} must be a Uint32Array or an array of vertex ids"),
        ))
    };
    let (pairs, lines) = (ids("featureEdges")?, ids("featureEdgeLines")?);
    if pairs.is_some() || lines.is_some() {
        parsed.feature_edges = super::exports::user_edges(pairs.as_deref(), lines.as_deref())?;
    }
    Ok(parsed)
}

/// Calls the progress callback; `false` (exactly) or an exception stops the run. The exception
/// is kept in `thrown` and rethrown once the run has returned.
fn keep_going(callback: &Function, progress: &Progress, thrown: &mut Option<JsValue>) -> bool {
    if thrown.is_some() {
        return false;
    }
    let argument = to_plain(progress).unwrap_or(JsValue::NULL);
    match callback.call1(&JsValue::NULL, &argument) {
        Ok(answer) => answer.as_bool() != Some(false),
        Err(exception) => {
            *thrown = Some(exception);
            false
        }
    }
}
