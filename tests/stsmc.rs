//! Super-twisting SMC, `stsmc` (spec §13.1), flown through the public law API (issue 13): the
//! measurement its default L comes from, control kept in the paper scenarios, finite-time
//! convergence, its chattering against ABFTSMC-sign, and a bumpless switch into it.
//!
//! `cargo test --release --test stsmc -- --nocapture` prints the |Ḋ| and |D| table the README's
//! choice of L rests on.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use quadlab::files::load_scenario;
use quadlab::sim::channels::{Channel, Channels};
use quadlab::sim::control::ControllerKind;
use quadlab::sim::control::stsmc::DEFAULT_L;
use quadlab::sim::faults::FaultSite;
use quadlab::sim::scenario::{Mode, Scenario};
use quadlab::sim::simulator::Sim;
use quadlab::sim::telemetry::Sample;
use std::path::PathBuf;

fn paper(n: u8, mode: Mode, site: FaultSite) -> Scenario {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut s = load_scenario(&dir.join(format!("paper-scenario-{n}.toml"))).unwrap();
    s.mode = mode;
    s.site = site;
    s
}

/// The four mode × site combinations.
const COMBOS: [(Mode, FaultSite); 4] = [
    (Mode::Position, FaultSite::Rotor),
    (Mode::Position, FaultSite::Channel),
    (Mode::Attitude, FaultSite::Rotor),
    (Mode::Attitude, FaultSite::Channel),
];

/// `ė` of channel `c` in `s` (m/s or rad/s).
fn e_dot(s: &Sample, c: Channel) -> f64 {
    let (x, r) = (&s.state, &s.reference);
    match c {
        Channel::Z => x.velocity_mps.z - r.z.rate,
        Channel::Phi => x.euler_rate_radps.x - r.phi.rate,
        Channel::Theta => x.euler_rate_radps.y - r.theta.rate,
        Channel::Psi => x.euler_rate_radps.z - r.psi.rate,
    }
}

/// Block length of the |Ḋ| estimate: D is averaged over 10 ms blocks, and Ḋ is the difference of
/// consecutive block means over 10 ms (the raw two-step difference is dominated by the
/// controller's own sample-to-sample changes, which are not the plant's perturbation).
const BLOCK_S: f64 = 0.01;

/// Per channel, the 99th percentile and the largest of |Ḋ|, and the largest |D|, of `s` flown
/// under `kind`, from 1 s after the first fault to the end: `D = ë − v` (spec §5.1: the closed
/// loop is `ë = v + D`), ë from the step's change of ė. The largest |Ḋ| comes from single
/// events (rotor saturation, the references' own corners) that no fixed L should be sized for;
/// the 99th percentile is the rate the law meets all the time.
fn measure(s: &Scenario, kind: ControllerKind) -> (Channels<f64>, Channels<f64>, Channels<f64>) {
    let mut sim = Sim::new(s, kind).unwrap();
    let from_s = s.fault_time_s().unwrap_or(0.0) + 1.0;
    let per_block = (BLOCK_S / s.h_s).round() as usize;
    let mut prev: Option<Sample> = None;
    let mut sums = Channels::from_fn(|_| 0.0_f64);
    let mut n = 0;
    let mut last_mean: Option<Channels<f64>> = None;
    let mut d_max = Channels::from_fn(|_| 0.0_f64);
    let mut rates: Channels<Vec<f64>> = Channels::from_fn(|_| Vec::new());
    while let Some(sample) = sim.step() {
        if let Some(p) = prev.filter(|p| p.t_s >= from_s) {
            for c in Channel::ALL {
                let d = (e_dot(&sample, c) - e_dot(&p, c)) / s.h_s - p.channels.get(c).v;
                *sums.get_mut(c) += d;
            }
            n += 1;
            if n == per_block {
                let mean = sums.map(|v| v / n as f64);
                for c in Channel::ALL {
                    *d_max.get_mut(c) = d_max.get(c).max(mean.get(c).abs());
                    if let Some(l) = &last_mean {
                        let rate = ((mean.get(c) - l.get(c)) / BLOCK_S).abs();
                        rates.get_mut(c).push(rate);
                    }
                }
                last_mean = Some(mean);
                sums = Channels::from_fn(|_| 0.0);
                n = 0;
            }
        }
        prev = Some(sample);
    }
    assert!(sim.report().lost_control.is_none(), "{kind} keeps control of {}", s.name);
    let q = |v: &Vec<f64>, p: f64| {
        let mut v = v.clone();
        v.sort_by(f64::total_cmp);
        v[((v.len() - 1) as f64 * p) as usize]
    };
    (rates.map(|r| q(r, 0.99)), rates.map(|r| q(r, 1.0)), d_max)
}

/// The measured |Ḋ| per scenario, mode and site under `stsmc` with its defaults.
fn measured() -> Vec<(String, FaultSite, Channels<f64>)> {
    println!(
        "\n|Ḋ| (m/s³, rad/s³): 99th percentile, then largest; largest |D| (m/s², rad/s²); 10 ms blocks under stsmc, 1 s after the fault to 60 s"
    );
    println!(
        "{:<24} {:>7} {:>7} {:>7} {:>7} | {:>6} {:>6} {:>6} {:>6} | {:>6} {:>6} {:>6} {:>6}",
        "scenario", "Ḋ z", "Ḋ φ", "Ḋ θ", "Ḋ ψ", "max z", "max φ", "max θ", "max ψ", "D z", "D φ", "D θ", "D ψ"
    );
    let mut rows = Vec::new();
    for n in [1, 2] {
        for (mode, site) in COMBOS {
            let (rate, max, d) = measure(&paper(n, mode, site), ControllerKind::STSMC);
            let name = format!("S{n} {} {}", mode.name(), site.name());
            println!(
                "{name:<24} {:>7.1} {:>7.1} {:>7.1} {:>7.1} | {:>6.0} {:>6.0} {:>6.0} {:>6.0} | {:>6.1} {:>6.1} {:>6.1} {:>6.1}",
                rate.z, rate.phi, rate.theta, rate.psi, max.z, max.phi, max.theta, max.psi, d.z, d.phi, d.theta, d.psi
            );
            rows.push((name, site, rate));
        }
    }
    rows
}

/// The README's choice: L bounds the 99th percentile of |Ḋ| wherever the fault does not couple
/// the channels through a weakened rotor (the channel site, both scenarios and modes) and in
/// scenario 1 at the rotor site; scenario 2 at the rotor site goes above it on φ and θ (and the
/// law still keeps control there, below).
#[test]
fn the_default_l_bounds_the_measured_disturbance_rate() {
    for (name, site, rate) in measured() {
        if site == FaultSite::Rotor && name.starts_with("S2") {
            continue;
        }
        for (i, c) in Channel::ALL.into_iter().enumerate() {
            assert!(
                DEFAULT_L[i] >= *rate.get(c),
                "{name} {c:?}: L = {} below the measured |Ḋ| = {}",
                DEFAULT_L[i],
                rate.get(c)
            );
        }
    }
}

/// The sliding variable s of channel `c` in `sample`.
fn surface(s: &Sample, c: Channel) -> f64 {
    s.channels.get(c).surface.expect("stsmc reports its sliding variable s")
}

#[test]
fn it_keeps_control_in_both_paper_scenarios_in_every_mode_and_site() {
    for n in [1, 2] {
        for (mode, site) in COMBOS {
            let s = paper(n, mode, site);
            let r = Sim::new(&s, ControllerKind::STSMC).unwrap().run(|_| {});
            assert!(r.lost_control.is_none(), "S{n} {} {}: {:?}", mode.name(), site.name(), r.lost_control);
            assert_eq!(r.steps, s.steps());
            assert_eq!(
                (r.t_bar_s, r.breaches),
                (Channels::from_fn(|_| None), Channels::from_fn(|_| 0)),
                "no t̄, no breaches"
            );
            let iae = r.indices.map(|i| i.iae);
            println!(
                "S{n} {} {}: IAE z {:.3} φ {:.3} θ {:.3} ψ {:.3}",
                mode.name(),
                site.name(),
                iae.z,
                iae.phi,
                iae.theta,
                iae.psi
            );
        }
    }
}

#[test]
fn it_converges_in_finite_time_on_the_hover() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let s = load_scenario(&dir.join("hover.toml")).unwrap();
    let mut sim = Sim::new(&s, ControllerKind::STSMC).unwrap();
    // The last time |s| was above the band, per channel.
    let band = 1e-6;
    let mut last_out = Channels::from_fn(|_| 0.0_f64);
    let mut first = None;
    while let Some(sample) = sim.step() {
        first.get_or_insert(sample);
        for c in Channel::ALL {
            if surface(&sample, c).abs() > band {
                *last_out.get_mut(c) = sample.t_s;
            }
        }
    }
    let first = first.unwrap();
    assert!(surface(&first, Channel::Z).abs() > 1.0, "z starts 1 m below its hover point, off the surface");
    for c in Channel::ALL {
        // Reached and kept: |s| <= 1e-6 from some t_r on, well before the end (20 s); once on
        // the surface the error decays as ė = −c e.
        println!("{c:?}: |s| <= {band} from t = {:.4} s on", last_out.get(c));
        assert!(*last_out.get(c) < 5.0, "{c:?}: s left the band at {} s", last_out.get(c));
    }
    let e = sim.state().position_m.z - 1.0;
    assert!(e.abs() < 1e-6, "z error at the end {e}");
}

#[test]
fn its_input_varies_100_times_less_than_abftsmc_sign_at_the_channel_site() {
    for n in [1, 2] {
        let s = paper(n, Mode::Position, FaultSite::Channel);
        let st = Sim::new(&s, ControllerKind::STSMC).unwrap().run(|_| {}).chattering.tv_u_per_s;
        let sign = Sim::new(&s, ControllerKind::AbftsmcSign).unwrap().run(|_| {}).chattering.tv_u_per_s;
        for c in Channel::ALL {
            let ratio = sign.get(c) / st.get(c);
            println!(
                "S{n} channel site {c:?}: TV(u)/s stsmc {:.4e}, abftsmc-sign {:.4e}, ratio {ratio:.1}",
                st.get(c),
                sign.get(c)
            );
            assert!(ratio >= 100.0, "S{n} {c:?}: ratio {ratio}");
        }
    }
}

#[test]
fn a_switch_into_it_is_bumpless() {
    let s = paper(1, Mode::Position, FaultSite::Rotor);
    let mut sim = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
    let k_switch = (25.0 / s.h_s).round() as u64;
    let mut window: Vec<Sample> = Vec::new();
    while sim.step_index() < k_switch {
        window.push(sim.step().unwrap());
        if window.len() > 101 {
            window.remove(0);
        }
    }
    let last = *window.last().unwrap();
    let scale = Channels::from_fn(|c| {
        window.windows(2).map(|w| (w[1].u_cmd.get(c) - w[0].u_cmd.get(c)).abs()).fold(0.0, f64::max)
    });
    sim.apply(&quadlab::sim::simulator::Edit::Controller(ControllerKind::STSMC));
    let mut after = sim.clone();
    let first = after.step().unwrap();
    // STSMC's own largest one-step change over the next 100 samples.
    let mut own = Channels::from_fn(|_| 0.0_f64);
    let mut prev = first;
    for _ in 0..100 {
        let next = after.step().unwrap();
        for c in Channel::ALL {
            *own.get_mut(c) = own.get(c).max((next.u_cmd.get(c) - prev.u_cmd.get(c)).abs());
        }
        prev = next;
    }
    for c in Channel::ALL {
        let du = (first.u_cmd.get(c) - last.u_cmd.get(c)).abs();
        let step = scale.get(c).max(*own.get(c));
        println!(
            "{c:?}: |Δu| at the switch {du:.4e}; largest one-step change: ABFTSMC before {:.4e}, stsmc after {:.4e}",
            scale.get(c),
            own.get(c)
        );
        assert!(du <= step, "{c:?}: |Δu| = {du} at the switch, one step of either law changes u by up to {step}");
        let (ls, fs) = (last.channels.get(c), first.channels.get(c));
        assert!(fs.integrator.is_some_and(|w| w != 0.0), "{c:?}: w is set from the last v");
        assert!((fs.v - ls.v).abs() < 0.05 * (1.0 + ls.v.abs()), "{c:?}: v {} after, {} before", fs.v, ls.v);
    }
    assert!(sim.run(|_| {}).lost_control.is_none());
}
