//! Every scenario rule refuses a broken file with the key's dotted path, the rule, and the line and
//! column of the key (DESIGN §4.6). Each body below is appended to `name = "t"`; each refusal is
//! checked against the first occurrence of a marker text in the file, so the position is exact.

use quadlab::sim::scenario::{MAX_FILE_BYTES, Scenario, ScenarioError, builtin_default, parse_scenario, validate};

/// Line and column (1-based, in characters) of the first `needle` in `text`.
fn position_of(text: &str, needle: &str) -> (usize, usize) {
    let offset = text.find(needle).unwrap_or_else(|| panic!("`{needle}` is not in\n{text}"));
    let before = &text[..offset];
    (before.matches('\n').count() + 1, before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1)
}

/// Expects `text` refused at `field` by a rule containing `rule`, reported at the first `at`.
#[track_caller]
fn refused_file(text: &str, field: &str, rule: &str, at: Option<&str>) -> ScenarioError {
    let e = match parse_scenario("t.toml", text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e,
    };
    assert_eq!(e.field, field, "{e}\n--- in ---\n{text}");
    assert!(e.rule.contains(rule), "rule `{}` lacks `{rule}`\n--- in ---\n{text}", e.rule);
    assert_eq!(e.line.zip(e.column), at.map(|n| position_of(text, n)), "{e}\n--- in ---\n{text}");
    e
}

/// [`refused_file`] on `name = "t"` followed by `body`.
#[track_caller]
fn refused(body: &str, field: &str, rule: &str, at: Option<&str>) -> ScenarioError {
    refused_file(&format!("name = \"t\"\n{body}"), field, rule, at)
}

/// `name = "t"` followed by `body` parses and validates.
#[track_caller]
fn accepted(body: &str) -> Scenario {
    parse_scenario("t.toml", &format!("name = \"t\"\n{body}")).unwrap_or_else(|e| panic!("{e}"))
}

/// Each key of `[header]` (dotted path `path`) refused with each bad value by `rule`, a range
/// that names the key (`KEY` in `rule` stands for it).
#[track_caller]
fn each_key(header: &str, path: &str, keys: &[&str], bad: &[&str], rule: &str) {
    for key in keys {
        for value in bad {
            let body = if header.is_empty() { String::new() } else { format!("[{header}]\n") };
            let field = if path.is_empty() { key.to_string() } else { format!("{path}.{key}") };
            refused(&format!("{body}{key} = {value}\n"), &field, &rule.replace("KEY", key), Some(&format!("{key} =")));
        }
    }
}

const POSITIVE: &[&str] = &["0.0", "-1.5"];
const NEGATIVE: &[&str] = &["-1.0", "-1e-9"];
/// The rule of a range with a positive lower end (open at 0, or a positive minimum).
const MUST_BE_POSITIVE: &str = " KEY <";
/// The rule of a range that starts at 0, included.
const MUST_BE_NON_NEGATIVE: &str = "must satisfy 0 <= KEY <=";

#[test]
fn unknown_keys_are_refused_at_every_level() {
    let cases = [
        ("bogus = 1\n", "bogus", "bogus"),
        ("[vehicle]\nbogus = 1\n", "vehicle.bogus", "bogus"),
        ("[uncertainty]\nbogus = 1\n", "uncertainty.bogus", "bogus"),
        ("[disturbance]\nbogus = 1\n", "disturbance.bogus", "bogus"),
        ("[reference]\nbogus = 1\n", "reference.bogus", "bogus"),
        (
            "[reference]\nkind = \"waypoints\"\n[[reference.points]]\ntime_s = 0\nbogus = 1\n",
            "reference.points[0].bogus",
            "bogus",
        ),
        (
            "[reference]\nkind = \"waypoints\"\npoints = [{ time_s = 0, bogus = 1 }]\n",
            "reference.points[0].bogus",
            "bogus",
        ),
        ("[[faults]]\nrotor = 1\n[[faults]]\nbogus = 1\n", "faults[1].bogus", "bogus"),
        ("[controllers]\nbogus = 1\n", "controllers.bogus", "bogus"),
        ("[controllers.surface]\nbogus = 1\n", "controllers.surface.bogus", "bogus"),
        ("[controllers.surface.roll]\nb1 = 1\n", "controllers.surface.roll", "roll]"),
        ("[controllers.surface.phi]\nbogus = 1\n", "controllers.surface.phi.bogus", "bogus"),
        ("[controllers.barrier]\nbogus = 1\n", "controllers.barrier.bogus", "bogus"),
        ("[controllers.barrier.all]\nbogus = 1\n", "controllers.barrier.all.bogus", "bogus"),
        ("[controllers.ftsmc.z]\nbogus = 1\n", "controllers.ftsmc.z.bogus", "bogus"),
        ("[controllers.asmc.theta]\nbogus = 1\n", "controllers.asmc.theta.bogus", "bogus"),
        ("[controllers.abtsmc.psi]\nbogus = 1\n", "controllers.abtsmc.psi.bogus", "bogus"),
        ("[controllers.pid.all]\nbogus = 1\n", "controllers.pid.all.bogus", "bogus"),
        ("[outer_loop]\nbogus = 1\n", "outer_loop.bogus", "bogus"),
        ("[command_filter]\nbogus = 1\n", "command_filter.bogus", "bogus"),
        ("controllers.surface.z.bogus = 1\n", "controllers.surface.z.bogus", "bogus"),
    ];
    for (body, field, at) in cases {
        refused(body, field, "unknown field `", Some(at));
    }
}

#[test]
fn wrong_types_and_unknown_names_are_refused_at_the_value() {
    refused("duration_s = \"long\"\n", "duration_s", "invalid type", Some("\"long\""));
    refused("[vehicle]\nmass_kg = true\n", "vehicle.mass_kg", "invalid type", Some("true"));
    refused("[[faults]]\nrotor = 1.5\n", "faults[0].rotor", "invalid type", Some("1.5"));
    refused("[reference]\nkind = \"hover\"\nposition_m = [0, 1]\n", "reference.position_m", "length", Some("[0, 1]"));
    refused("mode = \"velocity\"\n", "mode", "unknown variant `velocity`", Some("\"velocity\""));
    refused("site = \"motor\"\n", "site", "unknown variant", Some("\"motor\""));
    refused("[vehicle]\npreset = \"x500\"\n", "vehicle.preset", "unknown variant", Some("\"x500\""));
    refused("[reference]\nkind = \"spiral\"\n", "reference.kind", "unknown variant", Some("\"spiral\""));
    refused("[[faults]]\nshape = \"square\"\n", "faults[0].shape", "unknown variant", Some("\"square\""));
    refused("[controllers.barrier]\npolicy = \"reset\"\n", "controllers.barrier.policy", "`hold`", Some("\"reset\""));
    refused(
        "controller = \"lqr\"\n",
        "controller",
        "expected one of asmc, ftsmc, abtsmc, abftsmc-sign, abftsmc, pid",
        Some("controller"),
    );
}

#[test]
fn syntax_errors_are_located() {
    // A key given twice is named, with its table, though the document could not be built.
    let e = refused("duration_s = 1\nduration_s = 2\n", "duration_s", "duplicate key", Some("duration_s = 2"));
    assert!(e.to_string().starts_with("t.toml:3:1: field `duration_s`: is given twice"), "{e}");
    refused(
        "[controllers.barrier.phi]\nepsilon = 0.1\nepsilon = 0.2\n",
        "controllers.barrier.phi.epsilon",
        "twice",
        Some("epsilon = 0.2"),
    );
    refused(
        "duration_s = 30\n[[faults]]\nrotor = 1\nstart_s = 1\n[[faults]]\nrotor = 2\nrotor = 3\n",
        "faults[1].rotor",
        "twice",
        Some("rotor = 3"),
    );
    let e = parse_scenario("t.toml", "name = \"t\"\n[disturbance]\nenabled = true\n[disturbance]\n")
        .err()
        .unwrap_or_else(|| panic!("a table given twice was accepted"));
    assert_eq!((e.field.as_str(), e.line), ("disturbance", Some(4)), "{e}");
    let e = parse_scenario("t.toml", "name = \"t\"\nh_s = = 3\n").err();
    assert_eq!(e.and_then(|e| e.line), Some(2));
}

#[test]
fn name_is_required_and_not_empty() {
    // A missing top-level key, or an empty file, is reported at line 1, column 1 (the file).
    refused_file("duration_s = 10\n", "name", "is required", Some("duration_s"));
    let e = parse_scenario("t.toml", "").err().unwrap_or_else(|| panic!("an empty file was accepted"));
    assert_eq!(e.to_string(), "t.toml:1:1: field `name`: is required");
    refused_file("name = \"\"\n", "name", "must not be empty", Some("name"));
    refused_file("name = \"  \"\n", "name", "must not be empty", Some("name"));
}

#[test]
fn every_number_must_be_finite() {
    refused("duration_s = nan\n", "duration_s", "finite", Some("duration_s"));
    refused("h_s = inf\n", "h_s", "finite", Some("h_s"));
    refused("[vehicle]\nmass_kg = nan\n", "vehicle.mass_kg", "finite", Some("mass_kg"));
    refused("[uncertainty]\nlinear_drag_nspm = inf\n", "uncertainty.linear_drag_nspm", "finite", Some("linear_drag"));
    let hover = "[reference]\nkind = \"hover\"\n";
    refused(&format!("{hover}position_m = [0, nan, 1]\n"), "reference.position_m", "finite", Some("position_m"));
    refused(
        &format!("{hover}position_m = [0, 0, 1]\nyaw_rad = -inf\n"),
        "reference.yaw_rad",
        "finite",
        Some("yaw_rad"),
    );
    let helix = "[reference]\nkind = \"helix\"\ncenter_m = [0, 0, 1]\nradius_m = 1\nperiod_s = 9\n";
    refused(&format!("{helix}climb_mps = nan\n"), "reference.climb_mps", "finite", Some("climb_mps"));
    let fault = "[[faults]]\nrotor = 1\nshape = \"step\"\neffectiveness = 0.5\n";
    refused(&format!("{fault}start_s = nan\n"), "faults[0].start_s", "finite", Some("start_s"));
    refused(&format!("{fault}end_s = inf\n"), "faults[0].end_s", "finite", Some("end_s"));
    refused("[controllers.pid.z]\nkp = nan\n", "controllers.pid.z.kp", "finite", Some("kp"));
    refused("[controllers.surface.psi]\nalpha = inf\n", "controllers.surface.psi.alpha", "finite", Some("alpha"));
    refused("[outer_loop]\nki = -inf\n", "outer_loop.ki", "finite", Some("ki"));
}

#[test]
fn positive_parameters() {
    each_key("", "", &["duration_s", "h_s"], POSITIVE, MUST_BE_POSITIVE);
    let vehicle = [
        "gravity_mps2",
        "mass_kg",
        "ix_kgm2",
        "iy_kgm2",
        "iz_kgm2",
        "rotor_inertia_kgm2",
        "arm_m",
        "thrust_coeff",
        "drag_coeff",
        "omega_max_radps",
    ];
    each_key("vehicle", "vehicle", &vehicle, POSITIVE, MUST_BE_POSITIVE);
    each_key("uncertainty", "uncertainty", &["mass_scale", "inertia_scale"], POSITIVE, MUST_BE_POSITIVE);
    each_key("controllers.surface.theta", "controllers.surface.theta", &["b1", "b2"], POSITIVE, MUST_BE_POSITIVE);
    let barrier = ["rho", "epsilon", "zeta_ratio", "q_max"];
    each_key("controllers.barrier.phi", "controllers.barrier.phi", &barrier, POSITIVE, MUST_BE_POSITIVE);
    let asmc = ["lambda1", "lambda0", "gamma", "k_max"];
    each_key("controllers.asmc.z", "controllers.asmc.z", &asmc, POSITIVE, MUST_BE_POSITIVE);
    each_key("controllers.abtsmc.psi", "controllers.abtsmc.psi", &["lambda", "k1", "k2"], POSITIVE, MUST_BE_POSITIVE);
    each_key("controllers.pid.phi", "controllers.pid.phi", &["integral_limit"], POSITIVE, MUST_BE_POSITIVE);
    each_key("outer_loop", "outer_loop", &["kp", "kd", "a_max_mps2"], POSITIVE, MUST_BE_POSITIVE);
    each_key("command_filter", "command_filter", &["omega_radps", "damping"], POSITIVE, MUST_BE_POSITIVE);
}

#[test]
fn non_negative_parameters() {
    each_key("uncertainty", "uncertainty", &["linear_drag_nspm"], NEGATIVE, MUST_BE_NON_NEGATIVE);
    let dist = ["amplitude_scale", "frequency_scale"];
    each_key("disturbance", "disturbance", &dist, NEGATIVE, MUST_BE_NON_NEGATIVE);
    each_key("controllers.barrier.z", "controllers.barrier.z", &["mu", "dead_zone"], NEGATIVE, MUST_BE_NON_NEGATIVE);
    each_key("controllers.asmc.phi", "controllers.asmc.phi", &["eta", "dead_zone"], NEGATIVE, MUST_BE_NON_NEGATIVE);
    each_key("controllers.ftsmc.theta", "controllers.ftsmc.theta", &["k1", "k2"], NEGATIVE, MUST_BE_NON_NEGATIVE);
    each_key("controllers.pid.psi", "controllers.pid.psi", &["kp", "ki", "kd"], NEGATIVE, MUST_BE_NON_NEGATIVE);
    each_key("outer_loop", "outer_loop", &["ki"], NEGATIVE, MUST_BE_NON_NEGATIVE);
    let s = accepted("[disturbance]\namplitude_scale = 0\n[controllers.pid.all]\nkp = 0\nki = 0\nkd = 0\n");
    assert_eq!(s.gains.pid.theta.kp, 0.0);
}

#[test]
fn beta_lies_strictly_between_one_and_two() {
    let e = refused("[controllers.surface.phi]\nbeta = 3\n", "controllers.surface.phi.beta", "", Some("beta"));
    assert_eq!(e.rule, "must satisfy 1 < beta < 2 (got 3): spec [R-13]: β >= 2 makes the equivalent control singular");
    refused("[controllers.surface.z]\nbeta = 1\n", "controllers.surface.z.beta", "1 < beta < 2", Some("beta"));
    refused(
        "[controllers.surface.psi]\nbeta = 2\nalpha = 3\n",
        "controllers.surface.psi.beta",
        "1 < beta",
        Some("beta"),
    );
}

#[test]
fn alpha_exceeds_beta() {
    refused(
        "[controllers.surface.theta]\nalpha = 1.5\n",
        "controllers.surface.theta.alpha",
        "alpha > beta",
        Some("alpha"),
    );
    accepted("[controllers.surface.theta]\nalpha = 1.7\n");
}

#[test]
fn a_value_set_for_all_channels_is_reported_where_it_is_written() {
    let body = "[controllers.surface.all]\nb1 = 2\nbeta = 2.5\n";
    refused(body, "controllers.surface.all.beta", "1 < beta < 2 (got 2.5)", Some("beta"));
}

#[test]
fn open_unit_exponents() {
    for v in ["0", "1", "1.5"] {
        refused(
            &format!("[controllers.ftsmc.z]\nrho_f = {v}\n"),
            "controllers.ftsmc.z.rho_f",
            "0.01 <= rho_f < 1",
            Some("rho_f"),
        );
        let body = format!("[controllers.abtsmc.phi]\ngamma_t = {v}\n");
        refused(&body, "controllers.abtsmc.phi.gamma_t", "0.01 <= gamma_t < 1", Some("gamma_t"));
    }
}

#[test]
fn barrier_dead_zone_stays_inside_half_the_barrier() {
    let body = "[controllers.barrier.theta]\nepsilon = 0.1\ndead_zone = 0.05\n";
    let e = refused(body, "controllers.barrier.theta.dead_zone", "dead_zone < epsilon/2", Some("dead_zone"));
    assert!(e.rule.contains("(epsilon = 0.1, got dead_zone = 0.05)"), "{e}");
    accepted("[controllers.barrier.theta]\nepsilon = 0.1\ndead_zone = 0.049\n");
    // A subnormal epsilon (ε/2 = 0) is refused at the key written, epsilon, not at the
    // dead_zone the file never set (issue 11).
    let e = refused(
        "[controllers.barrier.all]\nepsilon = 5e-324\n",
        "controllers.barrier.all.epsilon",
        "",
        Some("epsilon"),
    );
    assert!(e.rule.starts_with("must satisfy 1e-6 <= epsilon <= 1000 (got 5e-324)"), "{e}");
}

#[test]
fn attitude_limit_is_below_one_and_a_half_radians() {
    for v in ["0", "1.5", "-0.2"] {
        refused(
            &format!("[outer_loop]\nang_max_rad = {v}\n"),
            "outer_loop.ang_max_rad",
            "0.001 <= ang_max_rad < 1.5",
            Some("ang_max"),
        );
    }
}

#[test]
fn effectiveness_and_amplitude_lie_in_the_unit_interval() {
    for v in ["1.2", "-0.1"] {
        let body = format!("[[faults]]\nrotor = 1\nshape = \"step\"\neffectiveness = {v}\n");
        refused(&body, "faults[0].effectiveness", "0 <= effectiveness <= 1", Some("effectiveness"));
        let body = format!("[[faults]]\nrotor = 2\nshape = \"ramp\"\neffectiveness = {v}\nramp_s = 1\n");
        refused(&body, "faults[0].effectiveness", "0 <= effectiveness <= 1", Some("effectiveness"));
        for shape in ["sinusoid", "raised_cosine"] {
            let body = format!("[[faults]]\nrotor = 3\nshape = \"{shape}\"\namplitude = {v}\n");
            refused(&body, "faults[0].amplitude", "0 <= amplitude <= 1", Some("amplitude"));
        }
    }
    accepted(
        "[[faults]]\nrotor = 1\nshape = \"step\"\neffectiveness = 0\n[[faults]]\nrotor = 2\nshape = \"sinusoid\"\namplitude = 1\n",
    );
}

#[test]
fn fault_rates_and_ramp_times_are_positive() {
    for v in POSITIVE {
        let body = format!("[[faults]]\nrotor = 3\nshape = \"sinusoid\"\namplitude = 0.4\nomega_radps = {v}\n");
        refused(&body, "faults[0].omega_radps", "1e-6 <= omega_radps", Some("omega_radps"));
        let body = format!("[[faults]]\nrotor = 3\nshape = \"ramp\"\neffectiveness = 0.4\nramp_s = {v}\n");
        refused(&body, "faults[0].ramp_s", "1e-6 <= ramp_s", Some("ramp_s"));
    }
}

#[test]
fn rotor_is_an_actuator_number() {
    for v in ["0", "5", "-1", "300"] {
        let body = format!("[[faults]]\nrotor = {v}\nshape = \"step\"\neffectiveness = 0.5\n");
        refused(&body, "faults[0].rotor", "1..4", Some("rotor"));
    }
    refused(
        "[[faults]]\nshape = \"step\"\neffectiveness = 0.5\n",
        "faults[0].rotor",
        "needs `rotor`",
        Some("[[faults]]"),
    );
}

#[test]
fn fault_start_lies_in_the_run() {
    let fault = "[[faults]]\nrotor = 1\nshape = \"step\"\neffectiveness = 0.5\n";
    for v in ["60", "70"] {
        let body = format!("{fault}[[faults]]\nrotor = 2\nshape = \"step\"\neffectiveness = 0.5\nstart_s = {v}\n");
        refused(&body, "faults[1].start_s", "0 <= start_s < duration_s = 60", Some(&format!("start_s = {v}")));
    }
    let body = format!("{fault}[[faults]]\nrotor = 2\nshape = \"step\"\neffectiveness = 0.5\nstart_s = -1\n");
    refused(&body, "faults[1].start_s", "0 <= start_s <= 1e6", Some("start_s = -1"));
    // No start_s where its default (20 s) cannot be the start: the key is named as required,
    // not the default quoted as if the file had written it (issue 11), at the fault's table.
    let e = refused(&format!("duration_s = 10\n{fault}"), "faults[0].start_s", "is required here", Some("[[faults]]"));
    assert!(e.rule.contains("not before duration_s = 10") && !e.rule.contains("got 20"), "{e}");
    let e = refused(&format!("{fault}end_s = 5\n"), "faults[0].start_s", "is required here", Some("[[faults]]"));
    assert!(e.rule.contains("not before end_s = 5"), "{e}");
    assert_eq!(accepted(&format!("duration_s = 30\n{fault}")).faults[0].start_s, 20.0);
}

#[test]
fn fault_end_follows_its_start_within_the_run() {
    let fault = "[[faults]]\nrotor = 1\nshape = \"step\"\neffectiveness = 0.5\nstart_s = 20\n";
    for v in ["20", "10", "60.5"] {
        refused(
            &format!("{fault}end_s = {v}\n"),
            "faults[0].end_s",
            "start_s = 20 < end_s <= duration_s",
            Some("end_s"),
        );
    }
    let s = accepted(&format!("{fault}end_s = 60\n"));
    assert_eq!(s.faults[0].end_s, Some(60.0));
}

#[test]
fn shape_parameters_belong_to_their_shape_and_are_required() {
    let step = "[[faults]]\nrotor = 1\nshape = \"step\"\n";
    refused(
        &format!("{step}effectiveness = 0.5\namplitude = 0.4\n"),
        "faults[0].amplitude",
        "sinusoid, raised_cosine",
        Some("amplitude"),
    );
    refused(&format!("{step}effectiveness = 0.5\nramp_s = 2\n"), "faults[0].ramp_s", "only ramp", Some("ramp_s"));
    refused(step, "faults[0].effectiveness", "`step` needs `effectiveness`", Some("[[faults]]"));
    let ramp = "[[faults]]\nrotor = 1\nshape = \"ramp\"\neffectiveness = 0.5\n";
    refused(ramp, "faults[0].ramp_s", "needs `ramp_s`", Some("[[faults]]"));
    let sine = "[[faults]]\nrotor = 1\nshape = \"sinusoid\"\n";
    refused(sine, "faults[0].amplitude", "needs `amplitude`", Some("[[faults]]"));
    refused(
        &format!("{sine}amplitude = 0.4\neffectiveness = 1\n"),
        "faults[0].effectiveness",
        "step, ramp",
        Some("effectiveness"),
    );
    refused("[[faults]]\nrotor = 1\n", "faults[0].shape", "needs `shape`", Some("[[faults]]"));
}

#[test]
fn reference_keys_belong_to_their_kind_and_are_required() {
    let hover = "[reference]\nkind = \"hover\"\nposition_m = [0, 0, 1]\n";
    refused(&format!("{hover}radius_m = 2\n"), "reference.radius_m", "only circle, helix take it", Some("radius_m"));
    refused(
        "[reference]\nsmooth = true\nyaw_rad = 1\n",
        "reference.yaw_rad",
        "reference kind `table2`",
        Some("yaw_rad"),
    );
    refused("[reference]\nkind = \"hover\"\nsmooth = true\n", "reference.smooth", "only table2", Some("smooth"));
    refused("[reference]\nkind = \"hover\"\n", "reference.position_m", "needs `position_m`", Some("reference]"));
    let circle = "[reference]\nkind = \"circle\"\ncenter_m = [0, 0, 1]\nperiod_s = 5\n";
    refused(circle, "reference.radius_m", "`circle` needs `radius_m`", Some("reference]"));
    let eight = "[reference]\nkind = \"figure_eight\"\ncenter_m = [0, 0, 1]\nperiod_s = 5\nhalf_width_m = 1\n";
    refused(eight, "reference.half_height_m", "needs `half_height_m`", Some("reference]"));
    refused(
        "[reference]\nkind = \"step\"\nfrom_m = [0, 0, 1]\nto_m = [1, 0, 1]\n",
        "reference.at_s",
        "needs `at_s`",
        Some("reference]"),
    );
}

#[test]
fn path_extents_and_periods_are_positive() {
    for v in POSITIVE {
        let circle = format!("[reference]\nkind = \"circle\"\ncenter_m = [0, 0, 1]\nradius_m = {v}\nperiod_s = 5\n");
        refused(&circle, "reference.radius_m", "0.001 <= radius_m", Some("radius_m"));
        let helix = format!(
            "[reference]\nkind = \"helix\"\ncenter_m = [0, 0, 1]\nradius_m = 1\nperiod_s = {v}\nclimb_mps = 0.1\n"
        );
        refused(&helix, "reference.period_s", "0.1 <= period_s", Some("period_s"));
        for (w, h, key) in
            [(v.to_string(), "1".to_string(), "half_width_m"), ("1".to_string(), v.to_string(), "half_height_m")]
        {
            let eight = format!(
                "[reference]\nkind = \"figure_eight\"\ncenter_m = [0, 0, 1]\nperiod_s = 5\nhalf_width_m = {w}\nhalf_height_m = {h}\n"
            );
            refused(&eight, &format!("reference.{key}"), &format!("0.001 <= {key}"), Some(key));
        }
    }
}

#[test]
fn step_time_is_not_negative() {
    let body = "[reference]\nkind = \"step\"\nfrom_m = [0, 0, 1]\nto_m = [1, 0, 1]\nat_s = -2\n";
    refused(body, "reference.at_s", "0 <= at_s <= 1e6", Some("at_s"));
}

#[test]
fn waypoints_exist_start_at_or_after_zero_and_increase() {
    refused("[reference]\nkind = \"waypoints\"\n", "reference.points", "at least one waypoint", Some("reference]"));
    refused(
        "[reference]\nkind = \"waypoints\"\npoints = []\n",
        "reference.points",
        "at least one waypoint",
        Some("points ="),
    );
    let point = |t: &str| format!("[[reference.points]]\ntime_s = {t}\nposition_m = [0, 0, 1]\n");
    let kind = "[reference]\nkind = \"waypoints\"\n";
    refused(&format!("{kind}{}", point("-1")), "reference.points[0].time_s", "0 <= time_s", Some("time_s"));
    for t in ["5", "4"] {
        let third = format!("[[reference.points]]\ntime_s = {t}\nposition_m = [2, 0, 1]\n");
        let body = format!("{kind}{}{}{third}", point("0"), point("5"));
        let at = format!("time_s = {t}\nposition_m = [2");
        refused(&body, "reference.points[2].time_s", "greater than the previous waypoint's time_s = 5", Some(&at));
    }
    refused(
        &format!("{kind}[[reference.points]]\nposition_m = [0, 0, 1]\n"),
        "reference.points[0].time_s",
        "needs `time_s`",
        Some("[[reference.points]]"),
    );
    let s = accepted(&format!("{kind}{}{}", point("0"), point("5")));
    assert_eq!(s.reference, quadlab::sim::reference::Reference::Waypoints { points: s_points(&[0.0, 5.0]) });
}

fn s_points(times: &[f64]) -> Vec<quadlab::sim::reference::Waypoint> {
    times
        .iter()
        .map(|&time_s| quadlab::sim::reference::Waypoint { time_s, position_m: [0.0, 0.0, 1.0], yaw_rad: 0.0 })
        .collect()
}

#[test]
fn step_fits_the_run_and_the_step_count_is_bounded() {
    refused("duration_s = 0.01\nh_s = 0.02\n", "h_s", "must not exceed duration_s = 0.01", Some("h_s"));
    // h_s not written: the rule is reported at the file (line 1, column 1).
    refused("duration_s = 1e5\n", "h_s", "at most 100000000", Some("name"));
    refused("duration_s = 1e5\nh_s = 1e-4\n", "h_s", "at most 100000000", Some("h_s"));
    // T must be a whole number of steps: 0.1 s in steps of 0.03 s would end at 0.09 s.
    refused("duration_s = 0.1\nh_s = 0.03\n", "h_s", "whole steps", Some("h_s"));
    refused("duration_s = 60\nh_s = 1.0000008e-4\n", "h_s", "whole steps", Some("h_s"));
    assert_eq!(accepted("duration_s = 60\nh_s = 1e-4\n").steps(), 600_000);
    assert_eq!(accepted("duration_s = 0.3\nh_s = 0.1\n").steps(), 3);
    // Exactly MAX_STEPS is allowed (not run here).
    assert_eq!(accepted("duration_s = 1e4\nh_s = 1e-4\n").steps(), quadlab::sim::scenario::MAX_STEPS);
}

#[test]
fn the_number_of_faults_is_bounded() {
    let one = "[[faults]]\nrotor = 1\nstart_s = 1\nshape = \"step\"\neffectiveness = 0.9\n";
    let max = quadlab::sim::scenario::MAX_FAULTS;
    assert_eq!(accepted(&one.repeat(max)).faults.len(), max);
    refused(&one.repeat(max + 1), "faults", "at most 64 faults", Some("faults]]"));
}

#[test]
fn files_over_one_mebibyte_are_refused_before_parsing() {
    let body = "name = \"t\"\n";
    let at_limit = format!("{body}#{}\n", "x".repeat(MAX_FILE_BYTES - body.len() - 2));
    assert_eq!(at_limit.len(), MAX_FILE_BYTES);
    assert!(parse_scenario("big.toml", &at_limit).is_ok());
    let over = format!("{at_limit} ");
    let e = refused_file(&over, "", "1 MiB", None);
    assert_eq!(
        e.to_string(),
        format!("big.toml: the file is {} bytes; at most 1048576 (1 MiB) are accepted", MAX_FILE_BYTES + 1)
            .replace("big.toml", "t.toml")
    );
}

#[test]
fn errors_display_file_line_column_field_and_rule() {
    let e = refused("[controllers.surface.phi]\nbeta = 3\n", "controllers.surface.phi.beta", "", Some("beta"));
    assert_eq!(
        e.to_string(),
        "t.toml:3:1: field `controllers.surface.phi.beta`: must satisfy 1 < beta < 2 (got 3): spec [R-13]: β >= 2 \
         makes the equivalent control singular"
    );
}

#[test]
fn validate_checks_typed_scenarios_after_overrides() {
    let base = builtin_default().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(validate(&base), Ok(()));
    let mut s = base.clone();
    s.gains.surface.phi.beta = 3.0;
    let v = validate(&s).err().unwrap_or_else(|| panic!("beta = 3 accepted"));
    assert_eq!(
        (v.field.as_str(), v.rule.as_str()),
        (
            "controllers.surface.phi.beta",
            "must satisfy 1 < beta < 2 (got 3): spec [R-13]: β >= 2 makes the equivalent control singular"
        )
    );
    let mut s = base.clone();
    s.duration_s = 10.0;
    assert_eq!(validate(&s).map_err(|v| v.field), Err("faults[0].start_s".to_string()));
    let mut s = base.clone();
    s.faults[1].start_s = f64::NAN;
    assert_eq!(validate(&s).map_err(|v| v.field), Err("faults[1].start_s".to_string()));
    let mut s = base;
    s.omega_max_radps = Some(-1.0);
    assert_eq!(validate(&s).map_err(|v| v.field), Err("vehicle.omega_max_radps".to_string()));
}
