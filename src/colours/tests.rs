#![allow(clippy::excessive_precision)] // (The published matrices, digit for digit.)

//! The palette's distances (see the module's doc): OKLab (Ottosson 2020) and the Machado,
//! Oliveira & Fernandes (2009) deficiency matrices at severity 1, applied in linear RGB.

use super::*;

/// Between colours of roles seen together and within a role: normal vision.
const APART: f32 = 0.10;
/// The same under each colour-vision deficiency (one chroma axis collapses: five JND).
const APART_CVD: f32 = 0.05;
/// Against the backgrounds a colour is drawn on.
const FROM_BACKGROUND: f32 = 0.10;
/// Hues of different roles (both with chroma at least [`CHROMATIC`]).
const HUE_APART_DEG: f32 = 25.0;
/// And their distance ignoring lightness.
const AB_APART: f32 = 0.08;
const CHROMATIC: f32 = 0.05;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Vision {
    Normal,
    Deutan,
    Protan,
    Tritan,
}

const VISIONS: [Vision; 4] = [Vision::Normal, Vision::Deutan, Vision::Protan, Vision::Tritan];

fn linear(hex: u32) -> [f32; 3] {
    rgb(hex).map(|c| {
        let c = f32::from(c) / 255.0;
        if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
    })
}

fn simulate(c: [f32; 3], v: Vision) -> [f32; 3] {
    let m = match v {
        Vision::Normal => return c,
        Vision::Deutan => {
            [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]]
        }
        Vision::Protan => {
            [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]]
        }
        Vision::Tritan => {
            [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.303900]]
        }
    };
    std::array::from_fn(|i| (m[i][0] * c[0] + m[i][1] * c[1] + m[i][2] * c[2]).clamp(0.0, 1.0))
}

fn oklab(hex: u32, v: Vision) -> [f32; 3] {
    let [r, g, b] = simulate(linear(hex), v);
    let l = (0.4122214708 * r + 0.5363325363 * g + 0.0514459929 * b).cbrt();
    let m = (0.2119034982 * r + 0.6806995451 * g + 0.1073969566 * b).cbrt();
    let s = (0.0883024619 * r + 0.2817188376 * g + 0.6299787005 * b).cbrt();
    [
        0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s,
        1.9779984951 * l - 2.4285922050 * m + 0.4505937099 * s,
        0.0259040371 * l + 0.7827717662 * m - 0.8086757660 * s,
    ]
}

fn distance(a: u32, b: u32, v: Vision) -> f32 {
    let (p, q) = (oklab(a, v), oklab(b, v));
    (0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f32>().sqrt()
}

/// (hue angle in degrees, chroma), normal vision.
fn hue(hex: u32) -> (f32, f32) {
    let [_, a, b] = oklab(hex, Vision::Normal);
    (b.atan2(a).to_degrees(), a.hypot(b))
}

/// One role as a view shows it.
struct Role {
    name: &'static str,
    colours: Vec<u32>,
    /// ε and ζε are meant to look related: the hue rule does not hold between them.
    family: Option<&'static str>,
}

fn role(name: &'static str, colours: &[u32]) -> Role {
    Role { name, colours: colours.to_vec(), family: None }
}

/// The roles each view shows together, with the backgrounds they are drawn on.
fn views() -> Vec<(&'static str, Vec<Role>, Vec<u32>)> {
    let barrier = |name, c| Role { name, colours: vec![c], family: Some("barrier") };
    let plot_marks = |dark: bool| {
        let pick = |p: Pair| if dark { p.dark } else { p.light };
        vec![
            role("desired", &[pick(DESIRED)]),
            role("fault onset", &[pick(FAULT)]),
            barrier("±ε", pick(EPSILON)),
            barrier("±ζε", pick(ZETA_EPSILON)),
            role("edits", &[pick(EDIT)]),
            role("t-bar", &[pick(T_BAR)]),
        ]
    };
    let with = |first: Role, mut rest: Vec<Role>| {
        rest.insert(0, first);
        rest
    };
    let dark_plot = vec![0x1B1B1B, 0x272727, 0x3C3C3C];
    let light_plot = vec![0xFFFFFF, 0xF8F8F8, 0xD2D2D2];
    let scene = vec![0xC9D6E3, 0xF2F1EC, 0xE3E1D8, 0xB9BEC5, 0x8A919B];
    vec![
        (
            "3D view",
            vec![
                role("vehicles", &VEHICLES_LIGHT),
                role("desired", &[DESIRED.light]),
                // (The healthy stop is white: it is checked against the scene below.)
                role("rotor ramp", &RAMP),
                role("thrust", &[THRUST]),
                role("axes", &AXES),
            ],
            scene,
        ),
        ("dark plots, one vehicle", with(role("channels", &CHANNELS_DARK), plot_marks(true)), dark_plot.clone()),
        // (A frozen run makes the plots overlay vehicles: it never shows with the channels.)
        (
            "dark plots, ghosts",
            with(role("vehicles", &VEHICLES_DARK), with(role("frozen", &[FROZEN_DARK]), plot_marks(true))),
            dark_plot,
        ),
        ("light figures, channels", with(role("channels", &CHANNELS_LIGHT), plot_marks(false)), light_plot.clone()),
        ("light figures, vehicles", with(role("vehicles", &VEHICLES_LIGHT), plot_marks(false)), light_plot),
        // (The panel's own fill and egui's darker window fill; no grid there.)
        ("run panel", vec![role("vehicles", &VEHICLES_DARK), role("rotor ramp", &RAMP)], vec![0x1B1B1B, 0x272727]),
    ]
}

#[test]
fn oklab_matches_the_reference_values() {
    let [l, a, b] = oklab(0x0072B2, Vision::Normal);
    assert!((l - 0.532).abs() < 2e-3 && (a + 0.057).abs() < 2e-3 && (b + 0.118).abs() < 2e-3, "{l} {a} {b}");
    let [l, a, b] = oklab(0xFFFFFF, Vision::Normal);
    assert!((l - 1.0).abs() < 1e-3 && a.abs() < 1e-3 && b.abs() < 1e-3);
    assert!((distance(0xC51B7D, 0xCC79A7, Vision::Normal) - 0.162).abs() < 2e-3);
}

#[test]
fn roles_seen_together_are_apart_for_every_kind_of_vision() {
    for (view, roles, _) in views() {
        for (i, a) in roles.iter().enumerate() {
            for b in &roles[i + 1..] {
                for (&x, &y) in a.colours.iter().flat_map(|x| b.colours.iter().map(move |y| (x, y))) {
                    for v in VISIONS {
                        let d = distance(x, y, v);
                        let min = if v == Vision::Normal { APART } else { APART_CVD };
                        assert!(d >= min, "{view}: {} {x:06X} and {} {y:06X} are {d:.3} apart ({v:?})", a.name, b.name);
                    }
                }
            }
        }
    }
}

#[test]
fn roles_seen_together_have_hues_of_their_own() {
    // The defects reported: both pairs were far apart in OKLab but shared a hue.
    assert!(hue_gap(0xC51B7D, 0xCC79A7) < HUE_APART_DEG && hue_gap(0x0072B2, 0x56B4E9) < HUE_APART_DEG);
    for (view, roles, _) in views() {
        for (i, a) in roles.iter().enumerate() {
            for b in roles[i + 1..].iter().filter(|b| a.family.is_none() || a.family != b.family) {
                for &x in &a.colours {
                    for &y in &b.colours {
                        let ((_, cx), (_, cy)) = (hue(x), hue(y));
                        if cx < CHROMATIC || cy < CHROMATIC {
                            continue;
                        }
                        let [_, ax, bx] = oklab(x, Vision::Normal);
                        let [_, ay, by] = oklab(y, Vision::Normal);
                        let ab = (ax - ay).hypot(bx - by);
                        assert!(
                            hue_gap(x, y) >= HUE_APART_DEG && ab >= AB_APART,
                            "{view}: {} {x:06X} and {} {y:06X} share a hue ({:.1} deg, {ab:.3})",
                            a.name,
                            b.name,
                            hue_gap(x, y)
                        );
                    }
                }
            }
        }
    }
}

fn hue_gap(x: u32, y: u32) -> f32 {
    let d = (hue(x).0 - hue(y).0).abs() % 360.0;
    d.min(360.0 - d)
}

#[test]
fn colours_within_a_role_are_apart() {
    for (view, roles, _) in views() {
        for r in &roles {
            for (i, &x) in r.colours.iter().enumerate() {
                for &y in &r.colours[i + 1..] {
                    for v in VISIONS {
                        let d = distance(x, y, v);
                        let min = if v == Vision::Normal { APART } else { APART_CVD };
                        assert!(d >= min, "{view}: {} {x:06X} and {y:06X} are {d:.3} apart ({v:?})", r.name);
                    }
                }
            }
        }
    }
}

#[test]
fn every_colour_stands_out_from_its_backgrounds() {
    for (view, roles, backgrounds) in views() {
        for r in &roles {
            // The healthy rotor is white on purpose (a neutral no vehicle uses); its disc's
            // blades and rim outline it against the light sky.
            for &c in r.colours.iter().filter(|c| !(r.name == "rotor ramp" && **c == RAMP[0] && view == "3D view")) {
                for &bg in &backgrounds {
                    for v in VISIONS {
                        let d = distance(c, bg, v);
                        assert!(d >= FROM_BACKGROUND, "{view}: {} {c:06X} on {bg:06X} is {d:.3} ({v:?})", r.name);
                    }
                }
            }
        }
    }
}

#[test]
fn the_ramp_darkens_towards_failure_for_every_kind_of_vision() {
    for v in VISIONS {
        let l: Vec<f32> = RAMP.iter().map(|&c| oklab(c, v)[0]).collect();
        assert!(l.windows(2).all(|p| p[0] - p[1] >= 0.05), "{v:?}: {l:?}");
    }
    assert!(RAMP_AT.windows(2).all(|p| p[0] > p[1]) && RAMP_AT[0] == 1.0 && RAMP_AT[4] == 0.0);
}
