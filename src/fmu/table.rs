//! The gearbox FMU's one variable table, generated from the system: every FMI variable with
//! its [`VariableSpec`] (what `modelDescription.xml` says) and its [`Bind`] (where its value
//! lives: a configuration key, an input of the simulation or a field of its outputs). Value
//! references are the table positions (0, 1, 2, ...). [`Table::generate`] builds it from a
//! [`Gearbox`]: get/set, the XML, the HTML documentation, the README table, the state layout
//! and the tunables all read the table of the instance's system.
//!
//! Naming rule: a variable of an item carries the item's name from the system: each mesh's
//! variables are `MESH.*` (`stage1.meshForce`, `stage1.mesh.backlash`), each shaft's
//! `shaft.SHAFT.*` (`shaft.input.speed`), each gear's `gear.GEAR.*`; in the paper's layout
//! each bearing's are `bearing[i].*` with i its 1-based place in the system's bearings
//! (`bearing[1].force.y`), in a system file of named items `bearing.BEARING.*`
//! (`bearing.input_a.force.y`), and each coupling's `coupling.COUPLING.*`. The rows common to
//! the system (inputs, drive, solver, damping, energy) are as they are for every system. The
//! paper's layout (its `[shaft]`, `[gear]`, `[mesh]`, `[bearing]` sections) gets the rows and
//! names its FMU always had; a system file's items get theirs, bound to the item keys as
//! `--set` addresses them (`shafts.NAME.sections[0].length_m`); the paper layout's rows that
//! belong to no item of a system file (the shared material and tooth system, `mesh.phaseAngle`,
//! the relief and errors of the `ltca` model, which needs that layout) are left out.
//!
//! Here: the order of the rows and the lookups; `items`: the groups of rows per item (the
//! paper's layout, the meshes of both); `system_items`: the groups of a system file's shafts,
//! gears, bearings and couplings; `rows`: the row builders; `bind`: the bindings; `intern`:
//! the stored texts.

use crate::fmi::VariableSpec;

mod bind;
mod intern;
mod items;
mod rows;
mod system_items;

use crate::config::Drive;
use crate::error::{Error, Result};
use crate::gearbox::Gearbox;
pub use bind::{Bind, EnergyOutput, Input, Output, Var};
use items::*;
use rows::{input, output, output_boolean, Rows};

/// Default normal backlash of stage 1 (m): the ISO/TR 10064-2 minimum
/// 2/3 (0.06 + 0.0005 a + 0.03 m_n) mm at a = 94.5 mm, m_n = 1.5 mm (the configuration's
/// default, checked by a test).
pub const STAGE1_BACKLASH_M: f64 = 2.0 / 3.0 * (0.06 + 0.0005 * 94.5 + 0.03 * 1.5) * 1e-3;
/// Default normal backlash of stage 2 (m), a = 96.75 mm.
pub const STAGE2_BACKLASH_M: f64 = 2.0 / 3.0 * (0.06 + 0.0005 * 96.75 + 0.03 * 1.5) * 1e-3;

/// 500 rpm in rad/s.
pub const DEFAULT_SPEED_RAD_S: f64 = 500.0 * std::f64::consts::PI / 30.0;

/// Number of variables of the paper's gearbox.
pub const N: usize = 224;

/// Transmission-error harmonics each mesh offers as parameters (more when the system's file
/// gives more).
pub const TE_HARMONICS: usize = 3;

/// A generated variable table.
#[derive(Debug, Clone)]
pub struct Table {
    /// The rows; value reference of `vars[i]` = `i`.
    pub vars: Vec<Var>,
    /// The specs alone, in table order (what the layer indexes).
    pub specs: Vec<VariableSpec>,
    /// Table positions of the three inputs.
    inputs: [usize; 3],
}

/// `x` to 6 significant digits (a start value derived from others, shown as a user would
/// type it).
pub(super) fn six_digits(x: f64) -> f64 {
    format!("{x:.5e}").parse().unwrap_or(x)
}

impl Table {
    /// The table of `gearbox`: the common rows, then per shaft, gear, mesh and bearing the
    /// rows of its kind, the start values the gearbox's configuration. `solver.timeStep`
    /// starts at the automatic step of the FMU's torsion boundary at the start speed.
    pub fn generate(gearbox: &Gearbox) -> Result<Table> {
        let mut config = gearbox.config.clone();
        config.boundary.torsion = match config.simulation.drive {
            Drive::Speed => crate::config::TorsionBoundary::InputHeld,
            Drive::Torque => crate::config::TorsionBoundary::Inertias,
        };
        config.simulation.time_step_s = 0.0;
        config.resolve_time_step(config.load.input_speed_rpm);
        let tree = toml::Value::try_from(&config)
            .map_err(|e| Error::Config(format!("configuration not serialised: {e}")))?;
        let train = &gearbox.train;
        let system = &gearbox.system;
        // a system file's items, or the paper's layout (whose table is the paper FMU's)
        let file_items = config.has_items();
        let mut r = Rows::new(&tree);

        let speed = config.load.input_speed_rpm * std::f64::consts::PI / 30.0;
        let load = config.load.output_torque_n_m;
        r.push(
            input(
                "input.speed",
                Input::Speed,
                "rad/s",
                speed,
                "Input shaft speed: prescribed in speed drive, initial speed in torque drive",
            )
            .display_unit("rpm"),
        );
        r.push(input(
            "input.torque",
            Input::Torque,
            "N.m",
            six_digits(load / train.overall_ratio),
            "Input torque applied at the input end (torque drive only)",
        ));
        r.push(input(
            "output.loadTorque",
            Input::LoadTorque,
            "N.m",
            load,
            "Load torque at the output end (resisting the drive)",
        ));
        let input_shaft = &system.shafts[train.input_end.shaft].name;
        // the drive mode as an Integer code: SSP hosts apply Integer parameters from a
        // parameter set, OMSimulator no String ones
        let codes = Drive::ALL.map(Drive::code);
        r.push(Var {
            spec: VariableSpec::integer(0, "drive", intern::intern(&format!(
                "Drive mode: {} = speed (input.speed prescribed, drive.inputTorque the needed torque), {} = torque (input.torque applied, shaft.{input_shaft}.speed integrated)",
                Drive::Speed.code(), Drive::Torque.code())))
                .parameter()
                .start_integer(config.simulation.drive.code())
                .min(codes[0] as f64)
                .max(codes[codes.len() - 1] as f64),
            bind: Bind::Drive,
        });
        r.push(Var {
            spec: VariableSpec::string(0, "boundary.torsion",
                "Torsional boundary: auto (speed drive: input_held, torque drive: inertias), free, input_held, output_held, both_held or inertias")
                .parameter()
                .start_string("auto"),
            bind: Bind::Boundary,
        });
        r.push(
            r.real(
                "boundary.motorInertia",
                "boundary.motor_inertia_kg_m2",
                "kg.m2",
                "Motor rotor inertia at the input end (boundary inertias)",
            )?
            .min(0.0),
        );
        r.push(
            r.real(
                "boundary.loadInertia",
                "boundary.load_inertia_kg_m2",
                "kg.m2",
                "Load inertia at the output end (boundary inertias)",
            )?
            .min(0.0),
        );
        let dt = config.simulation.time_step_s;
        let cycles: Vec<f64> = train
            .meshes
            .iter()
            .map(|m| m.cycles_per_input_rev)
            .collect();
        let limit = super::step_resolution::StepResolution::new(dt, &cycles).limit_rpm();
        r.push(r.real("solver.timeStep", "simulation.time_step_s", "s", &format!(
            "Internal Newmark time step (each communication step is split into steps of this size, the last one shortened); {} s gives mesh force maxima converged to 1 % up to {:.0} rpm (use {} s up to {:.0} rpm)",
            crate::fmi::description::doc_real(dt), limit.floor(),
            crate::fmi::description::doc_real(dt / 2.0), (2.0 * limit).floor()))?.min(0.0));
        r.push(
            r.ratio(
                "solver.newmarkBeta",
                "simulation.newmark_beta",
                "Newmark beta (0 < beta <= 0.5)",
            )?
            .min(0.0)
            .max(0.5),
        );
        r.push(
            r.ratio(
                "solver.newmarkGamma",
                "simulation.newmark_gamma",
                "Newmark gamma (>= 0.5)",
            )?
            .min(0.5),
        );
        // the shafts' material and element (one for all shafts)
        r.push(r.choice(
            "shaft.formulation",
            "shaft.formulation",
            "Shaft element: paper (v, w, theta per node, shear and torsion) or timoshenko",
        )?);
        if !file_items {
            r.push(
                r.real(
                    "shaft.youngsModulus",
                    "shaft.youngs_modulus_pa",
                    "Pa",
                    "Young's modulus of the shafts (Timoshenko bending)",
                )?
                .min(0.0),
            );
            r.push(
                r.real(
                    "shaft.shearModulus",
                    "shaft.shear_modulus_pa",
                    "Pa",
                    "Shear modulus of the shafts",
                )?
                .min(0.0),
            );
            r.push(
                r.real(
                    "shaft.density",
                    "shaft.density_kg_m3",
                    "kg/m3",
                    "Density of the shafts",
                )?
                .min(0.0),
            );
        }
        r.push(
            r.ratio(
                "shaft.shearCoefficient",
                "shaft.shear_coefficient",
                "Shear coefficient kappa of GA/(kappa l)",
            )?
            .min(0.0),
        );
        r.push(
            r.ratio(
                "shaft.stiffnessFactor",
                "shaft.stiffness_factor",
                "Shaft stiffness factor (1 = nominal)",
            )?
            .min(0.0),
        );
        r.push(r.flag(
            "shaft.rigid",
            "shaft.rigid",
            "Rigid shafts: shaft stiffness times shaft.rigidFactor",
        )?);
        r.push(
            r.ratio(
                "shaft.rigidFactor",
                "shaft.rigid_factor",
                "Stiffness multiplier of the rigid-shaft model",
            )?
            .min(1.0),
        );
        if file_items {
            for s in &config.shafts {
                system_items::shaft(&mut r, s)?;
            }
        } else {
            for s in &system.shafts {
                shaft_parameters(&mut r, &s.name, &format!("shaft.{}", s.name))?;
            }
        }
        // the gears' tooth system and material (one for all gears in the paper's layout)
        if !file_items {
            paper_gear_rows(&mut r)?;
        }
        let gear_words: Vec<String> = system
            .gears
            .iter()
            .enumerate()
            .map(|(g, gear)| {
                let first = train
                    .meshes
                    .iter()
                    .enumerate()
                    .find(|(_, m)| m.pinion == g || m.gear == g)
                    .map(|(i, m)| (i, m.name.as_str(), m.pinion == g));
                gear_role(&gear.name, first)
            })
            .collect();
        for (g, gear) in system.gears.iter().enumerate() {
            let shaft = &system.shafts[gear.at.shaft].name;
            let what = format!("{} ({shaft} shaft)", gear_words[g]);
            match config.gears.iter().find(|i| i.name == gear.name) {
                Some(item) if file_items => system_items::gear(&mut r, item, &gear.body, &what)?,
                _ => gear_parameters(&mut r, &gear.name, &format!("gear.{}", gear.name), &what)?,
            }
        }
        if train.meshes.len() == 2 && !file_items {
            r.push(
                r.real(
                    "mesh.phaseAngle",
                    "mesh.phase_angle_deg",
                    "deg",
                    "Two-stage phase angle beta between the stage centre lines",
                )?
                .min(54.0)
                .max(306.0),
            );
        }
        for (i, m) in train.meshes.iter().enumerate() {
            let harmonics = TE_HARMONICS.max(m.settings.te_amplitudes_m.len());
            let backlash = m.settings.backlash_m;
            mesh_parameters(&mut r, i, (&m.name, &m.key), harmonics, backlash)?;
        }
        if file_items {
            for b in &config.bearings {
                system_items::bearing(&mut r, b)?;
            }
            for c in &config.couplings {
                system_items::coupling(&mut r, c)?;
            }
        } else {
            paper_bearing_rows(&mut r, train)?;
        }
        damping_rows(&mut r)?;

        for (i, m) in train.meshes.iter().enumerate() {
            for v in mesh_outputs(i, &m.name) {
                r.push(v);
            }
        }
        for (b, bearing) in train.bearings.iter().enumerate() {
            let (prefix, label) = if file_items {
                (format!("bearing.{}", bearing.name), bearing.name.clone())
            } else {
                (format!("bearing[{}]", b + 1), (b + 1).to_string())
            };
            for v in bearing_outputs(b, &prefix, &label) {
                r.push(v);
            }
        }
        for (i, s) in system.shafts.iter().enumerate() {
            for v in shaft_outputs(i, &s.name) {
                r.push(v);
            }
        }
        r.push(output("drive.inputTorque", Output::InputTorque, "N.m",
            "Torque at the input end: in speed drive the torque needed to hold the prescribed speed, in torque drive the applied input torque"));
        let which = if train.meshes.len() == 2 {
            "either stage"
        } else {
            "any mesh"
        };
        r.push(output_boolean("mesh.contactLoss", Output::ContactLoss, &format!(
            "True when the drive flanks of {which} are apart (free flight or back-flank contact) at the end of the last step, or the linear contact model's force is negative")));
        for (name, e, unit, d) in [
            ("energy.input", EnergyOutput::Input, "J", "Work of input.torque on the input end since the start (torque drive; 0 in speed drive)"),
            ("energy.output", EnergyOutput::Output, "J", "Work delivered against output.loadTorque at the output end since the start (torque drive)"),
            ("energy.damping", EnergyOutput::Damping, "J", "Energy dissipated by Rayleigh and mesh damping since the start (torque drive)"),
            ("energy.excitation", EnergyOutput::Excitation, "J", "Work of the internal excitation (transmission-error forces, time-varying mesh and bearing stiffness) since the start (torque drive)"),
            ("energy.kinetic", EnergyOutput::Kinetic, "J", "Kinetic energy now, rigid rotation and boundary inertias included (torque drive)"),
            ("energy.potential", EnergyOutput::Potential, "J", "Strain energy of shafts, meshes and bearings now (torque drive); input - output - damping + excitation = change of kinetic + potential"),
            ("power.input", EnergyOutput::InputPower, "W", "Input power: input.torque times the input-end speed (torque drive)"),
            ("power.output", EnergyOutput::OutputPower, "W", "Output power: output.loadTorque times the output-end speed (torque drive)"),
        ] {
            r.push(output(name, Output::Energy(e), unit, d));
        }
        for (i, m) in train.meshes.iter().enumerate() {
            for v in mesh_step_outputs(i, &m.name) {
                r.push(v);
            }
        }
        for (i, m) in train.meshes.iter().enumerate() {
            for v in mesh_contact_outputs(i, &m.name) {
                r.push(v);
            }
        }
        r.push(Var {
            spec: VariableSpec::boolean(0, "energy.accounting",
                "Energy accounting of the torque drive (outputs energy.* and power.*; they stay 0 when false): about +34 % time per step")
                .parameter()
                .start_boolean(false),
            bind: Bind::EnergyAccounting,
        });
        // relief and errors last, so that the value references before them stay (the paper's
        // layout: the ltca model they serve needs it)
        for (g, gear) in system.gears.iter().enumerate().filter(|_| !file_items) {
            gear_flanks(
                &mut r,
                &gear.name,
                &format!("gear.{}", gear.name),
                &gear_words[g],
            )?;
        }

        let mut vars = r.vars;
        for (i, v) in vars.iter_mut().enumerate() {
            v.spec.vr = i as u32;
        }
        let specs: Vec<VariableSpec> = vars.iter().map(|v| v.spec).collect();
        crate::fmi::table::check_rows(&vars, &specs, |b| matches!(b, Bind::Output(_)))
            .map_err(|e| Error::Config(format!("the FMU's variable table of this system: {e}")))?;
        let position = |which: Input| {
            vars.iter()
                .position(|v| v.bind == Bind::Input(which))
                .expect("every input is in the table")
        };
        let inputs = [
            position(Input::Speed),
            position(Input::Torque),
            position(Input::LoadTorque),
        ];
        Ok(Table {
            vars,
            specs,
            inputs,
        })
    }

    /// Table position (= value reference) of input `which`.
    pub fn input_index(&self, which: Input) -> usize {
        self.inputs[which as usize]
    }

    /// The entry with value reference `vr`.
    pub fn by_vr(&self, vr: u32) -> Option<&Var> {
        crate::fmi::table::by_vr(&self.vars, vr)
    }

    /// The entry named `name`.
    pub fn by_name(&self, name: &str) -> Option<&Var> {
        crate::fmi::table::by_name(&self.vars, name)
    }

    /// Counts by causality: (parameters, inputs, outputs).
    pub fn counts(&self) -> (usize, usize, usize) {
        crate::fmi::table::counts(&self.vars)
    }

    /// Table positions (= value references) of the tunable parameters.
    pub fn tunable_indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.spec.variability == crate::fmi::Variability::Tunable)
            .map(|(i, _)| i)
    }

    /// The fingerprint of the table ([`crate::fmi::variables::table_fingerprint`]).
    pub fn fingerprint(&self) -> u64 {
        crate::fmi::variables::table_fingerprint(self.vars.iter().map(|v| &v.spec))
    }
}

/// The paper layout's gear rows common to its four gears: tooth system and material.
fn paper_gear_rows(r: &mut Rows) -> Result<()> {
    r.push(
        r.real("gear.module", "gear.module_m", "m", "Gear module")?
            .min(0.0),
    );
    r.push(
        r.real(
            "gear.pressureAngle",
            "gear.pressure_angle_deg",
            "deg",
            "Pressure angle",
        )?
        .min(0.0)
        .max(45.0),
    );
    r.push(
        r.real("gear.faceWidth", "gear.face_width_m", "m", "Face width")?
            .min(0.0),
    );
    r.push(
        r.ratio(
            "gear.addendumCoefficient",
            "gear.addendum_coefficient",
            "Addendum coefficient h_a*",
        )?
        .min(0.0),
    );
    r.push(
        r.ratio(
            "gear.dedendumCoefficient",
            "gear.dedendum_coefficient",
            "Dedendum coefficient h_f*",
        )?
        .min(0.0),
    );
    r.push(
        r.ratio(
            "gear.rootFilletCoefficient",
            "gear.root_fillet_coefficient",
            "Root fillet radius coefficient rho_f* of the basic rack",
        )?
        .min(0.0),
    );
    r.push(
        r.real(
            "gear.youngsModulus",
            "gear.youngs_modulus_pa",
            "Pa",
            "Young's modulus of the gears (potential-energy mesh stiffness)",
        )?
        .min(0.0),
    );
    r.push(
        r.ratio(
            "gear.poissonRatio",
            "gear.poisson_ratio",
            "Poisson's ratio of the gears (potential-energy mesh stiffness)",
        )?
        .min(0.0)
        .max(0.5),
    );
    Ok(())
}

/// The paper layout's bearing law: once when the bearings share one, else per bearing.
fn paper_bearing_rows(r: &mut Rows, train: &crate::train::Train) -> Result<()> {
    let shared = train.bearings.windows(2).all(|w| w[0].key == w[1].key);
    for (b, bearing) in train.bearings.iter().enumerate() {
        if shared && b > 0 {
            break;
        }
        let (n, each) = if shared {
            ("bearing".to_string(), " of each ball bearing")
        } else {
            (format!("bearing[{}]", b + 1), "")
        };
        let k = |f: &str| format!("{}.{f}", bearing.key);
        r.push(
            r.real(
                &format!("{n}.stiffness"),
                &k("stiffness_n_per_m"),
                "N/m",
                &format!("Static radial stiffness{each}"),
            )?
            .min(0.0),
        );
        r.push(r.real(&format!("{n}.fluctuation"), &k("fluctuation_n_per_m"), "N/m",
            &format!("Bearing stiffness fluctuation amplitude (ball passage), below {n}.stiffness; tunable"))?
            .min(0.0).tunable());
        r.push(
            r.count(
                &format!("{n}.balls"),
                &k("balls"),
                "Number of balls per bearing",
            )?
            .min(1.0),
        );
        r.push(
            r.real(
                &format!("{n}.ballDiameter"),
                &k("ball_diameter_m"),
                "m",
                "Ball diameter",
            )?
            .min(0.0),
        );
        r.push(
            r.real(
                &format!("{n}.pitchDiameter"),
                &k("pitch_diameter_m"),
                "m",
                "Pitch diameter",
            )?
            .min(0.0),
        );
        r.push(r.real(
            &format!("{n}.phase"),
            &k("phase_deg"),
            "deg",
            "Initial phase of the bearing stiffness fluctuation",
        )?);
    }
    Ok(())
}

/// The Rayleigh damping rows, common to every system.
fn damping_rows(r: &mut Rows) -> Result<()> {
    r.push(r.choice("damping.mode", "damping.mode",
        "Rayleigh damping given as coefficients (damping.alpha, damping.beta) or ratios (two frequency / ratio pairs)")?);
    r.push(
        r.real(
            "damping.alpha",
            "damping.alpha_per_s",
            "1/s",
            "Rayleigh alpha (mode coefficients); tunable (a change refactorises once)",
        )?
        .min(0.0)
        .tunable(),
    );
    r.push(
        r.real(
            "damping.beta",
            "damping.beta_s",
            "s",
            "Rayleigh beta (mode coefficients); tunable (a change refactorises once)",
        )?
        .min(0.0)
        .tunable(),
    );
    r.push(
        r.real(
            "damping.f1",
            "damping.f1_hz",
            "Hz",
            "First frequency (mode ratios); tunable",
        )?
        .min(0.0)
        .tunable(),
    );
    r.push(
        r.ratio(
            "damping.zeta1",
            "damping.zeta1",
            "Damping ratio at damping.f1 (mode ratios); tunable",
        )?
        .min(0.0)
        .max(1.0)
        .tunable(),
    );
    r.push(
        r.real(
            "damping.f2",
            "damping.f2_hz",
            "Hz",
            "Second frequency (mode ratios); tunable",
        )?
        .min(0.0)
        .tunable(),
    );
    r.push(
        r.ratio(
            "damping.zeta2",
            "damping.zeta2",
            "Damping ratio at damping.f2 (mode ratios); tunable",
        )?
        .min(0.0)
        .max(1.0)
        .tunable(),
    );
    Ok(())
}

/// `text` as a `&'static str`, stored once per process (see `intern`).
pub fn intern_text(text: &str) -> &'static str {
    intern::intern(text)
}

/// The paper's table (the FMU's without a system file), generated once.
pub fn paper() -> &'static Table {
    &super::system::paper().table
}

/// The rows of the paper's table, as a slice (`VARS[i]`, `VARS.iter()`, `&VARS`).
pub struct PaperRows;

impl std::ops::Deref for PaperRows {
    type Target = [Var];
    fn deref(&self) -> &[Var] {
        &paper().vars
    }
}

/// The specs of the paper's table, as a slice.
pub struct PaperSpecs;

impl std::ops::Deref for PaperSpecs {
    type Target = [VariableSpec];
    fn deref(&self) -> &[VariableSpec] {
        &paper().specs
    }
}

/// The paper's table. Value reference of `VARS[i]` = `i`.
pub static VARS: PaperRows = PaperRows;

/// The specs of the paper's table alone, in table order.
pub static SPECS: PaperSpecs = PaperSpecs;

/// Table position (= value reference) of input `which` in the paper's table.
pub fn input_index(which: Input) -> usize {
    paper().input_index(which)
}

/// The entry with value reference `vr` in the paper's table.
pub fn by_vr(vr: u32) -> Option<&'static Var> {
    paper().by_vr(vr)
}

/// The entry named `name` in the paper's table.
pub fn by_name(name: &str) -> Option<&'static Var> {
    paper().by_name(name)
}

/// Counts of the paper's table by causality: (parameters, inputs, outputs).
pub fn counts() -> (usize, usize, usize) {
    paper().counts()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::Causality;

    #[test]
    fn table_is_valid_and_numbered() {
        crate::fmi::table::check_rows(&VARS, &SPECS, |b| matches!(b, Bind::Output(_))).unwrap();
        assert_eq!(VARS.len(), N);
        assert_eq!(counts(), (165, 3, 56));
        let tunable = paper().tunable_indices().count();
        assert_eq!(tunable, 23);
    }

    #[test]
    fn input_positions_are_the_rows_of_the_inputs() {
        for which in [Input::Speed, Input::Torque, Input::LoadTorque] {
            let row = VARS
                .iter()
                .position(|v| v.bind == Bind::Input(which))
                .unwrap();
            assert_eq!(input_index(which), row, "{which:?}");
        }
        // three different rows, all of them inputs
        let rows = [Input::Speed, Input::Torque, Input::LoadTorque].map(input_index);
        assert!(rows[0] != rows[1] && rows[1] != rows[2] && rows[0] != rows[2]);
        for r in rows {
            assert_eq!(VARS[r].spec.causality, Causality::Input);
        }
    }

    /// The start values are the system's: more teeth on pinion 1, a fourth transmission-error
    /// harmonic and another speed give other start values and one row more per mesh pair of
    /// harmonic rows, the names of the items kept.
    #[test]
    fn start_values_and_rows_follow_the_system() {
        let mut c = crate::config::Config::default();
        c.gear.pinion1.teeth = 40;
        c.mesh.stage2.te_amplitudes_m = vec![2e-6, 0.0, 0.0, 1e-7];
        c.mesh.stage2.te_phases_deg = vec![0.0; 4];
        c.load.input_speed_rpm = 1000.0;
        let t = Table::generate(&Gearbox::new(&c).unwrap()).unwrap();
        assert_eq!(t.vars.len(), N + 2);
        let start = |n: &str| t.by_name(n).unwrap().spec.start;
        assert_eq!(
            start("gear.pinion1.teeth"),
            Some(crate::fmi::Start::Integer(40))
        );
        assert_eq!(
            start("stage2.te.amplitude[4]"),
            Some(crate::fmi::Start::Real(1e-7))
        );
        assert!(t.by_name("stage1.te.amplitude[4]").is_none());
        assert_eq!(
            start("input.speed"),
            Some(crate::fmi::Start::Real(
                1000.0 * std::f64::consts::PI / 30.0
            ))
        );
        assert_ne!(t.fingerprint(), paper().fingerprint());
    }

    #[test]
    fn words_of_the_items() {
        assert_eq!(mesh_label(0, "stage1"), "stage 1");
        assert_eq!(mesh_label(1, "stage1"), "mesh stage1");
        assert_eq!(
            gear_role("p", Some((1, "stage2", true))),
            "second-stage pinion"
        );
        assert_eq!(gear_role("g", Some((0, "hs", false))), "gear of mesh hs");
        assert_eq!(gear_role("idle", None), "gear idle");
        assert_eq!(ordinal(11), "11th");
    }
}
