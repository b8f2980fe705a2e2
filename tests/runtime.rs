//! The simulation thread: commands applied between steps and logged with their step and time
//! give exactly the run a headless replay of the log gives (DESIGN.md §3, issue 4 item 8).

mod common;

use common::{scenario, wait_until};
use quadlab::runtime::{Command, Speed, replay, spawn};
use quadlab::sim::channels::{Channel, Rotor};
use quadlab::sim::control::ControllerKind;
use quadlab::sim::faults::{Fault, FaultShape};
use quadlab::sim::simulator::{Edit, Status};
use std::time::{Duration, Instant};

#[test]
fn a_live_session_and_the_headless_replay_of_its_log_agree_bit_for_bit() {
    let s = scenario("hover.toml");
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Factor(40.0), true).unwrap();
    // A few single steps, then paced flight with edits at whatever steps they land on.
    for _ in 0..3 {
        assert!(h.send(Command::Step));
    }
    wait_until(&h, "three steps", |snap| snap.sample.is_some_and(|x| x.t_s >= 2.0 * s.h_s));
    assert!(h.send(Command::Resume));
    std::thread::sleep(Duration::from_millis(60));
    let fault = Fault {
        actuator: Rotor::new(2).unwrap(),
        start_s: 0.0,
        end_s: None,
        shape: FaultShape::Step { effectiveness: 0.7 },
    };
    assert!(h.send(Command::Edit(Edit::InjectFault(fault))));
    std::thread::sleep(Duration::from_millis(60));
    let mut gains = s.gains;
    gains.barrier.get_mut(Channel::Phi).epsilon = 0.08;
    assert!(h.send(Command::Edit(Edit::Gains(gains.into()))));
    std::thread::sleep(Duration::from_millis(60));
    assert!(h.send(Command::Edit(Edit::Controller(ControllerKind::AbftsmcSign))));
    std::thread::sleep(Duration::from_millis(40));
    assert!(h.send(Command::SetSpeed(Speed::Max)));
    wait_until(&h, "the end of the run", |snap| snap.status != Status::Running);
    let live = h.latest().unwrap();
    let log = h.log();
    h.quit();

    assert_eq!(live.log_len, 3);
    assert_eq!(log.len(), 3, "{log:?}");
    assert!(log.windows(2).all(|w| w[0].step < w[1].step), "edits at distinct steps: {log:?}");
    assert!(log[0].step > 3, "the first edit came after the single steps");
    for e in &log {
        assert_eq!(e.t_s, e.step as f64 * s.h_s);
    }
    let (report, _) = replay(&s, ControllerKind::Abftsmc, &log, None).unwrap();
    assert_eq!(report, live.report, "the replay differs from the live run");
    assert_eq!(report.controller, ControllerKind::AbftsmcSign);
    // And the edits mattered: without them the run is different.
    let (plain, _) = replay(&s, ControllerKind::Abftsmc, &[], None).unwrap();
    assert_ne!(plain.indices, report.indices);
}

#[test]
fn pause_step_and_reset_do_what_they_say() {
    let s = scenario("hover.toml");
    let h = spawn(&s, ControllerKind::Pid, Speed::Factor(1.0), true).unwrap();
    std::thread::sleep(Duration::from_millis(50));
    assert!(h.latest().unwrap().sample.is_none(), "paused at start: no step taken");
    assert!(h.send(Command::Step));
    assert!(h.send(Command::Step));
    wait_until(&h, "two steps", |snap| snap.sample.is_some_and(|x| x.t_s == s.h_s));
    std::thread::sleep(Duration::from_millis(50));
    let snap = h.latest().unwrap();
    assert!(snap.paused && snap.sample.unwrap().t_s == s.h_s, "exactly two steps, then paused");
    assert!(h.send(Command::Edit(Edit::ClearFaults)));
    assert!(h.send(Command::Reset));
    wait_until(&h, "the reset", |snap| snap.sample.is_none() && snap.log_len == 0);
    h.quit();
}

#[test]
fn real_time_pacing_keeps_to_the_clock() {
    let s = scenario("hover.toml");
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Factor(1.0), false).unwrap();
    let start = Instant::now();
    std::thread::sleep(Duration::from_millis(600));
    let snap = h.latest().unwrap();
    let wall = start.elapsed().as_secs_f64();
    let t = snap.sample.map_or(0.0, |x| x.t_s);
    h.quit();
    // Within 0.15 s of the wall clock after 0.6 s (thread start and the 4 ms slices).
    assert!((t - wall).abs() < 0.15, "simulated {t} s in {wall} s of wall time");
}

#[test]
fn loading_a_scenario_starts_a_new_run_of_it_and_its_batches_say_so() {
    let s = scenario("hover.toml");
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Max, false).unwrap();
    wait_until(&h, "some flight", |snap| snap.sample.is_some_and(|x| x.t_s > 0.5));
    assert!(h.send(Command::Edit(Edit::ClearFaults)));
    let mut other = scenario("paper-scenario-2.toml");
    other.controller = ControllerKind::Pid;
    assert!(h.send(Command::Load(Box::new(other.clone()))));
    assert!(h.send(Command::Pause));
    assert!(h.send(Command::Step));
    wait_until(&h, "the load", |snap| snap.run == 1 && snap.sample.is_some_and(|x| x.t_s == 0.0));
    assert_eq!(h.latest().unwrap().report.controller, ControllerKind::Pid);
    // Let the thread publish the step's batch (it publishes after handling the commands).
    std::thread::sleep(Duration::from_millis(120));
    let snap = h.latest().unwrap();
    assert_eq!(snap.log_len, 0, "the log starts again with the new scenario");
    // Every batch of the new run starts from t = 0 and follows run 0's in the queue.
    let mut runs = Vec::new();
    while let Ok(b) = h.telemetry.try_recv() {
        runs.push((b.run, b.samples.first().map(|x| x.t_s)));
    }
    assert!(runs.windows(2).all(|w| w[0].0 <= w[1].0), "{runs:?}");
    let first = runs.iter().find(|r| r.0 == 1).unwrap_or_else(|| panic!("no batch of the loaded run: {runs:?}"));
    assert_eq!(first.1, Some(0.0), "the first batch of the loaded run starts at t = 0");
    // A reset flies the loaded scenario again, not the first one.
    assert!(h.send(Command::Reset));
    assert!(h.send(Command::Step));
    wait_until(&h, "the reset", |snap| snap.run == 2 && snap.sample.is_some());
    assert_eq!(h.latest().unwrap().report.controller, ControllerKind::Pid);
    h.quit();
}

/// A live session, paused mid-flight or run to its end, saved as a session log (TOML text),
/// read back and replayed: the replay's report is the live one, bit for bit (issue 5).
#[test]
fn a_saved_live_session_replays_to_the_live_numbers() {
    use quadlab::batch::replay_session;
    use quadlab::runtime::session_file;
    use quadlab::sim::scenario::{Mode, parse_session, session_to_toml};
    use quadlab::sim::vehicle::Uncertainty;
    let s = scenario("paper-scenario-1.toml");
    for run_to_end in [false, true] {
        let h = spawn(&s, ControllerKind::Abftsmc, Speed::Factor(50.0), false).unwrap();
        std::thread::sleep(Duration::from_millis(50));
        assert!(h.send(Command::Edit(Edit::Controller(ControllerKind::Pid))));
        std::thread::sleep(Duration::from_millis(30));
        assert!(h.send(Command::Edit(Edit::Uncertainty(Uncertainty { mass_scale: 1.3, ..Uncertainty::default() }))));
        std::thread::sleep(Duration::from_millis(30));
        assert!(h.send(Command::Edit(Edit::Mode(Mode::Attitude))));
        std::thread::sleep(Duration::from_millis(30));
        assert!(h.send(Command::Edit(Edit::Controller(ControllerKind::Abftsmc))));
        if run_to_end {
            assert!(h.send(Command::SetSpeed(Speed::Max)));
            wait_until(&h, "the end of the run", |snap| snap.status != Status::Running);
        } else {
            std::thread::sleep(Duration::from_millis(40));
            assert!(h.send(Command::Pause));
            wait_until(&h, "the pause", |snap| snap.paused && snap.log_len == 4);
            std::thread::sleep(Duration::from_millis(60));
        }
        let live = h.latest().unwrap();
        let file = session_file(&s, ControllerKind::Abftsmc, h.log(), &live);
        h.quit();
        assert_eq!(file.edits.len(), 4);
        let text = session_to_toml(&file);
        let back = parse_session("live.toml", &text).unwrap();
        assert_eq!(back, file);
        let replayed = replay_session(&back, false).unwrap();
        assert_eq!(
            replayed[0].report, live.report,
            "run_to_end = {run_to_end}: the replay differs from the live session"
        );
    }
}

/// An edit that breaks the scenario's rules (issue 12 item 4) is refused by the thread: not
/// applied, not logged, and the run goes on; the log of what was applied replays to the run.
#[test]
fn an_invalid_edit_is_refused_and_the_run_goes_on() {
    use quadlab::sim::scenario::check_edit;
    let s = scenario("hover.toml");
    let mut bad = s.disturbance;
    bad.amplitude_scale = -1.0;
    let bad = Edit::Disturbance(bad);
    assert!(check_edit(&s, &bad).is_err(), "the test's edit must break a rule");
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Factor(1.0), true).unwrap();
    assert!(h.send(Command::Step));
    assert!(h.send(Command::Edit(bad.clone())));
    assert!(h.send(Command::Edit(Edit::ClearFaults)));
    assert!(h.send(Command::Step));
    wait_until(&h, "two steps", |snap| snap.sample.is_some_and(|x| x.t_s == s.h_s));
    let snap = h.latest().unwrap();
    assert_eq!(snap.status, Status::Running, "the run goes on");
    let log = h.log();
    assert_eq!(log.len(), 1, "only the valid edit is logged: {log:?}");
    assert_eq!((log[0].step, &log[0].edit), (1, &Edit::ClearFaults));
    assert!(h.send(Command::SetSpeed(Speed::Max)));
    assert!(h.send(Command::Resume));
    wait_until(&h, "the end of the run", |snap| snap.status != Status::Running);
    let live = h.latest().unwrap();
    h.quit();
    assert_eq!(live.log_len, 1);
    let (report, _) = replay(&s, ControllerKind::Abftsmc, &log, None).unwrap();
    assert_eq!(report, live.report, "the refused edit was not applied");
}

#[test]
fn a_hold_stops_the_run_at_its_step_even_at_speed_max_and_outlives_a_reset() {
    let s = scenario("hover.toml");
    let h = spawn(&s, ControllerKind::Abftsmc, Speed::Max, true).unwrap();
    assert!(h.send(Command::HoldAt(500)));
    assert!(h.send(Command::Resume));
    wait_until(&h, "the hold", |snap| snap.report.steps >= 500);
    std::thread::sleep(Duration::from_millis(50));
    let held = h.latest().unwrap();
    assert_eq!(held.report.steps, 500, "it stepped past the hold");
    assert_eq!(held.time_s, 500.0 * s.h_s);
    // Moved on, it stops at the next; a reset keeps the hold for the new run.
    assert!(h.send(Command::HoldAt(800)));
    wait_until(&h, "the second hold", |snap| snap.report.steps >= 800);
    assert!(h.send(Command::Reset));
    wait_until(&h, "the new run at its hold", |snap| snap.run == 1 && snap.report.steps >= 800);
    std::thread::sleep(Duration::from_millis(50));
    assert_eq!(h.latest().unwrap().report.steps, 800);
    assert!(h.send(Command::Release));
    wait_until(&h, "the run going on", |snap| snap.report.steps > 800);
    h.quit();
}
