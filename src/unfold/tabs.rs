//! Glue tabs on cut edges.
//!
//! Every cut edge has two sides in the net; exactly one gets a tab. A tab is a trapezoid
//! outside its face, standing on the edge: width `w = min(tab_mm, L / 2)` for an edge of
//! length L, ends at 45 degrees, so it degenerates to a triangle (apex height L / 2) on short
//! edges. A tab that would overlap a face or another tab of its piece is tried on the partner
//! side, then shrunk (see [`SHRINK`]); if even the smallest tab fits on neither side the edge
//! is left without a tab and counted in [`TabReport::missing`]. Tabs never overlap anything.
//!
//! Every candidate is first trimmed to the face it will be glued under ([`clip`]): carried by
//! the seam's isometry onto the partner face it must lie inside that face, shrunk by
//! [`TAB_FACE_MARGIN_MM`], and outside every tab already glued under the same face (edges are
//! visited in id order, so earlier edges keep their tabs whole: deterministic). Edges with one
//! side only (an open mesh's boundary) have nothing to be glued to and get no tab
//! ([`TabReport::open`]), nor do edges with more than two sides (non-manifold: the mesh does not
//! say which two glue together; [`TabReport::non_manifold`]).

mod clip;
pub use clip::{GlueRegion, TAB_FACE_MARGIN_MM};

use super::Prepared;
use super::overlap::{Grid, OVERLAP_EPS_MM, Tri};
use crate::net::{Net, Tab};
use glam::DVec2;

/// Width factors tried in turn, on the preferred side then the partner side.
pub const SHRINK: [f64; 7] = [1.0, 0.7, 0.5, 0.35, 0.25, 0.18, 0.12];

/// Parts of the edge a tab may stand on, as fractions (start, end) along the edge, tried in
/// turn for every width: the whole edge first, then bases kept clear of a crowded end.
pub const BASES: [(f64, f64); 8] = [
    (0.0, 1.0),
    (0.2, 1.0),
    (0.0, 0.8),
    (0.2, 0.8),
    (0.35, 1.0),
    (0.0, 0.65),
    (0.5, 1.0),
    (0.0, 0.5),
];

/// Clearance (mm) a tab keeps, where it can, from faces and tabs that do not meet its edge's
/// endpoints: about one laser kerf, so that kerf compensation does not weld the tab to its
/// neighbour. Tabs that fit only closer are still placed (after every clear variant failed).
pub const TAB_CLEARANCE_MM: f64 = 0.2;

/// Tabs below this width (mm) are not worth cutting; an edge that allows no wider tab is left
/// without one.
pub const MIN_TAB_MM: f64 = 0.5;

/// What tab placement achieved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TabReport {
    /// Tabs placed at full width.
    pub full: usize,
    /// Tabs placed shrunk or on part of their edge.
    pub shrunk: usize,
    /// Cut edges long enough for a tab that got none (nothing fitted on either side).
    pub missing: usize,
    /// Cut edges shorter than two [`MIN_TAB_MM`]: too short for any tab, so none is tried.
    pub short: usize,
    /// Open-boundary edges (one side only): nothing to glue to, so no tab.
    pub open: usize,
    /// Non-manifold edges (three or more sides, e.g. a fin on a body): which two sides glue
    /// together is not defined by the mesh, so none gets a tab.
    pub non_manifold: usize,
}

/// Triangles of a simple polygon (ear clipping).
pub fn polygon_tris(poly: &[DVec2]) -> Vec<Tri> {
    let p3: Vec<glam::DVec3> = poly.iter().map(|p| p.extend(0.0)).collect();
    crate::mesh::stl::triangulate_face(&p3)
        .into_iter()
        .map(|t| [poly[t[0]], poly[t[1]], poly[t[2]]])
        .collect()
}

/// The tab polygon (counter-clockwise) outside the edge a -> b of a counter-clockwise face,
/// `None` when the tab would be narrower than [`MIN_TAB_MM`].
pub fn tab_polygon(a: DVec2, b: DVec2, width: f64) -> Option<Vec<DVec2>> {
    let d = b - a;
    let len = d.length();
    let w = width.min(0.5 * len);
    if w < MIN_TAB_MM || len == 0.0 {
        return None;
    }
    let t = d / len;
    let n = DVec2::new(t.y, -t.x); // right of a -> b: outside a CCW face
    let top = len - 2.0 * w;
    let poly = if top <= 1e-9 * len {
        vec![b, a, a + 0.5 * d + 0.5 * len * n]
    } else {
        vec![b, a, a + w * n + w * t, b + w * n - w * t]
    };
    // [b, a, ...] runs clockwise around the tab's interior on the right; make it CCW.
    let mut poly = poly;
    if super::geom2::signed_area2(&poly) < 0.0 {
        poly.reverse();
    }
    Some(poly)
}

/// Adds tabs of nominal width `tab_mm` to every cut edge of the net (none when `tab_mm` is 0).
pub fn add_tabs(prep: &Prepared, net: &mut Net, tab_mm: f64) -> TabReport {
    let mut report = TabReport::default();
    if tab_mm <= 0.0 {
        return report;
    }
    let nfaces = prep.mesh.faces.len();
    // One grid per piece holding its faces and placed tabs.
    let cell = 2.0 * prep.typical_edge.max(tab_mm);
    let mut grids: Vec<Grid> = net
        .pieces
        .iter()
        .map(|p| {
            let mut g = Grid::new(cell, OVERLAP_EPS_MM);
            for f in &p.faces {
                for t in prep.face_tris(f.face, &f.polygon) {
                    g.insert(f.face, t);
                }
            }
            g
        })
        .collect();
    // Pair the two sides of every cut edge, in edge-id order.
    let mut sides: Vec<Vec<usize>> = vec![Vec::new(); prep.topo.edges.len()];
    for (i, c) in net.cuts.iter().enumerate() {
        sides[c.edge].push(i);
    }
    // Faces at each vertex, and the edge of each placed tab (owner nfaces + i), so that the
    // clearance test can ignore what meets the tab's own edge at its endpoints.
    let mut faces_at: Vec<Vec<usize>> = vec![Vec::new(); prep.mesh.positions.len()];
    for (f, l) in prep.mesh.faces.iter().enumerate() {
        for &v in l {
            faces_at[v].push(f);
        }
    }
    let mut tab_edge: Vec<usize> = Vec::new();
    // Where every face is placed, and the tabs glued under it so far (in its coordinates).
    let mut placed_at: Vec<Option<(usize, usize)>> = vec![None; nfaces];
    for (pi, p) in net.pieces.iter().enumerate() {
        for (k, f) in p.faces.iter().enumerate() {
            placed_at[f.face] = Some((pi, k));
        }
    }
    let mut under: Vec<Vec<Vec<DVec2>>> = vec![Vec::new(); nfaces];
    for (edge, s) in sides.iter().enumerate() {
        if s.is_empty() {
            continue;
        }
        if s.len() < 2 {
            report.open += 1;
            continue;
        }
        if s.len() > 2 {
            report.non_manifold += 1;
            continue;
        }
        let [u, v] = prep.topo.edges[edge].v;
        let c0 = &net.cuts[s[0]];
        if c0.a.distance(c0.b) < 2.0 * MIN_TAB_MM {
            report.short += 1;
            continue;
        }
        let meets = |owner: usize| -> bool {
            if owner < nfaces {
                faces_at[u].contains(&owner) || faces_at[v].contains(&owner)
            } else {
                let ev = prep.topo.edges[tab_edge[owner - nfaces]].v;
                ev.contains(&u) || ev.contains(&v)
            }
        };
        // Sides in cut order (the lower face first), so the choice is deterministic.
        let regions: Vec<Option<GlueRegion>> = s
            .iter()
            .map(|&ci| {
                let c = &net.cuts[ci];
                let other = s.iter().copied().find(|&o| o != ci)?;
                let p = &net.cuts[other];
                let (pp, pk) = placed_at[p.face]?;
                let poly = &net.pieces[pp].faces[pk].polygon;
                Some(GlueRegion::new(c.a, c.b, p.a, p.b, poly, &under[p.face]))
            })
            .collect();
        let mut placed = false;
        let tries = [true, false].into_iter().flat_map(|clear| {
            SHRINK
                .iter()
                .enumerate()
                .flat_map(move |(k, f)| BASES.iter().map(move |b| (clear, k, *f, *b)))
        });
        'outer: for (clear, k, factor, (s0, s1)) in tries {
            for (si, &ci) in s.iter().enumerate() {
                let c = &net.cuts[ci];
                let (a, b) = (c.a.lerp(c.b, s0), c.a.lerp(c.b, s1));
                let Some(poly) = tab_polygon(a, b, tab_mm * factor) else {
                    continue;
                };
                let Some(region) = &regions[si] else {
                    continue;
                };
                let Some(poly) = region.clip(&poly, 2.0 * MIN_TAB_MM) else {
                    continue;
                };
                let tris = polygon_tris(&poly);
                let g = &grids[c.piece];
                if tris
                    .iter()
                    .any(|t| g.first_overlap(*t, |_| false).is_some())
                {
                    continue;
                }
                if clear
                    && tris
                        .iter()
                        .any(|t| g.first_overlap_eps(*t, -TAB_CLEARANCE_MM, meets).is_some())
                {
                    continue;
                }
                let (piece, face) = (c.piece, c.face);
                for t in tris {
                    grids[piece].insert(nfaces + tab_edge.len(), t);
                }
                tab_edge.push(edge);
                let partner_face = net.cuts[s[1 - si]].face;
                under[partner_face]
                    .push(poly.iter().map(|&p| region.to_partner.apply(p)).collect());
                net.pieces[piece].tabs.push(Tab {
                    edge,
                    face,
                    polygon: poly,
                });
                if k == 0 && (s0, s1) == (0.0, 1.0) {
                    report.full += 1;
                } else {
                    report.shrunk += 1;
                }
                placed = true;
                break 'outer;
            }
        }
        if !placed {
            report.missing += 1;
        }
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_and_triangle() {
        let t = tab_polygon(DVec2::ZERO, DVec2::new(20.0, 0.0), 5.0).unwrap();
        assert_eq!(t.len(), 4);
        // Below the edge (outside a CCW face lying above it), area of the trapezoid.
        assert!(t.iter().all(|p| p.y <= 1e-12));
        let area = super::super::geom2::signed_area2(&t) / 2.0;
        assert!((area - (20.0 + 10.0) / 2.0 * 5.0).abs() < 1e-9);
        let tri = tab_polygon(DVec2::ZERO, DVec2::new(6.0, 0.0), 5.0).unwrap();
        assert_eq!(tri.len(), 3);
        assert!(tri.iter().any(|p| (p.y + 3.0).abs() < 1e-12));
        assert!(tab_polygon(DVec2::ZERO, DVec2::new(0.5, 0.0), 5.0).is_none());
    }
}
