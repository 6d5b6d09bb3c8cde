//! The refinement state: the tetrahedralization of the sample Q, the dual table, the queues, and
//! the one operation that changes them — inserting a point of G. It keeps the circumcentres of
//! the tetrahedra per slot (computed on first use, reset for the slots an insertion creates),
//! read by the cell and facet clips, and per sample the candidate triangles of its next cell
//! clip: those that met the cell at its last clip, or for a cell never clipped, its list from
//! one pass over G's triangles for all cells at once ([`super::rvd`], run before the final batch
//! of clips), so that a clip asks the BVH only when neither exists.

use super::queues::{Queues, Test};
use super::report::{Insertions, Skipped};
use crate::delaunay::{Delaunay, InsertError, Insertion, StarScratch, TetId, VertexId, INFINITE};
use crate::geom::{Aabb, DVec3};
use crate::restricted::DualTable;
use crate::surface::halfspace::HalfSpace;
use crate::surface::{CellClip, ClipScratch, SurfaceOracle};

/// True when cell clips can run on the thread pool (feature `parallel`, native builds).
pub const PARALLEL: bool = cfg!(all(feature = "parallel", not(target_arch = "wasm32")));

/// What a test asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// The test passes at this sample.
    Pass,
    /// Insert `point` (on G, in `triangle`); `size` is the size of the bad element (the distance
    /// of the point from the sample, or the circumradius of the bad triangle), compared with the
    /// size floor.
    Insert {
        /// The point of G to insert.
        point: DVec3,
        /// A triangle of G containing it.
        triangle: u32,
        /// Size of the bad element.
        size: f64,
    },
    /// The test fails but found no point to insert.
    NoPoint,
}

/// Why an insertion did not happen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refusal {
    /// The element is below the size floor.
    BelowFloor,
    /// The point coincides with an existing sample.
    TooClose,
    /// Feature protection: the point lies in the closed protecting ball of the sample it was
    /// asked for at (see `refine::protection`); it would be hidden.
    InsideBall,
    /// An old vertex was hidden by an insertion (an internal error,
    /// `Refiner::internal_error`).
    Hidden,
}

/// Everything the refinement works on.
pub struct Refiner<'a> {
    /// The input surface and its queries.
    pub oracle: &'a SurfaceOracle,
    /// `Del Q`.
    pub dt: Delaunay,
    /// Dual intersections of every facet.
    pub duals: DualTable,
    /// Samples whose cells changed, per test.
    pub queues: Queues,
    /// A triangle of G containing each sample, by vertex id (index 0, the infinite vertex, unused).
    pub sample_triangle: Vec<u32>,
    /// Cached `G ∩ V_q` per sample; `None` once the cell changed.
    pub cells: Vec<Option<CellClip>>,
    /// Per sample, a superset of the triangles of G meeting its cell: those that met it when it
    /// was last clipped (cells only shrink). Without balls `None` until the first clip, which
    /// asks the BVH with the box of the cell's Voronoi vertices: the neighbours' lists are no
    /// help there, since in GeomRecov they are themselves stale (cells are clipped last, see
    /// `queues`), and their union grows with every generation. With balls a new sample inherits
    /// the union trimmed by its bisectors (`Refiner::inherited_meeting`), which its first
    /// clip is run among: under a distance bound the far-point test clips every new cell at
    /// its first geometry test, so the unions stay short.
    pub meeting: Vec<Option<Vec<u32>>>,
    /// Per sample never clipped, a superset of the triangles of G meeting its cell from the
    /// last pass of [`super::rvd::cell_candidates`] over all cells ([`Refiner::fill_cell_lists`]),
    /// taken by its first clip instead of the BVH search; `None` otherwise. Kept apart from
    /// `meeting`, which the distance test reads as the triangles that did meet the cell.
    pub candidates: Vec<Option<Vec<u32>>>,
    /// Samples with neither a `meeting` nor a `candidates` list: their next clip would ask the
    /// BVH ([`Refiner::wants_cell_lists`]).
    unlisted: usize,
    /// Per sample, whether its `meeting` list is the one its insertion inherited (feature
    /// protection, `Refiner::inherited_meeting`) rather than a clip's: such a cell has not
    /// been clipped yet.
    pub meeting_inherited: Vec<bool>,
    /// Per sample, whether its cached cell was clipped among a candidate list rather than the
    /// BVH's candidates ([`Refiner::recheck_listed_cells`]).
    pub clipped_among_list: Vec<bool>,
    /// Marks per triangle of G for [`Refiner::inherited_meeting`] (all false between calls).
    inherit_seen: std::cell::Cell<Vec<bool>>,
    /// Cached pole distance `h_q` per sample; NaN once the cell changed.
    pub pole_h: Vec<f64>,
    /// Per sample, upper bounds of the deviations of its umbrella's triangles and of its far
    /// points' distances from the umbrella, found by its last passing geometry test under a
    /// distance bound (`refine::deviation::deviation_within`); NaN once the cell changed. A
    /// tighter bound can fail only the samples above it (`driver::refine_further`).
    pub deviation_upper: Vec<[f64; 2]>,
    /// Insertions per test.
    pub insertions: Insertions,
    /// Elements left bad.
    pub skipped: Skipped,
    /// Per sample, the tests left failing there, one bit per [`super::queues::Test`] (cleared when its cell
    /// changes).
    pub left_bad: Vec<u8>,
    /// Elements smaller than this are left bad.
    pub floor: f64,
    /// Points closer than this to a sample are not inserted.
    pub close: f64,
    /// G's local edge length on each of its triangles (`sizing::resolution_scale`).
    pub triangle_scale: Vec<f64>,
    /// The sizing field `H` of GeomRecov (`refine::sizing`), when the run uses one.
    pub sizing: Option<std::sync::Arc<super::sizing::SizingField>>,
    /// The absolute distance bound of GeomRecov (`refine::deviation`), if any.
    pub distance_bound: Option<f64>,
    /// Feature protection (`refine::protection`): the features and balls of the run.
    pub protection: Option<super::protection::RunProtection>,
    /// Per ball of `protection`, its vertex id (in ball order).
    pub ball_vertices: Vec<VertexId>,
    /// Per vertex id, the index of its ball in `protection` (`u32::MAX`: not a ball; the
    /// ids past the end are no balls either).
    pub ball_of: Vec<u32>,
    /// An internal error that stopped the run (`HiddenVertex`: a vertex was hidden, which the
    /// protection conditions exclude), with its message.
    pub internal_error: Option<String>,
    /// While true, insertions leave the dual table alone ([`Refiner::defer_duals`]); it is
    /// computed once for the whole triangulation by [`Refiner::compute_duals`].
    deferred_duals: bool,
    insertion: Insertion,
    /// Circumcentres by tetrahedron slot, computed on first use (a finite tetrahedron is in the
    /// stars of four samples, each clipped about once); `x` is NaN until then. An insertion
    /// resets the slots it (re)creates, the only ones whose tetrahedron changes.
    centers: Vec<DVec3>,
    clip_scratch: ClipScratch,
    star_scratch: StarScratch,
    cell_scratch: CellScratch,
    /// Scratch: tetrahedra.
    pub tets: Vec<TetId>,
    /// Scratch: vertices.
    pub verts: Vec<VertexId>,
    /// Scratch: points.
    pub points: Vec<DVec3>,
}

impl<'a> Refiner<'a> {
    /// An empty sample on `oracle`'s surface with the given size floor (absolute).
    pub fn new(oracle: &'a SurfaceOracle, floor: f64) -> Refiner<'a> {
        let diag = oracle.surface().bbox.diagonal().max(f64::MIN_POSITIVE);
        Refiner {
            oracle,
            dt: Delaunay::new(),
            duals: DualTable::new(),
            queues: Queues::default(),
            sample_triangle: vec![u32::MAX],
            cells: vec![None],
            meeting: vec![None],
            candidates: vec![None],
            unlisted: 0,
            meeting_inherited: vec![false],
            clipped_among_list: vec![false],
            inherit_seen: Default::default(),
            pole_h: vec![f64::NAN],
            deviation_upper: vec![[f64::NAN; 2]],
            insertions: Insertions::default(),
            skipped: Skipped::default(),
            left_bad: vec![0],
            floor,
            close: diag * 1e-9,
            triangle_scale: super::sizing::resolution_scale(oracle.surface()),
            sizing: None,
            distance_bound: None,
            protection: None,
            ball_vertices: Vec::new(),
            ball_of: Vec::new(),
            internal_error: None,
            deferred_duals: false,
            insertion: Insertion::default(),
            centers: Vec::new(),
            clip_scratch: ClipScratch::default(),
            star_scratch: StarScratch::reused(),
            cell_scratch: CellScratch::reused(),
            tets: Vec::new(),
            verts: Vec::new(),
            points: Vec::new(),
        }
    }

    /// Feature protection with balls (`refine::topology`, per patch): makes every cell and
    /// facet clip of this refiner cut `W` and `F ∩ G` into the patches of `table`
    /// (`surface::patch_pieces`), and FCycle and VCell per patch.
    pub fn set_patch_table(&mut self, table: std::sync::Arc<crate::surface::PatchTable>) {
        self.clip_scratch.patch_table = Some(table.clone());
        self.cell_scratch.clip.patch_table = Some(table);
        self.cells.iter_mut().for_each(|c| *c = None);
    }

    /// The patch table of [`Refiner::set_patch_table`], if any.
    pub fn patch_table(&self) -> Option<&std::sync::Arc<crate::surface::PatchTable>> {
        self.clip_scratch.patch_table.as_ref()
    }

    /// Position of sample `v`.
    #[inline]
    pub fn position(&self, v: VertexId) -> DVec3 {
        self.dt.position(v)
    }

    /// Unit normal of G at sample `v` (of the triangle it was sampled on).
    pub fn normal(&self, v: VertexId) -> DVec3 {
        self.oracle
            .surface()
            .triangle_normal(self.sample_triangle[v as usize] as usize)
    }

    /// Fills `self.tets` with the tetrahedra incident to `q` ([`Delaunay::star_into`] with the
    /// refiner's visit stamps: no allocation).
    pub fn star(&mut self, q: VertexId) {
        self.dt.star_into(q, &mut self.star_scratch, &mut self.tets);
    }

    /// Fills `facets` with the umbrella of `q` (the restricted facets through it), read from
    /// the dual table's per-vertex lists ([`DualTable::umbrella`]); only a vertex those lists
    /// cannot describe costs a star walk. One umbrella serves VEdge, Disk and the geometry test.
    pub fn umbrella(&mut self, q: VertexId, facets: &mut Vec<crate::restricted::DualHit>) {
        if !self.duals.umbrella(q, facets) {
            self.star(q);
            crate::restricted::umbrella::umbrella(&self.dt, &self.duals, q, &self.tets, facets);
        } else if cfg!(debug_assertions) {
            // The per-vertex lists hold exactly the records a star walk finds.
            let mut walked = Vec::new();
            self.star(q);
            crate::restricted::umbrella::umbrella(
                &self.dt,
                &self.duals,
                q,
                &self.tets,
                &mut walked,
            );
            let key = |f: &crate::restricted::DualHit| f.vertices;
            let mut listed: Vec<_> = facets.iter().map(key).collect();
            let mut walked: Vec<_> = walked.iter().map(key).collect();
            listed.sort_unstable();
            walked.sort_unstable();
            debug_assert_eq!(listed, walked, "umbrella of {q}");
        }
    }

    /// Feature protection: true when sample `v` lies on the closure of `patch` — a ball
    /// bordering it, or a weight-0 sample in one of its triangles (such samples lie outside
    /// every ball, hence off the feature graph, inside one patch). Always true without
    /// protection.
    pub fn on_patch(&self, v: VertexId, patch: u32) -> bool {
        let Some(p) = &self.protection else {
            return true;
        };
        match self.ball_of.get(v as usize) {
            Some(&b) if b != u32::MAX => p.ball_patches[b as usize].binary_search(&patch).is_ok(),
            _ => p.triangle_patch[self.sample_triangle[v as usize] as usize] == patch,
        }
    }

    /// G's local edge length at the triangle of G that sample `v` lies in.
    pub fn input_edge(&self, v: VertexId) -> f64 {
        self.triangle_scale[self.sample_triangle[v as usize] as usize]
    }

    /// Inserts `point` (in G's triangle `triangle`) near sample `near`, updating the dual table
    /// and queueing every sample whose cell changed. Refuses points that coincide with a sample.
    pub fn insert(
        &mut self,
        point: DVec3,
        triangle: u32,
        near: Option<VertexId>,
    ) -> Result<VertexId, Refusal> {
        let hint = near.map(|v| self.dt.vertex_tet(v));
        if let Some(q) = near.filter(|_| self.dt.is_regular()) {
            if self.in_ball_near(point, q) {
                return Err(Refusal::InsideBall);
            }
        }
        if !self.dt.is_3d() && self.dt.num_vertices() > 0 {
            let nearest =
                self.dt
                    .nearest_vertex_with(point, hint, &mut self.star_scratch, &mut self.tets);
            if (self.dt.position(nearest) - point).length() <= self.close {
                return Err(Refusal::TooClose);
            }
        }
        // Once 3-dimensional, the too-close check reads the cavity (`Delaunay::insert_apart`):
        // no second walk, no star walks.
        match self
            .dt
            .insert_apart(point, hint, self.close, &mut self.insertion)
        {
            Ok(()) => {}
            Err(InsertError::Duplicate(_) | InsertError::NonFinite | InsertError::TooClose(_)) => {
                return Err(Refusal::TooClose)
            }
        }
        self.record_insertion(triangle)
    }

    /// Feature protection: true when `x` lies in the closed ball of `q` or of a ball among
    /// `q`'s Delaunay neighbours. A point the tests ask for at `q` lies in `q`'s power cell
    /// (only `q` can hold it, see `refine::protection`), one of the distance test's input
    /// vertices near it: a weight-0 point inside a ball whose cell is not empty would be
    /// hidden by a later insertion, so it is refused before (decided by the exact power
    /// comparison with the weight-0 point at `x`).
    fn in_ball_near(&mut self, x: DVec3, q: VertexId) -> bool {
        use crate::geom::power::{power_compare, WeightedPoint};
        use crate::geom::predicates::Sign;
        let inside = |dt: &Delaunay, v: VertexId| {
            v != INFINITE
                && dt.weight(v) > 0.0
                && power_compare(dt.weighted_point(v), WeightedPoint::unweighted(x), x)
                    != Sign::Positive
        };
        if inside(&self.dt, q) {
            return true;
        }
        self.star(q);
        self.tets.iter().any(|&t| {
            self.dt
                .tet_vertices(t)
                .into_iter()
                .any(|v| inside(&self.dt, v))
        })
    }

    /// Inserts the protecting ball of centre `c` (on G, in `triangle`) and weight `w` (its
    /// radius²) as a weighted point (`refine::protection`).
    pub fn insert_ball(&mut self, c: DVec3, w: f64, triangle: u32) -> Result<VertexId, Refusal> {
        match self
            .dt
            .insert_weighted_into(c, w, None, &mut self.insertion)
        {
            Ok(()) => {}
            Err(InsertError::Duplicate(_) | InsertError::NonFinite | InsertError::TooClose(_)) => {
                return Err(Refusal::TooClose)
            }
        }
        let result = self.record_insertion(triangle);
        if self.insertion.vertex_hidden {
            self.internal_error = Some(format!(
                "internal error: the protecting ball at {:?} was hidden by another",
                c.to_array()
            ));
            return Err(Refusal::Hidden);
        }
        result
    }

    /// The bookkeeping after `self.insertion`: the dual table, the per-sample arrays and the
    /// queues. A hidden vertex (the new one or an old one) stops the run with an internal
    /// error: the protection conditions exclude it (`refine::protection`).
    fn record_insertion(&mut self, triangle: u32) -> Result<VertexId, Refusal> {
        let v = self.insertion.vertex;
        if self.insertion.vertex_hidden {
            // The new point fell in a ball (a point not from `q`'s power cell, e.g. an input
            // vertex of the distance test): nothing changed but a dead id; refused.
            self.grow_per_sample(v);
            return Err(Refusal::InsideBall);
        }
        if !self.insertion.hidden.is_empty() {
            let which = self.insertion.hidden[0];
            self.internal_error = Some(format!(
                "internal error: vertex {which} at {:?} was hidden by a protecting ball",
                self.dt.position(which).to_array()
            ));
            self.grow_per_sample(v);
            // The triangulation changed: keep the tables consistent with it.
            self.refresh_after(v, triangle);
            return Err(Refusal::Hidden);
        }
        self.refresh_after(v, triangle);
        Ok(v)
    }

    /// Makes every per-sample array long enough to index vertex `v` (one place, so that no
    /// array is left shorter than the others).
    fn grow_per_sample(&mut self, v: VertexId) {
        let need = v as usize + 1;
        if self.sample_triangle.len() < need {
            self.sample_triangle.resize(need, u32::MAX);
            self.cells.resize(need, None);
            self.meeting.resize(need, None);
            self.candidates.resize(need, None);
            self.meeting_inherited.resize(need, false);
            self.clipped_among_list.resize(need, false);
            self.pole_h.resize(need, f64::NAN);
            self.deviation_upper.resize(need, [f64::NAN; 2]);
            self.left_bad.resize(need, 0);
        }
    }

    fn refresh_after(&mut self, v: VertexId, triangle: u32) {
        for &t in &self.insertion.created {
            if let Some(c) = self.centers.get_mut(t as usize) {
                *c = UNKNOWN_CENTER;
            }
        }
        if !self.deferred_duals {
            self.duals.forget_removed(&self.insertion.removed);
            self.duals
                .add_created(&self.dt, self.oracle, &self.insertion.created);
        }
        self.grow_per_sample(v);
        self.sample_triangle[v as usize] = triangle;
        self.meeting[v as usize] = self.inherited_meeting(v);
        self.meeting_inherited[v as usize] = self.meeting[v as usize].is_some();
        self.candidates[v as usize] = None;
        if self.meeting[v as usize].is_none() {
            self.unlisted += 1;
        }
        self.changed(v);
        for k in 0..self.insertion.boundary.len() {
            let b = self.insertion.boundary[k];
            if b != INFINITE {
                self.changed(b);
            }
        }
    }

    /// Feature protection: the candidate triangles of the new sample `v`'s power cell without
    /// clipping it, or `None` (then its first clip asks the BVH). The cell of `v` is covered by
    /// the cells its insertion cut, those of the cavity boundary `B` (a point of `V_v` had
    /// least power to some old vertex; `V_v` is the closure of its interior, whose points
    /// changed from a cell that shrank, so one of `B`), and cells only shrink: the union of
    /// the lists of `B` (each a superset of the triangles meeting its vertex's cell, the
    /// contract of [`Refiner::meeting`]) is one for `V_v` now and later. Trimmed of the
    /// triangles with all three corners outside one power bisector of `v` and a vertex of `B`
    /// (the same planes and `f64` values as the cell clip, which drops them as outside), the
    /// union stays about the size of one cell's list. The far-point test reads it instead of
    /// clipping the new cell (`refine::deviation`, "Protected features"; FCycle clips the cell
    /// once it has settled, among these triangles). Without balls, or without a distance
    /// bound (no far-point test: the unions would chain through GeomRecov until FCycle, +2.4 %
    /// instructions on fandisk at the default λ), the list starts as `None`, as before this
    /// was added: outputs with features off are unchanged.
    fn inherited_meeting(&self, v: VertexId) -> Option<Vec<u32>> {
        // The first vertex cut no cell: space was no one's.
        if !self.dt.is_regular()
            || self.distance_bound.is_none()
            || self.insertion.boundary.is_empty()
        {
            return None;
        }
        let mut list = Vec::new();
        let mut seen = self.inherit_seen.take();
        seen.resize(self.oracle.surface().triangles.len(), false);
        for &b in &self.insertion.boundary {
            let Some(theirs) = self.meeting[b as usize].as_deref() else {
                list.iter().for_each(|&t: &u32| seen[t as usize] = false);
                self.inherit_seen.set(seen);
                return None;
            };
            for &t in theirs {
                if !std::mem::replace(&mut seen[t as usize], true) {
                    list.push(t);
                }
            }
        }
        list.iter().for_each(|&t| seen[t as usize] = false);
        self.inherit_seen.set(seen);
        let (site, weight) = (self.dt.position(v), self.dt.weight(v));
        let planes: Vec<HalfSpace> = self
            .insertion
            .boundary
            .iter()
            .map(|&b| (self.dt.position(b), self.dt.weight(b)))
            .filter(|&(p, _)| p != site && p.is_finite())
            .map(|(p, w)| HalfSpace::power_bisector(site, weight, p, w))
            .collect();
        let s = self.oracle.surface();
        list.retain(|&t| {
            let c = s.corners(t as usize);
            !planes.iter().any(|h| c.iter().all(|&x| h.value(x) > 0.0))
        });
        list.sort_unstable();
        Some(list)
    }

    /// Stops keeping the dual table up to date: the insertions that follow (the protecting
    /// balls and the initial sample of a protected run, `driver::run_round`) change only `Del
    /// Q`, the per-sample arrays and the queues, until [`Refiner::compute_duals`]. The balls lie
    /// on G's feature curves, so while they are most of the sample their power cells are long
    /// and every facet's dual is a long segment crossing G many times; an insertion recomputes
    /// about thirty of them, so keeping the table up through the balls cost each of them ~1.5 M
    /// instructions (a gear with 4 k balls: a quarter of its target search).
    pub fn defer_duals(&mut self) {
        self.deferred_duals = true;
    }

    /// Computes the dual of every facet of the triangulation once (the table an incremental
    /// run would hold, up to the rounding the cavity-boundary shortcut of `restricted::duals`
    /// can change: G would have to pass within an ulp of a dual) and keeps it up to date from
    /// then on. No test has read the table since [`Refiner::defer_duals`]: the queues hold every
    /// sample inserted meanwhile, in insertion order, as they would have.
    pub fn compute_duals(&mut self) {
        if !std::mem::replace(&mut self.deferred_duals, false) {
            return;
        }
        let tets: Vec<TetId> = self.dt.tets().collect();
        self.duals = DualTable::new();
        self.duals.add_created(&self.dt, self.oracle, &tets);
    }

    fn changed(&mut self, v: VertexId) {
        self.cells[v as usize] = None;
        self.pole_h[v as usize] = f64::NAN;
        self.deviation_upper[v as usize] = [f64::NAN; 2];
        self.left_bad[v as usize] = 0;
        self.queues.push_all(v);
    }

    /// `G ∩ V_q`, cached until the cell changes.
    pub fn cell(&mut self, q: VertexId) -> CellClip {
        if let Some(c) = &self.cells[q as usize] {
            return c.clone();
        }
        let meeting = self.take_list(q);
        let (clip, list) = self.clip_of(q, meeting);
        self.meeting[q as usize] = Some(list);
        self.meeting_inherited[q as usize] = false;
        self.cells[q as usize] = Some(clip.clone());
        clip
    }

    /// [`clip_cell_of`] for `q` with the refiner's buffers and circumcentre cache (one copy of
    /// the generic clip for every caller: the package's size).
    fn clip_of(&mut self, q: VertexId, meeting: Option<Vec<u32>>) -> (CellClip, Vec<u32>) {
        let (dt, centers) = (&self.dt, &mut self.centers);
        let mut center = |t| cached_center(dt, centers, t);
        clip_cell_of(
            dt,
            self.oracle,
            q,
            meeting,
            &mut self.cell_scratch,
            &mut center,
        )
    }

    /// Feature protection: clips again, among the candidates of a flood of G (supersets, as
    /// the BVH's), every cached cell that was clipped among a `meeting` list; where the
    /// triangles meeting it differ, the new clip replaces the cached one and FCycle and VCell
    /// are queued again at the sample. Returns how many were queued. A list holds the
    /// triangles that met the cell at its last clip, and cells only shrink, but the clips are
    /// computed plane by plane in floating point: a triangle that touches the cell within a
    /// rounding can drop out of one clip and meet the next, smaller cell (nested cubes with a
    /// moved corner, fuzz finds: a piece of a patch
    /// was lost, so the cell passed VCell per patch with two pieces of it, which
    /// `refine::patch_check` found from scratch). So the per-patch tests of a converged
    /// protected run are those of the clips `refine::verify` computes
    /// (`refine::driver::settle_cells` runs this until it queues nothing).
    pub fn recheck_listed_cells(&mut self) -> usize {
        let mut count = 0;
        // Supersets of the triangles meeting every cell, from one flood of G through the
        // power diagram (`refine::rvd`), instead of a BVH search per cell (whole runs with
        // features at 20k vertices: fandisk −4.6 %, a CSG block −6.9 % instructions), when
        // enough cells are to be checked that one flood costs less (as for the final batch of
        // clips, `wants_cell_lists`; the cells clipped among a flood's lists are not).
        let to_check = self.clipped_among_list.iter().filter(|&&l| l).count();
        let floods = match to_check >= 512 && 4 * to_check >= self.dt.num_vertices() {
            true => super::rvd::cell_candidates(&self.dt, self.oracle, self.meeting.len()),
            false => None,
        };
        for q in 1..self.clipped_among_list.len() {
            if !std::mem::replace(&mut self.clipped_among_list[q], false) || self.cells[q].is_none()
            {
                continue;
            }
            // First the candidates beyond the list alone: the clip of each triangle does not
            // depend on the others, so when none of them meets the cell, the BVH's clip is
            // the cached one.
            let Some(listed) = self.meeting[q].clone() else {
                continue;
            };
            let beyond = floods.as_ref().and_then(|f| f.get(q)).map(|flood| {
                let mut rest = flood.clone();
                rest.retain(|t| listed.binary_search(t).is_err());
                rest
            });
            let meets = match beyond {
                Some(rest) => {
                    !rest.is_empty() && self.clip_of(q as VertexId, Some(rest)).0.triangles > 0
                }
                None => {
                    self.cell_scratch.clip.skip = listed;
                    self.clip_of(q as VertexId, None).0.triangles > 0
                }
            };
            if !meets {
                continue;
            }
            let (clip, list) = self.clip_of(q as VertexId, None);
            self.meeting[q] = Some(list);
            self.meeting_inherited[q] = false;
            self.cells[q] = Some(clip);
            self.queues.push(Test::FCycle, q as VertexId);
            self.queues.push(Test::VCell, q as VertexId);
            count += 1;
        }
        count
    }

    /// The candidate list of `q`'s next clip: the triangles that met its cell at its last clip,
    /// else its list from the last [`Refiner::fill_cell_lists`], else `None` (the BVH search).
    /// Marks the cell for the settle (`clipped_among_list`) when the list is a `meeting` one:
    /// a flood's list gives the BVH's clip bit for bit (`refine::rvd`), the triangles that
    /// met an earlier, larger cell only up to a rounding (`recheck_listed_cells`).
    fn take_list(&mut self, q: VertexId) -> Option<Vec<u32>> {
        let i = q as usize;
        let (list, from_meeting) = match self.meeting[i].take() {
            Some(l) => (Some(l), true),
            None => (self.candidates[i].take(), false),
        };
        self.clipped_among_list[i] = from_meeting;
        if list.is_none() {
            self.unlisted = self.unlisted.saturating_sub(1);
        }
        list
    }

    /// True when enough samples would ask the BVH at their next clip (at least a quarter of
    /// them, and 512) that one pass of [`Refiner::fill_cell_lists`] costs less: in GeomRecov
    /// the cell tests run last, so this is the final batch of clips of about every sample.
    /// Power cells and cells cut into patches too (the flood's lists are supersets there as
    /// well; fandisk `--features`: the same output, 6.985 → 6.908 G instructions).
    pub fn wants_cell_lists(&self) -> bool {
        self.unlisted >= 512 && 4 * self.unlisted >= self.dt.num_vertices()
    }

    /// Gives every sample without a `meeting` list the candidates of its cell from one pass
    /// over G's triangles ([`super::rvd::cell_candidates`]): supersets of the triangles meeting
    /// the cells, so the clips give the BVH search's answers.
    pub fn fill_cell_lists(&mut self) {
        let ids = self.meeting.len();
        let Some(lists) = super::rvd::cell_candidates(&self.dt, self.oracle, ids) else {
            return;
        };
        for (q, list) in lists.into_iter().enumerate() {
            if q > 0 && self.meeting[q].is_none() {
                self.candidates[q] = Some(list);
            }
        }
        self.unlisted = 0;
    }

    /// Clips the cells of the samples `qs` whose cached clip is stale, on the thread pool
    /// (feature `parallel`, native only; without it nothing is done and each cell is clipped
    /// when a test asks). The clips are read-only on `Del Q` and G and each is what
    /// [`Refiner::cell`] would compute (the candidate lists are supersets either way), so the
    /// answers do not depend on the batching; a cell that changes afterwards is re-clipped.
    pub fn prefetch_cells(&mut self, qs: &[VertexId]) {
        #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
        {
            use rayon::prelude::*;
            let stale: Vec<VertexId> = qs
                .iter()
                .copied()
                .filter(|&q| self.cells[q as usize].is_none())
                .collect();
            let jobs: Vec<(VertexId, Option<Vec<u32>>)> =
                stale.into_iter().map(|q| (q, self.take_list(q))).collect();
            let (dt, oracle) = (&self.dt, self.oracle);
            let table = self.clip_scratch.patch_table.clone();
            let done: Vec<(VertexId, CellClip, Vec<u32>)> = jobs
                .into_par_iter()
                .map_init(
                    || CellScratch::with_patches(table.clone()),
                    |scratch, (q, meeting)| {
                        let mut center = |t| dt.dual_center(t);
                        let (clip, list) =
                            clip_cell_of(dt, oracle, q, meeting, scratch, &mut center);
                        (q, clip, list)
                    },
                )
                .collect();
            for (q, clip, list) in done {
                self.cells[q as usize] = Some(clip);
                self.meeting[q as usize] = Some(list);
                self.meeting_inherited[q as usize] = false;
            }
        }
        #[cfg(not(all(feature = "parallel", not(target_arch = "wasm32"))))]
        let _ = qs;
    }

    /// `F ∩ G` for the Voronoi facet dual to the Delaunay edge `(q, p)`, whose ring of
    /// tetrahedra starts at `t` (a tetrahedron containing both).
    pub fn facet(&mut self, t: TetId, q: VertexId, p: VertexId) -> crate::surface::FacetClip {
        let (dt, centers) = (&self.dt, &mut self.centers);
        let buffers = FacetBuffers {
            ring: &mut self.tets,
            points: &mut self.points,
            scratch: &mut self.clip_scratch,
        };
        clip_facet_of(dt, self.oracle, [t, q, p], buffers, &mut |r| {
            cached_center(dt, centers, r)
        })
    }
}

/// The buffers of [`clip_facet_of`].
pub struct FacetBuffers<'b> {
    /// The ring of tetrahedra around the edge.
    pub ring: &'b mut Vec<TetId>,
    /// The positions of the ring's other vertices.
    pub points: &'b mut Vec<DVec3>,
    /// The clip's buffers (weights, patch table).
    pub scratch: &'b mut ClipScratch,
}

/// Sorts a clip's neighbour `points` by the lexicographic order of their positions
/// (`f64::total_cmp` per coordinate), and their power `weights` with them (empty when the
/// triangulation is not regular), so that the clip takes its planes in an order of the
/// geometry alone. An insertion sort: the lists are one cell's or facet's neighbours, a few
/// dozen, and a generic sort instantiated for them cost 3 KB of the package.
fn sort_planes(points: &mut [DVec3], weights: &mut [f64]) {
    let before = |a: DVec3, b: DVec3| {
        a.x.total_cmp(&b.x)
            .then(a.y.total_cmp(&b.y))
            .then(a.z.total_cmp(&b.z))
            .is_lt()
    };
    for i in 1..points.len() {
        let mut j = i;
        while j > 0 && before(points[j], points[j - 1]) {
            points.swap(j, j - 1);
            if !weights.is_empty() {
                weights.swap(j, j - 1);
            }
            j -= 1;
        }
    }
}

/// `F ∩ G` in `dt` for the (power) facet dual to the Delaunay edge `(q, p)`, whose ring of
/// tetrahedra starts at `t` (`[t, q, p]`); `center(t)` is the dual centre of a finite
/// tetrahedron (the refiner's cache, or `Delaunay::dual_center`).
pub fn clip_facet_of(
    dt: &Delaunay,
    oracle: &SurfaceOracle,
    [t, q, p]: [u32; 3],
    b: FacetBuffers,
    center: &mut impl FnMut(TetId) -> DVec3,
) -> crate::surface::FacetClip {
    dt.edge_ring(t, q, p, b.ring);
    let bounds = oracle.bounds();
    let mut fbox = Aabb::EMPTY;
    let mut unbounded = false;
    b.points.clear();
    // Power weights `[q, p, others…]` in a regular triangulation (power facets).
    let weights = &mut b.scratch.weights;
    weights.clear();
    let regular = dt.is_regular();
    if regular {
        weights.extend([dt.weight(q), dt.weight(p)]);
    }
    for &r in b.ring.iter() {
        for v in dt.tet_vertices(r) {
            if v == INFINITE {
                unbounded = true;
            } else if v != q && v != p {
                let pos = dt.position(v);
                if !b.points.contains(&pos) {
                    b.points.push(pos);
                    if regular {
                        weights.push(dt.weight(v));
                    }
                }
            }
        }
        if !dt.is_infinite(r) {
            let c = center(r);
            if c.is_finite() {
                fbox = fbox.include(c);
            } else {
                unbounded = true;
            }
        }
    }
    let fbox = if unbounded {
        bounds
    } else {
        fbox.intersection(bounds)
    };
    // The bounding planes in the order of the neighbours' positions, not of the ring (which
    // starts where the triangulation puts it): the same facet gets the same bits in any
    // triangulation of the same weighted points, as the cell clips do (`clip_cell_of`).
    let others = if regular { &mut weights[2..] } else { &mut [] };
    sort_planes(b.points, others);
    let (qp, pp) = (dt.position(q), dt.position(p));
    oracle.clip_facet(qp, pp, b.points, fbox, b.scratch)
}

/// Marks a slot of `Refiner::centers` not computed yet.
const UNKNOWN_CENTER: DVec3 = DVec3::new(f64::NAN, 0.0, 0.0);

/// The circumcentre of `t` from `centers` (computing and storing it on first use): the same
/// bits as `dt.circumcenter(t)`, which orders the corners canonically.
#[inline]
fn cached_center(dt: &Delaunay, centers: &mut Vec<DVec3>, t: TetId) -> DVec3 {
    let i = t as usize;
    if i >= centers.len() {
        centers.resize((i + 1).max(2 * centers.len()), UNKNOWN_CENTER);
    }
    let c = centers[i];
    if !c.x.is_nan() {
        return c;
    }
    let c = dt.dual_center(t);
    centers[i] = c;
    c
}

/// Buffers of one cell clip ([`clip_cell_of`]); one per thread in a parallel batch.
#[derive(Debug, Default)]
pub struct CellScratch {
    star: StarScratch,
    tets: Vec<TetId>,
    verts: Vec<VertexId>,
    points: Vec<DVec3>,
    clip: ClipScratch,
    /// Per vertex id, the `epoch` of the last clip that listed it as a neighbour.
    seen: Vec<u32>,
    epoch: u32,
}

impl CellScratch {
    /// Buffers for a caller that clips many cells (stamped star walks).
    pub fn reused() -> CellScratch {
        CellScratch {
            star: StarScratch::reused(),
            ..CellScratch::default()
        }
    }

    /// Buffers whose clips cut `W` into the patches of `table` (`surface::patch_pieces`).
    pub fn with_patches(table: Option<std::sync::Arc<crate::surface::PatchTable>>) -> CellScratch {
        let mut s = CellScratch::default();
        s.clip.patch_table = table;
        s
    }
}

/// `G ∩ V_q` in `dt`, and the triangles of G meeting it. `meeting` is a superset of the
/// triangles meeting the cell (those that met it at its last clip: cells only shrink), or
/// `None` for a first clip, which asks the BVH with the box of the cell's Voronoi vertices:
/// the neighbours' lists are no help, since in GeomRecov they are themselves stale (cells are
/// clipped last, see `queues`), and their union grows with every generation. `center(t)` is
/// the circumcentre of the finite tetrahedron `t` (the refiner's cache, or
/// `Delaunay::circumcenter` itself on the thread pool).
pub fn clip_cell_of(
    dt: &Delaunay,
    oracle: &SurfaceOracle,
    q: VertexId,
    meeting: Option<Vec<u32>>,
    s: &mut CellScratch,
    center: &mut impl FnMut(TetId) -> DVec3,
) -> (CellClip, Vec<u32>) {
    let site = dt.position(q);
    let bounds = oracle.bounds();
    // One pass over the incident tetrahedra gives both the neighbours (the bisector planes)
    // and the box of the cell's Voronoi vertices.
    dt.star_into(q, &mut s.star, &mut s.tets);
    s.verts.clear();
    let mut cell_box = Aabb::EMPTY.include(site);
    let mut unbounded = false;
    s.epoch = s.epoch.wrapping_add(1);
    if s.epoch == 0 {
        s.seen.fill(0);
        s.epoch = 1;
    }
    for &t in &s.tets {
        let vs = dt.tet_vertices(t);
        // Each neighbour once (a stamp per vertex id): the star lists each about four
        // times, and sorting them all was 1.7 % of a run.
        for &v in &vs {
            if v == q || v == INFINITE {
                continue;
            }
            let i = v as usize;
            if i >= s.seen.len() {
                s.seen.resize((i + 1).max(2 * s.seen.len()), 0);
            }
            if s.seen[i] != s.epoch {
                s.seen[i] = s.epoch;
                s.verts.push(v);
            }
        }
        if vs.contains(&INFINITE) {
            unbounded = true;
        } else {
            let c = center(t);
            if c.is_finite() {
                cell_box = cell_box.include(c);
            } else {
                unbounded = true;
            }
        }
    }
    s.points.clear();
    s.points.extend(s.verts.iter().map(|&v| dt.position(v)));
    // A power cell in a regular triangulation: the planes are power bisectors.
    s.clip.weights.clear();
    if dt.is_regular() {
        s.clip.weights.push(dt.weight(q));
        s.clip.weights.extend(s.verts.iter().map(|&v| dt.weight(v)));
    }
    // In the order of their positions, not their ids: the clip is computed plane by plane
    // in floating point, so the same cell in another triangulation of the same weighted
    // points (`refine::verify`'s rebuild numbers them otherwise) gets the same bits.
    let others = match s.clip.weights.is_empty() {
        true => &mut [][..],
        false => &mut s.clip.weights[1..],
    };
    sort_planes(&mut s.points, others);
    let cell_box = if unbounded {
        bounds
    } else {
        cell_box.intersection(bounds)
    };
    let mut list = Vec::new();
    let clip = match meeting {
        Some(candidates) => {
            oracle.clip_cell_among(site, &s.points, &candidates, &mut s.clip, &mut list)
        }
        None => oracle.clip_cell_tracked(site, &s.points, cell_box, &mut s.clip, &mut list),
    };
    (clip, list)
}
