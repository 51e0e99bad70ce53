//! The loft pipeline's geometry against the facts of the thesis: every layer's polygons
//! partition the domain; the bottom layer is the top layer turned 90 degrees; the layout is
//! periodic; the sqrt(2) L threshold; watertight tile meshes with the expected volume;
//! registration holes at the same place on every slice, inside with the margin.

use glam::DVec2;
use wovenfold::loft::kit::{self, KitOptions};
use wovenfold::loft::lines::{self, PERIOD};
use wovenfold::loft::union::{Polygon, intersection};
use wovenfold::loft::{self, Loft, LoftParams, Pattern, Ramp};
use wovenfold::mesh::{CheckOptions, check::check};

fn build(p: &LoftParams) -> Loft {
    loft::build(p, "--").unwrap_or_else(|e| panic!("{p:?}: {e}"))
}

/// The five thesis cases, smaller grids and fewer layers where the fact does not need more.
fn cases() -> Vec<(&'static str, LoftParams)> {
    let base = LoftParams {
        layers: 21,
        sites: 10,
        ..LoftParams::default()
    };
    vec![
        (
            "plain case 1",
            LoftParams {
                length: 1.2,
                ..base.clone()
            },
        ),
        (
            "plain case 2",
            LoftParams {
                length: 1.7,
                ramp: Ramp::Bell(None),
                ..base.clone()
            },
        ),
        (
            "twill case 1",
            LoftParams {
                pattern: Pattern::Twill,
                length: 1.3,
                ..base.clone()
            },
        ),
        (
            "twill case 2",
            LoftParams {
                pattern: Pattern::Twill,
                length: 1.8,
                ramp: Ramp::Bell(None),
                ..base.clone()
            },
        ),
        (
            "twill case 2 extended",
            LoftParams {
                pattern: Pattern::Twill,
                length: 2.2,
                offset: 0.7,
                ramp: Ramp::Bell(None),
                ..base
            },
        ),
    ]
}

fn area(ps: &[Polygon]) -> f64 {
    ps.iter().map(Polygon::area).sum()
}

#[test]
fn every_layer_partitions_the_domain() {
    for (name, p) in cases() {
        let l = build(&p);
        assert_eq!(l.layers.len(), p.layers);
        for (i, layer) in l.layers.iter().enumerate() {
            let total: f64 = layer.domain.iter().map(|d| area(d)).sum();
            assert!((total - 4.0).abs() < 1e-8, "{name} layer {i}: {total}");
            assert!(layer.report.partition, "{name} layer {i}");
            assert!(
                layer.domain.iter().all(|d| !d.is_empty()),
                "{name} layer {i}"
            );
            // Pairwise disjoint interiors (every other layer: the pairs are many).
            if i % 4 == 0 {
                for a in 0..layer.domain.len() {
                    for b in a + 1..layer.domain.len() {
                        let common = area(&intersection(&layer.domain[a], &layer.domain[b]));
                        assert!(
                            common < 1e-8, // the union engine's grid
                            "{name} layer {i}: lines {a} {b} share {common}"
                        );
                    }
                }
            }
            // Every point of the domain lies in exactly one line's polygons.
            for k in 0..50 {
                let q = DVec2::new(
                    ((k * 37 % 100) as f64 + 0.5) / 50.0 - 1.0,
                    ((k * 61 % 100) as f64 + 0.5) / 50.0 - 1.0,
                );
                let owners = layer
                    .domain
                    .iter()
                    .filter(|d| d.iter().any(|poly| poly.contains(q)))
                    .count();
                assert_eq!(owners, 1, "{name} layer {i} point {q}");
            }
        }
    }
}

#[test]
fn tiles_are_periodic_and_tile_the_plane() {
    for (name, p) in cases() {
        let l = build(&p);
        for (i, layer) in l.layers.iter().enumerate() {
            // The whole cross-sections of all tiles cover one period exactly ...
            let total: f64 = layer.tiles.iter().map(|t| area(t)).sum();
            assert!((total - 4.0).abs() < 1e-8, "{name} layer {i}: {total}");
            for (t, tile) in layer.tiles.iter().enumerate() {
                // ... and each, folded back into the domain by whole periods, is its part of
                // the domain's partition.
                let mut folded = Vec::new();
                for a in -1..=1 {
                    for b in -1..=1 {
                        let s = DVec2::new(a as f64, b as f64) * PERIOD;
                        let moved: Vec<Polygon> = tile.iter().map(|q| q.map(|x| x + s)).collect();
                        let square = Polygon {
                            outer: vec![
                                DVec2::new(-1.0, -1.0),
                                DVec2::new(1.0, -1.0),
                                DVec2::new(1.0, 1.0),
                                DVec2::new(-1.0, 1.0),
                            ],
                            holes: vec![],
                        };
                        folded.extend(intersection(&moved, &[square]));
                    }
                }
                let got = area(&folded);
                let want = area(&layer.domain[t]);
                assert!(
                    (got - want).abs() < 1e-8,
                    "{name} layer {i} tile {t}: {got} vs {want}"
                );
                let common = area(&intersection(&folded, &layer.domain[t]));
                assert!((common - want).abs() < 1e-8, "{name} layer {i} tile {t}");
            }
        }
    }
}

/// `p` turned by 90 degrees counter-clockwise about `c`.
fn turn_about(c: DVec2, p: DVec2) -> DVec2 {
    let d = p - c;
    c + DVec2::new(-d.y, d.x)
}

/// A direction turned by 90 degrees counter-clockwise.
fn turn(d: DVec2) -> DVec2 {
    DVec2::new(-d.y, d.x)
}

#[test]
fn the_bottom_layer_is_the_top_layer_turned_90_degrees() {
    let p = LoftParams {
        layers: 11,
        ..LoftParams::default()
    };
    let l = build(&p);
    let top = lines::layer_sites(&p, &l.lines, 0, 1.0);
    let bottom = lines::layer_sites(&p, &l.lines, p.layers - 1, 1.0);
    // The sites, as a periodic set.
    // Periodic difference (a site on the domain's edge may wrap to either side).
    let apart = |a: DVec2, b: DVec2| {
        let d = a - b;
        (d - (d / PERIOD).round() * PERIOD).length()
    };
    // The periodic pattern turned about a line's centre (every line turns about its own).
    let c0 = l.lines[0].centre;
    for &(_, s) in &top {
        let want = turn_about(c0, s);
        assert!(bottom.iter().any(|&(_, b)| apart(b, want) < 1e-12), "{s}");
    }
    // The tiles: each top cross-section, turned, is a bottom tile's cross-section moved by
    // whole periods.
    let (t0, t1) = (&l.layers[0], &l.layers[p.layers - 1]);
    for (a, polys) in t0.tiles.iter().enumerate() {
        let turned: Vec<Polygon> = polys.iter().map(|q| q.map(|x| turn_about(c0, x))).collect();
        let matched = t1.tiles.iter().any(|other| {
            (-2..=2).any(|i| {
                (-2..=2).any(|j| {
                    let sh = DVec2::new(i as f64, j as f64) * PERIOD;
                    let moved: Vec<Polygon> = other.iter().map(|q| q.map(|x| x + sh)).collect();
                    let c = area(&intersection(&turned, &moved));
                    (c - area(polys)).abs() < 1e-8 && (area(other) - area(polys)).abs() < 1e-8
                })
            })
        });
        assert!(matched, "top line {a}");
    }
    // Twill: every line is turned about its own centre (the twill's diagonal keeps its
    // direction, so this is not the whole layer turned).
    let q = LoftParams {
        pattern: Pattern::Twill,
        layers: 11,
        length: 1.3,
        ..LoftParams::default()
    };
    let lt = build(&q);
    for line in &lt.lines {
        let s0 = lines::segment(&q, line, lt.layers[0].state, q.length);
        let s1 = lines::segment(&q, line, lt.layers[q.layers - 1].state, q.length);
        let (d0, d1) = (s0.1 - s0.0, s1.1 - s1.0);
        assert!((turn(d0) - d1).length() < 1e-12, "{line:?}");
        assert!(((s1.0 + s1.1) / 2.0 - line.centre).length() < 1e-12);
    }
}

#[test]
fn the_sqrt2_threshold_separates_crossing_from_clear() {
    let root2 = std::f64::consts::SQRT_2;
    for cells in [2, 4, 6] {
        let p = LoftParams {
            cells,
            ..LoftParams::default()
        };
        let ls = lines::layout(&p);
        let one = Ramp::default();
        let below = lines::first_crossing(&p, &ls, &one, 1.0, root2 * (1.0 - 1e-9));
        assert_eq!(below, None, "{cells}");
        let above = lines::first_crossing(&p, &ls, &one, 1.0, root2 * (1.0 + 1e-9))
            .unwrap_or_else(|| panic!("{cells}: no crossing above the threshold"));
        // They meet at 45 degrees: the middle layer of 41.
        assert_eq!(above.layer, 20, "{cells}");
        assert_eq!(lines::case_of(root2 * (1.0 - 1e-9)), lines::Case::One);
        assert_eq!(lines::case_of(root2), lines::Case::Two);
    }
    // Above the threshold without a ramp: an error naming the length and the way out.
    let e = loft::build(
        &LoftParams {
            length: 1.5,
            ..LoftParams::default()
        },
        "--",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("--length = 1.5 (case 2") && e.contains("--ramp bell"),
        "{e}"
    );
    // The bell ramp keeps them apart; the report still warns about the unscaled crossing.
    let l = build(&LoftParams {
        length: 1.5,
        ramp: Ramp::Bell(None),
        layers: 21,
        ..LoftParams::default()
    });
    assert!(l.crossing_without_scaling.is_some());
    assert!(
        l.bell_mid < root2 / 1.5 && l.bell_mid > 0.5,
        "{}",
        l.bell_mid
    );
}

#[test]
fn tile_meshes_are_watertight_with_the_expected_volume() {
    for (name, p) in cases() {
        let l = build(&p);
        let mut disconnected = 0;
        for t in 0..l.lines.len() {
            let m = l.tile_mesh(t).unwrap();
            let r = check(&m, &CheckOptions::default());
            assert!(r.is_closed(), "{name} tile {t}: {}", r.summary());
            let slices: usize = l.layers.iter().map(|x| x.tiles[t].len()).sum();
            disconnected += slices - p.layers;
            assert_eq!(r.components, slices, "{name} tile {t}: one shell per slice");
            let want = l.tile_volume_mm3(t);
            assert!(
                (r.volume - want).abs() < 1e-9 * want,
                "{name} tile {t}: {} vs {want}",
                r.volume
            );
            // Closed form: slice areas times the depth, the depth being the layer spacing.
            let spacing = p.size_mm / (p.layers - 1) as f64;
            assert!((l.depth_mm() - spacing).abs() < 1e-12);
        }
        if name.ends_with("extended") {
            assert!(
                disconnected > 0,
                "{name}: the offset should split some slices"
            );
        }
    }
}

#[test]
fn registration_holes_sit_at_the_same_place_inside_every_slice() {
    for (name, p) in cases() {
        let l = build(&p);
        let o = KitOptions::default();
        let rods = kit::rods(&l, &o);
        let slices = kit::slices(&l, &rods, &o);
        let r = 0.5 * (o.rod_mm + kit::HOLE_CLEARANCE_MM);
        let mut with = 0;
        for s in &slices {
            let at = rods[s.tile].at;
            let fits = at.is_some_and(|a| {
                a.iter().all(|&c| {
                    s.polygon.contains(c)
                        && s.polygon.boundary_distance(c) >= r + o.margin_mm - 1e-3
                })
            });
            assert_eq!(s.holes, fits, "{name} {}", s.label);
            with += s.holes as usize;
        }
        if name.starts_with("plain case 1") {
            // Every slice of every tile takes the rods.
            assert_eq!(with, slices.len(), "{name}");
        }
        if name.contains("case 1") {
            assert!(with > 0, "{name}: no slice holds the rods");
        }
        // Two holes with a web between them.
        for a in rods.iter().filter_map(|r| r.at) {
            assert!((a[0] - a[1]).length() >= 2.0 * r + o.margin_mm);
        }
    }
}

#[test]
fn pinched_unions_still_give_closed_meshes() {
    // Few sites per line and a large offset: unions touching themselves at corners and
    // splitting; every slice is still one closed shell.
    for sites in [2, 3, 4] {
        let p = LoftParams {
            pattern: Pattern::Twill,
            sites,
            layers: 17,
            length: 1.8,
            offset: 0.6,
            ramp: Ramp::Bell(None),
            ..LoftParams::default()
        };
        let l = build(&p);
        for t in 0..l.lines.len() {
            let r = check(&l.tile_mesh(t).unwrap(), &CheckOptions::default());
            assert!(r.is_closed(), "sites {sites} tile {t}: {}", r.summary());
            assert!((r.volume - l.tile_volume_mm3(t)).abs() < 1e-9 * r.volume.max(1.0));
        }
    }
}
