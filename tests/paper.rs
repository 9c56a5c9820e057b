//! The paper's checks (configuration: paper element, output torsion held, 95 DOF, constant
//! mesh stiffness 2.4e8 N/m, phase angle 180 deg). Tolerances as the issue sets them; the
//! paper's other numbers are reported by `gearbox modes` / `gearbox static`, not asserted
//! (MODEL.md section 7: Table 4 modes 2-8 do not follow from Tables 1-3).

use gearbox::config::{Config, MeshModel};
use gearbox::gearbox::Gearbox;
use gearbox::paper;

fn paper_config() -> Config {
    let mut c = Config::default();
    c.mesh.stage1.model = MeshModel::Constant;
    c.mesh.stage2.model = MeshModel::Constant;
    c
}

#[test]
fn ninety_five_dof() {
    assert_eq!(Gearbox::new(&paper_config()).unwrap().assembly.n(), 95);
}

#[test]
fn static_mesh_forces_and_maxima_nodes() {
    let r = Gearbox::new(&paper_config()).unwrap().statics().unwrap();
    assert!(
        (r.mesh_forces_n[0] - 457.2).abs() < 0.05,
        "{}",
        r.mesh_forces_n[0]
    );
    assert!(
        (r.mesh_forces_n[1] - 1418.9).abs() < 0.05,
        "{}",
        r.mesh_forces_n[1]
    );
    let nodes: Vec<usize> = r.shafts.iter().map(|s| s.node).collect();
    assert_eq!(
        nodes,
        vec![7, 20, 29],
        "static maxima at the gear nodes (Section 5.1)"
    );
}

#[test]
fn first_natural_frequency_within_5_percent_of_128_hz() {
    let r = Gearbox::new(&paper_config()).unwrap().modes().unwrap();
    let f = r.modes[0].frequency_hz;
    assert!((f / 128.0 - 1.0).abs() < 0.05, "{f}");
    assert_eq!(r.modes[0].kind, gearbox::solve::modal::ModeKind::Torsional);
}

#[test]
fn first_frequency_at_quarter_and_half_shaft_stiffness() {
    for (k, expect) in [
        (0.25, paper::FIRST_FREQUENCY_AT_025K_HZ),
        (0.5, paper::FIRST_FREQUENCY_AT_05K_HZ),
    ] {
        let mut c = paper_config();
        c.shaft.stiffness_factor = k;
        let f = Gearbox::new(&c).unwrap().modes().unwrap().modes[0].frequency_hz;
        assert!((f / expect - 1.0).abs() < 0.05, "{k}k: {f} vs {expect}");
    }
}

#[test]
fn modes_11_and_12_within_1_percent() {
    let r = Gearbox::new(&paper_config()).unwrap().modes().unwrap();
    for (order, expect) in [(11, 6689.0), (12, 6691.0)] {
        let f = r.modes[order - 1].frequency_hz;
        assert!(
            (f / expect - 1.0).abs() < 0.01,
            "mode {order}: {f} vs {expect}"
        );
    }
}
