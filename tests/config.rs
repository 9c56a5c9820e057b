//! Configuration: defaults, the documented file, overrides, and errors that name key, value
//! and rule.

use gearbox::config::docs::{leaf_keys, KEY_DOCS};
use gearbox::config::Config;
use gearbox::gearbox::Gearbox;

fn err_of(sets: &[&str]) -> String {
    match Config::default().with_overrides(sets) {
        Err(e) => e.to_string(),
        Ok(c) => match Gearbox::new(&c) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("{sets:?} must be refused"),
        },
    }
}

#[test]
fn documented_file_round_trips_and_documents_every_key() {
    let c = Config::default();
    let text = c.to_documented_toml();
    assert_eq!(Config::from_toml_str(&text, "printed").unwrap(), c);
    let keys = leaf_keys(&toml::Value::try_from(&c).unwrap());
    for k in &keys {
        assert!(
            KEY_DOCS.iter().any(|(d, _)| d == k),
            "key {k} has no documentation line"
        );
    }
    for (d, _) in KEY_DOCS {
        assert!(
            keys.iter().any(|k| k == d),
            "documented key {d} does not exist"
        );
    }
    for line in text.lines().filter(|l| l.contains(" = ")) {
        assert!(
            line.contains("  # "),
            "every key line carries its comment: {line}"
        );
    }
}

#[test]
fn overrides_and_files_change_the_model() {
    let c = Config::default()
        .with_overrides(&[
            "mesh.stage1.stiffness_n_per_m=1.2e8",
            "shaft.formulation=timoshenko",
            "boundary.torsion=free",
        ])
        .unwrap();
    assert_eq!(c.mesh.stage1.stiffness_n_per_m, 1.2e8);
    assert_eq!(Gearbox::new(&c).unwrap().assembly.n(), 160);
    let c = Config::from_toml_str(
        "[shaft.input]\nelements = 24\n[mesh]\nphase_angle_deg = 90\n",
        "f",
    )
    .unwrap();
    assert_eq!(c.shaft.input.elements, 24);
    assert_eq!(c.mesh.phase_angle_deg, 90.0);
    assert_eq!(
        c.shaft.output.elements, 9,
        "unwritten keys keep their default"
    );
    // integer accepted where a number is expected
    let c = Config::default()
        .with_overrides(&["load.output_torque_n_m=50"])
        .unwrap();
    assert_eq!(c.load.output_torque_n_m, 50.0);
}

#[test]
fn unknown_keys_and_wrong_types_are_named() {
    let e = Config::default()
        .with_overrides(&["mesh.stage3.stiffness_n_per_m=1"])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("unknown key mesh.stage3.stiffness_n_per_m"),
        "{e}"
    );
    let e = Config::default()
        .with_overrides(&["shaft.input.elements=abc"])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("shaft.input.elements") && e.contains("expected an integer"),
        "{e}"
    );
    let e = Config::from_toml_str(
        "[shaft]\nrigid = true\n\n[shaft.inptu]\nlength_m = 1\n",
        "cfg.toml",
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("cfg.toml") && e.contains("line 5") && e.contains("shaft.inptu.length_m"),
        "{e}"
    );
    let e = Config::from_toml_str("[shaft\n", "bad.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("bad.toml"), "{e}");
    let e = Config::default()
        .with_overrides(&["shaft.formulation=beam"])
        .unwrap_err()
        .to_string();
    assert!(e.contains("beam"), "{e}");
}

/// The value of dotted `key` in the configuration tree `v`.
fn value_at<'a>(v: &'a toml::Value, key: &str) -> &'a toml::Value {
    key.split('.').fold(v, |v, part| &v[part])
}

#[test]
fn negative_integers_name_key_value_and_rule() {
    let tree = toml::Value::try_from(Config::default()).unwrap();
    let mut integer_keys = 0;
    for key in leaf_keys(&tree) {
        let (set, shown, rule) = match value_at(&tree, &key) {
            toml::Value::Integer(_) => (
                format!("{key}=-1"),
                format!("{key} = -1: "),
                if key.ends_with(".errors.accuracy_grade") {
                    "must be an ISO 1328-1 flank tolerance class 1 to 12"
                } else {
                    "must be an integer >= 0"
                },
            ),
            toml::Value::Array(a) if !a.is_empty() && a.iter().all(|x| x.is_integer()) => (
                format!("{key}=[-1, 3]"),
                format!("{key} = [-1, 3]: "),
                "every element must be an integer >= 0",
            ),
            _ => continue,
        };
        integer_keys += 1;
        let e = Config::default()
            .with_overrides(&[set.as_str()])
            .unwrap_err()
            .to_string();
        assert!(e.contains(&shown) && e.contains(rule), "{set}: {e}");
        assert!(!e.contains("expected u"), "{set}: {e}");
        // a file names the line as well
        let (section, leaf) = key.rsplit_once('.').unwrap();
        let value = set.split_once('=').unwrap().1;
        let e = Config::from_toml_str(&format!("[{section}]\n{leaf} = {value}\n"), "n.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("n.toml: line 2: ") && e.contains(&shown) && e.contains(rule),
            "{key}: {e}"
        );
    }
    // the counts, nodes, classes and seeds of the four gears, the shafts and the bearings
    assert!(integer_keys >= 15, "{integer_keys} integer keys");
}

#[test]
fn validation_names_key_value_and_rule() {
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["shaft.input.length_m=-0.24"],
            &["shaft.input.length_m", "-0.24", "> 0"],
        ),
        (
            &["gear.pinion1.node=14"],
            &["gear.pinion1.node", "14", "outside its shaft"],
        ),
        (
            &["shaft.output.bearing_nodes=[3,3]"],
            &["shaft.output.bearing_nodes", "two bearings on one node"],
        ),
        (
            &["mesh.stage1.contact_ratio=0.9"],
            &["mesh.stage1.contact_ratio", "0.9", "[1, 2)"],
        ),
        (
            &["gear.pinion2.teeth=12"],
            &["gear.pinion2.teeth", "12", "undercut"],
        ),
        (
            &["shaft.stiffness_factor=0"],
            &["shaft.stiffness_factor", "0", "> 0"],
        ),
        (
            &["shaft.stiffness_factor=-1"],
            &["shaft.stiffness_factor", "-1"],
        ),
        (
            &["gear.gear2.mass_kg=0"],
            &["gear.gear2.mass_kg", "0", "> 0"],
        ),
        (
            &["bearing.stiffness_n_per_m=-5"],
            &["bearing.stiffness_n_per_m", "-5"],
        ),
        (
            &["bearing.fluctuation_n_per_m=9e8"],
            &["bearing.fluctuation_n_per_m", "stays positive"],
        ),
        (
            &["mesh.phase_angle_deg=30"],
            &["mesh.phase_angle_deg", "30", "54..=306"],
        ),
        (&["shaft.input.elements=0"], &["shaft.input.elements", "0"]),
        (&["damping.f2_hz=50"], &["damping.f2_hz", "50"]),
        (
            &["gear.addendum_coefficient=1.6"],
            &["gear.dedendum_coefficient = 1.25", "tip clearance"],
        ),
        (
            &[
                "gear.addendum_coefficient=1.5",
                "gear.dedendum_coefficient=1.8",
            ],
            &["contact_ratio"],
        ),
        (
            &["mesh.stage2.te_amplitudes_m=[1e-6, 2e-6]"],
            &["mesh.stage2.te_phases_deg", "one phase per amplitude"],
        ),
        (&["mesh.stage1.te_amplitudes_m=[-1e-6]"], &["mesh.stage1"]),
        (
            &["mesh.stage1.model=\"table\""],
            &["mesh.stage1.table_file", "needs a CSV file"],
        ),
        (
            &[
                "mesh.stage1.model=\"table\"",
                "mesh.stage1.table_file=\"/nonexistent.csv\"",
            ],
            &["/nonexistent.csv"],
        ),
    ];
    for (sets, needles) in cases {
        let e = err_of(sets);
        for n in *needles {
            assert!(e.contains(n), "{sets:?}: '{e}' lacks '{n}'");
        }
    }
}

#[test]
fn contact_ratios_from_geometry() {
    let c = Config::default();
    assert!((c.stage_geometry(0).unwrap().contact_ratio - 1.7664).abs() < 1e-4);
    assert!((c.stage_geometry(1).unwrap().contact_ratio - 1.7492).abs() < 1e-4);
    let b = c.stage_geometry(0).unwrap().base_radius_m;
    assert!((b[0] - 25.372e-3).abs() < 1e-6 && (b[1] - 63.429e-3).abs() < 1e-6);
}

#[test]
fn rayleigh_from_ratios_hits_both_points() {
    let c = Config::default();
    let (a, b) = c.rayleigh();
    for (f, z) in [
        (c.damping.f1_hz, c.damping.zeta1),
        (c.damping.f2_hz, c.damping.zeta2),
    ] {
        let w = 2.0 * std::f64::consts::PI * f;
        assert!((a / (2.0 * w) + b * w / 2.0 - z).abs() < 1e-12);
    }
}

#[test]
fn readme_configuration_reference_is_the_printed_default() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/cli.md")).unwrap();
    let printed = Config::default().to_documented_toml();
    assert!(
        readme.contains(printed.trim()),
        "docs/cli.md's configuration reference differs from `gearbox config`: regenerate it"
    );
}

#[test]
fn rectangular_stiffness_from_single_and_double_values() {
    use gearbox::excitation::MeshStiffnessModel;
    let c = Config::default()
        .with_overrides(&[
            "mesh.stage1.single_stiffness_n_per_m=1.5e8",
            "mesh.stage1.double_stiffness_n_per_m=2.7e8",
        ])
        .unwrap();
    let g = Gearbox::new(&c).unwrap();
    let eps = c.stage_geometry(0).unwrap().contact_ratio;
    let mean = 1.5e8 * (2.0 - eps) + 2.7e8 * (eps - 1.0);
    assert!((g.mesh_stiffness[0].mean() / mean - 1.0).abs() < 1e-12);
    assert!(
        (g.assembly.meshes[0].k_mean / mean - 1.0).abs() < 1e-12,
        "K uses the model's mean"
    );
    let e = err_of(&["mesh.stage2.single_stiffness_n_per_m=1e8"]);
    assert!(
        e.contains("mesh.stage2.single_stiffness_n_per_m") && e.contains("both"),
        "{e}"
    );
}
