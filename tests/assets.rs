//! What ships beside the binary (issue 11): the `.desktop` file and the icon it names, the
//! licences of the crate and of the fonts egui bundles.

#[cfg(feature = "gui")]
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[cfg(feature = "gui")] // the window's test reads it
/// The `[Desktop Entry]` group of a desktop entry file, key by key (the freedesktop.org
/// Desktop Entry Specification: `Key=Value` lines, `#` comments, `[Group]` headers).
fn desktop_entry(text: &str) -> BTreeMap<String, String> {
    let mut group = None;
    let mut keys = BTreeMap::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim_end();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if let Some(g) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            group = Some(g.to_string());
            continue;
        }
        let (k, v) = line.split_once('=').unwrap_or_else(|| panic!("line {}: not Key=Value: {line}", n + 1));
        assert!(group.is_some(), "line {}: a key before any group", n + 1);
        if group.as_deref() == Some("Desktop Entry") {
            let old = keys.insert(k.trim().to_string(), v.trim().to_string());
            assert!(old.is_none(), "line {}: {k} given twice", n + 1);
        }
    }
    keys
}

#[test]
#[cfg(feature = "gui")] // the window
fn the_desktop_file_is_valid_and_names_the_window_and_its_icon() {
    let path = root().join("assets/quadlab.desktop");
    let text = std::fs::read_to_string(&path).unwrap();
    let keys = desktop_entry(&text);
    for k in ["Type", "Name", "Exec", "Icon", "Categories", "StartupWMClass"] {
        assert!(keys.contains_key(k), "no {k}= in {}", path.display());
    }
    assert_eq!(keys["Type"], "Application");
    assert!(keys["Exec"].starts_with("quadlab "), "{}", keys["Exec"]);
    // The window's X11 class and Wayland app id (src/app/window.rs) and the icon's file name.
    assert_eq!(keys["StartupWMClass"], quadlab::app::window::APP_ID);
    assert!(root().join("assets").join(format!("{}.png", keys["Icon"])).is_file(), "Icon={}", keys["Icon"]);
    assert!(keys["Categories"].ends_with(';'));
    // The reference validator, where installed (.ci/run installs Debian's desktop-file-utils).
    match std::process::Command::new("desktop-file-validate").arg(&path).output() {
        Ok(o) => {
            let said = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
            assert!(o.status.success() && said.trim().is_empty(), "desktop-file-validate: {said}");
        }
        Err(e) if std::env::var_os("CI").is_some() => panic!("desktop-file-validate is not installed on CI: {e}"),
        Err(e) => eprintln!("desktop-file-validate not run ({e}): the parse above only"),
    }
}

#[test]
#[cfg(feature = "gui")] // the window
fn the_icon_file_is_the_one_the_window_decodes() {
    let on_disk = std::fs::read(root().join("assets/quadlab.png")).unwrap();
    assert_eq!(on_disk, quadlab::app::window::ICON_PNG);
    let (w, h, rgba) = quadlab::app::window::icon_rgba().unwrap();
    assert_eq!(rgba.len(), (w * h * 4) as usize);
    // A drawing, not an empty square: transparent around, opaque rotors and body.
    let opaque = rgba.chunks(4).filter(|p| p[3] > 200).count();
    assert!(opaque * 4 > rgba.len() / 4 / 2 && opaque < rgba.len() / 4, "{opaque} opaque pixels of {}", w * h);
}

fn exists_with(path: &Path, words: &[&str]) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    for w in words {
        assert!(text.contains(w), "{} does not say {w:?}", path.display());
    }
}

#[test]
fn the_crate_and_the_bundled_fonts_ship_their_licences() {
    let manifest = std::fs::read_to_string(root().join("Cargo.toml")).unwrap();
    assert!(manifest.contains("license = \"MIT OR Apache-2.0\""));
    exists_with(&root().join("LICENSE-MIT"), &["MIT License", "the quadlab developers", "WITHOUT WARRANTY"]);
    exists_with(&root().join("LICENSE-APACHE"), &["Apache License", "Version 2.0", "END OF TERMS AND CONDITIONS"]);
    let fonts = root().join("LICENSES");
    exists_with(&fonts.join("OFL-1.1.txt"), &["SIL OPEN FONT LICENSE Version 1.1"]);
    exists_with(&fonts.join("UFL-1.0.txt"), &["UBUNTU FONT LICENCE Version 1.0"]);
    exists_with(&fonts.join("Hack.txt"), &["MIT License", "Bitstream Vera"]);
    exists_with(&fonts.join("emoji-icon-font-MIT.txt"), &["MIT License", "John Slegers"]);
    // The note says which licence covers which font.
    exists_with(
        &fonts.join("README.md"),
        &["Ubuntu-Light", "UFL-1.0.txt", "NotoEmoji-Regular", "OFL-1.1.txt", "Hack-Regular", "emoji-icon-font"],
    );
    exists_with(&root().join("README.md"), &["## Licence", "LICENSE-MIT", "LICENSE-APACHE", "LICENSES/"]);
}
