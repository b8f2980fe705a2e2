//! The one way quadlab writes an output file, so that a failure, a signal or a full disk leaves
//! nothing half-written under the asked name, and a device or FIFO given as an output is never
//! replaced. What the target is decides how it is written ([`AtomicFile::create`]):
//!
//! - **A regular file, or a name that does not exist yet**: the bytes go to a temporary file
//!   beside it with a unique hidden name (`.NAME.XXXXXX.partial`), created exclusively (`O_EXCL`:
//!   a file or symbolic link planted under that name is never followed or overwritten). When
//!   complete ([`AtomicFile::commit`]) the file is synced, renamed over the target, and the folder
//!   synced, so the rename survives a crash. An existing file's permissions carry over. Dropped
//!   before the commit (an error, a signal), the temporary file is removed.
//! - **A character or block device, or a FIFO**: written directly, in place; never renamed over,
//!   never removed. A FIFO with no reader waits for one, as a shell's `>` does; a signal handled by
//!   [`crate::signals`] ends that wait (without the handlers, the signal ends the process).
//! - **Standard output itself** (`-` where a command takes it, or a path such as `/dev/stdout`
//!   that names the same file): written through the process's standard output.
//! - **A symbolic link** is followed (as `cp` and cargo's atomic writer do): the file it points to
//!   is written as above and the link stays a link. A dangling link creates the file it names.
//! - **A folder or a socket** is refused.
//!
//! [`StagingDir`] is the folder form: a hidden folder beside (or inside) the target, moved into
//! place whole, or merged into an existing folder file by file, only when everything is written.
//!
//! Built on `tempfile` rather than `atomic-write-file`: it makes unique exclusive names for files
//! *and* folders (the PNG sequence and `reproduce` need the folder form), it hands out the
//! temporary path for ffmpeg to write, and it is already in the dependency tree.

use std::fs::{File, Metadata, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Where the bytes of an [`AtomicFile`] go.
enum Dest {
    /// A temporary file beside `target`, renamed over it by the commit.
    Temp { file: tempfile::NamedTempFile, target: PathBuf },
    /// A device or a FIFO, written in place.
    Direct(File),
    /// The process's standard output.
    Stdout(io::Stdout),
}

impl Write for Dest {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match self {
            // The file itself: tempfile's own Write adds the temporary path to every error.
            Dest::Temp { file, .. } => file.as_file_mut().write(buf),
            Dest::Direct(f) => f.write(buf),
            Dest::Stdout(s) => s.write(buf),
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        match self {
            Dest::Temp { file, .. } => file.as_file_mut().flush(),
            Dest::Direct(f) => f.flush(),
            Dest::Stdout(s) => s.flush(),
        }
    }
}

/// An output being written (buffered): in place for a device, FIFO or standard output, else
/// through a temporary file that [`AtomicFile::commit`] renames over the target and that a drop
/// before the commit removes. See the module documentation for every kind of target.
pub struct AtomicFile {
    out: BufWriter<Dest>,
}

impl AtomicFile {
    /// Start writing `path` (see the module documentation for what each kind of target does).
    pub fn create(path: &Path) -> io::Result<AtomicFile> {
        let dest = match std::fs::metadata(path) {
            Ok(m) if m.is_dir() => {
                return Err(io::Error::new(io::ErrorKind::IsADirectory, "is a directory, not a file"));
            }
            Ok(m) if names_stdout(&m) => Dest::Stdout(io::stdout()),
            Ok(m) if m.is_file() => {
                // Follow links to the real file, so the link itself stays.
                let target = std::fs::canonicalize(path)?;
                Dest::Temp { file: temporary_beside(&target, Some(&m))?, target }
            }
            Ok(m) => Dest::Direct(open_special(path, &m)?),
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                let target = dangling_link_target(path)?;
                Dest::Temp { file: temporary_beside(&target, None)?, target }
            }
            Err(e) => return Err(e),
        };
        Ok(AtomicFile { out: BufWriter::with_capacity(64 * 1024, dest) })
    }

    /// Write to the process's standard output (what `-` names).
    pub fn stdout() -> AtomicFile {
        AtomicFile { out: BufWriter::with_capacity(64 * 1024, Dest::Stdout(io::stdout())) }
    }

    /// The temporary file's path, for another process to write (ffmpeg); `None` when the target
    /// is written in place.
    pub fn temp_path(&self) -> Option<&Path> {
        match self.out.get_ref() {
            Dest::Temp { file, .. } => Some(file.path()),
            _ => None,
        }
    }

    /// Finish: flush, and for a temporary file sync it, rename it over the target and sync the
    /// folder. On an error the temporary file is removed and the target left as it was.
    pub fn commit(self) -> io::Result<()> {
        match self.out.into_inner().map_err(io::IntoInnerError::into_error)? {
            Dest::Temp { file, target } => {
                file.as_file().sync_all()?;
                // A failed rename hands the file back inside the error; dropping it removes it.
                file.persist(&target).map_err(|e| e.error)?;
                sync_folder_of(&target)
            }
            Dest::Direct(mut f) => f.flush(),
            Dest::Stdout(mut s) => s.flush(),
        }
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.out.write(buf)
    }

    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        self.out.write_all(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }
}

/// Write `bytes` to `path` as [`AtomicFile`] does: complete or not at all for a file, in place
/// for a device or FIFO.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut f = AtomicFile::create(path)?;
    f.write_all(bytes)?;
    f.commit()
}

/// The folder `path` is in (`.` for a bare name).
fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// The hidden name prefix of a temporary file or folder for `path`: `.NAME.`.
fn hidden_prefix(path: &Path) -> String {
    let name = path.file_name().map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
    format!(".{name}.")
}

fn temporary_beside(target: &Path, existing: Option<&Metadata>) -> io::Result<tempfile::NamedTempFile> {
    let prefix = hidden_prefix(target);
    let mut b = tempfile::Builder::new();
    b.prefix(&prefix).suffix(".partial");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // A new file gets 0666 less the umask, as `File::create` would (tempfile's default is
        // 0600); a replaced one keeps its mode.
        b.permissions(existing.map_or_else(|| std::fs::Permissions::from_mode(0o666), Metadata::permissions));
    }
    #[cfg(not(unix))]
    let _ = existing;
    b.tempfile_in(folder_of(target)).map_err(without_temp_path)
}

/// tempfile ends its errors with ` at path "…"`, the random temporary name; the callers name
/// the target instead.
fn without_temp_path(e: io::Error) -> io::Error {
    let text = e.to_string();
    match text.rfind(" at path ") {
        Some(i) => io::Error::new(e.kind(), text[..i].to_string()),
        None => e,
    }
}

/// Where a write to the missing `path` lands: `path` itself, or the file a dangling symbolic
/// link at `path` names.
fn dangling_link_target(path: &Path) -> io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let link = std::fs::read_link(&p)?;
                p = folder_of(&p).join(link);
            }
            _ => return Ok(p),
        }
    }
    Err(io::Error::other("too many levels of symbolic links"))
}

/// True when `m` is the file standard output is (`/dev/stdout`, `/proc/self/fd/1`, or the same
/// file by another name).
fn names_stdout(m: &Metadata) -> bool {
    #[cfg(unix)]
    {
        use std::os::fd::AsFd;
        use std::os::unix::fs::MetadataExt;
        let Ok(fd) = io::stdout().as_fd().try_clone_to_owned() else { return false };
        File::from(fd).metadata().is_ok_and(|s| s.dev() == m.dev() && s.ino() == m.ino())
    }
    #[cfg(not(unix))]
    {
        let _ = m;
        false
    }
}

/// Open a device or FIFO for writing in place; a socket is refused.
fn open_special(path: &Path, m: &Metadata) -> io::Result<File> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let t = m.file_type();
        if t.is_socket() {
            return Err(io::Error::new(io::ErrorKind::InvalidInput, "is a socket; name a file, a device or a FIFO"));
        }
        if t.is_fifo() {
            return open_fifo(path);
        }
    }
    #[cfg(not(unix))]
    let _ = m;
    OpenOptions::new().write(true).open(path)
}

/// Open a FIFO for writing: wait (polling, so a handled signal can end the wait) until it has a
/// reader, then open it for blocking writes.
#[cfg(unix)]
fn open_fifo(path: &Path) -> io::Result<File> {
    use std::os::unix::fs::OpenOptionsExt;
    loop {
        match OpenOptions::new().write(true).custom_flags(libc::O_NONBLOCK).open(path) {
            // A reader is there: a blocking open returns at once (the probe keeps it there).
            Ok(_probe) => return OpenOptions::new().write(true).open(path),
            Err(e) if e.raw_os_error() == Some(libc::ENXIO) => {
                if let Some(s) = crate::signals::received() {
                    return Err(io::Error::new(
                        io::ErrorKind::Interrupted,
                        format!("{} while waiting for the FIFO's reader", s.name()),
                    ));
                }
                std::thread::sleep(std::time::Duration::from_millis(20));
            }
            Err(e) => return Err(e),
        }
    }
}

/// Sync the folder holding `path`, so a rename into it is on the disk (Unix; a file system that
/// cannot sync folders is not an error).
fn sync_folder_of(path: &Path) -> io::Result<()> {
    sync_folder(folder_of(path))
}

fn sync_folder(dir: &Path) -> io::Result<()> {
    #[cfg(unix)]
    match File::open(dir).and_then(|d| d.sync_all()) {
        Err(e) if matches!(e.kind(), io::ErrorKind::InvalidInput | io::ErrorKind::Unsupported) => Ok(()),
        other => other,
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(())
    }
}

/// A hidden folder (`.NAME.XXXXXX.partial`) that outputs are written into, then moved into place
/// whole ([`StagingDir::persist`]) or merged into an existing folder ([`StagingDir::merge_into`])
/// only once everything is in. Dropped before that, it is removed with all it holds.
pub struct StagingDir {
    dir: tempfile::TempDir,
}

impl StagingDir {
    /// A new staging folder inside `parent`, named after `name`.
    pub fn new_in(parent: &Path, name: &str) -> io::Result<StagingDir> {
        let prefix = hidden_prefix(Path::new(name));
        let mut b = tempfile::Builder::new();
        b.prefix(&prefix).suffix(".partial");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            // 0777 less the umask, as `create_dir` would: the folder may become the output.
            b.permissions(std::fs::Permissions::from_mode(0o777));
        }
        Ok(StagingDir { dir: b.tempdir_in(parent).map_err(without_temp_path)? })
    }

    /// The staging folder.
    pub fn path(&self) -> &Path {
        self.dir.path()
    }

    /// Move the folder to `target`, which must be missing or an empty folder (replaced), and sync
    /// the folder above it.
    pub fn persist(self, target: &Path) -> io::Result<()> {
        if target.is_dir() {
            std::fs::remove_dir(target)?;
        }
        std::fs::rename(self.dir.path(), target)?;
        let _ = self.dir.keep();
        sync_folder_of(target)
    }

    /// Move every file inside, at the same relative place, into `target` (an existing folder):
    /// folders are made as needed, files of the same names replaced, the others in `target` kept.
    /// Every destination is checked before the first move, so a clash (a folder where a file
    /// goes) leaves `target` untouched. The staging folder is removed.
    pub fn merge_into(self, target: &Path) -> io::Result<()> {
        let mut files = Vec::new();
        collect_files(self.dir.path(), Path::new(""), &mut files)?;
        for rel in &files {
            let dest = target.join(rel);
            if dest.is_dir() {
                return Err(io::Error::new(
                    io::ErrorKind::IsADirectory,
                    format!("{}: is a directory, not a file", dest.display()),
                ));
            }
            let mut up = dest.parent();
            while let Some(d) = up.filter(|d| d.starts_with(target) && *d != target) {
                if d.exists() && !d.is_dir() {
                    return Err(io::Error::new(
                        io::ErrorKind::NotADirectory,
                        format!("{}: is a file, not a folder", d.display()),
                    ));
                }
                up = d.parent();
            }
        }
        let mut folders = Vec::new();
        for rel in &files {
            let dest = target.join(rel);
            let folder = folder_of(&dest).to_path_buf();
            std::fs::create_dir_all(&folder)?;
            std::fs::rename(self.dir.path().join(rel), &dest)?;
            if !folders.contains(&folder) {
                folders.push(folder);
            }
        }
        for f in &folders {
            sync_folder(f)?;
        }
        Ok(())
    }
}

fn collect_files(root: &Path, rel: &Path, out: &mut Vec<PathBuf>) -> io::Result<()> {
    for entry in std::fs::read_dir(root.join(rel))? {
        let entry = entry?;
        let r = rel.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            collect_files(root, &r, out)?;
        } else {
            out.push(r);
        }
    }
    Ok(())
}
