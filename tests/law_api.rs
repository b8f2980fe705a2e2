//! The public law API and its registry (issue 13): a law registered at startup flies like a
//! built-in; a law whose defaults break its own rules is refused naming the law and the rule; an
//! unknown name lists the registered ones; the scenario file's `[controllers.<law>.<channel>]`
//! tables are read and checked from the declarations, with errors at the file's line and column.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use quadlab::sim::channels::Channel;
use quadlab::sim::control::api::{ChannelLawApi, ChannelSignals, End, LawSpec, ParamSpec, Relation};
use quadlab::sim::control::registry::{self, RegisterError};
use quadlab::sim::control::{ControllerKind, LastSample};
use quadlab::sim::scenario::{parse_scenario, scenario_to_toml};
use quadlab::sim::simulator::Sim;

/// A PD law `v = −kp e − kd ė` written against the API alone.
#[derive(Clone, Debug, PartialEq)]
struct Pd {
    kp: f64,
    kd: f64,
}

impl ChannelLawApi for Pd {
    fn control(&mut self, _: f64, e: f64, e_dot: f64) -> ChannelSignals {
        ChannelSignals { v: -self.kp * e - self.kd * e_dot, ..ChannelSignals::default() }
    }
    fn advance(&mut self, _: f64) {}
    fn reset(&mut self) {}
    fn retune(&mut self, p: &[f64]) {
        (self.kp, self.kd) = (p[0], p[1]);
    }
    fn hand_over(&mut self, _: &LastSample) {}
    fn state(&self) -> Vec<f64> {
        Vec::new()
    }
    fn clone_box(&self) -> Box<dyn ChannelLawApi> {
        Box::new(self.clone())
    }
}

fn pd_spec(name: &'static str, kd_default: f64) -> LawSpec {
    let param = |name, default, relation| ParamSpec {
        name,
        unit: "1/s²",
        default,
        min: End::Open(0.0),
        max: End::Closed(1e6),
        relation,
        description: "a PD gain",
    };
    LawSpec {
        name,
        description: "PD for the tests",
        has_surface: false,
        params: vec![
            param("kp", [4.0, 100.0, 100.0, 100.0], None),
            // kd > 0.1 kp, a relation to another parameter.
            param("kd", [4.0, kd_default, 20.0, 20.0], Some(Relation::Above { other: "kp", factor: 0.1 })),
        ],
        build: |_, p| Box::new(Pd { kp: p[0], kd: p[1] }),
    }
}

#[test]
fn a_law_whose_defaults_break_its_rules_is_refused_naming_the_law_and_the_rule() {
    let e = registry::register(pd_spec("bad-pd", 5.0)).unwrap_err();
    assert!(matches!(e, RegisterError::BadDefault { law: "bad-pd", param: "kd", channel: Channel::Phi, .. }), "{e:?}");
    let text = e.to_string();
    assert!(text.contains("bad-pd") && text.contains("kd > kp/10 = 10"), "{text}");
    assert!(ControllerKind::from_name("bad-pd").is_none());
    // A built-in's name, or a table's, is taken.
    assert!(matches!(registry::register(pd_spec("pid", 20.0)), Err(RegisterError::BadName(_))));
    assert!(matches!(registry::register(pd_spec("surface", 20.0)), Err(RegisterError::BadName(_))));
    assert!(matches!(registry::register(pd_spec("stsmc", 20.0)), Err(RegisterError::BadName(_))));
}

#[test]
fn a_registered_law_flies_and_is_listed() {
    let kind = registry::register(pd_spec("test-pd", 20.0)).unwrap();
    assert_eq!(kind.name(), "test-pd");
    assert_eq!(ControllerKind::from_name("test-pd"), Some(kind));
    assert!(ControllerKind::all().contains(&kind) && ControllerKind::all().contains(&ControllerKind::STSMC));
    let err = ControllerKind::lookup("lqr").unwrap_err();
    for name in ["abftsmc", "pid", "stsmc", "test-pd"] {
        assert!(err.contains(name), "{err}");
    }
    let s = parse_scenario("t.toml", "name = \"t\"\nduration_s = 2\n[disturbance]\nenabled = false\n").unwrap();
    let r = Sim::new(&s, kind).unwrap().run(|_| {});
    assert!(r.lost_control.is_none());
    assert_eq!(r.controller, kind);
    assert!(!kind.has_surface() && !kind.has_barrier());
    // Its gains come from `[controllers.test-pd.<ch>]`.
    let s = parse_scenario("t.toml", "name = \"t\"\n[controllers.test-pd.z]\nkp = 9\n").unwrap();
    let ControllerKind::Registered(id) = kind else { panic!("registered") };
    assert_eq!(s.gains.laws.params(id, Channel::Z), vec![9.0, 4.0]);
}

/// `parse_scenario` of `name = "t"` and `body` refuses with `field`, a rule containing `rule`,
/// at the line and column of the first `at` in the text.
#[track_caller]
fn refused(body: &str, field: &str, rule: &str, at: &str) {
    let text = format!("name = \"t\"\n{body}");
    let e = parse_scenario("t.toml", &text).expect_err("refused");
    assert_eq!(e.field, field, "{e}");
    assert!(e.rule.contains(rule), "{e}");
    let offset = text.find(at).unwrap();
    let line = text[..offset].matches('\n').count() + 1;
    let column = offset - text[..offset].rfind('\n').map_or(0, |i| i + 1) + 1;
    assert_eq!((e.line, e.column), (Some(line), Some(column)), "{e}");
    assert_eq!(e.source, "t.toml");
}

#[test]
fn stsmc_gains_are_read_and_checked_from_its_declarations() {
    let ControllerKind::Registered(id) = ControllerKind::STSMC else { panic!("registered") };
    let s = parse_scenario("t.toml", "name = \"t\"\n[controllers.stsmc.all]\nc = 3\n[controllers.stsmc.phi]\nk1 = 7\n")
        .unwrap();
    let spec = registry::spec(id).unwrap();
    assert_eq!(
        s.gains.laws.params(id, Channel::Phi),
        vec![3.0, 7.0, spec.params[2].default[1], spec.params[3].default[1]]
    );
    assert_eq!(s.gains.laws.get(id, Channel::Z, 0), 3.0);
    // Written back and read again, bit for bit; a law at its defaults writes nothing.
    assert_eq!(parse_scenario("t.toml", &scenario_to_toml(&s)).unwrap(), s);
    let plain = parse_scenario("t.toml", "name = \"t\"\n").unwrap();
    assert!(!scenario_to_toml(&plain).contains("stsmc"));

    refused("[controllers.stsmc.phi]\nk9 = 1\n", "controllers.stsmc.phi.k9", "stsmc declares c, k1, k2, w_max", "k9");
    refused(
        "[controllers.stsmc.all]\nk2 = -1\n",
        "controllers.stsmc.all.k2",
        "must satisfy 0 < k2 <= 1e8 (got -1)",
        "k2",
    );
    refused("[controllers.stsmc.theta]\nw_max = 0\n", "controllers.stsmc.theta.w_max", "0 < w_max", "w_max");
    refused("[controllers.stsmc.roll]\nc = 1\n", "controllers.stsmc.roll", "unknown field `roll`", "roll]");
    refused("[controllers.stmc.z]\nc = 1\n", "controllers.stmc", "unknown field `stmc`", "stmc");
    refused("[controllers.stmc.z]\nc = 1\n", "controllers.stmc", "`stsmc`", "stmc");
    refused("controller = \"lqr\"\n", "controller", "stsmc", "controller");
}

#[test]
fn stsmc_is_declared_by_the_rule_of_spec_13_1() {
    let spec = ControllerKind::STSMC.spec().unwrap();
    assert_eq!(spec.params.iter().map(|p| p.name).collect::<Vec<_>>(), ["c", "k1", "k2", "w_max"]);
    let l = quadlab::sim::control::stsmc::DEFAULT_L;
    for (i, c) in Channel::ALL.into_iter().enumerate() {
        assert!((spec.params[1].default_for(c) - 1.5 * l[i].sqrt()).abs() < 1e-12, "k1 = 1.5 √L");
        assert!((spec.params[2].default_for(c) - 1.1 * l[i]).abs() < 1e-12, "k2 = 1.1 L");
        assert!(spec.params[2].default_for(c) > l[i], "k2 > L");
    }
    assert!(registry::validate_spec(spec).is_ok(), "its defaults keep its rules");
}

#[test]
fn quadlab_controllers_lists_every_law_with_its_parameters() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_quadlab")).arg("controllers").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for name in ControllerKind::names() {
        if name != "test-pd" {
            assert!(text.contains(&format!("\n{name} (")) || text.starts_with(&format!("{name} (")), "{name}:\n{text}");
        }
    }
    // stsmc's rows: name, unit, the four defaults, the rule and the description.
    let c = text.lines().find(|l| l.trim_start().starts_with("c ")).unwrap();
    for part in ["1/s", "2", "6", "0 < c <= 10000", "slope of the surface"] {
        assert!(c.contains(part), "{c}");
    }
    assert!(text.contains("k2 ") && text.contains("0 < k2 <= 1e8"), "{text}");
    // A built-in's rows carry its ranges and the validator's relations.
    assert!(text.contains("surface.alpha") && text.contains("alpha > beta"), "{text}");
    assert!(text.contains("barrier.dead_zone") && text.contains("dead_zone < epsilon/2"), "{text}");
    let rows = quadlab::sim::control::listing::params(ControllerKind::Asmc);
    assert_eq!(rows.len(), 6);
    assert!(rows.iter().all(|r| !r.rule.is_empty() && !r.description.is_empty()), "{rows:?}");
    for k in ControllerKind::ALL {
        let rows = quadlab::sim::control::listing::params(k);
        assert!(rows.iter().all(|r| !r.rule.is_empty()), "{k}: {rows:?}");
    }
}

#[test]
fn a_session_log_carries_stsmc_switches_gain_edits_and_ghosts() {
    use quadlab::sim::control::gain_edit::GainEdit;
    use quadlab::sim::ghost::GhostSpec;
    use quadlab::sim::scenario::{SessionFile, builtin_default, parse_session, session_to_toml};
    use quadlab::sim::simulator::{Edit, LoggedEdit};
    let ControllerKind::Registered(id) = ControllerKind::STSMC else { panic!("registered") };
    let mut s = quadlab::sim::scenario::Scenario { duration_s: 1.0, ..builtin_default().unwrap() };
    s.faults.clear();
    let mut gains = s.gains;
    gains.laws.set(id, Channel::Theta, 1, 12.5);
    let edits = vec![
        LoggedEdit { step: 10, t_s: 10.0 * s.h_s, edit: Edit::Controller(ControllerKind::STSMC) },
        LoggedEdit { step: 20, t_s: 20.0 * s.h_s, edit: Edit::Gains(GainEdit::of(&gains)) },
    ];
    let ghosts = vec![GhostSpec { controller: ControllerKind::STSMC, gains: Some(gains) }];
    let saved = SessionFile { edits, scenario: s, controller: ControllerKind::Abftsmc, end_step: 5_000, ghosts };
    let text = session_to_toml(&saved);
    assert!(text.contains("controller = \"stsmc\"") && text.contains("[edit.gains.stsmc.theta]"), "{text}");
    let back = parse_session("s.toml", &text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(back, saved);
    // A gain edit that breaks stsmc's rule is refused at its key.
    let bad = text.replacen("k1 = 12.5", "k1 = -1", 1);
    let e = parse_session("s.toml", &bad).expect_err("refused");
    assert!(e.field.ends_with("gains.stsmc.theta.k1") && e.rule.contains("0 < k1"), "{e}");
}

#[test]
fn compare_flies_stsmc_beside_the_built_ins() {
    let mut s = quadlab::sim::scenario::builtin_default().unwrap();
    s.duration_s = 1.0;
    s.faults.clear();
    let runs = quadlab::batch::compare(&s, &[ControllerKind::Abftsmc, ControllerKind::STSMC]).unwrap();
    assert_eq!(runs.len(), 2);
    assert_eq!(runs[1].report.controller, ControllerKind::STSMC);
    assert!(runs[1].report.lost_control.is_none());
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["compare", "--duration", "25", "--controllers", "abftsmc,stsmc"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("stsmc"));
}

#[test]
fn check_prints_the_gains_it_will_fly() {
    let dir = std::env::temp_dir().join(format!("quadlab-law-api-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("st.toml");
    std::fs::write(&p, "name = \"st\"\ncontroller = \"stsmc\"\n[controllers.stsmc.z]\nc = 3.5\n").unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_quadlab")).arg("check").arg(&p).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains(": ok:") && text.contains("gains stsmc flies:"), "{text}");
    let c = text.lines().find(|l| l.trim_start().starts_with("c ")).unwrap();
    assert_eq!(c.split_whitespace().collect::<Vec<_>>(), ["c", "3.5", "6", "6", "6"], "{text}");
    let p = dir.join("ab.toml");
    std::fs::write(&p, "name = \"ab\"\n[controllers.barrier.all]\nepsilon = 0.07\n").unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_quadlab")).arg("check").arg(&p).output().unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    let eps = text.lines().find(|l| l.trim_start().starts_with("barrier.epsilon")).unwrap();
    assert_eq!(
        eps.split_whitespace().collect::<Vec<_>>(),
        ["barrier.epsilon", "0.07", "0.07", "0.07", "0.07"],
        "{text}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_gain_edit_retunes_stsmc_and_keeps_its_integral() {
    use quadlab::sim::channels::Channels;
    use quadlab::sim::control::Controller;
    use quadlab::sim::control::gains::ControllerGains;
    let ControllerKind::Registered(id) = ControllerKind::STSMC else { panic!("registered") };
    let mut g = ControllerGains::default();
    let mut ctl = Controller::new(ControllerKind::STSMC, &g);
    let e = Channels::from_fn(|_| 0.01);
    for k in 0..100 {
        ctl.control(f64::from(k) * 1e-4, &e, &e);
        ctl.advance(1e-4);
    }
    let w = |ctl: &Controller| ctl.laws().z.clone();
    let before = w(&ctl);
    ctl.switch(ControllerKind::STSMC, &g);
    assert_eq!(w(&ctl), before, "the same law again only retunes");
    // w = −100 h k2 on z; a smaller w_max clamps it, a larger k1 keeps it.
    g.laws.set(id, Channel::Z, 1, 9.0);
    g.laws.set(id, Channel::Z, 3, 1e-3);
    ctl.retune(&g);
    let s = ctl.control(0.01, &e, &e);
    assert_eq!(s.z.integrator, Some(-1e-3));
    let c = g.laws.get(id, Channel::Z, 0);
    let sv: f64 = 0.01 + c * 0.01;
    assert!((s.z.v - (-c * 0.01 - 9.0 * sv.sqrt() - 1e-3)).abs() < 1e-12, "{:?}", s.z);
}
