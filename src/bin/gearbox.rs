//! `gearbox`: command-line analyses of the two-stage spur gear transmission.

use clap::{Args, Parser, Subcommand};
use gearbox::config::Config;
use gearbox::error::{Error, Result};
use gearbox::gearbox::Gearbox;
use gearbox::report;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "gearbox",
    version,
    about = "Finite-element model of a two-stage spur gear transmission"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Options every analysis takes.
#[derive(Args, Clone)]
struct ModelArgs {
    /// Configuration file (TOML); keys not written keep the paper's defaults.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Override one key, e.g. --set mesh.stage1.stiffness_n_per_m=2.4e8 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Print a JSON document instead of tables.
    #[arg(long)]
    json: bool,
}

/// Operating point and time window of a dynamic run (override the configuration).
#[derive(Args, Clone)]
struct RunArgs {
    /// Input speed (rpm); overrides load.input_speed_rpm.
    #[arg(long, value_name = "RPM")]
    speed_rpm: Option<f64>,
    /// Output torque (N m); overrides load.output_torque_n_m.
    #[arg(long, value_name = "N_M")]
    output_torque: Option<f64>,
    /// Simulated duration (s); overrides simulation.duration_s.
    #[arg(long, value_name = "S")]
    duration: Option<f64>,
    /// Discarded transient (s); overrides simulation.discard_s.
    #[arg(long, value_name = "S")]
    discard: Option<f64>,
}

impl RunArgs {
    fn apply(&self, mut c: Config) -> Config {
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

#[derive(Subcommand)]
enum Command {
    /// Print the complete configuration (defaults = the paper's system) with units and comments.
    Config {
        #[command(flatten)]
        model: ModelArgs,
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
    },
    /// Static transmission error over one mesh cycle of each stage.
    Ste {
        #[command(flatten)]
        model: ModelArgs,
        /// Positions per mesh cycle.
        #[arg(long, default_value_t = 100)]
        samples: usize,
        /// Write the curves to this CSV file.
        #[arg(long, value_name = "FILE")]
        csv: Option<PathBuf>,
    },
}

fn load(args: &ModelArgs) -> Result<Config> {
    let base = match &args.config {
        Some(p) => Config::load(p)?,
        None => Config::default(),
    };
    base.with_overrides(&args.sets)
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Config { model } => {
            let cfg = load(&model)?;
            cfg.validate()?;
            print!("{}", cfg.to_documented_toml());
        }
        Command::Static { model } => {
            let g = Gearbox::new(&load(&model)?)?;
            let r = g.statics()?;
            if model.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&r).expect("serialisable")
                );
            } else {
                print!("{}", report::statics_table(&g, &r));
            }
        }
        Command::Modes {
            model,
            count,
            shapes,
        } => {
            let g = Gearbox::new(&load(&model)?)?;
            let mut r = g.modes()?;
            if count > 0 {
                r.modes.truncate(count);
            }
            if let Some(p) = shapes {
                report::write_atomic(&p, &report::mode_shapes_csv(&g, &r))?;
            }
            if model.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&r).expect("serialisable")
                );
            } else {
                print!("{}", report::modes_table(&g, &r));
            }
        }
        Command::Simulate {
            model,
            run,
            csv,
            plot,
        } => {
            let g = Gearbox::new(&run.apply(load(&model)?))?;
            let bar = report::progress_bar(!model.json, "simulate");
            let tick = |f: f64| bar.set_position((f * 100.0) as u64);
            let r = gearbox::dynamics::run(
                &g,
                &gearbox::dynamics::RunOptions::from_config(&g),
                Some(&tick),
            )?;
            bar.finish_and_clear();
            if let Some(p) = csv {
                let names: Vec<String> =
                    g.assembly.bearings.iter().map(|b| b.name.clone()).collect();
                report::write_atomic(&p, &r.histories.to_csv(&names, 1))?;
            }
            if let Some(dir) = plot {
                report::simulation_plots(&g, &r, &dir)?;
            }
            if model.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&r).expect("serialisable")
                );
            } else {
                print!("{}", report::simulation_table(&g, &r));
            }
        }
        Command::Ste {
            model,
            samples,
            csv,
        } => {
            let g = Gearbox::new(&load(&model)?)?;
            let curves = vec![g.ste(0, samples)?, g.ste(1, samples)?];
            if let Some(p) = csv {
                report::write_atomic(&p, &report::ste_csv(&curves))?;
            }
            if model.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&curves).expect("serialisable")
                );
            } else {
                print!("{}", report::ste_table(&curves));
            }
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let kind = match e {
                Error::InvalidParameter { .. } => "invalid parameter",
                Error::Config(_) => "configuration error",
                Error::Numerical(_) => "numerical failure",
                Error::Io { .. } => "file error",
            };
            eprintln!("gearbox: {kind}: {e}");
            ExitCode::from(2)
        }
    }
}
