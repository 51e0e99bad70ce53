//! Benchmarks of the renderer (figures in docs/render.md):
//! - hidden-surface removal (BSP build and back-to-front order) of a 20 x 20 twill slab
//!   (800 tiles) seen isometrically and from the top;
//! - the same slab's picture written as SVG.
//!
//! Run: `cargo bench --bench render -- --warm-up-time 1 --measurement-time 5`

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use wovenfold::render::load::weave_scene;
use wovenfold::render::picture::{Highlight, picture};
use wovenfold::render::{Render, View, svg};
use wovenfold::weave::layout::{WeaveRequest, WeaveSpec};
use wovenfold::weave::{NoProgress, build};
use wovenfold::{Tile, TileParams};

fn slab(cells: &str) -> wovenfold::render::Scene {
    let tile = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
    let req = WeaveRequest {
        pattern: "twill-2/1".into(),
        layout: "planar".into(),
        cells: cells.into(),
        ..WeaveRequest::default()
    };
    let spec = WeaveSpec::from_request(&req, "", 50.0, &|_| Err("no files".into())).unwrap();
    weave_scene(&build(&spec, &tile, &NoProgress).unwrap())
}

fn render(c: &mut Criterion) {
    let s = slab("20x20");
    for (name, view) in [("iso", View::iso()), ("top", View::top())] {
        c.bench_function(&format!("render/bsp_twill_20x20_{name}"), |b| {
            b.iter(|| Render::new(black_box(&s), view).fragments.len())
        });
    }
    c.bench_function("render/picture_svg_twill_20x20_iso", |b| {
        b.iter(|| {
            svg::canvas_svg(&picture(
                black_box(&s),
                View::iso(),
                &Highlight::All,
                "bench",
            ))
            .len()
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = render
}
criterion_main!(benches);
