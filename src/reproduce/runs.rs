//! The runs of the reproduction: both paper scenarios, in the physical profile (position mode,
//! rotor faults) and the paper-literal one (attitude mode, channel faults), under every
//! controller, each with a decimated trace for the figures.

use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::sim::channels::{Channel, Output};
use crate::sim::control::ControllerKind;
use crate::sim::faults::FaultSite;
use crate::sim::scenario::{Mode, Scenario, Violation, parse_scenario, validate};
use crate::sim::simulator::{RunReport, Sim};

/// Paper scenario 2 as shipped (scenario 1 is built into the binary too).
pub const PAPER_SCENARIO_2_TOML: &str = include_str!("../../scenarios/paper-scenario-2.toml");

/// Trace spacing (s): 20 ms, 3,000 points a minute; the surfaces keep min and max per bucket.
pub const TRACE_EVERY_S: f64 = 0.02;

/// How the paper's setup is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Profile {
    /// Position mode, faults on the rotors: the physical reading (quadlab's default).
    Physical,
    /// Attitude mode, faults on the virtual input channels: what the paper's numbers fit
    /// (spec §10.3).
    PaperLiteral,
}

impl Profile {
    /// Both, in table order.
    pub const ALL: [Profile; 2] = [Profile::Physical, Profile::PaperLiteral];

    /// A short name for files.
    pub fn slug(self) -> &'static str {
        match self {
            Profile::Physical => "physical",
            Profile::PaperLiteral => "paper-literal",
        }
    }

    /// What it means, for headings.
    pub fn describe(self) -> &'static str {
        match self {
            Profile::Physical => "physical profile: position mode, rotor faults",
            Profile::PaperLiteral => "paper-literal profile: attitude mode, channel faults",
        }
    }
}

/// A run's outputs, decimated: per bucket the first sample's outputs and references and the
/// extremes of each sliding variable (so chattering stays visible).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trace {
    /// Bucket times (s).
    pub t_s: Vec<f64>,
    /// x, y, z, φ, θ, ψ.
    pub y: [Vec<f64>; 6],
    /// Their references.
    pub r: [Vec<f64>; 6],
    /// Smallest sliding variable per channel (z, φ, θ, ψ).
    pub surface_lo: [Vec<f64>; 4],
    /// Largest sliding variable per channel.
    pub surface_hi: [Vec<f64>; 4],
}

/// One run of the reproduction.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Paper scenario 1 or 2.
    pub scenario: u8,
    /// The profile.
    pub profile: Profile,
    /// The controller.
    pub method: ControllerKind,
    /// The indices and the rest.
    pub report: RunReport,
    /// The trace for the figures.
    pub trace: Trace,
    /// The barrier ε per channel (for the surface figures' band).
    pub epsilon: [f64; 4],
}

/// The four scenarios of the reproduction, `duration_s` long (60 s when `None`). A horizon too
/// short for the paper's fault at 20 s moves the faults to a third of it (the caller says so).
pub fn scenarios(duration_s: Option<f64>) -> Result<Vec<(u8, Profile, Scenario)>, Violation> {
    let mut out = Vec::new();
    for (n, text) in [(1u8, crate::sim::scenario::PAPER_SCENARIO_1_TOML), (2, PAPER_SCENARIO_2_TOML)] {
        let base = parse_scenario(&format!("paper-scenario-{n}.toml"), text)
            .map_err(|e| Violation::new("scenario", e.to_string()))?;
        for profile in Profile::ALL {
            let mut s = base.clone();
            if profile == Profile::PaperLiteral {
                s.mode = Mode::Attitude;
                s.site = FaultSite::Channel;
            }
            if let Some(d) = duration_s {
                s.duration_s = d;
                // A fault that would start after the end starts at a third of the run instead,
                // its end (if any) moved with it.
                let start = (d / 3.0 / s.h_s).round() * s.h_s;
                for f in s.faults.iter_mut().filter(|f| f.start_s >= d) {
                    let shift = f.start_s - start;
                    f.start_s = start;
                    f.end_s = f.end_s.map(|e| e - shift);
                }
            }
            validate(&s)?;
            out.push((n, profile, s));
        }
    }
    Ok(out)
}

/// Fly `scenario` under `method`, keeping a trace.
pub fn fly(n: u8, profile: Profile, scenario: &Scenario, method: ControllerKind) -> Result<Run, Violation> {
    let mut sim = Sim::new(scenario, method)?;
    let mut trace = Trace::default();
    let mut bucket = -1i64;
    let report = sim.run(|s| {
        let k = (s.t_s / TRACE_EVERY_S + 1e-6).floor() as i64;
        let surfaces = s.channels.to_array().map(|c| c.surface.unwrap_or(0.0));
        let x = &s.state;
        let y = [x.position_m.x, x.position_m.y, x.position_m.z, x.euler_rad.x, x.euler_rad.y, x.euler_rad.z];
        let r = Output::ALL.map(|o| s.reference.get(o).value);
        if k != bucket {
            bucket = k;
            trace.t_s.push(s.t_s);
            for j in 0..4 {
                trace.surface_lo[j].push(surfaces[j]);
                trace.surface_hi[j].push(surfaces[j]);
            }
            for i in 0..6 {
                trace.y[i].push(y[i]);
                trace.r[i].push(r[i]);
            }
        } else {
            for j in 0..4 {
                if let (Some(lo), Some(hi)) = (trace.surface_lo[j].last_mut(), trace.surface_hi[j].last_mut()) {
                    *lo = lo.min(surfaces[j]);
                    *hi = hi.max(surfaces[j]);
                }
            }
        }
    });
    let epsilon = Channel::ALL.map(|c| scenario.gains.barrier.get(c).epsilon);
    Ok(Run { scenario: n, profile, method, report, trace, epsilon })
}

/// The controllers `reproduce` flies: the six built-ins ([`ControllerKind::ALL`], in its
/// order), and `stsmc` for the chattering table's extra row (never in the paper's tables).
pub const METHODS: [ControllerKind; 7] = {
    let a = ControllerKind::ALL;
    [a[0], a[1], a[2], a[3], a[4], a[5], ControllerKind::STSMC]
};

/// Every run: the four scenarios × every controller of [`METHODS`], in parallel (each run
/// single-threaded).
/// `None` when `cancel` was set: the runs not yet started are skipped.
pub fn fly_all(duration_s: Option<f64>, cancel: &AtomicBool) -> Result<Option<Vec<Run>>, Violation> {
    let jobs: Vec<(u8, Profile, Scenario, ControllerKind)> =
        scenarios(duration_s)?.into_iter().flat_map(|(n, p, s)| METHODS.map(|k| (n, p, s.clone(), k))).collect();
    let runs: Vec<Option<Run>> = jobs
        .par_iter()
        .map(|(n, p, s, k)| if cancel.load(Ordering::Relaxed) { Ok(None) } else { fly(*n, *p, s, *k).map(Some) })
        .collect::<Result<_, _>>()?;
    Ok(runs.into_iter().collect())
}
