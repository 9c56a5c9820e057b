//! Static transmission error over one mesh cycle (seed Section 5.2): quasi-static solves at
//! positions through the cycle, each with the mesh stiffness of that position.

use super::statics::solve_with_mesh_stiffness;
use crate::assembly::Assembly;
use crate::error::Result;
use crate::model::System;
use serde::Serialize;

/// STE of one stage sampled over one of its mesh cycles.
#[derive(Debug, Clone, Serialize)]
pub struct SteCurve {
    /// Stage (mesh) name.
    pub stage: String,
    /// Position in this stage's mesh cycle, 0..1 (fraction of a base pitch).
    pub position: Vec<f64>,
    /// Input shaft angle at each position (rad).
    pub input_angle_rad: Vec<f64>,
    /// This stage's mesh stiffness at each position (N/m).
    pub stiffness_n_per_m: Vec<f64>,
    /// Static transmission error = mesh deflection along the line of action (m).
    pub ste_m: Vec<f64>,
    /// Mesh force at each position (N).
    pub force_n: Vec<f64>,
    /// Peak-to-peak STE (m).
    pub peak_to_peak_m: f64,
    /// Mean STE (m).
    pub mean_m: f64,
}

/// Samples the STE of mesh `stage` at `samples` positions over one of its cycles.
/// `cycles_per_input_rev[i]` is the number of mesh cycles of mesh i per input revolution
/// (z_pinion1 for stage 1); `k_at(i, s)` is mesh i's stiffness (N/m) at position s.
pub fn over_cycle(
    sys: &System,
    asm: &Assembly,
    stage: usize,
    cycles_per_input_rev: &[f64],
    k_at: &dyn Fn(usize, f64) -> f64,
    samples: usize,
) -> Result<SteCurve> {
    let samples = samples.max(2);
    let mut c = SteCurve {
        stage: asm.meshes[stage].name.clone(),
        position: Vec::with_capacity(samples),
        input_angle_rad: Vec::with_capacity(samples),
        stiffness_n_per_m: Vec::with_capacity(samples),
        ste_m: Vec::with_capacity(samples),
        force_n: Vec::with_capacity(samples),
        peak_to_peak_m: 0.0,
        mean_m: 0.0,
    };
    for j in 0..samples {
        let s = j as f64 / samples as f64;
        let phi = 2.0 * std::f64::consts::PI * s / cycles_per_input_rev[stage];
        let k: Vec<f64> = (0..asm.meshes.len())
            .map(|i| {
                k_at(
                    i,
                    cycles_per_input_rev[i] * phi / (2.0 * std::f64::consts::PI),
                )
            })
            .collect();
        let r = solve_with_mesh_stiffness(sys, asm, &k)?;
        c.position.push(s);
        c.input_angle_rad.push(phi);
        c.stiffness_n_per_m.push(k[stage]);
        c.ste_m.push(r.mesh_deflection_m[stage]);
        c.force_n.push(r.mesh_forces_n[stage]);
    }
    let (lo, hi) = c
        .ste_m
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    c.peak_to_peak_m = hi - lo;
    c.mean_m = c.ste_m.iter().sum::<f64>() / samples as f64;
    Ok(c)
}
