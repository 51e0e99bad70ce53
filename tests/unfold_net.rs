//! The unfolder's nets checked by independent routines (tests/common/net_check.rs): isometry,
//! spanning forest, folding back to 3D, overlaps by polygon clipping, cut pairing, tabs and the
//! saddle rule; on tiles across parameters and on the shared real meshes.

mod common;

use common::net_check::*;
use common::{SHARED_BASELINE, shared_mesh};
use std::path::Path;
use wovenfold::Scheme;
use wovenfold::mesh::obj::read_obj;
use wovenfold::unfold::{self, Strategy, UnfoldOptions, Unfolding};

/// Shared meshes are scaled so that their largest side is this long (mm).
const MESH_SIZE_MM: f64 = 150.0;

fn tile_unfolding(a: f64, b: f64, scheme: Scheme, n: u32) -> Unfolding {
    unfold::unfold(
        &common::tile(a, b, scheme, n).scaled(),
        &UnfoldOptions::default(),
    )
    .unwrap()
}

#[test]
fn tiles_unfold_into_one_checked_piece() {
    for &(a, b) in &[
        (0.5, 0.0),
        (0.5, 0.5),
        (0.8, 0.5),
        (1.0, 0.0),
        (1.0, 1.0),
        (0.75, 0.25),
        (0.6, 1.0),
    ] {
        for &(scheme, n) in &[
            (Scheme::Corner, 0),
            (Scheme::Corner, 1),
            (Scheme::Vertex, 1),
            (Scheme::Limit, 1),
            (Scheme::Vertex, 2),
            (Scheme::Limit, 2),
        ] {
            let what = format!("a={a} b={b} {scheme} x{n}");
            let u = tile_unfolding(a, b, scheme, n);
            assert_eq!(u.strategy, Strategy::Tile, "{what}");
            assert_eq!(u.net.pieces.len(), 1, "{what}");
            check_net(&u, &what);
            let hinge = u.net.min_hinge().unwrap();
            assert!(hinge >= 3.0, "{what}: weakest hinge {hinge} mm");
        }
    }
}

#[test]
fn default_tile_net_has_all_tabs() {
    let u = tile_unfolding(0.8, 0.5, Scheme::Limit, 0);
    check_net(&u, "default");
    assert_eq!(u.tabs.missing, 0);
    // 13 faces, one piece: 12 folds; every other edge is cut and has one tab.
    assert_eq!(u.net.folds.len(), u.mesh.faces.len() - 1);
    let cut_edges = u.net.cuts.len() / 2;
    assert_eq!(u.tabs.full + u.tabs.shrunk, cut_edges);
}

#[test]
fn same_seed_same_net() {
    let m = read_obj(Path::new("../shared/meshes/icosphere2.obj")).unwrap();
    let m = m.scaled(MESH_SIZE_MM / 2.0);
    let a = unfold::unfold(&m, &UnfoldOptions::default()).unwrap();
    let b = unfold::unfold(&m, &UnfoldOptions::default()).unwrap();
    assert_eq!(a.net.to_json(), b.net.to_json());
}

/// Piece counts of the baseline unfolder (SOURCES.md): ours must not be worse.
#[test]
fn shared_meshes_beat_the_baseline() {
    for (name, baseline) in SHARED_BASELINE {
        let u =
            unfold::unfold(&shared_mesh(name, MESH_SIZE_MM), &UnfoldOptions::default()).unwrap();
        assert_eq!(u.strategy, Strategy::General);
        assert!(
            u.net.pieces.len() <= baseline,
            "{name}: {} pieces",
            u.net.pieces.len()
        );
        check_net(&u, name);
    }
}

#[test]
fn json_round_trip() {
    let u = tile_unfolding(0.8, 0.5, Scheme::Limit, 1);
    let text = u.net.to_json();
    let back = wovenfold::net::Net::from_json(&text).unwrap();
    assert_eq!(back, u.net);
    assert!(wovenfold::net::Net::from_json("{}").is_err());
}

#[test]
fn bad_meshes_are_errors_not_panics() {
    use wovenfold::mesh::obj::read_obj_str;
    // Empty mesh.
    assert!(unfold::unfold(&wovenfold::Mesh::default(), &UnfoldOptions::default()).is_err());
    // A degenerate face.
    let m = read_obj_str("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n").unwrap();
    assert!(unfold::unfold(&m, &UnfoldOptions::default()).is_err());
    // NaN coordinates (built directly; the OBJ reader rejects them itself).
    let mut m = read_obj_str("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    m.positions[0].x = f64::NAN;
    assert!(unfold::unfold(&m, &UnfoldOptions::default()).is_err());
    // An open mesh (a cube without its top) still unfolds, with every face.
    let open = read_obj_str(
        "v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nv 0 0 10\nv 10 0 10\nv 10 10 10\nv 0 10 10\n\
         f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n",
    )
    .unwrap();
    let u = unfold::unfold(&open, &UnfoldOptions::default()).unwrap();
    assert_eq!(u.net.pieces.iter().map(|p| p.faces.len()).sum::<usize>(), 5);
    check_net(&u, "open box");
    // A non-manifold mesh (two faces glued to one edge of a third) unfolds too.
    let nm = read_obj_str(
        "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 -10 0\nv 0 0 10\nf 1 2 3\nf 2 1 4\nf 1 2 5\n",
    )
    .unwrap();
    let u = unfold::unfold(&nm, &UnfoldOptions::default()).unwrap();
    assert_eq!(u.net.pieces.iter().map(|p| p.faces.len()).sum::<usize>(), 3);
}
