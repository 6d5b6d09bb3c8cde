//! Geometry kernel: vectors, exact predicates, floating-point constructions, boxes.
//!
//! Everything that decides a combinatorial question (which side, inside a sphere or not) goes
//! through [`predicates`], which wraps Shewchuk's adaptive exact arithmetic from the `robust`
//! crate. Constructions (circumcenters, intersection points) are plain `f64` and live in
//! [`construct`]; their results are never fed back into a predicate that decides topology of the
//! tetrahedralization.
//!
//! [`power`] has the predicates of weighted points (power test, power bisector side) for the
//! regular triangulation of feature protection, over its own exact [`expansion`] arithmetic,
//! with a [`double_word`] second stage between the `f64` filter and the exact path (shared
//! with the in-sphere test's fallback).

pub mod aabb;
pub mod construct;
pub mod double_word;
pub mod expansion;
pub mod frame;
pub mod power;
pub mod predicates;

pub use aabb::Aabb;
pub use glam::DVec3;
