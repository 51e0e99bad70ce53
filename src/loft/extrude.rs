//! Extrusion: a polygon with holes between two heights as one closed, outward-oriented shell
//! (walls and two caps triangulated by spade's constrained Delaunay triangulation).
//!
//! A union of Voronoi cells may touch itself at a vertex (a "pinched" outline: two pieces
//! meeting at a corner, or a hole touching the outer ring). The prism over such a point is a
//! line where the solid touches itself, so the shell gets one copy of that vertical edge per
//! solid *sector* around the point: the boundary is split into simple loops there, each
//! outgoing edge paired with the incoming edge next to it counter-clockwise (the solid lies
//! between them). Every edge of the shell is then used by exactly two faces in opposite
//! directions, which [`crate::mesh::check`] verifies.

use super::union::Polygon;
use crate::mesh::Mesh;
use glam::{DVec2, DVec3};
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};
use std::collections::BTreeMap;
use std::f64::consts::TAU;

/// A vertex of one ring closer than this (mm) to another ring's edge lies on it: the edge is
/// split there, so caps and walls share vertices (i_overlay's grid is far finer, about 1e-7
/// mm on a 100 mm domain, so this only catches true contacts).
pub const TOUCH_MM: f64 = 1e-7;

/// Why a polygon cannot be extruded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExtrudeError {
    /// Two ring edges cross (the union polygon is not valid).
    #[error("the outline crosses itself near ({x:.4}, {y:.4}) mm")]
    Crossing {
        /// Where.
        x: f64,
        /// Where.
        y: f64,
    },
}

type Key = (u64, u64);

fn key(p: DVec2) -> Key {
    // +0.0 and -0.0 are one point.
    ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits())
}

fn angle(d: DVec2) -> f64 {
    d.y.atan2(d.x).rem_euclid(TAU)
}

/// Counter-clockwise angle from `a` to `b`, in (0, 2 pi].
fn ccw_from(a: f64, b: f64) -> f64 {
    let d = (b - a).rem_euclid(TAU);
    if d == 0.0 { TAU } else { d }
}

/// Appends the shell of `poly` between heights `z0 < z1` to `mesh`.
pub fn extrude_into(mesh: &mut Mesh, poly: &Polygon, z0: f64, z1: f64) -> Result<(), ExtrudeError> {
    let mut rings: Vec<Vec<DVec2>> = poly.rings().filter(|r| r.len() >= 3).cloned().collect();
    split_touching(&mut rings, TOUCH_MM);
    for r in &mut rings {
        r.dedup_by(|a, b| key(*a) == key(*b));
        while r.len() > 1 && key(r[0]) == key(r[r.len() - 1]) {
            r.pop();
        }
    }
    rings.retain(|r| r.len() >= 3);
    // Visits of each point: (ring, index).
    let mut visits: BTreeMap<Key, Vec<(usize, usize)>> = BTreeMap::new();
    for (ri, r) in rings.iter().enumerate() {
        for (i, &p) in r.iter().enumerate() {
            visits.entry(key(p)).or_default().push((ri, i));
        }
    }
    let next = |ri: usize, i: usize| rings[ri][(i + 1) % rings[ri].len()];
    let prev = |ri: usize, i: usize| rings[ri][(i + rings[ri].len() - 1) % rings[ri].len()];
    // Per point: the sectors (out angle, in angle) and, per visit, the sector of its outgoing
    // and of its incoming edge.
    struct Sectors {
        spans: Vec<(f64, f64)>,
        base: usize,
    }
    let mut sectors: BTreeMap<Key, Sectors> = BTreeMap::new();
    let mut out_sector: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    let mut in_sector: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    let mut positions_2d: Vec<DVec2> = Vec::new();
    for (k, vs) in &visits {
        let p = rings[vs[0].0][vs[0].1];
        let base = positions_2d.len();
        let mut spans = Vec::new();
        if vs.len() == 1 {
            out_sector.insert(vs[0], 0);
            in_sector.insert(vs[0], 0);
            let (ri, i) = vs[0];
            spans.push((angle(next(ri, i) - p), angle(prev(ri, i) - p)));
        } else {
            let ins: Vec<((usize, usize), f64)> = vs
                .iter()
                .map(|&(ri, i)| ((ri, i), angle(prev(ri, i) - p)))
                .collect();
            for (s, &(ri, i)) in vs.iter().enumerate() {
                let a_out = angle(next(ri, i) - p);
                let (partner, a_in) = ins
                    .iter()
                    .min_by(|x, y| ccw_from(a_out, x.1).total_cmp(&ccw_from(a_out, y.1)))
                    .copied()
                    .expect("a point has at least one visit");
                out_sector.insert((ri, i), s);
                in_sector.insert(partner, s);
                spans.push((a_out, a_in));
            }
        }
        for _ in 0..spans.len() {
            positions_2d.push(p);
        }
        sectors.insert(*k, Sectors { spans, base });
    }
    let n2 = positions_2d.len();
    let start = mesh.positions.len();
    for &p in &positions_2d {
        mesh.positions.push(DVec3::new(p.x, p.y, z0));
    }
    for &p in &positions_2d {
        mesh.positions.push(DVec3::new(p.x, p.y, z1));
    }
    let bot = |local: usize| start + local;
    let top = |local: usize| start + n2 + local;
    let copy_out = |ri: usize, i: usize| sectors[&key(rings[ri][i])].base + out_sector[&(ri, i)];
    let copy_in = |ri: usize, i: usize| sectors[&key(rings[ri][i])].base + in_sector[&(ri, i)];
    let mut faces: Vec<Vec<usize>> = Vec::new();
    for (ri, r) in rings.iter().enumerate() {
        for i in 0..r.len() {
            let j = (i + 1) % r.len();
            let a = copy_out(ri, i);
            let b = copy_in(ri, j);
            faces.push(vec![bot(a), bot(b), top(b), top(a)]);
        }
    }
    // Caps.
    let mut cdt: ConstrainedDelaunayTriangulation<Point2<f64>> =
        ConstrainedDelaunayTriangulation::new();
    let mut handles = BTreeMap::new();
    for k in visits.keys() {
        let p = positions_2d[sectors[k].base];
        let h = cdt
            .insert(Point2::new(p.x, p.y))
            .map_err(|_| ExtrudeError::Crossing { x: p.x, y: p.y })?;
        handles.insert(*k, h);
    }
    for r in &rings {
        for i in 0..r.len() {
            let (a, b) = (r[i], r[(i + 1) % r.len()]);
            let (ha, hb) = (handles[&key(a)], handles[&key(b)]);
            if cdt.exists_constraint(ha, hb) {
                continue;
            }
            if cdt.try_add_constraint(ha, hb).is_empty() {
                return Err(ExtrudeError::Crossing { x: a.x, y: a.y });
            }
        }
    }
    for f in cdt.inner_faces() {
        let ps = f.positions();
        let pts: Vec<DVec2> = ps.iter().map(|p| DVec2::new(p.x, p.y)).collect();
        let c = (pts[0] + pts[1] + pts[2]) / 3.0;
        if rings
            .iter()
            .filter(|r| super::union::ring_contains(r, c))
            .count()
            % 2
            == 0
        {
            continue;
        }
        let ids: Vec<usize> = pts
            .iter()
            .map(|&p| {
                let s = &sectors[&key(p)];
                if s.spans.len() == 1 {
                    return s.base;
                }
                let a = angle(c - p);
                let pick = s
                    .spans
                    .iter()
                    .position(|&(lo, hi)| ccw_from(lo, a) < ccw_from(lo, hi))
                    .unwrap_or(0);
                s.base + pick
            })
            .collect();
        // spade's faces are counter-clockwise: the top cap faces up, the bottom cap down.
        faces.push(ids.iter().map(|&l| top(l)).collect());
        faces.push(ids.iter().rev().map(|&l| bot(l)).collect());
    }
    mesh.kinds.extend(std::iter::repeat_n(
        crate::mesh::FaceKind::Other,
        faces.len(),
    ));
    mesh.faces.extend(faces);
    Ok(())
}

/// Inserts every vertex (of any ring, the same ring included) that lies within `tol` of the
/// interior of an edge into that edge (after merging vertices closer than `tol`), so that a ring touching itself
/// or another ring on an edge shares an exact vertex there (the cap triangulation would split
/// the edge otherwise, and walls and caps would no longer share edges).
pub fn split_touching(rings: &mut [Vec<DVec2>], tol: f64) {
    // Vertices within `tol` of an earlier one become that one.
    let mut seen: Vec<DVec2> = Vec::new();
    for ring in rings.iter_mut() {
        for v in ring.iter_mut() {
            match seen.iter().find(|s| s.distance(*v) <= tol) {
                Some(s) => *v = *s,
                None => seen.push(*v),
            }
        }
        ring.dedup_by(|a, b| key(*a) == key(*b));
        while ring.len() > 1 && key(ring[0]) == key(ring[ring.len() - 1]) {
            ring.pop();
        }
    }
    let all = seen;
    for ring in rings.iter_mut() {
        let n = ring.len();
        let mut out = Vec::with_capacity(n);
        for k in 0..n {
            let (a, b) = (ring[k], ring[(k + 1) % n]);
            out.push(a);
            let d = b - a;
            let len2 = d.length_squared();
            if len2 == 0.0 {
                continue;
            }
            let (lo, hi) = (a.min(b) - tol, a.max(b) + tol);
            let mut on: Vec<(f64, DVec2)> = all
                .iter()
                .filter(|v| v.cmpge(lo).all() && v.cmple(hi).all())
                .filter_map(|&v| {
                    let t = (v - a).dot(d) / len2;
                    let inner = t > 0.0 && t < 1.0 && v.distance(a) > tol && v.distance(b) > tol;
                    (inner && super::union::segment_distance(v, a, b) <= tol).then_some((t, v))
                })
                .collect();
            on.sort_by(|x, y| x.0.total_cmp(&y.0));
            on.dedup_by(|x, y| key(x.1) == key(y.1));
            out.extend(on.into_iter().map(|(_, v)| v));
        }
        *ring = out;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{CheckOptions, check::check};

    fn sq(x0: f64, y0: f64, s: f64) -> Vec<DVec2> {
        vec![
            DVec2::new(x0, y0),
            DVec2::new(x0 + s, y0),
            DVec2::new(x0 + s, y0 + s),
            DVec2::new(x0, y0 + s),
        ]
    }

    #[test]
    fn square_with_hole_is_closed() {
        let mut hole = sq(1.0, 1.0, 1.0);
        hole.reverse();
        let p = Polygon {
            outer: sq(0.0, 0.0, 3.0),
            holes: vec![hole],
        };
        let mut m = Mesh::default();
        extrude_into(&mut m, &p, 0.0, 2.0).unwrap();
        let r = check(&m, &CheckOptions::default());
        assert!(r.is_closed(), "{}", r.summary());
        assert!((r.volume - 16.0).abs() < 1e-9, "{}", r.volume);
    }

    #[test]
    fn pinched_outlines_are_closed() {
        // Two squares touching at a corner, as one ring visiting (1, 1) twice.
        let bow = Polygon {
            outer: vec![
                DVec2::new(0.0, 0.0),
                DVec2::new(1.0, 0.0),
                DVec2::new(1.0, 1.0),
                DVec2::new(2.0, 1.0),
                DVec2::new(2.0, 2.0),
                DVec2::new(1.0, 2.0),
                DVec2::new(1.0, 1.0),
                DVec2::new(0.0, 1.0),
            ],
            holes: vec![],
        };
        // A hole touching the outer ring at a vertex.
        let mut hole = vec![
            DVec2::new(0.0, 1.0),
            DVec2::new(1.0, 0.5),
            DVec2::new(1.0, 1.5),
        ];
        hole.reverse();
        let keyhole = Polygon {
            outer: sq(0.0, 0.0, 3.0).into_iter().chain([]).collect::<Vec<_>>(),
            holes: vec![hole],
        };
        // The outer ring needs the touching vertex (0, 1) on its left edge.
        let keyhole = Polygon {
            outer: {
                let mut o = keyhole.outer.clone();
                o.push(DVec2::new(0.0, 1.0));
                o
            },
            ..keyhole
        };
        for (p, vol) in [(bow, 2.0), (keyhole, 9.0 - 0.5)] {
            let mut m = Mesh::default();
            extrude_into(&mut m, &p, 0.0, 1.0).unwrap();
            let r = check(&m, &CheckOptions::default());
            assert!(r.is_closed(), "{}", r.summary());
            assert!((r.volume - vol).abs() < 1e-9, "{} vs {vol}", r.volume);
        }
    }
}
