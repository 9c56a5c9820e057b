//! Time-varying stiffness of a deep-groove ball bearing (paper Section 3.3, Table 3).
//!
//! k_b(phi) = k_bs + k_a sin(f * phi + beta_b), with phi the rotation angle of the shaft the
//! bearing carries (rad) and f = f_b / f_shaft the ball-pass factor, so that the frequency
//! follows the shaft's own rotation (f_b = f f_shaft); at constant speed this is the paper's
//! k_bs + k_a sin(2 pi f_b t + beta_b). The mean and the amplitude come from the static
//! stiffnesses with an even and an odd number of loaded balls:
//! k_bs = (k_even + k_odd)/2, k_a = (k_even - k_odd)/2.

use serde::{Deserialize, Serialize};

use super::error::{require_finite, require_positive, ExcitationError, Result};

/// Ball bearing geometry for the ball-pass frequency. `Default`: the paper's Table 3 bearing
/// (8 balls, d = 8.7 mm, pitch diameter D = 37.65 mm, contact angle 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BallBearingGeometry {
    /// Number of balls Z (-).
    pub balls: u32,
    /// Ball diameter d (m).
    pub ball_diameter_m: f64,
    /// Pitch diameter D (m).
    pub pitch_diameter_m: f64,
    /// Contact angle (rad), 0 for a radially loaded deep-groove bearing.
    pub contact_angle_rad: f64,
}

impl Default for BallBearingGeometry {
    fn default() -> Self {
        BallBearingGeometry {
            balls: 8,
            ball_diameter_m: 8.7e-3,
            pitch_diameter_m: 37.65e-3,
            contact_angle_rad: 0.0,
        }
    }
}

impl BallBearingGeometry {
    /// Validates: Z >= 3, d > 0, D > d, contact angle in [0, pi/2).
    pub fn validate(&self) -> Result<()> {
        if self.balls < 3 {
            return Err(ExcitationError::invalid(
                "bearing.balls",
                self.balls,
                "must be >= 3",
            ));
        }
        require_positive("bearing.ball_diameter_m", self.ball_diameter_m)?;
        require_positive("bearing.pitch_diameter_m", self.pitch_diameter_m)?;
        if self.pitch_diameter_m <= self.ball_diameter_m {
            return Err(ExcitationError::invalid(
                "bearing.pitch_diameter_m",
                self.pitch_diameter_m,
                format!("must be > ball_diameter_m = {}", self.ball_diameter_m),
            ));
        }
        let a = self.contact_angle_rad;
        if !(a.is_finite() && (0.0..std::f64::consts::FRAC_PI_2).contains(&a)) {
            return Err(ExcitationError::invalid(
                "bearing.contact_angle_rad",
                a,
                "must be in [0, pi/2)",
            ));
        }
        Ok(())
    }

    /// Outer-race ball-pass factor f_b / f_shaft = (Z/2)(1 - (d/D) cos(contact angle)) (-),
    /// inner race rotating with the shaft, outer race fixed (the cage passes the load zone at
    /// this rate times the ball count); 3.0757 for Table 3.
    pub fn outer_race_ball_pass_factor(&self) -> Result<f64> {
        self.validate()?;
        Ok(0.5
            * self.balls as f64
            * (1.0 - self.ball_diameter_m / self.pitch_diameter_m * self.contact_angle_rad.cos()))
    }

    /// Inner-race ball-pass factor (Z/2)(1 + (d/D) cos(contact angle)) (-).
    pub fn inner_race_ball_pass_factor(&self) -> Result<f64> {
        self.validate()?;
        Ok(0.5
            * self.balls as f64
            * (1.0 + self.ball_diameter_m / self.pitch_diameter_m * self.contact_angle_rad.cos()))
    }

    /// Cage factor f_cage / f_shaft = (1/2)(1 - (d/D) cos(contact angle)) (-).
    pub fn cage_factor(&self) -> Result<f64> {
        Ok(self.outer_race_ball_pass_factor()? / self.balls as f64)
    }
}

/// Validated bearing stiffness k_b(phi) = k_bs + k_a sin(factor phi + phase) (N/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BearingStiffness {
    k_bs: f64,
    k_a: f64,
    factor: f64,
    phase: f64,
}

impl BearingStiffness {
    /// From the mean k_bs (N/m, > 0), amplitude k_a (N/m, 0 <= k_a < k_bs so that k_b > 0),
    /// ball-pass factor (-, > 0) and phase beta_b (rad).
    pub fn new(k_bs: f64, k_a: f64, ball_pass_factor: f64, phase_rad: f64) -> Result<Self> {
        require_positive("bearing.k_bs_n_per_m", k_bs)?;
        if !(k_a.is_finite() && k_a >= 0.0 && k_a < k_bs) {
            return Err(ExcitationError::invalid(
                "bearing.k_a_n_per_m",
                k_a,
                format!("must be in [0, k_bs = {k_bs}) so that the stiffness stays positive"),
            ));
        }
        require_positive("bearing.ball_pass_factor", ball_pass_factor)?;
        require_finite("bearing.phase_rad", phase_rad)?;
        Ok(BearingStiffness {
            k_bs,
            k_a,
            factor: ball_pass_factor,
            phase: phase_rad,
        })
    }

    /// From the static stiffnesses with even and odd numbers of loaded balls (N/m,
    /// k_even >= k_odd > 0): k_bs = (k_even + k_odd)/2, k_a = (k_even - k_odd)/2.
    pub fn from_even_odd(
        k_even: f64,
        k_odd: f64,
        ball_pass_factor: f64,
        phase_rad: f64,
    ) -> Result<Self> {
        require_positive("bearing.k_even_n_per_m", k_even)?;
        require_positive("bearing.k_odd_n_per_m", k_odd)?;
        if k_even < k_odd {
            return Err(ExcitationError::invalid(
                "bearing.k_even_n_per_m",
                k_even,
                format!("must be >= k_odd_n_per_m = {k_odd}"),
            ));
        }
        Self::new(
            0.5 * (k_even + k_odd),
            0.5 * (k_even - k_odd),
            ball_pass_factor,
            phase_rad,
        )
    }

    /// The paper's bearing (Table 3): k_even = 8.95e8, k_odd = 8.21e8 N/m, outer-race
    /// ball-pass factor of [`BallBearingGeometry::default`], phase `phase_rad`.
    pub fn paper(phase_rad: f64) -> Result<Self> {
        let f = BallBearingGeometry::default().outer_race_ball_pass_factor()?;
        Self::from_even_odd(8.95e8, 8.21e8, f, phase_rad)
    }

    /// k_b (N/m) at shaft rotation angle `shaft_angle_rad` (rad).
    pub fn stiffness_at(&self, shaft_angle_rad: f64) -> f64 {
        self.k_bs + self.k_a * (self.factor * shaft_angle_rad + self.phase).sin()
    }

    /// dk_b/dphi (N/m per rad).
    pub fn slope_at(&self, shaft_angle_rad: f64) -> f64 {
        self.k_a * self.factor * (self.factor * shaft_angle_rad + self.phase).cos()
    }

    /// Ball-pass frequency f_b = factor * f_shaft (Hz) for a shaft frequency (Hz).
    pub fn ball_pass_frequency(&self, shaft_frequency_hz: f64) -> f64 {
        self.factor * shaft_frequency_hz
    }

    /// Mean stiffness k_bs (N/m).
    pub fn mean(&self) -> f64 {
        self.k_bs
    }

    /// Fluctuation amplitude k_a (N/m).
    pub fn amplitude(&self) -> f64 {
        self.k_a
    }

    /// Ball-pass factor f_b / f_shaft (-).
    pub fn ball_pass_factor(&self) -> f64 {
        self.factor
    }

    /// Phase beta_b (rad).
    pub fn phase(&self) -> f64 {
        self.phase
    }
}
