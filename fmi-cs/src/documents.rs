//! A model's generated documents for both standards, as each FMU crate makes them: its
//! [`ModelInfo`] (built in a const context, [`ModelInfo::new`] and [`generated_by!`]) and the
//! packer of its two archives from that and its HTML documentation ([`Package::of_model`]).

use crate::archive::Package;
use crate::description::{documentation_for_fmi3, model_description, ModelInfo, Standard, UnitDef};
use crate::VariableSpec;

/// `(version, generation tool)` of the crate that expands it, for [`ModelInfo::generated_by`]:
/// the crate's version and `"<tool> <version> (Rust, generated from <table file>)"`.
#[macro_export]
macro_rules! generated_by {
    ($tool:literal, $table_file:literal) => {
        (
            env!("CARGO_PKG_VERSION"),
            concat!(
                $tool,
                " ",
                env!("CARGO_PKG_VERSION"),
                " (Rust, generated from ",
                $table_file,
                ")"
            ),
        )
    };
}

/// A model's three document functions from its [`ModelInfo`] (a `static`):
/// `model_description()` (FMI 2.0), `model_description_fmi3()` (FMI 3.0, same table and
/// token) and `markdown_table()` (the variable table for the docs).
#[macro_export]
macro_rules! model_documents {
    ($info:path) => {
        /// The FMI 2.0 `modelDescription.xml`.
        pub fn model_description() -> String {
            $crate::description::model_description(&$info, $crate::description::Standard::Fmi2)
        }

        /// The FMI 3.0 `modelDescription.xml` (same table, same token).
        pub fn model_description_fmi3() -> String {
            $crate::description::model_description(&$info, $crate::description::Standard::Fmi3)
        }

        /// The variable table as Markdown rows (docs).
        pub fn markdown_table() -> String {
            $crate::description::markdown_table($info.variables)
        }
    };
}

impl ModelInfo {
    /// A model's description: its `modelIdentifier`, GUID / instantiation token, one-paragraph
    /// summary and variable table; no units, default experiment 0 to 1 s with a step of
    /// 1e-3 s and no version until set.
    pub const fn new(
        model_identifier: &'static str,
        guid: &'static str,
        summary: &'static str,
        variables: &'static [VariableSpec],
    ) -> ModelInfo {
        ModelInfo {
            model_identifier,
            guid,
            summary,
            version: "",
            generation_tool: "",
            units: &[],
            default_experiment: [0.0, 1.0, 1e-3],
            variables,
        }
    }

    /// Every unit the table may use (only the used ones are written, in this order).
    pub const fn units(mut self, units: &'static [UnitDef]) -> ModelInfo {
        self.units = units;
        self
    }

    /// The default experiment: start, stop, communication step (s).
    pub const fn default_experiment(mut self, start_stop_step_s: [f64; 3]) -> ModelInfo {
        self.default_experiment = start_stop_step_s;
        self
    }

    /// The model's version and generation tool (see [`generated_by!`]).
    pub const fn generated_by(
        mut self,
        (version, generation_tool): (&'static str, &'static str),
    ) -> ModelInfo {
        self.version = version;
        self.generation_tool = generation_tool;
        self
    }
}

impl<'a> Package<'a> {
    /// The packer of a model's archives: the FMI 2.0 and FMI 3.0 model descriptions from
    /// `info`, the documentation `html` (worded for FMI 2.0; the FMI 3.0 archive gets it
    /// through [`documentation_for_fmi3`]). `tool`: the packer's name (for messages),
    /// `default_lib`: the cdylib's file name next to it, `build_hint`: how to build that.
    pub fn of_model(
        tool: &'a str,
        default_lib: &'a str,
        build_hint: &'a str,
        info: &'a ModelInfo,
        html: String,
    ) -> Package<'a> {
        Package {
            tool,
            model_identifier: info.model_identifier,
            default_lib,
            build_hint,
            model_description: model_description(info, Standard::Fmi2),
            fmi3: Some((
                model_description(info, Standard::Fmi3),
                documentation_for_fmi3(&html),
            )),
            documentation_html: html,
            resources: Vec::new(),
        }
    }
}
