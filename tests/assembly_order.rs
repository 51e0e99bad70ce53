//! The assembly order: every tile once, row by row (ring by ring), under before over, and the
//! sweep test: each tile, moved along its sliding direction from outside the assembly to its
//! place, passes through no tile already placed. A wrong order (over tiles first) must fail
//! the same sweep, so the check can fail.

mod common;

use common::weave::sample_weave as sample;
use wovenfold::assembly::order::{Layer, Order, order, sweep_check};

const SAMPLES: [&str; 6] = [
    "plain-slab.toml",
    "twill-slab.toml",
    "satin-slab.toml",
    "cylinder-plain.toml",
    "cylinder-twill.toml",
    "height-field-dome.toml",
];

#[test]
fn every_tile_once_under_before_over() {
    for name in SAMPLES {
        let w = sample(name);
        let o = order(&w);
        let mut seen = vec![0; w.tiles.len()];
        for m in o.moves() {
            seen[m.tile] += 1;
        }
        assert!(seen.iter().all(|&k| k == 1), "{name}");
        for s in &o.steps {
            for m in &s.moves {
                assert_eq!(w.tiles[m.tile].over, s.layer == Layer::Over, "{name}");
                assert!((m.direction.length() - 1.0).abs() < 1e-12);
            }
            assert!(s.label.contains(&s.direction));
        }
    }
}

fn sweep_samples(names: &[&str]) {
    for &name in names {
        let w = sample(name);
        let o = order(&w);
        let rep = sweep_check(&w, &o, 1.0).unwrap_or_else(|c| {
            panic!(
                "{name}: {} passes {} mm into {} at {:?}",
                w.tiles[c.moving].object(),
                c.depth_mm,
                w.tiles[c.placed].object(),
                c.point
            )
        });
        assert!(
            rep.lines > 100 * w.tiles.len() / 2,
            "{name}: only {} lines swept",
            rep.lines
        );
        assert_eq!(rep.degenerate, 0, "{name}: lines left untested");
        eprintln!(
            "{name}: {} moves, {} lines swept ({} moved off an edge), deepest overlap {:.2e} mm",
            w.tiles.len(),
            rep.lines,
            rep.retried,
            rep.max_depth_mm
        );
    }
}

#[test]
fn sweep_slab_and_height_field_orders_pass_through_no_placed_tile() {
    sweep_samples(&[
        "plain-slab.toml",
        "twill-slab.toml",
        "satin-slab.toml",
        "height-field-dome.toml",
    ]);
}

/// Cylinders: every tile pushed straight in along its cell's radial direction. (An ignored
/// test once reported the over tiles passing 0.88 mm into their cell's under tile: a false
/// collision of the sweep's fan triangulation of non-convex wall faces, see docs/assembly.md.)
#[test]
fn sweep_cylinder_orders_pass_through_no_placed_tile() {
    sweep_samples(&["cylinder-plain.toml", "cylinder-twill.toml"]);
}

/// The cause of that false collision, kept as a regression: the over tiles of the plain
/// cylinder have wall faces that are not star-shaped from their first vertex (their fan
/// covers part of the plane twice, once each way), so a plain hit count would see a sliver.
#[test]
fn cylinder_tiles_have_faces_a_fan_from_the_first_vertex_double_covers() {
    let w = sample("cylinder-plain.toml");
    let mut folded = 0;
    for t in &w.tiles {
        let m = &t.mesh;
        for f in &m.faces {
            let mut n = glam::DVec3::ZERO;
            for (i, &v) in f.iter().enumerate() {
                n += m.positions[v].cross(m.positions[f[(i + 1) % f.len()]]);
            }
            let a = m.positions[f[0]];
            let mixed = (1..f.len() - 1).any(|k| {
                (m.positions[f[k]] - a)
                    .cross(m.positions[f[k + 1]] - a)
                    .dot(n)
                    < 0.0
            });
            folded += usize::from(mixed);
        }
    }
    assert!(folded > 0, "no face that a plain fan count would get wrong");
}

/// The sweep is not fooled by a face whose fan double-covers: a collision that exists is
/// still found (over tiles first, on the cylinder whose faces are non-convex).
#[test]
fn sweep_catches_over_tiles_placed_first() {
    for name in [
        "plain-slab.toml",
        "cylinder-twill.toml",
        "height-field-dome.toml",
    ] {
        let w = sample(name);
        let mut o: Order = order(&w);
        for pair in o.steps.chunks_mut(2) {
            pair.swap(0, 1);
        }
        assert!(
            sweep_check(&w, &o, 1.0).is_err(),
            "{name}: a wrong order passed"
        );
    }
}

#[test]
fn cylinder_step_pictures_look_across_the_axis_at_the_newest_ring() {
    // The step pictures of a cylinder show the ring as a band from the side (not end-on,
    // where a ring is a jumble of interface fans), from the side the rings are added on, so
    // the new ring stands in front of the ones already built.
    for name in ["cylinder-plain.toml", "cylinder-twill.toml"] {
        let w = sample(name);
        let v = wovenfold::assembly::steps::step_view(&w).towards_viewer;
        let from_axis = v.x.abs().acos().to_degrees();
        assert!(
            from_axis >= 75.0,
            "{name}: {from_axis:.1} deg from the axis"
        );
        let o = order(&w);
        let mean_x = |s: &wovenfold::assembly::order::Step| {
            let pts: Vec<f64> = s
                .moves
                .iter()
                .flat_map(|m| w.tiles[m.tile].mesh.positions.iter().map(|p| p.x))
                .collect();
            pts.iter().sum::<f64>() / pts.len() as f64
        };
        for pair in o.steps.windows(2) {
            if pair[1].group > pair[0].group {
                let dx = mean_x(&pair[1]) - mean_x(&pair[0]);
                assert!(dx * v.x > 0.0, "{name}: ring {} behind", pair[1].group);
            }
        }
    }
}
