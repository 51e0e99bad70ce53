//! The placement search on one sheet: a raster bottom-left scan (conservative, so every
//! position it accepts is collision-free), then an exact slide that closes the raster's gaps.
//!
//! Per sheet and per (part class, rotation) the scan keeps a cursor: positions before it were
//! blocked, and since a sheet only ever gains parts they stay blocked, so the next copy of the
//! same part resumes there. Each raster position is thus rejected at most once per sheet and
//! rotation, whatever the number of copies.

use super::raster::Bitmap;
use super::shape::Oriented;
use crate::unfold::overlap::{Grid, OVERLAP_EPS_MM};
use glam::DVec2;
use std::collections::BTreeMap;

/// Smallest slide step (mm): the exact slide stops this close to contact.
pub const SLIDE_MIN_STEP_MM: f64 = 0.01;

/// Rounds of alternating slides (each round slides along both axes until blocked).
const SLIDE_ROUNDS: usize = 3;

/// Moves of one step size in one direction before the step is halved anyway (bounds the work).
const SLIDE_MAX_MOVES: usize = 16;

/// Tolerance (mm) of the margin test: rounding of `offset + bbox` is far below it.
pub const CONTAIN_EPS_MM: f64 = 1e-9;

/// Which way parts fall.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Gravity {
    /// Towards the top edge first, then the left (fills rows).
    Up,
    /// Towards the left edge first, then the top (fills columns).
    Left,
}

/// How the rotations of a part are ranked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Score {
    /// By the outline's centroid along gravity (lets heavy ends sink into gaps).
    Centroid,
    /// By the outline's far edge along gravity (keeps the packing front low).
    FarEdge,
}

/// Gravity and ranking of one fill pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Strategy {
    /// Which way parts fall.
    pub gravity: Gravity,
    /// How rotations are ranked.
    pub score: Score,
}

impl Strategy {
    /// The passes [`super::nest`] tries, in order (ties keep the earlier one).
    pub const ALL: [Strategy; 4] = [
        Strategy {
            gravity: Gravity::Up,
            score: Score::Centroid,
        },
        Strategy {
            gravity: Gravity::Left,
            score: Score::Centroid,
        },
        Strategy {
            gravity: Gravity::Up,
            score: Score::FarEdge,
        },
        Strategy {
            gravity: Gravity::Left,
            score: Score::FarEdge,
        },
    ];

    /// The slide directions, primary first.
    fn dirs(self) -> [DVec2; 2] {
        match self.gravity {
            Gravity::Up => [DVec2::NEG_Y, DVec2::NEG_X],
            Gravity::Left => [DVec2::NEG_X, DVec2::NEG_Y],
        }
    }

    /// Placement score, lower is better: along the primary direction, then the secondary.
    pub fn score(self, o: &Oriented, p: DVec2) -> (f64, f64) {
        let c = p + o.centroid;
        let far = p + o.part_hi;
        let key = match self.score {
            Score::Centroid => c,
            Score::FarEdge => DVec2::new(far.x, far.y),
        };
        match self.gravity {
            Gravity::Up => (key.y, c.x),
            Gravity::Left => (key.x, c.y),
        }
    }
}

/// Sheet size, margins and raster geometry.
#[derive(Debug, Clone, Copy)]
pub struct Frame {
    /// Sheet width (mm).
    pub w: f64,
    /// Sheet height (mm).
    pub h: f64,
    /// Margin (mm).
    pub margin: f64,
    /// Raster cell side (mm).
    pub cell: f64,
    /// Raster padding (cells) around the sheet, so envelopes reaching past the edge fit.
    pub pad: usize,
    /// Cell side of the exact test's triangle grid (mm).
    pub grid_cell: f64,
}

impl Frame {
    /// Range of translations keeping the outline inside the margins, per axis `(lo, hi)`.
    pub fn range(&self, o: &Oriented) -> Option<(DVec2, DVec2)> {
        let lo = DVec2::splat(self.margin) - o.part_lo;
        let hi = DVec2::new(self.w, self.h) - DVec2::splat(self.margin) - o.part_hi;
        (lo.x <= hi.x + CONTAIN_EPS_MM && lo.y <= hi.y + CONTAIN_EPS_MM).then_some((lo, hi))
    }

    fn new_bitmap(&self) -> Bitmap {
        let cols = (self.w / self.cell).ceil() as usize + 2 * self.pad + 1;
        let rows = (self.h / self.cell).ceil() as usize + 2 * self.pad + 1;
        Bitmap::new(cols, rows)
    }
}

/// One sheet being filled.
#[derive(Debug, Clone)]
pub struct Sheet {
    bitmap: Bitmap,
    grid: Grid,
    boxes: Vec<(DVec2, DVec2)>,
    cursors: BTreeMap<(usize, usize), usize>,
}

impl Sheet {
    /// An empty sheet.
    pub fn new(f: &Frame) -> Self {
        Self {
            bitmap: f.new_bitmap(),
            grid: Grid::new(f.grid_cell, OVERLAP_EPS_MM),
            boxes: Vec::new(),
            cursors: BTreeMap::new(),
        }
    }

    /// The first raster position (in gravity order) where `o` fits, for the search state
    /// `key` = (part class, rotation index). On an empty sheet: the range's corner.
    pub fn scan(
        &mut self,
        f: &Frame,
        o: &Oriented,
        key: (usize, usize),
        s: Strategy,
    ) -> Option<DVec2> {
        let (lo, hi) = f.range(o)?;
        if self.boxes.is_empty() {
            return Some(lo);
        }
        let c = f.cell;
        let (i0, i1) = ((lo.x / c).ceil() as i64, (hi.x / c).floor() as i64);
        let (j0, j1) = ((lo.y / c).ceil() as i64, (hi.y / c).floor() as i64);
        if i0 > i1 || j0 > j1 {
            return None;
        }
        let (ni, nj) = ((i1 - i0 + 1) as usize, (j1 - j0 + 1) as usize);
        let total = ni * nj;
        let start = self.cursors.get(&key).copied().unwrap_or(0);
        let pad = f.pad as i64;
        let mut hint = 0;
        for idx in start..total {
            let (i, j) = match s.gravity {
                Gravity::Up => (i0 + (idx % ni) as i64, j0 + (idx / ni) as i64),
                Gravity::Left => (i0 + (idx / nj) as i64, j0 + (idx % nj) as i64),
            };
            let (col, row) = (i + pad, j + pad);
            if col < 0 || row < 0 {
                continue;
            }
            if !self
                .bitmap
                .collides_from(&o.raster, col as usize, row as usize, &mut hint)
            {
                self.cursors.insert(key, idx);
                return Some(DVec2::new(i as f64 * c, j as f64 * c));
            }
        }
        self.cursors.insert(key, total);
        None
    }

    /// Exact test: inside the margins and no envelope triangle overlaps a placed one. Triangle
    /// `*hint` is tested first and `*hint` is left at the triangle that collided (if any). The
    /// answer does not depend on the hint; a slide's failing probes usually collide where the
    /// previous one did, so they cost one triangle test (twill-slab kit 3.2 s -> 1.7 s).
    pub fn free(&self, f: &Frame, o: &Oriented, p: DVec2, hint: &mut usize) -> bool {
        let Some((lo, hi)) = f.range(o) else {
            return false;
        };
        let e = CONTAIN_EPS_MM;
        if p.x < lo.x - e || p.y < lo.y - e || p.x > hi.x + e || p.y > hi.y + e {
            return false;
        }
        let (blo, bhi) = (p, p + o.size);
        let near = self
            .boxes
            .iter()
            .any(|(a, b)| a.x < bhi.x && b.x > blo.x && a.y < bhi.y && b.y > blo.y);
        if !near || o.tris.is_empty() {
            return true;
        }
        let n = o.tris.len();
        let start = *hint % n;
        for k in (start..n).chain(0..start) {
            let t = &o.tris[k];
            let t = [t[0] + p, t[1] + p, t[2] + p];
            if self.grid.first_overlap(t, |_| false).is_some() {
                *hint = k;
                return false;
            }
        }
        true
    }

    /// Slides a free position towards gravity while it stays exactly free.
    pub fn slide(&self, f: &Frame, o: &Oriented, mut p: DVec2, g: Strategy) -> DVec2 {
        let mut hint = 0;
        for _ in 0..SLIDE_ROUNDS {
            let start = p;
            for d in g.dirs() {
                let mut step = f.cell;
                while step >= SLIDE_MIN_STEP_MM {
                    let mut moves = 0;
                    while moves < SLIDE_MAX_MOVES && self.free(f, o, p + d * step, &mut hint) {
                        p += d * step;
                        moves += 1;
                    }
                    step /= 2.0;
                }
            }
            if p == start {
                break;
            }
        }
        p
    }

    /// Records `o` at translation `p` (the caller has checked it is free).
    pub fn place(&mut self, f: &Frame, o: &Oriented, p: DVec2) {
        let owner = self.boxes.len();
        let origin = DVec2::splat(f.pad as f64 * f.cell);
        let cells: Vec<DVec2> = o
            .envelope
            .iter()
            .map(|&q| (q + p + origin) / f.cell)
            .collect();
        self.bitmap.fill_polygon(&cells);
        for t in &o.tris {
            self.grid.insert(owner, [t[0] + p, t[1] + p, t[2] + p]);
        }
        self.boxes.push((p, p + o.size));
    }

    /// Number of parts on the sheet.
    pub fn len(&self) -> usize {
        self.boxes.len()
    }
}
