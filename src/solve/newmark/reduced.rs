//! Modal reduction for time stepping: modal truncation with static correction.
//!
//! The basis is the first `modes` eigenvectors of (K0, M) plus the static shapes
//! (K0 + s M)^{-1} u_i of every spring (s a small shift so that a free rotation is allowed),
//! re-orthonormalised by the small eigenproblem of the projected pair, so that in reduced
//! coordinates M_r = I and K0_r = diag(omega^2). Rayleigh damping alpha M + beta K0 stays
//! diagonal; mesh dashpots and dense damping terms are projected as low-rank terms. The
//! static correction makes the reduced static deflection under spring forces exact, so the
//! mesh forces converge quickly with the number of modes (Craig & Bampton 1968; Besselink
//! et al., "A comparison of model reduction techniques", J. Sound Vib. 332 (2013)).

use faer::Mat;

use super::{BandedStepper, NewmarkError, NewmarkParams, SparseVec, StepperSnapshot};
use crate::solve::modal::generalized_eigen;

/// A [`BandedStepper`] on modal coordinates q = Phi x, with the displacements expanded to
/// the full DOFs after each step and the velocities and accelerations expanded at the
/// observed DOFs only.
#[derive(Debug, Clone)]
pub struct ReducedStepper {
    inner: BandedStepper,
    n_full: usize,
    /// Phi, n x m, row-major (row i = DOF i)
    phi: Vec<f64>,
    observed: Vec<usize>,
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    omega: Vec<f64>,
}

impl ReducedStepper {
    /// Reduces `M q'' + (alpha M + beta K0 + sum c_i u_i u_i^T + sum g_j w_j w_j^T) q'
    /// + (K0 + sum d_i(t) u_i u_i^T) q = F` to the first `modes` modes plus one static shape
    /// per spring. `observed` lists the DOFs whose velocity and acceleration are expanded.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        m: &Mat<f64>,
        k0: &Mat<f64>,
        rayleigh: (f64, f64),
        springs: &[SparseVec],
        spring_damping: &[f64],
        dense_damping: &[(Vec<f64>, f64)],
        modes: usize,
        observed: &[usize],
        params: NewmarkParams,
    ) -> Result<Self, crate::error::Error> {
        let n = m.nrows();
        let num = |e: NewmarkError| crate::error::Error::Numerical(e.to_string());
        let eig = generalized_eigen(k0, m)?;
        let keep = modes.min(n);
        // Ritz basis: modes, then static shapes (K0 + s M)^{-1} u_i
        let shift = (2.0 * std::f64::consts::PI).powi(2);
        let ks = Mat::from_fn(n, n, |i, j| k0[(i, j)] + shift * m[(i, j)]);
        let llt = ks
            .llt(faer::Side::Lower)
            .map_err(|e| crate::error::Error::Numerical(format!("K0 + s M: {e:?}")))?;
        let mut cols: Vec<Vec<f64>> = (0..keep)
            .map(|j| (0..n).map(|i| eig.vectors[(i, j)]).collect())
            .collect();
        for u in springs {
            let mut rhs = Mat::<f64>::zeros(n, 1);
            for (i, x) in u.iter() {
                rhs[(i, 0)] = x;
            }
            let x = faer::linalg::solvers::Solve::solve(&llt, &rhs);
            // M-orthogonalise against the basis so far (twice, classical Gram-Schmidt)
            let mut x: Vec<f64> = (0..n).map(|i| x[(i, 0)]).collect();
            let mx0 = crate::solve::linear::mat_vec(m, &x);
            let norm0: f64 = x.iter().zip(&mx0).map(|(a, b)| a * b).sum::<f64>().sqrt();
            for _ in 0..2 {
                for c in &cols {
                    let mc = crate::solve::linear::mat_vec(m, c);
                    let mcc: f64 = c.iter().zip(&mc).map(|(a, b)| a * b).sum();
                    let p: f64 = x.iter().zip(&mc).map(|(a, b)| a * b).sum::<f64>() / mcc;
                    for (xi, ci) in x.iter_mut().zip(c) {
                        *xi -= p * ci;
                    }
                }
            }
            let mx = crate::solve::linear::mat_vec(m, &x);
            let norm: f64 = x.iter().zip(&mx).map(|(a, b)| a * b).sum::<f64>().sqrt();
            // keep the shape unless it lies in the span already (to round-off)
            if norm > 1e-8 * norm0 {
                cols.push(x.iter().map(|v| v / norm).collect());
            }
        }
        let mr = cols.len();
        let v = Mat::from_fn(n, mr, |i, j| cols[j][i]);
        let kr = v.transpose() * k0 * &v;
        let mrr = v.transpose() * m * &v;
        let sym = |a: Mat<f64>| Mat::from_fn(mr, mr, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
        let small = generalized_eigen(&sym(kr), &sym(mrr))?;
        let phi_m = &v * &small.vectors;
        let lam: Vec<f64> = small.lambda.iter().map(|&l| l.max(0.0)).collect();
        let (alpha, beta) = rayleigh;
        let diag =
            |f: &dyn Fn(usize) -> f64| Mat::from_fn(mr, mr, |i, j| if i == j { f(i) } else { 0.0 });
        let mr_m = diag(&|_| 1.0);
        let kr_m = diag(&|i| lam[i]);
        let cr_m = diag(&|i| alpha + beta * lam[i]);
        let springs_r: Vec<Vec<(usize, f64)>> = springs
            .iter()
            .map(|u| {
                (0..mr)
                    .map(|j| (j, u.iter().map(|(i, x)| x * phi_m[(i, j)]).sum()))
                    .collect()
            })
            .collect();
        let dense_r: Vec<(Vec<f64>, f64)> = dense_damping
            .iter()
            .map(|(w, g)| {
                let wr = (0..mr)
                    .map(|j| (0..n).map(|i| w[i] * phi_m[(i, j)]).sum())
                    .collect();
                (wr, *g)
            })
            .collect();
        let inner = BandedStepper::new(
            &mr_m,
            &cr_m,
            &kr_m,
            &springs_r,
            spring_damping,
            &dense_r,
            params,
        )
        .map_err(num)?;
        let mut phi = vec![0.0; n * mr];
        for i in 0..n {
            for j in 0..mr {
                phi[i * mr + j] = phi_m[(i, j)];
            }
        }
        let mut observed = observed.to_vec();
        observed.sort_unstable();
        observed.dedup();
        Ok(ReducedStepper {
            inner,
            n_full: n,
            phi,
            observed,
            q: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            omega: lam.iter().map(|l| l.sqrt()).collect(),
        })
    }

    /// Number of reduced coordinates.
    pub fn reduced_dim(&self) -> usize {
        self.inner.n()
    }

    /// Circular frequencies of the reduced basis (rad/s), ascending.
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }

    /// The stepper on modal coordinates.
    pub fn modal(&self) -> &BandedStepper {
        &self.inner
    }

    /// Projection Phi^T f of a full load vector into `out` (length m). Allocation-free.
    pub fn project(&self, f: &[f64], out: &mut [f64]) {
        let mr = self.inner.n();
        out.fill(0.0);
        for (row, &fi) in self.phi.chunks_exact(mr).zip(f) {
            if fi != 0.0 {
                for (o, p) in out.iter_mut().zip(row) {
                    *o += fi * p;
                }
            }
        }
    }

    /// Modal coordinates x of full displacements q: x = Phi^T M q (allocates).
    pub fn coordinates(&self, m: &Mat<f64>, q: &[f64]) -> Vec<f64> {
        let mq = crate::solve::linear::mat_vec(m, q);
        let mut x = vec![0.0; self.inner.n()];
        self.project(&mq, &mut x);
        x
    }

    fn expand(&mut self) {
        let mr = self.inner.n();
        let (x, xv, xa) = (self.inner.q(), self.inner.v(), self.inner.a());
        for (qi, row) in self.q.iter_mut().zip(self.phi.chunks_exact(mr)) {
            *qi = row.iter().zip(x).map(|(p, x)| p * x).sum();
        }
        for &i in &self.observed {
            let row = &self.phi[i * mr..(i + 1) * mr];
            self.v[i] = row.iter().zip(xv).map(|(p, x)| p * x).sum();
            self.a[i] = row.iter().zip(xa).map(|(p, x)| p * x).sum();
        }
    }

    /// One step (d = spring deviations, f = projected load of length m).
    pub fn step(&mut self, d: &[f64], f: &[f64]) -> Result<(), NewmarkError> {
        self.inner.step(d, f)?;
        self.expand();
        Ok(())
    }

    /// Sets the dashpot along spring `i` of the modal system (N s/m).
    pub fn set_spring_damping(&mut self, i: usize, c: f64) {
        self.inner.set_spring_damping(i, c);
    }

    /// New Rayleigh coefficients (alpha 1/s, beta s): the modal damping alpha + beta
    /// omega^2 per mode, dense damping coefficients `g`; refactorises once.
    pub fn set_rayleigh(&mut self, alpha: f64, beta: f64, g: &[f64]) -> Result<(), NewmarkError> {
        let extra = vec![0.0; self.inner.n()];
        self.inner.set_rayleigh(alpha, beta, &extra, &[], g)
    }

    /// Undoes the step just taken (see [`BandedStepper::undo_step`]).
    pub fn undo_step(&mut self) {
        self.inner.undo_step();
        self.expand();
    }

    /// Initial state in modal coordinates.
    pub fn set_state(
        &mut self,
        t0: f64,
        x0: &[f64],
        xv0: &[f64],
        d0: &[f64],
        f0: &[f64],
    ) -> Result<(), NewmarkError> {
        self.inner.set_state(t0, x0, xv0, d0, f0)?;
        self.expand();
        Ok(())
    }

    /// Static start in modal coordinates.
    pub fn set_static(&mut self, t0: f64, d0: &[f64], f0: &[f64]) -> Result<(), NewmarkError> {
        self.inner.set_static(t0, d0, f0)?;
        self.expand();
        Ok(())
    }

    /// Changes dt (refactorises the modal system).
    pub fn set_dt(&mut self, dt: f64) -> Result<(), NewmarkError> {
        self.inner.set_dt(dt)
    }

    /// Snapshot of the modal state.
    pub fn snapshot(&self) -> StepperSnapshot {
        self.inner.snapshot()
    }

    /// Restores a modal snapshot.
    pub fn restore(&mut self, s: &StepperSnapshot) -> Result<(), NewmarkError> {
        self.inner.restore(s)?;
        self.expand();
        Ok(())
    }

    /// Full displacements (expanded every step).
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// Velocities at the observed DOFs (others 0).
    pub fn v(&self) -> &[f64] {
        &self.v
    }

    /// Accelerations at the observed DOFs (others 0).
    pub fn a(&self) -> &[f64] {
        &self.a
    }

    /// Full DOF count.
    pub fn n_full(&self) -> usize {
        self.n_full
    }
}
