//! A surface coloured at its faces' corners (`s.colors(…)`): each face is drawn as a grid of
//! smaller faces, each in the colour bilinearly interpolated at its centre, so that the
//! colours blend across the face as Asymptote's renderer blends them (Gouraud shading), in
//! the PNG, the SVG and the PDF alike.

use super::scene::{Prim, Rgba};
use super::Rgb;
use crate::algebra::Vec2;

/// The most sub-faces a surface is drawn as: beyond, each face is divided less finely.
const MAX_PIECES: usize = 160_000;
/// Pieces along each side of a face, at most.
const MAX_SPLIT: usize = 6;

/// How many pieces along each side each of `faces` faces is split into.
pub(super) fn split_for(faces: usize) -> usize {
    let mut k = MAX_SPLIT;
    while k > 1 && faces.saturating_mul(k * k) > MAX_PIECES {
        k -= 1;
    }
    k
}

fn lerp2(a: Vec2, b: Vec2, t: f64) -> Vec2 {
    a + (b - a) * t
}

fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + (b - a) * t
}

/// The bilinear blend of four corner values at (s, t): corner 0 at (0, 0), 1 at (1, 0), 2 at
/// (1, 1), 3 at (0, 1).
fn bilinear<T: Copy>(c: [T; 4], s: f64, t: f64, mix: impl Fn(T, T, f64) -> T) -> T {
    mix(mix(c[0], c[1], s), mix(c[3], c[2], s), t)
}

fn mix_rgb(a: Rgb, b: Rgb, t: f64) -> Rgb {
    Rgb {
        r: lerp(a.r, b.r, t),
        g: lerp(a.g, b.g, t),
        b: lerp(a.b, b.b, t),
    }
}

/// The face with projected corners `q` (point, depth) and corner colours `colors`, lit by
/// `light` (the factor its colour is scaled by), as k × k faces with their depths.
pub(super) fn blended_face(
    q: &[(Vec2, f64); 4],
    colors: [Rgb; 4],
    light: f64,
    alpha: f64,
    k: usize,
    out: &mut Vec<(f64, Prim)>,
) {
    let pts = q.map(|p| p.0);
    let depths = q.map(|p| p.1);
    let at = |s: f64, t: f64| (bilinear(pts, s, t, lerp2), bilinear(depths, s, t, lerp));
    let step = 1.0 / k as f64;
    for a in 0..k {
        for b in 0..k {
            let (s0, t0) = (a as f64 * step, b as f64 * step);
            let (s1, t1) = (s0 + step, t0 + step);
            let corners = [at(s0, t0), at(s1, t0), at(s1, t1), at(s0, t1)];
            let c = bilinear(colors, s0 + step / 2.0, t0 + step / 2.0, mix_rgb).scaled(light);
            let depth = corners.iter().map(|p| p.1).sum::<f64>() / 4.0;
            out.push((
                depth,
                Prim::Face {
                    pts: corners.iter().map(|p| p.0).collect(),
                    fill: Rgba { c, a: alpha },
                    z: corners.iter().map(|p| p.1).collect(),
                },
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pieces_tile_the_face_and_blend_its_corner_colours() {
        let q = [
            (Vec2::new(0.0, 0.0), 1.0),
            (Vec2::new(2.0, 0.0), 1.0),
            (Vec2::new(2.0, 2.0), 3.0),
            (Vec2::new(0.0, 2.0), 3.0),
        ];
        let (black, white) = (
            Rgb::BLACK,
            Rgb {
                r: 1.0,
                g: 1.0,
                b: 1.0,
            },
        );
        let mut out = Vec::new();
        blended_face(&q, [black, white, white, black], 1.0, 1.0, 2, &mut out);
        assert_eq!(out.len(), 4);
        let Prim::Face { pts, fill, z } = &out[0].1 else {
            panic!()
        };
        assert_eq!(
            pts,
            &vec![
                Vec2::new(0.0, 0.0),
                Vec2::new(1.0, 0.0),
                Vec2::new(1.0, 1.0),
                Vec2::new(0.0, 1.0)
            ]
        );
        assert_eq!(z, &vec![1.0, 1.0, 2.0, 2.0]);
        // Its centre is a quarter of the way from black to white.
        assert_eq!(
            fill.c,
            Rgb {
                r: 0.25,
                g: 0.25,
                b: 0.25
            }
        );
        assert_eq!(out[0].0, 1.5);
        assert_eq!(split_for(576), 6);
        assert_eq!(split_for(1_000_000), 1);
        assert!(split_for(10_000) * split_for(10_000) * 10_000 <= MAX_PIECES);
    }
}
