//! The parts of `modelDescription.xml` that follow from the variable table and the logger:
//! `<LogCategories>`, `<ModelVariables>` and `<ModelStructure>` (FMI 2.0.5 sections 2.2.4,
//! 2.2.7, 2.2.8). The surrounding `<fmiModelDescription>`, `<CoSimulation>`,
//! `<UnitDefinitions>`, `<TypeDefinitions>` and `<DefaultExperiment>` belong to the packaging.

use std::io;

use quick_xml::Writer;

use super::logger::LogCategory;
use super::variables::{Causality, Initial, Start, VarType, VariableSpec};

type W = Writer<Vec<u8>>;

/// `xs:double` text that reads back to the same f64 (Rust's shortest round-trip form).
fn real_text(x: f64) -> String {
    format!("{x:?}")
}

/// The text that `body` writes, indented by two spaces (every part of the description).
pub fn written(body: impl FnOnce(&mut W) -> io::Result<()>) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    body(&mut w).expect("writing to a Vec cannot fail");
    String::from_utf8(w.into_inner()).expect("UTF-8 in, UTF-8 out")
}

/// `<LogCategories>` with one `<Category>` per entry.
pub fn log_categories(categories: &[LogCategory]) -> String {
    written(|w| {
        w.create_element("LogCategories").write_inner_content(|w| {
            for c in categories {
                w.create_element("Category")
                    .with_attribute(("name", c.name))
                    .with_attribute(("description", c.description))
                    .write_empty()?;
            }
            Ok(())
        })?;
        Ok(())
    })
}

/// The attributes of a variable that both standards write the same way, in order: `name`,
/// `valueReference`, `description`, `causality`, `variability`, `initial` (`common`), and
/// `declaredType`, `unit`, `displayUnit`, `min`, `max`, `start` (`typed`; FMI 2 puts them on
/// the type element, FMI 3 on the variable; a String start is FMI 3's `<Start>` child, so
/// `typed` leaves it out when `string_start` is false).
pub fn attributes(v: &VariableSpec, string_start: bool) -> [Vec<(&'static str, String)>; 2] {
    let mut common = vec![
        ("name", v.name.to_string()),
        ("valueReference", v.vr.to_string()),
    ];
    if !v.description.is_empty() {
        common.push(("description", v.description.to_string()));
    }
    common.push(("causality", v.causality.name().to_string()));
    common.push(("variability", v.variability.name().to_string()));
    if let Some(i) = v.initial {
        common.push(("initial", i.name().to_string()));
    }
    let mut typed = Vec::new();
    for (key, value) in [
        ("declaredType", v.declared_type),
        ("unit", v.unit),
        ("displayUnit", v.display_unit),
    ] {
        if let Some(value) = value {
            typed.push((key, value.to_string()));
        }
    }
    let number = |x: f64| {
        if v.var_type == VarType::Integer {
            format!("{}", x as i64)
        } else {
            real_text(x)
        }
    };
    if let Some(lo) = v.min {
        typed.push(("min", number(lo)));
    }
    if let Some(hi) = v.max {
        typed.push(("max", number(hi)));
    }
    let start = v.start.and_then(|s| match s {
        Start::Real(x) => Some(real_text(x)),
        Start::Integer(i) => Some(i.to_string()),
        Start::Boolean(b) => Some(b.to_string()),
        Start::String(s) => string_start.then(|| s.to_string()),
    });
    if let Some(start) = start {
        typed.push(("start", start));
    }
    [common, typed]
}

fn scalar_variable(w: &mut W, v: &VariableSpec) -> io::Result<()> {
    let [common, typed] = attributes(v, true);
    let e = w
        .create_element("ScalarVariable")
        .with_attributes(common.iter().map(|(k, x)| (*k, x.as_str())));
    e.write_inner_content(|w| {
        w.create_element(v.var_type.name())
            .with_attributes(typed.iter().map(|(k, x)| (*k, x.as_str())))
            .write_empty()?;
        Ok(())
    })?;
    Ok(())
}

/// Whether the variable belongs in `<InitialUnknowns>` (co-simulation, both standards):
/// outputs with initial approx/calculated, and calculated parameters.
pub fn is_initial_unknown(v: &VariableSpec) -> bool {
    match v.causality {
        Causality::Output => matches!(
            v.effective_initial(),
            Some(Initial::Approx | Initial::Calculated)
        ),
        Causality::CalculatedParameter => true,
        _ => false,
    }
}

fn is_output(v: &VariableSpec) -> bool {
    v.causality == Causality::Output
}

/// What `<ModelStructure>` lists in both standards (co-simulation), in order: the outputs, then
/// the initial unknowns.
pub const STRUCTURE: [fn(&VariableSpec) -> bool; 2] = [is_output, is_initial_unknown];

/// `<ModelVariables>` holding what `variables` writes, then `<ModelStructure>` holding what
/// `structure` writes (both standards).
pub fn variables_and_structure(
    variables: impl FnOnce(&mut W) -> io::Result<()>,
    structure: impl FnOnce(&mut W) -> io::Result<()>,
) -> String {
    written(|w| {
        w.create_element("ModelVariables")
            .write_inner_content(variables)?;
        w.create_element("ModelStructure")
            .write_inner_content(structure)?;
        Ok(())
    })
}

/// `<ModelVariables>` (table order, so the 1-based `index` is the table position + 1) followed
/// by `<ModelStructure>` with `<Outputs>` and `<InitialUnknowns>` (no dependency lists, which
/// means "depends on everything").
pub fn model_variables_and_structure(vars: &[VariableSpec]) -> String {
    let unknowns = |w: &mut W, tag: &str, keep: &dyn Fn(&VariableSpec) -> bool| -> io::Result<()> {
        let indices: Vec<usize> = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| keep(v))
            .map(|(i, _)| i + 1)
            .collect();
        if indices.is_empty() {
            return Ok(());
        }
        w.create_element(tag).write_inner_content(|w| {
            for i in indices {
                w.create_element("Unknown")
                    .with_attribute(("index", i.to_string().as_str()))
                    .write_empty()?;
            }
            Ok(())
        })?;
        Ok(())
    };
    variables_and_structure(
        |w| {
            for (i, v) in vars.iter().enumerate() {
                w.write_event(quick_xml::events::Event::Comment(
                    quick_xml::events::BytesText::new(&format!(" index {} ", i + 1)),
                ))?;
                scalar_variable(w, v)?;
            }
            Ok(())
        },
        |w| {
            for (tag, keep) in ["Outputs", "InitialUnknowns"].into_iter().zip(STRUCTURE) {
                unknowns(w, tag, &keep)?;
            }
            Ok(())
        },
    )
}

#[cfg(test)]
mod tests {
    use super::super::logger::LOG_CATEGORIES;
    use super::*;

    use crate::test_vars::TEST_VARS as VARS;

    #[test]
    fn variables_and_structure() {
        let xml = model_variables_and_structure(&VARS);
        assert!(xml.contains(
            r#"<ScalarVariable name="input.speed" valueReference="0" description="Input speed &lt;rad/s&gt;" causality="input" variability="continuous">"#
        ), "{xml}");
        assert!(
            xml.contains(r#"<Real unit="rad/s" displayUnit="rpm" start="0.1"/>"#),
            "{xml}"
        );
        assert!(xml.contains(r#"<Real min="0.0" start="1e-9"/>"#), "{xml}");
        assert!(
            xml.contains(r#"initial="exact""#) && xml.contains(r#"<Integer max="10" start="3"/>"#),
            "{xml}"
        );
        let outputs = xml
            .split("<Outputs>")
            .nth(1)
            .unwrap()
            .split("</Outputs>")
            .next()
            .unwrap();
        assert_eq!(outputs.matches("<Unknown").count(), 2);
        assert!(outputs.contains(r#"index="3""#) && outputs.contains(r#"index="4""#));
        let initial = xml
            .split("<InitialUnknowns>")
            .nth(1)
            .unwrap()
            .split("</InitialUnknowns>")
            .next()
            .unwrap();
        assert_eq!(
            initial.matches("<Unknown").count(),
            1,
            "only the calculated output: {initial}"
        );
        assert!(initial.contains(r#"index="3""#));
    }

    #[test]
    fn categories() {
        let xml = log_categories(&LOG_CATEGORIES);
        assert_eq!(xml.matches("<Category ").count(), LOG_CATEGORIES.len());
        assert!(xml.contains(r#"name="logStatusError""#));
    }
}
