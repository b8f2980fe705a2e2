//! `quadlab reproduce` on a short horizon writes every table and figure (issue 6), and the
//! analysis it writes is computed from the runs, not typed in.

mod common;

#[cfg(feature = "gui")]
use common::frames::assert_not_blank;
#[cfg(feature = "gui")]
use quadlab::headless::png_file::read_png;
use quadlab::reproduce::analysis::paper_inconsistencies;
#[cfg(feature = "gui")]
use quadlab::reproduce::{DATA_DIR, ReproduceRequest, reproduce};

#[test]
fn the_paper_tables_break_the_iae_bound_where_spec_10_3_says() {
    // Spec §10.3 lists these seven triples; the code finds exactly them.
    let bad = paper_inconsistencies();
    assert_eq!(bad.len(), 7, "{bad:?}");
    for want in ["Table 3 ftsmc x", "Table 3 ftsmc y", "Table 3 abftsmc z", "Table 3 abftsmc ψ", "Table 4 ftsmc x"] {
        assert!(bad.iter().any(|b| b.starts_with(want)), "{want} missing from {bad:?}");
    }
}

#[test]
#[cfg(feature = "gui")] // the figures
fn reproduce_on_a_short_horizon_writes_every_table_and_figure() {
    if std::env::var("QUADLAB_SKIP_GPU_TESTS").as_deref() == Ok("1") {
        return;
    }
    let out = std::env::temp_dir().join(format!("quadlab-reproduce-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let req = ReproduceRequest { out_dir: out.clone(), duration_s: Some(3.0), figure_size: (600, 400) };
    let summary = reproduce(&req, &std::sync::atomic::AtomicBool::new(false)).unwrap();
    assert_eq!(summary.runs, 28, "2 scenarios × 2 profiles × 7 controllers (the six and stsmc)");
    let data = out.join(DATA_DIR);
    for profile in ["physical", "paper-literal"] {
        for n in 2..=7 {
            let img = read_png(&data.join(format!("fig{n}-{profile}.png"))).unwrap();
            assert_eq!((img.width, img.height), (600, 400));
            assert_not_blank(&img);
        }
    }
    let csv = std::fs::read_to_string(data.join("indices.csv")).unwrap();
    // A header and 24 runs × 2 windows × 3 indices × 6 outputs (stsmc is not in the paper's tables).
    assert_eq!(csv.lines().count(), 1 + 24 * 2 * 18);
    assert!(
        csv.lines().any(|l| l.starts_with("1,physical,abftsmc,,IAE,whole,x,") && l.ends_with(",11.27")),
        "paper's number beside ours"
    );
    assert!(csv.lines().any(|l| l.starts_with("1,physical,abftsmc,,IAE,post_fault,x,") && l.ends_with(',')));
    // The scenarios flown are written with the report, and each reads back.
    for p in ["physical", "paper-literal"] {
        let f = data.join(format!("scenarios/paper-scenario-2-{p}.toml"));
        quadlab::files::load_scenario(&f).unwrap_or_else(|e| panic!("{e}"));
    }
    let chat = std::fs::read_to_string(data.join("chattering.csv")).unwrap();
    assert_eq!(chat.lines().count(), 1 + 28 * 4);
    let doc = std::fs::read_to_string(out.join("REPRODUCTION.md")).unwrap();
    for want in [
        "## The claims, checked",
        "## Does the paper's claim hold?",
        "**Verdict.**",
        "ISE, ours (paper's Table 3)",
        "IAE, ours (paper's Table 4)",
        "reproduction/fig7-paper-literal.png",
        "T = 3 s (a short horizon",
        "sign, tanh and super-twisting",
        "n/a (uncontrolled)",
        "|δ| ≥ ε",
        "reproduction/scenarios/",
    ] {
        assert!(doc.contains(want), "{want} not in REPRODUCTION.md");
    }
    // Breaches are violations of the barrier's promise: said after what does not reproduce,
    // never among what does.
    let at = |s: &str| doc.find(s).unwrap_or_else(|| panic!("{s} not in REPRODUCTION.md"));
    let (yes, no, barrier) =
        (at("**What reproduces.**"), at("**What does not reproduce.**"), at("**What the barrier does not keep.**"));
    assert!(yes < no && no < barrier && barrier < at("**Verdict.**"));
    assert!(!doc[yes..no].contains("breach"), "breaches among what reproduces");
    // The lowest of a column is in bold; the paper's numbers are verbatim (Table 3's ASMC ISE of y).
    assert!(doc.contains("| **"), "no bold cell");
    assert!(doc.contains("(915)"), "the paper's 915.0 not verbatim");
    let tables = std::fs::read_to_string(data.join("tables.md")).unwrap();
    assert_eq!(
        tables.matches("| abftsmc (proposed)").count(),
        4 * 4,
        "three index tables and one chattering table per run group"
    );
    assert_eq!(tables.matches("| stsmc (not in the paper)").count(), 4, "one extra chattering row per run group");
    std::fs::remove_dir_all(&out).ok();
}
