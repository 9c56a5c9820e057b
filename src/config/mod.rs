//! The user-facing configuration of the two-stage gearbox: one TOML file whose `Default` is
//! the paper's system (Tables 1-3, docs/model.md), validated when the system is built.
//!
//! - [`docs`]: one documentation line (with unit) per key, and the commented default file;
//! - [`names`]: the FMU variable names accepted as keys, and "did you mean";
//! - [`overrides`]: loading a file and `--set key=value` overrides with clear errors;
//! - [`validate`]: validation with key names: the model's parameters, the simulation settings;
//! - [`build`]: the [`crate::model::System`] the configuration describes.

pub mod build;
pub mod docs;
pub mod item_docs;
pub mod item_system;
pub mod items;
pub mod ltca;
pub mod mesh_phase;
pub mod names;
pub mod overrides;
pub mod validate;

use crate::dynamics::contact::recommended_backlash_m;
pub use crate::dynamics::contact::ContactModel;
pub use crate::excitation::ltca::ManufacturingErrors;
use crate::model::Formulation;
pub use ltca::ReliefConfig;
use serde::{Deserialize, Serialize};

/// The whole configuration. Every length in m, mass in kg, stiffness in N/m, angle in deg
/// where the key says `_deg`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    /// Shafts: material, element formulation, stiffness factor, and the three shafts.
    pub shaft: ShaftsConfig,
    /// Gear data common to both stages and the four gears.
    pub gear: GearsConfig,
    /// Gear meshes: phase angle and per-stage mesh stiffness.
    pub mesh: MeshesConfig,
    /// Ball bearings (the same six).
    pub bearing: BearingConfig,
    /// Rayleigh damping.
    pub damping: DampingConfig,
    /// Torsional boundary.
    pub boundary: BoundaryConfig,
    /// Operating point.
    pub load: LoadConfig,
    /// Time integration.
    pub simulation: SimulationConfig,
    /// System file: shafts (none = the paper layout of `[shaft]`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub shafts: Vec<items::ShaftItem>,
    /// System file: gears.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub gears: Vec<items::GearItem>,
    /// System file: gear meshes.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub meshes: Vec<items::MeshItem>,
    /// System file: bearings.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub bearings: Vec<items::BearingItem>,
    /// System file: couplings.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub couplings: Vec<items::CouplingItem>,
    /// System file: the driven and the loaded end.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub drive: Option<items::DriveItem>,
}

/// Shaft material and modelling options (Table 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ShaftsConfig {
    /// Element formulation: "paper" or "timoshenko".
    pub formulation: Formulation,
    /// Young's modulus E (Pa): bending stiffness of the Timoshenko element.
    pub youngs_modulus_pa: f64,
    /// Shear modulus G (Pa).
    pub shear_modulus_pa: f64,
    /// Density (kg/m^3).
    pub density_kg_m3: f64,
    /// Shear coefficient kappa of GA/(kappa l): 10/9 for a solid circle.
    pub shear_coefficient: f64,
    /// Shaft stiffness factor (the paper's 0.25k ... 10k; 1 = nominal).
    pub stiffness_factor: f64,
    /// Rigid shafts (Table 6): multiplies shaft stiffness by `rigid_factor`.
    pub rigid: bool,
    /// Stiffness multiplier of the rigid-shaft model.
    pub rigid_factor: f64,
    /// Input shaft.
    pub input: ShaftConfig,
    /// Intermediate shaft.
    pub intermediate: ShaftConfig,
    /// Output shaft.
    pub output: ShaftConfig,
}

/// One shaft.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftConfig {
    /// Length (m).
    pub length_m: f64,
    /// Radius (m).
    pub radius_m: f64,
    /// Number of equal elements.
    pub elements: usize,
    /// Local 1-based nodes of the two bearings.
    pub bearing_nodes: [usize; 2],
}

impl Default for ShaftsConfig {
    fn default() -> Self {
        ShaftsConfig {
            formulation: Formulation::Paper,
            youngs_modulus_pa: 2.08e11,
            shear_modulus_pa: 8e10,
            density_kg_m3: 7850.0,
            shear_coefficient: 10.0 / 9.0,
            stiffness_factor: 1.0,
            rigid: false,
            rigid_factor: 1e3,
            input: ShaftConfig {
                length_m: 0.24,
                radius_m: 0.0125,
                elements: 12,
                bearing_nodes: [1, 13],
            },
            intermediate: ShaftConfig {
                length_m: 0.16,
                radius_m: 0.0125,
                elements: 8,
                bearing_nodes: [1, 9],
            },
            output: ShaftConfig {
                length_m: 0.18,
                radius_m: 0.0125,
                elements: 9,
                bearing_nodes: [1, 10],
            },
        }
    }
}

/// Gear data (Table 2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GearsConfig {
    /// Module m (m).
    pub module_m: f64,
    /// Pressure angle alpha (deg).
    pub pressure_angle_deg: f64,
    /// Face width b (m).
    pub face_width_m: f64,
    /// Addendum coefficient h_a* (addendum = h_a* m).
    pub addendum_coefficient: f64,
    /// Dedendum coefficient h_f* (dedendum = h_f* m).
    pub dedendum_coefficient: f64,
    /// Root fillet radius coefficient rho_f* of the basic rack (fillet = rho_f* m).
    pub root_fillet_coefficient: f64,
    /// Young's modulus of the gears (Pa), potential-energy mesh stiffness.
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio of the gears (-), potential-energy mesh stiffness.
    pub poisson_ratio: f64,
    /// First-stage pinion (input shaft).
    pub pinion1: GearConfig,
    /// First-stage gear (intermediate shaft).
    pub gear1: GearConfig,
    /// Second-stage pinion (intermediate shaft).
    pub pinion2: GearConfig,
    /// Second-stage gear (output shaft).
    pub gear2: GearConfig,
}

/// One gear.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearConfig {
    /// Number of teeth.
    pub teeth: u32,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Polar moment of inertia (kg m^2).
    pub polar_inertia_kg_m2: f64,
    /// Diametral moment of inertia (kg m^2), Timoshenko element only.
    pub diametral_inertia_kg_m2: f64,
    /// Local 1-based node on its shaft.
    pub node: usize,
    /// Tip relief (`ltca` mesh model); default none.
    #[serde(default)]
    pub tip_relief: ReliefConfig,
    /// Root relief (`ltca` mesh model); default none.
    #[serde(default)]
    pub root_relief: ReliefConfig,
    /// Manufacturing errors (`ltca` mesh model); default none.
    #[serde(default)]
    pub errors: ManufacturingErrors,
}

impl Default for GearsConfig {
    fn default() -> Self {
        let g = |teeth, mass_kg, polar_inertia_kg_m2: f64, node| GearConfig {
            teeth,
            mass_kg,
            polar_inertia_kg_m2,
            diametral_inertia_kg_m2: polar_inertia_kg_m2 / 2.0,
            node,
            tip_relief: ReliefConfig::default(),
            root_relief: ReliefConfig::default(),
            errors: ManufacturingErrors::default(),
        };
        GearsConfig {
            module_m: 1.5e-3,
            pressure_angle_deg: 20.0,
            face_width_m: 0.012,
            addendum_coefficient: 1.0,
            dedendum_coefficient: 1.25,
            root_fillet_coefficient: 0.38,
            youngs_modulus_pa: 2.1e11,
            poisson_ratio: 0.3,
            pinion1: g(36, 0.16, 2e-4, 7),
            gear1: g(90, 1.3, 3.04e-3, 3),
            pinion2: g(29, 0.09, 1e-4, 7),
            gear2: g(100, 1.6, 8.71e-3, 7),
        }
    }
}

/// Mesh stiffness model of a stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeshModel {
    /// Constant stiffness equal to `stiffness_n_per_m`.
    Constant,
    /// Rectangular wave: double contact for the fraction eps - 1 of each mesh cycle, with
    /// mean `stiffness_n_per_m` and double/single ratio `stiffness_ratio`.
    Rectangular,
    /// ISO 6336-1 method B: rectangular wave with single-pair stiffness c' b and mean
    /// c_gamma_alpha b from the gear data.
    Iso6336,
    /// Potential-energy method (bending, shear, axial, Hertz, Sainsot fillet foundation)
    /// from the gear geometry.
    PotentialEnergy,
    /// Table read from the CSV file `table_file` (s or pinion angle -> N/m).
    Table,
    /// Loaded tooth contact analysis at the stage's static load, with the profile
    /// modifications and manufacturing errors of its two gears: secant mesh stiffness and
    /// unloaded transmission error over the gear revolutions they repeat in. Replaces
    /// `te_amplitudes_m` and `te_phases_deg`.
    Ltca,
}

/// Gear meshes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeshesConfig {
    /// Two-stage phase angle beta (deg), 54..=306: alpha_2 = beta - 90 deg + alpha.
    pub phase_angle_deg: f64,
    /// First stage.
    pub stage1: StageConfig,
    /// Second stage.
    pub stage2: StageConfig,
}

/// One stage's mesh stiffness.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StageConfig {
    /// Mesh stiffness model.
    pub model: MeshModel,
    /// Mean mesh stiffness (N/m).
    pub stiffness_n_per_m: f64,
    /// Double-contact / single-contact stiffness ratio (rectangular model).
    pub stiffness_ratio: f64,
    /// Single-contact stiffness (N/m), rectangular model; with `double_stiffness_n_per_m`
    /// both > 0 they replace the mean and ratio; 0 = from mean and ratio.
    pub single_stiffness_n_per_m: f64,
    /// Double-contact stiffness (N/m), rectangular model; 0 = from mean and ratio.
    pub double_stiffness_n_per_m: f64,
    /// Contact ratio; 0 = from the gear geometry.
    pub contact_ratio: f64,
    /// CSV file of the table model (columns `s,k_n_per_m` or `pinion_angle_rad,k_n_per_m`).
    pub table_file: String,
    /// Mesh phase: position in the mesh cycle at zero pinion angle (fraction of a cycle).
    pub phase_cycles: f64,
    /// Mesh damping ratio zeta of the pair's torsional mesh mode (-); 0 = none.
    pub damping_ratio: f64,
    /// Transmission error amplitudes of the mesh harmonics 1, 2, ... (m).
    pub te_amplitudes_m: Vec<f64>,
    /// Transmission error phases of those harmonics (deg).
    pub te_phases_deg: Vec<f64>,
    /// Tooth contact in the dynamics: "backlash" (drive flank, free flight inside the
    /// backlash, back flank beyond it), "single_flank" (the teeth separate and never meet
    /// the back flank) or "linear" (the paper's spring that also pulls).
    pub contact: ContactModel,
    /// Normal backlash along the line of action (m). Default: the ISO/TR 10064-2 minimum
    /// for the default gears, 2/3 (0.06 + 0.0005 a + 0.03 m_n) mm. From a circumferential
    /// backlash j_t on the pitch circle: j_n = j_t cos(alpha).
    pub backlash_m: f64,
    /// Back-flank mesh stiffness over drive-flank mesh stiffness (-), > 0: 1 for symmetric
    /// teeth (the same stiffness curve, traversed the other way, see the model guide).
    pub back_flank_stiffness_ratio: f64,
}

impl Default for StageConfig {
    fn default() -> Self {
        StageConfig {
            model: MeshModel::Rectangular,
            stiffness_n_per_m: 2.4e8,
            stiffness_ratio: 1.8,
            single_stiffness_n_per_m: 0.0,
            double_stiffness_n_per_m: 0.0,
            contact_ratio: 0.0,
            table_file: String::new(),
            phase_cycles: 0.0,
            damping_ratio: 0.0,
            te_amplitudes_m: vec![2e-6],
            te_phases_deg: vec![0.0],
            contact: ContactModel::Backlash,
            backlash_m: recommended_backlash_m(1.5e-3, 1.5e-3 * (36.0 + 90.0) / 2.0),
            back_flank_stiffness_ratio: 1.0,
        }
    }
}

impl Default for MeshesConfig {
    fn default() -> Self {
        MeshesConfig {
            phase_angle_deg: 180.0,
            stage1: StageConfig {
                backlash_m: recommended_backlash_m(1.5e-3, 1.5e-3 * (36.0 + 90.0) / 2.0),
                ..StageConfig::default()
            },
            stage2: StageConfig {
                backlash_m: recommended_backlash_m(1.5e-3, 1.5e-3 * (29.0 + 100.0) / 2.0),
                ..StageConfig::default()
            },
        }
    }
}

/// Ball bearings (Table 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BearingConfig {
    /// Static stiffness k_bs (N/m): mean of the even (8.95e8) and odd (8.21e8) loading values.
    pub stiffness_n_per_m: f64,
    /// Stiffness fluctuation amplitude k_a (N/m): half their difference.
    pub fluctuation_n_per_m: f64,
    /// Number of balls Z.
    pub balls: u32,
    /// Ball diameter d (m).
    pub ball_diameter_m: f64,
    /// Pitch diameter D (m).
    pub pitch_diameter_m: f64,
    /// Initial phase of the stiffness fluctuation (deg).
    pub phase_deg: f64,
}

impl Default for BearingConfig {
    fn default() -> Self {
        BearingConfig {
            stiffness_n_per_m: 8.58e8,
            fluctuation_n_per_m: 3.7e7,
            balls: 8,
            ball_diameter_m: 8.7e-3,
            pitch_diameter_m: 37.65e-3,
            phase_deg: 0.0,
        }
    }
}

/// How the Rayleigh coefficients are given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DampingMode {
    /// alpha and beta given directly.
    Coefficients,
    /// From two (frequency, damping ratio) pairs.
    Ratios,
}

/// Rayleigh damping C = alpha M + beta K.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DampingConfig {
    /// "coefficients" or "ratios".
    pub mode: DampingMode,
    /// alpha (1/s), mode "coefficients".
    pub alpha_per_s: f64,
    /// beta (s), mode "coefficients".
    pub beta_s: f64,
    /// First frequency (Hz), mode "ratios".
    pub f1_hz: f64,
    /// Damping ratio at f1.
    pub zeta1: f64,
    /// Second frequency (Hz), mode "ratios".
    pub f2_hz: f64,
    /// Damping ratio at f2.
    pub zeta2: f64,
}

impl Default for DampingConfig {
    fn default() -> Self {
        DampingConfig {
            mode: DampingMode::Ratios,
            alpha_per_s: 0.0,
            beta_s: 0.0,
            f1_hz: 100.0,
            zeta1: 0.02,
            f2_hz: 5000.0,
            zeta2: 0.02,
        }
    }
}

/// Torsional boundary condition of the gear train.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TorsionBoundary {
    /// No torsional support: one rigid-body rotation.
    Free,
    /// Input end (input node 1) held.
    InputHeld,
    /// Output end (last output node) held: the paper's 95-DOF model.
    OutputHeld,
    /// Both ends held.
    BothHeld,
    /// Motor inertia at the input end and load inertia at the output end, torsion free.
    Inertias,
}

/// Torsional boundary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BoundaryConfig {
    /// "free", "input_held", "output_held", "both_held" or "inertias".
    pub torsion: TorsionBoundary,
    /// Motor rotor inertia at the input end (kg m^2), boundary "inertias".
    pub motor_inertia_kg_m2: f64,
    /// Load inertia at the output end (kg m^2), boundary "inertias".
    pub load_inertia_kg_m2: f64,
}

impl Default for BoundaryConfig {
    fn default() -> Self {
        BoundaryConfig {
            torsion: TorsionBoundary::OutputHeld,
            motor_inertia_kg_m2: 5e-3,
            load_inertia_kg_m2: 0.5,
        }
    }
}

/// Operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LoadConfig {
    /// Output (load) torque (N m); the input torque balances it through the ratio.
    pub output_torque_n_m: f64,
    /// Input shaft speed (rpm).
    pub input_speed_rpm: f64,
}

impl Default for LoadConfig {
    fn default() -> Self {
        LoadConfig {
            output_torque_n_m: 100.0,
            input_speed_rpm: 500.0,
        }
    }
}

/// How the gearbox is driven in a time simulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Drive {
    /// Input speed prescribed (nominal rotation at `load.input_speed_rpm`), the boundary's
    /// static torques acting: the paper's case.
    Speed,
    /// Input torque and load torque applied, the rigid rotation integrated (needs
    /// `boundary.torsion` = "free" or "inertias").
    Torque,
}

impl Drive {
    /// Every drive, in the order of its code (the FMU's Integer parameter `drive`).
    pub const ALL: [Drive; 2] = [Drive::Speed, Drive::Torque];

    /// The name in the configuration file (`simulation.drive`).
    pub fn name(self) -> &'static str {
        match self {
            Drive::Speed => "speed",
            Drive::Torque => "torque",
        }
    }

    /// The code of the FMU's Integer parameter `drive`: 1 = speed, 2 = torque.
    pub fn code(self) -> i32 {
        match self {
            Drive::Speed => 1,
            Drive::Torque => 2,
        }
    }

    /// The drive of FMU code `code`, if it is one.
    pub fn from_code(code: i32) -> Option<Drive> {
        Self::ALL.into_iter().find(|d| d.code() == code)
    }

    /// The codes and their drives in words, as the FMU documents them: `1 = speed, 2 = torque`.
    pub fn codes_text() -> String {
        Self::ALL
            .iter()
            .map(|d| format!("{} = {}", d.code(), d.name()))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// Model reduction for time stepping.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Reduction {
    /// The full model (banded fast path).
    None,
    /// Modal truncation with static correction: `reduction_modes` modes of (K0, M) plus one
    /// static shape per mesh and bearing spring.
    Modal,
}

/// Time integration (Newmark) and the simulated window.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimulationConfig {
    /// "speed" or "torque".
    pub drive: Drive,
    /// Newmark time step (s); 0 (the default) = chosen from the run's highest input speed and
    /// the torsion boundary when the gearbox is built ([`auto_time_step`]: 5e-6 s with the
    /// input end held, 2.5e-6 s with any other boundary, halved until mesh harmonic 4 of the
    /// faster stage has 30 steps per period: force maxima converged to 1 %).
    pub time_step_s: f64,
    /// Simulated duration (s).
    pub duration_s: f64,
    /// Initial transient excluded from the statistics (s).
    pub discard_s: f64,
    /// Newmark beta (-), 0 < beta <= 0.5.
    pub newmark_beta: f64,
    /// Newmark gamma (-), >= 0.5.
    pub newmark_gamma: f64,
    /// Model reduction for time stepping: "none" or "modal".
    pub reduction: Reduction,
    /// Modes kept by the modal reduction (plus one static shape per spring), >= 1.
    pub reduction_modes: usize,
}

impl Default for SimulationConfig {
    fn default() -> Self {
        SimulationConfig {
            drive: Drive::Speed,
            time_step_s: 0.0,
            duration_s: 1.2,
            discard_s: 0.2,
            newmark_beta: 0.25,
            newmark_gamma: 0.5,
            reduction: Reduction::None,
            reduction_modes: 40,
        }
    }
}

/// Largest internal step the automatic choice takes with the input end held in torsion (s),
/// the command line's system and the FMU's: at 500 rpm its force maxima are within 0.64 % of
/// those at 6.25e-7 s, and move by less than 1 % when the step is halved (docs/model.md).
pub const AUTO_TIME_STEP_MAX_INPUT_HELD_S: f64 = 5e-6;
/// Largest internal step the automatic choice takes with every other torsion boundary (s):
/// with the output end held (the paper's system) 5e-6 s leaves the stage-1 maximum at 500 rpm
/// 1.5 % under its converged value (the lateral mesh-coupled modes near 10 kHz), 2.5e-6 s
/// 0.45 %; the free, both-held and inertia boundaries were not measured and take the finer
/// step.
pub const AUTO_TIME_STEP_MAX_S: f64 = 2.5e-6;

/// The ceiling of the automatic step for the torsion boundary `torsion` (s):
/// [`AUTO_TIME_STEP_MAX_INPUT_HELD_S`] with the input end held, else [`AUTO_TIME_STEP_MAX_S`].
pub fn auto_time_step_max(torsion: TorsionBoundary) -> f64 {
    match torsion {
        TorsionBoundary::InputHeld => AUTO_TIME_STEP_MAX_INPUT_HELD_S,
        TorsionBoundary::Free
        | TorsionBoundary::OutputHeld
        | TorsionBoundary::BothHeld
        | TorsionBoundary::Inertias => AUTO_TIME_STEP_MAX_S,
    }
}
/// Steps per period of mesh harmonic [`AUTO_HARMONIC`] of the faster stage that the
/// automatic choice gives at least (-): impacts at high speed are then resolved.
pub const AUTO_STEPS_PER_PERIOD: f64 = 30.0;
/// Mesh harmonic the automatic choice resolves (-).
pub const AUTO_HARMONIC: f64 = 4.0;

/// The automatic internal step (`simulation.time_step_s = 0`) for a run whose fastest mesh
/// runs at `mesh_hz` (Hz) with torsion boundary `torsion`: the largest 5e-6 s / 2^k
/// (k = 0, 1, ...) that is at most [`auto_time_step_max`] of the boundary and at most
/// 1 / ([`AUTO_STEPS_PER_PERIOD`] [`AUTO_HARMONIC`] `mesh_hz`). In the paper's gearbox the
/// faster stage is stage 1 (36 pinion teeth, so mesh harmonic 4 is at 2.4 Hz per rpm): with the
/// input end held 5e-6 s up to 2777.8 rpm, with any other boundary 2.5e-6 s there; 2.5e-6 s up
/// to 5555.6 rpm, 1.25e-6 s up to 11111 rpm (1 / (30 * 2.4 Hz/rpm * step)) with every boundary.
pub fn auto_time_step(mesh_hz: f64, torsion: TorsionBoundary) -> f64 {
    let limit = if mesh_hz > 0.0 && mesh_hz.is_finite() {
        1.0 / (AUTO_STEPS_PER_PERIOD * AUTO_HARMONIC * mesh_hz)
    } else {
        f64::INFINITY
    };
    let mut dt = auto_time_step_max(torsion);
    // 40 halvings reach 5e-18 s: far below any mesh frequency a gearbox has
    for _ in 0..40 {
        if dt <= limit {
            break;
        }
        dt *= 0.5;
    }
    dt
}

impl Config {
    /// Mesh cycles of each stage per input revolution: z_p1 and z_p2 z_p1 / z_g1 (-).
    pub fn mesh_cycles_per_input_rev(&self) -> [f64; 2] {
        let g = &self.gear;
        let (zp1, zg1, zp2) = (
            g.pinion1.teeth as f64,
            g.gear1.teeth as f64,
            g.pinion2.teeth as f64,
        );
        [zp1, zp2 * zp1 / zg1]
    }

    /// Replaces an automatic `simulation.time_step_s` (0) by [`auto_time_step`] for a run
    /// whose input speed reaches `max_rpm` (rpm) with this configuration's torsion boundary;
    /// an explicit step is kept.
    pub fn resolve_time_step(&mut self, max_rpm: f64) {
        if self.simulation.time_step_s == 0.0 {
            let c = self.mesh_cycles_per_input_rev();
            let mesh_hz = c[0].max(c[1]) * max_rpm.abs() / 60.0;
            self.simulation.time_step_s = auto_time_step(mesh_hz, self.boundary.torsion);
        }
    }
}

#[cfg(test)]
mod time_step_tests {
    use super::*;

    /// The automatic step with the input end held: 5e-6 s at 500 rpm, halved at the speeds
    /// where mesh harmonic 4 of stage 1 would have fewer than 30 steps per period; an
    /// explicit step is kept.
    #[test]
    fn automatic_step_follows_the_mesh_frequency() {
        let mut c = Config::default();
        assert_eq!(
            c.simulation.time_step_s, 0.0,
            "the default step is automatic"
        );
        c.boundary.torsion = TorsionBoundary::InputHeld;
        let at = |c: &Config, rpm: f64| {
            let mut c = c.clone();
            c.resolve_time_step(rpm);
            c.simulation.time_step_s
        };
        assert_eq!(at(&c, 500.0), 5e-6);
        assert_eq!(at(&c, 0.0), 5e-6);
        // stage 1: 36 teeth, 4 f_m1 = 2.4 Hz per rpm: 30 steps per period at 5e-6 s up to 2777 rpm
        assert_eq!(at(&c, 2700.0), 5e-6);
        assert_eq!(at(&c, 2800.0), 2.5e-6);
        assert_eq!(at(&c, 5090.0), 2.5e-6);
        assert_eq!(at(&c, 10000.0), 1.25e-6);
        // the limits the documentation of auto_time_step gives
        assert_eq!(at(&c, 2777.7), 5e-6);
        assert_eq!(at(&c, 2777.9), 2.5e-6);
        assert_eq!(at(&c, 5555.5), 2.5e-6);
        assert_eq!(at(&c, 5555.7), 1.25e-6);
        assert_eq!(at(&c, 11111.0), 1.25e-6);
        assert_eq!(at(&c, 11112.0), 6.25e-7);
        for rpm in [100.0, 1000.0, 3000.0, 6000.0, 9000.0] {
            let dt = at(&c, rpm);
            let f4 = 4.0 * 36.0 * rpm / 60.0;
            assert!(1.0 / (f4 * dt) >= 30.0 && 1.0 / (f4 * 2.0 * dt) < 30.0 || dt == 5e-6);
        }
        c.simulation.time_step_s = 1e-5;
        assert_eq!(at(&c, 5090.0), 1e-5, "explicit step kept");
    }

    /// The ceiling of the automatic step depends on the torsion boundary: 5e-6 s with the
    /// input end held, 2.5e-6 s with the output end held (the library's default, the paper's
    /// system) and with the boundaries that were not measured; above 2777.8 rpm the speed
    /// rule gives the same step with every boundary.
    #[test]
    fn automatic_step_ceiling_follows_the_torsion_boundary() {
        let at = |torsion: TorsionBoundary, rpm: f64| {
            let mut c = Config::default();
            c.boundary.torsion = torsion;
            c.resolve_time_step(rpm);
            c.simulation.time_step_s
        };
        let mut d = Config::default();
        assert_eq!(d.boundary.torsion, TorsionBoundary::OutputHeld);
        d.resolve_time_step(d.load.input_speed_rpm);
        assert_eq!(
            d.simulation.time_step_s, 2.5e-6,
            "the paper's system at 500 rpm"
        );
        assert_eq!(at(TorsionBoundary::InputHeld, 500.0), 5e-6);
        assert_eq!(at(TorsionBoundary::InputHeld, 2777.7), 5e-6);
        for torsion in [
            TorsionBoundary::OutputHeld,
            TorsionBoundary::Free,
            TorsionBoundary::BothHeld,
            TorsionBoundary::Inertias,
        ] {
            for rpm in [0.0, 500.0, 1500.0, 2777.7, 2777.9, 5555.5] {
                assert_eq!(at(torsion, rpm), 2.5e-6, "{torsion:?} at {rpm} rpm");
            }
            assert_eq!(at(torsion, 5555.7), 1.25e-6, "{torsion:?}");
            assert_eq!(at(torsion, 11112.0), 6.25e-7, "{torsion:?}");
        }
        // above 2777.8 rpm the boundary makes no difference
        for rpm in [2777.9, 3460.0, 5090.0, 9000.0, 20000.0] {
            assert_eq!(
                at(TorsionBoundary::InputHeld, rpm),
                at(TorsionBoundary::OutputHeld, rpm),
                "{rpm} rpm"
            );
        }
        assert_eq!(auto_time_step_max(TorsionBoundary::InputHeld), 5e-6);
        assert_eq!(auto_time_step_max(TorsionBoundary::OutputHeld), 2.5e-6);
    }
}
