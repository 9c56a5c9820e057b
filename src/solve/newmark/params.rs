//! Newmark parameters (beta, gamma, dt) and the integration constants derived from them.

use super::NewmarkError;

/// Parameters of the Newmark-beta method (Newmark 1959; Bathe, "Finite Element Procedures",
/// 2nd ed., Sec. 9.2.4):
///
/// ```text
/// q_{n+1} = q_n + dt v_n + dt^2 [ (1/2 - beta) a_n + beta a_{n+1} ]
/// v_{n+1} = v_n + dt [ (1 - gamma) a_n + gamma a_{n+1} ]
/// ```
///
/// The default (beta = 1/4, gamma = 1/2) is the average-acceleration (trapezoidal) rule:
/// unconditionally stable, second order, no numerical damping, and it conserves the energy of
/// an undamped linear system with constant stiffness exactly.
///
/// Stability: gamma < 1/2 is rejected (negative numerical damping, unstable). The method is
/// unconditionally stable for 2 beta >= gamma >= 1/2; for beta < gamma/2 it is only
/// conditionally stable (omega_max dt must stay below the critical value), which is the caller's
/// responsibility. gamma > 1/2 adds numerical damping and reduces the order to one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewmarkParams {
    /// Newmark beta, dimensionless; default 0.25. Rule: 0 < beta <= 0.5 (beta = 0, the explicit
    /// central difference, is excluded because the effective matrix contains M/(beta dt^2)).
    pub beta: f64,
    /// Newmark gamma, dimensionless; default 0.5. Rule: gamma >= 0.5 (stability).
    pub gamma: f64,
    /// Time step, s; default 1e-5 s (about 330 steps per 300 Hz mesh period). Rule: finite, > 0.
    pub dt: f64,
}

impl Default for NewmarkParams {
    fn default() -> Self {
        Self {
            beta: 0.25,
            gamma: 0.5,
            dt: 1e-5,
        }
    }
}

impl NewmarkParams {
    /// Validated parameters.
    pub fn new(beta: f64, gamma: f64, dt: f64) -> Result<Self, NewmarkError> {
        let p = Self { beta, gamma, dt };
        p.validate()?;
        Ok(p)
    }

    /// Average-acceleration rule (beta = 1/4, gamma = 1/2) with time step `dt` (s).
    pub fn average_acceleration(dt: f64) -> Result<Self, NewmarkError> {
        Self::new(0.25, 0.5, dt)
    }

    /// Checks the rules stated on each field; the error names the parameter, value and rule.
    pub fn validate(&self) -> Result<(), NewmarkError> {
        if !(self.beta.is_finite() && self.beta > 0.0 && self.beta <= 0.5) {
            return Err(NewmarkError::InvalidParameter {
                name: "beta",
                value: self.beta,
                rule: "0 < beta <= 0.5",
            });
        }
        if !(self.gamma.is_finite() && self.gamma >= 0.5) {
            return Err(NewmarkError::InvalidParameter {
                name: "gamma",
                value: self.gamma,
                rule: "gamma >= 0.5 (finite) for stability",
            });
        }
        validate_dt(self.dt)
    }

    /// Integration constants a0..a7 (Bathe, Table 9.3).
    pub(crate) fn coefficients(&self) -> Coefficients {
        let (b, g, dt) = (self.beta, self.gamma, self.dt);
        Coefficients {
            a0: 1.0 / (b * dt * dt),
            a1: g / (b * dt),
            a2: 1.0 / (b * dt),
            a3: 1.0 / (2.0 * b) - 1.0,
            a4: g / b - 1.0,
            a5: 0.5 * dt * (g / b - 2.0),
            a6: dt * (1.0 - g),
            a7: g * dt,
        }
    }
}

/// Checks a time step: finite and > 0.
pub(crate) fn validate_dt(dt: f64) -> Result<(), NewmarkError> {
    if dt.is_finite() && dt > 0.0 {
        Ok(())
    } else {
        Err(NewmarkError::InvalidParameter {
            name: "dt",
            value: dt,
            rule: "dt > 0 and finite",
        })
    }
}

/// Integration constants of the displacement form (Bathe, Table 9.3):
/// effective matrix `K + a0 M + a1 C`, effective load
/// `F + M (a0 q + a2 v + a3 a) + C (a1 q + a4 v + a5 a)`, then
/// `a_{n+1} = a0 (q_{n+1} - q_n) - a2 v_n - a3 a_n`, `v_{n+1} = v_n + a6 a_n + a7 a_{n+1}`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Coefficients {
    pub a0: f64,
    pub a1: f64,
    pub a2: f64,
    pub a3: f64,
    pub a4: f64,
    pub a5: f64,
    pub a6: f64,
    pub a7: f64,
}
