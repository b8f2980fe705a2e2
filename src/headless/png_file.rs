//! Writing frames as PNG files through the one atomic writer ([`crate::files`]): never
//! half-written under the asked name; a device or FIFO is written in place.

use std::path::{Path, PathBuf};

use crate::render::RgbaImage;

/// Why a PNG could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum PngError {
    /// The file system refused.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The encoder or decoder refused.
    #[error("{}: {reason}", path.display())]
    Format {
        /// The file.
        path: PathBuf,
        /// The cause.
        reason: String,
    },
}

/// The PNG bytes of `image` (RGBA8, sRGB).
pub fn encode(image: &RgbaImage) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, image.width, image.height);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut w = enc.write_header().map_err(|e| e.to_string())?;
        w.write_image_data(&image.pixels).map_err(|e| e.to_string())?;
        w.finish().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// Write `image` to `path` atomically ([`crate::files::write_atomic`]): a failure leaves no file
/// (and no temporary one) behind; a device or FIFO gets the bytes in place.
pub fn write_png(path: &Path, image: &RgbaImage) -> Result<(), PngError> {
    let bytes = encode(image).map_err(|reason| PngError::Format { path: path.to_path_buf(), reason })?;
    crate::files::write_atomic(path, &bytes).map_err(|source| PngError::Io { path: path.to_path_buf(), source })
}

/// Read an RGBA8 PNG (as written by [`write_png`]).
pub fn read_png(path: &Path) -> Result<RgbaImage, PngError> {
    let file = std::fs::File::open(path).map_err(|source| PngError::Io { path: path.to_path_buf(), source })?;
    decode(std::io::BufReader::new(file)).map_err(|reason| PngError::Format { path: path.to_path_buf(), reason })
}

/// Decode a PNG (any colour type and depth that expands to 8-bit RGBA) into an image.
pub fn decode(bytes: impl std::io::BufRead + std::io::Seek) -> Result<RgbaImage, String> {
    let mut dec = png::Decoder::new(bytes);
    dec.set_transformations(png::Transformations::EXPAND | png::Transformations::ALPHA);
    let mut reader = dec.read_info().map_err(|e| e.to_string())?;
    let size = reader.output_buffer_size().ok_or("image too large")?;
    let mut buf = vec![0; size];
    let info = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
    if info.color_type != png::ColorType::Rgba || info.bit_depth != png::BitDepth::Eight {
        return Err(format!("expected 8-bit RGBA, found {:?} {:?}", info.color_type, info.bit_depth));
    }
    buf.truncate(info.buffer_size());
    Ok(RgbaImage { width: info.width, height: info.height, pixels: buf })
}
