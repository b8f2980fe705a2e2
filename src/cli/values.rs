//! The value parsers the command line's definitions ([`super::args`]) name: sizes, durations,
//! intervals, controllers, cameras and layouts. Each error names the value and the rule.

#[cfg(feature = "gui")]
use crate::headless::record::Layout;
#[cfg(feature = "gui")]
use crate::render::CameraPreset;
use crate::sim::control::ControllerKind;
#[cfg(feature = "gui")]
use crate::sim::ghost::GhostSpec;
use crate::sim::ghost::{ControllerListError, MAX_VEHICLES, parse_controller_list};

/// `--controllers a,b,...`: the primary vehicle's controller, then the ghosts'.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerList(pub Vec<ControllerKind>);

#[cfg(feature = "gui")]
impl ControllerList {
    /// The primary controller and the ghosts' specs (scenario gains).
    pub(super) fn split(&self) -> Option<(ControllerKind, Vec<GhostSpec>)> {
        let (first, rest) = self.0.split_first()?;
        Some((*first, rest.iter().map(|k| GhostSpec::of(*k)).collect()))
    }
}

#[cfg(feature = "gui")]
pub(super) fn parse_duration(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(format!("`{s}` is not a run length in seconds > 0")),
    }
}

#[cfg(feature = "gui")]
/// A `--ui-scale` factor inside [`crate::ui::state::UI_SCALE_RANGE`], or the flag's message.
pub fn check_ui_scale(x: f32) -> Result<f32, String> {
    let (lo, hi) = crate::ui::state::UI_SCALE_RANGE;
    if x.is_finite() && (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(format!("--ui-scale {x}: must be a factor in [{lo}, {hi}]"))
    }
}

#[cfg(feature = "gui")]
/// `--plot`'s value: a plot tab by its script name.
pub fn parse_plot_tab(s: &str) -> Result<crate::ui::plots::PlotTab, String> {
    crate::ui::plots::PlotTab::from_name(s).ok_or_else(|| {
        format!("unknown plot tab `{s}`; choose surfaces, gains, tracking, inputs, spectrum or portrait")
    })
}

#[cfg(feature = "gui")]
/// `--layout`'s value: full, 3d or present.
pub fn parse_layout(s: &str) -> Result<Layout, String> {
    Layout::from_name(s).ok_or_else(|| format!("unknown layout `{s}`; choose full, 3d or present"))
}

pub(super) fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{s}` is not a size WIDTHxHEIGHT in pixels, e.g. 1280x720");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h) = (w.trim().parse::<u32>().map_err(|_| bad())?, h.trim().parse::<u32>().map_err(|_| bad())?);
    if w == 0 || h == 0 {
        return Err(format!("`{s}`: width and height must be at least 1 pixel"));
    }
    Ok((w, h))
}

#[cfg(feature = "gui")]
/// `--camera`'s value: a camera preset's name.
pub fn parse_camera(s: &str) -> Result<CameraPreset, String> {
    CameraPreset::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = CameraPreset::ALL.iter().map(|p| p.name()).collect();
        format!("unknown camera `{s}`; choose one of {}", names.join(", "))
    })
}

pub(super) fn parse_every(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(format!("`{s}` is not a finite number of seconds >= 0")),
    }
}

/// `--controllers`' value: a comma list of controllers, each at most once. Errors name the
/// option and the rule.
pub fn parse_controllers(s: &str) -> Result<ControllerList, String> {
    parse_controller_list(s).map(ControllerList).map_err(|e| match e {
        ControllerListError::Unknown(name) => {
            let known: Vec<&str> = ControllerKind::names();
            format!("--controllers: unknown controller {name:?} (known: {})", known.join(", "))
        }
        ControllerListError::Twice(name) => format!(
            "--controllers: {name} is named twice (two vehicles on the same gains fly identically; \
             a second gain set is added from the window)"
        ),
        ControllerListError::TooMany(n) => {
            format!("--controllers: {n} controllers named, at most {MAX_VEHICLES} fly at once")
        }
    })
}

/// `--controller`'s value: a controller's name.
pub fn parse_controller(s: &str) -> Result<ControllerKind, String> {
    ControllerKind::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = ControllerKind::names();
        format!("unknown controller `{s}`; choose one of {}", names.join(", "))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controller_lists_name_the_rule_they_break() {
        let parse_controller_list = |list: &str| parse_controllers(list).map(|l| l.0);
        assert_eq!(
            parse_controller_list("abftsmc, abftsmc-sign"),
            Ok(vec![ControllerKind::Abftsmc, ControllerKind::AbftsmcSign])
        );
        let err = |list: &str| parse_controller_list(list).err().unwrap_or_else(|| panic!("{list} accepted"));
        let e = err("abftsmc,foo");
        assert!(e.contains("--controllers") && e.contains("\"foo\"") && e.contains("asmc"), "{e}");
        let e = err("asmc,asmc");
        assert!(e.contains("named twice"), "{e}");
        let e = err("asmc,ftsmc,abtsmc,abftsmc,abftsmc-sign,pid,asmc");
        assert!(e.contains("named twice"), "{e}");
    }
}
