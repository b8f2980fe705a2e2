//! Every colour with a meaning, in one place (issue 16, item 3): one role per hue family, so
//! that a colour never means two things in one view. sRGB hex codes, `0xRRGGBB`; the 3D view
//! converts them to linear light (`crate::render::palette`), the plots and figures take them as
//! they are. Each role has a variant for light backgrounds (the 3D view, the paper figures) and
//! one for the window's dark plots.
//!
//! The tests below hold the palette to stated distances in OKLab (Ottosson 2020), for normal
//! vision and under the three colour-vision deficiencies (Machado, Oliveira & Fernandes 2009,
//! severity 1): between roles seen together, within a role, against the backgrounds each is
//! drawn on, and a hue rule (hues of different roles at least 25 degrees apart) that catches
//! what distance alone does not: the reported look-alikes (a magenta ghost beside a pink
//! desired path, a blue vehicle beside sky-blue rotors) were 0.16 and 0.20 apart in OKLab but
//! shared a hue.
//!
//! Okabe-Ito colours are kept where they fit (the first vehicle, the z, φ and θ channels, the
//! ramp's orange and vermilion, ε on the dark plots); the rest were found by a constrained
//! search over the same tests.

/// A colour for light backgrounds and one for the dark plots.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pair {
    /// On light backgrounds: the 3D view, the paper figures.
    pub light: u32,
    /// On the window's dark plots and panels.
    pub dark: u32,
}

/// The vehicles (the primary first, then each ghost) in the 3D view and on light figures:
/// blue, violet, teal, indigo, deep purple and slate navy, apart from the rotor ramp's warm
/// hues and the desired path's magenta.
pub const VEHICLES_LIGHT: [u32; 6] = [0x0072B2, 0x644DCD, 0x106A62, 0x143EB3, 0x592186, 0x1A486A];
/// The vehicles on the dark plots and the run panel.
pub const VEHICLES_DARK: [u32; 6] = [0x378FC5, 0x9068EB, 0x91F5EE, 0x9A9DF9, 0xA78EA5, 0x42CFEF];
/// The desired path and the tracking plots' reference: the only magenta.
pub const DESIRED: Pair = Pair { light: 0xA2288D, dark: 0xCD4DA7 };
/// The rotor-effectiveness ramp at l = 1, 0.875, 0.75, 0.5 and 0: white (healthy, a neutral
/// no vehicle uses), golden yellow, orange, vermilion, dark rust; lightness falls towards
/// failure under every colour-vision deficiency too.
pub const RAMP: [u32; 5] = [0xFFFFFF, 0xFFC91C, 0xE69F00, 0xD55E00, 0x8B3F0C];
/// The effectiveness of each [`RAMP`] stop.
pub const RAMP_AT: [f32; 5] = [1.0, 0.875, 0.75, 0.5, 0.0];
/// Thrust arrows and their sleeves: a dark umber, near neutral (every hue family is taken).
pub const THRUST: u32 = 0x3A2F25;
/// The body axes x, y, z: crimson, green, black.
pub const AXES: [u32; 3] = [0xBE183C, 0x06972B, 0x111111];
/// The channels z, φ, θ, ψ of one vehicle flying alone, on light figures.
pub const CHANNELS_LIGHT: [u32; 4] = [0x0072B2, 0xE69F00, 0x009E73, 0xAB65E8];
/// The channels on the dark plots.
pub const CHANNELS_DARK: [u32; 4] = [0x56B4E9, 0xE69F00, 0x009E73, 0xA768F2];
/// Fault onsets: red.
pub const FAULT: Pair = Pair { light: 0xB71B2F, dark: 0xDF5440 };
/// The barrier's ±ε: olive gold on light backgrounds, yellow on dark.
pub const EPSILON: Pair = Pair { light: 0x7C8028, dark: 0xF0E442 };
/// ±ζε, where the barrier phase begins: ε's hue, paler.
pub const ZETA_EPSILON: Pair = Pair { light: 0xAFB478, dark: 0xACAD82 };
/// Controller switches and gain edits: grey.
pub const EDIT: Pair = Pair { light: 0x9A9A9A, dark: 0xC8C8C8 };
/// The frozen traces of issue 17 (a run kept to compare with), on the dark plots (no light view
/// draws one): white, as every mid grey there is too near a vehicle, t-bar or the edit marks.
pub const FROZEN_DARK: u32 = 0xFFFFFF;
/// t̄, the instant the barrier phase starts: near black, dark grey.
pub const T_BAR: Pair = Pair { light: 0x242424, dark: 0x606060 };

/// `hex` as sRGB bytes.
pub const fn rgb(hex: u32) -> [u8; 3] {
    let [_, r, g, b] = hex.to_be_bytes();
    [r, g, b]
}

#[cfg(test)]
mod tests;
