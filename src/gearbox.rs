//! The two-stage gearbox as one object: configuration -> system -> assembled matrices, and
//! the analyses on it. This is the entry point of the CLI and of library users.

use crate::assembly::Assembly;
use crate::config::Config;
use crate::error::Result;
use crate::model::System;
use crate::solve::{modal, statics, ste};

/// A built gearbox model.
#[derive(Debug, Clone)]
pub struct Gearbox {
    /// The configuration it was built from.
    pub config: Config,
    /// The general system.
    pub system: System,
    /// Its assembled matrices.
    pub assembly: Assembly,
}

impl Gearbox {
    /// Validates `config` and assembles the model.
    pub fn new(config: &Config) -> Result<Gearbox> {
        let system = config.build_system()?;
        let assembly = Assembly::new(&system)?;
        Ok(Gearbox {
            config: config.clone(),
            system,
            assembly,
        })
    }

    /// The paper's system (all defaults).
    pub fn paper() -> Gearbox {
        Gearbox::new(&Config::default()).expect("the default configuration is valid")
    }

    /// Static solution under the operating load, mean mesh stiffness.
    pub fn statics(&self) -> Result<statics::StaticResult> {
        statics::solve(&self.system, &self.assembly)
    }

    /// All elastic modes.
    pub fn modes(&self) -> Result<modal::ModalResult> {
        modal::solve(&self.system, &self.assembly)
    }

    /// Mesh cycles of each stage per input revolution: z_p1 and z_p2 z_p1 / z_g1.
    pub fn mesh_cycles_per_input_rev(&self) -> [f64; 2] {
        let g = &self.config.gear;
        let (zp1, zg1, zp2) = (
            g.pinion1.teeth as f64,
            g.gear1.teeth as f64,
            g.pinion2.teeth as f64,
        );
        [zp1, zp2 * zp1 / zg1]
    }

    /// Static transmission error of `stage` (0 or 1) over one of its mesh cycles.
    pub fn ste(&self, stage: usize, samples: usize) -> Result<ste::SteCurve> {
        let eps = [
            self.config.stage_geometry(0).contact_ratio,
            self.config.stage_geometry(1).contact_ratio,
        ];
        let k_at = |i: usize, s: f64| self.config.stage_by_index(i).stiffness_at(eps[i], s);
        ste::over_cycle(
            &self.system,
            &self.assembly,
            stage,
            &self.mesh_cycles_per_input_rev(),
            &k_at,
            samples,
        )
    }
}
