//! Analyses on the assembled system.

pub mod newmark;
