//! Writes the documentation figures to docs/figures/*.svg (ignored by default: it writes into
//! the source tree). Run with
//! `cargo test --release --test figures_docs -- --ignored`.

use std::path::PathBuf;
use wovenfold::figures::{strip_view_params_svg, tile_views_svg};
use wovenfold::{Scheme, Smoothing, Tile, TileParams};

fn params(a: f64, b: f64, scheme: Scheme, rounds: u32) -> TileParams {
    TileParams::new(a, b, Smoothing::new(scheme, rounds).unwrap(), 50.0).unwrap()
}

/// The figures: file name and SVG text.
fn figures() -> Vec<(String, String)> {
    let mut out = Vec::new();
    let unsmoothed = [(0.5, 0.5), (0.8, 0.5), (1.0, 0.0), (1.0, 1.0), (0.75, 0.25)];
    for (a, b) in unsmoothed {
        let p = params(a, b, Scheme::Corner, 0);
        out.push((
            format!("strip-a{a}-b{b}.svg"),
            strip_view_params_svg(&[p]).unwrap(),
        ));
    }
    // All unsmoothed rows in one picture, for comparison.
    let all: Vec<TileParams> = unsmoothed
        .iter()
        .map(|&(a, b)| params(a, b, Scheme::Corner, 0))
        .collect();
    out.push((
        "strip-unsmoothed.svg".to_string(),
        strip_view_params_svg(&all).unwrap(),
    ));
    let smoothed = [(Scheme::Corner, 1), (Scheme::Vertex, 1), (Scheme::Limit, 3)];
    for (scheme, n) in smoothed {
        let p = params(0.8, 0.5, scheme, n);
        out.push((
            format!("strip-a0.8-b0.5-{scheme}{n}.svg"),
            strip_view_params_svg(&[p]).unwrap(),
        ));
    }
    let rows: Vec<TileParams> = std::iter::once(params(0.8, 0.5, Scheme::Corner, 0))
        .chain(smoothed.iter().map(|&(s, n)| params(0.8, 0.5, s, n)))
        .collect();
    out.push((
        "strip-a0.8-b0.5-smoothing.svg".to_string(),
        strip_view_params_svg(&rows).unwrap(),
    ));
    let t = Tile::new(&TileParams::default()).unwrap();
    out.push(("tile-default.svg".to_string(), tile_views_svg(&t)));
    out
}

#[test]
fn doc_figures_are_deterministic() {
    let (a, b) = (figures(), figures());
    assert_eq!(a, b);
    let mut names: Vec<&String> = a.iter().map(|(n, _)| n).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), a.len(), "file names are distinct");
}

#[test]
#[ignore = "writes docs/figures/*.svg into the source tree"]
fn write_doc_figures() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/figures");
    std::fs::create_dir_all(&dir).unwrap();
    for (name, svg) in figures() {
        std::fs::write(dir.join(&name), svg).unwrap();
    }
}
