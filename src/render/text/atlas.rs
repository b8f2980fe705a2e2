//! The glyph atlas: each glyph rasterised once per pixel size into a square of two-channel
//! texels (red: the glyph's coverage; green: its halo, the coverage widened by a disc), packed
//! in shelves; and the quads that draw [`TextRun`]s from it. CPU only: the GPU side uploads
//! [`Atlas::take_dirty_rows`].

use std::collections::HashMap;

use ab_glyph::{Font, GlyphId, ScaleFont, point};
use glam::Vec2;

use super::{Align, TextRun, font, layout, scale_of};
use crate::render::gpu_types::GlyphInstance;

/// Side of the atlas (texels). A 1080p frame at UI scale 3 needs about a fifth of it.
pub const ATLAS_SIDE: u32 = 1024;

/// A glyph at one size: which atlas texels, and where they sit from the pen on the baseline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slot {
    /// Top-left texel and size (texels).
    pub texel: [u32; 4],
    /// Offset of the bitmap's top-left corner from the pen position (px, y down).
    pub bearing_px: Vec2,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Key {
    glyph: u16,
    /// Cap height in quarter pixels.
    quarter_px: u32,
}

/// The halo's radius (px) round text of cap height `cap_px`.
pub fn halo_px(cap_px: f32) -> f32 {
    0.8 + 0.06 * cap_px
}

/// The rasterised glyphs and their texels.
pub struct Atlas {
    /// Two bytes per texel, row-major, [`ATLAS_SIDE`] square.
    texels: Vec<u8>,
    slots: HashMap<Key, Option<Slot>>,
    /// Shelves: (top, height, next free x).
    shelves: Vec<(u32, u32, u32)>,
    /// Rows changed since the last upload (first, end).
    dirty: Option<(u32, u32)>,
}

impl Default for Atlas {
    fn default() -> Atlas {
        Atlas::new()
    }
}

impl Atlas {
    /// An empty atlas (every texel clear, all of it to upload).
    pub fn new() -> Atlas {
        Atlas {
            texels: vec![0; (ATLAS_SIDE * ATLAS_SIDE * 2) as usize],
            slots: HashMap::new(),
            shelves: Vec::new(),
            dirty: Some((0, ATLAS_SIDE)),
        }
    }

    /// Forget every glyph (the atlas was full); the next frame rasterises what it needs again.
    pub fn clear(&mut self) {
        *self = Atlas::new();
    }

    /// The texels, two bytes each.
    pub fn texels(&self) -> &[u8] {
        &self.texels
    }

    /// The rows changed since the last call (first, end), to upload.
    pub fn take_dirty_rows(&mut self) -> Option<(u32, u32)> {
        self.dirty.take()
    }

    /// Room for a `w × h` bitmap: the first shelf it fits, or a new one.
    fn allocate(&mut self, w: u32, h: u32) -> Option<(u32, u32)> {
        if w > ATLAS_SIDE || h > ATLAS_SIDE {
            return None;
        }
        if let Some(s) = self.shelves.iter_mut().find(|s| s.1 >= h && s.1 <= h + h / 4 + 2 && s.2 + w <= ATLAS_SIDE) {
            s.2 += w;
            return Some((s.2 - w, s.0));
        }
        let top = self.shelves.last().map_or(0, |s| s.0 + s.1);
        if top + h > ATLAS_SIDE {
            return None;
        }
        self.shelves.push((top, h, w));
        Some((0, top))
    }

    /// Glyph `id` at cap height `cap_px`, rasterised on first use; `Err` when the atlas is full.
    /// `Ok(None)` for a glyph without ink (a space).
    pub fn slot(&mut self, id: GlyphId, cap_px: f32) -> Result<Option<Slot>, Full> {
        let key = Key { glyph: id.0, quarter_px: (cap_px * 4.0).round().max(1.0) as u32 };
        if let Some(s) = self.slots.get(&key) {
            return Ok(*s);
        }
        let Some(f) = font() else { return Ok(None) };
        let cap = key.quarter_px as f32 / 4.0;
        let glyph = id.with_scale_and_position(scale_of(cap), point(0.0, 0.0));
        let Some(outline) = f.as_scaled(scale_of(cap)).outline_glyph(glyph) else {
            self.slots.insert(key, None);
            return Ok(None);
        };
        let bounds = outline.px_bounds();
        let pad = halo_px(cap).ceil() as u32 + 1;
        let (gw, gh) = (bounds.width().ceil() as u32, bounds.height().ceil() as u32);
        let (w, h) = (gw + 2 * pad, gh + 2 * pad);
        let mut coverage = vec![0.0f32; (w * h) as usize];
        outline.draw(|x, y, c| {
            if x < gw && y < gh {
                coverage[((y + pad) * w + x + pad) as usize] = c.clamp(0.0, 1.0);
            }
        });
        let halo = widen(&coverage, w, h, halo_px(cap));
        let (x0, y0) = self.allocate(w, h).ok_or(Full)?;
        for y in 0..h {
            for x in 0..w {
                let k = (y * w + x) as usize;
                let t = (((y0 + y) * ATLAS_SIDE + x0 + x) * 2) as usize;
                self.texels[t] = (coverage[k] * 255.0).round() as u8;
                self.texels[t + 1] = (halo[k] * 255.0).round() as u8;
            }
        }
        self.dirty = Some(self.dirty.map_or((y0, y0 + h), |(a, b)| (a.min(y0), b.max(y0 + h))));
        let slot =
            Slot { texel: [x0, y0, w, h], bearing_px: Vec2::new(bounds.min.x - pad as f32, bounds.min.y - pad as f32) };
        self.slots.insert(key, Some(slot));
        Ok(Some(slot))
    }

    /// The glyph quads of `runs`, their anchors placed by `project` (world m → px, y down;
    /// `None` behind the camera). Pens start on whole pixels so that glyphs stay crisp.
    /// `Err` when the atlas filled up part-way.
    pub fn quads(
        &mut self,
        runs: &[TextRun],
        project: impl Fn(glam::Vec3) -> Option<Vec2>,
    ) -> Result<Vec<GlyphInstance>, Full> {
        let mut out = Vec::new();
        for run in runs {
            let at = match run.anchor_m {
                Some(a) => match project(a) {
                    Some(p) => p + Vec2::new(run.at_px.x, -run.at_px.y),
                    None => continue,
                },
                None => run.at_px,
            };
            if !at.is_finite() || !run.cap_px.is_finite() {
                continue;
            }
            let (glyphs, width) = layout(&run.text, run.cap_px);
            let origin = match run.align {
                Align::Left => at,
                Align::Center => at + Vec2::new(-0.5 * width, 0.5 * run.cap_px),
            }
            .round();
            for (id, x) in glyphs {
                let Some(slot) = self.slot(id, run.cap_px)? else { continue };
                let p = origin + Vec2::new(x.round(), 0.0) + slot.bearing_px;
                let [tx, ty, tw, th] = slot.texel.map(|t| t as f32);
                out.push(GlyphInstance {
                    rect_px: [p.x, p.y, p.x + tw, p.y + th],
                    texel: [tx, ty, tx + tw, ty + th],
                    ink: run.ink,
                    halo: run.halo,
                });
            }
        }
        Ok(out)
    }
}

/// The atlas has no room left for another glyph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Full;

/// `coverage` (`w × h`) widened by a disc of radius `r` px: each texel the largest coverage
/// within `r`, faded over the last pixel so that the halo's edge is smooth.
fn widen(coverage: &[f32], w: u32, h: u32, r: f32) -> Vec<f32> {
    let reach = r.ceil() as i32 + 1;
    let (w, h) = (w as i32, h as i32);
    let mut out = vec![0.0f32; coverage.len()];
    for y in 0..h {
        for x in 0..w {
            let mut best = 0.0f32;
            for dy in -reach..=reach {
                for dx in -reach..=reach {
                    let (sx, sy) = (x + dx, y + dy);
                    if sx < 0 || sy < 0 || sx >= w || sy >= h {
                        continue;
                    }
                    let c = coverage[(sy * w + sx) as usize];
                    if c > best {
                        let fade = (r + 0.5 - ((dx * dx + dy * dy) as f32).sqrt()).clamp(0.0, 1.0);
                        best = best.max(c * fade);
                    }
                }
            }
            out[(y * w + x) as usize] = best;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::palette;

    fn run(text: &str, cap_px: f32, align: Align) -> TextRun {
        let (ink, halo) = palette::text();
        TextRun { anchor_m: None, at_px: Vec2::new(100.0, 100.0), text: text.into(), cap_px, align, ink, halo }
    }

    fn ink_of(atlas: &Atlas, s: &Slot, channel: usize) -> u32 {
        let [x0, y0, w, h] = s.texel;
        let mut sum = 0;
        for y in y0..y0 + h {
            for x in x0..x0 + w {
                sum += u32::from(atlas.texels()[((y * ATLAS_SIDE + x) * 2) as usize + channel]);
            }
        }
        sum
    }

    #[test]
    fn a_glyph_is_rasterised_once_per_size_with_a_halo_wider_than_its_ink() {
        let f = font().expect("font");
        let mut atlas = Atlas::new();
        let a = atlas.slot(f.glyph_id('a'), 15.0).expect("room").expect("ink");
        assert_eq!(atlas.slot(f.glyph_id('a'), 15.0), Ok(Some(a)));
        let big = atlas.slot(f.glyph_id('a'), 30.0).expect("room").expect("ink");
        assert!(big.texel[2] > a.texel[2] && big.texel[3] > a.texel[3]);
        let (ink, halo) = (ink_of(&atlas, &a, 0), ink_of(&atlas, &a, 1));
        assert!(ink > 255 * 10, "{ink}");
        assert!(halo > ink + ink / 2, "{halo} vs {ink}");
        // A space has no ink and takes no texels.
        assert_eq!(atlas.slot(f.glyph_id(' '), 15.0), Ok(None));
    }

    #[test]
    fn runs_become_one_quad_per_inked_glyph_on_whole_pixels() {
        let mut atlas = Atlas::new();
        let quads = atlas.quads(&[run("t = 1.50 s", 15.0, Align::Left)], |_| None).expect("room");
        assert_eq!(quads.len(), 7);
        for q in &quads {
            assert!(q.rect_px.iter().all(|v| v.fract() == 0.0), "{q:?}");
            assert_eq!(q.rect_px[2] - q.rect_px[0], q.texel[2] - q.texel[0]);
        }
        // Left-aligned runs start at their point; centred runs straddle it.
        assert!(quads[0].rect_px[0] >= 95.0 && quads[0].rect_px[0] <= 101.0);
        let centred = atlas.quads(&[run("88", 15.0, Align::Center)], |_| None).expect("room");
        let (lo, hi) = (centred[0].rect_px[0], centred[1].rect_px[2]);
        assert!(((lo + hi) / 2.0 - 100.0).abs() <= 2.0, "{lo} {hi}");
        let (top, bottom) = (centred[0].rect_px[1], centred[0].rect_px[3]);
        assert!(((top + bottom) / 2.0 - 100.0).abs() <= 2.0, "{top} {bottom}");
    }

    #[test]
    fn anchored_runs_follow_the_projection_and_are_dropped_behind_the_camera() {
        let mut atlas = Atlas::new();
        let mut r = run("Z", 12.0, Align::Center);
        r.anchor_m = Some(glam::Vec3::ONE);
        r.at_px = Vec2::new(0.0, 10.0);
        let seen = atlas.quads(std::slice::from_ref(&r), |_| Some(Vec2::new(50.0, 50.0))).expect("room");
        // 10 px up from the projected point.
        let mid = 0.5 * (seen[0].rect_px[1] + seen[0].rect_px[3]);
        assert!((mid - 40.0).abs() <= 2.0, "{mid}");
        assert!(atlas.quads(&[r], |_| None).expect("room").is_empty());
    }

    #[test]
    fn a_full_atlas_says_so_and_clears() {
        let f = font().expect("font");
        let mut atlas = Atlas::new();
        let mut full = false;
        'fill: for size in 40..400 {
            for c in "ABCDEFGHIJKLMNOPQRSTUVWXYZ".chars() {
                if atlas.slot(f.glyph_id(c), size as f32).is_err() {
                    full = true;
                    break 'fill;
                }
            }
        }
        assert!(full);
        atlas.clear();
        assert!(atlas.slot(f.glyph_id('A'), 40.0).is_ok());
        assert_eq!(atlas.take_dirty_rows(), Some((0, ATLAS_SIDE)));
        assert_eq!(atlas.take_dirty_rows(), None);
    }
}
