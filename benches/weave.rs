//! Benchmarks of the weave layouts (targets from issue 8, figures in docs/weave.md):
//! - a 40 x 40 planar twill slab (3200 tiles) laid out with `assembly.obj` written: < 1 s;
//! - a 40 x 40 height field (dome, plain): layout, type recognition and every distinct type
//!   unfolded: < 30 s on the 2-core machine.
//!
//! Run: `cargo bench --bench weave -- --warm-up-time 1 --measurement-time 5`

use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;
use std::hint::black_box;
use wovenfold::unfold::{UnfoldOptions, unfold};
use wovenfold::weave::layout::{WeaveRequest, WeaveSpec};
use wovenfold::weave::{NoProgress, build, placements};
use wovenfold::{Tile, TileParams};

fn spec(req: &WeaveRequest) -> WeaveSpec {
    WeaveSpec::from_request(req, "", 50.0, &|_| Err("no files".into())).expect("valid request")
}

fn planar(c: &mut Criterion) {
    let tile = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
    let s = spec(&WeaveRequest {
        pattern: "twill-2/1".into(),
        layout: "planar".into(),
        cells: "40x40".into(),
        ..WeaveRequest::default()
    });
    c.bench_function("weave/planar_twill_40x40_with_assembly_obj", |b| {
        b.iter(|| {
            let w = build(black_box(&s), &tile, &NoProgress).unwrap();
            placements::assembly_obj(&w).len()
        })
    });
}

fn height_field(c: &mut Criterion) {
    let tile = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
    let s = spec(&WeaveRequest {
        pattern: "plain".into(),
        layout: "height-field".into(),
        cells: "40x40".into(),
        surface: Some("dome".into()),
        amplitude_mm: Some(200.0),
        ..WeaveRequest::default()
    });
    let mut g = c.benchmark_group("weave");
    g.sample_size(10);
    g.bench_function("height_field_dome_40x40_types_unfolded", |b| {
        b.iter(|| {
            let w = build(black_box(&s), &tile, &NoProgress).unwrap();
            let opts = UnfoldOptions::default();
            let pieces: usize = w
                .types
                .par_iter()
                .map(|t| unfold(&t.mesh, &opts).unwrap().net.pieces.len())
                .sum();
            (w.types.len(), pieces)
        })
    });
    g.finish();
}

criterion_group!(benches, planar, height_field);
criterion_main!(benches);
