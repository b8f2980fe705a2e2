//! quadlab as a library: load a scenario, fly it, read the report and the samples.
//!
//! ```text
//! cargo run --release --example simulate                       # paper scenario 1, 60 s
//! cargo run --release --example simulate -- scenarios/hover.toml 5
//! cargo run --example simulate --no-default-features          # the library without the GPU
//! ```
//!
//! The first argument is a scenario file (default: `scenarios/paper-scenario-1.toml`), the
//! second an optional run length in seconds. Everything used here is in the library without
//! the `gui` feature.

use std::path::PathBuf;

use quadlab::batch::{Overrides, compare};
use quadlab::files::load_scenario;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::simulator::Sim;

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let path = args.next().map_or_else(|| PathBuf::from("scenarios/paper-scenario-1.toml"), PathBuf::from);
    let duration_s = args.next().map(|d| d.parse::<f64>()).transpose()?;

    // Load and validate the file (its errors name file, line, column, field and rule), then
    // shorten it the way `--duration` does: the rules are checked again.
    let mut scenario = load_scenario(&path)?;
    Overrides { duration_s, ..Overrides::default() }.apply(&mut scenario)?;
    println!(
        "{}: {} mode, {} site, {} fault(s), T = {} s, h = {} s",
        scenario.name,
        scenario.mode.name(),
        scenario.site.name(),
        scenario.faults.len(),
        scenario.duration_s,
        scenario.h_s
    );

    // Fly the scenario's controller. `run` hands every control step's sample to the closure:
    // keep the worst altitude error and one sample a second.
    let mut sim = Sim::new(&scenario, scenario.controller)?;
    let mut worst_z_m = 0.0_f64;
    let mut every_second = Vec::new();
    let report = sim.run(|s| {
        worst_z_m = worst_z_m.max(s.errors().z.abs());
        if every_second.last().is_none_or(|t: &f64| s.t_s - t >= 1.0 - 1e-9) {
            every_second.push(s.t_s);
            println!(
                "  t = {:5.2} s  z = {:+.4} m  (ref {:+.4})  u_z = {:8.4} N  rotors = {:?}",
                s.t_s,
                s.state.position_m.z,
                s.reference.z.value,
                s.u_cmd.z,
                s.rotor_speed_radps.map(|w| w.round())
            );
        }
    });

    // The report: the indices, chattering, and whether control was kept.
    println!("{}: {} steps, {} s flown", report.controller.name(), report.steps, report.flown_s);
    match report.lost_control {
        Some(l) => println!("  lost control at {:.3} s: {}", l.t_fail_s, l.reason),
        None => println!("  kept control"),
    }
    let z = report.indices.z;
    println!("  z: IAE = {:.5}, ISE = {:.6}, ITAE = {:.4}; worst |e_z| = {worst_z_m:.4} m", z.iae, z.ise, z.itae);
    println!("  TV(u_z) per second = {:.4} N/s", report.chattering.tv_u_per_s.z);

    // Several controllers on the same scenario, in parallel, as `quadlab compare` flies them.
    for outcome in compare(&scenario, &[ControllerKind::Abftsmc, ControllerKind::Pid])? {
        let r = outcome.report;
        println!("  {:<8} IAE(z) = {:.5}  ({:.2} s wall)", r.controller.name(), r.indices.z.iae, outcome.wall_s);
    }
    Ok(())
}
