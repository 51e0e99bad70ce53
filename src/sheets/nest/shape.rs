//! Parts prepared for nesting: the validated outline, its spacing envelope (the outline grown
//! by half the spacing), the envelope's triangles, and one [`Oriented`] copy per allowed
//! rotation in sheet coordinates (y down) with its conservative raster.
//!
//! Local frame of an oriented copy: `local = R(angle) * (x, -y) + t0`, with `t0` chosen so that
//! the envelope's bounding box starts at (0, 0). A placement at translation `p` puts the copy
//! at `local + p` on the sheet, so [`super::Placed::offset`] is `t0 + p`.

use super::raster::Bitmap;
use super::{NestError, Part};
use crate::mesh::planar::triangulate_loop;
use crate::unfold::geom2::centroid;
use crate::unfold::geom2::{convex_hull, signed_area2};
use crate::unfold::overlap::{OVERLAP_EPS_MM, Tri, ccw};
use glam::DVec2;
use i_overlay::mesh::float::outline::offset::OutlineOffset;
use i_overlay::mesh::float::style::{LineJoin, OutlineStyle};
use std::f64::consts::{FRAC_PI_2, TAU};

/// Largest angle (radians) one chord of a rounded envelope corner spans. The envelope radius is
/// divided by `cos(step / 2)` so that the chords, not just their ends, keep half the spacing.
pub const ENVELOPE_ARC_STEP_RAD: f64 = 0.2;

/// Extra envelope growth (mm) that absorbs i_overlay's integer snapping (about 1e-6 mm for
/// parts up to a metre): spacing is kept to within this, in the safe direction.
pub const ENVELOPE_SLACK_MM: f64 = 1e-4;

/// Smallest part area (mm^2) accepted: anything smaller is a degenerate outline.
pub const MIN_PART_AREA_MM2: f64 = 1e-6;

/// Largest coordinate accepted in an outline (mm): a kilometre, far beyond any sheet, and
/// well inside i_overlay's float range.
pub const MAX_COORD_MM: f64 = 1e6;

/// Number of evenly spaced angles tried with free rotation (15 degree steps).
pub const FREE_ANGLES: usize = 24;

/// Angles closer than this (radians) are the same rotation.
const ANGLE_TIE_RAD: f64 = 1e-9;

/// A validated part with its envelope.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// Outline, counter-clockwise, net coordinates (mm, y up).
    pub outline: Vec<DVec2>,
    /// Area of the outline (mm^2).
    pub area: f64,
    /// Spacing envelope (outer contour of the outline grown by half the spacing), net coords.
    pub envelope: Vec<DVec2>,
    /// Triangles of the envelope, as indices into it.
    pub tris: Vec<[usize; 3]>,
    /// Index of the first part with a bit-identical outline (copies share their search state).
    pub class: usize,
    /// Allowed rotations (radians, sorted, in `[0, 2 pi)`).
    pub angles: Vec<f64>,
}

/// Validates a part and builds its envelope and rotations.
pub fn prepare(part: &Part, spacing_mm: f64, free_rotation: bool) -> Result<Prepared, NestError> {
    let bad = |reason: String| NestError::InvalidPart {
        part: part.id.clone(),
        reason,
    };
    if part.outline.len() < 3 {
        return Err(bad(format!(
            "its outline has {} points, at least 3 are needed",
            part.outline.len()
        )));
    }
    if let Some(i) = part.outline.iter().position(|p| !p.is_finite()) {
        return Err(bad(format!("outline point {i} is not finite")));
    }
    if let Some(i) = part
        .outline
        .iter()
        .position(|p| p.abs().max_element() > MAX_COORD_MM)
    {
        return Err(bad(format!(
            "outline point {i} is more than {MAX_COORD_MM} mm from the origin"
        )));
    }
    let mut outline = part.outline.clone();
    let a2 = signed_area2(&outline);
    if a2.abs() / 2.0 < MIN_PART_AREA_MM2 {
        return Err(bad(format!(
            "its outline has area {:e} mm^2, at least {MIN_PART_AREA_MM2:e} is needed",
            a2.abs() / 2.0
        )));
    }
    if a2 < 0.0 {
        outline.reverse();
    }
    let envelope = if spacing_mm > 0.0 {
        let r = spacing_mm / 2.0 / (ENVELOPE_ARC_STEP_RAD / 2.0).cos() + ENVELOPE_SLACK_MM;
        grow(&outline, r).ok_or_else(|| bad("growing it by half the spacing failed".into()))?
    } else {
        outline.clone()
    };
    let tris = triangulate_loop(&envelope);
    let angles = rotations(&outline, free_rotation, FREE_ANGLES);
    Ok(Prepared {
        area: a2.abs() / 2.0,
        outline,
        envelope,
        tris,
        class: 0,
        angles,
    })
}

/// The outer contour of `outline` grown by `r` mm with round joins; `None` if empty.
fn grow(outline: &[DVec2], r: f64) -> Option<Vec<DVec2>> {
    let contour: Vec<[f64; 2]> = outline.iter().map(|p| [p.x, p.y]).collect();
    let style = OutlineStyle::new(r).line_join(LineJoin::Round(ENVELOPE_ARC_STEP_RAD));
    let shapes: Vec<Vec<Vec<[f64; 2]>>> = contour.outline(&style);
    let outer = shapes
        .into_iter()
        .filter_map(|s| s.into_iter().next())
        .map(|c| {
            c.into_iter()
                .map(|[x, y]| DVec2::new(x, y))
                .collect::<Vec<_>>()
        })
        .max_by(|a, b| signed_area2(a).total_cmp(&signed_area2(b)))?;
    (outer.len() >= 3).then_some(outer)
}

/// The allowed rotations: the four quarter turns, and with free rotation also
/// `steps` even steps ([`FREE_ANGLES`] by default) and the quarter turns of the minimum-area bounding box.
pub fn rotations(outline: &[DVec2], free: bool, steps: usize) -> Vec<f64> {
    let mut base = vec![0.0];
    if free {
        base.extend((1..steps).map(|k| k as f64 * TAU / steps as f64));
        base.push(min_box_angle(outline));
    }
    let mut angles: Vec<f64> = base
        .iter()
        .flat_map(|&a| (0..4).map(move |k| (a + k as f64 * FRAC_PI_2).rem_euclid(TAU)))
        .collect();
    angles.sort_by(f64::total_cmp);
    angles.dedup_by(|a, b| (*a - *b).abs() < ANGLE_TIE_RAD);
    if angles.len() > 1 && TAU - angles[angles.len() - 1] < ANGLE_TIE_RAD {
        angles.pop();
    }
    angles
}

/// The sheet rotation that aligns the outline's minimum-area bounding box with the axes.
fn min_box_angle(outline: &[DVec2]) -> f64 {
    let hull = convex_hull(outline);
    let mut best = (f64::INFINITY, 0.0);
    for i in 0..hull.len() {
        let d = hull[(i + 1) % hull.len()] - hull[i];
        // Sheet direction of d is R(angle) * (d.x, -d.y); it lies on the x axis for this angle.
        let angle = d.y.atan2(d.x);
        let (lo, hi) = bbox(hull.iter().map(|&p| to_sheet(angle, p)));
        let area = (hi.x - lo.x) * (hi.y - lo.y);
        if area < best.0 {
            best = (area, angle);
        }
    }
    best.1
}

/// Whether the outline turned by `angle` fits a `w x h` mm box.
pub fn fits(p: &Prepared, angle: f64, w: f64, h: f64) -> bool {
    let (lo, hi) = bbox(p.outline.iter().map(|&q| to_sheet(angle, q)));
    let e = super::search::CONTAIN_EPS_MM;
    hi.x - lo.x <= w + e && hi.y - lo.y <= h + e
}

/// `R(angle) * (p.x, -p.y)`: net coordinates (y up) turned onto the sheet (y down).
pub fn to_sheet(angle: f64, p: DVec2) -> DVec2 {
    let (s, c) = angle.sin_cos();
    let q = DVec2::new(p.x, -p.y);
    DVec2::new(c * q.x - s * q.y, s * q.x + c * q.y)
}

/// Bounding box of points (`(+inf, -inf)` for none).
pub fn bbox(points: impl IntoIterator<Item = DVec2>) -> (DVec2, DVec2) {
    points.into_iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(p), hi.max(p)),
    )
}

/// One rotation of a prepared part, in its local sheet frame.
#[derive(Debug, Clone)]
pub struct Oriented {
    /// The rotation (radians).
    pub angle: f64,
    /// Local frame origin shift: `local = to_sheet(angle, q) + t0`.
    pub t0: DVec2,
    /// Bounding box of the outline in the local frame.
    pub part_lo: DVec2,
    /// Bounding box of the outline in the local frame.
    pub part_hi: DVec2,
    /// Size of the envelope's bounding box (it starts at the local origin).
    pub size: DVec2,
    /// Envelope polygon in the local frame.
    pub envelope: Vec<DVec2>,
    /// Envelope triangles in the local frame (counter-clockwise, degenerate ones dropped).
    pub tris: Vec<Tri>,
    /// Area-weighted centroid of the outline in the local frame.
    pub centroid: DVec2,
    /// Conservative raster of the envelope with cells of the sheet's cell size.
    pub raster: Bitmap,
}

impl Oriented {
    /// Turns a prepared part by `angle` and rasterises its envelope with cells of `cell` mm.
    pub fn new(p: &Prepared, angle: f64, cell: f64) -> Self {
        let env: Vec<DVec2> = p.envelope.iter().map(|&q| to_sheet(angle, q)).collect();
        let (elo, ehi) = bbox(env.iter().copied());
        let t0 = -elo;
        let envelope: Vec<DVec2> = env.iter().map(|&q| q + t0).collect();
        let outline: Vec<DVec2> = p.outline.iter().map(|&q| to_sheet(angle, q) + t0).collect();
        let (part_lo, part_hi) = bbox(outline.iter().copied());
        let tris = p
            .tris
            .iter()
            .filter_map(|t| {
                ccw(
                    [envelope[t[0]], envelope[t[1]], envelope[t[2]]],
                    OVERLAP_EPS_MM,
                )
            })
            .collect();
        let size = ehi - elo;
        let mut raster = Bitmap::new(
            (size.x / cell).floor() as usize + 1,
            (size.y / cell).floor() as usize + 1,
        );
        let in_cells: Vec<DVec2> = envelope.iter().map(|&q| q / cell).collect();
        raster.fill_polygon(&in_cells);
        Self {
            angle,
            t0,
            part_lo,
            part_hi,
            size,
            envelope,
            tris,
            centroid: centroid(&outline),
            raster,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(w: f64, h: f64) -> Part {
        Part {
            id: "r".into(),
            outline: vec![
                DVec2::ZERO,
                DVec2::new(w, 0.0),
                DVec2::new(w, h),
                DVec2::new(0.0, h),
            ],
        }
    }

    #[test]
    fn envelope_keeps_half_the_spacing() {
        let p = prepare(&rect(10.0, 5.0), 2.0, false).unwrap();
        let (lo, hi) = bbox(p.envelope.iter().copied());
        assert!(lo.x <= -1.0 && lo.y <= -1.0 && hi.x >= 11.0 && hi.y >= 6.0);
        assert!(lo.x > -1.01 && hi.x < 11.01);
        assert_eq!(p.angles.len(), 4);
    }

    #[test]
    fn free_rotation_includes_the_min_box_angle() {
        let mut r = rect(10.0, 2.0);
        let a = 0.3f64;
        r.outline = r
            .outline
            .iter()
            .map(|&q| DVec2::from_angle(a).rotate(q))
            .collect();
        let p = prepare(&r, 0.0, true).unwrap();
        let o: Vec<Oriented> = p
            .angles
            .iter()
            .map(|&t| Oriented::new(&p, t, 1.0))
            .collect();
        let best = o
            .iter()
            .map(|o| o.size.x * o.size.y)
            .fold(f64::INFINITY, f64::min);
        assert!((best - 20.0).abs() < 1e-6, "{best}");
    }

    #[test]
    fn degenerate_parts_are_errors() {
        let mut r = rect(1.0, 1.0);
        r.outline[2] = DVec2::new(f64::NAN, 1.0);
        assert!(prepare(&r, 1.0, false).is_err());
        assert!(prepare(&rect(0.0, 1.0), 1.0, false).is_err());
    }
}
