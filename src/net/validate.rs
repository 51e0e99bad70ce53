//! Validation of a net read from JSON, before anything is drawn from it: [`validate`].
//!
//! Checked, with the field named JSON-path style (`pieces[0].faces[3].polygon[2]: ...`):
//!
//! - schema name, version and units (only `"mm"`: nets are written in mm; a net in other
//!   units is refused rather than drawn at the wrong scale);
//! - references: piece ids are their index; every face index is below `mesh_faces` and placed
//!   once; tabs, folds and cuts refer to pieces and faces that exist, every tab sits on a cut
//!   side of its own piece, an edge is cut on at most two sides;
//! - coordinates: finite and within [`MAX_NET_COORD_MM`]; fold and cut endpoints lie on the
//!   outline of their faces (so within the piece's extent: a fold moved to (1e6, 1e6) is
//!   refused);
//! - polygons: at least 3 points, no repeated consecutive point, positive (counter-clockwise)
//!   area, and simple: no two edges cross or touch except neighbours at their shared corner,
//!   decided with exact orientation predicates (`robust`);
//! - seams (when present): numbered 1, 2, ... with their printed text, both sides on existing
//!   cut sides of the seam's edges, every side labelled with the seam's number, no side twice.

use super::Net;
use glam::DVec2;
use std::collections::HashMap;

/// Largest coordinate magnitude (mm) in a net: a kilometre, far beyond any sheet or bed.
pub const MAX_NET_COORD_MM: f64 = 1.0e6;
/// How far (relative to the piece's size, at least 1e-6 mm) a fold or cut endpoint may lie
/// from its face's outline: the unfolder writes them bit for bit on it; this only absorbs the
/// rounding of a file edited or written by another tool.
pub const ON_OUTLINE_REL: f64 = 1e-6;
/// Largest fold angle (degrees): folded flat onto itself.
pub const MAX_FOLD_ANGLE_DEG: f64 = 180.0;

/// Why a net cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NetError {
    /// The text is not JSON of the net's shape (serde's message has the line and column).
    #[error("invalid net JSON: {0}")]
    Json(String),
    /// A field has a bad value.
    #[error("{field}: {message}")]
    Invalid {
        /// The field, JSON-path style (`folds[3].a`).
        field: String,
        /// What is wrong, with the value and what is allowed.
        message: String,
    },
}

fn bad(field: impl Into<String>, message: impl Into<String>) -> NetError {
    NetError::Invalid {
        field: field.into(),
        message: message.into(),
    }
}

/// A point as shown in messages.
fn show(p: DVec2) -> String {
    let n = |v: f64| {
        if v.is_finite() && v.abs() < 1e7 {
            format!("{}", (v * 1e4).round() / 1e4)
        } else {
            format!("{v:e}")
        }
    };
    format!("({}, {})", n(p.x), n(p.y))
}

/// Checks everything listed in the module documentation.
pub fn validate(net: &Net) -> Result<(), NetError> {
    if net.schema != "wovenfold-net" {
        return Err(bad(
            "schema",
            format!(
                "{:?} is not a wovenfold net: expected \"wovenfold-net\"",
                net.schema
            ),
        ));
    }
    if net.version != super::NET_SCHEMA_VERSION {
        return Err(bad(
            "version",
            format!(
                "{} is not supported: expected {}",
                net.version,
                super::NET_SCHEMA_VERSION
            ),
        ));
    }
    if net.units != "mm" {
        return Err(bad(
            "units",
            format!(
                "{:?} is not supported: allowed \"mm\" (nets are written in mm; scale the mesh \
                 with `unfold --size` instead)",
                net.units
            ),
        ));
    }
    if net.pieces.is_empty() {
        return Err(bad("pieces", "the net has no pieces"));
    }
    // Where each mesh face is placed: (piece, index in the piece).
    let mut placed: HashMap<usize, (usize, usize)> = HashMap::new();
    let mut extents = Vec::with_capacity(net.pieces.len());
    for (pi, piece) in net.pieces.iter().enumerate() {
        let at = format!("pieces[{pi}]");
        if piece.id != pi {
            return Err(bad(
                format!("{at}.id"),
                format!("{} should be {pi}: pieces are numbered in order", piece.id),
            ));
        }
        if piece.faces.is_empty() {
            return Err(bad(format!("{at}.faces"), "the piece has no faces"));
        }
        for (fi, f) in piece.faces.iter().enumerate() {
            let at = format!("{at}.faces[{fi}]");
            if f.face >= net.mesh_faces {
                return Err(bad(
                    format!("{at}.face"),
                    format!(
                        "{} does not exist: the mesh has {} faces (mesh_faces)",
                        f.face, net.mesh_faces
                    ),
                ));
            }
            if let Some((p, k)) = placed.insert(f.face, (pi, fi)) {
                return Err(bad(
                    format!("{at}.face"),
                    format!(
                        "face {} is placed twice (also at pieces[{p}].faces[{k}])",
                        f.face
                    ),
                ));
            }
            polygon(&format!("{at}.polygon"), &f.polygon)?;
        }
        for (ti, t) in piece.tabs.iter().enumerate() {
            polygon(&format!("{at}.tabs[{ti}].polygon"), &t.polygon)?;
        }
        extents.push(Extent::of(piece));
    }
    let face_in = |field: String, face: usize, piece: usize| -> Result<(), NetError> {
        match placed.get(&face) {
            Some(&(p, _)) if p == piece => Ok(()),
            Some(&(p, _)) => Err(bad(
                field,
                format!("face {face} is in piece {p}, not in piece {piece}"),
            )),
            None => Err(bad(field, format!("face {face} is not placed in the net"))),
        }
    };
    let piece_ok = |field: String, piece: usize| -> Result<(), NetError> {
        if piece < net.pieces.len() {
            Ok(())
        } else {
            Err(bad(
                field,
                format!(
                    "piece {piece} does not exist: the net has {} pieces",
                    net.pieces.len()
                ),
            ))
        }
    };
    let polygon_of = |face: usize| {
        let (p, k) = placed[&face];
        &net.pieces[p].faces[k].polygon
    };
    // Every face corner, so that endpoints on corners need no scan of the outline (a net of
    // one face with 300,000 corners has 300,000 cut sides).
    let corners: std::collections::HashSet<(usize, u64, u64)> = net
        .pieces
        .iter()
        .flat_map(|p| p.faces.iter())
        .flat_map(|f| {
            f.polygon
                .iter()
                .map(|q| (f.face, q.x.to_bits(), q.y.to_bits()))
        })
        .collect();
    // An endpoint: finite, in the piece's extent, on the outline of each given face.
    let endpoint = |field: String, q: DVec2, piece: usize, faces: &[usize]| {
        point(&field, q)?;
        let ext = &extents[piece];
        if !ext.contains(q) {
            return Err(bad(
                field,
                format!(
                    "{} lies outside piece {piece} (x {:.3}..{:.3}, y {:.3}..{:.3} mm)",
                    show(q),
                    ext.lo.x,
                    ext.hi.x,
                    ext.lo.y,
                    ext.hi.y
                ),
            ));
        }
        for &f in faces {
            // Endpoints are normally corners of the face, written bit for bit: found in O(1).
            if corners.contains(&(f, q.x.to_bits(), q.y.to_bits())) {
                continue;
            }
            let d = outline_distance(q, polygon_of(f));
            if d > ext.tol {
                return Err(bad(
                    field,
                    format!(
                        "{} is not on the outline of face {f} ({d:.3e} mm from it)",
                        show(q)
                    ),
                ));
            }
        }
        Ok(())
    };
    for (k, f) in net.folds.iter().enumerate() {
        let at = format!("folds[{k}]");
        piece_ok(format!("{at}.piece"), f.piece)?;
        for (s, &face) in f.faces.iter().enumerate() {
            face_in(format!("{at}.faces[{s}]"), face, f.piece)?;
        }
        if f.faces[0] == f.faces[1] {
            return Err(bad(
                format!("{at}.faces"),
                format!("a fold joins two faces, not face {} to itself", f.faces[0]),
            ));
        }
        endpoint(format!("{at}.a"), f.a, f.piece, &f.faces)?;
        endpoint(format!("{at}.b"), f.b, f.piece, &f.faces)?;
        if f.a == f.b {
            return Err(bad(at, "a and b coincide: a fold has a length"));
        }
        if !(f.angle_deg.is_finite() && (0.0..=MAX_FOLD_ANGLE_DEG).contains(&f.angle_deg)) {
            return Err(bad(
                format!("{at}.angle_deg"),
                format!(
                    "{} is out of range: allowed 0..={MAX_FOLD_ANGLE_DEG}",
                    f.angle_deg
                ),
            ));
        }
    }
    // One side per face around an edge: two on a manifold edge, more on a non-manifold one.
    let mut cut_sides: HashMap<(usize, usize), usize> = HashMap::new();
    for (k, c) in net.cuts.iter().enumerate() {
        let at = format!("cuts[{k}]");
        piece_ok(format!("{at}.piece"), c.piece)?;
        face_in(format!("{at}.face"), c.face, c.piece)?;
        endpoint(format!("{at}.a"), c.a, c.piece, &[c.face])?;
        endpoint(format!("{at}.b"), c.b, c.piece, &[c.face])?;
        if let Some(first) = cut_sides.insert((c.edge, c.face), k) {
            return Err(bad(
                format!("{at}.edge"),
                format!(
                    "edge {} of face {} is cut twice (also cuts[{first}]): one side per face",
                    c.edge, c.face
                ),
            ));
        }
    }
    let cut_keys: std::collections::HashSet<(usize, usize, usize)> =
        net.cuts.iter().map(|c| (c.edge, c.face, c.piece)).collect();
    for (pi, piece) in net.pieces.iter().enumerate() {
        for (ti, t) in piece.tabs.iter().enumerate() {
            let at = format!("pieces[{pi}].tabs[{ti}]");
            face_in(format!("{at}.face"), t.face, pi)?;
            let on_cut = cut_keys.contains(&(t.edge, t.face, pi));
            if !on_cut {
                return Err(bad(
                    format!("{at}.edge"),
                    format!(
                        "edge {} of face {} is not a cut side of piece {pi}: a tab sits on one",
                        t.edge, t.face
                    ),
                ));
            }
        }
    }
    seams(net)
}

/// The seams, when present: numbered 1, 2, ... in order with their printed text; both sides
/// refer to existing cut sides of the same edges (side 1 in reverse order), every cut side of
/// a seam carries the seam's number as `label`, and no cut side is in two seams.
fn seams(net: &Net) -> Result<(), NetError> {
    let mut used = vec![false; net.cuts.len()];
    for (k, s) in net.seams.iter().enumerate() {
        let at = format!("seams[{k}]");
        if s.number != k + 1 {
            return Err(bad(
                format!("{at}.number"),
                format!(
                    "{} is out of order: seams are numbered 1, 2, ... (expected {})",
                    s.number,
                    k + 1
                ),
            ));
        }
        if s.text != super::match_text(s.number) {
            return Err(bad(
                format!("{at}.text"),
                format!(
                    "{:?} is not the printed form of {}: expected {:?}",
                    s.text,
                    s.number,
                    super::match_text(s.number)
                ),
            ));
        }
        let m = s.edges.len();
        if m == 0 || s.sides[0].len() != m || s.sides[1].len() != m {
            return Err(bad(
                format!("{at}.sides"),
                format!(
                    "a seam has its {m} edge(s) on both sides ({} and {} given)",
                    s.sides[0].len(),
                    s.sides[1].len()
                ),
            ));
        }
        for side in 0..2 {
            for (j, &ci) in s.sides[side].iter().enumerate() {
                let f = format!("{at}.sides[{side}][{j}]");
                let Some(c) = net.cuts.get(ci) else {
                    return Err(bad(
                        f,
                        format!(
                            "cut {ci} does not exist: the net has {} cuts",
                            net.cuts.len()
                        ),
                    ));
                };
                let edge = if side == 0 {
                    s.edges[j]
                } else {
                    s.edges[m - 1 - j]
                };
                if c.edge != edge {
                    return Err(bad(
                        f,
                        format!(
                            "cut {ci} is on edge {}, not on the seam's edge {edge}",
                            c.edge
                        ),
                    ));
                }
                if c.label != s.number {
                    return Err(bad(
                        f,
                        format!(
                            "cut {ci} has label {}, not the seam's number {}",
                            c.label, s.number
                        ),
                    ));
                }
                if std::mem::replace(&mut used[ci], true) {
                    return Err(bad(
                        f,
                        format!("cut {ci} is in two seams (or twice in one)"),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// A piece's bounding box and its outline tolerance.
struct Extent {
    lo: DVec2,
    hi: DVec2,
    tol: f64,
}

impl Extent {
    fn of(piece: &super::Piece) -> Self {
        let pts = piece
            .faces
            .iter()
            .flat_map(|f| f.polygon.iter())
            .chain(piece.tabs.iter().flat_map(|t| t.polygon.iter()));
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for p in pts {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        let size = (hi - lo).max_element().max(1.0);
        Self {
            lo,
            hi,
            tol: ON_OUTLINE_REL * size,
        }
    }

    fn contains(&self, p: DVec2) -> bool {
        p.cmpge(self.lo - self.tol).all() && p.cmple(self.hi + self.tol).all()
    }
}

/// Distance from `q` to the closed outline of `poly`.
fn outline_distance(q: DVec2, poly: &[DVec2]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let d = b - a;
            let t = if d.length_squared() > 0.0 {
                ((q - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            q.distance(a + t * d)
        })
        .fold(f64::INFINITY, f64::min)
}

fn point(field: &str, q: DVec2) -> Result<(), NetError> {
    if !q.is_finite() || q.abs().max_element() > MAX_NET_COORD_MM {
        return Err(bad(
            field,
            format!(
                "{} is out of range: allowed coordinates within +-{MAX_NET_COORD_MM:e} mm",
                show(q)
            ),
        ));
    }
    Ok(())
}

/// Checks one polygon: size, coordinates, orientation and simplicity.
fn polygon(field: &str, poly: &[DVec2]) -> Result<(), NetError> {
    let n = poly.len();
    if n < 3 {
        return Err(bad(field, format!("{n} points: a polygon has at least 3")));
    }
    for (i, &q) in poly.iter().enumerate() {
        point(&format!("{field}[{i}]"), q)?;
        if q == poly[(i + 1) % n] {
            return Err(bad(
                format!("{field}[{i}]"),
                format!("{} repeats the next point", show(q)),
            ));
        }
    }
    let area2: f64 = (0..n).map(|i| poly[i].perp_dot(poly[(i + 1) % n])).sum();
    if area2.is_nan() || area2 <= 0.0 {
        return Err(bad(
            field,
            format!(
                "signed area {:.3e} mm^2: polygons are counter-clockwise with a positive area",
                0.5 * area2
            ),
        ));
    }
    if let Some((i, j)) = first_crossing(poly) {
        return Err(bad(
            field,
            format!(
                "edges {i} and {j} cross or touch (near {}): the polygon is not simple",
                show(poly[i])
            ),
        ));
    }
    Ok(())
}

fn orient(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    robust::orient2d(
        robust::Coord { x: a.x, y: a.y },
        robust::Coord { x: b.x, y: b.y },
        robust::Coord { x: c.x, y: c.y },
    )
}

/// `r`, collinear with `p`-`q`, lies on that segment.
fn within(p: DVec2, q: DVec2, r: DVec2) -> bool {
    r.cmpge(p.min(q)).all() && r.cmple(p.max(q)).all()
}

/// Exact test: segments `a`-`b` and `c`-`d` share at least one point.
fn segments_meet(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return true;
    }
    (d1 == 0.0 && within(c, d, a))
        || (d2 == 0.0 && within(c, d, b))
        || (d3 == 0.0 && within(a, b, c))
        || (d4 == 0.0 && within(a, b, d))
}

/// The first pair of edges (i < j) that violates simplicity, if any. Edges are swept in order
/// of their left end, and only pairs whose x-ranges overlap are tested (near-linear on the
/// polygons nets have; exact in every case).
fn first_crossing(poly: &[DVec2]) -> Option<(usize, usize)> {
    let n = poly.len();
    let seg = |i: usize| (poly[i], poly[(i + 1) % n]);
    let mut order: Vec<usize> = (0..n).collect();
    let xmin = |i: usize| seg(i).0.x.min(seg(i).1.x);
    order.sort_by(|&i, &j| xmin(i).total_cmp(&xmin(j)));
    for (k, &i) in order.iter().enumerate() {
        let (a, b) = seg(i);
        let xmax = a.x.max(b.x);
        let (ylo, yhi) = (a.y.min(b.y), a.y.max(b.y));
        for &j in &order[k + 1..] {
            if xmin(j) > xmax {
                break;
            }
            let (c, d) = seg(j);
            if c.y.max(d.y) < ylo || c.y.min(d.y) > yhi {
                continue;
            }
            let bad_pair = if (i + 1) % n == j {
                // Neighbours i -> j share b == c: bad only if j runs back along i.
                orient(a, b, d) == 0.0 && (d - b).dot(a - b) > 0.0
            } else if (j + 1) % n == i {
                orient(c, d, b) == 0.0 && (b - d).dot(c - d) > 0.0
            } else {
                segments_meet(a, b, c, d)
            };
            if bad_pair {
                return Some((i.min(j), i.max(j)));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests;
