//! A small finished sweep for the robustness view's tests (issue 14, item 5), flown through the
//! library: 2 × 2 cells of 21 s runs of paper scenario 1 (the fault at 20 s) and two
//! controllers; asmc loses control under the 0.95 loss, a mass scale of 500 breaks its rule
//! (those cells are invalid).

use quadlab::sweep::resolved::Shard;
use quadlab::sweep::run::{Options, run};
use quadlab::sweep::{SweepSpec, parse_spec};
use std::path::Path;
use std::sync::atomic::AtomicBool;

/// The spec.
pub const SPEC: &str = r#"
base = "builtin:paper-scenario-1"
controllers = ["abftsmc", "asmc"]
duration_s = 21.0
[[axis]]
key = "faults[0].amplitude"
values = [0.6, 0.95]
[[axis]]
key = "uncertainty.mass_scale"
values = [1.0, 500.0]
"#;

/// [`SPEC`] checked.
pub fn spec() -> SweepSpec {
    parse_spec("grid.toml", SPEC, Path::new(".")).unwrap()
}

/// [`SPEC`] flown into `dir`.
pub fn finished_sweep(dir: &Path) {
    let opts = Options { out: dir.to_path_buf(), shard: Shard::WHOLE, jobs: 2, resume: false };
    run(&spec(), &opts, &AtomicBool::new(false), &|_, _| {}).unwrap();
}
