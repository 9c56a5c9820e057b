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
        Ok(SpringSet {
            n,
            u: springs
                .iter()
                .map(|u| u.clone().into_boxed_slice())
                .collect(),
        })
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

    /// The springs' entry lists in order (for loops over all springs).
    #[inline(always)]
    pub(super) fn vectors(&self) -> &[Box<[(usize, f64)]>] {
        &self.u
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
