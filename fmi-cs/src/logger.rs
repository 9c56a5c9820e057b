//! Logging through the importer's callback, with the declared categories and the
//! `loggingOn` / `fmi2SetDebugLogging` filter. Nothing is ever printed to stdout/stderr.

use std::ffi::{CStr, CString};

use super::types::Status;

/// One log category as declared in `modelDescription.xml` (`<LogCategories>`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogCategory {
    pub name: &'static str,
    pub description: &'static str,
    c_name: &'static CStr,
}

/// The categories this layer logs with, in declaration order.
pub const LOG_CATEGORIES: [LogCategory; 5] = [
    LogCategory {
        name: "logCalls",
        description: "Trace of FMI function calls and their arguments (status fmi2OK)",
        c_name: c"logCalls",
    },
    LogCategory {
        name: "logStatusWarning",
        description: "Messages with status fmi2Warning",
        c_name: c"logStatusWarning",
    },
    LogCategory {
        name: "logStatusDiscard",
        description: "Messages with status fmi2Discard",
        c_name: c"logStatusDiscard",
    },
    LogCategory {
        name: "logStatusError",
        description: "Messages with status fmi2Error (always reported)",
        c_name: c"logStatusError",
    },
    LogCategory {
        name: "logStatusFatal",
        description: "Messages with status fmi2Fatal (always reported)",
        c_name: c"logStatusFatal",
    },
];

const N: usize = LOG_CATEGORIES.len();

fn category_of(status: Status) -> usize {
    match status {
        Status::OK | Status::Pending => 0,
        Status::Warning => 1,
        Status::Discard => 2,
        Status::Error => 3,
        Status::Fatal => 4,
    }
}

/// Where log lines go. The FFI layers implement it with the C callback; tests with a `Vec`.
pub trait LogSink: Send {
    /// `message` is final: no interior NUL, and every `%` doubled when [`Self::printf_format`].
    fn emit(&mut self, instance_name: &CStr, status: Status, category: &CStr, message: &CStr);

    /// Whether the importer reads the message as a printf format (FMI 2.0's variadic logger;
    /// FMI 3.0's `logMessage` takes the text as it is).
    fn printf_format(&self) -> bool {
        true
    }
}

/// The message in the form `sink` expects.
fn message_for(sink: &dyn LogSink, message: &str) -> CString {
    if sink.printf_format() {
        escape_message(message)
    } else {
        to_c_string(message)
    }
}

/// Per-instance logger.
pub struct Logger {
    instance_name: CString,
    sink: Option<Box<dyn LogSink>>,
    enabled: [bool; N],
    /// The setting from `fmi2Instantiate`, restored by `fmi2Reset`.
    initial: [bool; N],
}

impl Logger {
    /// `logging_on` switches all debug categories on or off. The name is copied.
    pub fn new(instance_name: &str, sink: Option<Box<dyn LogSink>>, logging_on: bool) -> Self {
        Logger {
            instance_name: to_c_string(instance_name),
            sink,
            enabled: [logging_on; N],
            initial: [logging_on; N],
        }
    }

    pub fn instance_name(&self) -> &CStr {
        &self.instance_name
    }

    /// `fmi2SetDebugLogging`: with no categories, `logging_on` applies to all; with some, on
    /// enables exactly those and off disables those. An unknown name changes nothing and is an
    /// `Err` naming it.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Result<(), String> {
        let mut picked = [false; N];
        for &name in categories {
            let i = LOG_CATEGORIES
                .iter()
                .position(|c| c.name == name)
                .ok_or_else(|| {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.name).collect();
                    format!(
                        "unknown log category {name:?} (declared: {})",
                        known.join(", ")
                    )
                })?;
            picked[i] = true;
        }
        if categories.is_empty() {
            self.enabled = [logging_on; N];
        } else if logging_on {
            self.enabled = picked;
        } else {
            for (e, p) in self.enabled.iter_mut().zip(picked) {
                *e &= !p;
            }
        }
        Ok(())
    }

    /// Back to the setting of `fmi2Instantiate`.
    pub fn reset(&mut self) {
        self.enabled = self.initial;
    }

    /// Whether a message of this status would reach the importer. Errors and fatals always
    /// do (the spec expects the logger to have been called before fmi2Error/fmi2Fatal).
    pub fn enabled(&self, status: Status) -> bool {
        self.sink.is_some() && (status >= Status::Error || self.enabled[category_of(status)])
    }

    /// Logs `message` under the category of `status`, if enabled.
    pub fn log(&mut self, status: Status, message: &str) {
        if !self.enabled(status) {
            return;
        }
        let category = LOG_CATEGORIES[category_of(status)].c_name;
        if let Some(sink) = self.sink.as_mut() {
            let text = message_for(sink.as_ref(), message);
            sink.emit(&self.instance_name, status, category, &text);
        }
    }

    /// A warning of the model itself (category `logStatusWarning`): reported whether or not
    /// debug logging is on, like errors, because it says that results are not what they seem;
    /// the model emits each kind once per instance.
    pub fn model_warning(&mut self, message: &str) {
        let category = LOG_CATEGORIES[category_of(Status::Warning)].c_name;
        if let Some(sink) = self.sink.as_mut() {
            let text = message_for(sink.as_ref(), message);
            sink.emit(&self.instance_name, Status::Warning, category, &text);
        }
    }

    /// Call trace (`logCalls`, fmi2OK); the message is only formatted when enabled.
    pub fn trace(&mut self, message: impl FnOnce() -> String) {
        if self.enabled(Status::OK) {
            self.log(Status::OK, &message());
        }
    }
}

/// The message as a C string usable as a printf format with no arguments: every `%` doubled,
/// NUL bytes replaced by U+FFFD.
pub fn escape_message(message: &str) -> CString {
    let text = message.replace('%', "%%").replace('\0', "\u{FFFD}");
    CString::new(text).unwrap_or_default()
}

/// Copies a string into a C string, replacing NUL bytes.
pub fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::sync::{Arc, Mutex};

    /// A sink that records `(status, category, message)`.
    #[derive(Clone, Default)]
    pub struct Recorder(pub Arc<Mutex<Vec<(Status, String, String)>>>);

    impl LogSink for Recorder {
        fn emit(&mut self, _name: &CStr, status: Status, category: &CStr, message: &CStr) {
            let rec = (
                status,
                category.to_string_lossy().into_owned(),
                message.to_string_lossy().into_owned(),
            );
            self.0.lock().unwrap().push(rec);
        }
    }

    impl Recorder {
        pub fn lines(&self) -> Vec<(Status, String, String)> {
            self.0.lock().unwrap().clone()
        }
    }

    #[test]
    fn percent_is_doubled_and_nul_removed() {
        assert_eq!(
            escape_message("50% of %s\0x").to_str().unwrap(),
            "50%% of %%s\u{FFFD}x"
        );
    }

    #[test]
    fn filtering_follows_logging_on_and_categories() {
        let rec = Recorder::default();
        let mut log = Logger::new("a", Some(Box::new(rec.clone())), false);
        log.log(Status::OK, "hidden");
        log.log(Status::Warning, "hidden");
        log.log(Status::Error, "shown");
        log.set_debug_logging(true, &["logStatusWarning"]).unwrap();
        log.log(Status::OK, "hidden");
        log.log(Status::Warning, "w");
        log.set_debug_logging(true, &[]).unwrap();
        log.trace(|| "trace".into());
        log.set_debug_logging(false, &["logCalls"]).unwrap();
        log.trace(|| panic!("not formatted when disabled"));
        log.log(Status::Discard, "d");
        let e = log.set_debug_logging(true, &["logNope"]).unwrap_err();
        assert!(e.contains("logNope"));
        log.reset();
        log.log(Status::Discard, "hidden after reset");
        let lines = rec.lines();
        let msgs: Vec<&str> = lines.iter().map(|l| l.2.as_str()).collect();
        assert_eq!(msgs, ["shown", "w", "trace", "d"]);
        assert_eq!(lines[0].1, "logStatusError");
        assert_eq!(lines[2].1, "logCalls");
    }
}
