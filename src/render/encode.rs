//! PNG encoding row by row, so that a large image is encoded without a second copy of it and
//! the encoding stops with the run (interrupt, deadline, memory budget).

use super::RenderError;
use crate::guard::Guard;
use std::io::Write;
use tiny_skia::Pixmap;

/// Rows encoded between two questions to the guard.
const ROWS_PER_CHECK: usize = 32;

/// The pixmap as PNG bytes (RGBA, 8 bits, straight alpha).
pub(crate) fn png(pm: &Pixmap, guard: &Guard) -> Result<Vec<u8>, RenderError> {
    let failed = |e: &dyn std::fmt::Display| RenderError::new(format!("cannot encode PNG: {e}"));
    let (w, h) = (pm.width() as usize, pm.height() as usize);
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, pm.width(), pm.height());
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| failed(&e))?;
    let mut stream = writer
        .stream_writer_with_size(1 << 16)
        .map_err(|e| failed(&e))?;
    let mut row = vec![0u8; w * 4];
    for (y, pixels) in pm.pixels().chunks_exact(w.max(1)).take(h).enumerate() {
        if y % ROWS_PER_CHECK == 0 {
            guard.check()?;
        }
        for (px, rgba) in pixels.iter().zip(row.chunks_exact_mut(4)) {
            let c = px.demultiply();
            rgba.copy_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
        }
        stream.write_all(&row).map_err(|e| failed(&e))?;
    }
    stream.finish().map_err(|e| failed(&e))?;
    writer.finish().map_err(|e| failed(&e))?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guard::InterruptHandle;
    use tiny_skia::{Color, Paint, PathBuilder, Transform};

    #[test]
    fn the_rows_decode_to_what_tiny_skia_encodes() {
        let mut pm = Pixmap::new(37, 21).unwrap();
        pm.fill(Color::from_rgba8(250, 240, 230, 255));
        let mut paint = Paint::default();
        paint.set_color(Color::from_rgba8(10, 200, 90, 128));
        let circle = PathBuilder::from_circle(18.0, 10.0, 9.0).unwrap();
        pm.fill_path(
            &circle,
            &paint,
            tiny_skia::FillRule::Winding,
            Transform::identity(),
            None,
        );
        let ours = png(&pm, &Guard::unbounded(InterruptHandle::default())).unwrap();
        let theirs = pm.encode_png().unwrap();
        let decode = |bytes: &[u8]| Pixmap::decode_png(bytes).unwrap().data().to_vec();
        assert_eq!(decode(&ours), decode(&theirs));
    }

    #[test]
    fn an_interrupt_stops_the_encoding() {
        let pm = Pixmap::new(64, 64).unwrap();
        let guard = Guard::unbounded(InterruptHandle::default());
        guard.interrupt_handle().interrupt();
        assert_eq!(png(&pm, &guard).unwrap_err().message, "interrupted");
    }
}
