//! The solves inside a banded step: A_c^{-1} (the banded Cholesky with the dense damping
//! removed by a precomputed Woodbury correction), the Woodbury correction of the springs and
//! its r x r system (envelope Cholesky, or LU with pivoting when an e_i is negative).

use super::BandedStepper;
use crate::solve::newmark::band::{inner_mut, BandCholesky};
use crate::solve::newmark::spring_set::dot;
use crate::solve::newmark::stepper::lu_solve_in_place;

impl BandedStepper {
    /// Woodbury correction of y = A_c^{-1} R for the springs with e_i = d_i + a1 c_i, in the
    /// elimination order `perm` (S, Z and the work vectors are stored permuted).
    #[inline(always)]
    pub(super) fn woodbury(&mut self, d: &[f64], y: &mut [f64]) -> Result<(), (usize, f64)> {
        let r = self.springs.len();
        if r == 0 {
            return Ok(());
        }
        let a1 = self.coef.a1;
        let mut zeros = 0;
        let mut nonneg = true;
        let yi = inner_mut(y);
        let u = self.springs_perm.vectors();
        // one pass for e_i, the flags and what the usual case (every e_i >= 0) needs:
        // e_i <- sqrt(e_i) and E^1/2 U^T y; a spring with e_i = 0 (a flank out of contact)
        // has x_i = 0 and no coupling. A negative e_i recomputes below.
        for (((se, cv), &j), u) in self
            .e
            .iter_mut()
            .zip(self.cv.iter_mut())
            .zip(&self.perm)
            .zip(u)
        {
            let e = d[j] + a1 * self.spring_damping[j];
            let zero = e == 0.0;
            zeros += usize::from(zero);
            nonneg &= e >= 0.0;
            *se = e.sqrt();
            *cv = if zero { 0.0 } else { *se * dot(u, yi) };
        }
        // some e_i nonzero, every e_i nonzero
        let (any, all) = (zeros < r, zeros == 0);
        if !any {
            return Ok(());
        }
        if nonneg {
            // (I + E^1/2 S E^1/2) x = E^1/2 U^T y, c = E^1/2 x (the scaling in the Z pass)
            let (s, e, h, cv, first) = (&self.s, &self.e, &mut self.h, &mut self.cv, &self.first);
            match &mut self.bordered {
                // the bordered solve needs the pair rows' e_i nonzero (bearings always are)
                Some(b) if all || e[..b.lead_rows()].iter().all(|&x| x != 0.0) => b.solve(e, cv)?,
                _ if all => scaled_envelope_solve::<false>(s, e, h, cv, first, r)?,
                _ => scaled_envelope_solve::<true>(s, e, h, cv, first, r)?,
            }
        } else {
            for (e, &j) in self.e.iter_mut().zip(&self.perm) {
                *e = d[j] + a1 * self.spring_damping[j];
            }
            let mut scale = 1.0_f64;
            for (i, ((grow, srow), &ei)) in self
                .h
                .chunks_exact_mut(r)
                .zip(self.s.chunks_exact(r))
                .zip(&self.e)
                .enumerate()
            {
                self.cv[i] = ei * self.springs.dot(self.perm[i], yi);
                for (g, s) in grow.iter_mut().zip(srow) {
                    *g = ei * s;
                    scale = scale.max(g.abs());
                }
                grow[i] += 1.0;
            }
            lu_solve_in_place(&mut self.h, &mut self.cv, r, scale)?;
        }
        // dq = y - Z c, column by column in order
        let (cv, e) = (&self.cv, &self.e);
        let c = |k: usize| if nonneg { cv[k] * e[k] } else { cv[k] };
        for pass in &self.z_passes {
            let c1 = if pass.two { c(pass.k + 1) } else { 0.0 };
            pass.apply(yi, c(pass.k), c1);
        }
        Ok(())
    }
}

/// y <- A_c^{-1} y with A_c = A_b + a1 W G W^T: banded solve, then the dense Woodbury term.
#[inline(always)]
pub(super) fn solve_c(
    l_a: &BandCholesky,
    w: &[f64],
    zw: &[f64],
    pw: &[f64],
    tp: &mut [f64],
    y: &mut [f64],
) {
    l_a.solve_padded(y);
    let p = tp.len();
    if p == 0 {
        return;
    }
    let n = l_a.n();
    let yi = inner_mut(y);
    for (t, wj) in tp.iter_mut().zip(w.chunks_exact(n)) {
        *t = wj.iter().zip(yi.iter()).map(|(a, b)| a * b).sum();
    }
    for (zj, prow) in zw.chunks_exact(n).zip(pw.chunks_exact(p)) {
        let s: f64 = prow.iter().zip(tp.iter()).map(|(a, b)| a * b).sum();
        for (y, z) in yi.iter_mut().zip(zj) {
            *y -= s * z;
        }
    }
}

/// Solves H x = b in place for `H = I + E S E` (S row-major r x r symmetric, E = diag(e))
/// by an envelope (skyline) Cholesky: row i of S is structurally zero left of `first[i]`
/// (the factor keeps that envelope) and only its lower envelope is read. H is formed row by
/// row inside the factorisation and the forward substitution runs in the same pass; `h`
/// receives L with its diagonal replaced by 1/L_ii, b becomes x. A pivot <= r eps is zero to
/// working precision (H = I + PSD has pivots >= 1 in exact arithmetic) and returns
/// `Err((row, pivot))`. With `SKIP`, the row of a spring with e_i = 0 (a flank out of
/// contact) is the unit row of L, set without elimination (the same numbers as the full
/// elimination; the rows after it read zeros in its column): the back flanks, eliminated
/// last, cost nothing while out of contact. Plain index loops over a handful of entries per
/// row: no iterator set-up per entry. No allocation.
#[inline(always)]
pub(super) fn scaled_envelope_solve<const SKIP: bool>(
    s: &[f64],
    e: &[f64],
    h: &mut [f64],
    b: &mut [f64],
    first: &[usize],
    r: usize,
) -> Result<(), (usize, f64)> {
    let tol = r as f64 * f64::EPSILON;
    let (s, h, e, b, first) = (
        &s[..r * r],
        &mut h[..r * r],
        &e[..r],
        &mut b[..r],
        &first[..r],
    );
    for i in 0..r {
        let fi = first[i].min(i);
        let ei = e[i];
        let (done, rest) = h.split_at_mut(i * r);
        let row_i = &mut rest[..r];
        if SKIP && ei == 0.0 {
            // row and column i of E S E are zero: L_i = e_i^T, x_i = b_i (= 0 here)
            row_i[fi..i].fill(0.0);
            row_i[i] = 1.0;
            continue;
        }
        let s_i = &s[i * r..i * r + r];
        let mut sq = 0.0;
        let mut bs = 0.0;
        for j in fi..i {
            let lj = &done[j * r..j * r + r];
            let k0 = fi.max(first[j]).min(j);
            let mut dot = 0.0;
            for k in k0..j {
                dot += row_i[k] * lj[k];
            }
            let l = (ei * s_i[j] * e[j] - dot) * lj[j];
            row_i[j] = l;
            sq += l * l;
            bs += l * b[j];
        }
        let p = (ei * s_i[i] * ei + 1.0) - sq;
        if !(p > tol) {
            return Err((i, p));
        }
        let inv = 1.0 / p.sqrt();
        row_i[i] = inv;
        // L z = b, row i
        b[i] = (b[i] - bs) * inv;
    }
    // L^T x = z (column i of L^T = row i of L)
    for i in (0..r).rev() {
        let li = &h[i * r..i * r + r];
        let xi = b[i] * li[i];
        b[i] = xi;
        if SKIP && xi == 0.0 {
            continue;
        }
        let fi = first[i].min(i);
        for k in fi..i {
            b[k] -= li[k] * xi;
        }
    }
    Ok(())
}

/// One pass of `y -= Z c`: column k of Z, or columns k and k + 1 when they have the same
/// nonzero rows (a shaft's two bearings in one direction), over those rows `lo..lo + len`.
/// The columns' rows are copied out (column k, then column k + 1) so that the pass reads
/// them without index arithmetic. Two columns in one pass: each row still subtracts column
/// k before column k + 1, so the result is the same, with y read and written once.
#[derive(Debug, Clone)]
pub(super) struct ZPass {
    k: usize,
    two: bool,
    lo: usize,
    z: Vec<f64>,
}

impl ZPass {
    /// The pass of columns `cols` (one or two, each of length n) from column k, rows lo..hi.
    pub(super) fn new(k: usize, lo: usize, hi: usize, cols: &[&[f64]]) -> Self {
        ZPass {
            k,
            two: cols.len() == 2,
            lo,
            z: cols
                .iter()
                .flat_map(|c| c[lo..hi].iter().copied())
                .collect(),
        }
    }

    /// y -= c0 z_k (+ c1 z_k+1); a column with c = 0 (a flank out of contact) is skipped.
    #[inline(always)]
    fn apply(&self, y: &mut [f64], c0: f64, c1: f64) {
        let len = if self.two {
            self.z.len() / 2
        } else {
            self.z.len()
        };
        let y = &mut y[self.lo..self.lo + len];
        let (z0, z1) = self.z.split_at(len);
        if c0 != 0.0 && c1 != 0.0 {
            for ((y, a), b) in y.iter_mut().zip(z0).zip(z1) {
                *y = (*y - c0 * a) - c1 * b;
            }
            return;
        }
        if c0 != 0.0 {
            for (y, a) in y.iter_mut().zip(z0) {
                *y -= c0 * a;
            }
        }
        if c1 != 0.0 {
            for (y, b) in y.iter_mut().zip(z1) {
                *y -= c1 * b;
            }
        }
    }
}
