//! The TOML job that drives `wovenfold build` (filled in below).
