//! The real binary in a real window (under Xvfb in CI): it opens on paper scenario 1, flies, and
//! its screenshot shows the panels and the vehicle (issue 4, item 7).
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;

use common::frames::assert_not_blank;
use quadlab::headless::png_file::read_png;
use std::process::Command;

fn have_display() -> bool {
    if std::env::var_os("DISPLAY").is_some() || std::env::var_os("WAYLAND_DISPLAY").is_some() {
        return true;
    }
    if std::env::var("QUADLAB_SKIP_WINDOW_TESTS").as_deref() == Ok("1") {
        eprintln!("skipped (QUADLAB_SKIP_WINDOW_TESTS=1): no display");
        return false;
    }
    panic!(
        "no display for the window test: run the tests under `xvfb-run -a` (as .ci/run does), or set QUADLAB_SKIP_WINDOW_TESTS=1"
    );
}

#[test]
fn the_window_flies_scenario_1_and_its_screenshot_shows_the_panels_and_the_vehicle() {
    if !have_display() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("quadlab-window-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let shot = dir.join("window.png");
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["--frames", "45", "--screenshot", shot.to_str().unwrap(), "--size", "1024x640"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let img = read_png(&shot).unwrap();
    assert_not_blank(&img);
    let (w, h) = (img.width, img.height);
    assert!(w >= 1024 && h >= 640, "{w}x{h}");
    // The left panel: egui's dark theme, mostly dark pixels.
    let mut dark = 0;
    let mut total = 0;
    for y in h / 4..3 * h / 4 {
        for x in 10..200 {
            let p = img.pixel(x, y).unwrap();
            total += 1;
            if p[0] < 70 && p[1] < 70 && p[2] < 70 {
                dark += 1;
            }
        }
    }
    assert!(dark * 10 > total * 6, "the side panel is not there: {dark} of {total} dark");
    // The vehicle: healthy rotors are sky blue (86, 180, 233) in the 3D view.
    let mut blue = 0;
    for y in 0..h * 2 / 3 {
        for x in 300..w {
            let p = img.pixel(x, y).unwrap();
            if (i32::from(p[0]) - 86).abs() < 40
                && (i32::from(p[1]) - 180).abs() < 40
                && (i32::from(p[2]) - 233).abs() < 30
            {
                blue += 1;
            }
        }
    }
    assert!(blue > 500, "no rotor in the 3D view ({blue} sky-blue pixels)");
}

#[test]
fn a_script_loads_another_scenario_and_switches_mode_in_the_real_window() {
    if !have_display() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("quadlab-window-script-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = dir.join("other.toml");
    std::fs::write(&scenario, "name = \"loaded-from-script\"\ncontroller = \"pid\"\nduration_s = 30\n").unwrap();
    let script = dir.join("script.toml");
    std::fs::write(
        &script,
        "[[command]]\nt = 0.0\naction = \"speed\"\nvalue = \"max\"\n\
         [[command]]\nt = 0.3\naction = \"load\"\nvalue = \"other.toml\"\n\
         [[command]]\nt = 0.5\naction = \"mode\"\nvalue = \"attitude\"\n",
    )
    .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["--frames", "40", "--size", "800x500", "--script", script.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    // The exit summary names the scenario, controller and mode flying at the end. The mode
    // switch at 0.5 s came after the load at 0.3 s: script times count from the run in flight.
    assert!(err.contains("loaded-from-script under pid in attitude mode"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_window_saves_a_session_log_that_replays_and_renders_a_video_in_the_background() {
    if !have_display() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("quadlab-window-session-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let (log, video) = (dir.join("session.toml"), dir.join("flight.mp4"));
    let script = dir.join("script.toml");
    std::fs::write(
        &script,
        format!(
            "[[command]]\nt = 0.3\naction = \"controller\"\nvalue = \"abftsmc-sign\"\n\
             [[command]]\nt = 0.6\naction = \"save_log\"\nvalue = \"{}\"\n\
             [[command]]\nt = 0.6\naction = \"render_video\"\nvalue = \"{}\"\n",
            log.display(),
            video.display()
        ),
    )
    .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["--frames", "60", "--size", "800x500", "--script", script.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("session log:") && err.contains("video:"), "{err}");
    // The log replays headlessly, with the switch it recorded.
    let r =
        Command::new(env!("CARGO_BIN_EXE_quadlab")).args(["replay", log.to_str().unwrap(), "--json"]).output().unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let json: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(json["controller"], "abftsmc-sign", "{json}");
    // The video holds the session up to where it was asked for: about 0.6 s at 30 frames/s.
    let probe = Command::new("ffprobe")
        .args([
            "-v",
            "error",
            "-count_frames",
            "-select_streams",
            "v:0",
            "-show_entries",
            "stream=nb_read_frames,width",
        ])
        .args(["-of", "default=noprint_wrappers=1"])
        .arg(&video)
        .output()
        .expect("ffprobe is installed (.ci/run installs ffmpeg)");
    let probe = String::from_utf8_lossy(&probe.stdout);
    let frames: u32 = probe.lines().find_map(|l| l.strip_prefix("nb_read_frames=")).unwrap().parse().unwrap();
    assert!(probe.contains("width=1280") && (15..=40).contains(&frames), "{probe}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_ghost_added_by_a_script_flies_beside_the_vehicle_in_its_colour() {
    if !have_display() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("quadlab-window-ghost-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let script = dir.join("script.toml");
    std::fs::write(&script, "[[command]]\nt = 0.0\naction = \"add_ghost\"\nvalue = \"abftsmc-sign\"\n").unwrap();
    let shot = dir.join("ghost.png");
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["--frames", "60", "--size", "1024x640", "--script", script.to_str().unwrap()])
        .args(["--screenshot", shot.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("ghosts: ABFTSMC-SIGN"), "{err}");
    let img = read_png(&shot).unwrap();
    assert_not_blank(&img);
    // The ghost's magenta (vehicle colour 1) in the 3D view: its tint, trail and key.
    let [_, r, g, b] = quadlab::render::palette::VEHICLE_HEX[1].to_be_bytes();
    let mut magenta = 0;
    for y in 0..img.height * 2 / 3 {
        for x in 300..img.width {
            let p = img.pixel(x, y).unwrap();
            if p[0].abs_diff(r) < 40 && p[1].abs_diff(g) < 40 && p[2].abs_diff(b) < 40 {
                magenta += 1;
            }
        }
    }
    assert!(magenta > 150, "no ghost in the 3D view ({magenta} magenta pixels)");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn ctrl_c_and_sigterm_close_the_window_and_cancel_a_background_video_leaving_nothing() {
    if !have_display() {
        return;
    }
    for (sig, status) in [("INT", 130), ("TERM", 143)] {
        close_on_signal_leaving_nothing(sig, status);
    }
}

fn close_on_signal_leaving_nothing(sig: &str, status: i32) {
    let dir = std::env::temp_dir().join(format!("quadlab-window-sig{sig}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let video = dir.join("long.mp4");
    let script = dir.join("script.toml");
    // 20 s flown at full speed, then a 20 s video (600 frames: many seconds of rendering).
    std::fs::write(
        &script,
        format!(
            "[[command]]\nt = 0.0\naction = \"speed\"\nvalue = \"max\"\n\
             [[command]]\nt = 20.0\naction = \"render_video\"\nvalue = \"{}\"\n",
            video.display()
        ),
    )
    .unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["--size", "800x500", "--script", script.to_str().unwrap()])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for the background video to be under way: its hidden temporary file appears.
    let start = std::time::Instant::now();
    let rendering =
        || std::fs::read_dir(&dir).unwrap().any(|e| e.unwrap().file_name().to_string_lossy().starts_with(".long"));
    while !rendering() {
        assert!(start.elapsed().as_secs() < 30, "the video never started");
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    std::thread::sleep(std::time::Duration::from_millis(500));
    let pid = child.id().to_string();
    assert!(Command::new("kill").arg(format!("-{sig}")).arg(&pid).status().unwrap().success());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(status), "SIG{sig}: {err}");
    assert!(err.contains("interrupted"), "{err}");
    let left: Vec<String> =
        std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert_eq!(left, ["script.toml"], "SIG{sig}: the cancelled video left files behind: {err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[cfg(unix)]
#[test]
fn save_log_to_a_full_device_fails_clearly_and_leaves_the_device() {
    use std::os::unix::fs::{FileTypeExt, MetadataExt};
    if !have_display() {
        return;
    }
    let dir = tempfile::Builder::new().prefix("quadlab-window-full-").tempdir().unwrap();
    // A copy of /dev/full (never the machine's own).
    let full = dir.path().join("full");
    if !Command::new("mknod").arg(&full).args(["c", "1", "7"]).status().unwrap().success() {
        eprintln!("skipped: cannot mknod (not root)");
        return;
    }
    let script = dir.path().join("script.toml");
    std::fs::write(&script, format!("[[command]]\nt = 0.1\naction = \"save_log\"\nvalue = \"{}\"\n", full.display()))
        .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_quadlab"))
        .args(["--frames", "30", "--size", "640x400", "--script", script.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains(&format!("session log not saved: {}: No space left on device", full.display())), "{err}");
    let m = std::fs::symlink_metadata(&full).unwrap();
    assert!(m.file_type().is_char_device() && m.rdev() == (1 << 8) | 7, "the device was replaced");
}
