//! A target vertex count (`Params::target_vertices`): choose the density so that the
//! *converged* output has about N vertices, spending them where G bends. No run is cut short:
//! every candidate converges (a whole run, or a converged state refined further, below), so the
//! result keeps every guarantee at its own settings, and the radius-edge bound `1 + 8λ` does
//! not depend on them at all.
//!
//! # What the search sets: the distance bound δ
//! For a given count the two-sided Hausdorff distance is smallest when the error is spread
//! evenly. A triangle of circumradius `r` on a surface of curvature `κ` strays about `κr²/2`
//! from it, so equal error means `r ∝ 1/√κ`; the sizing field `H` of [`super::sizing`]
//! grades by local feature size instead, `r ∝ H`, which is too coarse where G bends within a
//! large feature and too fine in thin flat parts. So the search calibrates the distance bound
//! δ of [`super::deviation`] (CGAL Mesh_3's `facet_distance`, probed more sharply), which
//! refines exactly where T strays from G, and keeps `H` only as a loose cap: the size scale is
//! fixed at [`SIZE_SLACK`] times the scale at which `H` alone would give N vertices (the old
//! prediction, `N(s) ≈ C_H · ∫_G dA / H² / (12λ s)²`), so `H` alone would give about
//! `N / SIZE_SLACK²`. Measured on the bunny at 30k vertices (`examples/bench_remesh_peers.py`):
//! Hausdorff 4.5e-4 of the diagonal with the distance bound against 1.85e-3 with `H` scaled to
//! the count.
//!
//! # Prediction of δ
//! On a smooth part, triangles end with `r ≈ √(2δ/κ)`, so `N ∝ ∫_G κ dA / δ`. Near a crease of G
//! of dihedral angle `φ` (G is piecewise flat: below its own edge length all its curvature sits
//! on its edges) a triangle of size `r` across the crease strays about `rφ/4`, refinement stops
//! at `r ∝ δ/φ` in a strip of width `∝ r` along the crease, and the count is again
//! `∝ |e| φ / δ` per edge. Both read the total bending `B = Σ_e |e| φ_e` over G's edges (twice the
//! integral of the absolute mean curvature, discretely). With feature protection the sharp
//! edges (`φ_e` at least the feature angle) are left out of `B`: their balls, sized for the
//! bound (`refine::deviation`, "Protected features"), resolve them, and counting them put the
//! first δ 5–7× too high on CSG parts. The radius-edge bound grades the mesh away from where δ refines, which
//! adds vertices faster than `1/δ`; measured, `N ≈ C_δ (B/δ)^k` with `k ≈ 1.3`
//! ([`DISTANCE_CONSTANT`], [`DISTANCE_EXPONENT`]), and the first run uses the `δ` it gives.
//!
//! # Correction
//! The radius-edge bound, `H` and topology recovery add vertices the prediction does not see,
//! so the count is corrected by a secant on `log N` against `log δ` (slope clamped to
//! `[-2, -0.5]`, `-k` before two steps exist), stopping as soon as a converged state lands
//! within [`TOLERANCE`] of N, at most [`MAX_STEPS`] steps. The converged state closest to N is
//! returned (an unconverged one only if none converged); the report lists the counts of all
//! steps (`density.targetRuns`), which of them continued the state before
//! (`density.targetContinued`), and the chosen bound (`density.maxDistance`). A user's own
//! distance bound caps δ.
//!
//! # Continuing instead of starting over
//! A tighter δ (or a smaller size scale) changes the geometry test alone: VEdge, Disk, FCycle
//! and VCell read only `Del Q` and G. So a state that converged at δ₀ still passes all of them at
//! δ₁ < δ₀, and [`super::driver::refine_further`] continues it: the samples that δ₁ can fail
//! are queued for the geometry test again and GeomRecov runs until all queues are empty, each
//! insertion queueing the changed cells for every test as in a whole run. Which samples: every
//! passing geometry test under a distance bound leaves, at its sample, upper bounds of its
//! umbrella's deviations and of its far points' distances, found on the way at no extra cost
//! ([`super::deviation::deviation_within`]: the distance to the hint triangle of G, or the
//! BVH's answer within the bound; `Refiner::deviation_upper`), valid until the sample's cell
//! changes (a triangle's record and a far point's cell change only with it); a sample whose
//! bounds are within δ₁ passes at δ₁ and is not queued (a smaller size scale queues every
//! sample). The final state passes every test of the paper at the final settings
//! (`refine::verify` checks it from scratch), and the result is deterministic (the sequence of
//! settings is). The same bounds let the report's `maxDeviation` measure only the triangles
//! that can raise the maximum ([`super::deviation::max_deviation`]; same value).
//!
//! Refinement only adds samples, so the search approaches N from below: the first run aims at
//! [`FIRST_AIM`]·N, [`FIRST_AIM_PROTECTED`]·N with features (the prediction is off by up to 3×
//! either way: high on a CAD model such as fandisk, low on smooth dense models whose local
//! slope is nearer `-1`), and each later step
//! aims at [`AIM`]·N: the second on a guessed slope (`-1` where N is at most G's vertex count,
//! [`SMOOTH_EXPONENT`]: G's facets then look smooth to T; `-k` where T will be finer), going at most
//! `log((1 + TOLERANCE)·N / count) / GUESS_SAFETY` in `log N` ([`GUESS_SAFETY`]: where the
//! output is finer than G the local slope reaches about `-1.4`), the later ones on the secant,
//! going at most `log((1 + TOLERANCE)·N / count) / SAFETY` ([`SAFETY`]: the slope steepens as δ
//! falls, by up to 1.3× between steps). Only a step that overshoots starts from scratch, at the
//! secant's δ between the last states below and above. From above the band the risk of a
//! wrong slope is the other way round — a slope shallower than the estimate lands above again,
//! another whole run — so such a step goes far enough to reach the band with a slope of
//! 1/[`RESTART_SAFETY`] of the estimate, landing in the band or below it, where the next step
//! continues (fandisk with features at 20k vertices: three whole runs, 24,729 → 21,351 →
//! 19,610, became two, 24,729 → 20,400; 5.40 → 4.35 CPU s).
//!
//! # With feature protection
//! The balls do not change along the search: they are sized for [`super::deviation::BALL_MARGIN`]
//! times the bound predicted for N and for `12λ·min(s, 1)·H` at the distance steps' size scale
//! ([`protection_params`]), so `remesh_surface` computes them once, with those settings
//! (`refine::protection::Prepared`; its failure is the typed error), and every step that starts
//! from scratch takes them. Each such start inserts the balls in BRIO order and computes the
//! dual table once after them and the initial sample (`Refiner::defer_duals`). The steps of
//! the size scale too (`Params::ball_scale`): before, a step from scratch at a scale below 1
//! computed its own balls, which `refine::verify` (recomputing them from the search's
//! settings) could not know. Measured on a
//! CSG gear at 20k vertices (callgrind, whole process, same steps and counts): 25.4 G
//! instructions before (protection twice 4.1 G, ball insertions with the table kept up 8.0 G,
//! refinement 12.2 G), 13.2 G after (protection 2.0 G, balls and initial sample 0.9 G,
//! refinement 9.5 G, of which the continuations 4.5 G). The search itself (three steps,
//! continued) is no longer the large part: a single run to the same count would save about
//! 1.6 G of the refinement's 9.5 G.
//!
//! # A time limit
//! `Params::max_seconds` bounds the whole search, not each step: every step gets what is left
//! of it. A step cut by the limit ends the search with that state (not converged, stop reason
//! "time limit"); a limit that runs out between steps ends it with the converged state so far,
//! whose stop reason is then "time limit" too (it is converged at its own settings, but the
//! search for N was cut). Either way the closest converged state is preferred, as above.
//!
//! # When δ does not bite
//! Where G is flat except at protected creases (a CAD box with features), no triangle deviates
//! from G by more than a rounding, so no δ adds a vertex: a distance step that leaves the count
//! where it was (within [`STALL`]) switches the search to the size scale `s` of `H` from that
//! state, keeping its δ: the next step, at the scale predicted for the first aim (below the
//! loose scale of the δ runs), continues it. Before, the search ran its six δ steps at one
//! count (a unit cube with features asked for 3,000 vertices gave 238).
//!
//! # When δ is out of reach
//! Near a crease of G the deviation falls only linearly with the size, so on a coarse G at a
//! high count the δ needed can ask for triangles below the size floor (the bunny, 3,674
//! triangles, at 500k vertices: δ = 3.5e-5 of the diagonal left 10k elements at the floor).
//! A δ run that leaves elements at the size floor switches the search to the size scale `s` of
//! `H` (`N(s)` predicted from `∫dA/H²`, secant with slope in `[-3, -0.5]`), which grades by
//! local feature size and converges at any density (the λ-halving figures of the README), and
//! keeps twice the failed δ as its distance bound (doubled again after a run that still
//! floors): H alone reads nothing of G's creases, and the bunny at 500k vertices by H alone was
//! 2.8× further from G than at 100k by δ. Its steps continue each other too (a smaller size
//! scale, the same kept δ). At most [`MAX_STEPS`] steps per knob and `MAX_STEPS + 2` in all.

use super::sizing::SizingField;
use super::state::Refiner;
use super::{finish_run, start_run, Params, Phase, Progress, Remeshed, Unfinished};
use crate::clock;
use crate::surface::{Surface, SurfaceOracle};
use std::sync::Arc;

/// `C_H` of the sizing field's prediction (module docs): vertices per unit of
/// `∫dA/H² / (12λs)²`.
pub const PREDICTION_CONSTANT: f64 = 0.8;
/// `C_δ` of the distance prediction (module docs): `N · (δ / B)^k`, measured.
pub const DISTANCE_CONSTANT: f64 = 0.0165;
/// `k` of the distance prediction: the measured slope of `log N` against `-log δ` (1 on a
/// smooth surface; the grading away from G's creases adds a little).
pub const DISTANCE_EXPONENT: f64 = 1.3;
/// `k` of a smooth surface (`N ∝ 1/δ`), planned on where the output is no finer than G.
pub const SMOOTH_EXPONENT: f64 = 1.0;
/// The size scale of a target run, over the scale at which `H` alone would give N vertices.
pub const SIZE_SLACK: f64 = 3.0;
/// Steps (whole runs or continuations) at most per knob; `MAX_STEPS + 2` in all.
pub const MAX_STEPS: usize = 6;
/// Accepted relative distance from the target (the issue asks ±5 %; we aim inside it).
pub const TOLERANCE: f64 = 0.04;
/// The relative distance from the target promised (a state this close is kept when the search
/// goes on from scratch).
pub const PROMISE: f64 = 0.05;
/// The share of the target the first run aims at: low, so that later steps continue it.
pub const FIRST_AIM: f64 = 0.4;
/// [`FIRST_AIM`] with feature protection. A whole run costs more there (its balls and the
/// dual table after them), and the prediction is as far off: fandisk's first run at 0.4·N
/// landed at 1.24 N (20k asked: 24,729), a second whole run followed. At 0.25·N it lands
/// below and is continued (fandisk at 5k and 20k: 1.61 → 0.96 and 4.07 → 2.18 CPU s; seven
/// other creased models within ±6 % at 5k and 20k; at 50k, where δ floors and the search
/// falls back to the size scale, a tee took 10.2 → 16.0 s on that chaotic path and a gear
/// 4.5 → 4.2).
pub const FIRST_AIM_PROTECTED: f64 = 0.25;
/// The share later steps aim at (inside the tolerance, below the target).
pub const AIM: f64 = 0.985;
/// A distance step that grows the count by less than this factor has stalled (module docs,
/// "When δ does not bite").
pub const STALL: f64 = 1.001;
/// How much shallower than estimated the slope may be on a step from above the band (which
/// starts from scratch, so landing above again costs a whole run): fandisk with features at
/// 20k vertices, from 24,729, measured 0.65 of the planned step and needed a third whole run.
pub const RESTART_SAFETY: f64 = 1.6;
/// How far a secant step's slope may be off: a step in `log N` is at most
/// `log((1 + TOLERANCE)·N / count) / SAFETY`, so that it stays below the band.
pub const SAFETY: f64 = 1.5;
/// [`SAFETY`] of the second step, planned on the guessed slope `-k` (the local slope reaches
/// about `-1.4` where the output is finer than G).
pub const GUESS_SAFETY: f64 = 1.15;

/// The size scale at which the sizing criterion alone gives about `n` vertices.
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

/// The total bending `B = Σ_e |e| φ_e` of G: every edge's length times the angle between the
/// normals of its two triangles (module docs). With feature protection (`features`, the feature
/// angle in degrees) the sharp edges, `φ_e ≥` that angle, are left out: their balls, not the
/// distance bound, resolve them.
pub fn total_bending(s: &Surface, features: Option<f64>) -> f64 {
    let sharp = features.map_or(f64::INFINITY, f64::to_radians);
    s.edges
        .iter()
        .zip(&s.edge_triangles)
        .filter(|(_, &[_, t1])| t1 != u32::MAX) // boundary edges of an open G bend nothing
        .map(|(&[a, b], &[t0, t1])| {
            let len = (s.positions[a as usize] - s.positions[b as usize]).length();
            let (n0, n1) = (
                s.triangle_normal(t0 as usize),
                s.triangle_normal(t1 as usize),
            );
            let angle = n0.cross(n1).length().atan2(n0.dot(n1));
            if angle.is_finite() && angle < sharp {
                len * angle
            } else {
                0.0
            }
        })
        .sum()
}

/// The distance bound the prediction gives for `n` vertices (module docs; `features` as in
/// [`total_bending`]).
pub fn predicted_distance(s: &Surface, n: usize, features: Option<f64>) -> f64 {
    let diag = s.bbox.diagonal();
    let d =
        total_bending(s, features) * (DISTANCE_CONSTANT / n as f64).powf(1.0 / DISTANCE_EXPONENT);
    if d.is_finite() && d > 0.0 {
        d.min(diag)
    } else {
        1e-3 * diag
    }
}

/// What a target run varies: the distance bound δ (first), or the size scale `s` of `H` (when
/// δ cannot be met above the size floor, see the module docs).
#[derive(Clone, Copy, PartialEq)]
enum Knob {
    Distance,
    Scale,
}

/// The current state of a search: a run, maybe continued, with the settings it ended at.
struct Chain<'a> {
    run: Unfinished<'a>,
    params: Params,
}

/// The output vertex count of a refinement state: the samples on a restricted facet (what
/// [`super::output::extract`] keeps).
fn output_count(r: &Refiner) -> usize {
    let mut seen = vec![false; r.sample_triangle.len()];
    let mut count = 0;
    for f in r.duals.iter() {
        for v in f.vertices {
            if !std::mem::replace(&mut seen[v as usize], true) {
                count += 1;
            }
        }
    }
    count
}

/// Whether the converged state of `chain` can be refined further to `p` (module docs): only a
/// tighter distance bound and size scale, everything else as it was.
fn continues(chain: &Chain, p: &Params) -> bool {
    let q = &chain.params;
    let bound = |x: &Params| x.max_distance.unwrap_or(f64::INFINITY);
    chain.run.report.converged
        && chain.run.report.last_phase == Phase::Geometry.name()
        && p.size_scale <= q.size_scale
        && bound(p) <= bound(q)
}

/// The size scale of the distance knob's steps: [`SIZE_SLACK`] times the one at which `H`
/// alone gives `n` vertices.
fn loose_scale(oracle: &SurfaceOracle, params: &Params, sizing: &SizingField, n: usize) -> f64 {
    clamp_scale(SIZE_SLACK * predicted_scale(oracle, params, sizing, n))
}

/// The settings the protection of a search for `n` vertices is computed with (those of its
/// distance steps, which read `12λ·min(s, 1)` and the balls' bound): what `remesh_surface`
/// protects G with once, for every step ([`super::protection::Prepared`]).
pub fn protection_params(
    oracle: &SurfaceOracle,
    params: &Params,
    sizing: &SizingField,
    n: usize,
) -> Params {
    Params {
        size_scale: loose_scale(oracle, params, sizing, n),
        ball_distance: super::deviation::ball_distance(oracle.surface(), params),
        ..params.clone()
    }
}

/// Remeshes with the distance bound chosen for `n` output vertices (module docs).
pub fn remesh_to_target(
    oracle: &SurfaceOracle,
    params: &Params,
    sizing: &Arc<SizingField>,
    prepared: Option<&super::protection::Prepared>,
    n: usize,
    on_progress: &mut dyn FnMut(&Progress) -> bool,
) -> Remeshed {
    let goal = n as f64;
    let diag = oracle.surface().bbox.diagonal();
    let cap = params.distance_bound(diag);
    let loose = loose_scale(oracle, params, sizing, n);
    let mut knob = Knob::Distance;
    let protected = params.features.then_some(params.feature_angle);
    let first_aim = match protected {
        Some(_) => FIRST_AIM_PROTECTED,
        None => FIRST_AIM,
    };
    let mut x = predicted_distance(oracle.surface(), aimed(n, first_aim), protected);
    // The distance bound kept in the runs of the size scale: twice the last one that floored.
    let mut relaxed = f64::INFINITY;
    // (knob, value, count, continued) of every step; the secant reads the current knob's.
    let mut runs: Vec<(Knob, f64, usize, bool)> = Vec::new();
    let mut chain: Option<Chain> = None;
    // A finished state kept when a chain that already met the target ±PROMISE was dropped.
    let mut kept: Option<Remeshed> = None;
    let rank = |count: usize, converged: bool| (!converged, (count as f64 / goal).ln().abs());
    // The user's time limit bounds the whole search: each step gets what is left of it.
    let deadline = params.max_seconds.map(|t| clock::now() + t);
    // Every step's balls are those of the search's aim, whatever its path (`refine::deviation`).
    let balls = super::deviation::ball_distance(oracle.surface(), params);
    let mut timed_out;
    loop {
        let max_seconds = deadline.map(|d| (d - clock::now()).max(0.0));
        let p = match knob {
            Knob::Distance => Params {
                size_scale: loose,
                max_distance: Some(cap.map_or(x, |c| c.min(x))),
                max_distance_relative: None,
                max_seconds,
                ball_distance: balls,
                ball_scale: Some(loose),
                ..params.clone()
            },
            Knob::Scale => Params {
                size_scale: x,
                max_distance: Some(cap.map_or(relaxed, |c| c.min(relaxed))),
                max_distance_relative: None,
                max_seconds,
                ball_distance: balls,
                ball_scale: Some(loose),
                ..params.clone()
            },
        };
        let value = match knob {
            Knob::Distance => p.max_distance.unwrap_or(x),
            Knob::Scale => x,
        };
        let continued = chain.as_ref().is_some_and(|c| continues(c, &p));
        // Elements left at the size floor before this step (a continued state's count goes on).
        let floor_before = match &chain {
            Some(c) if continued => c.run.refiner.skipped.below_size_floor,
            _ => 0,
        };
        if continued {
            let c = chain.as_mut().expect("a chain to continue");
            let same_scale = p.size_scale == c.params.size_scale;
            super::driver::refine_further(
                &mut c.run.refiner,
                &p,
                same_scale,
                on_progress,
                &mut c.run.report,
            );
            c.params = p;
        } else {
            if let Some(old) = chain.take() {
                let count = output_count(&old.run.refiner);
                let converged = old.run.report.converged;
                let better = kept.as_ref().map_or(true, |k| {
                    rank(count, converged) < rank(k.report.output_vertices, k.report.converged)
                });
                if converged && better && (count as f64 / goal - 1.0).abs() <= PROMISE {
                    kept = Some(finish_run(old.run, &old.params, sizing));
                }
            }
            chain = Some(Chain {
                run: start_run(oracle, &p, sizing, prepared, on_progress),
                params: p,
            });
        }
        let c = chain.as_ref().expect("a chain");
        let count = output_count(&c.run.refiner);
        let report = &c.run.report;
        let converged = report.converged;
        runs.push((knob, value, count, continued));
        let cancelled = report.stop_reason == "cancelled";
        // δ refined down to the size floor (on a coarse G at a high count: creases): that δ is
        // out of reach, so the density comes from `H` instead.
        let floored = !converged && c.run.refiner.skipped.below_size_floor > floor_before;
        let error = (count as f64 / goal - 1.0).abs();
        let done = converged && error <= TOLERANCE;
        let steps = |k: Knob| runs.iter().filter(|r| r.0 == k).count();
        timed_out = report.stop_reason == "time limit";
        if cancelled || timed_out || done || runs.len() >= MAX_STEPS + 2 || count == 0 {
            break;
        }
        if deadline.is_some_and(|d| clock::now() >= d) {
            timed_out = true;
            break;
        }
        // δ no longer moves the count: G is flat wherever it is not protected (a CAD box with
        // its creases protected deviates by roundings), so the density has to come from `H`,
        // from this state on (a smaller size scale under the same bound continues it).
        let stalled = knob == Knob::Distance
            && converged
            && runs.len() >= 2
            && runs[runs.len() - 2].0 == Knob::Distance
            && count as f64 <= STALL * runs[runs.len() - 2].2 as f64;
        if stalled {
            knob = Knob::Scale;
            relaxed = value;
            x = predicted_scale(oracle, params, sizing, aimed(n, first_aim)).min(loose);
            continue;
        }
        if knob == Knob::Distance && (floored || steps(knob) >= MAX_STEPS) {
            if !floored {
                break;
            }
            knob = Knob::Scale;
            relaxed = (2.0 * value).min(diag);
            x = predicted_scale(oracle, params, sizing, aimed(n, FIRST_AIM));
            continue;
        }
        if knob == Knob::Scale && floored {
            relaxed = (2.0 * relaxed).min(diag);
        }
        if knob == Knob::Scale && steps(knob) >= MAX_STEPS {
            break;
        }
        // Secant on log N(log x) through the two most recent steps of this knob, aimed a
        // little below the goal so that the next step can continue this one.
        let (lo, hi, first) = match knob {
            Knob::Distance => (-2.0, -0.5, -guessed_exponent(oracle.surface(), n)),
            Knob::Scale => (-3.0, -0.5, -2.0),
        };
        let mine: Vec<(f64, usize)> = runs
            .iter()
            .filter(|r| r.0 == knob)
            .map(|r| (r.1, r.2))
            .collect();
        let slope = match mine.len() {
            1 => first,
            k => {
                let (x0, n0) = mine[k - 2];
                let (x1, n1) = mine[k - 1];
                let dx = (x1 / x0).ln();
                let dn = (n1.max(1) as f64 / n0.max(1) as f64).ln();
                if dx.abs() < 1e-12 || !(dn / dx).is_finite() {
                    first
                } else {
                    (dn / dx).clamp(lo, hi)
                }
            }
        };
        // The planned step in log N, short enough that a measured slope off by SAFETY still
        // lands below (1 + TOLERANCE)·N (the slope steepens as δ falls; the first guess, -k,
        // is steeper than measured on every model, module docs).
        let safety = if mine.len() == 1 {
            GUESS_SAFETY
        } else {
            SAFETY
        };
        // From above the band the next step starts from scratch, and the risk is the other
        // way round: a slope shallower than the estimate would land it above again (one more
        // whole run), so the step goes far enough to reach the band with a slope of
        // 1/RESTART_SAFETY of the estimate; it lands in the band or below it, where the step
        // after continues it.
        let band = ((1.0 + TOLERANCE) * goal / count as f64).ln();
        let limit = if band < 0.0 {
            band * RESTART_SAFETY
        } else {
            band / safety
        };
        let reach = (AIM * goal / count as f64).ln().min(limit);
        let step = (reach / slope).exp();
        let next = match knob {
            Knob::Distance => (value * step).min(diag),
            Knob::Scale => clamp_scale(value * step),
        };
        if knob == Knob::Distance && cap.is_some_and(|c| next >= c && value >= c) {
            break; // the user's bound already decides: nothing more to gain
        }
        if next == value {
            break; // at the end of the range: nothing more to gain
        }
        x = next;
    }
    let c = chain.expect("at least one run");
    let count = output_count(&c.run.refiner);
    let last_rank = rank(count, c.run.report.converged);
    let mut out = match kept {
        Some(k) if rank(k.report.output_vertices, k.report.converged) < last_rank => k,
        _ => finish_run(c.run, &c.params, sizing),
    };
    if timed_out {
        // The time limit ended the search: the result says so, and `converged` stays what
        // the returned state is (a converged state kept from an earlier step, or the last
        // one, cut by the limit or converged short of N).
        out.report.stop_reason = "time limit".into();
    }
    out.report.density.target_runs = runs.iter().map(|r| r.2).collect();
    out.report.density.target_continued = runs.iter().map(|r| r.3).collect();
    out.report.density.target_fallback = knob == Knob::Scale;
    out
}

/// The slope `k` the second step of the distance knob plans on (module docs): `1` where the
/// output will be no finer than G (G's facets then look smooth to T, and `N ∝ 1/δ` as on a
/// smooth surface), [`DISTANCE_EXPONENT`] where it will be finer (the grading away from G's
/// creases adds vertices faster).
fn guessed_exponent(s: &Surface, n: usize) -> f64 {
    if n <= s.positions.len() {
        SMOOTH_EXPONENT
    } else {
        DISTANCE_EXPONENT
    }
}

/// `n` scaled by `aim`, at least 1.
fn aimed(n: usize, aim: f64) -> usize {
    ((n as f64 * aim).round() as usize).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::DVec3;

    /// The box `[0, a]³`.
    fn cube(a: f64) -> Surface {
        Surface::box_between(DVec3::ZERO, DVec3::splat(a))
    }

    #[test]
    fn bending_of_a_cube_and_the_prediction_scale_with_it() {
        // Twelve edges of length a bent by π/2; the face diagonals are flat.
        for a in [1.0, 10.0] {
            let b = total_bending(&cube(a), None);
            let expected = 12.0 * a * std::f64::consts::FRAC_PI_2;
            assert!(
                (b - expected).abs() < 1e-9 * expected,
                "{b} against {expected}"
            );
        }
        // δ follows the model's units, and more vertices mean a smaller δ.
        let (d1, d10) = (
            predicted_distance(&cube(1.0), 1000, None),
            predicted_distance(&cube(10.0), 1000, None),
        );
        assert!((d10 / d1 - 10.0).abs() < 1e-9, "{d1} {d10}");
        assert!(predicted_distance(&cube(1.0), 4000, None) < d1);
    }
}
