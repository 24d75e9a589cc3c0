//! Animations, as Asymptote's `animate` module makes them: frames taken from the picture, all
//! fitted into one view (the union of their ink, so that nothing jumps from frame to frame)
//! and written as an animated GIF or PNG (APNG), whole or not at all.
//!
//! A frame keeps the picture's primitives as they were projected and ordered when it was
//! added, not the drawing commands: the picture can be erased or restored for the next frame
//! at once, and writing the movie only paints. Arrow heads, sized in bp, are built at the
//! scale of the frame's own fit.

use super::hidden;
use super::output::OutputFile;
use super::raster::{self, Extents, Output};
use super::scene::Prim;
use super::{Picture, RenderError};
use crate::files::SessionFiles;
use crate::progress::Stage;
use std::path::Path;
use tiny_skia::Pixmap;

/// One frame: what the picture held when it was added, ready to paint.
struct Frame {
    prims3: Vec<Prim>,
    prims2: Vec<Prim>,
    extents: Extents,
    size: (f64, f64),
    unitsize: Option<f64>,
    px_per_bp: f64,
}

/// The frames added so far.
#[derive(Default)]
pub struct Animation {
    frames: Vec<Frame>,
}

impl std::fmt::Debug for Animation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "<animation of {} frames>", self.frames.len())
    }
}

/// How a movie plays: `loops` times (0 for ever), `delay_ms` milliseconds a frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Movie {
    pub loops: u16,
    pub delay_ms: f64,
}

/// The longest delay a frame can have: APNG's 16-bit milliseconds.
pub const MAX_DELAY_MS: f64 = u16::MAX as f64;

/// The file formats of a movie.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Gif,
    Apng,
}

impl Animation {
    pub fn len(&self) -> usize {
        self.frames.len()
    }
    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    /// Adds what `pic` holds now as the next frame (Asymptote's `a.add()`).
    pub fn add(&mut self, pic: &Picture) -> Result<(), RenderError> {
        let frame = pic.reporting(Stage::Preparing, || {
            let (prims3, prims2) = pic.primitives(hidden::Output::Raster)?;
            let mut extents = Extents::default();
            extents.add(prims3.iter().chain(&prims2), 1.0, &pic.guard)?;
            Ok::<_, RenderError>(Frame {
                prims3,
                prims2,
                extents,
                size: pic.size,
                unitsize: pic.unitsize,
                px_per_bp: pic.px_per_bp(),
            })
        })?;
        self.frames.push(frame);
        Ok(())
    }

    /// Writes the movie to `path`: an animated GIF for `.gif`, an APNG for `.png`, never over
    /// a source in `sources`, with `pic`'s guard and progress. The frames are painted at the
    /// size of the first one, through one map fitted to all of them.
    pub fn write(
        &self,
        pic: &Picture,
        path: &Path,
        movie: Movie,
        sources: &SessionFiles,
    ) -> Result<(), RenderError> {
        let format = match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("gif") => Format::Gif,
            Some(e) if e.eq_ignore_ascii_case("png") => Format::Apng,
            _ => {
                return Err(RenderError::new(format!(
                    "cannot write the animation to {}: DQ writes animations as .gif (GIF) \
                     or .png (APNG); give the file one of those names",
                    path.display()
                )))
            }
        };
        let Some(first) = self.frames.first() else {
            return Err(RenderError::picture(
                "the animation has no frames: add each with a.add() before a.movie()",
            ));
        };
        if !(movie.delay_ms.is_finite() && (0.0..=MAX_DELAY_MS).contains(&movie.delay_ms)) {
            return Err(RenderError::picture(format!(
                "a frame's delay must be between 0 and {MAX_DELAY_MS} ms, found {}",
                super::bounds::show(movie.delay_ms)
            )));
        }
        // Opened first, so that a target that cannot be written fails before the painting.
        let file = OutputFile::open(path, sources)?;
        let out = Output {
            size: first.size,
            unitsize: first.unitsize,
            px_per_bp: first.px_per_bp,
            progress: &pic.progress,
            guard: &pic.guard,
        };
        let mut union = Extents::default();
        for frame in &self.frames {
            union.merge(&frame.extents);
        }
        if union.is_empty() {
            return Err(RenderError::picture(format!(
                "nothing is drawn in any of the animation's {} frames",
                self.frames.len()
            )));
        }
        let (w, h, fit) = union.fit(&out)?;
        let fitted = raster::at_resolution(w, h, fit, out.px_per_bp)?;
        let paint = |frame: &Frame| {
            pic.guard.check()?;
            pic.reporting(Stage::Drawing, || {
                raster::render_fitted(&frame.prims3, &frame.prims2, &out, fitted)
            })
        };
        let bytes = match format {
            Format::Gif => gif(&self.frames, paint, movie, &pic.guard)?,
            Format::Apng => apng(&self.frames, paint, movie, &pic.guard)?,
        };
        pic.reporting(Stage::Writing, || file.commit(&bytes))
    }
}

/// The pixmap's pixels as straight RGBA bytes.
fn rgba(pm: &Pixmap) -> Vec<u8> {
    let mut out = Vec::with_capacity(pm.data().len());
    for px in pm.pixels() {
        let c = px.demultiply();
        out.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
    out
}

fn gif(
    frames: &[Frame],
    paint: impl Fn(&Frame) -> Result<Pixmap, RenderError>,
    movie: Movie,
    guard: &crate::guard::Guard,
) -> Result<Vec<u8>, RenderError> {
    let failed = |e: &dyn std::fmt::Display| RenderError::new(format!("cannot encode GIF: {e}"));
    let mut out = Vec::new();
    // GIF counts delays in hundredths of a second.
    let delay = (movie.delay_ms / 10.0).round() as u16;
    let mut painted = frames.iter().map(&paint);
    let Some(first) = painted.next().transpose()? else {
        return Ok(out);
    };
    let (w, h) = (side16(first.width())?, side16(first.height())?);
    {
        let mut enc = gif::Encoder::new(&mut out, w, h, &[]).map_err(|e| failed(&e))?;
        let repeat = match movie.loops {
            0 => gif::Repeat::Infinite,
            n => gif::Repeat::Finite(n),
        };
        enc.set_repeat(repeat).map_err(|e| failed(&e))?;
        for pm in std::iter::once(Ok(first)).chain(painted) {
            let pixels = rgba(&pm?);
            guard.check()?;
            let (palette, indices) = super::quantise::quantise(&pixels);
            let mut f = gif::Frame::from_palette_pixels(w, h, indices, palette, None);
            f.delay = delay;
            enc.write_frame(&f).map_err(|e| failed(&e))?;
        }
    }
    Ok(out)
}

/// A side of a GIF, which has 16 bits for it (the renderer's largest image fits).
fn side16(n: u32) -> Result<u16, RenderError> {
    u16::try_from(n)
        .map_err(|_| RenderError::picture(format!("a GIF is at most 65535 pixels a side, not {n}")))
}

fn apng(
    frames: &[Frame],
    paint: impl Fn(&Frame) -> Result<Pixmap, RenderError>,
    movie: Movie,
    guard: &crate::guard::Guard,
) -> Result<Vec<u8>, RenderError> {
    let failed = |e: &dyn std::fmt::Display| RenderError::new(format!("cannot encode APNG: {e}"));
    let count = u32::try_from(frames.len()).map_err(|e| failed(&e))?;
    let mut out = Vec::new();
    let mut painted = frames.iter().map(&paint);
    let Some(first) = painted.next().transpose()? else {
        return Ok(out);
    };
    {
        let mut enc = png::Encoder::new(&mut out, first.width(), first.height());
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_animated(count, u32::from(movie.loops))
            .map_err(|e| failed(&e))?;
        enc.set_frame_delay(movie.delay_ms.round() as u16, 1000)
            .map_err(|e| failed(&e))?;
        let mut writer = enc.write_header().map_err(|e| failed(&e))?;
        for pm in std::iter::once(Ok(first)).chain(painted) {
            let pixels = rgba(&pm?);
            guard.check()?;
            writer.write_image_data(&pixels).map_err(|e| failed(&e))?;
        }
        writer.finish().map_err(|e| failed(&e))?;
    }
    Ok(out)
}
