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
//! **Features smaller than the kerf** are cut as well as a beam can cut them, with a note, not
//! refused (see [`compensate`]): the outer ring and every hole are offset on their own, a hole
//! too narrow to shrink by kerf/2 is cut as far inside as it allows ([`NarrowHole`]), and
//! notches the beam cannot enter are counted ([`FilledNotches`], [`notches`]). The smallest
//! feature of an outline (a run of edges between two corners turning by more than
//! [`FEATURE_CORNER_DEG`]) is still measured ([`Outline::smallest_feature`]) for reports.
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
    /// Growing the outer ring by kerf/2 did not give one shape (a numerical failure of the
    /// offset: a connected outline always grows into one shape).
    #[error(
        "kerf {kerf_mm} mm: growing the outline by half the kerf failed ({rings_before} \
         ring(s) before compensation, {rings_after} after)"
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

/// A hole narrower than the kerf: shrinking it by kerf/2 would make it vanish (or split), so
/// the beam runs as far inside it as the hole allows, `inset_mm` from its edge instead of
/// kerf/2, and takes up to `kerf/2 - inset_mm` from the part around it. Without this cut the
/// faces around the hole would stay joined.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NarrowHole {
    /// A vertex of the original hole (net coordinates).
    pub at: DVec2,
    /// How far inside the hole's edge the beam runs (mm), in [0, kerf/2).
    pub inset_mm: f64,
}

/// Notches of the outer ring narrower than the kerf (slots, sharp V notches): the beam cannot
/// enter them and passes over their mouth, leaving their material on the part.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilledNotches {
    /// Outline vertices left more than a kerf away from the beam path.
    pub vertices: usize,
    /// The deepest one (net coordinates).
    pub at: DVec2,
    /// Its distance from the beam's edge (mm): the material left there.
    pub depth_mm: f64,
}

/// A compensated outline.
#[derive(Debug, Clone, PartialEq)]
pub struct Compensated {
    /// The outline: outer ring grown, holes shrunk, plus the holes of closed gaps.
    pub outline: Outline,
    /// The closed gaps.
    pub closed_gaps: Vec<ClosedGap>,
    /// Holes narrower than the kerf, cut as far inside as they allow.
    pub narrow_holes: Vec<NarrowHole>,
    /// Notches of the outer ring the beam cannot enter, if any.
    pub filled: Option<FilledNotches>,
}

/// Twice the smallest area (mm^2) of a shrunk hole that is still cut as a ring (1e-6 mm
/// squared: far below any laser's spot, far above the offset's integer grid).
const MIN_RING_AREA2_MM2: f64 = 2e-12;
/// Steps of the search for the largest inset that keeps a narrow hole one ring.
const NARROW_HOLE_STEPS: usize = 24;

/// Offsets one contour (counter-clockwise) by `d` mm (negative shrinks), miter joins: the
/// resulting shapes, each an outer ring and its holes.
fn offset_ring(ring: &[DVec2], d: f64) -> Vec<Vec<Vec<DVec2>>> {
    let style = OutlineStyle::new(d).line_join(LineJoin::Miter(MITER_MIN_ANGLE_DEG.to_radians()));
    vec![to_ring(ring)]
        .outline_as::<i64>(&style)
        .into_iter()
        .map(|shape| shape.iter().map(|r| from_ring(r)).collect())
        .collect()
}

/// The kerf-compensated outline: outer ring grown by `kerf_mm / 2`, holes shrunk by
/// `kerf_mm / 2`, miter joins. A kerf of 0 returns the outline unchanged.
///
/// Features smaller than the kerf are not errors, because the beam path is still well defined:
/// a convex feature of any size keeps its shape (the beam runs around it at kerf/2); a gap
/// narrower than the kerf closes ([`ClosedGap`]); a notch narrower than the kerf is passed
/// over ([`FilledNotches`]); a hole narrower than the kerf is cut as far inside as it allows
/// ([`NarrowHole`]). The caller reports those.
///
/// Errors: [`KerfError::InvalidKerf`]; [`KerfError::TopologyChanged`] if growing the outer
/// ring does not give one shape (it always does for a connected outline).
pub fn compensate(outline: &Outline, kerf_mm: f64) -> Result<Compensated, KerfError> {
    if !(kerf_mm.is_finite() && kerf_mm >= 0.0) {
        return Err(KerfError::InvalidKerf { kerf_mm });
    }
    if kerf_mm == 0.0 {
        return Ok(Compensated {
            outline: outline.clone(),
            closed_gaps: Vec::new(),
            narrow_holes: Vec::new(),
            filled: None,
        });
    }
    let r = 0.5 * kerf_mm;
    // The outer ring grows on its own: every hole of the result is waste closed in by a gap
    // narrower than the kerf.
    let mut grown = offset_ring(&outline.outer, r);
    if grown.len() != 1 || grown[0].is_empty() {
        return Err(KerfError::TopologyChanged {
            kerf_mm,
            rings_before: 1 + outline.holes.len(),
            rings_after: grown.iter().map(Vec::len).sum(),
        });
    }
    let mut rings = grown.remove(0).into_iter();
    let outer = rings.next().unwrap_or_default();
    let mut holes = Vec::new();
    let mut closed_gaps = Vec::new();
    for h in rings {
        if let Some(&at) = h.first() {
            closed_gaps.push(ClosedGap {
                at,
                slit: gap_slit(&h, &outer, outline, kerf_mm),
            });
        }
        holes.push(h);
    }
    // Each original hole shrinks on its own (as a counter-clockwise polygon).
    let mut narrow_holes = Vec::new();
    for h in &outline.holes {
        let ccw: Vec<DVec2> = h.iter().rev().copied().collect();
        // One ring with an area: a hole shrunk to (nearly) a line is not a ring to cut.
        let one_ring = |d: f64| -> Option<Vec<DVec2>> {
            let mut s = offset_ring(&ccw, -d);
            (s.len() == 1 && s[0].len() == 1 && signed_area2(&s[0][0]) > MIN_RING_AREA2_MM2)
                .then(|| s.remove(0).remove(0))
        };
        let ring = match one_ring(r) {
            Some(ring) => ring,
            None => {
                // The largest inset below kerf/2 that keeps the hole one ring.
                let (mut lo, mut hi, mut best) = (0.0, r, None);
                for _ in 0..NARROW_HOLE_STEPS {
                    let mid = 0.5 * (lo + hi);
                    match one_ring(mid) {
                        Some(ring) => {
                            lo = mid;
                            best = Some(ring);
                        }
                        None => hi = mid,
                    }
                }
                narrow_holes.push(NarrowHole {
                    at: h.first().copied().unwrap_or_default(),
                    inset_mm: if best.is_some() { lo } else { 0.0 },
                });
                best.unwrap_or_else(|| ccw.clone())
            }
        };
        holes.push(ring.into_iter().rev().collect());
    }
    let cut = Outline { outer, holes };
    let slits: Vec<(DVec2, DVec2)> = closed_gaps.iter().filter_map(|g| g.slit).collect();
    let filled = notches::filled(&outline.outer, &cut, &slits, kerf_mm);
    Ok(Compensated {
        outline: cut,
        closed_gaps,
        narrow_holes,
        filled,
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
pub mod notches;

#[cfg(test)]
mod tests;
