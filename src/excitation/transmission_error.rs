//! Static transmission error excitation as harmonics of the mesh frequency, or tabulated over
//! whole revolutions.
//!
//! e(s) = sum_k A_k sin(2 pi k s + phi_k), k = 1..n, with s the mesh-cycle position (-, see
//! [`super::mesh_stiffness`]), amplitudes A_k in m along the line of action and phases phi_k in
//! rad. The paper gives no amplitude: a few micrometres at the mesh frequency and its harmonics
//! is typical of precision spur gears, so it is always an explicit input. The `ltca` mesh
//! model replaces the harmonics by the table of its tooth contact analysis
//! ([`TransmissionError::from_table`]).

use super::error::{require_finite, require_non_negative, ExcitationError, Result};
use super::revolution_table::RevolutionTable;
use std::sync::Arc;

/// Harmonic transmission error, allocation-free to evaluate.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TransmissionError {
    /// A_k (m), index k - 1.
    amplitudes: Vec<f64>,
    /// phi_k (rad), index k - 1.
    phases: Vec<f64>,
    /// [k, A_k, phi_k] of the harmonics of non-zero amplitude, the terms e(s) sums: a
    /// harmonic of zero amplitude adds exactly zero (the FMU carries three harmonics per
    /// stage, usually with only the first one set)
    terms: Vec<[f64; 3]>,
    /// [`Self::amplitude_bound`] (m)
    bound: f64,
    /// Tabulated e(s) over revolutions; when present it replaces the harmonics.
    table: Option<Arc<RevolutionTable>>,
}

impl TransmissionError {
    /// From amplitudes A_k (m, finite, >= 0) and phases phi_k (rad, finite) of harmonics
    /// k = 1, 2, ... (index 0 is the mesh frequency); both slices of equal length.
    pub fn new(amplitudes_m: &[f64], phases_rad: &[f64]) -> Result<Self> {
        if amplitudes_m.len() != phases_rad.len() {
            return Err(ExcitationError::invalid(
                "transmission_error.phases_rad.len",
                phases_rad.len(),
                format!("must equal amplitudes_m.len = {}", amplitudes_m.len()),
            ));
        }
        for (i, (&a, &p)) in amplitudes_m.iter().zip(phases_rad).enumerate() {
            require_non_negative(&format!("transmission_error.amplitudes_m[{i}]"), a)?;
            require_finite(&format!("transmission_error.phases_rad[{i}]"), p)?;
        }
        let terms = amplitudes_m
            .iter()
            .zip(phases_rad)
            .enumerate()
            .filter(|(_, (&a, _))| a != 0.0)
            .map(|(i, (&a, &p))| [(i + 1) as f64, a, p])
            .collect();
        Ok(TransmissionError {
            amplitudes: amplitudes_m.to_vec(),
            phases: phases_rad.to_vec(),
            terms,
            bound: amplitudes_m.iter().sum(),
            table: None,
        })
    }

    /// e(s) from the TE column of a revolution table (no harmonics).
    pub fn from_table(table: Arc<RevolutionTable>) -> Self {
        TransmissionError {
            bound: table.te_bound(),
            table: Some(table),
            ..Self::default()
        }
    }

    /// The revolution table, when e(s) is tabulated.
    pub fn table(&self) -> Option<&RevolutionTable> {
        self.table.as_deref()
    }

    /// No transmission error (e = 0).
    pub fn zero() -> Self {
        Self::default()
    }

    /// Number of harmonics (-).
    pub fn harmonics(&self) -> usize {
        self.amplitudes.len()
    }

    /// Amplitudes A_k (m).
    pub fn amplitudes(&self) -> &[f64] {
        &self.amplitudes
    }

    /// Phases phi_k (rad).
    pub fn phases(&self) -> &[f64] {
        &self.phases
    }

    /// e(s) (m) at mesh-cycle position `s` (-).
    pub fn value_at(&self, s: f64) -> f64 {
        if let Some(t) = &self.table {
            return t.te_at(s);
        }
        let w = std::f64::consts::TAU * s;
        let mut e = -0.0;
        for &[k, a, p] in &self.terms {
            e += a * (k * w + p).sin();
        }
        e
    }

    /// de/ds (m per mesh cycle) at `s`; the time derivative is de/ds * ds/dt with
    /// ds/dt = z_pinion * pinion speed (rad/s) / (2 pi).
    pub fn slope_at(&self, s: f64) -> f64 {
        if let Some(t) = &self.table {
            return t.te_slope_at(s);
        }
        let w = std::f64::consts::TAU * s;
        self.amplitudes
            .iter()
            .zip(&self.phases)
            .enumerate()
            .map(|(i, (&a, &p))| {
                let k = (i + 1) as f64;
                a * std::f64::consts::TAU * k * (k * w + p).cos()
            })
            .sum()
    }

    /// Upper bound of |e| (m): sum of the amplitudes (the largest |e| sample of a table).
    /// For the harmonics it bounds the computed e(s) too: each term's magnitude is at most
    /// its amplitude and the sums round monotonically in the same order.
    pub fn amplitude_bound(&self) -> f64 {
        self.bound
    }
}
