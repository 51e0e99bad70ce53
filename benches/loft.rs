//! Benchmarks of the Delaunay-loft pipeline (target from issue 11, figures in docs/loft.md):
//! - plain, 4 x 4 grid, 41 layers, 20 sites per line: layers (periodic Voronoi), unions and
//!   every tile's watertight mesh, end to end: < 1 s in release on the 2-core machine;
//! - the same with the files encoded (layers.json, OBJ and STL of every tile);
//! - apart: the stacked-slice kit of the same loft (656 slices, registration, nesting, SVG
//!   sheets and the PDF).
//!
//! Run: `cargo bench --bench loft -- --warm-up-time 1 --measurement-time 5`

use criterion::{Criterion, criterion_group, criterion_main};
use rayon::prelude::*;
use std::hint::black_box;
use wovenfold::loft::kit::{KitOptions, make_kit};
use wovenfold::loft::{LoftParams, build, json};
use wovenfold::mesh::{obj, stl};

fn params() -> LoftParams {
    LoftParams {
        cells: 4,
        sites: 20,
        layers: 41,
        ..LoftParams::default()
    }
}

fn end_to_end(c: &mut Criterion) {
    let p = params();
    let mut g = c.benchmark_group("loft");
    g.sample_size(10);
    g.bench_function("plain_4x4_41_layers_20_sites_layers_unions_meshes", |b| {
        b.iter(|| {
            let l = build(black_box(&p), "--").unwrap();
            (0..l.lines.len())
                .into_par_iter()
                .map(|t| l.tile_mesh(t).unwrap().faces.len())
                .sum::<usize>()
        })
    });
    g.bench_function("plain_4x4_41_layers_20_sites_with_files_encoded", |b| {
        b.iter(|| {
            let l = build(black_box(&p), "--").unwrap();
            let layers = json::layers_text(&l).len();
            layers
                + (0..l.lines.len())
                    .into_par_iter()
                    .map(|t| {
                        let m = l.tile_mesh(t).unwrap();
                        obj::write_obj(&[("tile", &m)], "bench").len() + stl::write_stl(&[&m]).len()
                    })
                    .sum::<usize>()
        })
    });
    let l = build(&p, "--").unwrap();
    let opts = KitOptions {
        thickness_mm: Some(2.5),
        ..KitOptions::default()
    };
    g.bench_function("plain_4x4_41_layers_kit_656_slices", |b| {
        b.iter(|| make_kit(black_box(&l), &opts).unwrap().svgs.len())
    });
    g.finish();
}

criterion_group!(benches, end_to_end);
criterion_main!(benches);
