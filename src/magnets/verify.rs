//! The polarity proof by enumeration, from the magnets alone (positions and moments, as in
//! `magnets.json`), apart from the code that places them.
//!
//! Two magnets of different tiles touch when their axes are one line (moments parallel or
//! opposite, centres on the common axis) and their centres are between one magnet height and
//! one height plus [`MAX_GAP_MM`] apart (two cover layers of at most 0.25 mm). A touching pair
//! attracts when the moments point the same way (N against S) and repels otherwise.

use glam::DVec3;
use std::collections::HashMap;

/// Largest gap between the end faces of two touching magnets (mm): two cover layers of at
/// most 0.25 mm each.
pub const MAX_GAP_MM: f64 = 0.5;
/// Centres further off the common axis than this (mm) are not facing each other: 100 times
/// the layouts' vertex accuracy.
pub const AXIS_TOL_MM: f64 = 1e-4;

/// A magnet as the check sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct Pole {
    /// The tile it sits in (object name).
    pub tile: String,
    /// Centre (mm).
    pub position: DVec3,
    /// Unit vector from S to N.
    pub moment: DVec3,
}

/// The outcome of the enumeration.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Check {
    /// Touching pairs (index pairs into the input, i < j).
    pub pairs: Vec<(usize, usize)>,
    /// The touching pairs that repel.
    pub repelling: Vec<(usize, usize)>,
    /// Magnets that touch none (on open faces at the edge of the layout).
    pub unpaired: usize,
    /// Magnets that touch more than one other (a geometric error).
    pub crowded: usize,
}

impl Check {
    /// Every touching pair attracts and none is crowded.
    pub fn all_attract(&self) -> bool {
        self.repelling.is_empty() && self.crowded == 0
    }
}

/// Enumerates every touching pair of magnets of height `height_mm`.
pub fn check(magnets: &[Pole], height_mm: f64) -> Check {
    let reach = height_mm + MAX_GAP_MM + AXIS_TOL_MM;
    let cell = reach.max(1e-3);
    let key = |p: DVec3| {
        (
            (p.x / cell).floor() as i64,
            (p.y / cell).floor() as i64,
            (p.z / cell).floor() as i64,
        )
    };
    let mut grid: HashMap<(i64, i64, i64), Vec<usize>> = HashMap::new();
    for (i, m) in magnets.iter().enumerate() {
        grid.entry(key(m.position)).or_default().push(i);
    }
    let mut out = Check::default();
    let mut partners = vec![0usize; magnets.len()];
    for (i, m) in magnets.iter().enumerate() {
        let (kx, ky, kz) = key(m.position);
        let mut near = Vec::new();
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(v) = grid.get(&(kx + dx, ky + dy, kz + dz)) {
                        near.extend(v.iter().copied().filter(|&j| j > i));
                    }
                }
            }
        }
        near.sort_unstable();
        for j in near {
            let o = &magnets[j];
            if o.tile == m.tile || m.moment.dot(o.moment).abs() < 1.0 - 1e-9 {
                continue;
            }
            let d = o.position - m.position;
            let along = d.dot(m.moment).abs();
            let off = (d - m.moment * d.dot(m.moment)).length();
            if off > AXIS_TOL_MM
                || along < height_mm - AXIS_TOL_MM
                || along > height_mm + MAX_GAP_MM + AXIS_TOL_MM
            {
                continue;
            }
            out.pairs.push((i, j));
            partners[i] += 1;
            partners[j] += 1;
            if m.moment.dot(o.moment) < 0.0 {
                out.repelling.push((i, j));
            }
        }
    }
    out.unpaired = partners.iter().filter(|&&k| k == 0).count();
    out.crowded = partners.iter().filter(|&&k| k > 1).count();
    out
}
