//! The host parts of a run: where `write` goes, the picture being drawn, the files it may
//! write, the host's functions, the Asymptote settings and the status line. Built-ins reach
//! them through [`super::Runtime`] (which dereferences to them).

use crate::progress::Progress;
use crate::render::Picture;
use crate::value::Value;
use std::rc::Rc;

/// Where `write` goes.
pub enum Output {
    Stdout,
    Buffer(String),
}

/// A host function registered through the embedding API.
pub type NativeFn = Rc<dyn Fn(&[Value]) -> Result<Value, String>>;

pub struct Host {
    pub output: Output,
    pub picture: Picture,
    /// Whether `shipout` wrote the picture already (then nothing is written at the end).
    pub shipped: bool,
    /// The global slot of `currentprojection`, which the picture uses at output.
    pub projection_slot: Option<u32>,
    /// The global slots of `currentpicture` (its `keepAspect`) and of `render`.
    pub picture_slot: Option<u32>,
    pub render_slot: Option<u32>,
    /// Where `shipout()` without a name writes.
    pub default_output: std::path::PathBuf,
    /// Where `a.movie()` writes: the `-o` file, or the script's name with `.gif`.
    pub default_movie: std::path::PathBuf,
    /// The pictures `save()` kept, for `restore()`.
    pub saved_pictures: Vec<Picture>,
    /// `digits(n)`: the decimal places `write` rounds every real to.
    pub write_digits: Option<u32>,
    /// The sources read, which `shipout` must not overwrite, and the pictures it wrote.
    pub files: crate::files::SessionFiles,
    /// Host functions, numbered after the static built-ins.
    pub natives: Vec<NativeFn>,
    /// Steps so far and the stage, for a status line (see [`Progress`]).
    pub progress: Progress,
    /// The dialect `write` prints in, and what the run's Asymptote settings lines asked for.
    pub asy: crate::dialect::AsySettings,
}

impl Default for Host {
    fn default() -> Self {
        let progress = Progress::default();
        let mut picture = Picture::new();
        picture.report_to(progress.clone());
        Host {
            output: Output::Stdout,
            picture,
            shipped: false,
            projection_slot: None,
            picture_slot: None,
            render_slot: None,
            default_output: std::path::PathBuf::from("out.png"),
            default_movie: std::path::PathBuf::from("out.gif"),
            saved_pictures: Vec::new(),
            write_digits: None,
            files: crate::files::SessionFiles::default(),
            natives: Vec::new(),
            progress,
            asy: Default::default(),
        }
    }
}
