//! Tile strategy (todo)
