//! Gear mounting position study (seed Section 8.2, Table 9).
//!
//! - Type 1: the first-stage gear fixed (local node 3 of the intermediate shaft), the
//!   second-stage pinion moved: lambda = S_n / l_s = 37.5 ... 87.5%, local nodes 4 ... 8 of 9.
//! - Type 2: both intermediate-shaft gears moved together keeping their distance: first-stage
//!   gear at 12.5 ... 62.5% (local nodes 2 ... 6), the pinion `distance` elements further. With
//!   the paper's range the distance can be at most 2 elements (25%) to stay between the
//!   bearings (the nominal placement has 4); the paper does not give it.
//!
//! Per position: the first twenty frequencies and kinds, the intermediate shaft's maximum
//! static deflection; per type: the maximum frequency change over the positions,
//! max_i (max_pos f_i - min_pos f_i) / min_pos f_i over the orders i <= 20.

use crate::config::Config;
use crate::error::Result;
use crate::gearbox::Gearbox;
use crate::plot::Chart;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;

pub mod named;

/// One position.
#[derive(Debug, Clone, Serialize)]
pub struct Position {
    /// Position ratio lambda of the moved gear (-): type 1 the second-stage pinion, type 2
    /// the first-stage gear.
    pub lambda: f64,
    /// Local nodes (1-based) of the first-stage gear and second-stage pinion.
    pub nodes: [usize; 2],
    /// First twenty frequencies (Hz).
    pub frequencies_hz: Vec<f64>,
    /// Kinds RV/LV/TV.
    pub kinds: Vec<String>,
    /// Intermediate shaft maximum static deflection (m).
    pub intermediate_max_deflection_m: f64,
}

/// One type.
#[derive(Debug, Clone, Serialize)]
pub struct MountingType {
    /// 1 or 2.
    pub kind: usize,
    /// The positions.
    pub positions: Vec<Position>,
    /// Maximum relative frequency change (-) and the order (1-based) where it occurs.
    pub max_frequency_change: (f64, usize),
}

/// The study.
#[derive(Debug, Clone, Serialize)]
pub struct MountingStudy {
    /// Configuration summary.
    pub configuration: String,
    /// Type 2 distance (elements).
    pub type2_distance_elements: usize,
    /// [type 1, type 2].
    pub types: Vec<MountingType>,
}

fn position(base: &Config, gear1: usize, pinion2: usize, lambda: f64) -> Result<Position> {
    let mut c = base.clone();
    c.gear.gear1.node = gear1;
    c.gear.pinion2.node = pinion2;
    let gb = Gearbox::new(&c)?;
    super::paper_layout_file_only(
        &gb,
        "gear mounting position",
        "; on a system file: gearbox mounting --gear NAME",
    )?;
    let m = gb.modes()?;
    let st = gb.statics()?;
    Ok(Position {
        lambda,
        nodes: [gear1, pinion2],
        frequencies_hz: m.modes.iter().take(20).map(|x| x.frequency_hz).collect(),
        kinds: m
            .modes
            .iter()
            .take(20)
            .map(|x| x.kind.paper_code().to_string())
            .collect(),
        intermediate_max_deflection_m: st.shafts[1].max_deflection_m,
    })
}

/// The largest relative change of any order over the positions, and the order.
pub fn max_change(p: &[Position]) -> (f64, usize) {
    let f: Vec<Vec<f64>> = p.iter().map(|x| x.frequencies_hz.clone()).collect();
    max_change_of(&f)
}

/// [`max_change`] of the frequencies (Hz) per position.
pub fn max_change_of(p: &[Vec<f64>]) -> (f64, usize) {
    let n = p.iter().map(|x| x.len()).min().unwrap_or(0);
    (0..n)
        .map(|i| {
            let v: Vec<f64> = p.iter().map(|x| x[i]).collect();
            let (a, b) = (
                v.iter().cloned().fold(f64::MAX, f64::min),
                v.iter().cloned().fold(f64::MIN, f64::max),
            );
            ((b - a) / a, i + 1)
        })
        .fold((0.0, 0), |acc, x| if x.0 > acc.0 { x } else { acc })
}

/// Runs both types; `distance` is the type-2 gear distance in elements.
pub fn study(base: &Config, distance: usize) -> Result<MountingStudy> {
    let ne = base.shaft.intermediate.elements as f64;
    // type 2 puts the first-stage gear on local nodes 2 ..= 6 and the pinion `distance` further
    let last = base.shaft.intermediate.elements + 1;
    if distance == 0 || 6 + distance > last {
        return Err(crate::error::Error::invalid(
            "--distance",
            distance,
            format!(
                "must be in 1..={} elements (two gears on one node at 0; beyond, the pinion leaves the intermediate shaft's {last} nodes)",
                last.saturating_sub(6).max(1)
            ),
        ));
    }
    let g1 = base.gear.gear1.node;
    let t1: Vec<Position> = (4..=8)
        .map(|n| position(base, g1, n, (n - 1) as f64 / ne))
        .collect::<Result<_>>()?;
    let t2: Vec<Position> = (2..=6)
        .map(|n| position(base, n, n + distance, (n - 1) as f64 / ne))
        .collect::<Result<_>>()?;
    Ok(MountingStudy {
        configuration: super::config_summary(base),
        type2_distance_elements: distance,
        types: vec![
            MountingType {
                kind: 1,
                max_frequency_change: max_change(&t1),
                positions: t1,
            },
            MountingType {
                kind: 2,
                max_frequency_change: max_change(&t2),
                positions: t2,
            },
        ],
    })
}

/// "Bending" (LV, TV) or "Torsional" (RV), the words of Table 9.
pub fn table9_word(kind: &str) -> &'static str {
    if kind == "RV" {
        "Torsional"
    } else {
        "Bending"
    }
}

/// Tables, Table 9 side by side.
pub fn table(s: &MountingStudy) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "# gear mounting position study (type 2 distance {} elements); {}\n",
        s.type2_distance_elements, s.configuration
    );
    for t in &s.types {
        let _ = writeln!(
            o,
            "type {}: {}",
            t.kind,
            if t.kind == 1 {
                "second-stage pinion moved (lambda of the pinion)"
            } else {
                "both intermediate gears moved (lambda of the first-stage gear)"
            }
        );
        let _ = write!(o, "{:<6}", "order");
        for p in &t.positions {
            let _ = write!(
                o,
                " {:>16}",
                format!("{:.1}% n{},{}", 100.0 * p.lambda, p.nodes[0], p.nodes[1])
            );
        }
        let _ = writeln!(o);
        for i in 0..10 {
            let _ = write!(o, "{:<6}", i + 1);
            for p in &t.positions {
                let _ = write!(o, " {:>12.1} {:<3}", p.frequencies_hz[i], p.kinds[i]);
            }
            let _ = writeln!(o);
        }
        let _ = write!(o, "{:<6}", "defl");
        for p in &t.positions {
            let _ = write!(o, " {:>13.4}um", p.intermediate_max_deflection_m * 1e6);
        }
        let _ = writeln!(
            o,
            "\nmaximum frequency change {:.1}% (order {}){}\n",
            100.0 * t.max_frequency_change.0,
            t.max_frequency_change.1,
            if t.kind == 2 {
                format!(" -- paper {}%", crate::paper::MOUNTING_TYPE2_MAX_CHANGE_PCT)
            } else {
                String::new()
            }
        );
    }
    if let Some(t) = s.types.first() {
        let _ = writeln!(o, "Table 9 (type 1) orders 4-6, model / paper:");
        for (r, ord) in (4..=6).enumerate() {
            let _ = write!(o, "{:<6}", ord);
            for (j, p) in t.positions.iter().enumerate() {
                let _ = write!(
                    o,
                    " {:>22}",
                    format!(
                        "{}/{}",
                        table9_word(&p.kinds[ord - 1]),
                        crate::paper::TABLE9_KINDS[r][j]
                    )
                );
            }
            let _ = writeln!(o);
        }
    }
    o
}

/// Writes `mounting_type{1,2}_frequencies.svg`.
pub fn plots(s: &MountingStudy, dir: &Path) -> Result<()> {
    for t in &s.types {
        let mut c = Chart::new(
            &format!(
                "natural frequencies against mounting position, type {}",
                t.kind
            ),
            "position ratio lambda (%)",
            "frequency (Hz)",
        );
        for i in 0..10 {
            c = c.with(
                &format!("mode {}", i + 1),
                t.positions
                    .iter()
                    .map(|p| (100.0 * p.lambda, p.frequencies_hz[i]))
                    .collect(),
            );
        }
        // headroom above the highest curve for the legend
        let top = c
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .filter(|y| y.is_finite())
            .fold(0.0, f64::max);
        c.y_range = Some((0.0, 1.8 * top));
        c.write(&dir.join(format!("mounting_type{}_frequencies.svg", t.kind)))?;
    }
    Ok(())
}
