//! Checks of the system matrices, dense assembly of K(t), the static solution, and the
//! allocation-free dense kernels used by the stepper.

use faer::linalg::matmul::matmul;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Accum, Mat, MatMut, MatRef, Par, Side};

use super::{NewmarkError, SparseVec};

/// Relative tolerance of the symmetry check, against the largest |entry| of the matrix.
const SYMMETRY_TOL: f64 = 1e-10;

/// Pivot threshold for "K(t0) singular": L_jj^2 / K_jj below this is treated as zero.
const SINGULAR_PIVOT_TOL: f64 = 1e-12;

/// Checks that `a` is n x n, finite and symmetric.
fn check_matrix(what: &'static str, a: MatRef<'_, f64>, n: usize) -> Result<(), NewmarkError> {
    for (got, _) in [(a.nrows(), 0), (a.ncols(), 1)] {
        if got != n {
            return Err(NewmarkError::Dimension {
                what,
                expected: n,
                got,
            });
        }
    }
    let mut max_abs = 0.0_f64;
    for j in 0..n {
        for i in 0..n {
            let x = a[(i, j)];
            if !x.is_finite() {
                return Err(NewmarkError::NonFiniteInput {
                    what,
                    row: i,
                    col: j,
                    value: x,
                });
            }
            max_abs = max_abs.max(x.abs());
        }
    }
    let tol = SYMMETRY_TOL * max_abs;
    for j in 0..n {
        for i in 0..j {
            if (a[(i, j)] - a[(j, i)]).abs() > tol {
                return Err(NewmarkError::NotSymmetric {
                    what,
                    row: i,
                    col: j,
                    upper: a[(i, j)],
                    lower: a[(j, i)],
                });
            }
        }
    }
    Ok(())
}

/// Validates M, C, K0 (n x n, finite, symmetric) and the springs (dimension n); returns n.
pub(crate) fn validate_system(
    m: MatRef<'_, f64>,
    c: MatRef<'_, f64>,
    k0: MatRef<'_, f64>,
    springs: &[SparseVec],
) -> Result<usize, NewmarkError> {
    let n = m.nrows();
    check_matrix("M", m, n)?;
    check_matrix("C", c, n)?;
    check_matrix("K0", k0, n)?;
    for u in springs {
        if u.dim() != n {
            return Err(NewmarkError::Dimension {
                what: "sparse vector dimension",
                expected: n,
                got: u.dim(),
            });
        }
    }
    Ok(n)
}

/// Checks a slice length.
#[inline]
pub(crate) fn check_len(what: &'static str, x: &[f64], n: usize) -> Result<(), NewmarkError> {
    if x.len() == n {
        Ok(())
    } else {
        Err(NewmarkError::Dimension {
            what,
            expected: n,
            got: x.len(),
        })
    }
}

/// Dense K(t) = K0 + sum_i d_i u_i u_i^T (allocates; for references and set-up only).
pub fn assemble_stiffness(k0: MatRef<'_, f64>, springs: &[SparseVec], d: &[f64]) -> Mat<f64> {
    assert_eq!(d.len(), springs.len(), "assemble_stiffness: d length");
    let mut k = k0.to_owned();
    for (u, &di) in springs.iter().zip(d) {
        if di == 0.0 {
            continue;
        }
        for (i, ui) in u.iter() {
            for (j, uj) in u.iter() {
                k[(i, j)] += di * ui * uj;
            }
        }
    }
    k
}

/// Cholesky factor L (lower) of a symmetric positive definite matrix, via faer.
pub(crate) fn cholesky(what: &'static str, a: MatRef<'_, f64>) -> Result<Mat<f64>, NewmarkError> {
    match a.llt(Side::Lower) {
        Ok(llt) => Ok(llt.L().to_owned()),
        Err(faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index }) => {
            Err(NewmarkError::NotPositiveDefinite { what, index })
        }
    }
}

/// Static solution q0 = K(t0)^{-1} F0 with K(t0) = K0 + sum d_i(t0) u_i u_i^T (dense Cholesky;
/// allocates). Errors when K(t0) is singular (e.g. a free rigid-body rotation): a pivot with
/// L_jj^2 / K_jj < 1e-12 counts as zero.
pub fn static_solution(
    k0: MatRef<'_, f64>,
    springs: &[SparseVec],
    t0: f64,
    d0: &[f64],
    f0: &[f64],
) -> Result<Vec<f64>, NewmarkError> {
    let n = k0.nrows();
    check_len("d(t0)", d0, springs.len())?;
    check_len("F(t0)", f0, n)?;
    let k = assemble_stiffness(k0, springs, d0);
    let l = match k.llt(Side::Lower) {
        Ok(llt) => llt.L().to_owned(),
        Err(faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index }) => {
            return Err(NewmarkError::SingularStiffness {
                time: t0,
                index,
                pivot: 0.0,
            })
        }
    };
    for j in 0..n {
        let ratio = l[(j, j)] * l[(j, j)] / k[(j, j)];
        if ratio.is_nan() || ratio < SINGULAR_PIVOT_TOL {
            return Err(NewmarkError::SingularStiffness {
                time: t0,
                index: j,
                pivot: ratio,
            });
        }
    }
    let mut q = f0.to_vec();
    llt_solve_in_place(l.as_ref(), &mut q);
    Ok(q)
}

/// x <- A^{-1} x with A = L L^T, L lower triangular (faer triangular solves, sequential,
/// no allocation).
#[inline]
pub(crate) fn llt_solve_in_place(l: MatRef<'_, f64>, x: &mut [f64]) {
    let n = x.len();
    let mut rhs = MatMut::from_column_major_slice_mut(x, n, 1);
    solve_lower_triangular_in_place(l, rhs.as_mut(), Par::Seq);
    solve_upper_triangular_in_place(l.transpose(), rhs.as_mut(), Par::Seq);
}

/// y <- y + alpha A x (faer matmul, sequential, no allocation).
#[inline]
pub(crate) fn gemv_add(y: &mut [f64], a: MatRef<'_, f64>, x: &[f64], alpha: f64) {
    let (m, k) = (y.len(), x.len());
    matmul(
        MatMut::from_column_major_slice_mut(y, m, 1),
        Accum::Add,
        a,
        MatRef::from_column_major_slice(x, k, 1),
        alpha,
        Par::Seq,
    );
}
