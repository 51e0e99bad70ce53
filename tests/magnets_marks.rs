//! Pocket marks on the net of the plain slab's tile: every pocket lands inside a face of the
//! net, and the net is a congruent copy: the two marks of a face are as far apart as the pair.

use wovenfold::magnets::{MagnetSpec, plan};
use wovenfold::sheets::compose::marks::pocket_marks;
use wovenfold::weave::layout::{WeaveRequest, WeaveSpec};
use wovenfold::weave::{NoProgress, build};
use wovenfold::{Tile, TileParams};

#[test]
fn pockets_map_onto_the_net_at_true_distances() {
    let req = WeaveRequest {
        pattern: "twill-2/1".into(),
        layout: "planar".into(),
        cells: "3x3".into(),
        ..WeaveRequest::default()
    };
    let spec = WeaveSpec::from_request(&req, "", 50.0, &|_| Err(String::new())).unwrap();
    let tile = Tile::new(&TileParams::unit(0.8, 0.5).unwrap()).unwrap();
    let w = build(&spec, &tile, &NoProgress).unwrap();
    let p = plan(&w, &MagnetSpec::default()).unwrap();
    let u = wovenfold::unfold::unfold(&w.types[0].mesh, &Default::default()).unwrap();
    let marks = pocket_marks(&u.net, &u.mesh, &p.pockets, 3.0);
    assert_eq!(marks.len(), p.pockets.len());
    assert_eq!(marks.len(), 4);
    assert_eq!(marks.iter().filter(|m| m.pole == "N").count(), 2);
    for pair in marks.chunks(2) {
        assert_eq!(pair[0].face, pair[1].face);
        let d = (pair[0].centre - pair[1].centre).length();
        assert!((d - 2.0 * p.offset_mm).abs() < 1e-6, "{d}");
        assert_ne!(pair[0].pole, pair[1].pole);
    }
}
