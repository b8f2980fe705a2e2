//! The window as the desktop sees it: its icon, its application id (Wayland's app id and X11's
//! `WM_CLASS`, both `quadlab`, matching `assets/quadlab.desktop`), and its size, checked before
//! winit is asked for it (issue 11, item 4).
//!
//! The size check, in two steps: before the window exists, the requested size in physical
//! pixels (the logical size times the largest scale factor of any monitor) against the window
//! system's cap and the limits of the adapter that would draw it (the one chosen without a
//! surface); once the window and its adapter exist, the window's real size against that
//! device's limits before the surface is configured (`Session::new`). Either refusal exits 2.

use winit::event_loop::ActiveEventLoop;
use winit::window::{Icon, Window, WindowAttributes};

use crate::render::GpuError;
use crate::render::gpu::{describe, device_limits, pick_adapter};
use crate::render::limits::check_window_size;

/// The application id: Wayland's app id, X11's `WM_CLASS`, the `.desktop` file's name.
pub const APP_ID: &str = "quadlab";

/// The icon, a quadrotor seen from above (`assets/quadlab.png`, drawn by `assets/make-icon.py`).
pub const ICON_PNG: &[u8] = include_bytes!("../../assets/quadlab.png");

/// Decode [`ICON_PNG`]: its width, height and RGBA8 pixels.
pub fn icon_rgba() -> Result<(u32, u32, Vec<u8>), String> {
    let image = crate::headless::png_file::decode(std::io::Cursor::new(ICON_PNG))?;
    Ok((image.width, image.height, image.pixels))
}

/// The window's icon; `None` (and a warning) if it cannot be made.
fn icon() -> Option<Icon> {
    let made = icon_rgba().and_then(|(w, h, rgba)| Icon::from_rgba(rgba, w, h).map_err(|e| e.to_string()));
    made.map_err(|e| log::warn!("the window has no icon: {e}")).ok()
}

/// The window's attributes: title, size (logical px), icon and application id.
pub fn attributes(title: String, size: (u32, u32)) -> WindowAttributes {
    let attrs = Window::default_attributes()
        .with_title(title)
        .with_inner_size(winit::dpi::LogicalSize::new(size.0, size.1))
        .with_window_icon(icon());
    with_app_id(attrs)
}

#[cfg(all(unix, not(any(target_os = "macos", target_os = "ios", target_os = "android"))))]
fn with_app_id(attrs: WindowAttributes) -> WindowAttributes {
    // The two traits name their method alike: call each by its trait.
    let attrs = winit::platform::x11::WindowAttributesExtX11::with_name(attrs, APP_ID, APP_ID);
    winit::platform::wayland::WindowAttributesExtWayland::with_name(attrs, APP_ID, APP_ID)
}

#[cfg(not(all(unix, not(any(target_os = "macos", target_os = "ios", target_os = "android")))))]
fn with_app_id(attrs: WindowAttributes) -> WindowAttributes {
    attrs
}

/// The physical size of a `logical` window on the monitor with the largest scale factor
/// (where the window may open).
pub fn physical_size(event_loop: &ActiveEventLoop, logical: (u32, u32)) -> (u32, u32) {
    let scale = event_loop.available_monitors().map(|m| m.scale_factor()).fold(1.0_f64, f64::max);
    let side = |v: u32| (f64::from(v) * scale).ceil().min(f64::from(u32::MAX)) as u32;
    (side(logical.0), side(logical.1))
}

/// Refuse a window of `physical` px that the window system or the adapter `instance` would
/// choose cannot hold (see the module doc), before the window is made.
pub fn check_before_creating(
    instance: &wgpu::Instance,
    backends: wgpu::Backends,
    physical: (u32, u32),
) -> Result<(), GpuError> {
    let adapter = pick_adapter(instance, backends, None)?;
    let (width, height) = physical;
    check_window_size(&device_limits(&adapter), width, height).map_err(|limit| GpuError::Size {
        width,
        height,
        limit,
        adapter: describe(&adapter.get_info()),
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_icon_decodes_to_a_square_rgba_image_with_transparent_corners_and_an_opaque_body() {
        let (w, h, rgba) = super::icon_rgba().unwrap();
        assert_eq!((w, h, rgba.len()), (64, 64, 64 * 64 * 4));
        assert_eq!(rgba[3], 0, "the corner is transparent");
        let centre = 4 * (32 * 64 + 32);
        assert_eq!(rgba[centre + 3], 255, "the body is opaque");
        assert!(winit::window::Icon::from_rgba(rgba, w, h).is_ok());
    }
}
