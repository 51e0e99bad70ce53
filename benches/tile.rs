//! Benchmark of `Tile::new` (curve + warp mesh) for n = 0..=6 rounds at the default
//! a = 0.8, b = 0.5, with the limit and the corner scheme. Target: n = 4 in under 1 ms.
//!
//! Run: `cargo bench --bench tile -- --warm-up-time 1 --measurement-time 2`

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use wovenfold::params::{DEFAULT_A, DEFAULT_B, DEFAULT_SIZE_MM, MAX_SMOOTHING};
use wovenfold::{Scheme, Smoothing, Tile, TileParams};

fn tile_new(c: &mut Criterion) {
    for scheme in [Scheme::Limit, Scheme::Corner] {
        let mut group = c.benchmark_group(format!("tile_new/{scheme}"));
        for n in 0..=MAX_SMOOTHING {
            let smoothing = Smoothing::new(scheme, n).expect("valid smoothing");
            let params = TileParams::new(DEFAULT_A, DEFAULT_B, smoothing, DEFAULT_SIZE_MM)
                .expect("valid parameters");
            group.bench_function(format!("n={n}"), |bench| {
                bench.iter(|| Tile::new(black_box(&params)).expect("tile"))
            });
        }
        group.finish();
    }
}

criterion_group!(benches, tile_new);
criterion_main!(benches);
