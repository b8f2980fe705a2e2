//! Helpers of the GPU tests: an off-screen renderer, golden-image comparison and the blank check.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use quadlab::headless::Headless;
use quadlab::headless::png_file::{read_png, write_png};
use quadlab::render::{GpuError, RgbaImage};
use std::path::PathBuf;

/// An off-screen renderer without MSAA (golden images must not depend on the sample pattern).
///
/// With no adapter at all the test fails and names what to install, unless
/// `QUADLAB_SKIP_GPU_TESTS=1` says this machine has no GPU driver on purpose; then `None`.
pub fn headless(width: u32, height: u32) -> Option<Headless> {
    match Headless::new(width, height, false) {
        Ok(h) => Some(h),
        Err(e @ GpuError::NoAdapter { .. }) if std::env::var("QUADLAB_SKIP_GPU_TESTS").as_deref() == Ok("1") => {
            eprintln!("skipped (QUADLAB_SKIP_GPU_TESTS=1): {e}");
            None
        }
        Err(e) => panic!("{e}\n(set QUADLAB_SKIP_GPU_TESTS=1 to skip the GPU tests on a machine without one)"),
    }
}

/// Why a frame is not a picture: all one colour, nearly so, or black.
pub fn blank_reason(img: &RgbaImage) -> Option<String> {
    let n = (img.width * img.height) as usize;
    if n == 0 {
        return Some("the frame has no pixels".into());
    }
    let mut counts = std::collections::HashMap::new();
    let mut luma = 0.0;
    for p in img.pixels.chunks(4) {
        *counts.entry([p[0], p[1], p[2]]).or_insert(0usize) += 1;
        luma += 0.2126 * f64::from(p[0]) + 0.7152 * f64::from(p[1]) + 0.0722 * f64::from(p[2]);
    }
    let mean = luma / n as f64;
    let top = counts.values().copied().max().unwrap_or(0);
    if mean < 8.0 {
        return Some(format!("the frame is black (mean luma {mean:.1} of 255)"));
    }
    if counts.len() < 16 {
        return Some(format!("the frame has only {} colours", counts.len()));
    }
    if top as f64 > 0.98 * n as f64 {
        return Some(format!("{:.1} % of the frame is one colour", 100.0 * top as f64 / n as f64));
    }
    None
}

/// Fail unless `img` is a picture.
pub fn assert_not_blank(img: &RgbaImage) {
    if let Some(why) = blank_reason(img) {
        panic!("{why}");
    }
}

/// How far two images of the same size are apart.
pub struct Difference {
    /// Pixels where some channel differs by more than the threshold.
    pub pixels_over: usize,
    /// Largest channel difference.
    pub max: u8,
    /// The diff image: differing pixels red over a faded copy of `a`.
    pub image: RgbaImage,
}

/// Compare `a` and `b` pixel by pixel with a per-channel `threshold`.
pub fn difference(a: &RgbaImage, b: &RgbaImage, threshold: u8) -> Difference {
    let mut pixels_over = 0;
    let mut max = 0;
    let mut out = Vec::with_capacity(a.pixels.len());
    for (pa, pb) in a.pixels.chunks(4).zip(b.pixels.chunks(4)) {
        let d = (0..4).map(|i| pa[i].abs_diff(pb[i])).max().unwrap_or(0);
        max = max.max(d);
        if d > threshold {
            pixels_over += 1;
            out.extend_from_slice(&[255, 0, 0, 255]);
        } else {
            out.extend((0..3).map(|i| 128 + pa[i] / 2));
            out.push(255);
        }
    }
    Difference { pixels_over, max, image: RgbaImage { width: a.width, height: a.height, pixels: out } }
}

/// A golden image's tolerance, with the reason for it.
pub struct Tolerance {
    /// A channel may differ by this much without counting (0-255).
    pub channel: u8,
    /// Fraction of pixels allowed over `channel`.
    pub fraction: f64,
    /// Why these numbers.
    pub reason: &'static str,
}

/// Compare `img` with `tests/snapshots/NAME.png`. `UPDATE_SNAPSHOTS=1` writes it instead. On a
/// mismatch, `NAME.new.png` and `NAME.diff.png` are left next to the golden.
pub fn check_golden(name: &str, img: &RgbaImage, tol: &Tolerance) {
    assert_not_blank(img);
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots");
    let golden = dir.join(format!("{name}.png"));
    let new = dir.join(format!("{name}.new.png"));
    let diff = dir.join(format!("{name}.diff.png"));
    if std::env::var("UPDATE_SNAPSHOTS").as_deref() == Ok("1") {
        write_png(&golden, img).unwrap();
        let _ = std::fs::remove_file(&new);
        let _ = std::fs::remove_file(&diff);
        eprintln!("updated {}", golden.display());
        return;
    }
    let want = read_png(&golden)
        .unwrap_or_else(|e| panic!("{e}: no golden image; run with UPDATE_SNAPSHOTS=1 to create it, then look at it"));
    if (want.width, want.height) != (img.width, img.height) {
        write_png(&new, img).unwrap();
        panic!("{name}: size {}x{} but the golden is {}x{}", img.width, img.height, want.width, want.height);
    }
    let d = difference(&want, img, tol.channel);
    let allowed = (tol.fraction * (img.width * img.height) as f64).floor() as usize;
    if d.pixels_over > allowed {
        write_png(&new, img).unwrap();
        write_png(&diff, &d.image).unwrap();
        panic!(
            "{name}: {} pixels differ by more than {} (allowed {allowed}; largest difference {}). Tolerance: {}. \
             See {} and {}; if the change is intended, run with UPDATE_SNAPSHOTS=1 and look at the new image.",
            d.pixels_over,
            tol.channel,
            d.max,
            tol.reason,
            new.display(),
            diff.display()
        );
    }
    let _ = std::fs::remove_file(&new);
    let _ = std::fs::remove_file(&diff);
}

/// Pixels within `tolerance` (sum of the three channels' differences) of sRGB `hex`, in all the
/// frame and within `radius_px` of `near_px`.
pub fn count_near(img: &RgbaImage, hex: u32, tolerance: u32, near_px: glam::Vec2, radius_px: f32) -> (usize, usize) {
    let [_, r, g, b] = hex.to_be_bytes();
    let (mut all, mut near) = (0, 0);
    for y in 0..img.height {
        for x in 0..img.width {
            let p = img.pixel(x, y).unwrap();
            let d = u32::from(p[0].abs_diff(r)) + u32::from(p[1].abs_diff(g)) + u32::from(p[2].abs_diff(b));
            if d <= tolerance {
                all += 1;
                if glam::Vec2::new(x as f32, y as f32).distance(near_px) < radius_px {
                    near += 1;
                }
            }
        }
    }
    (all, near)
}
