//! The FMI 3.0 `<ModelVariables>` and `<ModelStructure>` of a variable table (FMI 3.0.2
//! sections 2.4.7, 2.4.8): one element per variable named by its type (`Float64` for the
//! table's Real, `Int32` for Integer, `Boolean`, `String` with a `<Start>` child), and the
//! structure by value reference (which FMI 3 requires to be unique over all variables; the
//! tables of this workspace number every variable by its position).

use std::io;

use quick_xml::Writer;

use super::variables::{Start, VarType, VariableSpec};
use super::xml::{attributes, variables_and_structure, STRUCTURE};

type W = Writer<Vec<u8>>;

/// Value reference of the FMI 3 independent variable `time` (FMI 3 hosts such as FMPy require
/// one; FMI 2 has none): outside every table (tables number from 0), i32::MAX so that hosts
/// holding value references as signed integers read it too. The instance answers it with its
/// communication time, s.
pub const TIME_VR: u32 = 0x7fff_ffff;

/// The FMI 3.0 element of a table type.
pub fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn variable(w: &mut W, v: &VariableSpec) -> io::Result<()> {
    let [common, typed] = attributes(v, false);
    let e = w
        .create_element(type_name(v.var_type))
        .with_attributes(common.iter().chain(&typed).map(|(k, x)| (*k, x.as_str())));
    match v.start {
        Some(Start::String(s)) => {
            e.write_inner_content(|w| {
                w.create_element("Start")
                    .with_attribute(("value", s))
                    .write_empty()?;
                Ok(())
            })?;
        }
        _ => {
            e.write_empty()?;
        }
    }
    Ok(())
}

/// `<ModelVariables>` in table order, then `<ModelStructure>` with one `<Output>` per output
/// and one `<InitialUnknown>` per initial unknown (no dependency lists: "depends on all").
pub fn model_variables_and_structure(vars: &[VariableSpec]) -> String {
    variables_and_structure(
        |w| {
            w.create_element("Float64")
                .with_attribute(("name", "time"))
                .with_attribute(("valueReference", TIME_VR.to_string().as_str()))
                .with_attribute(("description", "Simulation time (s)"))
                .with_attribute(("causality", "independent"))
                .with_attribute(("variability", "continuous"))
                .write_empty()?;
            for v in vars {
                variable(w, v)?;
            }
            Ok(())
        },
        |w| {
            for (tag, keep) in ["Output", "InitialUnknown"].into_iter().zip(STRUCTURE) {
                for v in vars.iter().filter(|v| keep(v)) {
                    w.create_element(tag)
                        .with_attribute(("valueReference", v.vr.to_string().as_str()))
                        .write_empty()?;
                }
            }
            Ok(())
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::test_vars::TEST_VARS as VARS;

    #[test]
    fn one_element_per_type_and_structure_by_value_reference() {
        let xml = model_variables_and_structure(&VARS);
        assert!(xml.contains(
            r#"<Float64 name="input.speed" valueReference="0" description="Input speed &lt;rad/s&gt;" causality="input" variability="continuous" unit="rad/s" displayUnit="rpm" start="0.1"/>"#
        ), "{xml}");
        assert!(xml.contains(r#"<Start value="speed"/>"#), "{xml}");
        assert!(xml.contains(r#"<Float64 name="time" valueReference="2147483647" description="Simulation time (s)" causality="independent" variability="continuous"/>"#), "{xml}");
        assert!(
            xml.contains(r#"<Int32 name="out.count" valueReference="3" causality="output" variability="discrete" initial="exact" max="10" start="3"/>"#),
            "{xml}"
        );
        assert!(xml.contains(r#"<Output valueReference="2"/>"#), "{xml}");
        assert!(xml.contains(r#"<Output valueReference="3"/>"#), "{xml}");
        assert_eq!(xml.matches("<InitialUnknown ").count(), 1, "{xml}");
        assert!(xml.contains(r#"<InitialUnknown valueReference="2"/>"#));
    }
}
