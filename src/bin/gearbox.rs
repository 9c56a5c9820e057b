//! `gearbox`: command-line analyses of the two-stage spur gear transmission.

use clap::Parser;
use cli::{Cli, Command, ModelArgs, RunArgs};
use gearbox::config::Config;
use gearbox::error::{Error, Result};
use gearbox::gearbox::Gearbox;
use gearbox::report;
use std::path::PathBuf;
use std::process::ExitCode;

#[path = "gearbox/bench.rs"]
mod bench;
#[path = "gearbox/cli.rs"]
mod cli;
#[path = "gearbox/lte.rs"]
mod lte;
#[path = "gearbox/simulate.rs"]
mod simulate;

fn out_dir(o: &Option<PathBuf>, name: &str) -> PathBuf {
    o.clone()
        .unwrap_or_else(|| gearbox::studies::default_out(name))
}

fn print_json<T: serde::Serialize>(v: &T) {
    println!("{}", serde_json::to_string_pretty(v).expect("serialisable"));
}

/// Transient and record of the single-run studies from --discard / --duration (defaults
/// 0.2 s and 1.0 s recorded).
fn window(run: &RunArgs, default_record: f64) -> (f64, f64) {
    let tr = run.discard.unwrap_or(0.2);
    let rec = run.duration.map(|d| d - tr).unwrap_or(default_record);
    (tr, rec.max(0.01))
}

/// True when `key` is written in the `--config` file or a `--set` (under its configuration
/// key or its FMU name).
fn written(args: &ModelArgs, key: &str) -> bool {
    let in_sets = args.sets.iter().any(|s| {
        s.split_once('=').is_some_and(|(k, _)| {
            let k = k.trim();
            k == key || gearbox::config::names::config_key_of(k).is_some_and(|c| c == key)
        })
    });
    let in_file = args.config.as_ref().is_some_and(|p| {
        std::fs::read_to_string(p)
            .ok()
            .is_some_and(|t| gearbox::config::overrides::line_of(&t, key).is_some())
    });
    in_sets || in_file
}

/// The configuration of a system file (its own keys `name` and `description` set aside).
fn load_file(p: &std::path::Path) -> Result<Config> {
    let text = std::fs::read_to_string(p).map_err(|e| Error::Io {
        path: p.display().to_string(),
        message: e.to_string(),
    })?;
    Ok(gearbox::fmu::system::parse(&text, &p.display().to_string())?.config)
}

/// The configuration of `args`: a system file or the paper layout.
fn load_any(args: &ModelArgs) -> Result<Config> {
    let base = match &args.config {
        Some(p) => load_file(p)?,
        None => Config::default(),
    };
    base.with_overrides(&args.sets)
}

/// Warns once (stderr) when the stresses exceed the allowables.
fn warn_strength(c: &gearbox::strength::StrengthCheck) {
    if let Some(w) = &c.warning {
        eprintln!("gearbox: warning: {w}");
    }
}

/// `gearbox fmu`: both archives of the system file `config` into `out`.
fn fmu(
    config: &std::path::Path,
    out: &std::path::Path,
    lib: Option<PathBuf>,
    binary: &[String],
) -> Result<()> {
    use gearbox::fmi::archive::platform;
    let text = std::fs::read_to_string(config).map_err(|e| Error::Io {
        path: config.display().to_string(),
        message: e.to_string(),
    })?;
    let stem = config
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let sys = gearbox::fmu::system::from_text(&text, &config.display().to_string(), &stem)?;
    let lib = match lib {
        Some(l) => l,
        None => std::env::current_exe()
            .ok()
            .and_then(|p| p.parent().map(|d| d.join(gearbox::fmu::package::LIB)))
            .unwrap_or_else(|| PathBuf::from(gearbox::fmu::package::LIB)),
    };
    let mut libs = vec![(platform("linux64").map_err(Error::Config)?, lib)];
    for b in binary {
        let (folder, path) = b.split_once('=').ok_or_else(|| {
            Error::invalid("--binary", b, "must be PLATFORM=PATH, e.g. win64=Model.dll")
        })?;
        let p = platform(folder).map_err(|e| Error::invalid("--binary", b, e))?;
        if p.folder == "linux64" {
            return Err(Error::invalid(
                "--binary",
                b,
                "the linux64 library is given with --lib",
            ));
        }
        libs.push((p, PathBuf::from(path)));
    }
    let paths =
        gearbox::fmu::package::write_both(sys, "gearbox fmu", &libs, out).map_err(Error::Config)?;
    for p in paths {
        println!("{}", p.display());
    }
    Ok(())
}

/// The configuration of `args` for the dynamics and the studies: any system file (what the
/// time simulation does not take yet, and the studies that need the paper's layout, refuse
/// it with the reason).
fn load(args: &ModelArgs) -> Result<Config> {
    load_any(args)
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Config {
            model,
            names,
            items,
        } => {
            let cfg = load_any(&model)?;
            cfg.validate()?;
            if cfg.has_items() {
                // the train's rules, so that a bad file fails here too
                cfg.items().build(&cfg, None)?;
            }
            if items || cfg.has_items() {
                print!("{}", cfg.to_items_toml());
            } else if names {
                print!("{}", gearbox::config::names::mapping_markdown());
            } else {
                print!("{}", cfg.to_documented_toml());
            }
        }
        Command::Static { model } => {
            use gearbox::strength;
            let g = Gearbox::new(&load_any(&model)?)?;
            let r = g.statics()?;
            let st = strength::check_train(&g, &r.mesh_forces_n, strength::CASE_HARDENED_MQ)?;
            warn_strength(&st);
            if model.json {
                let mut v = serde_json::to_value(&r).expect("serialisable");
                v["tooth_stresses"] = serde_json::to_value(&st).expect("serialisable");
                v["strength_warning"] = serde_json::to_value(&st.warning).expect("serialisable");
                println!(
                    "{}",
                    serde_json::to_string_pretty(&v).expect("serialisable")
                );
            } else {
                if g.config.has_items() {
                    print!("{}", gearbox::train_report::statics_table(&g, &r));
                } else {
                    print!("{}", report::statics_table(&g, &r));
                }
                print!("\n{}", strength::table(&st));
            }
        }
        Command::Modes {
            model,
            count,
            shapes,
            plot,
            plot_count,
        } => {
            if plot.is_some() && plot_count == 0 {
                return Err(Error::invalid(
                    "--plot-count",
                    plot_count,
                    "modes plotted with --plot: must be >= 1",
                ));
            }
            let g = Gearbox::new(&load_any(&model)?)?;
            let mut r = g.modes()?;
            if count > 0 {
                r.modes.truncate(count);
            }
            if let Some(p) = shapes {
                report::write_atomic(&p, &report::mode_shapes_csv(&g, &r))?;
            }
            if let Some(dir) = plot {
                let mut first = r.clone();
                first.modes.truncate(plot_count);
                gearbox::shape_plots::write(&g, &first, &dir)?;
            }
            if model.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&r).expect("serialisable")
                );
            } else {
                if g.config.has_items() {
                    print!("{}", gearbox::train_report::modes_table(&g, &r));
                } else {
                    print!("{}", report::modes_table(&g, &r));
                }
            }
        }
        Command::Simulate {
            model,
            run,
            csv,
            plot,
            inputs,
            hold,
            set_at,
            output_interval,
            paper,
        } => {
            let cfg = run.apply(load(&model)?);
            // a configuration the run refuses gets its error from the run
            if let Ok(st) =
                gearbox::strength::check_configured_load(&cfg, gearbox::strength::CASE_HARDENED_MQ)
            {
                warn_strength(&st);
            }
            let set_at = set_at
                .iter()
                .map(|a| gearbox::dynamics::ParameterChange::parse(a))
                .collect::<gearbox::error::Result<Vec<_>>>()?;
            let boundary_written = written(&model, "boundary.torsion");
            simulate::simulate(
                cfg,
                simulate::SimulateArgs {
                    json: model.json,
                    csv,
                    plot,
                    inputs,
                    hold,
                    set_at,
                    output_interval,
                    paper,
                    boundary_written,
                },
            )?;
        }
        Command::Spectrum {
            model,
            run,
            signal,
            peaks,
            f_max,
            out,
        } => {
            use gearbox::studies::{spectra, Signal};
            if !(f_max.is_finite() && f_max > 0.0) {
                return Err(Error::invalid(
                    "--f-max",
                    f_max,
                    "upper frequency (Hz): must be finite and > 0",
                ));
            }
            if peaks == 0 {
                return Err(Error::invalid(
                    "--peaks",
                    peaks,
                    "peaks listed: must be >= 1",
                ));
            }
            let g = Gearbox::new(&run.apply(load(&model)?))?;
            let sig = Signal::parse(&signal, &g)?;
            let (tr, rec) = window(&run, 1.0);
            let bar = report::progress_bar(!model.json, "spectrum");
            let tick = |f: f64| bar.set_position((f * 100.0) as u64);
            let (_, a) = spectra::run_spectrum(
                &g,
                &spectra::SpectrumOptions {
                    signal: sig,
                    transient_s: tr,
                    record_s: rec,
                    peaks,
                    f_max_hz: f_max,
                },
                Some(&tick),
            )?;
            bar.finish_and_clear();
            spectra::plots(&a, &out_dir(&out, "spectrum"))?;
            if model.json {
                print_json(&a)
            } else {
                print!("{}", spectra::table(&a))
            }
        }
        Command::Sweep { model, sweep, out } => {
            use gearbox::studies::sweep as sw;
            let o = sweep.options();
            o.validate()?;
            let cfg = sweep.apply(load(&model)?);
            let bar = report::progress_bar(!model.json, "sweep");
            let tick = |d: usize, n: usize| bar.set_position((100 * d / n.max(1)) as u64);
            let r = sw::sweep(&cfg, &o, Some(&tick))?;
            bar.finish_and_clear();
            sw::plots(&r, &out_dir(&out, "sweep"), "")?;
            if model.json {
                print_json(&r)
            } else {
                print!("{}", sw::table(&r))
            }
        }
        Command::Stiffness {
            model,
            sweep,
            no_sweep,
            out,
        } => {
            use gearbox::studies::stiffness as st;
            let cfg = sweep.apply(load(&model)?);
            let o = sweep.options();
            if !no_sweep {
                o.validate()?;
            }
            let bar = report::progress_bar(!model.json, "stiffness sweeps");
            let tick = |d: usize, n: usize| bar.set_position((100 * d / n.max(1)) as u64);
            let r = st::study(
                &cfg,
                &st::FACTORS,
                if no_sweep { None } else { Some(&o) },
                Some(&tick),
            )?;
            bar.finish_and_clear();
            st::plots(&r, &out_dir(&out, "stiffness"))?;
            if model.json {
                print_json(&r)
            } else {
                print!("{}", st::table(&r))
            }
        }
        Command::Rigid { model, run, out } => {
            use gearbox::studies::rigid;
            let cfg = run.apply(load(&model)?);
            let (tr, rec) = window(&run, 0.5);
            let r = rigid::study(&cfg, tr, rec)?;
            let f2 = Gearbox::new(&cfg)?.mesh_frequencies_hz(cfg.load.input_speed_rpm)[1];
            rigid::plots(&r, &out_dir(&out, "rigid"), 5.0 / f2)?;
            if model.json {
                print_json(&r)
            } else {
                print!("{}", rigid::table(&r))
            }
        }
        Command::BearingVariation { model, run, out } => {
            use gearbox::studies::bearing;
            let cfg = run.apply(load(&model)?);
            let (tr, rec) = window(&run, 2.0);
            let r = bearing::study(&cfg, &bearing::default_signals, tr, rec, 2000.0)?;
            bearing::plots(&r, &out_dir(&out, "bearing-variation"))?;
            if model.json {
                print_json(&r)
            } else {
                print!("{}", bearing::table(&r))
            }
        }
        Command::Phase {
            model,
            run,
            meshes,
            no_dynamics,
            out,
        } => {
            use gearbox::studies::phase;
            let cfg = run.apply(load(&model)?);
            let w = window(&run, 0.5);
            let dynamics = if no_dynamics { None } else { Some(w) };
            let r = match (&meshes, cfg.has_items()) {
                (None, false) => phase::study(&cfg, &phase::angles(), dynamics)?,
                (Some(m), false) if m == "stage1,stage2" => {
                    phase::study(&cfg, &phase::angles(), dynamics)?
                }
                (Some(m), false) => {
                    return Err(Error::invalid(
                        "--meshes",
                        m,
                        "the paper layout's file has the meshes stage1,stage2 (another pair needs a system file of items)",
                    ))
                }
                (None, true) => {
                    return Err(Error::invalid(
                        "--meshes",
                        "(not given)",
                        "a system file needs the two meshes on one shaft, e.g. --meshes stage1,stage2",
                    ))
                }
                (Some(m), true) => {
                    let parts: Vec<&str> = m.split(',').map(str::trim).collect();
                    let [a, b] = parts[..] else {
                        return Err(Error::invalid(
                            "--meshes",
                            m,
                            "two mesh names separated by a comma, e.g. stage1,stage2",
                        ));
                    };
                    phase::study_meshes(&cfg, [a, b], &phase::angles(), dynamics)?
                }
            };
            phase::plots(&r, &out_dir(&out, "phase"))?;
            if model.json {
                print_json(&r)
            } else {
                print!("{}", phase::table(&r))
            }
        }
        Command::Mounting {
            model,
            gear,
            positions,
            distance,
            out,
        } => {
            use gearbox::studies::mounting;
            let cfg = load(&model)?;
            if let Some(g) = gear {
                let l = if positions.is_empty() {
                    mounting::named::default_fractions()
                } else {
                    positions
                };
                let r = mounting::named::study(&cfg, &g, &l)?;
                mounting::named::plots(&r, &out_dir(&out, "mounting"))?;
                if model.json {
                    print_json(&r)
                } else {
                    print!("{}", mounting::named::table(&r))
                }
                return Ok(());
            }
            if !positions.is_empty() {
                return Err(Error::invalid(
                    "--positions",
                    format!("{positions:?}"),
                    "positions of the gear named by --gear: give --gear NAME",
                ));
            }
            if cfg.has_items() {
                return Err(Error::invalid(
                    "--gear",
                    "(not given)",
                    "a system file needs the gear to move, e.g. --gear pinion2",
                ));
            }
            let r = mounting::study(&cfg, distance)?;
            mounting::plots(&r, &out_dir(&out, "mounting"))?;
            if model.json {
                print_json(&r)
            } else {
                print!("{}", mounting::table(&r))
            }
        }
        Command::Paper { model, step, out } => {
            use gearbox::studies::paper;
            let mut o = paper::PaperOptions::default();
            o.sweep.step_rpm = step;
            o.sweep.validate()?;
            let cfg = load(&model)?;
            let dir = out_dir(&out, "paper");
            let quiet = model.json;
            let t0 = std::time::Instant::now();
            let say = move |m: &str| {
                if !quiet {
                    eprintln!("[{:7.1} s] {m}", t0.elapsed().as_secs_f64())
                }
            };
            let r = paper::report(&cfg, &dir, &o, &say)?;
            if model.json {
                print_json(&r)
            } else {
                println!(
                    "wrote {} ({:.1} s)",
                    dir.join("report.md").display(),
                    r.wall_time_s
                );
            }
        }
        Command::Schematic { model, out } => {
            let stem = model
                .config
                .as_ref()
                .and_then(|p| p.file_stem())
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "paper".into());
            let drawing = gearbox::schematic::Schematic::of_config(&load_any(&model)?)?;
            let paths = drawing.write(&out, &stem)?;
            if model.json {
                print_json(&serde_json::json!({
                    "svg": paths[0].display().to_string(),
                    "png": paths[1].display().to_string(),
                    "items": drawing.names(),
                }));
            } else {
                for p in paths {
                    println!("{}", p.display());
                }
            }
        }
        Command::Fmu {
            config,
            out,
            lib,
            binary,
        } => fmu(&config, &out, lib, &binary)?,
        Command::Bench {
            json,
            config,
            repeats,
            steps,
            no_sweep,
            memory_durations,
        } => {
            let command = std::env::args().collect::<Vec<_>>().join(" ");
            if repeats == 0 {
                return Err(Error::invalid("--repeats", repeats, "must be >= 1"));
            }
            let max_d = gearbox::config::validate::MAX_DURATION_S;
            if let Some(d) = memory_durations
                .iter()
                .find(|d| !(d.is_finite() && **d > 0.0 && **d <= max_d))
            {
                return Err(Error::invalid(
                    "--memory-durations",
                    d,
                    format!("simulated durations (s): must be finite, > 0 and <= {max_d:e}"),
                ));
            }
            if steps < 100 {
                return Err(Error::invalid(
                    "--steps",
                    steps,
                    "Newmark steps per repetition: must be >= 100",
                ));
            }
            let opts = bench::BenchOptions {
                repeats,
                steps,
                sweep: !no_sweep,
                memory_durations_s: [memory_durations[0], memory_durations[1]],
            };
            let train = match &config {
                Some(p) => Some((p.display().to_string(), Gearbox::new(&load_file(p)?)?)),
                None => None,
            };
            let r = bench::run(opts, command, train)?;
            if json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&r).expect("serialisable")
                );
            } else {
                print!("{}", bench::table(&r));
            }
        }
        Command::Runup {
            model,
            from,
            to,
            duration,
            orders,
            plot,
        } => {
            use gearbox::studies::runup;
            if !(1..=20).contains(&orders) {
                return Err(Error::invalid(
                    "--orders",
                    orders,
                    "mesh harmonics tracked per stage: must be in 1..=20",
                ));
            }
            let cfg = load(&model)?;
            let bar = report::progress_bar(!model.json, "run-up");
            let tick = |f: f64| bar.set_position((f * 100.0) as u64);
            let o = runup::RunupOptions {
                from_rpm: from,
                to_rpm: to,
                duration_s: duration,
                orders,
                ..Default::default()
            };
            let r = runup::runup(&cfg, &o, Some(&tick))?;
            bar.finish_and_clear();
            if let Some(dir) = plot {
                runup::plots(&r, &dir)?;
            }
            if model.json {
                print_json(&r)
            } else {
                print!("{}", runup::table(&r))
            }
        }
        Command::Lte { model, args } => {
            let cfg = load(&model)?;
            cfg.validate()?;
            lte::lte(&cfg, &args, model.json)?
        }
        Command::Harris { model, args } => {
            let dir = out_dir(&args.out, "harris");
            let cfg = load(&model)?;
            cfg.validate()?;
            lte::harris(&cfg, &args, model.json, dir)?
        }
        Command::ReliefDlf { model, step, plot } => {
            use gearbox::studies::relief_dlf;
            if !(step.is_finite() && step > 0.0) {
                return Err(Error::invalid(
                    "--step",
                    step,
                    "speed step (rpm): must be finite and > 0",
                ));
            }
            let cfg = load(&model)?;
            // the plot folder before the sweeps (tens of seconds): an unwritable one fails first
            let dir = out_dir(&plot, "relief_dlf");
            std::fs::create_dir_all(&dir).map_err(|e| gearbox::error::Error::Io {
                path: dir.display().to_string(),
                message: e.to_string(),
            })?;
            let r = relief_dlf::relief_dlf(
                &cfg,
                &relief_dlf::ReliefDlfOptions {
                    sweep_step_rpm: step,
                    ..Default::default()
                },
            )?;
            relief_dlf::plot(&r, &dir)?;
            if model.json {
                print_json(&r)
            } else {
                print!("{}", relief_dlf::table(&r))
            }
        }
        Command::Ste {
            model,
            mesh,
            stage,
            samples,
            csv,
        } => {
            if samples < 2 {
                return Err(Error::invalid(
                    "--samples",
                    samples,
                    "positions per mesh cycle: must be >= 2",
                ));
            }
            let g = Gearbox::new(&load(&model)?)?;
            let which: Vec<usize> = match (&mesh, stage) {
                (Some(name), _) => vec![g.mesh_index("--mesh", name)?],
                (None, Some(n)) => {
                    if n == 0 || n > g.train.meshes.len() {
                        return Err(Error::invalid(
                            "--stage",
                            n,
                            format!(
                                "must be 1 to {} (a mesh of the train)",
                                g.train.meshes.len()
                            ),
                        ));
                    }
                    vec![n - 1]
                }
                (None, None) => (0..g.train.meshes.len()).collect(),
            };
            let curves = which
                .into_iter()
                .map(|i| g.ste(i, samples))
                .collect::<Result<Vec<_>>>()?;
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

/// An invalid parameter that was written in the `--config` file (and not overridden by a
/// `--set`) gets the file and line appended to its rule.
fn locate(e: Error) -> Error {
    let Error::InvalidParameter { key, value, rule } = e else {
        return e;
    };
    let args: Vec<String> = std::env::args().collect();
    let mut file = None;
    let mut set_keys = Vec::new();
    for (i, a) in args.iter().enumerate() {
        let next = || args.get(i + 1).cloned();
        match a.as_str() {
            "--config" => file = next(),
            "--set" => set_keys.extend(next()),
            _ => {
                if let Some(p) = a.strip_prefix("--config=") {
                    file = Some(p.to_string());
                } else if let Some(s) = a.strip_prefix("--set=") {
                    set_keys.push(s.to_string());
                }
            }
        }
    }
    let overridden = set_keys
        .iter()
        .any(|s| s.split_once('=').is_some_and(|(k, _)| k.trim() == key));
    let line = file.as_ref().filter(|_| !overridden).and_then(|f| {
        let text = std::fs::read_to_string(f).ok()?;
        Some((f, gearbox::config::overrides::line_of(&text, &key)?))
    });
    let rule = match line {
        Some((f, n)) => format!("{rule} ({f} line {n})"),
        None => rule,
    };
    // a key that a run option sets: name the option when it was given
    let flag = [
        ("load.input_speed_rpm", "--speed-rpm"),
        ("load.output_torque_n_m", "--output-torque"),
        ("simulation.duration_s", "--duration"),
        ("simulation.discard_s", "--discard"),
    ]
    .iter()
    .find(|(k, _)| *k == key)
    .map(|(_, f)| *f)
    .filter(|f| {
        args.iter()
            .any(|a| a == f || a.starts_with(&format!("{f}=")))
    });
    let rule = match flag {
        Some(f) => format!("{rule} (set by {f})"),
        None => rule,
    };
    Error::InvalidParameter { key, value, rule }
}

fn main() -> ExitCode {
    match run(Cli::parse()).map_err(locate) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // configuration and numerical errors name their kind in their own text
            let kind = match e {
                Error::InvalidParameter { .. } => "invalid parameter: ",
                Error::Io { .. } => "file error: ",
                Error::Config(_) | Error::Numerical(_) | Error::Unbounded(_) => "",
            };
            eprintln!("gearbox: {kind}{e}");
            ExitCode::from(2)
        }
    }
}
