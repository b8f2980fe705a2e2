use super::*;

const HEAD: &str = "title = \"t\"\nscenario = \"hover\"\n";

/// The refusal of `text` (after [`HEAD`] where `head`): its key and line, and that the rule
/// holds `rule`.
#[track_caller]
fn refused(text: &str, key: &str, rule: &str, line: usize) {
    let e = parse("l.toml", text, None).err().unwrap_or_else(|| panic!("accepted:\n{text}"));
    assert_eq!(e.field, key, "{e}");
    assert!(e.rule.contains(rule), "`{rule}` not in: {e}");
    assert_eq!(e.line, Some(line), "{e}");
    assert!(e.to_string().starts_with(&format!("l.toml:{line}:")), "{e}");
}

fn step(body: &str) -> String {
    format!("{HEAD}[[step]]\ncaption = \"c\"\nseconds = 1\n{body}")
}

#[test]
fn every_built_in_lesson_reads_with_its_steps_set_up() {
    for name in builtin::NAMES {
        let l = crate::lesson::load(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(l.name, name);
        assert!(l.steps.len() >= 5, "{name}: {} steps", l.steps.len());
        for (k, s) in l.steps.iter().enumerate() {
            let sentences = s.caption.matches(". ").count() + 1;
            assert!(sentences <= 2, "{name} step {}: one or two sentences: {}", k + 1, s.caption);
        }
        // The first step sets the tab.
        assert!(l.steps[0].tab().is_some(), "{name}");
    }
    let ch = crate::lesson::load("chattering").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(ch.steps[1].ghosts, Some(vec![ControllerKind::AbftsmcSign]));
    assert!(ch.steps[2].load.is_some() && ch.steps[2].setup.seek_s == Some(18.0));
    let ft = crate::lesson::load("fault-tolerance").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(ft.steps[2].fault_now.map(|(r, l)| (r.number(), l)), Some((1, 0.5)));
}

#[test]
fn the_shipped_lesson_files_are_the_built_in_ones() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/lessons");
    for name in builtin::NAMES {
        let file = std::fs::read_to_string(dir.join(format!("{name}.toml"))).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(Some(file.as_str()), builtin::text(name), "{name}");
    }
}

#[test]
fn every_bad_lesson_is_refused_naming_the_key_and_the_rule() {
    refused(
        "title = \"t\"\nscenario = \"nowhere\"\n[[step]]\ncaption = \"c\"\nseconds = 1\n",
        "scenario",
        "neither a built-in",
        2,
    );
    refused(HEAD, "step", "1 to 64 steps (got 0)", 1);
    refused(&step("tab = \"plots\"\n"), "step[0].tab", "one of surfaces, gains", 6);
    refused(&step("controller = \"lqr\"\n"), "step[0].controller", "`lqr` is not a controller", 6);
    refused(
        &step("ghosts = [\"pid\", \"pid\", \"pid\", \"pid\", \"pid\", \"pid\"]\n"),
        "step[0].ghosts",
        "at most 5",
        6,
    );
    refused(&step("camera = \"drone\"\n"), "step[0].camera", "chase, top, side or free", 6);
    refused(&step("speed = 1000\n"), "step[0].speed", "0.01 <= speed <= 100", 6);
    refused(&step("speed = \"fast\"\n"), "step[0].speed", "or \"max\"", 6);
    refused(&step("seek = -1.0\n"), "step[0].seek", "0 <= seek", 6);
    refused(&step("epsilon = 0.0\n"), "step[0].epsilon", "epsilon on every channel", 6);
    refused(&step("fault = { rotor = 5, effectiveness = 0.5 }\n"), "step[0].fault.rotor", "1..4 (got 5)", 6);
    refused(&step("fault = { rotor = 1, effectiveness = 1.5 }\n"), "step[0].fault.effectiveness", "<= 1", 6);
    refused(&step("sceanrio = \"hover\"\n"), "step[0].sceanrio", "unknown field", 6);
    refused(&format!("{HEAD}[[step]]\ncaption = \"  \"\nseconds = 1\n"), "step[0].caption", "1 to 400 characters", 4);
    refused(&format!("{HEAD}[[step]]\ncaption = \"c\"\nseconds = 0\n"), "step[0].seconds", "0 < seconds", 5);
}

#[test]
fn a_lesson_file_names_scenarios_next_to_it() {
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    std::fs::write(dir.path().join("mine.toml"), "name = \"mine\"\nduration_s = 5.0\n")
        .unwrap_or_else(|e| panic!("{e}"));
    let text = "title = \"t\"\nscenario = \"mine.toml\"\n[[step]]\ncaption = \"c\"\nseconds = 1\nscenario = \"paper-scenario-2\"\n";
    let l = parse("l.toml", text, Some(dir.path())).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((l.name.as_str(), l.scenario.name.as_str()), ("l", "mine"));
    assert_eq!(l.steps[0].load.as_ref().map(|s| s.name.clone()).as_deref(), Some("paper-scenario-2"));
}
