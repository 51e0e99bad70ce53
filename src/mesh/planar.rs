//! Planar geometry of face loops, shared by every stage that cuts polygons: owns [`orient`]
//! (the exact 2D orientation predicate), [`project`] (a 3D loop onto its dominant coordinate
//! plane), the one polygon triangulator ([`triangulate`]: [`triangulate_face`],
//! [`triangulate_loop`], [`triangulate_polygon`]) and the convex tests and convex pieces
//! built on it ([`is_convex_face`], [`convex_pieces`]).
//!
//! It sits at the mesh level, the bottom of the pipeline, so that the STL and OBJ writers,
//! the unfolder (faces, glue tabs) and the sheets' nester can all import it without an import
//! running back up the pipeline. Sign decisions use `robust::orient2d`.

pub mod triangulate;

#[cfg(test)]
mod tests;

use super::metrics::newell;
use glam::{DVec2, DVec3};
use std::collections::HashMap;

pub use triangulate::{
    balanced_convex, ear_clip, is_convex, triangulate_face, triangulate_loop, triangulate_polygon,
};

/// Exact orientation of (a, b, c): > 0 counter-clockwise, < 0 clockwise, 0 collinear.
pub fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// Projects a loop onto the coordinate plane that drops the dominant axis of its Newell
/// normal, with the two remaining axes ordered so that the loop keeps its orientation
/// (counter-clockwise about the normal becomes counter-clockwise in 2D). `None` when the
/// normal is zero or not finite. The coordinates are copied, not computed, so exact
/// predicates on the projection decide exactly as they would on the loop's own plane when it
/// is a coordinate plane.
pub fn project(points: &[DVec3]) -> Option<Vec<DVec2>> {
    let n = newell(points);
    if !n.is_finite() || n == DVec3::ZERO {
        return None;
    }
    let a = n.abs();
    let k = if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    };
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let (i, j) = if n[k] > 0.0 { (i, j) } else { (j, i) };
    Some(points.iter().map(|q| DVec2::new(q[i], q[j])).collect())
}

/// True when the loop, projected like [`triangulate_face`] does, turns left or goes straight
/// at every corner (exact predicates): a fan from any corner then tiles it, as importers that
/// fan-triangulate polygons assume. Loops with fewer than 3 points or a zero normal are not
/// convex.
pub fn is_convex_face(points: &[DVec3]) -> bool {
    let n = points.len();
    let Some(p) = project(points).filter(|_| n >= 3) else {
        return false;
    };
    (0..n).all(|i| orient(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) >= 0.0)
}

/// Splits a planar loop into convex pieces (Hertel-Mehlhorn): the ear-clipping triangulation
/// of [`triangulate_face`], then every diagonal removed, in order, whose two sides merge into
/// a polygon that is still convex at both ends of the diagonal. Each piece lists corners of the
/// loop in its cyclic order; the pieces tile the loop (at most four times the fewest possible
/// convex pieces). A convex loop is returned whole; a loop without a normal gives its
/// triangles.
pub fn convex_pieces(points: &[DVec3]) -> Vec<Vec<usize>> {
    let n = points.len();
    if n < 3 {
        return Vec::new();
    }
    if is_convex_face(points) {
        return vec![(0..n).collect()];
    }
    let tris = triangulate_face(points);
    let Some(p) = project(points) else {
        return tris.iter().map(|t| t.to_vec()).collect();
    };
    let convex_at = |poly: &[usize], k: usize| {
        let m = poly.len();
        orient(p[poly[(k + m - 1) % m]], p[poly[k]], p[poly[(k + 1) % m]]) >= 0.0
    };
    let mut polys: Vec<Option<Vec<usize>>> = tris.iter().map(|t| Some(t.to_vec())).collect();
    let mut owner: Vec<usize> = (0..tris.len()).collect();
    let find = |owner: &mut Vec<usize>, mut i: usize| {
        while owner[i] != i {
            owner[i] = owner[owner[i]];
            i = owner[i];
        }
        i
    };
    // Diagonals: directed triangle edges whose reverse is another triangle's edge.
    let mut edge_tri: HashMap<(usize, usize), usize> = HashMap::new();
    for (t, tri) in tris.iter().enumerate() {
        for k in 0..3 {
            edge_tri.insert((tri[k], tri[(k + 1) % 3]), t);
        }
    }
    let mut diagonals: Vec<(usize, usize, usize, usize)> = Vec::new();
    for (t, tri) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            if let Some(&u) = edge_tri.get(&(b, a))
                && t < u
            {
                diagonals.push((t, u, a, b));
            }
        }
    }
    for (t, u, a, b) in diagonals {
        let (pt, pu) = (find(&mut owner, t), find(&mut owner, u));
        if pt == pu {
            continue;
        }
        let (Some(x), Some(y)) = (polys[pt].as_ref(), polys[pu].as_ref()) else {
            continue;
        };
        // x holds a -> b, y holds b -> a; merged: x from b round to a, then y strictly
        // between a and b.
        let (Some(ia), Some(jb)) = (
            (0..x.len()).find(|&i| x[i] == a && x[(i + 1) % x.len()] == b),
            (0..y.len()).find(|&j| y[j] == b && y[(j + 1) % y.len()] == a),
        ) else {
            continue;
        };
        let mut merged: Vec<usize> = (0..x.len()).map(|k| x[(ia + 1 + k) % x.len()]).collect();
        merged.extend((0..y.len() - 2).map(|k| y[(jb + 2 + k) % y.len()]));
        // merged starts at b and reaches a at index x.len() - 1.
        if convex_at(&merged, 0) && convex_at(&merged, x.len() - 1) {
            polys[pt] = Some(merged);
            polys[pu] = None;
            owner[pu] = pt;
        }
    }
    polys.into_iter().flatten().collect()
}
