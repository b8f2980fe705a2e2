//! Colours of the scene in linear light. The colours with a meaning (vehicles, the desired
//! path, the rotor ramp, thrust, axes) come from `crate::colours`, where their distances are
//! tested; the rest (ground, sky, airframe, text) are neutral greys.

use crate::colours::{self, RAMP, RAMP_AT};

/// A linear-RGB colour with alpha, as the shaders take it.
pub type Rgba = [f32; 4];

/// sRGB byte → linear intensity.
fn srgb_to_linear(c: u8) -> f32 {
    let c = f32::from(c) / 255.0;
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

/// A colour from its sRGB hex code `0xRRGGBB` and an alpha in [0, 1].
pub fn hex(rgb: u32, alpha: f32) -> Rgba {
    let [_, r, g, b] = rgb.to_be_bytes();
    [srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b), alpha]
}

/// `c` with its alpha replaced.
pub fn with_alpha(c: Rgba, alpha: f32) -> Rgba {
    [c[0], c[1], c[2], alpha]
}

/// Linear interpolation of two colours, `t` in [0, 1].
pub fn mix(a: Rgba, b: Rgba, t: f32) -> Rgba {
    let t = t.clamp(0.0, 1.0);
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t, a[3] + (b[3] - a[3]) * t]
}

/// A healthy rotor (l = 1): white, a neutral that no vehicle uses (`crate::colours::RAMP`).
pub fn healthy() -> Rgba {
    hex(RAMP[0], 1.0)
}

/// A rotor at l = 0.875: golden yellow.
pub fn slightly_worn() -> Rgba {
    hex(RAMP[1], 1.0)
}

/// A rotor at l = 0.75: Okabe-Ito orange.
pub fn worn() -> Rgba {
    hex(RAMP[2], 1.0)
}

/// A half-effective rotor (l = 0.5): Okabe-Ito vermilion.
pub fn degraded() -> Rgba {
    hex(RAMP[3], 1.0)
}

/// A failed rotor (l = 0): dark rust.
pub fn failed() -> Rgba {
    hex(RAMP[4], 1.0)
}

/// The colour of a rotor of effectiveness `l` in [0, 1], interpolated between the stops of
/// `crate::colours::RAMP` at `RAMP_AT`: white (1), golden yellow (0.875), orange (0.75),
/// vermilion (0.5), dark rust (0); lightness falls towards failure.
pub fn effectiveness(l: f32) -> Rgba {
    let l = if l.is_finite() { l.clamp(0.0, 1.0) } else { 0.0 };
    for k in 1..RAMP.len() {
        let (hi, lo) = (RAMP_AT[k - 1], RAMP_AT[k]);
        if l >= lo {
            return mix(hex(RAMP[k], 1.0), hex(RAMP[k - 1], 1.0), (l - lo) / (hi - lo));
        }
    }
    failed()
}

/// The airframe body.
pub fn body() -> Rgba {
    hex(0x3A3F47, 1.0)
}

/// The arms.
pub fn arm() -> Rgba {
    hex(0x6B7280, 1.0)
}

/// The nose marker and the front (+x body) arm: white, apart from every rotor colour.
pub fn nose() -> Rgba {
    hex(0xFAFAFA, 1.0)
}

/// The rotor blades.
pub fn blade() -> Rgba {
    hex(0x202225, 1.0)
}

/// Thrust arrows and their sleeves: dark umber (`crate::colours::THRUST`).
pub fn thrust() -> Rgba {
    hex(colours::THRUST, 1.0)
}

/// Body axes x, y, z: crimson, green, black (each also labelled).
pub fn axes() -> [Rgba; 3] {
    colours::AXES.map(|c| hex(c, 1.0))
}

/// The flown trail (newest end; it fades towards the background with age).
pub fn trail() -> Rgba {
    hex(0x1B1F24, 1.0)
}

/// The desired trajectory: magenta, no other role's hue (`crate::colours::DESIRED`).
pub fn desired() -> Rgba {
    hex(colours::DESIRED.light, 1.0)
}

/// The vehicles' colours when ghosts fly (issue 6), sRGB `0xRRGGBB`, the primary vehicle
/// first: `crate::colours::VEHICLES_LIGHT` (blue, violet, teal, indigo, deep purple, slate
/// navy), none on the rotor ramp's warm hues or the desired path's magenta. The plots use
/// their dark-theme variants (`crate::ui::plots::vehicle_colour`).
pub const VEHICLE_HEX: [u32; 6] = colours::VEHICLES_LIGHT;

/// Vehicle `i`'s colour (wrapping past the last).
pub fn vehicle(i: usize) -> Rgba {
    hex(VEHICLE_HEX[i % VEHICLE_HEX.len()], 1.0)
}

/// The grey a lost vehicle's colours are mixed towards (issue 6): it reads as faded beside the
/// flying ones, and stays apart from the ground and the grid.
pub fn lost() -> Rgba {
    hex(0xA7ACB3, 1.0)
}

/// How far (0 … 1) a lost vehicle's colours are mixed towards [`lost`].
pub const LOST_FADE: f32 = 0.65;

/// A ghost's shadow disc: lighter than the primary vehicle's [`shadow`].
pub fn ghost_shadow() -> Rgba {
    hex(0x000000, 0.10)
}

/// Minor and major ground-grid lines.
pub fn grid() -> (Rgba, Rgba) {
    (hex(0xB9BEC5, 1.0), hex(0x8A919B, 1.0))
}

/// The ground plate under the grid.
pub fn ground() -> Rgba {
    hex(0xE3E1D8, 1.0)
}

/// The shadow disc and drop line.
pub fn shadow() -> Rgba {
    hex(0x000000, 0.16)
}

/// Text, and the halo drawn under it.
pub fn text() -> (Rgba, Rgba) {
    (hex(0x15181C, 1.0), hex(0xFFFFFF, 0.85))
}

/// The background gradient: top and bottom of the frame.
pub fn sky() -> (Rgba, Rgba) {
    (hex(0xC9D6E3, 1.0), hex(0xF2F1EC, 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn distance(a: Rgba, b: Rgba) -> f32 {
        (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f32>().sqrt()
    }

    #[test]
    fn ramp_stops_are_the_named_colours() {
        for (l, c) in [
            (1.0, healthy()),
            (0.875, slightly_worn()),
            (0.75, worn()),
            (0.5, degraded()),
            (0.0, failed()),
            (f32::NAN, failed()),
        ] {
            assert!(distance(effectiveness(l), c) < 1e-6, "l = {l}");
        }
    }

    #[test]
    fn every_loss_of_five_percent_or_more_is_visibly_not_healthy() {
        // 0.1 in linear RGB is about 25 sRGB levels on the most changed channel.
        for k in 0..=95 {
            let l = k as f32 / 100.0;
            assert!(distance(effectiveness(l), healthy()) > 0.1, "l = {l}");
        }
    }

    #[test]
    fn ramp_never_fades_to_grey() {
        // Saturation (max − min of the channels) stays well above a grey's once a rotor has lost
        // a tenth (healthy is white on purpose: a neutral no vehicle uses).
        for k in 0..=36 {
            let c = effectiveness(k as f32 / 40.0);
            let (hi, lo) = (c[0].max(c[1]).max(c[2]), c[0].min(c[1]).min(c[2]));
            assert!(hi - lo > 0.25, "l = {}: {c:?}", k as f32 / 40.0);
        }
    }

    #[test]
    fn srgb_hex_decodes() {
        assert_eq!(hex(0xFFFFFF, 1.0), [1.0, 1.0, 1.0, 1.0]);
        assert_eq!(hex(0x000000, 0.5), [0.0, 0.0, 0.0, 0.5]);
    }
}
