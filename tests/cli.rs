//! The `gearbox` command line: JSON documents, tables, errors and exit codes.

use std::process::Command;

fn gearbox(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gearbox"))
        .args(args)
        .output()
        .expect("run gearbox");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn modes_json_document() {
    let (code, out, _) = gearbox(&["modes", "--json", "--count", "12"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["dof"], 95);
    assert_eq!(v["rigid_body_modes"], 0);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 12);
    for key in [
        "order",
        "frequency_hz",
        "kind",
        "shaft",
        "mesh_energy_share",
    ] {
        assert!(modes[0].get(key).is_some(), "modes[0].{key}");
    }
    assert_eq!(modes[0]["order"], 1);
    assert_eq!(modes[0]["kind"], "torsional");
}

#[test]
fn static_json_document() {
    let (code, out, _) = gearbox(&["static", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let f = v["mesh_forces_n"].as_array().unwrap();
    assert!((f[0].as_f64().unwrap() - 457.2).abs() < 0.05);
    assert!((f[1].as_f64().unwrap() - 1418.9).abs() < 0.05);
    let shafts = v["shafts"].as_array().unwrap();
    assert_eq!(shafts.len(), 3);
    assert_eq!(shafts[1]["name"], "intermediate");
    assert_eq!(shafts[1]["node"], 20);
    assert!(shafts[0]["max_deflection_m"].as_f64().unwrap() > 0.0);
    let b = v["bearings"].as_array().unwrap();
    assert_eq!(b.len(), 6);
    assert_eq!(b[5]["node"], 32);
    assert_eq!(b[0]["force_n"].as_array().unwrap().len(), 2);
    assert!(v["equilibrium_residual_n"].as_f64().unwrap() < 1e-6);
}

#[test]
fn tables_and_config_print() {
    let (code, out, _) = gearbox(&["static"]);
    assert_eq!(code, 0);
    assert!(out.contains("force balance") && out.contains("stage2"));
    let (code, out, _) = gearbox(&[
        "modes",
        "--count",
        "3",
        "--set",
        "shaft.formulation=timoshenko",
    ]);
    assert_eq!(code, 0);
    assert!(out.contains("timoshenko element") && out.contains("159 DOF"));
    let (code, out, _) = gearbox(&["config"]);
    assert_eq!(code, 0);
    assert!(out.contains("phase_angle_deg = 180.0  # two-stage phase angle beta (deg)"));
    let (code, out, _) = gearbox(&["ste"]);
    assert_eq!(code, 0);
    assert!(out.contains("stage1"));
}

#[test]
fn bad_input_gives_one_clear_message_and_exit_code_2() {
    let (code, out, err) = gearbox(&["static", "--set", "shaft.input.length_m=-1"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("shaft.input.length_m = -1: must be finite and > 0"),
        "{err}"
    );
    assert!(!err.contains("panicked"));
    let (code, _, err) = gearbox(&["modes", "--config", "/nonexistent/x.toml"]);
    assert_eq!(code, 2);
    assert!(err.contains("/nonexistent/x.toml"), "{err}");
}

#[test]
fn mode_shapes_file_is_written() {
    let dir = std::env::temp_dir().join(format!("gearbox-cli-{}", std::process::id()));
    let path = dir.join("shapes.csv");
    let (code, _, _) = gearbox(&["modes", "--count", "2", "--shapes", path.to_str().unwrap()]);
    assert_eq!(code, 0);
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.starts_with("mode,frequency_hz,node,shaft,x_m,v_m,w_m,theta_rad"));
    assert_eq!(
        text.lines().count(),
        1 + 2 * 32,
        "every printed mode x every node"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn simulate_json_document() {
    let (code, out, err) = gearbox(&[
        "simulate",
        "--speed-rpm",
        "500",
        "--output-torque",
        "100",
        "--duration",
        "0.12",
        "--discard",
        "0.02",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let stages = v["stages"].as_array().unwrap();
    assert_eq!(stages.len(), 2);
    for key in ["max", "min", "mean", "rms"] {
        assert!(
            stages[0]["mesh_force_n"][key].is_f64(),
            "stages[0].mesh_force_n.{key}"
        );
    }
    assert!(stages[1]["dynamic_load_factor"].as_f64().unwrap() > 1.0);
    assert!(stages[0]["contact_loss"]["occurred"].is_boolean());
    assert_eq!(v["bearings"].as_array().unwrap().len(), 6);
    // 0.12 s at the automatic step of 500 rpm, 5e-6 s
    assert_eq!(v["steps"], 24_000);
}

#[test]
fn simulate_writes_csv_and_plots() {
    let dir = std::env::temp_dir().join(format!("gearbox-sim-{}", std::process::id()));
    let csv = dir.join("h.csv");
    let (code, _, err) = gearbox(&[
        "simulate",
        "--duration",
        "0.05",
        "--discard",
        "0.01",
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("time_s,stage1_mesh_force_n,stage2_mesh_force_n"));
    // 0.04 s recorded at every automatic step of 5e-6 s
    assert_eq!(text.lines().count(), 1 + 8000);
    let svg = std::fs::read_to_string(dir.join("stage1_mesh_force_spectrum.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("f_m1") && svg.contains("spectrum, 500.0 rpm"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn simulate_with_inputs_follows_the_table_per_hold_step() {
    let dir = std::env::temp_dir().join(format!("gearbox-inputs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let inputs = dir.join("in.csv");
    // 500 rpm; load torque 100 N m, stepping to 200 N m at 0.02 s.
    std::fs::write(
        &inputs,
        "\"time\",\"input.speed\",\"output.loadTorque\"\n0,52.35987755982988,100\n0.02,52.35987755982988,100\n0.02,52.35987755982988,200\n0.04,52.35987755982988,200\n",
    )
    .unwrap();
    let csv = dir.join("h.csv");
    let (code, _, err) = gearbox(&[
        "simulate",
        "--set",
        "boundary.torsion=input_held",
        "--inputs",
        inputs.to_str().unwrap(),
        "--hold",
        "1e-3",
        "--duration",
        "0.04",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 41, "t = 0 and every 1 ms to 40 ms");
    assert_eq!(rows[0][0], 0.0);
    assert!((rows[40][0] - 0.04).abs() < 1e-12);
    // At t = 0 the static input torque of 100 N m: 100 / 8.6207 N m.
    let col = text
        .lines()
        .next()
        .unwrap()
        .split(',')
        .position(|h| h == "input_torque_n_m")
        .unwrap();
    assert!((rows[0][col] - 11.6).abs() < 0.01, "{}", rows[0][col]);
    let mean = |a: usize, b: usize| rows[a..b].iter().map(|r| r[col]).sum::<f64>() / (b - a) as f64;
    let (before, after) = (mean(10, 21), mean(30, 41));
    assert!(after > 1.5 * before, "input torque {before} -> {after} N m");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn simulate_with_a_bad_input_table_names_the_column() {
    let dir = std::env::temp_dir().join(format!("gearbox-badinputs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let inputs = dir.join("in.csv");
    std::fs::write(&inputs, "time,speed\n0,1\n").unwrap();
    let (code, _, err) = gearbox(&["simulate", "--inputs", inputs.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(
        err.contains("column = speed") && err.contains("must be one of"),
        "{err}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// Malformed or inconsistent configuration files: one line on stderr with the key (where
/// there is one) and the line of the file, exit code 2, no panic, nothing on stdout.
#[test]
fn malformed_config_files_name_key_and_line_without_a_panic() {
    let dir = std::env::temp_dir().join(format!("gearbox-cli-cfg-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // (what, file text, needles in the message)
    let cases: [(&str, &str, &[&str]); 14] = [
        (
            "syntax error",
            "[shaft]\nformulation = \"paper\"\n[gear\nmodule_m = 1e-3\n",
            &["line 3"],
        ),
        (
            "unterminated string",
            "[shaft]\nformulation = \"paper\n",
            &["line 2"],
        ),
        (
            "duplicate key",
            "[gear]\nmodule_m = 1e-3\nmodule_m = 2e-3\n",
            &["line 3", "module_m"],
        ),
        (
            "wrong type",
            "[shaft.input]\nlength_m = \"long\"\n",
            &["shaft.input.length_m", "line 2", "expected a number"],
        ),
        (
            "wrong type (table for a value)",
            "[gear]\n[gear.module_m]\nx = 1\n",
            &["gear.module_m"],
        ),
        (
            "unknown key",
            "[shaft.input]\nradius_m = 0.0125\nlenght_m = 0.1\n",
            &["shaft.input.lenght_m", "line 3", "unknown key"],
        ),
        (
            "unknown section",
            "[shafts]\nlength_m = 0.1\n",
            &["shafts", "unknown key"],
        ),
        (
            "unknown choice",
            "[shaft]\nformulation = \"euler\"\n",
            &["euler", "shaft.formulation"],
        ),
        (
            "out of range",
            "# comment\n[shaft.input]\nlength_m = -1\n",
            &["shaft.input.length_m = -1", "> 0", "line 3"],
        ),
        (
            "zero mass",
            "[gear.pinion1]\nmass_kg = 0\n",
            &["gear.pinion1.mass_kg = 0", "line 2"],
        ),
        (
            "gear node beyond its shaft",
            "[gear.pinion1]\n\nnode = 20\n",
            &["gear.pinion1.node = 20", "outside its shaft", "line 3"],
        ),
        (
            "bearing node beyond its shaft",
            "[shaft.output]\nelements = 9\nbearing_nodes = [1, 11]\n",
            &["shaft.output.bearing_nodes", "outside its shaft", "line 3"],
        ),
        (
            "inconsistent bearing diameters",
            "[bearing]\nball_diameter_m = 0.04\npitch_diameter_m = 0.03\n",
            &["bearing.ball_diameter_m = 0.04", "pitch_diameter", "line 2"],
        ),
        (
            "too many elements",
            "[shaft.input]\nelements = 5000\n",
            &["shaft.input.elements = 5000", "1..=200", "line 2"],
        ),
    ];
    for (i, (what, text, needles)) in cases.iter().enumerate() {
        let path = dir.join(format!("case{i}.toml"));
        std::fs::write(&path, text).unwrap();
        let p = path.to_str().unwrap();
        for cmd in ["static", "config"] {
            let (code, out, err) = gearbox(&[cmd, "--config", p]);
            assert_eq!(code, 2, "{what} ({cmd}): exit code; stderr {err}");
            assert!(out.is_empty(), "{what} ({cmd}): stdout {out}");
            assert_eq!(err.lines().count(), 1, "{what} ({cmd}): {err}");
            assert!(
                !err.contains("panicked") && !err.contains("RUST_BACKTRACE"),
                "{what}: {err}"
            );
            assert!(err.starts_with("gearbox: "), "{what}: {err}");
            for n in *needles {
                assert!(err.contains(n), "{what} ({cmd}): lacks {n:?}: {err}");
            }
        }
    }
    // a --set overriding the file's value is not blamed on the file's line
    let path = dir.join("override.toml");
    std::fs::write(&path, "[shaft.input]\nlength_m = 0.2\n").unwrap();
    let (code, _, err) = gearbox(&[
        "static",
        "--config",
        path.to_str().unwrap(),
        "--set",
        "shaft.input.length_m=-2",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("shaft.input.length_m = -2") && !err.contains("line"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// No-load operation (zero output torque) is an operating point, not an error: the static
/// solution is zero and the run is excited by the transmission error alone.
#[test]
fn zero_load_torque_runs_with_a_zero_static_solution() {
    let (code, out, err) = gearbox(&["static", "--set", "load.output_torque_n_m=0", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let forces = v["mesh_forces_n"].as_array().expect("mesh_forces_n");
    assert!(
        forces.iter().all(|f| f.as_f64().unwrap() == 0.0),
        "{forces:?}"
    );
    // the linear mesh (pulls and pushes): a small TE-excited force around zero
    let (code, out, err) = gearbox(&[
        "simulate",
        "--paper",
        "--set",
        "load.output_torque_n_m=0",
        "--set",
        "mesh.stage1.contact=linear",
        "--set",
        "mesh.stage2.contact=linear",
        "--duration",
        "0.05",
        "--discard",
        "0.01",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let s1 = &v["stages"][0];
    assert!(s1["dynamic_load_factor"].is_null(), "{s1}");
    let max = s1["mesh_force_n"]["max"].as_f64().unwrap();
    assert!(max > 0.0 && max < 100.0, "TE-excited no-load force {max} N");
    // with backlash (the default) unloaded teeth float inside the backlash: no force
    let (code, out, err) = gearbox(&[
        "simulate",
        "--paper",
        "--set",
        "load.output_torque_n_m=0",
        "--duration",
        "0.05",
        "--discard",
        "0.01",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let s1 = &v["stages"][0];
    let (max, min) = (
        s1["mesh_force_n"]["max"].as_f64().unwrap(),
        s1["mesh_force_n"]["min"].as_f64().unwrap(),
    );
    assert!(max.abs() < 100.0 && min.abs() < 100.0, "{s1}");
    assert!(
        s1["contact"]["separation_fraction"].as_f64().unwrap() > 0.0,
        "{s1}"
    );
    // both ends held: no torque can act at all, still refused with the reason
    let (code, _, err) = gearbox(&["static", "--set", "boundary.torsion=both_held"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("both_held"), "{err}");
}

/// One line on stderr, exit code 2, nothing on stdout.
fn refused(args: &[&str]) -> String {
    let (code, out, err) = gearbox(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(out.is_empty(), "{args:?}: {out}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    err
}

#[test]
fn a_discard_beyond_the_duration_is_refused() {
    let err = refused(&["simulate", "--duration", "0.1", "--discard", "0.2"]);
    assert!(
        err.contains("simulation.discard_s = 0.2: must be < simulation.duration_s = 0.1 s")
            && err.contains("--discard"),
        "{err}"
    );
    let err = refused(&["simulate", "--duration", "0"]);
    assert!(err.contains("simulation.duration_s = 0"), "{err}");
}

#[test]
fn a_time_step_that_does_not_resolve_the_mesh_is_refused() {
    let err = refused(&["simulate", "--set", "simulation.time_step_s=1e-2"]);
    assert!(
        err.contains("simulation.time_step_s = 0.01")
            && err.contains("at least 20 steps per period")
            && err.contains("300.0 Hz at 500.0 rpm"),
        "{err}"
    );
    // the rule follows the speed: 1e-4 s resolves 500 rpm (33 steps) but not 2000 rpm
    let err = refused(&[
        "simulate",
        "--set",
        "simulation.time_step_s=1e-4",
        "--speed-rpm",
        "2000",
    ]);
    assert!(err.contains("1200.0 Hz at 2000.0 rpm"), "{err}");
}

#[test]
fn negative_numbers_reach_the_parameter_rules() {
    for args in [
        &["simulate", "--speed-rpm", "-5"][..],
        &["simulate", "--speed-rpm=-5"][..],
    ] {
        let err = refused(args);
        assert!(
            err.contains("load.input_speed_rpm = -5: must be finite and >= 0")
                && err.contains("--speed-rpm"),
            "{err}"
        );
    }
    let err = refused(&["simulate", "--duration", "-1"]);
    assert!(err.contains("simulation.duration_s = -1"), "{err}");
}

#[test]
fn negative_counts_and_classes_name_key_value_and_rule() {
    let err = refused(&["simulate", "--set", "gear.pinion1.errors.accuracy_grade=-1"]);
    assert!(
        err.contains("gear.pinion1.errors.accuracy_grade = -1: must be an ISO 1328-1 flank tolerance class 1 to 12"),
        "{err}"
    );
    let err = refused(&["simulate", "--set", "shaft.input.elements=-3"]);
    assert!(
        err.contains("shaft.input.elements = -3: must be an integer >= 0"),
        "{err}"
    );
}

#[test]
fn fmu_names_are_keys_and_misspelt_keys_get_the_nearest() {
    let (code, out, err) = gearbox(&["config", "--set", "stage1.mesh.stiffness=3e8"]);
    assert_eq!(code, 0, "{err}");
    let stage1 = out.split("[mesh.stage1]").nth(1).unwrap();
    assert!(
        stage1.contains("stiffness_n_per_m = 300000000.0"),
        "{}",
        &stage1[..300.min(stage1.len())]
    );
    let (code, out, _) = gearbox(&["config", "--set", "stage2.te.amplitude[2]=1e-6"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("te_amplitudes_m = [0.000002, 0.000001]"),
        "{out}"
    );
    let err = refused(&["simulate", "--set", "mesh.stage1.stifness_n_per_m=3e8"]);
    assert!(
        err.contains("unknown key mesh.stage1.stifness_n_per_m (did you mean mesh.stage1.stiffness_n_per_m?)"),
        "{err}"
    );
    let err = refused(&["static", "--set", "stage1.mesh.stifness=3e8"]);
    assert!(err.contains("did you mean stage1.mesh.stiffness?"), "{err}");
    // the same in a configuration file, with its line
    let dir = std::env::temp_dir().join(format!("gearbox-names-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = dir.join("c.toml");
    std::fs::write(
        &cfg,
        "[mesh.stage1]\nstiffness_n_per_m = 2.4e8\nstifness_ratio = 1.8\n",
    )
    .unwrap();
    let err = refused(&["static", "--config", cfg.to_str().unwrap()]);
    assert!(
        err.contains("line 3") && err.contains("did you mean mesh.stage1.stiffness_ratio?"),
        "{err}"
    );
    // FMU names in a file
    std::fs::write(&cfg, "[stage1.mesh]\nstiffness = 3e8\n").unwrap();
    let (code, out, err) = gearbox(&["static", "--json", "--config", cfg.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let (code, ref_out, _) = gearbox(&[
        "static",
        "--json",
        "--set",
        "mesh.stage1.stiffness_n_per_m=3e8",
    ]);
    assert_eq!(code, 0);
    assert_eq!(out, ref_out);
    std::fs::remove_dir_all(dir).unwrap();
    // the mapping itself
    let (code, out, _) = gearbox(&["config", "--names"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("| `stage1.mesh.stiffness` | `mesh.stage1.stiffness_n_per_m` | N/m |"),
        "{out}"
    );
}

#[test]
fn simulate_says_which_system_first_and_keeps_the_paper_one_flag_away() {
    let (code, out, err) = gearbox(&["simulate", "--duration", "0.03", "--discard", "0.01"]);
    assert_eq!(code, 0, "{err}");
    let first = out.lines().next().unwrap();
    assert!(
        first.starts_with(
            "# system: speed drive at 500 rpm; input end held at the prescribed speed"
        ) && first.contains("tooth contact backlash 101.5 / 102.2 um")
            && first.contains("mesh stiffness rectangular / rectangular"),
        "{first}"
    );
    let (code, out, _) = gearbox(&[
        "simulate",
        "--paper",
        "--duration",
        "0.03",
        "--discard",
        "0.01",
    ]);
    assert_eq!(code, 0);
    assert!(out
        .lines()
        .next()
        .unwrap()
        .contains("output end held in torsion"));
    // a boundary written by the user is kept
    let (code, out, _) = gearbox(&[
        "simulate",
        "--set",
        "boundary.torsion=output_held",
        "--duration",
        "0.03",
        "--discard",
        "0.01",
        "--json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["system"]["boundary"], "output_held");
}

#[test]
fn csv_is_streamed_at_the_output_interval() {
    let dir = std::env::temp_dir().join(format!("gearbox-interval-{}", std::process::id()));
    let csv = dir.join("h.csv");
    let (code, out, err) = gearbox(&[
        "simulate",
        "--duration",
        "0.05",
        "--discard",
        "0.01",
        "--output-interval",
        "5e-5",
        "--csv",
        csv.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    // the automatic 5e-6 s step resolves mesh harmonic 103 of stage 2 (9.96 kHz): 5e-5 s is
    // within its half period (5.02e-5 s)
    assert!(err.is_empty(), "5e-5 s samples what 5e-6 s resolves: {err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 800, "0.04 s every 5e-5 s");
    let t0: f64 = rows[0].split(',').next().unwrap().parse().unwrap();
    let t1: f64 = rows[1].split(',').next().unwrap().parse().unwrap();
    assert!((t1 - t0 - 5e-5).abs() < 1e-9, "{t0} {t1}");
    // the statistics stay those of every internal step
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let (code, out_all, _) = gearbox(&[
        "simulate",
        "--duration",
        "0.05",
        "--discard",
        "0.01",
        "--json",
    ]);
    assert_eq!(code, 0);
    let w: serde_json::Value = serde_json::from_str(&out_all).unwrap();
    assert_eq!(v["stages"], w["stages"]);
    // an interval that aliases the mesh force is warned about, one that is no multiple refused
    let (code, _, err) = gearbox(&[
        "simulate",
        "--duration",
        "0.05",
        "--discard",
        "0.01",
        "--output-interval",
        "2e-3",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    assert!(err.contains("warning: --output-interval 0.002 s is longer than half the period of mesh harmonic 103 of stage 2"), "{err}");
    let err = refused(&[
        "simulate",
        "--duration",
        "0.05",
        "--discard",
        "0.01",
        "--output-interval",
        "1.2e-5",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(
        err.contains("--output-interval = 0.000012: must be a whole multiple"),
        "{err}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn speed_varying_runs_warn_about_the_hold_and_say_that_the_speed_varies() {
    let dir = std::env::temp_dir().join(format!("gearbox-ramp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let inputs = dir.join("ramp.csv");
    // 500 -> 1000 rpm in 0.1 s
    std::fs::write(
        &inputs,
        "time,input.speed,output.loadTorque\n0,52.35987755982988,100\n0.1,104.71975511965977,100\n",
    )
    .unwrap();
    let (code, _, err) = gearbox(&[
        "simulate",
        "--inputs",
        inputs.to_str().unwrap(),
        "--hold",
        "1e-3",
        "--duration",
        "0.1",
        "--plot",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    // at 1000 rpm the automatic 5e-6 s step resolves harmonic 51 of f_m2 = 193.3 Hz: 1 ms >
    // 0.051 ms
    assert!(
        err.contains("warning: --hold 0.001 s is longer than half the period of mesh harmonic 51 of stage 2 (9860.0 Hz at 1000.0 rpm"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    let svg = std::fs::read_to_string(dir.join("stage1_mesh_force_spectrum.svg")).unwrap();
    assert!(svg.contains("input speed varies 500-"), "title");
    assert!(!svg.contains("f_m1"), "no harmonics of one speed marked");
    std::fs::remove_dir_all(dir).unwrap();
}
