//! The sheet's footer block: the 100 x 10 mm reference bar (never kerf-compensated), its label
//! with the kerf used, the job's key parameters and, on printed sheets, the legend. All of it is
//! annotation (never cut).
//!
//! The block is laid out in its own frame (mm, origin top-left, y down) and placed either in a
//! band reserved below the nested parts or, when a part needs the full sheet height, in the
//! first free spot found by [`find_spot`] (bottom rows first, then left to right; upright, then
//! turned a quarter to read bottom to top).

use super::super::drawing::{Anchor, LineStyle, Operation, PathItem, TextItem};
use super::super::kerf::point_in_ring;
use super::{CAP_HEIGHT_EM, TEXT_ADVANCE_EM};
use glam::DVec2;

/// Length of the reference bar (mm).
pub const BAR_LENGTH_MM: f64 = 100.0;
/// Height of the reference bar (mm).
pub const BAR_HEIGHT_MM: f64 = 10.0;
/// Font size of the bar label (mm).
pub const BAR_TEXT_MM: f64 = 3.0;
/// Font size of the parameter lines and the legend (mm).
pub const NOTE_TEXT_MM: f64 = 2.2;
/// Line pitch of the parameter lines (mm).
pub const NOTE_LINE_MM: f64 = 2.9;
/// Height of the legend row on printed sheets (mm).
pub const LEGEND_ROW_MM: f64 = 5.0;
/// Gap between the bar and the parameter lines, and between rows (mm).
pub const BLOCK_GAP_MM: f64 = 4.0;
/// Step of the free-spot search (mm).
pub const SPOT_STEP_MM: f64 = 2.0;
/// Dash and gap of the legend's fold samples (mm), as on the sheet.
const LEGEND_SAMPLE_MM: f64 = 10.0;

/// Items of the block in its own frame, and its size.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    /// Width (mm).
    pub w: f64,
    /// Height (mm).
    pub h: f64,
    /// Paths (block frame).
    pub paths: Vec<PathItem>,
    /// Texts (block frame).
    pub texts: Vec<TextItem>,
}

/// Estimated width (mm) of a text.
pub fn text_width(text: &str, size_mm: f64) -> f64 {
    text.chars().count() as f64 * TEXT_ADVANCE_EM * size_mm
}

fn path(
    points: Vec<DVec2>,
    closed: bool,
    filled: bool,
    style: LineStyle,
    op: Operation,
) -> PathItem {
    PathItem::sheet(op, points, closed, filled, style)
}

fn text(pos: DVec2, size_mm: f64, anchor: Anchor, text: &str) -> TextItem {
    TextItem::note(pos, size_mm, anchor, text)
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<DVec2> {
    vec![
        DVec2::new(x0, y0),
        DVec2::new(x1, y0),
        DVec2::new(x1, y1),
        DVec2::new(x0, y1),
    ]
}

/// Legend of a printed sheet (one row at `y`): cut, valley, mountain, glue tab.
fn legend(y: f64, valley: LineStyle, mountain: LineStyle) -> (Vec<PathItem>, Vec<TextItem>, f64) {
    let mid = y + 0.5 * LEGEND_ROW_MM;
    let base = mid + 0.5 * CAP_HEIGHT_EM * NOTE_TEXT_MM;
    let items = [
        ("cut", LineStyle::Solid, false),
        ("valley fold", valley, false),
        ("mountain fold", mountain, false),
        ("glue tab", LineStyle::Solid, true),
    ];
    let (mut paths, mut texts, mut x) = (Vec::new(), Vec::new(), 0.0);
    // Samples are drawn on the annotation layer (the tab's fill on the tab layer), so no cut
    // or fold layer holds anything but parts.
    for (label, style, tab) in items {
        if tab {
            // Drawn like a tab on the page: shaded trapezoid, cut on three sides, its base
            // the hinge (folded like a mountain).
            let (top, bot) = (mid - 1.5, mid + 1.5);
            let base = [DVec2::new(x, bot), DVec2::new(x + LEGEND_SAMPLE_MM, bot)];
            let r = vec![
                base[0],
                base[1],
                DVec2::new(x + LEGEND_SAMPLE_MM - 3.0, top),
                DVec2::new(x + 3.0, top),
            ];
            paths.push(path(
                r.clone(),
                true,
                true,
                LineStyle::Solid,
                Operation::TabFill,
            ));
            paths.push(path(
                vec![r[1], r[2], r[3], r[0]],
                false,
                false,
                LineStyle::Solid,
                Operation::Annotation,
            ));
            paths.push(path(
                base.to_vec(),
                false,
                false,
                mountain,
                Operation::Annotation,
            ));
        } else {
            let pts = vec![DVec2::new(x, mid), DVec2::new(x + LEGEND_SAMPLE_MM, mid)];
            paths.push(path(pts, false, false, style, Operation::Annotation));
        }
        x += LEGEND_SAMPLE_MM + 1.5;
        texts.push(text(
            DVec2::new(x, base),
            NOTE_TEXT_MM,
            Anchor::Start,
            label,
        ));
        x += text_width(label, NOTE_TEXT_MM) + BLOCK_GAP_MM;
    }
    (paths, texts, x - BLOCK_GAP_MM)
}

/// The footer block. `legend_styles` (valley, mountain) adds the legend row of a printed
/// sheet; `max_w` is the usable sheet width: parameter lines go beside the bar when they fit,
/// else below it.
pub fn block(
    bar_label: &str,
    lines: &[String],
    legend_styles: Option<(LineStyle, LineStyle)>,
    max_w: f64,
) -> Block {
    let (mut paths, mut texts, mut w, mut y) = (Vec::new(), Vec::new(), BAR_LENGTH_MM, 0.0);
    if let Some((valley, mountain)) = legend_styles {
        let (p, t, lw) = legend(0.0, valley, mountain);
        paths.extend(p);
        texts.extend(t);
        w = w.max(lw);
        y = LEGEND_ROW_MM + 0.5 * BLOCK_GAP_MM;
    }
    // The bar, with 10 mm ticks from its top edge (5 mm at the half).
    let (x0, x1) = (0.0, BAR_LENGTH_MM);
    paths.push(path(
        rect(x0, y, x1, y + BAR_HEIGHT_MM),
        true,
        false,
        LineStyle::Solid,
        Operation::Annotation,
    ));
    for k in 1..10 {
        let x = 10.0 * k as f64;
        let len = if k == 5 { 4.0 } else { 2.5 };
        let pts = vec![DVec2::new(x, y), DVec2::new(x, y + len)];
        paths.push(path(
            pts,
            false,
            false,
            LineStyle::Solid,
            Operation::Annotation,
        ));
    }
    let base = y + BAR_HEIGHT_MM - 0.22 * BAR_HEIGHT_MM;
    texts.push(text(
        DVec2::new(0.5 * BAR_LENGTH_MM, base),
        BAR_TEXT_MM,
        Anchor::Middle,
        bar_label,
    ));
    // Parameter lines.
    let lines_w = lines
        .iter()
        .map(|l| text_width(l, NOTE_TEXT_MM))
        .fold(0.0, f64::max);
    let beside = BAR_LENGTH_MM + BLOCK_GAP_MM + lines_w <= max_w;
    let (lx, ly) = if beside {
        (BAR_LENGTH_MM + BLOCK_GAP_MM, y)
    } else {
        (0.0, y + BAR_HEIGHT_MM + 0.5 * BLOCK_GAP_MM)
    };
    for (k, l) in lines.iter().enumerate() {
        let pos = DVec2::new(
            lx,
            ly + CAP_HEIGHT_EM * NOTE_TEXT_MM + k as f64 * NOTE_LINE_MM,
        );
        texts.push(text(pos, NOTE_TEXT_MM, Anchor::Start, l));
    }
    let lines_h = lines.len() as f64 * NOTE_LINE_MM;
    let h = if beside {
        y + BAR_HEIGHT_MM.max(lines_h)
    } else {
        ly + lines_h
    };
    w = w.max(lx + lines_w);
    Block { w, h, paths, texts }
}

/// The legend as a column (one entry per row), for a narrow free spot.
fn legend_column(valley: LineStyle, mountain: LineStyle) -> Block {
    let (mut paths, mut texts, mut w) = (Vec::new(), Vec::new(), 0.0f64);
    let (row_p, row_t, _) = legend(0.0, valley, mountain);
    // The row's entries are (sample paths, label) in order; stack them.
    let mut entry = 0;
    let mut k = 0;
    while k < row_p.len() {
        let x0 = row_p[k].points[0].x;
        let n = if row_p[k].op == Operation::TabFill {
            3
        } else {
            1
        };
        let dy = entry as f64 * LEGEND_ROW_MM;
        for p in &row_p[k..k + n] {
            paths.push(PathItem {
                points: p
                    .points
                    .iter()
                    .map(|q| DVec2::new(q.x - x0, q.y + dy))
                    .collect(),
                ..p.clone()
            });
        }
        let t = &row_t[entry];
        let pos = DVec2::new(t.pos.x - x0, t.pos.y + dy);
        w = w.max(pos.x + text_width(&t.text, t.size_mm));
        texts.push(TextItem { pos, ..t.clone() });
        k += n;
        entry += 1;
    }
    Block {
        w,
        h: entry as f64 * LEGEND_ROW_MM,
        paths,
        texts,
    }
}

/// Text lines wrapped at spaces to at most `max_w` mm (a word longer than that stays whole).
fn lines_block(lines: &[String], max_w: f64) -> Block {
    // Phrases never broken over two lines.
    const WHOLE: [&str; 2] = ["print at 100 %", "/ actual size"];
    let mut out: Vec<String> = Vec::new();
    for l in lines {
        let mut cur = String::new();
        let mut l = l.clone();
        for w in WHOLE {
            l = l.replace(w, &w.replace(' ', "\u{1}"));
        }
        for word in l.split(' ').map(|w| w.replace('\u{1}', " ")) {
            let word = word.as_str();
            let cand = if cur.is_empty() {
                word.to_string()
            } else {
                format!("{cur} {word}")
            };
            if !cur.is_empty() && text_width(&cand, NOTE_TEXT_MM) > max_w {
                out.push(std::mem::replace(&mut cur, format!("  {word}")));
            } else {
                cur = cand;
            }
        }
        out.push(cur);
    }
    let texts: Vec<TextItem> = out
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let pos = DVec2::new(0.0, CAP_HEIGHT_EM * NOTE_TEXT_MM + k as f64 * NOTE_LINE_MM);
            text(pos, NOTE_TEXT_MM, Anchor::Start, l)
        })
        .collect();
    let w = out
        .iter()
        .map(|l| text_width(l, NOTE_TEXT_MM))
        .fold(0.0, f64::max);
    Block {
        w,
        h: out.len() as f64 * NOTE_LINE_MM,
        paths: Vec::new(),
        texts,
    }
}

/// The block in pieces, for a sheet whose parts leave no room for it whole: the bar with its
/// label, the legend (a row, else a column) and the text lines (wrapped narrower and
/// narrower), each in its own free spot ([`find_spot`], placed pieces become obstacles).
/// `None` when some piece finds no room.
#[allow(clippy::too_many_arguments)]
pub fn scatter(
    bar_label: &str,
    lines: &[String],
    legend_styles: Option<(LineStyle, LineStyle)>,
    lo: DVec2,
    hi: DVec2,
    obstacles: &[Vec<DVec2>],
    clearance: f64,
) -> Option<(Vec<PathItem>, Vec<TextItem>)> {
    let mut obstacles = obstacles.to_vec();
    let (mut paths, mut texts) = (Vec::new(), Vec::new());
    let mut groups: Vec<Vec<Block>> = vec![vec![block(bar_label, &[], None, hi.x - lo.x)]];
    if let Some((valley, mountain)) = legend_styles {
        let (p, t, w) = legend(0.0, valley, mountain);
        let row = Block {
            w,
            h: LEGEND_ROW_MM,
            paths: p,
            texts: t,
        };
        groups.push(vec![row, legend_column(valley, mountain)]);
    }
    groups.push(
        [1000.0, 90.0, 70.0, 55.0, 45.0, 35.0]
            .iter()
            .map(|&w| lines_block(lines, w))
            .collect(),
    );
    for group in groups {
        let (b, (origin, turned)) = group
            .iter()
            .find_map(|b| find_spot(b.w, b.h, lo, hi, &obstacles, clearance).map(|s| (b, s)))?;
        let (p, t) = place(b, origin, turned);
        let (bw, bh) = if turned { (b.h, b.w) } else { (b.w, b.h) };
        let top = if turned {
            origin - DVec2::new(0.0, bh)
        } else {
            origin
        };
        obstacles.push(rect(top.x, top.y, top.x + bw, top.y + bh));
        paths.extend(p);
        texts.extend(t);
    }
    Some((paths, texts))
}

/// Places the block with its frame's origin at `origin`; `turned` rotates it a quarter turn
/// counter-clockwise (it then reads bottom to top and `origin` is its bottom-left corner).
pub fn place(b: &Block, origin: DVec2, turned: bool) -> (Vec<PathItem>, Vec<TextItem>) {
    let map = |p: DVec2| {
        if turned {
            origin + DVec2::new(p.y, -p.x)
        } else {
            origin + p
        }
    };
    let paths = b
        .paths
        .iter()
        .map(|p| PathItem {
            points: p.points.iter().map(|&q| map(q)).collect(),
            ..p.clone()
        })
        .collect();
    let texts = b
        .texts
        .iter()
        .map(|t| TextItem {
            pos: map(t.pos),
            rotate_deg: if turned {
                t.rotate_deg - 90.0
            } else {
                t.rotate_deg
            },
            ..t.clone()
        })
        .collect();
    (paths, texts)
}

/// True when segment a-b meets the open rectangle (Liang-Barsky clipping).
fn segment_hits_rect(a: DVec2, b: DVec2, lo: DVec2, hi: DVec2) -> bool {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-d.x, a.x - lo.x),
        (d.x, hi.x - a.x),
        (-d.y, a.y - lo.y),
        (d.y, hi.y - a.y),
    ] {
        if p == 0.0 {
            if q <= 0.0 {
                return false;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
            if t0 >= t1 {
                return false;
            }
        }
    }
    true
}

/// True when the axis-aligned rectangle `lo..hi` overlaps the polygon (interiors or edges).
pub fn rect_hits_polygon(lo: DVec2, hi: DVec2, poly: &[DVec2]) -> bool {
    let n = poly.len();
    (0..n).any(|i| segment_hits_rect(poly[i], poly[(i + 1) % n], lo, hi))
        || (n >= 3 && point_in_ring(0.5 * (lo + hi), poly))
}

/// The first spot for a `w` x `h` block inside `lo..hi` (the usable sheet area) at least
/// `clearance` from every obstacle polygon: bottom rows first, left to right, upright before
/// turned. Returns the origin for [`place`] and whether the block is turned.
pub fn find_spot(
    w: f64,
    h: f64,
    lo: DVec2,
    hi: DVec2,
    obstacles: &[Vec<DVec2>],
    clearance: f64,
) -> Option<(DVec2, bool)> {
    let boxes: Vec<(DVec2, DVec2)> = obstacles
        .iter()
        .map(|p| {
            let a = p.iter().fold(DVec2::splat(f64::INFINITY), |m, q| m.min(*q));
            let b = p
                .iter()
                .fold(DVec2::splat(f64::NEG_INFINITY), |m, q| m.max(*q));
            (a, b)
        })
        .collect();
    for turned in [false, true] {
        let (bw, bh) = if turned { (h, w) } else { (w, h) };
        if bw > hi.x - lo.x || bh > hi.y - lo.y {
            continue;
        }
        let nx = ((hi.x - lo.x - bw) / SPOT_STEP_MM).floor() as usize;
        let ny = ((hi.y - lo.y - bh) / SPOT_STEP_MM).floor() as usize;
        for iy in 0..=ny {
            let y0 = hi.y - bh - iy as f64 * SPOT_STEP_MM;
            for ix in 0..=nx {
                let x0 = lo.x + ix as f64 * SPOT_STEP_MM;
                let rlo = DVec2::new(x0, y0) - clearance;
                let rhi = DVec2::new(x0 + bw, y0 + bh) + clearance;
                let free = obstacles.iter().zip(&boxes).all(|(poly, (a, b))| {
                    b.x <= rlo.x
                        || a.x >= rhi.x
                        || b.y <= rlo.y
                        || a.y >= rhi.y
                        || !rect_hits_polygon(rlo, rhi, poly)
                });
                if free {
                    let origin = if turned {
                        DVec2::new(x0, y0 + bh)
                    } else {
                        DVec2::new(x0, y0)
                    };
                    return Some((origin, turned));
                }
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bar_is_100_by_10_and_lines_sit_beside_it() {
        let lines = vec!["line one".to_string(), "line two".to_string()];
        let b = block("100 mm, kerf 0.2 mm", &lines, None, 190.0);
        let bar = &b.paths[0];
        assert!(bar.closed);
        let w = bar.points[1].x - bar.points[0].x;
        let h = bar.points[2].y - bar.points[1].y;
        assert_eq!((w, h), (BAR_LENGTH_MM, BAR_HEIGHT_MM));
        assert!(b.texts[1].pos.x > BAR_LENGTH_MM);
        assert_eq!(b.h, BAR_HEIGHT_MM);
        let narrow = block("100 mm", &lines, None, 110.0);
        assert!(narrow.texts[1].pos.x == 0.0 && narrow.h > BAR_HEIGHT_MM);
    }

    #[test]
    fn turned_block_reads_upwards() {
        let b = block("x", &[], None, 500.0);
        let (p, t) = place(&b, DVec2::new(10.0, 200.0), true);
        assert_eq!(t[0].rotate_deg, -90.0);
        let ys: Vec<f64> = p[0].points.iter().map(|q| q.y).collect();
        assert!(
            ys.iter()
                .all(|&y| (100.0 - 1e-9..=200.0 + 1e-9).contains(&y))
        );
    }

    #[test]
    fn spot_avoids_obstacles() {
        let lo = DVec2::splat(10.0);
        let hi = DVec2::new(200.0, 287.0);
        let big = vec![
            DVec2::new(10.0, 10.0),
            DVec2::new(110.0, 10.0),
            DVec2::new(110.0, 287.0),
            DVec2::new(10.0, 287.0),
        ];
        let (o, turned) = find_spot(100.0, 10.0, lo, hi, std::slice::from_ref(&big), 2.0).unwrap();
        assert!(turned && o.x >= 112.0, "{o} {turned}");
        assert!(find_spot(100.0, 10.0, lo, hi, &[big], 100.0).is_none());
        assert!(rect_hits_polygon(
            DVec2::ZERO,
            DVec2::splat(1.0),
            &[DVec2::splat(-5.0), DVec2::new(5.0, -5.0), DVec2::splat(5.0)]
        ));
    }
}
