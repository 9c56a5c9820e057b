//! Small dense linear-algebra helpers on faer matrices.

use crate::error::{Error, Result};
use faer::prelude::*;
use faer::{Mat, Side};

/// Solves the symmetric positive definite system A x = b by Cholesky; `what` names the
/// matrix in the error ("static stiffness").
pub fn solve_spd(a: &Mat<f64>, b: &[f64], what: &str) -> Result<Vec<f64>> {
    let llt = a.llt(Side::Lower).map_err(|e| {
        Error::Numerical(format!(
            "{what} ({n}x{n}) is not positive definite ({e:?}): a rigid-body motion is unrestrained",
            n = a.nrows()
        ))
    })?;
    let rhs = Mat::from_fn(b.len(), 1, |i, _| b[i]);
    let x = llt.solve(&rhs);
    let out: Vec<f64> = (0..b.len()).map(|i| x[(i, 0)]).collect();
    if out.iter().any(|v| !v.is_finite()) {
        return Err(Error::Numerical(format!("{what}: solution is not finite")));
    }
    Ok(out)
}

/// Dense matrix-vector product y = A x.
pub fn mat_vec(a: &Mat<f64>, x: &[f64]) -> Vec<f64> {
    (0..a.nrows())
        .map(|i| (0..a.ncols()).map(|j| a[(i, j)] * x[j]).sum())
        .collect()
}

/// Quadratic form x^T A y.
pub fn quad(a: &Mat<f64>, x: &[f64], y: &[f64]) -> f64 {
    let mut s = 0.0;
    for i in 0..a.nrows() {
        if x[i] == 0.0 {
            continue;
        }
        let mut r = 0.0;
        for j in 0..a.ncols() {
            r += a[(i, j)] * y[j];
        }
        s += x[i] * r;
    }
    s
}
