//! The schematics of the example systems: each `systems/<name>.toml` has its drawing committed
//! as `systems/<name>.svg` (and `.png` where the PNG is under 100 kB), regenerated here and
//! compared, so that they cannot go stale (`GEARBOX_BLESS=1 cargo test --test schematic`
//! writes them); each drawing names every item of its file, is well-formed XML and has no
//! two texts on top of each other; docs/systems.md shows each. `gearbox schematic` writes both
//! files, and refuses an unwritable directory with one line and exit code 2.

use gearbox::config::Config;
use gearbox::schematic::Schematic;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Largest PNG committed beside its SVG (bytes).
const PNG_LIMIT: usize = 100_000;

fn systems() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("systems");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 8, "{files:?}");
    files
}

fn config_of(path: &Path) -> Config {
    let text = std::fs::read_to_string(path).unwrap();
    gearbox::fmu::system::parse(&text, &path.display().to_string())
        .unwrap()
        .config
}

/// The texts of the `<text>` elements of `svg`, unescaped.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text ")
        .skip(1)
        .map(|t| {
            let body = &t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()];
            body.replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&quot;", "\"")
                .replace("&amp;", "&")
        })
        .collect()
}

#[test]
fn every_example_has_its_schematic_committed_and_current() {
    let bless = std::env::var_os("GEARBOX_BLESS").is_some();
    for path in systems() {
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let drawing = Schematic::of_config(&config_of(&path)).unwrap();
        let svg = drawing.svg();
        let png = gearbox::plot::svg_to_png(&svg).unwrap();
        let svg_path = path.with_extension("svg");
        let png_path = path.with_extension("png");
        if bless {
            std::fs::write(&svg_path, &svg).unwrap();
            if png.len() < PNG_LIMIT {
                std::fs::write(&png_path, &png).unwrap();
            } else if png_path.exists() {
                std::fs::remove_file(&png_path).unwrap();
            }
        }
        let committed = std::fs::read_to_string(&svg_path).unwrap_or_default();
        assert!(
            committed == svg,
            "{} is not the drawing of {stem}.toml: GEARBOX_BLESS=1 cargo test --test schematic",
            svg_path.display()
        );
        assert_eq!(
            png_path.exists(),
            png.len() < PNG_LIMIT,
            "{stem}: a PNG of {} bytes is committed only under {PNG_LIMIT} bytes",
            png.len()
        );
        if png_path.exists() {
            assert!(
                std::fs::read(&png_path).unwrap() == png,
                "{} is not the PNG of {stem}.svg: GEARBOX_BLESS=1 cargo test --test schematic",
                png_path.display()
            );
        }
    }
}

#[test]
fn the_systems_page_shows_every_schematic() {
    let page =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/systems.md"))
            .unwrap();
    for path in systems() {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let picture = format!("![{name}](../systems/{})", name.replace(".toml", ".svg"));
        assert!(page.contains(&picture), "docs/systems.md lacks {picture}");
    }
}

#[test]
fn every_drawing_names_every_item_of_its_file_and_no_texts_overlap() {
    for path in systems() {
        let config = config_of(&path);
        let items = config.items();
        let names: Vec<&str> = items
            .shafts
            .iter()
            .map(|x| x.name.as_str())
            .chain(items.gears.iter().map(|x| x.name.as_str()))
            .chain(items.meshes.iter().map(|x| x.name.as_str()))
            .chain(items.bearings.iter().map(|x| x.name.as_str()))
            .chain(items.couplings.iter().map(|x| x.name.as_str()))
            .collect();
        let (svg, placed) = Schematic::of_config(&config).unwrap().drawing();
        let texts = texts(&svg);
        for name in &names {
            assert!(
                texts
                    .iter()
                    .any(|t| t == name || t.starts_with(&format!("{name} ("))),
                "{}: no label {name:?}",
                path.display()
            );
        }
        // the end view names each shaft a second time, with its sense
        for s in &items.shafts {
            let end = [format!("{} (+)", s.name), format!("{} (-)", s.name)];
            assert!(
                texts.iter().any(|t| end.contains(t)),
                "{}: {} in both views",
                path.display(),
                s.name
            );
        }
        assert_eq!(placed.len(), texts.len(), "{}", path.display());
        for (i, a) in placed.iter().enumerate() {
            for b in &placed[..i] {
                assert!(
                    !a.bounds.overlaps(&b.bounds),
                    "{}: {:?} overlaps {:?}",
                    path.display(),
                    a.text,
                    b.text
                );
            }
        }
        // well-formed XML
        let mut r = quick_xml::Reader::from_str(&svg);
        let mut depth = 0i32;
        loop {
            match r.read_event() {
                Ok(quick_xml::events::Event::Start(_)) => depth += 1,
                Ok(quick_xml::events::Event::End(_)) => depth -= 1,
                Ok(quick_xml::events::Event::Eof) => break,
                Ok(_) => {}
                Err(e) => panic!("{}: {e}", path.display()),
            }
        }
        assert_eq!(depth, 0);
    }
}

#[test]
fn the_side_view_stacks_the_shafts_in_power_flow_order() {
    // coupled.toml: motor -> (coupling) -> input -> (mesh) -> output, one row each, downward
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("systems/coupled.toml");
    let (svg, placed) = Schematic::of_config(&config_of(&path)).unwrap().drawing();
    let row = |name: &str| {
        placed
            .iter()
            .find(|p| p.text.starts_with(&format!("{name} (")) && p.text.contains("elements"))
            .unwrap_or_else(|| panic!("{name}"))
            .bounds
            .y0
    };
    assert!(row("motor") < row("input") && row("input") < row("output"));
    assert!(texts(&svg).iter().any(|t| t == "coupling"));
}

fn gearbox(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gearbox"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn the_command_writes_svg_and_png_and_refuses_an_unwritable_directory() {
    let dir = std::env::temp_dir().join(format!("gearbox-schematic-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = dir.join("drawings");
    let (code, stdout, stderr) = gearbox(&[
        "schematic",
        "--config",
        "systems/idler.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    let svg = std::fs::read_to_string(out.join("idler.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains(">idler_gear ("));
    let png = std::fs::read(out.join("idler.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    assert_eq!(stdout.lines().count(), 2, "{stdout}");
    // a file where the directory should be: one line, exit code 2, nothing written
    let blocker = dir.join("file");
    std::fs::write(&blocker, "x").unwrap();
    let bad = blocker.join("sub");
    let (code, stdout, stderr) = gearbox(&["schematic", "--out", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(stdout.is_empty());
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("file error") && stderr.contains("sub"),
        "{stderr}"
    );
    assert!(!bad.exists());
    // the PNG's place taken by a directory: neither file is left
    std::fs::create_dir_all(dir.join("taken").join("paper.png")).unwrap();
    let (code, _, stderr) = gearbox(&["schematic", "--out", dir.join("taken").to_str().unwrap()]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("paper.png"), "{stderr}");
    assert!(!dir.join("taken").join("paper.svg").exists());
    // bad input: the key, its value and the rule
    let (code, _, stderr) = gearbox(&[
        "schematic",
        "--set",
        "shaft.input.length_m=-1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(stderr.contains("shaft.input.length_m"), "{stderr}");
    assert!(!out.join("paper.svg").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
