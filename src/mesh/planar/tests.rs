//! Tests of the planar module: every triangulation tiles its polygon (n - 2 triangles, each
//! counter-clockwise, areas summing to the polygon's, every polygon edge used once and every
//! diagonal once each way, so no triangle lies outside), and the grid ear clipper gives the
//! same triangles as the all-vertex clipper it replaced.

use super::*;
use crate::mesh::metrics::polygon_area;
use glam::{DMat3, DVec2, DVec3};
use proptest::prelude::*;

fn tri_area(points: &[DVec3], t: [usize; 3]) -> DVec3 {
    0.5 * (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]])
}

/// Checks that `tris` is a valid triangulation of the simple planar polygon `points`:
/// n - 2 triangles, each with positive area along the polygon normal, areas summing to
/// the polygon area, and every polygon edge used once in its direction while every other
/// edge is used once in each direction (so the triangles tile the polygon).
///
/// With `exact` (points exactly in a coordinate plane) every triangle must have a clearly
/// positive area; otherwise rounding may make a collinear vertex slightly convex, which
/// legitimately gives a sliver ear, so only a non-negative area (up to rounding) is asked.
fn assert_valid_triangulation(points: &[DVec3], tris: &[[usize; 3]], exact: bool) {
    let n = points.len();
    assert_eq!(tris.len(), n - 2, "{tris:?}");
    let normal = newell(points).normalize();
    let area = polygon_area(points);
    let mut sum = 0.0;
    let mut directed: HashMap<(usize, usize), usize> = HashMap::new();
    for &t in tris {
        let a = tri_area(points, t);
        let min = if exact { 1e-12 * area } else { -1e-12 * area };
        assert!(a.dot(normal) > min, "triangle {t:?} has area {a}");
        sum += a.length();
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    assert!(
        (sum - area).abs() <= 1e-12 * area.max(1.0),
        "{sum} vs {area}"
    );
    for (&(i, j), &count) in &directed {
        assert_eq!(count, 1, "edge {i}->{j} used {count} times");
        let boundary = j == (i + 1) % n;
        assert!(
            boundary || directed.contains_key(&(j, i)),
            "diagonal {i}->{j} has no twin"
        );
    }
    for i in 0..n {
        assert!(directed.contains_key(&(i, (i + 1) % n)), "edge {i} missing");
    }
}

/// The same check for a counter-clockwise polygon in the plane.
fn assert_tiles_2d(p: &[DVec2], tris: &[[usize; 3]]) {
    let lifted: Vec<DVec3> = p.iter().map(|q| q.extend(0.0)).collect();
    assert_valid_triangulation(&lifted, tris, true);
}

/// The ear clipper the STL writer used before the shared one: every remaining vertex is
/// tested against every candidate ear. The reference for [`ear_clip`].
fn all_vertex_clip(p: &[DVec2]) -> Vec<[usize; 3]> {
    let n = p.len();
    if n == 3 {
        return vec![[0, 1, 2]];
    }
    let o = |a: usize, b: usize, c: usize| orient(p[a], p[b], p[c]);
    let mut prev: Vec<usize> = (0..n).map(|i| (i + n - 1) % n).collect();
    let mut next: Vec<usize> = (0..n).map(|i| (i + 1) % n).collect();
    let is_ear = |prev: &[usize], next: &[usize], b: usize| {
        let (a, c) = (prev[b], next[b]);
        if o(a, b, c) <= 0.0 {
            return false;
        }
        let mut q = next[c];
        while q != a {
            if p[q] != p[a]
                && p[q] != p[c]
                && o(a, b, q) >= 0.0
                && o(b, c, q) >= 0.0
                && o(c, a, q) >= 0.0
            {
                return false;
            }
            q = next[q];
        }
        true
    };
    let (mut tris, mut remaining, mut cur, mut misses) = (Vec::new(), n, 0, 0);
    while remaining > 3 {
        let clip = if is_ear(&prev, &next, cur) {
            Some(cur)
        } else {
            misses += 1;
            (misses >= remaining).then(|| {
                let (mut best, mut best_o, mut q) = (cur, f64::NEG_INFINITY, cur);
                for _ in 0..remaining {
                    if o(prev[q], q, next[q]) > best_o {
                        best_o = o(prev[q], q, next[q]);
                        best = q;
                    }
                    q = next[q];
                }
                best
            })
        };
        match clip {
            Some(b) => {
                let (a, c) = (prev[b], next[b]);
                tris.push([a, b, c]);
                next[a] = c;
                prev[c] = a;
                remaining -= 1;
                misses = 0;
                cur = a;
            }
            None => cur = next[cur],
        }
    }
    tris.push([prev[cur], cur, next[cur]]);
    tris
}

fn lift(points: &[DVec2], m: DMat3, t: DVec3) -> Vec<DVec3> {
    points.iter().map(|p| m * p.extend(0.0) + t).collect()
}

fn l_shape() -> Vec<DVec2> {
    [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)]
        .map(|(x, y)| DVec2::new(x, y))
        .to_vec()
}

/// A comb: a base with a collinear vertex at every integer, and three teeth whose inner
/// corners are collinear with each other and with the tooth tips.
fn comb() -> Vec<DVec2> {
    let mut v: Vec<DVec2> = (0..=6).map(|x| DVec2::new(x as f64, 0.0)).collect();
    v.extend(
        [
            (6., 1.),
            (6., 3.),
            (5., 3.),
            (5., 1.),
            (4., 1.),
            (4., 2.),
            (4., 3.),
            (3., 3.),
            (3., 1.),
            (2., 1.),
            (2., 3.),
            (1., 3.),
            (1., 1.),
            (0.5, 1.),
            (0., 1.),
        ]
        .map(|(x, y)| DVec2::new(x, y)),
    );
    v
}

/// A long comb: `teeth` teeth of height 10 along a base of width 2 * teeth.
fn long_comb(teeth: usize) -> Vec<DVec2> {
    let mut p = vec![
        DVec2::new(2.0 * teeth as f64, -1.0),
        DVec2::new(2.0 * teeth as f64, 0.0),
    ];
    for k in (0..teeth).rev() {
        let x = 2.0 * k as f64;
        p.push(DVec2::new(x + 1.0, 0.0));
        p.push(DVec2::new(x + 1.0, 10.0));
        p.push(DVec2::new(x, 10.0));
        p.push(DVec2::new(x, 0.0));
    }
    p.pop();
    p.push(DVec2::new(0.0, -1.0));
    p
}

/// Rotations, with whether they map the xy plane exactly onto a coordinate plane.
fn rotations() -> Vec<(DMat3, bool)> {
    let (x, y, z) = (DVec3::X, DVec3::Y, DVec3::Z);
    vec![
        (DMat3::IDENTITY, true),
        (DMat3::from_cols(x, -y, -z), true), // normal -z
        (DMat3::from_cols(y, z, x), true),   // normal +x
        (DMat3::from_cols(-z, x, -y), true), // normal -y
        (DMat3::from_cols(z, -y, x), true),  // normal -x
        (
            DMat3::from_euler(glam::EulerRot::XYZ, 0.3, -1.1, 2.0),
            false,
        ),
        (DMat3::from_rotation_x(std::f64::consts::FRAC_PI_2), false),
    ]
}

#[test]
fn triangulates_l_shape_in_any_plane() {
    for (m, exact) in rotations() {
        assert!((m.determinant() - 1.0).abs() < 1e-12);
        let pts = lift(&l_shape(), m, DVec3::new(1.0, -2.0, 3.0));
        let tris = triangulate_face(&pts);
        assert_valid_triangulation(&pts, &tris, exact);
        let sum: f64 = tris.iter().map(|&t| tri_area(&pts, t).length()).sum();
        assert!((sum - 3.0).abs() < 1e-12);
    }
}

#[test]
fn triangulates_comb_with_collinear_vertices() {
    let base = comb();
    for (m, exact) in rotations() {
        for start in 0..base.len() {
            let mut rot = base.clone();
            rot.rotate_left(start);
            let pts = lift(&rot, m, DVec3::new(0.5, 0.25, -4.0));
            let tris = triangulate_face(&pts);
            assert_valid_triangulation(&pts, &tris, exact);
            assert_eq!(tris, all_vertex_clip(&project(&pts).unwrap_or_default()));
            // Shoelace area of the comb: base 6 x 1 plus three 1 x 2 teeth.
            assert!((polygon_area(&pts) - 12.0).abs() < 1e-12);
        }
    }
}

#[test]
fn triangulates_rectangle_with_t_junction_vertices() {
    let mut pts: Vec<DVec3> = (0..=10)
        .map(|i| DVec3::new(i as f64 * 0.1, 0., 0.))
        .collect();
    pts.push(DVec3::new(1.0, 0.5, 0.0));
    pts.push(DVec3::new(0.0, 0.5, 0.0));
    let tris = triangulate_face(&pts);
    assert_valid_triangulation(&pts, &tris, true);
}

#[test]
fn a_loop_triangulates_like_its_lift() {
    for poly in [l_shape(), comb(), long_comb(30)] {
        let mut cw = poly.clone();
        cw.reverse();
        for p in [poly, cw] {
            let lifted: Vec<DVec3> = p.iter().map(|q| q.extend(0.0)).collect();
            assert_eq!(triangulate_loop(&p), triangulate_face(&lifted));
        }
    }
    assert_tiles_2d(&comb(), &triangulate_loop(&comb()));
}

#[test]
fn degenerate_loops_do_not_panic() {
    let p = DVec3::new;
    let cases: Vec<Vec<DVec3>> = vec![
        vec![],
        vec![p(0., 0., 0.)],
        vec![p(0., 0., 0.), p(1., 0., 0.)],
        vec![p(0., 0., 0.), p(1., 0., 0.), p(2., 0., 0.), p(3., 0., 0.)],
        vec![p(1., 1., 1.); 6],
        vec![
            p(0., 0., 0.),
            p(1., 0., 0.),
            p(f64::NAN, 0., 0.),
            p(0., 1., 0.),
        ],
        vec![
            p(0., 0., 0.),
            p(f64::INFINITY, 0., 0.),
            p(1., 1., 0.),
            p(0., 1., 0.),
        ],
        // A bow tie (self-intersecting).
        vec![p(0., 0., 0.), p(1., 1., 0.), p(1., 0., 0.), p(0., 1., 0.)],
        // Repeated consecutive points.
        vec![
            p(0., 0., 0.),
            p(1., 0., 0.),
            p(1., 0., 0.),
            p(1., 1., 0.),
            p(0., 1., 0.),
            p(0., 1., 0.),
        ],
    ];
    for pts in cases {
        let tris = triangulate_face(&pts);
        assert!(tris.len() <= pts.len().saturating_sub(2), "{pts:?}");
        assert!(tris.iter().flatten().all(|&i| i < pts.len()));
        let flat: Vec<DVec2> = pts.iter().map(|q| q.truncate()).collect();
        let tris = triangulate_loop(&flat);
        assert!(tris.len() <= pts.len().saturating_sub(2), "{pts:?}");
    }
    // Repeated points: the area is still covered exactly, without negative triangles.
    let sq = vec![
        p(0., 0., 0.),
        p(1., 0., 0.),
        p(1., 0., 0.),
        p(1., 1., 0.),
        p(0., 1., 0.),
        p(0., 1., 0.),
    ];
    let tris = triangulate_face(&sq);
    assert_eq!(tris.len(), 4);
    let sum: f64 = tris.iter().map(|&t| tri_area(&sq, t).z).sum();
    assert!((sum - 1.0).abs() < 1e-15);
    assert!(tris.iter().all(|&t| tri_area(&sq, t).z >= 0.0));
}

#[test]
fn huge_convex_polygon_is_split_balanced() {
    let n = 100_000;
    let p: Vec<DVec2> = (0..n)
        .map(|i| DVec2::from_angle(std::f64::consts::TAU * i as f64 / n as f64) * 50.0)
        .collect();
    assert!(is_convex(&p));
    let t = triangulate_polygon(&p);
    assert_eq!(t.len(), n - 2);
    let total: f64 = (0..n).map(|i| p[i].perp_dot(p[(i + 1) % n])).sum();
    let sum: f64 = t
        .iter()
        .map(|t| (p[t[1]] - p[t[0]]).perp_dot(p[t[2]] - p[t[0]]))
        .sum();
    assert!((total - sum).abs() <= 1e-9 * total, "{total} vs {sum}");
    assert!(t.iter().all(|t| orient(p[t[0]], p[t[1]], p[t[2]]) > 0.0));
    // Balanced: the longest side of the largest triangles is the chord of a third; the
    // number of triangles longer than a tenth of the radius is small.
    let long = t.iter().filter(|t| p[t[0]].distance(p[t[2]]) > 5.0).count();
    assert!(long < 100, "{long} long triangles");
}

#[test]
fn star_polygon_is_tiled() {
    let n = 2000;
    let p: Vec<DVec2> = (0..n)
        .map(|i| {
            let r = if i % 2 == 0 { 50.0 } else { 20.0 };
            DVec2::from_angle(std::f64::consts::TAU * i as f64 / n as f64) * r
        })
        .collect();
    assert!(!is_convex(&p));
    let tris = ear_clip(&p);
    assert_tiles_2d(&p, &tris);
    assert_eq!(triangulate_polygon(&p), tris);
}

#[test]
fn long_comb_is_tiled_like_the_all_vertex_clipper() {
    let p = long_comb(200);
    let tris = ear_clip(&p);
    assert_tiles_2d(&p, &tris);
    assert_eq!(tris, all_vertex_clip(&p));
}

#[test]
fn convex_pieces_tile_the_comb() {
    let pts = lift(&comb(), DMat3::IDENTITY, DVec3::ZERO);
    assert!(!is_convex_face(&pts));
    let pieces = convex_pieces(&pts);
    // Three teeth cannot be fewer than four convex pieces; Hertel-Mehlhorn keeps it small.
    assert!((4..12).contains(&pieces.len()), "{} pieces", pieces.len());
    let mut area = 0.0;
    for piece in &pieces {
        let q: Vec<DVec3> = piece.iter().map(|&i| pts[i]).collect();
        assert!(is_convex_face(&q), "{piece:?}");
        area += newell(&q).z / 2.0;
    }
    assert!((area - 12.0).abs() < 1e-12, "{area}");
}

/// A polygon star-shaped about the origin (hence simple) from angles and radii; `None`
/// unless every angular gap between consecutive vertices, the wrap-around one included, is
/// below pi (otherwise an edge could cross the closing edge).
fn star(mut angles: Vec<f64>, radii: Vec<f64>) -> Option<Vec<DVec2>> {
    angles.sort_by(f64::total_cmp);
    angles.dedup();
    let n = angles.len();
    let gaps_ok = n >= 3
        && (0..n).all(|i| {
            let gap = (angles[(i + 1) % n] - angles[i]).rem_euclid(std::f64::consts::TAU);
            gap < std::f64::consts::PI - 1e-3
        });
    gaps_ok.then(|| {
        angles
            .iter()
            .zip(radii.iter().cycle())
            .map(|(&a, &r)| DVec2::new(r * a.cos(), r * a.sin()))
            .collect()
    })
}

proptest! {
    #[test]
    fn star_polygons_are_tiled_exactly(
        angles in prop::collection::vec(0.0f64..std::f64::consts::TAU, 3..40),
        radii in prop::collection::vec(0.2f64..3.0, 1..40),
        rx in -3.0f64..3.0, ry in -3.0f64..3.0, rz in -3.0f64..3.0,
    ) {
        let outline = star(angles, radii);
        prop_assume!(outline.is_some());
        let outline = outline.unwrap_or_default();
        let m = DMat3::from_euler(glam::EulerRot::XYZ, rx, ry, rz);
        let pts = lift(&outline, m, DVec3::new(0.3, -0.2, 0.1));
        // Skip slivers too thin to judge with a relative area tolerance.
        prop_assume!(polygon_area(&pts) > 1e-3);
        let tris = triangulate_face(&pts);
        prop_assert_eq!(tris.len(), pts.len() - 2);
        let normal = newell(&pts).normalize();
        let sum: f64 = tris.iter().map(|&t| tri_area(&pts, t).dot(normal)).sum();
        prop_assert!((sum - polygon_area(&pts)).abs() < 1e-9);
        prop_assert!(tris.iter().all(|&t| tri_area(&pts, t).dot(normal) > -1e-12));
    }

    /// Star polygons with integer corners (exact, so simple; many collinear corners and
    /// T-junction-like straight runs): the grid clipper picks the all-vertex clipper's ears.
    #[test]
    fn grid_clipper_matches_the_all_vertex_clipper(
        picks in prop::collection::vec(0usize..1000, 3..40),
        radii in prop::collection::vec(1i32..6, 1..40),
    ) {
        // Primitive integer directions, |x|, |y| <= 3, by angle.
        let gcd = |mut a: i32, mut b: i32| {
            while b != 0 {
                (a, b) = (b, a % b);
            }
            a
        };
        let mut dirs: Vec<(i32, i32)> = (-3i32..=3)
            .flat_map(|x| (-3i32..=3).map(move |y| (x, y)))
            .filter(|&(x, y)| gcd(x.abs(), y.abs()) == 1)
            .collect();
        let angle = |d: (i32, i32)| f64::from(d.1).atan2(f64::from(d.0));
        dirs.sort_by(|a, b| angle(*a).total_cmp(&angle(*b)));
        let mut idx: Vec<usize> = picks.iter().map(|i| i % dirs.len()).collect();
        idx.sort_unstable();
        idx.dedup();
        let k = idx.len();
        let gaps_ok = k >= 3
            && (0..k).all(|i| {
                let gap = (angle(dirs[idx[(i + 1) % k]]) - angle(dirs[idx[i]]))
                    .rem_euclid(std::f64::consts::TAU);
                gap < std::f64::consts::PI - 1e-3
            });
        prop_assume!(gaps_ok);
        let p: Vec<DVec2> = idx
            .iter()
            .zip(radii.iter().cycle())
            .map(|(&i, &r)| DVec2::new(f64::from(dirs[i].0 * r), f64::from(dirs[i].1 * r)))
            .collect();
        let tris = ear_clip(&p);
        prop_assert_eq!(&tris, &all_vertex_clip(&p));
        assert_tiles_2d(&p, &tris);
    }

    #[test]
    fn arbitrary_loops_terminate_without_panic(
        pts in prop::collection::vec(
            (prop_oneof![-2.0f64..2.0, Just(0.0), Just(1.0), Just(f64::NAN)],
             prop_oneof![-2.0f64..2.0, Just(0.0), Just(1.0)],
             prop_oneof![-2.0f64..2.0, Just(0.0), Just(f64::INFINITY)]),
            0..30,
        ),
    ) {
        let pts: Vec<DVec3> = pts.into_iter().map(|(x, y, z)| DVec3::new(x, y, z)).collect();
        let tris = triangulate_face(&pts);
        prop_assert!(tris.len() <= pts.len().saturating_sub(2));
        prop_assert!(tris.iter().flatten().all(|&i| i < pts.len()));
    }
}
