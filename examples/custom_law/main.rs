//! Bring your own controller: a law of one's own (`bl_smc.rs`, the boundary-layer SMC),
//! registered with quadlab, then quadlab's whole command line, in which it flies like a
//! built-in.
//!
//! ```text
//! cargo run --release --example custom_law -- controllers            # bl-smc listed, with its parameters
//! cargo run --release --example custom_law -- compare scenarios/paper-scenario-1.toml --controllers bl-smc,abftsmc
//! cargo run --release --example custom_law                           # the window: bl-smc in the controller menu
//! cargo run --release --example custom_law -- my-scenario.toml      # the window, on a file whose controller = "bl-smc"
//! ```
//!
//! Everything after `--` is quadlab's command line (`--help` lists it). A scenario file can
//! name the law (`controller = "bl-smc"`, `ghosts = ["bl-smc"]`) and set its parameters per
//! channel, checked against the rules `bl_smc::spec` declares:
//!
//! ```toml
//! [controllers.bl-smc.z]
//! k = 25.0
//! phi = 0.5
//! ```
//!
//! To write your own law: copy this folder, rename the law in `bl_smc.rs` (its `NAME`, its
//! parameters, its `control`), and keep `main` as it is.

mod bl_smc;

use quadlab::sim::control::registry;
use std::process::ExitCode;

fn main() -> ExitCode {
    // Register first: from here on every part of quadlab knows the law by its name. A
    // declaration that breaks its own rules (a default outside its range, a name taken) is
    // refused here, naming the law and the rule.
    if let Err(e) = registry::register(bl_smc::spec()) {
        eprintln!("error: {e}");
        return ExitCode::FAILURE;
    }
    // Then hand over: exactly what the `quadlab` binary does (arguments, logging, exit status).
    quadlab::cli::main()
}
