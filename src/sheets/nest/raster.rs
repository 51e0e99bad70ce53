//! Conservative occupancy bitmaps: the broad phase of the nester.
//!
//! A [`Bitmap`] is a grid of square cells, one bit each, row-major, 64 cells per word. A polygon
//! is rasterised *conservatively*: every cell whose closed square meets the closed polygon is
//! set (cells crossed or touched by an edge, plus cells whose centre lies inside). So when the
//! rasters of two polygons share no set cell, the polygons do not overlap: a free bitmap test is
//! a proof, and only a blocked test is inexact (it may reject a position that is in fact free,
//! costing at most about two cells of packing density, which the exact slide recovers).
//!
//! Coordinates given to [`Bitmap::fill_polygon`] are in cell units (cell `(c, r)` is the square
//! `[c, c + 1] x [r, r + 1]`). Parts of a polygon outside the bitmap are clipped away; callers
//! pad the bitmap so that nothing they test lies outside it.

use glam::DVec2;

/// Slack (in cell units) added on every side when marking cells met by an edge, so that
/// rounding in the clipping arithmetic can only mark more cells, never fewer.
const EDGE_SLACK_CELLS: f64 = 1e-7;

/// A grid of occupancy bits.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Bitmap {
    /// Number of cell columns.
    pub cols: usize,
    /// Number of cell rows.
    pub rows: usize,
    /// Words per row (one spare word so that shifted tests never index past a row).
    wpr: usize,
    bits: Vec<u64>,
}

impl Bitmap {
    /// An empty bitmap of `cols x rows` cells.
    pub fn new(cols: usize, rows: usize) -> Self {
        let wpr = cols.div_ceil(64) + 1;
        Self {
            cols,
            rows,
            wpr,
            bits: vec![0; wpr * rows],
        }
    }

    /// Sets cells `c0..=c1` of row `r` (clipped to the bitmap).
    fn set_span(&mut self, r: i64, c0: i64, c1: i64) {
        if r < 0 || r >= self.rows as i64 {
            return;
        }
        let c0 = c0.max(0);
        let c1 = c1.min(self.cols as i64 - 1);
        if c0 > c1 {
            return;
        }
        let row = r as usize * self.wpr;
        for c in c0 as usize..=c1 as usize {
            self.bits[row + c / 64] |= 1u64 << (c % 64);
        }
    }

    /// Number of set cells.
    #[cfg(test)]
    pub fn count(&self) -> usize {
        self.bits.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// Conservatively sets every cell the closed polygon `poly` (cell units, either winding)
    /// meets. Non-finite points are skipped; fewer than 3 points mark only the edge cells.
    pub fn fill_polygon(&mut self, poly: &[DVec2]) {
        let pts: Vec<DVec2> = poly.iter().copied().filter(|p| p.is_finite()).collect();
        let n = pts.len();
        if n == 0 {
            return;
        }
        for i in 0..n {
            self.mark_edge(pts[i], pts[(i + 1) % n]);
        }
        if n < 3 {
            return;
        }
        // Interior: cells whose centre is inside (even-odd scanline at the row's centre line).
        let (lo, hi) = pts
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.y), hi.max(p.y))
            });
        let r0 = (lo.floor() as i64).max(0);
        let r1 = (hi.floor() as i64).min(self.rows as i64 - 1);
        let mut xs = Vec::new();
        for r in r0..=r1 {
            let y = r as f64 + 0.5;
            xs.clear();
            for i in 0..n {
                let (a, b) = (pts[i], pts[(i + 1) % n]);
                if (a.y <= y) != (b.y <= y) {
                    xs.push(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
                }
            }
            xs.sort_by(f64::total_cmp);
            for pair in xs.chunks_exact(2) {
                let c0 = (pair[0] - 0.5).ceil() as i64;
                let c1 = (pair[1] - 0.5).floor() as i64;
                self.set_span(r, c0, c1);
            }
        }
    }

    /// Sets every cell the closed segment `a`-`b` meets (with [`EDGE_SLACK_CELLS`]).
    fn mark_edge(&mut self, a: DVec2, b: DVec2) {
        let e = EDGE_SLACK_CELLS;
        let (ylo, yhi) = (a.y.min(b.y), a.y.max(b.y));
        let r0 = ((ylo - e).floor() as i64).max(0);
        let r1 = ((yhi + e).floor() as i64).min(self.rows as i64 - 1);
        let dy = b.y - a.y;
        for r in r0..=r1 {
            // The part of the segment inside the row band [r - e, r + 1 + e].
            let (x0, x1) = if dy.abs() < e {
                (a.x.min(b.x), a.x.max(b.x))
            } else {
                let t0 = ((r as f64 - e - a.y) / dy).clamp(0.0, 1.0);
                let t1 = ((r as f64 + 1.0 + e - a.y) / dy).clamp(0.0, 1.0);
                let xa = a.x + t0 * (b.x - a.x);
                let xb = a.x + t1 * (b.x - a.x);
                (xa.min(xb), xa.max(xb))
            };
            self.set_span(r, (x0 - e).floor() as i64, (x1 + e).floor() as i64);
        }
    }

    /// Sets every cell that is set in `shape` placed with its cell (0, 0) on cell `(col, row)`
    /// of `self` (clipped to `self`).
    #[cfg(test)]
    pub fn stamp(&mut self, shape: &Bitmap, col: usize, row: usize) {
        for r in 0..shape.rows {
            for c in 0..shape.cols {
                if shape.get(c, r) {
                    self.set_span((row + r) as i64, (col + c) as i64, (col + c) as i64);
                }
            }
        }
    }

    /// Whether cell `(c, r)` is set (false outside the bitmap).
    #[cfg(test)]
    pub fn get(&self, c: usize, r: usize) -> bool {
        c < self.cols && r < self.rows && self.bits[r * self.wpr + c / 64] >> (c % 64) & 1 == 1
    }

    /// True when `shape` placed with its cell (0, 0) on cell `(col, row)` shares a set cell
    /// with `self`, or sticks out of `self` (outside counts as occupied).
    #[cfg(test)]
    pub fn collides(&self, shape: &Bitmap, col: usize, row: usize) -> bool {
        self.collides_from(shape, col, row, &mut 0)
    }

    /// As [`Bitmap::collides`], testing the shape's rows from `*hint` on (then the rows before
    /// it) and leaving in `*hint` the row that collided. The answer does not depend on the
    /// hint; a scan's neighbouring positions usually collide in the same row.
    pub fn collides_from(&self, shape: &Bitmap, col: usize, row: usize, hint: &mut usize) -> bool {
        if col + shape.cols > self.cols || row + shape.rows > self.rows {
            return true;
        }
        if shape.rows == 0 {
            return false;
        }
        let (w0, s) = (col / 64, col % 64);
        let words = shape.cols.div_ceil(64);
        let start = *hint % shape.rows;
        for r in (start..shape.rows).chain(0..start) {
            let srow = &shape.bits[r * shape.wpr..r * shape.wpr + words];
            let base = (row + r) * self.wpr + w0;
            let drow = &self.bits[base..base + words + 1];
            for (j, &w) in srow.iter().enumerate() {
                if w == 0 {
                    continue;
                }
                let lo = w << s;
                let hi = if s == 0 { 0 } else { w >> (64 - s) };
                if drow[j] & lo != 0 || drow[j + 1] & hi != 0 {
                    *hint = r;
                    return true;
                }
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, s: f64) -> Vec<DVec2> {
        vec![
            DVec2::new(x0, y0),
            DVec2::new(x0 + s, y0),
            DVec2::new(x0 + s, y0 + s),
            DVec2::new(x0, y0 + s),
        ]
    }

    #[test]
    fn conservative_fill_covers_touched_cells() {
        let mut b = Bitmap::new(10, 10);
        b.fill_polygon(&square(1.5, 1.5, 2.0));
        // Covers cells 1..=3 in both directions.
        assert_eq!(b.count(), 9);
        let mut exact = Bitmap::new(10, 10);
        exact.fill_polygon(&square(2.0, 2.0, 2.0));
        // Touching cell borders marks the neighbours too (closed cells).
        assert_eq!(exact.count(), 16);
    }

    #[test]
    fn shifted_collision_matches_stamping() {
        let mut shape = Bitmap::new(70, 3);
        shape.fill_polygon(&[
            DVec2::new(0.2, 0.2),
            DVec2::new(69.5, 1.0),
            DVec2::new(0.2, 2.5),
        ]);
        let mut sheet = Bitmap::new(200, 20);
        sheet.fill_polygon(&square(100.2, 5.2, 0.5));
        for col in 0..130 {
            for row in 0..17 {
                let mut probe = Bitmap::new(200, 20);
                probe.stamp(&shape, col, row);
                let brute = probe.get(100, 5);
                assert_eq!(sheet.collides(&shape, col, row), brute, "{col} {row}");
            }
        }
        assert!(
            sheet.collides(&shape, 131, 0),
            "sticking out counts as occupied"
        );
    }
}
