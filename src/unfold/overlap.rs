//! Overlap detection for nets: an exact-sign triangle test with a stated depth tolerance, and a
//! uniform-grid broad phase.
//!
//! Two polygons *overlap* when their interiors intersect with positive area. Touching along an
//! edge or at a vertex is not an overlap. Because positions computed along different fold
//! chains differ by rounding, contact is judged with a depth tolerance: two triangles overlap
//! when no edge line of either separates them with the other's vertices at most
//! [`OVERLAP_EPS_MM`] inside. Polygons are triangulated once (ear clipping) and tested
//! triangle against triangle.

use glam::DVec2;
use rustc_hash::FxHashMap;

/// Penetration depth (mm) below which contact is touching, not overlapping: 1 nm, nine orders
/// of magnitude above the rounding of net coordinates (about 1e-13 mm on a 1 m sheet) and four
/// below any laser kerf.
pub const OVERLAP_EPS_MM: f64 = 1e-6;

/// A triangle in the plane, counter-clockwise.
pub type Tri = [DVec2; 3];

/// Orients a triangle counter-clockwise; `None` when it is degenerate (area below `eps^2`).
pub fn ccw(t: Tri, eps: f64) -> Option<Tri> {
    let a2 = (t[1] - t[0]).perp_dot(t[2] - t[0]);
    if a2.abs() <= eps * eps {
        None
    } else if a2 > 0.0 {
        Some(t)
    } else {
        Some([t[0], t[2], t[1]])
    }
}

/// True when the interiors of two counter-clockwise triangles overlap deeper than `eps`.
pub fn triangles_overlap(a: &Tri, b: &Tri, eps: f64) -> bool {
    !(separates(a, b, eps) || separates(b, a, eps))
}

/// True when some edge line of `a` has all of `b` on its outer side, up to `eps` inside.
fn separates(a: &Tri, b: &Tri, eps: f64) -> bool {
    (0..3).any(|i| {
        let p = a[i];
        let d = a[(i + 1) % 3] - p;
        let len = d.length();
        if len == 0.0 {
            return false;
        }
        b.iter().all(|&r| d.perp_dot(r - p) <= eps * len)
    })
}

fn tri_box(t: &Tri) -> (DVec2, DVec2) {
    (t[0].min(t[1]).min(t[2]), t[0].max(t[1]).max(t[2]))
}

/// One triangle stored in a [`Grid`], with the id of the shape (face or tab) it belongs to.
#[derive(Debug, Clone, Copy)]
struct Item {
    owner: usize,
    tri: Tri,
    lo: DVec2,
    hi: DVec2,
}

/// Triangles whose bounding box covers more than this many grid cells are kept in one list
/// that every query scans, and queries covering more cells scan every stored triangle: so no
/// single triangle (a face far larger than the cell, coordinates far from the others) can make
/// an insert or a query cost more than the grid holds, whatever the coordinates.
pub const MAX_CELLS: i64 = 256;

/// A uniform grid of triangles for overlap queries.
#[derive(Debug, Clone)]
pub struct Grid {
    cell: f64,
    items: Vec<Item>,
    /// Cell -> triangle ids (Fx hashing: the map is only probed, never iterated).
    map: FxHashMap<(i64, i64), Vec<u32>>,
    /// Triangles covering more than [`MAX_CELLS`] cells.
    big: Vec<u32>,
    eps: f64,
}

impl Grid {
    /// An empty grid with square cells of side `cell` (> 0; about twice a typical edge).
    pub fn new(cell: f64, eps: f64) -> Self {
        Self {
            cell: if cell > 0.0 && cell.is_finite() {
                cell
            } else {
                1.0
            },
            items: Vec::new(),
            map: FxHashMap::default(),
            big: Vec::new(),
            eps,
        }
    }

    /// The cell range of a box, and whether it covers more than [`MAX_CELLS`] cells.
    fn range(&self, lo: DVec2, hi: DVec2) -> ([i64; 4], bool) {
        let c = self.cell;
        let (x0, y0) = ((lo.x / c).floor() as i64, (lo.y / c).floor() as i64);
        let (x1, y1) = ((hi.x / c).floor() as i64, (hi.y / c).floor() as i64);
        let w = x1.saturating_sub(x0).saturating_add(1);
        let h = y1.saturating_sub(y0).saturating_add(1);
        ([x0, y0, x1, y1], w.saturating_mul(h) > MAX_CELLS)
    }

    fn cells(r: [i64; 4]) -> impl Iterator<Item = (i64, i64)> {
        let [x0, y0, x1, y1] = r;
        (x0..=x1).flat_map(move |x| (y0..=y1).map(move |y| (x, y)))
    }

    /// Ids of the stored triangles that may meet the box (with repeats).
    fn candidates(&self, lo: DVec2, hi: DVec2) -> Box<dyn Iterator<Item = u32> + '_> {
        let (r, huge) = self.range(lo, hi);
        if huge {
            return Box::new(0..self.items.len() as u32);
        }
        Box::new(
            self.big.iter().copied().chain(
                Self::cells(r)
                    .filter_map(|c| self.map.get(&c))
                    .flat_map(|ids| ids.iter().copied()),
            ),
        )
    }

    /// Number of stored triangles.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// True when nothing is stored.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// Stores a triangle (degenerate triangles are ignored) for shape `owner`.
    pub fn insert(&mut self, owner: usize, tri: Tri) {
        let Some(tri) = ccw(tri, self.eps) else {
            return;
        };
        let (lo, hi) = tri_box(&tri);
        let id = self.items.len() as u32;
        self.items.push(Item { owner, tri, lo, hi });
        let (r, huge) = self.range(lo, hi);
        if huge {
            self.big.push(id);
            return;
        }
        for c in Self::cells(r) {
            self.map.entry(c).or_default().push(id);
        }
    }

    /// The owner of some stored triangle that overlaps `tri`, skipping owners for which
    /// `skip(owner)` is true.
    pub fn first_overlap(&self, tri: Tri, skip: impl Fn(usize) -> bool) -> Option<usize> {
        self.first_overlap_eps(tri, self.eps, skip)
    }

    /// As [`Grid::first_overlap`] with another depth tolerance. A negative `eps` asks for
    /// clearance: triangles closer than `-eps` (along an edge normal of either, so the test
    /// errs towards reporting) count as overlapping.
    pub fn first_overlap_eps(
        &self,
        tri: Tri,
        eps: f64,
        skip: impl Fn(usize) -> bool,
    ) -> Option<usize> {
        let tri = ccw(tri, self.eps)?;
        let (lo, hi) = tri_box(&tri);
        let e = eps;
        for id in self.candidates(lo, hi) {
            let it = &self.items[id as usize];
            if it.lo.x >= hi.x - e
                || it.hi.x <= lo.x + e
                || it.lo.y >= hi.y - e
                || it.hi.y <= lo.y + e
                || skip(it.owner)
            {
                continue;
            }
            if triangles_overlap(&it.tri, &tri, e) {
                return Some(it.owner);
            }
        }
        None
    }

    /// Every owner of a stored triangle that overlaps `tri` (sorted, without repeats).
    pub fn all_overlaps(&self, tri: Tri, skip: impl Fn(usize) -> bool) -> Vec<usize> {
        let Some(tri) = ccw(tri, self.eps) else {
            return Vec::new();
        };
        let (lo, hi) = tri_box(&tri);
        let e = self.eps;
        let mut out = Vec::new();
        for id in self.candidates(lo, hi) {
            let it = &self.items[id as usize];
            if it.lo.x < hi.x - e
                && it.hi.x > lo.x + e
                && it.lo.y < hi.y - e
                && it.hi.y > lo.y + e
                && !skip(it.owner)
                && triangles_overlap(&it.tri, &tri, e)
            {
                out.push(it.owner);
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(p: [(f64, f64); 3]) -> Tri {
        p.map(|(x, y)| DVec2::new(x, y))
    }

    #[test]
    fn touching_is_not_overlapping() {
        let a = t([(0., 0.), (1., 0.), (0., 1.)]);
        let b = t([(1., 0.), (1., 1.), (0., 1.)]); // shares the hypotenuse
        let c = t([(1., 0.), (2., 0.), (1., 1.)]); // shares a vertex
        assert!(!triangles_overlap(&a, &b, OVERLAP_EPS_MM));
        assert!(!triangles_overlap(&a, &c, OVERLAP_EPS_MM));
        let d = t([(0.2, 0.2), (2., 0.2), (0.2, 2.)]);
        assert!(triangles_overlap(&a, &d, OVERLAP_EPS_MM));
        // One inside the other.
        let e = t([(0.1, 0.1), (0.2, 0.1), (0.1, 0.2)]);
        assert!(triangles_overlap(&a, &e, OVERLAP_EPS_MM));
        // Penetration of 1e-9 is within the tolerance; 1e-3 is not.
        let f = t([(1. - 1e-9, 0.), (2., 0.), (1. - 1e-9, 1.)]);
        assert!(!triangles_overlap(
            &a,
            &ccw(f, 0.0).unwrap(),
            OVERLAP_EPS_MM
        ));
        let g = t([(0.999, 0.), (2., 0.), (0.999, 1.)]);
        assert!(triangles_overlap(&a, &ccw(g, 0.0).unwrap(), OVERLAP_EPS_MM));
    }

    #[test]
    fn star_of_david_overlaps_without_contained_vertices() {
        let a = t([(0., 0.), (2., 0.), (1., 1.8)]);
        let b = t([(0., 1.2), (1., -0.6), (2., 1.2)]);
        assert!(triangles_overlap(&a, &ccw(b, 0.0).unwrap(), OVERLAP_EPS_MM));
    }

    #[test]
    fn grid_finds_and_skips() {
        let mut g = Grid::new(0.5, OVERLAP_EPS_MM);
        g.insert(7, t([(0., 0.), (1., 0.), (0., 1.)]));
        let q = t([(0.2, 0.2), (2., 0.2), (0.2, 2.)]);
        assert_eq!(g.first_overlap(q, |_| false), Some(7));
        assert_eq!(g.first_overlap(q, |o| o == 7), None);
        assert_eq!(g.all_overlaps(q, |_| false), vec![7]);
    }

    #[test]
    fn huge_triangles_are_found_without_filling_the_grid() {
        let mut g = Grid::new(1e-3, OVERLAP_EPS_MM);
        g.insert(1, t([(0., 0.), (1e5, 0.), (0., 1e5)]));
        g.insert(2, t([(2e5, 0.), (2e5 + 1e-3, 0.), (2e5, 1e-3)]));
        assert!(g.map.len() <= MAX_CELLS as usize);
        assert_eq!(g.big.len(), 1);
        // A small query inside the huge triangle, a huge query over the small one.
        assert_eq!(
            g.first_overlap(t([(1., 1.), (2., 1.), (1., 2.)]), |_| false),
            Some(1)
        );
        let q = t([(1.5e5, -1e5), (3e5, -1e5), (1.5e5, 1e5)]);
        assert_eq!(g.all_overlaps(q, |_| false), vec![2]);
    }
}
