//! The buildable assembly order: row by row on slabs and height fields, ring by ring on
//! cylinders, each tile brought to its place by one straight motion along its sliding
//! direction.
//!
//! The sliding direction of a cell is the direction along which the interface between its two
//! tiles is a function (tile.md): z on planar slabs and height fields (cells are vertical
//! prisms over the grid), the radial direction of the cell centre on a cylinder. Every tile
//! lies inside its cell, and the column (prism, or angular sector) swept from outside the
//! assembly down to a cell meets no other cell; inside the cell the under tile lies below the
//! interface and the over tile above it. So a cell's under tile goes in first, then its over
//! tile, both moving inwards ("down": -z, or towards a cylinder's axis). Each row (ring) is two
//! steps: its under tiles, then its over tiles.
//!
//! [`sweep_check`] tests an order independently of that argument, by sweeping the moving tile
//! against the tiles already placed. Its line/solid crossings count every face once with its
//! winding (a fan of a non-convex face covers some of the plane twice with opposite senses,
//! which a plain hit count mistakes for a sliver of solid: that was the 0.88 mm "collision"
//! once reported on cylinders, see docs/assembly.md), and lines that pass within
//! [`EDGE_BARY`] of a triangle edge are moved aside and cast again.

use crate::mesh::Mesh;
use crate::weave::{LayoutKind, Weave};
use glam::{DVec2, DVec3};

/// One tile's motion: it starts `distance_mm` behind its place and moves along `direction`.
#[derive(Debug, Clone, PartialEq)]
pub struct Move {
    /// Index into `Weave::tiles`.
    pub tile: usize,
    /// Unit direction of the motion (towards the place).
    pub direction: DVec3,
    /// Length of the motion (mm): from outside the whole assembly to the place.
    pub distance_mm: f64,
}

/// Which tiles of a group a step adds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layer {
    /// The tiles on the lower (inner) side.
    Under,
    /// The tiles on the upper (outer) side.
    Over,
}

/// A step of the instructions.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// Row (planar, height field) or ring (cylinder: the column of cells at one x).
    pub group: usize,
    /// Under or over tiles.
    pub layer: Layer,
    /// "row 3, under tiles: lower each tile straight down onto its place", for the
    /// instructions.
    pub label: String,
    /// The direction in words: "straight down" or "straight in towards the axis".
    pub direction: String,
    /// What the builder does, in one sentence: "lower each tile straight down onto its place".
    pub motion: String,
    /// The tiles of the step, in order.
    pub moves: Vec<Move>,
}

/// The order of a whole layout.
#[derive(Debug, Clone, PartialEq)]
pub struct Order {
    /// "row" or "ring".
    pub grouping: &'static str,
    /// The steps, in order.
    pub steps: Vec<Step>,
}

impl Order {
    /// Every move in order.
    pub fn moves(&self) -> impl Iterator<Item = &Move> {
        self.steps.iter().flat_map(|s| s.moves.iter())
    }
}

/// The sliding direction (unit, inwards: the way the tile moves) of a tile's cell.
pub fn sliding_direction(w: &Weave, tile: usize) -> DVec3 {
    let t = &w.tiles[tile];
    match w.spec.layout {
        LayoutKind::Cylinder => {
            let c = t.transform.w_axis.truncate();
            -DVec3::new(0.0, c.y, c.z).normalize()
        }
        _ => DVec3::NEG_Z,
    }
}

fn bbox(m: &Mesh) -> (DVec3, DVec3) {
    m.positions.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

/// The direction and the motion in a builder's words: slabs and height fields are built
/// lying flat, tiles lowered from above; a cylinder is built standing on its axis or held in
/// the hand, tiles pushed in from outside.
pub fn motion_words(ring: bool) -> (&'static str, &'static str) {
    if ring {
        (
            "straight in towards the axis",
            "push each tile straight in towards the axis until it sits in its place",
        )
    } else {
        (
            "straight down",
            "lower each tile straight down onto its place, without tilting it",
        )
    }
}

/// The order: rows (rings) in increasing index, in each its under tiles then its over tiles,
/// cells in increasing column (row) order.
pub fn order(w: &Weave) -> Order {
    let ring = w.spec.layout == LayoutKind::Cylinder;
    let (lo, hi) = w.tiles.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), t| {
            let (a, b) = bbox(&t.mesh);
            (lo.min(a), hi.max(b))
        },
    );
    let reach = (hi - lo).length() + w.cell_mm;
    let groups = if ring { w.spec.cols } else { w.spec.rows };
    let mut steps = Vec::new();
    for g in 0..groups {
        for layer in [Layer::Under, Layer::Over] {
            let mut moves = Vec::new();
            let mut idx: Vec<usize> = (0..w.tiles.len())
                .filter(|&i| {
                    let t = &w.tiles[i];
                    (if ring { t.col } else { t.row }) == g && t.over == (layer == Layer::Over)
                })
                .collect();
            idx.sort_by_key(|&i| {
                let t = &w.tiles[i];
                (if ring { t.row } else { t.col }, t.thread)
            });
            for i in idx {
                moves.push(Move {
                    tile: i,
                    direction: sliding_direction(w, i),
                    distance_mm: reach,
                });
            }
            let (direction, motion) = motion_words(ring);
            let which = match layer {
                Layer::Under => "under",
                Layer::Over => "over",
            };
            let label = format!(
                "{} {g}, {which} tiles: {motion}",
                if ring { "ring" } else { "row" }
            );
            steps.push(Step {
                group: g,
                layer,
                label,
                direction: direction.to_string(),
                motion: motion.to_string(),
                moves,
            });
        }
    }
    Order {
        grouping: if ring { "ring" } else { "row" },
        steps,
    }
}

/// A collision found by the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Collision {
    /// The moving tile.
    pub moving: usize,
    /// The placed tile it passes through.
    pub placed: usize,
    /// A point of the line (in the plane across the motion) where it happens.
    pub at: DVec2,
    /// The point of the placed tile that the moving one reaches first (mm, assembled frame).
    pub point: DVec3,
    /// How deep the moving tile would pass into the placed one along that line (mm).
    pub depth_mm: f64,
}

/// Overlap of interiors along a line beyond this (mm) is a collision: far above the layouts'
/// vertex accuracy (1e-6 mm is also what they promise), far below anything a builder feels.
/// [`SweepReport::max_depth_mm`] reports the deepest overlap that was let pass (measured on
/// the samples: at most 1.5e-13 mm, rounding of coincident faces).
pub const SWEEP_TOL_MM: f64 = 1e-6;

/// A line whose hit on a triangle lies within this (barycentric, relative to the triangle) of
/// the triangle's edge is degenerate: it may be counted on both triangles of the edge or on
/// neither. It is moved aside and cast again; 1e-9 of a 40 mm face is 4e-8 mm, far inside
/// the offset of a retry (1e-5 mm, see [`RETRY_OFFSET_MM`]).
pub const EDGE_BARY: f64 = 1e-9;
/// Step of the generic offset of a retried line (mm): far below the line spacing and any
/// feature of the tiles, far above [`EDGE_BARY`] of them.
pub const RETRY_OFFSET_MM: f64 = 1e-5;
/// Retries of a degenerate line before it is reported in [`SweepReport::degenerate`].
const RETRIES: usize = 16;

/// What a sweep that found no collision measured.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SweepReport {
    /// Lines swept.
    pub lines: usize,
    /// The deepest overlap found below [`SWEEP_TOL_MM`] (mm).
    pub max_depth_mm: f64,
    /// Lines moved aside because they passed through a triangle edge.
    pub retried: usize,
    /// Lines still degenerate after every retry, or crossing a tile an odd number of times
    /// (an open mesh): not tested, so a sound sweep reports 0.
    pub degenerate: usize,
}

/// Parameters (along `d`) where the line `o + s d` crosses the mesh's faces, each face counted
/// once when the line crosses it (its fan triangles' hits summed with their winding, so a
/// non-convex face's fan, which covers some of the plane twice with opposite senses, counts
/// right); `None` when the line passes within [`EDGE_BARY`] of a fan triangle's edge.
fn crossings(m: &Mesh, o: DVec3, d: DVec3) -> Option<Vec<f64>> {
    let mut out = Vec::new();
    for f in &m.faces {
        let a = m.positions[f[0]];
        let mut normal = DVec3::ZERO;
        for (i, &vi) in f.iter().enumerate() {
            normal += m.positions[vi].cross(m.positions[f[(i + 1) % f.len()]]);
        }
        let (mut winding, mut at) = (0i32, 0.0);
        for k in 1..f.len() - 1 {
            let (b, c) = (m.positions[f[k]], m.positions[f[k + 1]]);
            let (e1, e2) = (b - a, c - a);
            let p = d.cross(e2);
            let det = e1.dot(p);
            if det.abs() < 1e-14 {
                continue;
            }
            let tv = o - a;
            let u = tv.dot(p) / det;
            let q = tv.cross(e1);
            let v = d.dot(q) / det;
            let w = 1.0 - u - v;
            if u > -EDGE_BARY && v > -EDGE_BARY && w > -EDGE_BARY {
                if u.abs() < EDGE_BARY || v.abs() < EDGE_BARY || w.abs() < EDGE_BARY {
                    return None;
                }
                winding += if e1.cross(e2).dot(normal) > 0.0 {
                    1
                } else {
                    -1
                };
                at = e2.dot(q) / det;
            }
        }
        if winding != 0 {
            out.push(at);
        }
    }
    out.sort_by(f64::total_cmp);
    Some(out)
}

/// Checks every move of the order by sweeping: the moving tile travels from `distance_mm`
/// behind its place to the place; it collides with a placed tile when some line along the
/// motion meets the placed tile's interior behind a point of the moving tile's interior (the
/// moving tile passes through it). Lines: a grid of `spacing_mm` over the overlap of the two
/// tiles' shadows across the motion, plus a line next to every vertex of both (offset by a
/// generic 1e-4 mm, so no line runs exactly along an edge); a line through a triangle edge
/// is moved aside by a generic multiple of [`RETRY_OFFSET_MM`] and cast again.
pub fn sweep_check(w: &Weave, order: &Order, spacing_mm: f64) -> Result<SweepReport, Collision> {
    let mut placed: Vec<usize> = Vec::new();
    let mut report = SweepReport::default();
    for mv in order.moves() {
        let a = &w.tiles[mv.tile].mesh;
        let d = mv.direction.normalize();
        let u = d.any_orthonormal_vector();
        let v = d.cross(u);
        let shadow = |m: &Mesh| {
            m.positions.iter().fold(
                (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
                |(lo, hi), p| {
                    let q = DVec2::new(p.dot(u), p.dot(v));
                    (lo.min(q), hi.max(q))
                },
            )
        };
        let (alo, ahi) = shadow(a);
        for &pi in &placed {
            let b = &w.tiles[pi].mesh;
            let (blo, bhi) = shadow(b);
            let (lo, hi) = (alo.max(blo), ahi.min(bhi));
            if hi.x - lo.x <= SWEEP_TOL_MM || hi.y - lo.y <= SWEEP_TOL_MM {
                continue;
            }
            let mut pts: Vec<DVec2> = Vec::new();
            let nx = ((hi.x - lo.x) / spacing_mm).ceil() as usize;
            let ny = ((hi.y - lo.y) / spacing_mm).ceil() as usize;
            for i in 0..=nx {
                for j in 0..=ny {
                    pts.push(DVec2::new(
                        lo.x + (hi.x - lo.x) * (i as f64 + 0.5) / (nx as f64 + 1.0),
                        lo.y + (hi.y - lo.y) * (j as f64 + 0.5) / (ny as f64 + 1.0),
                    ));
                }
            }
            let jitter = DVec2::new(0.7548776662, 0.5698402910) * 1e-4;
            for p in a.positions.iter().chain(b.positions.iter()) {
                let q = DVec2::new(p.dot(u), p.dot(v));
                for s in [1.0, -1.0] {
                    let q = q + jitter * s;
                    if q.cmpge(lo).all() && q.cmple(hi).all() {
                        pts.push(q);
                    }
                }
            }
            for q0 in pts {
                let mut cast = None;
                for k in 0..=RETRIES {
                    let q =
                        q0 + DVec2::new(0.7548776662, 0.5698402910) * (k as f64 * RETRY_OFFSET_MM);
                    let o = u * q.x + v * q.y;
                    if let (Some(ca), Some(cb)) = (crossings(a, o, d), crossings(b, o, d)) {
                        cast = Some((q, o, ca, cb));
                        break;
                    }
                    report.retried += 1;
                }
                report.lines += 1;
                let Some((q, o, ca, cb)) = cast else {
                    report.degenerate += 1;
                    continue;
                };
                if ca.len() % 2 == 1 || cb.len() % 2 == 1 {
                    report.degenerate += 1;
                    continue;
                }
                if ca.is_empty() || cb.is_empty() {
                    continue;
                }
                let a_max = ca[ca.len() - 1];
                let b_min = cb[0];
                report.max_depth_mm = report.max_depth_mm.max(a_max - b_min);
                if b_min < a_max - SWEEP_TOL_MM {
                    return Err(Collision {
                        moving: mv.tile,
                        placed: pi,
                        at: q,
                        point: o + d * b_min,
                        depth_mm: a_max - b_min,
                    });
                }
            }
        }
        placed.push(mv.tile);
    }
    Ok(report)
}
