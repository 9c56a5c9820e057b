//! The damping of the banded path: the Rayleigh split of C_b (two banded products per step
//! instead of three), the banded load of a step, the dashpots along the springs and new
//! Rayleigh coefficients between steps.

use super::BandedStepper;
use crate::solve::newmark::band::{inner, SymBand};
use crate::solve::newmark::system::check_len;
use crate::solve::newmark::NewmarkError;

impl BandedStepper {
    /// Declares `C_b = alpha M + beta K_b + D` with D diagonal (Rayleigh damping plus
    /// diagonal dashpots, alpha in 1/s, beta in s): the banded load is then formed with two
    /// banded matrices instead of three, `M (wm + alpha wc) + K_b (beta wc - q) + D wc`
    /// (equal to the three-matrix form up to round-off). Checks that the off-diagonal part of
    /// C_b is that combination to 1e-12 of its largest entry; errors naming the rule
    /// otherwise (and nothing changes).
    pub fn use_rayleigh_split(&mut self, alpha: f64, beta: f64) -> Result<(), NewmarkError> {
        check_rayleigh(alpha, beta)?;
        let (m, k, c) = (&self.m, &self.k, &self.c);
        let scale = c
            .diag()
            .iter()
            .chain((0..c.offsets().len()).flat_map(|kk| c.sub(kk).iter()))
            .fold(0.0_f64, |a, x| a.max(x.abs()));
        let mut worst = 0.0_f64;
        for kk in 0..c.offsets().len() {
            for ((cx, mx), kx) in c.sub(kk).iter().zip(m.sub(kk)).zip(k.sub(kk)) {
                worst = worst.max((cx - (alpha * mx + beta * kx)).abs());
            }
        }
        if worst > 1e-12 * scale {
            return Err(NewmarkError::InvalidParameter {
                name: "C_b - alpha M - beta K_b off the diagonal",
                value: worst,
                rule: "<= 1e-12 max|C_b| (C_b must be Rayleigh plus a diagonal)",
            });
        }
        let rest = c
            .diag()
            .iter()
            .zip(m.diag())
            .zip(k.diag())
            .map(|((cd, md), kd)| cd - (alpha * md + beta * kd))
            .collect();
        self.rayleigh = Some((alpha, beta, rest));
        Ok(())
    }

    /// [`Self::load_banded`] with the Rayleigh split: `g_m = wm + alpha wc`,
    /// `g_k = beta wc - q`, `y = f + M g_m + K_b g_k + D wc`.
    #[inline(always)]
    pub(super) fn load_banded_split(&mut self, y: &mut [f64], f: &[f64]) {
        let n = self.n;
        let k = self.coef;
        let Some((alpha, beta, rest)) = &self.rayleigh else {
            return;
        };
        let (alpha, beta) = (*alpha, *beta);
        let q = inner(&self.q);
        let (y, f, q, dd) = (&mut y[..n], &f[..n], &q[..n], &rest[..n]);
        let (wm, wc) = (&mut self.w_m[..n], &mut self.w_c[..n]);
        let (gm, gk) = (&mut self.g_m[..n], &mut self.g_k[..n]);
        let (v, a) = (&self.v[..n], &self.a[..n]);
        let (kb, mb) = (&self.k, &self.m);
        let (kd, md) = (&kb.diag()[..n], &mb.diag()[..n]);
        for i in 0..n {
            let (wmi, wci) = (k.a2 * v[i] + k.a3 * a[i], k.a4 * v[i] + k.a5 * a[i]);
            let (gmi, gki) = (wmi + alpha * wci, beta * wci - q[i]);
            wm[i] = wmi;
            wc[i] = wci;
            gm[i] = gmi;
            gk[i] = gki;
            y[i] = f[i] + (md[i] * gmi + kd[i] * gki + dd[i] * wci);
        }
        let (gm, gk) = (&*gm, &*gk);
        for (kk, (&off, &(lo, hi))) in kb.offsets().iter().zip(&self.sub_rows).enumerate() {
            // rows lo..hi of the sub-diagonal hold its structural nonzeros (see sub_rows)
            let (ks, ms) = (&kb.sub(kk)[lo..hi], &mb.sub(kk)[lo..hi]);
            let len = hi - lo;
            let (yl, gml, gkl) = (&mut y[off + lo..off + hi], &gm[lo..hi], &gk[lo..hi]);
            for j in 0..len {
                yl[j] += ms[j] * gml[j] + ks[j] * gkl[j];
            }
            let (yu, gmu, gku) = (
                &mut y[lo..hi],
                &gm[off + lo..off + hi],
                &gk[off + lo..off + hi],
            );
            for j in 0..len {
                yu[j] += ms[j] * gmu[j] + ks[j] * gku[j];
            }
        }
    }

    /// The predictor terms and the banded part of the incremental load in one diagonal pass
    /// plus one pass per stored sub-diagonal:
    /// `wm = a2 v + a3 a`, `wc = a4 v + a5 a`, `y = f - K_b q + M wm + C_b wc`.
    #[inline(always)]
    pub(super) fn load_banded(&mut self, y: &mut [f64], f: &[f64]) {
        let n = self.n;
        let k = self.coef;
        let q = inner(&self.q);
        let (y, f, q) = (&mut y[..n], &f[..n], &q[..n]);
        let (wm, wc) = (&mut self.w_m[..n], &mut self.w_c[..n]);
        let (v, a) = (&self.v[..n], &self.a[..n]);
        let (kb, mb, cb) = (&self.k, &self.m, &self.c);
        let (kd, md, cd) = (&kb.diag()[..n], &mb.diag()[..n], &cb.diag()[..n]);
        for i in 0..n {
            let (wmi, wci) = (k.a2 * v[i] + k.a3 * a[i], k.a4 * v[i] + k.a5 * a[i]);
            wm[i] = wmi;
            wc[i] = wci;
            y[i] = f[i] + (md[i] * wmi + cd[i] * wci - kd[i] * q[i]);
        }
        let (wm, wc) = (&*wm, &*wc);
        for (kk, (&off, &(lo, hi))) in kb.offsets().iter().zip(&self.sub_rows).enumerate() {
            let (ks, ms, cs) = (
                &kb.sub(kk)[lo..hi],
                &mb.sub(kk)[lo..hi],
                &cb.sub(kk)[lo..hi],
            );
            let len = hi - lo;
            // lower triangle: y[j + off] += A[j + off, j] x[j]
            let (yl, ql, wml, wcl) = (
                &mut y[off + lo..off + hi],
                &q[lo..hi],
                &wm[lo..hi],
                &wc[lo..hi],
            );
            for j in 0..len {
                yl[j] += ms[j] * wml[j] + cs[j] * wcl[j] - ks[j] * ql[j];
            }
            // upper triangle: y[j] += A[j, j + off] x[j + off]
            let (yu, qu, wmu, wcu) = (
                &mut y[lo..hi],
                &q[off + lo..off + hi],
                &wm[off + lo..off + hi],
                &wc[off + lo..off + hi],
            );
            for j in 0..len {
                yu[j] += ms[j] * wmu[j] + cs[j] * wcu[j] - ks[j] * qu[j];
            }
        }
    }

    /// rhs -= C v (banded, spring dashpots and dense terms), for set_state.
    pub(super) fn sub_damping_force(&self, rhs: &mut [f64], v: &[f64]) {
        self.c.mul_add(rhs, v, -1.0);
        for i in 0..self.springs.len() {
            let ci = self.spring_damping[i];
            if ci != 0.0 {
                let x = self.springs.dot(i, v);
                self.springs.axpy(i, -ci * x, rhs);
            }
        }
        let n = self.n;
        for (wj, gj) in self.w.chunks_exact(n.max(1)).zip(&self.g) {
            let t: f64 = wj.iter().zip(v).map(|(a, b)| a * b).sum();
            for (r, x) in rhs.iter_mut().zip(wj) {
                *r -= gj * t * x;
            }
        }
    }

    /// Sets the dashpot along spring `i` (N s/m) from the next step on: a contact that opens
    /// or closes switches its mesh dashpot with its stiffness. No refactorisation (the
    /// dashpots are part of the low-rank correction). Ignores an index out of range.
    pub fn set_spring_damping(&mut self, i: usize, c: f64) {
        if let Some(x) = self.spring_damping.get_mut(i) {
            *x = c;
            self.damped |= c != 0.0;
        }
    }

    /// Replaces the damping by `C_b = alpha M + beta K_b + diag(extra) + pairs` (alpha 1/s,
    /// beta s, `extra` N s/m or N m s per DOF, `pairs` (i, j, c) entries off the diagonal,
    /// added at (i, j) and (j, i), on diagonals C_b stores) and the dense damping coefficients
    /// by `g` (one per term; 0 switches a term off), then refactorises the effective matrix
    /// once (counted). The Rayleigh split stays in use if it was and `pairs` is empty. On
    /// error nothing changes. Allocates (a set-up operation between steps, never inside one).
    pub fn set_rayleigh(
        &mut self,
        alpha: f64,
        beta: f64,
        extra: &[f64],
        pairs: &[(usize, usize, f64)],
        g: &[f64],
    ) -> Result<(), NewmarkError> {
        check_rayleigh(alpha, beta)?;
        check_len("diagonal damping", extra, self.n)?;
        check_len("dense damping coefficients", g, self.g.len())?;
        let mut c = SymBand::combine(&[(alpha, &self.m), (beta, &self.k)]);
        c.add_diag(extra);
        for &(i, j, x) in pairs {
            if i.max(j) >= self.n || i == j || !c.add_sym(i, j, x) {
                return Err(NewmarkError::InvalidParameter {
                    name: "damping entry off the diagonal",
                    value: x,
                    rule: "on a stored off-diagonal of C_b (i != j)",
                });
            }
        }
        let old_c = std::mem::replace(&mut self.c, c);
        let old_g = std::mem::replace(&mut self.g, g.to_vec());
        if let Err(e) = self.factorise() {
            self.c = old_c;
            self.g = old_g;
            return Err(e);
        }
        self.sub_rows = SymBand::structural_rows(&[&self.m, &self.c, &self.k]);
        if self.rayleigh.is_some() {
            self.rayleigh = pairs.is_empty().then(|| (alpha, beta, extra.to_vec()));
        }
        self.damped |= alpha != 0.0 || beta != 0.0 || extra.iter().any(|&x| x != 0.0);
        Ok(())
    }

    /// Dashpot along spring `i` (N s/m).
    pub fn spring_damping(&self, i: usize) -> f64 {
        self.spring_damping[i]
    }
}

/// Rayleigh alpha (1/s) and beta (s) must be finite.
fn check_rayleigh(alpha: f64, beta: f64) -> Result<(), NewmarkError> {
    for (name, value) in [("rayleigh alpha", alpha), ("rayleigh beta", beta)] {
        if !value.is_finite() {
            return Err(NewmarkError::InvalidParameter {
                name,
                value,
                rule: "finite",
            });
        }
    }
    Ok(())
}
