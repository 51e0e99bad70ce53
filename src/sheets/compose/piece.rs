//! What every copy of one piece shares, in net coordinates: its compensated outline, its fold
//! lines (net folds and tab hinges) with the clear distance each end needs, slits, tabs and
//! placed edge-match labels.
//!
//! **Webs.** Where several folds meet at a vertex (the fan of a smoothed tile, a cube corner),
//! perforations of neighbouring folds would come closer than the material can hold together.
//! Each fold end keeps its dashes at least [`FOLD_WEB_MM`] from the dashes of every other fold
//! and from every cut line through the same vertex: two rays at angle `t` are `2 r sin(t/2)`
//! apart at distance `r` from the vertex, a ray is `r sin(t)` from a cut line, so the end's
//! clear distance is the largest `FOLD_WEB_MM / (2 sin(t/2))` and `FOLD_WEB_MM / sin(t)` over
//! its neighbours (a fold whose clear ends leave no room gets no dash; see
//! [`super::dash_intervals`]).

use super::labels::{FOLD_CLEAR_EM, PlacedLabel, quad_inside};
use super::{CAP_HEIGHT_EM, ComposeError, SLIT_TOL_MM, TEXT_ADVANCE_EM};
use crate::net::{FoldKind, Net, Piece};
use crate::sheets::kerf::{self, Outline};
use crate::unfold::geom2::centroid;
use glam::DVec2;

/// Uncut material kept between dashes of neighbouring folds and between a dash and a cut line
/// (mm), *proposed*.
pub const FOLD_WEB_MM: f64 = 1.0;
/// Fold ends closer than this (mm) share a vertex.
pub const SAME_VERTEX_MM: f64 = 1e-6;
/// Smallest font size of a part label (mm).
pub const MIN_PART_LABEL_MM: f64 = 1.5;

/// Where the part label of a piece goes (net coordinates): centred in the piece's largest
/// face, along that face's longest edge, as large as fits (up to the requested size).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PartLabel {
    /// Centre of the glyph box.
    pub centre: DVec2,
    /// Unit baseline direction.
    pub along: DVec2,
    /// Font size (mm).
    pub size_mm: f64,
    /// Glyph box of the longest label text of the piece's copies (numbers keep clear of it).
    pub glyph_box: [DVec2; 4],
}

/// The part label of a piece for texts up to `text`'s length (see [`PartLabel`]).
pub(super) fn part_label(piece: &Piece, text: &str, max_mm: f64) -> Option<PartLabel> {
    let face = piece.faces.iter().max_by(|a, b| {
        kerf::signed_area2(&a.polygon)
            .abs()
            .total_cmp(&kerf::signed_area2(&b.polygon).abs())
    })?;
    let poly = &face.polygon;
    let n = poly.len();
    let along = (0..n)
        .map(|i| poly[(i + 1) % n] - poly[i])
        .max_by(|x, y| x.length_squared().total_cmp(&y.length_squared()))?
        .normalize_or_zero();
    let centre = centroid(poly);
    let bx = |size: f64, grow: f64| {
        let hw = 0.5 * text.chars().count() as f64 * TEXT_ADVANCE_EM * size + grow;
        let hh = 0.5 * CAP_HEIGHT_EM * size + grow;
        let up = along.perp();
        [
            centre - along * hw - up * hh,
            centre + along * hw - up * hh,
            centre + along * hw + up * hh,
            centre - along * hw + up * hh,
        ]
    };
    let mut size = max_mm.max(MIN_PART_LABEL_MM);
    while size > MIN_PART_LABEL_MM && !quad_inside(&bx(size, FOLD_CLEAR_EM * size), poly) {
        size = (size * 0.9).max(MIN_PART_LABEL_MM);
    }
    Some(PartLabel {
        centre,
        along,
        size_mm: size,
        glyph_box: bx(size, 0.0),
    })
}

/// One fold line of a piece.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FoldLine {
    /// First end (net coordinates).
    pub a: DVec2,
    /// Second end.
    pub b: DVec2,
    /// Mountain or valley (tab hinges are mountains).
    pub kind: FoldKind,
    /// Distance from each end (a, b) that dashes must keep clear for the webs (mm).
    pub web: [f64; 2],
    /// True for the hinge of a glue tab (its own layer), false for a fold of the net.
    pub hinge: bool,
}

/// Tolerance (mm) for a tab point to stand on its edge.
const ON_EDGE_MM: f64 = 1e-6;

/// The part of edge `a -> b` a tab polygon stands on (the whole edge if it finds none).
fn tab_base(a: DVec2, b: DVec2, tab: &[DVec2]) -> (DVec2, DVec2) {
    let len = a.distance(b);
    if len == 0.0 {
        return (a, b);
    }
    let d = (b - a) / len;
    let on: Vec<f64> = tab
        .iter()
        .filter(|p| (**p - a).perp_dot(d).abs() <= ON_EDGE_MM)
        .map(|p| (*p - a).dot(d).clamp(0.0, len))
        .collect();
    if on.len() < 2 {
        return (a, b);
    }
    let lo = on.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = on.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let at = |t: f64| {
        if t <= 0.0 {
            a
        } else if t >= len {
            b
        } else {
            a + d * t
        }
    };
    (at(lo), at(hi))
}

/// What every copy of one piece shares, in net coordinates.
pub(super) struct PieceGeom {
    /// The kerf-compensated outline.
    pub cut: Outline,
    /// Fold lines.
    pub folds: Vec<FoldLine>,
    /// Cut edges inside the outline (both sides touching).
    pub slits: Vec<(DVec2, DVec2)>,
    /// Tab polygons.
    pub tabs: Vec<Vec<DVec2>>,
    /// Placed edge-match labels.
    pub labels: Vec<PlacedLabel>,
    /// The part label's place.
    pub part_label: Option<PartLabel>,
    /// Gaps narrower than the kerf, closed by compensation (see [`kerf::ClosedGap`]); their
    /// slits are in `slits` too.
    pub closed_gaps: Vec<kerf::ClosedGap>,
    /// Holes narrower than the kerf, cut as far inside as they allow.
    pub narrow_holes: Vec<kerf::NarrowHole>,
    /// Notches of the outline the beam cannot enter.
    pub filled: Option<kerf::FilledNotches>,
}

/// Clear distance needed by a ray `u` at a vertex next to another fold ray `w`.
fn fold_web(u: DVec2, w: DVec2) -> f64 {
    let half = 0.5 * u.angle_to(w).abs();
    FOLD_WEB_MM / (2.0 * half.sin()).max(f64::MIN_POSITIVE)
}

/// Clear distance needed by a ray `u` next to a cut line along `w`.
fn cut_web(u: DVec2, w: DVec2) -> f64 {
    let t = u.angle_to(w).abs();
    let s = if t >= std::f64::consts::FRAC_PI_2 {
        1.0
    } else {
        t.sin()
    };
    FOLD_WEB_MM / s.max(f64::MIN_POSITIVE)
}

/// The clear distance of both ends of every fold (see the module docs).
pub fn fold_webs(folds: &[(DVec2, DVec2, FoldKind)], outline: &Outline) -> Vec<[f64; 2]> {
    let same = |p: DVec2, q: DVec2| p.distance(q) <= SAME_VERTEX_MM;
    let end_web = |i: usize, v: DVec2, u: DVec2| -> f64 {
        let mut r: f64 = 0.0;
        for (j, &(a, b, _)) in folds.iter().enumerate() {
            if j == i {
                continue;
            }
            if same(a, v) {
                r = r.max(fold_web(u, b - a));
            } else if same(b, v) {
                r = r.max(fold_web(u, a - b));
            }
        }
        for ring in outline.rings() {
            let n = ring.len();
            for k in 0..n {
                let (p, q) = (ring[k], ring[(k + 1) % n]);
                if same(p, v) {
                    r = r.max(cut_web(u, q - p));
                } else if same(q, v) {
                    r = r.max(cut_web(u, p - q));
                }
            }
        }
        r
    };
    folds
        .iter()
        .enumerate()
        .map(|(i, &(a, b, _))| [end_web(i, a, b - a), end_web(i, b, a - b)])
        .collect()
}

pub(super) fn piece_geom(
    net: &Net,
    pid: usize,
    kerf_mm: f64,
    tile: &str,
    labels: &[PlacedLabel],
    part_label: Option<PartLabel>,
) -> Result<PieceGeom, ComposeError> {
    let piece = &net.pieces[pid];
    let kerr = |source| ComposeError::Kerf {
        tile: tile.to_string(),
        piece: pid,
        source,
    };
    let raw = kerf::piece_outline(piece).map_err(kerr)?;
    let comp = kerf::compensate(&raw, kerf_mm).map_err(kerr)?;
    let cut = comp.outline;
    let mut gap_slits: Vec<(DVec2, DVec2)> =
        comp.closed_gaps.iter().filter_map(|g| g.slit).collect();
    gap_slits.extend(comp.filled.iter().flat_map(|f| f.slits.iter().copied()));
    let mut folds: Vec<(DVec2, DVec2, FoldKind)> = net
        .folds
        .iter()
        .filter(|f| f.piece == pid)
        .map(|f| (f.a, f.b, f.kind))
        .collect();
    let side = |edge: usize, face: usize| {
        net.cuts
            .iter()
            .find(|c| c.piece == pid && c.edge == edge && c.face == face)
    };
    let net_folds = folds.len();
    for t in &piece.tabs {
        // A tab folds behind its face: a mountain fold along the part of its cut edge the tab
        // stands on (a trimmed tab may stand on part of it only).
        match side(t.edge, t.face) {
            Some(c) => {
                let (a, b) = tab_base(c.a, c.b, &t.polygon);
                folds.push((a, b, FoldKind::Mountain));
            }
            None if t.polygon.len() >= 2 => {
                folds.push((t.polygon[0], t.polygon[1], FoldKind::Mountain));
            }
            None => {}
        }
    }
    let tabbed =
        |edge: usize, face: usize| piece.tabs.iter().any(|t| t.edge == edge && t.face == face);
    let mut slits: Vec<(DVec2, DVec2)> = Vec::new();
    let mut slit_edges: Vec<usize> = Vec::new();
    for c in net.cuts.iter().filter(|c| c.piece == pid) {
        if tabbed(c.edge, c.face) || slit_edges.contains(&c.edge) {
            continue;
        }
        let m = 0.5 * (c.a + c.b);
        let d = raw
            .rings()
            .map(|r| kerf::point_ring_distance(m, r))
            .fold(f64::INFINITY, f64::min);
        if d > SLIT_TOL_MM {
            slits.push((c.a, c.b));
            slit_edges.push(c.edge);
        }
    }
    slits.extend(gap_slits);
    let webs = fold_webs(&folds, &raw);
    let folds = folds
        .into_iter()
        .zip(webs)
        .enumerate()
        .map(|(k, ((a, b, kind), web))| FoldLine {
            a,
            b,
            kind,
            web,
            hinge: k >= net_folds,
        })
        .collect();
    Ok(PieceGeom {
        cut,
        folds,
        slits,
        tabs: piece.tabs.iter().map(|t| t.polygon.clone()).collect(),
        labels: labels.iter().filter(|l| l.piece == pid).cloned().collect(),
        part_label,
        closed_gaps: comp.closed_gaps,
        narrow_holes: comp.narrow_holes,
        filled: comp.filled,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn webs_grow_as_folds_crowd() {
        let o = Outline {
            outer: vec![
                DVec2::new(-50.0, -50.0),
                DVec2::new(50.0, -50.0),
                DVec2::new(50.0, 50.0),
                DVec2::new(-50.0, 50.0),
            ],
            holes: vec![],
        };
        let ray = |deg: f64| {
            (
                DVec2::ZERO,
                DVec2::from_angle(deg.to_radians()) * 40.0,
                FoldKind::Mountain,
            )
        };
        // Two folds 90 degrees apart meeting inside the piece: r = 1 / (2 sin 45).
        let w = fold_webs(&[ray(0.0), ray(90.0)], &o);
        assert!((w[0][0] - 1.0 / 2f64.sqrt()).abs() < 1e-12 && w[0][1] == 0.0);
        // Ten degrees apart: r = 1 / (2 sin 5) = 5.74 mm.
        let w = fold_webs(&[ray(0.0), ray(10.0)], &o);
        assert!((w[1][0] - 1.0 / (2.0 * 5f64.to_radians().sin())).abs() < 1e-9);
        // A fold leaving a cut corner at 30 degrees to the cut: r = 1 / sin 30 = 2.
        let corner = (
            DVec2::new(-50.0, -50.0),
            DVec2::new(-50.0, -50.0) + DVec2::from_angle(30f64.to_radians()) * 20.0,
            FoldKind::Valley,
        );
        let w = fold_webs(&[corner], &o);
        assert!((w[0][0] - 2.0).abs() < 1e-9, "{w:?}");
    }
}
