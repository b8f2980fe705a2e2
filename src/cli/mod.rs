//! The binary's pieces: the clap definitions ([`args`]), how a command fails ([`failure`]),
//! and one function per command ([`commands`]: those that print text; [`pictures`]: those
//! that draw).

pub mod args;
pub mod commands;
pub mod failure;
#[cfg(not(feature = "gui"))]
pub mod no_gui;
#[cfg(feature = "gui")]
pub mod pictures;
pub mod values;
