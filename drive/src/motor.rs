//! The drive's physics: a separately excited DC motor (armature resistance R, inductance L,
//! torque constant k_t = back-emf constant k_e, viscous loss b) fed by a cascade controller,
//! integrated over one communication step with the shaft speed held.
//!
//! ```text
//! speed filter: tau_f w_f' = w - w_f   (measured-speed low-pass; tau_f = 0: w_f = w)
//! speed PI:     e = w_ref - w_f,  T_ref = clamp(K_p e + x_I, -T_max, T_max),  x_I' = K_i e
//!               (anti-windup: x_I is frozen while T_ref is at a limit and e drives it further)
//! current loop: i_ref = T_ref / k_t,  u = clamp(R i_ref + k_t w + K_c (i_ref - i), -U_max, U_max)
//!               (resistive and back-emf feed-forward plus a proportional current controller)
//! armature:     L i' = u - R i - k_t w
//! shaft:        T_shaft = k_t i - b w   (air-gap torque minus the viscous loss)
//! ```
//!
//! Where the rotor inertia lives: NOT here. The drive's mechanical port is the shaft speed w
//! (an input, the gearbox's input shaft speed) and the torque T_shaft (an output, the
//! gearbox's `input.torque`); the rotor inertia J is the gearbox's `boundary.motorInertia`, a
//! mass at the gearbox's input node that the gearbox integrates with the shafts. So J is
//! counted exactly once and the coupling has no stiff spring between two integrators. The
//! drive's `motor.inertia` parameter is only reported (the scenarios copy it to the gearbox).
//!
//! Integration: with w and w_ref held, each sub-step of length dt (the communication step
//! split into n equal parts, n = ceil(h / control.timeStep), counted as integers) is exact for
//! the regime found at the sub-step's start: unsaturated voltage gives
//! i' = (i_ref - i) / tau_c, tau_c = L / (R + K_c); saturated voltage gives
//! i' = (i_inf - i) R / L, i_inf = (u - k_t w) / R; both are solved by exponentials, so the
//! short electrical time constant never limits the step. The filtered speed is exact for the
//! held w: w_f(t0 + dt) = w + (w_f(t0) - w) exp(-dt / tau_f), and x_I gets the exact integral
//! of e = w_ref - w_f over the sub-step; the torque reference (hence i_ref) is taken at the
//! sub-step's start (tau_f >> dt = 1e-5 s).
//!
//! The speed filter (`control.speedFilterTimeConstant`) models the low-pass of a real speed
//! measurement (encoder differentiation / observer). Default 0 = off, chosen by measurement
//! (README, "Co-simulation"): in the drive -> gearbox loop at 500 rpm a 1 / 2 / 5 ms filter
//! leaves the steady-state mesh-force statistics at communication steps h <= 1 ms unchanged
//! within their step-to-step scatter (so the mesh-frequency speed ripple fed back through K_p
//! is not what makes them depend on h), but its phase lag, added to the one-step delay of the
//! zero-order hold, destabilises the coupling at h = 2 ms (stage-1 maxima 12 / 68 / 66 %
//! above those at 1 ms), which is stable without it. The gearbox's input speed is the ideal speed (no encoder
//! quantisation to smooth), so there is nothing the filter would be needed for.

/// Motor and controller parameters, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Armature resistance R (Ohm), > 0.
    pub resistance_ohm: f64,
    /// Armature inductance L (H), > 0.
    pub inductance_h: f64,
    /// Torque constant k_t (N m/A) = back-emf constant (V s/rad), > 0.
    pub torque_constant_n_m_per_a: f64,
    /// Rotor inertia (kg m^2), >= 0: reported only, integrated by the gearbox (see module doc).
    pub inertia_kg_m2: f64,
    /// Viscous loss b (N m s/rad), >= 0.
    pub viscous_n_m_s_per_rad: f64,
    /// Supply voltage limit U_max (V), > 0.
    pub supply_voltage_v: f64,
    /// Speed controller proportional gain K_p (N m s/rad), >= 0.
    pub kp_n_m_s_per_rad: f64,
    /// Speed controller integral gain K_i (N m/rad), >= 0.
    pub ki_n_m_per_rad: f64,
    /// Torque limit T_max of the speed controller's output (N m), > 0.
    pub torque_limit_n_m: f64,
    /// Current controller proportional gain K_c (V/A = Ohm), >= 0.
    pub current_gain_ohm: f64,
    /// Anti-windup (conditional integration) on.
    pub anti_windup: bool,
    /// Largest internal sub-step (s), > 0.
    pub time_step_s: f64,
    /// Time constant tau_f of the first-order low-pass on the measured speed (s), >= 0;
    /// 0 = no filter (the PI acts on the held shaft speed).
    pub speed_filter_time_constant_s: f64,
}

impl Default for Params {
    /// A 48 V, 0.5 N m/A drive sized for the gearbox's operating point (11.6 N m at 500 rpm at
    /// the input): L/R = 2.5 ms, current loop tau_c = 0.23 ms; with the gearbox's inertia
    /// reflected to the input, about J = 0.0125 kg m^2, the speed loop J s^2 + K_p s + K_i has
    /// w_n = sqrt(K_i / J) = 40 rad/s and damping ratio K_p / (2 sqrt(K_i J)) = 1.0.
    fn default() -> Self {
        Params {
            resistance_ohm: 0.2,
            inductance_h: 5e-4,
            torque_constant_n_m_per_a: 0.5,
            inertia_kg_m2: 5e-3,
            viscous_n_m_s_per_rad: 1e-3,
            supply_voltage_v: 48.0,
            kp_n_m_s_per_rad: 1.0,
            ki_n_m_per_rad: 20.0,
            torque_limit_n_m: 30.0,
            current_gain_ohm: 2.0,
            anti_windup: true,
            time_step_s: 1e-5,
            speed_filter_time_constant_s: 0.0,
        }
    }
}

/// A parameter that breaks a rule: name (FMU variable), value, rule.
#[derive(Clone, Debug, PartialEq)]
pub struct Invalid {
    pub name: &'static str,
    pub value: f64,
    pub rule: &'static str,
}

impl Params {
    /// Checks every rule; the first violation names the FMU variable.
    pub fn validate(&self) -> Result<(), Invalid> {
        let checks: [(&'static str, f64, bool, &'static str); 12] = [
            (
                "motor.resistance",
                self.resistance_ohm,
                self.resistance_ohm > 0.0,
                "must be finite and > 0",
            ),
            (
                "motor.inductance",
                self.inductance_h,
                self.inductance_h > 0.0,
                "must be finite and > 0",
            ),
            (
                "motor.torqueConstant",
                self.torque_constant_n_m_per_a,
                self.torque_constant_n_m_per_a > 0.0,
                "must be finite and > 0",
            ),
            (
                "motor.inertia",
                self.inertia_kg_m2,
                self.inertia_kg_m2 >= 0.0,
                "must be finite and >= 0",
            ),
            (
                "motor.viscousLoss",
                self.viscous_n_m_s_per_rad,
                self.viscous_n_m_s_per_rad >= 0.0,
                "must be finite and >= 0",
            ),
            (
                "supply.voltage",
                self.supply_voltage_v,
                self.supply_voltage_v > 0.0,
                "must be finite and > 0",
            ),
            (
                "control.kp",
                self.kp_n_m_s_per_rad,
                self.kp_n_m_s_per_rad >= 0.0,
                "must be finite and >= 0",
            ),
            (
                "control.ki",
                self.ki_n_m_per_rad,
                self.ki_n_m_per_rad >= 0.0,
                "must be finite and >= 0",
            ),
            (
                "control.torqueLimit",
                self.torque_limit_n_m,
                self.torque_limit_n_m > 0.0,
                "must be finite and > 0",
            ),
            (
                "control.currentGain",
                self.current_gain_ohm,
                self.current_gain_ohm >= 0.0,
                "must be finite and >= 0",
            ),
            (
                "control.timeStep",
                self.time_step_s,
                self.time_step_s > 0.0,
                "must be finite and > 0",
            ),
            (
                "control.speedFilterTimeConstant",
                self.speed_filter_time_constant_s,
                self.speed_filter_time_constant_s >= 0.0,
                "must be finite and >= 0 (0 = no filter)",
            ),
        ];
        for (name, value, ok, rule) in checks {
            if !(ok && value.is_finite()) {
                return Err(Invalid { name, value, rule });
            }
        }
        Ok(())
    }

    /// Electrical time constant L / R (s).
    pub fn electrical_time_constant_s(&self) -> f64 {
        self.inductance_h / self.resistance_ohm
    }

    /// Closed current-loop time constant L / (R + K_c) (s).
    pub fn current_loop_time_constant_s(&self) -> f64 {
        self.inductance_h / (self.resistance_ohm + self.current_gain_ohm)
    }
}

/// The integrated state and the accumulated energies.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct State {
    /// Armature current i (A).
    pub current_a: f64,
    /// Speed-controller integrator x_I (N m).
    pub integral_n_m: f64,
    /// Filtered speed w_f (rad/s): the speed the PI acts on (with no filter: the last held
    /// shaft speed).
    pub filtered_speed_rad_s: f64,
    /// Electrical energy drawn from the supply, integral of u i dt (J).
    pub electrical_energy_j: f64,
    /// Mechanical energy delivered to the shaft, integral of T_shaft w dt (J).
    pub shaft_energy_j: f64,
    /// Copper loss, integral of R i^2 dt (J).
    pub copper_loss_j: f64,
    /// Viscous loss, integral of b w^2 dt (J).
    pub viscous_loss_j: f64,
    /// Internal sub-steps taken.
    pub steps: u64,
}

/// Values of the last instant (outputs).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Outputs {
    /// Shaft torque k_t i - b w (N m).
    pub shaft_torque_n_m: f64,
    /// Air-gap torque k_t i (N m).
    pub air_gap_torque_n_m: f64,
    /// Torque reference of the speed controller (N m).
    pub torque_reference_n_m: f64,
    /// Terminal voltage u (V).
    pub voltage_v: f64,
    /// Armature current (A).
    pub current_a: f64,
    /// Speed error of the controller w_ref - w_f (rad/s).
    pub speed_error_rad_s: f64,
    /// Filtered speed w_f (rad/s).
    pub filtered_speed_rad_s: f64,
    /// Torque reference at a limit.
    pub torque_limited: bool,
    /// Voltage at the supply limit.
    pub voltage_limited: bool,
}

/// The drive: parameters, state, the held inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Drive {
    pub params: Params,
    pub state: State,
    /// Speed set-point (rad/s), held.
    pub setpoint_rad_s: f64,
    /// Shaft speed (rad/s), held.
    pub speed_rad_s: f64,
}

/// Torque reference and whether it is limited.
fn torque_reference(p: &Params, e: f64, x_i: f64) -> (f64, bool) {
    let t = p.kp_n_m_s_per_rad * e + x_i;
    if t > p.torque_limit_n_m {
        (p.torque_limit_n_m, true)
    } else if t < -p.torque_limit_n_m {
        (-p.torque_limit_n_m, true)
    } else {
        (t, false)
    }
}

impl Drive {
    /// A drive at rest (i = 0, x_I = 0) with validated parameters.
    pub fn new(params: Params) -> Result<Drive, Invalid> {
        params.validate()?;
        Ok(Drive {
            params,
            state: State::default(),
            setpoint_rad_s: 0.0,
            speed_rad_s: 0.0,
        })
    }

    /// Commanded voltage before the supply limit, and after (V), for the current state.
    fn voltage(&self, i_ref: f64) -> (f64, f64) {
        let p = &self.params;
        let kt = p.torque_constant_n_m_per_a;
        let u = p.resistance_ohm * i_ref
            + kt * self.speed_rad_s
            + p.current_gain_ohm * (i_ref - self.state.current_a);
        (u, u.clamp(-p.supply_voltage_v, p.supply_voltage_v))
    }

    /// The speed the controller acts on (rad/s): the filter state, or the held shaft speed
    /// without a filter.
    pub fn controlled_speed_rad_s(&self) -> f64 {
        if self.params.speed_filter_time_constant_s > 0.0 {
            self.state.filtered_speed_rad_s
        } else {
            self.speed_rad_s
        }
    }

    /// Sets the filter state to the held shaft speed (a filter in steady state): call after
    /// setting the initial speed, before the first step.
    pub fn settle_filter(&mut self) {
        self.state.filtered_speed_rad_s = self.speed_rad_s;
    }

    /// The outputs at the current state and inputs.
    pub fn outputs(&self) -> Outputs {
        let p = &self.params;
        let w_f = self.controlled_speed_rad_s();
        let e = self.setpoint_rad_s - w_f;
        let (t_ref, limited) = torque_reference(p, e, self.state.integral_n_m);
        let (u_cmd, u) = self.voltage(t_ref / p.torque_constant_n_m_per_a);
        let i = self.state.current_a;
        let t_gap = p.torque_constant_n_m_per_a * i;
        Outputs {
            shaft_torque_n_m: t_gap - p.viscous_n_m_s_per_rad * self.speed_rad_s,
            air_gap_torque_n_m: t_gap,
            torque_reference_n_m: t_ref,
            voltage_v: u,
            current_a: i,
            speed_error_rad_s: e,
            filtered_speed_rad_s: w_f,
            torque_limited: limited,
            voltage_limited: u != u_cmd,
        }
    }

    /// Integrates h seconds (h >= 0) with the inputs held: n = ceil(h / time_step) equal
    /// sub-steps, each exact for the regime at its start (see the module doc).
    pub fn advance(&mut self, h: f64) {
        if h <= 0.0 {
            return;
        }
        let p = self.params;
        let n = (h / p.time_step_s * (1.0 - 1e-12)).ceil().max(1.0) as u64;
        let dt = h / n as f64;
        let kt = p.torque_constant_n_m_per_a;
        let w = self.speed_rad_s;
        let w_ref = self.setpoint_rad_s;
        let tau_f = p.speed_filter_time_constant_s;
        let decay_c = (-dt / p.current_loop_time_constant_s()).exp();
        let decay_r = (-dt / p.electrical_time_constant_s()).exp();
        // filter over a sub-step: w_f1 = w + (w_f0 - w) decay_f; with no filter w_f = w
        let decay_f = if tau_f > 0.0 {
            (-dt / tau_f).exp()
        } else {
            0.0
        };
        if tau_f == 0.0 {
            self.state.filtered_speed_rad_s = w;
        }
        for _ in 0..n {
            let s = &mut self.state;
            let w_f0 = s.filtered_speed_rad_s;
            let e = w_ref - w_f0;
            // exact int e dt over the sub-step: (w_ref - w) dt - (w_f0 - w) tau_f (1 - decay_f)
            let int_e = (w_ref - w) * dt - (w_f0 - w) * tau_f * (1.0 - decay_f);
            let (t_ref, limited) = torque_reference(&p, e, s.integral_n_m);
            let i_ref = t_ref / kt;
            let i0 = s.current_a;
            let u_cmd = p.resistance_ohm * i_ref + kt * w + p.current_gain_ohm * (i_ref - i0);
            // target current and decay of the regime; mean current over the sub-step
            let (i_inf, decay, tau) = if u_cmd.abs() <= p.supply_voltage_v {
                (i_ref, decay_c, p.current_loop_time_constant_s())
            } else {
                let u = u_cmd.clamp(-p.supply_voltage_v, p.supply_voltage_v);
                (
                    (u - kt * w) / p.resistance_ohm,
                    decay_r,
                    p.electrical_time_constant_s(),
                )
            };
            let i1 = i_inf + (i0 - i_inf) * decay;
            // exact integrals over the sub-step: int i dt and int i^2 dt
            let a = i0 - i_inf;
            let int_i = i_inf * dt + a * tau * (1.0 - decay);
            let int_i2 = i_inf * i_inf * dt
                + 2.0 * i_inf * a * tau * (1.0 - decay)
                + a * a * tau / 2.0 * (1.0 - decay * decay);
            // terminal voltage: u = L i' + R i + k_t w, so int u i = L (i1^2 - i0^2)/2 + R int i^2 + k_t w int i
            s.electrical_energy_j += p.inductance_h * (i1 * i1 - i0 * i0) / 2.0
                + p.resistance_ohm * int_i2
                + kt * w * int_i;
            s.copper_loss_j += p.resistance_ohm * int_i2;
            s.shaft_energy_j += (kt * int_i - p.viscous_n_m_s_per_rad * w * dt) * w;
            s.viscous_loss_j += p.viscous_n_m_s_per_rad * w * w * dt;
            s.current_a = i1;
            let pushes_out = limited && (t_ref > 0.0) == (e > 0.0);
            if !(p.anti_windup && pushes_out) {
                s.integral_n_m += p.ki_n_m_per_rad * int_e;
            }
            s.filtered_speed_rad_s = w + (w_f0 - w) * decay_f;
            s.steps += 1;
        }
    }
}
