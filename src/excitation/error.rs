//! Errors of the excitation models: every message names the parameter, its value and the rule.

use std::fmt::Display;

/// Error returned by the validated constructors of [`crate::excitation`].
///
/// The message of [`ExcitationError::Invalid`] reads `"<param> = <value>: <rule>"`, e.g.
/// `"mesh.stage1.contact_ratio = 0.9: must be >= 1"`; use [`ExcitationError::in_context`] to
/// prefix the parameter path with the place it came from (`"mesh.stage1"`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExcitationError {
    /// A parameter violates a rule.
    #[error("{param} = {value}: {rule}")]
    Invalid {
        /// Dotted parameter path, e.g. `geometry.z_pinion`.
        param: String,
        /// The offending value, as printed.
        value: String,
        /// The rule it violates, e.g. `must be >= 1`.
        rule: String,
    },
    /// A malformed line of a table (CSV) source; `line` is 1-based.
    #[error("{source_name}, line {line}: {message}")]
    Table {
        /// File name or other label of the table source.
        source_name: String,
        /// 1-based line number in the source.
        line: usize,
        /// What is wrong with that line.
        message: String,
    },
    /// The table file could not be read.
    #[error("{path}: {message}")]
    Io {
        /// Path of the file.
        path: String,
        /// The operating-system message.
        message: String,
    },
}

impl ExcitationError {
    /// Builds an [`ExcitationError::Invalid`].
    pub fn invalid(param: impl Into<String>, value: impl Display, rule: impl Into<String>) -> Self {
        ExcitationError::Invalid {
            param: param.into(),
            value: value.to_string(),
            rule: rule.into(),
        }
    }

    /// Prefixes the parameter path (or table source name) with `context`, joined by a dot:
    /// `contact_ratio` in context `mesh.stage1` becomes `mesh.stage1.contact_ratio`.
    pub fn in_context(self, context: &str) -> Self {
        match self {
            ExcitationError::Invalid { param, value, rule } => ExcitationError::Invalid {
                param: format!("{context}.{param}"),
                value,
                rule,
            },
            ExcitationError::Table {
                source_name,
                line,
                message,
            } => ExcitationError::Table {
                source_name: format!("{context}: {source_name}"),
                line,
                message,
            },
            ExcitationError::Io { path, message } => ExcitationError::Io {
                path: format!("{context}: {path}"),
                message,
            },
        }
    }
}

/// Result type of the excitation module.
pub type Result<T> = std::result::Result<T, ExcitationError>;

/// `Ok(())` if `value` is finite and `> 0`, else an error naming `param`.
pub(crate) fn require_positive(param: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ExcitationError::invalid(
            param,
            value,
            "must be finite and > 0",
        ))
    }
}

/// `Ok(())` if `value` is finite and `>= 0`, else an error naming `param`.
pub(crate) fn require_non_negative(param: &str, value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ExcitationError::invalid(
            param,
            value,
            "must be finite and >= 0",
        ))
    }
}

/// `Ok(())` if `value` is finite, else an error naming `param`.
pub(crate) fn require_finite(param: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ExcitationError::invalid(param, value, "must be finite"))
    }
}
