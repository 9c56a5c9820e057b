//! FMUs of system files of named items (`systems/reducer.toml`, `systems/three_stage.toml`,
//! `systems/coupled.toml`) through the FMU's exported functions in process, both standards:
//! the variables named after the items and bound to their keys, the operating point against
//! the torque balance (step-mean mesh force = torque / base radius, from the file's numbers),
//! parameters written onto the item keys at initialisation (derived values derived again),
//! refusals in one line naming the variable, its value and the rule, and what the time
//! simulation does not take yet refused at initialisation.

use std::path::PathBuf;

use gearbox::fmi::description::Standard;
use gearbox::fmi::host::Session;
use gearbox::fmi::types::Status;
use gearbox::fmu::system::{self, FmuSystem};

#[path = "support/in_process.rs"]
mod in_process;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn text_of(file: &str) -> String {
    std::fs::read_to_string(format!("{ROOT}/systems/{file}")).unwrap()
}

fn system_of(text: &str, origin: &str) -> &'static FmuSystem {
    system::from_text(text, origin, "x").unwrap_or_else(|e| panic!("{origin}: {e}"))
}

/// A folder holding `sys`'s file as an archive's `resources/system.toml`, as the resource
/// location of `standard` (FMI 2: a file URI, FMI 3: the path).
fn resources(sys: &FmuSystem, standard: Standard) -> String {
    let dir: PathBuf = std::env::temp_dir().join(format!(
        "gearbox_items_{}_{}",
        std::process::id(),
        sys.guid.trim_matches(|c| c == '{' || c == '}')
    ));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(system::SYSTEM_FILE), sys.text).unwrap();
    match standard {
        Standard::Fmi2 => format!("file://{}", dir.display()),
        Standard::Fmi3 => dir.display().to_string(),
    }
}

fn instance(sys: &'static FmuSystem, standard: Standard) -> Session<'static> {
    let api = in_process::api(standard);
    api.try_instantiate("items", sys.guid, Some(&resources(sys, standard)))
        .unwrap_or_else(|l| panic!("{standard:?}: {l:?}"))
}

fn vr(sys: &FmuSystem, name: &str) -> u32 {
    sys.table
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .spec
        .vr
}

fn get(s: &mut Session, sys: &FmuSystem, name: &str) -> f64 {
    let mut x = [f64::NAN];
    assert_eq!(
        s.get_reals(&[vr(sys, name)], &mut x),
        Status::OK,
        "{name}: {}",
        s.last_log()
    );
    x[0]
}

/// The file's value of `gears.<gear>.<field>` (a number).
fn gear_value(text: &str, gear: &str, field: &str) -> f64 {
    let t: toml::Table = text.parse().unwrap();
    let g = t["gears"]
        .as_array()
        .unwrap()
        .iter()
        .find(|g| g["name"].as_str() == Some(gear))
        .unwrap();
    g.get(field)
        .map(|v| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap())
        .unwrap_or(20.0) // the default pressure angle, the one field read that may be absent
}

/// Base radius r_b = m z cos(alpha) / 2 of a gear of the file (m).
fn base_radius(text: &str, gear: &str) -> f64 {
    let (m, z, a) = (
        gear_value(text, gear, "module_m"),
        gear_value(text, gear, "teeth"),
        gear_value(text, gear, "pressure_angle_deg"),
    );
    0.5 * m * z * a.to_radians().cos()
}

/// The mean over the last `window` of `steps` communication steps of 1 ms of each mesh's
/// `MESH.meshForceStepMean`, at the file's operating point.
fn step_mean_forces(
    sys: &'static FmuSystem,
    standard: Standard,
    steps: usize,
    window: usize,
) -> Vec<f64> {
    let mut s = instance(sys, standard);
    assert_eq!(s.enter_initialization(0.0, None), Status::OK);
    assert_eq!(s.exit_initialization(), Status::OK, "{}", s.last_log());
    let mut sum = vec![0.0; sys.meshes.len()];
    for k in 0..steps {
        assert_eq!(
            s.do_step(k as f64 * 1e-3, 1e-3),
            Status::OK,
            "{}",
            s.last_log()
        );
        if k >= steps - window {
            for (i, m) in sys.meshes.iter().enumerate() {
                sum[i] += get(&mut s, sys, &format!("{m}.meshForceStepMean"));
            }
        }
    }
    sum.iter().map(|x| x / window as f64).collect()
}

#[test]
fn the_reducer_fmu_has_the_items_variables_and_no_paper_rows() {
    let sys = system_of(&text_of("reducer.toml"), "systems/reducer.toml");
    assert_eq!(sys.model_identifier, "SingleStageReducer");
    let names: Vec<&str> = sys.table.vars.iter().map(|v| v.spec.name).collect();
    for n in [
        "shaft.input.section[2].outerDiameter",
        "shaft.output.maxElementLength",
        "gear.pinion.teeth",
        "gear.wheel.mass",
        "stage.mesh.backlash",
        "stage.te.amplitude[1]",
        "bearing.output_b.stiffness",
        "bearing.input_a.force.y",
        "shaft.output.speed",
        "stage.meshForceStepMean",
    ] {
        assert!(names.contains(&n), "{n}");
    }
    for n in [
        "mesh.phaseAngle",
        "gear.module",
        "shaft.density",
        "bearing.balls",
        "bearing[1].force.y",
        "gear.pinion.tipRelief.amount",
    ] {
        assert!(!names.contains(&n), "{n} belongs to the paper's layout");
    }
    let key = |n: &str| match sys.table.by_name(n).unwrap().bind {
        gearbox::fmu::table::Bind::Config(k) | gearbox::fmu::table::Bind::ConfigDerived(k) => k,
        other => panic!("{n}: {other:?}"),
    };
    assert_eq!(
        key("shaft.input.section[2].outerDiameter"),
        "shafts.input.sections[1].outer_diameter_m"
    );
    assert_eq!(key("gear.wheel.mass"), "gears.wheel.mass_kg");
    assert_eq!(
        key("bearing.input_b.position"),
        "bearings.input_b.position_m"
    );
    // start values: the file's, and the derived mass of the disc
    let start = |n: &str| match sys.table.by_name(n).unwrap().spec.start {
        Some(gearbox::fmi::Start::Real(x)) => x,
        Some(gearbox::fmi::Start::Integer(i)) => f64::from(i),
        other => panic!("{n}: {other:?}"),
    };
    assert_eq!(start("shaft.input.section[2].outerDiameter"), 0.025);
    assert_eq!(start("gear.wheel.teeth"), 67.0);
    // m = rho pi (r^2 - r_i^2) b, r = 67 mm, r_i = 17.5 mm (the output shaft), b = 20 mm
    let disc = 7850.0 * std::f64::consts::PI * (0.067f64.powi(2) - 0.0175f64.powi(2)) * 0.02;
    assert!((start("gear.wheel.mass") / disc - 1.0).abs() < 1e-12);
    // the paper's FMU is untouched by it
    assert_eq!(system::paper().table.vars.len(), gearbox::fmu::table::N);
}

/// At 500 rpm and 100 N m the step-mean mesh force of the reducer is the output torque over
/// the wheel's base radius, and the three-stage train's three forces follow the torque down
/// the train (each stage's gear torque over its base radius), to 1 %.
#[test]
fn step_mean_mesh_forces_balance_the_torques() {
    let reducer = text_of("reducer.toml");
    let sys = system_of(&reducer, "systems/reducer.toml");
    let want = 100.0 / base_radius(&reducer, "wheel");
    for standard in [Standard::Fmi2, Standard::Fmi3] {
        let f = step_mean_forces(sys, standard, 120, 100);
        let e = f[0] / want - 1.0;
        eprintln!(
            "reducer {standard:?}: {:.2} N against {want:.2} N ({:+.3} %)",
            f[0],
            100.0 * e
        );
        assert!(e.abs() < 0.01, "{} N against {want} N", f[0]);
    }
    let three = text_of("three_stage.toml");
    let sys = system_of(&three, "systems/three_stage.toml");
    let mut torque = 100.0;
    let mut want = vec![0.0; 3];
    for (k, (pinion, gear)) in [
        ("pinion3", "gear3"),
        ("pinion2", "gear2"),
        ("pinion1", "gear1"),
    ]
    .iter()
    .enumerate()
    {
        want[2 - k] = torque / base_radius(&three, gear);
        torque *= base_radius(&three, pinion) / base_radius(&three, gear);
    }
    let f = step_mean_forces(sys, Standard::Fmi2, 120, 100);
    for i in 0..3 {
        let e = f[i] / want[i] - 1.0;
        eprintln!(
            "three-stage mesh {}: {:.2} N against {:.2} N ({:+.3} %)",
            i + 1,
            f[i],
            want[i],
            100.0 * e
        );
        assert!(
            e.abs() < 0.01,
            "mesh {}: {} N against {} N",
            i + 1,
            f[i],
            want[i]
        );
    }
}

/// The configuration the start values describe with `changes` (name, value) made.
fn config_with(
    sys: &FmuSystem,
    changes: &[(&str, gearbox::fmi::variables::Value)],
) -> gearbox::config::Config {
    let mut values = gearbox::fmi::table::start_values(&sys.table.vars);
    for (name, v) in changes {
        values[vr(sys, name) as usize] = v.clone();
    }
    let init = gearbox::fmu::InitialInputs {
        speed: 500.0 * std::f64::consts::PI / 30.0,
        torque: 0.0,
        load_torque: 100.0,
    };
    gearbox::fmu::build_config(&sys.table, &sys.config, &values, init, None)
        .unwrap_or_else(|e| panic!("{changes:?}: {e:?}"))
}

/// Parameters reach the item keys: a section diameter, a bearing position; a derived mass
/// left at its start value is derived again (more teeth, a heavier disc), a set one is the
/// file's from then on.
#[test]
fn parameters_are_written_onto_the_item_keys() {
    use gearbox::fmi::variables::Value;
    let sys = system_of(&text_of("reducer.toml"), "systems/reducer.toml");
    let c = config_with(sys, &[]);
    assert_eq!(c.shafts, sys.config.shafts);
    assert_eq!(c.gears, sys.config.gears, "derived values stay derived");
    let c = config_with(
        sys,
        &[
            ("shaft.input.section[2].outerDiameter", Value::Real(0.027)),
            ("bearing.input_b.position", Value::Real(0.1)),
            ("gear.pinion.teeth", Value::Integer(24)),
            ("gear.wheel.mass", Value::Real(2.5)),
        ],
    );
    assert_eq!(c.shafts[0].sections[1].outer_diameter_m, 0.027);
    assert_eq!(c.bearings[1].position_m, 0.1);
    assert_eq!((c.gears[0].teeth, c.gears[0].mass_kg), (24, None));
    assert_eq!(c.gears[1].mass_kg, Some(2.5));
    let g = gearbox::gearbox::Gearbox::new(&c).unwrap();
    let base = gearbox::gearbox::Gearbox::new(&sys.config).unwrap();
    let ratio = g.system.gears[0].body.mass_kg / base.system.gears[0].body.mass_kg;
    // the pinion's disc: pitch radius 24 / 23 times, the bore the same
    let r = |z: f64| (0.001 * z).powi(2) - 0.015f64.powi(2);
    assert!((ratio - r(24.0) / r(23.0)).abs() < 1e-12, "{ratio}");
}

/// A value the build refuses fails initialisation with one line naming the FMU variable, the
/// value, the rule and the configuration key; the instance can be reset and run.
#[test]
fn bad_values_fail_initialisation_in_one_line() {
    let sys = system_of(&text_of("reducer.toml"), "systems/reducer.toml");
    for standard in [Standard::Fmi2, Standard::Fmi3] {
        let mut s = instance(sys, standard);
        assert_eq!(s.enter_initialization(0.0, None), Status::OK);
        assert_eq!(
            s.set_reals(&[vr(sys, "bearing.input_b.position")], &[0.5]),
            Status::OK
        );
        assert_eq!(s.exit_initialization(), Status::Error);
        let line = s.last_log();
        assert!(
            line.contains("bearing.input_b.position")
                && line.contains("0.5")
                && line.contains("bearings.input_b.position_m")
                && !line.contains('\n'),
            "{standard:?}: {line}"
        );
        assert_eq!(s.reset(), Status::OK, "{}", s.last_log());
        assert_eq!(s.enter_initialization(0.0, None), Status::OK);
        assert_eq!(s.exit_initialization(), Status::OK, "{}", s.last_log());
        assert_eq!(s.do_step(0.0, 1e-3), Status::OK);
    }
}

/// A coupling and a bearing with unequal stiffness run in the FMU as in the time simulation:
/// the step-mean mesh force balances the load torque (T_out / r_b of the wheel, 1 %).
#[test]
fn couplings_and_anisotropic_bearings_run_and_balance_the_torque() {
    let anisotropic = text_of("reducer.toml").replacen(
        "position_m = 0.01\nstiffness_n_per_m = 5e8",
        "position_m = 0.01\nk_yy_n_per_m = 4e8\nk_zz_n_per_m = 6e8",
        1,
    );
    assert_ne!(anisotropic, text_of("reducer.toml"), "the bearing replaced");
    for (text, origin) in [
        (text_of("coupled.toml"), "systems/coupled.toml"),
        (anisotropic, "anisotropic"),
    ] {
        let sys = system_of(&text, origin);
        let want = 100.0 / base_radius(&text, "wheel");
        for standard in [Standard::Fmi2, Standard::Fmi3] {
            let f = step_mean_forces(sys, standard, 120, 100);
            let e = f[0] / want - 1.0;
            eprintln!(
                "{origin} {standard:?}: {:.2} N against {want:.2} N ({:+.3} %)",
                f[0],
                100.0 * e
            );
            assert!(e.abs() < 0.01, "{origin}: {} N against {want} N", f[0]);
        }
    }
    let anisotropic = system_of(
        &text_of("reducer.toml").replacen(
            "position_m = 0.01\nstiffness_n_per_m = 5e8",
            "position_m = 0.01\nk_yy_n_per_m = 4e8\nk_zz_n_per_m = 6e8",
            1,
        ),
        "anisotropic",
    );
    for n in [
        "bearing.input_a.stiffness.y",
        "bearing.input_a.stiffness.yz",
    ] {
        assert!(anisotropic.table.by_name(n).is_some(), "{n}");
    }
    assert!(anisotropic
        .table
        .by_name("bearing.input_a.stiffness")
        .is_none());
}

/// This profile's gearbox cdylib (`cargo test` leaves it in `deps/` beside the test
/// executables, `cargo build --lib` in the profile's folder).
fn host_lib() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    [
        deps.join("libgearbox.so"),
        deps.parent().unwrap().join("libgearbox.so"),
    ]
    .into_iter()
    .find(|p| p.exists())
    .expect("libgearbox.so beside the test executable")
}

/// The three-stage FMU through `dlopen` of the shared library, both ABIs: the same bits as in
/// process after five steps.
#[test]
fn dlopen_gives_the_in_process_bits() {
    let sys = system_of(&text_of("three_stage.toml"), "systems/three_stage.toml");
    let forces: Vec<u32> = sys
        .meshes
        .iter()
        .map(|m| vr(sys, &format!("{m}.meshForce")))
        .collect();
    let run = |s: &mut Session| {
        assert_eq!(s.enter_initialization(0.0, None), Status::OK);
        assert_eq!(s.exit_initialization(), Status::OK, "{}", s.last_log());
        for k in 0..5 {
            assert_eq!(s.do_step(k as f64 * 1e-3, 1e-3), Status::OK);
        }
        let mut x = vec![f64::NAN; forces.len()];
        assert_eq!(s.get_reals(&forces, &mut x), Status::OK);
        x.iter().map(|f| f.to_bits()).collect::<Vec<u64>>()
    };
    for standard in [Standard::Fmi2, Standard::Fmi3] {
        let api = gearbox::fmi::host::Api::load(&host_lib(), standard).unwrap();
        let mut s = api
            .try_instantiate("dl", sys.guid, Some(&resources(sys, standard)))
            .unwrap_or_else(|l| panic!("{l:?}"));
        let loaded = run(&mut s);
        drop(s);
        let mut s = instance(sys, standard);
        assert_eq!(loaded, run(&mut s), "{standard:?}");
    }
}

/// The tunable rows of a system file's mesh act between steps: a transmission-error amplitude
/// set at 15 ms changes the mesh force from the next step on (not before), a negative backlash
/// is refused at the set in one line and changes nothing.
#[test]
fn tunable_mesh_rows_of_a_system_file_act_between_steps() {
    let sys = system_of(&text_of("reducer.toml"), "systems/reducer.toml");
    let run = |changes: &[(&str, f64)]| -> (Vec<u64>, Vec<Status>) {
        let mut s = instance(sys, Standard::Fmi2);
        assert_eq!(s.enter_initialization(0.0, None), Status::OK);
        assert_eq!(s.exit_initialization(), Status::OK);
        let mut forces = Vec::new();
        let mut statuses = Vec::new();
        for k in 0..30 {
            if k == 15 {
                for (name, x) in changes {
                    let st = s.set_reals(&[vr(sys, name)], &[*x]);
                    if st != Status::OK {
                        let line = s.last_log();
                        assert!(line.contains(name) && !line.contains('\n'), "{line}");
                    }
                    statuses.push(st);
                }
            }
            assert_eq!(
                s.do_step(k as f64 * 1e-3, 1e-3),
                Status::OK,
                "{}",
                s.last_log()
            );
            forces.push(get(&mut s, sys, "stage.meshForce").to_bits());
        }
        (forces, statuses)
    };
    let (plain, _) = run(&[]);
    let (changed, st) = run(&[("stage.te.amplitude[1]", 5e-6)]);
    assert_eq!(st, [Status::OK]);
    assert_eq!(plain[..15], changed[..15]);
    assert_ne!(plain[16], changed[16]);
    let (refused, st) = run(&[("stage.mesh.backlash", -1e-4)]);
    assert_eq!(st, [Status::Error]);
    assert_eq!(refused, plain);
}

/// The documentation page of a system file's FMU words every item by its name with its
/// parameter count (counted here from the table), and leaves out the paper layout's sections.
#[test]
fn the_page_words_every_item_with_its_parameter_count() {
    for file in ["reducer.toml", "three_stage.toml", "coupled.toml"] {
        let sys = system_of(&text_of(file), file);
        let html = gearbox::fmu::description::documentation_html_of(sys);
        let count = |prefix: &str| {
            sys.table
                .vars
                .iter()
                .filter(|v| v.spec.causality == gearbox::fmi::Causality::Parameter)
                .filter(|v| v.spec.name.starts_with(prefix))
                .count()
        };
        let c = &sys.config;
        let mut items: Vec<(String, String)> = Vec::new();
        items.extend(
            c.shafts
                .iter()
                .map(|s| (s.name.clone(), format!("shaft.{}.", s.name))),
        );
        items.extend(
            c.gears
                .iter()
                .map(|g| (g.name.clone(), format!("gear.{}.", g.name))),
        );
        items.extend(
            c.bearings
                .iter()
                .map(|b| (b.name.clone(), format!("bearing.{}.", b.name))),
        );
        items.extend(
            c.couplings
                .iter()
                .map(|k| (k.name.clone(), format!("coupling.{}.", k.name))),
        );
        for (name, prefix) in &items {
            let n = count(prefix);
            assert!(n > 0, "{file}: {prefix}");
            let line = html
                .lines()
                .find(|l| l.starts_with(&format!("<li><b>{name}</b>")) && l.contains(prefix))
                .unwrap_or_else(|| panic!("{file}: no line for {name}"));
            assert!(
                line.contains(&format!("{n} parameters ({prefix}*)")),
                "{file}: {line}"
            );
        }
        for m in &c.meshes {
            let n = count(&format!("{}.mesh.", m.name)) + count(&format!("{}.te.", m.name));
            assert!(
                html.contains(&format!("<li><b>{}</b>: {} (", m.name, m.pinion)),
                "{file}"
            );
            assert!(
                html.contains(&format!("{n} parameters ({}.mesh.*", m.name)),
                "{file}"
            );
        }
        assert!(
            !html.contains("Tooth contact analysis"),
            "{file}: the ltca section is the paper's"
        );
    }
}

/// The FMU's names of a system file's items are accepted wherever its item keys are (`--set`,
/// in the key's unit): the same configuration as the keys they are bound to.
#[test]
fn the_fmu_names_of_the_items_set_their_keys() {
    let sys = system_of(&text_of("reducer.toml"), "systems/reducer.toml");
    let by_name = sys
        .config
        .with_overrides(&[
            "gear.pinion.teeth=24",
            "shaft.input.section[2].outerDiameter=0.027",
            "stage.te.amplitude[1]=1e-6",
            "gear.wheel.mass=2.5",
            "bearing.output_a.stiffness=4e8",
        ])
        .unwrap();
    let by_key = sys
        .config
        .with_overrides(&[
            "gears.pinion.teeth=24",
            "shafts.input.sections[1].outer_diameter_m=0.027",
            "meshes.stage.te_amplitudes_m[0]=1e-6",
            "gears.wheel.mass_kg=2.5",
            "bearings.output_a.stiffness_n_per_m=4e8",
        ])
        .unwrap();
    assert_eq!(by_name, by_key);
    assert_ne!(by_name, sys.config);
    let e = sys
        .config
        .with_overrides(&["gear.pinion.teth=24"])
        .unwrap_err()
        .to_string();
    assert!(e.contains("gear.pinion.teth"), "{e}");
}
