//! The invariant checker of the [`Bvh`] (as parry's `bvh_validation.rs`): topology (every
//! node reachable once, children in range, leaves partition the triangle order, depth within
//! the traversal stack) and geometry (every box contains its children's boxes and its
//! triangles' corners; leaf corners match the surface).

use super::bvh_build::{Bvh, LEAF_SIZE, MAX_DEPTH};
use crate::geom::Aabb;
use crate::surface::Surface;

impl Bvh {
    /// Checks all invariants listed in the module docs against `surface`.
    pub fn validate(&self, surface: &Surface) -> Result<(), String> {
        let n = surface.triangles.len();
        if self.order.len() != n || self.leaf_corners.len() != n {
            return Err(format!(
                "order has {} entries, leaf_corners {}, surface {n} triangles",
                self.order.len(),
                self.leaf_corners.len()
            ));
        }
        if n == 0 {
            return if self.nodes.is_empty() {
                Ok(())
            } else {
                Err("nodes for an empty surface".into())
            };
        }
        let mut seen_node = vec![false; self.nodes.len()];
        let mut covered = vec![false; n];
        let mut stack = vec![(0usize, 1usize)];
        while let Some((id, depth)) = stack.pop() {
            if depth > MAX_DEPTH {
                return Err(format!("node {id} deeper than {MAX_DEPTH}"));
            }
            if std::mem::replace(&mut seen_node[id], true) {
                return Err(format!("node {id} reached twice"));
            }
            let node = self.nodes[id];
            if node.is_leaf() {
                self.check_leaf(surface, id, &mut covered)?;
                continue;
            }
            let first = node.first as usize;
            if first + 1 >= self.nodes.len() || first <= id {
                return Err(format!(
                    "node {id} has children {first}, {} out of order",
                    first + 1
                ));
            }
            for child in [first, first + 1] {
                if !contains_box(&node.bbox, &self.nodes[child].bbox) {
                    return Err(format!("box of node {id} does not contain child {child}"));
                }
                stack.push((child, depth + 1));
            }
        }
        if let Some(id) = seen_node.iter().position(|s| !s) {
            return Err(format!("node {id} unreachable"));
        }
        if let Some(i) = covered.iter().position(|c| !c) {
            return Err(format!("order slot {i} in no leaf"));
        }
        let mut seen_triangle = vec![false; n];
        for &t in &self.order {
            if t as usize >= n || std::mem::replace(&mut seen_triangle[t as usize], true) {
                return Err(format!("triangle {t} out of range or listed twice"));
            }
        }
        Ok(())
    }

    fn check_leaf(&self, surface: &Surface, id: usize, covered: &mut [bool]) -> Result<(), String> {
        let node = self.nodes[id];
        let range = node.first as usize..(node.first + node.count) as usize;
        if node.count as usize > LEAF_SIZE || range.end > covered.len() {
            return Err(format!("leaf {id} has a bad range {range:?}"));
        }
        for i in range {
            if std::mem::replace(&mut covered[i], true) {
                return Err(format!("order slot {i} in two leaves"));
            }
            let t = self.order[i] as usize;
            let corners = surface.corners(t);
            if self.leaf_corners[i] != corners {
                return Err(format!("leaf corners of slot {i} differ from triangle {t}"));
            }
            if !corners.iter().all(|&p| node.bbox.contains(p)) {
                return Err(format!("leaf {id} box misses a corner of triangle {t}"));
            }
        }
        Ok(())
    }
}

fn contains_box(outer: &Aabb, inner: &Aabb) -> bool {
    outer.min.cmple(inner.min).all() && inner.max.cmple(outer.max).all()
}
