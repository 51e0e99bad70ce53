//! Splitting a net whose pieces do not fit a sheet: a post-pass on any [`Net`], no mesh
//! needed.
//!
//! The folds of a piece form a tree over its faces, so cutting one fold splits the piece into
//! exactly two. [`split_to_fit`] repeats, while some piece does not fit: among the folds of
//! that piece it cuts the one whose two halves fit best (both halves fit, then one, then the
//! smaller larger half by area; long folds first among equals, since the new seam needs a tab).
//! The cut fold becomes a cut edge (both sides, same mesh edge id, a new edge-match label) with
//! a glue tab on one side, and the pieces are laid out again ([`super::arrange`]).
//!
//! **The new tab.** Before the cut, the partner face lies flat against the fold in the plane,
//! exactly where a tab on the other side would be glued: a tab on face `f` is carried onto
//! face `g` without moving. So the tab ([`super::tabs::tab_polygon`], the nominal width of the
//! net's other tabs, shrunk and kept clear of crowded ends as [`super::tabs`] does) is accepted
//! only when it lies inside `g`, its free corners at least [`TAB_MARGIN_MM`] inside; it then
//! overlaps nothing of its own piece, because the net had no overlaps and `g` leaves the piece.
//! Of the two sides the larger tab wins (face `faces[0]` on ties).

use super::geom2::signed_area2;
use super::tabs::{BASES, MIN_TAB_MM, SHRINK, tab_polygon};
use crate::net::{Cut, Net, Piece, Tab};
use glam::DVec2;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::single::SingleFloatOverlay;
use std::collections::VecDeque;

/// Clear distance (mm) from the free corners of a new tab to the edges of the face it is
/// glued under, so that a slightly misplaced tab stays hidden.
pub const TAB_MARGIN_MM: f64 = 0.5;
/// Tab width used when the net has no tabs to copy it from (mm).
pub const FALLBACK_TAB_MM: f64 = super::DEFAULT_TAB_MM;
/// Most cuts made for one net (each makes one more piece).
pub const MAX_SPLITS: usize = 64;
/// Relative area a tab may lose to clipping and still count as inside (rounding of i_overlay).
const INSIDE_REL: f64 = 1e-6;

/// One fold that was cut.
#[derive(Debug, Clone, PartialEq)]
pub struct SplitSeam {
    /// The mesh edge id of the fold (now a cut edge).
    pub edge: usize,
    /// The edge-match label given to the new seam.
    pub label: usize,
    /// Length of the seam (mm).
    pub length_mm: f64,
    /// Width of its tab (mm); `None` when no tab fitted on either side.
    pub tab_mm: Option<f64>,
}

/// What [`split_to_fit`] did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SplitReport {
    /// Pieces before.
    pub pieces_before: usize,
    /// The folds cut, in order.
    pub seams: Vec<SplitSeam>,
    /// Pieces that still do not fit (single faces, or [`MAX_SPLITS`] reached).
    pub unfit: Vec<usize>,
}

/// Faces (indices into the piece's face list) reachable from `start` over the piece's folds,
/// except fold `skip` (an index into `net.folds`).
fn component(net: &Net, pid: usize, start: usize, skip: usize) -> Vec<bool> {
    let piece = &net.pieces[pid];
    let index = |face: usize| piece.faces.iter().position(|f| f.face == face);
    let mut seen = vec![false; piece.faces.len()];
    seen[start] = true;
    let mut queue = VecDeque::from([start]);
    while let Some(i) = queue.pop_front() {
        let face = piece.faces[i].face;
        for (k, f) in net.folds.iter().enumerate() {
            if k == skip || f.piece != pid || !f.faces.contains(&face) {
                continue;
            }
            let other = if f.faces[0] == face {
                f.faces[1]
            } else {
                f.faces[0]
            };
            if let Some(j) = index(other).filter(|&j| !seen[j]) {
                seen[j] = true;
                queue.push_back(j);
            }
        }
    }
    seen
}

/// Even-odd point-in-polygon test.
fn inside_ring(p: DVec2, ring: &[DVec2]) -> bool {
    let n = ring.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

/// Distance from a point to a closed polygon's boundary.
fn ring_distance(p: DVec2, ring: &[DVec2]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            let d = b - a;
            let t = ((p - a).dot(d) / d.length_squared().max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
            p.distance(a + t * d)
        })
        .fold(f64::INFINITY, f64::min)
}

fn area(poly: &[DVec2]) -> f64 {
    0.5 * signed_area2(poly).abs()
}

/// The widest tab on edge `a -> b` of a face (counter-clockwise, tab on the right) that lies
/// inside `partner` with its free corners [`TAB_MARGIN_MM`] inside; with its width.
fn tab_inside(a: DVec2, b: DVec2, width: f64, partner: &[DVec2]) -> Option<(Vec<DVec2>, f64)> {
    let ring: Vec<[f64; 2]> = partner.iter().map(|p| [p.x, p.y]).collect();
    for factor in SHRINK {
        for (s0, s1) in BASES {
            let (p, q) = (a.lerp(b, s0), a.lerp(b, s1));
            let Some(tab) = tab_polygon(p, q, width * factor) else {
                continue;
            };
            let free_ok = tab
                .iter()
                .filter(|t| t.distance(p) > 1e-9 && t.distance(q) > 1e-9)
                .all(|&t| inside_ring(t, partner) && ring_distance(t, partner) >= TAB_MARGIN_MM);
            if !free_ok {
                continue;
            }
            let t: Vec<[f64; 2]> = tab.iter().map(|p| [p.x, p.y]).collect();
            let inside: f64 = t
                .overlay(&ring, OverlayRule::Intersect, FillRule::NonZero)
                .iter()
                .flat_map(|shape| shape.iter())
                .map(|c| {
                    let pts: Vec<DVec2> = c.iter().map(|p| DVec2::new(p[0], p[1])).collect();
                    0.5 * signed_area2(&pts)
                })
                .sum::<f64>()
                .abs();
            let full = area(&tab);
            if (full - inside).abs() <= INSIDE_REL * full.max(1.0) {
                let w = (width * factor).min(0.5 * a.distance(b) * (s1 - s0));
                return Some((tab, w));
            }
        }
    }
    None
}

/// The nominal tab width of a net: the largest distance of a tab corner from its edge.
fn nominal_tab_mm(net: &Net) -> f64 {
    let mut w: f64 = 0.0;
    for t in net.pieces.iter().flat_map(|p| p.tabs.iter()) {
        let (a, b) = (t.polygon[0], t.polygon[1]);
        let d = (b - a).normalize_or_zero();
        for &p in &t.polygon {
            w = w.max((p - a).perp_dot(d).abs());
        }
    }
    if w > 0.0 { w } else { FALLBACK_TAB_MM }
}

/// Cuts fold `k` of the net: its piece splits in two (the half without `faces[0]` becomes a
/// new last piece), both sides become cuts labelled `label`, and a tab goes on one side.
fn cut_fold(net: &mut Net, k: usize, label: usize, tab_mm: f64) -> SplitSeam {
    let fold = net.folds[k].clone();
    let pid = fold.piece;
    let start = net.pieces[pid]
        .faces
        .iter()
        .position(|f| f.face == fold.faces[0])
        .expect("a fold's faces are in its piece");
    let keep = component(net, pid, start, k);
    let poly = |net: &Net, face: usize| {
        net.pieces[pid]
            .faces
            .iter()
            .find(|f| f.face == face)
            .map(|f| f.polygon.clone())
            .expect("face in piece")
    };
    let (pf, pg) = (poly(net, fold.faces[0]), poly(net, fold.faces[1]));
    // Tab candidates: on faces[0] along a -> b (its loop order), glued under faces[1]; or on
    // faces[1] along b -> a, glued under faces[0].
    let on_f = tab_inside(fold.a, fold.b, tab_mm, &pg);
    let on_g = tab_inside(fold.b, fold.a, tab_mm, &pf);
    let tab = match (on_f, on_g) {
        (Some(f), Some(g)) if area(&g.0) > area(&f.0) => Some((fold.faces[1], g)),
        (Some(f), _) => Some((fold.faces[0], f)),
        (None, Some(g)) => Some((fold.faces[1], g)),
        (None, None) => None,
    };
    let new_id = net.pieces.len();
    let old = std::mem::replace(
        &mut net.pieces[pid],
        Piece {
            id: pid,
            faces: Vec::new(),
            tabs: Vec::new(),
        },
    );
    let mut moved = Piece {
        id: new_id,
        faces: Vec::new(),
        tabs: Vec::new(),
    };
    let mut in_moved = std::collections::BTreeSet::new();
    for (i, f) in old.faces.into_iter().enumerate() {
        if keep[i] {
            net.pieces[pid].faces.push(f);
        } else {
            in_moved.insert(f.face);
            moved.faces.push(f);
        }
    }
    for t in old.tabs {
        if in_moved.contains(&t.face) {
            moved.tabs.push(t);
        } else {
            net.pieces[pid].tabs.push(t);
        }
    }
    net.folds.remove(k);
    for f in net.folds.iter_mut().filter(|f| f.piece == pid) {
        if in_moved.contains(&f.faces[0]) {
            f.piece = new_id;
        }
    }
    for c in net.cuts.iter_mut().filter(|c| c.piece == pid) {
        if in_moved.contains(&c.face) {
            c.piece = new_id;
        }
    }
    let side = |face: usize, a: DVec2, b: DVec2| Cut {
        edge: fold.edge,
        piece: if in_moved.contains(&face) {
            new_id
        } else {
            pid
        },
        face,
        a,
        b,
        label,
    };
    net.cuts.push(side(fold.faces[0], fold.a, fold.b));
    net.cuts.push(side(fold.faces[1], fold.b, fold.a));
    let mut tab_w = None;
    if let Some((face, (polygon, w))) = tab {
        let t = Tab {
            edge: fold.edge,
            face,
            polygon,
        };
        if in_moved.contains(&face) {
            moved.tabs.push(t);
        } else {
            net.pieces[pid].tabs.push(t);
        }
        tab_w = Some(w);
    }
    net.pieces.push(moved);
    SplitSeam {
        edge: fold.edge,
        label,
        length_mm: fold.a.distance(fold.b),
        tab_mm: tab_w,
    }
}

/// Area of the faces of piece `pid` marked in `mask` (true) or not (false).
fn half_area(net: &Net, pid: usize, mask: &[bool], which: bool) -> f64 {
    net.pieces[pid]
        .faces
        .iter()
        .zip(mask)
        .filter(|(_, m)| **m == which)
        .map(|(f, _)| area(&f.polygon))
        .sum()
}

/// The faces and tabs of piece `pid` on one side of a mask, as a stand-alone piece.
fn half_piece(net: &Net, pid: usize, mask: &[bool], which: bool) -> Piece {
    let p = &net.pieces[pid];
    let faces: Vec<_> = p
        .faces
        .iter()
        .zip(mask)
        .filter(|(_, m)| **m == which)
        .map(|(f, _)| f.clone())
        .collect();
    let tabs = p
        .tabs
        .iter()
        .filter(|t| faces.iter().any(|f| f.face == t.face))
        .cloned()
        .collect();
    Piece { id: 0, faces, tabs }
}

/// Splits pieces of `net` along folds until `fits` accepts every piece (see the module docs).
/// `fits` is asked about stand-alone pieces in net coordinates (any rotation is the caller's).
/// The net is laid out again only when something was cut.
pub fn split_to_fit(net: &mut Net, fits: &dyn Fn(&Piece) -> bool) -> SplitReport {
    let mut report = SplitReport {
        pieces_before: net.pieces.len(),
        ..SplitReport::default()
    };
    let tab_mm = nominal_tab_mm(net);
    let mut label = net.cuts.iter().map(|c| c.label).max().unwrap_or(0);
    let mut pid = 0;
    while pid < net.pieces.len() {
        if fits(&net.pieces[pid]) || report.seams.len() >= MAX_SPLITS {
            if !fits(&net.pieces[pid]) {
                report.unfit.push(pid);
            }
            pid += 1;
            continue;
        }
        // Rank the folds of this piece: (halves that fit, larger half's area, fold length).
        let start_face = 0;
        let mut best: Option<(usize, (usize, f64, f64))> = None;
        for (k, f) in net.folds.iter().enumerate().filter(|(_, f)| f.piece == pid) {
            let len = f.a.distance(f.b);
            if len < 2.0 * MIN_TAB_MM {
                continue;
            }
            let mask = component(net, pid, start_face, k);
            let fit = [true, false]
                .iter()
                .filter(|&&w| fits(&half_piece(net, pid, &mask, w)))
                .count();
            let larger = half_area(net, pid, &mask, true).max(half_area(net, pid, &mask, false));
            let better = |(bk, (bf, ba, bl)): (usize, (usize, f64, f64))| {
                let _ = bk;
                fit > bf
                    || (fit == bf && larger < ba - 1e-6)
                    || (fit == bf && (larger - ba).abs() <= 1e-6 && len > bl + 1e-9)
            };
            if best.is_none_or(better) {
                best = Some((k, (fit, larger, len)));
            }
        }
        let Some((k, _)) = best else {
            report.unfit.push(pid);
            pid += 1;
            continue;
        };
        label += 1;
        report.seams.push(cut_fold(net, k, label, tab_mm));
        // Look at this piece again (its smaller self may still not fit); the new piece is last.
    }
    if !report.seams.is_empty() {
        super::arrange(net, None);
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::net::validate;
    use crate::unfold::{UnfoldOptions, unfold};
    use crate::{Tile, TileParams};

    fn width(piece: &Piece) -> f64 {
        let pts: Vec<DVec2> = piece
            .faces
            .iter()
            .flat_map(|f| f.polygon.iter().copied())
            .chain(piece.tabs.iter().flat_map(|t| t.polygon.iter().copied()))
            .collect();
        let (lo, hi) = super::super::geom2::bbox(pts);
        (hi - lo).max_element()
    }

    #[test]
    fn splitting_the_default_net_keeps_it_valid_with_a_tab_on_every_new_seam() {
        let tile = Tile::new(&TileParams::default()).unwrap();
        let mut net = unfold(&tile.scaled(), &UnfoldOptions::default())
            .unwrap()
            .net;
        let faces = net.pieces.iter().map(|p| p.faces.len()).sum::<usize>();
        let before = net.clone();
        let limit = 150.0;
        let r = split_to_fit(&mut net, &|p| width(p) <= limit);
        assert!(!r.seams.is_empty() && r.unfit.is_empty(), "{r:?}");
        validate(&net).unwrap();
        assert!(net.pieces.iter().all(|p| width(p) <= limit));
        assert_eq!(
            net.pieces.iter().map(|p| p.faces.len()).sum::<usize>(),
            faces
        );
        assert_eq!(net.folds.len() + r.seams.len(), before.folds.len());
        for s in &r.seams {
            let sides: Vec<&Cut> = net.cuts.iter().filter(|c| c.edge == s.edge).collect();
            assert_eq!(sides.len(), 2);
            assert!(sides.iter().all(|c| c.label == s.label));
            assert_ne!(sides[0].piece, sides[1].piece);
            let tabs: Vec<&Tab> = net
                .pieces
                .iter()
                .flat_map(|p| p.tabs.iter())
                .filter(|t| t.edge == s.edge)
                .collect();
            assert_eq!(tabs.len(), 1, "seam {s:?}");
            assert!(s.tab_mm.unwrap() >= MIN_TAB_MM);
        }
        // Nothing to do when everything fits.
        let mut same = before.clone();
        let r = split_to_fit(&mut same, &|_| true);
        assert!(r.seams.is_empty());
        assert_eq!(same, before);
    }
}
