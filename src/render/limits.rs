//! The frame sizes a device can draw and read back, checked before anything is made (issue 11,
//! item 4): every texture of a frame (colour, depth, MSAA colour) is `width × height`, so a side
//! is bounded by `max_texture_dimension_2d`; the readback buffer holds `height` rows padded to
//! 256 bytes, bounded by `max_buffer_size`. A window is bounded by the same two (a screenshot
//! reads it back) and by [`WINDOW_MAX_SIDE`], what the window system takes.

/// The largest window side in physical pixels: X11 keeps window sizes in 16 bits, and winit
/// panics on a larger one. Every wgpu adapter's texture limit is below it today; the cap keeps a
/// future one with a larger limit from reaching winit's panic.
pub const WINDOW_MAX_SIDE: u32 = u16::MAX as u32;

/// Which limit a frame size breaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SizeLimit {
    /// A side of zero pixels.
    Zero,
    /// A side beyond the device's `max_texture_dimension_2d`.
    Side {
        /// The limit (px).
        max: u32,
    },
    /// The readback buffer (rows padded to 256 bytes) beyond the device's `max_buffer_size`.
    Readback {
        /// The bytes the readback needs.
        bytes: u64,
        /// The limit (bytes).
        max: u64,
    },
    /// A window side beyond [`WINDOW_MAX_SIDE`].
    WindowSystem {
        /// The limit (physical px).
        max: u32,
    },
}

impl std::fmt::Display for SizeLimit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SizeLimit::Zero => write!(f, "each side must be at least 1 px"),
            SizeLimit::Side { max } => {
                write!(f, "each side must be at most {max} px (the device's max_texture_dimension_2d)")
            }
            SizeLimit::Readback { bytes, max } => write!(
                f,
                "its readback needs {bytes} bytes (rows padded to 256 bytes), more than the device's \
                 max_buffer_size of {max} bytes"
            ),
            SizeLimit::WindowSystem { max } => {
                write!(f, "each side must be at most {max} physical px (the window system's limit)")
            }
        }
    }
}

/// Check a `width × height` frame against `limits` (a device's, or the ones an adapter would
/// give it, see `gpu::device_limits`).
pub fn check_frame_size(limits: &wgpu::Limits, width: u32, height: u32) -> Result<(), SizeLimit> {
    if width == 0 || height == 0 {
        return Err(SizeLimit::Zero);
    }
    let max = limits.max_texture_dimension_2d;
    if width > max || height > max {
        return Err(SizeLimit::Side { max });
    }
    let bytes = readback_bytes(width, height);
    if bytes > limits.max_buffer_size {
        return Err(SizeLimit::Readback { bytes, max: limits.max_buffer_size });
    }
    Ok(())
}

/// [`check_frame_size`] for a window of `width × height` physical pixels, with the window
/// system's cap first.
pub fn check_window_size(limits: &wgpu::Limits, width: u32, height: u32) -> Result<(), SizeLimit> {
    if width > WINDOW_MAX_SIDE || height > WINDOW_MAX_SIDE {
        return Err(SizeLimit::WindowSystem { max: WINDOW_MAX_SIDE });
    }
    check_frame_size(limits, width, height)
}

/// The bytes per row of a texture → buffer copy of `width` RGBA8 pixels, padded to wgpu's
/// 256-byte row alignment (in 64 bits: no width overflows it).
pub fn padded_row_bytes_u64(width: u32) -> u64 {
    let align = u64::from(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
    (4 * u64::from(width)).div_ceil(align) * align
}

/// The size of the readback buffer of a `width × height` frame (bytes).
pub fn readback_bytes(width: u32, height: u32) -> u64 {
    padded_row_bytes_u64(width) * u64::from(height)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits(side: u32, buffer: u64) -> wgpu::Limits {
        wgpu::Limits { max_texture_dimension_2d: side, max_buffer_size: buffer, ..wgpu::Limits::downlevel_defaults() }
    }

    #[test]
    fn a_side_beyond_the_texture_limit_is_refused_naming_it() {
        let l = limits(16384, 1 << 28);
        assert_eq!(check_frame_size(&l, 16385, 10), Err(SizeLimit::Side { max: 16384 }));
        assert_eq!(check_frame_size(&l, 10, 65536), Err(SizeLimit::Side { max: 16384 }));
        assert!(check_frame_size(&l, 16384, 10).is_ok());
        assert!(SizeLimit::Side { max: 16384 }.to_string().contains("max_texture_dimension_2d"));
    }

    #[test]
    fn a_readback_beyond_the_buffer_limit_is_refused_with_its_bytes() {
        // 8192 × 8193 passes the side check: 32768 bytes a row, 268,468,224 in all, 32 kB over.
        let l = limits(16384, 1 << 28);
        let e = check_frame_size(&l, 8192, 8193).unwrap_err();
        assert_eq!(e, SizeLimit::Readback { bytes: 268_468_224, max: 268_435_456 });
        assert!(e.to_string().contains("max_buffer_size"), "{e}");
        assert!(check_frame_size(&l, 8192, 8192).is_ok());
        // Rows are padded: 65 px need 512 bytes a row, not 260.
        assert_eq!(readback_bytes(65, 2), 1024);
    }

    #[test]
    fn a_window_is_capped_below_what_the_window_system_takes() {
        let l = limits(u32::MAX, u64::MAX);
        assert_eq!(check_window_size(&l, 65536, 100), Err(SizeLimit::WindowSystem { max: 65535 }));
        assert!(check_window_size(&l, 65535, 100).is_ok());
        assert_eq!(check_frame_size(&l, 0, 1), Err(SizeLimit::Zero));
    }
}
