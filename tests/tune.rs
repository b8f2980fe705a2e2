//! `quadlab tune`'s library (issue 15, items 1 and 2): the same tuned gains bit for bit on 1
//! and 2 threads for a seed, never a higher training cost than the start's, and the free
//! parameters' expansion and bounds. Short runs: paper scenario 1 flown 1 s past its fault.
#![allow(clippy::unwrap_used)]

use quadlab::tune::cost::{cost, train_baselines};
use quadlab::tune::optimise::{Options, optimise};
use quadlab::tune::parse_spec;
use std::path::Path;
use std::sync::atomic::AtomicBool;

/// One free parameter (ABFTSMC's barrier ε on z), one training case of 21 s.
const SPEC: &str = r#"
controller = "abftsmc"
free = ["controllers.barrier.z.epsilon"]
[[train]]
scenario = "paper-scenario-1.toml"
duration_s = 21.0
"#;

fn scenarios() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"))
}

#[test]
fn a_seed_gives_the_same_gains_on_one_and_two_threads_and_never_a_worse_cost() {
    let spec = parse_spec("t.toml", SPEC, scenarios()).unwrap();
    let (train, start_cost) = train_baselines(&spec).unwrap();
    // The start costs itae_weight + tv_weight on its own case.
    assert!((start_cost - 1.1).abs() < 1e-12, "{start_cost}");
    let never = AtomicBool::new(false);
    let run = |jobs| {
        let opts = Options { budget: 8, jobs, seed: 3 };
        optimise(&spec, &train, start_cost, opts, &never, &mut |_, _| {}).unwrap()
    };
    let (one, two) = (run(1), run(2));
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&one.tuned), bits(&two.tuned));
    assert_eq!(one.generations, two.generations);
    assert_eq!(one.evals, 8, "two generations of 4");
    assert!(one.tuned_cost <= start_cost, "{} > {start_cost}", one.tuned_cost);
    assert!(!one.interrupted);
    // The tuned cost is what the tuned gains cost when flown again (the crate's own ranking adds
    // the distance outside the box; the reported best is the flown cost), and it is the lowest
    // cost of any generation.
    let again = cost(spec.kind, &spec.free, &one.tuned, &spec.weights, &train);
    assert_eq!(again.to_bits(), one.tuned_cost.to_bits(), "{again} != {}", one.tuned_cost);
    let lowest = one.generations.iter().map(|g| g.best).fold(start_cost, f64::min);
    assert_eq!(lowest.to_bits(), one.tuned_cost.to_bits());
}

#[test]
fn all_expands_to_the_four_channels_and_bounds_narrow_the_box() {
    let text = SPEC.replace(
        r#"free = ["controllers.barrier.z.epsilon"]"#,
        r#"free = ["controllers.barrier.all.epsilon", "controllers.surface.phi.*"]
[bounds]
"controllers.barrier.all.epsilon" = { min = 0.01, max = 0.2, log = true }"#,
    );
    let spec = parse_spec("t.toml", &text, scenarios()).unwrap();
    let keys: Vec<&str> = spec.free.iter().map(|p| p.key.as_str()).collect();
    assert_eq!(
        &keys[..4],
        [
            "controllers.barrier.z.epsilon",
            "controllers.barrier.phi.epsilon",
            "controllers.barrier.theta.epsilon",
            "controllers.barrier.psi.epsilon"
        ]
    );
    assert!(keys.contains(&"controllers.surface.phi.b1") && !keys.contains(&"controllers.barrier.phi.rho"), "{keys:?}");
    // A law's selector frees every parameter of its tables on a channel.
    let all_phi = SPEC.replace("controllers.barrier.z.epsilon", "abftsmc.phi.*");
    let keys: Vec<String> =
        parse_spec("t.toml", &all_phi, scenarios()).unwrap().free.into_iter().map(|p| p.key).collect();
    assert!(
        keys.contains(&"controllers.surface.phi.b1".into()) && keys.contains(&"controllers.barrier.phi.rho".into()),
        "{keys:?}"
    );
    let e = &spec.free[0];
    assert_eq!((e.search.min, e.search.max, e.search.log), (0.01, 0.2, true));
    // The unit box maps back onto the bounds, on a log scale.
    assert!((e.from_unit(0.5) - (0.01f64 * 0.2).sqrt()).abs() < 1e-12);
    assert_eq!(e.from_unit(-3.0), 0.01);
}

#[test]
fn a_candidate_that_breaks_a_relation_is_never_flown_and_costs_infinity() {
    let text = SPEC.replace("controllers.barrier.z.epsilon", "controllers.barrier.z.dead_zone");
    let spec = parse_spec("t.toml", &text, scenarios()).unwrap();
    let (train, _) = train_baselines(&spec).unwrap();
    let epsilon = 0.05; // paper scenario 1's ε on z: dead_zone must stay below ε/2
    let rule = quadlab::tune::cost::fly(spec.kind, &spec.free, &[epsilon], &spec.train[0]).unwrap_err();
    assert!(rule.contains("dead_zone") && rule.contains("epsilon"), "{rule}");
    let c = cost(spec.kind, &spec.free, &[epsilon], &spec.weights, &train);
    assert_eq!(c, f64::INFINITY);
}

#[test]
fn the_shipped_specs_train_and_validate_on_the_cases_the_readme_names_never_the_same() {
    let dir = scenarios().join("tune");
    let paper = quadlab::tune::load_spec(&dir.join("abftsmc.toml")).unwrap_or_else(|e| panic!("{e}"));
    let varied = quadlab::tune::load_spec(&dir.join("abftsmc-varied.toml")).unwrap_or_else(|e| panic!("{e}"));
    for (spec, train) in [(&paper, 2), (&varied, 10)] {
        assert_eq!((spec.free.len(), spec.train.len(), spec.validate.len()), (10, train, 40));
        // No training case is a validation case: the faults drawn differ (another seed).
        for t in &spec.train {
            for v in &spec.validate {
                assert_ne!(t.scenario.faults, v.scenario.faults, "{} is also {}", t.name, v.name);
            }
        }
    }
    assert_eq!(varied.train[2].name, "../sweeps/mc-train.toml#0");
    assert!(paper.validate[0].name.starts_with("../sweeps/monte-carlo.toml#"));
}

#[test]
fn a_sweeps_cells_are_training_cases_that_a_search_flies() {
    // The first cell of the varied spec's training sweep, cut by the sweep's own 30 s.
    let text = "controller = \"abftsmc\"\nfree = [\"controllers.barrier.theta.epsilon\"]\n\
                [[train]]\nsweep = \"sweeps/mc-train.toml\"\nsamples = 1\n";
    let spec = parse_spec("t.toml", text, scenarios()).unwrap();
    assert_eq!(spec.train.len(), 1);
    assert_eq!(spec.train[0].name, "sweeps/mc-train.toml#0");
    let (train, start_cost) = train_baselines(&spec).unwrap();
    let opts = Options { budget: 4, jobs: 2, seed: 1 };
    let o = optimise(&spec, &train, start_cost, opts, &AtomicBool::new(false), &mut |_, _| {}).unwrap();
    assert_eq!(o.evals, 4);
    assert!(o.tuned_cost <= start_cost && o.tuned_cost.is_finite(), "{} vs {start_cost}", o.tuned_cost);
}
