//! Determinism is a tested contract (DESIGN §4.9): the same scenario gives bit-identical results
//! run after run and whatever the number of threads, and a golden hash pins one run.
#![allow(clippy::unwrap_used)]

mod common;

use common::scenario;
use quadlab::batch::compare;
use quadlab::sim::channels::Output;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::scenario::Scenario;
use quadlab::sim::simulator::{RunReport, Sim};

/// FNV-1a over the bits of every sample's state and inputs, and of the report's indices.
fn fingerprint(s: &Scenario, k: ControllerKind) -> (u64, RunReport) {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |v: f64| {
        for b in v.to_bits().to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    };
    let mut sim = Sim::new(s, k).unwrap();
    let report = sim.run(|x| {
        x.state.to_array().into_iter().for_each(&mut eat);
        x.u_cmd.to_array().into_iter().for_each(&mut eat);
    });
    for o in Output::ALL {
        let i = report.indices.get(o);
        [i.iae, i.ise, i.itae].into_iter().for_each(&mut eat);
    }
    report.chattering.tv_u.to_array().into_iter().for_each(&mut eat);
    (h, report)
}

fn short_paper_1() -> Scenario {
    let mut s = scenario("paper-scenario-1.toml");
    s.duration_s = 25.0; // covers the fault at 20 s
    s
}

#[test]
fn same_scenario_same_bits_twice() {
    let s = short_paper_1();
    for k in ControllerKind::ALL {
        let (a, ra) = fingerprint(&s, k);
        let (b, rb) = fingerprint(&s, k);
        assert_eq!(a, b, "{k}");
        assert_eq!(ra, rb, "{k}");
    }
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let s = short_paper_1();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| compare(&s, &ControllerKind::ALL).unwrap()).into_iter().map(|o| o.report).collect::<Vec<_>>()
    };
    let one = run(1);
    assert_eq!(one, run(4));
    let solo: Vec<RunReport> = ControllerKind::ALL.iter().map(|&k| Sim::new(&s, k).unwrap().run(|_| {})).collect();
    assert_eq!(one, solo, "compare gives each controller's solo run");
}

/// The golden hash of ABFTSMC on paper scenario 1 cut to 25 s. It depends on the platform's
/// libm (x86_64 glibc here). If a deliberate change of the model moves it, rerun this test,
/// check the new numbers (`quadlab compare`), and paste the printed hash here.
#[test]
fn golden_hash_of_one_run() {
    const GOLDEN: u64 = 0x71a8_d59e_1fb0_330f;
    let (h, r) = fingerprint(&short_paper_1(), ControllerKind::Abftsmc);
    assert!(r.lost_control.is_none());
    assert_eq!(h, GOLDEN, "golden hash changed: new value {h:#018x}");
}
