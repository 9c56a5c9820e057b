//! Tooth stiffness after ISO 6336-1:2006 method B (clause 9): single stiffness c' and mesh
//! stiffness c_gamma_alpha of spur and helical gears.
//!
//! - q' = C1 + C2/z_n1 + C3/z_n2 + C4 x1 + C5 x1/z_n1 + C6 x2 + C7 x2/z_n2 + C8 x1^2 + C9 x2^2
//!   (mm um / N), z_n = z / cos^3(beta), coefficients C1..C9 of ISO 6336-1 table 8;
//! - theoretical single stiffness c'_th = 1/q' (N/(mm um));
//! - c' = c'_th C_M C_R C_B cos(beta) (N/(mm um)), C_M = 0.8 (measurement correction),
//!   C_R gear-blank factor (1 for solid discs), C_B = [1 + 0.5 (1.2 - h_fP/m)] [1 - 0.02 (20 deg - alpha)]
//!   basic-rack factor (h_fP/m is the dedendum coefficient of the gear, the addendum of the rack);
//! - if a specific load F_t K_A / b < 100 N/mm is given, c' is multiplied by ((F_t K_A/b)/100)^0.25;
//! - mesh stiffness c_gamma_alpha = c' (0.75 eps_alpha + 0.25) (N/(mm um)).
//!
//! Per face width: k = c b, and 1 N/(mm um) times b in mm is 1 N/um = 1e6 N/m.

use serde::{Deserialize, Serialize};

use super::error::{require_positive, ExcitationError, Result};
use super::geometry::SpurPairGeometry;
use super::mesh_stiffness::{ConstantStiffness, RectangularStiffness};

/// ISO 6336-1 table 8 coefficients C1..C9 for q' (mm um / N).
#[rustfmt::skip]
pub const ISO_Q_COEFFS: [f64; 9] = [
    0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182,
];

/// Correction factors of ISO 6336-1 method B. `Default`: C_M = 0.8, C_R = 1 (solid blank),
/// spur (beta = 0), no load correction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IsoParams {
    /// Correction factor C_M between measured and theoretical stiffness (-), 0.8.
    pub c_m: f64,
    /// Gear blank factor C_R (-), 1 for solid gears, (0.2, 1] for webbed blanks.
    pub c_r: f64,
    /// Helix angle beta (rad), 0 for spur gears.
    pub helix_angle_rad: f64,
    /// Specific load F_t K_A / b (N/mm); `None` = at or above 100 N/mm (no reduction).
    pub specific_load_n_per_mm: Option<f64>,
}

impl Default for IsoParams {
    fn default() -> Self {
        IsoParams {
            c_m: 0.8,
            c_r: 1.0,
            helix_angle_rad: 0.0,
            specific_load_n_per_mm: None,
        }
    }
}

/// ISO 6336-1 method B stiffness figures of one gear pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsoMeshStiffness {
    /// Minimum flexibility q' (mm um / N).
    pub q_prime: f64,
    /// Theoretical single stiffness c'_th = 1/q' (N/(mm um)).
    pub c_prime_th: f64,
    /// Basic rack factor C_B (-).
    pub c_b: f64,
    /// Single stiffness c' (N/(mm um)).
    pub c_prime: f64,
    /// Mesh stiffness c_gamma_alpha = c' (0.75 eps_alpha + 0.25) (N/(mm um)).
    pub c_gamma_alpha: f64,
    /// Transverse contact ratio used (-).
    pub contact_ratio: f64,
    /// Face width b (m).
    pub face_width_m: f64,
}

impl IsoMeshStiffness {
    /// Evaluates ISO 6336-1 method B for `geometry` with the correction factors `params`.
    pub fn new(geometry: &SpurPairGeometry, params: &IsoParams) -> Result<Self> {
        require_positive("iso.c_m", params.c_m)?;
        if !(params.c_r.is_finite() && params.c_r > 0.0 && params.c_r <= 1.0) {
            return Err(ExcitationError::invalid(
                "iso.c_r",
                params.c_r,
                "must be in (0, 1]",
            ));
        }
        let beta = params.helix_angle_rad;
        if !(beta.is_finite() && (0.0..45f64.to_radians()).contains(&beta.abs())) {
            return Err(ExcitationError::invalid(
                "iso.helix_angle_rad",
                beta,
                "must satisfy |beta| < pi/4",
            ));
        }
        let p = geometry.params();
        let cb3 = beta.cos().powi(3);
        let zn1 = p.z_pinion as f64 / cb3;
        let zn2 = p.z_gear as f64 / cb3;
        let (x1, x2) = (p.shift_pinion, p.shift_gear);
        let c = ISO_Q_COEFFS;
        let q = c[0]
            + c[1] / zn1
            + c[2] / zn2
            + c[3] * x1
            + c[4] * x1 / zn1
            + c[5] * x2
            + c[6] * x2 / zn2
            + c[7] * x1 * x1
            + c[8] * x2 * x2;
        if q.is_nan() || q <= 0.0 {
            return Err(ExcitationError::invalid(
                "iso.q_prime",
                q,
                "must be > 0 (shift coefficients outside the range of the ISO fit)",
            ));
        }
        let c_th = 1.0 / q;
        let alpha_deg = geometry.pressure_angle().to_degrees();
        let c_b = (1.0 + 0.5 * (1.2 - p.dedendum_coeff)) * (1.0 - 0.02 * (20.0 - alpha_deg));
        let mut c_prime = c_th * params.c_m * params.c_r * c_b * beta.cos();
        if let Some(w) = params.specific_load_n_per_mm {
            require_positive("iso.specific_load_n_per_mm", w)?;
            if w < 100.0 {
                c_prime *= (w / 100.0).powf(0.25);
            }
        }
        let eps = geometry.contact_ratio();
        Ok(IsoMeshStiffness {
            q_prime: q,
            c_prime_th: c_th,
            c_b,
            c_prime,
            c_gamma_alpha: c_prime * (0.75 * eps + 0.25),
            contact_ratio: eps,
            face_width_m: geometry.face_width(),
        })
    }

    /// Single-pair stiffness per pair c' b (N/m).
    pub fn single_pair_n_per_m(&self) -> f64 {
        self.c_prime * self.face_width_m * 1e3 * 1e6
    }

    /// Mean mesh stiffness c_gamma_alpha b (N/m).
    pub fn mesh_n_per_m(&self) -> f64 {
        self.c_gamma_alpha * self.face_width_m * 1e3 * 1e6
    }

    /// Constant model k = c_gamma_alpha b (N/m).
    pub fn to_constant(&self) -> Result<ConstantStiffness> {
        ConstantStiffness::new(self.mesh_n_per_m())
    }

    /// Rectangular wave with mean c_gamma_alpha b and single-contact value c' b (N/m):
    /// k_double = (c_gamma b - c' b (2 - eps)) / (eps - 1). Needs 1 < eps < 2.
    pub fn to_rectangular(&self) -> Result<RectangularStiffness> {
        let eps = self.contact_ratio;
        if eps.is_nan() || eps <= 1.0 {
            return Err(ExcitationError::invalid(
                "contact_ratio",
                eps,
                "must be > 1 for the ISO rectangular wave",
            ));
        }
        let single = self.single_pair_n_per_m();
        let double = (self.mesh_n_per_m() - single * (2.0 - eps)) / (eps - 1.0);
        RectangularStiffness::from_values(eps, single, double)
    }
}
