//! Animated GIF encoding of rendered RGB frames (the `gif` crate): one global palette for
//! every frame — the frames' exact colours when there are at most 256, else NeuQuant's 256
//! (`color_quant`) over a sample of every frame — and each frame after the first cropped to
//! the rectangle that changed since the one before (the rest stays on screen), so a side view
//! whose axes, ground and path hold still costs little more than the moving robot.

use std::collections::HashMap;
use std::path::Path;

use anyhow::{Context, Result, bail};

/// Colours in a GIF palette.
const PALETTE: usize = 256;
/// NeuQuant's sampling factor (1 best, 30 fastest).
const NEUQUANT_SAMPLING: i32 = 10;
/// Every this-many pixels of each frame feed NeuQuant's palette.
const SAMPLE_STRIDE: usize = 7;

/// The frames' palette (RGB triplets) and each frame as palette indices.
fn indexed(frames: &[Vec<u8>]) -> (Vec<u8>, Vec<Vec<u8>>) {
    let mut exact: HashMap<[u8; 3], u8> = HashMap::new();
    let mut fits = true;
    'scan: for f in frames {
        for p in f.chunks_exact(3) {
            let c = [p[0], p[1], p[2]];
            if !exact.contains_key(&c) {
                if exact.len() == PALETTE {
                    fits = false;
                    break 'scan;
                }
                exact.insert(c, exact.len() as u8);
            }
        }
    }
    if fits {
        let mut palette = vec![0u8; 3 * exact.len()];
        for (c, &i) in &exact {
            palette[3 * i as usize..3 * i as usize + 3].copy_from_slice(c);
        }
        let frames = frames
            .iter()
            .map(|f| {
                f.chunks_exact(3)
                    .map(|p| exact[&[p[0], p[1], p[2]]])
                    .collect()
            })
            .collect();
        return (palette, frames);
    }
    let mut sample = Vec::new();
    for f in frames {
        for p in f.chunks_exact(3).step_by(SAMPLE_STRIDE) {
            sample.extend_from_slice(&[p[0], p[1], p[2], 255]);
        }
    }
    let nq = color_quant::NeuQuant::new(NEUQUANT_SAMPLING, PALETTE, &sample);
    let palette = nq.color_map_rgb();
    let mut cache: HashMap<[u8; 3], u8> = HashMap::new();
    let frames = frames
        .iter()
        .map(|f| {
            f.chunks_exact(3)
                .map(|p| {
                    let c = [p[0], p[1], p[2]];
                    *cache
                        .entry(c)
                        .or_insert_with(|| nq.index_of(&[c[0], c[1], c[2], 255]) as u8)
                })
                .collect()
        })
        .collect();
    (palette, frames)
}

/// The rectangle `(left, top, width, height)` where `a` and `b` (w × h indices) differ, or a
/// single pixel when they do not.
fn changed(a: &[u8], b: &[u8], w: usize) -> (usize, usize, usize, usize) {
    let (mut x0, mut y0, mut x1, mut y1) = (usize::MAX, usize::MAX, 0, 0);
    for (i, (p, q)) in a.iter().zip(b).enumerate() {
        if p != q {
            let (x, y) = (i % w, i / w);
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if x0 == usize::MAX {
        (0, 0, 1, 1)
    } else {
        (x0, y0, x1 - x0 + 1, y1 - y0 + 1)
    }
}

/// Writes `frames` (RGB, `size` px each) to `path` as a looping GIF, `delay_ms` per frame
/// (rounded to the format's 10 ms).
pub fn write_gif(path: &Path, size: (u32, u32), frames: &[Vec<u8>], delay_ms: u32) -> Result<()> {
    let (w, h) = (size.0 as usize, size.1 as usize);
    let (Ok(gw), Ok(gh)) = (u16::try_from(w), u16::try_from(h)) else {
        bail!("a GIF is at most 65535 px a side, not {w} × {h}");
    };
    if frames.is_empty() || frames.iter().any(|f| f.len() != 3 * w * h) {
        bail!("no frames, or a frame that is not {w} × {h} RGB");
    }
    let delay = u16::try_from(delay_ms.div_ceil(10)).unwrap_or(u16::MAX);
    let (palette, indexed) = indexed(frames);
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut enc = gif::Encoder::new(std::io::BufWriter::new(file), gw, gh, &palette)?;
    enc.set_repeat(gif::Repeat::Infinite)?;
    for (k, f) in indexed.iter().enumerate() {
        let (x, y, cw, ch) = match k {
            0 => (0, 0, w, h),
            _ => changed(&indexed[k - 1], f, w),
        };
        let buffer: Vec<u8> = (y..y + ch)
            .flat_map(|r| f[r * w + x..r * w + x + cw].iter().copied())
            .collect();
        let frame = gif::Frame {
            delay,
            dispose: gif::DisposalMethod::Keep,
            left: x as u16,
            top: y as u16,
            width: cw as u16,
            height: ch as u16,
            buffer: buffer.into(),
            ..gif::Frame::default()
        };
        enc.write_frame(&frame)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn changed_rectangle_bounds_the_differing_pixels() {
        let a = vec![0u8; 12]; // 4 × 3
        let mut b = a.clone();
        b[5] = 1; // (1, 1)
        b[10] = 2; // (2, 2)
        assert_eq!(changed(&a, &b, 4), (1, 1, 2, 2));
        assert_eq!(changed(&a, &a, 4), (0, 0, 1, 1));
    }

    #[test]
    fn gif_round_trips_its_size_and_frame_count() {
        let (w, h) = (8u32, 4u32);
        let frame = |c: u8| vec![c; (3 * w * h) as usize];
        let mut moved = frame(10);
        moved[0..3].copy_from_slice(&[200, 0, 0]);
        let path = std::env::temp_dir().join(format!("lunar-gif-{}.gif", std::process::id()));
        write_gif(&path, (w, h), &[frame(10), moved, frame(10)], 50).unwrap();
        let mut opts = gif::DecodeOptions::new();
        opts.set_color_output(gif::ColorOutput::RGBA);
        let mut dec = opts.read_info(std::fs::File::open(&path).unwrap()).unwrap();
        assert_eq!((dec.width(), dec.height()), (8, 4));
        let mut n = 0;
        while let Some(f) = dec.read_next_frame().unwrap() {
            assert_eq!(f.delay, 5);
            n += 1;
        }
        assert_eq!(n, 3);
        std::fs::remove_file(&path).ok();
    }
}
