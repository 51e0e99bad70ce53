//! Nesting checks on real tile nets, verified independently of the nester: overlap by
//! i_overlay intersection area, spacing by exact segment distances, margins by bounding boxes.

use glam::DVec2;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::single::SingleFloatOverlay;
use i_overlay::i_shape::float::area::Area;
use std::time::Instant;
use wovenfold::sheets::kerf::piece_outline;
use wovenfold::sheets::nest::{NestError, NestOptions, Nesting, Part, nest, row_pack};
use wovenfold::unfold::{UnfoldOptions, unfold};
use wovenfold::{Scheme, Smoothing, Tile, TileParams};

/// Intersection area (mm^2) below which two parts only touch (i_overlay snaps to ~1e-6 mm).
const TOUCH_AREA_MM2: f64 = 1e-6;
/// Spacing may be missed by this much (mm): the envelope's slack covers rounding.
const SPACING_TOL_MM: f64 = 1e-6;

/// The outline of every piece of a tile's net (faces and tabs united), one part per piece.
fn tile_parts(params: &TileParams, name: &str) -> Vec<Part> {
    let tile = Tile::new(params).expect("tile");
    let net = unfold(&tile.scaled(), &UnfoldOptions::default())
        .expect("unfold")
        .net;
    net.pieces
        .iter()
        .map(|piece| {
            // One region per piece (piece_outline reports a disconnected union as an error).
            let outline = piece_outline(piece).expect("a piece is one region").outer;
            Part {
                id: format!("{name}/piece-{}", piece.id),
                outline,
            }
        })
        .collect()
}

fn copies(parts: &[Part], n: usize) -> Vec<Part> {
    (0..n)
        .flat_map(|i| {
            parts.iter().map(move |p| Part {
                id: format!("copy-{i}/{}", p.id),
                outline: p.outline.clone(),
            })
        })
        .collect()
}

fn placed_outline(parts: &[Part], n: &Nesting, i: usize) -> Vec<[f64; 2]> {
    let p = &n.placed[i];
    parts[p.part]
        .outline
        .iter()
        .map(|&q| {
            let s = p.to_sheet(q);
            [s.x, s.y]
        })
        .collect()
}

fn seg_dist(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> f64 {
    let (a, b, c, d) = (
        DVec2::from(a),
        DVec2::from(b),
        DVec2::from(c),
        DVec2::from(d),
    );
    let pt = |p: DVec2, s: DVec2, e: DVec2| {
        let l = (e - s).length_squared();
        let t = if l > 0.0 {
            ((p - s).dot(e - s) / l).clamp(0.0, 1.0)
        } else {
            0.0
        };
        p.distance(s + (e - s) * t)
    };
    let o = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let crosses = o(a, b, c) * o(a, b, d) < 0.0 && o(c, d, a) * o(c, d, b) < 0.0;
    if crosses {
        return 0.0;
    }
    pt(a, c, d)
        .min(pt(b, c, d))
        .min(pt(c, a, b))
        .min(pt(d, a, b))
}

fn min_distance(p: &[[f64; 2]], q: &[[f64; 2]]) -> f64 {
    let mut best = f64::INFINITY;
    for i in 0..p.len() {
        for j in 0..q.len() {
            let d = seg_dist(p[i], p[(i + 1) % p.len()], q[j], q[(j + 1) % q.len()]);
            best = best.min(d);
        }
    }
    best
}

/// Every check a nesting must pass.
fn check(parts: &[Part], n: &Nesting, o: &NestOptions) {
    assert_eq!(n.placed.len(), parts.len());
    let outlines: Vec<Vec<[f64; 2]>> = (0..parts.len())
        .map(|i| placed_outline(parts, n, i))
        .collect();
    for (i, ol) in outlines.iter().enumerate() {
        assert_eq!(n.placed[i].part, i);
        assert!(n.placed[i].sheet < n.sheets);
        for &[x, y] in ol {
            let m = o.margin_mm - 1e-6;
            assert!(
                x >= m && y >= m && x <= o.sheet_w_mm - m && y <= o.sheet_h_mm - m,
                "part {i} leaves the margins: ({x}, {y})"
            );
        }
    }
    for i in 0..parts.len() {
        for j in i + 1..parts.len() {
            if n.placed[i].sheet != n.placed[j].sheet {
                continue;
            }
            let inter =
                outlines[i].overlay(&outlines[j], OverlayRule::Intersect, FillRule::NonZero);
            let area: f64 = inter.iter().map(|s| s.area().abs()).sum();
            assert!(
                area < TOUCH_AREA_MM2,
                "parts {i} and {j} overlap by {area} mm^2"
            );
            let d = min_distance(&outlines[i], &outlines[j]);
            assert!(
                d >= o.spacing_mm - SPACING_TOL_MM,
                "parts {i} and {j} are {d} mm apart, spacing {}",
                o.spacing_mm
            );
        }
    }
}

fn bed() -> NestOptions {
    NestOptions {
        sheet_w_mm: 600.0,
        sheet_h_mm: 400.0,
        margin_mm: 5.0,
        spacing_mm: 2.0,
        free_rotation: true,
    }
}

fn on_first(n: &Nesting) -> usize {
    n.placed.iter().filter(|p| p.sheet == 0).count()
}

#[test]
fn copies_of_the_default_net_beat_row_pack_by_a_quarter() {
    let parts = copies(&tile_parts(&TileParams::default(), "default"), 16);
    let o = bed();
    let t = Instant::now();
    let n = nest(&parts, &o).expect("nest");
    let dt = t.elapsed().as_secs_f64();
    let r = row_pack(&parts, &o).expect("row pack");
    check(&parts, &n, &o);
    check(&parts, &r, &o);
    let first = n.utilisation[0] / r.utilisation[0];
    let total = n.total_utilisation() / r.total_utilisation();
    println!(
        "600x400 bed, 16 copies: nest {} sheets ({} on the first, {:.3}), row_pack {} sheets ({} on the first, {:.3}); \
         ratio first sheet {first:.2}, total {total:.2}; {dt:.2} s",
        n.sheets,
        on_first(&n),
        n.utilisation[0],
        r.sheets,
        on_first(&r),
        r.utilisation[0]
    );
    assert!(first >= 1.25, "first-sheet utilisation ratio {first:.3}");
    assert!(total >= 1.25, "total utilisation ratio {total:.3}");
}

#[test]
fn two_default_nets_share_an_a4_page() {
    let parts = copies(&tile_parts(&TileParams::default(), "default"), 3);
    let o = NestOptions {
        sheet_w_mm: 210.0,
        sheet_h_mm: 297.0,
        margin_mm: 10.0,
        ..bed()
    };
    let n = nest(&parts, &o).expect("nest");
    check(&parts, &n, &o);
    assert_eq!(on_first(&n), 2);
    assert_eq!(on_first(&row_pack(&parts, &o).expect("row pack")), 1);
}

#[test]
fn several_tile_types_with_quarter_turns() {
    let a = tile_parts(&TileParams::default(), "default");
    let b = tile_parts(&TileParams::unit(0.6, 0.3).expect("params"), "a0.6-b0.3");
    let c = tile_parts(
        &TileParams::new(
            0.8,
            0.5,
            Smoothing::new(Scheme::Corner, 1).expect("smoothing"),
            40.0,
        )
        .expect("params"),
        "smooth-40mm",
    );
    let parts: Vec<Part> = [copies(&a, 3), copies(&b, 3), copies(&c, 3)].concat();
    let o = NestOptions {
        sheet_w_mm: 297.0,
        sheet_h_mm: 420.0,
        margin_mm: 10.0,
        spacing_mm: 3.0,
        free_rotation: false,
    };
    let n = nest(&parts, &o).expect("nest");
    check(&parts, &n, &o);
    for p in &n.placed {
        let quarter = p.rotation_rad / std::f64::consts::FRAC_PI_2;
        assert!(
            (quarter - quarter.round()).abs() < 1e-12,
            "{}",
            p.rotation_rad
        );
    }
    let r = row_pack(&parts, &o).expect("row pack");
    check(&parts, &r, &o);
    println!(
        "A3, 3 tile types x 3 copies, quarter turns: nest {} sheets {:?}, row_pack {} sheets {:?}",
        n.sheets, n.utilisation, r.sheets, r.utilisation
    );
    assert!(n.sheets <= r.sheets, "{} vs {}", n.sheets, r.sheets);
}

#[test]
fn nesting_is_deterministic() {
    let parts = copies(&tile_parts(&TileParams::default(), "default"), 10);
    let o = bed();
    let a = nest(&parts, &o).expect("nest");
    let b = std::thread::spawn(move || nest(&parts, &o).expect("nest"))
        .join()
        .expect("thread");
    assert_eq!(a, b);
    let bits = |n: &Nesting| -> Vec<u64> {
        n.placed
            .iter()
            .flat_map(|p| {
                [
                    p.rotation_rad.to_bits(),
                    p.offset.x.to_bits(),
                    p.offset.y.to_bits(),
                ]
            })
            .collect()
    };
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn too_large_part_names_the_part_and_both_sizes() {
    let parts = tile_parts(&TileParams::default(), "default");
    let o = NestOptions {
        sheet_w_mm: 200.0,
        sheet_h_mm: 150.0,
        margin_mm: 10.0,
        ..bed()
    };
    let e = nest(&parts, &o).expect_err("a 267 mm net cannot fit a 200 x 150 mm sheet");
    let NestError::PartTooLarge {
        part,
        part_w_mm,
        part_h_mm,
        sheet_w_mm,
        sheet_h_mm,
    } = &e
    else {
        panic!("wrong error {e:?}");
    };
    assert_eq!(part, "default/piece-0");
    assert!(
        (part_w_mm - 266.8).abs() < 0.1 && (part_h_mm - 100.0).abs() < 0.1,
        "{part_w_mm} x {part_h_mm}"
    );
    assert_eq!((*sheet_w_mm, *sheet_h_mm), (200.0, 150.0));
    let msg = e.to_string();
    for want in [
        "\"default/piece-0\"",
        "266.8 x 100.0 mm",
        "200.0 x 150.0 mm",
    ] {
        assert!(msg.contains(want), "{msg:?} lacks {want}");
    }
    assert_eq!(row_pack(&parts, &o).expect_err("row pack too"), e);
}

#[test]
fn bad_options_and_parts_are_errors() {
    let parts = tile_parts(&TileParams::default(), "default");
    for (o, name) in [
        (
            NestOptions {
                sheet_w_mm: f64::NAN,
                ..bed()
            },
            "sheet_w_mm",
        ),
        (
            NestOptions {
                sheet_h_mm: 0.0,
                ..bed()
            },
            "sheet_h_mm",
        ),
        (
            NestOptions {
                margin_mm: 200.0,
                ..bed()
            },
            "margin_mm",
        ),
        (
            NestOptions {
                spacing_mm: -2.0,
                ..bed()
            },
            "spacing_mm",
        ),
    ] {
        let msg = nest(&parts, &o).expect_err("invalid option").to_string();
        assert!(
            msg.starts_with(&format!("{name} = ")) && msg.contains("expected"),
            "{msg}"
        );
    }
    let bad = Part {
        id: "flat".into(),
        outline: vec![DVec2::ZERO, DVec2::X, DVec2::new(2.0, 0.0)],
    };
    let msg = nest(&[bad], &bed()).expect_err("zero area").to_string();
    assert!(msg.contains("\"flat\"") && msg.contains("area"), "{msg}");
    let far = Part {
        id: "far".into(),
        outline: vec![DVec2::ZERO, DVec2::new(1e300, 0.0), DVec2::new(0.0, 1e300)],
    };
    let msg = nest(&[far], &bed()).expect_err("too far").to_string();
    assert!(msg.contains("\"far\""), "{msg}");
    assert_eq!(nest(&[], &bed()).expect("empty").sheets, 0);
}
