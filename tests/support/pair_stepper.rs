//! A gear pair (one mesh with backlash) on the library's banded Newmark stepper, stepped
//! through the library's contact state iteration: the same code path as the gearbox, on a
//! system whose exact response is known (`gearbox::studies::gear_pair`).

#![allow(dead_code)]

use faer::Mat;
use gearbox::dynamics::contact::{
    consistent_step, ContactLaw, ContactModel, ContactState, ContactStepper, MeshEnd, StepReport,
};
use gearbox::solve::newmark::{BandedStepper, NewmarkParams};
use gearbox::studies::gear_pair::{GearPair, Signal};

/// The generalised load vector at time t (N or N m per DOF), written into the slice.
pub type Load = Box<dyn Fn(f64, &mut [f64])>;

/// One mesh between DOFs: the drive spring and the back spring along the same direction u
/// (the line of action of a single-DOF pair), dashpot c_m switched with the contact.
pub struct PairStepper {
    pub s: BandedStepper,
    /// mesh direction u (delta = u^T q, m)
    pub u: Vec<f64>,
    pub k: f64,
    pub kb: f64,
    pub backlash: f64,
    pub cm: f64,
    pub te: Signal,
    pub load: Load,
    pub law: [ContactLaw; 1],
    pub state: [ContactState; 1],
    f: Vec<f64>,
    d: [f64; 2],
    /// solves over all steps, steps taken, steps whose states cycled
    pub solves: u64,
    pub unresolved: u64,
}

impl PairStepper {
    /// Builds the stepper: mass matrix `m`, damping acting at all times `c` (n x n), no
    /// constant stiffness, mesh along `u`, starting at `q0`, `v0` at t = 0 in `state0`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        m: Mat<f64>,
        c: Mat<f64>,
        u: Vec<f64>,
        pair: &GearPair,
        load: Load,
        dt: f64,
        q0: &[f64],
        v0: &[f64],
        state0: ContactState,
    ) -> Self {
        let n = u.len();
        let spring: Vec<(usize, f64)> = u.iter().copied().enumerate().collect();
        let k0 = Mat::<f64>::zeros(n, n);
        let s = BandedStepper::new(
            &m,
            &c,
            &k0,
            &[spring.clone(), spring],
            &[0.0, 0.0],
            &[],
            NewmarkParams::average_acceleration(dt).unwrap(),
        )
        .unwrap();
        let model = if pair.backlash_m.is_finite() {
            ContactModel::Backlash
        } else {
            ContactModel::SingleFlank
        };
        let b = if pair.backlash_m.is_finite() {
            pair.backlash_m
        } else {
            0.0
        };
        let mut this = PairStepper {
            s,
            u,
            k: pair.stiffness_n_per_m,
            kb: pair.back_stiffness_n_per_m,
            backlash: b,
            cm: pair.mesh_damping_n_s_per_m,
            te: pair.transmission_error.clone(),
            load,
            law: [ContactLaw::new(model, b, "backlash").unwrap()],
            state: [state0],
            f: vec![0.0; n],
            d: [0.0; 2],
            solves: 0,
            unresolved: 0,
        };
        this.fill(0.0, state0);
        let (d, f) = (this.d, this.f.clone());
        this.s.set_state(0.0, q0, v0, &d, &f).unwrap();
        this
    }

    /// Spring stiffnesses, dashpots and load at time t in contact state st.
    fn fill(&mut self, t: f64, st: ContactState) {
        (self.load)(t, &mut self.f);
        let e = self.te.value(t);
        let (kd, kb, add) = match st {
            ContactState::Drive => (self.k, 0.0, self.k * e),
            ContactState::Back => (0.0, self.kb, self.kb * (e - self.backlash)),
            ContactState::Free => (0.0, 0.0, 0.0),
        };
        self.d = [kd, kb];
        for (f, u) in self.f.iter_mut().zip(&self.u) {
            *f += add * u;
        }
        let on = |s| if st == s { self.cm } else { 0.0 };
        let (cd, cb) = (on(ContactState::Drive), on(ContactState::Back));
        self.s.set_spring_damping(0, cd);
        self.s.set_spring_damping(1, cb);
    }

    /// Mesh deflection delta = u^T q (m) and its rate (m/s).
    pub fn x_v(&self) -> (f64, f64) {
        let q = self.s.q();
        let v = self.s.v();
        let dot = |a: &[f64]| a.iter().zip(&self.u).map(|(x, u)| x * u).sum::<f64>();
        (dot(q), dot(v))
    }

    /// One state-consistent step; returns (state before, report).
    pub fn step(&mut self) -> (ContactState, StepReport) {
        let from = self.state[0];
        let law = self.law;
        let mut st = self.state;
        let r = consistent_step(self, &law, &mut st).unwrap();
        self.state = st;
        self.solves += r.solves as u64;
        if !r.consistent {
            self.unresolved += 1;
        }
        (from, r)
    }

    pub fn time(&self) -> f64 {
        self.s.time()
    }

    /// Restarts the integrator at its current state in contact state `st` (acceleration
    /// from the equilibrium in that state).
    pub fn restart_in(&mut self, st: ContactState) {
        let t = self.s.time();
        self.fill(t, st);
        let (q, v) = (self.s.q().to_vec(), self.s.v().to_vec());
        let (d, f) = (self.d, self.f.clone());
        self.s.set_state(t, &q, &v, &d, &f).unwrap();
        self.state = [st];
    }
}

impl ContactStepper for PairStepper {
    fn take_step(&mut self, states: &[ContactState]) -> gearbox::error::Result<()> {
        let t = self.s.time() + self.s.params().dt;
        self.fill(t, states[0]);
        let d = self.d;
        let f = std::mem::take(&mut self.f);
        let r = self
            .s
            .step(&d, &f)
            .map_err(|e| gearbox::error::Error::Numerical(e.to_string()));
        self.f = f;
        r
    }

    fn undo_step(&mut self) {
        self.s.undo_step();
    }

    fn mesh_end(&mut self, _i: usize) -> MeshEnd {
        let t = self.s.time();
        let (x, v) = self.x_v();
        let g = x - self.te.value(t);
        MeshEnd {
            gap_m: g,
            back_gap_m: g,
            drive_force_n: self.k * g + self.cm * v,
            back_force_n: self.kb * (g + self.backlash) + self.cm * v,
        }
    }
}

/// Cubic Hermite interpolation over a step of length h from (x0, v0) to (x1, v1) at the
/// fraction th: value and rate.
///
/// Deliberately a copy, not a use, of the library's interpolation (the contact event
/// location of the time step): the closed-form contact tests locate the switches with this
/// one and `bisect` below as the independent reference the library is checked against. Were
/// it the library's own function, an error in it would be on both sides of the comparison
/// and cancel out. Keep the two separate (a duplicate finder lists them as a pair).
pub fn hermite(x0: f64, v0: f64, x1: f64, v1: f64, h: f64, th: f64) -> (f64, f64) {
    let (t2, t3) = (th * th, th * th * th);
    let x = (2.0 * t3 - 3.0 * t2 + 1.0) * x0
        + (t3 - 2.0 * t2 + th) * h * v0
        + (-2.0 * t3 + 3.0 * t2) * x1
        + (t3 - t2) * h * v1;
    let dx = ((6.0 * t2 - 6.0 * th) * x0
        + (3.0 * t2 - 4.0 * th + 1.0) * h * v0
        + (-6.0 * t2 + 6.0 * th) * x1
        + (3.0 * t2 - 2.0 * th) * h * v1)
        / h;
    (x, dx)
}

/// Root in [0, 1] of a function with f(0) f(1) <= 0 by bisection (60 halvings); None when
/// there is no sign change.
pub fn bisect(f: impl Fn(f64) -> f64) -> Option<f64> {
    let (mut a, mut b) = (0.0, 1.0);
    let (fa, fb) = (f(a), f(b));
    if fa == 0.0 {
        return Some(0.0);
    }
    if fa * fb > 0.0 {
        return None;
    }
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    Some(0.5 * (a + b))
}
