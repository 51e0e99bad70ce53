//! Tile types: recognising tiles that are the same part up to a proper rigid motion.
//!
//! Two meshes are congruent when a rigid motion maps every vertex of one within a tolerance
//! of a distinct vertex of the other and every face loop onto a face loop (same cyclic order
//! for a proper motion; reversed for a mirror). The search needs no common vertex numbering:
//! the vertex centroid maps to the vertex centroid, so the vertex farthest from it and the one
//! farthest from that axis can only go to vertices at the same distances; each such candidate
//! pair fixes a motion by orthonormal frames, which is then verified on every vertex and face.
//!
//! [`classify`] groups many meshes into types, comparing each only with the types whose volume
//! could match, and marks a type that is the mirror image of an earlier one.

use crate::mesh::Mesh;
use glam::{DMat3, DMat4, DVec3};
use std::collections::HashSet;

/// Vertices of congruent tiles agree within this distance (mm), as the issue specifies.
pub const CONGRUENT_MM: f64 = 1e-6;

/// A rigid motion mapping one mesh onto another.
#[derive(Debug, Clone, PartialEq)]
pub struct Congruence {
    /// The rotation (proper, or improper for a mirror match).
    pub rotation: DMat3,
    /// The translation.
    pub translation: DVec3,
    /// Vertex i of the first mesh goes to vertex `map[i]` of the second.
    pub map: Vec<usize>,
}

impl Congruence {
    /// The motion as a 4 x 4 matrix (column vectors: x' = M x).
    pub fn matrix(&self) -> DMat4 {
        DMat4::from_cols(
            self.rotation.x_axis.extend(0.0),
            self.rotation.y_axis.extend(0.0),
            self.rotation.z_axis.extend(0.0),
            self.translation.extend(1.0),
        )
    }
}

fn centroid(m: &Mesh) -> DVec3 {
    m.positions.iter().copied().sum::<DVec3>() / m.positions.len().max(1) as f64
}

/// Orthonormal frame from an origin and two directions (columns e1, e2, e3 = e1 x d2).
fn frame(d1: DVec3, d2: DVec3) -> Option<DMat3> {
    let e1 = d1.try_normalize()?;
    let e3 = e1.cross(d2).try_normalize()?;
    Some(DMat3::from_cols(e1, e3.cross(e1), e3))
}

/// Vertices sorted by x, for range look-ups.
struct SortedX {
    order: Vec<(f64, usize)>,
}

impl SortedX {
    fn new(points: &[DVec3]) -> Self {
        let mut order: Vec<(f64, usize)> =
            points.iter().enumerate().map(|(i, p)| (p.x, i)).collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        Self { order }
    }

    /// The index of a point within `tol` of `p`, if any (the nearest).
    fn find(&self, points: &[DVec3], p: DVec3, tol: f64) -> Option<usize> {
        let start = self.order.partition_point(|&(x, _)| x < p.x - tol);
        let mut best: Option<(f64, usize)> = None;
        for &(x, i) in &self.order[start..] {
            if x > p.x + tol {
                break;
            }
            let d = points[i].distance(p);
            if d <= tol && best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, i));
            }
        }
        best.map(|b| b.1)
    }
}

/// Canonical form of a face loop: rotated to start at its smallest index.
fn canonical(loop_: &[usize]) -> Vec<usize> {
    let k = (0..loop_.len()).min_by_key(|&i| loop_[i]).unwrap_or(0);
    loop_[k..].iter().chain(&loop_[..k]).copied().collect()
}

/// A mesh prepared as the target of congruence tests.
pub struct Target<'m> {
    mesh: &'m Mesh,
    centroid: DVec3,
    radii: Vec<f64>,
    sorted: SortedX,
    faces: HashSet<Vec<usize>>,
}

impl<'m> Target<'m> {
    /// Prepares a mesh.
    pub fn new(mesh: &'m Mesh) -> Self {
        let c = centroid(mesh);
        Self {
            mesh,
            centroid: c,
            radii: mesh.positions.iter().map(|p| p.distance(c)).collect(),
            sorted: SortedX::new(&mesh.positions),
            faces: mesh.faces.iter().map(|f| canonical(f)).collect(),
        }
    }
}

/// A rigid motion mapping `p` onto the target within `tol` (mm): proper when `proper`, else a
/// mirror motion (determinant -1). `None` when there is none.
pub fn congruence(p: &Mesh, q: &Target, tol: f64, proper: bool) -> Option<Congruence> {
    let qm = q.mesh;
    if p.positions.len() != qm.positions.len() || p.faces.len() != qm.faces.len() {
        return None;
    }
    let cp = centroid(p);
    let far = |pts: &[DVec3], key: &dyn Fn(DVec3) -> f64| -> usize {
        (0..pts.len())
            .max_by(|&a, &b| key(pts[a]).total_cmp(&key(pts[b])))
            .expect("non-empty")
    };
    let i1 = far(&p.positions, &|x| x.distance(cp));
    let d1 = p.positions[i1] - cp;
    let i2 = far(&p.positions, &|x| (x - cp).cross(d1).length());
    let d2 = p.positions[i2] - cp;
    let fp = frame(d1, d2)?;
    let (r1, r2, r12) = (
        d1.length(),
        d2.length(),
        p.positions[i2].distance(p.positions[i1]),
    );
    let slack = 2.0 * tol + 1e-9 * r1;
    let n = qm.positions.len();
    for j1 in (0..n).filter(|&j| (q.radii[j] - r1).abs() <= slack) {
        let e1 = qm.positions[j1] - q.centroid;
        for j2 in (0..n).filter(|&j| {
            j != j1
                && (q.radii[j] - r2).abs() <= slack
                && (qm.positions[j].distance(qm.positions[j1]) - r12).abs() <= slack
        }) {
            let Some(mut fq) = frame(e1, qm.positions[j2] - q.centroid) else {
                continue;
            };
            if !proper {
                fq.z_axis = -fq.z_axis;
            }
            let rotation = fq * fp.transpose();
            let translation = q.centroid - rotation * cp;
            if let Some(map) = verify(p, q, rotation, translation, tol, proper) {
                return Some(Congruence {
                    rotation,
                    translation,
                    map,
                });
            }
        }
    }
    None
}

fn verify(
    p: &Mesh,
    q: &Target,
    rot: DMat3,
    t: DVec3,
    tol: f64,
    proper: bool,
) -> Option<Vec<usize>> {
    let qm = q.mesh;
    let mut used = vec![false; qm.positions.len()];
    let mut map = Vec::with_capacity(p.positions.len());
    for &x in &p.positions {
        let j = q.sorted.find(&qm.positions, rot * x + t, tol)?;
        if std::mem::replace(&mut used[j], true) {
            return None;
        }
        map.push(j);
    }
    for f in &p.faces {
        let mut image: Vec<usize> = f.iter().map(|&v| map[v]).collect();
        if !proper {
            image.reverse();
        }
        if !q.faces.contains(&canonical(&image)) {
            return None;
        }
    }
    Some(map)
}

/// One recognised type.
#[derive(Debug, Clone, PartialEq)]
pub struct Class {
    /// The index (in the input) of its first member: the representative.
    pub first: usize,
    /// How many inputs are of this type.
    pub count: usize,
    /// An earlier type whose mirror image this one is, if any.
    pub mirror_of: Option<usize>,
}

/// The result of [`classify`].
#[derive(Debug, Clone, PartialEq)]
pub struct Classes {
    /// The types, in order of first occurrence.
    pub classes: Vec<Class>,
    /// For each input: its type and the motion mapping the representative onto it.
    pub members: Vec<(usize, Congruence)>,
}

fn volume_slack(m: &Mesh, tol: f64) -> f64 {
    // Moving every vertex by at most tol changes the volume by at most about area * tol.
    4.0 * m.area() * tol + 1e-9 * m.volume().abs()
}

/// Groups meshes into types up to proper rigid motion (within `tol` mm), in input order, and
/// marks mirror types. `progress` is called once per input.
pub fn classify(meshes: &[Mesh], tol: f64, progress: &dyn Fn()) -> Classes {
    let vols: Vec<f64> = meshes.iter().map(Mesh::volume).collect();
    let slack: Vec<f64> = meshes.iter().map(|m| volume_slack(m, tol)).collect();
    let mut classes: Vec<Class> = Vec::new();
    let mut targets: Vec<Target> = Vec::new();
    let mut members: Vec<(usize, Congruence)> = Vec::with_capacity(meshes.len());
    for (i, m) in meshes.iter().enumerate() {
        let own = Target::new(m);
        let mut found = None;
        for (k, c) in classes.iter().enumerate() {
            if (vols[c.first] - vols[i]).abs() > slack[i].max(slack[c.first]) {
                continue;
            }
            if let Some(g) = congruence(&meshes[c.first], &own, tol, true) {
                found = Some((k, g));
                break;
            }
        }
        match found {
            Some((k, g)) => {
                classes[k].count += 1;
                members.push((k, g));
            }
            None => {
                let n = m.positions.len();
                classes.push(Class {
                    first: i,
                    count: 1,
                    mirror_of: None,
                });
                members.push((
                    classes.len() - 1,
                    Congruence {
                        rotation: DMat3::IDENTITY,
                        translation: DVec3::ZERO,
                        map: (0..n).collect(),
                    },
                ));
                targets.push(own);
            }
        }
        progress();
    }
    for k in 1..classes.len() {
        let b = classes[k].first;
        classes[k].mirror_of = (0..k).find(|&a| {
            let a_first = classes[a].first;
            (vols[a_first] - vols[b]).abs() <= slack[b].max(slack[a_first])
                && congruence(&meshes[a_first], &targets[k], tol, false).is_some()
        });
    }
    Classes { classes, members }
}

/// Spreadsheet-style labels: A..Z, AA..AZ, BA, ...
pub fn label(k: usize) -> String {
    let mut k = k + 1;
    let mut s = Vec::new();
    while k > 0 {
        let r = (k - 1) % 26;
        s.push(b'A' + r as u8);
        k = (k - 1) / 26;
    }
    s.reverse();
    String::from_utf8(s).expect("ASCII")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Tile, TileParams};

    #[test]
    fn labels() {
        assert_eq!(label(0), "A");
        assert_eq!(label(25), "Z");
        assert_eq!(label(26), "AA");
        assert_eq!(label(27), "AB");
        assert_eq!(label(26 * 27), "AAA");
    }

    #[test]
    fn weft_is_a_turned_warp_and_a_sheared_tile_is_not() {
        let t = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
        let w = t.scaled();
        let f = t
            .weft()
            .scaled(25.0)
            .translated(DVec3::new(100.0, -3.0, 7.0));
        let g = congruence(&w, &Target::new(&f), CONGRUENT_MM, true).expect("congruent");
        assert!((g.rotation.determinant() - 1.0).abs() < 1e-12);
        for (i, &j) in g.map.iter().enumerate() {
            assert!((g.rotation * w.positions[i] + g.translation).distance(f.positions[j]) < 1e-9);
        }
        let sheared = w.transformed(DMat3::from_cols(
            DVec3::X,
            DVec3::new(0.01, 1.0, 0.0),
            DVec3::Z,
        ));
        assert!(congruence(&w, &Target::new(&sheared), CONGRUENT_MM, true).is_none());
    }

    #[test]
    fn a_chiral_mesh_is_its_mirror_only_improperly() {
        // A tetrahedron with four different edge lengths pairs: chiral.
        let p = vec![
            DVec3::ZERO,
            DVec3::new(3.0, 0.0, 0.0),
            DVec3::new(0.5, 2.0, 0.0),
            DVec3::new(0.7, 0.4, 1.5),
        ];
        let faces = vec![vec![0, 2, 1], vec![0, 1, 3], vec![1, 2, 3], vec![2, 0, 3]];
        let a = Mesh::new(p, faces);
        assert!(a.volume() > 0.0);
        let b = a.transformed(DMat3::from_diagonal(DVec3::new(-1.0, 1.0, 1.0)));
        let tb = Target::new(&b);
        assert!(congruence(&a, &tb, CONGRUENT_MM, true).is_none());
        assert!(congruence(&a, &tb, CONGRUENT_MM, false).is_some());
        let c = classify(&[a.clone(), b, a], CONGRUENT_MM, &|| ());
        assert_eq!(c.classes.len(), 2);
        assert_eq!(c.classes[0].count, 2);
        assert_eq!(c.classes[1].mirror_of, Some(0));
    }
}
