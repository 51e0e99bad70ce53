//! Fold dashes for laser files: where along a fold the beam cuts (or scores, or marks).
//!
//! A fold of length `L` keeps an uncut bridge at both ends, `bridge` or the end's web
//! clearance (see [`super::piece`]) if that is longer; the rest, `A = L - bridges`, holds
//! dashes of at least `dash` separated by gaps of exactly `gap`:
//!
//! 1. `gap = 0` (continuous treatment): one dash over `A`.
//! 2. `A >= dash`: `n = floor((A + gap) / (dash + gap))` dashes, stretched to fill `A` exactly
//!    (bridges and gaps keep their lengths; dashes grow by less than `(dash + gap) / n`).
//! 3. `MIN_DASH_MM <= A < dash`: one short dash over `A`, centred.
//! 4. `A < MIN_DASH_MM`: fallback, the middle third of the fold (the bridges shrink to `L / 3`
//!    each, never below the web clearances) if that is at least `MIN_DASH_MM` long.
//! 5. Otherwise the fold gets no dash at all and is counted in the report: fold it by hand.
//!
//! **Valley folds** get their own pattern so that a laser-cut part tells a folder which way to
//! fold ([`valley_dash_intervals`]): long and short dashes alternate (`— - — - —`), the short
//! ones [`VALLEY_SHORT_FRACTION`] of a dash (at least [`MIN_DASH_MM`]), the long ones stretched
//! to fill the fold; a continuous treatment (`gap = 0`) becomes dashes with [`VALLEY_GAP_MM`]
//! gaps. Folds too short for three dashes keep the mountain pattern.

/// Shortest dash (mm) worth sending to a laser.
pub const MIN_DASH_MM: f64 = 0.5;

/// Length of a valley fold's short dashes, as a fraction of the material's dash.
pub const VALLEY_SHORT_FRACTION: f64 = 0.3;
/// Gap (mm) of a valley fold on a material scored continuously (`gap = 0`).
pub const VALLEY_GAP_MM: f64 = 1.0;

/// Relative slack when counting how many dashes fit, so rounding cannot drop one.
const COUNT_SLACK: f64 = 1e-9;

/// Dashes along a fold of length `len` (mm) as (start, end) distances from its first end;
/// `web` is the clear distance each end needs besides the bridge (0 for none). Degenerate
/// input (a non-finite or non-positive length, a NaN setting) gives no dash.
pub fn dash_intervals(
    len: f64,
    dash: f64,
    gap: f64,
    bridge: f64,
    web: [f64; 2],
) -> Vec<(f64, f64)> {
    let ok = len.is_finite() && len > 0.0 && dash > 0.0 && gap >= 0.0 && bridge >= 0.0;
    if !(ok && web[0] >= 0.0 && web[1] >= 0.0) {
        return Vec::new();
    }
    let (s0, e0) = (bridge.max(web[0]), len - bridge.max(web[1]));
    let avail = e0 - s0;
    if gap == 0.0 && avail >= MIN_DASH_MM {
        return vec![(s0, e0)];
    }
    if avail >= dash {
        let n = ((avail + gap) / (dash + gap) + COUNT_SLACK)
            .floor()
            .max(1.0);
        let d = (avail - (n - 1.0) * gap) / n;
        return (0..n as usize)
            .map(|k| {
                let s = s0 + k as f64 * (d + gap);
                (s, s + d)
            })
            .collect();
    }
    if avail >= MIN_DASH_MM {
        return vec![(s0, e0)];
    }
    let (s, e) = ((len / 3.0).max(web[0]), (2.0 * len / 3.0).min(len - web[1]));
    if e - s >= MIN_DASH_MM {
        return vec![(s, e)];
    }
    Vec::new()
}

/// Dashes of a valley fold (see the module docs): long and short dashes alternating, starting
/// and ending with a long one, within the same bridges and webs as [`dash_intervals`].
pub fn valley_dash_intervals(
    len: f64,
    dash: f64,
    gap: f64,
    bridge: f64,
    web: [f64; 2],
) -> Vec<(f64, f64)> {
    let plain = dash_intervals(len, dash, gap, bridge, web);
    if plain.is_empty() || dash.is_nan() || dash <= 0.0 {
        return plain;
    }
    let gap = if gap > 0.0 { gap } else { VALLEY_GAP_MM };
    let short = (VALLEY_SHORT_FRACTION * dash).max(MIN_DASH_MM);
    let (s0, e0) = (plain[0].0, plain[plain.len() - 1].1);
    let avail = e0 - s0;
    // m = 2k + 1 dashes: k + 1 long (>= dash), k short, 2k gaps.
    let k = ((avail - dash) / (dash + short + 2.0 * gap) + COUNT_SLACK).floor();
    if k.is_nan() || k < 1.0 {
        return plain;
    }
    let long = (avail - k * short - 2.0 * k * gap) / (k + 1.0);
    let mut out = Vec::with_capacity(2 * k as usize + 1);
    let mut x = s0;
    for i in 0..(2 * k as usize + 1) {
        let d = if i % 2 == 0 { long } else { short };
        out.push((x, x + d));
        x += d + gap;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const NO_WEB: [f64; 2] = [0.0, 0.0];

    fn total(v: &[(f64, f64)]) -> f64 {
        v.iter().map(|(a, b)| b - a).sum()
    }

    #[test]
    fn regular_pattern_keeps_bridges_and_gaps() {
        // 50 mm fold, 3/2 dashes, 2 mm bridges: A = 46, n = floor(48 / 5) = 9.
        let d = dash_intervals(50.0, 3.0, 2.0, 2.0, NO_WEB);
        assert_eq!(d.len(), 9);
        assert!((d[0].0 - 2.0).abs() < 1e-12 && (d[8].1 - 48.0).abs() < 1e-12);
        for w in d.windows(2) {
            assert!((w[1].0 - w[0].1 - 2.0).abs() < 1e-12, "gap");
        }
        assert!(d.iter().all(|(a, b)| b - a >= 3.0));
        assert!((total(&d) - (46.0 - 8.0 * 2.0)).abs() < 1e-9);
    }

    #[test]
    fn exact_fit_and_continuous() {
        // A = 13 = 3 dashes of 3 + 2 gaps of 2.
        let d = dash_intervals(17.0, 3.0, 2.0, 2.0, NO_WEB);
        assert_eq!(d.len(), 3);
        assert!((d[2].1 - 15.0).abs() < 1e-12);
        assert_eq!(
            dash_intervals(30.0, 10.0, 0.0, 2.0, NO_WEB),
            vec![(2.0, 28.0)]
        );
    }

    #[test]
    fn short_folds() {
        // Short centred dash: A = 1 < dash 3.
        assert_eq!(dash_intervals(5.0, 3.0, 2.0, 2.0, NO_WEB), vec![(2.0, 3.0)]);
        // Fallback: A < 0.5 but L >= 1.5.
        let d = dash_intervals(3.0, 3.0, 2.0, 2.0, NO_WEB);
        assert_eq!(d.len(), 1);
        assert!((d[0].0 - 1.0).abs() < 1e-12 && (d[0].1 - 2.0).abs() < 1e-12);
        // Too short for anything.
        assert!(dash_intervals(1.0, 3.0, 2.0, 2.0, NO_WEB).is_empty());
        assert!(dash_intervals(f64::NAN, 3.0, 2.0, 2.0, NO_WEB).is_empty());
        assert!(dash_intervals(0.0, 3.0, 2.0, 2.0, NO_WEB).is_empty());
    }

    #[test]
    fn webs_push_dashes_away_from_crowded_ends() {
        // A 50 mm fold whose first end needs 6 mm clear: dashes start at 6, end at 48.
        let d = dash_intervals(50.0, 3.0, 2.0, 2.0, [6.0, 0.0]);
        assert!((d[0].0 - 6.0).abs() < 1e-12 && (d.last().unwrap().1 - 48.0).abs() < 1e-12);
        // A 10 mm fold crowded at both ends (4.8 mm each): the fallback respects the webs too.
        assert!(dash_intervals(10.0, 3.0, 2.0, 2.0, [4.8, 4.8]).is_empty());
        assert_eq!(
            dash_intervals(10.0, 3.0, 2.0, 0.5, [4.0, 4.0]),
            vec![(4.0, 6.0)]
        );
    }

    #[test]
    fn valleys_alternate_long_and_short() {
        // 50 mm, 3/2 dashes, 2 mm bridges: A = 46, k = floor(43 / 7.9) = 5: 11 dashes.
        let v = valley_dash_intervals(50.0, 3.0, 2.0, 2.0, NO_WEB);
        assert_eq!(v.len(), 11);
        assert!((v[0].0 - 2.0).abs() < 1e-12 && (v[10].1 - 48.0).abs() < 1e-9);
        for (i, (a, b)) in v.iter().enumerate() {
            let d = b - a;
            if i % 2 == 0 {
                assert!(d >= 3.0 - 1e-12, "long {d}");
            } else {
                assert!((d - 0.9).abs() < 1e-12, "short {d}");
            }
        }
        for w in v.windows(2) {
            assert!((w[1].0 - w[0].1 - 2.0).abs() < 1e-9);
        }
        // Continuous scoring: valleys get gaps; a short fold keeps the plain pattern.
        let c = valley_dash_intervals(30.0, 10.0, 0.0, 2.0, NO_WEB);
        assert!(c.len() >= 3 && (c[1].0 - c[0].1 - VALLEY_GAP_MM).abs() < 1e-9);
        assert_eq!(
            valley_dash_intervals(8.0, 3.0, 2.0, 2.0, NO_WEB),
            dash_intervals(8.0, 3.0, 2.0, 2.0, NO_WEB)
        );
    }

    #[test]
    fn dashes_stay_inside_the_bridges() {
        for i in 1..400 {
            let len = 0.25 * i as f64;
            for (dash, gap, bridge) in [(3.0, 2.0, 2.0), (1.0, 1.0, 0.0), (5.0, 0.0, 1.5)] {
                for (a, b) in dash_intervals(len, dash, gap, bridge, NO_WEB) {
                    assert!(a >= -1e-12 && b <= len + 1e-12 && b - a >= MIN_DASH_MM - 1e-12);
                    assert!(a >= bridge.min(len / 3.0) - 1e-12, "len {len}");
                }
            }
        }
    }
}
