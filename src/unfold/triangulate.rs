//! Which triangulation the unfolder's overlap tests use for a flattened face. The triangulator
//! itself is the shared one of [`crate::mesh::planar`]; this module only picks its entry:
//!
//! - a small face (up to [`SMALL_FACE`] corners) is ear clipped in its 3D plane
//!   ([`triangulate_face`]), the triangles every earlier net was built on;
//! - a larger face is triangulated in its flattened coordinates ([`triangulate_polygon`]):
//!   split balanced when convex, so that the overlap grid does not see fan slivers the size of
//!   the face, and ear clipped otherwise.

use crate::mesh::planar::{triangulate_face, triangulate_polygon};
use glam::{DVec2, DVec3};

pub use crate::mesh::planar::{balanced_convex, ear_clip, is_convex};

/// Faces with at most this many corners are ear clipped in their 3D plane.
pub const SMALL_FACE: usize = 64;

/// Triangles (indices into the loop) tiling the counter-clockwise polygon `poly`, the
/// flattened copy of the face whose 3D points are `points` (used for small faces only).
pub fn face_triangles(points: &[DVec3], poly: &[DVec2]) -> Vec<[usize; 3]> {
    if poly.len() <= SMALL_FACE {
        triangulate_face(points)
    } else {
        triangulate_polygon(poly)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_faces_use_the_3d_plane_and_large_ones_the_flat_copy() {
        // A square in the plane x = 1 (normal +x) and its flat copy.
        let sq3 = [
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(1.0, 0.0, 1.0),
        ];
        let flat = crate::unfold::geom2::flatten(&sq3);
        assert_eq!(face_triangles(&sq3, &flat), triangulate_face(&sq3));
        let n = 4 * SMALL_FACE;
        let circle: Vec<DVec2> = (0..n)
            .map(|i| DVec2::from_angle(std::f64::consts::TAU * i as f64 / n as f64))
            .collect();
        assert_eq!(face_triangles(&[], &circle), balanced_convex(n));
    }
}
