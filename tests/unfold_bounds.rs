//! Hostile meshes end in bounded time with a checked net or a clear error (issue 10): a cube
//! with one vertex pulled far out, a cube at 1e200, one face of 300,000 corners, a prism with
//! 1000-gon caps, the time limit. The meshes are built here, not shipped. The time bounds are
//! generous (a slow shared CI machine); the runs take well under a second to a few seconds.

mod common;
mod harness;

use common::net_check::*;
use glam::DVec3;
use std::time::{Duration, Instant};
use wovenfold::Mesh;
use wovenfold::unfold::{self, UnfoldError, UnfoldOptions, Unfolding};

/// Longest a hostile run may take here.
const BOUND: Duration = Duration::from_secs(60);

fn timed(mesh: &Mesh, opts: &UnfoldOptions) -> (Result<Unfolding, UnfoldError>, Duration) {
    let t = Instant::now();
    let u = unfold::unfold(mesh, opts);
    (u, t.elapsed())
}

fn check(u: &Unfolding, what: &str) {
    assert_isometric(&u.mesh, &u.net, 1e-9);
    assert_forest(&u.mesh, &u.net);
    assert_eq!(u.overlaps, 0, "{what}: overlaps");
    let area = max_overlap_area(&u.net);
    assert!(area < 1e-4, "{what}: overlap area {area:e} mm^2");
    wovenfold::net::validate(&u.net).unwrap_or_else(|e| panic!("{what}: {e}"));
}

/// A cube of side `s` with its vertex 6 (top corner) moved to height `z`.
fn pulled_cube(s: f64, z: f64) -> Mesh {
    let mut m = Mesh::cube(s);
    let top = m
        .positions
        .iter()
        .position(|p| *p == DVec3::splat(s))
        .expect("corner");
    m.positions[top].z = z;
    m
}

#[test]
fn a_cube_with_a_vertex_pulled_far_out_unfolds_in_seconds() {
    for z in [1e4, 1e5] {
        let m = pulled_cube(100.0, z);
        let (u, t) = timed(&m, &UnfoldOptions::default());
        let u = u.unwrap_or_else(|e| panic!("z = {z}: {e}"));
        assert!(t < BOUND, "z = {z}: {t:?}");
        check(&u, &format!("z = {z}"));
    }
    // Beyond 1e5 mm the mesh is refused with its size (the CLI's --size scales it).
    let (u, t) = timed(&pulled_cube(100.0, 999_999.0), &UnfoldOptions::default());
    assert!(t < BOUND);
    let e = u.unwrap_err().to_string();
    assert!(e.contains("largest side") && e.contains("1e5"), "{e}");
    // Scaled to 150 mm, the same shape unfolds.
    let m = pulled_cube(100.0, 999_999.0);
    let (lo, hi) = m.bounds().unwrap();
    let m = m.scaled(150.0 / (hi - lo).max_element());
    let (u, t) = timed(&m, &UnfoldOptions::default());
    assert!(t < BOUND, "{t:?}");
    check(&u.unwrap(), "z = 999999 scaled");
}

#[test]
fn a_cube_at_1e200_is_refused_quickly() {
    let m = Mesh::cube(1e200);
    let (u, t) = timed(&m, &UnfoldOptions::default());
    assert!(t < Duration::from_secs(5), "{t:?}");
    assert!(matches!(u, Err(UnfoldError::Extent { .. })), "{u:?}");
}

#[test]
fn the_cli_ends_pathological_cubes_in_seconds() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let obj = |m: &Mesh| wovenfold::mesh::obj::write_obj(&[("m", m)], "test");
    // (file, mesh, --size, exit code): taken as mm, a 1e5 mm or 1e200 mm mesh is refused with
    // its size; scaled, the pulled cubes unfold.
    let cases = [
        (
            "z1e5.obj",
            obj(&pulled_cube(100.0, 1e5)),
            None,
            2,
            "mesh size",
        ),
        (
            "z1e5.obj",
            obj(&pulled_cube(100.0, 1e5)),
            Some("150"),
            0,
            "",
        ),
        (
            "z999999.obj",
            obj(&pulled_cube(100.0, 999_999.0)),
            Some("150"),
            0,
            "",
        ),
        ("big.obj", obj(&Mesh::cube(1e200)), None, 2, "1e200"),
    ];
    for (name, text, size, code, needle) in &cases {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        let p = p.to_str().unwrap().to_string();
        let mut args = vec!["unfold", "--mesh", &p, "-o", "n.json", "--obj", "n.obj"];
        if let Some(s) = size {
            args.extend(["--size", s]);
        }
        let t = Instant::now();
        let r = harness::run_in(
            &args,
            Some(d),
            harness::Sink::Capture,
            harness::Sink::Capture,
        );
        assert!(t.elapsed() < BOUND, "{name}: {:?}", t.elapsed());
        if *code == 2 {
            harness::assert_input_error(&r, &args, &[needle, "out of range"]);
        } else {
            assert_eq!(r.code, Some(0), "{name}: {}", r.stderr);
        }
    }
}

/// A regular n-gon of radius r in the plane z = 0, counter-clockwise seen from +z.
fn ngon(n: usize, r: f64, z: f64) -> Vec<DVec3> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            DVec3::new(r * a.cos(), r * a.sin(), z)
        })
        .collect()
}

#[test]
fn one_face_of_300000_corners_unfolds_in_seconds() {
    let n = 300_000;
    let m = Mesh::new(ngon(n, 100.0, 0.0), vec![(0..n).collect()]);
    let opts = UnfoldOptions {
        tab_mm: 0.0,
        ..UnfoldOptions::default()
    };
    let (u, t) = timed(&m, &opts);
    let u = u.unwrap();
    assert!(t < BOUND, "{t:?}");
    assert_eq!(u.net.pieces.len(), 1);
    assert_eq!(u.net.pieces[0].faces[0].polygon.len(), n);
    check(&u, "300000-gon");
    // With tabs too (every edge is an open boundary edge here).
    let (u, t) = timed(&m, &UnfoldOptions::default());
    assert!(t < BOUND, "with tabs: {t:?}");
    assert_eq!(u.unwrap().overlaps, 0);
}

/// A prism: two n-gon caps (radius r) joined by n rectangles of height h.
fn prism(n: usize, r: f64, h: f64) -> Mesh {
    let mut pos = ngon(n, r, 0.0);
    pos.extend(ngon(n, r, h));
    let mut faces = vec![(0..n).rev().collect::<Vec<_>>(), (n..2 * n).collect()];
    for i in 0..n {
        let j = (i + 1) % n;
        faces.push(vec![i, j, n + j, n + i]);
    }
    Mesh::new(pos, faces)
}

#[test]
fn a_prism_with_1000_gon_caps_unfolds_in_seconds() {
    for n in [1000, 4000] {
        let m = prism(n, 60.0, 40.0);
        let (u, t) = timed(&m, &UnfoldOptions::default());
        let u = u.unwrap();
        assert!(t < BOUND, "n = {n}: {t:?}");
        check(&u, &format!("prism {n}"));
        assert!(
            u.net.pieces.len() <= 3,
            "n = {n}: {} pieces",
            u.net.pieces.len()
        );
    }
}

/// An icosphere-like mesh: an octahedron subdivided `k` times, projected onto a sphere.
fn sphere(k: usize, r: f64) -> Mesh {
    let mut pos = vec![
        DVec3::X,
        -DVec3::X,
        DVec3::Y,
        -DVec3::Y,
        DVec3::Z,
        -DVec3::Z,
    ];
    let mut tris: Vec<[usize; 3]> = vec![
        [0, 2, 4],
        [2, 1, 4],
        [1, 3, 4],
        [3, 0, 4],
        [2, 0, 5],
        [1, 2, 5],
        [3, 1, 5],
        [0, 3, 5],
    ];
    for _ in 0..k {
        let mut mid = std::collections::HashMap::new();
        let mut next = Vec::new();
        for t in &tris {
            let mut m = [0; 3];
            for i in 0..3 {
                let (a, b) = (t[i].min(t[(i + 1) % 3]), t[i].max(t[(i + 1) % 3]));
                m[i] = *mid.entry((a, b)).or_insert_with(|| {
                    pos.push(((pos[a] + pos[b]) * 0.5).normalize());
                    pos.len() - 1
                });
            }
            next.push([t[0], m[0], m[2]]);
            next.push([m[0], t[1], m[1]]);
            next.push([m[2], m[1], t[2]]);
            next.push([m[0], m[1], m[2]]);
        }
        tris = next;
    }
    Mesh::new(
        pos.into_iter().map(|p| p * r).collect(),
        tris.into_iter().map(|t| t.to_vec()).collect(),
    )
}

#[test]
fn the_time_limit_returns_the_best_net_so_far_with_a_note() {
    let m = sphere(5, 100.0); // 8192 faces
    let opts = UnfoldOptions {
        time_limit_s: Some(0.01),
        ..UnfoldOptions::default()
    };
    let (u, t) = timed(&m, &opts);
    let u = u.unwrap();
    assert!(t < BOUND, "{t:?}");
    assert!(u.timed_out);
    assert!(
        u.notes.iter().any(|n| n.contains("time limit")),
        "{:?}",
        u.notes
    );
    check(&u, "time limit");
    // Without a limit the search ends by its budget, and says nothing about time.
    let (u, _) = timed(&m, &UnfoldOptions::default());
    let u = u.unwrap();
    assert!(!u.timed_out);
    assert!(u.notes.is_empty(), "{:?}", u.notes);
}

/// A cube with a fin: a square standing out of the top face along one of its edges, so that
/// edge has three sides. The tabs used to index its "other side" out of bounds (a panic on
/// every mesh with non-manifold edges, found by the Blender survey). Now the net is whole and
/// checked, that edge gets no tab and is reported, every other cut edge keeps its tab.
#[test]
fn a_non_manifold_fin_unfolds_with_tabs_and_no_tab_on_the_fin_edge() {
    let mut m = Mesh::cube(40.0);
    let top: Vec<usize> = (0..m.positions.len())
        .filter(|&i| m.positions[i].z == 40.0 && m.positions[i].y == 0.0)
        .collect();
    assert_eq!(top.len(), 2, "the top front edge");
    let (a, b) = (top[0], top[1]);
    let n = m.positions.len();
    m.positions
        .push(m.positions[b] + DVec3::new(0.0, -30.0, 30.0));
    m.positions
        .push(m.positions[a] + DVec3::new(0.0, -30.0, 30.0));
    m.faces.push(vec![a, b, n, n + 1]);
    let m = Mesh::new(m.positions, m.faces);
    let (u, _) = timed(&m, &UnfoldOptions::default());
    let u = u.expect("unfolds");
    check(&u, "cube with a fin");
    assert_eq!(u.tabs.non_manifold, 1, "{:?}", u.tabs);
    let (pa, pb) = (m.positions[a], m.positions[b]);
    let topo = wovenfold::mesh::Topology::new(&u.mesh);
    let fin_edge = |e: usize| {
        let [x, y] = topo.edges[e].v.map(|v| u.mesh.positions[v]);
        (x == pa && y == pb) || (x == pb && y == pa)
    };
    assert_eq!((0..topo.edges.len()).filter(|&e| fin_edge(e)).count(), 1);
    for p in &u.net.pieces {
        assert!(
            p.tabs.iter().all(|t| !fin_edge(t.edge)),
            "a tab on the fin edge"
        );
    }
    assert_eq!(u.tabs.missing, 0, "{:?}", u.tabs);
}

/// A mesh whose face kinds do not match its faces (built by hand, a face pushed without its
/// kind) is refused with an error, not a panic.
#[test]
fn a_mesh_with_missing_face_kinds_is_refused() {
    let mut m = Mesh::cube(10.0);
    m.faces.push(vec![0, 1, 2]);
    let (u, _) = timed(&m, &UnfoldOptions::default());
    let e = u.expect_err("refused");
    assert!(
        matches!(e, UnfoldError::Kinds { faces: 7, kinds: 6 }),
        "{e}"
    );
}

/// Faces wound against their neighbours (common in meshes from the wild: the survey's truck
/// has 64 such edges) are turned first, so their edges can fold: a cube with two reversed
/// faces unfolds into one piece, as the consistent cube does, and the note says so.
#[test]
fn faces_wound_the_wrong_way_are_turned_and_fold() {
    let mut m = Mesh::cube(40.0);
    m.faces[1].reverse();
    m.faces[4].reverse();
    let (u, _) = timed(&m, &UnfoldOptions::default());
    let u = u.expect("unfolds");
    check(&u, "cube with two reversed faces");
    assert_eq!(u.net.pieces.len(), 1);
    assert!(
        u.notes.iter().any(|n| n.starts_with("2 faces were wound")),
        "{:?}",
        u.notes
    );
    let topo = wovenfold::mesh::Topology::new(&u.mesh);
    assert!(topo.edges.iter().all(|e| e.is_manifold_consistent()));
}
