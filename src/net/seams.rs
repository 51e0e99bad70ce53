//! Seam numbering: which cut sides are glued together and the number printed on both sides.
//!
//! A *seam* is a maximal run of cut edges whose two sides both follow each other along their
//! piece outlines: side `i` ends where side `j` starts on one piece, the outline turns there
//! by at most [`RUN_CORNER_DEG`], *and* on the partner side the partner of `j` ends where the
//! partner of `i` starts, again turning by at most [`RUN_CORNER_DEG`]. Checking the turn on
//! both sides matters: one side of a seam may run straight where the other turns a corner, and
//! the seam must then break on both sides, or one number would pair the wrong edges. A side
//! with two possible successors (a pinch vertex) ends its run, on both sides alike, so the two
//! sides of every seam hold exactly the same edges.
//!
//! Edges with one side only (the open boundary of an open mesh) have no partner: they belong
//! to no seam, get no number and no tab.
//!
//! Seams are numbered 1, 2, ... in the order their first cut side appears in `net.cuts`;
//! [`Seam::text`] is the printed form, with a trailing "." on numbers that read as another
//! number upside down (6. and 9., 16. and 91.), see [`match_text`].
//!
//! [`number_seams`] is the one place the numbering is made: the unfolder stores it in
//! `net.json` (`seams`, and `cuts[].label`), and the sheets, the preview and everything else
//! read it from there (a net written before `seams` existed is numbered on reading).

use super::{Cut, Net};
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// A vertex where either side of a seam turns by more than this (degrees) ends the seam.
pub const RUN_CORNER_DEG: f64 = 30.0;
/// Endpoints closer than this (mm) are the same vertex of an outline.
pub const SAME_POINT_MM: f64 = 1e-6;

/// One glued seam: a run of cut edges with the same number on both of its sides.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Seam {
    /// The edge-match number (1-based, per net); every cut side of the seam has it as `label`.
    pub number: usize,
    /// The printed text of the number ([`match_text`]).
    pub text: String,
    /// The mesh edge ids of the run, in the order of side 0.
    pub edges: Vec<usize>,
    /// Indices into `net.cuts` of the two sides, each in its own outline order (side 1 runs
    /// the edges in reverse): `sides[0][k]` and `sides[1][len - 1 - k]` are the two sides of
    /// `edges[k]`.
    pub sides: [Vec<usize>; 2],
}

impl Seam {
    /// Length of the seam (mm, measured on side 0).
    pub fn length_mm(&self, cuts: &[Cut]) -> f64 {
        self.sides[0]
            .iter()
            .map(|&i| cuts[i].a.distance(cuts[i].b))
            .sum()
    }
}

/// The digit seen upside down, if it is a digit that reads as one.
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

/// The partner side of every cut side (same edge id, the other entry), `None` on an open edge.
pub fn partners(cuts: &[Cut]) -> Vec<Option<usize>> {
    let mut by_edge: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    for (i, c) in cuts.iter().enumerate() {
        by_edge.entry(c.edge).or_default().push(i);
    }
    (0..cuts.len())
        .map(|i| {
            let sides = &by_edge[&cuts[i].edge];
            (sides.len() == 2).then(|| if sides[0] == i { sides[1] } else { sides[0] })
        })
        .collect()
}

/// Numbers the seams of a net (see the module docs). Deterministic.
pub fn number_seams(net: &Net) -> Vec<Seam> {
    let cuts = &net.cuts;
    let n = cuts.len();
    let partner = partners(cuts);
    let cos_corner = RUN_CORNER_DEG.to_radians().cos();
    let same = |p: DVec2, q: DVec2| p.distance(q) <= SAME_POINT_MM;
    let dir = |i: usize| (cuts[i].b - cuts[i].a).normalize_or_zero();
    // One side: i ends where j starts on the same piece and the outline turns gently.
    let chains = |i: usize, j: usize| -> bool {
        let (ci, cj) = (&cuts[i], &cuts[j]);
        i != j && ci.piece == cj.piece && same(ci.b, cj.a) && dir(i).dot(dir(j)) >= cos_corner
    };
    // Both sides: i -> j here and partner(j) -> partner(i) there.
    let follows = |i: usize, j: usize| -> bool {
        match (partner[i], partner[j]) {
            (Some(pi), Some(pj)) => cuts[i].edge != cuts[j].edge && chains(i, j) && chains(pj, pi),
            _ => false,
        }
    };
    // Candidate successors by endpoint (sides starting at each point of each piece).
    let key = |p: DVec2| {
        (
            (p.x / SAME_POINT_MM).round() as i64,
            (p.y / SAME_POINT_MM).round() as i64,
        )
    };
    let mut starts: std::collections::BTreeMap<(usize, i64, i64), Vec<usize>> = Default::default();
    for (j, c) in cuts.iter().enumerate() {
        let (x, y) = key(c.a);
        starts.entry((c.piece, x, y)).or_default().push(j);
    }
    let near = |i: usize| -> Vec<usize> {
        let (x, y) = key(cuts[i].b);
        let mut v = Vec::new();
        for dx in -1..=1 {
            for dy in -1..=1 {
                if let Some(js) = starts.get(&(cuts[i].piece, x + dx, y + dy)) {
                    v.extend(js.iter().copied());
                }
            }
        }
        v.sort_unstable();
        v.dedup();
        v
    };
    let mut succ: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut pred_count = vec![0usize; n];
    for (i, out) in succ.iter_mut().enumerate() {
        for j in near(i) {
            if follows(i, j) {
                out.push(j);
                pred_count[j] += 1;
            }
        }
    }
    // A link holds when it is the only way on from i and the only way into j (symmetric on
    // both sides of the seam, see the module docs).
    let next: Vec<Option<usize>> = (0..n)
        .map(|i| match succ[i].as_slice() {
            [j] if pred_count[*j] == 1 => Some(*j),
            _ => None,
        })
        .collect();
    let mut prev: Vec<Option<usize>> = vec![None; n];
    for (i, j) in next.iter().enumerate() {
        if let Some(j) = j {
            prev[*j] = Some(i);
        }
    }
    let mut seen = vec![false; n];
    let mut seams = Vec::new();
    for first in 0..n {
        if seen[first] || partner[first].is_none() {
            continue;
        }
        // Walk back to the start of the run (or once round a closed loop).
        let mut start = first;
        while let Some(p) = prev[start] {
            if p == first {
                break;
            }
            start = p;
        }
        let mut side0 = Vec::new();
        let mut i = start;
        loop {
            side0.push(i);
            match next[i] {
                Some(j) if j != start => i = j,
                _ => break,
            }
        }
        let side1: Vec<usize> = side0
            .iter()
            .rev()
            .map(|&i| partner[i].expect("seam sides have partners"))
            .collect();
        for &i in side0.iter().chain(&side1) {
            seen[i] = true;
        }
        let number = seams.len() + 1;
        seams.push(Seam {
            number,
            text: match_text(number),
            edges: side0.iter().map(|&i| cuts[i].edge).collect(),
            sides: [side0, side1],
        });
    }
    seams
}

/// The number of every cut side (0 on open edges, which have none).
pub fn labels_of(seams: &[Seam], cuts: usize) -> Vec<usize> {
    let mut l = vec![0; cuts];
    for s in seams {
        for &i in s.sides.iter().flatten() {
            l[i] = s.number;
        }
    }
    l
}

#[cfg(test)]
mod tests {
    use super::*;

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

    fn cut(edge: usize, piece: usize, face: usize, a: (f64, f64), b: (f64, f64)) -> Cut {
        Cut {
            edge,
            piece,
            face,
            a: DVec2::new(a.0, a.1),
            b: DVec2::new(b.0, b.1),
            label: 0,
        }
    }

    #[test]
    fn a_curved_seam_is_one_number_on_both_sides() {
        // Side 1 runs (0,0)->(1,0.05)->(2,0.2) on piece 0; side 2 runs back on piece 1; a
        // third edge turns a right angle and is its own seam; edge 3 is open.
        let mut net = Net::empty(4);
        net.cuts = vec![
            cut(0, 0, 0, (0.0, 0.0), (1.0, 0.05)),
            cut(1, 0, 0, (1.0, 0.05), (2.0, 0.2)),
            cut(2, 0, 0, (2.0, 0.2), (2.0, 5.0)),
            cut(1, 1, 2, (12.0, 10.2), (11.0, 10.05)),
            cut(0, 1, 2, (11.0, 10.05), (10.0, 10.0)),
            cut(2, 1, 3, (30.0, 0.0), (30.0, -4.8)),
            cut(3, 1, 3, (30.0, -4.8), (35.0, -4.8)),
        ];
        let s = number_seams(&net);
        assert_eq!(s.len(), 2, "{s:?}");
        assert_eq!(s[0].edges, [0, 1]);
        assert_eq!(s[0].sides, [vec![0, 1], vec![3, 4]]);
        assert_eq!(s[1].edges, [2]);
        assert_eq!(labels_of(&s, 7), [1, 1, 2, 1, 1, 2, 0]);
    }

    #[test]
    fn a_seam_breaks_where_the_partner_side_turns() {
        // Piece 0 runs straight through (1,0); the partner on piece 1 turns 90 degrees there:
        // two seams, not one.
        let mut net = Net::empty(4);
        net.cuts = vec![
            cut(0, 0, 0, (0.0, 0.0), (1.0, 0.0)),
            cut(1, 0, 0, (1.0, 0.0), (2.0, 0.0)),
            cut(1, 1, 1, (10.0, 11.0), (10.0, 10.0)),
            cut(0, 1, 1, (10.0, 10.0), (9.0, 10.0)),
        ];
        let s = number_seams(&net);
        assert_eq!(s.len(), 2, "{s:?}");
        assert_eq!(labels_of(&s, 4), [1, 2, 2, 1]);
    }
}
