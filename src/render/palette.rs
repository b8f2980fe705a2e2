//! Colours of the scene, chosen from the Okabe-Ito palette so that they stay distinguishable for
//! colour-blind viewers; the effectiveness ramp also changes lightness, not only hue.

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

/// A healthy rotor (l = 1): Okabe-Ito sky blue.
pub fn healthy() -> Rgba {
    hex(0x56B4E9, 1.0)
}

/// A rotor at l = 0.875: Okabe-Ito bluish green, a stop between sky blue and yellow.
pub fn slightly_worn() -> Rgba {
    hex(0x009E73, 1.0)
}

/// A slightly degraded rotor (l = 0.75): Okabe-Ito yellow. The stop keeps the ramp from passing
/// through grey between the complementary blue and orange.
pub fn worn() -> Rgba {
    hex(0xF0E442, 1.0)
}

/// A half-effective rotor (l = 0.5): Okabe-Ito orange.
pub fn degraded() -> Rgba {
    hex(0xE69F00, 1.0)
}

/// A failed rotor (l = 0): Okabe-Ito vermillion, darkened.
pub fn failed() -> Rgba {
    hex(0xA33A00, 1.0)
}

/// The colour of a rotor of effectiveness `l` in [0, 1]: sky blue (1), bluish green (0.875),
/// yellow (0.75), orange (0.5), dark vermillion (0); saturated all the way, lightness falling
/// towards failure.
pub fn effectiveness(l: f32) -> Rgba {
    let l = if l.is_finite() { l.clamp(0.0, 1.0) } else { 0.0 };
    if l >= 0.875 {
        mix(slightly_worn(), healthy(), (l - 0.875) * 8.0)
    } else if l >= 0.75 {
        mix(worn(), slightly_worn(), (l - 0.75) * 8.0)
    } else if l >= 0.5 {
        mix(degraded(), worn(), (l - 0.5) * 4.0)
    } else {
        mix(failed(), degraded(), l * 2.0)
    }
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

/// Thrust arrows: Okabe-Ito blue (darker than any rotor colour).
pub fn thrust() -> Rgba {
    hex(0x0072B2, 1.0)
}

/// Body axes x, y, z: vermillion, bluish green, black (each also labelled; blue is the thrust's).
pub fn axes() -> [Rgba; 3] {
    [hex(0xD55E00, 1.0), hex(0x009E73, 1.0), hex(0x111111, 1.0)]
}

/// The flown trail (newest end; it fades towards the background with age).
pub fn trail() -> Rgba {
    hex(0x1B1F24, 1.0)
}

/// The desired trajectory: Okabe-Ito reddish purple.
pub fn desired() -> Rgba {
    hex(0xCC79A7, 1.0)
}

/// The vehicles' colours when ghosts fly (issue 6), sRGB `0xRRGGBB`: the primary vehicle first.
/// None is on the rotor-effectiveness ramp (sky blue, bluish green, yellow, orange, dark
/// vermillion), so a ghost's tint never reads as a rotor's health: blue, magenta, purple,
/// olive, brown (near the failed rotor's dark vermillion: last but one) and navy; the first two
/// (the usual pair) the most apart. The plots use the same hues, lightened for the dark theme
/// (`crate::ui::plots::vehicle_colour`).
pub const VEHICLE_HEX: [u32; 6] = [0x0072B2, 0xC51B7D, 0x7B3294, 0x6B8E23, 0x8C510A, 0x2C3E91];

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
        // Saturation (max − min of the channels) stays well above a grey's.
        for k in 0..=40 {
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
