//! Coplanar neighbours: merged into one face before unfolding, so that no seam runs through a
//! flat region (a subdivided box side, a quad split into two triangles, a flat open sheet).
//!
//! Two faces sharing an edge are *coplanar neighbours* when their normals differ by less than
//! [`COPLANAR_DEG`]. Regions of coplanar neighbours are grown face by face from the lowest face
//! index (breadth first, lowest index first, so the result is deterministic), and a face joins
//! a region only when
//!
//! - it shares with the region exactly one run of consecutive edges (not all of its edges),
//!   its other vertices are not yet in the region, and every vertex inside that run has all of
//!   its faces in the region once the face joins: the region stays a topological disk, whose
//!   outline is one simple loop;
//! - all of its vertices lie on the region's first face's plane within
//!   [`crate::tolerance::PLANARITY_REL`] of the region's size: the merged polygon is planar to
//!   the same tolerance as every other face, so the net stays an exact isometric copy;
//! - it has the same kind as the region (tile meshes keep their face kinds).
//!
//! Each region of two or more faces becomes one face: its outline, in the faces' orientation.
//! Coplanar neighbours that cannot merge (nearly coplanar faces that are not planar together
//! within the tolerance, or a union that would not be a disk) stay separate faces; the general
//! search folds every edge between coplanar neighbours before any other (see
//! [`super::greedy`]), so they are cut only when the saddle rule or an overlap forces it.

use crate::mesh::{Mesh, Topology};
use glam::DVec3;
use std::collections::{HashMap, VecDeque};

/// Largest angle (degrees) between the normals of two neighbouring faces that are treated as
/// coplanar: 0.01 degrees, a 0.017 mm step over 100 mm, below what a fold in card can show.
pub const COPLANAR_DEG: f64 = 0.01;

/// What [`merge_coplanar`] did.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Merged {
    /// For every face of the merged mesh, the faces of the input mesh it is made of (one face
    /// for faces that were not merged), in increasing order.
    pub origin: Vec<Vec<usize>>,
}

impl Merged {
    /// Number of merged faces (made of two or more input faces).
    pub fn groups(&self) -> usize {
        self.origin.iter().filter(|o| o.len() > 1).count()
    }

    /// Number of input faces that went into merged faces.
    pub fn faces(&self) -> usize {
        self.origin
            .iter()
            .filter(|o| o.len() > 1)
            .map(Vec::len)
            .sum()
    }
}

/// Unit normal of face f (Newell), if it has one.
fn normal(mesh: &Mesh, f: usize) -> Option<DVec3> {
    mesh.face_normal(f)
}

/// True when faces f and g are coplanar neighbours by angle.
pub fn coplanar_normals(a: Option<DVec3>, b: Option<DVec3>) -> bool {
    match (a, b) {
        (Some(a), Some(b)) => a.angle_between(b) < COPLANAR_DEG.to_radians(),
        _ => false,
    }
}

/// Merges regions of coplanar neighbours into single faces (see the module documentation).
pub fn merge_coplanar(mesh: &Mesh) -> (Mesh, Merged) {
    let nf = mesh.faces.len();
    let topo = Topology::new(mesh);
    let normals: Vec<Option<DVec3>> = (0..nf).map(|f| normal(mesh, f)).collect();
    // Faces around every vertex.
    let mut faces_at = vec![0u32; mesh.positions.len()];
    for l in &mesh.faces {
        for &v in l {
            faces_at[v] += 1;
        }
    }
    let mut region: Vec<usize> = vec![usize::MAX; nf];
    let mut regions: Vec<Vec<usize>> = Vec::new();
    for seed in 0..nf {
        if region[seed] != usize::MAX {
            continue;
        }
        let rid = regions.len();
        region[seed] = rid;
        let mut members = vec![seed];
        let Some(n0) = normals[seed] else {
            regions.push(members);
            continue;
        };
        let o = mesh.positions[mesh.faces[seed][0]];
        let (mut lo, mut hi) = bounds(mesh, seed);
        // Region faces at each vertex (only vertices of the region are present).
        let mut count: HashMap<usize, u32> = HashMap::new();
        for &v in &mesh.faces[seed] {
            *count.entry(v).or_default() += 1;
        }
        let mut queue = VecDeque::from([seed]);
        while let Some(f) = queue.pop_front() {
            for &e in &topo.face_edges[f] {
                let Some(g) = topo.opposite(e, f) else {
                    continue;
                };
                if region[g] != usize::MAX
                    || !topo.edges[e].is_manifold_consistent()
                    || mesh.kinds[g] != mesh.kinds[seed]
                    || !coplanar_normals(normals[f], normals[g])
                    || !coplanar_normals(Some(n0), normals[g])
                {
                    continue;
                }
                let (glo, ghi) = bounds(mesh, g);
                let size = (hi.max(ghi) - lo.min(glo)).length();
                let tol = crate::tolerance::PLANARITY_REL * size;
                let on_plane = mesh.faces[g]
                    .iter()
                    .all(|&v| (mesh.positions[v] - o).dot(n0).abs() <= tol);
                if !on_plane || !joins_as_disk(mesh, &topo, &region, rid, g, &count, &faces_at) {
                    continue;
                }
                region[g] = rid;
                members.push(g);
                for &v in &mesh.faces[g] {
                    *count.entry(v).or_default() += 1;
                }
                lo = lo.min(glo);
                hi = hi.max(ghi);
                queue.push_back(g);
            }
        }
        members.sort_unstable();
        regions.push(members);
    }
    // Build the merged mesh: each region at the position of its lowest face.
    let mut out = Mesh {
        positions: mesh.positions.clone(),
        faces: Vec::with_capacity(regions.len()),
        kinds: Vec::with_capacity(regions.len()),
    };
    let mut origin = Vec::with_capacity(regions.len());
    for (rid, members) in regions.iter().enumerate() {
        let outline = if members.len() > 1 {
            outline(mesh, &topo, &region, rid, members)
        } else {
            None
        };
        match outline {
            Some(l) => {
                out.faces.push(l);
                out.kinds.push(mesh.kinds[members[0]]);
                origin.push(members.clone());
            }
            None => {
                for &f in members {
                    out.faces.push(mesh.faces[f].clone());
                    out.kinds.push(mesh.kinds[f]);
                    origin.push(vec![f]);
                }
            }
        }
    }
    // Regions are numbered by their lowest face, so faces stay in input order.
    (out, Merged { origin })
}

fn bounds(mesh: &Mesh, f: usize) -> (DVec3, DVec3) {
    mesh.faces[f]
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(mesh.positions[v]), hi.max(mesh.positions[v]))
        })
}

/// True when face g, joined to region `rid`, keeps it a disk (see the module documentation).
fn joins_as_disk(
    mesh: &Mesh,
    topo: &Topology,
    region: &[usize],
    rid: usize,
    g: usize,
    count: &HashMap<usize, u32>,
    faces_at: &[u32],
) -> bool {
    let l = &mesh.faces[g];
    let k = l.len();
    let shared: Vec<bool> = topo.face_edges[g]
        .iter()
        .map(|&e| {
            topo.edges[e].is_manifold_consistent()
                && topo.opposite(e, g).is_some_and(|h| region[h] == rid)
        })
        .collect();
    let n_shared = shared.iter().filter(|&&s| s).count();
    if n_shared == 0 || n_shared == k {
        return false;
    }
    // One run: exactly one place where a shared edge follows an unshared one.
    let starts: Vec<usize> = (0..k)
        .filter(|&c| shared[c] && !shared[(c + k - 1) % k])
        .collect();
    if starts.len() != 1 {
        return false;
    }
    let s = starts[0];
    // Run edges s .. s + n_shared - 1; vertices l[s] .. l[s + n_shared] are on the run.
    for i in 0..k {
        let c = (s + i) % k;
        let v = l[c];
        let in_region = count.get(&v).copied().unwrap_or(0);
        if i == 0 || i == n_shared {
            // Run ends: already on the region's outline, and stay there.
            continue;
        }
        if i < n_shared {
            // Inside the run: becomes interior, so all its faces must be in the region.
            if in_region + 1 != faces_at[v] {
                return false;
            }
        } else if in_region != 0 {
            // Off the run: must be new to the region (else the outline would touch itself).
            return false;
        }
    }
    true
}

/// The outline of a region (a disk): its boundary half-edges chained into one loop. `None`
/// when they do not form exactly one simple loop (then the faces are kept apart).
fn outline(
    mesh: &Mesh,
    topo: &Topology,
    region: &[usize],
    rid: usize,
    members: &[usize],
) -> Option<Vec<usize>> {
    let mut next: HashMap<usize, usize> = HashMap::new();
    let mut first = None;
    for &f in members {
        let l = &mesh.faces[f];
        for (c, &e) in topo.face_edges[f].iter().enumerate() {
            let inner = topo.edges[e].is_manifold_consistent()
                && topo.opposite(e, f).is_some_and(|h| region[h] == rid);
            if inner {
                continue;
            }
            let (a, b) = (l[c], l[(c + 1) % l.len()]);
            if next.insert(a, b).is_some() {
                return None;
            }
            first.get_or_insert(a);
        }
    }
    let start = first?;
    let mut loop_ = vec![start];
    let mut v = next[&start];
    while v != start {
        if loop_.len() > next.len() {
            return None;
        }
        loop_.push(v);
        v = *next.get(&v)?;
    }
    (loop_.len() == next.len() && loop_.len() >= 3).then_some(loop_)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An n x n grid of unit squares (optionally split into triangles) in the plane z = 0.
    fn grid(n: usize, split: bool) -> Mesh {
        let mut pos = Vec::new();
        for y in 0..=n {
            for x in 0..=n {
                pos.push(DVec3::new(x as f64, y as f64, 0.0));
            }
        }
        let id = |x: usize, y: usize| y * (n + 1) + x;
        let mut faces = Vec::new();
        for y in 0..n {
            for x in 0..n {
                let q = [id(x, y), id(x + 1, y), id(x + 1, y + 1), id(x, y + 1)];
                if split {
                    faces.push(vec![q[0], q[1], q[2]]);
                    faces.push(vec![q[0], q[2], q[3]]);
                } else {
                    faces.push(q.to_vec());
                }
            }
        }
        Mesh::new(pos, faces)
    }

    #[test]
    fn a_flat_grid_becomes_one_face() {
        for split in [false, true] {
            let m = grid(4, split);
            let (out, merged) = merge_coplanar(&m);
            assert_eq!(out.faces.len(), 1);
            assert_eq!(merged.groups(), 1);
            assert_eq!(merged.faces(), m.faces.len());
            // The outline: 16 boundary vertices, area 16.
            assert_eq!(out.faces[0].len(), 16);
            assert!((out.face_area(0) - 16.0).abs() < 1e-12);
        }
    }

    #[test]
    fn an_annulus_is_not_merged_into_one_face() {
        // A 3 x 3 grid without its middle square: a ring, not a disk.
        let mut m = grid(3, false);
        m.faces.remove(4);
        m.kinds.remove(4);
        let (out, merged) = merge_coplanar(&m);
        assert!(out.faces.len() >= 2, "{} faces", out.faces.len());
        let total: f64 = (0..out.faces.len()).map(|f| out.face_area(f)).sum();
        assert!((total - 8.0).abs() < 1e-12);
        assert_eq!(merged.origin.iter().map(Vec::len).sum::<usize>(), 8);
    }

    #[test]
    fn a_cube_is_left_alone() {
        let m = Mesh::cube(10.0);
        let (out, merged) = merge_coplanar(&m);
        assert_eq!(out.faces, m.faces);
        assert_eq!(merged.groups(), 0);
    }

    #[test]
    fn a_slightly_bent_pair_is_not_merged() {
        // Two triangles folded by 0.001 degrees: coplanar by angle, not planar together.
        let h = (0.001f64).to_radians().sin();
        let m = Mesh::new(
            vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(1.0, 1.0, h),
                DVec3::new(0.0, 1.0, 0.0),
            ],
            vec![vec![0, 1, 3], vec![1, 2, 3]],
        );
        let (out, _) = merge_coplanar(&m);
        assert_eq!(out.faces.len(), 2);
    }
}
