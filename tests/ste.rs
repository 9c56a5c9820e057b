//! Static transmission error over a mesh cycle (seed Section 5.2).

use gearbox::config::{Config, MeshModel};
use gearbox::gearbox::Gearbox;

#[test]
fn constant_stiffness_gives_flat_ste() {
    let mut c = Config::default();
    c.mesh.stage1.model = MeshModel::Constant;
    c.mesh.stage2.model = MeshModel::Constant;
    let g = Gearbox::new(&c).unwrap();
    for stage in 0..2 {
        let s = g.ste(stage, 40).unwrap();
        assert!(
            s.peak_to_peak_m < 1e-12 * s.mean_m.abs(),
            "{}",
            s.peak_to_peak_m
        );
        // train statically determinate in torsion: STE = F / k
        assert!((s.mean_m * 2.4e8 - gearbox::paper::STATIC_MESH_FORCES_N[stage]).abs() < 0.05);
    }
}

#[test]
fn rectangular_stiffness_gives_two_level_ste_with_double_contact_share() {
    let g = Gearbox::paper();
    let samples = 1000;
    for stage in 0..2 {
        let eps = g.config.stage_geometry(stage).unwrap().contact_ratio;
        let s = g.ste(stage, samples).unwrap();
        let (single, double) = match &g.mesh_stiffness[stage] {
            gearbox::excitation::MeshStiffness::Rectangular(r) => (r.k_single(), r.k_double()),
            other => panic!("default model is rectangular, got {other:?}"),
        };
        let f = gearbox::paper::STATIC_MESH_FORCES_N[stage];
        // the largest STE (single contact) and smallest (double contact) are F/k of each
        let hi = s.ste_m.iter().cloned().fold(f64::MIN, f64::max);
        let lo = s.ste_m.iter().cloned().fold(f64::MAX, f64::min);
        assert!((hi * single / f - 1.0).abs() < 1e-4, "single-contact STE");
        assert!((lo * double / f - 1.0).abs() < 1e-4, "double-contact STE");
        let share =
            s.ste_m.iter().filter(|&&x| x < 0.5 * (hi + lo)).count() as f64 / samples as f64;
        assert!(
            (share - (eps - 1.0)).abs() <= 1.0 / samples as f64 + 1e-12,
            "double share {share} vs {}",
            eps - 1.0
        );
        // mean stiffness of the wave is the configured mean
        let mean_k: f64 = s.stiffness_n_per_m.iter().sum::<f64>() / samples as f64;
        assert!((mean_k / 2.4e8 - 1.0).abs() < 2e-3, "{mean_k}");
    }
}
