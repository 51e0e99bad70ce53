//! Triangulation of (possibly huge) flattened faces for the overlap tests.
//!
//! Small faces (up to [`SMALL_FACE`] corners) use the mesh module's exact ear clipper
//! ([`crate::mesh::stl::triangulate_face`]), whose output every earlier net was built on. Larger
//! faces would make that clipper quadratic or worse (every ear test scans every vertex), and its
//! fan-shaped output (slivers the size of the face) would make every overlap query scan the
//! whole face. So:
//!
//! - a convex face (every corner turning left or straight, total turning one full turn) is split
//!   *balanced*: the triangle (0, n/3, 2n/3), then every remaining arc by its middle vertex.
//!   Triangles halve in size level by level, so the overlap grid sees O(n) cell entries at a
//!   cell size near the face's edge length. O(n).
//! - any other face is ear clipped testing only the non-convex corners (the only ones that can
//!   lie inside an ear), found through a uniform grid over the face. O(n log n) on the faces
//!   meshes have (O(n^2) in contrived worst cases); it terminates on any input.

use super::geom2::orient;
use glam::DVec2;

/// Faces with at most this many corners keep the mesh module's ear clipper.
pub const SMALL_FACE: usize = 64;

/// Triangles (indices into the loop) tiling the counter-clockwise polygon `poly`, whose 3D
/// points are `points` (used for small faces only).
pub fn face_triangles(points: &[glam::DVec3], poly: &[DVec2]) -> Vec<[usize; 3]> {
    if poly.len() <= SMALL_FACE {
        return crate::mesh::stl::triangulate_face(points);
    }
    if is_convex(poly) {
        balanced_convex(poly.len())
    } else {
        ear_clip(poly)
    }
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

/// Balanced triangulation of a convex n-gon (counter-clockwise, n >= 3).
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

/// Ear clipping that only tests the corners that are not strictly convex.
pub fn ear_clip(p: &[DVec2]) -> Vec<[usize; 3]> {
    let n = p.len();
    let mut prev: Vec<usize> = (0..n).map(|i| (i + n - 1) % n).collect();
    let mut next: Vec<usize> = (0..n).map(|i| (i + 1) % n).collect();
    let convex =
        |prev: &[usize], next: &[usize], b: usize| orient(p[prev[b]], p[b], p[next[b]]) > 0.0;
    // Grid of the non-convex corners.
    let (lo, hi) = super::geom2::bbox(p.iter().copied());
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
                return false;
            }
            let tlo = p[a].min(p[b]).min(p[c]);
            let thi = p[a].max(p[b]).max(p[c]);
            let (x0, y0) = cell_of(tlo);
            let (x1, y1) = cell_of(thi);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    for &q in &cells[y * side + x] {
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
                // No ear anywhere (not a simple polygon): clip the most convex corner.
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

#[cfg(test)]
mod tests {
    use super::*;

    fn area2(p: &[DVec2], t: &[usize; 3]) -> f64 {
        (p[t[1]] - p[t[0]]).perp_dot(p[t[2]] - p[t[0]])
    }

    fn check_tiling(p: &[DVec2], tris: &[[usize; 3]]) {
        assert_eq!(tris.len(), p.len() - 2);
        let total: f64 = super::super::geom2::signed_area2(p);
        let sum: f64 = tris.iter().map(|t| area2(p, t)).sum();
        assert!(
            (total - sum).abs() <= 1e-9 * total.abs(),
            "{total} vs {sum}"
        );
        assert!(
            tris.iter().all(|t| area2(p, t) >= 0.0),
            "a triangle is clockwise"
        );
    }

    #[test]
    fn huge_convex_polygon_is_split_balanced() {
        let n = 100_000;
        let p: Vec<DVec2> = (0..n)
            .map(|i| DVec2::from_angle(std::f64::consts::TAU * i as f64 / n as f64) * 50.0)
            .collect();
        assert!(is_convex(&p));
        let t = face_triangles(&[], &p);
        check_tiling(&p, &t);
        // Balanced: the longest side of the largest triangles is the chord of a third; the
        // number of triangles longer than a tenth of the radius is small.
        let long = t.iter().filter(|t| p[t[0]].distance(p[t[2]]) > 5.0).count();
        assert!(long < 100, "{long} long triangles");
    }

    #[test]
    fn star_polygon_is_tiled() {
        let n = 2000;
        let p: Vec<DVec2> = (0..n)
            .map(|i| {
                let r = if i % 2 == 0 { 50.0 } else { 20.0 };
                DVec2::from_angle(std::f64::consts::TAU * i as f64 / n as f64) * r
            })
            .collect();
        assert!(!is_convex(&p));
        check_tiling(&p, &ear_clip(&p));
    }

    #[test]
    fn comb_is_tiled() {
        // A comb: teeth of height 10 along a base of width 2 * teeth.
        let teeth = 200;
        let mut p = vec![
            DVec2::new(2.0 * teeth as f64, -1.0),
            DVec2::new(2.0 * teeth as f64, 0.0),
        ];
        for k in (0..teeth).rev() {
            let x = 2.0 * k as f64;
            p.push(DVec2::new(x + 1.0, 0.0));
            p.push(DVec2::new(x + 1.0, 10.0));
            p.push(DVec2::new(x, 10.0));
            p.push(DVec2::new(x, 0.0));
        }
        p.pop();
        p.push(DVec2::new(0.0, -1.0));
        check_tiling(&p, &ear_clip(&p));
    }
}
