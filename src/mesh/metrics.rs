//! Measurements of a polygon mesh: face normals and areas, volume, planarity, corner angles,
//! angle sums and angle defects.
//!
//! Faces may be non-convex (the tile's side regions are); every measurement here is exact for
//! planar simple polygons: areas and normals use Newell's formula, the volume uses the
//! divergence theorem over a fan of each face (valid for any planar loop).

use super::Mesh;
use glam::DVec3;

/// Newell's vector of a loop: twice the vector area (its length is twice the area of a planar
/// simple polygon, its direction the normal by the right-hand rule). Zero for fewer than three
/// points or a degenerate loop.
pub fn newell(points: &[DVec3]) -> DVec3 {
    let n = points.len();
    let mut s = DVec3::ZERO;
    for i in 0..n {
        s += points[i].cross(points[(i + 1) % n]);
    }
    s
}

/// Area of a planar polygon loop.
pub fn polygon_area(points: &[DVec3]) -> f64 {
    0.5 * newell(points).length()
}

/// Largest distance of a loop's points from its best plane (Newell normal through the
/// centroid). 0 for a degenerate loop.
pub fn planarity_deviation(points: &[DVec3]) -> f64 {
    let Some(nrm) = newell(points).try_normalize() else {
        return 0.0;
    };
    let c = points.iter().copied().sum::<DVec3>() / points.len() as f64;
    points
        .iter()
        .map(|p| (*p - c).dot(nrm).abs())
        .fold(0.0, f64::max)
}

/// Diameter proxy of a loop: the diagonal of its bounding box.
pub fn loop_diameter(points: &[DVec3]) -> f64 {
    let lo = points.iter().fold(DVec3::INFINITY, |a, p| a.min(*p));
    let hi = points.iter().fold(DVec3::NEG_INFINITY, |a, p| a.max(*p));
    (hi - lo).length()
}

/// Interior angle (radians, in [0, pi]) between the two loop edges at a corner. For a planar
/// non-convex polygon, reflex corners are reported as `2 pi - angle` when the normal is given.
pub fn corner_angle(prev: DVec3, at: DVec3, next: DVec3, normal: Option<DVec3>) -> f64 {
    let d0 = prev - at;
    let d1 = next - at;
    let ang = d0.cross(d1).length().atan2(d0.dot(d1));
    match normal {
        // Walking prev -> at -> next counter-clockwise about n, a left turn is convex.
        Some(n) if (at - prev).cross(next - at).dot(n) < 0.0 => std::f64::consts::TAU - ang,
        _ => ang,
    }
}

impl Mesh {
    /// Unit outward normal of a face; `None` for a degenerate face.
    pub fn face_normal(&self, f: usize) -> Option<DVec3> {
        newell(&self.face_points(f)).try_normalize()
    }

    /// Area of a face.
    pub fn face_area(&self, f: usize) -> f64 {
        polygon_area(&self.face_points(f))
    }

    /// Total surface area.
    pub fn area(&self) -> f64 {
        (0..self.faces.len()).map(|f| self.face_area(f)).sum()
    }

    /// Enclosed volume by the divergence theorem (positive for a closed, outward-oriented
    /// mesh; meaningless for an open one).
    pub fn volume(&self) -> f64 {
        let mut v = 0.0;
        for f in &self.faces {
            let p0 = self.positions[f[0]];
            for i in 1..f.len().saturating_sub(1) {
                v += p0.dot(self.positions[f[i]].cross(self.positions[f[i + 1]]));
            }
        }
        v / 6.0
    }

    /// Interior angle at each corner of face `f` (radians), reflex corners included.
    pub fn face_angles(&self, f: usize) -> Vec<f64> {
        let pts = self.face_points(f);
        let nrm = newell(&pts).try_normalize();
        let n = pts.len();
        (0..n)
            .map(|i| corner_angle(pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n], nrm))
            .collect()
    }

    /// Sum of the face angles at every vertex (radians).
    pub fn angle_sums(&self) -> Vec<f64> {
        let mut sums = vec![0.0; self.positions.len()];
        for f in 0..self.faces.len() {
            for (c, a) in self.face_angles(f).into_iter().enumerate() {
                sums[self.faces[f][c]] += a;
            }
        }
        sums
    }

    /// Angle defect `2 pi - angle sum` of every vertex (radians). For a closed genus-0 mesh they
    /// sum to 4 pi (Gauss-Bonnet). Unused vertices report 2 pi.
    pub fn angle_defects(&self) -> Vec<f64> {
        self.angle_sums()
            .into_iter()
            .map(|s| std::f64::consts::TAU - s)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_cube() -> Mesh {
        Mesh::cube(1.0)
    }

    #[test]
    fn cube_measures() {
        let m = unit_cube();
        assert!((m.volume() - 1.0).abs() < 1e-15);
        assert!((m.area() - 6.0).abs() < 1e-15);
        let total: f64 = m.angle_defects().iter().sum();
        assert!((total - 4.0 * std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(m.face_normal(0), Some(DVec3::NEG_Z));
    }

    #[test]
    fn reflex_corner_is_measured_as_reflex() {
        // An L-shaped hexagon in the xy plane: angles sum to (6 - 2) * 180 degrees.
        let pts = [
            DVec3::new(0., 0., 0.),
            DVec3::new(2., 0., 0.),
            DVec3::new(2., 1., 0.),
            DVec3::new(1., 1., 0.),
            DVec3::new(1., 2., 0.),
            DVec3::new(0., 2., 0.),
        ];
        let m = Mesh::new(pts.to_vec(), vec![(0..6).collect()]);
        let s: f64 = m.face_angles(0).iter().sum();
        assert!((s - 4.0 * std::f64::consts::PI).abs() < 1e-12);
        assert!((m.face_area(0) - 3.0).abs() < 1e-15);
    }
}
