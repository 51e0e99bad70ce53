//! Part outlines and kerf compensation.
//!
//! The outline of a net piece is the union of its face polygons and its glue-tab polygons
//! (i_overlay boolean union, non-zero fill): one outer ring, counter-clockwise, and possibly
//! holes, clockwise, in net coordinates (mm, y up).
//!
//! Kerf compensation offsets that outline with i_overlay's polygon offsetting so the beam runs
//! half a kerf outside the part: the outer ring grows by kerf/2 and holes shrink by kerf/2.
//! Fold dashes and etched labels are never offset (their beam runs on the line itself).
//!
//! **Joins: miter.** A convex corner of the part stays sharp with either a miter or a round
//! join (the beam disc touches the corner point), but a round join is approximated by chords
//! that lie inside the true arc, so the beam passes closer than kerf/2 to the corner and bites
//! into it; a miter keeps the beam path to straight segments at exactly kerf/2 from every edge.
//! Corners with an interior angle below [`MITER_MIN_ANGLE_DEG`] are clipped by the library
//! instead of growing a long spike (for kerf 0.2 mm a 10 degree corner already reaches 0.57 mm
//! out).
//!
//! **Smallest feature.** Compensation refuses a kerf larger than the smallest feature of the
//! outline, where a feature is a run of consecutive edges between two corners (vertices turning
//! by more than [`FEATURE_CORNER_DEG`]), so a smooth curve made of many short chords is one
//! long feature while a short tooth or notch between sharp corners is a short one. It also
//! refuses an offset that makes a hole vanish or split.
//!
//! **Closed gaps.** Where two flaps of a part come closer than the kerf (a tab corner touching
//! the next face), growing the outline closes the gap and leaves the waste behind it as an
//! extra ring outside the original outline. That is not an error: the ring is cut as a hole and
//! a slit through the gap parts the flaps ([`ClosedGap`]).

use crate::net::Piece;
use glam::DVec2;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::overlay::FloatOverlay;
use i_overlay::mesh::float::outline::offset::OutlineOffset;
use i_overlay::mesh::float::style::{LineJoin, OutlineStyle};

/// Corners with an interior angle (degrees) below this are clipped instead of mitred.
pub const MITER_MIN_ANGLE_DEG: f64 = 5.0;
/// A vertex turning by more than this (degrees) is a corner, ending a feature.
pub const FEATURE_CORNER_DEG: f64 = 30.0;
/// Edges shorter than this (mm) are rounding left-overs of the boolean union (its integer grid
/// is far finer, about 1e-15 mm at net sizes) and are ignored when measuring features.
pub const SLIVER_EDGE_MM: f64 = 1e-6;
/// A vertex closer than this (mm) to another polygon's edge lies on it: the edge is split
/// there before the union, so a tab standing on part of a face edge shares exact vertices with
/// the face (the boolean engine does not weld nearly collinear overlapping edges by itself).
pub const T_JUNCTION_MM: f64 = 1e-6;
/// Largest coordinate magnitude (mm) accepted, far beyond any sheet: keeps the integer grid
/// of the boolean engine fine.
pub const MAX_COORD_MM: f64 = 1.0e6;

/// A part outline: one outer ring and its holes (net coordinates, mm, y up).
#[derive(Debug, Clone, PartialEq)]
pub struct Outline {
    /// The outer ring, counter-clockwise, not repeating its first point.
    pub outer: Vec<DVec2>,
    /// Holes, clockwise.
    pub holes: Vec<Vec<DVec2>>,
}

/// The shortest feature of an outline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Feature {
    /// Its length (mm): the summed length of the edges between two corners.
    pub length_mm: f64,
    /// Its midpoint (net coordinates): where to look.
    pub at: DVec2,
}

/// Why an outline cannot be built or compensated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KerfError {
    /// The kerf is negative or not finite.
    #[error("kerf {kerf_mm} mm is not a finite number >= 0")]
    InvalidKerf {
        /// The kerf.
        kerf_mm: f64,
    },
    /// The piece has no face, or a polygon has fewer than 3 points.
    #[error("piece {piece} has no usable polygon (a face or tab with fewer than 3 points)")]
    Empty {
        /// The piece.
        piece: usize,
    },
    /// A coordinate is NaN, infinite or absurdly large.
    #[error("piece {piece} has a coordinate that is not finite or beyond {MAX_COORD_MM} mm")]
    NonFinite {
        /// The piece.
        piece: usize,
    },
    /// The faces and tabs do not form one connected region.
    #[error("piece {piece}: faces and tabs form {shapes} separate regions instead of one")]
    Disconnected {
        /// The piece.
        piece: usize,
        /// Number of regions.
        shapes: usize,
    },
    /// The kerf is larger than the smallest feature of the outline.
    #[error(
        "kerf {kerf_mm} mm is larger than the smallest feature of the outline \
         ({feature_mm:.4} mm near ({x:.3}, {y:.3}) in net coordinates)"
    )]
    KerfTooLarge {
        /// The kerf.
        kerf_mm: f64,
        /// The feature's length.
        feature_mm: f64,
        /// Where (net x).
        x: f64,
        /// Where (net y).
        y: f64,
    },
    /// Offsetting by kerf/2 changed the number of rings (a hole vanished or a notch closed).
    #[error(
        "kerf {kerf_mm} mm changes the outline's shape: {rings_before} ring(s) before \
         compensation, {rings_after} after (a hole or slot narrower than the kerf)"
    )]
    TopologyChanged {
        /// The kerf.
        kerf_mm: f64,
        /// Rings before (outer + holes).
        rings_before: usize,
        /// Rings after.
        rings_after: usize,
    },
}

fn to_ring(points: &[DVec2]) -> Vec<[f64; 2]> {
    points.iter().map(|p| [p.x, p.y]).collect()
}

fn from_ring(ring: &[[f64; 2]]) -> Vec<DVec2> {
    ring.iter().map(|p| DVec2::new(p[0], p[1])).collect()
}

/// Twice the signed area (positive for counter-clockwise, y up).
pub use crate::unfold::geom2::signed_area2;

impl Outline {
    /// Area (mm^2): the outer ring minus the holes.
    pub fn area(&self) -> f64 {
        0.5 * (signed_area2(&self.outer) + self.holes.iter().map(|h| signed_area2(h)).sum::<f64>())
    }

    /// All rings, outer first.
    pub fn rings(&self) -> impl Iterator<Item = &Vec<DVec2>> {
        std::iter::once(&self.outer).chain(self.holes.iter())
    }

    fn as_shape(&self) -> Vec<Vec<[f64; 2]>> {
        self.rings().map(|r| to_ring(r)).collect()
    }

    /// The shortest feature over all rings (see the module docs); `None` for an empty outline.
    pub fn smallest_feature(&self) -> Option<Feature> {
        self.rings()
            .filter_map(|r| ring_smallest_feature(r))
            .min_by(|a, b| a.length_mm.total_cmp(&b.length_mm))
    }
}

/// The union outline of a piece's faces and tabs.
pub fn piece_outline(piece: &Piece) -> Result<Outline, KerfError> {
    let polys: Vec<&Vec<DVec2>> = piece
        .faces
        .iter()
        .map(|f| &f.polygon)
        .chain(piece.tabs.iter().map(|t| &t.polygon))
        .collect();
    if polys.is_empty() || polys.iter().any(|p| p.len() < 3) {
        return Err(KerfError::Empty { piece: piece.id });
    }
    if polys
        .iter()
        .flat_map(|p| p.iter())
        .any(|p| !p.is_finite() || p.abs().max_element() > MAX_COORD_MM)
    {
        return Err(KerfError::NonFinite { piece: piece.id });
    }
    let mut polys: Vec<Vec<DVec2>> = polys.into_iter().cloned().collect();
    split_t_junctions(&mut polys, T_JUNCTION_MM);
    // Non-zero fill: any orientation counts as filled, so a clockwise polygon cannot cancel.
    // The i32 engine's grid (about 5e-7 mm for a 300 mm net) also welds vertices that differ
    // by rounding only.
    let contours: Vec<Vec<[f64; 2]>> = polys.iter().map(|p| to_ring(p)).collect();
    let shapes = FloatOverlay::<[f64; 2], i32>::from_subj(&contours)
        .overlay(OverlayRule::Subject, FillRule::NonZero);
    if shapes.len() > 1 {
        return Err(KerfError::Disconnected {
            piece: piece.id,
            shapes: shapes.len(),
        });
    }
    let mut rings = shapes.into_iter().flatten().map(|r| from_ring(&r));
    let outer = rings.next().ok_or(KerfError::Empty { piece: piece.id })?;
    Ok(Outline {
        outer,
        holes: rings.collect(),
    })
}

/// Inserts every vertex that lies within `tol` of the interior of another polygon's edge into
/// that edge (in order along the edge), so touching polygons share exact vertices.
pub fn split_t_junctions(polys: &mut [Vec<DVec2>], tol: f64) {
    let boxes: Vec<(DVec2, DVec2)> = polys
        .iter()
        .map(|p| {
            let lo = p.iter().fold(DVec2::splat(f64::INFINITY), |m, q| m.min(*q));
            let hi = p
                .iter()
                .fold(DVec2::splat(f64::NEG_INFINITY), |m, q| m.max(*q));
            (lo - tol, hi + tol)
        })
        .collect();
    let all: Vec<(usize, DVec2)> = polys
        .iter()
        .enumerate()
        .flat_map(|(i, p)| p.iter().map(move |&v| (i, v)))
        .collect();
    for (pi, poly) in polys.iter_mut().enumerate() {
        let (lo, hi) = boxes[pi];
        let near: Vec<DVec2> = all
            .iter()
            .filter(|(i, v)| *i != pi && v.cmpge(lo).all() && v.cmple(hi).all())
            .map(|(_, v)| *v)
            .collect();
        if near.is_empty() {
            continue;
        }
        let n = poly.len();
        let mut out = Vec::with_capacity(n);
        for k in 0..n {
            let (a, b) = (poly[k], poly[(k + 1) % n]);
            out.push(a);
            let d = b - a;
            let len2 = d.length_squared();
            if len2 == 0.0 {
                continue;
            }
            let mut on: Vec<(f64, DVec2)> = near
                .iter()
                .filter_map(|&v| {
                    let t = (v - a).dot(d) / len2;
                    let inner = t > 0.0 && t < 1.0 && v.distance(a) > tol && v.distance(b) > tol;
                    (inner && point_segment_distance(v, a, b) <= tol).then_some((t, v))
                })
                .collect();
            on.sort_by(|x, y| x.0.total_cmp(&y.0));
            on.dedup_by(|x, y| x.1.distance(y.1) <= tol);
            out.extend(on.into_iter().map(|(_, v)| v));
        }
        *poly = out;
    }
}

/// A gap between two flaps of a part narrower than the kerf (a tab corner touching the next
/// face, a slot narrower than the beam). Growing the outline closes the gap and leaves the
/// waste behind it as an extra hole, cut as an inner cut. Where the shortest segment from that
/// hole to the outer ring runs through the gap (outside the part), it is cut as a slit too, a
/// single beam pass that parts the flaps; otherwise the flaps stay joined by a sliver at most
/// a kerf wide, to be parted by hand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedGap {
    /// A vertex of the extra hole (net coordinates).
    pub at: DVec2,
    /// The slit through the gap, if one was found.
    pub slit: Option<(DVec2, DVec2)>,
}

/// A compensated outline.
#[derive(Debug, Clone, PartialEq)]
pub struct Compensated {
    /// The outline: outer ring grown, holes shrunk, plus the holes of closed gaps.
    pub outline: Outline,
    /// The closed gaps.
    pub closed_gaps: Vec<ClosedGap>,
}

/// The kerf-compensated outline: outer ring grown by `kerf_mm / 2`, holes shrunk by
/// `kerf_mm / 2`, miter joins. A kerf of 0 returns the outline unchanged.
///
/// Errors: [`KerfError::InvalidKerf`]; [`KerfError::KerfTooLarge`] for a kerf larger than
/// the smallest feature; [`KerfError::TopologyChanged`] when a hole vanishes or splits (extra
/// holes outside the original outer ring are closed gaps, see [`Compensated`]).
pub fn compensate(outline: &Outline, kerf_mm: f64) -> Result<Compensated, KerfError> {
    if !(kerf_mm.is_finite() && kerf_mm >= 0.0) {
        return Err(KerfError::InvalidKerf { kerf_mm });
    }
    if kerf_mm == 0.0 {
        return Ok(Compensated {
            outline: outline.clone(),
            closed_gaps: Vec::new(),
        });
    }
    if let Some(f) = outline.smallest_feature()
        && kerf_mm > f.length_mm
    {
        return Err(KerfError::KerfTooLarge {
            kerf_mm,
            feature_mm: f.length_mm,
            x: f.at.x,
            y: f.at.y,
        });
    }
    let style = OutlineStyle::new(0.5 * kerf_mm)
        .line_join(LineJoin::Miter(MITER_MIN_ANGLE_DEG.to_radians()));
    let shapes = outline.as_shape().outline_as::<i64>(&style);
    let rings_before = 1 + outline.holes.len();
    let rings_after: usize = shapes.iter().map(Vec::len).sum();
    let changed = KerfError::TopologyChanged {
        kerf_mm,
        rings_before,
        rings_after,
    };
    if shapes.len() != 1 {
        return Err(changed);
    }
    let mut rings = shapes.into_iter().flatten().map(|r| from_ring(&r));
    let outer = rings.next().unwrap_or_default();
    // A hole outside the original outer ring is waste enclosed by a closed gap; the others
    // are the original holes, shrunk, and must all survive.
    let (mut holes, mut closed_gaps) = (Vec::new(), Vec::new());
    let mut kept = 0;
    for h in rings {
        match h.first() {
            Some(&at) if !point_in_ring(at, &outline.outer) => closed_gaps.push(ClosedGap {
                at,
                slit: gap_slit(&h, &outer, outline, kerf_mm),
            }),
            _ => kept += 1,
        }
        holes.push(h);
    }
    if kept != outline.holes.len() {
        return Err(changed);
    }
    Ok(Compensated {
        outline: Outline { outer, holes },
        closed_gaps,
    })
}

/// The shortest run of edges between corners of one ring; a ring without corners (a smooth
/// closed curve) is one feature, its perimeter.
fn ring_smallest_feature(ring: &[DVec2]) -> Option<Feature> {
    // Drop sliver edges first.
    let mut pts: Vec<DVec2> = Vec::with_capacity(ring.len());
    for &p in ring {
        if pts
            .last()
            .is_none_or(|q: &DVec2| q.distance(p) > SLIVER_EDGE_MM)
        {
            pts.push(p);
        }
    }
    while pts.len() > 1 && pts[0].distance(pts[pts.len() - 1]) <= SLIVER_EDGE_MM {
        pts.pop();
    }
    let n = pts.len();
    if n < 3 {
        return None;
    }
    let cos_corner = FEATURE_CORNER_DEG.to_radians().cos();
    let is_corner = |i: usize| {
        let a = (pts[i] - pts[(i + n - 1) % n]).normalize_or_zero();
        let b = (pts[(i + 1) % n] - pts[i]).normalize_or_zero();
        a.dot(b) < cos_corner
    };
    let corners: Vec<usize> = (0..n).filter(|&i| is_corner(i)).collect();
    let edge = |i: usize| pts[i].distance(pts[(i + 1) % n]);
    if corners.is_empty() {
        let perimeter: f64 = (0..n).map(edge).sum();
        return Some(Feature {
            length_mm: perimeter,
            at: pts[0],
        });
    }
    let mut best: Option<Feature> = None;
    for (k, &start) in corners.iter().enumerate() {
        let end = corners[(k + 1) % corners.len()];
        let mut len = 0.0;
        let mut i = start;
        loop {
            len += edge(i);
            i = (i + 1) % n;
            if i == end {
                break;
            }
        }
        if best.is_none_or(|b| len < b.length_mm) {
            best = Some(Feature {
                length_mm: len,
                at: 0.5 * (pts[start] + pts[(start + 1) % n]),
            });
        }
    }
    best
}

/// Distance from `p` to the segment `a`-`b` (the distance to `a` for a zero-length segment).
pub fn point_segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let len2 = d.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + t * d)
}

/// Even-odd point-in-ring test (points on the boundary may go either way).
pub fn point_in_ring(p: DVec2, ring: &[DVec2]) -> bool {
    let n = ring.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            inside = !inside;
        }
    }
    inside
}

/// Distance from `p` to the boundary of a closed ring.
pub fn point_ring_distance(p: DVec2, ring: &[DVec2]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| point_segment_distance(p, ring[i], ring[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
}

mod gaps;
pub use gaps::SLIT_STEP_MM;
use gaps::gap_slit;

#[cfg(test)]
mod tests;
