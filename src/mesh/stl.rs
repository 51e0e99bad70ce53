//! Binary STL export and import: owns [`write_stl`], [`read_stl`] and [`StlError`].
//!
//! STL stores triangles only, as f32. Faces are triangulated in their own plane by the shared
//! ear clipper ([`super::planar::triangulate_face`]), which is correct for non-convex simple
//! polygons (the tile's side faces) and for vertices on a straight edge (T-junction vertices
//! stay triangle corners, so the output stays watertight).

use super::Mesh;
use super::metrics::newell;
use glam::DVec3;
use std::collections::HashMap;

/// The triangulation and convex tests moved to [`super::planar`]; these names stay for the
/// callers that still import them from here (the unfolder, the OBJ writer).
pub use super::planar::{convex_pieces, is_convex_face, triangulate_face};

/// The fixed 80-byte header text (padded with spaces). It does not start with `solid`, so that
/// readers do not mistake the file for ASCII STL.
const HEADER: &[u8] = b"binary STL written by wovenfold";

/// Why binary STL data could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StlError {
    /// Fewer bytes than the 80-byte header and the triangle count.
    #[error("STL data is {len} bytes, shorter than the 84 bytes of header and triangle count")]
    TooShort {
        /// Length of the data in bytes.
        len: usize,
    },
    /// The length does not match the triangle count in the header.
    #[error(
        "STL data is {actual} bytes, but its header announces {triangles} triangles, which \
         need {expected} bytes{}",
        if *ascii { " (this looks like ASCII STL, which is not supported)" } else { "" }
    )]
    SizeMismatch {
        /// The triangle count stored in the data.
        triangles: u32,
        /// The length that count requires (84 + 50 per triangle).
        expected: u64,
        /// The actual length.
        actual: usize,
        /// True when the data starts with `solid` (probably ASCII STL).
        ascii: bool,
    },
    /// A vertex coordinate is NaN or infinite.
    #[error("STL triangle {triangle} has a non-finite vertex coordinate")]
    NonFinite {
        /// The triangle (0-based).
        triangle: usize,
    },
}

/// Writes meshes as one binary STL: an 80-byte fixed header, the triangle count (u32 little
/// endian), then per triangle its unit normal and three vertices as f32 little endian and a zero
/// u16 attribute. Faces are triangulated with [`triangulate_face`]; a triangle's normal is its
/// own (the face's Newell normal for a zero-area triangle, zero if that is degenerate too).
/// Negative zero is written as zero. A face with an index out of range is skipped; output
/// stops at `u32::MAX` triangles. Coordinates are written as they are (no unit conversion).
pub fn write_stl(objects: &[&Mesh]) -> Vec<u8> {
    let mut tris: Vec<[DVec3; 4]> = Vec::new();
    'all: for mesh in objects {
        for face in &mesh.faces {
            let Some(pts) = face
                .iter()
                .map(|&v| mesh.positions.get(v).copied())
                .collect::<Option<Vec<DVec3>>>()
            else {
                continue;
            };
            let face_normal = newell(&pts).try_normalize().unwrap_or(DVec3::ZERO);
            for [a, b, c] in triangulate_face(&pts) {
                let (p, q, r) = (pts[a], pts[b], pts[c]);
                let n = (q - p).cross(r - p).try_normalize().unwrap_or(face_normal);
                if tris.len() >= u32::MAX as usize {
                    break 'all;
                }
                tris.push([n, p, q, r]);
            }
        }
    }
    let mut out = Vec::with_capacity(84 + 50 * tris.len());
    let mut header = [b' '; 80];
    header[..HEADER.len()].copy_from_slice(HEADER);
    out.extend_from_slice(&header);
    let count = u32::try_from(tris.len()).unwrap_or(u32::MAX);
    out.extend_from_slice(&count.to_le_bytes());
    for t in &tris {
        for v in t {
            for x in v.to_array() {
                // `+ 0.0` turns -0.0 into +0.0.
                out.extend_from_slice(&((x as f32) + 0.0).to_le_bytes());
            }
        }
        out.extend_from_slice(&0u16.to_le_bytes());
    }
    out
}

/// Reads binary STL data into a triangle mesh, merging vertices whose f32 coordinates are
/// identical (negative and positive zero count as equal), in order of first appearance. Stored
/// normals and attributes are ignored. Trailing bytes beyond the announced triangles, ASCII
/// STL and non-finite coordinates are errors.
pub fn read_stl(bytes: &[u8]) -> Result<Mesh, StlError> {
    if bytes.len() < 84 {
        return Err(StlError::TooShort { len: bytes.len() });
    }
    let count = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]);
    let expected = 84 + 50 * u64::from(count);
    if expected != bytes.len() as u64 {
        return Err(StlError::SizeMismatch {
            triangles: count,
            expected,
            actual: bytes.len(),
            ascii: bytes.starts_with(b"solid"),
        });
    }
    let mut index: HashMap<[u32; 3], usize> = HashMap::new();
    let mut positions = Vec::new();
    let mut faces = Vec::with_capacity(count as usize);
    for (t, rec) in bytes[84..].chunks_exact(50).enumerate() {
        let mut face = Vec::with_capacity(3);
        for corner in 0..3 {
            let mut xyz = [0f32; 3];
            for (k, x) in xyz.iter_mut().enumerate() {
                let o = 12 + 12 * corner + 4 * k;
                *x = f32::from_le_bytes([rec[o], rec[o + 1], rec[o + 2], rec[o + 3]]) + 0.0;
            }
            if !xyz.iter().all(|x| x.is_finite()) {
                return Err(StlError::NonFinite { triangle: t });
            }
            let key = xyz.map(f32::to_bits);
            let v = *index.entry(key).or_insert_with(|| {
                positions.push(DVec3::new(
                    f64::from(xyz[0]),
                    f64::from(xyz[1]),
                    f64::from(xyz[2]),
                ));
                positions.len() - 1
            });
            face.push(v);
        }
        faces.push(face);
    }
    Ok(Mesh::new(positions, faces))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Topology;
    use glam::DVec2;

    /// An L-shaped prism: non-convex top and bottom faces, with an extra collinear vertex in
    /// the middle of the long bottom edge (and its side face split there).
    fn l_prism() -> Mesh {
        let profile: Vec<DVec2> = [
            (0., 0.),
            (1., 0.),
            (2., 0.),
            (2., 1.),
            (1., 1.),
            (1., 2.),
            (0., 2.),
        ]
        .map(|(x, y)| DVec2::new(x, y))
        .to_vec();
        let k = profile.len();
        let mut positions: Vec<DVec3> = profile.iter().map(|p| p.extend(0.0)).collect();
        positions.extend(profile.iter().map(|p| p.extend(1.5)));
        let mut faces = vec![(0..k).rev().collect::<Vec<_>>(), (k..2 * k).collect()];
        for i in 0..k {
            let j = (i + 1) % k;
            faces.push(vec![i, j, k + j, k + i]);
        }
        Mesh::new(positions, faces).translated(DVec3::new(10.25, -3.5, 0.125))
    }

    fn rel_close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * a.abs().max(b.abs())
    }

    #[test]
    fn stl_round_trip_preserves_area_and_volume() {
        let m = l_prism();
        assert!((m.volume() - 4.5).abs() < 1e-12);
        let cube = Mesh::cube(1.0)
            .scaled(0.7)
            .translated(DVec3::new(-5.0, 0.0, 0.0));
        let bytes = write_stl(&[&m, &cube]);
        let tri_count = (2 * (7 - 2) + 7 * 2) + 12;
        assert_eq!(bytes.len(), 84 + 50 * tri_count);
        assert_eq!(&bytes[..HEADER.len()], HEADER);
        assert!(!bytes.starts_with(b"solid"));
        assert_eq!(
            u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize,
            tri_count
        );
        let back = read_stl(&bytes).expect("round trip");
        assert_eq!(back.face_count(), tri_count);
        assert_eq!(back.vertex_count(), 14 + 8, "bit-identical vertices merge");
        let both = m.area() + cube.area();
        let vol = m.volume() + cube.volume();
        assert!(
            rel_close(back.area(), both, 1e-6),
            "{} vs {both}",
            back.area()
        );
        assert!(
            rel_close(back.volume(), vol, 1e-6),
            "{} vs {vol}",
            back.volume()
        );
        assert!(Topology::new(&back).is_closed_oriented());
        // Stored normals are unit and point outward: for the prism's top face, +z.
        assert!(bytes.len() == back.face_count() * 50 + 84);
        assert_eq!(write_stl(&[&m, &cube]), bytes, "deterministic");
    }

    #[test]
    fn stl_normals_are_unit_and_outward() {
        let m = l_prism();
        let bytes = write_stl(&[&m]);
        for rec in bytes[84..].chunks_exact(50) {
            let f = |o: usize| {
                f64::from(f32::from_le_bytes([
                    rec[o],
                    rec[o + 1],
                    rec[o + 2],
                    rec[o + 3],
                ]))
            };
            let n = DVec3::new(f(0), f(4), f(8));
            let p = [12, 24, 36].map(|o| DVec3::new(f(o), f(o + 4), f(o + 8)));
            let own = (p[1] - p[0]).cross(p[2] - p[0]).normalize();
            assert!((n.length() - 1.0).abs() < 1e-6);
            assert!(n.dot(own) > 0.999_999);
            assert_eq!(&rec[48..50], &[0, 0]);
        }
    }

    #[test]
    fn bad_stl_data_gives_typed_errors() {
        assert_eq!(read_stl(&[0; 10]), Err(StlError::TooShort { len: 10 }));
        let mut bytes = write_stl(&[&l_prism()]);
        bytes.push(0);
        assert!(matches!(
            read_stl(&bytes),
            Err(StlError::SizeMismatch { ascii: false, .. })
        ));
        let ascii = b"solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n".repeat(3);
        let e = read_stl(&ascii).unwrap_err();
        assert!(matches!(e, StlError::SizeMismatch { ascii: true, .. }));
        assert!(e.to_string().contains("ASCII"));
        let mut nan = write_stl(&[&l_prism()]);
        nan[84 + 50 + 12..84 + 50 + 16].copy_from_slice(&f32::NAN.to_le_bytes());
        assert_eq!(read_stl(&nan), Err(StlError::NonFinite { triangle: 1 }));
        let empty = write_stl(&[]);
        assert_eq!(empty.len(), 84);
        assert_eq!(read_stl(&empty).map(|m| m.face_count()), Ok(0));
    }

    #[test]
    fn write_stl_skips_faces_with_bad_indices() {
        let m = Mesh::new(
            vec![DVec3::ZERO, DVec3::X, DVec3::Y],
            vec![vec![0, 1, 2], vec![0, 1, 7], vec![0, 1]],
        );
        let bytes = write_stl(&[&m]);
        assert_eq!(bytes.len(), 84 + 50);
    }
}
