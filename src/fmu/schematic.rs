//! The schematic of the FMU's documentation: the drawing of its own system (the side and the
//! end view of [`crate::schematic`], every item by its name from the system file), with the
//! FMU's inputs named at the driven and the loaded end.

use super::system::FmuSystem;
use crate::plot::canvas::esc;
use crate::schematic::Schematic;

/// The variables of `sys` among `names` that its table has, joined by `sep`.
fn present(sys: &FmuSystem, names: &[&str], sep: &str) -> String {
    names
        .iter()
        .filter(|n| sys.table.by_name(n).is_some())
        .copied()
        .collect::<Vec<_>>()
        .join(sep)
}

/// The drawing of `sys` as an inline `<svg>` element (well-formed XML); a paragraph with the
/// reason when the system cannot be drawn (its configuration is validated before an FMU is
/// made, so this does not happen for a packed one).
pub fn svg(sys: &FmuSystem) -> String {
    match Schematic::of_config(&sys.config) {
        Ok(s) => {
            let driven = present(sys, &["input.speed", "input.torque"], " or ");
            let measured = present(sys, &["drive.inputTorque"], ", ");
            let driven = match (driven.is_empty(), measured.is_empty()) {
                (false, false) => format!("{driven}; {measured}"),
                (false, true) => driven,
                _ => "driven end".into(),
            };
            let loaded = present(sys, &["output.loadTorque"], ", ");
            let loaded = if loaded.is_empty() {
                "loaded end".into()
            } else {
                loaded
            };
            s.with_end_notes(&driven, &loaded).svg()
        }
        Err(e) => format!(
            "<p>The system cannot be drawn: {}</p>\n",
            esc(&e.to_string())
        ),
    }
}
