//! Restricted Delaunay bookkeeping: which Delaunay facets are restricted to G, and what the
//! umbrella of a sample looks like.
//!
//! A Delaunay facet `t` of `Del Q` is *restricted* when its dual Voronoi edge meets G (the
//! edge-restricted Delaunay triangulation `EDel Q|_G` of Dey, Li and Ray, section 2). For every
//! facet we keep the intersections of its dual with G ([`duals`]); they are computed once, when a
//! tetrahedron next to the facet is created, and dropped with it. Everything the refinement
//! tests — VEdge (a dual meeting G twice or tangentially), the umbrella `Δt_q` for Disk
//! ([`umbrella`]), the restricted triangles of GeomRecov and the output T — reads this table.
//! The poles `q+`, `q-` of a Voronoi cell, which GeomRecov needs, are found in [`poles`].

pub mod duals;
pub mod poles;
pub mod umbrella;

pub use duals::{DualHit, DualTable};
