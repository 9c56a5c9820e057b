//! Errors of the Newmark integrator. Every variant carries the numbers that explain it; none
//! allocates, so the error path of [`super::NewmarkStepper::step`] is allocation-free too.

/// What can go wrong when building or advancing a Newmark integrator.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NewmarkError {
    /// A parameter violates its rule, e.g. `newmark.beta = 0.7: requires 0 < beta <= 0.5`.
    #[error("newmark.{name} = {value}: requires {rule}")]
    InvalidParameter {
        /// Parameter name (`beta`, `gamma`, `dt`).
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The rule it violates.
        rule: &'static str,
    },
    /// A matrix or vector has the wrong size.
    #[error("{what}: expected size {expected}, got {got}")]
    Dimension {
        /// Which argument.
        what: &'static str,
        /// Expected length or number of rows/columns.
        expected: usize,
        /// Actual length.
        got: usize,
    },
    /// A sparse vector index is not a DOF of the system.
    #[error("sparse vector: index {index} out of range for n = {n} DOF (requires index < n)")]
    IndexOutOfRange {
        /// The offending index (0-based).
        index: usize,
        /// Number of DOF.
        n: usize,
    },
    /// A sparse vector has more entries than [`super::SparseVec::CAPACITY`].
    #[error("sparse vector: {count} entries, at most {max} allowed")]
    TooManyEntries {
        /// Number of entries given.
        count: usize,
        /// Capacity.
        max: usize,
    },
    /// A sparse vector lists the same index twice.
    #[error("sparse vector: duplicate index {index}")]
    DuplicateIndex {
        /// The repeated index.
        index: usize,
    },
    /// A matrix entry or a sparse vector value is NaN or infinite.
    #[error("{what}: entry ({row}, {col}) = {value} is not finite")]
    NonFiniteInput {
        /// Which argument.
        what: &'static str,
        /// Row (or position) of the entry.
        row: usize,
        /// Column of the entry (0 for vectors).
        col: usize,
        /// The value.
        value: f64,
    },
    /// A matrix that must be symmetric is not (relative tolerance 1e-10 of its largest entry).
    #[error("{what} is not symmetric: ({row}, {col}) = {upper} but ({col}, {row}) = {lower}")]
    NotSymmetric {
        /// Which matrix.
        what: &'static str,
        /// Row of the upper-triangle entry.
        row: usize,
        /// Column of the upper-triangle entry.
        col: usize,
        /// Entry (row, col).
        upper: f64,
        /// Entry (col, row).
        lower: f64,
    },
    /// Cholesky factorisation failed: the matrix is not symmetric positive definite.
    #[error("{what} is not positive definite (Cholesky pivot {index} is not positive)")]
    NotPositiveDefinite {
        /// Which matrix.
        what: &'static str,
        /// 0-based index of the failing pivot.
        index: usize,
    },
    /// K(t0) is singular (e.g. a free rigid-body rotation), so no static solution exists.
    #[error(
        "K(t0) at t0 = {time} s is singular (pivot {index}: {pivot:e} relative to its diagonal); \
         a static start needs a nonsingular stiffness (hold a rotation or start from set_state)"
    )]
    SingularStiffness {
        /// t0, s.
        time: f64,
        /// 0-based index of the failing pivot.
        index: usize,
        /// Squared pivot divided by the diagonal entry (0 when Cholesky broke down).
        pivot: f64,
    },
    /// A step (or the initial acceleration, step 0) produced NaN or infinity.
    #[error("step {step} (t = {time} s): {what} is not finite")]
    NonFinite {
        /// Step number (1-based; 0 is the initial state).
        step: u64,
        /// Time of the failed state, s.
        time: f64,
        /// Which quantity.
        what: &'static str,
    },
    /// The r x r low-rank system (I + D S) c = D U^T y is singular, i.e. K(t) + M/(beta dt^2)
    /// + gamma/(beta dt) C is singular: the deviations d(t) made the stiffness indefinite.
    #[error(
        "step {step} (t = {time} s): low-rank system (I + D S) is singular \
         (pivot {pivot:e} at row {row}); K(t) is probably indefinite"
    )]
    SingularCorrection {
        /// Step number (1-based).
        step: u64,
        /// Time t_{n+1}, s.
        time: f64,
        /// 0-based row of the failing pivot.
        row: usize,
        /// The pivot.
        pivot: f64,
    },
}
