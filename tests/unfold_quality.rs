//! Unfolding quality (issue 12): coplanar neighbours are merged and never cut, a subdivided
//! open box unfolds into one piece cut only along the box's edges, every piece fits the sheet,
//! the shared meshes need no more pieces than the Blender baseline of
//! `../shared/meshes/SOURCES.md`, and the search is deterministic. Every net is also checked by
//! the independent routines of tests/common/net_check.rs.

mod common;

use common::net_check::*;
use common::{SHARED_BASELINE as SHARED, shared_mesh as mesh};
use glam::DVec3;
use std::collections::HashMap;
use wovenfold::mesh::{Mesh, Topology};
use wovenfold::unfold::coplanar::{COPLANAR_DEG, merge_coplanar};
use wovenfold::unfold::geom2::convex_hull;
use wovenfold::unfold::{self, UnfoldOptions, Unfolding, compact};

/// The shared net checks, and no glue tab on an open-boundary edge.
fn check_all(u: &Unfolding, what: &str) {
    check_net(u, what);
    // No glue tab on an open-boundary edge (one side only: nothing to glue it to).
    let topo = Topology::new(&u.mesh);
    for p in &u.net.pieces {
        for t in &p.tabs {
            assert!(
                topo.edges[t.edge].uses.len() >= 2,
                "{what}: tab on open edge {}",
                t.edge
            );
        }
    }
}

/// Cut edges between faces whose normals differ by less than [`COPLANAR_DEG`].
fn coplanar_cuts(u: &Unfolding) -> usize {
    let topo = Topology::new(&u.mesh);
    let mut edges: Vec<usize> = u
        .net
        .cuts
        .iter()
        .map(|c| c.edge)
        .filter(|&e| {
            let ed = &topo.edges[e];
            ed.is_manifold_consistent() && {
                let (f, g) = (ed.uses[0].face, ed.uses[1].face);
                match (u.mesh.face_normal(f), u.mesh.face_normal(g)) {
                    (Some(a), Some(b)) => a.angle_between(b) < COPLANAR_DEG.to_radians(),
                    _ => false,
                }
            }
        })
        .collect();
    edges.sort_unstable();
    edges.dedup();
    edges.len()
}

/// Nothing left to merge: merging the unfolded mesh's faces again changes nothing.
fn assert_merged(u: &Unfolding, what: &str) {
    let (again, m) = merge_coplanar(&u.mesh);
    assert_eq!(m.groups(), 0, "{what}: {} more merges possible", m.groups());
    assert_eq!(again.faces.len(), u.mesh.faces.len());
}

/// A box of side `k` cells of `cell` mm, without its top, every side an k x k grid of quads
/// (split into two triangles each when `split`).
fn open_box(k: usize, cell: f64, split: bool) -> Mesh {
    let mut index: HashMap<[usize; 3], usize> = HashMap::new();
    let mut pos = Vec::new();
    let mut vid = |p: [usize; 3]| {
        *index.entry(p).or_insert_with(|| {
            pos.push(DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64) * cell);
            pos.len() - 1
        })
    };
    // (origin, u, v) with u x v the outward normal.
    let sides: [([usize; 3], [usize; 3], [usize; 3]); 5] = [
        ([0, 0, 0], [0, 1, 0], [1, 0, 0]), // bottom, -z
        ([0, 0, 0], [1, 0, 0], [0, 0, 1]), // front, -y
        ([0, k, 0], [0, 0, 1], [1, 0, 0]), // back, +y
        ([0, 0, 0], [0, 0, 1], [0, 1, 0]), // left, -x
        ([k, 0, 0], [0, 1, 0], [0, 0, 1]), // right, +x
    ];
    let mut faces = Vec::new();
    for (o, u, v) in sides {
        let p = |a: usize, b: usize| [0, 1, 2].map(|i| o[i] + a * u[i] + b * v[i]);
        for a in 0..k {
            for b in 0..k {
                let q = [p(a, b), p(a + 1, b), p(a + 1, b + 1), p(a, b + 1)].map(&mut vid);
                if split {
                    faces.push(vec![q[0], q[1], q[2]]);
                    faces.push(vec![q[0], q[2], q[3]]);
                } else {
                    faces.push(q.to_vec());
                }
            }
        }
    }
    Mesh::new(pos, faces)
}

#[test]
fn a_subdivided_open_box_is_one_piece_cut_along_its_edges() {
    for (k, split) in [(3, false), (4, false), (4, true), (5, true)] {
        let what = format!("k = {k}, split = {split}");
        let side = 40.0;
        let m = open_box(k, side / k as f64, split);
        let u = unfold::unfold(&m, &UnfoldOptions::default()).unwrap();
        assert_eq!(u.net.pieces.len(), 1, "{what}");
        assert_eq!(u.mesh.faces.len(), 5, "{what}: sides merged");
        assert_eq!(u.merged.groups(), 5, "{what}");
        assert_eq!(u.merged.faces(), m.faces.len(), "{what}");
        check_all(&u, &what);
        assert_merged(&u, &what);
        // Every cut runs along one of the box's edges: both ends share two coordinates that
        // are 0 or the side.
        let topo = Topology::new(&u.mesh);
        let extreme = |x: f64| x.abs() < 1e-9 || (x - side).abs() < 1e-9;
        for c in &u.net.cuts {
            let [a, b] = topo.edges[c.edge].v.map(|v| u.mesh.positions[v]);
            let along = (0..3)
                .filter(|&i| extreme(a[i]) && (a[i] - b[i]).abs() < 1e-9)
                .count();
            assert!(along >= 2, "{what}: cut {a} - {b} crosses a side");
        }
        assert_eq!(coplanar_cuts(&u), 0, "{what}");
    }
}

/// A torus (radii `big`, `small`) of `n` x `m` planar quads, each split into two coplanar
/// triangles.
fn split_torus(n: usize, m: usize, big: f64, small: f64) -> Mesh {
    let mut pos = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let (t, p) = (
                std::f64::consts::TAU * i as f64 / n as f64,
                std::f64::consts::TAU * j as f64 / m as f64,
            );
            let r = big + small * p.cos();
            pos.push(DVec3::new(r * t.cos(), r * t.sin(), small * p.sin()));
        }
    }
    let id = |i: usize, j: usize| (i % n) * m + (j % m);
    let mut faces = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let q = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
            faces.push(vec![q[0], q[1], q[2]]);
            faces.push(vec![q[0], q[2], q[3]]);
        }
    }
    Mesh::new(pos, faces)
}

#[test]
fn quad_diagonals_of_a_split_torus_are_never_cut() {
    // 9 quads around the tube: no ring of quads is horizontal (with an even count the top and
    // bottom rings are flat annuli, which merge into larger faces and must be cut once).
    let m = split_torus(20, 9, 60.0, 20.0);
    let u = unfold::unfold(&m, &UnfoldOptions::default()).unwrap();
    assert_eq!(
        u.mesh.faces.len(),
        180,
        "every triangle pair merged back into its quad"
    );
    assert!(u.mesh.faces.iter().all(|f| f.len() == 4));
    assert_eq!(coplanar_cuts(&u), 0);
    check_all(&u, "torus");
    assert_merged(&u, "torus");
}

#[test]
fn a_flat_open_sheet_is_one_face_without_slits() {
    // A 24 x 24 grid of triangles in a plane: one face, one piece, no cut inside.
    let n = 24;
    let mut pos = Vec::new();
    for y in 0..=n {
        for x in 0..=n {
            pos.push(DVec3::new(x as f64 * 5.0, y as f64 * 5.0, 0.0));
        }
    }
    let id = |x: usize, y: usize| y * (n + 1) + x;
    let mut faces = Vec::new();
    for y in 0..n {
        for x in 0..n {
            faces.push(vec![id(x, y), id(x + 1, y), id(x + 1, y + 1)]);
            faces.push(vec![id(x, y), id(x + 1, y + 1), id(x, y + 1)]);
        }
    }
    let u = unfold::unfold(&Mesh::new(pos, faces), &UnfoldOptions::default()).unwrap();
    assert_eq!(u.net.pieces.len(), 1);
    assert_eq!(u.mesh.faces.len(), 1);
    // Only the outline (4 n open edges) is cut; there is nothing to fold.
    assert_eq!(u.net.cuts.len(), 4 * n);
    assert!(u.net.folds.is_empty());
    check_all(&u, "sheet");
}

/// Pieces reached on the shared meshes at 60 mm on A4 (the test below; the local search of
/// `unfold/local.rs`). Deterministic: a rise is a regression.
const REACHED: [usize; 6] = [1, 1, 1, 2, 2, 44];

/// A4's printable area (210 x 297 mm less 5 mm margins).
const A4_PRINTABLE: (f64, f64) = (200.0, 287.0);

#[test]
fn shared_meshes_fit_the_sheet_within_the_baseline_pieces() {
    // 60 mm models on A4 (the cube's one-piece cross, 180 x 240 mm, fits).
    let opts = UnfoldOptions {
        max_piece_mm: Some(A4_PRINTABLE),
        ..UnfoldOptions::default()
    };
    let mut total = 0;
    for ((name, baseline), reached) in SHARED.into_iter().zip(REACHED) {
        let u = unfold::unfold(&mesh(name, 60.0), &opts).unwrap();
        let pieces = u.net.pieces.len();
        println!("REACHED {name}: {pieces}");
        assert!(
            pieces <= baseline.min(reached),
            "{name}: {pieces} pieces (baseline {baseline}, reached before {reached})"
        );
        total += pieces;
        for p in 0..pieces {
            let hull = convex_hull(&u.net.piece_points(p));
            assert!(
                compact::fits(&hull, A4_PRINTABLE.0, A4_PRINTABLE.1),
                "{name}: piece {p} does not fit A4"
            );
        }
        check_all(&u, name);
        assert_merged(&u, name);
        assert!(!u.timed_out, "{name}");
    }
    assert!(total <= REACHED.iter().sum(), "{total} pieces in total");
}

/// Pieces reached on the shared meshes at 150 mm without a piece limit, the setting of the
/// Blender baseline (SOURCES.md, docs/unfolding.md).
const REACHED_150: [usize; 6] = [1, 1, 1, 2, 2, 37];

#[test]
fn shared_meshes_need_at_most_half_of_blenders_pieces() {
    let mut total = 0;
    for ((name, baseline), reached) in SHARED.into_iter().zip(REACHED_150) {
        let u = unfold::unfold(&mesh(name, 150.0), &UnfoldOptions::default()).unwrap();
        let pieces = u.net.pieces.len();
        println!("REACHED_150 {name}: {pieces}");
        assert!(
            pieces <= baseline.min(reached),
            "{name}: {pieces} pieces (baseline {baseline}, reached before {reached})"
        );
        assert!(!u.timed_out, "{name}");
        total += pieces;
    }
    // Blender's total is 100 to 102 (66-68 on spot_quadrangulated): at most half of it.
    let blender: usize = SHARED.iter().map(|s| s.1).sum();
    assert!(
        2 * total <= blender,
        "{total} pieces in total (Blender {blender})"
    );
    assert!(total <= REACHED_150.iter().sum(), "{total} pieces in total");
}

#[test]
fn pieces_larger_than_the_sheet_are_split_not_allowed() {
    // A 150 mm cube on A4: no two faces fit side by side (300 x 150 mm > 287 x 200), so every
    // face is its own piece, and each fits.
    let u = unfold::unfold(
        &Mesh::cube(150.0),
        &UnfoldOptions {
            max_piece_mm: Some(A4_PRINTABLE),
            ..UnfoldOptions::default()
        },
    )
    .unwrap();
    assert_eq!(u.net.pieces.len(), 6);
    check_all(&u, "150 mm cube on A4");
    // Without the limit it is one cross.
    let u = unfold::unfold(&Mesh::cube(150.0), &UnfoldOptions::default()).unwrap();
    assert_eq!(u.net.pieces.len(), 1);
}

#[test]
fn the_search_is_deterministic_whatever_the_threads() {
    let m = mesh("fuze", 150.0);
    let a = unfold::unfold(&m, &UnfoldOptions::default()).unwrap();
    let b = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| unfold::unfold(&m, &UnfoldOptions::default()).unwrap());
    assert_eq!(a.net.to_json(), b.net.to_json());
    assert!(!a.timed_out && a.notes.is_empty());
    // Another seed is another search (and still a checked net).
    let c = unfold::unfold(
        &m,
        &UnfoldOptions {
            seed: 7,
            ..UnfoldOptions::default()
        },
    )
    .unwrap();
    check_all(&c, "fuze seed 7");
}

// ---------------------------------------------------------------------------------------------
// A varied local set beyond the shared meshes (generated, nothing copied into the repository).

/// A torus of `n` x `m` planar quads (radii `big`, `small`), as quads or each split into two
/// coplanar triangles.
fn torus(n: usize, m: usize, big: f64, small: f64, split: bool) -> Mesh {
    let t = split_torus(n, m, big, small);
    if split {
        return t;
    }
    let faces = t
        .faces
        .chunks(2)
        .map(|p| vec![p[0][0], p[0][1], p[0][2], p[1][2]])
        .collect();
    Mesh::new(t.positions, faces)
}

/// Deterministic noise in [-1, 1) from an integer (SplitMix64).
fn noise(i: u64) -> f64 {
    let mut r = unfold::SplitMix::new(i.wrapping_mul(0x2545_F491_4F6C_DD1D));
    2.0 * r.next_f64() - 1.0
}

/// An icosphere of radius `r` subdivided `levels` times (20 * 4^levels triangles), every vertex
/// moved radially by up to `noise_rel` of the radius.
fn noisy_sphere(levels: usize, r: f64, noise_rel: f64) -> Mesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut pos: Vec<DVec3> = [
        (-1., t, 0.),
        (1., t, 0.),
        (-1., -t, 0.),
        (1., -t, 0.),
        (0., -1., t),
        (0., 1., t),
        (0., -1., -t),
        (0., 1., -t),
        (t, 0., -1.),
        (t, 0., 1.),
        (-t, 0., -1.),
        (-t, 0., 1.),
    ]
    .iter()
    .map(|&(x, y, z)| DVec3::new(x, y, z).normalize())
    .collect();
    let mut faces: Vec<[usize; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels {
        let mut mid: HashMap<(usize, usize), usize> = HashMap::new();
        let mut m = |a: usize, b: usize, pos: &mut Vec<DVec3>| {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                pos.push(((pos[a] + pos[b]) * 0.5).normalize());
                pos.len() - 1
            })
        };
        let mut next = Vec::with_capacity(faces.len() * 4);
        for [a, b, c] in faces {
            let (ab, bc, ca) = (m(a, b, &mut pos), m(b, c, &mut pos), m(c, a, &mut pos));
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    let pos = pos
        .iter()
        .enumerate()
        .map(|(i, p)| *p * r * (1.0 + noise_rel * noise(i as u64)))
        .collect();
    Mesh::new(pos, faces.into_iter().map(|f| f.to_vec()).collect())
}

/// An open, wavy `n` x `n` triangulated sheet with a fin of `n / 2` triangle pairs standing on
/// its middle row, so that the fin's base edges join three faces (non-manifold).
fn finned_sheet(n: usize, cell: f64) -> Mesh {
    let mut pos = Vec::new();
    for y in 0..=n {
        for x in 0..=n {
            let (fx, fy) = (x as f64, y as f64);
            let z = 0.15 * n as f64 * (0.3 * fx).sin() * (0.23 * fy).cos()
                + 0.2 * noise((y * (n + 1) + x) as u64);
            pos.push(DVec3::new(fx, fy, z) * cell);
        }
    }
    let id = |x: usize, y: usize| y * (n + 1) + x;
    let mut faces = Vec::new();
    for y in 0..n {
        for x in 0..n {
            faces.push(vec![id(x, y), id(x + 1, y), id(x + 1, y + 1)]);
            faces.push(vec![id(x, y), id(x + 1, y + 1), id(x, y + 1)]);
        }
    }
    // The fin: above the edges (x, n/2) - (x + 1, n/2) for x in n/4 .. 3n/4.
    let y = n / 2;
    let base = pos.len();
    let (x0, x1) = (n / 4, 3 * n / 4);
    for x in x0..=x1 {
        let p = pos[id(x, y)];
        pos.push(p + DVec3::new(0.0, 0.0, 3.0 * cell));
    }
    for x in x0..x1 {
        let top = |k: usize| base + (k - x0);
        faces.push(vec![id(x, y), top(x + 1), id(x + 1, y)]);
        faces.push(vec![id(x, y), top(x), top(x + 1)]);
    }
    Mesh::new(pos, faces)
}

/// The local set: (name, mesh, pieces before the local search of issue 12 / Blender where known).
fn local_set() -> Vec<(&'static str, Mesh)> {
    vec![
        ("torus_quads_4608", torus(96, 48, 90.0, 30.0, false)),
        ("torus_split_9216", torus(96, 48, 90.0, 30.0, true)),
        ("finned_sheet", finned_sheet(40, 4.0)),
        ("open_box_k8", open_box(8, 5.0, true)),
        ("noisy_sphere_20480", noisy_sphere(5, 75.0, 0.02)),
    ]
}

/// Prints pieces and time for the shared meshes (150 mm, no piece limit, as in SOURCES.md) and
/// the local set: `cargo test --release --test unfold_quality -- --ignored --nocapture`.
#[test]
#[ignore]
fn measure() {
    let restarts = std::env::var("RESTARTS")
        .ok()
        .and_then(|r| r.parse().ok())
        .unwrap_or(unfold::DEFAULT_RESTARTS);
    let opts = UnfoldOptions {
        restarts,
        ..UnfoldOptions::default()
    };
    let mut all: Vec<(String, Mesh)> = SHARED
        .iter()
        .map(|(n, _)| (n.to_string(), mesh(n, 150.0)))
        .collect();
    all.extend(local_set().into_iter().map(|(n, m)| (n.to_string(), m)));
    for (name, m) in all {
        let t = std::time::Instant::now();
        let u = unfold::unfold(&m, &opts).unwrap();
        let ms = t.elapsed().as_secs_f64() * 1e3;
        println!(
            "MEASURE {name}: faces {} -> {}, pieces {}, {ms:.1} ms, overlaps {}",
            m.faces.len(),
            u.mesh.faces.len(),
            u.net.pieces.len(),
            u.overlaps
        );
    }
}

/// Pieces reached on the local set (default options): (before the local search, reached).
const LOCAL_REACHED: [(&str, usize, usize); 5] = [
    ("torus_quads_4608", 27, 11),
    ("torus_split_9216", 27, 11),
    ("finned_sheet", 36, 27),
    ("open_box_k8", 1, 1),
    ("noisy_sphere_20480", 226, 158),
];

fn local_case(k: usize) -> usize {
    let (name, m) = local_set().swap_remove(k);
    let (n, before, reached) = LOCAL_REACHED[k];
    assert_eq!(name, n);
    let u = unfold::unfold(&m, &UnfoldOptions::default()).unwrap();
    let pieces = u.net.pieces.len();
    println!("REACHED {name}: {pieces}");
    assert!(
        pieces <= before.min(reached),
        "{name}: {pieces} pieces (before {before}, reached {reached})"
    );
    assert!(!u.timed_out, "{name}");
    check_all(&u, name);
    assert_merged(&u, name);
    pieces
}

#[test]
fn a_genus_one_torus_needs_fewer_pieces_than_blender() {
    // Blender's add-on: 12 pieces on a 4608-face torus.
    assert!(local_case(0) <= 12);
}

#[test]
fn a_torus_split_into_coplanar_triangles_unfolds_as_its_quads() {
    assert!(local_case(1) <= 12);
}

#[test]
fn an_open_non_manifold_sheet_gets_no_more_pieces_than_before() {
    let (_, m) = local_set().swap_remove(2);
    let topo = Topology::new(&m);
    assert!(topo.edges.iter().any(|e| e.uses.len() == 3), "non-manifold");
    assert!(topo.edges.iter().any(|e| e.uses.len() == 1), "open");
    let _ = local_case(2);
}

#[test]
fn a_finely_subdivided_open_box_is_one_piece() {
    assert_eq!(local_case(3), 1);
}

#[test]
fn a_noisy_sphere_of_20k_faces_gets_no_more_pieces_than_before() {
    let _ = local_case(4);
}

#[test]
fn the_local_search_is_deterministic() {
    // The torus is where the local search does most (27 -> fewer pieces).
    let (_, m) = local_set().swap_remove(0);
    let a = unfold::unfold(&m, &UnfoldOptions::default()).unwrap();
    let b = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| unfold::unfold(&m, &UnfoldOptions::default()).unwrap());
    assert_eq!(a.net.to_json(), b.net.to_json());
}
