//! Helpers of the output, full-disk and signal tests: a scratch folder, copies of device nodes
//! (never the real `/dev/null` or `/dev/full`), a FIFO, a small tmpfs that is always unmounted,
//! the folder's listing, the real binary, and the processes a child started.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// A fresh scratch folder, removed when dropped.
pub fn scratch() -> tempfile::TempDir {
    tempfile::Builder::new().prefix("quadlab-out-").tempdir().unwrap()
}

/// `mknod DIR/NAME c 1 MINOR`: a copy of `/dev/null` (3) or `/dev/full` (7). `None` (and a note)
/// when this user may not make device nodes (the tests run as root in CI).
pub fn char_device(dir: &Path, name: &str, minor: u32) -> Option<PathBuf> {
    let p = dir.join(name);
    let ok = Command::new("mknod").arg(&p).args(["c", "1", &minor.to_string()]).status().unwrap().success();
    if !ok {
        eprintln!("skipped: cannot mknod (not root)");
        return None;
    }
    Some(p)
}

/// True when `p` is still the character device `1, minor`.
pub fn is_char_device(p: &Path, minor: u64) -> bool {
    use std::os::unix::fs::{FileTypeExt, MetadataExt};
    std::fs::symlink_metadata(p).is_ok_and(|m| m.file_type().is_char_device() && m.rdev() == (1 << 8) | minor)
}

/// `mkfifo DIR/NAME`.
pub fn fifo(dir: &Path, name: &str) -> PathBuf {
    let p = dir.join(name);
    assert!(Command::new("mkfifo").arg(&p).status().unwrap().success());
    p
}

/// Read the FIFO `p` to its end on a thread of its own: what it got, within `secs`. A writer that
/// replaced the FIFO instead of writing it leaves the reader waiting: that is a failure, not a
/// test that never ends.
pub fn read_fifo(p: &Path) -> impl FnOnce(u64) -> Vec<u8> + use<> {
    let (tx, rx) = std::sync::mpsc::channel();
    let path = p.to_path_buf();
    std::thread::Builder::new()
        .name("fifo-reader".into())
        .spawn(move || {
            let _ = tx.send(std::fs::read(&path).unwrap());
        })
        .expect("a thread for the FIFO's reader");
    move |secs| rx.recv_timeout(Duration::from_secs(secs)).expect("the FIFO's reader got nothing")
}

/// A tmpfs of `size` (e.g. `64k`) mounted on a scratch folder, unmounted when dropped.
pub struct Tmpfs {
    dir: tempfile::TempDir,
}

impl Tmpfs {
    /// Mount one; `None` (and a note) when this user may not mount.
    pub fn mount(size: &str) -> Option<Tmpfs> {
        let dir = scratch();
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(dir.path())
            .status()
            .unwrap()
            .success();
        if !ok {
            eprintln!("skipped: cannot mount a tmpfs (not root)");
            return None;
        }
        Some(Tmpfs { dir })
    }

    /// The mount point.
    pub fn path(&self) -> &Path {
        self.dir.path()
    }

    /// Fill it up to `free` bytes left with a file `filler`.
    pub fn leave_free(&self, free: u64) {
        let out = Command::new("df").args(["--output=avail", "-B1"]).arg(self.path()).output().unwrap();
        let avail: u64 = String::from_utf8_lossy(&out.stdout).lines().nth(1).unwrap().trim().parse().unwrap();
        std::fs::write(self.path().join("filler"), vec![0u8; (avail - free) as usize]).unwrap();
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(self.dir.path()).status();
    }
}

/// Every entry of `d` with its bytes (folders as `NAME/`, recursively), sorted: what a test
/// compares before and after.
pub fn snapshot(d: &Path) -> Vec<(String, Vec<u8>)> {
    fn walk(root: &Path, rel: &str, out: &mut Vec<(String, Vec<u8>)>) {
        for e in std::fs::read_dir(root.join(rel)).unwrap() {
            let e = e.unwrap();
            let name = format!("{rel}{}", e.file_name().to_string_lossy());
            if e.file_type().unwrap().is_dir() {
                out.push((format!("{name}/"), Vec::new()));
                walk(root, &format!("{name}/"), out);
            } else if e.file_type().unwrap().is_file() {
                out.push((name, std::fs::read(e.path()).unwrap()));
            } else {
                out.push((name, Vec::new()));
            }
        }
    }
    let mut v = Vec::new();
    walk(d, "", &mut v);
    v.sort();
    v
}

/// The names in `d`, sorted.
pub fn names(d: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(d).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

/// Run the real binary to its end.
pub fn quadlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_quadlab")).args(args).output().expect("runs")
}

/// Start the real binary, its stdout and stderr piped.
pub fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts")
}

/// Wait (at most `secs`) until `done`.
#[track_caller]
pub fn wait_for(secs: u64, what: &str, done: impl Fn() -> bool) {
    let start = Instant::now();
    while !done() {
        assert!(start.elapsed() < Duration::from_secs(secs), "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// `kill -SIG PID`.
pub fn kill(sig: &str, pid: u32) {
    assert!(Command::new("kill").arg(format!("-{sig}")).arg(pid.to_string()).status().unwrap().success());
}

/// The processes whose parent is `pid`, with their names (from `/proc/*/stat`).
pub fn children_of(pid: u32) -> Vec<(u32, String)> {
    let mut out = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(stat) = std::fs::read_to_string(e.path().join("stat")) else { continue };
        // pid (comm) state ppid ...: comm may hold spaces, so split after its last ')'.
        let (Some(open), Some(close)) = (stat.find('('), stat.rfind(')')) else { continue };
        let mut rest = stat[close + 1..].split_whitespace();
        let ppid = rest.nth(1).and_then(|p| p.parse::<u32>().ok());
        if ppid == Some(pid)
            && let Ok(child) = stat[..open].trim().parse::<u32>()
        {
            out.push((child, stat[open + 1..close].to_string()));
        }
    }
    out
}

/// True while process `pid` exists and has not exited (a zombie counts as gone).
pub fn alive(pid: u32) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat")).is_ok_and(|s| {
        s.rfind(')').and_then(|c| s[c + 1..].split_whitespace().next()).is_some_and(|state| state != "Z")
    })
}
