//! Newmark time integration (placeholder, filled by the dynamics work).
