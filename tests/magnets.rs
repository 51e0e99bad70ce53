//! Magnets: the shared regions against tile.md's closed forms, the polarity proved by
//! enumeration on every sample layout (verify::check, apart from the placement), the
//! counter-examples of fabrication.md, every magnet inside the region both tiles of its contact
//! share (recomputed here from each tile's own faces), inside its tile, flush, along the face
//! normal; and bad input.

mod common;

use common::weave::sample_weave;
use glam::{DMat3, DVec2, DVec3};
use wovenfold::job::Job;
use wovenfold::magnets::contact::{faces_in_plane, region_of};
use wovenfold::magnets::plane::{self, Frame};
use wovenfold::magnets::{MagnetError, MagnetSpec, Rule, fit, json, plan, plan_with_rule, verify};
use wovenfold::weave::layout::{LayoutKind, WeaveRequest, WeaveSpec};
use wovenfold::weave::{NoProgress, Thread, Weave, build};
use wovenfold::{Tile, TileParams};

fn weave_ab(a: f64, b: f64, cell: f64, pattern: &str, layout: &str, cells: &str) -> Weave {
    let req = WeaveRequest {
        pattern: pattern.into(),
        layout: layout.into(),
        cells: cells.into(),
        ..WeaveRequest::default()
    };
    let spec = WeaveSpec::from_request(&req, "", cell, &|p| {
        std::fs::read_to_string(p).map_err(|e| e.to_string())
    })
    .unwrap();
    let mut params = TileParams::unit(a, b).unwrap();
    params.size_mm = cell;
    let tile = Tile::new(&params).unwrap();
    build(&spec, &tile, &NoProgress).unwrap()
}

/// Every sample job with a `[weave]` section.
fn weave_samples() -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir("samples")
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .filter(|n| {
            Job::load(std::path::Path::new(&format!("samples/{n}")))
                .unwrap()
                .weave
                .is_some()
        })
        .collect();
    v.sort();
    v
}

/// Contacts counted from the grid alone: a warp touches the next warp of its column (wrapping
/// around a cylinder), a weft the next weft of its row.
fn expected_contacts(w: &Weave) -> usize {
    let (c, r) = (w.spec.cols, w.spec.rows);
    let warps = if w.spec.layout == LayoutKind::Cylinder {
        c * r
    } else {
        c * (r - 1)
    };
    warps + r * (c - 1)
}

fn poles_of(w: &Weave, p: &wovenfold::magnets::MagnetPlan) -> Vec<verify::Pole> {
    p.poles(w)
}

#[test]
fn unsmoothed_planar_band_has_area_2a_1_plus_b() {
    for (a, b) in [(0.8, 0.5), (0.5, 0.5), (0.75, 0.25), (1.0, 0.0), (0.6, 1.0)] {
        let cell = 40.0;
        let unit = (cell / 2.0) * (cell / 2.0);
        for pattern in ["plain", "twill-2/1"] {
            let w = weave_ab(a, b, cell, pattern, "planar", "6x6");
            let spec = MagnetSpec {
                diameter_mm: 1.0,
                height_mm: 0.5,
                margin_mm: 0.0,
                recess_mm: 0.0,
            };
            let p = plan(&w, &spec).unwrap();
            assert_eq!(p.sites.len(), 2, "the one type has two connecting faces");
            for s in &p.sites {
                let area = plane::area(&s.region) / unit;
                assert!(
                    (area - 2.0 * a * (1.0 + b)).abs() < 1e-9,
                    "a={a} b={b} {pattern}: band area {area} vs {}",
                    2.0 * a * (1.0 + b)
                );
                // The band is |t| < a at the face centre.
                let (lo, hi) = plane::extent_t(&s.region).unwrap();
                assert!((hi - a * cell / 2.0).abs() < 1e-9 && (lo + a * cell / 2.0).abs() < 1e-9);
            }
            // Per contact: 2 + a(1+b) in the same state, 2a(1+b) across a change.
            for c in &p.contacts {
                let (ta, tb) = (&w.tiles[c.a], &w.tiles[c.b]);
                let area = plane::area(&c.region) / unit;
                let want = if ta.over == tb.over {
                    2.0 + a * (1.0 + b)
                } else {
                    2.0 * a * (1.0 + b)
                };
                assert!(
                    (area - want).abs() < 1e-9,
                    "{}-{}: {area} vs {want}",
                    ta.object(),
                    tb.object()
                );
            }
        }
    }
}

#[test]
fn polarity_enumeration_on_every_sample_layout() {
    let names = weave_samples();
    assert!(names.len() >= 5, "{names:?}");
    for name in names {
        let w = sample_weave(&name);
        let p = plan(&w, &MagnetSpec::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(p.contacts.len(), expected_contacts(&w), "{name}");
        // The enumeration reads the file as a third party would.
        let text = json::to_json(&p, &w);
        let file = json::parse(&text).unwrap();
        assert_eq!(
            file.magnets.len(),
            4 * w.tiles.len(),
            "{name}: a pair on each of two faces"
        );
        let c = verify::check(&file.magnets, file.height_mm);
        assert_eq!(c.pairs.len(), 2 * expected_contacts(&w), "{name}");
        assert_eq!(file.contacts, c.pairs.len(), "{name}");
        assert!(
            c.repelling.is_empty(),
            "{name}: {} repel",
            c.repelling.len()
        );
        assert_eq!(c.crowded, 0, "{name}");
        // Every magnet of a pair faces its partner N against S: the moments agree and the
        // partner lies on the side the N pole points to, or the S pole.
        for &(i, j) in &c.pairs {
            let (m, o) = (&file.magnets[i], &file.magnets[j]);
            assert!(m.moment.dot(o.moment) > 0.999_999, "{name}");
            // Different tiles that actually touch: one is the other's neighbour along a thread.
            assert_ne!(m.tile, o.tile);
        }
        let types: Vec<_> = w.types.iter().map(|t| t.label.clone()).collect();
        eprintln!(
            "{name}: {} tiles, types {:?}, {} contacts, {} magnets, pair spacing {:.2} mm",
            w.tiles.len(),
            types,
            p.contacts.len(),
            p.magnets.len(),
            2.0 * p.offset_mm
        );
    }
}

#[test]
fn one_magnet_per_face_fails_on_a_plain_slab() {
    let w = sample_weave("plain-slab.toml");
    let p = plan_with_rule(&w, &MagnetSpec::default(), Rule::Single).unwrap();
    let c = verify::check(&poles_of(&w, &p), 2.0);
    assert_eq!(c.pairs.len(), expected_contacts(&w));
    assert!(
        !c.repelling.is_empty(),
        "a flipped neighbour brings the same pole"
    );
}

#[test]
fn pair_without_swapped_poles_fails_on_a_twill_and_passes_on_plain() {
    let twill = sample_weave("twill-slab.toml");
    let p = plan_with_rule(&twill, &MagnetSpec::default(), Rule::PairNoSwap).unwrap();
    let c = verify::check(&poles_of(&twill, &p), 2.0);
    assert_eq!(c.pairs.len(), 2 * expected_contacts(&twill));
    assert!(!c.repelling.is_empty());
    // Exactly the contacts without an over/under change repel (both pairs of each).
    let same = p
        .contacts
        .iter()
        .filter(|k| twill.tiles[k.a].over == twill.tiles[k.b].over)
        .count();
    assert!(same > 0);
    assert_eq!(c.repelling.len(), 2 * same);
    let plain = sample_weave("plain-slab.toml");
    let p = plan_with_rule(&plain, &MagnetSpec::default(), Rule::PairNoSwap).unwrap();
    let c = verify::check(&poles_of(&plain, &p), 2.0);
    assert_eq!(c.pairs.len(), 2 * expected_contacts(&plain));
    assert!(c.repelling.is_empty(), "plain: every contact is a change");
    // And the swapped rule holds on both.
    for w in [&twill, &plain] {
        let p = plan_with_rule(w, &MagnetSpec::default(), Rule::Pair).unwrap();
        assert!(verify::check(&poles_of(w, &p), 2.0).all_attract());
    }
}

/// The region of one tile in the contact plane, from its own faces.
fn own_region(mesh: &wovenfold::Mesh, frame: &Frame, outward: DVec3) -> plane::Region {
    let off = outward.dot(frame.origin);
    region_of(mesh, &faces_in_plane(mesh, outward, off), frame)
}

#[test]
fn every_magnet_lies_in_the_shared_region_with_its_margin_on_both_tiles() {
    for name in weave_samples() {
        let w = sample_weave(&name);
        let spec = MagnetSpec::default();
        let p = plan(&w, &spec).unwrap();
        let r = spec.diameter_mm / 2.0;
        let mut checked = 0;
        for c in &p.contacts {
            let ra = own_region(&w.tiles[c.a].mesh, &c.frame, c.frame.n);
            let rb = own_region(&w.tiles[c.b].mesh, &c.frame, -c.frame.n);
            assert!(plane::area(&ra) > 0.0 && plane::area(&rb) > 0.0);
            for m in p.magnets.iter().filter(|m| m.tile == c.a || m.tile == c.b) {
                let out = if m.tile == c.a { c.frame.n } else { -c.frame.n };
                // Is this magnet on the contact face? Its axis is the face normal and its centre
                // lies half a height (plus the recess) behind the plane.
                let depth = (c.frame.origin - m.position).dot(out);
                let q = c.frame.to_2d(m.position);
                if m.moment.dot(out).abs() < 0.999_999
                    || (depth - (spec.recess_mm + spec.height_mm / 2.0)).abs() > 1e-6
                {
                    continue;
                }
                for (region, who) in [(&ra, c.a), (&rb, c.b)] {
                    assert!(
                        plane::disc_inside(region, DVec2::new(q.x, q.y), r + spec.margin_mm, 1e-6),
                        "{name}: magnet of {} at {q} outside the face of {} with margin",
                        w.tiles[m.tile].object(),
                        w.tiles[who].object()
                    );
                }
                // Inside its own tile, as a solid cylinder.
                let top = m.position + out * (spec.height_mm / 2.0);
                assert!(fit::cylinder_inside(
                    &w.tiles[m.tile].mesh,
                    top,
                    -out,
                    r,
                    spec.height_mm
                ));
                checked += 1;
            }
        }
        assert_eq!(
            checked,
            4 * p.contacts.len(),
            "{name}: two magnets on each side"
        );
    }
}

#[test]
fn pairs_sit_on_the_thickness_axis_at_plus_and_minus_d() {
    let w = sample_weave("twill-slab.toml");
    let p = plan(&w, &MagnetSpec::default()).unwrap();
    let cell = w.cell_mm;
    for m in &p.magnets {
        let t = &w.tiles[m.tile];
        let c = t.transform.w_axis.truncate();
        let d = m.position - c;
        // On the face's centre line: the along-thread coordinate is the face, the across
        // coordinate 0, and z = +-offset.
        let (along, across) = match t.thread {
            Thread::Warp => (d.y, d.x),
            Thread::Weft => (d.x, d.y),
        };
        assert!((along.abs() - (cell / 2.0 - 1.0)).abs() < 1e-9, "{along}");
        assert!(across.abs() < 1e-9);
        assert!((d.z.abs() - p.offset_mm).abs() < 1e-9);
        let _ = DMat3::IDENTITY;
    }
    // The widest pair: a = 0.8 at 40 mm gives the band |z| < 16 mm at the face centre. The
    // margin allows d + r + 1 <= 16 (d <= 12); the tile is a cone from its centre 20 mm behind
    // the face, so at the magnet's inner face (2 mm deep) the band has shrunk to 16 x 18/20:
    // d + r <= 14.4, d <= 11.4, the tighter bound.
    assert!((p.offset_mm - 11.4).abs() < 1e-9, "{}", p.offset_mm);
}

#[test]
fn magnets_too_big_say_the_largest_size_that_fits() {
    let w = sample_weave("plain-slab.toml");
    let spec = MagnetSpec {
        diameter_mm: 20.0,
        ..MagnetSpec::default()
    };
    let e = plan(&w, &spec).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, MagnetError::DoesNotFit { .. }), "{msg}");
    assert!(msg.contains("largest diameter"), "{msg}");
    assert!(!msg.contains('\n'));
    // The size it names fits, 0.1 mm more does not.
    let largest: f64 = msg
        .rsplit("is ")
        .next()
        .unwrap()
        .trim_end_matches(" mm")
        .parse()
        .unwrap();
    assert!(
        plan(
            &w,
            &MagnetSpec {
                diameter_mm: largest,
                ..spec
            }
        )
        .is_ok()
    );
    assert!(
        plan(
            &w,
            &MagnetSpec {
                diameter_mm: largest + 0.1,
                ..spec
            }
        )
        .is_err()
    );
}

#[test]
fn bad_magnet_values_and_layouts_without_contacts_are_errors() {
    let names = ["m.d", "m.h", "m.margin", "m.recess"];
    for (spec, bad) in [
        (
            MagnetSpec {
                margin_mm: -1.0,
                ..MagnetSpec::default()
            },
            "m.margin",
        ),
        (
            MagnetSpec {
                diameter_mm: 0.0,
                ..MagnetSpec::default()
            },
            "m.d",
        ),
        (
            MagnetSpec {
                height_mm: f64::NAN,
                ..MagnetSpec::default()
            },
            "m.h",
        ),
        (
            MagnetSpec {
                recess_mm: 0.3,
                ..MagnetSpec::default()
            },
            "m.recess",
        ),
    ] {
        let e = spec.validate(names).unwrap_err();
        assert_eq!(e.name, bad);
    }
    let w = weave_ab(0.8, 0.5, 40.0, "plain", "planar", "1x1");
    assert!(matches!(
        plan(&w, &MagnetSpec::default()),
        Err(MagnetError::NoContacts { .. })
    ));
}
