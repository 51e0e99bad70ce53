//! Control lines: the top layer's segments of a plain or twill layout on the N x N grid, their
//! sites on every layer (rotation about each line's own centre, scaling by the ramp), the
//! sqrt(2) L threshold (case 1 or 2) and the crossing check.
//!
//! Frame: the layer plane's coordinates are (u, v) = (x, -z) of the thesis frame, which are
//! (X, Y) of the z-up mesh frame. Counter-clockwise (seen from above) is the usual
//! counter-clockwise in (u, v). The domain is [-1, 1]^2; a cell is `2 / N` wide.

use super::params::{LoftParams, Pattern, Ramp};
use glam::DVec2;
use robust::{Coord, orient2d};

/// Width of the periodic domain (domain units).
pub const PERIOD: f64 = 2.0;

/// One control line of the top layer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlLine {
    /// Its number (0-based, row by row from the low-v row, low u first).
    pub id: usize,
    /// Its centre (domain units, inside [-1, 1)^2): the centre of rotation.
    pub centre: DVec2,
    /// True when it runs along u on the top layer (a weft float), false along v (warp).
    pub horizontal: bool,
    /// The grid cells it covers, (column, row).
    pub cells: [(usize, usize); 2],
}

/// The intersection-threshold case of the thesis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Case {
    /// l < sqrt(2) L: rotation only.
    One,
    /// l >= sqrt(2) L: rotation and a scaling ramp.
    Two,
}

impl Case {
    /// 1 or 2.
    pub fn number(self) -> u8 {
        match self {
            Case::One => 1,
            Case::Two => 2,
        }
    }
}

/// The case of a line length given in cell sides.
pub fn case_of(length: f64) -> Case {
    if length < std::f64::consts::SQRT_2 {
        Case::One
    } else {
        Case::Two
    }
}

/// The top layer's control lines.
pub fn layout(p: &LoftParams) -> Vec<ControlLine> {
    let n = p.cells;
    let l = p.cell();
    let at = |cu: f64, cv: f64| DVec2::new(-1.0 + cu * l, -1.0 + cv * l);
    let mut lines = Vec::new();
    match p.pattern {
        Pattern::Plain => {
            for r in 0..n {
                for c in 0..n {
                    lines.push(ControlLine {
                        id: lines.len(),
                        centre: at(c as f64 + 0.5, r as f64 + 0.5),
                        horizontal: (c + r) % 2 == 0,
                        cells: [(c, r), (c, r)],
                    });
                }
            }
        }
        Pattern::Twill => {
            // Cell (c, r) is horizontal (weft up) when (c + r) mod 4 is 0 or 1: floats of two
            // cells that step one cell per row.
            for r in 0..n {
                for c in 0..n {
                    let k = (c + r) % 4;
                    if k == 0 {
                        // Horizontal float over (c, r) and (c + 1, r).
                        let cu = (c + 1) as f64;
                        lines.push(ControlLine {
                            id: 0,
                            centre: wrap(at(cu, r as f64 + 0.5)),
                            horizontal: true,
                            cells: [(c, r), ((c + 1) % n, r)],
                        });
                    }
                    if k == 2 {
                        // Vertical float over (c, r) and (c, r + 1) ((c + r + 1) mod 4 = 3).
                        lines.push(ControlLine {
                            id: 0,
                            centre: wrap(at(c as f64 + 0.5, (r + 1) as f64)),
                            horizontal: false,
                            cells: [(c, r), (c, (r + 1) % n)],
                        });
                    }
                }
            }
            for (i, line) in lines.iter_mut().enumerate() {
                line.id = i;
            }
        }
    }
    lines
}

/// `p` moved by whole periods into [-1, 1)^2.
pub fn wrap(p: DVec2) -> DVec2 {
    let w = |x: f64| {
        let y = (x + 1.0).rem_euclid(PERIOD) - 1.0;
        if y >= 1.0 { y - PERIOD } else { y }
    };
    DVec2::new(w(p.x), w(p.y))
}

/// The curve state of one layer: rotation angle (radians, counter-clockwise positive, before
/// the per-line sense) and length scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayerState {
    /// Rotation from the top layer (radians).
    pub angle: f64,
    /// Length factor from the ramp.
    pub scale: f64,
}

/// The state of layer `i` (`auto_mid`: the resolved middle of an automatic bell ramp).
pub fn state(p: &LoftParams, i: usize, auto_mid: f64) -> LayerState {
    let t = p.t(i);
    LayerState {
        angle: p.rotation_deg.to_radians() * p.rate.at(t),
        scale: p.ramp.at(t, auto_mid),
    }
}

/// The end points of a line on a layer of state `s` (`length` in cell sides).
pub fn segment(p: &LoftParams, line: &ControlLine, s: LayerState, length: f64) -> (DVec2, DVec2) {
    let d = direction(p, line, s.angle) * (0.5 * length * p.cell() * s.scale);
    (line.centre - d, line.centre + d)
}

/// The unit direction of a line turned by `angle` (times its sense).
pub fn direction(p: &LoftParams, line: &ControlLine, angle: f64) -> DVec2 {
    let base = if line.horizontal { DVec2::X } else { DVec2::Y };
    let a = angle * p.sense.sign(line.horizontal);
    DVec2::from_angle(a).rotate(base)
}

/// Position of each site along a line, in [-1/2, 1/2] of its length: evenly spaced, end
/// points included (one site: the centre), then pushed away from the centre by `offset`
/// (`u -> sign(u) (offset / 2 + (1 - offset) |u|)`, so the ends stay and a gap of `offset`
/// of the length opens around the centre).
pub fn site_params(k: usize, offset: f64) -> Vec<f64> {
    (0..k)
        .map(|j| {
            let u = if k == 1 {
                0.0
            } else {
                j as f64 / (k - 1) as f64 - 0.5
            };
            if u == 0.0 {
                0.0
            } else {
                u.signum() * (0.5 * offset + (1.0 - offset) * u.abs())
            }
        })
        .collect()
}

/// The sites of every line on layer `i`, unwrapped (a site may lie outside the domain), as
/// (line id, position).
pub fn layer_sites(
    p: &LoftParams,
    lines: &[ControlLine],
    i: usize,
    auto_mid: f64,
) -> Vec<(usize, DVec2)> {
    let s = state(p, i, auto_mid);
    let us = site_params(p.sites, p.offset);
    let mut out = Vec::with_capacity(lines.len() * us.len());
    for line in lines {
        let d = direction(p, line, s.angle) * (p.length * p.cell() * s.scale);
        for &u in &us {
            out.push((line.id, line.centre + d * u));
        }
    }
    out
}

/// A crossing of two lines on a layer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// The layer (0 top).
    pub layer: usize,
    /// The two lines (the second may be a periodic copy of the first).
    pub lines: (usize, usize),
}

fn coord(p: DVec2) -> Coord<f64> {
    Coord { x: p.x, y: p.y }
}

/// Segments closer than this (domain units, about 5e-11 mm on a 100 mm domain) meet: far above
/// the rounding of the computed end points (1e-16), far below any length that matters. Lines
/// that become collinear (twill floats at 45 degrees) are not exactly collinear in floating
/// point, so an exact test alone would miss their overlap.
pub const MEET_EPS: f64 = 1e-12;

/// True when the closed segments `a` and `b` cross (exact orientation predicates) or come
/// within [`MEET_EPS`] of each other.
pub fn segments_meet(a: (DVec2, DVec2), b: (DVec2, DVec2)) -> bool {
    let (p1, p2, q1, q2) = (coord(a.0), coord(a.1), coord(b.0), coord(b.1));
    let d1 = orient2d(q1, q2, p1);
    let d2 = orient2d(q1, q2, p2);
    let d3 = orient2d(p1, p2, q1);
    let d4 = orient2d(p1, p2, q2);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let dist = |p: DVec2, s: (DVec2, DVec2)| super::union::segment_distance(p, s.0, s.1);
    dist(a.0, b)
        .min(dist(a.1, b))
        .min(dist(b.0, a))
        .min(dist(b.1, a))
        <= MEET_EPS
}

/// The first crossing of any two lines (or a line and a periodic copy of any line) on any
/// layer, with the given ramp and length; `None` when the lines stay apart on every layer.
pub fn first_crossing(
    p: &LoftParams,
    lines: &[ControlLine],
    ramp: &Ramp,
    auto_mid: f64,
    length: f64,
) -> Option<Crossing> {
    let q = LoftParams {
        ramp: ramp.clone(),
        ..p.clone()
    };
    let shifts: Vec<DVec2> = (-1..=1)
        .flat_map(|a| (-1..=1).map(move |b| DVec2::new(a as f64, b as f64) * PERIOD))
        .collect();
    for i in 0..p.layers {
        let s = state(&q, i, auto_mid);
        let segs: Vec<(DVec2, DVec2)> = lines.iter().map(|l| segment(&q, l, s, length)).collect();
        for (a, sa) in segs.iter().enumerate() {
            for (b, sb) in segs.iter().enumerate().skip(a) {
                for &sh in &shifts {
                    if a == b && sh == DVec2::ZERO {
                        continue;
                    }
                    if segments_meet(*sa, (sb.0 + sh, sb.1 + sh)) {
                        return Some(Crossing {
                            layer: i,
                            lines: (a, b),
                        });
                    }
                }
            }
        }
    }
    None
}

/// The middle scale of the automatic bell: the largest `mid` (bisection to 1/1024) for which
/// the lines never cross, times [`super::params::BELL_SAFETY`]; `None` when even the
/// smallest scale crosses (lines crossing on the top layer already).
pub fn auto_bell_mid(p: &LoftParams, lines: &[ControlLine]) -> Option<f64> {
    let crosses = |m: f64| first_crossing(p, lines, &Ramp::Bell(Some(m)), m, p.length).is_some();
    if !crosses(1.0) {
        return Some(1.0);
    }
    let lo_scale = super::params::MIN_RAMP_SCALE;
    if crosses(lo_scale) {
        return None;
    }
    let (mut lo, mut hi) = (lo_scale, 1.0);
    for _ in 0..10 {
        let mid = 0.5 * (lo + hi);
        if crosses(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some((lo * super::params::BELL_SAFETY).max(lo_scale))
}
