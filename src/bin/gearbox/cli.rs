//! The command line of `gearbox`: its subcommands and their options (clap definitions), and
//! how the run and sweep options override the configuration.

use clap::{Args, Parser, Subcommand};
use gearbox::config::Config;
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "gearbox",
    version,
    about = "Finite-element model of a two-stage spur gear transmission"
)]
pub(super) struct Cli {
    #[command(subcommand)]
    pub(super) command: Command,
}

/// Options every analysis takes.
#[derive(Args, Clone)]
pub(super) struct ModelArgs {
    /// Configuration file (TOML); keys not written keep the paper's defaults.
    #[arg(long, value_name = "FILE")]
    pub(super) config: Option<PathBuf>,
    /// Override one key, e.g. --set mesh.stage1.stiffness_n_per_m=2.4e8 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub(super) sets: Vec<String>,
    /// Print a JSON document instead of tables.
    #[arg(long)]
    pub(super) json: bool,
}

/// Operating point and time window of a dynamic run (override the configuration).
#[derive(Args, Clone)]
pub(super) struct RunArgs {
    /// Input speed (rpm); overrides load.input_speed_rpm.
    #[arg(long, value_name = "RPM", allow_negative_numbers = true)]
    pub(super) speed_rpm: Option<f64>,
    /// Output torque (N m); overrides load.output_torque_n_m.
    #[arg(long, value_name = "N_M", allow_negative_numbers = true)]
    pub(super) output_torque: Option<f64>,
    /// Simulated duration (s); overrides simulation.duration_s.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub(super) duration: Option<f64>,
    /// Discarded transient (s); overrides simulation.discard_s.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub(super) discard: Option<f64>,
}

impl RunArgs {
    pub(super) fn apply(&self, mut c: Config) -> Config {
        if let Some(v) = self.speed_rpm {
            c.load.input_speed_rpm = v;
        }
        if let Some(v) = self.output_torque {
            c.load.output_torque_n_m = v;
        }
        if let Some(v) = self.duration {
            c.simulation.duration_s = v;
        }
        if let Some(v) = self.discard {
            c.simulation.discard_s = v;
        }
        c
    }
}

/// Speed range and window rule of a sweep.
#[derive(Args, Clone)]
pub(super) struct SweepArgs {
    /// First input speed (rpm).
    #[arg(long, default_value_t = 500.0)]
    pub(super) from: f64,
    /// Last input speed (rpm).
    #[arg(long, default_value_t = 10000.0)]
    pub(super) to: f64,
    /// Speed step (rpm).
    #[arg(long, default_value_t = 50.0)]
    pub(super) step: f64,
    /// Output torque (N m); overrides load.output_torque_n_m.
    #[arg(long, value_name = "N_M", allow_negative_numbers = true)]
    pub(super) output_torque: Option<f64>,
    /// Recorded stage-2 mesh cycles per speed.
    #[arg(long, default_value_t = 50.0)]
    pub(super) record_cycles: f64,
    /// Peak prominence threshold: fraction above the higher bounding minimum.
    #[arg(long, default_value_t = 0.2)]
    pub(super) prominence: f64,
    /// Continuation: carry the dynamic state from one speed to the next, sweeping up, down
    /// or both ways (both branches of a softening resonance); without it every speed starts
    /// from the static solution (in parallel).
    #[arg(long, value_enum)]
    pub(super) direction: Option<SweepDirection>,
}

#[derive(clap::ValueEnum, Clone, Copy, PartialEq, Eq)]
pub(super) enum SweepDirection {
    Up,
    Down,
    Both,
}

impl SweepArgs {
    pub(super) fn options(&self) -> gearbox::studies::sweep::SweepOptions {
        gearbox::studies::sweep::SweepOptions {
            from_rpm: self.from,
            to_rpm: self.to,
            step_rpm: self.step,
            record_cycles: self.record_cycles,
            prominence: self.prominence,
            direction: match self.direction {
                None => gearbox::studies::sweep::Direction::Independent,
                Some(SweepDirection::Up) => gearbox::studies::sweep::Direction::Up,
                Some(SweepDirection::Down) => gearbox::studies::sweep::Direction::Down,
                Some(SweepDirection::Both) => gearbox::studies::sweep::Direction::Both,
            },
            ..Default::default()
        }
    }
    pub(super) fn apply(&self, mut c: Config) -> Config {
        if let Some(v) = self.output_torque {
            c.load.output_torque_n_m = v;
        }
        c
    }
}

#[derive(Subcommand)]
pub(super) enum Command {
    /// Print the complete configuration (defaults = the paper's system) with units and comments.
    Config {
        #[command(flatten)]
        model: ModelArgs,
        /// Print the FMU variable names accepted as keys, with the configuration key each one
        /// writes (Markdown table).
        #[arg(long)]
        names: bool,
        /// Print the configuration as a system file: the train as [[shafts]], [[gears]],
        /// [[meshes]], [[bearings]] items (the paper layout converted), the other sections as
        /// they are.
        #[arg(long)]
        items: bool,
    },
    /// Static deflection, mesh forces, bearing reactions and force balance under the operating load.
    Static {
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Natural frequencies, mode kinds and energy shares.
    Modes {
        #[command(flatten)]
        model: ModelArgs,
        /// Number of elastic modes to print (all with --count 0).
        #[arg(long, default_value_t = 20)]
        count: usize,
        /// Write the shapes of the printed modes per node to this CSV file.
        #[arg(long, value_name = "FILE")]
        shapes: Option<PathBuf>,
        /// Write mode-shape plots (v, w, theta along each shaft; SVG and PNG) of the first
        /// --plot-count printed modes into this directory.
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
        /// Number of modes plotted with --plot.
        #[arg(long, value_name = "N", default_value_t = 8, requires = "plot")]
        plot_count: usize,
    },
    /// Dynamic response (Newmark): mesh and bearing loads, statistics, contact loss.
    Simulate {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        run: RunArgs,
        /// Write the recorded histories to this CSV file.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
        /// Write SVG plots (mesh forces, spectra) into this directory.
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
        /// Drive the run by input signals from this CSV (time in s; input.speed in rad/s,
        /// input.torque and output.loadTorque in N m, by FMU name or as input_speed_rad_s,
        /// input_torque_n_m, load_torque_n_m), sampled every --hold seconds and held, as a
        /// co-simulation master drives the FMU; records every --hold from t = 0, statistics
        /// over the whole run.
        #[arg(long, value_name = "FILE")]
        inputs: Option<PathBuf>,
        /// Communication step (s) of --inputs: inputs sampled and outputs recorded at k hold.
        #[arg(
            long,
            value_name = "S",
            default_value_t = 1e-3,
            requires = "inputs",
            allow_negative_numbers = true
        )]
        hold: f64,
        /// Change a parameter during an --inputs run, as a co-simulation master sets a
        /// tunable FMU parameter: KEY=VALUE (configuration key or FMU name, its unit) holds from
        /// the first --hold point at or after TIME (s) on; repeatable. Only the transmission
        /// error, mesh damping ratio, backlash, bearing fluctuation and Rayleigh damping
        /// (damping.*) keys; a Rayleigh change refactorises once.
        #[arg(long = "set-at", value_name = "TIME:KEY=VALUE", requires = "inputs")]
        set_at: Vec<String>,
        /// Interval of the --csv rows (s), a whole multiple of simulation.time_step_s
        /// [default: every internal step].
        #[arg(long, value_name = "S", allow_negative_numbers = true)]
        output_interval: Option<f64>,
        /// The paper's system: output end held in torsion, input torque applied (the default
        /// is the FMU's: input end held at the prescribed speed, load torque at the output).
        #[arg(long)]
        paper: bool,
    },
    /// Windowed amplitude spectrum of one output, largest peaks named (k f_m, f_b, sidebands).
    Spectrum {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        run: RunArgs,
        /// Output: a mesh name of the train (stage1) or meshN (the N-th mesh), force:<bearing>:<v|w>, accel:<bearing>:<v|w> (bearing name or 1-based index).
        #[arg(long, default_value = "mesh1")]
        signal: String,
        /// Number of peaks listed.
        #[arg(long, default_value_t = 12)]
        peaks: usize,
        /// Upper frequency (Hz).
        #[arg(long, default_value_t = 3000.0)]
        f_max: f64,
        /// SVG output directory [default: out/spectrum].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Speed sweep: max and RMS dynamic mesh force against input speed, resonance peaks
    /// attributed to k f_m = f_i, Campbell diagram.
    Sweep {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        sweep: SweepArgs,
        /// SVG output directory [default: out/sweep].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Shaft stiffness study (0.25k..10k): frequencies, Table 7 kinds, deflections, bearing
    /// load differences, resonance speeds.
    Stiffness {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        sweep: SweepArgs,
        /// Skip the sweeps (modes and statics only).
        #[arg(long)]
        no_sweep: bool,
        /// SVG output directory [default: out/stiffness].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Rigid vs flexible shafts: Table 6 and the dynamic mesh force histories.
    Rigid {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        run: RunArgs,
        /// SVG output directory [default: out/rigid].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Bearing stiffness fluctuation on / off: bearing spectra lines and mesh force change.
    BearingVariation {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        run: RunArgs,
        /// SVG output directory [default: out/bearing-variation].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Phase angle study: the paper's two-stage angle (Table 8), or on a system file the
    /// angle between two named meshes about the shaft they share (--meshes).
    Phase {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        run: RunArgs,
        /// Two meshes on one shaft, e.g. stage1,stage2: the second's other shaft is turned
        /// about the shared one (a system file; default the paper's stage1,stage2).
        #[arg(long, value_name = "A,B")]
        meshes: Option<String>,
        /// Statics only (no dynamic runs).
        #[arg(long)]
        no_dynamics: bool,
        /// SVG output directory [default: out/phase].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Gear mounting position study: the paper's types 1 and 2 (Table 9, maximum frequency
    /// change), or on a system file one named gear moved along its shaft (--gear).
    Mounting {
        #[command(flatten)]
        model: ModelArgs,
        /// The gear to move along its shaft (a system file).
        #[arg(long, value_name = "NAME")]
        gear: Option<String>,
        /// With --gear: its positions as fractions of the shaft's length (-)
        /// [default: 0.125,0.25,...,0.875].
        #[arg(long, value_name = "L1,L2,...", value_delimiter = ',')]
        positions: Vec<f64>,
        /// Type 2: distance between the two intermediate gears (elements).
        #[arg(long, default_value_t = 2)]
        distance: usize,
        /// SVG output directory [default: out/mounting].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Everything above, in one report out/paper/report.md beside the paper's numbers.
    Paper {
        #[command(flatten)]
        model: ModelArgs,
        /// Speed step of the main sweep (rpm).
        #[arg(long, default_value_t = 50.0)]
        step: f64,
        /// Output directory [default: out/paper].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// FMUs of a system: DIR/<model>.fmu (FMI 2.0) and DIR/fmi3/<model>.fmu (FMI 3.0), with the
    /// system file packed as resources/system.toml and the variables named after its items.
    Fmu {
        /// The system file (TOML; keys not written keep the paper's defaults; `name` names the
        /// model, else the file's stem).
        #[arg(long, value_name = "FILE")]
        config: PathBuf,
        /// Directory the archives are written to.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// The release library to pack [default: libgearbox.so beside this executable].
        #[arg(long, value_name = "PATH")]
        lib: Option<PathBuf>,
        /// A library of another platform, PLATFORM=PATH (win64, darwin64, aarch64-linux;
        /// repeatable).
        #[arg(long, value_name = "PLATFORM=PATH")]
        binary: Vec<String>,
    },
    /// The schematic of the train: a side view (shafts in power-flow order with their sections,
    /// gears, bearings, couplings and nodes, to scale) and an end view (axes, pitch circles,
    /// lines of action, senses of rotation), as DIR/<name>.svg and DIR/<name>.png (<name>: the
    /// --config file's stem, else paper).
    Schematic {
        #[command(flatten)]
        model: ModelArgs,
        /// Directory the drawing is written to.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
    },
    /// Performance suite: Newmark steps/s, the whole simulate run beside the kernel, real-time factor, modal/static wall
    /// time, element scaling, the 951-speed sweep, modal-reduction error; medians of repeats.
    Bench {
        /// Print a JSON document instead of tables.
        #[arg(long)]
        json: bool,
        /// Also the Newmark steps/s of the train this configuration file describes.
        #[arg(long, value_name = "FILE")]
        config: Option<PathBuf>,
        /// Repetitions per figure (the median is reported).
        #[arg(long, default_value_t = 5)]
        repeats: usize,
        /// Newmark steps per repetition.
        #[arg(long, default_value_t = 200_000)]
        steps: usize,
        /// Skip the 951-speed sweep.
        #[arg(long)]
        no_sweep: bool,
        /// Durations (s) of the two `simulate` runs whose peak resident memory is measured.
        #[arg(long, num_args = 2, value_names = ["S1", "S2"], default_values_t = [2.0, 20.0])]
        memory_durations: Vec<f64>,
    },
    /// Run-up: the input speed ramped from --from to --to rpm in --duration s (speed drive);
    /// short-time spectra of the mesh forces against speed (waterfall) with the mesh
    /// harmonics and natural frequencies overlaid, and each mesh harmonic order-tracked.
    Runup {
        #[command(flatten)]
        model: ModelArgs,
        /// Input speed at the start of the ramp (rpm).
        #[arg(long, value_name = "RPM", default_value_t = 500.0)]
        from: f64,
        /// Input speed at the end of the ramp (rpm).
        #[arg(long, value_name = "RPM", default_value_t = 3000.0)]
        to: f64,
        /// Ramp duration (s).
        #[arg(long, value_name = "S", default_value_t = 2.0)]
        duration: f64,
        /// Mesh harmonics tracked per stage.
        #[arg(long, value_name = "N", default_value_t = 3)]
        orders: usize,
        /// Write the waterfalls and order tracks (SVG, PNG) and runup_orders.csv here.
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
    },
    /// Loaded transmission error, mesh stiffness and load sharing of one stage over the mesh
    /// (loaded tooth contact analysis with tip relief and pitch deviations).
    Lte {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        args: super::lte::LteArgs,
    },
    /// Harris map: peak-to-peak loaded transmission error against torque for several tip
    /// relief amounts.
    Harris {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        args: super::lte::HarrisArgs,
    },
    /// Dynamic load factor against the tip relief amount at 500 rpm and at the largest
    /// resonance below 5000 rpm (both stages on the loaded tooth contact analysis).
    ReliefDlf {
        #[command(flatten)]
        model: ModelArgs,
        /// Speed step of the resonance search (rpm).
        #[arg(long, value_name = "RPM", default_value_t = 50.0)]
        step: f64,
        /// Write relief_dlf.svg / .png here (default out/relief_dlf).
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
    },
    /// Static transmission error over one mesh cycle of each mesh (or of the one --mesh names).
    Ste {
        #[command(flatten)]
        model: ModelArgs,
        /// The mesh, by name [default: every mesh of the train].
        #[arg(long, value_name = "NAME", conflicts_with = "stage")]
        mesh: Option<String>,
        /// Stage of the paper's train (1 or 2), the same as --mesh stageN.
        #[arg(long, value_name = "N")]
        stage: Option<usize>,
        /// Positions per mesh cycle.
        #[arg(long, default_value_t = 100)]
        samples: usize,
        /// Write the curves to this CSV file.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
    },
}
