//! Time-varying excitation of the gear transmission: mesh stiffness, transmission error and
//! bearing stiffness variation.
//!
//! All quantities are SI (m, N, rad, N/m), except the ISO 6336 figures, which are reported in
//! the standard's N/(mm um) next to their N/m equivalents.
//!
//! - [`geometry`]: involute spur pair geometry, contact ratio, path of contact, and the
//!   mesh-cycle position `s` (base pitches rolled since a pair entered contact at point A);
//! - [`mesh_stiffness`]: the [`MeshStiffnessModel`] trait and the [`MeshStiffness`] sources:
//!   constant, rectangular wave (two pairs on s in [0, eps - 1)), table (CSV), plus mesh damping;
//! - [`iso6336`]: ISO 6336-1 method B single stiffness c' and mesh stiffness c_gamma_alpha;
//! - [`potential_energy`]: bending, shear, axial, Hertz and Sainsot fillet-foundation
//!   compliances integrated over the involute, tabulated over one mesh cycle;
//! - [`transmission_error`]: e(s) as harmonics of the mesh frequency, or tabulated;
//! - [`revolution_table`]: k(s) and e(s) sampled over whole revolutions (the `ltca` model);
//! - [`ltca`]: loaded tooth contact analysis with profile modifications and manufacturing
//!   deviations (loaded transmission error, secant/tangent stiffness, load sharing);
//! - [`bearing`]: k_b(phi) = k_bs + k_a sin(ball-pass factor * shaft angle + phase).
//!
//! Models validate once, at construction, and return [`ExcitationError`] naming the parameter,
//! its value and the rule; evaluation in the time loop is allocation-free.

pub mod bearing;
pub mod error;
pub mod geometry;
pub mod iso6336;
pub mod ltca;
pub mod mesh_stiffness;
pub mod potential_energy;
pub mod revolution_table;
pub mod stiffness_jumps;
pub mod transmission_error;

pub use bearing::{BallBearingGeometry, BearingStiffness};
pub use error::{ExcitationError, Result};
pub use geometry::{mesh_position, Member, SpurPairGeometry, SpurPairParams, ToothGeometry};
pub use iso6336::{IsoMeshStiffness, IsoParams};
pub use mesh_stiffness::{
    mesh_damping, ConstantStiffness, MeshStiffness, MeshStiffnessModel, RectangularStiffness,
    TableAbscissa, TableStiffness,
};
pub use potential_energy::{
    PairCompliance, PlaneCondition, PotentialEnergyParams, PotentialEnergyStiffness,
    ToothCompliance,
};
pub use revolution_table::RevolutionTable;
pub use stiffness_jumps::{first_jump_in, next_jump_after, JumpBound};
pub use transmission_error::TransmissionError;
