//! Binary STL export and import, and the polygon triangulation it needs: owns [`write_stl`],
//! [`read_stl`], [`StlError`] and [`triangulate_face`] (ear clipping, reusable by other
//! modules).
//!
//! STL stores triangles only, as f32. Faces are triangulated in their own plane by ear
//! clipping, which is correct for non-convex simple polygons (the tile's side faces) and for
//! vertices on a straight edge (T-junction vertices stay triangle corners, so the output stays
//! watertight). Sign decisions use the exact `robust::orient2d` predicate.

use super::Mesh;
use super::metrics::newell;
use glam::DVec3;
use robust::{Coord, orient2d};
use std::collections::HashMap;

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

/// Triangulates one polygon loop by ear clipping in its plane; returns triangles as indices
/// into `points`, each listed in the loop's cyclic order, so every triangle has the loop's
/// orientation (counter-clockwise seen from outside stays so).
///
/// The loop is projected onto the coordinate plane that drops the dominant axis of its Newell
/// normal, keeping orientation; non-planar loops (twisted quads) are triangulated in that
/// projection. An ear is a strictly convex corner whose triangle contains no other remaining
/// vertex, inside or on its boundary, tested with exact orientation predicates; so vertices on
/// a straight edge (collinear, T-junctions) are never the tip of a zero-area ear and stay
/// corners of real triangles. A simple polygon with `n` vertices gives `n - 2` triangles that
/// tile it exactly.
///
/// Degenerate input never panics and always terminates (every step removes one vertex):
/// fewer than 3 points gives no triangle; a loop with a zero or non-finite Newell normal gives
/// a fan from point 0; when no ear exists (a self-intersecting or self-touching loop, repeated
/// points) the most convex remaining corner is clipped anyway, so the result may contain
/// zero-area or overlapping triangles for such input.
pub fn triangulate_face(points: &[DVec3]) -> Vec<[usize; 3]> {
    let n = points.len();
    if n < 3 {
        return Vec::new();
    }
    if n == 3 {
        return vec![[0, 1, 2]];
    }
    let Some(p) = project(points) else {
        return (1..n - 1).map(|i| [0, i, i + 1]).collect();
    };
    let orient = |a: usize, b: usize, c: usize| orient2d(p[a], p[b], p[c]);

    let mut prev: Vec<usize> = (0..n).map(|i| (i + n - 1) % n).collect();
    let mut next: Vec<usize> = (0..n).map(|i| (i + 1) % n).collect();
    let mut remaining = n;
    let mut tris = Vec::with_capacity(n - 2);

    let is_ear = |prev: &[usize], next: &[usize], b: usize| -> bool {
        let (a, c) = (prev[b], next[b]);
        if orient(a, b, c) <= 0.0 {
            return false; // reflex, collinear, or NaN
        }
        let same = |i: usize, j: usize| p[i].x == p[j].x && p[i].y == p[j].y;
        let mut q = next[c];
        while q != a {
            // A vertex coinciding with a or c (a self-touching loop) does not block the ear.
            if !same(q, a)
                && !same(q, c)
                && orient(a, b, q) >= 0.0
                && orient(b, c, q) >= 0.0
                && orient(c, a, q) >= 0.0
            {
                return false;
            }
            q = next[q];
        }
        true
    };

    let mut cur = 0usize;
    let mut misses = 0usize;
    while remaining > 3 {
        let clip = if is_ear(&prev, &next, cur) {
            Some(cur)
        } else {
            misses += 1;
            if misses >= remaining {
                // No ear anywhere: clip the most convex corner (NaN counts as least convex).
                let mut best = cur;
                let mut best_o = f64::NEG_INFINITY;
                let mut q = cur;
                for _ in 0..remaining {
                    let o = orient(prev[q], q, next[q]);
                    if o > best_o {
                        best_o = o;
                        best = q;
                    }
                    q = next[q];
                }
                Some(best)
            } else {
                None
            }
        };
        match clip {
            Some(b) => {
                let (a, c) = (prev[b], next[b]);
                tris.push([a, b, c]);
                next[a] = c;
                prev[c] = a;
                remaining -= 1;
                misses = 0;
                cur = a;
            }
            None => cur = next[cur],
        }
    }
    tris.push([prev[cur], cur, next[cur]]);
    tris
}

/// True when the loop, projected like [`triangulate_face`] does, turns left or goes straight
/// at every corner (exact predicates): a fan from any corner then tiles it, as importers that
/// fan-triangulate polygons assume. Loops with fewer than 3 points or a zero normal are not
/// convex.
pub fn is_convex_face(points: &[DVec3]) -> bool {
    let n = points.len();
    let Some(p) = project(points).filter(|_| n >= 3) else {
        return false;
    };
    (0..n).all(|i| orient2d(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) >= 0.0)
}

/// Splits a planar loop into convex pieces (Hertel-Mehlhorn): the ear-clipping triangulation
/// of [`triangulate_face`], then every diagonal removed, in order, whose two sides merge into
/// a polygon that is still convex at both ends of the diagonal. Each piece lists corners of the
/// loop in its cyclic order; the pieces tile the loop (at most four times the fewest possible
/// convex pieces). A convex loop is returned whole; a loop without a normal gives its
/// triangles.
pub fn convex_pieces(points: &[DVec3]) -> Vec<Vec<usize>> {
    let n = points.len();
    if n < 3 {
        return Vec::new();
    }
    if is_convex_face(points) {
        return vec![(0..n).collect()];
    }
    let tris = triangulate_face(points);
    let Some(p) = project(points) else {
        return tris.iter().map(|t| t.to_vec()).collect();
    };
    let convex_at = |poly: &[usize], k: usize| {
        let m = poly.len();
        orient2d(p[poly[(k + m - 1) % m]], p[poly[k]], p[poly[(k + 1) % m]]) >= 0.0
    };
    let mut polys: Vec<Option<Vec<usize>>> = tris.iter().map(|t| Some(t.to_vec())).collect();
    let mut owner: Vec<usize> = (0..tris.len()).collect();
    let find = |owner: &mut Vec<usize>, mut i: usize| {
        while owner[i] != i {
            owner[i] = owner[owner[i]];
            i = owner[i];
        }
        i
    };
    // Diagonals: directed triangle edges whose reverse is another triangle's edge.
    let mut edge_tri: HashMap<(usize, usize), usize> = HashMap::new();
    for (t, tri) in tris.iter().enumerate() {
        for k in 0..3 {
            edge_tri.insert((tri[k], tri[(k + 1) % 3]), t);
        }
    }
    let mut diagonals: Vec<(usize, usize, usize, usize)> = Vec::new();
    for (t, tri) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            if let Some(&u) = edge_tri.get(&(b, a))
                && t < u
            {
                diagonals.push((t, u, a, b));
            }
        }
    }
    for (t, u, a, b) in diagonals {
        let (pt, pu) = (find(&mut owner, t), find(&mut owner, u));
        if pt == pu {
            continue;
        }
        let (Some(x), Some(y)) = (polys[pt].as_ref(), polys[pu].as_ref()) else {
            continue;
        };
        // x holds a -> b, y holds b -> a; merged: x from b round to a, then y strictly
        // between a and b.
        let (Some(ia), Some(jb)) = (
            (0..x.len()).find(|&i| x[i] == a && x[(i + 1) % x.len()] == b),
            (0..y.len()).find(|&j| y[j] == b && y[(j + 1) % y.len()] == a),
        ) else {
            continue;
        };
        let mut merged: Vec<usize> = (0..x.len()).map(|k| x[(ia + 1 + k) % x.len()]).collect();
        merged.extend((0..y.len() - 2).map(|k| y[(jb + 2 + k) % y.len()]));
        // merged starts at b and reaches a at index x.len() - 1.
        if convex_at(&merged, 0) && convex_at(&merged, x.len() - 1) {
            polys[pt] = Some(merged);
            polys[pu] = None;
            owner[pu] = pt;
        }
    }
    polys.into_iter().flatten().collect()
}

/// Projects a loop onto the coordinate plane that drops the dominant axis of its Newell
/// normal, with the two remaining axes ordered so that the loop keeps its orientation
/// (counter-clockwise about the normal becomes counter-clockwise in 2D). `None` when the
/// normal is zero or not finite.
fn project(points: &[DVec3]) -> Option<Vec<Coord<f64>>> {
    let n = newell(points);
    if !n.is_finite() || n == DVec3::ZERO {
        return None;
    }
    let a = n.abs();
    let k = if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    };
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let (i, j) = if n[k] > 0.0 { (i, j) } else { (j, i) };
    Some(points.iter().map(|q| Coord { x: q[i], y: q[j] }).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Topology;
    use crate::mesh::metrics::polygon_area;
    use glam::{DMat3, DVec2};
    use proptest::prelude::*;

    fn tri_area(points: &[DVec3], t: [usize; 3]) -> DVec3 {
        0.5 * (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]])
    }

    /// Checks that `tris` is a valid triangulation of the simple planar polygon `points`:
    /// n - 2 triangles, each with positive area along the polygon normal, areas summing to
    /// the polygon area, and every polygon edge used once in its direction while every other
    /// edge is used once in each direction (so the triangles tile the polygon).
    ///
    /// With `exact` (points exactly in a coordinate plane) every triangle must have a clearly
    /// positive area; otherwise rounding may make a collinear vertex slightly convex, which
    /// legitimately gives a sliver ear, so only a non-negative area (up to rounding) is asked.
    fn assert_valid_triangulation(points: &[DVec3], tris: &[[usize; 3]], exact: bool) {
        let n = points.len();
        assert_eq!(tris.len(), n - 2, "{tris:?}");
        let normal = newell(points).normalize();
        let area = polygon_area(points);
        let mut sum = 0.0;
        let mut directed: HashMap<(usize, usize), usize> = HashMap::new();
        for &t in tris {
            let a = tri_area(points, t);
            let min = if exact { 1e-12 * area } else { -1e-12 * area };
            assert!(a.dot(normal) > min, "triangle {t:?} has area {a}");
            sum += a.length();
            for k in 0..3 {
                *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            }
        }
        assert!(
            (sum - area).abs() <= 1e-12 * area.max(1.0),
            "{sum} vs {area}"
        );
        for (&(i, j), &count) in &directed {
            assert_eq!(count, 1, "edge {i}->{j} used {count} times");
            let boundary = j == (i + 1) % n;
            assert!(
                boundary || directed.contains_key(&(j, i)),
                "diagonal {i}->{j} has no twin"
            );
        }
        for i in 0..n {
            assert!(directed.contains_key(&(i, (i + 1) % n)), "edge {i} missing");
        }
    }

    fn lift(points: &[DVec2], m: DMat3, t: DVec3) -> Vec<DVec3> {
        points.iter().map(|p| m * p.extend(0.0) + t).collect()
    }

    fn l_shape() -> Vec<DVec2> {
        [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)]
            .map(|(x, y)| DVec2::new(x, y))
            .to_vec()
    }

    /// A comb: a base with a collinear vertex at every integer, and three teeth whose inner
    /// corners are collinear with each other and with the tooth tips.
    fn comb() -> Vec<DVec2> {
        let mut v: Vec<DVec2> = (0..=6).map(|x| DVec2::new(x as f64, 0.0)).collect();
        v.extend(
            [
                (6., 1.),
                (6., 3.),
                (5., 3.),
                (5., 1.),
                (4., 1.),
                (4., 2.),
                (4., 3.),
                (3., 3.),
                (3., 1.),
                (2., 1.),
                (2., 3.),
                (1., 3.),
                (1., 1.),
                (0.5, 1.),
                (0., 1.),
            ]
            .map(|(x, y)| DVec2::new(x, y)),
        );
        v
    }

    /// Rotations, with whether they map the xy plane exactly onto a coordinate plane.
    fn rotations() -> Vec<(DMat3, bool)> {
        let (x, y, z) = (DVec3::X, DVec3::Y, DVec3::Z);
        vec![
            (DMat3::IDENTITY, true),
            (DMat3::from_cols(x, -y, -z), true), // normal -z
            (DMat3::from_cols(y, z, x), true),   // normal +x
            (DMat3::from_cols(-z, x, -y), true), // normal -y
            (DMat3::from_cols(z, -y, x), true),  // normal -x
            (
                DMat3::from_euler(glam::EulerRot::XYZ, 0.3, -1.1, 2.0),
                false,
            ),
            (DMat3::from_rotation_x(std::f64::consts::FRAC_PI_2), false),
        ]
    }

    #[test]
    fn triangulates_l_shape_in_any_plane() {
        for (m, exact) in rotations() {
            assert!((m.determinant() - 1.0).abs() < 1e-12);
            let pts = lift(&l_shape(), m, DVec3::new(1.0, -2.0, 3.0));
            let tris = triangulate_face(&pts);
            assert_valid_triangulation(&pts, &tris, exact);
            let sum: f64 = tris.iter().map(|&t| tri_area(&pts, t).length()).sum();
            assert!((sum - 3.0).abs() < 1e-12);
        }
    }

    #[test]
    fn triangulates_comb_with_collinear_vertices() {
        let base = comb();
        for (m, exact) in rotations() {
            for start in 0..base.len() {
                let mut rot = base.clone();
                rot.rotate_left(start);
                let pts = lift(&rot, m, DVec3::new(0.5, 0.25, -4.0));
                let tris = triangulate_face(&pts);
                assert_valid_triangulation(&pts, &tris, exact);
                // Shoelace area of the comb: base 6 x 1 plus three 1 x 2 teeth.
                assert!((polygon_area(&pts) - 12.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn triangulates_rectangle_with_t_junction_vertices() {
        let mut pts: Vec<DVec3> = (0..=10)
            .map(|i| DVec3::new(i as f64 * 0.1, 0., 0.))
            .collect();
        pts.push(DVec3::new(1.0, 0.5, 0.0));
        pts.push(DVec3::new(0.0, 0.5, 0.0));
        let tris = triangulate_face(&pts);
        assert_valid_triangulation(&pts, &tris, true);
    }

    #[test]
    fn degenerate_loops_do_not_panic() {
        let p = DVec3::new;
        let cases: Vec<Vec<DVec3>> = vec![
            vec![],
            vec![p(0., 0., 0.)],
            vec![p(0., 0., 0.), p(1., 0., 0.)],
            vec![p(0., 0., 0.), p(1., 0., 0.), p(2., 0., 0.), p(3., 0., 0.)],
            vec![p(1., 1., 1.); 6],
            vec![
                p(0., 0., 0.),
                p(1., 0., 0.),
                p(f64::NAN, 0., 0.),
                p(0., 1., 0.),
            ],
            vec![
                p(0., 0., 0.),
                p(f64::INFINITY, 0., 0.),
                p(1., 1., 0.),
                p(0., 1., 0.),
            ],
            // A bow tie (self-intersecting).
            vec![p(0., 0., 0.), p(1., 1., 0.), p(1., 0., 0.), p(0., 1., 0.)],
            // Repeated consecutive points.
            vec![
                p(0., 0., 0.),
                p(1., 0., 0.),
                p(1., 0., 0.),
                p(1., 1., 0.),
                p(0., 1., 0.),
                p(0., 1., 0.),
            ],
        ];
        for pts in cases {
            let tris = triangulate_face(&pts);
            assert!(tris.len() <= pts.len().saturating_sub(2), "{pts:?}");
            assert!(tris.iter().flatten().all(|&i| i < pts.len()));
        }
        // Repeated points: the area is still covered exactly, without negative triangles.
        let sq = vec![
            p(0., 0., 0.),
            p(1., 0., 0.),
            p(1., 0., 0.),
            p(1., 1., 0.),
            p(0., 1., 0.),
            p(0., 1., 0.),
        ];
        let tris = triangulate_face(&sq);
        assert_eq!(tris.len(), 4);
        let sum: f64 = tris.iter().map(|&t| tri_area(&sq, t).z).sum();
        assert!((sum - 1.0).abs() < 1e-15);
        assert!(tris.iter().all(|&t| tri_area(&sq, t).z >= 0.0));
    }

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
        let cube = Mesh::new(
            vec![
                DVec3::new(0., 0., 0.),
                DVec3::new(1., 0., 0.),
                DVec3::new(1., 1., 0.),
                DVec3::new(0., 1., 0.),
                DVec3::new(0., 0., 1.),
                DVec3::new(1., 0., 1.),
                DVec3::new(1., 1., 1.),
                DVec3::new(0., 1., 1.),
            ],
            vec![
                vec![0, 3, 2, 1],
                vec![4, 5, 6, 7],
                vec![0, 1, 5, 4],
                vec![1, 2, 6, 5],
                vec![2, 3, 7, 6],
                vec![3, 0, 4, 7],
            ],
        )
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

    /// A polygon star-shaped about the origin (hence simple) from angles and radii; `None`
    /// unless every angular gap between consecutive vertices, the wrap-around one included, is
    /// below pi (otherwise an edge could cross the closing edge).
    fn star(mut angles: Vec<f64>, radii: Vec<f64>) -> Option<Vec<DVec2>> {
        angles.sort_by(f64::total_cmp);
        angles.dedup();
        let n = angles.len();
        let gaps_ok = n >= 3
            && (0..n).all(|i| {
                let gap = (angles[(i + 1) % n] - angles[i]).rem_euclid(std::f64::consts::TAU);
                gap < std::f64::consts::PI - 1e-3
            });
        gaps_ok.then(|| {
            angles
                .iter()
                .zip(radii.iter().cycle())
                .map(|(&a, &r)| DVec2::new(r * a.cos(), r * a.sin()))
                .collect()
        })
    }

    proptest! {
        #[test]
        fn star_polygons_are_tiled_exactly(
            angles in prop::collection::vec(0.0f64..std::f64::consts::TAU, 3..40),
            radii in prop::collection::vec(0.2f64..3.0, 1..40),
            rx in -3.0f64..3.0, ry in -3.0f64..3.0, rz in -3.0f64..3.0,
        ) {
            let outline = star(angles, radii);
            prop_assume!(outline.is_some());
            let outline = outline.unwrap_or_default();
            let m = DMat3::from_euler(glam::EulerRot::XYZ, rx, ry, rz);
            let pts = lift(&outline, m, DVec3::new(0.3, -0.2, 0.1));
            // Skip slivers too thin to judge with a relative area tolerance.
            prop_assume!(polygon_area(&pts) > 1e-3);
            let tris = triangulate_face(&pts);
            prop_assert_eq!(tris.len(), pts.len() - 2);
            let normal = newell(&pts).normalize();
            let sum: f64 = tris.iter().map(|&t| tri_area(&pts, t).dot(normal)).sum();
            prop_assert!((sum - polygon_area(&pts)).abs() < 1e-9);
            prop_assert!(tris.iter().all(|&t| tri_area(&pts, t).dot(normal) > -1e-12));
        }

        #[test]
        fn arbitrary_loops_terminate_without_panic(
            pts in prop::collection::vec(
                (prop_oneof![-2.0f64..2.0, Just(0.0), Just(1.0), Just(f64::NAN)],
                 prop_oneof![-2.0f64..2.0, Just(0.0), Just(1.0)],
                 prop_oneof![-2.0f64..2.0, Just(0.0), Just(f64::INFINITY)]),
                0..30,
            ),
        ) {
            let pts: Vec<DVec3> = pts.into_iter().map(|(x, y, z)| DVec3::new(x, y, z)).collect();
            let tris = triangulate_face(&pts);
            prop_assert!(tris.len() <= pts.len().saturating_sub(2));
            prop_assert!(tris.iter().flatten().all(|&i| i < pts.len()));
        }
    }
}
