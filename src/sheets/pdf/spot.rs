//! Finding a free spot on a page for the scale box: a coarse ink map of the page (outlines of
//! parts filled, every other line and every text's box marked) and a summed-area table to test
//! rectangles for emptiness in constant time.
//!
//! Coordinates are sheet mm, y down. The map is approximate on the safe side: a cell is inked
//! when anything may touch it (lines are sampled at a fraction of the cell and thickened by
//! one cell), so a spot reported free really is clear of the drawing.

use super::footer::text_width_mm;
use crate::sheets::drawing::{Anchor, Drawing, Operation};
use glam::DVec2;

/// Cell side of the ink map (mm).
const CELL_MM: f64 = 1.0;
/// Step (mm) at which lines are sampled into the map (well below the cell).
const SAMPLE_MM: f64 = 0.25;

struct InkMap {
    cols: usize,
    rows: usize,
    ink: Vec<bool>,
}

impl InkMap {
    fn mark(&mut self, p: DVec2) {
        if !p.is_finite() {
            return;
        }
        let (c, r) = ((p.x / CELL_MM).floor(), (p.y / CELL_MM).floor());
        for dr in -1..=1 {
            for dc in -1..=1 {
                let (cc, rr) = (c + f64::from(dc), r + f64::from(dr));
                if cc >= 0.0 && rr >= 0.0 && (cc as usize) < self.cols && (rr as usize) < self.rows
                {
                    self.ink[rr as usize * self.cols + cc as usize] = true;
                }
            }
        }
    }

    fn line(&mut self, a: DVec2, b: DVec2) {
        let n = (a.distance(b) / SAMPLE_MM).ceil().clamp(1.0, 1e6) as usize;
        for i in 0..=n {
            self.mark(a.lerp(b, i as f64 / n as f64));
        }
    }

    /// Inks the cells whose centre is inside the polygon (even-odd).
    fn fill(&mut self, poly: &[DVec2]) {
        let n = poly.len();
        for r in 0..self.rows {
            let y = (r as f64 + 0.5) * CELL_MM;
            let mut xs: Vec<f64> = (0..n)
                .filter_map(|i| {
                    let (a, b) = (poly[i], poly[(i + 1) % n]);
                    ((a.y <= y) != (b.y <= y)).then(|| a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x))
                })
                .filter(|x| x.is_finite())
                .collect();
            xs.sort_by(f64::total_cmp);
            for pair in xs.chunks_exact(2) {
                let c0 = ((pair[0] / CELL_MM - 0.5).ceil().max(0.0)) as usize;
                let c1 = (pair[1] / CELL_MM - 0.5).floor();
                if c1 < 0.0 {
                    continue;
                }
                for c in c0..=(c1 as usize).min(self.cols.saturating_sub(1)) {
                    self.ink[r * self.cols + c] = true;
                }
            }
        }
    }
}

/// The top-left corner of a free `size` rectangle inside `area` (min, max corners), searched
/// from the bottom-left of the area upwards then rightwards; `None` when there is none.
pub fn free_spot(d: &Drawing, size: DVec2, area: (DVec2, DVec2)) -> Option<DVec2> {
    let cols = (d.width_mm / CELL_MM).ceil().clamp(1.0, 1e5) as usize;
    let rows = (d.height_mm / CELL_MM).ceil().clamp(1.0, 1e5) as usize;
    let mut m = InkMap {
        cols,
        rows,
        ink: vec![false; cols * rows],
    };
    for p in &d.paths {
        let n = p.points.len();
        let edges = if p.closed { n } else { n.saturating_sub(1) };
        for i in 0..edges {
            m.line(p.points[i], p.points[(i + 1) % n]);
        }
        if p.closed && (p.filled || p.op == Operation::OuterCut) {
            m.fill(&p.points);
        }
    }
    for t in &d.texts {
        let w = text_width_mm(&t.text, t.size_mm);
        let reach = if t.rotate_deg == 0.0 { 0.0 } else { w };
        let x0 = match t.anchor {
            Anchor::Start => t.pos.x,
            Anchor::Middle => t.pos.x - w / 2.0,
        };
        let lo = DVec2::new(x0 - reach, t.pos.y - t.size_mm - reach);
        let hi = DVec2::new(x0 + w + reach, t.pos.y + t.size_mm * 0.3 + reach);
        m.fill(&[lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y)]);
        m.line(lo, hi);
    }
    // Summed-area table: sat[(r, c)] = inked cells in rows < r, cols < c.
    let w1 = cols + 1;
    let mut sat = vec![0u32; w1 * (rows + 1)];
    for r in 0..rows {
        for c in 0..cols {
            sat[(r + 1) * w1 + c + 1] =
                u32::from(m.ink[r * cols + c]) + sat[r * w1 + c + 1] + sat[(r + 1) * w1 + c]
                    - sat[r * w1 + c];
        }
    }
    let (sc, sr) = (
        (size.x / CELL_MM).ceil() as usize,
        (size.y / CELL_MM).ceil() as usize,
    );
    let c_lo = (area.0.x / CELL_MM).ceil().max(0.0) as usize;
    let r_lo = (area.0.y / CELL_MM).ceil().max(0.0) as usize;
    let c_hi = ((area.1.x / CELL_MM).floor().max(0.0) as usize).min(cols);
    let r_hi = ((area.1.y / CELL_MM).floor().max(0.0) as usize).min(rows);
    if c_hi < c_lo + sc || r_hi < r_lo + sr {
        return None;
    }
    for c in c_lo..=c_hi - sc {
        for r in (r_lo..=r_hi - sr).rev() {
            let (r1, c1) = (r + sr, c + sc);
            let inked = sat[r1 * w1 + c1] + sat[r * w1 + c] - sat[r * w1 + c1] - sat[r1 * w1 + c];
            if inked == 0 {
                return Some(DVec2::new(c as f64, r as f64) * CELL_MM);
            }
        }
    }
    None
}
