//! The gear mounting position study of a named gear of a system file: the gear moved along
//! its shaft to fractions lambda of the shaft's length, the shaft re-meshed by the file's own
//! rule (with `max_element_length_m` a node at the new position; with `elements` the nearest
//! node), and per position the first twenty natural frequencies and kinds and the shaft's
//! maximum static deflection. A position where the gear's face would leave the shaft, overlap
//! another gear's face on it or sit on a bearing (closer than half its face width) is left out
//! with the reason.

use crate::config::Config;
use crate::error::{Error, Result};
use crate::gearbox::Gearbox;
use serde::Serialize;
use std::fmt::Write;

/// The default positions: lambda = 12.5 %, 25 %, ..., 87.5 % of the shaft's length.
pub fn default_fractions() -> Vec<f64> {
    (1..=7).map(|i| 0.125 * i as f64).collect()
}

/// One position of the gear.
#[derive(Debug, Clone, Serialize)]
pub struct GearPosition {
    /// Position over the shaft's length (-).
    pub lambda: f64,
    /// Position from the shaft's first end (m).
    pub position_m: f64,
    /// The gear's node on its shaft (1-based, local).
    pub node: usize,
    /// First twenty natural frequencies (Hz).
    pub frequencies_hz: Vec<f64>,
    /// Their kinds (RV / LV / TV).
    pub kinds: Vec<String>,
    /// The shaft's maximum static deflection (m).
    pub shaft_max_deflection_m: f64,
}

/// A position left out.
#[derive(Debug, Clone, Serialize)]
pub struct Skipped {
    /// Position over the shaft's length (-).
    pub lambda: f64,
    /// Why.
    pub reason: String,
}

/// The study of one gear.
#[derive(Debug, Clone, Serialize)]
pub struct GearMountingStudy {
    /// Configuration summary.
    pub configuration: String,
    /// The gear moved.
    pub gear: String,
    /// Its shaft.
    pub shaft: String,
    /// The shaft's length (m).
    pub shaft_length_m: f64,
    /// The positions run.
    pub positions: Vec<GearPosition>,
    /// The positions left out.
    pub skipped: Vec<Skipped>,
    /// Largest relative change of an order's frequency over the positions (-) and the order
    /// (1-based): max_i (max f_i - min f_i) / min f_i.
    pub max_frequency_change: (f64, usize),
}

/// Runs the study of gear `gear` of the system file `base` at the fractions `lambdas` of its
/// shaft's length.
pub fn study(base: &Config, gear: &str, lambdas: &[f64]) -> Result<GearMountingStudy> {
    // the file as written builds
    Gearbox::new(base)?;
    if !base.has_items() {
        return Err(Error::invalid(
            "--gear",
            gear,
            "moves a gear of a system file of items; the paper layout's file moves its gears by node (types 1 and 2, without --gear), and systems/paper_items.toml is the paper's gearbox as items",
        ));
    }
    let Some(gi) = base.gears.iter().position(|g| g.name == gear) else {
        return Err(Error::invalid(
            "--gear",
            gear,
            format!(
                "must name a gear of the train: {}",
                base.gears
                    .iter()
                    .map(|g| g.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ));
    };
    if let Some(l) = lambdas
        .iter()
        .find(|l| !(l.is_finite() && **l >= 0.0 && **l <= 1.0))
    {
        return Err(Error::invalid(
            "--positions",
            l,
            "fractions of the shaft's length (-): must be in [0, 1]",
        ));
    }
    let g = &base.gears[gi];
    let si = base
        .shafts
        .iter()
        .position(|s| s.name == g.shaft)
        .expect("a built train's gear is on one of its shafts");
    let shaft = &base.shafts[si];
    let length: f64 = shaft.sections.iter().map(|s| s.length_m).sum();
    let half = 0.5 * g.face_width_m;
    let mut positions = Vec::new();
    let mut skipped = Vec::new();
    for &lambda in lambdas {
        let mut x = lambda * length;
        if shaft.elements > 0 {
            let e = length / shaft.elements as f64;
            x = (x / e).round() * e;
        }
        let other = base.gears.iter().enumerate().find(|(k, o)| {
            *k != gi && o.shaft == g.shaft && (o.position_m - x).abs() < half + 0.5 * o.face_width_m
        });
        let bearing = base
            .bearings
            .iter()
            .find(|b| b.shaft == g.shaft && (b.position_m - x).abs() < half);
        let reason = if x < half - 1e-12 || x > length - half + 1e-12 {
            Some(format!("its face ({} m) leaves the shaft", g.face_width_m))
        } else if let Some((_, o)) = other {
            Some(format!("its face overlaps gear {:?}", o.name))
        } else {
            bearing.map(|b| format!("it sits on bearing {:?}", b.name))
        };
        if let Some(reason) = reason {
            skipped.push(Skipped { lambda, reason });
            continue;
        }
        let mut c = base.clone();
        c.gears[gi].position_m = x;
        let gb = Gearbox::new(&c)?;
        let m = gb.modes()?;
        let st = gb.statics()?;
        let at = gb.system.gears[gi].at;
        positions.push(GearPosition {
            lambda,
            position_m: x,
            node: at.node + 1,
            frequencies_hz: m.modes.iter().take(20).map(|x| x.frequency_hz).collect(),
            kinds: m
                .modes
                .iter()
                .take(20)
                .map(|x| x.kind.paper_code().to_string())
                .collect(),
            shaft_max_deflection_m: st.shafts[at.shaft].max_deflection_m,
        });
    }
    if positions.is_empty() {
        return Err(Error::invalid(
            "--positions",
            format!("{lambdas:?}"),
            format!(
                "no position is free for gear {gear:?}: {}",
                skipped
                    .iter()
                    .map(|s| format!("{}: {}", s.lambda, s.reason))
                    .collect::<Vec<_>>()
                    .join("; ")
            ),
        ));
    }
    let freqs: Vec<Vec<f64>> = positions.iter().map(|p| p.frequencies_hz.clone()).collect();
    Ok(GearMountingStudy {
        configuration: super::super::config_summary(base),
        gear: gear.to_string(),
        shaft: shaft.name.clone(),
        shaft_length_m: length,
        max_frequency_change: super::max_change_of(&freqs),
        positions,
        skipped,
    })
}

/// The study as a table: per position the frequencies and kinds by order, the deflection.
pub fn table(s: &GearMountingStudy) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "# gear mounting position study: gear {} moved along shaft {} ({} m); {}\n",
        s.gear, s.shaft, s.shaft_length_m, s.configuration
    );
    let _ = write!(o, "{:<6}", "order");
    for p in &s.positions {
        let _ = write!(o, " {:>14}", format!("{:.1}% (Hz)", 100.0 * p.lambda));
    }
    let _ = writeln!(o);
    let n = s
        .positions
        .iter()
        .map(|p| p.frequencies_hz.len())
        .min()
        .unwrap_or(0);
    for i in 0..n {
        let _ = write!(o, "{:<6}", i + 1);
        for p in &s.positions {
            let _ = write!(o, " {:>10.1} {:<3}", p.frequencies_hz[i], p.kinds[i]);
        }
        let _ = writeln!(o);
    }
    let _ = writeln!(
        o,
        "\n{:>8} {:>14} {:>6} {:>20}",
        "lambda", "position (m)", "node", "shaft max defl (um)"
    );
    for p in &s.positions {
        let _ = writeln!(
            o,
            "{:>7.1}% {:>14.4} {:>6} {:>20.4}",
            100.0 * p.lambda,
            p.position_m,
            p.node,
            p.shaft_max_deflection_m * 1e6
        );
    }
    for k in &s.skipped {
        let _ = writeln!(o, "{:>7.1}% left out: {}", 100.0 * k.lambda, k.reason);
    }
    let _ = writeln!(
        o,
        "\nmaximum frequency change over the positions: {:.2}% (order {})",
        100.0 * s.max_frequency_change.0,
        s.max_frequency_change.1
    );
    o
}

/// Writes `mounting_<gear>_frequencies.svg` (first ten frequencies against lambda) into `dir`.
pub fn plots(s: &GearMountingStudy, dir: &std::path::Path) -> Result<()> {
    let mut c = crate::plot::Chart::new(
        &format!(
            "natural frequencies against the position of gear {} on shaft {}",
            s.gear, s.shaft
        ),
        "position over shaft length lambda (%)",
        "frequency (Hz)",
    );
    for i in 0..10 {
        c = c.with(
            &format!("mode {}", i + 1),
            s.positions
                .iter()
                .filter_map(|p| p.frequencies_hz.get(i).map(|f| (100.0 * p.lambda, *f)))
                .collect(),
        );
    }
    c.write(&dir.join(format!("mounting_{}_frequencies.svg", s.gear)))
}
