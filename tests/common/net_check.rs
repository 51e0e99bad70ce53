//! Independent checks of a net against its mesh, written apart from the unfolder so that they
//! can catch its mistakes: isometry, forest structure, folding back to 3D, overlaps (by polygon
//! clipping with i_overlay, not the unfolder's triangle test), cut pairing and the saddle rule.

use glam::{DMat3, DVec2, DVec3};
use i_overlay::core::{fill_rule::FillRule, overlay_rule::OverlayRule};
use i_overlay::float::single::SingleFloatOverlay;
use i_overlay::i_shape::float::area::Area;
use std::collections::{HashMap, HashSet};
use wovenfold::mesh::{Mesh, Topology};
use wovenfold::net::{FoldKind, Net};
use wovenfold::unfold::Unfolding;

/// Largest intersection area (mm^2) the clipping check accepts between two shapes: contact is
/// judged with a 1e-6 mm depth tolerance (unfold::overlap::OVERLAP_EPS_MM), so a touching pair
/// may share a sliver up to that deep along an edge of up to 100 mm, and i_overlay snaps to a
/// grid of about 5e-7 mm. Anything larger is a real overlap.
pub const MAX_SLIVER_MM2: f64 = 1e-4;

/// Runs every check of this module on an unfolding: isometric faces (1e-9), a forest of
/// folds, the saddle rule, paired cuts whose tab count matches the report, no overlap beyond
/// [`MAX_SLIVER_MM2`] (and none reported), and folding back within 1e-6 mm.
#[track_caller]
pub fn check_net(u: &Unfolding, what: &str) {
    assert_isometric(&u.mesh, &u.net, 1e-9);
    assert_forest(&u.mesh, &u.net);
    assert_saddle_rule(&u.mesh, &u.net);
    let missing = assert_cuts(&u.mesh, &u.net);
    assert_eq!(
        missing,
        u.tabs.missing + u.tabs.short,
        "{what}: missing tabs reported"
    );
    let area = max_overlap_area(&u.net);
    assert!(area < MAX_SLIVER_MM2, "{what}: overlap area {area:e} mm^2");
    assert_eq!(u.overlaps, 0, "{what}: overlaps");
    let err = fold_back_error(&u.mesh, &u.net);
    assert!(err < 1e-6, "{what}: folding back is {err:e} mm off");
}

/// Every face appears once and its net polygon is congruent to the 3D face: edge lengths and
/// corner angles agree within `rel` (relative to the face's longest edge / to pi).
pub fn assert_isometric(mesh: &Mesh, net: &Net, rel: f64) {
    let mut seen = vec![false; mesh.faces.len()];
    for p in &net.pieces {
        for f in &p.faces {
            assert!(!seen[f.face], "face {} appears twice", f.face);
            seen[f.face] = true;
            let p3 = mesh.face_points(f.face);
            let p2 = &f.polygon;
            assert_eq!(p2.len(), p3.len(), "face {} vertex count", f.face);
            let n = p3.len();
            let scale = (0..n)
                .map(|i| p3[i].distance(p3[(i + 1) % n]))
                .fold(0.0, f64::max);
            for i in 0..n {
                let (j, k) = ((i + 1) % n, (i + n - 1) % n);
                let l3 = p3[i].distance(p3[j]);
                let l2 = p2[i].distance(p2[j]);
                assert!(
                    (l3 - l2).abs() <= rel * scale,
                    "face {} edge {i}: {l3} vs {l2}",
                    f.face
                );
                // atan2 forms: exact near 0 and pi, unlike acos.
                let (u3, v3) = (p3[k] - p3[i], p3[j] - p3[i]);
                let a3 = u3.cross(v3).length().atan2(u3.dot(v3));
                let (u2, v2) = (p2[k] - p2[i], p2[j] - p2[i]);
                let a2 = u2.perp_dot(v2).abs().atan2(u2.dot(v2));
                assert!(
                    (a3 - a2).abs() <= rel * std::f64::consts::PI,
                    "face {} angle {i}",
                    f.face
                );
            }
            // Seen from the outside: counter-clockwise in the net.
            let area2: f64 = (0..n).map(|i| p2[i].perp_dot(p2[(i + 1) % n])).sum();
            assert!(area2 > 0.0, "face {} is mirrored in the net", f.face);
        }
    }
    assert!(
        seen.iter().all(|&s| s),
        "some faces are missing from the net"
    );
}

/// Folds join faces that share the edge in 3D; within each piece they form a spanning tree.
pub fn assert_forest(mesh: &Mesh, net: &Net) {
    let topo = Topology::new(mesh);
    let piece_of: HashMap<usize, usize> = net
        .pieces
        .iter()
        .flat_map(|p| p.faces.iter().map(move |f| (f.face, p.id)))
        .collect();
    let mut parent: Vec<usize> = (0..mesh.faces.len()).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for f in &net.folds {
        let e = &topo.edges[f.edge];
        let faces: HashSet<usize> = e.uses.iter().map(|u| u.face).collect();
        assert_eq!(e.uses.len(), 2, "fold {} is not a manifold edge", f.edge);
        assert!(
            faces.contains(&f.faces[0]) && faces.contains(&f.faces[1]),
            "fold {} faces",
            f.edge
        );
        assert_eq!(piece_of[&f.faces[0]], f.piece);
        assert_eq!(piece_of[&f.faces[1]], f.piece);
        let (a, b) = (find(&mut parent, f.faces[0]), find(&mut parent, f.faces[1]));
        assert_ne!(a, b, "folds form a cycle at edge {}", f.edge);
        parent[a] = b;
    }
    // One tree per piece: faces - folds = pieces, and each piece is connected.
    assert_eq!(mesh.faces.len() - net.folds.len(), net.pieces.len());
    for p in &net.pieces {
        let r = find(&mut parent, p.faces[0].face);
        for f in &p.faces {
            assert_eq!(
                find(&mut parent, f.face),
                r,
                "piece {} is not connected",
                p.id
            );
        }
    }
}

/// Every cut edge appears exactly twice (same id, different faces or sides), every mesh edge is
/// either a fold or a cut, and at most one tab stands on each cut edge.
pub fn assert_cuts(mesh: &Mesh, net: &Net) -> usize {
    let topo = Topology::new(mesh);
    let mut count = vec![0usize; topo.edges.len()];
    for c in &net.cuts {
        count[c.edge] += 1;
    }
    let folds: HashSet<usize> = net.folds.iter().map(|f| f.edge).collect();
    for (e, &n) in count.iter().enumerate() {
        if folds.contains(&e) {
            assert_eq!(n, 0, "edge {e} is both fold and cut");
        } else {
            assert_eq!(n, topo.edges[e].uses.len(), "edge {e} cut sides");
        }
    }
    let mut tabs = HashMap::new();
    for p in &net.pieces {
        for t in &p.tabs {
            *tabs.entry(t.edge).or_insert(0) += 1;
            assert!(count[t.edge] > 0, "tab on edge {} which is not cut", t.edge);
        }
    }
    assert!(tabs.values().all(|&n| n == 1), "an edge has two tabs");
    // Missing tabs.
    (0..count.len())
        .filter(|&e| count[e] == 2 && !tabs.contains_key(&e))
        .count()
}

/// Largest intersection area (mm^2) between any two shapes (faces and tabs) of a piece, by
/// polygon clipping.
pub fn max_overlap_area(net: &Net) -> f64 {
    let mut worst: f64 = 0.0;
    for p in &net.pieces {
        let shapes: Vec<Vec<[f64; 2]>> = p
            .faces
            .iter()
            .map(|f| &f.polygon)
            .chain(p.tabs.iter().map(|t| &t.polygon))
            .map(|poly| poly.iter().map(|q| [q.x, q.y]).collect())
            .collect();
        let boxes: Vec<(DVec2, DVec2)> = shapes
            .iter()
            .map(|s| {
                s.iter().fold(
                    (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
                    |(lo, hi), q| (lo.min(DVec2::from(*q)), hi.max(DVec2::from(*q))),
                )
            })
            .collect();
        for i in 0..shapes.len() {
            for j in i + 1..shapes.len() {
                let (a, b) = (boxes[i], boxes[j]);
                if a.1.x <= b.0.x || b.1.x <= a.0.x || a.1.y <= b.0.y || b.1.y <= a.0.y {
                    continue;
                }
                let r = shapes[i].overlay(&shapes[j], OverlayRule::Intersect, FillRule::NonZero);
                let area: f64 = r.iter().map(|s| s.area()).sum::<f64>().abs();
                worst = worst.max(area);
            }
        }
    }
    worst
}

/// Folds every piece back to 3D from its root face using only the net's fold lines, angles and
/// mountain/valley kinds, and returns the largest distance (mm) from the mesh after the best
/// rigid placement of the root face.
pub fn fold_back_error(mesh: &Mesh, net: &Net) -> f64 {
    let mut worst: f64 = 0.0;
    let poly_of: HashMap<usize, &Vec<DVec2>> = net
        .pieces
        .iter()
        .flat_map(|p| p.faces.iter().map(|f| (f.face, &f.polygon)))
        .collect();
    for p in &net.pieces {
        let root = p.faces[0].face;
        // The rigid map that takes the root's net polygon (z = 0, outside up) onto its 3D face.
        let frame2 = |poly: &[DVec2]| {
            let o = poly[0].extend(0.0);
            let ex = (poly[1] - poly[0]).normalize().extend(0.0);
            (o, DMat3::from_cols(ex, DVec3::Z.cross(ex), DVec3::Z))
        };
        let pts3 = mesh.face_points(root);
        let n3 = mesh.face_normal(root).expect("planar face");
        let ex3 = (pts3[1] - pts3[0]).normalize();
        let m3 = DMat3::from_cols(ex3, n3.cross(ex3), n3);
        let (o2, m2) = frame2(poly_of[&root]);
        let root_map = move |q: DVec3| pts3[0] + m3 * (m2.transpose() * (q - o2));
        // Breadth-first over the folds; each face carries a map net-3D -> world.
        type Map = Box<dyn Fn(DVec3) -> DVec3>;
        let mut maps: HashMap<usize, std::rc::Rc<Map>> = HashMap::new();
        maps.insert(root, std::rc::Rc::new(Box::new(root_map)));
        let mut queue = vec![root];
        while let Some(f) = queue.pop() {
            for fold in net
                .folds
                .iter()
                .filter(|x| x.piece == p.id && x.faces.contains(&f))
            {
                let g = if fold.faces[0] == f {
                    fold.faces[1]
                } else {
                    fold.faces[0]
                };
                if maps.contains_key(&g) {
                    continue;
                }
                // Axis with the parent on its left: the fold's a -> b follows faces[0]'s loop.
                let (a, b) = if fold.faces[0] == f {
                    (fold.a, fold.b)
                } else {
                    (fold.b, fold.a)
                };
                let axis = (b - a).normalize().extend(0.0);
                let phi = fold.angle_deg.to_radians()
                    * if fold.kind == FoldKind::Mountain {
                        1.0
                    } else {
                        -1.0
                    };
                let rot = DMat3::from_axis_angle(axis, phi);
                let a3 = a.extend(0.0);
                let parent = maps[&f].clone();
                let map: Map = Box::new(move |q: DVec3| parent(a3 + rot * (q - a3)));
                maps.insert(g, std::rc::Rc::new(map));
                queue.push(g);
            }
        }
        for f in &p.faces {
            let map = &maps[&f.face];
            for (i, q) in f.polygon.iter().enumerate() {
                let world = map(q.extend(0.0));
                let d = world.distance(mesh.positions[mesh.faces[f.face][i]]);
                worst = worst.max(d);
            }
        }
    }
    worst
}

/// At every interior vertex whose angle sum exceeds 360 degrees, at least
/// ceil(sum / 360) incident edges are cut.
pub fn assert_saddle_rule(mesh: &Mesh, net: &Net) {
    let topo = Topology::new(mesh);
    let sums = mesh.angle_sums();
    let folds: HashSet<usize> = net.folds.iter().map(|f| f.edge).collect();
    let mut cuts = vec![0usize; mesh.positions.len()];
    for (id, e) in topo.edges.iter().enumerate() {
        if !folds.contains(&id) {
            cuts[e.v[0]] += 1;
            cuts[e.v[1]] += 1;
        }
    }
    for (v, &s) in sums.iter().enumerate() {
        if s > std::f64::consts::TAU + 1e-9 {
            let need = (s / std::f64::consts::TAU - 1e-9).ceil() as usize;
            assert!(
                cuts[v] >= need,
                "saddle vertex {v} (sum {:.3} deg) has {} cuts, needs {need}",
                s.to_degrees(),
                cuts[v]
            );
        }
    }
}
