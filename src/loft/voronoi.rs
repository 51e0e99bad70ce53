//! The periodic Voronoi decomposition of one layer (spade's Delaunay triangulation): every
//! site is wrapped into the domain and inserted with its eight periodic copies, so the cells
//! near the domain's edges are those of the infinite periodic pattern. Each cell is a convex
//! polygon of circumcentres; [`LayerCells`] keeps, per site, the cell at its own (unwrapped)
//! position, whole, and the pieces of all its copies' cells clipped to the domain.

use super::lines::{PERIOD, wrap};
use glam::DVec2;
use spade::handles::FixedVertexHandle;
use spade::{DelaunayTriangulation, Point2, Triangulation};
use std::collections::BTreeMap;

/// Two cell corners closer than this (domain units, about 1e-10 mm on a 100 mm domain) are
/// one corner: co-circular sites give two Delaunay triangles with the same circumcentre.
pub const CORNER_MERGE: f64 = 1e-12;

/// The cells of one layer.
#[derive(Debug, Clone, Default)]
pub struct LayerCells {
    /// Per site (input order): its cell at its unwrapped position (counter-clockwise), or
    /// empty when the site coincides with an earlier site (that one owns the cell).
    pub whole: Vec<Vec<DVec2>>,
    /// Per site: the pieces of its periodic cells inside the domain (counter-clockwise).
    pub clipped: Vec<Vec<Vec<DVec2>>>,
    /// Sites that coincide with an earlier site (after wrapping), as (site, earlier site).
    pub coincident: Vec<(usize, usize)>,
    /// Delaunay triangles whose three sites belong to one group, with their circumcentre in
    /// the domain: a violation of the thesis' curve condition (a corner shared by three cells
    /// of one union).
    pub curve_violations: usize,
}

/// Why a layer has no decomposition.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VoronoiError {
    /// A site is not a finite point.
    #[error("a Voronoi site is not a finite point")]
    BadSite,
    /// A cell that reaches into the domain is unbounded (too few sites for the periodic
    /// copies to close it).
    #[error("too few sites: a Voronoi cell in the domain is unbounded")]
    Unbounded,
}

/// Decomposes a layer: `sites` are (group, unwrapped position).
pub fn decompose(sites: &[(usize, DVec2)]) -> Result<LayerCells, VoronoiError> {
    let n = sites.len();
    let shifts: Vec<DVec2> = (-1..=1)
        .flat_map(|a| (-1..=1).map(move |b| DVec2::new(a as f64, b as f64) * PERIOD))
        .collect();
    // Distinct wrapped sites (a site on top of an earlier one is reported, not inserted).
    let mut first_at: BTreeMap<(u64, u64), usize> = BTreeMap::new();
    let mut coincident = Vec::new();
    let mut kept: Vec<(usize, DVec2, DVec2)> = Vec::with_capacity(n);
    for (s, &(_, p)) in sites.iter().enumerate() {
        if !p.is_finite() {
            return Err(VoronoiError::BadSite);
        }
        let w = wrap(p);
        let key = ((w.x + 0.0).to_bits(), (w.y + 0.0).to_bits());
        if let Some(&e) = first_at.get(&key) {
            coincident.push((s, e));
            continue;
        }
        first_at.insert(key, s);
        kept.push((s, w, p - w));
    }
    // Every kept site and its eight periodic copies, bulk loaded (order kept: the handle of
    // point i is i).
    let mut points = Vec::with_capacity(kept.len() * shifts.len());
    let mut owner: Vec<Option<(usize, DVec2)>> = Vec::with_capacity(points.capacity());
    let mut own_handle: Vec<Option<FixedVertexHandle>> = vec![None; n];
    for &sh in &shifts {
        for &(s, w, own) in &kept {
            let q = w + sh;
            if (sh - own).length_squared() < 1e-18 {
                own_handle[s] = Some(FixedVertexHandle::from_index(points.len()));
            }
            points.push(Point2::new(q.x, q.y));
            owner.push(Some((s, sh)));
        }
    }
    let count = points.len();
    let tri: DelaunayTriangulation<Point2<f64>> =
        DelaunayTriangulation::bulk_load_stable(points).map_err(|_| VoronoiError::BadSite)?;
    if tri.num_vertices() != count {
        return Err(VoronoiError::BadSite);
    }
    let cell_of = |h: FixedVertexHandle| -> Option<Vec<DVec2>> {
        let v = tri.vertex(h);
        let mut pts: Vec<DVec2> = Vec::new();
        for e in v.out_edges() {
            let f = e.face().as_inner()?;
            let c = f.circumcenter();
            let c = DVec2::new(c.x, c.y);
            if pts
                .last()
                .is_none_or(|l: &DVec2| (*l - c).length() > CORNER_MERGE)
            {
                pts.push(c);
            }
        }
        while pts.len() > 1 && (pts[0] - pts[pts.len() - 1]).length() <= CORNER_MERGE {
            pts.pop();
        }
        Some(pts)
    };
    let mut whole = vec![Vec::new(); n];
    let mut clipped = vec![Vec::new(); n];
    for v in tri.fixed_vertices() {
        let Some((s, _)) = owner.get(v.index()).copied().flatten() else {
            continue;
        };
        let p = tri.vertex(v).position();
        // Cells of copies far outside the domain cannot reach it: every cell lies within the
        // distance to its farthest corner, which is below a period for any usable layer.
        let cell = cell_of(v);
        if own_handle[s] == Some(v) {
            whole[s] = cell.clone().ok_or(VoronoiError::Unbounded)?;
        }
        match cell {
            Some(c) => {
                let piece = clip_to_domain(&c);
                if piece.len() >= 3 {
                    clipped[s].push(piece);
                }
            }
            None => {
                if p.x.abs() <= 1.0 + PERIOD * 0.5 && p.y.abs() <= 1.0 + PERIOD * 0.5 {
                    return Err(VoronoiError::Unbounded);
                }
            }
        }
    }
    let mut curve_violations = 0;
    for f in tri.inner_faces() {
        let g: Vec<usize> = f
            .vertices()
            .iter()
            .filter_map(|v| owner[v.fix().index()].map(|(s, _)| sites[s].0))
            .collect();
        if g.len() == 3 && g[0] == g[1] && g[1] == g[2] {
            let c = f.circumcenter();
            if (-1.0..1.0).contains(&c.x) && (-1.0..1.0).contains(&c.y) {
                curve_violations += 1;
            }
        }
    }
    Ok(LayerCells {
        whole,
        clipped,
        coincident,
        curve_violations,
    })
}

/// Clips a convex counter-clockwise polygon to the domain square [-1, 1]^2
/// (Sutherland-Hodgman). Edge crossings are computed from the edge's end points in a fixed
/// order, so two cells sharing an edge get bit-identical crossing points.
pub fn clip_to_domain(poly: &[DVec2]) -> Vec<DVec2> {
    let mut out: Vec<DVec2> = poly.to_vec();
    // (axis, bound, keep when coordinate <= bound (true) or >= bound (false))
    for (axis, bound, below) in [
        (0, 1.0, true),
        (0, -1.0, false),
        (1, 1.0, true),
        (1, -1.0, false),
    ] {
        if out.is_empty() {
            break;
        }
        let inside = |p: DVec2| {
            let c = if axis == 0 { p.x } else { p.y };
            if below { c <= bound } else { c >= bound }
        };
        let mut next = Vec::with_capacity(out.len() + 2);
        for i in 0..out.len() {
            let a = out[i];
            let b = out[(i + 1) % out.len()];
            let (ia, ib) = (inside(a), inside(b));
            if ia {
                next.push(a);
            }
            if ia != ib {
                next.push(crossing(a, b, axis, bound));
            }
        }
        out = next;
    }
    out.dedup_by(|a, b| (*a - *b).length() <= CORNER_MERGE);
    while out.len() > 1 && (out[0] - out[out.len() - 1]).length() <= CORNER_MERGE {
        out.pop();
    }
    if out.len() < 3 || signed_area(&out) <= 0.0 {
        return Vec::new();
    }
    out
}

fn crossing(a: DVec2, b: DVec2, axis: usize, bound: f64) -> DVec2 {
    let (p, q) = if (a.x, a.y) <= (b.x, b.y) {
        (a, b)
    } else {
        (b, a)
    };
    let (pc, qc) = if axis == 0 { (p.x, q.x) } else { (p.y, q.y) };
    let t = (bound - pc) / (qc - pc);
    let r = p + (q - p) * t;
    if axis == 0 {
        DVec2::new(bound, r.y)
    } else {
        DVec2::new(r.x, bound)
    }
}

/// Signed area (positive counter-clockwise).
pub fn signed_area(p: &[DVec2]) -> f64 {
    let n = p.len();
    (0..n).map(|i| p[i].perp_dot(p[(i + 1) % n])).sum::<f64>() * 0.5
}
