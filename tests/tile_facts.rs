use wovenfold::{Scheme, Smoothing, Tile, TileParams};
use wovenfold::mesh::Topology;

#[test]
fn quick() {
    for (a, b) in [(0.5, 0.5), (1.0, 0.0), (1.0, 1.0), (0.75, 0.25), (0.8, 0.5), (1.0, 0.5), (0.3, 1.0)] {
        for (scheme, n) in [(Scheme::Corner, 0), (Scheme::Corner, 1), (Scheme::Vertex, 1), (Scheme::Limit, 2)] {
            let p = TileParams::new(a, b, Smoothing::new(scheme, n).unwrap(), 50.0).unwrap();
            let t = Tile::new(&p).unwrap();
            let top = Topology::new(&t.warp);
            let w = t.weft();
            println!("a={a} b={b} {scheme} {n}: V={} F={} vol={:.9} area={:.6} corners={} angle={:.3} closed={} wvol={:.9}",
                t.warp.vertex_count(), t.warp.face_count(), t.warp.volume(), t.warp.area(), t.curve.corners(),
                t.centre_angle_sum().to_degrees(), top.is_closed_oriented(), w.volume());
        }
    }
}
