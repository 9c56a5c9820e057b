//! Sparse vectors of any length: the springs u_i of the banded and modal paths (their
//! deflections u_i^T x and loads alpha u_i, no bounds checks in the stepping loop but the
//! one on each gathered index).

use super::NewmarkError;

/// Sparse vectors of any length: spring i is its list of `(index, value)` entries, stored as
/// a slice of its own so that the stepping loops walk the springs without looking up (and
/// bounds-checking) an offset table.
#[derive(Debug, Clone, PartialEq)]
pub struct SpringSet {
    n: usize,
    u: Vec<Box<[(usize, f64)]>>,
    /// the single-DOF springs (spring, DOF, value) whose DOF no other spring touches (the
    /// bearings), and the other springs: [`Self::add_forces`] takes the single ones apart
    singles: Vec<(usize, usize, f64)>,
    others: Vec<usize>,
}

impl SpringSet {
    /// From `(index, value)` lists, one per spring, in R^n. Checks index < n, finite values.
    pub fn new(n: usize, springs: &[Vec<(usize, f64)>]) -> Result<Self, NewmarkError> {
        for u in springs {
            for &(i, x) in u {
                if i >= n {
                    return Err(NewmarkError::IndexOutOfRange { index: i, n });
                }
                if !x.is_finite() {
                    return Err(NewmarkError::NonFiniteInput {
                        what: "spring vector value",
                        row: i,
                        col: 0,
                        value: x,
                    });
                }
            }
        }
        Ok(SpringSet::from_vectors(
            n,
            springs
                .iter()
                .map(|u| u.clone().into_boxed_slice())
                .collect(),
        ))
    }

    /// The set of the (checked) entry lists `u`, with its split into single-DOF springs and
    /// the others.
    fn from_vectors(n: usize, u: Vec<Box<[(usize, f64)]>>) -> Self {
        let mut touched = vec![0usize; n];
        for &(j, _) in u.iter().flat_map(|u| u.iter()) {
            touched[j] += 1;
        }
        let single = |u: &[(usize, f64)]| match *u {
            [(j, v)] if touched[j] == 1 => Some((j, v)),
            _ => None,
        };
        let singles = (0..u.len())
            .filter_map(|i| single(&u[i]).map(|(j, v)| (i, j, v)))
            .collect();
        let others = (0..u.len()).filter(|&i| single(&u[i]).is_none()).collect();
        SpringSet {
            n,
            u,
            singles,
            others,
        }
    }

    /// Number of springs r.
    pub fn len(&self) -> usize {
        self.u.len()
    }

    /// True when there is no spring.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Dimension n.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// `(index, value)` pairs of spring i.
    pub fn entries(&self, i: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.u[i].iter().copied()
    }

    /// The springs in the order `perm` (spring k of the result is spring `perm[k]`).
    pub(super) fn permuted(&self, perm: &[usize]) -> SpringSet {
        SpringSet::from_vectors(self.n, perm.iter().map(|&j| self.u[j].clone()).collect())
    }

    /// The springs' entry lists in order (for loops over all springs).
    #[inline(always)]
    pub(super) fn vectors(&self) -> &[Box<[(usize, f64)]>] {
        &self.u
    }

    /// y += sum_i (-d_i u_i^T q + c_i u_i^T wc) u_i: the spring and dashpot forces of the
    /// step's right-hand side (d_i N/m, c_i N s/m; a zero coefficient skips its gather and
    /// a zero force its scatter). The springs in order, except that the single-DOF ones whose
    /// DOF no other spring touches come last, in a loop of their own: they add to distinct
    /// entries of y, so every entry receives the same terms in the same order.
    #[inline(always)]
    pub(super) fn add_forces(&self, d: &[f64], c: &[f64], q: &[f64], wc: &[f64], y: &mut [f64]) {
        for &i in &self.others {
            force(&self.u[i], d[i], c[i], q, wc, y);
        }
        for &(i, j, v) in &self.singles {
            let (di, ci) = (d[i], c[i]);
            let mut coef = 0.0;
            if di != 0.0 {
                coef -= di * (v * q[j]);
            }
            if ci != 0.0 {
                coef += ci * (v * wc[j]);
            }
            if coef != 0.0 {
                y[j] += coef * v;
            }
        }
    }

    /// u_i^T x (x of length >= n).
    #[inline(always)]
    pub fn dot(&self, i: usize, x: &[f64]) -> f64 {
        dot(&self.u[i], x)
    }

    /// y += alpha u_i (y of length >= n).
    #[inline(always)]
    pub fn axpy(&self, i: usize, alpha: f64, y: &mut [f64]) {
        axpy(&self.u[i], alpha, y)
    }
}

/// y += (-d u^T q + c u^T wc) u for one spring (a mesh with both: one pass over its entries).
#[inline(always)]
fn force(u: &[(usize, f64)], di: f64, ci: f64, q: &[f64], wc: &[f64], y: &mut [f64]) {
    let mut coef = 0.0;
    if di != 0.0 && ci != 0.0 {
        let (xq, xc) = dot2(u, q, wc);
        coef -= di * xq;
        coef += ci * xc;
    } else if di != 0.0 {
        coef -= di * dot(u, q);
    } else if ci != 0.0 {
        coef += ci * dot(u, wc);
    }
    if coef != 0.0 {
        axpy(u, coef, y);
    }
}

/// u^T x for one spring's entries, summed in entry order from -0.0 (as `Iterator::sum`).
#[inline(always)]
pub(super) fn dot(u: &[(usize, f64)], x: &[f64]) -> f64 {
    if let [(j, v)] = *u {
        // single-DOF spring (a bearing): the same product without the loop
        return v * x[j];
    }
    u.iter().map(|&(j, v)| v * x[j]).sum()
}

/// (u^T x1, u^T x2) in one pass over the entries, each summed as [`dot`].
#[inline(always)]
pub(super) fn dot2(u: &[(usize, f64)], x1: &[f64], x2: &[f64]) -> (f64, f64) {
    if let [(j, v)] = *u {
        return (v * x1[j], v * x2[j]);
    }
    let (mut s1, mut s2) = (-0.0, -0.0);
    for &(j, v) in u {
        s1 += v * x1[j];
        s2 += v * x2[j];
    }
    (s1, s2)
}

/// y += alpha u for one spring's entries.
#[inline(always)]
pub(super) fn axpy(u: &[(usize, f64)], alpha: f64, y: &mut [f64]) {
    if let [(j, v)] = *u {
        y[j] += alpha * v;
        return;
    }
    for &(j, v) in u {
        y[j] += alpha * v;
    }
}
