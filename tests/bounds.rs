//! Every range of the bounds table (`sim::scenario::bounds`, issue 11) and every gain's declared
//! range (`sim::control::builtins`, issue 13) is the one the validator applies: for each row a
//! key it covers is refused just outside each end with the row's rule and reason, and accepted
//! at the end inside; and the README prints the table as it is.
#![allow(clippy::unwrap_used)]

use quadlab::sim::channels::Channel;
use quadlab::sim::control::builtins::PARAMS;
use quadlab::sim::scenario::bounds::{self, BOUNDS, Bound, End};
use quadlab::sim::scenario::parse_scenario;

/// One key of a bound: the file with `{v}` where the value goes, its field and key.
struct Case {
    bound: &'static Bound,
    body: &'static str,
    field: &'static str,
    key: &'static str,
    /// Whether the ends inside the range make a valid file (a relation with another key, or
    /// the step count, can refuse an end that the range allows).
    ends_valid: [bool; 2],
}

fn cases() -> Vec<Case> {
    let c = |bound, body, field, key| Case { bound, body, field, key, ends_valid: [true, true] };
    let mut out = vec![
        Case {
            ends_valid: [false, true],
            ..c(&bounds::DURATION_S, "duration_s = {v}\nh_s = 0.1\n", "duration_s", "duration_s")
        },
        c(&bounds::H_S, "duration_s = 1\nh_s = {v}\n", "h_s", "h_s"),
        c(
            &bounds::TIME_S,
            "[reference]\nkind = \"step\"\nfrom_m = [0, 0, 1]\nto_m = [1, 0, 1]\nat_s = {v}\n",
            "reference.at_s",
            "at_s",
        ),
        c(&bounds::GRAVITY, "[vehicle]\ngravity_mps2 = {v}\n", "vehicle.gravity_mps2", "gravity_mps2"),
        c(&bounds::MASS, "[vehicle]\nmass_kg = {v}\n", "vehicle.mass_kg", "mass_kg"),
        c(&bounds::INERTIA, "[vehicle]\niy_kgm2 = {v}\n", "vehicle.iy_kgm2", "iy_kgm2"),
        c(
            &bounds::ROTOR_INERTIA,
            "[vehicle]\nrotor_inertia_kgm2 = {v}\n",
            "vehicle.rotor_inertia_kgm2",
            "rotor_inertia_kgm2",
        ),
        c(&bounds::ARM, "[vehicle]\narm_m = {v}\n", "vehicle.arm_m", "arm_m"),
        c(&bounds::THRUST_COEFF, "[vehicle]\nthrust_coeff = {v}\n", "vehicle.thrust_coeff", "thrust_coeff"),
        c(&bounds::DRAG_COEFF, "[vehicle]\ndrag_coeff = {v}\n", "vehicle.drag_coeff", "drag_coeff"),
        c(&bounds::OMEGA_MAX, "[vehicle]\nomega_max_radps = {v}\n", "vehicle.omega_max_radps", "omega_max_radps"),
        c(&bounds::SCALE, "[uncertainty]\ninertia_scale = {v}\n", "uncertainty.inertia_scale", "inertia_scale"),
        c(
            &bounds::LINEAR_DRAG,
            "[uncertainty]\nlinear_drag_nspm = {v}\n",
            "uncertainty.linear_drag_nspm",
            "linear_drag_nspm",
        ),
        c(
            &bounds::AMPLITUDE_SCALE,
            "[disturbance]\namplitude_scale = {v}\n",
            "disturbance.amplitude_scale",
            "amplitude_scale",
        ),
        c(
            &bounds::FREQUENCY_SCALE,
            "[disturbance]\nfrequency_scale = {v}\n",
            "disturbance.frequency_scale",
            "frequency_scale",
        ),
        c(
            &bounds::POSITION,
            "[reference]\nkind = \"hover\"\nposition_m = [0, {v}, 1]\n",
            "reference.position_m",
            "position_m[1]",
        ),
        c(
            &bounds::YAW,
            "[reference]\nkind = \"hover\"\nposition_m = [0, 0, 1]\nyaw_rad = {v}\n",
            "reference.yaw_rad",
            "yaw_rad",
        ),
        c(
            &bounds::EXTENT,
            "[reference]\nkind = \"circle\"\ncenter_m = [0, 0, 1]\nperiod_s = 5\nradius_m = {v}\n",
            "reference.radius_m",
            "radius_m",
        ),
        c(
            &bounds::PERIOD,
            "[reference]\nkind = \"circle\"\ncenter_m = [0, 0, 1]\nradius_m = 1\nperiod_s = {v}\n",
            "reference.period_s",
            "period_s",
        ),
        c(
            &bounds::CLIMB,
            "[reference]\nkind = \"helix\"\ncenter_m = [0, 0, 1]\nradius_m = 1\nperiod_s = 5\nclimb_mps = {v}\n",
            "reference.climb_mps",
            "climb_mps",
        ),
        c(
            &bounds::EFFECTIVENESS,
            "[[faults]]\nrotor = 1\nstart_s = 1\nshape = \"step\"\neffectiveness = {v}\n",
            "faults[0].effectiveness",
            "effectiveness",
        ),
        c(
            &bounds::FAULT_OMEGA,
            "[[faults]]\nrotor = 1\nstart_s = 1\nshape = \"sinusoid\"\namplitude = 0.4\nomega_radps = {v}\n",
            "faults[0].omega_radps",
            "omega_radps",
        ),
        c(
            &bounds::RAMP_S,
            "[[faults]]\nrotor = 1\nstart_s = 1\nshape = \"ramp\"\neffectiveness = 0.4\nramp_s = {v}\n",
            "faults[0].ramp_s",
            "ramp_s",
        ),
        c(&bounds::OUTER_GAIN, "[outer_loop]\nkd = {v}\n", "outer_loop.kd", "kd"),
        c(&bounds::OUTER_KI, "[outer_loop]\nki = {v}\n", "outer_loop.ki", "ki"),
        c(&bounds::A_MAX, "[outer_loop]\na_max_mps2 = {v}\n", "outer_loop.a_max_mps2", "a_max_mps2"),
        c(&bounds::ANG_MAX, "[outer_loop]\nang_max_rad = {v}\n", "outer_loop.ang_max_rad", "ang_max_rad"),
        c(&bounds::FILTER_OMEGA, "[command_filter]\nomega_radps = {v}\n", "command_filter.omega_radps", "omega_radps"),
        c(&bounds::FILTER_DAMPING, "[command_filter]\ndamping = {v}\n", "command_filter.damping", "damping"),
    ];
    // The fault times share TIME_S with at_s; checked here on their own key too.
    out.push(c(
        &bounds::TIME_S,
        "[[faults]]\nrotor = 1\nshape = \"step\"\neffectiveness = 0.5\nstart_s = {v}\n",
        "faults[0].start_s",
        "start_s",
    ));
    out.last_mut().unwrap().ends_valid = [true, false];
    out
}

/// The value just outside end `e` (below it for the lower end) and the value at the end inside.
fn around(e: End, lower: bool) -> (f64, f64) {
    match (e, lower) {
        (End::Closed(v), true) => (v.next_down(), v),
        (End::Closed(v), false) => (v.next_up(), v),
        (End::Open(v), true) => (v, v.next_up()),
        (End::Open(v), false) => (v, v.next_down()),
    }
}

#[test]
fn every_bound_is_applied_to_its_keys_at_both_ends() {
    for case in cases() {
        for (end, lower) in [(case.bound.min, true), (case.bound.max, false)] {
            let (outside, inside) = around(end, lower);
            // `{:?}` writes the shortest text that reads back to the same double.
            let text = |v: f64| format!("name = \"t\"\n{}", case.body.replace("{v}", &format!("{v:?}")));
            let e = parse_scenario("t.toml", &text(outside)).err().unwrap_or_else(|| {
                panic!(
                    "{} = {outside:?} accepted ({} end of `{}`)",
                    case.field,
                    if lower { "lower" } else { "upper" },
                    case.bound.keys
                )
            });
            assert_eq!(e.field, case.field, "{e}");
            let inequality = case.bound.inequality(case.key);
            assert!(e.rule.contains(&inequality) && e.rule.ends_with(case.bound.why), "`{inequality}`: {e}");
            assert!(e.line.is_some() && e.column.is_some(), "{e}");
            if case.ends_valid[usize::from(!lower)] {
                let s = parse_scenario("t.toml", &text(inside));
                assert!(s.is_ok(), "{} = {inside:?} refused: {:?}", case.field, s.err().map(|e| e.to_string()));
            }
        }
    }
}

#[test]
fn every_row_of_the_table_is_checked_here() {
    let checked: Vec<&str> = cases().iter().map(|c| c.bound.keys).collect();
    for b in BOUNDS {
        assert!(checked.contains(&b.keys), "no case for `{}`", b.keys);
    }
}

#[test]
fn the_readme_prints_the_table() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let table = bounds::markdown_table();
    assert!(
        readme.contains(&table),
        "README.md's bounds table differs from sim::scenario::bounds::markdown_table(); paste this:\n{table}"
    );
}

/// A file that sets `controllers.<table>.<ch>.<key> = {v}` for a declared gain, with what its
/// relation needs beside it: `alpha > beta` is flown with the lowest beta below alpha (or the
/// highest alpha above beta), `dead_zone < epsilon/2` with a wide barrier.
fn gain_file(table: &str, ch: &str, key: &str, v: f64) -> String {
    let companion = match (table, key) {
        ("surface", "alpha") => format!("beta = {:?}\n", (1.0f64.next_up() + v.min(2.0)) / 2.0),
        ("surface", "beta") => "alpha = 10\n".to_string(),
        ("barrier", "dead_zone") => "epsilon = 1000\n".to_string(),
        ("barrier", "epsilon") => "dead_zone = 0\n".to_string(),
        _ => String::new(),
    };
    format!("name = \"t\"\n[controllers.{table}.{ch}]\n{companion}{key} = {v:?}\n")
}

#[test]
fn every_declared_gain_is_refused_outside_its_range_and_flies_at_its_ends() {
    for p in PARAMS {
        for c in Channel::ALL {
            for (end, lower) in [(p.spec.min, true), (p.spec.max, false)] {
                let (outside, inside) = around(end, lower);
                let (key, ch) = (p.spec.name, c.name());
                let field = format!("controllers.{}.{ch}.{key}", p.table);
                let e = parse_scenario("t.toml", &gain_file(p.table, ch, key, outside))
                    .err()
                    .unwrap_or_else(|| panic!("{field} = {outside:?} accepted"));
                assert_eq!(e.field, field, "{e}");
                let range = p.spec.range();
                assert!(e.rule.contains(&range) && e.rule.ends_with(p.why), "`{range}`: {e}");
                assert!(e.line.is_some() && e.column.is_some(), "{e}");
                let s = parse_scenario("t.toml", &gain_file(p.table, ch, key, inside));
                // The relations refuse two ends the ranges allow: alpha's lowest leaves no beta in
                // (1, alpha) below it, and dead_zone's highest (1e3) is above the widest ε/2.
                let related = [("surface", "alpha", true), ("barrier", "dead_zone", false)];
                if !related.contains(&(p.table, key, lower)) {
                    assert!(s.is_ok(), "{field} = {inside:?} refused: {:?}", s.err().map(|e| e.to_string()));
                }
            }
        }
    }
}
