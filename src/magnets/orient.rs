//! Which way round each tile carries its pockets.
//!
//! A bare tile may have a symmetry the layout used freely: the cylinder places some tiles by a
//! half-turn about the cell's radial axis (the cell and its tiles are symmetric under it),
//! which swaps the tile's +y and -y faces without flipping its thickness axis. Once the tile
//! has pockets the two ways round differ, and the pair rule of fabrication.md needs the one in
//! which, along every thread, the forward face's role times the orientation of the thickness
//! axis is +1 (the backward face's -1), as on a planar slab. [`carriers`] picks, per tile, its
//! placement or the placement after that half-turn (only when the half-turn maps the type's
//! mesh onto itself, within [`SYMMETRY_TOL_MM`]), so the pockets' world positions are those of
//! a tile the builder can actually put there; the enumeration then proves the result.

use super::contact::Contact;
use crate::mesh::Mesh;
use crate::weave::{LayoutKind, Weave};
use glam::{DMat3, DMat4, DVec3};

/// A vertex maps onto a vertex when this close (mm): the type recognition's tolerance.
pub const SYMMETRY_TOL_MM: f64 = 1e-6;

/// The half-turn about the type frame's z axis.
pub fn half_turn_z() -> DMat4 {
    DMat4::from_mat3(DMat3::from_diagonal(DVec3::new(-1.0, -1.0, 1.0)))
}

/// Whether the rigid motion maps every vertex of the mesh onto a vertex.
pub fn is_symmetry(mesh: &Mesh, s: DMat4) -> bool {
    mesh.positions.iter().all(|p| {
        let q = s.transform_point3(*p);
        mesh.positions
            .iter()
            .any(|v| (*v - q).length() <= SYMMETRY_TOL_MM)
    })
}

/// The transform each tile carries its pockets by.
pub fn carriers(w: &Weave, contacts: &[Contact]) -> Vec<DMat4> {
    let sym: Vec<bool> = w
        .types
        .iter()
        .map(|t| is_symmetry(&t.mesh, half_turn_z()))
        .collect();
    let mut decided = vec![false; w.tiles.len()];
    let mut eff: Vec<DMat4> = w.tiles.iter().map(|t| t.transform).collect();
    for c in contacts {
        for (tile, n, want) in [(c.a, c.frame.n, 1), (c.b, -c.frame.n, -1)] {
            if decided[tile] {
                continue;
            }
            decided[tile] = true;
            let t = &w.tiles[tile];
            if !sym[t.type_index] {
                continue;
            }
            let r = DMat3::from_mat4(t.transform);
            let up = match w.spec.layout {
                LayoutKind::Cylinder => {
                    let c = t.transform.w_axis.truncate();
                    DVec3::new(0.0, c.y, c.z).normalize()
                }
                _ => DVec3::Z,
            };
            let zeta = if (r * DVec3::Z).dot(up) >= 0.0 { 1 } else { -1 };
            if super::site::role_of(r.transpose() * n) * zeta != want {
                eff[tile] = t.transform * half_turn_z();
            }
        }
    }
    eff
}
