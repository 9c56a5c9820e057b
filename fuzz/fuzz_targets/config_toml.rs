//! The TOML configuration: parse (`Config::from_toml_str`), validate and build the model
//! (`Gearbox::new`: system and matrices) on arbitrary text. Every rejection must be an error
//! with a message; nothing may panic.
#![no_main]

use gearbox::config::Config;
use gearbox::gearbox::Gearbox;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Config::from_toml_str(text, "fuzz.toml") {
        Ok(config) => {
            if let Err(e) = Gearbox::new(&config) {
                assert!(!e.to_string().is_empty(), "an error without a message");
            }
        }
        Err(e) => assert!(!e.to_string().is_empty(), "an error without a message"),
    }
});
