//! Symmetric matrices stored by their nonzero diagonals, and their Cholesky factor, for the
//! banded fast path of [`super::BandedStepper`].
//!
//! The shaft-plus-bearing part of the gearbox matrices is banded in the natural DOF order
//! (each shaft is a chain of nodes; shafts are coupled only through the meshes, which the
//! stepper keeps in its low-rank part). Storing only the diagonals that hold a nonzero makes
//! the structure explicit: the paper element couples v-v, w-w and theta-theta of adjacent
//! nodes only (offsets {0, 3}), so a product costs 3 multiply-adds per DOF and the triangular
//! solves run three independent recurrences side by side.
//!
//! Triangular solves work in place on a padded vector (`PAD` zeros before and after the n
//! values) so that every read of a neighbour is a read inside a fixed-size window: no bounds
//! checks and no branches in the recurrences.

use faer::Mat;

use super::NewmarkError;

mod chains;
use chains::Chains;

/// Largest diagonal offset the banded solver handles (half-bandwidth), and the padding of
/// the work vectors. The paper element needs 3, the Timoshenko element 9.
pub const MAX_OFFSET: usize = 15;

/// Padding of work vectors on each side (MAX_OFFSET + 1, a power of two).
pub const PAD: usize = MAX_OFFSET + 1;

/// A padded work vector of length n: `PAD` zeros, the n values, `PAD` zeros.
pub fn padded(n: usize) -> Vec<f64> {
    vec![0.0; n + 2 * PAD]
}

/// The n values of a padded vector.
#[inline]
pub fn inner(x: &[f64]) -> &[f64] {
    let n = x.len() - 2 * PAD;
    &x[PAD..PAD + n]
}

/// The n values of a padded vector, mutable.
#[inline]
pub fn inner_mut(x: &mut [f64]) -> &mut [f64] {
    let n = x.len() - 2 * PAD;
    &mut x[PAD..PAD + n]
}

/// A symmetric n x n matrix by its main diagonal and the sub-diagonals that hold a nonzero:
/// `sub[k][j] = A[j + offsets[k], j]`, j = 0..n - offsets[k].
#[derive(Debug, Clone, PartialEq)]
pub struct SymBand {
    n: usize,
    diag: Vec<f64>,
    offsets: Vec<usize>,
    sub: Vec<Vec<f64>>,
}

impl SymBand {
    /// The nonzero diagonals of a dense symmetric matrix (entries below the diagonal are
    /// read; exact zeros are structural zeros).
    pub fn from_dense(a: &Mat<f64>) -> Self {
        let n = a.nrows();
        let mut offsets = Vec::new();
        let mut sub = Vec::new();
        for off in 1..n {
            let d: Vec<f64> = (0..n - off).map(|j| a[(j + off, j)]).collect();
            if d.iter().any(|&x| x != 0.0) {
                offsets.push(off);
                sub.push(d);
            }
        }
        SymBand {
            n,
            diag: (0..n).map(|i| a[(i, i)]).collect(),
            offsets,
            sub,
        }
    }

    /// Extends the stored pattern to `offsets` (sorted, containing the current ones), with
    /// zero diagonals where this matrix has none: matrices on one pattern are combined
    /// diagonal by diagonal.
    pub fn with_offsets(&self, offsets: &[usize]) -> Self {
        let sub = offsets
            .iter()
            .map(|&off| match self.offsets.iter().position(|&o| o == off) {
                Some(k) => self.sub[k].clone(),
                None => vec![0.0; self.n - off],
            })
            .collect();
        SymBand {
            n: self.n,
            diag: self.diag.clone(),
            offsets: offsets.to_vec(),
            sub,
        }
    }

    /// For matrices on one pattern, per stored sub-diagonal k: the row range `lo..hi` of
    /// `sub(k)` outside which every matrix's entry is an exact zero (`lo == hi` when the
    /// whole sub-diagonal is zero). A product over `lo..hi` adds the same terms in the
    /// same order as one over the whole sub-diagonal, less exact zeros.
    ///
    /// # Panics
    /// If the patterns differ.
    pub fn structural_rows(mats: &[&SymBand]) -> Vec<(usize, usize)> {
        let first = mats[0];
        (0..first.offsets.len())
            .map(|k| {
                let nonzero = |j: &usize| mats.iter().any(|m| m.sub[k][*j] != 0.0);
                assert!(
                    mats.iter().all(|m| m.offsets == first.offsets),
                    "SymBand::structural_rows: patterns differ"
                );
                let len = first.sub[k].len();
                match (0..len).find(nonzero) {
                    Some(lo) => (lo, (0..len).rfind(nonzero).map_or(lo, |h| h + 1)),
                    None => (0, 0),
                }
            })
            .collect()
    }

    /// Sorted union of the offsets of several matrices.
    pub fn union_offsets(mats: &[&SymBand]) -> Vec<usize> {
        let mut o: Vec<usize> = mats
            .iter()
            .flat_map(|m| m.offsets.iter().copied())
            .collect();
        o.sort_unstable();
        o.dedup();
        o
    }

    /// Dimension n.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Offsets of the stored sub-diagonals (ascending).
    pub fn offsets(&self) -> &[usize] {
        &self.offsets
    }

    /// Largest offset (half-bandwidth), 0 for a diagonal matrix.
    pub fn bandwidth(&self) -> usize {
        self.offsets.last().copied().unwrap_or(0)
    }

    /// Main diagonal.
    pub fn diag(&self) -> &[f64] {
        &self.diag
    }

    /// Sub-diagonal k (offset `offsets()[k]`).
    pub fn sub(&self, k: usize) -> &[f64] {
        &self.sub[k]
    }

    /// `sum_i w_i A_i` for matrices on the same pattern.
    ///
    /// # Panics
    /// If the patterns differ.
    pub fn combine(terms: &[(f64, &SymBand)]) -> SymBand {
        let (_, first) = terms[0];
        let mut out = SymBand {
            n: first.n,
            diag: vec![0.0; first.n],
            offsets: first.offsets.clone(),
            sub: first.sub.iter().map(|s| vec![0.0; s.len()]).collect(),
        };
        for &(w, m) in terms {
            assert_eq!(m.offsets, out.offsets, "SymBand::combine: patterns differ");
            for (o, x) in out.diag.iter_mut().zip(&m.diag) {
                *o += w * x;
            }
            for (os, ms) in out.sub.iter_mut().zip(&m.sub) {
                for (o, x) in os.iter_mut().zip(ms) {
                    *o += w * x;
                }
            }
        }
        out
    }

    /// Adds `d` to the main diagonal (length n).
    pub fn add_diag(&mut self, d: &[f64]) {
        for (x, y) in self.diag.iter_mut().zip(d) {
            *x += y;
        }
    }

    /// Adds `x` to the entries (i, j) and (j, i); false (and nothing changes) when their
    /// diagonal is not stored.
    pub fn add_sym(&mut self, i: usize, j: usize, x: f64) -> bool {
        let (lo, off) = (i.min(j), i.abs_diff(j));
        if off == 0 {
            self.diag[lo] += x;
            return true;
        }
        match self.offsets.iter().position(|&o| o == off) {
            Some(k) => {
                self.sub[k][lo] += x;
                true
            }
            None => false,
        }
    }

    /// Dense copy (set-up and tests).
    pub fn to_dense(&self) -> Mat<f64> {
        let mut a = Mat::<f64>::zeros(self.n, self.n);
        for (i, &d) in self.diag.iter().enumerate() {
            a[(i, i)] = d;
        }
        for (&off, s) in self.offsets.iter().zip(&self.sub) {
            for (j, &x) in s.iter().enumerate() {
                a[(j + off, j)] = x;
                a[(j, j + off)] = x;
            }
        }
        a
    }

    /// y += alpha A x (slices of length n). Allocation-free; every loop is a zip of slices.
    #[inline(always)]
    pub fn mul_add(&self, y: &mut [f64], x: &[f64], alpha: f64) {
        let n = self.n;
        let (y, x) = (&mut y[..n], &x[..n]);
        for ((yi, d), xi) in y.iter_mut().zip(&self.diag).zip(x) {
            *yi += alpha * d * xi;
        }
        for (&off, s) in self.offsets.iter().zip(&self.sub) {
            let m = n - off;
            // lower triangle: y[j + off] += A[j + off, j] x[j]
            for ((yi, a), xi) in y[off..].iter_mut().zip(&s[..m]).zip(&x[..m]) {
                *yi += alpha * a * xi;
            }
            // upper triangle: y[j] += A[j, j + off] x[j + off]
            for ((yi, a), xi) in y[..m].iter_mut().zip(&s[..m]).zip(&x[off..]) {
                *yi += alpha * a * xi;
            }
        }
    }

    /// Cholesky factor A = L L^T (L on the same diagonals plus the fill inside the band).
    /// Errors with the failing pivot index when A is not positive definite, or when the
    /// bandwidth exceeds [`MAX_OFFSET`].
    pub fn cholesky(&self, what: &'static str) -> Result<BandCholesky, NewmarkError> {
        let n = self.n;
        let bw = self.bandwidth();
        if bw > MAX_OFFSET {
            return Err(NewmarkError::InvalidParameter {
                name: "bandwidth",
                value: bw as f64,
                rule: "half-bandwidth <= 15 for the banded solver (order the DOFs node by node)",
            });
        }
        // dense band, row-major: row i holds L[i, i - bw ..= i]
        let w = bw + 1;
        let mut l = vec![0.0; n * w];
        for i in 0..n {
            l[i * w + bw] = self.diag[i];
        }
        for (&off, s) in self.offsets.iter().zip(&self.sub) {
            for (j, &x) in s.iter().enumerate() {
                l[(j + off) * w + bw - off] = x;
            }
        }
        for i in 0..n {
            for jj in 0..w {
                let j = (i + jj).checked_sub(bw);
                let Some(j) = j else { continue };
                // L[i, j] = (A[i, j] - sum_{k < j} L[i, k] L[j, k]) / L[j, j]
                let mut s = l[i * w + jj];
                let lo = i.saturating_sub(bw).max(j.saturating_sub(bw));
                for k in lo..j {
                    s -= l[i * w + k + bw - i] * l[j * w + k + bw - j];
                }
                if j == i {
                    if !(s > 0.0) {
                        return Err(NewmarkError::NotPositiveDefinite { what, index: i });
                    }
                    l[i * w + bw] = s.sqrt();
                } else {
                    l[i * w + jj] = s / l[j * w + bw];
                }
            }
        }
        let offsets: Vec<usize> = (1..=bw)
            .filter(|&off| (off..n).any(|i| l[i * w + bw - off] != 0.0))
            .collect();
        let nk = offsets.len();
        let mut lower = vec![0.0; n * nk];
        let mut upper = vec![0.0; n * nk];
        // stored by descending offset: in each recurrence the value computed last (the
        // nearest neighbour) enters last, so the other products overlap with its latency
        for (k, &off) in offsets.iter().rev().enumerate() {
            for i in off..n {
                // unit factor: L = Lu D^1/2, Lu[i, i - off] = L[i, i - off] / L[i - off, i - off]
                let x = l[i * w + bw - off] / l[(i - off) * w + bw];
                lower[i * nk + k] = x; // row i: Lu[i, i - off]
                upper[(i - off) * nk + k] = x; // row i - off of Lu^T: Lu[i, i - off]
            }
        }
        let chains = Chains::of(n, &offsets, &lower, &upper);
        Ok(BandCholesky {
            n,
            chains,
            inv_d: (0..n)
                .map(|i| {
                    let d = l[i * w + bw];
                    1.0 / (d * d)
                })
                .collect(),
            window_lower: offsets.iter().rev().map(|&o| MAX_OFFSET - o).collect(),
            window_upper: offsets.iter().rev().copied().collect(),
            offsets,
            lower,
            upper,
        })
    }
}

/// Cholesky factor of a [`SymBand`] in unit form, A = Lu D Lu^T (Lu unit lower triangular,
/// D diagonal), Lu stored row by row on its nonzero diagonals. The unit form takes one
/// multiplication off each step of the triangular recurrences (the scaling by 1/D is a
/// separate, vectorisable pass).
#[derive(Debug, Clone, PartialEq)]
pub struct BandCholesky {
    n: usize,
    /// The chain form of Lu when every row has at most one off-diagonal entry in Lu and in
    /// Lu^T (the paper element with any boundary: v, w and theta chains), else None.
    chains: Option<Chains>,
    /// 1/D = 1/L_ii^2.
    inv_d: Vec<f64>,
    offsets: Vec<usize>,
    /// Positions of x[i - off] in the forward window (MAX_OFFSET - off), offsets descending.
    window_lower: Vec<usize>,
    /// Positions of x[i + off] in the backward window (off), offsets descending.
    window_upper: Vec<usize>,
    /// Row i, entry k: Lu[i, i - off_k] (0 above the matrix), off_k the offsets descending.
    lower: Vec<f64>,
    /// Row i, entry k: Lu[i + off_k, i] (0 past the matrix), off_k the offsets descending.
    upper: Vec<f64>,
}

impl BandCholesky {
    /// Dimension n.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Offsets of the nonzero sub-diagonals of L.
    pub fn offsets(&self) -> &[usize] {
        &self.offsets
    }

    /// x <- A^{-1} x for a padded vector (see [`padded`]; the padding must be zero and stays
    /// zero): Lu z = x, w = D^-1 z, Lu^T x = w. Allocation-free and free of bounds checks in
    /// the recurrences. When every row of Lu and of Lu^T has at most one off-diagonal entry
    /// (the paper element: decoupled v, w and theta chains) the solve runs by segments of
    /// rows with one common offset o (o = 3 in the interior), as o independent two-term
    /// recurrences whose running values stay in registers ([`Chains`]); otherwise every
    /// neighbour is read through a fixed-size window of `PAD` values
    /// indexed by a position masked to the window length, the common counts (2..=9 stored
    /// offsets) with that count fixed at compile time. `#[inline(always)]` so that it is
    /// compiled with the instruction set of the caller (the stepper dispatches its step to
    /// AVX2 + FMA when the CPU has them).
    #[inline(always)]
    pub fn solve_padded(&self, x: &mut [f64]) {
        let n = self.n;
        assert_eq!(x.len(), n + 2 * PAD, "BandCholesky::solve_padded: length");
        if let Some(c) = &self.chains {
            c.forward(x);
            self.scale(x);
            c.backward(x);
            return;
        }
        match self.offsets.len() {
            0 => self.scale(x),
            1 => self.sweeps::<1>(x),
            2 => self.sweeps::<2>(x),
            3 => self.sweeps::<3>(x),
            4 => self.sweeps::<4>(x),
            5 => self.sweeps::<5>(x),
            6 => self.sweeps::<6>(x),
            7 => self.sweeps::<7>(x),
            8 => self.sweeps::<8>(x),
            9 => self.sweeps::<9>(x),
            10 => self.sweeps::<10>(x),
            11 => self.sweeps::<11>(x),
            12 => self.sweeps::<12>(x),
            13 => self.sweeps::<13>(x),
            14 => self.sweeps::<14>(x),
            15 => self.sweeps::<15>(x),
            _ => self.sweeps_any(x),
        }
    }

    /// w = D^-1 z on the n values.
    #[inline(always)]
    fn scale(&self, x: &mut [f64]) {
        let n = self.n;
        for (xi, d) in inner_mut(x)[..n].iter_mut().zip(&self.inv_d[..n]) {
            *xi *= d;
        }
    }

    /// Forward and backward sweeps with exactly K stored offsets.
    #[inline(always)]
    fn sweeps<const K: usize>(&self, x: &mut [f64]) {
        let n = self.n;
        let lo: [usize; K] = self.window_lower[..K].try_into().expect("K offsets");
        let up: [usize; K] = self.window_upper[..K].try_into().expect("K offsets");
        // Forward, Lu z = b: row i is the last value of the window x[i - MAX_OFFSET ..= i]
        // (padded positions i + 1 ..= i + PAD).
        for (i, row) in self.lower.chunks_exact(K).take(n).enumerate() {
            let win: &mut [f64; PAD] = (&mut x[i + 1..i + 1 + PAD])
                .try_into()
                .expect("window of PAD values");
            let mut s = win[MAX_OFFSET];
            for (l, &p) in row.iter().zip(&lo) {
                s -= l * win[p & MAX_OFFSET];
            }
            win[MAX_OFFSET] = s;
        }
        self.scale(x);
        // Backward, Lu^T x = w: row i is the first value of the window x[i ..= i + MAX_OFFSET].
        for (i, row) in self.upper.chunks_exact(K).take(n).enumerate().rev() {
            let win: &mut [f64; PAD] = (&mut x[PAD + i..PAD + i + PAD])
                .try_into()
                .expect("window of PAD values");
            let mut s = win[0];
            for (l, &p) in row.iter().zip(&up) {
                s -= l * win[p & MAX_OFFSET];
            }
            win[0] = s;
        }
    }

    /// Forward and backward sweeps for any number of stored offsets.
    fn sweeps_any(&self, x: &mut [f64]) {
        let n = self.n;
        let nk = self.offsets.len();
        for (i, row) in self.lower.chunks_exact(nk).take(n).enumerate() {
            let win: &mut [f64; PAD] = (&mut x[i + 1..i + 1 + PAD])
                .try_into()
                .expect("window of PAD values");
            let mut s = win[MAX_OFFSET];
            for (l, &p) in row.iter().zip(&self.window_lower) {
                s -= l * win[p & MAX_OFFSET];
            }
            win[MAX_OFFSET] = s;
        }
        self.scale(x);
        for (i, row) in self.upper.chunks_exact(nk).take(n).enumerate().rev() {
            let win: &mut [f64; PAD] = (&mut x[PAD + i..PAD + i + PAD])
                .try_into()
                .expect("window of PAD values");
            let mut s = win[0];
            for (l, &p) in row.iter().zip(&self.window_upper) {
                s -= l * win[p & MAX_OFFSET];
            }
            win[0] = s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(n: usize, offs: &[usize]) -> Mat<f64> {
        let mut a = Mat::<f64>::zeros(n, n);
        for i in 0..n {
            a[(i, i)] = 10.0 + i as f64 * 0.1;
            for &o in offs {
                if i + o < n {
                    let x = -1.0 + 0.01 * (i as f64);
                    a[(i + o, i)] = x;
                    a[(i, i + o)] = x;
                }
            }
        }
        a
    }

    /// The structural row range of each stored sub-diagonal is the union over the matrices:
    /// an offset that one matrix holds only near the top, one that another holds in the
    /// middle, one that only the pattern holds (all zero).
    #[test]
    fn structural_rows_are_the_union_of_the_nonzero_rows() {
        let n = 12;
        let mut a = Mat::<f64>::zeros(n, n);
        let mut b = Mat::<f64>::zeros(n, n);
        for i in 0..n {
            a[(i, i)] = 1.0;
            b[(i, i)] = 2.0;
        }
        for (in_b, row, off) in [(false, 0, 2), (false, 1, 2), (true, 6, 3), (false, 4, 3)] {
            let m = if in_b { &mut b } else { &mut a };
            m[(row + off, row)] = -0.5;
            m[(row, row + off)] = -0.5;
        }
        let (sa, sb) = (SymBand::from_dense(&a), SymBand::from_dense(&b));
        let offsets = [2, 3, 5];
        let (pa, pb) = (sa.with_offsets(&offsets), sb.with_offsets(&offsets));
        assert_eq!(
            SymBand::structural_rows(&[&pa, &pb]),
            vec![(0, 2), (4, 7), (0, 0)]
        );
        assert_eq!(
            SymBand::structural_rows(&[&pb]),
            vec![(0, 0), (6, 7), (0, 0)]
        );
    }

    /// A x = b solved through the padded band factor matches the dense matrix product, for
    /// the paper pattern {3}, the Timoshenko-like {2, 3, 5, 7} and a diagonal matrix.
    #[test]
    fn band_cholesky_solves_and_mul_add_matches_dense() {
        for offs in [&[3usize][..], &[2, 3, 5, 7], &[]] {
            let n = 40;
            let a = sample(n, offs);
            let b = SymBand::from_dense(&a);
            assert_eq!(b.offsets(), offs);
            assert_eq!(b.to_dense(), a);
            let x_true: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
            let mut ax = vec![0.0; n];
            b.mul_add(&mut ax, &x_true, 1.0);
            for i in 0..n {
                let dense: f64 = (0..n).map(|j| a[(i, j)] * x_true[j]).sum();
                assert!((ax[i] - dense).abs() < 1e-12 * 20.0);
            }
            let l = b.cholesky("test").unwrap();
            let mut x = padded(n);
            inner_mut(&mut x).copy_from_slice(&ax);
            l.solve_padded(&mut x);
            for (xi, ti) in inner(&x).iter().zip(&x_true) {
                assert!((xi - ti).abs() < 1e-13, "{offs:?}: {xi} vs {ti}");
            }
            assert!(x[..PAD].iter().chain(&x[PAD + n..]).all(|&p| p == 0.0));
        }
        // chains with an irregular start (a held torsion DOF at node 0: v0 w0 v1 w1 t1 v2 ..,
        // offsets 2 then 3): solved by register chains, same answer as the dense product
        let n = 41;
        let mut a = Mat::<f64>::zeros(n, n);
        let chain = |c: usize| -> Vec<usize> {
            match c {
                0 => std::iter::once(0).chain((2..n).step_by(3)).collect(),
                1 => std::iter::once(1).chain((3..n).step_by(3)).collect(),
                _ => (4..n).step_by(3).collect(),
            }
        };
        for i in 0..n {
            a[(i, i)] = 10.0 + 0.1 * i as f64;
        }
        for c in 0..3 {
            for w in chain(c).windows(2) {
                a[(w[1], w[0])] = -1.0 - 0.01 * w[0] as f64;
                a[(w[0], w[1])] = a[(w[1], w[0])];
            }
        }
        let b = SymBand::from_dense(&a);
        assert_eq!(b.offsets(), &[2, 3]);
        let l = b.cholesky("chains").unwrap();
        assert!(l.chains.is_some(), "one parent and one child per row");
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).cos()).collect();
        let mut ax = vec![0.0; n];
        b.mul_add(&mut ax, &x_true, 1.0);
        let mut x = padded(n);
        inner_mut(&mut x).copy_from_slice(&ax);
        l.solve_padded(&mut x);
        for (xi, ti) in inner(&x).iter().zip(&x_true) {
            assert!((xi - ti).abs() < 1e-13, "chains: {xi} vs {ti}");
        }
        let mut a = sample(5, &[1]);
        a[(2, 2)] = -1.0;
        assert!(matches!(
            SymBand::from_dense(&a).cholesky("neg"),
            Err(NewmarkError::NotPositiveDefinite { index: 2, .. })
        ));
    }
}
