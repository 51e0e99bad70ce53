//! Piece size and compactness: does a piece fit a sheet (either way round, in some
//! orientation), and how much of its convex hull it fills.
//!
//! A piece fits a `W x H` box when, in one of the orientations of its convex hull's edges, its
//! bounding box fits `W x H` or `H x W`. Testing hull-edge orientations only is a sufficient
//! test (a piece that passes fits), close to exact for the pieces nets have (the smallest
//! bounding rectangle is always hull-edge aligned). Hulls of more than [`MAX_ORIENTATIONS`]
//! edges are tested at that many of their edges, evenly spread, so a test costs O(h).

use super::geom2::{Rigid, convex_hull};
use glam::DVec2;

/// Largest number of orientations tried by [`fits`].
pub const MAX_ORIENTATIONS: usize = 64;

/// True when a `w x h` box fits `mw x mh` either way round.
pub fn box_fits(w: f64, h: f64, mw: f64, mh: f64) -> bool {
    (w <= mw && h <= mh) || (w <= mh && h <= mw)
}

/// True when the convex polygon `hull` (counter-clockwise) fits a `mw x mh` box in one of its
/// edge orientations.
pub fn fits(hull: &[DVec2], mw: f64, mh: f64) -> bool {
    if hull.is_empty() {
        return true;
    }
    let (lo, hi) = super::geom2::bbox(hull.iter().copied());
    if box_fits(hi.x - lo.x, hi.y - lo.y, mw, mh) {
        return true;
    }
    let n = hull.len();
    let step = n.div_ceil(MAX_ORIENTATIONS).max(1);
    (0..n).step_by(step).any(|i| {
        let d = hull[(i + 1) % n] - hull[i];
        let r = Rigid::rotation(-d.y.atan2(d.x));
        let (lo, hi) = super::geom2::bbox(hull.iter().map(|&p| r.apply(p)));
        box_fits(hi.x - lo.x, hi.y - lo.y, mw, mh)
    })
}

/// The convex hull of two convex hulls.
pub fn hull_union(a: &[DVec2], b: &[DVec2]) -> Vec<DVec2> {
    let pts: Vec<DVec2> = a.iter().chain(b).copied().collect();
    convex_hull(&pts)
}

/// Area of a convex polygon.
pub fn hull_area(hull: &[DVec2]) -> f64 {
    0.5 * super::geom2::signed_area2(hull).abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_turned_strip_fits_once_turned() {
        // A 100 x 10 strip at 45 degrees: its axis box is about 78 x 78, so it fits a
        // 100 x 20 box only turned back.
        let r = Rigid::rotation(std::f64::consts::FRAC_PI_4);
        let strip: Vec<DVec2> = [(0., 0.), (100., 0.), (100., 10.), (0., 10.)]
            .iter()
            .map(|&(x, y)| r.apply(DVec2::new(x, y)))
            .collect();
        let hull = convex_hull(&strip);
        assert!(fits(&hull, 100.0 + 1e-9, 20.0));
        assert!(fits(&hull, 20.0, 100.0 + 1e-9));
        assert!(!fits(&hull, 90.0, 90.0 * 0.7));
        assert!((hull_area(&hull) - 1000.0).abs() < 1e-9);
    }
}
