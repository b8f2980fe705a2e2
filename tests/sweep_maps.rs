//! The maps of a sweep (issue 14, item 2): every expected file of a two-axis grid, a one-axis
//! grid, a grid of three axes and a Monte-Carlo campaign exists, the SVGs carry the axis titles
//! with their units, the PNGs decode to a picture (not one colour), and a sharded + merged sweep
//! draws the unsharded maps byte for byte (item 3).

use quadlab::sweep::merge::merge;
use quadlab::sweep::resolved::Shard;
use quadlab::sweep::run::{Options, run};
use quadlab::sweep::{SweepSpec, parse_spec};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

/// Paper scenario 1 (its sinusoidal fault at 20 s) for 25 s: at amplitude 1.0 FTSMC loses
/// control, at 0.2 it keeps it; a mass 500 times the model's breaks a rule (invalid cells).
const GRID: &str = r#"
base = "builtin:paper-scenario-1"
controllers = ["ftsmc", "abftsmc@soft"]
duration_s = 25.0
[gains.soft.barrier.all]
epsilon = 0.4
[[axis]]
key = "faults[0].amplitude"
values = [0.2, 0.6, 1.0]
[[axis]]
key = "uncertainty.mass_scale"
values = [1.0, 500.0]
"#;

/// Six Monte-Carlo samples of the fault's amplitude and the mass.
const MONTE_CARLO: &str = r#"
base = "builtin:paper-scenario-1"
controllers = ["ftsmc", "abftsmc"]
duration_s = 25.0
[monte_carlo]
samples = 6
seed = 7
[[random]]
key = "faults[0].amplitude"
uniform = [0.2, 1.0]
[[random]]
key = "uncertainty.mass_scale"
uniform = [0.8, 1.2]
"#;

fn spec(text: &str) -> SweepSpec {
    parse_spec("maps.toml", text, Path::new(".")).unwrap_or_else(|e| panic!("{e}"))
}

fn fly(spec: &SweepSpec, out: &Path, shard: Shard) {
    let o = Options { out: out.to_path_buf(), shard, jobs: 2, resume: false };
    run(spec, &o, &AtomicBool::new(false), &|_, _| {}).unwrap_or_else(|e| panic!("{e:?}"));
}

/// The files of `dir/maps` by name, with their bytes.
fn maps(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let read = std::fs::read_dir(dir.join("maps")).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    read.map(|e| {
        let p = e.unwrap_or_else(|e| panic!("{e}")).path();
        let name = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        (name, std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())))
    })
    .collect()
}

/// Every `name.svg` and `name.png` of `expected` is there; each SVG holds `<svg` and every
/// text of `titles`; each PNG decodes to a picture of more than two colours.
fn check(found: &BTreeMap<String, Vec<u8>>, expected: &[&str], titles: &[&str]) {
    let mut names: Vec<String> = expected.iter().flat_map(|n| [format!("{n}.png"), format!("{n}.svg")]).collect();
    names.sort();
    assert_eq!(found.keys().cloned().collect::<Vec<_>>(), names);
    for (name, bytes) in found {
        if name.ends_with(".svg") {
            let svg = String::from_utf8_lossy(bytes);
            assert!(svg.starts_with("<svg"), "{name}");
            for t in titles {
                assert!(svg.contains(t), "{name} lacks `{t}`");
            }
        } else {
            assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n") && bytes.len() > 10_000, "{name}: {} bytes", bytes.len());
            let img = image::load_from_memory(bytes).unwrap_or_else(|e| panic!("{name}: {e}")).to_rgb8();
            assert_eq!(img.dimensions(), (960, 640), "{name}");
            let colours: std::collections::BTreeSet<[u8; 3]> = img.pixels().map(|p| p.0).collect();
            assert!(colours.len() > 16, "{name}: {} colours", colours.len());
        }
    }
}

/// Flies `spec` whole and in `n` shards, merges the shards, and returns the whole run's maps
/// after checking the merged ones are the same bytes.
fn whole_and_merged(spec: &SweepSpec, tmp: &Path, n: u64) -> (PathBuf, BTreeMap<String, Vec<u8>>) {
    let whole = tmp.join("whole");
    fly(spec, &whole, Shard::WHOLE);
    let parts: Vec<PathBuf> = (0..n).map(|k| tmp.join(format!("part{k}"))).collect();
    for (k, p) in parts.iter().enumerate() {
        fly(spec, p, Shard { k: k as u64, n });
        assert!(!p.join("maps").exists(), "a shard draws no maps: its results are a part");
    }
    let merged = tmp.join("merged");
    merge(&parts, &merged).unwrap_or_else(|e| panic!("{e}"));
    let found = maps(&whole);
    assert_eq!(maps(&merged), found, "the merged maps differ from the unsharded ones");
    // Drawn again from the same results: the same bytes (nothing of the clock in them).
    quadlab::sweep::report::write_reports(&whole).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(maps(&whole), found);
    (whole, found)
}

#[test]
fn a_two_axis_grid_maps_survival_and_the_index_per_controller() {
    let tmp = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let (whole, found) = whole_and_merged(&spec(GRID), tmp.path(), 2);
    let results = std::fs::read_to_string(whole.join("results.csv")).unwrap_or_else(|e| panic!("{e}"));
    assert!(results.lines().any(|l| l.starts_with("4,ftsmc,1.0,1.0,lost,")), "a lost region to map: {results}");
    assert!(results.lines().any(|l| l.starts_with("0,ftsmc,0.2,1.0,ok,")), "{results}");
    let expected = ["post_itae_z-abftsmc_soft", "post_itae_z-ftsmc", "survival-abftsmc_soft", "survival-ftsmc"];
    check(&found, &expected, &["faults[0].amplitude (-)", "uncertainty.mass_scale (-)", "survival boundary"]);
    let svg = |n: &str| String::from_utf8_lossy(&found[n]).into_owned();
    assert!(svg("survival-ftsmc.svg").contains("t_fail (s)"));
    assert!(svg("post_itae_z-ftsmc.svg").contains("post_itae_z (log scale)"));
    assert!(svg("survival-abftsmc_soft.svg").contains("abftsmc@soft: survival"));
}

#[test]
fn one_axis_and_three_axes_are_mapped_and_say_which_values_are_fixed() {
    let one = GRID
        .replace("values = [1.0, 500.0]", "values = [1.0]")
        .replace("[[axis]]\nkey = \"uncertainty.mass_scale\"\nvalues = [1.0]\n", "");
    let tmp = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let dir = tmp.path().join("one");
    fly(&spec(&one), &dir, Shard::WHOLE);
    check(&maps(&dir), &["post_itae_z", "survival"], &["faults[0].amplitude (-)", "ftsmc", "abftsmc@soft"]);
    let three = format!(
        "{}[[axis]]\nkey = \"faults[0].start_s\"\nvalues = [20.0, 22.0]\n",
        GRID.replace("values = [0.2, 0.6, 1.0]", "values = [0.2, 1.0]").replace("[1.0, 500.0]", "[1.0]")
    );
    let dir = tmp.path().join("three");
    fly(&spec(&three), &dir, Shard::WHOLE);
    let expected = ["post_itae_z-abftsmc_soft", "post_itae_z-ftsmc", "survival-abftsmc_soft", "survival-ftsmc"];
    check(&maps(&dir), &expected, &["other axes at their first value: faults[0].start_s = 20"]);
}

#[test]
fn a_monte_carlo_campaign_is_scattered_per_drawn_key_with_the_cdf() {
    let tmp = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let (_, found) = whole_and_merged(&spec(MONTE_CARLO), tmp.path(), 3);
    let expected = ["cdf-post_itae_z", "scatter-faults_0__amplitude", "scatter-uncertainty_mass_scale"];
    check(&found, &expected, &["post_itae_z", "ftsmc", "abftsmc"]);
    let svg = |n: &str| String::from_utf8_lossy(&found[n]).into_owned();
    assert!(svg("scatter-faults_0__amplitude.svg").contains("faults[0].amplitude (-)"));
    assert!(svg("scatter-uncertainty_mass_scale.svg").contains("uncertainty.mass_scale (-)"));
    assert!(svg("cdf-post_itae_z.svg").contains("empirical CDF"));
}

#[test]
fn the_maps_font_ships_with_its_licence() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let read = |p: &str| std::fs::read_to_string(root.join(p)).unwrap_or_else(|e| panic!("{p}: {e}"));
    assert!(root.join("assets/fonts/DejaVuSans.ttf").is_file());
    let licence = read("LICENSES/DejaVu.txt");
    assert!(licence.contains("Bitstream Vera") && licence.contains("DejaVu changes are in public domain"));
    let note = read("LICENSES/README.md");
    assert!(note.contains("assets/fonts/DejaVuSans.ttf") && note.contains("DejaVu.txt"));
}
