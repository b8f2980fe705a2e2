//! The 3D view's text (issue 16, item 4): captions, the key and the labels on the picture,
//! set in the embedded DejaVu Sans ([`crate::fonts`]) and rasterised per pixel size, so that
//! they are crisp at any frame size or UI scale and write any name a user types (Greek, accents,
//! `@`, `ε`). It replaces a stroke font whose "i" read like "|" and which drew every non-ASCII
//! character as `?`.
//!
//! [`TextRun`] is what the draw list asks for (CPU only, testable); [`atlas`] rasterises glyphs
//! into a two-channel atlas (coverage and halo) and turns runs into glyph quads; [`gpu`] uploads
//! the atlas and draws the quads over the 3D pass.

pub mod atlas;
pub mod gpu;

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, GlyphId, PxScale, ScaleFont};
use glam::{Vec2, Vec3};

use super::palette::Rgba;

/// Where a run sits relative to its point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Align {
    /// The point is the left end of the baseline.
    Left,
    /// The point is the centre of the text's cap-height box.
    Center,
}

/// One line of text to draw over the 3D view.
#[derive(Clone, Debug, PartialEq)]
pub struct TextRun {
    /// A world point (m) the text follows, or `None` for a fixed place on screen.
    pub anchor_m: Option<Vec3>,
    /// Anchored: the offset (px, y up) from the anchor's projection; on screen: pixels from the
    /// top-left corner (y down).
    pub at_px: Vec2,
    /// The text (one line).
    pub text: String,
    /// Cap height (px): the height of "H".
    pub cap_px: f32,
    /// How the run sits on its point.
    pub align: Align,
    /// The letters' colour.
    pub ink: Rgba,
    /// The halo drawn round them so that they read on any background.
    pub halo: Rgba,
}

/// The embedded font, parsed once (`None` only if the embedded bytes were not a font, which
/// `the_embedded_font_parses` rules out).
pub fn font() -> Option<&'static FontRef<'static>> {
    static FONT: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(crate::fonts::DEJAVU_SANS).ok()).as_ref()
}

/// Cap height as a fraction of ab_glyph's pixel scale (ascent − descent): measured from "H".
fn cap_per_scale() -> f32 {
    static RATIO: OnceLock<f32> = OnceLock::new();
    *RATIO.get_or_init(|| {
        let Some(f) = font() else { return 0.63 };
        let h = f.outline(f.glyph_id('H')).map_or(0.0, |o| o.bounds.height());
        let r = h / f.height_unscaled();
        if r.is_finite() && r > 0.1 { r } else { 0.63 }
    })
}

/// The ab_glyph scale that gives cap height `cap_px`.
pub fn scale_of(cap_px: f32) -> PxScale {
    PxScale::from(cap_px.max(1.0) / cap_per_scale())
}

/// The glyphs of `text` at cap height `cap_px` with their pen positions (px from the run's
/// left end, kerned), and the run's advance width.
pub fn layout(text: &str, cap_px: f32) -> (Vec<(GlyphId, f32)>, f32) {
    let Some(f) = font() else { return (Vec::new(), 0.0) };
    let scaled = f.as_scaled(scale_of(cap_px));
    let mut x = 0.0;
    let mut prev: Option<GlyphId> = None;
    let mut out = Vec::with_capacity(text.len());
    for c in text.chars().filter(|c| !c.is_control()) {
        let id = scaled.glyph_id(c);
        if let Some(p) = prev {
            x += scaled.kern(p, id);
        }
        out.push((id, x));
        x += scaled.h_advance(id);
        prev = Some(id);
    }
    (out, x)
}

/// The width of `text` in pixels at cap height `cap_px`.
pub fn width_px(text: &str, cap_px: f32) -> f32 {
    layout(text, cap_px).1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_embedded_font_parses_and_its_cap_height_is_measured() {
        assert!(font().is_some());
        // DejaVu Sans: cap height 1493 of 2384 units (ascent 1901, descent 483).
        assert!((cap_per_scale() - 1493.0 / 2384.0).abs() < 0.01, "{}", cap_per_scale());
    }

    #[test]
    fn widths_are_proportional_and_grow_with_the_size() {
        assert!(width_px("i", 12.0) < 0.6 * width_px("W", 12.0));
        let (a, b) = (width_px("ABFTSMC", 12.0), width_px("ABFTSMC", 24.0));
        assert!((b / a - 2.0).abs() < 0.02, "{a} {b}");
        assert_eq!(width_px("", 12.0), 0.0);
    }

    #[test]
    fn greek_accents_and_at_signs_have_glyphs_of_their_own() {
        let f = font().expect("font");
        for c in "ABFTSMC-SIGN@gains1 εζθψφ Ωδ t̄ é ü Ж".chars().filter(|c| *c != ' ') {
            assert_ne!(f.glyph_id(c).0, 0, "{c:?} would draw as the missing-glyph box");
        }
    }
}
