//! Is the file ffmpeg wrote complete? Checked before it is renamed into place, because ffmpeg
//! can exit 0 with a truncated file (a full disk once gave a 4,096-byte mp4 with no `moov` box,
//! reported as a success): an MP4 must hold a top-level `moov` box (the index a player needs),
//! a GIF must start with its signature and end with its trailer byte `;`.

use std::io::{Read, Seek, SeekFrom};
use std::path::Path;

use super::OutputKind;

/// Why the file is not a complete `kind`, or `None` when it is.
pub fn incomplete(path: &Path, kind: OutputKind) -> Option<String> {
    match check(path, kind) {
        Ok(None) => None,
        Ok(Some(why)) => Some(why),
        Err(e) => Some(format!("cannot read it back: {e}")),
    }
}

fn check(path: &Path, kind: OutputKind) -> std::io::Result<Option<String>> {
    let mut f = std::fs::File::open(path)?;
    let len = f.metadata()?.len();
    if len == 0 {
        return Ok(Some("it is empty".into()));
    }
    match kind {
        OutputKind::Mp4 => Ok((!has_moov(&mut f, len)?).then(|| "it has no `moov` box (the video's index)".into())),
        OutputKind::Gif => {
            let mut head = [0u8; 6];
            f.read_exact(&mut head)?;
            let mut last = [0u8; 1];
            f.seek(SeekFrom::End(-1))?;
            f.read_exact(&mut last)?;
            Ok(match (&head, last[0]) {
                (b"GIF89a" | b"GIF87a", b';') => None,
                (b"GIF89a" | b"GIF87a", _) => Some("it has no GIF trailer (it was cut short)".into()),
                _ => Some("it is not a GIF".into()),
            })
        }
        OutputKind::PngFolder => Ok(None),
    }
}

/// Walk the top-level boxes (size, type; size 1: a 64-bit size follows; size 0: to the end).
fn has_moov(f: &mut std::fs::File, len: u64) -> std::io::Result<bool> {
    let mut at = 0u64;
    while at + 8 <= len {
        f.seek(SeekFrom::Start(at))?;
        let mut head = [0u8; 8];
        f.read_exact(&mut head)?;
        let [s0, s1, s2, s3, t0, t1, t2, t3] = head;
        if [t0, t1, t2, t3] == *b"moov" {
            return Ok(true);
        }
        let size = match u32::from_be_bytes([s0, s1, s2, s3]) {
            0 => return Ok(false),
            1 => {
                let mut big = [0u8; 8];
                f.read_exact(&mut big)?;
                u64::from_be_bytes(big)
            }
            n => u64::from(n),
        };
        if size < 8 {
            return Ok(false);
        }
        at = at.saturating_add(size);
    }
    Ok(false)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_and_trailers_are_found_or_missed() {
        let dir = std::env::temp_dir().join(format!("quadlab-check-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("x");
        let boxed = |t: &[u8; 4], body: usize| {
            let mut v = u32::try_from(8 + body).unwrap().to_be_bytes().to_vec();
            v.extend_from_slice(t);
            v.extend(std::iter::repeat_n(0u8, body));
            v
        };
        let mut mp4 = boxed(b"ftyp", 16);
        mp4.extend(boxed(b"mdat", 100));
        std::fs::write(&p, &mp4).unwrap();
        assert!(incomplete(&p, OutputKind::Mp4).unwrap().contains("moov"));
        mp4.extend(boxed(b"moov", 20));
        std::fs::write(&p, &mp4).unwrap();
        assert_eq!(incomplete(&p, OutputKind::Mp4), None);
        std::fs::write(&p, &mp4[..4096.min(mp4.len() - 30)]).unwrap();
        assert!(incomplete(&p, OutputKind::Mp4).is_some(), "cut before the moov box");
        std::fs::write(&p, b"GIF89a....;").unwrap();
        assert_eq!(incomplete(&p, OutputKind::Gif), None);
        std::fs::write(&p, b"GIF89a....").unwrap();
        assert!(incomplete(&p, OutputKind::Gif).unwrap().contains("trailer"));
        std::fs::write(&p, b"").unwrap();
        assert!(incomplete(&p, OutputKind::Gif).unwrap().contains("empty"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
