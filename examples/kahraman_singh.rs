//! Frequency response of the dimensionless gear pair with backlash of Kahraman & Singh (1990),
//! `x'' + 2 zeta x' + f(x) = F_m + F_a cos(Omega t)` with half backlash 1, zeta = 0.05 and
//! F_m = 0.1: up and down sweeps of the exact piecewise solution with continuation, and the
//! first-harmonic balance. Prints the jump frequencies and a table, writes an SVG plot.
//!
//! `cargo run --example kahraman_singh -- [output directory] [F_a ...]` (default: the
//! current directory, F_a = 0.02).

use gearbox::plot::Chart;
use gearbox::studies::gear_pair::*;
use std::path::PathBuf;

const ZETA: f64 = 0.05;
const F_MEAN: f64 = 0.1;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| ".".into()));
    let mut alts: Vec<f64> = args.map(|a| a.parse()).collect::<Result<_, _>>()?;
    if alts.is_empty() {
        alts.push(0.02);
    }
    let up: Vec<f64> = (0..=300).map(|i| 0.6 + 0.002 * i as f64).collect();
    let down: Vec<f64> = up.iter().rev().copied().collect();
    let o = SweepOptions {
        settle_periods: 300,
        measure_periods: 20,
        samples_per_period: 128,
    };
    for fa in alts {
        let p = GearPair::kahraman_singh(ZETA, 1.0, F_MEAN, fa, up[0]);
        let su = sweep(&p, &up, o)?;
        let sd = sweep(&p, &down, o)?;
        let amps: Vec<f64> = (1..=20000).map(|i| 2e-4 * i as f64).collect();
        let hb = harmonic_balance(ZETA, 1.0, F_MEAN, fa, &amps);
        println!("F_a = {fa} (zeta = {ZETA}, F_m = {F_MEAN}, half backlash 1)");
        for (pt, max) in turning_points(&hb) {
            println!(
                "  harmonic balance turning point: Omega = {:.4} ({}), amplitude {:.4}",
                pt.omega,
                if max { "jump up" } else { "jump down" },
                pt.amplitude
            );
        }
        let jump = |s: &[ResponseStats], up: bool| {
            s.windows(2)
                .find(|w| {
                    let r = w[1].peak_to_peak_m / w[0].peak_to_peak_m;
                    if up {
                        r > 1.5
                    } else {
                        r < 1.0 / 1.5
                    }
                })
                .map(|w| (w[0].omega_rad_s, w[1].omega_rad_s))
        };
        println!("  exact sweep up: jump up between {:?}", jump(&su, true));
        println!(
            "  exact sweep down: jump down between {:?}",
            jump(&sd, false)
        );
        println!("  Omega   p-p up   regime up      p-p down  regime down");
        for (a, b) in su.iter().zip(sd.iter().rev()).step_by(10) {
            println!(
                "  {:.3}  {:8.4}  {:13}  {:8.4}  {:?}",
                a.omega_rad_s,
                a.peak_to_peak_m,
                format!("{:?}", a.regime),
                b.peak_to_peak_m,
                b.regime
            );
        }
        // harmonic balance: peak-to-peak of the first harmonic, 2 A
        let chart = Chart::new(
            &format!("Gear pair with backlash, F_m = {F_MEAN}, F_a = {fa}, zeta = {ZETA}"),
            "Omega (per unit natural frequency)",
            "peak-to-peak of x (per unit half backlash)",
        )
        .with(
            "sweep up (exact)",
            su.iter()
                .map(|s| (s.omega_rad_s, s.peak_to_peak_m))
                .collect(),
        )
        .with(
            "sweep down (exact)",
            sd.iter()
                .map(|s| (s.omega_rad_s, s.peak_to_peak_m))
                .collect(),
        )
        .with(
            "harmonic balance, 2 A",
            hb.iter()
                .filter(|p| p.omega >= up[0] && p.omega <= up[up.len() - 1])
                .map(|p| (p.omega, 2.0 * p.amplitude))
                .collect(),
        );
        let path = dir.join(format!("kahraman_singh_fa{fa}.svg"));
        chart.write(&path)?;
        println!("  plot: {}", path.display());
    }
    Ok(())
}
