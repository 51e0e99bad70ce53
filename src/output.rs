//! Atomic, deterministic output (filled in below).
