//! Every script in `examples/` runs with exit status 0, and every figure among them renders a
//! non-empty picture of the size it asks for.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The figure examples and the `size(w, h)` each one asks for.
const FIGURES: &[(&str, u32, u32)] = &[
    ("helicoid", 500, 500),
    ("plucker_conoid", 500, 500),
    ("plucker_conoid_colored", 500, 500),
    ("line_screw", 500, 500),
    ("nontrivial_line", 500, 500),
    ("dual_angle", 500, 500),
    ("sclerp", 500, 500),
    ("tutorial_helix", 300, 300),
    ("labels", 460, 240),
    ("arrows", 460, 230),
    ("arrows3", 300, 300),
    ("hidden_lines", 400, 300),
    ("shapes", 460, 230),
    ("kinematics", 400, 400),
    ("robot_arm", 500, 500),
    ("graph_derivative", 400, 240),
    ("graph_axes", 400, 260),
    ("graph_log", 360, 240),
    ("ticked_axes", 400, 320),
];

/// The animated examples and how many frames each writes to NAME.gif.
const ANIMATIONS: &[(&str, usize)] = &[("helicoid_animation", 30)];

/// The number of frames of a GIF and whether they all have the image's size.
fn gif_frames(path: &Path) -> (usize, bool) {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options
        .read_info(std::fs::File::open(path).unwrap())
        .unwrap();
    let size = (decoder.width(), decoder.height());
    let (mut n, mut same) = (0, true);
    while let Some(f) = decoder.read_next_frame().unwrap() {
        n += 1;
        same &= (f.width, f.height) == size;
    }
    (n, same)
}

fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples")
}

fn all_examples() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(examples_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "dq"))
        .collect();
    v.sort();
    v
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap().to_string_lossy().into_owned()
}

fn figure(name: &str) -> Option<(u32, u32)> {
    FIGURES
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|&(_, w, h)| (w, h))
}

/// A fresh, empty directory under Cargo's per-target scratch space.
fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("examples-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Width and height from a PNG's IHDR chunk (bytes 16..24, big-endian).
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(bytes.len() > 24, "too short for a PNG");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "the first chunk is not IHDR");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    (w, h)
}

/// `size(w, h)` fits the picture into w × h bp keeping its aspect ratio: one side is exact,
/// the other no larger; the PNG has the default pixels per bp (the examples set no `render`).
fn fits(got: (u32, u32), want: (u32, u32)) -> bool {
    let k = dq::render::DEFAULT_PX_PER_BP as u32;
    let want = (want.0 * k, want.1 * k);
    got.0 <= want.0 && got.1 <= want.1 && (got.0 == want.0 || got.1 == want.1)
}

#[test]
fn the_figure_table_lists_only_existing_examples() {
    let names: Vec<String> = all_examples().iter().map(|p| stem(p)).collect();
    for (n, _, _) in FIGURES {
        assert!(names.iter().any(|x| x == n), "examples/{n}.dq is missing");
    }
    assert!(names.len() >= FIGURES.len() + 2, "{names:?}");
}

#[test]
fn every_example_runs_with_the_binary_and_writes_its_picture_here() {
    for path in all_examples() {
        let name = stem(&path);
        let dir = scratch(&name);
        let out = Command::new(env!("CARGO_BIN_EXE_dq"))
            .arg(&path)
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "examples/{name}.dq exited with {:?}\n{}",
            out.status.code(),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            out.stderr.is_empty(),
            "examples/{name}.dq wrote to stderr:\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let png = dir.join(format!("{name}.png"));
        match figure(&name) {
            Some(want) => {
                let bytes = std::fs::read(&png)
                    .unwrap_or_else(|e| panic!("examples/{name}.dq wrote no {name}.png: {e}"));
                let got = png_size(&bytes);
                assert!(fits(got, want), "{name}.png is {got:?}, asked {want:?}");
            }
            None => assert!(!png.exists(), "examples/{name}.dq drew a picture"),
        }
        let gif = dir.join(format!("{name}.gif"));
        match ANIMATIONS.iter().find(|(n, _)| *n == name) {
            Some(&(_, frames)) => assert_eq!(gif_frames(&gif), (frames, true), "{name}.gif"),
            None => assert!(!gif.exists(), "examples/{name}.dq wrote a movie"),
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn figures_render_in_process_with_ink() {
    for &(name, w, h) in FIGURES {
        let path = examples_dir().join(format!("{name}.dq"));
        let mut interp = dq::Interpreter::new();
        interp.capture_output();
        if let Err(d) = interp.run_path(&path) {
            panic!("examples/{name}.dq failed:\n{}", interp.render(&d, false));
        }
        let pixmap = interp.picture().render().unwrap();
        let got = (pixmap.width(), pixmap.height());
        assert!(fits(got, (w, h)), "{name}: {got:?}, asked ({w}, {h})");
        let total = pixmap.pixels().len();
        let inked = pixmap
            .pixels()
            .iter()
            .filter(|p| {
                let c = p.demultiply();
                c.red() < 250 || c.green() < 250 || c.blue() < 250
            })
            .count();
        // A real figure covers more than a sliver of its canvas.
        assert!(
            inked * 100 > total,
            "{name}: only {inked} of {total} pixels are not white"
        );
    }
}

#[test]
fn the_computing_examples_print_what_the_docs_say() {
    let run = |name: &str| {
        let mut interp = dq::Interpreter::new();
        interp.capture_output();
        let path = examples_dir().join(format!("{name}.dq"));
        if let Err(d) = interp.run_path(&path) {
            panic!("examples/{name}.dq failed:\n{}", interp.render(&d, false));
        }
        interp.take_output()
    };
    let first = run("first");
    assert!(
        first.contains("through (0,0,1) along (0,0.9999999999999998,0)"),
        "{first}"
    );
    let dual = run("dual_numbers");
    assert!(dual.contains("z1 z2   = 3+10ε"), "{dual}");
    assert!(dual.contains("diff    = 0.9873281197977843"), "{dual}");
    let helicoid = run("helicoid");
    assert!(
        helicoid.contains("P1 at (1.0000000000000058,6.800116025829144e-16,3.1415926535897998)"),
        "{helicoid}"
    );
}

#[test]
fn the_gallery_shows_each_figure_script_as_it_is() {
    // The gallery, or (graph's figures) the page on graphs.
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
    let gallery = std::fs::read_to_string(docs.join("gallery.md")).unwrap()
        + &std::fs::read_to_string(docs.join("graphs.md")).unwrap();
    let pictures = FIGURES.iter().map(|(name, _, _)| (*name, "png"));
    for (name, ext) in pictures.chain(ANIMATIONS.iter().map(|(name, _)| (*name, "gif"))) {
        let script = std::fs::read_to_string(examples_dir().join(format!("{name}.dq"))).unwrap();
        assert!(
            gallery.contains(script.trim_end()),
            "docs/gallery.md (or graphs.md) does not show the current examples/{name}.dq"
        );
        assert!(
            gallery.contains(&format!("images/{name}.{ext}")),
            "docs/gallery.md (or graphs.md) does not show images/{name}.{ext}"
        );
    }
}

#[test]
fn a_figure_written_as_svg_has_the_size_of_its_png() {
    let dir = scratch("svg");
    let script = examples_dir().join("helicoid.dq");
    let run = |out: &str| {
        let o = Command::new(env!("CARGO_BIN_EXE_dq"))
            .arg(&script)
            .args(["-o", out])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    run("h.svg");
    run("h.png");
    let (w, h) = png_size(&std::fs::read(dir.join("h.png")).unwrap());
    let svg = std::fs::read_to_string(dir.join("h.svg")).unwrap();
    // The SVG in bp, the PNG at the default pixels per bp.
    let k = dq::render::DEFAULT_PX_PER_BP as u32;
    let (w, h) = (w / k, h / k);
    assert!(
        svg.starts_with(&format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}pt" height="{h}pt""#
        )),
        "{}",
        &svg[..200]
    );
    // The surface's faces, the lines, the dots and the labels are all there.
    assert!(svg.matches("<path ").count() > 500);
    assert_eq!(svg.matches("<circle ").count(), 4);
    assert!(svg.trim_end().ends_with("</svg>"));
    std::fs::remove_dir_all(&dir).unwrap();
}
