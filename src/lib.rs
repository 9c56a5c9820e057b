//! Finite-element dynamic model of a two-stage spur gear transmission.
//!
//! Layers, from the answers down to the data: a module uses only the modules of the layers
//! below its own (the arrows point downward only), and the FMI framework crate [`fmi`]
//! (workspace crate `fmi-cs/`) from any layer.
//!
//! ```text
//! fmu                          the gearbox as an FMI 2.0 / 3.0 Co-Simulation model
//!  v
//! studies, report              the analyses behind the CLI, their tables, CSV files and plots
//!  v                           (one layer: a report draws a study's spectral lines, a study
//!  v                           writes a report's plots)
//! shape_plots, record,         mode-shape plots; a streamed run recorded in bounded memory;
//! schematic                    the drawing of a train (side and end view) from its built system
//!  v
//! dynamics                     time simulation: the stepper, whole runs, scheduled inputs
//!  v
//! gearbox                      the paper's two-stage gearbox as one object (config -> system
//!  v                           -> matrices, excitation models)
//! train                        the train's shafts, meshes and bearings as the analyses
//!  v                           iterate over them (ratios, excitation, dynamic settings)
//! words                        the wording of choices and mode kinds in reports
//!  v
//! solve                        statics, static transmission error, modal analysis, Newmark
//!  v                           integration
//! assembly                     DOF map and global M, C, K
//!  v
//! config                       the parameter file (TOML, paper defaults, validation, the
//!  v                           System it describes)
//! fmu::table, dynamics::contact,  the FMU's variable table (names, units, start values and
//! plot                         configuration keys: data the configuration reads), the tooth
//!  v                           contact laws, SVG / PNG charts and drawings
//! model, files                 element kernels (shaft, gear, mesh, bearing) and the general
//!  v                           system; atomic file output
//! error                        the error type (key, value and rule of bad input)
//!  v
//! excitation, paper            mesh and bearing stiffness, transmission error; the published
//!                              numbers, for side-by-side reports
//! ```
//!
//! SI units everywhere inside: m, kg, s, N, rad.

pub mod assembly;
pub mod config;
pub mod dynamics;
pub mod error;
pub mod excitation;
pub mod files;
/// The generic FMI 2.0 and 3.0 Co-Simulation layer (workspace crate `fmi-cs/`).
pub use fmi_cs as fmi;
pub use fmi_cs::{export_fmi2, export_fmi3};
pub mod fmu;
pub mod gearbox;
pub mod model;
pub mod paper;
pub mod plot;
pub mod record;
pub mod report;
pub mod schematic;
pub mod shape_plots;
pub mod solve;
pub mod strength;
pub mod studies;
pub mod train;
pub mod train_report;
pub mod words;
