//! The paper's claims as the spec reads them (spec §10, §11.6), and the spec's §10.4 figures.
#![allow(clippy::unwrap_used)]

mod common;

use common::{COMBOS, paper, scenario};
use quadlab::batch::compare;
use quadlab::sim::channels::{Channel, Output};
use quadlab::sim::control::ControllerKind;
use quadlab::sim::control::barrier::Phase;
use quadlab::sim::faults::FaultSite;
use quadlab::sim::scenario::{Mode, Scenario};
use quadlab::sim::simulator::{RunReport, Sim};

/// Spec §11.6: ABFTSMC and ABTSMC keep control, with finite indices, in all eight
/// mode × site × scenario combinations at the defaults; t̄ is found on every channel.
#[test]
fn barrier_methods_keep_control_and_find_t_bar_everywhere() {
    for n in [1, 2] {
        for (mode, site) in COMBOS {
            let s = paper(n, mode, site);
            for o in compare(&s, &[ControllerKind::Abftsmc, ControllerKind::Abtsmc]).unwrap() {
                let r = &o.report;
                let what = format!("scenario {n}, {} mode, {} site, {}", mode.name(), site.name(), r.controller);
                assert!(r.lost_control.is_none(), "{what}: {:?}", r.lost_control);
                assert_eq!(r.steps, 600_000, "{what}");
                for out in Output::ALL {
                    let i = r.indices.get(out);
                    assert!(i.iae.is_finite() && i.ise.is_finite() && i.itae.is_finite(), "{what}");
                }
                for c in Channel::ALL {
                    let t_bar = r.t_bar_s.get(c).unwrap_or_else(|| panic!("{what}: no t̄ on {}", c.name()));
                    // Finite-time reaching: well before the fault at 20 s. In attitude mode every
                    // channel starts off its surface (ψ_d(0) = φ_d(0) = 1 rad, z_d = 3 m, θ̇_d(0) ≠ 0),
                    // so t̄ is a real detection there; in position mode φ and θ start on it (§12.15).
                    assert!(t_bar < 5.0, "{what}: t̄ = {t_bar} on {}", c.name());
                    if mode == Mode::Attitude {
                        assert!(t_bar > 0.0, "{what}: t̄ = 0 on {}", c.name());
                    }
                }
            }
        }
    }
}

/// Paper eq. 36 vs eq. 20 (spec §10.4 finding i): tanh lowers the total variation of the
/// inputs by orders of magnitude against sign, at equal h, in every mode × site × scenario
/// (with the rotor-site nuance below).
#[test]
fn tanh_lowers_chattering_by_orders_of_magnitude() {
    for n in [1, 2] {
        for (mode, site) in COMBOS {
            let s = paper(n, mode, site);
            let runs = compare(&s, &[ControllerKind::Abftsmc, ControllerKind::AbftsmcSign]).unwrap();
            let (tanh, sign) = (&runs[0].report, &runs[1].report);
            // The smallest per-channel ratio (a sum would add N and N m and be ruled by u_z).
            let ratio_u = Channel::ALL
                .iter()
                .map(|&c| sign.chattering.tv_u.get(c) / tanh.chattering.tv_u.get(c))
                .fold(f64::INFINITY, f64::min);
            let ratio_omega = sign.chattering.tv_omega / tanh.chattering.tv_omega;
            let ratio_z = sign.chattering.tv_u.z / tanh.chattering.tv_u.z;
            let per: Vec<String> = Channel::ALL
                .iter()
                .map(|&c| format!("{}:{:.2}", c.name(), sign.chattering.tv_u.get(c) / tanh.chattering.tv_u.get(c)))
                .collect();
            println!("  per channel {}", per.join(" "));
            println!(
                "S{n} {} {}: TV(u) ratio {ratio_u:.0}, TV(Ω) {ratio_omega:.0}, TV(u_z) {ratio_z:.0}",
                mode.name(),
                site.name()
            );
            let what = format!("S{n} {} {}", mode.name(), site.name());
            let ratio = |c: Channel| sign.chattering.tv_u.get(c) / tanh.chattering.tv_u.get(c);
            if site == FaultSite::Channel {
                // At the channel site tanh removes 2.5 to 4 orders of magnitude of TV on every
                // input and on the rotor speeds.
                assert!(ratio_u >= 100.0, "{what}: TV(u) ratio only {ratio_u}");
                assert!(ratio_omega >= 100.0, "{what}: TV(Ω) ratio only {ratio_omega}");
            } else {
                // At the rotor site the fault's size drives thousands of barrier breaches on φ and
                // θ (spec §12.17); every breach jumps the gain to Q_max with either switching
                // function, so there tanh is only 1.9 to 17 times smoother. The thrust and yaw
                // inputs keep more than two orders of magnitude, and so TV(Ω) keeps one.
                assert!(ratio(Channel::Z) >= 100.0 && ratio(Channel::Psi) >= 100.0, "{what}: z/ψ ratios");
                assert!(ratio(Channel::Phi) >= 1.5 && ratio(Channel::Theta) >= 1.5, "{what}: φ/θ ratios");
                assert!(ratio_omega >= 10.0, "{what}: TV(Ω) ratio only {ratio_omega}");
            }
            assert!(ratio_z >= 100.0, "{what}: TV(u_z) ratio only {ratio_z}");
        }
    }
}

/// After t̄, every excursion of |δ| to ε or beyond belongs to a counted breach (spec §7.4): the
/// number of excursions never exceeds the breach count, and the surface is inside ε most of the
/// time at the channel site (where the faults are mild enough for the barrier's promise).
#[test]
fn outside_counted_breaches_the_surface_stays_inside_epsilon() {
    for (n, mode, site) in [
        (1, Mode::Attitude, FaultSite::Channel),
        (2, Mode::Position, FaultSite::Channel),
        (2, Mode::Position, FaultSite::Rotor),
    ] {
        let s = paper(n, mode, site);
        let eps = s.gains.barrier.z.epsilon;
        let mut sim = Sim::new(&s, ControllerKind::Abftsmc).unwrap();
        let mut outside = [false; 4];
        let mut episodes = [0u64; 4];
        let mut samples_after = [0u64; 4];
        let mut samples_out = [0u64; 4];
        let mut previous_phase = [None; 4];
        let mut hold_entries = [0u64; 4];
        let report = sim.run(|x| {
            for (i, c) in Channel::ALL.into_iter().enumerate() {
                let sig = x.channels.get(c);
                let delta = sig.surface.unwrap();
                if previous_phase[i] == Some(Phase::Barrier) && sig.phase == Some(Phase::Hold) {
                    hold_entries[i] += 1;
                }
                previous_phase[i] = sig.phase;
                if sig.phase == Some(Phase::Reaching) {
                    continue; // before t̄
                }
                samples_after[i] += 1;
                let out = delta.abs() >= eps;
                if out {
                    samples_out[i] += 1;
                    if !outside[i] {
                        episodes[i] += 1;
                    }
                }
                outside[i] = out;
            }
        });
        for (i, c) in Channel::ALL.into_iter().enumerate() {
            let breaches = *report.breaches.get(c);
            let frac = samples_out[i] as f64 / samples_after[i] as f64;
            println!(
                "S{n} {} {} {}: {} excursions, {breaches} breaches, {:.3}% of samples outside ε",
                mode.name(),
                site.name(),
                c.name(),
                episodes[i],
                100.0 * frac
            );
            assert!(episodes[i] <= breaches, "{}: {} excursions but {breaches} breaches", c.name(), episodes[i]);
            // The counter counts exactly the B → H transitions the telemetry shows (spec §12.4).
            assert_eq!(hold_entries[i], breaches, "{}: breach counter vs phase transitions", c.name());
            if site == FaultSite::Channel {
                assert!(frac < 0.01, "{}: outside ε {:.3}% of the time", c.name(), 100.0 * frac);
            }
        }
    }
}

/// Finite-time convergence (paper Theorems 1–2) on the fault-free hover: every channel's surface
/// reaches ε/2 in finite time, never breaches afterwards, and the tracking errors vanish.
#[test]
fn abftsmc_converges_in_finite_time_on_the_hover() {
    let s = scenario("hover.toml");
    let mut last = None;
    let r = Sim::new(&s, ControllerKind::Abftsmc).unwrap().run(|x| last = Some(*x));
    assert!(r.lost_control.is_none());
    for c in Channel::ALL {
        let t_bar = r.t_bar_s.get(c).unwrap();
        assert!(t_bar < 2.0, "t̄ {} = {t_bar}", c.name());
        assert_eq!(*r.breaches.get(c), 0, "{}", c.name());
    }
    // No integral action: under the 10 % mass mismatch z settles where the switching term
    // balances the lumped disturbance, inside the barrier (spec §10.4 finding ii), not at zero.
    let last = last.unwrap();
    let eps = s.gains.barrier.z.epsilon;
    for c in Channel::ALL {
        let delta = last.channels.get(c).surface.unwrap();
        assert!(delta.abs() < eps / 2.0, "final δ on {} = {delta}", c.name());
    }
    let e = last.errors();
    for o in Output::ALL {
        assert!(e.get(o).abs() < eps, "final error on {} = {}", o.name(), e.get(o));
    }
    assert!(e.phi.abs() < 1e-4 && e.theta.abs() < 1e-4 && e.psi.abs() < 1e-4, "attitude settles: {e:?}");
}

/// Spec §11.6: the fault-free hover keeps every tracking error tiny for every method (after the
/// take-off transient from the ground to 1 m).
#[test]
fn every_method_holds_the_fault_free_hover() {
    let s = scenario("hover.toml");
    for o in compare(&s, &ControllerKind::ALL).unwrap() {
        let k = o.report.controller;
        assert!(o.report.lost_control.is_none(), "{k}");
        let mut last = None;
        let mut worst_late = 0f64;
        Sim::new(&s, k).unwrap().run(|x| {
            if x.t_s >= 10.0 {
                worst_late = Output::ALL.iter().map(|&out| x.errors().get(out).abs()).fold(worst_late, f64::max);
            }
            last = Some(x.t_s);
        });
        // Continuous laws without integral action (tanh ABFTSMC, FTSMC) leave z about 1 cm low
        // under the 10 % mass mismatch, inside the barrier; the integral methods and the
        // discontinuous sign law settle to within a micrometre or so.
        let continuous = matches!(k, ControllerKind::Abftsmc | ControllerKind::Ftsmc);
        let bound = if continuous { 0.02 } else { 1e-4 };
        println!("{k}: worst error after 10 s {worst_late:.2e}");
        assert!(worst_late < bound, "{k}: error {worst_late} after 10 s");
        assert!(last.is_some());
    }
}

fn iae(r: &RunReport) -> [f64; 6] {
    Output::ALL.map(|o| r.indices.get(o).iae)
}

/// `got` agrees with the spec's printed figures `want` (None: not printed) to their last
/// printed digit: within half a unit of it plus 2 % (sliding-mode runs are sensitive to
/// round-off: an ulp moves breach counts and the third digit).
fn assert_close(what: &str, got: [f64; 6], want: [Option<&str>; 6]) {
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        let Some(w) = w else { continue };
        let decimals = w.split('.').nth(1).map_or(0, str::len) as i32;
        let v: f64 = w.parse().unwrap();
        let tol = 0.5 * 10f64.powi(-decimals) + 0.02 * v;
        assert!((g - v).abs() <= tol, "{what}: IAE {} = {g}, spec §10.4 prints {w}", Output::ALL[k].name());
    }
}

fn printed(v: [&'static str; 6]) -> [Option<&'static str>; 6] {
    v.map(Some)
}

fn run_all(s: &Scenario) -> Vec<RunReport> {
    compare(s, &[ControllerKind::Abftsmc, ControllerKind::Abtsmc, ControllerKind::Asmc, ControllerKind::Ftsmc])
        .unwrap()
        .into_iter()
        .map(|o| o.report)
        .collect()
}

/// Spec §10.4 (an independent prototype of the spec, to its printed digits), scenario 2.
#[test]
fn spec_10_4_figures_reproduce() {
    let rotor = run_all(&paper(2, Mode::Position, FaultSite::Rotor));
    assert_close("ABFTSMC position/rotor", iae(&rotor[0]), printed(["9.8", "9.0", "4.3", "1.45", "1.36", "1.41"]));
    assert_close("ABTSMC position/rotor", iae(&rotor[1]), printed(["8.0", "7.7", "1.6", "0.14", "0.02", "0.54"]));
    assert!(rotor[2].lost_control.is_some(), "ASMC loses control after the rotor fault");
    assert!(rotor[3].lost_control.is_some(), "FTSMC loses control after the rotor fault");
    for r in &rotor[2..] {
        assert!(r.lost_control.unwrap().t_fail_s > 20.0, "{} fails only after the fault", r.controller);
    }
    let tv_z = rotor[0].chattering.tv_u.z;
    assert!((2.5e3..4e3).contains(&tv_z), "TV(u_z) ABFTSMC = {tv_z}, spec: 3.2e3");
    let tv_z = rotor[1].chattering.tv_u.z;
    assert!((1.4e6..2e6).contains(&tv_z), "TV(u_z) ABTSMC = {tv_z}, spec: 1.7e6");

    let channel = run_all(&paper(2, Mode::Position, FaultSite::Channel));
    assert_close("ABFTSMC position/channel", iae(&channel[0]), printed(["9.5", "8.3", "4.5", "0.48", "1.49", "1.34"]));
    assert_close("ABTSMC position/channel", iae(&channel[1]), printed(["8.0", "7.5", "1.6", "0.04", "0.01", "0.54"]));
    assert_close("ASMC position/channel", iae(&channel[2]), printed(["8.1", "7.5", "2.5", "0.02", "0.11", "0.37"]));
    assert_close("FTSMC position/channel", iae(&channel[3]), printed(["16.3", "16.8", "14.9", "0.63", "5.9", "1.19"]));

    let att = run_all(&paper(2, Mode::Attitude, FaultSite::Channel));
    let a = iae(&att[0]);
    assert_close("ABFTSMC attitude/channel", a, [None, None, Some("4.5"), Some("1.6"), Some("1.5"), Some("1.3")]);
    let b = iae(&att[1]);
    assert_close("ABTSMC attitude/channel", b, [None, None, Some("1.6"), Some("0.52"), Some("0.03"), Some("0.52")]);
    assert!(a[0] > 1e4, "in attitude mode x is uncontrolled and drifts (IAE {})", a[0]);
}

/// Spec §5.3 option `outer = same_method`: the x/y channels flown by the method's own law with
/// the z-channel gains. It is the spec's unvalidated option, so only what holds is asserted:
/// it changes the x/y tracking, ABFTSMC keeps control with it, and the file key selects it.
#[test]
fn the_outer_loop_can_be_the_methods_own_law() {
    use quadlab::sim::outer_loop::OuterLaw;
    let mut s = paper(2, Mode::Position, FaultSite::Channel);
    let pid_outer = Sim::new(&s, ControllerKind::Abftsmc).unwrap().run(|_| {});
    s.outer_loop.law = OuterLaw::SameMethod;
    let own = Sim::new(&s, ControllerKind::Abftsmc).unwrap().run(|_| {});
    assert!(own.lost_control.is_none());
    let (a, b) = (pid_outer.indices.x.iae, own.indices.x.iae);
    assert!((a - b).abs() > 0.1 * a, "x IAE {a} with the PID outer loop, {b} with ABFTSMC's own");
    // z, φ, θ, ψ are flown by the same inner law either way: z's reaching phase is identical.
    assert_eq!(pid_outer.t_bar_s.z, own.t_bar_s.z);
    let text = std::fs::read_to_string(common::scenario_path("paper-scenario-2.toml")).unwrap();
    let text = text.replacen("[outer_loop]", "[outer_loop]\nlaw = \"same_method\"", 1);
    let parsed = quadlab::sim::scenario::parse_scenario("same.toml", &text).unwrap();
    assert_eq!(parsed.outer_loop.law, OuterLaw::SameMethod);
}
