//! A target vertex count (`Params::target_vertices`): choose the size scale `s` of the density
//! criteria so that the *converged* output has about N vertices. No run is cut short: every
//! candidate is a whole run, so the result keeps every guarantee at its own `s`, and the
//! radius-edge bound `1 + 8λ` does not depend on `s` at all.
//!
//! # Prediction
//! Where the sizing criterion decides, triangles end with circumradius about `12λ·s·H`, and a
//! mesh of near-equilateral triangles of circumradius `ρ` has about `A / (2.6 ρ²)` vertices
//! (area `1.3 ρ²` per triangle, two triangles per vertex). So
//! `N(s) ≈ C · ∫_G dA / H² / (12λ s)²`, with `C` absorbing how far below the bound triangles end
//! ([`PREDICTION_CONSTANT`], measured). The first run uses this `s`.
//!
//! # Correction
//! The pole criterion, the radius-edge bound and topology recovery add vertices the prediction
//! does not see, so the count is corrected by a secant on `log N` against `log s` (slope
//! clamped to `[-3, -0.5]`, `-2` before two runs exist), for at most [`MAX_RUNS`] runs, stopping
//! as soon as a run lands within [`TOLERANCE`] of N. The run closest to N is returned; the
//! report lists the counts of all runs (`density.targetRuns`).

use super::sizing::SizingField;
use super::{run_once, Params, Progress, Remeshed};
use crate::surface::SurfaceOracle;
use std::sync::Arc;

/// `C` of the prediction (module docs): vertices per unit of `∫dA/H² / (12λs)²`.
pub const PREDICTION_CONSTANT: f64 = 0.8;
/// Whole runs at most.
pub const MAX_RUNS: usize = 4;
/// Accepted relative distance from the target (the issue asks ±5 %; we aim inside it).
pub const TOLERANCE: f64 = 0.03;

/// The size scale the prediction gives for `n` vertices.
pub fn predicted_scale(
    oracle: &SurfaceOracle,
    params: &Params,
    sizing: &SizingField,
    n: usize,
) -> f64 {
    let integral = sizing.inverse_square_integral(oracle.surface());
    let bound = 12.0 * params.lambda;
    clamp_scale((PREDICTION_CONSTANT * integral / n as f64).sqrt() / bound)
}

fn clamp_scale(s: f64) -> f64 {
    if s.is_finite() {
        s.clamp(0.01, 100.0)
    } else {
        1.0
    }
}

/// Remeshes with the size scale chosen for `n` output vertices (module docs).
pub fn remesh_to_target(
    oracle: &SurfaceOracle,
    params: &Params,
    sizing: &Arc<SizingField>,
    n: usize,
    on_progress: &mut dyn FnMut(&Progress) -> bool,
) -> Remeshed {
    let goal = n as f64;
    let mut scale = predicted_scale(oracle, params, sizing, n);
    let mut runs: Vec<(f64, usize)> = Vec::new();
    let mut best: Option<Remeshed> = None;
    loop {
        let p = Params {
            size_scale: scale,
            ..params.clone()
        };
        let out = run_once(oracle, &p, sizing, on_progress);
        let count = out.report.output_vertices;
        runs.push((scale, count));
        let cancelled = out.report.stop_reason == "cancelled";
        let off = |o: &Remeshed| (o.report.output_vertices as f64 / goal).ln().abs();
        if best.as_ref().map_or(true, |b| off(&out) < off(b)) {
            best = Some(out);
        }
        let error = (count as f64 / goal - 1.0).abs();
        if cancelled || error <= TOLERANCE || runs.len() >= MAX_RUNS || count == 0 {
            break;
        }
        // Secant on log N(log s) through the two most recent runs.
        let slope = match runs.len() {
            1 => -2.0,
            k => {
                let (s0, n0) = runs[k - 2];
                let (s1, n1) = runs[k - 1];
                let ds = (s1 / s0).ln();
                let dn = (n1.max(1) as f64 / n0.max(1) as f64).ln();
                if ds.abs() < 1e-12 || !(dn / ds).is_finite() {
                    -2.0
                } else {
                    (dn / ds).clamp(-3.0, -0.5)
                }
            }
        };
        let next = clamp_scale(scale * ((goal / count as f64).ln() / slope).exp());
        if next == scale {
            break; // at the end of the scale's range: nothing more to gain
        }
        scale = next;
    }
    let mut out = best.expect("at least one run");
    out.report.density.target_runs = runs.iter().map(|&(_, c)| c).collect();
    out
}
