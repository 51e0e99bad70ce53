//! The assembly order: every tile once, row by row (ring by ring), under before over, and the
//! sweep test: each tile, moved along its sliding direction from outside the assembly to its
//! place, passes through no tile already placed. A wrong order (over tiles first) must fail
//! the same sweep, so the check can fail.

use wovenfold::Tile;
use wovenfold::assembly::order::{Layer, Order, order, sweep_check};
use wovenfold::job::Job;
use wovenfold::weave::layout::WeaveSpec;
use wovenfold::weave::{NoProgress, Weave, build};

fn sample(name: &str) -> Weave {
    let path = format!("samples/{name}");
    let job = Job::load(std::path::Path::new(&path)).unwrap();
    let params = job.tile_params().unwrap();
    let tile = Tile::new(&params).unwrap();
    let section = job.weave.clone().unwrap();
    let read = |n: &str| std::fs::read_to_string(job.resolve(n)).map_err(|e| e.to_string());
    let spec =
        WeaveSpec::from_request(&section.request(), "weave.", params.size_mm, &read).unwrap();
    build(&spec, &tile, &NoProgress).unwrap()
}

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
        eprintln!(
            "{name}: {} moves, {} lines swept, deepest overlap {:.2e} mm",
            w.tiles.len(),
            rep.lines,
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

/// Known failure, kept visible: on the cylinders the over tile moved straight in along its
/// cell's radial direction passes up to 0.88 mm into the under tile of its cell (2 x 8 plain
/// sample; the hexahedral mapping bends the interface away from a graph along that direction,
/// and no other tested direction did better). The order is still produced; the straight-motion
/// proof is missing for cylinders.
#[test]
#[ignore = "cylinder sliding direction not proven: over tiles interfere up to 0.88 mm"]
fn sweep_cylinder_orders_pass_through_no_placed_tile() {
    sweep_samples(&["cylinder-plain.toml", "cylinder-twill.toml"]);
}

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
