//! Nesting benchmark: copies of the default tile's net on a 600 x 400 mm laser bed and on A4,
//! timed with criterion, with the utilisation of the nester and of the row-packer baseline
//! printed before the timings (the target is a ratio of at least 1.25).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Instant;
use wovenfold::sheets::kerf::piece_outline;
use wovenfold::sheets::nest::{NestOptions, Nesting, Part, nest, row_pack};
use wovenfold::unfold::{UnfoldOptions, unfold};
use wovenfold::{Scheme, Smoothing, Tile, TileParams};

/// A tile's net as one part (faces and tabs united), with its face count.
fn net_part(params: &TileParams) -> (Part, usize) {
    let tile = Tile::new(params).expect("tile");
    let net = unfold(&tile.scaled(), &UnfoldOptions::default())
        .expect("unfold")
        .net;
    let piece = &net.pieces[0];
    let part = Part {
        id: "net".into(),
        outline: piece_outline(piece).expect("one region").outer,
    };
    (part, piece.faces.len())
}

fn copies(part: &Part, n: usize) -> Vec<Part> {
    (0..n)
        .map(|i| Part {
            id: format!("copy-{i}"),
            outline: part.outline.clone(),
        })
        .collect()
}

fn on_first(n: &Nesting) -> usize {
    n.placed.iter().filter(|p| p.sheet == 0).count()
}

fn report(name: &str, parts: &[Part], o: &NestOptions) {
    let t = Instant::now();
    let n = nest(parts, o).expect("nest");
    let dt = t.elapsed().as_secs_f64();
    let r = row_pack(parts, o).expect("row pack");
    println!(
        "{name}: {} parts; nest {} sheets, {} on sheet 1 (utilisation {:.3}), total {:.3}, {dt:.2} s; \
         row_pack {} sheets, {} on sheet 1 ({:.3}), total {:.3}; ratio sheet 1 {:.2}, total {:.2}",
        parts.len(),
        n.sheets,
        on_first(&n),
        n.utilisation[0],
        n.total_utilisation(),
        r.sheets,
        on_first(&r),
        r.utilisation[0],
        r.total_utilisation(),
        n.utilisation[0] / r.utilisation[0],
        n.total_utilisation() / r.total_utilisation(),
    );
}

fn bench(c: &mut Criterion) {
    let (part, faces) = net_part(&TileParams::default());
    let smooth = TileParams {
        smoothing: Smoothing::new(Scheme::Corner, 2).expect("smoothing"),
        ..TileParams::default()
    };
    let (smooth_part, smooth_faces) = net_part(&smooth);
    let bed = NestOptions {
        sheet_w_mm: 600.0,
        sheet_h_mm: 400.0,
        margin_mm: 5.0,
        spacing_mm: 2.0,
        free_rotation: true,
    };
    let a4 = NestOptions {
        sheet_w_mm: 210.0,
        sheet_h_mm: 297.0,
        margin_mm: 10.0,
        ..bed
    };
    let quarter = NestOptions {
        free_rotation: false,
        ..bed
    };
    let twenty = copies(&part, 20);
    report("bed 600x400, free rotation", &twenty, &bed);
    report("bed 600x400, quarter turns", &twenty, &quarter);
    report("A4, free rotation", &copies(&part, 6), &a4);
    println!("(default net: {faces} faces; smoothed net below: {smooth_faces} faces)");
    report(
        "bed 600x400, smoothed net, free rotation",
        &copies(&smooth_part, 20),
        &bed,
    );
    let mut g = c.benchmark_group("nest");
    g.sample_size(10);
    g.bench_function("20 copies on 600x400, free rotation", |b| {
        b.iter(|| nest(black_box(&twenty), &bed).expect("nest"))
    });
    g.bench_function("20 copies on 600x400, quarter turns", |b| {
        b.iter(|| nest(black_box(&twenty), &quarter).expect("nest"))
    });
    g.bench_function("20 copies, row_pack baseline", |b| {
        b.iter(|| row_pack(black_box(&twenty), &bed).expect("row pack"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
