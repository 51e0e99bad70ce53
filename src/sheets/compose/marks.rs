//! Pocket marks on the nets: where each magnet goes (a circle of the magnet's diameter) and
//! which pole faces out of the tile (N or S), in net coordinates.
//!
//! A pocket (type frame, see `magnets::Pocket`) lies on a face of the unfolded mesh; the net
//! face is a congruent, unreflected copy of that face seen from outside (net.rs), so the
//! pocket's centre maps into the net by the face's rigid map. The marks are data for a drawing
//! layer; drawing them on the sheets is not wired into `compose` yet.

use crate::magnets::Pocket;
use crate::mesh::Mesh;
use crate::net::Net;
use glam::{DVec2, DVec3};

/// A pocket centre lies on a face when it is this close to its plane (mm).
pub const ON_FACE_MM: f64 = 1e-6;

/// One pocket mark.
#[derive(Debug, Clone, PartialEq)]
pub struct PocketMark {
    /// The net piece.
    pub piece: usize,
    /// The mesh face it is on.
    pub face: usize,
    /// Centre in net coordinates (mm).
    pub centre: DVec2,
    /// Circle radius (mm).
    pub radius: f64,
    /// "N" or "S": the pole that faces out of the tile.
    pub pole: &'static str,
}

fn inside(poly: &[DVec2], p: DVec2) -> bool {
    let mut c = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            c = !c;
        }
    }
    c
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
                if !inside(&poly, c) {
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
