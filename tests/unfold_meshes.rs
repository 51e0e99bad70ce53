use std::time::Instant;
use wovenfold::mesh::obj::read_obj;
use wovenfold::unfold::{Prepared, UnfoldOptions, greedy, planarize};

#[test]
fn explore() {
    for name in ["cube", "icosphere1", "icosphere2", "spot_control_mesh", "fuze", "spot_quadrangulated"] {
        let m = read_obj(std::path::Path::new(&format!("../shared/meshes/{name}.obj"))).unwrap();
        let (m, split) = planarize(&m, 1e-6);
        let t0 = Instant::now();
        let prep = Prepared::new(&m).unwrap();
        let t1 = t0.elapsed().as_secs_f64();
        for restarts in [1, 4, 16] {
            let t0 = Instant::now();
            let o = greedy::search(&prep, &UnfoldOptions { restarts, ..Default::default() });
            let dt = t0.elapsed().as_secs_f64();
            let net = prep.net(&o.fold);
            let ov = prep.count_overlaps(&net);
            println!("{name}: faces {} split {} prep {:.4}s restarts {restarts}: pieces {} overlaps {ov} time {:.4}s (best restart {})",
                m.faces.len(), split.len(), t1, o.pieces, dt, o.restart);
        }
    }
}
