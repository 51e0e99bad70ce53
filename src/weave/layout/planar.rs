//! The planar slab: W x H cubes, one congruent tile for every cell.
//!
//! Cell (R, C) is centred at (C, R, 0) x cell_mm. The type is the warp tile W in its own frame
//! (the unit cell scaled to mm, centred at the origin). Every placed tile is W under an exact
//! proper motion (rotation entries 0 and +-1, then the cell's translation), because W is
//! symmetric under the mirrors x -> -x and y -> -y (tile.md):
//! - weft-over cell: warp = W (identity); weft = M W = Rz(90) Rx(180) W: (x, y, z) -> (y, x, -z);
//! - warp-over cell: warp = Mz W = Rx(180) W: (x, y, z) -> (x, -y, -z);
//!   weft = Mz M W = Rz(90) W: (x, y, z) -> (-y, x, z).

use super::super::{Placed, Thread, TileType, WeaveSpec};
use crate::tile::Tile;
use glam::{DMat3, DMat4, DVec3};

/// The rotation placing W as the given thread in a cell of the given state.
pub fn rotation(warp_over: bool, thread: Thread) -> DMat3 {
    let rows = |r: [[f64; 3]; 3]| DMat3::from_cols_array_2d(&r).transpose();
    match (warp_over, thread) {
        (false, Thread::Warp) => DMat3::IDENTITY,
        (false, Thread::Weft) => rows([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]),
        (true, Thread::Warp) => rows([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]),
        (true, Thread::Weft) => rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]),
    }
}

/// The one type and every placed tile.
pub fn layout(spec: &WeaveSpec, tile: &Tile) -> (Vec<TileType>, Vec<Placed>) {
    let w = tile.scaled();
    let cell = tile.params.size_mm;
    let mut tiles = Vec::with_capacity(2 * spec.rows * spec.cols);
    for row in 0..spec.rows {
        for col in 0..spec.cols {
            let warp_over = spec.pattern.warp_over(row, col);
            let t = DVec3::new(col as f64 * cell, row as f64 * cell, 0.0);
            for thread in [Thread::Warp, Thread::Weft] {
                let r = rotation(warp_over, thread);
                let transform = DMat4::from_cols(
                    r.x_axis.extend(0.0),
                    r.y_axis.extend(0.0),
                    r.z_axis.extend(0.0),
                    t.extend(1.0),
                );
                let mut mesh = w.clone();
                for p in &mut mesh.positions {
                    *p = r * *p + t;
                }
                tiles.push(Placed {
                    row,
                    col,
                    thread,
                    over: warp_over == (thread == Thread::Warp),
                    type_index: 0,
                    transform,
                    mesh,
                });
            }
        }
    }
    let ty = TileType {
        label: "A".into(),
        volume_mm3: w.volume(),
        mesh: w,
        count: tiles.len(),
        mirror_of: None,
    };
    (vec![ty], tiles)
}
