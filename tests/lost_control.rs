//! A run that cannot be held ends honestly in `lost_control` with finite indices: never a panic,
//! never a NaN (issue 2, items 3 and 8; spec §5.2, §12.7).

mod common;

use common::scenario;
use quadlab::sim::channels::Output;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::simulator::{LostReason, RunReport, Sim};

fn assert_finite(r: &RunReport) {
    for o in Output::ALL {
        for i in [r.indices.get(o), r.post_fault_indices.get(o)] {
            assert!(i.iae.is_finite() && i.ise.is_finite() && i.itae.is_finite(), "{}: {o:?}", r.controller);
        }
    }
    assert!(r.chattering.tv_u.to_array().iter().all(|v| v.is_finite()));
    assert!(r.chattering.tv_omega.is_finite() && r.max_rotor_speed_radps.is_finite());
}

#[test]
fn a_dead_rotor_ends_every_controller_in_lost_control() {
    let s = scenario("rotor-failure.toml");
    let t_fault = s.fault_time_s().unwrap();
    for k in ControllerKind::ALL {
        let mut last_t = 0.0;
        let r = Sim::new(&s, k).unwrap().run(|x| {
            assert!(x.state.is_finite(), "{k}: a non-finite state reached the telemetry");
            last_t = x.t_s;
        });
        let lost = r.lost_control.unwrap_or_else(|| panic!("{k} held a quadrotor with a dead rotor?"));
        assert!(lost.t_fail_s > t_fault, "{k} failed before the fault");
        assert!(matches!(lost.reason, LostReason::RollLimit(_) | LostReason::PitchLimit(_)), "{k}: {:?}", lost.reason);
        // The failing sample is not accumulated: indices cover [0, t_{k-1}] (spec §12.7).
        assert!((lost.t_fail_s - last_t - s.h_s).abs() < 1e-9);
        assert_eq!(r.steps as f64 * s.h_s, r.flown_s);
        assert!((r.flown_s - lost.t_fail_s).abs() < 1e-9);
        assert_finite(&r);
    }
}

#[test]
fn a_runaway_disturbance_is_stopped_with_a_reason() {
    // A disturbance ten thousand times Table 2's throws every controller off at once.
    let mut s = scenario("hover.toml");
    s.disturbance.enabled = true;
    s.disturbance.amplitude_scale = 1e4;
    s.disturbance.frequency_scale = 100.0;
    for k in ControllerKind::ALL {
        let r = Sim::new(&s, k).unwrap().run(|_| {});
        let lost = r.lost_control.unwrap_or_else(|| panic!("{k} survived"));
        assert!(lost.t_fail_s < s.duration_s);
        assert!(!lost.reason.to_string().is_empty());
        assert_finite(&r);
    }
}

#[test]
fn position_error_beyond_100_m_ends_a_position_run() {
    // A set point 150 m away is an error of more than 100 m at the first check.
    let mut s = scenario("hover.toml");
    s.reference = quadlab::sim::reference::Reference::Hover { position_m: [150.0, 0.0, 1.0], yaw_rad: 0.0 };
    let r = Sim::new(&s, ControllerKind::Abftsmc).unwrap().run(|_| {});
    let lost = r.lost_control.unwrap();
    assert!(matches!(lost.reason, LostReason::PositionError(e) if e > 100.0));
    // Checked on X_k for k >= 1 (spec §12.7): the first step is taken.
    assert_eq!(lost.t_fail_s, s.h_s);
    assert_eq!(r.steps, 1);
}

#[test]
fn a_dead_thrust_channel_in_attitude_mode_ends_in_lost_control() {
    // Channel site, actuator 1 = u_z at l = 0: no thrust at all. x and y drift by design in
    // attitude mode, but z is controlled: falling 100 m below z_d is a loss of control.
    let mut s = scenario("rotor-failure.toml");
    s.mode = quadlab::sim::scenario::Mode::Attitude;
    s.site = quadlab::sim::faults::FaultSite::Channel;
    s.duration_s = 60.0;
    let r = Sim::new(&s, ControllerKind::Abftsmc).unwrap().run(|_| {});
    let lost = r.lost_control.unwrap();
    assert!(matches!(lost.reason, LostReason::AltitudeError(e) if e > 100.0), "{:?}", lost.reason);
    assert_finite(&r);
}

#[test]
fn a_scenario_changed_in_code_is_validated_before_it_runs() {
    // h = 0 would make round(T/h) infinite and the run endless.
    let mut s = scenario("hover.toml");
    s.h_s = 0.0;
    let err = Sim::new(&s, ControllerKind::Pid).err().unwrap();
    assert_eq!(err.field, "h_s");
    assert!(quadlab::batch::compare(&s, &[ControllerKind::Pid]).is_err());
}
