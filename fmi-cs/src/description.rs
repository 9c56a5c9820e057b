//! `modelDescription.xml` of a model for either standard, from what the model declares once
//! ([`ModelInfo`]: identifier, GUID / instantiation token, summary, units, default experiment,
//! the variable table). FMI 2.0: `<ScalarVariable>` elements and a `<ModelStructure>` by
//! 1-based index ([`crate::xml`]); FMI 3.0: one element per type (`<Float64>`, `<Int32>`,
//! `<Boolean>`, `<String>`) and a `<ModelStructure>` by value reference ([`crate::xml3`]). The
//! variable table maps one to one: Real -> Float64, Integer -> Int32, same names, value
//! references, causalities, variabilities, units and bounds.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::{Reader, Writer};

use super::logger::LOG_CATEGORIES;
use super::variables::{Start, VariableSpec};
use super::{xml, xml3};

/// The FMI standard of an archive, an ABI or a model description.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Standard {
    /// FMI 2.0 Co-Simulation (`fmi2*` functions, `binaries/linux64`).
    Fmi2,
    /// FMI 3.0 Co-Simulation (`fmi3*` functions, `binaries/x86_64-linux`).
    Fmi3,
}

impl Standard {
    /// `fmiVersion` in `modelDescription.xml`.
    pub fn version(self) -> &'static str {
        match self {
            Standard::Fmi2 => "2.0",
            Standard::Fmi3 => "3.0",
        }
    }
    /// The prefix of the C functions, `"fmi2"` or `"fmi3"`.
    pub fn prefix(self) -> &'static str {
        match self {
            Standard::Fmi2 => "fmi2",
            Standard::Fmi3 => "fmi3",
        }
    }
}

/// One `<Unit>`: its name, the exponents of the SI base units and the factor to them, and an
/// optional display unit (name, factor from the unit to the display unit).
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    /// Ampere.
    pub a: i32,
    pub rad: i32,
    pub factor: f64,
    pub display: Option<(&'static str, f64)>,
}

impl UnitDef {
    /// A unit with exponents `[kg, m, s, A, rad]` and factor 1.
    pub const fn si(name: &'static str, exp: [i32; 5]) -> Self {
        UnitDef {
            name,
            kg: exp[0],
            m: exp[1],
            s: exp[2],
            a: exp[3],
            rad: exp[4],
            factor: 1.0,
            display: None,
        }
    }
    /// The same unit with another factor to the SI base units.
    pub const fn factor(mut self, factor: f64) -> Self {
        self.factor = factor;
        self
    }
    /// The same unit with a display unit (`1 unit = factor display units`).
    pub const fn display(mut self, name: &'static str, factor: f64) -> Self {
        self.display = Some((name, factor));
        self
    }
}

/// What a model declares once for its model descriptions.
pub struct ModelInfo {
    pub model_identifier: &'static str,
    /// The FMI 2 `guid` and the FMI 3 `instantiationToken` (one string: one interface).
    pub guid: &'static str,
    /// One paragraph: the `description` attribute.
    pub summary: &'static str,
    pub version: &'static str,
    pub generation_tool: &'static str,
    /// Every unit the table may use (only the used ones are written, in this order).
    pub units: &'static [UnitDef],
    /// Default experiment: start, stop, communication step, s.
    pub default_experiment: [f64; 3],
    pub variables: &'static [VariableSpec],
}

impl ModelInfo {
    /// The units the table uses, in the order of [`Self::units`].
    pub fn used_units(&self) -> Vec<&'static UnitDef> {
        self.units
            .iter()
            .filter(|d| self.variables.iter().any(|v| v.unit == Some(d.name)))
            .collect()
    }
}

/// `xs:double` text that reads back to the same f64 (Rust's shortest round-trip form).
pub fn real_text(x: f64) -> String {
    format!("{x:?}")
}

/// Re-emits an XML fragment's events into `w` (so that the writer indents it).
fn embed(w: &mut Writer<Vec<u8>>, fragment: &str) -> io::Result<()> {
    let mut r = Reader::from_str(fragment);
    r.config_mut().trim_text(true);
    loop {
        match r.read_event().map_err(io::Error::other)? {
            Event::Eof => return Ok(()),
            e => w.write_event(e)?,
        }
    }
}

fn unit_definitions(w: &mut Writer<Vec<u8>>, info: &ModelInfo) -> io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for d in info.used_units() {
                let mut base = Vec::new();
                for (k, x) in [
                    ("kg", d.kg),
                    ("m", d.m),
                    ("s", d.s),
                    ("A", d.a),
                    ("rad", d.rad),
                ] {
                    if x != 0 {
                        base.push((k, x.to_string()));
                    }
                }
                if d.factor != 1.0 {
                    base.push(("factor", real_text(d.factor)));
                }
                w.create_element("Unit")
                    .with_attribute(("name", d.name))
                    .write_inner_content(|w| {
                        let mut e = w.create_element("BaseUnit");
                        for (k, x) in &base {
                            e = e.with_attribute((*k, x.as_str()));
                        }
                        e.write_empty()?;
                        if let Some((name, factor)) = d.display {
                            w.create_element("DisplayUnit")
                                .with_attribute(("name", name))
                                .with_attribute(("factor", real_text(factor).as_str()))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// The complete `modelDescription.xml` of `info` for `standard`.
pub fn model_description(info: &ModelInfo, standard: Standard) -> String {
    let mut s = xml::written(|w| {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        let root = w
            .create_element("fmiModelDescription")
            .with_attribute(("fmiVersion", standard.version()))
            .with_attribute(("modelName", info.model_identifier));
        let root = match standard {
            Standard::Fmi2 => root.with_attribute(("guid", info.guid)),
            Standard::Fmi3 => root.with_attribute(("instantiationToken", info.guid)),
        };
        let root = root
            .with_attribute(("description", info.summary))
            .with_attribute(("version", info.version))
            .with_attribute(("license", "MIT"))
            .with_attribute(("generationTool", info.generation_tool))
            .with_attribute(("variableNamingConvention", "structured"));
        let root = match standard {
            Standard::Fmi2 => root.with_attribute(("numberOfEventIndicators", "0")),
            Standard::Fmi3 => root,
        };
        root.write_inner_content(|w| {
            let cs = w
                .create_element("CoSimulation")
                .with_attribute(("modelIdentifier", info.model_identifier))
                .with_attribute(("needsExecutionTool", "false"))
                .with_attribute(("canHandleVariableCommunicationStepSize", "true"));
            let cs = match standard {
                Standard::Fmi2 => cs
                    .with_attribute(("canInterpolateInputs", "false"))
                    .with_attribute(("maxOutputDerivativeOrder", "0"))
                    .with_attribute(("canRunAsynchronuously", "false"))
                    .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
                    .with_attribute(("canNotUseMemoryManagementFunctions", "true"))
                    .with_attribute(("canGetAndSetFMUstate", "true"))
                    .with_attribute(("canSerializeFMUstate", "true"))
                    .with_attribute(("providesDirectionalDerivative", "false")),
                Standard::Fmi3 => cs
                    .with_attribute(("maxOutputDerivativeOrder", "0"))
                    .with_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"))
                    .with_attribute(("canGetAndSetFMUState", "true"))
                    .with_attribute(("canSerializeFMUState", "true"))
                    .with_attribute(("providesDirectionalDerivatives", "false"))
                    .with_attribute(("providesAdjointDerivatives", "false"))
                    .with_attribute(("providesIntermediateUpdate", "false"))
                    .with_attribute(("mightReturnEarlyFromDoStep", "false"))
                    .with_attribute(("canReturnEarlyAfterIntermediateUpdate", "false"))
                    .with_attribute(("hasEventMode", "false")),
            };
            cs.write_empty()?;
            unit_definitions(w, info)?;
            let categories = xml::log_categories(&LOG_CATEGORIES);
            let categories = match standard {
                Standard::Fmi2 => categories,
                // The descriptions name the status values of the standard.
                Standard::Fmi3 => categories.replace("fmi2", "fmi3"),
            };
            embed(w, &categories)?;
            let [start, stop, step] = info.default_experiment;
            w.create_element("DefaultExperiment")
                .with_attribute(("startTime", real_text(start).as_str()))
                .with_attribute(("stopTime", real_text(stop).as_str()))
                .with_attribute(("stepSize", real_text(step).as_str()))
                .write_empty()?;
            let body = match standard {
                Standard::Fmi2 => xml::model_variables_and_structure(info.variables),
                Standard::Fmi3 => xml3::model_variables_and_structure(info.variables),
            };
            embed(w, &body)?;
            Ok(())
        })?;
        Ok(())
    });
    s.push('\n');
    s
}

/// A start value as the documentation tables show it (strings quoted, empty for none).
pub fn start_text(s: Option<Start>) -> String {
    match s {
        None => String::new(),
        Some(Start::Real(x)) => real_text(x),
        Some(Start::Integer(i)) => i.to_string(),
        Some(Start::Boolean(b)) => b.to_string(),
        Some(Start::String(s)) => format!("\"{s}\""),
    }
}

/// A real number as the documentation tables show it: the shortest decimal that rounds back
/// to `x` when that has at most [`DOC_DIGITS`] significant digits (0.3, 5e-6, 210000000000.0),
/// otherwise `x` rounded to [`DOC_DIGITS`] significant digits (0.00010225 for a computed
/// 0.00010224999999999998). The model descriptions keep the exact values.
pub fn doc_real(x: f64) -> String {
    match format!("{x:.*e}", DOC_DIGITS - 1).parse::<f64>() {
        Ok(r) if x.is_finite() => format!("{r:?}"),
        _ => format!("{x:?}"),
    }
}

/// Significant digits of a real number in the documentation tables.
pub const DOC_DIGITS: usize = 6;

/// A start value as the documentation tables show it (reals by [`doc_real`], strings quoted,
/// empty for none).
pub fn doc_start(s: Option<Start>) -> String {
    match s {
        Some(Start::Real(x)) => doc_real(x),
        s => start_text(s),
    }
}

/// A bound (min or max) as the documentation tables show it, empty for none.
pub fn doc_bound(x: Option<f64>) -> String {
    x.map(doc_real).unwrap_or_default()
}

/// A unit with its display unit in parentheses ("rad/s (rpm)"), empty for none.
pub fn unit_text(unit: Option<&str>, display: Option<&str>) -> String {
    unit_labelled(unit, display, "")
}

/// A unit with its display unit in parentheses after `label` ("rad/s (display rpm)" for
/// `label` = "display "), empty for none.
fn unit_labelled(unit: Option<&str>, display: Option<&str>, label: &str) -> String {
    match (unit, display) {
        (Some(u), Some(d)) => format!("{u} ({label}{d})"),
        (Some(u), None) => u.to_string(),
        _ => String::new(),
    }
}

/// A model's variables as one Markdown table: name, causality, variability, type, unit,
/// start, min, max, description (a `|` in a description becomes `/`).
pub fn markdown_table<'a>(specs: impl IntoIterator<Item = &'a VariableSpec>) -> String {
    let mut s = String::from(
        "| name | causality | variability | type | unit | start | min | max | description |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for sp in specs {
        s.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            sp.name,
            sp.causality.name(),
            sp.variability.name(),
            sp.var_type.name(),
            unit_text(sp.unit, sp.display_unit),
            doc_start(sp.start),
            doc_bound(sp.min),
            doc_bound(sp.max),
            sp.description.replace('|', "/"),
        ));
    }
    s
}

/// A model's variables as the `<table>` of its HTML documentation page (XHTML: every element
/// closed): a header row, then value reference, name, causality, variability, type, unit (with
/// its display unit), start, min, max, description per variable, escaped.
pub fn html_variable_table<'a>(specs: impl IntoIterator<Item = &'a VariableSpec>) -> String {
    let esc = |t: &str| quick_xml::escape::escape(t).into_owned();
    let mut s = String::from(
        "<table>\n<tr><th>vr</th><th>name</th><th>causality</th><th>variability</th><th>type</th>\
         <th>unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>\n",
    );
    for sp in specs {
        let unit = unit_labelled(sp.unit, sp.display_unit, "display ");
        s.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            sp.vr,
            esc(sp.name),
            sp.causality.name(),
            sp.variability.name(),
            sp.var_type.name(),
            esc(&unit),
            esc(&doc_start(sp.start)),
            doc_bound(sp.min),
            doc_bound(sp.max),
            esc(sp.description),
        ));
    }
    s.push_str("</table>\n");
    s
}

/// A model's FMI 2.0 documentation page in the words of FMI 3.0: the standard's name, the
/// function prefix (the functions named in the pages exist in both standards) and the GUID
/// called instantiation token.
pub fn documentation_for_fmi3(html: &str) -> String {
    html.replace("FMI 2.0 Co-Simulation", "FMI 3.0 Co-Simulation")
        .replace("<p>GUID <code>", "<p>Instantiation token <code>")
        .replace("fmi2", "fmi3")
}

/// For the tests that keep generated documents in the repository: with the environment
/// variable `GEARBOX_BLESS` set, writes `generated` to `path` first; then panics unless `path`
/// holds exactly `generated`, naming the file, what it is generated from (`source`) and the
/// command that regenerates it (`regenerate`).
pub fn check_committed(path: &std::path::Path, generated: &str, source: &str, regenerate: &str) {
    if std::env::var_os("GEARBOX_BLESS").is_some() {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        }
        std::fs::write(path, generated).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} differs from the one generated from {source}; regenerate with {regenerate}",
        path.display()
    );
}

/// [`check_committed`] for the generated section `name` of the committed document `path`: the
/// text between the lines `<!-- {name}:begin -->` and `<!-- {name}:end -->`.
pub fn check_committed_section(
    path: &std::path::Path,
    name: &str,
    generated: &str,
    source: &str,
    regenerate: &str,
) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (begin, end) = (
        format!("<!-- {name}:begin -->\n"),
        format!("<!-- {name}:end -->"),
    );
    let i = text
        .find(&begin)
        .unwrap_or_else(|| panic!("{} has no line {begin:?}", path.display()))
        + begin.len();
    let j = text[i..]
        .find(&end)
        .unwrap_or_else(|| panic!("{} has no {end:?} after {begin:?}", path.display()))
        + i;
    if std::env::var_os("GEARBOX_BLESS").is_some() && text[i..j] != *generated {
        let blessed = format!("{}{generated}{}", &text[..i], &text[j..]);
        std::fs::write(path, blessed).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        return;
    }
    assert!(
        text[i..j] == *generated,
        "{}: the section {name} differs from the one generated from {source}; regenerate with \
         {regenerate}",
        path.display()
    );
}

/// [`check_committed`] for the two model descriptions of a package whose root is `root`:
/// `modelDescription/modelDescription.xml` (FMI 2.0, `fmi2`) and
/// `modelDescription/fmi3/modelDescription.xml` (FMI 3.0, `fmi3`).
pub fn check_committed_descriptions(
    root: &std::path::Path,
    fmi2: &str,
    fmi3: &str,
    source: &str,
    regenerate: &str,
) {
    for (file, generated) in [
        ("modelDescription/modelDescription.xml", fmi2),
        ("modelDescription/fmi3/modelDescription.xml", fmi3),
    ] {
        check_committed(&root.join(file), generated, source, regenerate);
    }
}
