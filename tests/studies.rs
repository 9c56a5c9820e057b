//! The studies of issue 3 (items 6-9): sweep peaks where a mesh harmonic meets a mode,
//! ball-pass lines only with bearing fluctuation, mesh-force spectra at mesh harmonics, the
//! phase-angle and mounting-position studies, and the table-driven peak attribution.

use gearbox::config::{Config, ContactModel, MeshModel};
use gearbox::dynamics::{run, RunOptions};
use gearbox::gearbox::Gearbox;
use gearbox::studies::sweep::{attribute, find_peaks, ModeLine, SweepOptions};
use gearbox::studies::{bearing, mounting, phase, spectra, sweep, Signal};

fn mode(order: usize, f: f64, share: f64) -> ModeLine {
    ModeLine {
        order,
        frequency_hz: f,
        kind: "RV".into(),
        mesh_energy_share: share,
    }
}

#[test]
fn attribution_table() {
    // cycles per input revolution 36 and 11.6 (the paper's gears)
    let cyc = [36.0, 11.6];
    let modes = [
        mode(1, 130.0, 0.03),
        mode(2, 986.0, 0.17),
        mode(3, 2645.0, 0.13),
    ];
    // (rpm, expected best (stage, k, mode))
    let cases = [
        (60.0 * 986.0 / 11.6, (2, 1, 2)),          // f_m2 = f_2
        (60.0 * 986.0 / 36.0, (1, 1, 2)),          // f_m1 = f_2
        (60.0 * 2645.0 / (2.0 * 36.0), (1, 2, 3)), // 2 f_m1 = f_3
        (60.0 * 130.0 / (4.0 * 11.6), (2, 4, 1)),  // 4 f_m2 = f_1
    ];
    let names = ["stage1".to_string(), "stage2".to_string()];
    for (rpm, (s, k, m)) in cases {
        let a = attribute(rpm, cyc, &names, &modes, 0.02);
        let b = a
            .first()
            .unwrap_or_else(|| panic!("nothing attributed at {rpm} rpm"));
        assert_eq!((b.stage, b.k, b.mode), (s, k, m), "at {rpm} rpm: {a:?}");
        assert_eq!(b.line, format!("f_m{s}"));
        assert!(b.mismatch.abs() < 1e-12);
        assert!((b.coincidence_rpm - rpm).abs() < 1e-9);
    }
    // far from every coincidence: nothing within 2%
    assert!(attribute(60.0 * 986.0 / 11.6 * 1.1, cyc, &names, &modes[1..2], 0.02).is_empty());
}

#[test]
fn find_peaks_uses_relative_prominence() {
    let x: Vec<f64> = (0..11).map(|i| i as f64 * 10.0).collect();
    //           0    10   20   30   40    50   60   70   80   90   100
    let y = [1.0, 1.0, 3.0, 1.0, 1.05, 1.0, 1.0, 50.0, 1.0, 1.1, 1.0];
    let p = find_peaks(&x, &y, 0.2);
    let at: Vec<usize> = p.iter().map(|q| q.index).collect();
    // the small 3x peak survives next to the 50x one; the 5% and 10% bumps do not
    assert_eq!(at, vec![2, 7]);
    assert!((p[0].prominence - 2.0).abs() < 1e-12);
    assert!((p[0].rpm - 20.0).abs() < 1e-12, "symmetric peak: no shift");
}

#[test]
fn sweep_finds_peak_where_harmonic_meets_mode() {
    // Constructed case: only stage 2 excites (a pure f_m2 transmission error, constant mesh
    // stiffness), stage 1 constant and without error, no bearing fluctuation. Mode 2 of the
    // model (the strongly mesh-coupled torsional mode near 1 kHz) meets f_m2 at
    // n = 60 f_2 / (z_p2 z_p1 / z_g1).
    let mut c = Config::default();
    c.mesh.stage1.model = MeshModel::Constant;
    c.mesh.stage2.model = MeshModel::Constant;
    c.mesh.stage1.te_amplitudes_m = vec![0.0];
    c.mesh.stage2.te_amplitudes_m = vec![2e-6];
    c.bearing.fluctuation_n_per_m = 0.0;
    // a linear resonance: the linear mesh (with backlash the teeth separate near the peak
    // and the softening moves it to lower speeds)
    c.mesh.stage1.contact = ContactModel::Linear;
    c.mesh.stage2.contact = ContactModel::Linear;
    let gb = Gearbox::new(&c).unwrap();
    let m = gb.modes().unwrap();
    let f2 = m.modes[1].frequency_hz;
    let n_pred = 60.0 * f2 / gb.mesh_cycles_per_input_rev()[1];
    let o = SweepOptions {
        from_rpm: (n_pred * 0.92 / 25.0).round() * 25.0,
        to_rpm: (n_pred * 1.08 / 25.0).round() * 25.0,
        step_rpm: 25.0,
        transient_decay_times: 1.0,
        record_cycles: 30.0,
        steps_per_period: 20.0,
        ..Default::default()
    };
    let r = sweep::sweep(&c, &o, None).unwrap();
    let cv = r.curve("stage 2 dynamic RMS").unwrap();
    let top = cv
        .peaks
        .iter()
        .max_by(|a, b| a.peak.value.total_cmp(&b.peak.value))
        .expect("a peak");
    assert!(
        (top.peak.rpm - n_pred).abs() / n_pred < 0.03,
        "peak at {} rpm, predicted {n_pred}",
        top.peak.rpm
    );
    let best = &top.coincidences[0];
    assert_eq!(
        (best.stage, best.k, best.mode),
        (2, 1, 2),
        "{:?}",
        top.coincidences
    );
    // the resonance is a real amplification: well above the sweep's end values
    assert!(top.peak.value > 3.0 * cv.values[0].max(*cv.values.last().unwrap()));
}

/// A sweep of the three-stage reducer (any train): the result carries the three mesh orders
/// and their Campbell lines by name, and its peak sits where `modes` puts a natural frequency
/// on a mesh-order line, within the sweep's step. Constructed case: constant mesh stiffness,
/// the linear contact, a transmission error on the middle mesh only, so that mode 2 (1190 Hz,
/// torsional, 8 % of its strain energy in that mesh) is met by f_m(stage2) = 7.2 n / 60 alone.
/// Short windows: nine speeds of 0.04 s each.
#[test]
fn three_stage_sweep_names_every_mesh_order_and_finds_the_predicted_peak() {
    let mut sets = Vec::new();
    for m in ["stage1", "stage2", "stage3"] {
        sets.push(format!("meshes.{m}.model=\"constant\""));
        sets.push(format!("meshes.{m}.contact=\"linear\""));
        let te = if m == "stage2" { "2e-6" } else { "0.0" };
        sets.push(format!("meshes.{m}.te_amplitudes_m=[{te}]"));
    }
    let c = system_file("three_stage.toml")
        .with_overrides(&sets)
        .unwrap();
    let gb = Gearbox::new(&c).unwrap();
    let cycles = gb.mesh_cycles_per_input_rev();
    assert!((cycles[1] - 18.0 * 20.0 / 50.0).abs() < 1e-12);
    let modes = gb.modes().unwrap();
    let f2 = modes.modes[1].frequency_hz;
    let n_pred = 60.0 * f2 / cycles[1];
    let step = (0.015 * n_pred).round();
    let o = SweepOptions {
        from_rpm: (n_pred - 4.0 * step).round(),
        to_rpm: (n_pred + 4.0 * step).round(),
        step_rpm: step,
        transient_decay_times: 0.25,
        transient_cycles: 5.0,
        record_cycles: 8.0,
        steps_per_period: 10.0,
        ..Default::default()
    };
    let r = sweep::sweep(&c, &o, None).unwrap();
    assert_eq!(r.rpm.len(), 9);
    let v = serde_json::to_value(&r).unwrap();
    let names: Vec<&str> = v["mesh_orders"]
        .as_array()
        .unwrap()
        .iter()
        .map(|o| o["mesh"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["stage1", "stage2", "stage3"]);
    for (o, c) in v["mesh_orders"].as_array().unwrap().iter().zip(&cycles) {
        assert_eq!(o["cycles_per_input_rev"].as_f64().unwrap(), *c);
    }
    let lines = v["campbell_lines"].as_array().unwrap();
    assert_eq!(lines.len(), 3 * sweep::K_MAX);
    let third = lines
        .iter()
        .find(|l| l["mesh"] == "stage3" && l["harmonic"] == 3)
        .unwrap();
    let f = third["frequency_hz"][0].as_f64().unwrap();
    assert!((f - 3.0 * cycles[2] * r.rpm[0] / 60.0).abs() < 1e-9, "{f}");
    let cv = r.curve("stage 2 dynamic RMS").unwrap();
    let top = cv
        .peaks
        .iter()
        .max_by(|a, b| a.peak.value.total_cmp(&b.peak.value))
        .expect("a peak");
    assert!(
        (top.peak.rpm - n_pred).abs() <= step,
        "peak at {} rpm, mode 2 ({f2} Hz) on f_m(stage2) at {n_pred} rpm, step {step}",
        top.peak.rpm
    );
    let best = &top.coincidences[0];
    assert_eq!(
        (best.mesh.as_str(), best.k, best.mode),
        ("stage2", 1, 2),
        "{:?}",
        top.coincidences
    );
    assert!(top.peak.value > 2.0 * cv.values[0].max(*cv.values.last().unwrap()));
    let t = sweep::table(&r);
    assert!(t.contains("stage3 f_m3 = 2.4000"), "{t}");
}

#[test]
fn ball_pass_sidebands_only_with_bearing_fluctuation() {
    let c = Config::default();
    let s = bearing::study(
        &c,
        &|_| vec![Signal::BearingAcceleration(0, 0)],
        0.1,
        0.5,
        1000.0,
    )
    .unwrap();
    assert!(s.k_a_n_per_m > 0.0);
    for name in ["f_m1 - f_b(input)", "f_m1 + f_b(input)"] {
        let l = s
            .lines
            .iter()
            .find(|l| l.line == name)
            .unwrap_or_else(|| panic!("{name} missing"));
        assert!(
            l.with_ka > 10.0 * l.without_ka,
            "{name}: with {} without {}",
            l.with_ka,
            l.without_ka
        );
    }
    // the mesh force is almost unaffected (paper Section 7.4)
    assert!(
        s.mesh_max_change.iter().all(|c| c.abs() < 0.05),
        "{:?}",
        s.mesh_max_change
    );
}

#[test]
fn mesh_force_spectrum_largest_lines_are_mesh_harmonics() {
    let gb = Gearbox::paper();
    let r = run(
        &gb,
        &RunOptions {
            duration_s: 0.6,
            discard_s: 0.1,
            record_every: 1,
        },
        None,
    )
    .unwrap();
    for stage in 0..2 {
        let a = spectra::analyse(&gb, &r, Signal::MeshForce(stage), 3, 3000.0);
        assert_eq!(a.peaks.len(), 3);
        for p in &a.peaks {
            let name = p
                .line
                .as_deref()
                .unwrap_or_else(|| panic!("unnamed peak {p:?}"));
            assert!(
                !name.contains("f_b"),
                "stage {}: {name} at {} Hz",
                stage + 1,
                p.frequency_hz
            );
            assert!(name.contains("f_m"), "{name}");
        }
    }
}

#[test]
fn phase_angle_changes_intermediate_deflection() {
    let s = phase::study(&Config::default(), &phase::angles(), None).unwrap();
    assert_eq!(s.cases.len(), 15);
    assert!(s.cases.iter().all(|c| c.node >= 14 && c.node <= 22));
    let (lo, hi) = (s.min_deflection, s.max_deflection);
    assert!(
        hi.1 > 1.05 * lo.1,
        "deflection hardly varies: {lo:?} {hi:?}"
    );
    assert_ne!(lo.0, hi.0);
    assert!(phase::angles().contains(&lo.0) && phase::angles().contains(&hi.0));
    assert!(phase::table(&s).contains("minimum deflection"));
}

#[test]
fn mounting_study_reports_maximum_frequency_change() {
    let s = mounting::study(&Config::default(), 2).unwrap();
    assert_eq!(s.types.len(), 2);
    for t in &s.types {
        assert_eq!(t.positions.len(), 5);
        let (ch, order) = t.max_frequency_change;
        assert!(ch.is_finite() && ch > 0.0 && (1..=20).contains(&order));
        assert!(t.positions.iter().all(|p| p.nodes[0] != p.nodes[1]));
    }
    // type 1 moves only the second-stage pinion: lambda 37.5 .. 87.5 %
    let l: Vec<f64> = s.types[0].positions.iter().map(|p| p.lambda).collect();
    assert!((l[0] - 0.375).abs() < 1e-12 && (l[4] - 0.875).abs() < 1e-12);
    assert!(mounting::table(&s).contains("maximum frequency change"));
}

#[test]
fn signal_names_parse() {
    let gb = Gearbox::paper();
    assert_eq!(Signal::parse("mesh2", &gb).unwrap(), Signal::MeshForce(1));
    assert_eq!(
        Signal::parse("accel:input_a:w", &gb).unwrap(),
        Signal::BearingAcceleration(0, 1)
    );
    assert_eq!(
        Signal::parse("force:4:v", &gb).unwrap(),
        Signal::BearingForce(3, 0)
    );
    assert!(Signal::parse("accel:nowhere:v", &gb).is_err());
    assert!(Signal::parse("accel:1:x", &gb).is_err());
}

fn system_file(name: &str) -> Config {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("systems")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap();
    gearbox::fmu::system::parse(&text, name).unwrap().config
}

/// The phase angle study between two named meshes: on the paper's gearbox as items
/// (systems/paper_items.toml, meshes stage1,stage2) it turns the output shaft about the
/// intermediate one and gives the paper study's intermediate-shaft deflection at every angle
/// (1e-9 relative); on the three-stage reducer the deflection of the shared shaft varies with
/// the angle; meshes on no common shaft are refused.
#[test]
fn phase_study_between_named_meshes() {
    let paper = phase::study(&Config::default(), &phase::angles(), None).unwrap();
    let named = phase::study_meshes(
        &system_file("paper_items.toml"),
        ["stage1", "stage2"],
        &phase::angles(),
        None,
    )
    .unwrap();
    assert!((named.file_beta_deg.unwrap() - 180.0).abs() < 1e-9);
    assert_eq!(named.moved_shaft.as_deref(), Some("output"));
    assert_eq!(named.cases.len(), paper.cases.len());
    for (a, b) in named.cases.iter().zip(&paper.cases) {
        assert_eq!(a.beta_deg, b.beta_deg);
        let (x, y) = (
            a.intermediate_max_deflection_m,
            b.intermediate_max_deflection_m,
        );
        assert!(
            (x - y).abs() <= 1e-9 * y,
            "beta {}: {x} against {y}",
            a.beta_deg
        );
    }
    let three = phase::study_meshes(
        &system_file("three_stage.toml"),
        ["stage1", "stage2"],
        &[60.0, 180.0, 300.0],
        None,
    )
    .unwrap();
    assert_eq!(three.shaft, "second");
    let d: Vec<f64> = three
        .cases
        .iter()
        .map(|c| c.intermediate_max_deflection_m)
        .collect();
    assert!(
        d.iter().cloned().fold(0.0, f64::max) > 1.05 * d.iter().cloned().fold(1.0, f64::min),
        "{d:?}"
    );
    let e = phase::study_meshes(
        &system_file("three_stage.toml"),
        ["stage1", "stage3"],
        &[180.0],
        None,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("--meshes") && e.contains("share no shaft"),
        "{e}"
    );
}

/// The mounting position study of a named gear: on systems/paper_items.toml, pinion2 at the
/// paper's type-1 positions (lambda 37.5 ... 87.5 %) gives the paper study's type-1
/// frequencies (1e-9 relative); on the three-stage reducer a position where its face would
/// overlap another gear is left out with the reason, and a gear's face that would leave the
/// shaft too.
#[test]
fn mounting_study_of_a_named_gear() {
    let paper = mounting::study(&Config::default(), 2).unwrap();
    let l = [0.375, 0.5, 0.625, 0.75, 0.875];
    let named = mounting::named::study(&system_file("paper_items.toml"), "pinion2", &l).unwrap();
    assert!(named.skipped.is_empty(), "{:?}", named.skipped);
    for (a, b) in named.positions.iter().zip(&paper.types[0].positions) {
        assert_eq!(a.node, b.nodes[1]);
        for (x, y) in a.frequencies_hz.iter().zip(&b.frequencies_hz) {
            assert!(
                (x - y).abs() <= 1e-9 * y,
                "lambda {}: {x} against {y} Hz",
                a.lambda
            );
        }
    }
    assert!((named.max_frequency_change.0 - paper.types[0].max_frequency_change.0).abs() < 1e-9);
    let three = mounting::named::study(
        &system_file("three_stage.toml"),
        "pinion2",
        &[0.0, 0.25, 0.5, 0.75],
    )
    .unwrap();
    let run: Vec<f64> = three.positions.iter().map(|p| p.position_m).collect();
    assert_eq!(run, [0.05, 0.1]);
    assert!(three.skipped[0].reason.contains("leaves the shaft"));
    assert!(
        three.skipped[1].reason.contains("gear1"),
        "{:?}",
        three.skipped
    );
    assert!(three.max_frequency_change.0 > 0.0);
}

/// The shaft stiffness study on any train: per shaft by name the largest deflection and the
/// end-load difference of its bearings; stiffer shafts deflect less; no paper columns.
#[test]
fn stiffness_study_of_a_system_file() {
    use gearbox::studies::stiffness;
    let s = stiffness::study(&system_file("three_stage.toml"), &[0.5, 2.0], None, None).unwrap();
    assert!(!s.paper);
    let (soft, stiff) = (&s.cases[0], &s.cases[1]);
    assert_eq!(soft.bearing_shafts, ["input", "second", "third", "output"]);
    for (a, b) in soft.max_deflection.iter().zip(&stiff.max_deflection) {
        assert!(b.1 < a.1, "{a:?} {b:?}");
    }
    let t = stiffness::table(&s);
    assert!(
        t.contains("third max (um)") && !t.contains("Table 7"),
        "{t}"
    );
    // the paper's other studies refuse another file with the study and the reason
    let e = bearing::study(
        &system_file("paper_items.toml"),
        &bearing::default_signals,
        0.01,
        0.01,
        2000.0,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("bearing stiffness variation") && e.contains("paper's layout file"),
        "{e}"
    );
}
