//! Amplitude spectra: a known two-tone signal comes back with its amplitudes and names.

use gearbox::solve::spectrum::*;

#[test]
fn two_tones_on_bins_recover_amplitudes_and_names() {
    let dt = 1e-4;
    let n = 10_000; // 1 s: 1 Hz bins
    let sig: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64 * dt;
            5.0 + 2.0 * (2.0 * std::f64::consts::PI * 300.0 * t).sin()
                + 0.5 * (2.0 * std::f64::consts::PI * 600.0 * t).cos()
        })
        .collect();
    let s = amplitude_spectrum(&sig, dt);
    assert!((s.resolution_hz - 1.0).abs() < 1e-12);
    assert!((amplitude_near(&s, 300.0, 0) - 2.0).abs() < 1e-9);
    assert!((amplitude_near(&s, 600.0, 0) - 0.5).abs() < 1e-9);
    assert!(s.amplitude[0] < 1e-9, "mean removed");
    let lines = gearbox_lines(
        &[("f_m1", 300.0), ("f_m2", 96.67)],
        &[("input", 25.63)],
        3,
        2000.0,
    );
    let p = peaks(&s, &lines, 2, 2.0);
    assert_eq!(p[0].line.as_deref(), Some("f_m1"));
    assert_eq!(p[1].line.as_deref(), Some("2 f_m1"));
    assert!(lines
        .iter()
        .any(|l| l.name == "f_m1 + f_b(input)" && (l.frequency_hz - 325.63).abs() < 1e-9));
}
