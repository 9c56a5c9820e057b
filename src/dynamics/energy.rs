//! Energy accounting of the torque-driven simulation, exact for the Newmark average-
//! acceleration scheme (beta = 1/4, gamma = 1/2), per step in O(n).
//!
//! With equilibrium M a + C v + K(t) q = f(t) at t_n and t_{n+1} and the trapezoidal
//! updates dq = h (v_n + v_{n+1}) / 2, dv = h (a_n + a_{n+1}) / 2, one step changes the
//! kinetic energy T = v^T M v / 2 and the potential energy V = q^T K q / 2 by
//!
//! ```text
//! dT + dV = dq^T (f_n + f_{n+1}) / 2                 external work (input, load, TE forces)
//!         - h/4 (v_n + v_{n+1})^T C (v_n + v_{n+1})   damping loss (>= 0)
//!         + 1/2 sum_i (k_i,n+1 - k_i,n) (u_i^T q_n)(u_i^T q_{n+1})   work of the varying stiffness
//! ```
//!
//! K = K_shaft + sum_i k_i(t) u_i u_i^T (meshes, bearing springs v, w, back flanks, the
//! couplings outside the band); K_shaft is the banded constant part (shaft elements, the
//! bearings beyond their radial springs, the couplings inside the band). C = the
//! simulation's damping: banded alpha M + beta (K_shaft + bearings) + the bearings' dampers,
//! mesh dashpots (beta k_mean + c_mesh) and the low-rank couplings' beta k along u_i, minus
//! the projection of alpha M off the rigid rotation.
//! The "excitation work" is the TE forces' work plus the varying stiffness term: what the
//! internal excitation puts into the structure. So, over a run,
//! W_input - W_output - W_damping + W_excitation = (T + V)(end) - (T + V)(start)
//! holds to rounding (for other Newmark parameters it holds to the scheme's accuracy).
//! The matrices are the model's own (`M`, `K_shaft` from the assembly), not the
//! integrator's, so the check is independent of the stepper.

use crate::solve::newmark::{SparseVec, SymBand};

/// Accumulated energies (J) and the instantaneous powers (W).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Energies {
    /// Work of the input torque on the input end since the start (J).
    pub input_j: f64,
    /// Work delivered to the load torque at the output end since the start (J).
    pub output_j: f64,
    /// Energy dissipated by Rayleigh and mesh damping since the start (J).
    pub damping_j: f64,
    /// Work of the internal excitation (transmission-error forces and time-varying mesh and
    /// bearing stiffness) on the structure since the start (J).
    pub excitation_j: f64,
    /// Kinetic energy v^T M v / 2 now, rigid rotation included (J).
    pub kinetic_j: f64,
    /// Potential (strain) energy q^T K(t) q / 2 now, meshes and bearings included (J).
    pub potential_j: f64,
    /// Input power: input torque times input-end speed (W).
    pub input_power_w: f64,
    /// Output power: load torque times output-end speed (W).
    pub output_power_w: f64,
}

/// Values of the last equilibrium (t_n) that the next step's balance needs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Instant {
    pub input_torque: f64,
    pub load_torque: f64,
}

/// Matrices and buffers of the accounting; no allocation per step.
#[derive(Debug, Clone)]
pub struct EnergyAccount {
    m: SymBand,
    c: SymBand,
    k_shaft: SymBand,
    springs: Vec<SparseVec>,
    /// dashpot along u_i at t_n (N s/m), per spring (0 for bearings; mesh dashpots switch
    /// with the contact)
    dash: Vec<f64>,
    /// dense damping terms coef * w w^T
    dense: Vec<(Vec<f64>, f64)>,
    input_dof: Option<usize>,
    output_dof: Option<usize>,
    output_sense: f64,
    /// state and spring values at t_n
    q_prev: Vec<f64>,
    v_prev: Vec<f64>,
    k_prev: Vec<f64>,
    uq_prev: Vec<f64>,
    te_force_prev: Vec<f64>,
    at_prev: Instant,
    work: Vec<f64>,
    work2: Vec<f64>,
    acc: Energies,
}

impl EnergyAccount {
    /// `m`, `c_band` (banded part of C), `k_shaft`: reduced matrices as symmetric bands.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        m: SymBand,
        c_band: SymBand,
        k_shaft: SymBand,
        springs: Vec<SparseVec>,
        dash: Vec<f64>,
        dense: Vec<(Vec<f64>, f64)>,
        input_dof: Option<usize>,
        output_dof: Option<usize>,
        output_sense: f64,
    ) -> EnergyAccount {
        let n = m.n();
        let r = springs.len();
        EnergyAccount {
            m,
            c: c_band,
            k_shaft,
            springs,
            dash,
            dense,
            input_dof,
            output_dof,
            output_sense,
            q_prev: vec![0.0; n],
            v_prev: vec![0.0; n],
            k_prev: vec![0.0; r],
            uq_prev: vec![0.0; r],
            te_force_prev: vec![0.0; r],
            at_prev: Instant::default(),
            work: vec![0.0; n],
            work2: vec![0.0; n],
            acc: Energies::default(),
        }
    }

    /// New Rayleigh damping: C_b = alpha M + beta K_shaft + diag(extra) + the entries `pairs`
    /// (i, j, c) at (i, j) and (j, i) (N s/m), dense damping
    /// coefficients `g` (same order as built). Between steps (allocates).
    pub fn set_rayleigh(
        &mut self,
        alpha: f64,
        beta: f64,
        extra: &[f64],
        pairs: &[(usize, usize, f64)],
        g: &[f64],
    ) {
        let pattern = SymBand::union_offsets(&[&self.m, &self.k_shaft, &self.c]);
        let (m, k) = (
            self.m.with_offsets(&pattern),
            self.k_shaft.with_offsets(&pattern),
        );
        let mut c = SymBand::combine(&[(alpha, &m), (beta, &k)]);
        c.add_diag(extra);
        for &(i, j, x) in pairs {
            // the dampers across (v, w) are on C's own pattern
            let stored = c.add_sym(i, j, x);
            debug_assert!(stored, "damping entry ({i}, {j}) off C's pattern");
        }
        self.c = c;
        for ((_, coef), &x) in self.dense.iter_mut().zip(g) {
            *coef = x;
        }
    }

    /// Records the equilibrium at t_n: state, full spring stiffnesses k, TE force magnitudes
    /// k e sigma per spring (0 for bearings), the dashpots along the springs, the torques.
    pub fn mark(
        &mut self,
        q: &[f64],
        v: &[f64],
        k: &[f64],
        te_force: &[f64],
        dash: &[f64],
        at: Instant,
    ) {
        self.dash.copy_from_slice(dash);
        self.q_prev.copy_from_slice(q);
        self.v_prev.copy_from_slice(v);
        self.k_prev.copy_from_slice(k);
        self.te_force_prev.copy_from_slice(te_force);
        for (i, u) in self.springs.iter().enumerate() {
            self.uq_prev[i] = u.dot(q);
        }
        self.at_prev = at;
    }

    /// Adds the step from the marked t_n to t_{n+1} = (q, v, k, te_force, dash, at) of
    /// length h, then marks t_{n+1}.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        h: f64,
        q: &[f64],
        v: &[f64],
        k: &[f64],
        te_force: &[f64],
        dash: &[f64],
        at: Instant,
    ) {
        // damping: h/4 s^T C s, s = v_n + v_{n+1}; a dashpot that switched within the step
        // enters with its value at each end: h/4 (u.s)(c_n u.v_n + c_{n+1} u.v_{n+1})
        for ((s, a), b) in self.work.iter_mut().zip(&self.v_prev).zip(v) {
            *s = a + b;
        }
        self.work2.fill(0.0);
        self.c.mul_add(&mut self.work2, &self.work, 1.0);
        let mut scs: f64 = self.work.iter().zip(&self.work2).map(|(a, b)| a * b).sum();
        for ((u, &c0), &c1) in self.springs.iter().zip(&self.dash).zip(dash) {
            if c0 != 0.0 || c1 != 0.0 {
                let us = u.dot(&self.work);
                if c0 == c1 {
                    scs += c0 * us * us;
                } else {
                    scs += us * (c0 * u.dot(&self.v_prev) + c1 * u.dot(v));
                }
            }
        }
        for (w, coef) in &self.dense {
            let ws: f64 = w.iter().zip(&self.work).map(|(a, b)| a * b).sum();
            scs += coef * ws * ws;
        }
        self.acc.damping_j += h / 4.0 * scs;
        // input and output work: torque averages times the end rotations
        if let Some(i) = self.input_dof {
            self.acc.input_j +=
                0.5 * (self.at_prev.input_torque + at.input_torque) * (q[i] - self.q_prev[i]);
        }
        if let Some(o) = self.output_dof {
            self.acc.output_j += 0.5
                * (self.at_prev.load_torque + at.load_torque)
                * self.output_sense
                * (q[o] - self.q_prev[o]);
        }
        // excitation: TE forces' work and the varying-stiffness term
        for (i, u) in self.springs.iter().enumerate() {
            let uq = u.dot(q);
            let te = 0.5 * (self.te_force_prev[i] + te_force[i]);
            self.acc.excitation_j +=
                te * (uq - self.uq_prev[i]) + 0.5 * (k[i] - self.k_prev[i]) * self.uq_prev[i] * uq;
        }
        self.mark(q, v, k, te_force, dash, at);
    }

    /// Energies at the marked instant (stored energies computed now, O(n)).
    pub fn energies(&mut self) -> Energies {
        let mut e = self.acc;
        self.work.fill(0.0);
        self.m.mul_add(&mut self.work, &self.v_prev, 1.0);
        e.kinetic_j = 0.5
            * self
                .work
                .iter()
                .zip(&self.v_prev)
                .map(|(a, b)| a * b)
                .sum::<f64>();
        self.work.fill(0.0);
        self.k_shaft.mul_add(&mut self.work, &self.q_prev, 1.0);
        let mut v = 0.5
            * self
                .work
                .iter()
                .zip(&self.q_prev)
                .map(|(a, b)| a * b)
                .sum::<f64>();
        for (k, uq) in self.k_prev.iter().zip(&self.uq_prev) {
            v += 0.5 * k * uq * uq;
        }
        e.potential_j = v;
        e.input_power_w = self
            .input_dof
            .map_or(0.0, |i| self.at_prev.input_torque * self.v_prev[i]);
        e.output_power_w = self.output_dof.map_or(0.0, |o| {
            self.at_prev.load_torque * self.output_sense * self.v_prev[o]
        });
        e
    }

    /// Accumulated part, for FMU states.
    pub fn accumulated(&self) -> [f64; 4] {
        [
            self.acc.input_j,
            self.acc.output_j,
            self.acc.damping_j,
            self.acc.excitation_j,
        ]
    }

    /// Spring stiffnesses (N/m) and TE force magnitudes (N) of the last equilibrium.
    pub fn last_springs(&self) -> (&[f64], &[f64]) {
        (&self.k_prev, &self.te_force_prev)
    }

    /// Input and load torque of the last equilibrium (N m), for FMU states.
    pub fn last_torques(&self) -> [f64; 2] {
        [self.at_prev.input_torque, self.at_prev.load_torque]
    }

    /// Restores the torques of the last equilibrium.
    pub fn set_last_torques(&mut self, t: [f64; 2]) {
        self.at_prev = Instant {
            input_torque: t[0],
            load_torque: t[1],
        };
    }

    /// Restores the accumulated part.
    pub fn set_accumulated(&mut self, x: [f64; 4]) {
        self.acc.input_j = x[0];
        self.acc.output_j = x[1];
        self.acc.damping_j = x[2];
        self.acc.excitation_j = x[3];
    }
}
