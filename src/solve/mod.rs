//! Analyses on the assembled system.
//!
//! - [`statics`]: static deflection, mesh forces, bearing reactions, force balance;
//! - [`ste`]: static transmission error over a mesh cycle;
//! - [`modal`]: natural frequencies, M-orthonormal mode shapes, mode kinds from energy;
//! - [`newmark`]: time integration;
//! - [`spectrum`]: windowed amplitude spectra with named lines.

pub mod linear;
pub mod modal;
pub mod newmark;
pub mod spectrum;
pub mod statics;
pub mod ste;
