//! The generated documents against the committed ones, and the GUID against the table.
//! Regenerate after a change of the variable table with
//! `GEARBOX_BLESS=1 cargo test --test fmu_description` (and make a new GUID, see below).

use std::path::PathBuf;

use gearbox::fmu::{
    description, table, table_fingerprint, GUID, MODEL_IDENTIFIER, TABLE_FINGERPRINT,
};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn bless() -> bool {
    std::env::var_os("GEARBOX_BLESS").is_some()
}

#[test]
fn committed_model_description_is_the_generated_one() {
    let path = root().join("modelDescription/modelDescription.xml");
    let generated = description::model_description();
    if bless() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &generated).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} differs from the one generated from src/fmu/table.rs; regenerate with \
         GEARBOX_BLESS=1 cargo test --test fmu_description",
        path.display()
    );
}

#[test]
fn readme_variable_table_is_the_generated_one() {
    let path = root().join("README.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let (begin, end) = (
        "<!-- fmu-variables:begin -->\n",
        "<!-- fmu-variables:end -->",
    );
    let i = text
        .find(begin)
        .expect("README has the fmu-variables markers")
        + begin.len();
    let j = text[i..].find(end).expect("end marker") + i;
    let generated = description::markdown_table();
    if bless() && text[i..j] != generated {
        std::fs::write(&path, format!("{}{}{}", &text[..i], generated, &text[j..])).unwrap();
        return;
    }
    assert!(
        text[i..j] == generated,
        "README.md's FMU variable table differs from src/fmu/table.rs; regenerate with \
         GEARBOX_BLESS=1 cargo test --test fmu_description"
    );
}

#[test]
fn guid_follows_the_table() {
    assert_eq!(
        table_fingerprint(),
        TABLE_FINGERPRINT,
        "the variable table changed: make a new GUID in src/fmu/mod.rs and set TABLE_FINGERPRINT = {:#x}",
        table_fingerprint()
    );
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
    assert_eq!((p, i, o), (105, 3, 56));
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
}
