//! `drive-simulate`: the CSV it writes is the library's run, and bad input is named.

use std::process::Command;

use dc_motor_drive::motor::Params;
use dc_motor_drive::schedule::Schedule;
use dc_motor_drive::simulate::{run, Grid, COLUMNS};

const IN: &str =
    "\"time\",\"speed.setpoint\",\"shaft.speed\"\n0,0,0\n0.0102,0,0\n0.0108,50,0\n0.05,50,20\n";

fn exe() -> Command {
    Command::new(env!("CARGO_BIN_EXE_drive-simulate"))
}

fn temp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("drive-simulate-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

#[test]
fn writes_the_library_run_with_units_in_the_header() {
    let input = temp("in.csv");
    let out = temp("out.csv");
    std::fs::write(&input, IN).unwrap();
    let status = exe()
        .args([
            "--inputs",
            input.to_str().unwrap(),
            "--stop",
            "0.05",
            "--step",
            "0.002",
        ])
        .args(["--csv", out.to_str().unwrap()])
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next().unwrap(), COLUMNS.join(","));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    let grid = Grid {
        start_s: 0.0,
        stop_s: 0.05,
        step_s: 0.002,
    };
    let want = run(Params::default(), &Schedule::parse(IN, "in").unwrap(), grid).unwrap();
    assert_eq!(rows.len(), 26);
    for (got, want) in rows.iter().zip(&want.rows) {
        assert_eq!(got.as_slice(), want.as_slice());
    }
    // the set-point jump (0.0102-0.0108 s) is sampled from t = 0.012 s on
    let sp = want.column("setpoint_rad_s").unwrap();
    assert_eq!((sp[6], sp[7]), (0.0, 50.0));
    assert!(want.column("current_a").unwrap()[25] > 0.0);
}

#[test]
fn bad_input_exits_2_naming_the_option_value_and_rule() {
    let input = temp("bad_in.csv");
    std::fs::write(&input, "time,motor.current\n0,1\n").unwrap();
    let cases: [(&[&str], &str); 4] = [
        (&["--stop", "1"], "--inputs is required"),
        (
            &["--inputs", input.to_str().unwrap(), "--stop", "1"],
            "column = motor.current: must be speed.setpoint or shaft.speed",
        ),
        (
            &["--inputs", "x.csv", "--stop", "one"],
            "--stop = one: must be a number (s)",
        ),
        (
            &["--inputs", "x.csv", "--frobnicate", "1"],
            "unknown option --frobnicate",
        ),
    ];
    for (args, message) in cases {
        let o = exe().args(args).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(message), "{args:?}: {err}");
    }
    std::fs::write(&input, IN).unwrap();
    let o = exe()
        .args([
            "--inputs",
            input.to_str().unwrap(),
            "--stop",
            "0.05",
            "--step",
            "0.003",
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--step = 0.003: must divide"), "{err}");
}
