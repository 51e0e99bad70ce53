//! Benchmarks of the weave layouts (targets from issue 8, figures in docs/weave.md):
//! - a 40 x 40 planar twill slab (3200 tiles) laid out with `assembly.obj` written: < 1 s;
//! - a 40 x 40 height field (dome, plain): layout, type recognition and every distinct type
//!   unfolded: < 30 s on the 2-core machine; also the worst case, random heights, where all
//!   3200 tiles are distinct types.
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
    // The worst case: pseudo-random heights, every one of the 3200 tiles its own type.
    let mut seed = 1u64;
    let mut rnd = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let heights: Vec<Vec<f64>> = (0..=40)
        .map(|_| (0..=40).map(|_| 30.0 * rnd()).collect())
        .collect();
    let mut r = s.clone();
    r.pattern = wovenfold::weave::Pattern::parse("twill-2/1").unwrap();
    r.surface = Some(wovenfold::weave::Surface::Grid {
        source: "random".into(),
        heights,
    });
    g.bench_function("height_field_random_40x40_3200_types_unfolded", |b| {
        b.iter(|| {
            let w = build(black_box(&r), &tile, &NoProgress).unwrap();
            assert_eq!(w.types.len(), 3200);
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
