//! Filling one piece of a polyline (between two anchor balls) with protecting balls: two
//! fronts march towards each other, the one with the smaller ball first, and close with a
//! join ball or by meeting (see the module docs of `protect`).

use super::geometry::{ball_segment_interval, Geometry, Loc};
use super::{Home, Place, ProtectParams};
use crate::geom::DVec3;

/// A piece: segments `first .. first + count` (cyclic on loops) of polyline `poly`.
#[derive(Clone, Copy, Debug)]
pub struct Piece {
    pub poly: usize,
    pub first: usize,
    pub count: usize,
}

/// A ball of a front, at piece coordinate `s` (`s = j + u`: segment `first + j` at `u`).
#[derive(Clone, Copy, Debug)]
pub struct Front {
    pub s: f64,
    pub x: DVec3,
    pub r: f64,
}

/// What the march reads.
pub struct March<'g, 'a> {
    pub geo: &'g Geometry<'a>,
    pub piece: Piece,
    pub params: &'g ProtectParams,
    pub sizing: Option<&'g dyn Fn(Place) -> f64>,
    /// The shrink factor of the piece's polyline (`protect_shrunk`): the bound is multiplied
    /// by it.
    pub scale: f64,
    /// Radii at or below this count as none (`Geometry::tiny`).
    pub floor: f64,
}

impl March<'_, '_> {
    /// The location of piece coordinate `s`.
    pub fn loc(&self, s: f64) -> Loc {
        let n = self.geo.seg_count(self.piece.poly);
        let j = (s.floor().max(0.0) as usize).min(self.piece.count - 1);
        Loc {
            poly: self.piece.poly,
            seg: (self.piece.first + j) % n,
            u: (s - j as f64).clamp(0.0, 1.0),
        }
    }

    pub fn home(&self, s: f64) -> Home {
        let l = self.loc(s);
        Home::Polyline {
            polyline: l.poly,
            segment: l.seg,
            u: l.u,
        }
    }

    fn x(&self, s: f64) -> DVec3 {
        self.geo.point(self.loc(s))
    }

    fn bound(&self, s: f64) -> f64 {
        self.geo
            .radius_bound(&self.home(s), self.params, self.sizing)
            * self.scale
    }

    /// Whether the arc from `p` to `q` (`p.s < q.s`) lies in the union of their balls.
    fn covered(&self, p: &Front, q: &Front) -> bool {
        let j0 = p.s.floor() as usize;
        let j1 = (q.s.ceil() as usize).min(self.piece.count).max(j0 + 1);
        for j in j0..j1 {
            let loc = self.loc(j as f64);
            let [a, b] = self.geo.segment(loc.poly, loc.seg);
            let lo = (p.s - j as f64).max(0.0);
            let hi = (q.s - j as f64).min(1.0);
            if lo >= hi {
                continue;
            }
            let ints = [
                ball_segment_interval(p.x, p.r, a, b),
                ball_segment_interval(q.x, q.r, a, b),
            ];
            if !covers(lo, hi, &ints) {
                return false;
            }
        }
        true
    }

    /// Consecutive balls `p` before `q`: overlapping, neither containing the other's centre,
    /// covering the arc between them.
    fn consecutive(&self, p: &Front, q: &Front) -> bool {
        let d = (p.x - q.x).length();
        d < p.r + q.r && d > p.r.max(q.r) && self.covered(p, q)
    }

    /// Fills the piece between anchors `a` (at `s = 0`) and `b` (at `s = count`); returns the
    /// balls between them in order.
    /// Errors: `None` beyond `budget` balls, else why no ball fits.
    pub fn fill(&self, a: Front, b: Front, budget: usize) -> Result<Vec<Front>, Option<String>> {
        let mut fa = vec![a];
        let mut fb = vec![b];
        loop {
            if fa.len() + fb.len() - 2 > budget {
                return Err(None);
            }
            let (a, b) = (*fa.last().unwrap(), *fb.last().unwrap());
            let a2 = fa.len().checked_sub(2).map(|i| fa[i]);
            let b2 = fb.len().checked_sub(2).map(|i| fb[i]);
            if self.closes(&a, &b, a2.as_ref(), b2.as_ref()) {
                break;
            }
            let g = (a.x - b.x).length() - a.r - b.r;
            let m = a.r.min(b.r);
            if g > 0.0 && g <= 0.5 * m {
                if let Some(c) = self.join(&a, &b, g, m) {
                    if self.consecutive(&a, &c)
                        && self.closes(&c, &b, Some(&a), b2.as_ref())
                        && a2.map_or(true, |p| disjoint(&p, &c))
                    {
                        fa.push(c);
                        break;
                    }
                }
            }
            let forward_first = a.r <= b.r;
            let mut stepped = false;
            for forward in [forward_first, !forward_first] {
                let n = match forward {
                    true => self.step(&fa, &fb, true),
                    false => self.step(&fb, &fa, false),
                };
                if let Some(n) = n {
                    match forward {
                        true => fa.push(n),
                        false => fb.push(n),
                    }
                    stepped = true;
                    break;
                }
            }
            if !stepped {
                return Err(Some(format!(
                    "no protecting ball fits between s = {:.6} and s = {:.6}",
                    a.s, b.s
                )));
            }
        }
        fb.remove(0);
        fa.remove(0);
        fb.reverse();
        fa.extend(fb);
        Ok(fa)
    }

    /// Whether `a` (last of the forward front, `pa` before it) and `b` (last of the backward
    /// front, `pb` after it) can be consecutive.
    fn closes(&self, a: &Front, b: &Front, pa: Option<&Front>, pb: Option<&Front>) -> bool {
        self.consecutive(a, b)
            && pa.map_or(true, |p| disjoint(p, b))
            && pb.map_or(true, |p| disjoint(p, a))
            && match (pa, pb) {
                (Some(p), Some(q)) => disjoint(p, q),
                _ => true,
            }
    }

    /// The ball closing a gap `g ≤ m/2` between `a` and `b`: centred where the two gaps are
    /// equal, radius the mean of theirs but below `g/2 + 0.9m` (so it contains neither centre)
    /// and within the bound.
    fn join(&self, a: &Front, b: &Front, g: f64, m: f64) -> Option<Front> {
        let excess = |s: f64| {
            let x = self.x(s);
            ((x - a.x).length() - a.r) - ((x - b.x).length() - b.r)
        };
        let (mut lo, mut hi) = (a.s, b.s);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            match excess(mid) < 0.0 {
                true => lo = mid,
                false => hi = mid,
            }
        }
        let s = 0.5 * (lo + hi);
        let mean = 0.5 * (a.r + b.r);
        let r = mean.min(0.5 * g + 0.9 * m).min(self.bound(s));
        (r > self.floor).then(|| Front { s, x: self.x(s), r })
    }

    /// The next ball of front `own` (towards `other`): at distance `r₀ + r/2` from the last
    /// ball, with `r = min(bound, r₀ + growth · distance)`; shrunk until it fits.
    fn step(&self, own: &[Front], other: &[Front], forward: bool) -> Option<Front> {
        let last = *own.last().unwrap();
        let prev = own.len().checked_sub(2).map(|i| own[i]);
        let b = *other.last().unwrap();
        let b2 = other.len().checked_sub(2).map(|i| other[i]);
        let mut fixed: Option<f64> = None;
        for _ in 0..64 {
            let candidate = self.search(&last, b.s, forward, fixed);
            if let Some(n) = candidate {
                let (p, q) = order(&last, &n, forward);
                let ok = self.consecutive(p, q)
                    && prev.map_or(true, |p| disjoint(&p, &n))
                    && (disjoint(&n, &b) || {
                        let (p, q) = order(&n, &b, forward);
                        self.consecutive(p, q)
                            && b2.map_or(true, |p| disjoint(&p, &n))
                            && disjoint(&last, &b)
                    });
                if ok {
                    return Some(n);
                }
                fixed = Some(0.75 * n.r);
            } else {
                fixed = Some(0.75 * fixed.unwrap_or(last.r));
            }
        }
        None
    }

    /// The first `s` past `last` (towards `limit`) at distance `r₀ + r(s)/2` from its centre,
    /// `r(s)` fixed or adaptive; none before `limit`.
    fn search(&self, last: &Front, limit: f64, forward: bool, fixed: Option<f64>) -> Option<Front> {
        let radius = |s: f64, x: DVec3| match fixed {
            Some(r) => r.min(self.bound(s)),
            None => self
                .bound(s)
                .min(last.r + self.params.growth * (x - last.x).length()),
        };
        let excess = |s: f64| {
            let x = self.x(s);
            let d = (x - last.x).length();
            if d < last.r {
                return (-1.0, 0.0);
            }
            let r = radius(s, x);
            (d - last.r - 0.5 * r, r)
        };
        // Breakpoints: the vertices between `last.s` and `limit`, then `limit`.
        let mut prev = last.s;
        loop {
            let next = match forward {
                true => (prev.floor() + 1.0).min(limit),
                false => (prev.ceil() - 1.0).max(limit),
            };
            if next == prev {
                return None;
            }
            if excess(next).0 >= 0.0 {
                let (mut lo, mut hi) = (prev, next);
                for _ in 0..32 {
                    let mid = 0.5 * (lo + hi);
                    match excess(mid).0 >= 0.0 {
                        true => hi = mid,
                        false => lo = mid,
                    }
                }
                let (e, r) = excess(hi);
                if e < 0.0 || r <= self.floor || hi == limit {
                    return None;
                }
                return Some(Front {
                    s: hi,
                    x: self.x(hi),
                    r,
                });
            }
            if next == limit {
                return None;
            }
            prev = next;
        }
    }
}

fn order<'f>(a: &'f Front, b: &'f Front, forward: bool) -> (&'f Front, &'f Front) {
    match forward {
        true => (a, b),
        false => (b, a),
    }
}

fn disjoint(p: &Front, q: &Front) -> bool {
    (p.x - q.x).length() > p.r + q.r
}

/// Whether the open intervals `ints` cover `[lo, hi]` (treated as closed: tangencies do not
/// count as gaps).
pub fn covers(lo: f64, hi: f64, ints: &[Option<(f64, f64)>]) -> bool {
    let mut reach = lo;
    loop {
        if reach >= hi {
            return true;
        }
        let best = ints
            .iter()
            .flatten()
            .filter(|(a, b)| *a <= reach && *b > reach)
            .map(|&(_, b)| b)
            .fold(f64::NEG_INFINITY, f64::max);
        if best == f64::NEG_INFINITY {
            return false;
        }
        reach = best;
    }
}
