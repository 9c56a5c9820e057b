//! Time-varying gear mesh stiffness k(s) as a function of the mesh-cycle position s.
//!
//! `s` is the fractional number of base pitches rolled since the reference instant at which a
//! new tooth pair enters contact at point A (start of the path of contact, see
//! [`super::geometry`]). Every model is periodic with period 1 in `s` and accepts any real
//! `s` (it is reduced to [0, 1) internally). The caller converts a pinion angle with
//! [`super::geometry::mesh_position`]: s = frac(z_pinion angle / (2 pi) + phase).
//!
//! For contact ratios 1 <= eps < 2, two tooth pairs are in contact for s in [0, eps - 1) (the
//! entering pair and the one about to leave) and one pair for s in [eps - 1, 1).
//!
//! Evaluation ([`MeshStiffnessModel::stiffness_at`]) never allocates; the potential-energy model
//! precomputes its single-pair curve at construction.
//!
//! Parameter names in the errors of this module are relative (`contact_ratio`, `k_single_n_per_m`):
//! the caller adds where they came from with [`super::ExcitationError::in_context`], e.g.
//! `mesh.stage1.contact_ratio = 0.9: must be >= 1`.

use std::path::Path;

use super::error::{require_non_negative, require_positive, ExcitationError, Result};
use super::potential_energy::PotentialEnergyStiffness;
use super::revolution_table::RevolutionTable;
use std::sync::Arc;

/// `x.floor()` bit for bit, inline: the crate is built for baseline x86-64, where `floor`
/// is a library call (no SSE4.1 rounding instruction); the time step takes a dozen of them.
#[inline(always)]
pub(crate) fn floor_fast(x: f64) -> f64 {
    if !(x.abs() < 4.5e15) {
        // NaN, infinities and magnitudes where every double is a whole number
        return x.floor();
    }
    let t = x as i64 as f64;
    let f = if t > x { t - 1.0 } else { t };
    // keeps the sign of a zero result as floor does (-0.0 -> -0.0, 0.3 -> +0.0)
    if f == 0.0 {
        x * 0.0
    } else {
        f
    }
}

/// Reduces `s` to [0, 1).
#[inline]
pub(crate) fn wrap_unit(s: f64) -> f64 {
    let f = s - floor_fast(s);
    if f >= 1.0 {
        0.0
    } else {
        f
    }
}

/// Common interface of the mesh stiffness models.
pub trait MeshStiffnessModel {
    /// Mesh stiffness along the line of action (N/m) at mesh-cycle position `s` (-), periodic
    /// with period 1. Allocation-free.
    fn stiffness_at(&self, s: f64) -> f64;
    /// Mean over one mesh cycle (N/m).
    fn mean(&self) -> f64;
    /// Maximum over one mesh cycle (N/m).
    fn max(&self) -> f64;
    /// Minimum over one mesh cycle (N/m).
    fn min(&self) -> f64;
    /// `n` samples `[s, k(s)]` at s = i / n, i = 0..n (s in [0, 1), k in N/m).
    fn sample(&self, n: usize) -> Vec<[f64; 2]> {
        (0..n)
            .map(|i| {
                let s = i as f64 / n as f64;
                [s, self.stiffness_at(s)]
            })
            .collect()
    }
}

/// Constant mesh stiffness k (N/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantStiffness {
    k: f64,
}

impl ConstantStiffness {
    /// `k_n_per_m` must be finite and > 0 (N/m).
    pub fn new(k_n_per_m: f64) -> Result<Self> {
        require_positive("k_n_per_m", k_n_per_m)?;
        Ok(ConstantStiffness { k: k_n_per_m })
    }
}

impl MeshStiffnessModel for ConstantStiffness {
    fn stiffness_at(&self, _s: f64) -> f64 {
        self.k
    }
    fn mean(&self) -> f64 {
        self.k
    }
    fn max(&self) -> f64 {
        self.k
    }
    fn min(&self) -> f64 {
        self.k
    }
}

/// Rectangular-wave mesh stiffness from the contact ratio eps (1 <= eps < 2):
/// k = k_double for s in [0, eps - 1) (two pairs in contact), k = k_single for s in [eps - 1, 1).
///
/// Mean = k_single (2 - eps) + k_double (eps - 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RectangularStiffness {
    contact_ratio: f64,
    k_single: f64,
    k_double: f64,
}

fn check_contact_ratio(eps: f64) -> Result<()> {
    if !(eps.is_finite() && eps >= 1.0) {
        return Err(ExcitationError::invalid(
            "contact_ratio",
            eps,
            "must be >= 1",
        ));
    }
    if eps >= 2.0 {
        return Err(ExcitationError::invalid(
            "contact_ratio",
            eps,
            "must be < 2 for the rectangular model (one or two pairs in contact)",
        ));
    }
    Ok(())
}

impl RectangularStiffness {
    /// From the contact ratio eps (-, 1 <= eps < 2) and the single- and double-contact
    /// stiffnesses (N/m, 0 < k_single <= k_double).
    pub fn from_values(contact_ratio: f64, k_single: f64, k_double: f64) -> Result<Self> {
        check_contact_ratio(contact_ratio)?;
        require_positive("k_single_n_per_m", k_single)?;
        require_positive("k_double_n_per_m", k_double)?;
        if k_double < k_single {
            return Err(ExcitationError::invalid(
                "k_double_n_per_m",
                k_double,
                format!("must be >= k_single_n_per_m = {k_single}"),
            ));
        }
        Ok(RectangularStiffness {
            contact_ratio,
            k_single,
            k_double,
        })
    }

    /// From the contact ratio eps (-), the mean stiffness (N/m) and the ratio
    /// k_double / k_single = max/min (-, >= 1):
    /// k_single = mean / ((2 - eps) + ratio (eps - 1)), k_double = ratio k_single.
    pub fn from_mean_ratio(contact_ratio: f64, mean: f64, max_over_min: f64) -> Result<Self> {
        check_contact_ratio(contact_ratio)?;
        require_positive("k_mean_n_per_m", mean)?;
        if !(max_over_min.is_finite() && max_over_min >= 1.0) {
            return Err(ExcitationError::invalid(
                "max_over_min",
                max_over_min,
                "must be finite and >= 1",
            ));
        }
        let single = mean / ((2.0 - contact_ratio) + max_over_min * (contact_ratio - 1.0));
        Self::from_values(contact_ratio, single, max_over_min * single)
    }

    /// Contact ratio eps (-).
    pub fn contact_ratio(&self) -> f64 {
        self.contact_ratio
    }

    /// Single-contact stiffness (N/m).
    pub fn k_single(&self) -> f64 {
        self.k_single
    }

    /// Double-contact stiffness (N/m).
    pub fn k_double(&self) -> f64 {
        self.k_double
    }

    /// Share of the mesh cycle with two pairs in contact, eps - 1 (-).
    pub fn double_contact_share(&self) -> f64 {
        self.contact_ratio - 1.0
    }

    /// Number of pairs in contact at `s`: 2 on [0, eps - 1), 1 elsewhere.
    pub fn pairs_in_contact(&self, s: f64) -> usize {
        if wrap_unit(s) < self.contact_ratio - 1.0 {
            2
        } else {
            1
        }
    }

    /// The exact table of this wave with jumps as repeated positions:
    /// (0, k_d), (eps-1, k_d), (eps-1, k_s), (1, k_s); see [`TableStiffness::from_points`].
    pub fn table_points(&self) -> Vec<(f64, f64)> {
        let e = self.contact_ratio - 1.0;
        vec![
            (0.0, self.k_double),
            (e, self.k_double),
            (e, self.k_single),
            (1.0, self.k_single),
        ]
    }
}

impl MeshStiffnessModel for RectangularStiffness {
    fn stiffness_at(&self, s: f64) -> f64 {
        if wrap_unit(s) < self.contact_ratio - 1.0 {
            self.k_double
        } else {
            self.k_single
        }
    }
    fn mean(&self) -> f64 {
        self.k_single * (2.0 - self.contact_ratio) + self.k_double * (self.contact_ratio - 1.0)
    }
    fn max(&self) -> f64 {
        if self.contact_ratio > 1.0 {
            self.k_double
        } else {
            self.k_single
        }
    }
    fn min(&self) -> f64 {
        if self.contact_ratio < 2.0 {
            self.k_single
        } else {
            self.k_double
        }
    }
}

/// Which quantity the first column of a stiffness table holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableAbscissa {
    /// Mesh-cycle position s (-), header `s`.
    MeshPosition,
    /// Pinion rotation angle (rad) from the reference, header `pinion_angle_rad`;
    /// converted with s = z_pinion angle / (2 pi).
    PinionAngle,
}

/// Tabulated mesh stiffness with periodic linear interpolation in s.
///
/// Points (s_i, k_i): s in [0, 1], non-decreasing; a position may appear twice to encode a jump
/// (left value first, right value second; at the jump itself the right value applies); s = 1
/// only as the last point (the left limit before the period closes). Between the last and the
/// first point the table interpolates across the period boundary.
#[derive(Debug, Clone, PartialEq)]
pub struct TableStiffness {
    s: Vec<f64>,
    k: Vec<f64>,
    mean: f64,
    min: f64,
    max: f64,
}

impl TableStiffness {
    /// From points (s (-), k (N/m)); errors read "table points, line <i>: ..." with i the
    /// 1-based point index.
    pub fn from_points(points: &[(f64, f64)]) -> Result<Self> {
        Self::build(points, |i| ExcitationError::Table {
            source_name: "table points".into(),
            line: i + 1,
            message: String::new(),
        })
    }

    fn build(points: &[(f64, f64)], at: impl Fn(usize) -> ExcitationError) -> Result<Self> {
        let err = |i: usize, msg: String| match at(i) {
            ExcitationError::Table {
                source_name, line, ..
            } => ExcitationError::Table {
                source_name,
                line,
                message: msg,
            },
            other => other,
        };
        if points.len() < 2 {
            return Err(ExcitationError::invalid(
                "table.points",
                points.len(),
                "must hold at least 2 points",
            ));
        }
        let n = points.len();
        for (i, &(s, k)) in points.iter().enumerate() {
            if !(s.is_finite() && (0.0..=1.0).contains(&s)) {
                return Err(err(i, format!("s = {s}: must be in [0, 1]")));
            }
            if s == 1.0 && i + 1 != n {
                return Err(err(
                    i,
                    "s = 1: allowed only on the last point (period closure)".into(),
                ));
            }
            if !(k.is_finite() && k > 0.0) {
                return Err(err(i, format!("k = {k}: must be finite and > 0 N/m")));
            }
            if i > 0 {
                let prev = points[i - 1].0;
                if s < prev {
                    return Err(err(
                        i,
                        format!("s = {s}: must be >= the previous s = {prev} (sorted)"),
                    ));
                }
                if s == prev && i > 1 && points[i - 2].0 == s {
                    return Err(err(
                        i,
                        format!("s = {s}: a position may appear at most twice (one jump)"),
                    ));
                }
            }
        }
        let (s0, sl) = (points[0].0, points[n - 1].0);
        if sl - s0 <= 0.0 {
            return Err(err(
                n - 1,
                "the table must span a positive range of s".into(),
            ));
        }
        let s: Vec<f64> = points.iter().map(|p| p.0).collect();
        let k: Vec<f64> = points.iter().map(|p| p.1).collect();
        // Exact integral of the periodic piecewise-linear function over one period.
        let mut integral = 0.0;
        for i in 0..n - 1 {
            integral += 0.5 * (k[i] + k[i + 1]) * (s[i + 1] - s[i]);
        }
        integral += 0.5 * (k[n - 1] + k[0]) * (s0 + 1.0 - sl);
        let min = k.iter().cloned().fold(f64::INFINITY, f64::min);
        let max = k.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        Ok(TableStiffness {
            s,
            k,
            mean: integral,
            min,
            max,
        })
    }

    /// Parses a two-column CSV text. The first non-blank, non-`#` line is the header:
    /// `s,k_n_per_m` (mesh position, -) or `pinion_angle_rad,k_n_per_m` (pinion angle, rad, which
    /// needs `z_pinion` to convert: s = z angle / (2 pi), angle in [0, 2 pi / z]). Blank lines
    /// and lines starting with `#` are skipped. Errors carry `source_name` and the 1-based line.
    pub fn from_csv_str(text: &str, source_name: &str, z_pinion: Option<u32>) -> Result<Self> {
        let tab = |line: usize, message: String| ExcitationError::Table {
            source_name: source_name.to_string(),
            line,
            message,
        };
        let mut abscissa: Option<TableAbscissa> = None;
        let mut points = Vec::new();
        let mut lines = Vec::new();
        for (idx, raw) in text.lines().enumerate() {
            let line_no = idx + 1;
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let cols: Vec<&str> = line.split(',').map(|c| c.trim()).collect();
            if cols.len() != 2 {
                return Err(tab(
                    line_no,
                    format!("expected 2 comma-separated columns, found {}", cols.len()),
                ));
            }
            match abscissa {
                None => {
                    let first = cols[0].to_ascii_lowercase();
                    let a = match first.as_str() {
                        "s" => TableAbscissa::MeshPosition,
                        "pinion_angle_rad" => TableAbscissa::PinionAngle,
                        _ => {
                            return Err(tab(
                                line_no,
                                format!(
                                    "header column 1 is '{}': must be 's' or 'pinion_angle_rad'",
                                    cols[0]
                                ),
                            ))
                        }
                    };
                    if !cols[1].eq_ignore_ascii_case("k_n_per_m") {
                        return Err(tab(
                            line_no,
                            format!("header column 2 is '{}': must be 'k_n_per_m'", cols[1]),
                        ));
                    }
                    if a == TableAbscissa::PinionAngle && z_pinion.is_none() {
                        return Err(tab(
                            line_no,
                            "a 'pinion_angle_rad' table needs the pinion tooth number".into(),
                        ));
                    }
                    abscissa = Some(a);
                }
                Some(a) => {
                    let parse = |c: &str, what: &str| {
                        c.parse::<f64>()
                            .map_err(|_| tab(line_no, format!("{what} '{c}' is not a number")))
                    };
                    let x = parse(cols[0], "column 1")?;
                    let k = parse(cols[1], "column 2")?;
                    let s = match a {
                        TableAbscissa::MeshPosition => x,
                        TableAbscissa::PinionAngle => {
                            let z = z_pinion.unwrap_or(1) as f64;
                            let s = x * z / std::f64::consts::TAU;
                            // Absorb round-off of an angle given as exactly 2 pi / z.
                            if (s - 1.0).abs() < 1e-9 {
                                1.0
                            } else {
                                s
                            }
                        }
                    };
                    points.push((s, k));
                    lines.push(line_no);
                }
            }
        }
        if abscissa.is_none() {
            return Err(tab(
                text.lines().count().max(1),
                "no header line ('s,k_n_per_m' or 'pinion_angle_rad,k_n_per_m')".into(),
            ));
        }
        if points.len() < 2 {
            return Err(tab(
                text.lines().count().max(1),
                format!("at least 2 data lines needed, found {}", points.len()),
            ));
        }
        let angle = abscissa == Some(TableAbscissa::PinionAngle);
        Self::build(&points, |i| ExcitationError::Table {
            source_name: source_name.to_string(),
            line: lines[i],
            message: String::new(),
        })
        .map_err(|e| match e {
            ExcitationError::Table {
                source_name,
                line,
                message,
            } if angle => ExcitationError::Table {
                source_name,
                line,
                message: format!(
                    "{message} (s = z_pinion angle / (2 pi); angles must lie in [0, 2 pi / z_pinion])"
                ),
            },
            other => other,
        })
    }

    /// Reads and parses a CSV file, see [`TableStiffness::from_csv_str`].
    pub fn from_csv_file(path: &Path, z_pinion: Option<u32>) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| ExcitationError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_csv_str(&text, &path.display().to_string(), z_pinion)
    }

    /// The table positions s (-).
    pub fn positions(&self) -> &[f64] {
        &self.s
    }

    /// The table stiffnesses (N/m).
    pub fn values(&self) -> &[f64] {
        &self.k
    }
}

impl MeshStiffnessModel for TableStiffness {
    fn stiffness_at(&self, s: f64) -> f64 {
        let s = wrap_unit(s);
        let n = self.s.len();
        // Number of knots at or before s.
        let count = self.s.partition_point(|&x| x <= s);
        let (x0, k0, x1, k1) = if count == 0 {
            (self.s[n - 1] - 1.0, self.k[n - 1], self.s[0], self.k[0])
        } else if count == n {
            (self.s[n - 1], self.k[n - 1], self.s[0] + 1.0, self.k[0])
        } else {
            let i = count - 1;
            (self.s[i], self.k[i], self.s[i + 1], self.k[i + 1])
        };
        let h = x1 - x0;
        if h <= 0.0 {
            return k1;
        }
        k0 + (k1 - k0) * (s - x0) / h
    }
    fn mean(&self) -> f64 {
        self.mean
    }
    fn max(&self) -> f64 {
        self.max
    }
    fn min(&self) -> f64 {
        self.min
    }
}

/// A mesh stiffness source (one per gear stage).
#[derive(Debug, Clone, PartialEq)]
pub enum MeshStiffness {
    /// Constant stiffness.
    Constant(ConstantStiffness),
    /// Rectangular wave from the contact ratio (also the ISO 6336-1 derived wave,
    /// see [`super::iso6336::IsoMeshStiffness::to_rectangular`]).
    Rectangular(RectangularStiffness),
    /// Potential-energy method from the gear geometry.
    PotentialEnergy(Box<PotentialEnergyStiffness>),
    /// User table (e.g. from an external contact analysis).
    Table(TableStiffness),
    /// Loaded tooth contact analysis at the stage's static load, tabulated over whole
    /// revolutions (period: the table's cycles, not 1); shared with the stage's
    /// transmission error.
    Ltca(Arc<RevolutionTable>),
}

impl MeshStiffnessModel for MeshStiffness {
    fn stiffness_at(&self, s: f64) -> f64 {
        match self {
            MeshStiffness::Constant(m) => m.stiffness_at(s),
            MeshStiffness::Rectangular(m) => m.stiffness_at(s),
            MeshStiffness::PotentialEnergy(m) => m.stiffness_at(s),
            MeshStiffness::Table(m) => m.stiffness_at(s),
            MeshStiffness::Ltca(m) => m.stiffness_at(s),
        }
    }
    fn mean(&self) -> f64 {
        match self {
            MeshStiffness::Constant(m) => m.mean(),
            MeshStiffness::Rectangular(m) => m.mean(),
            MeshStiffness::PotentialEnergy(m) => m.mean(),
            MeshStiffness::Table(m) => m.mean(),
            MeshStiffness::Ltca(m) => m.mean(),
        }
    }
    fn max(&self) -> f64 {
        match self {
            MeshStiffness::Constant(m) => m.max(),
            MeshStiffness::Rectangular(m) => m.max(),
            MeshStiffness::PotentialEnergy(m) => m.max(),
            MeshStiffness::Table(m) => m.max(),
            MeshStiffness::Ltca(m) => m.max(),
        }
    }
    fn min(&self) -> f64 {
        match self {
            MeshStiffness::Constant(m) => m.min(),
            MeshStiffness::Rectangular(m) => m.min(),
            MeshStiffness::PotentialEnergy(m) => m.min(),
            MeshStiffness::Table(m) => m.min(),
            MeshStiffness::Ltca(m) => m.min(),
        }
    }
}

/// Viscous mesh damping along the line of action (N s/m): c = 2 zeta sqrt(k_mean m_e), with the
/// equivalent mass of the torsional gear pair along the line of action
/// m_e = 1 / (r_bp^2 / J_p + r_bg^2 / J_g) (kg), from base radii r_b (m) and polar inertias J
/// (kg m^2). zeta (-) is typically 0.03-0.17 (Kahraman and Singh). This is the damping of the
/// torsional mesh mode of the pair alone, the common choice in gear dynamics.
pub fn mesh_damping(
    zeta: f64,
    k_mean_n_per_m: f64,
    base_radius_pinion_m: f64,
    inertia_pinion_kg_m2: f64,
    base_radius_gear_m: f64,
    inertia_gear_kg_m2: f64,
) -> Result<f64> {
    require_non_negative("damping_ratio", zeta)?;
    require_positive("k_mean_n_per_m", k_mean_n_per_m)?;
    require_positive("base_radius_pinion_m", base_radius_pinion_m)?;
    require_positive("inertia_pinion_kg_m2", inertia_pinion_kg_m2)?;
    require_positive("base_radius_gear_m", base_radius_gear_m)?;
    require_positive("inertia_gear_kg_m2", inertia_gear_kg_m2)?;
    let me = 1.0
        / (base_radius_pinion_m.powi(2) / inertia_pinion_kg_m2
            + base_radius_gear_m.powi(2) / inertia_gear_kg_m2);
    Ok(2.0 * zeta * (k_mean_n_per_m * me).sqrt())
}

#[cfg(test)]
mod tests {
    use super::floor_fast;

    #[test]
    fn floor_fast_is_floor_bit_for_bit() {
        let mut x = -3.7e15_f64;
        let mut cases = vec![
            0.0,
            -0.0,
            0.3,
            -0.3,
            1.0,
            -1.0,
            0.999_999_999_999_999_9,
            -1e-300,
            2.5,
            -2.5,
            4.4e15,
            -4.4e15,
            4.6e15,
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN_POSITIVE,
            12345.678_9,
            -98765.4321,
        ];
        for _ in 0..2000 {
            x = x * -0.731 + 0.173;
            cases.push(x);
            cases.push(x.fract());
        }
        for &c in &cases {
            assert_eq!(floor_fast(c).to_bits(), c.floor().to_bits(), "{c:e}");
        }
        assert!(floor_fast(f64::NAN).is_nan());
    }
}
