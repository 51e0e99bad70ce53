//! Edge-match labels: one number per glued seam on both of its sides.
//!
//! A *seam run* is a maximal chain of cut sides of one piece that follow each other along the
//! outline (shared endpoint, turning by at most [`RUN_CORNER_DEG`]) while their partner sides
//! follow each other too, in reverse, on the other piece (or elsewhere on the same one). A
//! smoothed tile cuts a curve into hundreds of sub-millimetre edges; labelling runs instead of
//! edges keeps one readable number per seam. A run shows the smallest `Cut::label` of its
//! edges, and its partner run shows the same number. The text of a number that reads as a
//! different number upside down (6 and 9, 68, 91, ...) gets a trailing "." (see
//! [`match_text`]).
//!
//! [`place_labels`] then chooses where along its edge and how large each number is: the
//! glyph box (text width by cap height, [`LABEL_GAP_EM`] off the edge, inside the face) must
//! lie inside the face and clear of the piece's other numbers; positions nearer the middle and
//! larger sizes are tried first, down to [`MIN_LABEL_MM`]. A number that fits nowhere goes at
//! the middle in the smallest size.

use super::super::kerf::point_in_ring;
use super::{CAP_HEIGHT_EM, LABEL_GAP_EM, MIN_LABEL_MM, TEXT_ADVANCE_EM};
use crate::net::Net;
use glam::DVec2;

/// Positions along the edge (fractions of its length) tried for a label, in order.
pub const LABEL_POSITIONS: [f64; 7] = [0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8];
/// Factor between successive label sizes tried.
pub const LABEL_SHRINK: f64 = 0.85;

/// A vertex turning by more than this (degrees) ends a seam run.
pub const RUN_CORNER_DEG: f64 = 30.0;
/// Endpoints closer than this (mm) are the same vertex of the outline.
pub const SAME_POINT_MM: f64 = 1e-6;

/// Where one edge-match number goes, in net coordinates (the face lies left of `a -> b`).
#[derive(Debug, Clone, PartialEq)]
pub struct SeamLabel {
    /// The piece.
    pub piece: usize,
    /// The face the label is printed on.
    pub face: usize,
    /// The edge the label stands on (the run's middle edge).
    pub a: DVec2,
    /// The edge the label stands on.
    pub b: DVec2,
    /// Total length of the run (mm).
    pub run_mm: f64,
    /// The text (number, marked if ambiguous upside down).
    pub text: String,
}

/// The digit seen upside down, if it is a digit.
fn turned(c: char) -> Option<char> {
    match c {
        '0' | '1' | '8' => Some(c),
        '6' => Some('9'),
        '9' => Some('6'),
        _ => None,
    }
}

/// The printed text of an edge-match number: a trailing "." when the number turned half way
/// round reads as a different number ("6." vs "9.", "16." vs "91."), so the dot shows where
/// the bottom right is.
pub fn match_text(n: usize) -> String {
    let s = n.to_string();
    let rotated: Option<String> = s.chars().rev().map(turned).collect();
    match rotated {
        Some(r) if r != s => format!("{s}."),
        _ => s,
    }
}

/// The seam labels of every piece of a net, in a deterministic order (by piece, then by the
/// first cut side of the run in `net.cuts` order).
pub fn seam_labels(net: &Net) -> Vec<SeamLabel> {
    let cuts = &net.cuts;
    let n = cuts.len();
    // The partner side of every cut side (same edge id, other entry).
    let mut by_edge: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    for (i, c) in cuts.iter().enumerate() {
        by_edge.entry(c.edge).or_default().push(i);
    }
    let partner: Vec<Option<usize>> = (0..n)
        .map(|i| {
            let sides = &by_edge[&cuts[i].edge];
            (sides.len() == 2).then(|| if sides[0] == i { sides[1] } else { sides[0] })
        })
        .collect();
    let cos_corner = RUN_CORNER_DEG.to_radians().cos();
    let same = |p: DVec2, q: DVec2| p.distance(q) <= SAME_POINT_MM;
    let dir = |i: usize| (cuts[i].b - cuts[i].a).normalize_or_zero();
    // j follows i when i ends where j starts, both sides turn gently, and the partners chain
    // the other way. Ambiguous successors (a pinch vertex) end the run.
    let follows = |i: usize, j: usize| -> bool {
        let (ci, cj) = (&cuts[i], &cuts[j]);
        if i == j || ci.piece != cj.piece || !same(ci.b, cj.a) || dir(i).dot(dir(j)) < cos_corner {
            return false;
        }
        match (partner[i], partner[j]) {
            (Some(pi), Some(pj)) => {
                cuts[pi].piece == cuts[pj].piece && same(cuts[pj].b, cuts[pi].a)
            }
            _ => false,
        }
    };
    let mut next: Vec<Option<usize>> = vec![None; n];
    let mut prev_count = vec![0usize; n];
    for (i, slot) in next.iter_mut().enumerate() {
        let mut cands = (0..n).filter(|&j| follows(i, j));
        if let (Some(j), None) = (cands.next(), cands.next()) {
            *slot = Some(j);
            prev_count[j] += 1;
        }
    }
    // A side with two predecessors is ambiguous: cut both links.
    for slot in next.iter_mut() {
        if slot.is_some_and(|j| prev_count[j] > 1) {
            *slot = None;
        }
    }
    let mut has_prev = vec![false; n];
    for j in next.iter().flatten() {
        has_prev[*j] = true;
    }
    let mut seen = vec![false; n];
    let mut runs: Vec<Vec<usize>> = Vec::new();
    // Open runs start at a side without predecessor; what is left are closed loops.
    for pass in 0..2 {
        for start in 0..n {
            if seen[start] || (pass == 0 && has_prev[start]) {
                continue;
            }
            let mut run = Vec::new();
            let mut i = start;
            while !seen[i] {
                seen[i] = true;
                run.push(i);
                match next[i] {
                    Some(j) => i = j,
                    None => break,
                }
            }
            runs.push(run);
        }
    }
    let mut labels: Vec<(usize, usize, SeamLabel)> = runs
        .into_iter()
        .map(|run| {
            let len = |i: usize| cuts[i].a.distance(cuts[i].b);
            let run_mm: f64 = run.iter().map(|&i| len(i)).sum();
            let mut acc = 0.0;
            let mut mid = run[0];
            for &i in &run {
                mid = i;
                acc += len(i);
                if acc >= 0.5 * run_mm {
                    break;
                }
            }
            let number = run.iter().map(|&i| cuts[i].label).min().unwrap_or(0);
            let c = &cuts[mid];
            let first = run.iter().copied().min().unwrap_or(0);
            (
                c.piece,
                first,
                SeamLabel {
                    piece: c.piece,
                    face: c.face,
                    a: c.a,
                    b: c.b,
                    run_mm,
                    text: match_text(number),
                },
            )
        })
        .collect();
    labels.sort_by_key(|(piece, first, _)| (*piece, *first));
    labels.into_iter().map(|(_, _, l)| l).collect()
}

/// A seam label with its place: the glyph box stands on the edge at `at`, inside the face.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedLabel {
    /// The label.
    pub label: SeamLabel,
    /// The point on the edge under the text's centre (net coordinates).
    pub at: DVec2,
    /// Font size (mm).
    pub size_mm: f64,
}

/// The glyph box of a label centred at `at` on the edge a -> b (face on the left).
fn glyph_box(a: DVec2, b: DVec2, at: DVec2, text: &str, size: f64) -> [DVec2; 4] {
    let u = (b - a).normalize_or_zero();
    let n = u.perp();
    let half = 0.5 * text.chars().count() as f64 * TEXT_ADVANCE_EM * size;
    let (near, far) = (LABEL_GAP_EM * size, (LABEL_GAP_EM + CAP_HEIGHT_EM) * size);
    [
        at - u * half + n * near,
        at + u * half + n * near,
        at + u * half + n * far,
        at - u * half + n * far,
    ]
}

/// True when two convex quadrilaterals overlap (separating axis test).
fn boxes_overlap(p: &[DVec2; 4], q: &[DVec2; 4]) -> bool {
    for poly in [p, q] {
        for i in 0..4 {
            let axis = (poly[(i + 1) % 4] - poly[i]).perp();
            let span = |r: &[DVec2; 4]| {
                r.iter()
                    .map(|v| v.dot(axis))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                        (lo.min(x), hi.max(x))
                    })
            };
            let ((a0, a1), (b0, b1)) = (span(p), span(q));
            if a1 <= b0 || b1 <= a0 {
                return false;
            }
        }
    }
    true
}

/// Chooses position and size of every label (see the module docs). `max_mm` is the largest
/// font size; a label is also no longer than 0.9 of its seam run.
pub fn place_labels(net: &Net, labels: Vec<SeamLabel>, max_mm: f64) -> Vec<PlacedLabel> {
    let mut placed: Vec<(usize, [DVec2; 4])> = Vec::new();
    let mut out = Vec::with_capacity(labels.len());
    for l in labels {
        let face = net
            .pieces
            .get(l.piece)
            .and_then(|p| p.faces.iter().find(|f| f.face == l.face))
            .map(|f| f.polygon.as_slice())
            .unwrap_or(&[]);
        let chars = l.text.chars().count().max(1) as f64;
        let fit = 0.9 * l.run_mm / (chars * TEXT_ADVANCE_EM);
        let mut size = fit.min(max_mm).max(MIN_LABEL_MM);
        let mut choice = None;
        'search: loop {
            for t in LABEL_POSITIONS {
                let at = l.a.lerp(l.b, t);
                let gb = glyph_box(l.a, l.b, at, &l.text, size);
                let centre = 0.25 * (gb[0] + gb[1] + gb[2] + gb[3]);
                let inside = [gb[0], gb[1], gb[2], gb[3], centre]
                    .iter()
                    .all(|&c| point_in_ring(c, face));
                let clear = placed
                    .iter()
                    .all(|(piece, other)| *piece != l.piece || !boxes_overlap(&gb, other));
                if inside && clear {
                    choice = Some((at, size, gb));
                    break 'search;
                }
            }
            if size <= MIN_LABEL_MM {
                break;
            }
            size = (size * LABEL_SHRINK).max(MIN_LABEL_MM);
        }
        let (at, size, gb) = choice.unwrap_or_else(|| {
            let at = 0.5 * (l.a + l.b);
            (
                at,
                MIN_LABEL_MM,
                glyph_box(l.a, l.b, at, &l.text, MIN_LABEL_MM),
            )
        });
        placed.push((l.piece, gb));
        out.push(PlacedLabel {
            label: l,
            at,
            size_mm: size,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::net::{Cut, Net};

    #[test]
    fn ambiguous_numbers_are_marked() {
        assert_eq!(match_text(6), "6.");
        assert_eq!(match_text(9), "9.");
        assert_eq!(match_text(16), "16.");
        assert_eq!(match_text(69), "69");
        assert_eq!(match_text(8), "8");
        assert_eq!(match_text(11), "11");
        assert_eq!(match_text(7), "7");
        assert_eq!(match_text(10), "10.");
        assert_eq!(match_text(23), "23");
    }

    fn cut(
        edge: usize,
        piece: usize,
        face: usize,
        a: (f64, f64),
        b: (f64, f64),
        label: usize,
    ) -> Cut {
        Cut {
            edge,
            piece,
            face,
            a: DVec2::new(a.0, a.1),
            b: DVec2::new(b.0, b.1),
            label,
        }
    }

    #[test]
    fn a_curved_seam_gets_one_label_per_side() {
        // Side 1 runs (0,0)->(1,0.05)->(2,0.2) on piece 0; side 2 runs back on piece 1; a
        // third edge turns a right angle and is its own run.
        let mut net = Net::empty(4);
        net.cuts = vec![
            cut(0, 0, 0, (0.0, 0.0), (1.0, 0.05), 4),
            cut(1, 0, 0, (1.0, 0.05), (2.0, 0.2), 3),
            cut(2, 0, 0, (2.0, 0.2), (2.0, 5.0), 5),
            cut(1, 1, 2, (12.0, 10.2), (11.0, 10.05), 3),
            cut(0, 1, 2, (11.0, 10.05), (10.0, 10.0), 4),
            cut(2, 1, 3, (30.0, 0.0), (30.0, -4.8), 5),
        ];
        let l = seam_labels(&net);
        assert_eq!(l.len(), 4, "{l:?}");
        let texts: Vec<&str> = l.iter().map(|s| s.text.as_str()).collect();
        assert_eq!(texts, ["3", "5", "3", "5"]);
        assert!((l[0].run_mm - (1.0f64 + 0.0025).sqrt() - (1.0f64 + 0.0225).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn labels_in_a_thin_face_do_not_collide() {
        use crate::net::{NetFace, Piece};
        // A thin triangle (apex up) with numbers on both long sides.
        let tri = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(12.0, 0.0),
            DVec2::new(6.0, 40.0),
        ];
        let mut net = Net::empty(1);
        net.pieces.push(Piece {
            id: 0,
            faces: vec![NetFace {
                face: 0,
                polygon: tri.clone(),
            }],
            tabs: vec![],
        });
        let mk = |a: DVec2, b: DVec2, text: &str| SeamLabel {
            piece: 0,
            face: 0,
            a,
            b,
            run_mm: a.distance(b),
            text: text.into(),
        };
        let labels = vec![mk(tri[1], tri[2], "12"), mk(tri[2], tri[0], "13")];
        let p = place_labels(&net, labels, 3.0);
        let boxes: Vec<[DVec2; 4]> = p
            .iter()
            .map(|q| glyph_box(q.label.a, q.label.b, q.at, &q.label.text, q.size_mm))
            .collect();
        assert!(!boxes_overlap(&boxes[0], &boxes[1]), "{p:?}");
        for b in &boxes {
            assert!(b.iter().all(|&c| point_in_ring(c, &tri)));
        }
        assert!(
            p.iter().all(|q| q.size_mm == 3.0),
            "room enough for full size: {p:?}"
        );
    }
}
