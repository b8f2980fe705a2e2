//! Sharded sweeps on existing distributed engines, for real (issue 14, item 4): GNU parallel
//! on this machine (`scripts/parallel/sweep.sh`), and a one-machine Slurm cluster started by
//! `scripts/slurm/test-cluster.sh` running `scripts/slurm/submit.sh`'s 4-task job array and its
//! merge job. Each merged `results.csv` must equal an unsharded `quadlab sweep` of the same spec
//! byte for byte (issue 14, item 3).
//!
//! Needs GNU parallel, Slurm and MUNGE (Debian packages `parallel`, `slurmctld`, `slurmd`,
//! `slurm-client`, `munge`; `.ci/run` installs them) and, for Slurm, root: without them the
//! tests fail and name what is missing, they never skip.
// The helpers outside the #[test] functions unwrap too: a panic there is the failure report.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::ffi::OsStr;
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// How long the Slurm jobs (4 shards of 4 two-second cells, then the merge) may take.
const JOBS_TIMEOUT: Duration = Duration::from_secs(180);

/// A small sweep: 4 cells x 2 controllers of 2 s flights. Paper scenario 1's faults are
/// sinusoidal losses from 20 s: the axes move both onsets to 1 s so that every cell flies a
/// fault within the 2 s, and vary the first one's depth (`amplitude`, the sinusoid's key;
/// `effectiveness` belongs to the step and ramp shapes).
const SPEC: &str = r#"base = "builtin:paper-scenario-1"
controllers = ["abftsmc", "pid"]
duration_s = 2.0

[[axis]]
key = "faults[0].amplitude"
values = [0.2, 0.4, 0.6, 0.8]

[[axis]]
key = "faults[0].start_s"
values = [1.0]

[[axis]]
key = "faults[1].start_s"
values = [1.0]
"#;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Fails, naming the Debian package, unless `program` is on the PATH.
fn require(program: &str, package: &str) {
    let path = std::env::var_os("PATH").unwrap_or_default();
    let found = std::env::split_paths(&path).any(|dir| dir.join(program).is_file());
    assert!(
        found,
        "`{program}` is not on the PATH ({}): install the Debian package `{package}` \
         (apt-get install -y {package}; .ci/run installs it). This test never skips.",
        path.to_string_lossy()
    );
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Runs `cmd`, failing with its output unless it succeeds.
#[track_caller]
fn run(cmd: &mut Command) -> Output {
    let o = cmd.output().unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    assert!(o.status.success(), "{cmd:?}: {}\nstdout:\n{}\nstderr:\n{}", o.status, text(&o.stdout), text(&o.stderr));
    o
}

#[track_caller]
fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The spec, written into `dir`, and the `results.csv` of its unsharded sweep.
fn spec_and_unsharded(dir: &Path) -> (PathBuf, Vec<u8>) {
    let spec = dir.join("spec.toml");
    std::fs::write(&spec, SPEC).unwrap();
    let out = dir.join("unsharded");
    run(Command::new(env!("CARGO_BIN_EXE_quadlab")).arg("sweep").arg(&spec).arg("--out").arg(&out));
    let rows = read(&out.join("results.csv"));
    // 4 cells x 2 controllers and a header: a comparison of two empty files proves nothing.
    assert_eq!(text(&rows).lines().count(), 1 + 4 * 2, "unsharded results.csv:\n{}", text(&rows));
    (spec, rows)
}

/// The sorted names in `dir`.
fn names(dir: &Path) -> Vec<String> {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut names: Vec<String> = entries.map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    names
}

#[track_caller]
fn assert_same_bytes(merged: &Path, unsharded: &[u8], context: &dyn Fn() -> String) {
    assert!(merged.is_file(), "no merged {}\n{}", merged.display(), context());
    let merged_rows = read(merged);
    assert!(
        merged_rows == unsharded,
        "the merged {} differs from the unsharded results.csv\nmerged:\n{}\nunsharded:\n{}",
        merged.display(),
        text(&merged_rows),
        text(unsharded)
    );
}

#[test]
fn gnu_parallel_shards_merge_into_the_unsharded_results() {
    require("parallel", "parallel");
    let tmp = tempfile::tempdir().unwrap();
    let (spec, unsharded) = spec_and_unsharded(tmp.path());
    let out = tmp.path().join("parallel");
    run(Command::new(repo("scripts/parallel/sweep.sh"))
        .arg(&spec)
        .arg("3")
        .arg(&out)
        .env("QUADLAB", env!("CARGO_BIN_EXE_quadlab")));
    assert_eq!(names(&tmp.path().join("parallel.parts")), ["0", "1", "2"]);
    assert_same_bytes(&out.join("results.csv"), &unsharded, &String::new);
}

/// A one-machine Slurm cluster under `dir`, stopped when dropped (also when a test panics).
struct Cluster {
    dir: PathBuf,
}

impl Cluster {
    fn script(action: &str, dir: &Path) -> Command {
        let mut cmd = Command::new(repo("scripts/slurm/test-cluster.sh"));
        cmd.arg(action).arg(dir);
        cmd
    }

    /// Starts it (the script waits for the node to be idle) on two free ports, so a cluster
    /// of the machine's own on Slurm's default ports is left alone.
    fn start(dir: &Path) -> Cluster {
        let cluster = Cluster { dir: dir.to_path_buf() };
        let [ctld, slurmd] = free_ports();
        run(Cluster::script("start", dir).env("SLURMCTLD_PORT", ctld).env("SLURMD_PORT", slurmd));
        cluster
    }

    /// A client command (sbatch, squeue, submit.sh) that talks to this cluster, without the
    /// caller's SLURM_* and SBATCH_* variables (a test run inside a real cluster's job, or with
    /// SBATCH_PARTITION set, would otherwise ask this one for what it does not have).
    fn client(&self, program: impl AsRef<OsStr>) -> Command {
        let mut cmd = Command::new(program);
        for (name, _) in std::env::vars_os() {
            if name.to_str().is_some_and(|n| n.starts_with("SLURM_") || n.starts_with("SBATCH_")) {
                cmd.env_remove(name);
            }
        }
        cmd.env("SLURM_CONF", self.dir.join("slurm.conf"));
        cmd
    }

    /// Waits until none of `jobs` is pending or running (an id Slurm has forgotten is gone).
    fn wait_gone(&self, jobs: &str, logs: &dyn Fn() -> String) {
        let start = Instant::now();
        loop {
            let o = self.client("squeue").args(["-h", "-j", jobs]).output().expect("squeue runs");
            let (queued, err) = (text(&o.stdout), text(&o.stderr));
            if !o.status.success() && !err.contains("Invalid job id") {
                panic!("squeue -j {jobs}: {err}\n{}", logs());
            }
            if queued.trim().is_empty() {
                return;
            }
            assert!(
                start.elapsed() < JOBS_TIMEOUT,
                "jobs {jobs} still queued after {JOBS_TIMEOUT:?}:\n{queued}\n{}",
                logs()
            );
            std::thread::sleep(Duration::from_millis(250));
        }
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        match Cluster::script("stop", &self.dir).output() {
            Ok(o) if o.status.success() => {}
            Ok(o) => eprintln!("test-cluster.sh stop {}: {}: {}", self.dir.display(), o.status, text(&o.stderr)),
            Err(e) => eprintln!("test-cluster.sh stop {}: {e}", self.dir.display()),
        }
    }
}

/// Two distinct TCP ports nobody listens on now (the kernel's picks for port 0).
fn free_ports() -> [String; 2] {
    let listeners = [(); 2].map(|()| TcpListener::bind("0.0.0.0:0").unwrap());
    listeners.map(|l| l.local_addr().unwrap().port().to_string())
}

/// The contents of every file in `dir` (the jobs' logs), for a failure's message.
fn dump(dir: &Path) -> String {
    let Ok(entries) = std::fs::read_dir(dir) else { return format!("({} does not exist)", dir.display()) };
    let mut paths: Vec<PathBuf> = entries.map(|e| e.unwrap().path()).collect();
    paths.sort();
    paths.iter().map(|p| format!("== {}\n{}", p.display(), text(&std::fs::read(p).unwrap_or_default()))).collect()
}

#[test]
fn a_slurm_job_array_and_its_merge_job_equal_the_unsharded_results() {
    for (program, package) in
        [("slurmctld", "slurmctld"), ("slurmd", "slurmd"), ("sbatch", "slurm-client"), ("munged", "munge")]
    {
        require(program, package);
    }
    let uid = run(Command::new("id").arg("-u"));
    assert_eq!(text(&uid.stdout).trim(), "0", "the test cluster's daemons run as root: run this test as root");
    let tmp = tempfile::tempdir().unwrap();
    let (spec, unsharded) = spec_and_unsharded(tmp.path());

    let cluster = Cluster::start(&tmp.path().join("cluster"));
    let out = tmp.path().join("slurm");
    let logs_dir = tmp.path().join("slurm.logs");
    let logs = || format!("{}\n{}", dump(&logs_dir), dump(&cluster.dir.join("log")));
    let submitted = run(cluster
        .client(repo("scripts/slurm/submit.sh"))
        .arg(&spec)
        .arg("4")
        .arg(&out)
        .env("QUADLAB", env!("CARGO_BIN_EXE_quadlab"))
        .current_dir(tmp.path()));
    let ids: Vec<String> = text(&submitted.stdout).split_whitespace().map(str::to_owned).collect();
    assert_eq!(ids.len(), 2, "submit.sh prints the array's and the merge's job ids: {ids:?}");
    cluster.wait_gone(&ids.join(","), &logs);

    // Evidence without sacct: the merge wrote the result, four tasks each their part and log.
    assert_same_bytes(&out.join("results.csv"), &unsharded, &logs);
    assert_eq!(names(&tmp.path().join("slurm.parts")), ["0", "1", "2", "3"], "{}", logs());
    let (array, merge) = (&ids[0], &ids[1]);
    let mut expected_logs: Vec<String> =
        (0..4).map(|k| format!("sweep-{array}_{k}.out")).chain([format!("merge-{merge}.out")]).collect();
    expected_logs.sort();
    assert_eq!(names(&logs_dir), expected_logs);
    drop(cluster);
    let left = Command::new("pgrep").args(["-f", &tmp.path().join("cluster").display().to_string()]).output().unwrap();
    assert!(left.stdout.is_empty(), "daemons of the test cluster survived its stop:\n{}", text(&left.stdout));
}
