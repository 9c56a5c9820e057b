//! What a sweep reports: the text table, the plots against speed and the interference
//! (Campbell) diagram.

use super::*;

/// The meshes' names for titles: "stage1, stage2 and stage3".
fn names(r: &SweepResult) -> String {
    match r.meshes.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// The peaks of every curve as a table.
pub fn table(r: &SweepResult) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# sweep {}..{} rpm, {} speeds, {} Newmark steps; {}",
        r.rpm.first().unwrap_or(&0.0),
        r.rpm.last().unwrap_or(&0.0),
        r.rpm.len(),
        r.steps,
        r.configuration
    );
    let _ = writeln!(
        s,
        "# natural frequencies (Hz) used: {}\n",
        r.modes
            .iter()
            .map(|m| format!("{}:{:.0}{}", m.order, m.frequency_hz, m.kind))
            .collect::<Vec<_>>()
            .join(" ")
    );
    let _ = writeln!(
        s,
        "# mesh orders (mesh cycles per input revolution; Campbell lines k f_m = k x order x rpm / 60 Hz, k = 1..={K_MAX}): {}\n",
        r.mesh_orders
            .iter()
            .map(|o| format!("{} {} = {:.4}", o.mesh, o.line, o.cycles_per_input_rev))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for c in &r.curves {
        let _ = writeln!(s, "{} ({}): {} peak(s)", c.name, c.unit, c.peaks.len());
        let _ = writeln!(
            s,
            "  {:>10} {:>12} {:>12}  {}",
            "rpm", "value", "prominence", "attribution (best; others)"
        );
        for p in &c.peaks {
            let others: Vec<String> = p
                .coincidences
                .iter()
                .skip(1)
                .take(3)
                .map(|c| format!("{}{}~f_{}", c.k, c.line, c.mode))
                .collect();
            let _ = writeln!(
                s,
                "  {:>10.0} {:>12.4e} {:>12.4e}  {}{}",
                p.peak.rpm,
                p.peak.value,
                p.peak.prominence,
                p.label(),
                if others.is_empty() {
                    String::new()
                } else {
                    format!("; {}", others.join(", "))
                }
            );
        }
    }
    // where contact is lost and the impact regime, per stage and branch
    let branches: Vec<(&str, &Vec<SweepPoint>)> = match r.direction {
        Direction::Independent => vec![("independent speeds", &r.points)],
        Direction::Up => vec![("up", &r.points)],
        Direction::Down => vec![("down", &r.points)],
        Direction::Both => vec![("up", &r.points), ("down", &r.down_points)],
    };
    let _ = writeln!(
        s,
        "\ncontact (fraction of time without drive-flank contact):"
    );
    let labels: Vec<String> = r
        .meshes
        .iter()
        .map(|m| crate::report::mesh_label(m))
        .collect();
    for (name, pts) in &branches {
        for (stage, label) in labels.iter().enumerate() {
            let lost: Vec<&SweepPoint> = pts
                .iter()
                .filter(|p| p.contact[stage].separation_fraction > 0.0)
                .collect();
            let unstable: Vec<String> = pts
                .iter()
                .filter(|p| p.unstable)
                .map(|p| format!("{:.0}", p.rpm))
                .collect();
            let back: Vec<&SweepPoint> = pts
                .iter()
                .filter(|p| p.contact[stage].back_impacts_per_s > 0.0)
                .collect();
            let span = |v: &[&SweepPoint]| match (v.first(), v.last()) {
                (Some(a), Some(b)) => {
                    format!("{} speed(s) in {:.0}..{:.0} rpm", v.len(), a.rpm, b.rpm)
                }
                _ => "none".into(),
            };
            let _ = writeln!(
                s,
                "  {name}, {label}: contact lost at {}; back-flank impacts at {}{}",
                span(&lost),
                span(&back),
                if unstable.is_empty() {
                    String::new()
                } else {
                    format!(
                        "; unstable (linear model, parametric instability) at {} rpm",
                        unstable.join(", ")
                    )
                }
            );
        }
    }
    for j in &r.jumps {
        let _ = writeln!(
            s,
            "  jump in the {} sweep, {}: {:.0} -> {:.0} rpm, dynamic RMS mesh force {:.1} -> {:.1} N",
            j.branch,
            labels.get(j.stage - 1).map_or("", |l| l.as_str()),
            j.from_rpm,
            j.to_rpm,
            j.from_n,
            j.to_n
        );
    }
    let acc = r
        .curve("bearing acceleration RMS")
        .map(|c| c.values.clone())
        .unwrap_or_default();
    for (name, pts) in &branches {
        let n = labels.len();
        let mut head = format!("\n{name}:\n{:>8}", "rpm");
        for k in 1..=n {
            let _ = write!(head, " {:>12}", format!("F{k} max (N)"));
        }
        for k in 1..=n {
            let _ = write!(head, " {:>12}", format!("F{k} rms' (N)"));
        }
        let _ = write!(head, " {:>12} {:>10}", "acc (m/s2)", "dt (us)");
        for k in 1..=n {
            let _ = write!(head, " {:>9}", format!("sep{k} (%)"));
        }
        let _ = writeln!(s, "{head}  regime ({})", labels.join(" / "));
        for (i, p) in pts.iter().enumerate() {
            if p.unstable {
                let _ = writeln!(
                    s,
                    "{:>8.0}  unstable: the linear mesh's response grows without bound (parametric instability)",
                    p.rpm
                );
                continue;
            }
            let a = if *name == "down" {
                (p.bearing_accel_rms_m_s2.iter().map(|a| a * a).sum::<f64>()
                    / p.bearing_accel_rms_m_s2.len().max(1) as f64)
                    .sqrt()
            } else {
                acc.get(i).copied().unwrap_or(0.0)
            };
            let mut row = format!("{:>8.0}", p.rpm);
            for f in &p.mesh_max_n {
                let _ = write!(row, " {f:>12.2}");
            }
            for f in &p.mesh_dynamic_rms_n {
                let _ = write!(row, " {f:>12.2}");
            }
            let _ = write!(row, " {a:>12.4} {:>10.2}", p.window.dt_s * 1e6);
            for c in &p.contact {
                let _ = write!(row, " {:>9.2}", 100.0 * c.separation_fraction);
            }
            let regimes: Vec<&str> = p.contact.iter().map(|c| c.regime).collect();
            let _ = writeln!(s, "{row}  {}", regimes.join(" / "));
        }
    }
    s
}

/// Writes `<prefix>sweep_mesh_force.svg`, `<prefix>sweep_bearing_acceleration.svg` and
/// `<prefix>campbell.svg` into `dir`.
pub fn plots(r: &SweepResult, dir: &Path, prefix: &str) -> Result<()> {
    let pts = |c: &SweepCurve| {
        r.rpm
            .iter()
            .copied()
            .zip(c.values.iter().copied())
            .filter(|(_, y)| y.is_finite())
            .collect::<Vec<_>>()
    };
    let res = r.resonance_speeds();
    let speed_markers: Vec<Marker> = res
        .iter()
        .map(|p| Marker {
            label: format!("{:.0} rpm", p.peak.rpm),
            x: p.peak.rpm,
        })
        .collect();
    let mut c = Chart::new(
        &format!("dynamic mesh force of {} against input speed", names(r)),
        "input speed (rpm)",
        "mesh force (N)",
    );
    let both = r.direction == Direction::Both;
    for cv in r.curves.iter().filter(|c| c.unit == "N") {
        let label = if both && !cv.name.ends_with("(down)") && cv.name.ends_with(" max") {
            format!("{} (up)", cv.name)
        } else {
            cv.name.clone()
        };
        c = c.with(&label, pts(cv));
    }
    c.markers = speed_markers;
    c.legend = crate::plot::Legend::MiddleRight;
    c.write(&dir.join(format!("{prefix}sweep_mesh_force.svg")))?;
    if let Some(cv) = r.curve("bearing acceleration RMS") {
        let mut c = Chart::new(
            &format!(
                "bearing acceleration (RMS over the {} bearings) against input speed",
                r.points
                    .first()
                    .map_or(0, |p| p.bearing_accel_rms_m_s2.len())
            ),
            "input speed (rpm)",
            "acceleration RMS (m/s^2)",
        )
        .with("acceleration", pts(cv));
        c.markers = cv
            .peaks
            .iter()
            .map(|p| Marker {
                label: format!("{:.0} rpm", p.peak.rpm),
                x: p.peak.rpm,
            })
            .collect();
        c.write(&dir.join(format!("{prefix}sweep_bearing_acceleration.svg")))?;
    }
    campbell(r).write(&dir.join(format!("{prefix}campbell.svg")))
}

/// The interference (Campbell) diagram: k f_m lines against speed, natural frequencies as
/// horizontal lines, the resonance speeds found as vertical markers.
pub fn campbell(r: &SweepResult) -> Chart {
    let f_top = r.modes.iter().map(|m| m.frequency_hz).fold(0.0, f64::max) * 1.05;
    let (a, b) = (
        *r.rpm.first().unwrap_or(&0.0),
        *r.rpm.last().unwrap_or(&1.0),
    );
    let mut c = Chart::new(
        &format!(
            "interference diagram: harmonics of the mesh frequencies of {} and natural frequencies",
            names(r)
        ),
        "input speed (rpm)",
        "frequency (Hz)",
    );
    for s in 0..r.cycles_per_rev.len() {
        let line =
            crate::studies::spectra::mesh_line(r.meshes.get(s).map_or("", |m| m.as_str()), s);
        for k in 1..=K_MAX {
            let f = |n: f64| k as f64 * r.cycles_per_rev[s] * n / 60.0;
            // clip the line at the top frequency
            let b_clip = if f(b) > f_top {
                60.0 * f_top / (k as f64 * r.cycles_per_rev[s])
            } else {
                b
            };
            if b_clip > a {
                c = c.with(
                    &if k == 1 {
                        line.clone()
                    } else {
                        format!("{k} {line}")
                    },
                    vec![(a, f(a)), (b_clip, f(b_clip))],
                );
            }
        }
    }
    for (shaft, per_rev) in &r.ball_pass_per_rev {
        let f = |n: f64| per_rev * n / 60.0;
        if *per_rev > 0.0 && f(a) < f_top {
            let b_clip = if f(b) > f_top {
                60.0 * f_top / per_rev
            } else {
                b
            };
            c = c.with(
                &format!("f_b({shaft})"),
                vec![(a, f(a)), (b_clip, f(b_clip))],
            );
        }
    }
    // room above the top mode for the resonance-speed labels
    c.y_range = Some((0.0, 1.1 * f_top));
    c.x_range = Some((a, b));
    c.h_markers = r
        .modes
        .iter()
        .map(|m| Marker {
            label: format!("mode {} {:.0} Hz {}", m.order, m.frequency_hz, m.kind),
            x: m.frequency_hz,
        })
        .collect();
    c.markers = r
        .resonance_speeds()
        .iter()
        .map(|p| Marker {
            label: format!("{:.0} rpm", p.peak.rpm),
            x: p.peak.rpm,
        })
        .collect();
    c.size = (1000, 700);
    c.legend = crate::plot::Legend::AtLineEnds;
    c.h_labels_left = true;
    c
}
