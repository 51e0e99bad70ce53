//! Magnets and the assembly order on a 20 x 20 twill slab (800 tiles): contacts, shared regions,
//! fit, polarity and the enumeration (`magnets::plan`), and the order.

use criterion::{Criterion, criterion_group, criterion_main};
use wovenfold::weave::layout::{WeaveRequest, WeaveSpec};
use wovenfold::weave::{NoProgress, build};
use wovenfold::{Tile, TileParams};

fn twill_20() -> wovenfold::weave::Weave {
    let req = WeaveRequest {
        pattern: "twill-2/1".into(),
        layout: "planar".into(),
        cells: "20x20".into(),
        ..WeaveRequest::default()
    };
    let spec = WeaveSpec::from_request(&req, "", 40.0, &|_| Err(String::new())).unwrap();
    let tile = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
    build(&spec, &tile, &NoProgress).unwrap()
}

fn bench(c: &mut Criterion) {
    let w = twill_20();
    let spec = wovenfold::magnets::MagnetSpec::default();
    let mut g = c.benchmark_group("twill 20x20");
    g.sample_size(10);
    g.bench_function("magnets plan + enumeration", |b| {
        b.iter(|| wovenfold::magnets::plan(&w, &spec).unwrap())
    });
    g.bench_function("magnets.json", |b| {
        let p = wovenfold::magnets::plan(&w, &spec).unwrap();
        b.iter(|| wovenfold::magnets::json::to_json(&p, &w))
    });
    g.bench_function("assembly order", |b| {
        b.iter(|| wovenfold::assembly::order::order(&w))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
