//! Unfolding benchmarks: the default tile (target under 5 ms), smoothed tiles, and the shared
//! real meshes (target: a tenth of the baseline unfolder's time in ../shared/meshes/SOURCES.md).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::Path;
use wovenfold::mesh::obj::read_obj;
use wovenfold::unfold::{UnfoldOptions, unfold};
use wovenfold::{Scheme, Smoothing, Tile, TileParams};

fn tiles(c: &mut Criterion) {
    let mut g = c.benchmark_group("unfold_tile");
    for n in 0..=2 {
        let p = TileParams::new(0.8, 0.5, Smoothing::new(Scheme::Limit, n).unwrap(), 50.0).unwrap();
        let mesh = Tile::new(&p).unwrap().scaled();
        g.bench_function(format!("limit_x{n}"), |b| {
            b.iter(|| unfold(black_box(&mesh), &UnfoldOptions::default()).unwrap())
        });
    }
    g.finish();
}

fn meshes(c: &mut Criterion) {
    let mut g = c.benchmark_group("unfold_mesh");
    g.sample_size(10);
    for name in [
        "cube",
        "icosphere1",
        "icosphere2",
        "spot_control_mesh",
        "fuze",
        "spot_quadrangulated",
    ] {
        let m = read_obj(Path::new(&format!("../shared/meshes/{name}.obj"))).unwrap();
        let (lo, hi) = m.bounds().unwrap();
        let m = m.scaled(150.0 / (hi - lo).max_element());
        g.bench_function(name, |b| {
            b.iter(|| unfold(black_box(&m), &UnfoldOptions::default()).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, tiles, meshes);
criterion_main!(benches);
