//! The general geared rotor-bearing system and its element kernels.
//!
//! [`system::System`] describes any set of shafts, gears, meshes and bearings; the paper's
//! two-stage gearbox is one instance of it, built from [`crate::config::Config`].

pub mod dof;
pub mod gear;
pub mod mesh;
pub mod shaft;
pub mod system;

pub use dof::{DofKind, DofMap};
pub use system::{
    BearingSpec, Formulation, GearSpec, LumpedInertia, MeshSpec, NodeRef, ShaftSpec, System,
};
