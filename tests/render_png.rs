//! `write_png` writes whole or not at all.

use dq::algebra::Vec2;
use dq::render::*;

fn picture() -> Picture {
    let mut pic = Picture::new();
    pic.set_size(64.0, 64.0);
    pic.draw_path2(
        &Path2::from_nodes(
            vec![Vec2::ZERO, Vec2::new(1.0, 1.0), Vec2::new(2.0, 0.0)],
            Join::Smooth,
        ),
        &Pen::default(),
        ArrowSpec::end(),
    );
    pic
}

fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("dq-render-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn successful_write_leaves_only_the_file() {
    let d = scratch("ok");
    let out = d.join("pic.png");
    picture().write_png(&out).unwrap();
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let names: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("pic.png")]);
    // Overwriting replaces it whole.
    let mut p = picture();
    p.set_size(32.0, 32.0);
    p.write_png(&out).unwrap();
    assert_ne!(std::fs::read(&out).unwrap(), bytes);
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn missing_directory_errors_and_leaves_nothing() {
    let d = scratch("missing");
    let out = d.join("no-such-dir").join("pic.png");
    let err = picture().write_png(&out).unwrap_err();
    assert!(err.to_string().contains("no-such-dir"), "{err}");
    assert!(!out.exists());
    assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn unwritable_target_errors_naming_it_and_cleans_up() {
    let d = scratch("dir-target");
    // The target is an existing directory: the rename fails, the temp file is removed.
    let out = d.join("taken");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("keep"), b"x").unwrap();
    let err = picture().write_png(&out).unwrap_err();
    assert!(err.message.contains("taken"), "{err}");
    let names: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, vec![std::ffi::OsString::from("taken")]);
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn a_non_png_name_is_refused_and_nothing_is_written() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("render_png_svg");
    std::fs::create_dir_all(&dir).expect("scratch dir");
    let mut pic = dq::render::Picture::new();
    pic.dot2(
        dq::algebra::Vec2::new(0.0, 0.0),
        &dq::render::Pen::default(),
    );
    let target = dir.join("picture.svg");
    let err = pic
        .write_png(&target)
        .expect_err("an .svg name must be refused");
    assert!(err.message.contains("only PNG"), "{}", err.message);
    assert!(!target.exists());
}
