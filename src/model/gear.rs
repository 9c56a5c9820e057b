//! Gear body: a rigid disc lumped at its shaft node.

/// Lumped gear inertia at one node (seed Section 2): mass on both transverse translations,
/// polar inertia on torsion, diametral inertia on both section rotations (Timoshenko only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearBody {
    /// Mass m (kg).
    pub mass_kg: f64,
    /// Polar moment of inertia J_p about the shaft axis (kg m^2).
    pub polar_inertia_kg_m2: f64,
    /// Diametral moment of inertia J_d about a diameter (kg m^2).
    pub diametral_inertia_kg_m2: f64,
}
