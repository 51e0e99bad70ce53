//! The polygon triangulator: ear clipping with exact predicates, testing only the corners
//! that can block an ear (those that are not strictly convex), found through a uniform grid;
//! and a balanced split of convex polygons.
//!
//! - [`triangulate_face`]: a 3D face loop, in its dominant coordinate plane
//!   ([`super::project`]). The STL writer, the OBJ writer's convex pieces, the unfolder's
//!   small faces and its split of non-planar faces use it.
//! - [`triangulate_loop`]: a 2D loop (either orientation), exactly as [`triangulate_face`]
//!   triangulates that loop lifted to z = 0. The glue tabs and the sheets' nester use it.
//! - [`triangulate_polygon`]: a counter-clockwise 2D polygon for spatial queries: a convex
//!   one is split *balanced* ([`balanced_convex`]: triangles halve in size level by level, so
//!   an overlap grid sees O(n) cell entries, not slivers the size of the face), any other one
//!   is ear clipped. The unfolder's large faces use it.
//!
//! [`ear_clip`] is O(n log n) on the faces meshes have (O(n^2) in contrived worst cases: many
//! reflex corners in one ear's box) and terminates on any input. When a candidate ear of a
//! simple polygon holds a vertex, it holds one that is not strictly convex (of the vertices
//! inside, the one farthest from the ear's diagonal), so testing only those gives the same
//! ears, in the same order, as testing every vertex; `tests.rs` checks this against the
//! all-vertex clipper the STL writer used before.

use super::{orient, project};
use glam::{DVec2, DVec3};

/// Triangulates one polygon loop by ear clipping in its plane; returns triangles as indices
/// into `points`, each listed in the loop's cyclic order, so every triangle has the loop's
/// orientation (counter-clockwise seen from outside stays so).
///
/// The loop is projected onto the coordinate plane that drops the dominant axis of its Newell
/// normal, keeping orientation ([`super::project`]); non-planar loops (twisted quads) are
/// triangulated in that projection. An ear is a strictly convex corner whose triangle contains
/// no other remaining vertex, inside or on its boundary, tested with exact orientation
/// predicates; so vertices on a straight edge (collinear, T-junctions) are never the tip of a
/// zero-area ear and stay corners of real triangles. A simple polygon with `n` vertices gives
/// `n - 2` triangles that tile it exactly.
///
/// Degenerate input never panics and always terminates (every step removes one vertex):
/// fewer than 3 points gives no triangle; a loop with a zero or non-finite Newell normal gives
/// a fan from point 0; when no ear exists (a self-intersecting or self-touching loop, repeated
/// points) the most convex remaining corner is clipped anyway, so the result may contain
/// zero-area or overlapping triangles for such input.
pub fn triangulate_face(points: &[DVec3]) -> Vec<[usize; 3]> {
    let n = points.len();
    if n < 3 {
        return Vec::new();
    }
    if n == 3 {
        return vec![[0, 1, 2]];
    }
    match project(points) {
        Some(p) => ear_clip(&p),
        None => fan(n),
    }
}

/// Triangles of a 2D loop of either orientation, indices into `poly` in its cyclic order: the
/// same triangles as [`triangulate_face`] gives for the loop lifted to z = 0 (a clockwise loop
/// is clipped mirrored, so its triangles are clockwise too). A loop with zero or non-finite
/// area gives a fan from point 0.
pub fn triangulate_loop(poly: &[DVec2]) -> Vec<[usize; 3]> {
    let n = poly.len();
    if n <= 3 {
        return ear_clip(poly);
    }
    // The z component of the lifted loop's Newell normal, summed in the same order.
    let area2 = (0..n).fold(0.0, |s, i| s + poly[i].perp_dot(poly[(i + 1) % n]));
    if !area2.is_finite() || area2 == 0.0 {
        fan(n)
    } else if area2 > 0.0 {
        ear_clip(poly)
    } else {
        let mirrored: Vec<DVec2> = poly.iter().map(|p| DVec2::new(p.y, p.x)).collect();
        ear_clip(&mirrored)
    }
}

/// Triangles of a counter-clockwise polygon for spatial queries: [`balanced_convex`] when
/// [`is_convex`], else [`ear_clip`].
pub fn triangulate_polygon(poly: &[DVec2]) -> Vec<[usize; 3]> {
    if is_convex(poly) {
        balanced_convex(poly.len())
    } else {
        ear_clip(poly)
    }
}

/// The fan from point 0 (the fallback of loops without a plane).
fn fan(n: usize) -> Vec<[usize; 3]> {
    (1..n.saturating_sub(1)).map(|i| [0, i, i + 1]).collect()
}

/// True when every corner turns left or goes straight and the loop turns once in total.
pub fn is_convex(poly: &[DVec2]) -> bool {
    let n = poly.len();
    let mut turning = 0.0;
    for i in 0..n {
        let (a, b, c) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
        if orient(a, b, c) < 0.0 {
            return false;
        }
        let (u, v) = (b - a, c - b);
        turning += u.perp_dot(v).atan2(u.dot(v));
    }
    (turning - std::f64::consts::TAU).abs() < 1e-6
}

/// Balanced triangulation of a convex n-gon (counter-clockwise, n >= 3): the triangle
/// (0, n/3, 2n/3), then every remaining arc split at its middle vertex. O(n).
pub fn balanced_convex(n: usize) -> Vec<[usize; 3]> {
    let mut tris = Vec::with_capacity(n.saturating_sub(2));
    if n < 3 {
        return tris;
    }
    let (a, b) = (n / 3, 2 * n / 3);
    let (a, b) = (a.max(1), b.max(a.max(1) + 1));
    tris.push([0, a, b]);
    // Arcs (i, j): the vertices i..=j (indices mod n) under the chord i-j.
    let mut stack = vec![(0usize, a), (a, b), (b, n)];
    while let Some((i, j)) = stack.pop() {
        if j - i < 2 {
            continue;
        }
        let m = (i + j) / 2;
        tris.push([i % n, m % n, j % n]);
        stack.push((i, m));
        stack.push((m, j));
    }
    tris
}

/// Ear clipping of a counter-clockwise loop (see the module docs): fewer than 3 points give
/// no triangle, 3 points the triangle (0, 1, 2). The scan starts at corner 0 and moves on
/// from the last ear's left neighbour; when no ear exists the most convex corner is clipped.
pub fn ear_clip(p: &[DVec2]) -> Vec<[usize; 3]> {
    let n = p.len();
    if n < 3 {
        return Vec::new();
    }
    if n == 3 {
        return vec![[0, 1, 2]];
    }
    let mut prev: Vec<usize> = (0..n).map(|i| (i + n - 1) % n).collect();
    let mut next: Vec<usize> = (0..n).map(|i| (i + 1) % n).collect();
    let convex =
        |prev: &[usize], next: &[usize], b: usize| orient(p[prev[b]], p[b], p[next[b]]) > 0.0;
    // Grid of the corners that are not strictly convex (the only ones that can block an ear).
    let (lo, hi) = p.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), &q| (lo.min(q), hi.max(q)),
    );
    let reflex: Vec<usize> = (0..n).filter(|&i| !convex(&prev, &next, i)).collect();
    let side = ((reflex.len().max(1)) as f64).sqrt().ceil().max(1.0) as usize;
    let ext = (hi - lo).max(DVec2::splat(f64::MIN_POSITIVE));
    let cell_of = |q: DVec2| -> (usize, usize) {
        let f = |v: f64, l: f64, e: f64| (((v - l) / e * side as f64) as usize).min(side - 1);
        (f(q.x, lo.x, ext.x), f(q.y, lo.y, ext.y))
    };
    let mut cells: Vec<Vec<usize>> = vec![Vec::new(); side * side];
    let mut active = vec![false; n];
    for &r in &reflex {
        let (x, y) = cell_of(p[r]);
        cells[y * side + x].push(r);
        active[r] = true;
    }
    let same = |i: usize, j: usize| p[i] == p[j];
    let is_ear =
        |prev: &[usize], next: &[usize], active: &[bool], cells: &[Vec<usize>], b: usize| {
            let (a, c) = (prev[b], next[b]);
            if orient(p[a], p[b], p[c]) <= 0.0 {
                return false; // reflex or collinear
            }
            let tlo = p[a].min(p[b]).min(p[c]);
            let thi = p[a].max(p[b]).max(p[c]);
            let (x0, y0) = cell_of(tlo);
            let (x1, y1) = cell_of(thi);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    for &q in &cells[y * side + x] {
                        // A vertex coinciding with a or c (a self-touching loop) does not
                        // block the ear.
                        if !active[q] || q == a || q == b || q == c || same(q, a) || same(q, c) {
                            continue;
                        }
                        if orient(p[a], p[b], p[q]) >= 0.0
                            && orient(p[b], p[c], p[q]) >= 0.0
                            && orient(p[c], p[a], p[q]) >= 0.0
                        {
                            return false;
                        }
                    }
                }
            }
            true
        };
    let mut tris = Vec::with_capacity(n - 2);
    let mut remaining = n;
    let mut cur = 0usize;
    let mut misses = 0usize;
    while remaining > 3 {
        let clip = if is_ear(&prev, &next, &active, &cells, cur) {
            Some(cur)
        } else {
            misses += 1;
            if misses >= remaining {
                // No ear anywhere (not a simple polygon): clip the most convex corner (NaN
                // counts as least convex).
                let mut best = cur;
                let mut best_o = f64::NEG_INFINITY;
                let mut q = cur;
                for _ in 0..remaining {
                    let o = orient(p[prev[q]], p[q], p[next[q]]);
                    if o > best_o {
                        best_o = o;
                        best = q;
                    }
                    q = next[q];
                }
                Some(best)
            } else {
                None
            }
        };
        match clip {
            Some(b) => {
                let (a, c) = (prev[b], next[b]);
                tris.push([a, b, c]);
                next[a] = c;
                prev[c] = a;
                active[b] = false;
                // Clipping only narrows the neighbours' corners: a convex one stays convex.
                for v in [a, c] {
                    if active[v] && convex(&prev, &next, v) {
                        active[v] = false;
                    }
                }
                remaining -= 1;
                misses = 0;
                cur = a;
            }
            None => cur = next[cur],
        }
    }
    tris.push([prev[cur], cur, next[cur]]);
    tris
}
