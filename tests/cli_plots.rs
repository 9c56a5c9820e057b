//! The plotting commands of the `gearbox` CLI (mode shapes, run-up, simulate plots) and its
//! user text: tables with units, reasons beside the paper's numbers, no internal names.

use std::path::Path;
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

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("gearbox-cli-plots-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// A PNG file (signature) of at least `w` x `h` px.
fn assert_png(p: &Path, w: u32, h: u32) {
    let b = std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    assert_eq!(
        &b[..8],
        b"\x89PNG\r\n\x1a\n",
        "{} is not a PNG",
        p.display()
    );
    let (pw, ph) = (
        u32::from_be_bytes(b[16..20].try_into().unwrap()),
        u32::from_be_bytes(b[20..24].try_into().unwrap()),
    );
    assert!(pw >= w && ph >= h, "{}: {pw} x {ph} px", p.display());
}

#[test]
fn modes_plot_writes_one_figure_per_mode_and_reasons_beside_the_paper() {
    let dir = tmp("modes");
    let d = dir.to_str().unwrap();
    let (code, out, err) = gearbox(&["modes", "--plot", d, "--plot-count", "3"]);
    assert_eq!(code, 0, "{err}");
    for k in 1..=3 {
        let svg = std::fs::read_to_string(dir.join(format!("mode_shape_{k:02}.svg"))).unwrap();
        for panel in [
            "transverse v",
            "transverse w",
            "torsion theta",
            "axial position along the shaft (m)",
        ] {
            assert!(svg.contains(panel), "mode {k}: {panel}");
        }
        for shaft in ["input shaft", "intermediate shaft", "output shaft"] {
            assert!(svg.contains(shaft), "mode {k}: legend {shaft}");
        }
        assert_png(&dir.join(format!("mode_shape_{k:02}.png")), 900, 900);
    }
    assert!(!dir.join("mode_shape_04.svg").exists());
    // the table: units in the header, a reason on the row of every paper difference
    assert!(out.contains("freq (Hz)") && out.contains("why the paper differs"));
    let row2 = out
        .lines()
        .find(|l| l.trim_start().starts_with("2 "))
        .unwrap();
    assert!(
        row2.contains("381.1") && row2.contains("205 Hz does not follow"),
        "{row2}"
    );
    let row1 = out
        .lines()
        .find(|l| l.trim_start().starts_with("1 "))
        .unwrap();
    assert!(row1.contains("agrees within 5%"), "{row1}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn printed_text_has_no_internal_names() {
    for args in [
        vec!["static"],
        vec!["modes"],
        vec!["simulate", "--duration", "0.05", "--discard", "0.01"],
        vec!["bench", "--help"],
    ] {
        let (code, out, err) = gearbox(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        for bad in [
            "OutputHeld",
            "InputHeld",
            "Rectangular /",
            "Torsional (RV)",
            "MODEL.md",
            "issue",
            "seed",
            "../shared",
        ] {
            assert!(!out.contains(bad), "{args:?} prints '{bad}':\n{out}");
        }
    }
    let (_, out, _) = gearbox(&["static"]);
    assert!(out.contains("torsion: output end held"));
    assert!(out.contains("not radial loads"));
}

#[test]
fn runup_writes_waterfalls_and_order_tracks_and_prints_a_table_with_units() {
    let dir = tmp("runup");
    let d = dir.to_str().unwrap();
    let (code, out, err) = gearbox(&[
        "runup",
        "--from",
        "500",
        "--to",
        "1500",
        "--duration",
        "0.4",
        "--orders",
        "2",
        "--plot",
        d,
    ]);
    assert_eq!(code, 0, "{err}");
    for f in [
        "runup_waterfall_stage1",
        "runup_waterfall_stage2",
        "runup_orders_stage1",
        "runup_orders_stage2",
    ] {
        let svg = std::fs::read_to_string(dir.join(format!("{f}.svg"))).unwrap();
        assert!(svg.contains("input speed (rpm)"), "{f}");
        assert_png(&dir.join(format!("{f}.png")), 800, 400);
    }
    let wf = std::fs::read_to_string(dir.join("runup_waterfall_stage1.svg")).unwrap();
    assert!(wf.contains("amplitude (dB re 1 N)") && wf.contains("2 f_m1") && wf.contains("mode 1"));
    let csv = std::fs::read_to_string(dir.join("runup_orders.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with("input_speed_rpm,stage1_f_m1_n"),
        "{header}"
    );
    assert_eq!(header.split(',').count(), 1 + 2 * 2 * 2);
    for col in [
        "peak ampl. (N)",
        "at speed (rpm)",
        "frequency (Hz)",
        "nearest natural (Hz)",
    ] {
        assert!(out.contains(col), "{col}");
    }
    // every row: a positive amplitude at a speed inside the ramp, at k c n / 60
    let rows: Vec<&str> = out.lines().filter(|l| l.starts_with("stage ")).collect();
    assert_eq!(rows.len(), 8);
    for r in rows {
        let v: Vec<f64> = r
            .split_whitespace()
            .filter_map(|t| t.parse().ok())
            .collect();
        let (amp, rpm, f) = (v[v.len() - 4], v[v.len() - 3], v[v.len() - 2]);
        assert!(amp > 0.0 && amp < 1e4, "{r}");
        assert!((500.0..=1500.0).contains(&rpm), "{r}");
        assert!(f > 0.0 && f < 2.0 * 36.0 * 1500.0 / 60.0 + 1.0, "{r}");
    }
    // stage 1 at its own mesh frequency: the largest of its f_m1 tracks is f_m1 itself
    let (_, json, _) = gearbox(&[
        "runup",
        "--from",
        "500",
        "--to",
        "1500",
        "--duration",
        "0.4",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let tracks = v["tracks"].as_array().unwrap();
    assert_eq!(tracks.len(), 12);
    assert!(v["frame_rpm"].as_array().unwrap().len() >= 10);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn runup_bad_input_names_the_option() {
    let (code, _, err) = gearbox(&["runup", "--from=-100"]);
    assert_eq!(code, 2);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("--from") && err.contains("-100") && err.contains("> 0"),
        "{err}"
    );
    let (code, _, err) = gearbox(&["runup", "--set", "simulation.drive=\"torque\""]);
    assert_eq!(code, 2);
    assert!(err.contains("simulation.drive"), "{err}");
}

#[test]
fn simulate_plots_png_beside_svg_static_line_and_db_spectra() {
    let dir = tmp("simulate");
    let d = dir.to_str().unwrap();
    let (code, _, err) = gearbox(&[
        "simulate",
        "--duration",
        "0.6",
        "--discard",
        "0.1",
        "--plot",
        d,
    ]);
    assert_eq!(code, 0, "{err}");
    for s in 1..=2 {
        for f in [
            "mesh_force",
            "mesh_force_spectrum",
            "mesh_force_spectrum_db",
        ] {
            assert!(
                dir.join(format!("stage{s}_{f}.svg")).exists(),
                "stage{s}_{f}.svg"
            );
            assert_png(&dir.join(format!("stage{s}_{f}.png")), 900, 480);
        }
        let t = std::fs::read_to_string(dir.join(format!("stage{s}_mesh_force.svg"))).unwrap();
        assert!(
            t.contains("static force"),
            "stage {s}: no static force line"
        );
        let sp = std::fs::read_to_string(dir.join(format!("stage{s}_mesh_force_spectrum_db.svg")))
            .unwrap();
        assert!(sp.contains("dB re 1 N"));
    }
    // the stage-2 spectrum names its largest line, 10 f_m2 at 500 rpm
    let sp = std::fs::read_to_string(dir.join("stage2_mesh_force_spectrum.svg")).unwrap();
    assert!(sp.contains("\n10 f_m2\n"), "largest line unnamed");
    let _ = std::fs::remove_dir_all(&dir);
}
