//! Pocket marks on the nets: where each magnet goes (a circle of the magnet's diameter) and
//! which pole faces out of the tile (N or S), in net coordinates, and how they are drawn.
//!
//! A pocket (type frame, see `magnets::Pocket`) lies on a face of the unfolded mesh; the net
//! face is a congruent, unreflected copy of that face seen from outside (net.rs), so the
//! pocket's centre maps into the net by the face's rigid map.
//!
//! **Which side of the sheet.** The sheets show the net as seen from the outside of the tile
//! (net coordinates are y up, `Placed::to_sheet` flips y onto the y-down sheet: no mirror),
//! so the etched or printed face of a sheet is the OUTSIDE of the tile. A magnet is glued
//! against the inside of its face, so its mark belongs on the back of the sheet. Marks are
//! drawn on their own layer ([`Operation::PocketMark`]) at their true place on the front
//! sheet; `sheets::kit` moves that layer to a mirrored back sheet (laser: a registered
//! second job; print: the reverse page of a double-sided print). The letter is the pole that
//! faces OUT of the tile: the pole that touches the marked (inside) face of the sheet.
//!
//! **Holes.** Materials thicker than [`HOLES_ABOVE_MM`] get the pockets cut through on the
//! inner-cut layer (before the outer cut) instead of a circle: the beam path is a circle of
//! radius `diameter / 2 - kerf / 2` ([`hole_radius`]), so that the hole the beam leaves has
//! the magnet's nominal diameter (fabrication.md: "hole of the nominal diameter after kerf
//! compensation is a snug fit"). The pole letter then stands beside the hole, towards the
//! other pocket of the pair, still on the back.
//!
//! Circles are lyon paths flattened with [`MARK_TOLERANCE_MM`], their vertices put back on
//! the exact circle in f64 (lyon works in f32).

use crate::magnets::Pocket;
use crate::mesh::Mesh;
use crate::net::Net;
use crate::sheets::drawing::{Anchor, Drawing, LineStyle, Operation, PathItem, TextItem};
use crate::sheets::kerf::{point_in_ring, point_ring_distance};
use crate::sheets::nest::Placed;
use glam::{DVec2, DVec3};
use lyon::math::point;
use lyon::path::iterator::PathIterator;
use lyon::path::{Path, PathEvent, Winding};

use super::{CAP_HEIGHT_EM, TEXT_ADVANCE_EM};

/// A pocket centre lies on a face when it is this close to its plane (mm).
pub const ON_FACE_MM: f64 = 1e-6;
/// Largest distance between a mark's or hole's true circle and its polygon (mm): a tenth of
/// the usual fit allowance of a glued-in magnet (0.1 mm, fabrication.md).
pub const MARK_TOLERANCE_MM: f64 = 0.01;
/// Materials thicker than this (mm) get the pockets cut as holes instead of marked.
pub const HOLES_ABOVE_MM: f64 = 1.0;
/// Clearance (mm) every mark keeps from the outline of its face: fold lines, cuts and edge
/// numbers (which keep a character height from the marks' boxes) never touch a mark.
pub const MARK_CLEAR_MM: f64 = 0.5;
/// Gap between a hole and its pole letter (mm).
pub const LETTER_GAP_MM: f64 = 1.0;
/// Largest pole letter (mm font size).
pub const MAX_LETTER_MM: f64 = 6.0;
/// Smallest pole letter (mm font size).
pub const MIN_LETTER_MM: f64 = 1.5;

/// One pocket mark.
#[derive(Debug, Clone, PartialEq)]
pub struct PocketMark {
    /// The net piece.
    pub piece: usize,
    /// The mesh face it is on.
    pub face: usize,
    /// Centre in net coordinates (mm).
    pub centre: DVec2,
    /// Circle radius (mm): the magnet's.
    pub radius: f64,
    /// "N" or "S": the pole that faces out of the tile.
    pub pole: &'static str,
}

/// A mark laid out on its piece: what composition draws.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkLayout {
    /// The mark.
    pub mark: PocketMark,
    /// True when the pocket is cut as a hole (thick material), false for a drawn circle.
    pub hole: bool,
    /// Centre of the pole letter (net coordinates).
    pub letter_centre: DVec2,
    /// Font size of the letter (mm).
    pub letter_mm: f64,
}

impl MarkLayout {
    /// Half the letter's glyph box (half its advance, half its cap height; mm).
    pub fn letter_half(&self) -> DVec2 {
        DVec2::new(
            0.5 * TEXT_ADVANCE_EM * self.letter_mm,
            0.5 * CAP_HEIGHT_EM * self.letter_mm,
        )
    }

    /// Centres and radii of discs covering everything the mark draws: the circle and the
    /// letter (its glyph box's circumscribed disc, whatever the part's rotation).
    pub fn discs(&self) -> [(DVec2, f64); 2] {
        [
            (self.mark.centre, self.mark.radius),
            (self.letter_centre, self.letter_half().length()),
        ]
    }

    /// Square boxes (net coordinates) around the discs: edge-match numbers keep clear of them.
    pub fn bounds(&self) -> Vec<[DVec2; 4]> {
        self.discs()
            .iter()
            .map(|&(c, r)| {
                let r = r + MARK_CLEAR_MM;
                [
                    c + DVec2::new(-r, -r),
                    c + DVec2::new(r, -r),
                    c + DVec2::new(r, r),
                    c + DVec2::new(-r, r),
                ]
            })
            .collect()
    }
}

/// True when the disc lies inside the polygon, `clear` mm from its outline.
pub fn disc_inside(poly: &[DVec2], c: DVec2, r: f64, clear: f64) -> bool {
    poly.len() >= 3 && point_in_ring(c, poly) && point_ring_distance(c, poly) >= r + clear
}

/// The marks of the pockets of one type on its net (`mesh` is the mesh the net's face indices
/// refer to). Pockets on no face of the net are left out (the count tells).
pub fn pocket_marks(net: &Net, mesh: &Mesh, pockets: &[Pocket], radius: f64) -> Vec<PocketMark> {
    let mut out = Vec::new();
    for pk in pockets {
        'found: for piece in &net.pieces {
            for nf in &piece.faces {
                let f = &mesh.faces[nf.face];
                let p: Vec<DVec3> = f.iter().map(|&v| mesh.positions[v]).collect();
                let Some(n) = mesh.face_normal(nf.face) else {
                    continue;
                };
                if n.dot(pk.normal) < 1.0 - 1e-9 || (pk.centre - p[0]).dot(n).abs() > ON_FACE_MM {
                    continue;
                }
                let e1 = (p[1] - p[0]).normalize();
                let e2 = n.cross(e1);
                let local = |x: DVec3| DVec2::new((x - p[0]).dot(e1), (x - p[0]).dot(e2));
                let poly: Vec<DVec2> = p.iter().map(|&x| local(x)).collect();
                let c = local(pk.centre);
                if !point_in_ring(c, &poly) {
                    continue;
                }
                let q = &nf.polygon;
                let f1 = (q[1] - q[0]).normalize();
                let f2 = f1.perp();
                out.push(PocketMark {
                    piece: piece.id,
                    face: nf.face,
                    centre: q[0] + f1 * c.x + f2 * c.y,
                    radius,
                    pole: if pk.north_out { "N" } else { "S" },
                });
                break 'found;
            }
        }
    }
    out
}

/// The face `face` of a net: (piece, polygon).
fn find_face(net: &Net, face: usize) -> Option<(usize, &[DVec2])> {
    net.pieces.iter().find_map(|p| {
        p.faces
            .iter()
            .find(|f| f.face == face)
            .map(|f| (p.id, f.polygon.as_slice()))
    })
}

/// Marks made on net `from` carried onto net `to` (the same faces, maybe split into other
/// pieces and moved, as when composition splits a piece to fit the sheet): each centre keeps
/// its place on its face. Marks whose face `to` lacks are dropped.
pub fn remap(marks: &[PocketMark], from: &Net, to: &Net) -> Vec<PocketMark> {
    let frame = |q: &[DVec2]| {
        let e1 = (q[1] - q[0]).normalize();
        (q[0], e1, e1.perp())
    };
    marks
        .iter()
        .filter_map(|m| {
            let (_, a) = find_face(from, m.face)?;
            let (piece, b) = find_face(to, m.face)?;
            let (o, e1, e2) = frame(a);
            let (p, f1, f2) = frame(b);
            let l = m.centre - o;
            Some(PocketMark {
                piece,
                centre: p + f1 * l.dot(e1) + f2 * l.dot(e2),
                ..m.clone()
            })
        })
        .collect()
}

/// Lays out the marks of a net: the letter inside the circle (drawn marks, as large as fits
/// up to [`MAX_LETTER_MM`]) or beside the hole towards the other pocket of its face (holes).
pub fn layout_marks(net: &Net, marks: &[PocketMark], holes: bool) -> Vec<MarkLayout> {
    marks
        .iter()
        .map(|m| {
            let r = m.radius;
            if !holes {
                // The glyph box's half-diagonal is 0.469 of the size: keep it a gap inside.
                let half = DVec2::new(0.5 * TEXT_ADVANCE_EM, 0.5 * CAP_HEIGHT_EM).length();
                let size = ((0.8 * r) / half).clamp(MIN_LETTER_MM, MAX_LETTER_MM);
                return MarkLayout {
                    mark: m.clone(),
                    hole: false,
                    letter_centre: m.centre,
                    letter_mm: size,
                };
            }
            let poly = find_face(net, m.face).map(|(_, p)| p).unwrap_or(&[]);
            let centroid = if poly.is_empty() {
                m.centre
            } else {
                poly.iter().copied().sum::<DVec2>() / poly.len() as f64
            };
            let partner = marks
                .iter()
                .find(|o| o.face == m.face && o.centre != m.centre)
                .map(|o| o.centre);
            let first = partner
                .or(Some(centroid))
                .and_then(|t| (t - m.centre).try_normalize())
                .unwrap_or(DVec2::X);
            // Towards the partner first, then the other three quarter directions.
            let dirs = [first, first.perp(), -first.perp(), -first];
            let mut size = MAX_LETTER_MM.min(r.max(MIN_LETTER_MM));
            loop {
                let half = DVec2::new(0.5 * TEXT_ADVANCE_EM, 0.5 * CAP_HEIGHT_EM).length() * size;
                for d in dirs {
                    let c = m.centre + d * (r + LETTER_GAP_MM + half);
                    if disc_inside(poly, c, half, MARK_CLEAR_MM) {
                        return MarkLayout {
                            mark: m.clone(),
                            hole: true,
                            letter_centre: c,
                            letter_mm: size,
                        };
                    }
                }
                if size <= MIN_LETTER_MM {
                    // No room: the letter goes towards the partner at the smallest size.
                    let c = m.centre + first * (r + LETTER_GAP_MM + half);
                    return MarkLayout {
                        mark: m.clone(),
                        hole: true,
                        letter_centre: c,
                        letter_mm: size,
                    };
                }
                size = (size * 0.85).max(MIN_LETTER_MM);
            }
        })
        .collect()
}

/// Radius of the beam path of a pocket hole: the hole shrinks by half the kerf, so the hole
/// the beam leaves has the magnet's radius.
pub fn hole_radius(radius: f64, kerf_mm: f64) -> f64 {
    radius - 0.5 * kerf_mm
}

/// A circle as a closed polygon: a lyon circle flattened with [`MARK_TOLERANCE_MM`], every
/// vertex at exactly `radius` from `centre` (chords lie at most the tolerance inside).
pub fn circle(centre: DVec2, radius: f64) -> Vec<DVec2> {
    if !(radius > 0.0 && radius.is_finite()) {
        return vec![centre];
    }
    // Built about the origin (f32 is exact to ~1e-7 of the radius there), then moved in f64.
    let mut b = Path::builder();
    b.add_circle(point(0.0, 0.0), radius as f32, Winding::Positive);
    let mut pts = Vec::new();
    for ev in b.build().iter().flattened(MARK_TOLERANCE_MM as f32) {
        match ev {
            PathEvent::Begin { at } | PathEvent::Line { to: at, .. } => {
                let v = DVec2::new(f64::from(at.x), f64::from(at.y));
                pts.push(centre + v.normalize_or_zero() * radius);
            }
            _ => {}
        }
    }
    if pts.len() > 1 && pts.first().map(|p| p.distance(pts[pts.len() - 1])) < Some(1e-9) {
        pts.pop();
    }
    pts
}

/// Draws the marks of one placed part onto `d`: the circle (or the hole, on the inner-cut
/// layer, compensated for `kerf_mm`) and the upright pole letter.
pub fn draw_marks<'a>(
    d: &mut Drawing,
    marks: impl Iterator<Item = &'a MarkLayout>,
    pl: &Placed,
    part: &str,
    kerf_mm: f64,
) {
    for m in marks {
        let c = pl.to_sheet(m.mark.centre);
        let (op, r) = if m.hole {
            (Operation::InnerCut, hole_radius(m.mark.radius, kerf_mm))
        } else {
            (Operation::PocketMark, m.mark.radius)
        };
        d.paths.push(PathItem {
            op,
            points: circle(c, r),
            closed: true,
            filled: false,
            style: LineStyle::Solid,
            part: Some(part.to_string()),
        });
        let lc = pl.to_sheet(m.letter_centre);
        d.texts.push(TextItem {
            op: Operation::PocketMark,
            // Baseline half a cap height below the centre (y down).
            pos: lc + DVec2::new(0.0, 0.5 * CAP_HEIGHT_EM * m.letter_mm),
            size_mm: m.letter_mm,
            rotate_deg: 0.0,
            anchor: Anchor::Middle,
            text: m.mark.pole.to_string(),
            part: Some(part.to_string()),
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circles_have_exact_vertices_and_chords_within_the_tolerance() {
        let c = DVec2::new(123.4, 56.7);
        for r in [0.5, 2.95, 3.0, 10.0] {
            let pts = circle(c, r);
            assert!(pts.len() >= 8, "{r}: {}", pts.len());
            for (k, p) in pts.iter().enumerate() {
                assert!((p.distance(c) - r).abs() < 1e-9);
                let q = pts[(k + 1) % pts.len()];
                let sag = r - (0.5 * (*p + q)).distance(c);
                assert!(
                    (0.0..=MARK_TOLERANCE_MM + 1e-6).contains(&sag),
                    "{r}: {sag}"
                );
            }
        }
    }

    #[test]
    fn hole_shrinks_by_half_the_kerf() {
        assert!((hole_radius(3.0, 0.15) - 2.925).abs() < 1e-12);
        assert_eq!(hole_radius(3.0, 0.0), 3.0);
    }

    #[test]
    fn discs_inside_polygons() {
        let sq = [
            DVec2::ZERO,
            DVec2::new(10.0, 0.0),
            DVec2::new(10.0, 10.0),
            DVec2::new(0.0, 10.0),
        ];
        assert!(disc_inside(&sq, DVec2::splat(5.0), 4.0, 0.5));
        assert!(!disc_inside(&sq, DVec2::splat(5.0), 4.6, 0.5));
        assert!(!disc_inside(&sq, DVec2::splat(12.0), 1.0, 0.0));
    }
}
