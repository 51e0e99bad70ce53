//! Ear clipping of a planar (or nearly planar) polygon into triangles, with exact 2D
//! orientation tests (`robust::orient2d`) in the polygon's dominant coordinate plane.
//!
//! Each triangle records which of its edges are edges of the polygon (outline) and which are
//! diagonals, so that a picture can outline faces without drawing the triangulation.
//! Degenerate input: fewer than 3 points give no triangle; collinear runs are clipped as
//! zero-area ears (dropped, their outline edge carried over); a self-intersecting polygon is
//! still cut into triangles covering it (a fallback clips the most convex vertex).

use crate::mesh::planar::orient;
use glam::{DVec2, DVec3};

/// A triangle: three indices into the polygon's points, and per edge (0-1, 1-2, 2-0) whether
/// it lies on the polygon's outline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tri {
    /// Corner indices into the polygon, counter-clockwise like the polygon.
    pub corners: [usize; 3],
    /// Outline flags of the edges corners[0]-[1], [1]-[2], [2]-[0].
    pub outline: [bool; 3],
}

/// Newell's normal of a polygon (not normalised; zero for a degenerate one). Summed per edge
/// from coordinate differences and sums, not from cross products like
/// `mesh::metrics::newell`: the two round differently, and the renderer's pictures (and its
/// ray-caster test) were made with this one.
pub fn newell(points: &[DVec3]) -> DVec3 {
    let n = points.len();
    let mut s = DVec3::ZERO;
    for i in 0..n {
        let (a, b) = (points[i], points[(i + 1) % n]);
        s += DVec3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
    }
    s
}

/// The polygon's points in its dominant coordinate plane, counter-clockwise when seen from
/// the side its Newell normal points to.
fn flatten(points: &[DVec3]) -> Vec<DVec2> {
    let n = newell(points);
    let a = n.abs();
    // Drop the largest axis; keep the orientation (a right-handed pair for a positive axis).
    if a.z >= a.x && a.z >= a.y {
        let s = if n.z < 0.0 { -1.0 } else { 1.0 };
        points.iter().map(|p| DVec2::new(p.x, s * p.y)).collect()
    } else if a.x >= a.y {
        let s = if n.x < 0.0 { -1.0 } else { 1.0 };
        points.iter().map(|p| DVec2::new(p.y, s * p.z)).collect()
    } else {
        let s = if n.y < 0.0 { -1.0 } else { 1.0 };
        points.iter().map(|p| DVec2::new(p.z, s * p.x)).collect()
    }
}

/// Triangles of a polygon (see the module docs).
pub fn triangulate(points: &[DVec3]) -> Vec<Tri> {
    let n = points.len();
    if n < 3 {
        return Vec::new();
    }
    if n == 3 {
        return vec![Tri {
            corners: [0, 1, 2],
            outline: [true; 3],
        }];
    }
    let p = flatten(points);
    // Working polygon: vertex ids and the outline flag of the edge from each to the next.
    let mut ids: Vec<usize> = (0..n).collect();
    let mut edge: Vec<bool> = vec![true; n];
    let mut out = Vec::with_capacity(n - 2);
    while ids.len() > 3 {
        let m = ids.len();
        let at = |k: usize| p[ids[k % m]];
        let ear = (0..m).find(|&i| {
            let (a, b, cc) = (at(i + m - 1), at(i), at(i + 1));
            orient(a, b, cc) > 0.0
                && (0..m).all(|j| {
                    let q = at(j);
                    j == i
                        || j == (i + m - 1) % m
                        || j == (i + 1) % m
                        || q == a
                        || q == b
                        || q == cc
                        || !(orient(a, b, q) >= 0.0
                            && orient(b, cc, q) >= 0.0
                            && orient(cc, a, q) >= 0.0)
                })
        });
        // No proper ear: a collinear vertex (zero-area ear), else the most convex corner.
        let i = ear
            .or_else(|| (0..m).find(|&i| orient(at(i + m - 1), at(i), at(i + 1)) == 0.0))
            .unwrap_or_else(|| {
                (0..m)
                    .max_by(|&x, &y| {
                        let ox = orient(at(x + m - 1), at(x), at(x + 1));
                        let oy = orient(at(y + m - 1), at(y), at(y + 1));
                        ox.total_cmp(&oy)
                    })
                    .unwrap_or(0)
            });
        let (ip, inext) = ((i + m - 1) % m, (i + 1) % m);
        let area = orient(at(ip), at(i), at(inext));
        if area != 0.0 {
            out.push(Tri {
                corners: [ids[ip], ids[i], ids[inext]],
                outline: [edge[ip], edge[i], false],
            });
            edge[ip] = false;
        } else {
            // Dropped: the new edge prev -> next covers both outline edges.
            edge[ip] = edge[ip] || edge[i];
        }
        ids.remove(i);
        edge.remove(i);
    }
    let (a, b, cc) = (p[ids[0]], p[ids[1]], p[ids[2]]);
    if orient(a, b, cc) != 0.0 {
        out.push(Tri {
            corners: [ids[0], ids[1], ids[2]],
            outline: [edge[0], edge[1], edge[2]],
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(points: &[DVec3], tris: &[Tri]) -> f64 {
        tris.iter()
            .map(|t| {
                let [a, b, c] = t.corners.map(|i| points[i]);
                0.5 * (b - a).cross(c - a).length()
            })
            .sum()
    }

    #[test]
    fn an_l_shape_is_covered_once() {
        // L-shaped hexagon of area 3 in the plane x = 2 (normal +x), with a collinear vertex.
        let q = |y: f64, z: f64| DVec3::new(2.0, y, z);
        let pts = vec![
            q(0.0, 0.0),
            q(1.0, 0.0),
            q(2.0, 0.0),
            q(2.0, 1.0),
            q(1.0, 1.0),
            q(1.0, 2.0),
            q(0.0, 2.0),
        ];
        let t = triangulate(&pts);
        assert!((area(&pts, &t) - 3.0).abs() < 1e-12);
        // Outline edges: the 7 polygon edges, each once (the collinear pair may merge).
        let outline: usize = t
            .iter()
            .map(|t| t.outline.iter().filter(|&&o| o).count())
            .sum();
        assert!((6..=7).contains(&outline), "{outline}");
        for tri in &t {
            let [a, b, c] = tri.corners.map(|i| pts[i]);
            assert!((b - a).cross(c - a).x > 0.0, "orientation kept");
        }
    }

    #[test]
    fn degenerate_polygons_give_no_area() {
        assert!(triangulate(&[DVec3::ZERO, DVec3::X]).is_empty());
        let line = [DVec3::ZERO, DVec3::X, 2.0 * DVec3::X, 3.0 * DVec3::X];
        assert_eq!(area(&line, &triangulate(&line)), 0.0);
    }
}
