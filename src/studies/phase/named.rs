//! The phase angle study between two named meshes of a system file: the two meshes share a
//! shaft S, and the study turns the other shaft of the second mesh about S (its `angle_deg`,
//! the shaft placed `from` S), every shaft placed from it moving along.
//!
//! The angle is the paper's beta generalised through the lines of action: beta =
//! a_2 - a_1 + 90 deg (mod 360) with a_i the mesh direction angles (docs/systems.md); the
//! paper layout's alpha and beta - 90 deg + alpha give back its beta. A system file places
//! its shafts in the housing plane only (gear positions run along each shaft from its own
//! first end), so whether gears of shafts that do not mesh clear each other at an angle is
//! not known to the model and not checked: choose the angles with the drawing at hand.

use super::{PhaseCase, PhaseStudy};
use crate::config::Config;
use crate::dynamics::{run, RunOptions};
use crate::error::{Error, Result};
use crate::gearbox::Gearbox;
use rayon::prelude::*;

/// beta = a_2 - a_1 + 90 deg of the meshes `i`, `j` of `gb`, in [0, 360) deg.
fn beta_deg(gb: &Gearbox, i: usize, j: usize) -> f64 {
    let m = &gb.system.meshes;
    ((m[j].direction_rad - m[i].direction_rad).to_degrees() + 90.0).rem_euclid(360.0)
}

/// The study on the system file `base` for the meshes `meshes` (names) at the angles `betas`
/// (deg); with `dynamics = Some((transient, record))` (s) a run per angle.
pub fn study(
    base: &Config,
    meshes: [&str; 2],
    betas: &[f64],
    dynamics: Option<(f64, f64)>,
) -> Result<PhaseStudy> {
    let gb = Gearbox::new(base)?;
    let value = format!("{},{}", meshes[0], meshes[1]);
    let i = gb.mesh_index("--meshes", meshes[0])?;
    let j = gb.mesh_index("--meshes", meshes[1])?;
    if i == j {
        return Err(Error::invalid(
            "--meshes",
            &value,
            "two different meshes: the angle between their lines of action",
        ));
    }
    let sys = &gb.system;
    let shafts_of = |k: usize| {
        let m = &sys.meshes[k];
        [sys.gears[m.pinion].at.shaft, sys.gears[m.gear].at.shaft]
    };
    let (si, sj) = (shafts_of(i), shafts_of(j));
    let Some(&shared) = si.iter().find(|s| sj.contains(s)) else {
        return Err(Error::invalid(
            "--meshes",
            &value,
            "the two meshes share no shaft: the phase angle is the angle between two meshes about the shaft they share",
        ));
    };
    let moved = if sj[0] == shared { sj[1] } else { sj[0] };
    let shared_name = &sys.shafts[shared].name;
    let item = &base.shafts[moved];
    let angle0 = match (&item.from, item.angle_deg) {
        (Some(f), Some(a)) if f == shared_name => a,
        _ => {
            return Err(Error::invalid(
                "--meshes",
                &value,
                format!(
                    "the study turns shaft {:?} about shaft {shared_name:?}: it must be placed with from = {shared_name:?} and angle_deg ({}.from)",
                    item.name, item.key
                ),
            ))
        }
    };
    let beta0 = beta_deg(&gb, i, j);
    let cases: Vec<Result<PhaseCase>> = betas
        .par_iter()
        .map(|&b| {
            let mut c = base.clone();
            c.shafts[moved].angle_deg = Some(angle0 + (beta0 - b));
            let g = Gearbox::new(&c)?;
            let got = beta_deg(&g, i, j);
            let miss = (got - b + 180.0).rem_euclid(360.0) - 180.0;
            if miss.abs() > 1e-6 {
                return Err(Error::invalid(
                    "--meshes",
                    &value,
                    format!(
                        "turning shaft {:?} gives beta = {got} deg instead of {b} deg: mesh {:?} moves with it (place its shafts from {shared_name:?})",
                        item.name, meshes[0]
                    ),
                ));
            }
            let st = g.statics()?;
            let (mut mx, mut fl) = (None, None);
            if let Some((tr, rec)) = dynamics {
                let r = run(
                    &g,
                    &RunOptions {
                        duration_s: tr + rec,
                        discard_s: tr,
                        record_every: 1,
                    },
                    None,
                )?;
                let s = |k: usize| r.stages[k].mesh_force_n;
                mx = Some([s(i).max, s(j).max]);
                fl = Some([
                    (s(i).max - s(i).min) / s(i).mean,
                    (s(j).max - s(j).min) / s(j).mean,
                ]);
            }
            Ok(PhaseCase {
                beta_deg: b,
                intermediate_max_deflection_m: st.shafts[shared].max_deflection_m,
                node: st.shafts[shared].node,
                mesh_max_n: mx,
                fluctuation: fl,
            })
        })
        .collect();
    let kept: Vec<PhaseCase> = cases.into_iter().collect::<Result<_>>()?;
    let mut s = super::summarise(base, kept);
    s.meshes = vec![meshes[0].to_string(), meshes[1].to_string()];
    s.shaft = shared_name.clone();
    s.moved_shaft = Some(item.name.clone());
    s.file_beta_deg = Some(beta0);
    Ok(s)
}
