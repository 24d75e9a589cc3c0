//! Animations (`import animate; animation a; a.add(); a.movie();`) through the `dq` command:
//! the files are decoded again with the gif and png crates and their frames checked.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("animation")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// Runs `script` as `dir/NAME.dq` with `args`; gives the exit status and stderr.
fn run(dir: &Path, name: &str, script: &str, args: &[&str]) -> (i32, String) {
    let path = dir.join(format!("{name}.dq"));
    std::fs::write(&path, script).expect("write the script");
    let out = Command::new(env!("CARGO_BIN_EXE_dq"))
        .args(args)
        .arg(&path)
        .current_dir(dir)
        .output()
        .expect("run dq");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!stderr.contains("panicked"), "{stderr}");
    (out.status.code().unwrap_or(-1), stderr)
}

/// Four frames: a black dot that stays at O and a red one that moves right, one unit a frame;
/// the picture is erased between frames.
const MOVING_DOT: &str = "import animate;
size(100, 100);
animation a;
for (int k = 1; k <= 4; ++k) {
  dot((0, 0), black + linewidth(8));
  dot((k, 0), red + linewidth(8));
  a.add();
  erase();
}
";

struct Gif {
    frames: Vec<Vec<u8>>,
    size: (u16, u16),
    delays: Vec<u16>,
    repeat: gif::Repeat,
}

fn decode_gif(path: &Path) -> Gif {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let file = std::fs::File::open(path).expect("the GIF is written");
    let mut decoder = options.read_info(file).expect("a GIF");
    let size = (decoder.width(), decoder.height());
    let (mut frames, mut delays) = (Vec::new(), Vec::new());
    while let Some(frame) = decoder.read_next_frame().expect("a frame") {
        // Each frame covers the whole image: none is a patch on the one before.
        assert_eq!((frame.left, frame.top), (0, 0));
        assert_eq!((frame.width, frame.height), size);
        frames.push(frame.buffer.to_vec());
        delays.push(frame.delay);
    }
    Gif {
        frames,
        size,
        delays,
        repeat: decoder.repeat(),
    }
}

/// The centre of the pixels near `colour` in an RGBA image `w` wide.
fn centre_of(rgba: &[u8], w: usize, colour: [u8; 3]) -> (f64, f64) {
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0.0);
    for (i, px) in rgba.chunks_exact(4).enumerate() {
        let near = px[..3]
            .iter()
            .zip(colour)
            .all(|(&a, b)| (a as i32 - b as i32).abs() < 40);
        if near {
            sx += (i % w) as f64;
            sy += (i / w) as f64;
            n += 1.0;
        }
    }
    assert!(n > 0.0, "no pixel of {colour:?}");
    (sx / n, sy / n)
}

#[test]
fn a_gif_has_every_frame_at_one_size_in_one_view_with_its_loops_and_delay() {
    let dir = scratch("gif");
    let script = format!("{MOVING_DOT}a.movie(loops = 3, delay = 120);\n");
    let (status, stderr) = run(&dir, "dots", &script, &[]);
    assert_eq!(status, 0, "{stderr}");
    // Named after the script, and no picture besides it.
    assert!(!dir.join("dots.png").exists());
    let gif = decode_gif(&dir.join("dots.gif"));
    assert_eq!(gif.frames.len(), 4);
    assert_eq!(gif.delays, [12; 4], "120 ms is 12 hundredths");
    assert_eq!(gif.repeat, gif::Repeat::Finite(3));
    for pair in gif.frames.windows(2) {
        assert_ne!(pair[0], pair[1], "consecutive frames differ");
    }
    // The palette keeps the pens' colours exactly: pure red and black, on white.
    for f in &gif.frames {
        for colour in [[255, 0, 0, 255], [0, 0, 0, 255], [255, 255, 255, 255]] {
            assert!(f.chunks_exact(4).any(|p| p == colour), "{colour:?}");
        }
    }
    // One view for all: the dot at O stays where it is, the red one moves by equal steps.
    let w = gif.size.0 as usize;
    let still: Vec<_> = gif
        .frames
        .iter()
        .map(|f| centre_of(f, w, [0, 0, 0]))
        .collect();
    let moving: Vec<_> = gif
        .frames
        .iter()
        .map(|f| centre_of(f, w, [255, 0, 0]))
        .collect();
    for s in &still {
        assert!(
            (s.0 - still[0].0).abs() < 0.5 && (s.1 - still[0].1).abs() < 0.5,
            "{still:?}"
        );
    }
    let step = moving[1].0 - moving[0].0;
    assert!(step > 10.0, "{moving:?}");
    for m in moving.windows(2) {
        assert!((m[1].0 - m[0].0 - step).abs() < 1.0, "{moving:?}");
    }
    // The last frame reaches the right side: the view is the union of the frames.
    assert!(moving[3].0 > 0.8 * w as f64, "{moving:?}");
}

#[test]
fn the_defaults_loop_for_ever_at_50_ms_a_frame() {
    let dir = scratch("defaults");
    let script = format!("{MOVING_DOT}a.movie();\n");
    let (status, stderr) = run(&dir, "dots", &script, &[]);
    assert_eq!(status, 0, "{stderr}");
    let gif = decode_gif(&dir.join("dots.gif"));
    assert_eq!(gif.repeat, gif::Repeat::Infinite);
    assert_eq!(gif.delays, [5; 4]);
    // Asymptote's global default, set by the script.
    let script = format!("animationdelay = 100;\n{MOVING_DOT}a.movie();\n");
    let (status, stderr) = run(&dir, "slower", &script, &[]);
    assert_eq!(status, 0, "{stderr}");
    assert_eq!(decode_gif(&dir.join("slower.gif")).delays, [10; 4]);
}

#[test]
fn an_apng_through_o_png_has_its_frames_plays_and_delay() {
    let dir = scratch("apng");
    let script = format!("{MOVING_DOT}a.movie(2, delay = 250);\n");
    let (status, stderr) = run(&dir, "dots", &script, &["-o", "movie.png"]);
    assert_eq!(status, 0, "{stderr}");
    let bytes = std::fs::read(dir.join("movie.png")).expect("the APNG is written");
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("a PNG");
    let control = reader.info().animation_control.expect("an APNG");
    assert_eq!((control.num_frames, control.num_plays), (4, 2));
    let size = (reader.info().width, reader.info().height);
    let mut frames = Vec::new();
    for _ in 0..4 {
        let mut buf = vec![0; reader.output_buffer_size().expect("a size")];
        let info = reader.next_frame(&mut buf).expect("a frame");
        assert_eq!((info.width, info.height), size);
        let fc = reader.info().frame_control.expect("a frame control");
        assert_eq!(
            f64::from(fc.delay_num) / f64::from(fc.delay_den),
            0.25,
            "{fc:?}"
        );
        buf.truncate(info.buffer_size());
        frames.push(buf);
    }
    for pair in frames.windows(2) {
        assert_ne!(pair[0], pair[1]);
    }
    // Opaque, on white, as a picture is.
    assert!(frames[0].chunks_exact(4).all(|px| px[3] == 255));
    assert_eq!(&frames[0][..4], [255, 255, 255, 255]);
}

#[test]
fn save_and_restore_keep_what_every_frame_shows() {
    let dir = scratch("save");
    let script = "import animate;
size(100, 100);
animation a;
dot((0, 0), black + linewidth(8));
for (int k = 1; k <= 3; ++k) {
  save();
  dot((k, 0), red + linewidth(8));
  a.add();
  restore();
}
a.movie();
";
    let (status, stderr) = run(&dir, "saved", script, &[]);
    assert_eq!(status, 0, "{stderr}");
    // The picture restored at the end holds the dot, but the movie was the run's output.
    assert!(!dir.join("saved.png").exists());
    let gif = decode_gif(&dir.join("saved.gif"));
    assert_eq!(gif.frames.len(), 3);
    let w = gif.size.0 as usize;
    for f in &gif.frames {
        // Each frame has the dot drawn before the loop, and one red dot (not the earlier ones).
        centre_of(f, w, [0, 0, 0]);
        let red = f
            .chunks_exact(4)
            .filter(|p| p[0] > 200 && p[1] < 60 && p[2] < 60)
            .count();
        let first_red = gif.frames[0]
            .chunks_exact(4)
            .filter(|p| p[0] > 200 && p[1] < 60 && p[2] < 60)
            .count();
        assert!((red as f64 - first_red as f64).abs() < 0.2 * first_red as f64);
    }
}

#[test]
fn a_failed_movie_writes_nothing_and_says_why() {
    let dir = scratch("failures");
    let cases: &[(&str, &[&str], &str)] = &[
        (
            "import animate; animation a; a.movie();",
            &[],
            "the animation has no frames",
        ),
        (
            "animation a; a.add(); a.add(); a.movie();",
            &[],
            "nothing is drawn in any of the animation's 2 frames",
        ),
        (
            "animation a; dot((0,0)); a.add(); a.movie(delay = -1);",
            &[],
            "a frame's delay must be between 0 and 65535 ms, found -1",
        ),
        (
            "animation a; dot((0,0)); a.add(); a.movie(loops = -2);",
            &[],
            "loops must be between 0 (for ever) and 65535, found -2",
        ),
        (
            "animation a; dot((0,0)); a.add(); a.movie();",
            &["-o", "out.svg"],
            "DQ writes animations as .gif (GIF) or .png (APNG)",
        ),
        (
            "animation a; picture p; a.add(p);",
            &[],
            "DQ draws only on currentpicture",
        ),
        ("restore();", &[], "restore() without a save() before it"),
    ];
    for (i, (script, args, message)) in cases.iter().enumerate() {
        let name = format!("case{i}");
        let (status, stderr) = run(&dir, &name, script, args);
        assert_eq!(status, 1, "{script}: {stderr}");
        assert!(stderr.contains(message), "{script}: {stderr}");
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().to_string())
            .filter(|n| !n.ends_with(".dq"))
            .collect();
        assert!(left.is_empty(), "{script} left {left:?}");
    }
}

#[test]
fn frames_over_the_memory_budget_stop_the_run_without_a_file() {
    let dir = scratch("budget");
    // Each frame a surface of 40 000 faces: the frames cannot all be held in 64 MiB.
    let script = "import animate; import three;
animation a;
triple f(pair z) { return (z.x, z.y, z.x * z.y); }
for (int k = 0; k < 100; ++k) {
  draw(surface(f, (0, 0), (1, 1), 200, 200));
  a.add();
  erase();
}
a.movie();
";
    let (status, stderr) = run(&dir, "big", script, &["--max-memory", "64M"]);
    assert_eq!(status, 1, "{stderr}");
    assert!(stderr.contains("memory limit reached"), "{stderr}");
    assert!(!dir.join("big.gif").exists());
    assert!(!dir.join("big.png").exists());
}
