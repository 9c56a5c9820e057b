//! The drive's generated documents against the committed ones, and the GUID against the
//! table. Regenerate after a change of the variable table with
//! `GEARBOX_BLESS=1 cargo test -p dc-motor-drive --test description` (and make a new GUID).

use std::path::PathBuf;

use dc_motor_drive::description;
use dc_motor_drive::fmu::{table_fingerprint, GUID, TABLE_FINGERPRINT};

#[test]
fn committed_model_descriptions_are_the_generated_ones() {
    let (fmi2, fmi3) = (
        description::model_description(),
        description::model_description_fmi3(),
    );
    fmi_cs::description::check_committed_descriptions(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")),
        &fmi2,
        &fmi3,
        "drive/src/table.rs",
        "GEARBOX_BLESS=1 cargo test -p dc-motor-drive --test description",
    );
    assert!(fmi2.contains(GUID) && fmi3.contains(GUID));
}

#[test]
fn readme_variable_table_is_the_generated_one() {
    fmi_cs::description::check_committed_section(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/cosimulation.md"),
        "drive-variables",
        &description::markdown_table(),
        "drive/src/table.rs",
        "GEARBOX_BLESS=1 cargo test -p dc-motor-drive --test description",
    );
}

#[test]
fn guid_follows_the_table() {
    assert_eq!(
        table_fingerprint(),
        TABLE_FINGERPRINT,
        "the drive's variable table changed: make a new GUID in drive/src/fmu.rs and set \
         TABLE_FINGERPRINT = {:#x}",
        table_fingerprint()
    );
}
