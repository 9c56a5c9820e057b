//! The generated documents against the committed ones, and the GUID against the table.
//! Regenerate after a change of the variable table with
//! `GEARBOX_BLESS=1 cargo test --test fmu_description` (and make a new GUID, see below).

use std::path::PathBuf;

use gearbox::fmu::{description, system, table, GUID, MODEL_IDENTIFIER};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn committed_model_descriptions_are_the_generated_ones() {
    gearbox::fmi::description::check_committed_descriptions(
        &root(),
        &description::model_description(),
        &description::model_description_fmi3(),
        "src/fmu/table.rs",
        "GEARBOX_BLESS=1 cargo test --test fmu_description",
    );
}

#[test]
fn readme_variable_table_is_the_generated_one() {
    gearbox::fmi::description::check_committed_section(
        &root().join("docs/fmu.md"),
        "fmu-variables",
        &description::markdown_table(),
        "src/fmu/table.rs",
        "GEARBOX_BLESS=1 cargo test --test fmu_description",
    );
}

/// The GUID is a hash of the system (its name, configuration and table): the constant the
/// layer knows is the paper system's, and the archive made from `systems/paper.toml` is the
/// committed one.
#[test]
fn guid_is_the_hash_of_the_paper_system() {
    let paper = system::paper();
    assert_eq!(
        paper.guid, GUID,
        "the paper's system or its table changed: set GUID in src/fmu/mod.rs to {}",
        paper.guid
    );
    assert_eq!(paper.model_identifier, MODEL_IDENTIFIER);
    let again = system::build(system::PAPER_TEXT, "paper", "other").unwrap();
    assert_eq!(again.guid, GUID, "the same file, the same GUID");
    // one value changed, another GUID
    let other = system::build(
        &system::PAPER_TEXT.replace("output_torque_n_m = 100.0", "output_torque_n_m = 90.0"),
        "paper",
        "other",
    )
    .unwrap();
    assert_ne!(other.guid, GUID);
}

/// Attribute `name` of the first element `tag` of `xml`.
fn attr(xml: &str, tag: &str, name: &str) -> String {
    let mut r = quick_xml::Reader::from_str(xml);
    loop {
        match r.read_event().unwrap() {
            quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e)
                if e.name().as_ref() == tag =>
            {
                let a = e
                    .try_get_attribute(name)
                    .unwrap()
                    .expect("attribute present");
                return a.value.to_string();
            }
            quick_xml::events::Event::Eof => panic!("no <{tag}>"),
            _ => {}
        }
    }
}

#[test]
fn model_description_content() {
    let xml = description::model_description();
    assert_eq!(attr(&xml, "fmiModelDescription", "guid"), GUID);
    assert_eq!(attr(&xml, "fmiModelDescription", "fmiVersion"), "2.0");
    assert_eq!(
        attr(&xml, "fmiModelDescription", "variableNamingConvention"),
        "structured"
    );
    assert_eq!(
        attr(&xml, "fmiModelDescription", "numberOfEventIndicators"),
        "0"
    );
    assert_eq!(
        attr(&xml, "CoSimulation", "modelIdentifier"),
        MODEL_IDENTIFIER
    );
    assert_eq!(
        attr(&xml, "CoSimulation", "canNotUseMemoryManagementFunctions"),
        "true"
    );
    assert_eq!(attr(&xml, "DefaultExperiment", "stopTime"), "1.2");
    assert_eq!(attr(&xml, "DefaultExperiment", "stepSize"), "0.001");
    // rpm on rad/s.
    assert!(xml.contains(r#"<DisplayUnit name="rpm" factor="9.549296585513721"/>"#));
    // Every unit used is defined; every defined unit is used.
    let defined: Vec<&str> = description::used_units().iter().map(|u| u.name).collect();
    for v in table::VARS.iter() {
        if let Some(u) = v.spec.unit {
            assert!(
                defined.contains(&u),
                "unit {u} of {} is not defined",
                v.spec.name
            );
            assert!(xml.contains(&format!(r#"<Unit name="{u}">"#)));
        }
    }
    // One ScalarVariable per entry; Outputs and InitialUnknowns list the 38 outputs.
    assert_eq!(xml.matches("<ScalarVariable ").count(), table::N);
    let (p, i, o) = table::counts();
    assert_eq!((p, i, o), (165, 3, 56));
    let section = |tag: &str| {
        xml.split(&format!("<{tag}>"))
            .nth(1)
            .unwrap()
            .split(&format!("</{tag}>"))
            .next()
            .unwrap()
            .to_string()
    };
    assert_eq!(section("Outputs").matches("<Unknown ").count(), o);
    assert_eq!(section("InitialUnknowns").matches("<Unknown ").count(), o);
}

#[test]
fn documentation_lists_every_variable() {
    let html = description::documentation_html();
    for v in table::VARS.iter() {
        assert!(
            html.contains(&format!("<code>{}</code>", v.spec.name)),
            "{}",
            v.spec.name
        );
    }
    assert!(html.contains("stop 1.2 s"));
    assert!(
        html.contains("mesh harmonic 4 of the fastest mesh: 2777.8 rpm at the default 5e-6 s)"),
        "the speed the default internal step resolves"
    );
}

/// The page's parameter, input and output counts and its fixed / tunable split are those of
/// the model description it ships with (counted here from the XML's attributes), and its list
/// of tunable parameters names exactly the tunable ones.
#[test]
fn documentation_counts_are_the_model_descriptions() {
    let html = description::documentation_html();
    let xml = description::model_description();
    let vars: Vec<&str> = xml
        .split("<ScalarVariable")
        .skip(1)
        .map(|v| &v[..v.find('>').unwrap()])
        .collect();
    let count = |pred: &dyn Fn(&str) -> bool| vars.iter().filter(|v| pred(v)).count();
    let params = count(&|v| v.contains(r#"causality="parameter""#));
    let tunable = count(&|v| {
        v.contains(r#"causality="parameter""#) && v.contains(r#"variability="tunable""#)
    });
    let fixed =
        count(&|v| v.contains(r#"causality="parameter""#) && v.contains(r#"variability="fixed""#));
    let inputs = count(&|v| v.contains(r#"causality="input""#));
    let outputs = count(&|v| v.contains(r#"causality="output""#));
    assert_eq!(fixed + tunable, params, "every parameter fixed or tunable");
    assert!(tunable > 0 && fixed > 0);
    let claim = format!(
        "{params} parameters ({fixed} fixed: they are written onto the configuration and the model is built in fmi2ExitInitializationMode; {tunable} tunable between steps, listed below), {inputs} inputs"
    );
    let flat = html.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(flat.contains(&claim), "{claim}");
    assert!(
        flat.contains(&format!("{outputs} outputs")),
        "{outputs} outputs"
    );
    assert!(!flat.contains("all fixed"));
    // the tunable list
    let section = &flat[flat
        .find("Parameters that may change during a run")
        .unwrap()..];
    let list = &section[..section.find(". A new value").unwrap()];
    assert_eq!(list.matches("<b>").count(), tunable, "{list}");
    for v in table::VARS.iter() {
        let listed = list.contains(&format!("<b>{}</b>", v.spec.name));
        let is_tunable = v.spec.variability == gearbox::fmi::Variability::Tunable;
        assert_eq!(listed, is_tunable, "{}", v.spec.name);
    }
}

/// The documentation is well-formed (XHTML-compatible: an XML parser reads it, every element
/// closed and matched), holds the SVG schematic with all parts of the system, the sign
/// conventions, both drive modes and the sampling advice.
#[test]
fn documentation_is_well_formed_with_the_schematic_and_the_conventions() {
    use quick_xml::events::Event;
    let html = description::documentation_html();
    let mut r = quick_xml::Reader::from_str(&html);
    let (mut depth, mut svg, mut elements) = (0i32, 0, 0);
    loop {
        match r.read_event() {
            Ok(Event::Start(e)) => {
                depth += 1;
                elements += 1;
                if e.name().as_ref() == "svg" {
                    svg += 1;
                }
            }
            Ok(Event::End(_)) => depth -= 1,
            Ok(Event::Empty(_)) => elements += 1,
            Ok(Event::Eof) => break,
            Ok(_) => {}
            Err(e) => panic!(
                "documentation/index.html not well-formed at byte {}: {e}",
                r.buffer_position()
            ),
        }
    }
    assert_eq!(depth, 0, "every element closed");
    assert!(elements > 500, "{elements}");
    assert_eq!(svg, 1, "one SVG schematic");
    let svg_text = &html[html.find("<svg").unwrap()..html.find("</svg>").unwrap()];
    // every item of the paper's train by its name, and the inputs at the driven and loaded end
    let drawing =
        gearbox::schematic::Schematic::of_config(&gearbox::config::Config::default()).unwrap();
    let names = drawing.names();
    assert_eq!(names.len(), 3 + 4 + 2 + 6);
    for name in names {
        assert!(
            svg_text.contains(&format!(">{name}<")) || svg_text.contains(&format!(">{name} (")),
            "schematic lacks {name:?}"
        );
    }
    for part in [
        "input.speed",
        "input.torque",
        "drive.inputTorque",
        "output.loadTorque",
    ] {
        assert!(svg_text.contains(part), "schematic lacks {part:?}");
    }
    for i in 1..=6 {
        assert!(
            html.contains(&format!("bearing[{i}] = ")),
            "caption lacks bearing {i}"
        );
    }
    // 13 + 9 + 10 nodes of the default shafts, one tick each
    let ticks: usize = svg_text
        .split("<path class=\"nodes\" d=\"")
        .skip(1)
        .map(|p| p[..p.find('"').unwrap()].matches('M').count())
        .sum();
    assert_eq!(ticks, 32);
    for heading in [
        "Sign conventions",
        "Speed drive",
        "Torque drive",
        "Sampling the mesh-frequency outputs",
    ] {
        assert!(html.contains(heading), "{heading}");
    }
    assert!(html.contains("positive = compressive"));
    assert!(html.contains("stage1.meshForceStepMax") && html.contains("stage2.meshForceStepMean"));
    // mesh frequencies at the default 500 rpm: 36 teeth x 500/60 and 29 x 200/60
    assert!(
        html.contains("300.0 Hz") && html.contains("96.7 Hz"),
        "mesh frequencies"
    );
}

/// Significant digits of a decimal number's text ("0.00010225" -> 5, "5e-6" -> 1).
fn significant_digits(s: &str) -> usize {
    let mantissa = s.split(['e', 'E']).next().unwrap();
    let digits: String = mantissa.chars().filter(|c| c.is_ascii_digit()).collect();
    let digits = digits.trim_start_matches('0').trim_end_matches('0');
    digits.len().max(1)
}

/// The documentation shows reals readably: exact when the shortest round-trip decimal has at
/// most six significant digits, else rounded to six; the XML keeps the round-trip text.
#[test]
fn documentation_shows_start_values_readably_and_the_xml_exactly() {
    use description::doc_real;
    use gearbox::fmi::Start;
    assert_eq!(doc_real(0.00010224999999999998), "0.00010225");
    assert_eq!(doc_real(5e-6), "5e-6");
    assert_eq!(doc_real(0.1 + 0.2), "0.3");
    assert_eq!(doc_real(2.1e11), "210000000000.0");
    assert_eq!(doc_real(-1.0 / 3.0), "-0.333333");
    assert_eq!(doc_real(0.0), "0.0");
    let md = description::markdown_table();
    let xml = description::model_description();
    let mut rounded = 0;
    for v in table::VARS.iter() {
        let Some(Start::Real(x)) = v.spec.start else {
            continue;
        };
        let row = md
            .lines()
            .find(|l| l.starts_with(&format!("| `{}` |", v.spec.name)))
            .expect("a row per variable");
        let cell = row.split(" | ").nth(5).unwrap();
        let shown: f64 = cell.parse().unwrap_or_else(|_| panic!("{row}"));
        let exact = format!("{x:?}");
        if significant_digits(&exact) <= 6 {
            assert_eq!(shown, x, "{row}");
        } else {
            rounded += 1;
            assert!(significant_digits(cell) <= 6, "{row}");
            assert!((shown - x).abs() <= 5e-6 * x.abs(), "{row}: {x}");
        }
        assert!(
            xml.contains(&format!("start=\"{exact}\"")),
            "{}: the XML start is not the round-trip text {exact}",
            v.spec.name
        );
    }
    assert!(rounded >= 1, "the computed backlash default needs rounding");
}
