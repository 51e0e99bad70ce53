//! Curves of the pictures (circles, arcs, arrows) built as lyon paths and flattened into
//! polylines with an explicit tolerance.
//!
//! Tolerance: [`TOLERANCE_MM`] is the largest distance (mm on the page) between the true
//! curve and its polyline; lyon picks the number of segments from it (halving the tolerance
//! adds about 40 % more points on a circle). lyon works in f32, which is exact to about
//! 0.03 um on an A4 page, far below the tolerance.

use glam::DVec2;
use lyon::math::{Angle, Point, Vector, point, vector};
use lyon::path::iterator::PathIterator;
use lyon::path::{Path, PathEvent, Winding};

/// Largest distance between a curve and its drawn polyline (mm): a tenth of the thinnest
/// line the sheets print (0.15 mm), invisible on paper.
pub const TOLERANCE_MM: f64 = 0.015;

fn p(v: DVec2) -> Point {
    point(v.x as f32, v.y as f32)
}

fn d(q: Point) -> DVec2 {
    DVec2::new(f64::from(q.x), f64::from(q.y))
}

/// The polylines of a lyon path, flattened with `tolerance` (mm): one per subpath, closed
/// subpaths without the repeated first point.
pub fn flatten(path: &Path, tolerance: f64) -> Vec<(Vec<DVec2>, bool)> {
    let mut out = Vec::new();
    let mut cur: Vec<DVec2> = Vec::new();
    for ev in path.iter().flattened(tolerance as f32) {
        match ev {
            PathEvent::Begin { at } => cur = vec![d(at)],
            PathEvent::Line { to, .. } => cur.push(d(to)),
            PathEvent::End { close, .. } => {
                if close && cur.len() > 1 && cur.first() == cur.last() {
                    cur.pop();
                }
                out.push((std::mem::take(&mut cur), close));
            }
            _ => {}
        }
    }
    out
}

/// A circle as a closed polygon (counter-clockwise on the y-down page seen as y-up). A zero
/// or negative radius gives the centre alone.
pub fn circle(centre: DVec2, radius: f64) -> Vec<DVec2> {
    if radius <= 0.0 || !radius.is_finite() {
        return vec![centre];
    }
    let mut b = Path::builder();
    b.add_circle(p(centre), radius as f32, Winding::Positive);
    flatten(&b.build(), TOLERANCE_MM)
        .into_iter()
        .next()
        .map(|(v, _)| v)
        .unwrap_or_else(|| vec![centre])
}

/// An arc of a circle from angle `start` sweeping `sweep` (radians, positive from +x towards
/// +y on the page), as a polyline.
pub fn arc(centre: DVec2, radius: f64, start: f64, sweep: f64) -> Vec<DVec2> {
    let a = lyon::geom::Arc {
        center: p(centre),
        radii: vector(radius as f32, radius as f32),
        start_angle: Angle::radians(start as f32),
        sweep_angle: Angle::radians(sweep as f32),
        x_rotation: Angle::zero(),
    };
    let mut b = Path::builder();
    b.begin(a.from());
    a.for_each_quadratic_bezier(&mut |q| {
        b.quadratic_bezier_to(q.ctrl, q.to);
    });
    b.end(false);
    flatten(&b.build(), TOLERANCE_MM)
        .into_iter()
        .next()
        .map(|(v, _)| v)
        .unwrap_or_default()
}

/// A quadratic Bezier curve from `a` through control `c` to `b`, as a polyline.
pub fn quadratic(a: DVec2, c: DVec2, b: DVec2) -> Vec<DVec2> {
    let mut pb = Path::builder();
    pb.begin(p(a));
    pb.quadratic_bezier_to(p(c), p(b));
    pb.end(false);
    flatten(&pb.build(), TOLERANCE_MM)
        .into_iter()
        .next()
        .map(|(v, _)| v)
        .unwrap_or_default()
}

/// The filled head of an arrow ending at `tip`, coming from direction `from` (any length):
/// a triangle `len` long and `len * 0.8` wide. A zero direction gives no head.
pub fn arrow_head(tip: DVec2, from: DVec2, len: f64) -> Vec<DVec2> {
    let Some(u) = (tip - from).try_normalize() else {
        return Vec::new();
    };
    let v = Vector::new(-u.y as f32, u.x as f32);
    let base = tip - u * len;
    let w = 0.4 * len;
    let side = DVec2::new(f64::from(v.x), f64::from(v.y)) * w;
    vec![tip, base + side, base - side]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flattened_circle_stays_within_the_tolerance() {
        let c = DVec2::new(10.0, 20.0);
        let pts = circle(c, 3.0);
        assert!(pts.len() >= 16, "{}", pts.len());
        // lyon builds the circle from cubic arcs (radial error 2.7e-4 of the radius), then
        // flattens with the tolerance: vertices and chord midpoints stay that close.
        let arc_error = 3e-4 * 3.0;
        for w in pts.windows(2) {
            assert!(((w[0] - c).length() - 3.0).abs() <= arc_error);
            let m = 0.5 * (w[0] + w[1]);
            assert!((3.0 - (m - c).length()).abs() <= TOLERANCE_MM + arc_error);
        }
    }

    #[test]
    fn arcs_end_where_asked() {
        let a = arc(DVec2::ZERO, 5.0, 0.0, std::f64::consts::FRAC_PI_2);
        assert!((a[0] - DVec2::new(5.0, 0.0)).length() < 1e-5);
        assert!((*a.last().unwrap() - DVec2::new(0.0, 5.0)).length() < 1e-5);
        assert_eq!(
            arrow_head(DVec2::ZERO, DVec2::ZERO, 2.0),
            Vec::<DVec2>::new()
        );
    }
}
