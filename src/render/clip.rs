//! `clip(g)` of a 2-D picture, as Asymptote's: what is drawn before it is kept only inside
//! the cyclic path g (nonzero winding), and the picture's bounds so far are cut to g's box
//! (see `raster::Extents::add`). Each output keeps the order it is drawn in: the PNG paints
//! the white background again outside g (on a white page the same as cutting), the SVG and
//! the PDF put everything before into a group clipped to g.

use super::raster::{paint, pixel_path};
use super::scene::Rgba;
use super::{Item2, Path2, Picture, RenderError, Rgb};
use crate::algebra::Vec2;
use tiny_skia::{FillRule, Mask, Pixmap, Rect, Transform};

impl Picture {
    /// `clip(g)`: the caller has checked that g is cyclic and finite.
    pub fn clip2(&mut self, path: &Path2) {
        if !path.nodes.is_empty() {
            self.items2.push(Item2::Clip(path.clone()));
        }
    }

    /// Whether anything is drawn in 3-D (which a clip does not cut).
    pub fn has_3d(&self) -> bool {
        !self.items3.is_empty()
    }

    /// A clip cuts the 2-D drawing; one in a picture with 3-D items (drawn after the clip,
    /// or through the Rust API) is an error rather than a cut that would be wrong.
    pub(super) fn check_clips(&self) -> Result<(), RenderError> {
        let clipped = self.items2.iter().any(|i| matches!(i, Item2::Clip(_)));
        if clipped && self.has_3d() {
            return Err(RenderError::picture(
                "clip cuts 2-D pictures only, and this one also has 3-D items: draw the 3-D \
                 part in a picture of its own",
            ));
        }
        Ok(())
    }
}

/// The PNG's clip: the background painted again outside the polygon `q` (in pixels).
pub(super) fn whiten_outside(pm: &mut Pixmap, q: &[Vec2]) {
    let Some(mut outside) = Mask::new(pm.width(), pm.height()) else {
        return;
    };
    if let Some(path) = pixel_path(q, true) {
        outside.fill_path(&path, FillRule::Winding, true, Transform::identity());
    }
    outside.invert();
    let white = Rgba {
        c: Rgb {
            r: 1.0,
            g: 1.0,
            b: 1.0,
        },
        a: 1.0,
    };
    if let Some(page) = Rect::from_xywh(0.0, 0.0, pm.width() as f32, pm.height() as f32) {
        pm.fill_rect(page, &paint(white), Transform::identity(), Some(&outside));
    }
}

/// The largest pixel coordinate of a clip's polygon: far beyond any page, well within
/// what tiny-skia and the vector formats take.
const WINDOW: f64 = (1 << 19) as f64;

/// The polygon `q` (pixels) cut to the square |x|, |y| ≤ [`WINDOW`] (Sutherland–Hodgman, one
/// side at a time): the same winding number at every point of the square, so the same clip
/// on the page, with no coordinate out of range.
pub(super) fn to_window(q: &[Vec2]) -> Vec<Vec2> {
    let coord = |p: Vec2, along_x: bool| if along_x { p.x } else { p.y };
    let mut poly = q.to_vec();
    // Each side: x ≤ W, −x ≤ W, y ≤ W, −y ≤ W.
    for (along_x, sign) in [(true, 1.0), (true, -1.0), (false, 1.0), (false, -1.0)] {
        let inside = |p: Vec2| WINDOW - sign * coord(p, along_x) >= 0.0;
        let mut out = Vec::with_capacity(poly.len() + 4);
        for (i, &b) in poly.iter().enumerate() {
            let a = poly[(i + poly.len() - 1) % poly.len()];
            if inside(a) != inside(b) {
                // Where a–b crosses the side (a and b are on either side, so no 0/0).
                let edge = sign * WINDOW;
                let t = (edge - coord(a, along_x)) / (coord(b, along_x) - coord(a, along_x));
                let p = a + (b - a) * t;
                out.push(if along_x {
                    Vec2::new(edge, p.y)
                } else {
                    Vec2::new(p.x, edge)
                });
            }
            if inside(b) {
                out.push(b);
            }
        }
        poly = out;
    }
    poly
}
