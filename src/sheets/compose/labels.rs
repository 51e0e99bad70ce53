//! Where the edge-match numbers go: one number per side of every glued seam.
//!
//! The numbering itself is the net's ([`crate::net::seams`], stored in `net.json`); this module
//! only places it. Each side of a seam gets one label ([`seam_labels`]), which
//! [`place_labels`] puts, in order of preference:
//!
//! 1. standing on one of the side's edges (positions nearer the middle of the seam first),
//!    inside that edge's face (mode `faces`) or inside that edge's glue tab (mode `tabs`, on
//!    the tabbed side: hidden once glued; the other side's number stays on its face);
//! 2. on the side's tab (mode `faces`) or face (mode `tabs`) instead;
//! 3. inside another face of the piece near the seam, with a leader line to the seam;
//! 4. when nothing is free: at the middle of the seam at the smallest size (counted in
//!    [`Placement::crowded`]).
//!
//! A label fits when its glyph box (text width by cap height), grown by [`FOLD_CLEAR_EM`],
//! lies inside its face or tab (so it keeps clear of fold lines, cut lines and tab hinges) and
//! keeps at least one character height ([`CAP_HEIGHT_EM`] of the larger size) from every other
//! label and from the part label of its piece, so that no two numbers read as one. Sizes from
//! the requested size down to [`MIN_LABEL_MM`] are tried.

use super::super::kerf::{point_in_ring, point_segment_distance};
use super::{CAP_HEIGHT_EM, LABEL_GAP_EM, MIN_LABEL_MM, TEXT_ADVANCE_EM};
use crate::net::Net;
use crate::unfold::geom2::centroid;
use glam::DVec2;

pub use crate::net::match_text;
pub use crate::net::seams::RUN_CORNER_DEG;

/// Positions along the seam (fractions of its length) tried for a label, in order.
pub const LABEL_POSITIONS: [f64; 9] = [0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8, 0.1, 0.9];
/// Factor between successive label sizes tried.
pub const LABEL_SHRINK: f64 = 0.85;
/// Clearance (fraction of the font size) a glyph box keeps from the outline of its face or
/// tab: fold lines and cuts never touch a number.
pub const FOLD_CLEAR_EM: f64 = 0.2;
/// Faces of the piece tried for a label with a leader line, nearest first.
pub const LEADER_FACES: usize = 24;

/// Where the numbers go.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LabelMode {
    /// On the faces, next to their edge (default).
    #[default]
    Faces,
    /// On the glue tab where the side has one (hidden once glued), else on the face.
    Tabs,
    /// No numbers.
    None,
}

impl LabelMode {
    /// The setting's values, as written in jobs and on the command line.
    pub const NAMES: [&'static str; 3] = ["faces", "tabs", "none"];

    /// Parses `faces`, `tabs` or `none`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "faces" => Some(Self::Faces),
            "tabs" => Some(Self::Tabs),
            "none" => Some(Self::None),
            _ => None,
        }
    }

    /// The name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Faces => "faces",
            Self::Tabs => "tabs",
            Self::None => "none",
        }
    }
}

/// One edge of a seam side, with what a label on it may stand in.
#[derive(Debug, Clone, PartialEq)]
pub struct LabelEdge {
    /// The edge, in its face's loop order (the face lies left of `a -> b`).
    pub a: DVec2,
    /// The edge.
    pub b: DVec2,
    /// The face polygon.
    pub face: Vec<DVec2>,
    /// The glue tab on this side of the edge, if any (it lies right of `a -> b`).
    pub tab: Option<Vec<DVec2>>,
}

/// The label of one side of a seam.
#[derive(Debug, Clone, PartialEq)]
pub struct SeamLabel {
    /// The piece.
    pub piece: usize,
    /// Index of the seam in `net.seams`.
    pub seam: usize,
    /// Which side (0 or 1).
    pub side: usize,
    /// The side's edges in outline order.
    pub edges: Vec<LabelEdge>,
    /// Total length of the side (mm).
    pub run_mm: f64,
    /// The text (number, marked if ambiguous upside down).
    pub text: String,
}

/// A placed label, in net coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedLabel {
    /// The piece.
    pub piece: usize,
    /// Index of the seam in `net.seams`.
    pub seam: usize,
    /// Which side.
    pub side: usize,
    /// The text.
    pub text: String,
    /// Centre of the glyph box.
    pub centre: DVec2,
    /// Unit direction of the baseline.
    pub along: DVec2,
    /// Unit direction from the baseline to the glyph tops (perpendicular to `along`).
    pub up: DVec2,
    /// Font size (mm).
    pub size_mm: f64,
    /// A leader line from the label to its seam (the label is not next to its edge).
    pub leader: Option<[DVec2; 2]>,
}

impl PlacedLabel {
    /// The glyph box (4 corners).
    pub fn glyph_box(&self) -> [DVec2; 4] {
        glyph_box(
            self.centre,
            self.along,
            self.up,
            &self.text,
            self.size_mm,
            0.0,
        )
    }
}

/// A chosen spot: centre, baseline direction, glyph-top direction, size, leader line.
type Spot = (DVec2, DVec2, DVec2, f64, Option<[DVec2; 2]>);

/// The placement of every label of a net.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Placement {
    /// The labels, in [`seam_labels`] order.
    pub labels: Vec<PlacedLabel>,
    /// Labels that found no free spot and were put at the middle of their seam anyway.
    pub crowded: usize,
    /// Labels placed away from their seam with a leader line.
    pub leaders: usize,
}

/// The labels of every seam side of a net, in order (seam, then side).
pub fn seam_labels(net: &Net) -> Vec<SeamLabel> {
    let seams = net.seams_or_numbered();
    let face_of = |piece: usize, face: usize| -> Vec<DVec2> {
        net.pieces
            .get(piece)
            .and_then(|p| p.faces.iter().find(|f| f.face == face))
            .map(|f| f.polygon.clone())
            .unwrap_or_default()
    };
    let tab_of = |piece: usize, face: usize, edge: usize| -> Option<Vec<DVec2>> {
        net.pieces.get(piece).and_then(|p| {
            p.tabs
                .iter()
                .find(|t| t.face == face && t.edge == edge)
                .map(|t| t.polygon.clone())
        })
    };
    let mut out = Vec::new();
    for (si, s) in seams.iter().enumerate() {
        for side in 0..2 {
            let Some(&first) = s.sides[side].first() else {
                continue;
            };
            let edges: Vec<LabelEdge> = s.sides[side]
                .iter()
                .map(|&ci| {
                    let c = &net.cuts[ci];
                    LabelEdge {
                        a: c.a,
                        b: c.b,
                        face: face_of(c.piece, c.face),
                        tab: tab_of(c.piece, c.face, c.edge),
                    }
                })
                .collect();
            out.push(SeamLabel {
                piece: net.cuts[first].piece,
                seam: si,
                side,
                run_mm: edges.iter().map(|e| e.a.distance(e.b)).sum(),
                edges,
                text: s.text.clone(),
            });
        }
    }
    out
}

/// The glyph box centred at `c`, grown by `grow` mm on every side.
fn glyph_box(c: DVec2, along: DVec2, up: DVec2, text: &str, size: f64, grow: f64) -> [DVec2; 4] {
    let hw = 0.5 * text.chars().count() as f64 * TEXT_ADVANCE_EM * size + grow;
    let hh = 0.5 * CAP_HEIGHT_EM * size + grow;
    [
        c - along * hw - up * hh,
        c + along * hw - up * hh,
        c + along * hw + up * hh,
        c - along * hw + up * hh,
    ]
}

/// True when two convex quadrilaterals overlap (separating axis test).
pub fn boxes_overlap(p: &[DVec2; 4], q: &[DVec2; 4]) -> bool {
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

fn segments_cross(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let o = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let (d1, d2) = (o(a, b, c), o(a, b, d));
    let (d3, d4) = (o(c, d, a), o(c, d, b));
    d1 * d2 <= 0.0 && d3 * d4 <= 0.0 && (d1 != 0.0 || d2 != 0.0)
}

/// True when the quadrilateral lies inside the simple polygon (corners inside, no edge of the
/// polygon crossing it).
pub fn quad_inside(q: &[DVec2; 4], poly: &[DVec2]) -> bool {
    if poly.len() < 3 || !q.iter().all(|&c| point_in_ring(c, poly)) {
        return false;
    }
    let n = poly.len();
    (0..n).all(|i| {
        let (p0, p1) = (poly[i], poly[(i + 1) % n]);
        (0..4).all(|k| !segments_cross(p0, p1, q[k], q[(k + 1) % 4]))
    })
}

/// Labels already placed, per piece, with their size (for the one-character-height gap).
struct Taken {
    boxes: Vec<(usize, [DVec2; 4], f64)>,
}

impl Taken {
    fn clear(
        &self,
        piece: usize,
        c: DVec2,
        along: DVec2,
        up: DVec2,
        text: &str,
        size: f64,
    ) -> bool {
        let me = glyph_box(c, along, up, text, size, 0.0);
        self.boxes.iter().all(|(p, other, s)| {
            *p != piece || box_distance(&me, other) >= CAP_HEIGHT_EM * size.max(*s)
        })
    }
}

/// The Euclidean distance between two convex quadrilaterals (0 when they overlap).
pub fn box_distance(p: &[DVec2; 4], q: &[DVec2; 4]) -> f64 {
    if boxes_overlap(p, q) {
        return 0.0;
    }
    let mut d = f64::INFINITY;
    for i in 0..4 {
        let (a, b) = (p[i], p[(i + 1) % 4]);
        let (c, e) = (q[i], q[(i + 1) % 4]);
        for k in 0..4 {
            d = d.min(point_segment_distance(q[k], a, b));
            d = d.min(point_segment_distance(p[k], c, e));
        }
    }
    d
}

/// A label standing on edge `a -> b` at `at`, on the face side (`inward` true) or the tab side.
fn on_edge(a: DVec2, b: DVec2, at: DVec2, inward: bool, size: f64) -> (DVec2, DVec2, DVec2) {
    let along = (b - a).normalize_or_zero();
    let left = along.perp();
    let up = if inward { left } else { -left };
    let centre = at + up * (LABEL_GAP_EM + 0.5 * CAP_HEIGHT_EM) * size;
    (centre, along, up)
}

/// The point at fraction `t` of a side's length, and the index of its edge.
fn point_at(edges: &[LabelEdge], run_mm: f64, t: f64) -> (usize, DVec2) {
    let target = t * run_mm;
    let mut acc = 0.0;
    for (k, e) in edges.iter().enumerate() {
        let len = e.a.distance(e.b);
        if acc + len >= target || k + 1 == edges.len() {
            let u = if len > 0.0 {
                ((target - acc) / len).clamp(0.0, 1.0)
            } else {
                0.5
            };
            return (k, e.a.lerp(e.b, u));
        }
        acc += len;
    }
    (0, DVec2::ZERO)
}

/// Chooses position and size of every label (see the module docs). `max_mm` is the largest
/// font size (at least [`MIN_LABEL_MM`]); `reserved` are boxes (piece, corners) numbers keep
/// clear of, such as part labels.
pub fn place_labels(
    net: &Net,
    labels: Vec<SeamLabel>,
    max_mm: f64,
    mode: LabelMode,
    reserved: &[(usize, [DVec2; 4])],
) -> Placement {
    let mut out = Placement::default();
    if mode == LabelMode::None {
        return out;
    }
    let max_mm = max_mm.max(MIN_LABEL_MM);
    let mut taken = Taken {
        boxes: reserved
            .iter()
            .map(|(p, b)| (*p, *b, MIN_LABEL_MM))
            .collect(),
    };
    let mut sizes = vec![max_mm];
    while *sizes.last().expect("one size") > MIN_LABEL_MM {
        let s = (sizes.last().expect("one size") * LABEL_SHRINK).max(MIN_LABEL_MM);
        sizes.push(s);
    }
    for l in labels {
        let fits = |c: DVec2, al: DVec2, up: DVec2, size: f64, poly: &[DVec2], taken: &Taken| {
            let grown = glyph_box(c, al, up, &l.text, size, FOLD_CLEAR_EM * size);
            quad_inside(&grown, poly) && taken.clear(l.piece, c, al, up, &l.text, size)
        };
        // 1 and 2: on an edge of the side, in its face or its tab.
        let tab_first = mode == LabelMode::Tabs;
        let mut choice: Option<Spot> = None;
        'edge: for on_tab in [tab_first, !tab_first] {
            for &size in &sizes {
                for t in LABEL_POSITIONS {
                    let (k, at) = point_at(&l.edges, l.run_mm, t);
                    let e = &l.edges[k];
                    let poly: &[DVec2] = if on_tab {
                        match &e.tab {
                            Some(p) => p,
                            None => continue,
                        }
                    } else {
                        &e.face
                    };
                    let (c, al, up) = on_edge(e.a, e.b, at, !on_tab, size);
                    if fits(c, al, up, size, poly, &taken) {
                        choice = Some((c, al, up, size, None));
                        break 'edge;
                    }
                }
            }
        }
        // 3: in a face of the piece near the seam, with a leader line.
        if choice.is_none() {
            let (k, anchor) = point_at(&l.edges, l.run_mm, 0.5);
            let e = &l.edges[k];
            let al0 = (e.b - e.a).normalize_or_zero();
            let mut faces: Vec<(f64, &[DVec2])> = net
                .pieces
                .get(l.piece)
                .map(|p| {
                    p.faces
                        .iter()
                        .map(|f| (centroid(&f.polygon).distance(anchor), f.polygon.as_slice()))
                        .collect()
                })
                .unwrap_or_default();
            faces.sort_by(|x, y| x.0.total_cmp(&y.0));
            'leader: for (_, poly) in faces.iter().take(LEADER_FACES) {
                let c0 = centroid(poly);
                let n = poly.len();
                let longest = (0..n)
                    .map(|i| poly[(i + 1) % n] - poly[i])
                    .max_by(|x, y| x.length_squared().total_cmp(&y.length_squared()))
                    .unwrap_or(DVec2::X)
                    .normalize_or_zero();
                for &size in sizes.iter().rev() {
                    for al in [al0, longest] {
                        for w in [0.0, 0.25, 0.5] {
                            let c = c0.lerp(anchor, w);
                            let up = al.perp();
                            if fits(c, al, up, size, poly, &taken) {
                                let bx = glyph_box(c, al, up, &l.text, size, 0.0);
                                let start = nearest_on_box(&bx, anchor);
                                choice = Some((c, al, up, size, Some([start, anchor])));
                                out.leaders += 1;
                                break 'leader;
                            }
                        }
                    }
                }
            }
        }
        let (centre, along, up, size, leader) = choice.unwrap_or_else(|| {
            out.crowded += 1;
            let (k, at) = point_at(&l.edges, l.run_mm, 0.5);
            let e = &l.edges[k];
            let (c, al, up) = on_edge(e.a, e.b, at, true, MIN_LABEL_MM);
            (c, al, up, MIN_LABEL_MM, None)
        });
        taken.boxes.push((
            l.piece,
            glyph_box(centre, along, up, &l.text, size, 0.0),
            size,
        ));
        out.labels.push(PlacedLabel {
            piece: l.piece,
            seam: l.seam,
            side: l.side,
            text: l.text,
            centre,
            along,
            up,
            size_mm: size,
            leader,
        });
    }
    out
}

/// The point of a box's outline nearest to `p` (on the box's edges).
fn nearest_on_box(b: &[DVec2; 4], p: DVec2) -> DVec2 {
    (0..4)
        .map(|i| {
            let (u, v) = (b[i], b[(i + 1) % 4]);
            let d = v - u;
            let t = ((p - u).dot(d) / d.length_squared()).clamp(0.0, 1.0);
            u + d * t
        })
        .min_by(|x, y| x.distance(p).total_cmp(&y.distance(p)))
        .unwrap_or(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::net::{Cut, NetFace, Piece};

    fn cut(edge: usize, face: usize, a: DVec2, b: DVec2) -> Cut {
        Cut {
            edge,
            piece: 0,
            face,
            a,
            b,
            label: 0,
        }
    }

    #[test]
    fn labels_in_a_thin_face_do_not_collide() {
        // Two thin triangles (apex up) side by side, glued along their long sides: numbers on
        // both long sides of the left one.
        let t0 = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(12.0, 0.0),
            DVec2::new(6.0, 40.0),
        ];
        let t1 = vec![
            DVec2::new(30.0, 0.0),
            DVec2::new(42.0, 0.0),
            DVec2::new(36.0, 40.0),
        ];
        let mut net = Net::empty(2);
        net.pieces.push(Piece {
            id: 0,
            faces: vec![
                NetFace {
                    face: 0,
                    polygon: t0.clone(),
                },
                NetFace {
                    face: 1,
                    polygon: t1.clone(),
                },
            ],
            tabs: vec![],
        });
        net.cuts = vec![
            cut(0, 0, t0[1], t0[2]),
            cut(1, 0, t0[2], t0[0]),
            cut(1, 1, t1[1], t1[2]),
            cut(0, 1, t1[2], t1[0]),
        ];
        net.number_seams();
        let p = place_labels(&net, seam_labels(&net), 3.0, LabelMode::Faces, &[]);
        assert_eq!(p.labels.len(), 4);
        assert_eq!((p.crowded, p.leaders), (0, 0));
        for (i, a) in p.labels.iter().enumerate() {
            let poly = if a.centre.x < 20.0 { &t0 } else { &t1 };
            assert!(quad_inside(&a.glyph_box(), poly), "{a:?}");
            for b in &p.labels[i + 1..] {
                let gap = CAP_HEIGHT_EM * a.size_mm.max(b.size_mm);
                assert!(
                    box_distance(&a.glyph_box(), &b.glyph_box()) >= gap,
                    "{a:?} {b:?}"
                );
            }
        }
        assert!(p.labels.iter().all(|q| q.size_mm >= MIN_LABEL_MM));
        assert_eq!(LabelMode::parse("tabs"), Some(LabelMode::Tabs));
        assert!(
            place_labels(&net, seam_labels(&net), 3.0, LabelMode::None, &[])
                .labels
                .is_empty()
        );
    }
}
