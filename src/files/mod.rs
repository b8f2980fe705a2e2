//! quadlab's file I/O, in one room: [`read`](mod@read) brings scenario files and session logs
//! in (size limit, UTF-8, then the scenario rules), [`write`](mod@write) is the one way an
//! output file goes out (atomically, never half-written). The rooms above (`batch`, `headless`,
//! `reproduce`, `app`, the command line) read and write through it; `sim` parses text and never
//! touches the disk, and `ui` never reads files (the load panel asks the app to).

pub mod read;
pub mod write;

pub use read::{LoadError, load_gain_set, load_scenario, load_session, read_text};
pub use write::{AtomicFile, StagingDir, write_atomic};
