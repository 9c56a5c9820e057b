//! The integrator behind a [`Simulation`]: the banded fast path, the dense reference and the
//! modal reduction behind one enum (static dispatch, one `match` per call), and their
//! construction from the assembled matrices and the springs.

use super::bearings::BearingRuntime;
use super::constant_part::{constant_part, CouplingSpring};
use super::meshes::MeshRuntime;
use super::Integrator;
use crate::config::Drive;
use crate::error::{Error, Result};
use crate::gearbox::Gearbox;
use crate::model::dof::DofKind;
use crate::solve::newmark::{
    BandedStepper, NewmarkError, NewmarkParams, NewmarkStepper, ReducedStepper, SparseVec,
    StepperSnapshot,
};
use faer::Mat;

#[derive(Debug, Clone)]
pub(super) enum Engine {
    Banded(BandedStepper),
    Dense(NewmarkStepper),
    Modal(Box<ReducedStepper>),
}

impl Engine {
    pub(super) fn step(&mut self, d: &[f64], f: &[f64]) -> std::result::Result<(), NewmarkError> {
        match self {
            Engine::Banded(s) => s.step(d, f),
            Engine::Dense(s) => s.step(d, f),
            Engine::Modal(s) => s.step(d, f),
        }
    }
    /// Sets the dashpot along spring `i` beyond what the constant part holds (N s/m).
    pub(super) fn set_spring_damping(&mut self, i: usize, c: f64) {
        match self {
            Engine::Banded(s) => s.set_spring_damping(i, c),
            Engine::Dense(s) => s.set_spring_damping(i, c),
            Engine::Modal(s) => s.set_spring_damping(i, c),
        }
    }
    pub(super) fn undo_step(&mut self) {
        match self {
            Engine::Banded(s) => s.undo_step(),
            Engine::Dense(s) => s.undo_step(),
            Engine::Modal(s) => s.undo_step(),
        }
    }
    pub(super) fn set_state(
        &mut self,
        q0: &[f64],
        v0: &[f64],
        d0: &[f64],
        f0: &[f64],
    ) -> std::result::Result<(), NewmarkError> {
        match self {
            Engine::Banded(s) => s.set_state(0.0, q0, v0, d0, f0),
            Engine::Dense(s) => s.set_state(0.0, q0, v0, d0, f0),
            Engine::Modal(s) => s.set_state(0.0, q0, v0, d0, f0),
        }
    }
    pub(super) fn set_static(
        &mut self,
        d0: &[f64],
        f0: &[f64],
    ) -> std::result::Result<(), NewmarkError> {
        match self {
            Engine::Banded(s) => s.set_static(0.0, d0, f0),
            Engine::Dense(s) => s.set_static(0.0, d0, f0),
            Engine::Modal(s) => s.set_static(0.0, d0, f0),
        }
    }
    pub(super) fn set_dt(&mut self, dt: f64) -> std::result::Result<(), NewmarkError> {
        match self {
            Engine::Banded(s) => s.set_dt(dt),
            Engine::Dense(s) => s.set_dt(dt),
            Engine::Modal(s) => s.set_dt(dt),
        }
    }
    pub(super) fn snapshot(&self) -> StepperSnapshot {
        match self {
            Engine::Banded(s) => s.snapshot(),
            Engine::Dense(s) => s.snapshot(),
            Engine::Modal(s) => s.snapshot(),
        }
    }
    pub(super) fn restore(
        &mut self,
        snap: &StepperSnapshot,
    ) -> std::result::Result<(), NewmarkError> {
        match self {
            Engine::Banded(s) => s.restore(snap),
            Engine::Dense(s) => s.restore(snap),
            Engine::Modal(s) => s.restore(snap),
        }
    }
    pub(super) fn time(&self) -> f64 {
        match self {
            Engine::Banded(s) => s.time(),
            Engine::Dense(s) => s.time(),
            Engine::Modal(s) => s.modal().time(),
        }
    }
    pub(super) fn steps(&self) -> u64 {
        match self {
            Engine::Banded(s) => s.steps(),
            Engine::Dense(s) => s.steps(),
            Engine::Modal(s) => s.modal().steps(),
        }
    }
    pub(super) fn factorisations(&self) -> u64 {
        match self {
            Engine::Banded(s) => s.factorisations(),
            Engine::Dense(s) => s.factorisations(),
            Engine::Modal(s) => s.modal().factorisations(),
        }
    }
    /// Size of the integrator's state (n, or the modal dimension).
    pub(super) fn dim(&self) -> usize {
        match self {
            Engine::Banded(s) => s.n(),
            Engine::Dense(s) => s.n(),
            Engine::Modal(s) => s.reduced_dim(),
        }
    }
    /// Full displacements, velocities, accelerations (model DOFs).
    pub(super) fn q(&self) -> &[f64] {
        match self {
            Engine::Banded(s) => s.q(),
            Engine::Dense(s) => s.q(),
            Engine::Modal(s) => s.q(),
        }
    }
    pub(super) fn v(&self) -> &[f64] {
        match self {
            Engine::Banded(s) => s.v(),
            Engine::Dense(s) => s.v(),
            Engine::Modal(s) => s.v(),
        }
    }
    pub(super) fn a(&self) -> &[f64] {
        match self {
            Engine::Banded(s) => s.a(),
            Engine::Dense(s) => s.a(),
            Engine::Modal(s) => s.a(),
        }
    }
    /// u_i^T q: deflection of spring `i` (m or rad). The spring products are inlined
    /// (`always`): the time step takes about six, and the LTO build left them as calls.
    #[inline(always)]
    pub(super) fn spring_q(&self, i: usize) -> f64 {
        match self {
            Engine::Banded(s) => s.springs().dot(i, s.q()),
            Engine::Dense(s) => s.springs()[i].dot(s.q()),
            Engine::Modal(s) => {
                let m = s.modal();
                m.springs().dot(i, m.q())
            }
        }
    }
    /// u_i^T v: deflection rate of spring `i`.
    #[inline(always)]
    pub(super) fn spring_v(&self, i: usize) -> f64 {
        match self {
            Engine::Banded(s) => s.springs().dot(i, s.v()),
            Engine::Dense(s) => s.springs()[i].dot(s.v()),
            Engine::Modal(s) => {
                let m = s.modal();
                m.springs().dot(i, m.v())
            }
        }
    }
    /// u_i^T of the integrator's displacements and velocities (deflection, rate).
    #[inline(always)]
    pub(super) fn spring_q_v(&self, i: usize) -> (f64, f64) {
        match self {
            Engine::Banded(s) => (s.springs().dot(i, s.q()), s.springs().dot(i, s.v())),
            Engine::Dense(s) => (s.springs()[i].dot(s.q()), s.springs()[i].dot(s.v())),
            Engine::Modal(s) => {
                let m = s.modal();
                (m.springs().dot(i, m.q()), m.springs().dot(i, m.v()))
            }
        }
    }
    /// f += alpha u_i in the integrator's coordinates.
    #[inline(always)]
    pub(super) fn spring_axpy(&self, i: usize, alpha: f64, f: &mut [f64]) {
        match self {
            Engine::Banded(s) => s.springs().axpy(i, alpha, f),
            Engine::Dense(s) => s.springs()[i].axpy(alpha, f),
            Engine::Modal(s) => s.modal().springs().axpy(i, alpha, f),
        }
    }
}

/// Torque drive with mass-proportional damping: C -= alpha M r r^T M / (r^T M r), no
/// mass-proportional damping of the rigid rotation r. Returns the dense low-rank damping
/// term (M r, -alpha / r^T M r) the integrators add, and r^T M r (both empty otherwise).
pub(super) fn project_rigid_rotation(
    gb: &Gearbox,
    drive: Drive,
    sense: &[f64],
    ratio: &[f64],
    c: &mut Mat<f64>,
) -> (Vec<(Vec<f64>, f64)>, Option<f64>) {
    let asm = &gb.assembly;
    let sys = &gb.system;
    let n = asm.n();
    let d = &asm.dofs;
    let mut dense_damping: Vec<(Vec<f64>, f64)> = Vec::new();
    let mut rigid_rmr = None;
    if drive == Drive::Torque && sys.rayleigh_alpha_per_s > 0.0 {
        // C -= alpha M r r^T M / (r^T M r): no mass-proportional damping of the rigid rotation
        let mut r = vec![0.0; n];
        for node in 0..d.nodes() {
            if let Some(i) = d.reduced(node, DofKind::Theta) {
                r[i] = sense[sys.locate(node).shaft] * ratio[sys.locate(node).shaft];
            }
        }
        let mr = crate::solve::linear::mat_vec(&asm.m, &r);
        let rmr: f64 = r.iter().zip(&mr).map(|(a, b)| a * b).sum();
        let alpha = sys.rayleigh_alpha_per_s;
        *c = Mat::from_fn(n, n, |i, j| c[(i, j)] - alpha * mr[i] * mr[j] / rmr);
        dense_damping.push((mr, -alpha / rmr));
        rigid_rmr = Some(rmr);
    }
    (dense_damping, rigid_rmr)
}

/// The dashpots along the springs of the banded path (N s/m): beta k_mean + c_mesh along
/// each mesh, beta k along each coupling spring of the low-rank part (its share of the
/// Rayleigh damping), 0 for the other springs.
pub(super) fn spring_dashpots(
    meshes: &[MeshRuntime],
    couplings: &[CouplingSpring],
    beta: f64,
    springs: usize,
) -> Vec<f64> {
    let mut dash = vec![0.0; springs];
    for (i, m) in meshes.iter().enumerate() {
        dash[i] = beta * m.k_mean + m.damping;
    }
    for c in couplings {
        dash[c.spring] = beta * c.k;
    }
    dash
}

/// The integrator with what its constant part holds per spring: the stiffness `base` (N/m;
/// it is given k_i(t) - base_i) and the dashpot `dash_const` (N s/m).
pub(super) struct Built {
    pub(super) engine: Engine,
    pub(super) base: Vec<f64>,
    pub(super) dash_const: Vec<f64>,
}

/// Builds `integrator` for the assembly of `gb` with the damping `c` (dense path), the
/// `springs` (meshes, bearings v and w, back flanks, couplings of the low-rank part) and the
/// dense damping terms.
#[allow(clippy::too_many_arguments)]
pub(super) fn build_engine(
    integrator: Integrator,
    gb: &Gearbox,
    c: &Mat<f64>,
    springs: &[SparseVec],
    meshes: &[MeshRuntime],
    bearings: &[BearingRuntime],
    bearing_k: &[f64],
    couplings: &[CouplingSpring],
    dense_damping: &[(Vec<f64>, f64)],
    params: NewmarkParams,
) -> Result<Built> {
    let asm = &gb.assembly;
    let sys = &gb.system;
    let n = asm.n();
    let d = &asm.dofs;
    let num = |e: NewmarkError| Error::Numerical(e.to_string());
    let (alpha, beta) = (sys.rayleigh_alpha_per_s, sys.rayleigh_beta_s);
    let mut base = Vec::with_capacity(springs.len());
    let mut dash_const = vec![0.0; springs.len()];
    let engine = match integrator {
        Integrator::Dense => {
            base.extend(meshes.iter().map(|m| m.k_mean));
            base.extend(bearing_k.iter().flat_map(|&k| [k, k]));
            base.resize(springs.len(), 0.0);
            // the couplings are in K (and their Rayleigh share in C) already
            for cs in couplings {
                base[cs.spring] = cs.k;
            }
            for (i, m) in meshes.iter().enumerate() {
                dash_const[i] = m.dash;
            }
            Engine::Dense(
                NewmarkStepper::new(asm.m.as_ref(), c.as_ref(), asm.k.as_ref(), springs, params)
                    .map_err(num)?,
            )
        }
        Integrator::Banded => {
            // constant part (`constant_part`): shafts, the bearings beyond their mean radial
            // stiffness, the couplings inside the band (K_b), and C_b = alpha M + beta K_b +
            // the bearings' beta k_bs and dampers; the meshes' beta k_mean + c_mesh and the
            // low-rank couplings' beta k are dashpots along u; the bearings' radial and the
            // meshes' full stiffness and the couplings outside the band are the low-rank part.
            base.resize(springs.len(), 0.0);
            let part = constant_part(gb, bearings, bearing_k);
            let cb = part.damping(gb);
            let lists: Vec<Vec<(usize, f64)>> =
                springs.iter().map(|u| u.iter().collect()).collect();
            let dash = spring_dashpots(meshes, couplings, beta, springs.len());
            let mut st =
                BandedStepper::new(&asm.m, &cb, &part.kb, &lists, &dash, dense_damping, params)
                    .map_err(num)?;
            // C_b = alpha M + beta K_b + a diagonal: two banded products per step (a damper
            // across v and w takes the three-matrix load)
            if part.rest_is_diagonal() {
                st.use_rayleigh_split(alpha, beta).map_err(num)?;
            }
            Engine::Banded(st)
        }
        Integrator::Modal(modes) => {
            base.extend(meshes.iter().map(|m| m.k_mean));
            base.extend(bearing_k.iter().flat_map(|&k| [k, k]));
            base.resize(springs.len(), 0.0);
            for cs in couplings {
                base[cs.spring] = cs.k;
            }
            // the modal damping holds the meshes' beta k_mean (projected exactly)
            for (i, m) in meshes.iter().enumerate() {
                dash_const[i] = m.dash - m.damping;
            }
            let mut dash = vec![0.0; springs.len()];
            for (i, m) in meshes.iter().enumerate() {
                dash[i] = m.damping;
            }
            let mut observed: Vec<usize> = bearings.iter().flat_map(|b| b.dof).collect();
            for node in 0..d.nodes() {
                if let Some(i) = d.reduced(node, DofKind::Theta) {
                    observed.push(i);
                }
            }
            let end = gb.train.input_end;
            if d.reduced(sys.node_offset(end.shaft) + end.node, DofKind::Theta)
                .is_none()
            {
                // input reaction rows read every DOF
                observed = (0..n).collect();
            }
            Engine::Modal(Box::new(ReducedStepper::new(
                &asm.m,
                &asm.k,
                (alpha, beta),
                springs,
                &dash,
                dense_damping,
                modes,
                &observed,
                params,
            )?))
        }
    };
    Ok(Built {
        engine,
        base,
        dash_const,
    })
}
