//! Spec §11.4: on a channel stub `ë = F + G u + D − r̈` with constant D, each controller's
//! cancellation `u = (−F + r̈ + v)/G` gives the closed-loop sliding derivative of §7.2 / §8.

use approx::assert_relative_eq;
use nalgebra::Vector3;
use quadlab::sim::channels::{Channel, Channels};
use quadlab::sim::control::gains::ControllerGains;
use quadlab::sim::control::laws::ChannelSignals;
use quadlab::sim::control::model::{ChannelModel, cancel};
use quadlab::sim::control::{ChannelLaw, Controller, ControllerKind};
use quadlab::sim::math::{sig, sign};
use quadlab::sim::state::State;
use quadlab::sim::vehicle::Vehicle;

const D: f64 = 3.7;
const R_DDOT: f64 = -0.8;

/// ë of the stub for channel `c` when the law asks for virtual acceleration `v`.
fn stub_e_ddot(c: Channel, v: f64) -> f64 {
    let model = ChannelModel::new(&Vehicle::PAPER);
    let x = State { euler_rate_radps: Vector3::new(0.3, -0.5, 0.9), ..State::default() };
    let terms = model.terms(&x, 0.95, 12.0);
    let r_ddot = Channels::from_fn(|_| R_DDOT);
    let vs = Channels::from_fn(|k| if k == c { v } else { 0.0 });
    let u = *cancel(&terms, &r_ddot, &vs).get(c);
    *terms.f.get(c) + u / *terms.inv_g.get(c) + D - R_DDOT
}

fn law(kind: ControllerKind, c: Channel) -> (ChannelLaw, ControllerGains) {
    let g = ControllerGains::default();
    (ChannelLaw::new(kind, c, &g), g)
}

/// Runs one warm-up sample (so integrators and adaptive gains are non-trivial), then one more.
fn two_samples(l: &mut ChannelLaw, e: f64, e_dot: f64) -> ChannelSignals {
    l.control(0.0, 0.9 * e + 0.1, 1.3 * e_dot - 0.2);
    l.advance(1e-3);
    l.control(1e-3, e, e_dot)
}

#[test]
fn abftsmc_gives_delta_dot_of_spec_7_2() {
    for kind in [ControllerKind::Abftsmc, ControllerKind::AbftsmcSign] {
        for c in Channel::ALL {
            let (mut l, g) = law(kind, c);
            let (e, ed) = (0.21, -0.43);
            let s = two_samples(&mut l, e, ed);
            let sg = g.surface.get(c);
            let b = g.barrier.get(c);
            let e_ddot = stub_e_ddot(c, s.v);
            let delta = s.surface.unwrap();
            let delta_dot = (1.0 + sg.alpha * sg.b1 * e.abs().powf(sg.alpha - 1.0)) * ed
                + sg.beta * sg.b2 * ed.abs().powf(sg.beta - 1.0) * e_ddot;
            let sw =
                if kind == ControllerKind::Abftsmc { (delta / (b.zeta_ratio * b.epsilon)).tanh() } else { sign(delta) };
            let want = sg.beta * sg.b2 * ed.abs().powf(sg.beta - 1.0) * (D - (s.gain.unwrap() + b.mu) * sw);
            assert_relative_eq!(delta_dot, want, max_relative = 1e-9, epsilon = 1e-9);
        }
    }
}

#[test]
fn ftsmc_gives_delta_dot_of_spec_8_2() {
    for c in Channel::ALL {
        let (mut l, g) = law(ControllerKind::Ftsmc, c);
        let (e, ed) = (-0.35, 0.62);
        let s = two_samples(&mut l, e, ed);
        let (sg, f) = (g.surface.get(c), g.ftsmc.get(c));
        let delta = s.surface.unwrap();
        let e_ddot = stub_e_ddot(c, s.v);
        let delta_dot = (1.0 + sg.alpha * sg.b1 * e.abs().powf(sg.alpha - 1.0)) * ed
            + sg.beta * sg.b2 * ed.abs().powf(sg.beta - 1.0) * e_ddot;
        let want = sg.beta * sg.b2 * ed.abs().powf(sg.beta - 1.0) * (D - f.k1 * delta - f.k2 * sig(delta, f.rho_f));
        assert_relative_eq!(delta_dot, want, max_relative = 1e-9, epsilon = 1e-9);
    }
}

#[test]
fn asmc_gives_s_dot_of_spec_8_1() {
    for c in Channel::ALL {
        let (mut l, g) = law(ControllerKind::Asmc, c);
        let a = g.asmc.get(c);
        // The first sample sets I(0) so that s(0) = 0 (spec §12.12).
        let s0 = l.control(0.0, 0.5, -0.1);
        assert_eq!(s0.surface, Some(0.0));
        l.advance(1e-3);
        let (e, ed) = (0.4, 0.3);
        let s = l.control(1e-3, e, ed);
        let s_dot = stub_e_ddot(c, s.v) + a.lambda1 * ed + a.lambda0 * e;
        let want = D - (s.gain.unwrap() + a.eta) * sign(s.surface.unwrap());
        assert!(s.surface.unwrap() != 0.0);
        assert_relative_eq!(s_dot, want, max_relative = 1e-9, epsilon = 1e-9);
    }
}

#[test]
fn abtsmc_gives_sigma_dot_of_spec_8_3() {
    for c in Channel::ALL {
        let (mut l, g) = law(ControllerKind::Abtsmc, c);
        let (a, b) = (g.abtsmc.get(c), g.barrier.get(c));
        let (e, ed) = (0.25, -0.15);
        let s = two_samples(&mut l, e, ed);
        let lin = ed + a.lambda * e;
        let i_dot = a.k1 * lin + a.k2 * sig(lin, a.gamma_t);
        let sigma_dot = stub_e_ddot(c, s.v) + a.lambda * ed + i_dot;
        let want = D - (s.gain.unwrap() + b.mu) * sign(s.surface.unwrap());
        assert_relative_eq!(sigma_dot, want, max_relative = 1e-9, epsilon = 1e-9);
    }
}

#[test]
fn pid_gives_e_ddot_minus_kp_e_minus_kd_e_dot() {
    for c in Channel::ALL {
        let (mut l, g) = law(ControllerKind::Pid, c);
        let p = g.pid.get(c);
        let (e, ed) = (0.3, 0.1);
        let s = two_samples(&mut l, e, ed);
        let want = -p.kp * e - p.kd * ed - p.ki * s.integrator.unwrap() + D;
        assert_relative_eq!(stub_e_ddot(c, s.v), want, max_relative = 1e-9, epsilon = 1e-9);
    }
}

#[test]
fn every_controller_reports_its_internals() {
    let g = ControllerGains::default();
    for kind in ControllerKind::ALL {
        let mut ctl = Controller::new(kind, &g);
        let e = Channels::from_fn(|_| 0.2);
        let s = ctl.control(0.0, &e, &e);
        let z = s.z;
        assert!(z.v.is_finite());
        assert_eq!(z.surface.is_some(), kind.has_surface(), "{kind}");
        assert_eq!(z.phase.is_some(), kind.has_barrier(), "{kind}");
        assert!(z.t_bar_s.is_none(), "{kind}: |δ| = 0.2 + … is far from ε/2 at the first sample");
        let on_surface = ctl.control(0.5, &Channels::default(), &Channels::default()).z;
        let want = kind.has_barrier().then_some(0.5);
        assert_eq!(on_surface.t_bar_s, want, "{kind}: t̄ is in the telemetry from the sample that finds it");
        assert_eq!(
            z.gain.is_some(),
            kind.has_barrier() || kind == ControllerKind::Asmc,
            "{kind}: adaptive gain present exactly for adaptive methods"
        );
        assert_eq!(ControllerKind::from_name(kind.name()), Some(kind));
    }
}

/// The controllers' model (spec §5.1) is the plant's own (spec §3.4) with nominal parameters:
/// on the nominal plant, without disturbance or fault, the real ë of each channel equals the
/// virtual acceleration v the law asked for (plus r̈), whatever the state.
#[test]
fn the_channel_model_matches_the_plant() {
    use quadlab::sim::disturbance::DisturbanceSample;
    use quadlab::sim::faults::FaultSite;
    use quadlab::sim::mixer::Mixer;
    use quadlab::sim::plant::{Plant, actuate, euler_trig};
    let v = Vehicle::PAPER;
    let plant = Plant::new(&v, 0.0, quadlab::sim::disturbance::Disturbance::default());
    let model = ChannelModel::new(&v);
    let mixer = Mixer::new(&v, None);
    let x = State {
        euler_rad: Vector3::new(0.1, -0.2, 0.7),
        euler_rate_radps: Vector3::new(0.4, -0.6, 1.3),
        ..State::default()
    };
    let trig = euler_trig(&x);
    let r_ddot = Channels { z: 0.3, phi: -1.0, theta: 2.0, psi: 0.5 };
    let want = Channels { z: 1.5, phi: -4.0, theta: 3.0, psi: 0.8 };
    // The residual speed the controller assumes must be the one the rotors then have: iterate.
    let mut omega_r = 0.0;
    let mut a = None;
    for _ in 0..50 {
        let terms = model.terms(&x, trig[0].cos * trig[1].cos, omega_r);
        let u = cancel(&terms, &r_ddot, &want);
        let act = actuate(&mixer, FaultSite::Rotor, &u, &[1.0; 4]);
        omega_r = act.residual_speed_radps;
        a = Some(act);
    }
    let d = plant.derivative(&x, &trig, &a.unwrap(), &DisturbanceSample::default());
    let got = Channels {
        z: d.velocity_mps.z,
        phi: d.euler_rate_radps.x,
        theta: d.euler_rate_radps.y,
        psi: d.euler_rate_radps.z,
    };
    for c in Channel::ALL {
        assert_relative_eq!(*got.get(c), r_ddot.get(c) + want.get(c), max_relative = 1e-9, epsilon = 1e-9);
    }
}
