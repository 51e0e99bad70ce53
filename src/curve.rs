//! The boundary curve: control polygon -> subdivision -> ray projection -> edge points.
//!
//! All coordinates are on the unit cell `[-1, 1]^3`. The curve is a closed polygon on the four
//! side squares of the cube; every segment lies in one cube face. In the *strip view* the side
//! squares are unrolled counter-clockwise about +z into one strip parametrised by
//! `sigma in [0, 8)`: square k (0: x = +1, 1: y = +1, 2: x = -1, 3: y = -1) covers
//! `[2k, 2k + 2]` with local coordinate `u = sigma - 2k - 1` (u = y, -x, -y, x) and `v = z`.
//! The curve is a graph over sigma, except for vertical runs exactly on the vertical cube
//! edges (sigma = 2k), which happen at b = 1.

use crate::params::{Scheme, Smoothing, TileParams};
use crate::tolerance::{COINCIDENT, COLLINEAR_SIN, ON_BOUNDARY};
use glam::DVec3;

/// The warp-weft symmetry M(x, y, z) = (-y, x, -z): a quarter turn about z, then a mirror in z.
/// It reverses orientation (determinant -1).
pub fn warp_to_weft(p: DVec3) -> DVec3 {
    DVec3::new(-p.y, p.x, -p.z)
}

/// The 8 control points of tile.md, step 1, for 0 < a <= 1 and 0 <= b <= 1.
///
/// `M P_k = P_(k+2)` (indices mod 8). With b = 0, pairs (7, 0), (1, 2), (3, 4), (5, 6) coincide.
pub fn control_polygon(a: f64, b: f64) -> [DVec3; 8] {
    [
        DVec3::new(1.0, b, -a),
        DVec3::new(b, 1.0, a),
        DVec3::new(-b, 1.0, a),
        DVec3::new(-1.0, b, -a),
        DVec3::new(-1.0, -b, -a),
        DVec3::new(-b, -1.0, a),
        DVec3::new(b, -1.0, a),
        DVec3::new(1.0, -b, -a),
    ]
}

/// One round of a subdivision scheme on a closed polygon; the result has twice the points.
///
/// Coincident input points are allowed (corner cutting then keeps a sharp corner, as the paper's
/// Fig. 11b shows). An empty input gives an empty output.
pub fn subdivide(p: &[DVec3], scheme: Scheme) -> Vec<DVec3> {
    let n = p.len();
    let at = |i: isize| p[i.rem_euclid(n as isize) as usize];
    let mut q = Vec::with_capacity(2 * n);
    for i in 0..n as isize {
        match scheme {
            Scheme::Corner => {
                q.push(0.75 * at(i) + 0.25 * at(i + 1));
                q.push(0.25 * at(i) + 0.75 * at(i + 1));
            }
            Scheme::Vertex | Scheme::Limit => {
                q.push((at(i - 1) + 6.0 * at(i) + at(i + 1)) / 8.0);
                q.push((at(i) + at(i + 1)) / 2.0);
            }
        }
    }
    q
}

/// Moves every point of a closed cubic B-spline control polygon to its limit position
/// `(q_(i-1) + 4 q_i + q_(i+1)) / 6`.
pub fn to_limit(q: &[DVec3]) -> Vec<DVec3> {
    let n = q.len();
    (0..n)
        .map(|i| (q[(i + n - 1) % n] + 4.0 * q[i] + q[(i + 1) % n]) / 6.0)
        .collect()
}

/// The smoothed control polygon: `rounds` rounds of the scheme on the closed 8-point list
/// (the limit scheme moves to limit positions once, after the last round).
pub fn smoothed_polygon(a: f64, b: f64, smoothing: Smoothing) -> Vec<DVec3> {
    let mut p = control_polygon(a, b).to_vec();
    for _ in 0..smoothing.rounds {
        p = subdivide(&p, smoothing.scheme);
    }
    if smoothing.scheme == Scheme::Limit && smoothing.rounds > 0 {
        p = to_limit(&p);
    }
    p
}

/// Ray projection `r(p) = p / max(|p_x|, |p_y|, |p_z|)`: where the ray from the centre through
/// p meets the cube surface. Coordinates within [`ON_BOUNDARY`] of +-1 are snapped to +-1.
/// The origin has no projection and gives NaN coordinates; callers reject it first.
pub fn project(p: DVec3) -> DVec3 {
    let m = p.abs().max_element();
    snap(p / m)
}

fn snap(p: DVec3) -> DVec3 {
    let s = |c: f64| {
        if (c.abs() - 1.0).abs() <= ON_BOUNDARY {
            c.signum()
        } else {
            c
        }
    };
    DVec3::new(s(p.x), s(p.y), s(p.z))
}

/// Strip coordinate sigma in [0, 8) of a point on the side band of the cube surface.
pub fn strip_sigma(p: DVec3) -> f64 {
    let (k, u) = if p.x.abs() >= p.y.abs() {
        if p.x > 0.0 { (0.0, p.y) } else { (2.0, -p.y) }
    } else if p.y > 0.0 {
        (1.0, -p.x)
    } else {
        (3.0, p.x)
    };
    let s = 2.0 * k + u + 1.0;
    if s >= 8.0 { s - 8.0 } else { s }
}

/// Why a curve could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CurveError {
    /// A projected point lies on the top or bottom square instead of the side band.
    #[error("curve point {point:?} leaves the side squares (|z| > max(|x|, |y|))")]
    LeavesSideSquares { point: [f64; 3] },
    /// A chord of the smoothed polygon passes through the cube's vertical axis.
    #[error("curve chord {index} passes through the cube's vertical axis")]
    ThroughAxis { index: usize },
    /// The curve goes backwards in the strip view, so it is not a graph over u.
    #[error("curve is not a graph over the strip coordinate near point {index} (sigma {sigma})")]
    NotAGraph { index: usize, sigma: f64 },
}

/// One point of the boundary curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvePoint {
    /// Position on the cube surface (unit cell).
    pub pos: DVec3,
    /// Strip coordinate in [0, 8).
    pub sigma: f64,
    /// True for a point inserted where a chord crosses a vertical cube edge (step 4).
    pub inserted: bool,
}

/// The boundary curve between the warp and the weft tile, on the unit cube's surface.
///
/// Points are listed counter-clockwise about +z (increasing sigma), starting at the first
/// point of square 0 (x = +1). Consecutive points are distinct.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryCurve {
    /// The curve points.
    pub points: Vec<CurvePoint>,
    /// For each side square k, the indices of its polyline: from its start on the edge
    /// sigma = 2k to its end on the edge sigma = 2k + 2 (indices may wrap past the end).
    pub squares: [Vec<usize>; 4],
}

impl BoundaryCurve {
    /// Builds the curve for validated parameters (the size is irrelevant here).
    pub fn new(params: &TileParams) -> Result<Self, CurveError> {
        Self::from_polygon(&smoothed_polygon(params.a, params.b, params.smoothing))
    }

    /// Builds the curve from a closed 3D polygon around the z axis (steps 3 and 4).
    pub fn from_polygon(q: &[DVec3]) -> Result<Self, CurveError> {
        let n = q.len();
        let mut pts: Vec<CurvePoint> = Vec::with_capacity(n * 2);
        for i in 0..n {
            let (p0, p1) = (q[i], q[(i + 1) % n]);
            if p0.x == 0.0 && p0.y == 0.0 {
                return Err(CurveError::ThroughAxis { index: i });
            }
            push_point(&mut pts, project(p0), false)?;
            for c in vertical_edge_crossings(p0, p1) {
                push_point(&mut pts, c, true)?;
            }
        }
        // Close the loop: drop a last point that coincides with the first.
        while pts.len() > 1 && pts[0].pos.distance(pts[pts.len() - 1].pos) <= COINCIDENT {
            let last = pts.pop().expect("non-empty");
            pts[0].inserted &= last.inserted;
        }
        order_and_split(pts)
    }

    /// Number of curve points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True when the curve has no points (never for a built curve).
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Positions of the curve points.
    pub fn positions(&self) -> impl Iterator<Item = DVec3> + '_ {
        self.points.iter().map(|p| p.pos)
    }

    /// Number of corners: points where the curve turns (not collinear with both neighbours).
    pub fn corners(&self) -> usize {
        let n = self.points.len();
        (0..n)
            .filter(|&i| {
                let p = self.points[i].pos;
                let d0 = p - self.points[(i + n - 1) % n].pos;
                let d1 = self.points[(i + 1) % n].pos - p;
                d0.cross(d1).length() > COLLINEAR_SIN * d0.length() * d1.length()
            })
            .count()
    }

    /// The curve in strip coordinates (sigma, v), in curve order.
    pub fn strip(&self) -> Vec<(f64, f64)> {
        self.points.iter().map(|p| (p.sigma, p.pos.z)).collect()
    }
}

fn push_point(pts: &mut Vec<CurvePoint>, pos: DVec3, inserted: bool) -> Result<(), CurveError> {
    if pos.z.abs() > pos.x.abs().max(pos.y.abs()) + ON_BOUNDARY {
        return Err(CurveError::LeavesSideSquares {
            point: pos.to_array(),
        });
    }
    if let Some(last) = pts.last_mut()
        && last.pos.distance(pos) <= COINCIDENT
    {
        // A coincident point (b = 0 duplicates): keep one; it is an original point if either is.
        last.inserted &= inserted;
        return Ok(());
    }
    pts.push(CurvePoint {
        pos,
        sigma: strip_sigma(pos),
        inserted,
    });
    Ok(())
}

/// Projected points where the chord p0 -> p1 strictly crosses a vertical cube edge
/// (the rays x = +-y in the xy plane), in order along the chord.
fn vertical_edge_crossings(p0: DVec3, p1: DVec3) -> Vec<DVec3> {
    let mut hits: Vec<(f64, DVec3)> = Vec::new();
    for sy in [1.0, -1.0] {
        // Crossing of x = sy * y.
        let f0 = p0.x - sy * p0.y;
        let f1 = p1.x - sy * p1.y;
        if f0 * f1 < 0.0 {
            let t = f0 / (f0 - f1);
            let p = p0 + t * (p1 - p0);
            let m = 0.5 * (p.x.abs() + p.y.abs());
            let sx = p.x.signum();
            hits.push((t, snap(DVec3::new(sx, sx * sy, p.z / m))));
        }
    }
    hits.sort_by(|a, b| a.0.total_cmp(&b.0));
    hits.into_iter().map(|h| h.1).collect()
}

/// Rotates the list to start at square 0 and splits it into the four square polylines.
fn order_and_split(mut pts: Vec<CurvePoint>) -> Result<BoundaryCurve, CurveError> {
    let n = pts.len();
    // The wrap is where sigma drops; with a graph over sigma there is exactly one.
    let drops: Vec<usize> = (0..n)
        .filter(|&i| pts[i].sigma < pts[(i + n - 1) % n].sigma)
        .collect();
    if drops.len() != 1 {
        let index = drops.get(1).copied().unwrap_or(0);
        return Err(CurveError::NotAGraph {
            index,
            sigma: pts[index].sigma,
        });
    }
    pts.rotate_left(drops[0]);
    // Equal consecutive sigma is only allowed on a vertical edge (sigma = 2k).
    for i in 1..n {
        if pts[i].sigma == pts[i - 1].sigma && pts[i].sigma % 2.0 != 0.0 {
            return Err(CurveError::NotAGraph {
                index: i,
                sigma: pts[i].sigma,
            });
        }
    }
    // Runs of points exactly on each vertical edge sigma = 2k; a square's polyline starts at
    // the last point of its left run and ends at the first point of its right run.
    let run = |k: usize| -> Option<(usize, usize)> {
        let edge = 2.0 * k as f64;
        let idx: Vec<usize> = (0..n).filter(|&i| pts[i].sigma == edge).collect();
        Some((*idx.first()?, *idx.last()?))
    };
    let mut runs = Vec::with_capacity(4);
    for k in 0..4 {
        runs.push(run(k).ok_or(CurveError::NotAGraph {
            index: 0,
            sigma: 2.0 * k as f64,
        })?);
    }
    let squares: [Vec<usize>; 4] = std::array::from_fn(|k| {
        let start = runs[k].1;
        // The right edge of square 3 is sigma = 8, i.e. the run at sigma = 0, reached after
        // wrapping around.
        let end = if k == 3 { runs[0].0 + n } else { runs[k + 1].0 };
        (start..=end).map(|i| i % n).collect()
    });
    Ok(BoundaryCurve {
        points: pts,
        squares,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_polygon_is_closed_under_m() {
        let p = control_polygon(0.7, 0.3);
        for k in 0..8 {
            assert_eq!(warp_to_weft(p[k]), p[(k + 2) % 8]);
        }
    }

    #[test]
    fn unsmoothed_curve_has_the_four_edge_points() {
        let c = BoundaryCurve::new(&TileParams::unit(0.5, 0.5).unwrap()).unwrap();
        assert_eq!(c.len(), 12);
        let inserted: Vec<DVec3> = c
            .points
            .iter()
            .filter(|p| p.inserted)
            .map(|p| p.pos)
            .collect();
        assert_eq!(inserted.len(), 4);
        for p in inserted {
            assert_eq!((p.x.abs(), p.y.abs(), p.z), (1.0, 1.0, 0.0));
        }
        assert_eq!(c.corners(), 12);
    }

    #[test]
    fn squares_start_and_end_on_vertical_edges() {
        for (a, b) in [(0.5, 0.5), (1.0, 1.0), (1.0, 0.0), (0.3, 1.0)] {
            let c = BoundaryCurve::new(&TileParams::unit(a, b).unwrap()).unwrap();
            for (k, sq) in c.squares.iter().enumerate() {
                let s0 = c.points[sq[0]].sigma;
                let s1 = c.points[*sq.last().unwrap()].sigma;
                assert_eq!(s0, 2.0 * k as f64, "a={a} b={b} k={k}");
                assert_eq!(s1, (2.0 * k as f64 + 2.0) % 8.0, "a={a} b={b} k={k}");
            }
        }
    }
}
