//! The one embedded font, DejaVu Sans 2.37 (`LICENSES/DejaVu.txt`): the sweep maps' text and
//! the 3D view's captions, key and labels (issue 16, item 4). Its coverage (Latin, Greek,
//! Cyrillic, arrows and maths signs) writes any controller name or ε, ζ, θ a user types.

/// DejaVu Sans, the TrueType file's bytes.
pub const DEJAVU_SANS: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");
