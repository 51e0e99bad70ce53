use std::time::Instant;
use wovenfold::unfold::{Prepared, tile_net};
use wovenfold::{Scheme, Smoothing, Tile, TileParams};

#[test]
fn explore_tiles() {
    for n in 0..=4 {
        for scheme in [Scheme::Corner, Scheme::Vertex, Scheme::Limit] {
            if n == 0 && scheme != Scheme::Corner { continue; }
            let mut fails = 0; let mut worst_h = f64::INFINITY; let mut tmax: f64 = 0.0; let mut total = 0;
            for ai in (0..=10).step_by(2) { for bi in (0..=10).step_by(2) {
                let a = 0.5 + 0.05 * ai as f64; let b = 0.1 * bi as f64;
                let p = TileParams::new(a, b, Smoothing::new(scheme, n).unwrap(), 50.0).unwrap();
                let t = Tile::new(&p).unwrap();
                let m = t.scaled();
                let t0 = Instant::now();
                let prep = Prepared::new(&m).unwrap();
                let l = tile_net::unfold_tile(&prep);
                let dt = t0.elapsed().as_secs_f64();
                tmax = tmax.max(dt); total += 1;
                match l { None => { fails += 1; if fails < 4 { println!("  fail a={a:.2} b={b:.1} {scheme} {n}"); } }
                  Some(l) => {
                    let net = prep.net(&l.fold);
                    let ov = prep.count_overlaps(&net);
                    assert_eq!(net.pieces.len(), 1, "a={a} b={b}");
                    assert_eq!(ov, 0);
                    worst_h = worst_h.min(l.min_hinge);
                  } }
            }}
            println!("n={n} {scheme}: {total} tiles, {fails} fail, worst hinge {worst_h:.2} mm, max time {:.4}s", tmax);
        }
    }
}
