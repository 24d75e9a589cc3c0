//! A GIF frame's palette: a drawing has few colours that cover much of it (the background,
//! each pen's colour, a surface's shades) and many that cover a pixel or two (anti-aliased
//! edges). So the palette is the frame's colours themselves when they are at most 256, and
//! otherwise its 256 most common ones, every other colour drawn as the nearest of them (the
//! nearest to the first colour met in its cell of 5 bits a channel): a red dot stays the red
//! it was drawn in, where a sampling quantiser gives it a muddier one.

use std::collections::HashMap;

/// The largest palette a GIF frame has.
pub const GIF_COLOURS: usize = 256;

fn key(px: &[u8]) -> u32 {
    u32::from(px[0]) << 16 | u32::from(px[1]) << 8 | u32::from(px[2])
}

fn rgb(k: u32) -> [u8; 3] {
    [(k >> 16) as u8, (k >> 8) as u8, k as u8]
}

fn distance(a: [u8; 3], b: [u8; 3]) -> u32 {
    a.iter()
        .zip(b)
        .map(|(&x, y)| (i32::from(x) - i32::from(y)).unsigned_abs().pow(2))
        .sum()
}

/// The palette (RGB triples) and each pixel's index into it, for opaque RGBA pixels.
pub fn quantise(rgba: &[u8]) -> (Vec<u8>, Vec<u8>) {
    let mut counts: HashMap<u32, u32> = HashMap::new();
    for px in rgba.chunks_exact(4) {
        *counts.entry(key(px)).or_default() += 1;
    }
    let mut colours: Vec<(u32, u32)> = counts.into_iter().collect();
    // Most common first; ties by colour, so that the palette does not depend on hashing.
    colours.sort_unstable_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    let kept: Vec<[u8; 3]> = colours
        .iter()
        .take(GIF_COLOURS)
        .map(|&(k, _)| rgb(k))
        .collect();
    let mut index: HashMap<u32, u8> = HashMap::with_capacity(colours.len());
    // The rare colours' nearest kept colour, by 5 bits a channel: at most 2¹⁵ searches of
    // the palette a frame, however many colours anti-aliasing and shading make.
    let mut nearest: HashMap<u32, u8> = HashMap::new();
    for (i, &(k, _)) in colours.iter().enumerate() {
        let at = if i < kept.len() {
            i as u8
        } else {
            let c = rgb(k);
            *nearest.entry(k & 0xf8f8f8).or_insert_with(|| {
                (0..kept.len())
                    .min_by_key(|&j| distance(kept[j], c))
                    .unwrap_or(0) as u8
            })
        };
        index.insert(k, at);
    }
    let pixels = rgba
        .chunks_exact(4)
        .map(|px| index.get(&key(px)).copied().unwrap_or(0))
        .collect();
    (kept.concat(), pixels)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(colours: &[([u8; 3], usize)]) -> Vec<u8> {
        let mut out = Vec::new();
        for &(c, n) in colours {
            for _ in 0..n {
                out.extend_from_slice(&[c[0], c[1], c[2], 255]);
            }
        }
        out
    }

    fn decoded(palette: &[u8], pixels: &[u8]) -> Vec<[u8; 3]> {
        pixels
            .iter()
            .map(|&i| {
                let i = usize::from(i) * 3;
                [palette[i], palette[i + 1], palette[i + 2]]
            })
            .collect()
    }

    #[test]
    fn few_colours_are_kept_exactly() {
        let img = image(&[([255, 255, 255], 50), ([255, 0, 0], 7), ([0, 0, 255], 3)]);
        let (palette, pixels) = quantise(&img);
        assert_eq!(palette.len(), 9);
        let want: Vec<[u8; 3]> = img.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect();
        assert_eq!(decoded(&palette, &pixels), want);
    }

    #[test]
    fn past_256_colours_the_rare_ones_become_the_nearest_common_one() {
        // 255 common greys (10 pixels each) and pure red (20), then 100 rare colours near
        // pure red, one pixel each.
        let mut spec: Vec<([u8; 3], usize)> = (0..255u8).map(|g| ([g, g, g], 10)).collect();
        spec.push(([255, 0, 0], 20));
        spec.extend((0..100u8).map(|k| ([250, k, 0], 1)));
        let img = image(&spec);
        let (palette, pixels) = quantise(&img);
        assert_eq!(palette.len(), GIF_COLOURS * 3);
        let out = decoded(&palette, &pixels);
        // Every common colour is exact; each rare one is drawn pure red, its nearest.
        let n_common = 255 * 10 + 20;
        let want: Vec<[u8; 3]> = img.chunks_exact(4).map(|p| [p[0], p[1], p[2]]).collect();
        assert_eq!(out[..n_common], want[..n_common]);
        assert!(out[n_common..].iter().all(|&c| c == [255, 0, 0]));
    }
}
