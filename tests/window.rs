//! The real binary in a real window (under Xvfb in CI): it opens on paper scenario 1, flies, and
//! its screenshot shows the panels and the vehicle (issue 4, item 7).
#![cfg(feature = "gui")] // the window: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::frames::assert_not_blank;
use common::window::{Run, have_display, window};
use quadlab::headless::png_file::read_png;
use std::process::Command;

#[test]
fn the_window_flies_scenario_1_and_its_screenshot_shows_the_panels_and_the_vehicle() {
    if !have_display() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("quadlab-window-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let shot = dir.join("window.png");
    let o = window(&dir).args(["--frames", "45", "--screenshot", shot.to_str().unwrap(), "--size", "1024x640"]).run();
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
    // The vehicle: something dark (airframe, blades, thrust arrows) below the caption band and
    // above the key, where the 3D view shows it; the sky and ground are light (healthy rotors
    // are white since issue 16, item 3, so they no longer tell the vehicle from the sky).
    let mut vehicle = 0;
    for y in h / 4..h * 2 / 3 {
        for x in 300..w {
            let p = img.pixel(x, y).unwrap();
            if u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]) < 250 {
                vehicle += 1;
            }
        }
    }
    assert!(vehicle > 500, "no vehicle in the 3D view ({vehicle} dark pixels)");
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
    let o = window(&dir).args(["--frames", "40", "--size", "800x500", "--script", script.to_str().unwrap()]).run();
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
    let o = window(&dir).args(["--frames", "60", "--size", "800x500", "--script", script.to_str().unwrap()]).run();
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
    let o = window(&dir)
        .args(["--frames", "60", "--size", "1024x640", "--script", script.to_str().unwrap()])
        .args(["--screenshot", shot.to_str().unwrap()])
        .run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("ghosts: ABFTSMC-SIGN"), "{err}");
    let img = read_png(&shot).unwrap();
    assert_not_blank(&img);
    // The ghost's colour (vehicle colour 1, violet) in the 3D view: its tint, trail and key.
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
    assert!(magenta > 150, "no ghost in the 3D view ({magenta} pixels of its colour)");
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
    let child = window(&dir)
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
    // (config/: the window's remembered state, see `window`.)
    let left: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "config")
        .collect();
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
    let o = window(dir.path())
        .args(["--frames", "30", "--size", "640x400", "--script", script.to_str().unwrap()])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains(&format!("session log not saved: {}: No space left on device", full.display())), "{err}");
    let m = std::fs::symlink_metadata(&full).unwrap();
    assert!(m.file_type().is_char_device() && m.rdev() == (1 << 8) | 7, "the device was replaced");
}

/// A fresh folder for one test.
fn test_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("quadlab-window-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_window_size_beyond_the_window_system_or_the_device_exits_2_before_a_window_opens() {
    if !have_display() {
        return;
    }
    let dir = test_dir("size");
    // 65536: past X11's 16 bits (winit panicked); 40000: past every adapter's texture side (a
    // raw wgpu validation error at the surface); 8192 x 8193: within the side, but a
    // screenshot's readback would be over max_buffer_size.
    for (size, needle) in [
        ("65536x100", "at most 65535 physical px (the window system's limit)"),
        ("100x100000", "at most 65535 physical px"),
        ("40000x100", "max_texture_dimension_2d"),
        ("8192x8193", "max_buffer_size"),
    ] {
        let o = window(&dir).args(["--frames", "2", "--size", size]).run();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "--size {size}: {err}");
        assert!(!err.contains("panicked") && !err.contains("Validation Error"), "--size {size}: {err}");
        assert!(err.contains("error: --size: frame size") && err.contains(needle), "--size {size}: {err}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_screenshot_that_cannot_be_written_is_an_error_naming_the_file() {
    if !have_display() {
        return;
    }
    let dir = test_dir("shot-fails");
    let missing = dir.join("no-such-folder").join("end.png");
    // The window's own --screenshot at the end of --frames: the run fails.
    let o = window(&dir).args(["--frames", "5", "--size", "640x400", "--screenshot", missing.to_str().unwrap()]).run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains(&format!("error: screenshot {} not written", missing.display())), "{err}");
    // A script's screenshot is reported on stderr (the window flies on), and the one it asks
    // for on the last frame is not lost to the window's own.
    let script = dir.join("script.toml");
    let scripted = dir.join("no-such-folder").join("scripted.png");
    std::fs::write(
        &script,
        format!("[[command]]\nt = 0.0\naction = \"screenshot\"\nvalue = \"{}\"\n", scripted.display()),
    )
    .unwrap();
    let end = dir.join("end.png");
    let o = window(&dir)
        .args(["--frames", "10", "--size", "640x400", "--script", script.to_str().unwrap()])
        .args(["--screenshot", end.to_str().unwrap()])
        .run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains(&format!("error: screenshot {} not written", scripted.display())), "{err}");
    assert_not_blank(&read_png(&end).unwrap());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_exit_line_says_the_run_lost_control_with_its_time_and_reason() {
    if !have_display() {
        return;
    }
    let dir = test_dir("lost");
    // Rotor 1 dies at 0.2 s: no controller holds three rotors (scenarios/rotor-failure.toml).
    let scenario = dir.join("dead-rotor.toml");
    let shipped = std::fs::read_to_string(common::scenario_path("rotor-failure.toml")).unwrap();
    std::fs::write(
        &scenario,
        shipped.replace("start_s = 5.0", "start_s = 0.2").replace("duration_s = 15.0", "duration_s = 3.0"),
    )
    .unwrap();
    let script = dir.join("script.toml");
    std::fs::write(&script, "[[command]]\nt = 0.0\naction = \"speed\"\nvalue = \"max\"\n").unwrap();
    let start = std::time::Instant::now();
    let mut frames = 30;
    let err = loop {
        let o = window(&dir)
            .arg(&scenario)
            .args(["--frames", &frames.to_string(), "--size", "640x400", "--script", script.to_str().unwrap()])
            .run();
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(o.status.success(), "{err}");
        // At full speed 3 s of flight take well under a second; a slow machine gets more frames.
        if err.contains("lost control") || start.elapsed().as_secs() > 60 {
            break err;
        }
        frames *= 2;
    };
    let line = err.lines().find(|l| l.starts_with("abftsmc: lost control at t = ")).unwrap_or_else(|| panic!("{err}"));
    assert!(line.contains(" s: ") && (line.contains("roll") || line.contains("pitch")), "{line}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_window_remembers_its_size_panels_and_plot_tab_in_its_config_folder() {
    if !have_display() {
        return;
    }
    let dir = test_dir("remember");
    let file = dir.join("config").join("window.toml");
    let script = dir.join("script.toml");
    std::fs::write(&script, "[[command]]\nt = 0.0\naction = \"plot\"\nvalue = \"spectrum\"\n").unwrap();
    let o = window(&dir).args(["--frames", "10", "--size", "700x450", "--script", script.to_str().unwrap()]).run();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let saved = std::fs::read_to_string(&file).unwrap();
    assert!(saved.contains("plot_tab = \"spectrum\"") && saved.contains("size = [700, 450]"), "{saved}");
    assert!(saved.contains("[sections]") && saved.contains("gains = true"), "{saved}");
    // The next run, without --size or a script, opens at that size on that tab (and leaves
    // both as it found them).
    let shot = dir.join("next.png");
    let o = window(&dir).args(["--frames", "10", "--screenshot", shot.to_str().unwrap()]).run();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = read_png(&shot).unwrap();
    assert_eq!((img.width, img.height), (700, 450));
    let again = std::fs::read_to_string(&file).unwrap();
    assert!(again.contains("plot_tab = \"spectrum\"") && again.contains("size = [700, 450]"), "{again}");
    // Sections: each starts as remembered, and what is open when the window closes is saved.
    // Had the window not opened them so, it would save its defaults (gains open, camera shut).
    std::fs::write(&file, "[sections]\ngains = false\ncamera = true\n").unwrap();
    let o = window(&dir).args(["--frames", "5", "--size", "640x400"]).run();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let saved = std::fs::read_to_string(&file).unwrap();
    assert!(saved.contains("gains = false") && saved.contains("camera = true"), "{saved}");
    assert!(saved.contains("faults = true"), "a section not remembered has its default: {saved}");
    // A broken file is ignored with a warning, never fatal.
    std::fs::write(&file, "plot_tab = [[[").unwrap();
    let o = window(&dir).args(["--frames", "3", "--size", "640x400"]).run();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("warning: the remembered window state is ignored") && err.contains("window.toml"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_window_has_the_application_id_and_icon_of_its_desktop_file() {
    if !have_display() {
        return;
    }
    let dir = test_dir("app-id");
    // RESOURCE_NAME is what winit names the X11 instance after when the window names none:
    // the id must not depend on it (or on the binary's file name).
    let mut child = window(&dir)
        .args(["--frames", "100000", "--size", "640x400"])
        .env("RESOURCE_NAME", "not-quadlab")
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let title = "quadlab - paper-scenario-1";
    let start = std::time::Instant::now();
    let props = loop {
        let o = Command::new("xprop")
            .args(["-name", title, "WM_CLASS", "_NET_WM_ICON"])
            .output()
            .expect("xprop (Debian's x11-utils, which .ci/run installs) reads the window's properties");
        let text = String::from_utf8_lossy(&o.stdout).into_owned();
        // The icon is set just after the window maps: on a loaded machine xprop can see the
        // class first. Wait for both (a missing icon still fails, below, after 30 s).
        let both = text.contains("WM_CLASS") && text.contains("Icon (");
        if o.status.success() && (both || (text.contains("WM_CLASS") && start.elapsed().as_secs() >= 30)) {
            break text;
        }
        assert!(start.elapsed().as_secs() < 35, "the window never appeared: {}", String::from_utf8_lossy(&o.stderr));
        std::thread::sleep(std::time::Duration::from_millis(200));
    };
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(props.contains("WM_CLASS(STRING) = \"quadlab\", \"quadlab\""), "{props:.300}");
    assert!(props.contains("Icon (64 x 64)"), "{props:.300}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_ui_scale_outside_its_range_exits_2_before_a_window_opens() {
    let dir = test_dir("ui-scale");
    for bad in ["0.2", "5", "nan", "-1"] {
        let o = window(&dir).args(["--ui-scale", bad, "--frames", "1"]).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "--ui-scale {bad}: {err}");
        assert!(err.contains("--ui-scale") && err.contains("[0.5, 3]"), "{err}");
    }
}
