//! Validity checks of a polygon mesh: owns [`CheckOptions`], [`MeshReport`] and [`check`]
//! (also available as [`Mesh::check`]).
//!
//! The check never panics, whatever the mesh holds (indices out of range, NaN positions,
//! empty faces), and reports every problem with evidence: the offending edges (as vertex
//! pairs) and faces (as indices), so that a failure can be located. Edges are the undirected
//! edges of [`Topology`]; a loop edge from a vertex to itself (a vertex repeated consecutively)
//! is not counted as an edge: its face is reported as degenerate instead.

use super::Mesh;
use super::metrics::{loop_diameter, planarity_deviation, polygon_area};
use super::topology::Topology;
use crate::tolerance::{DEGENERATE_AREA_REL, PLANARITY_REL};
use glam::DVec3;
use serde::Serialize;
use std::fmt::Write as _;

/// How strict [`check`] is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CheckOptions {
    /// A face is non-planar when its largest distance from its best plane exceeds this
    /// fraction of its diameter (bounding-box diagonal).
    pub planarity_rel: f64,
}

impl Default for CheckOptions {
    /// [`PLANARITY_REL`] from [`crate::tolerance`].
    fn default() -> Self {
        Self {
            planarity_rel: PLANARITY_REL,
        }
    }
}

/// What [`check`] found. The problem lists are sorted (edges by first use, faces and vertices
/// by index); an empty list means no problem of that kind.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshReport {
    /// Number of faces.
    pub faces: usize,
    /// Number of vertices (positions), used or not.
    pub vertices: usize,
    /// Number of vertices used by at least one face.
    pub used_vertices: usize,
    /// Number of undirected edges (loop edges from a vertex to itself excluded).
    pub edges: usize,
    /// Number of connected components of faces, connecting faces that share an edge.
    pub components: usize,
    /// `V - E + F` with V the used vertices (2 for a closed genus-0 surface).
    pub euler_characteristic: i64,
    /// Total face area (faces with an index out of range left out).
    pub area: f64,
    /// Enclosed volume by the divergence theorem (meaningful for a closed oriented mesh;
    /// faces with an index out of range left out).
    pub volume: f64,
    /// Edges used by exactly one face (the boundary of an open mesh), as in that face.
    pub open_edges: Vec<[usize; 2]>,
    /// Edges used by more than two faces, with the number of uses.
    pub non_manifold_edges: Vec<([usize; 2], usize)>,
    /// Edges used by two faces in the same direction (the faces disagree on orientation).
    pub inconsistent_edges: Vec<[usize; 2]>,
    /// Faces with fewer than three distinct vertices, a repeated vertex, or an area of at most
    /// [`DEGENERATE_AREA_REL`] times the squared diameter.
    pub degenerate_faces: Vec<usize>,
    /// Non-degenerate faces whose distance from their plane, relative to their diameter,
    /// exceeds [`CheckOptions::planarity_rel`], with that relative deviation.
    pub non_planar_faces: Vec<(usize, f64)>,
    /// Face corners whose vertex index does not exist, as (face, index).
    pub out_of_range: Vec<(usize, usize)>,
    /// Vertices with a NaN or infinite coordinate.
    pub non_finite_vertices: Vec<usize>,
    /// Vertices no face uses. Information only: not a problem for [`MeshReport::is_clean`].
    pub unused_vertices: Vec<usize>,
}

impl MeshReport {
    /// True when no problem was found: no open, non-manifold or inconsistent edge, no
    /// degenerate or non-planar face, no index out of range and no non-finite vertex. (Unused
    /// vertices are allowed; an empty mesh is clean.)
    pub fn is_clean(&self) -> bool {
        self.open_edges.is_empty()
            && self.non_manifold_edges.is_empty()
            && self.inconsistent_edges.is_empty()
            && self.degenerate_faces.is_empty()
            && self.non_planar_faces.is_empty()
            && self.out_of_range.is_empty()
            && self.non_finite_vertices.is_empty()
    }

    /// True when every edge is used by exactly two faces in opposite directions (a closed,
    /// consistently oriented surface along edges), whatever the face geometry.
    pub fn is_closed(&self) -> bool {
        self.open_edges.is_empty()
            && self.non_manifold_edges.is_empty()
            && self.inconsistent_edges.is_empty()
    }

    /// A short human-readable report: the counts, then one line per kind of problem with its
    /// count and the first few offenders, or `clean`.
    pub fn summary(&self) -> String {
        const FIRST: usize = 5;
        fn line<T>(s: &mut String, what: &str, items: &[T], show: impl Fn(&T) -> String) {
            if items.is_empty() {
                return;
            }
            let shown: Vec<String> = items.iter().take(FIRST).map(show).collect();
            let more = if items.len() > FIRST { ", ..." } else { "" };
            let _ = writeln!(
                s,
                "{what}: {} (first: {}{more})",
                items.len(),
                shown.join(", ")
            );
        }
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{} faces, {} vertices ({} used), {} edges, {} component{}, Euler characteristic {}",
            self.faces,
            self.vertices,
            self.used_vertices,
            self.edges,
            self.components,
            if self.components == 1 { "" } else { "s" },
            self.euler_characteristic
        );
        let _ = writeln!(
            s,
            "area {}, volume {}",
            number(self.area),
            number(self.volume)
        );
        let edge = |e: &[usize; 2]| format!("{}-{}", e[0], e[1]);
        line(&mut s, "open edges", &self.open_edges, edge);
        line(
            &mut s,
            "non-manifold edges",
            &self.non_manifold_edges,
            |(e, n)| format!("{}-{} used {n} times", e[0], e[1]),
        );
        line(&mut s, "inconsistent edges", &self.inconsistent_edges, edge);
        line(&mut s, "degenerate faces", &self.degenerate_faces, |f| {
            f.to_string()
        });
        line(
            &mut s,
            "non-planar faces",
            &self.non_planar_faces,
            |(f, d)| format!("{f} ({d:.1e} of its diameter)"),
        );
        line(
            &mut s,
            "indices out of range",
            &self.out_of_range,
            |(f, i)| format!("face {f} index {i}"),
        );
        line(
            &mut s,
            "non-finite vertices",
            &self.non_finite_vertices,
            |v| v.to_string(),
        );
        if !self.unused_vertices.is_empty() {
            let _ = writeln!(s, "unused vertices: {}", self.unused_vertices.len());
        }
        if self.is_clean() {
            s.push_str("clean\n");
        }
        s
    }
}

/// A number for the summary: fixed decimals in the usual range, scientific otherwise.
fn number(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-3..1e7).contains(&a) {
        format!("{x:.6}")
    } else {
        format!("{x:.6e}")
    }
}

impl Mesh {
    /// Checks the mesh; see [`check`].
    pub fn check(&self, opts: &CheckOptions) -> MeshReport {
        check(self, opts)
    }
}

/// Checks a mesh for open, non-manifold and inconsistently oriented edges, degenerate and
/// non-planar faces, indices out of range and non-finite positions, and measures its counts,
/// components, Euler characteristic, area and volume. Never panics.
pub fn check(mesh: &Mesh, opts: &CheckOptions) -> MeshReport {
    let nv = mesh.positions.len();
    let topo = Topology::new(mesh);

    let mut open_edges = Vec::new();
    let mut non_manifold_edges = Vec::new();
    let mut inconsistent_edges = Vec::new();
    let mut edges = 0usize;
    let mut uf = UnionFind::new(mesh.faces.len());
    for e in &topo.edges {
        if e.v[0] == e.v[1] {
            continue;
        }
        edges += 1;
        match e.uses.len() {
            1 => open_edges.push(e.v),
            2 if e.uses[0].forward == e.uses[1].forward => inconsistent_edges.push(e.v),
            2 => {}
            n => non_manifold_edges.push((e.v, n)),
        }
        for u in e.uses.windows(2) {
            uf.union(u[0].face, u[1].face);
        }
    }

    let non_finite_vertices: Vec<usize> = (0..nv)
        .filter(|&v| !mesh.positions[v].is_finite())
        .collect();
    let mut used = vec![false; nv];
    let mut out_of_range = Vec::new();
    let mut degenerate_faces = Vec::new();
    let mut non_planar_faces = Vec::new();
    let mut area = 0.0;
    let mut volume = 0.0;
    for (f, face) in mesh.faces.iter().enumerate() {
        let mut valid = true;
        for &v in face {
            match used.get_mut(v) {
                Some(u) => *u = true,
                None => {
                    out_of_range.push((f, v));
                    valid = false;
                }
            }
        }
        let mut sorted = face.clone();
        sorted.sort_unstable();
        sorted.dedup();
        let repeated = sorted.len() < face.len();
        if !valid {
            if repeated || sorted.len() < 3 {
                degenerate_faces.push(f);
            }
            continue;
        }
        let pts: Vec<DVec3> = face.iter().map(|&v| mesh.positions[v]).collect();
        let a = polygon_area(&pts);
        area += a;
        volume += fan_volume(&pts);
        if !pts.iter().all(|p| p.is_finite()) {
            if repeated || sorted.len() < 3 {
                degenerate_faces.push(f);
            }
            continue;
        }
        let d = loop_diameter(&pts);
        // `<=` so that a zero diameter (all points coincident) counts as degenerate.
        let limit = DEGENERATE_AREA_REL * d * d;
        let too_small = a.is_nan() || limit.is_nan() || a <= limit;
        if repeated || sorted.len() < 3 || too_small {
            degenerate_faces.push(f);
            continue;
        }
        let dev = planarity_deviation(&pts) / d;
        if dev.is_nan() || dev > opts.planarity_rel {
            non_planar_faces.push((f, dev));
        }
    }

    let unused_vertices: Vec<usize> = (0..nv).filter(|&v| !used[v]).collect();
    let used_vertices = nv - unused_vertices.len();
    let components = uf.count();
    let euler_characteristic = used_vertices as i64 - edges as i64 + mesh.faces.len() as i64;
    MeshReport {
        faces: mesh.faces.len(),
        vertices: nv,
        used_vertices,
        edges,
        components,
        euler_characteristic,
        area,
        volume: volume / 6.0,
        open_edges,
        non_manifold_edges,
        inconsistent_edges,
        degenerate_faces,
        non_planar_faces,
        out_of_range,
        non_finite_vertices,
        unused_vertices,
    }
}

/// Six times the signed volume contribution of one face (the same fan as [`Mesh::volume`]),
/// zero for an empty face.
fn fan_volume(pts: &[DVec3]) -> f64 {
    let Some(&p0) = pts.first() else {
        return 0.0;
    };
    let mut v = 0.0;
    for i in 1..pts.len().saturating_sub(1) {
        v += p0.dot(pts[i].cross(pts[i + 1]));
    }
    v
}

/// Disjoint sets of faces.
struct UnionFind {
    parent: Vec<usize>,
}

impl UnionFind {
    fn new(n: usize) -> Self {
        Self {
            parent: (0..n).collect(),
        }
    }

    fn find(&mut self, mut x: usize) -> usize {
        while self.parent[x] != x {
            self.parent[x] = self.parent[self.parent[x]];
            x = self.parent[x];
        }
        x
    }

    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.parent[ra.max(rb)] = ra.min(rb);
        }
    }

    fn count(&mut self) -> usize {
        (0..self.parent.len())
            .filter(|&x| self.find(x) == x)
            .count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::obj::read_obj;
    use std::path::Path;

    fn cube() -> Mesh {
        Mesh::cube(1.0)
    }

    fn report(m: &Mesh) -> MeshReport {
        m.check(&CheckOptions::default())
    }

    #[test]
    fn clean_cube_is_clean() {
        let r = report(&cube());
        assert!(r.is_clean(), "{}", r.summary());
        assert!(r.is_closed());
        assert_eq!(
            (r.faces, r.vertices, r.used_vertices, r.edges, r.components),
            (6, 8, 8, 12, 1)
        );
        assert_eq!(r.euler_characteristic, 2);
        assert!((r.volume - 1.0).abs() < 1e-15);
        assert!((r.area - 6.0).abs() < 1e-15);
        assert_eq!(r, check(&cube(), &CheckOptions::default()));
        assert!(r.summary().ends_with("clean\n"), "{}", r.summary());
        assert_eq!(CheckOptions::default().planarity_rel, PLANARITY_REL);
    }

    #[test]
    fn removed_face_gives_four_open_edges() {
        let mut m = cube();
        m.faces.remove(1);
        m.kinds.remove(1);
        let r = report(&m);
        assert_eq!(r.open_edges.len(), 4, "{}", r.summary());
        assert!(r.open_edges.iter().all(|e| e.iter().all(|&v| v >= 4)));
        assert!(r.inconsistent_edges.is_empty() && r.non_manifold_edges.is_empty());
        assert!(!r.is_clean() && !r.is_closed());
        assert_eq!(r.euler_characteristic, 1);
        assert!(r.summary().contains("open edges: 4"), "{}", r.summary());
    }

    #[test]
    fn flipped_face_gives_inconsistent_edges() {
        let mut m = cube();
        m.faces[2].reverse();
        let r = report(&m);
        assert_eq!(r.inconsistent_edges.len(), 4, "{}", r.summary());
        let mut flipped: Vec<[usize; 2]> = r
            .inconsistent_edges
            .iter()
            .map(|e| [e[0].min(e[1]), e[0].max(e[1])])
            .collect();
        flipped.sort();
        assert_eq!(flipped, vec![[0, 1], [0, 4], [1, 5], [4, 5]]);
        assert!(r.open_edges.is_empty() && r.non_manifold_edges.is_empty());
        assert!(!r.is_clean());
    }

    #[test]
    fn duplicated_face_gives_non_manifold_edges() {
        let mut m = cube();
        m.faces.push(m.faces[0].clone());
        m.kinds.push(m.kinds[0]);
        let r = report(&m);
        assert_eq!(r.non_manifold_edges.len(), 4, "{}", r.summary());
        assert!(r.non_manifold_edges.iter().all(|&(_, n)| n == 3));
        assert!(!r.is_clean());
        assert_eq!(r.components, 1);
    }

    #[test]
    fn twisted_quad_is_non_planar() {
        let m = Mesh::new(
            vec![
                DVec3::new(0., 0., 0.),
                DVec3::new(1., 0., 0.),
                DVec3::new(1., 1., 0.2),
                DVec3::new(0., 1., 0.),
            ],
            vec![vec![0, 1, 2, 3]],
        );
        let r = report(&m);
        assert_eq!(r.non_planar_faces.len(), 1);
        let (f, dev) = r.non_planar_faces[0];
        assert_eq!(f, 0);
        assert!(dev > 1e-2 && dev < 0.1, "{dev}");
        assert_eq!(r.open_edges.len(), 4);
        // A loose enough tolerance accepts it.
        let loose = m.check(&CheckOptions { planarity_rel: 0.1 });
        assert!(loose.non_planar_faces.is_empty());
    }

    #[test]
    fn repeated_vertex_and_sliver_are_degenerate() {
        let mut m = cube();
        m.faces[0] = vec![0, 3, 3, 2, 1];
        let r = report(&m);
        assert_eq!(r.degenerate_faces, vec![0], "{}", r.summary());
        assert!(r.is_closed(), "the loop edge 3-3 is not an edge");
        assert_eq!(r.edges, 12);

        let mut m = cube();
        m.faces.push(vec![0, 1, 0]);
        m.kinds.push(m.kinds[0]);
        assert_eq!(report(&m).degenerate_faces, vec![6]);

        let sliver = Mesh::new(
            vec![
                DVec3::new(0., 0., 0.),
                DVec3::new(1., 0., 0.),
                DVec3::new(0.5, 1e-13, 0.),
            ],
            vec![vec![0, 1, 2]],
        );
        assert_eq!(report(&sliver).degenerate_faces, vec![0]);
        let coincident = Mesh::new(vec![DVec3::ONE; 3], vec![vec![0, 1, 2]]);
        assert_eq!(report(&coincident).degenerate_faces, vec![0]);
    }

    #[test]
    fn broken_meshes_are_reported_without_panic() {
        let mut m = cube();
        m.faces.push(vec![0, 1, 99]);
        m.faces.push(vec![]);
        m.faces.push(vec![5]);
        m.positions.push(DVec3::new(f64::NAN, 0.0, 0.0));
        m.positions.push(DVec3::splat(3.0));
        m.faces.push(vec![8, 0, 1]);
        let r = report(&m);
        assert_eq!(r.out_of_range, vec![(6, 99)]);
        assert_eq!(r.non_finite_vertices, vec![8]);
        assert_eq!(r.unused_vertices, vec![9]);
        assert!(r.degenerate_faces.contains(&7) && r.degenerate_faces.contains(&8));
        assert!(!r.is_clean());
        let s = r.summary();
        assert!(s.contains("face 6 index 99"), "{s}");
        assert!(s.contains("unused vertices: 1"), "{s}");
        let empty = report(&Mesh::default());
        assert!(empty.is_clean());
        assert_eq!(
            (empty.faces, empty.components, empty.euler_characteristic),
            (0, 0, 0)
        );
    }

    #[test]
    fn two_cubes_are_two_components() {
        let a = cube();
        let b = cube().translated(DVec3::splat(3.0));
        let mut positions = a.positions.clone();
        positions.extend(&b.positions);
        let mut faces = a.faces.clone();
        faces.extend(b.faces.iter().map(|f| f.iter().map(|v| v + 8).collect()));
        let r = report(&Mesh::new(positions, faces));
        assert!(r.is_clean());
        assert_eq!((r.components, r.euler_characteristic), (2, 4));
        assert!((r.volume - 2.0).abs() < 1e-12);
    }

    #[test]
    fn report_serializes_to_json() {
        let r = report(&cube());
        let json = serde_json::to_string(&r).expect("serializable");
        assert!(json.contains("\"open_edges\":[]"), "{json}");
    }

    fn shared(name: &str) -> std::path::PathBuf {
        Path::new("../shared/meshes").join(name)
    }

    #[test]
    fn spot_control_mesh_is_closed_but_not_planar() {
        let m = read_obj(&shared("spot_control_mesh.obj")).unwrap_or_else(|e| panic!("{e}"));
        let r = report(&m);
        assert!(!r.non_planar_faces.is_empty(), "{}", r.summary());
        assert!(
            r.non_planar_faces
                .iter()
                .all(|&(f, _)| m.faces[f].len() >= 4)
        );
        assert!(r.is_closed(), "{}", r.summary());
        assert!(r.degenerate_faces.is_empty(), "{}", r.summary());
        assert!(r.out_of_range.is_empty() && r.non_finite_vertices.is_empty());
        assert_eq!((r.components, r.euler_characteristic), (1, 2));
        assert!(r.volume > 0.0);
    }

    #[test]
    fn shared_meshes_are_closed_genus_zero() {
        for name in [
            "cube.obj",
            "icosphere1.obj",
            "icosphere2.obj",
            "fuze.obj",
            "spot_quadrangulated.obj",
        ] {
            let m = read_obj(&shared(name)).unwrap_or_else(|e| panic!("{e}"));
            let r = report(&m);
            assert!(r.is_closed(), "{name}: {}", r.summary());
            assert!(r.degenerate_faces.is_empty(), "{name}: {}", r.summary());
            assert_eq!((r.components, r.euler_characteristic), (1, 2), "{name}");
            assert!(r.volume > 0.0, "{name}");
            if m.faces.iter().all(|f| f.len() == 3) {
                assert!(r.is_clean(), "{name}: {}", r.summary());
            }
        }
    }
}
