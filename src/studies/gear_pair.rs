//! Exact response of a single-degree-of-freedom gear pair with backlash: the reference
//! solution the contact model of the time integrator is checked against.
//!
//! Two gears (inertias J1, J2 in kg m^2, base radii r1, r2 in m) reduced to their relative
//! displacement along the line of action, `x = r1 theta1 - r2 theta2` (m), with the
//! equivalent mass `m = 1 / (r1^2 / J1 + r2^2 / J2)` (kg):
//!
//! ```text
//! m x'' + c_s x' + N(t, x, x') = F(t)
//! N = k   (x - e) + c_m (x' - th e')   drive flank, while  x - e > 0        (N >= 0)
//! N = 0                                free flight, while  -B <= x - e <= 0
//! N = k_b (x - e + B) + c_m (x' - th e')  back flank, while  x - e < -B      (N <= 0)
//! ```
//!
//! with F(t) the load along the line of action (N), e(t) the transmission error (m), B the
//! backlash along the line of action (m), k and k_b the drive- and back-flank stiffnesses
//! (N/m, constant here), c_m the mesh damping (N s/m, acting in contact only, on the
//! deflection rate, th = 0, or on the approach rate, th = 1), and c_s a damping that acts
//! at all times (N s/m; the viscous term of Kahraman & Singh's model). Optionally the mesh
//! force including its damping is clipped so that the drive flank never pulls and the back
//! flank never pushes (then a flank also leaves contact where `k (x - e) + c_m (..)` changes
//! sign, before the deflection does).
//!
//! F and e are a constant plus harmonics `a cos(w t + phi)`. In each region the equation is
//! linear with constant coefficients and harmonic forcing, so between two switching instants
//! the solution is exact: the homogeneous part (underdamped, critically damped, overdamped,
//! or free-flight polynomial) from the segment's initial state plus the particular harmonic
//! and polynomial parts. The switching instants are the sign changes of the gap functions
//! `x - e` and `x - e + B` (or of the clipped forces) along the exact trajectory: bracketed by
//! sampling (a fixed fraction of the shortest period present), then located by Brent's
//! method to a relative tolerance of 1e-14 in time. The state is continuous across a switch.
//!
//! Limits, stated: contacts that touch and leave between two samples (grazing of a depth
//! below what the sampling resolves) are not seen; an undamped region whose natural
//! frequency equals a forcing frequency exactly (secular particular solution) is refused.
//!
//! Sources: the piecewise-linear gear pair of A. Kahraman and R. Singh, "Non-linear dynamics
//! of a spur gear pair", J. Sound Vib. 142(1) (1990) 49-75; the closed forms of the damped
//! oscillator (e.g. S. S. Rao, "Mechanical Vibrations", Ch. 2-3); Brent's method:
//! R. P. Brent, "Algorithms for Minimization without Derivatives" (1973), Ch. 4.

use crate::error::{Error, Result};
use serde::Serialize;
use std::f64::consts::PI;

/// Contact region of the pair: back flank, free flight, drive flank (-1 / 0 / 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Region {
    /// Back-flank contact (mesh force <= 0).
    Back = -1,
    /// Inside the backlash, no mesh force.
    Free = 0,
    /// Drive-flank contact (mesh force >= 0).
    Drive = 1,
}

impl Region {
    fn index(self) -> usize {
        (self as i32 + 1) as usize
    }
}

/// One harmonic `amplitude cos(omega t + phase)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Harmonic {
    /// Amplitude in the unit of the signal (N for a force, m for a transmission error).
    pub amplitude: f64,
    /// Circular frequency, rad/s (> 0).
    pub omega_rad_s: f64,
    /// Phase, rad.
    pub phase_rad: f64,
}

impl Harmonic {
    /// `amplitude cos(omega t + phase)`.
    pub fn new(amplitude: f64, omega_rad_s: f64, phase_rad: f64) -> Self {
        Harmonic {
            amplitude,
            omega_rad_s,
            phase_rad,
        }
    }

    fn value(&self, t: f64) -> f64 {
        self.amplitude * (self.omega_rad_s * t + self.phase_rad).cos()
    }

    fn rate(&self, t: f64) -> f64 {
        -self.amplitude * self.omega_rad_s * (self.omega_rad_s * t + self.phase_rad).sin()
    }
}

/// A signal `mean + sum of harmonics` (N or m).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Signal {
    /// Constant part.
    pub mean: f64,
    /// Harmonic parts.
    pub harmonics: Vec<Harmonic>,
}

impl Signal {
    /// A constant signal.
    pub fn constant(mean: f64) -> Self {
        Signal {
            mean,
            harmonics: Vec::new(),
        }
    }

    /// `mean + amplitude cos(omega t)`.
    pub fn with_cosine(mean: f64, amplitude: f64, omega_rad_s: f64) -> Self {
        Signal {
            mean,
            harmonics: vec![Harmonic::new(amplitude, omega_rad_s, 0.0)],
        }
    }

    /// Value at time t (s).
    pub fn value(&self, t: f64) -> f64 {
        self.mean + self.harmonics.iter().map(|h| h.value(t)).sum::<f64>()
    }

    /// Time derivative at t (unit per s).
    pub fn rate(&self, t: f64) -> f64 {
        self.harmonics.iter().map(|h| h.rate(t)).sum()
    }

    fn validate(&self, key: &str) -> Result<()> {
        if !self.mean.is_finite() {
            return Err(Error::invalid(
                format!("{key}.mean"),
                self.mean,
                "must be finite",
            ));
        }
        for (i, h) in self.harmonics.iter().enumerate() {
            if !h.amplitude.is_finite() || !h.phase_rad.is_finite() {
                return Err(Error::invalid(
                    format!("{key}.harmonics[{i}]"),
                    format!("{} cos(.. + {})", h.amplitude, h.phase_rad),
                    "amplitude and phase must be finite",
                ));
            }
            if !(h.omega_rad_s.is_finite() && h.omega_rad_s > 0.0) {
                return Err(Error::invalid(
                    format!("{key}.harmonics[{i}].omega_rad_s"),
                    h.omega_rad_s,
                    "must be finite and > 0 (put a constant into the mean)",
                ));
            }
        }
        Ok(())
    }
}

/// The single-DOF gear pair with backlash (see the module documentation for the equation).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GearPair {
    /// Equivalent mass m along the line of action, kg (> 0).
    pub mass_kg: f64,
    /// Drive-flank mesh stiffness k, N/m (> 0).
    pub stiffness_n_per_m: f64,
    /// Back-flank mesh stiffness k_b, N/m (> 0).
    pub back_stiffness_n_per_m: f64,
    /// Backlash B along the line of action, m (>= 0; infinite: the back flank is never hit).
    pub backlash_m: f64,
    /// Mesh damping c_m, N s/m (>= 0), acting only while a flank is in contact.
    pub mesh_damping_n_s_per_m: f64,
    /// Damping c_s acting at all times, N s/m (>= 0).
    pub damping_n_s_per_m: f64,
    /// The mesh damping acts on the approach rate x' - e' (true) or on x' (false).
    pub damping_on_approach: bool,
    /// The mesh force including its damping never changes sign (drive >= 0, back <= 0).
    pub clip_force: bool,
    /// Load F(t) along the line of action, N.
    pub force: Signal,
    /// Transmission error e(t), m.
    pub transmission_error: Signal,
}

/// A switching instant of the exact solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Switch {
    /// Time, s.
    pub time_s: f64,
    /// Region before.
    pub from: Region,
    /// Region after.
    pub to: Region,
    /// Displacement x at the switch, m.
    pub x_m: f64,
    /// Rate of the approach x' - e' at the switch (the impact velocity when a flank is
    /// hit), m/s.
    pub approach_rate_m_per_s: f64,
}

/// State of the exact solution: time, displacement, velocity and region.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PairState {
    /// Time, s.
    pub time_s: f64,
    /// Relative displacement x along the line of action, m.
    pub x_m: f64,
    /// Its rate, m/s.
    pub v_m_per_s: f64,
    /// Current region.
    pub region: Region,
}

/// Options of the switching-instant search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SearchOptions {
    /// Samples per shortest period (forcing, transmission error, or damped natural period
    /// of the region) used to bracket a switch; default 64.
    pub samples_per_period: usize,
    /// Upper bound of the sampling interval, s (also used when no period exists).
    pub max_sample_s: f64,
    /// Relative tolerance of a switching instant (in time); default 1e-14.
    pub rel_tol: f64,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            samples_per_period: 64,
            max_sample_s: f64::INFINITY,
            rel_tol: 1e-14,
        }
    }
}

/// How the homogeneous solution of `m x'' + c x' + k x = 0` behaves.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Homogeneous {
    /// sigma = c/2m, omega_d = sqrt(k/m - sigma^2) > 0.
    Under { sigma: f64, omega: f64 },
    /// sigma^2 = k/m (includes c = k = 0: free flight without damping).
    Critical { sigma: f64 },
    /// roots r1 = -sigma + w, r2 = -sigma - w (w > 0).
    Over { r1: f64, w: f64 },
}

/// The particular solution of the constant part.
#[derive(Debug, Clone, Copy, PartialEq)]
enum MeanPart {
    /// x_p = f0 / k.
    Static(f64),
    /// x_p = (f0 / c) tau (k = 0, c > 0).
    Drift(f64),
    /// x_p = f0 / (2 m) tau^2 (k = c = 0).
    Accelerate(f64),
}

/// Equation of one region: `m x'' + c x' + k x = f0 + sum Re(P_j e^{i w_j t})`, its
/// homogeneous behaviour and particular solution.
#[derive(Debug, Clone, PartialEq)]
struct RegionLaw {
    m: f64,
    c: f64,
    k: f64,
    f0: f64,
    hom: Homogeneous,
    mean: MeanPart,
    /// particular harmonic parts: (Re X, Im X, w), x_p = Re(X e^{i w t})
    harm: Vec<(f64, f64, f64)>,
    /// forcing harmonics (Re P, Im P, w), for the acceleration
    load: Vec<(f64, f64, f64)>,
}

impl RegionLaw {
    fn new(m: f64, c: f64, k: f64, f0: f64, load: Vec<(f64, f64, f64)>) -> Result<Self> {
        let sigma = c / (2.0 * m);
        let w0sq = k / m;
        let d = sigma * sigma - w0sq;
        let hom = if d < 0.0 {
            Homogeneous::Under {
                sigma,
                omega: (-d).sqrt(),
            }
        } else if d == 0.0 {
            Homogeneous::Critical { sigma }
        } else {
            let w = d.sqrt();
            // r1 = -sigma + w without cancellation: -w0^2 / (sigma + w)
            Homogeneous::Over {
                r1: -w0sq / (sigma + w),
                w,
            }
        };
        let mean = if k > 0.0 {
            MeanPart::Static(f0 / k)
        } else if c > 0.0 {
            MeanPart::Drift(f0 / c)
        } else {
            MeanPart::Accelerate(f0 / (2.0 * m))
        };
        let mut harm = Vec::with_capacity(load.len());
        for &(pr, pi, w) in &load {
            // X = P / (k - m w^2 + i c w)
            let (dr, di) = (k - m * w * w, c * w);
            let den = dr * dr + di * di;
            if den == 0.0 {
                return Err(Error::invalid(
                    "gear_pair.force.harmonics.omega_rad_s",
                    w,
                    "equals the undamped natural frequency of a contact region (resonance without damping has no bounded closed form)",
                ));
            }
            harm.push(((pr * dr + pi * di) / den, (pi * dr - pr * di) / den, w));
        }
        Ok(RegionLaw {
            m,
            c,
            k,
            f0,
            hom,
            mean,
            harm,
            load,
        })
    }

    /// Fundamental solutions at local time tau: (phi1, phi1', phi2, phi2') with
    /// phi1(0) = 1, phi1'(0) = 0, phi2(0) = 0, phi2'(0) = 1.
    fn fundamental(&self, tau: f64) -> (f64, f64, f64, f64) {
        let w0sq = self.k / self.m;
        match self.hom {
            Homogeneous::Under { sigma, omega } => {
                let e = (-sigma * tau).exp();
                let (s, c) = (omega * tau).sin_cos();
                let s = s / omega;
                let p2 = e * s;
                (e * (c + sigma * s), -w0sq * p2, p2, e * (c - sigma * s))
            }
            Homogeneous::Critical { sigma } => {
                let e = (-sigma * tau).exp();
                let p2 = e * tau;
                (
                    e * (1.0 + sigma * tau),
                    -w0sq * p2,
                    p2,
                    e * (1.0 - sigma * tau),
                )
            }
            Homogeneous::Over { r1, w } => {
                // e^{-sigma tau} cosh(w tau) = (e^{r1 tau} + e^{r2 tau}) / 2,
                // e^{-sigma tau} sinh(w tau)/w = -e^{r1 tau} expm1(-2 w tau) / (2 w)
                let sigma = w - r1;
                let e1 = (r1 * tau).exp();
                let em = (-2.0 * w * tau).exp_m1();
                let ch = e1 * (1.0 + 0.5 * em);
                let s = -e1 * em / (2.0 * w);
                let p2 = s;
                (ch + sigma * s, -w0sq * p2, p2, ch - sigma * s)
            }
        }
    }

    /// Particular solution (x_p, x_p') at absolute time t, local time tau.
    fn particular(&self, t: f64, tau: f64) -> (f64, f64) {
        let (mut x, mut v) = match self.mean {
            MeanPart::Static(x0) => (x0, 0.0),
            MeanPart::Drift(u) => (u * tau, u),
            MeanPart::Accelerate(h) => (h * tau * tau, 2.0 * h * tau),
        };
        for &(xr, xi, w) in &self.harm {
            let (s, c) = (w * t).sin_cos();
            x += xr * c - xi * s;
            v -= w * (xr * s + xi * c);
        }
        (x, v)
    }

    /// Acceleration from the equation of motion at (t, x, v), m/s^2.
    fn acceleration(&self, t: f64, x: f64, v: f64) -> f64 {
        let mut f = self.f0;
        for &(pr, pi, w) in &self.load {
            let (s, c) = (w * t).sin_cos();
            f += pr * c - pi * s;
        }
        (f - self.c * v - self.k * x) / self.m
    }

    /// Shortest relevant period of the region's homogeneous motion, s (infinite if none).
    fn period(&self) -> f64 {
        match self.hom {
            Homogeneous::Under { omega, .. } => 2.0 * PI / omega,
            _ => {
                if self.k > 0.0 {
                    2.0 * PI / (self.k / self.m).sqrt()
                } else {
                    f64::INFINITY
                }
            }
        }
    }
}

/// One segment of the exact solution: a region entered at t0 with its homogeneous initial
/// values.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    region: Region,
    t0: f64,
    xh0: f64,
    vh0: f64,
}

/// The exact solver of a [`GearPair`] (validated, region equations prepared).
#[derive(Debug, Clone)]
pub struct ExactSolver {
    pair: GearPair,
    laws: [RegionLaw; 3],
    scan_s: f64,
    opts: SearchOptions,
}

impl GearPair {
    /// Equivalent mass along the line of action of two gears with inertias `j1`, `j2`
    /// (kg m^2) on base radii `r1`, `r2` (m): `1 / (r1^2 / J1 + r2^2 / J2)`, kg.
    pub fn equivalent_mass(j1: f64, r1: f64, j2: f64, r2: f64) -> Result<f64> {
        for (key, v) in [
            ("gear_pair.j1_kg_m2", j1),
            ("gear_pair.r1_m", r1),
            ("gear_pair.j2_kg_m2", j2),
            ("gear_pair.r2_m", r2),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(key, v, "must be finite and > 0"));
            }
        }
        Ok(1.0 / (r1 * r1 / j1 + r2 * r2 / j2))
    }

    /// The dimensionless pair of Kahraman & Singh (1990):
    /// `x'' + 2 zeta x' + f(x) = F_m + F_a cos(Omega t)`, f the backlash law with half
    /// backlash b (f = x - b for x > b, 0 for |x| <= b, x + b for x < -b), unit mass and
    /// stiffness, damping at all times. In this module's coordinates the transmission error
    /// is the constant b and the backlash is 2 b, so `x` here is their x.
    pub fn kahraman_singh(
        zeta: f64,
        half_backlash: f64,
        f_mean: f64,
        f_alt: f64,
        omega: f64,
    ) -> Self {
        GearPair {
            mass_kg: 1.0,
            stiffness_n_per_m: 1.0,
            back_stiffness_n_per_m: 1.0,
            backlash_m: 2.0 * half_backlash,
            mesh_damping_n_s_per_m: 0.0,
            damping_n_s_per_m: 2.0 * zeta,
            damping_on_approach: false,
            clip_force: false,
            force: Signal::with_cosine(f_mean, f_alt, omega),
            transmission_error: Signal::constant(half_backlash),
        }
    }

    /// Checks every field against its rule; the error names the field, value and rule.
    pub fn validate(&self) -> Result<()> {
        let pos = [
            ("gear_pair.mass_kg", self.mass_kg),
            ("gear_pair.stiffness_n_per_m", self.stiffness_n_per_m),
            (
                "gear_pair.back_stiffness_n_per_m",
                self.back_stiffness_n_per_m,
            ),
        ];
        for (key, v) in pos {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(key, v, "must be finite and > 0"));
            }
        }
        if self.backlash_m.is_nan() || self.backlash_m < 0.0 {
            return Err(Error::invalid(
                "gear_pair.backlash_m",
                self.backlash_m,
                "must be >= 0 (infinite: no back flank)",
            ));
        }
        for (key, v) in [
            (
                "gear_pair.mesh_damping_n_s_per_m",
                self.mesh_damping_n_s_per_m,
            ),
            ("gear_pair.damping_n_s_per_m", self.damping_n_s_per_m),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::invalid(key, v, "must be finite and >= 0"));
            }
        }
        self.force.validate("gear_pair.force")?;
        self.transmission_error
            .validate("gear_pair.transmission_error")
    }

    /// The prepared exact solver.
    pub fn solver(&self, opts: SearchOptions) -> Result<ExactSolver> {
        self.validate()?;
        if opts.samples_per_period < 4 {
            return Err(Error::invalid(
                "gear_pair.search.samples_per_period",
                opts.samples_per_period,
                "must be >= 4",
            ));
        }
        if opts.max_sample_s.is_nan() || opts.max_sample_s <= 0.0 {
            return Err(Error::invalid(
                "gear_pair.search.max_sample_s",
                opts.max_sample_s,
                "must be > 0",
            ));
        }
        if !(opts.rel_tol.is_finite() && opts.rel_tol > 0.0) {
            return Err(Error::invalid(
                "gear_pair.search.rel_tol",
                opts.rel_tol,
                "must be finite and > 0",
            ));
        }
        let (m, cs, cm) = (
            self.mass_kg,
            self.damping_n_s_per_m,
            self.mesh_damping_n_s_per_m,
        );
        let th = if self.damping_on_approach { 1.0 } else { 0.0 };
        // load harmonics: F's own, then k e_j + i w th c_m e_j per TE harmonic
        let as_complex = |h: &Harmonic| {
            (
                h.amplitude * h.phase_rad.cos(),
                h.amplitude * h.phase_rad.sin(),
                h.omega_rad_s,
            )
        };
        let contact = |k: f64, offset: f64| -> Result<RegionLaw> {
            let mut load: Vec<_> = self.force.harmonics.iter().map(as_complex).collect();
            for h in &self.transmission_error.harmonics {
                let (er, ei, w) = as_complex(h);
                // (k + i w th c_m) (er + i ei)
                let (ar, ai) = (k, w * th * cm);
                load.push((ar * er - ai * ei, ar * ei + ai * er, w));
            }
            let f0 = self.force.mean + k * (self.transmission_error.mean + offset);
            RegionLaw::new(m, cs + cm, k, f0, load)
        };
        let back_offset = if self.backlash_m.is_finite() {
            -self.backlash_m
        } else {
            0.0
        };
        let laws = [
            contact(self.back_stiffness_n_per_m, back_offset)?,
            RegionLaw::new(
                m,
                cs,
                0.0,
                self.force.mean,
                self.force.harmonics.iter().map(as_complex).collect(),
            )?,
            contact(self.stiffness_n_per_m, 0.0)?,
        ];
        let mut shortest = laws
            .iter()
            .map(RegionLaw::period)
            .fold(f64::INFINITY, f64::min);
        for h in self
            .force
            .harmonics
            .iter()
            .chain(&self.transmission_error.harmonics)
        {
            shortest = shortest.min(2.0 * PI / h.omega_rad_s);
        }
        let scan_s = (shortest / opts.samples_per_period as f64).min(opts.max_sample_s);
        if !scan_s.is_finite() {
            return Err(Error::invalid(
                "gear_pair.search.max_sample_s",
                opts.max_sample_s,
                "must be finite when the pair has no period (no harmonic, no stiffness)",
            ));
        }
        Ok(ExactSolver {
            pair: self.clone(),
            laws,
            scan_s,
            opts,
        })
    }
}

impl ExactSolver {
    /// The pair solved.
    pub fn pair(&self) -> &GearPair {
        &self.pair
    }

    /// Sampling interval of the switch search, s.
    pub fn scan_interval_s(&self) -> f64 {
        self.scan_s
    }

    /// Drive-side indicator: > 0 exactly when the drive flank is in contact (m).
    fn drive_indicator(&self, t: f64, x: f64, v: f64) -> f64 {
        let p = &self.pair;
        let g = x - p.transmission_error.value(t);
        if !p.clip_force {
            return g;
        }
        g.min(self.mesh_force_unclipped(t, x, v, Region::Drive) / p.stiffness_n_per_m)
    }

    /// Back-side indicator: < 0 exactly when the back flank is in contact (m).
    fn back_indicator(&self, t: f64, x: f64, v: f64) -> f64 {
        let p = &self.pair;
        if !p.backlash_m.is_finite() {
            return 1.0;
        }
        let g = x - p.transmission_error.value(t) + p.backlash_m;
        if !p.clip_force {
            return g;
        }
        g.max(self.mesh_force_unclipped(t, x, v, Region::Back) / p.back_stiffness_n_per_m)
    }

    fn mesh_force_unclipped(&self, t: f64, x: f64, v: f64, r: Region) -> f64 {
        let p = &self.pair;
        let e = p.transmission_error.value(t);
        let th = if p.damping_on_approach { 1.0 } else { 0.0 };
        let rate = v - th * p.transmission_error.rate(t);
        match r {
            Region::Drive => p.stiffness_n_per_m * (x - e) + p.mesh_damping_n_s_per_m * rate,
            Region::Back => {
                p.back_stiffness_n_per_m * (x - e + p.backlash_m) + p.mesh_damping_n_s_per_m * rate
            }
            Region::Free => 0.0,
        }
    }

    /// The region the state (t, x, v) is in.
    pub fn region(&self, t: f64, x: f64, v: f64) -> Region {
        if self.drive_indicator(t, x, v) > 0.0 {
            Region::Drive
        } else if self.back_indicator(t, x, v) < 0.0 {
            Region::Back
        } else {
            Region::Free
        }
    }

    /// Mesh force N (N; > 0 on the drive flank) at state (t, x, v) in region `r`.
    pub fn mesh_force(&self, t: f64, x: f64, v: f64, r: Region) -> f64 {
        let n = self.mesh_force_unclipped(t, x, v, r);
        match (r, self.pair.clip_force) {
            (Region::Drive, true) => n.max(0.0),
            (Region::Back, true) => n.min(0.0),
            _ => n,
        }
    }

    /// Acceleration x'' (m/s^2) at state (t, x, v) in region `r`.
    pub fn acceleration(&self, t: f64, x: f64, v: f64, r: Region) -> f64 {
        self.laws[r.index()].acceleration(t, x, v)
    }

    /// The state at time t0 (s) with displacement x0 (m) and velocity v0 (m/s).
    pub fn state(&self, t0: f64, x0: f64, v0: f64) -> PairState {
        PairState {
            time_s: t0,
            x_m: x0,
            v_m_per_s: v0,
            region: self.region(t0, x0, v0),
        }
    }

    /// The static equilibrium on the drive flank under the mean load and mean TE (x0 = e_m +
    /// F_m / k, at rest), at t0 (s). Errors if the mean load does not press the drive flank.
    pub fn static_state(&self, t0: f64) -> Result<PairState> {
        let p = &self.pair;
        if p.force.mean.is_nan() || p.force.mean <= 0.0 {
            return Err(Error::invalid(
                "gear_pair.force.mean",
                p.force.mean,
                "must be > 0 for a static start on the drive flank",
            ));
        }
        let x0 = p.transmission_error.mean + p.force.mean / p.stiffness_n_per_m;
        Ok(self.state(t0, x0, 0.0))
    }

    fn segment(&self, region: Region, t0: f64, x0: f64, v0: f64) -> Segment {
        let (xp, vp) = self.laws[region.index()].particular(t0, 0.0);
        Segment {
            region,
            t0,
            xh0: x0 - xp,
            vh0: v0 - vp,
        }
    }

    /// (x, v) of a segment at absolute time t.
    fn eval(&self, s: &Segment, t: f64) -> (f64, f64) {
        let law = &self.laws[s.region.index()];
        let tau = t - s.t0;
        let (p1, dp1, p2, dp2) = law.fundamental(tau);
        let (xp, vp) = law.particular(t, tau);
        (s.xh0 * p1 + s.vh0 * p2 + xp, s.xh0 * dp1 + s.vh0 * dp2 + vp)
    }

    /// True while the segment's trajectory at t is still in the segment's region; on exit
    /// also which indicator left: 0 drive, 1 back.
    fn leaves(&self, s: &Segment, t: f64) -> Option<usize> {
        let (x, v) = self.eval(s, t);
        let d = self.drive_indicator(t, x, v);
        let b = self.back_indicator(t, x, v);
        match s.region {
            Region::Drive => (d <= 0.0).then_some(0),
            Region::Back => (b >= 0.0).then_some(1),
            Region::Free => {
                if d > 0.0 {
                    Some(0)
                } else if b < 0.0 {
                    Some(1)
                } else {
                    None
                }
            }
        }
    }

    fn indicator(&self, s: &Segment, which: usize, t: f64) -> f64 {
        let (x, v) = self.eval(s, t);
        if which == 0 {
            self.drive_indicator(t, x, v)
        } else {
            self.back_indicator(t, x, v)
        }
    }

    /// First exit of segment `s` in (lo, hi], knowing it is inside at lo and outside at hi:
    /// the earliest root among the indicators that changed, on the outside side.
    fn locate(&self, s: &Segment, lo: f64, hi: f64) -> f64 {
        let mut best = hi;
        for which in 0..2 {
            let (flo, fhi) = (self.indicator(s, which, lo), self.indicator(s, which, hi));
            if self.inside(s.region, which, flo) && !self.inside(s.region, which, fhi) {
                // orient: positive outside (drive flank in contact: outside when it opens)
                let sign = match (s.region, which) {
                    (Region::Drive, _) | (Region::Free, 1) => -1.0,
                    _ => 1.0,
                };
                let tol = self.opts.rel_tol * hi.abs().max(self.scan_s);
                let r = brent(|t| sign * self.indicator(s, which, t), lo, hi, tol);
                best = best.min(r);
            }
        }
        best
    }

    fn inside(&self, region: Region, which: usize, f: f64) -> bool {
        match (region, which) {
            (Region::Drive, 0) => f > 0.0,
            (Region::Back, 1) => f < 0.0,
            (Region::Free, 0) => f <= 0.0,
            (Region::Free, 1) => f >= 0.0,
            _ => true,
        }
    }

    /// Advances the exact solution from `state` to time `t_end` (s), calling `on_switch` at
    /// every switching instant. The state is continuous; its region is the one entered.
    pub fn advance(
        &self,
        state: &mut PairState,
        t_end: f64,
        mut on_switch: impl FnMut(&Switch),
    ) -> Result<()> {
        if !(t_end.is_finite() && t_end >= state.time_s) {
            return Err(Error::invalid(
                "gear_pair.t_end_s",
                t_end,
                format!("must be finite and >= the current time {} s", state.time_s),
            ));
        }
        let mut seg = self.segment(state.region, state.time_s, state.x_m, state.v_m_per_s);
        let mut stuck = 0usize;
        loop {
            // scan from the segment start for the first sample outside the region
            let mut lo = seg.t0;
            let mut exit = None;
            let mut first = true;
            while lo < t_end {
                let hi = (lo + self.scan_s).min(t_end);
                if self.leaves(&seg, hi).is_some() {
                    let mut a = lo;
                    if first {
                        // the start sits on a switching surface: the earliest sample inside
                        let inside = (1..=40)
                            .rev()
                            .map(|j| lo + (hi - lo) * 0.5f64.powi(j))
                            .find(|&t| self.leaves(&seg, t).is_none());
                        match inside {
                            Some(t) => a = t,
                            None => {
                                exit = Some(lo);
                                break;
                            }
                        }
                    }
                    exit = Some(self.locate(&seg, a, hi));
                    break;
                }
                first = false;
                lo = hi;
            }
            let Some(ts) = exit else {
                let (x, v) = self.eval(&seg, t_end);
                *state = PairState {
                    time_s: t_end,
                    x_m: x,
                    v_m_per_s: v,
                    region: seg.region,
                };
                return Ok(());
            };
            let (x, v) = self.eval(&seg, ts);
            // the region entered: ts is on the outside side of the surface
            let mut to = self.region(ts, x, v);
            if to == seg.region {
                let probe = ts + self.opts.rel_tol * ts.abs().max(self.scan_s);
                let (xp, vp) = self.eval(&seg, probe);
                to = self.region(probe, xp, vp);
            }
            if to == seg.region {
                // no change after all (rounding at the surface): continue past ts
                stuck += 1;
                if stuck > 1000 {
                    return Err(Error::Numerical(format!(
                        "exact gear pair: no progress at t = {ts} s (grazing contact)"
                    )));
                }
                seg = self.segment(seg.region, ts, x, v);
                continue;
            }
            if ts == seg.t0 {
                stuck += 1;
                if stuck > 1000 {
                    return Err(Error::Numerical(format!(
                        "exact gear pair: contact chatter at t = {ts} s"
                    )));
                }
            } else {
                stuck = 0;
            }
            let e_rate = self.pair.transmission_error.rate(ts);
            on_switch(&Switch {
                time_s: ts,
                from: seg.region,
                to,
                x_m: x,
                approach_rate_m_per_s: v - e_rate,
            });
            seg = self.segment(to, ts, x, v);
        }
    }

    /// Samples the exact solution at the given increasing times (s, all >= the state's
    /// time): (t, x, v, region) at each, and the switching instants passed.
    pub fn history(
        &self,
        start: PairState,
        times: &[f64],
    ) -> Result<(Vec<PairState>, Vec<Switch>)> {
        let mut s = start;
        let mut out = Vec::with_capacity(times.len());
        let mut switches = Vec::new();
        for &t in times {
            self.advance(&mut s, t, |sw| switches.push(*sw))?;
            out.push(s);
        }
        Ok((out, switches))
    }
}

/// Impact regime of a steady response (Kahraman & Singh 1990): no contact loss, drive-flank
/// separations only, or back-flank impacts as well.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ImpactRegime {
    /// The drive flank never separates.
    NoImpact,
    /// The drive flank separates and is hit again; the back flank is never hit.
    SingleSided,
    /// The back flank is hit too.
    DoubleSided,
}

/// Statistics of a response over a measuring window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ResponseStats {
    /// Excitation frequency, rad/s (Omega in the dimensionless pair).
    pub omega_rad_s: f64,
    /// Peak-to-peak of x over the window, m.
    pub peak_to_peak_m: f64,
    /// Root mean square of x about its mean, m.
    pub rms_m: f64,
    /// Mean of x, m.
    pub mean_m: f64,
    /// Drive-flank separations per excitation period.
    pub separations_per_period: f64,
    /// Back-flank impacts per excitation period.
    pub back_impacts_per_period: f64,
    /// The regime.
    pub regime: ImpactRegime,
}

impl ResponseStats {
    /// Statistics of samples `x` (m, equally spaced over whole periods), with the
    /// separation and back-impact counts over `periods` excitation periods.
    pub fn from_samples(
        omega: f64,
        x: &[f64],
        periods: f64,
        separations: usize,
        back: usize,
    ) -> Self {
        let n = x.len().max(1) as f64;
        let mean = x.iter().sum::<f64>() / n;
        let rms = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
        let (lo, hi) = x
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let regime = if back > 0 {
            ImpactRegime::DoubleSided
        } else if separations > 0 {
            ImpactRegime::SingleSided
        } else {
            ImpactRegime::NoImpact
        };
        ResponseStats {
            omega_rad_s: omega,
            peak_to_peak_m: hi - lo,
            rms_m: rms,
            mean_m: mean,
            separations_per_period: separations as f64 / periods,
            back_impacts_per_period: back as f64 / periods,
            regime,
        }
    }
}

/// Steady response of the pair forced at one frequency, continued from `start`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepOptions {
    /// Excitation periods discarded before measuring.
    pub settle_periods: usize,
    /// Excitation periods measured.
    pub measure_periods: usize,
    /// Samples of x per period for the statistics.
    pub samples_per_period: usize,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            settle_periods: 200,
            measure_periods: 20,
            samples_per_period: 128,
        }
    }
}

/// Frequency sweep of a pair whose force has exactly one harmonic (its frequency is
/// replaced by each of `omegas`, rad/s, in the order given): the state is carried from one
/// frequency to the next (continuation), starting from the static equilibrium. Returns the
/// statistics at each frequency.
pub fn sweep(pair: &GearPair, omegas: &[f64], opts: SweepOptions) -> Result<Vec<ResponseStats>> {
    if pair.force.harmonics.len() != 1 {
        return Err(Error::invalid(
            "gear_pair.force.harmonics",
            pair.force.harmonics.len(),
            "a sweep needs exactly one force harmonic",
        ));
    }
    if opts.measure_periods == 0 || opts.samples_per_period == 0 {
        return Err(Error::invalid(
            "gear_pair.sweep.measure_periods",
            opts.measure_periods,
            "measure_periods and samples_per_period must be >= 1",
        ));
    }
    let mut out = Vec::with_capacity(omegas.len());
    let mut p = pair.clone();
    let mut state: Option<PairState> = None;
    let mut x = Vec::with_capacity(opts.measure_periods * opts.samples_per_period);
    for &w in omegas {
        // the forcing phase stays continuous across the change of frequency
        let h = &mut p.force.harmonics[0];
        if let Some(s) = state {
            let phase = (h.omega_rad_s * s.time_s + h.phase_rad).rem_euclid(2.0 * PI);
            h.phase_rad = phase - w * s.time_s;
        }
        h.omega_rad_s = w;
        let solver = p.solver(SearchOptions::default())?;
        let mut st = match state {
            // the same displacement and velocity, now under the new forcing
            Some(s) => solver.state(s.time_s, s.x_m, s.v_m_per_s),
            None => solver.static_state(0.0)?,
        };
        let period = 2.0 * PI / w;
        let t0 = st.time_s;
        solver.advance(&mut st, t0 + opts.settle_periods as f64 * period, |_| {})?;
        let t1 = st.time_s;
        let (mut sep, mut back) = (0usize, 0usize);
        x.clear();
        let n = opts.measure_periods * opts.samples_per_period;
        for i in 1..=n {
            let t = t1 + i as f64 * period / opts.samples_per_period as f64;
            solver.advance(&mut st, t, |s| match (s.from, s.to) {
                (Region::Drive, to) => {
                    sep += 1;
                    back += usize::from(to == Region::Back);
                }
                (_, Region::Back) => back += 1,
                _ => {}
            })?;
            x.push(st.x_m);
        }
        out.push(ResponseStats::from_samples(
            w,
            &x,
            opts.measure_periods as f64,
            sep,
            back,
        ));
        state = Some(st);
    }
    Ok(out)
}

/// One point of the first-harmonic balance of the dimensionless pair of Kahraman & Singh
/// (1990): `x = x_m + A cos(Omega t - phi)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BalancePoint {
    /// Excitation frequency Omega (dimensionless, per unit natural frequency).
    pub omega: f64,
    /// First-harmonic amplitude A (per unit half backlash).
    pub amplitude: f64,
    /// Mean x_m (per unit half backlash).
    pub mean: f64,
}

/// Mean and first cosine coefficient of `max(y + A cos theta - b, 0)` over a period.
fn one_flank(y: f64, a: f64, b: f64) -> (f64, f64) {
    let c = (b - y) / a;
    if c >= 1.0 {
        return (0.0, 0.0);
    }
    if c <= -1.0 {
        return (y - b, a);
    }
    let th = c.acos();
    let s = th.sin();
    (
        ((y - b) * th + a * s) / PI,
        (2.0 * (y - b) * s + a * (th + s * c)) / PI,
    )
}

/// Mean and first cosine coefficient of the backlash law f (half backlash b) at
/// `x = y + A cos theta`: the drive flank plus the mirrored back flank.
fn backlash_describing(y: f64, a: f64, b: f64) -> (f64, f64) {
    let (md, hd) = one_flank(y, a, b);
    let (mb, hb) = one_flank(-y, a, b);
    (md - mb, hd + hb)
}

/// The first-harmonic balance (the method of Kahraman & Singh 1990, Sec. 3) of
/// `x'' + 2 zeta x' + f(x) = F_m + F_a cos(Omega t)` with half backlash b: for each amplitude
/// A of the grid `amplitudes`, the mean x_m from the mean balance and the frequencies Omega
/// (zero, one or two) from the first-harmonic balance. Returns the response curve as one
/// path: the low-frequency side for increasing A, then the high-frequency side for
/// decreasing A (so that turning points of the curve are local extrema of Omega along it).
pub fn harmonic_balance(
    zeta: f64,
    half_backlash: f64,
    f_mean: f64,
    f_alt: f64,
    amplitudes: &[f64],
) -> Vec<BalancePoint> {
    let b = half_backlash;
    let mut low = Vec::new();
    let mut high = Vec::new();
    for &a in amplitudes {
        // mean balance: F_m = mean f(x_m + A cos); mean f is nondecreasing in x_m
        let (mut lo, mut hi) = (-(b + a + f_mean.abs() + 1.0), b + a + f_mean.abs() + 1.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if backlash_describing(mid, a, b).0 < f_mean {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let xm = 0.5 * (lo + hi);
        let n = backlash_describing(xm, a, b).1 / a;
        // (N - s)^2 + 4 zeta^2 s = (F_a / A)^2, s = Omega^2
        let r = f_alt / a;
        let p = n - 2.0 * zeta * zeta;
        let disc = p * p - n * n + r * r;
        if disc < 0.0 {
            continue;
        }
        for (s, side) in [(p - disc.sqrt(), &mut low), (p + disc.sqrt(), &mut high)] {
            if s > 0.0 {
                side.push(BalancePoint {
                    omega: s.sqrt(),
                    amplitude: a,
                    mean: xm,
                });
            }
        }
    }
    high.reverse();
    low.extend(high);
    low
}

/// Turning points of a response curve given as a path (e.g. [`harmonic_balance`]): the
/// points where Omega has a strict local maximum or minimum along the path, in path order,
/// with `true` for a maximum.
pub fn turning_points(path: &[BalancePoint]) -> Vec<(BalancePoint, bool)> {
    path.windows(3)
        .filter_map(|w| {
            let (a, b, c) = (w[0].omega, w[1].omega, w[2].omega);
            if b > a && b > c {
                Some((w[1], true))
            } else if b < a && b < c {
                Some((w[1], false))
            } else {
                None
            }
        })
        .collect()
}

/// Brent's root finder for `f` on [a, b] with f(a) <= 0 < f(b) (the sign change of a
/// switch, oriented so that f > 0 is outside the region), to an absolute tolerance `tol` in
/// the argument. Returns the end of the final bracket where f > 0, so that the point
/// returned is already outside the region.
fn brent(f: impl Fn(f64) -> f64, a0: f64, b0: f64, tol: f64) -> f64 {
    // Brent (1973), Ch. 4: inverse quadratic interpolation and secant steps, safeguarded by
    // bisection; [b, c] always brackets the root.
    let (mut a, mut b) = (a0, b0);
    let (mut fa, mut fb) = (f(a), f(b));
    if fb.is_nan() || fb <= 0.0 {
        return b0;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol1 || fb == 0.0 {
            break;
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(m) };
        fb = f(b);
    }
    // [b, c] brackets the root within the tolerance, unless f(b) = 0 exactly (b is the root)
    if fb >= 0.0 || fc.is_nan() || fc <= 0.0 {
        b
    } else {
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pair(b: f64) -> GearPair {
        GearPair {
            mass_kg: 2.0,
            stiffness_n_per_m: 2.0e8,
            back_stiffness_n_per_m: 1.5e8,
            backlash_m: b,
            mesh_damping_n_s_per_m: 400.0,
            damping_n_s_per_m: 0.0,
            damping_on_approach: false,
            clip_force: false,
            force: Signal::with_cosine(500.0, 1500.0, 2.0 * PI * 1000.0),
            transmission_error: Signal::constant(0.0),
        }
    }

    /// Residual of the equation of motion by central differences of the exact solution:
    /// the closed form must satisfy its region's ODE.
    #[test]
    fn segments_satisfy_their_equation() {
        for (c, k) in [
            (400.0, 2e8),
            (1e6, 2e8),
            (2.0 * (2e8f64 * 2.0).sqrt(), 2e8),
            (30.0, 0.0),
            (0.0, 0.0),
        ] {
            let law = RegionLaw::new(2.0, c, k, 700.0, vec![(300.0, -50.0, 6000.0)]).unwrap();
            let s = Segment {
                region: Region::Drive,
                t0: 0.1,
                xh0: 1e-6,
                vh0: -3e-3,
            };
            let eval = |t: f64| {
                let tau = t - s.t0;
                let (p1, dp1, p2, dp2) = law.fundamental(tau);
                let (xp, vp) = law.particular(t, tau);
                (s.xh0 * p1 + s.vh0 * p2 + xp, s.xh0 * dp1 + s.vh0 * dp2 + vp)
            };
            let t = 0.1 + 3.1e-5;
            let h = 1e-8;
            let (x, v) = eval(t);
            let (xa, va) = eval(t + h);
            let (xb, vb) = eval(t - h);
            let acc = (va - vb) / (2.0 * h);
            let a = law.acceleration(t, x, v);
            assert!(
                ((xa - xb) / (2.0 * h) - v).abs() <= 1e-6 * v.abs().max(1e-3),
                "c {c} k {k}: velocity is not the derivative of x"
            );
            assert!(
                (acc - a).abs() <= 1e-5 * a.abs().max(1.0),
                "c {c} k {k}: residual {} vs acceleration {a}",
                acc - a
            );
        }
    }

    #[test]
    fn fundamental_solutions_start_right() {
        for (c, k) in [(400.0, 2e8), (1e6, 2e8), (30.0, 0.0), (0.0, 0.0)] {
            let law = RegionLaw::new(2.0, c, k, 0.0, vec![]).unwrap();
            let (p1, dp1, p2, dp2) = law.fundamental(0.0);
            assert_eq!((p1, dp1, p2, dp2), (1.0, 0.0, 0.0, 1.0), "c {c} k {k}");
        }
    }

    /// Linear pair (the load never opens the mesh): the exact solver must reproduce the
    /// steady-state amplitude of the forced oscillator.
    #[test]
    fn linear_steady_state_amplitude() {
        let mut p = pair(1e-4);
        p.force = Signal::with_cosine(2000.0, 100.0, 2.0 * PI * 1000.0);
        let s = p.solver(SearchOptions::default()).unwrap();
        let mut st = s.static_state(0.0).unwrap();
        let mut n = 0;
        s.advance(&mut st, 0.5, |_| n += 1).unwrap();
        assert_eq!(n, 0, "no switch expected");
        let w = 2.0 * PI * 1000.0;
        let amp = 100.0 / ((2e8 - 2.0 * w * w).powi(2) + (400.0 * w).powi(2)).sqrt();
        let mut peak = 0.0f64;
        let t0 = st.time_s;
        for i in 1..=200 {
            let mut q = st;
            s.advance(&mut q, t0 + i as f64 * 5e-6, |_| {}).unwrap();
            peak = peak.max((q.x_m - 2000.0 / 2e8).abs());
        }
        assert!((peak - amp).abs() < 1e-3 * amp, "peak {peak} vs {amp}");
    }

    /// Free flight from a drive-flank release with no load: the pair separates at the zero
    /// of x, crosses the backlash at constant speed and hits the back flank at t = B / v.
    #[test]
    fn free_flight_crossing_time() {
        let mut p = pair(5e-5);
        p.force = Signal::constant(0.0);
        p.mesh_damping_n_s_per_m = 0.0;
        let s = p.solver(SearchOptions::default()).unwrap();
        // start at the drive surface moving back at 0.2 m/s
        let mut st = s.state(0.0, 0.0, -0.2);
        assert_eq!(st.region, Region::Free);
        let mut sw = Vec::new();
        s.advance(&mut st, 1e-3, |x| sw.push(*x)).unwrap();
        let t_hit = 5e-5 / 0.2;
        assert_eq!(sw[0].to, Region::Back);
        assert!(
            (sw[0].time_s - t_hit).abs() < 1e-14 * t_hit + 1e-18,
            "{:?}",
            sw[0]
        );
        // undamped back flank: half a period of sqrt(k_b / m) in contact, leaves at -0.2
        let tc = PI / (1.5e8f64 / 2.0).sqrt();
        assert_eq!(sw[1].to, Region::Free);
        assert!(
            ((sw[1].time_s - sw[0].time_s) - tc).abs() < 1e-12 * tc,
            "{:?}",
            sw[1]
        );
        assert!(
            (sw[1].approach_rate_m_per_s - 0.2).abs() < 1e-12,
            "{:?}",
            sw[1]
        );
        // then to the drive flank: B / 0.2 later
        assert_eq!(sw[2].to, Region::Drive);
        assert!(((sw[2].time_s - sw[1].time_s) - t_hit).abs() < 1e-12 * t_hit);
    }

    /// Switching instants located to the stated tolerance: the gap is zero there.
    #[test]
    fn switches_sit_on_the_gap() {
        let p = pair(4e-6);
        let s = p.solver(SearchOptions::default()).unwrap();
        let mut st = s.static_state(0.0).unwrap();
        let mut sw = Vec::new();
        s.advance(&mut st, 0.02, |x| sw.push(*x)).unwrap();
        assert!(sw.len() > 10, "separations expected, got {}", sw.len());
        for x in &sw {
            let gap = match (x.from, x.to) {
                (Region::Drive, _) | (_, Region::Drive) => x.x_m,
                _ => x.x_m + 4e-6,
            };
            // |gap| <= |rate| * dt_tol + round-off
            let tol = x.approach_rate_m_per_s.abs() * 1e-14 * 0.02 * 4.0 + 1e-20;
            assert!(gap.abs() <= tol, "{x:?}: gap {gap}");
        }
        // alternation: every switch leaves the region the previous one entered
        for w in sw.windows(2) {
            assert_eq!(w[0].to, w[1].from);
        }
    }

    /// Energy of the undamped pair: kinetic + contact potential + work of the load is
    /// conserved along the exact solution through impacts.
    #[test]
    fn exact_solution_conserves_energy_without_damping() {
        let mut p = pair(3e-6);
        p.mesh_damping_n_s_per_m = 0.0;
        p.force = Signal::constant(0.0);
        let s = p.solver(SearchOptions::default()).unwrap();
        let mut st = s.state(0.0, 1e-6, 0.1);
        let energy = |q: &PairState| {
            let x = q.x_m;
            let pot = if x > 0.0 {
                0.5 * 2e8 * x * x
            } else if x < -3e-6 {
                0.5 * 1.5e8 * (x + 3e-6).powi(2)
            } else {
                0.0
            };
            0.5 * 2.0 * q.v_m_per_s.powi(2) + pot
        };
        let e0 = energy(&st);
        let mut n = 0;
        for i in 1..=100 {
            s.advance(&mut st, i as f64 * 1e-4, |_| n += 1).unwrap();
            assert!((energy(&st) - e0).abs() < 1e-12 * e0, "drift at step {i}");
        }
        assert!(n > 40, "impacts expected: {n}");
    }

    #[test]
    fn bad_input_names_the_field() {
        let mut p = pair(1e-5);
        p.backlash_m = -1.0;
        let e = p.solver(SearchOptions::default()).unwrap_err().to_string();
        assert!(
            e.contains("gear_pair.backlash_m") && e.contains("-1"),
            "{e}"
        );
        let mut p = pair(1e-5);
        p.mass_kg = f64::NAN;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("gear_pair.mass_kg"), "{e}");
        let mut p = pair(1e-5);
        p.force.harmonics[0].omega_rad_s = 0.0;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("omega_rad_s"), "{e}");
    }

    /// Without contact loss the balance is the linear response: A = F_a / |1 - W^2 + 2 i z W|.
    #[test]
    fn balance_is_linear_without_impacts() {
        let amps: Vec<f64> = (1..=50).map(|i| 0.0019 * i as f64).collect();
        let path = harmonic_balance(0.05, 1.0, 0.1, 0.008, &amps);
        assert!(path.len() > 20);
        for p in &path {
            let lin = 0.008 / ((1.0 - p.omega.powi(2)).powi(2) + (0.1 * p.omega).powi(2)).sqrt();
            assert!((p.amplitude - lin).abs() < 1e-9 * lin, "{p:?} vs {lin}");
            assert!((p.mean - 1.1).abs() < 1e-12, "{p:?}");
        }
        assert!(
            turning_points(&path).iter().all(|(_, max)| *max),
            "only the peak"
        );
    }

    #[test]
    fn brent_finds_roots_to_the_tolerance() {
        let r = brent(|t| 0.2 * t - 5e-5, 2.45e-4, 2.5525e-4, 1e-18);
        assert!((r - 2.5e-4).abs() < 1e-17 && 0.2 * r - 5e-5 >= 0.0, "{r}");
        let r = brent(|t: f64| -t.cos(), 0.0, 3.0, 1e-15);
        assert!((r - PI / 2.0).abs() < 1e-14 && -r.cos() >= 0.0, "{r}");
    }

    /// With the clipped law a damped flank is released where its force (spring + dashpot)
    /// reaches zero, while the gap is still closed; without clipping, where the gap opens.
    #[test]
    fn clipped_release_is_at_zero_force() {
        let mut p = pair(5e-5);
        p.mesh_damping_n_s_per_m = 4000.0;
        for clip in [true, false] {
            p.clip_force = clip;
            let s = p.solver(SearchOptions::default()).unwrap();
            let mut st = s.static_state(0.0).unwrap();
            let mut first = None;
            s.advance(&mut st, 0.01, |x| {
                if first.is_none() && x.from == Region::Drive {
                    first = Some(*x);
                }
            })
            .unwrap();
            let x = first.expect("a release");
            let n = 2e8 * x.x_m + 4000.0 * x.approach_rate_m_per_s;
            if clip {
                assert!(x.x_m > 1e-9, "gap still closed: {x:?}");
                assert!(n.abs() < 1e-9 * 2e8 * 1e-6, "force {n} at {x:?}");
            } else {
                assert!(x.x_m.abs() < 1e-18, "gap open: {x:?}");
            }
        }
    }

    #[test]
    fn equivalent_mass_of_two_gears() {
        let m = GearPair::equivalent_mass(0.01, 0.05, 0.04, 0.1).unwrap();
        assert!((m - 1.0 / (0.0025 / 0.01 + 0.01 / 0.04)).abs() < 1e-15);
        assert!(GearPair::equivalent_mass(0.0, 0.05, 0.04, 0.1).is_err());
    }
}
