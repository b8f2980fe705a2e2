//! The spectrum view's claim (issue 6): sign switching shows as high-frequency energy in u that
//! tanh removes, on the same flight.
#![cfg(feature = "gui")] // the view model's spectrum: only with the `gui` feature
#![allow(clippy::unwrap_used)]

mod common;

use common::paper;
use quadlab::sim::control::ControllerKind;
use quadlab::sim::faults::FaultSite;
use quadlab::sim::scenario::Mode;
use quadlab::sim::simulator::Sim;
use quadlab::view::spectrum::{FULL_RATE_SAMPLES, FullRate};

/// Power of u_z above 500 Hz in the latest 1.6 s of a 25 s flight (after the fault at 20 s).
fn hf_power(kind: ControllerKind, site: FaultSite) -> f64 {
    let mut s = paper(1, Mode::Position, site);
    s.duration_s = 25.0;
    let mut sim = Sim::new(&s, kind).unwrap();
    let mut full = FullRate::default();
    sim.run(|x| full.push(x, s.h_s));
    assert_eq!(full.len(), FULL_RATE_SAMPLES);
    let (u, _) = full.spectra();
    let df = u[0][1][0] - u[0][0][0];
    u[0].iter().filter(|p| p[0] > 500.0).map(|p| p[1] * df).sum()
}

#[test]
fn sign_switching_puts_high_frequency_energy_in_u_that_tanh_removes() {
    for site in [FaultSite::Channel, FaultSite::Rotor] {
        let (sign, tanh) = (hf_power(ControllerKind::AbftsmcSign, site), hf_power(ControllerKind::Abftsmc, site));
        eprintln!("{site:?}: u_z power above 500 Hz: sign {sign:.3e}, tanh {tanh:.3e}, ratio {:.3e}", sign / tanh);
        assert!(sign > 100.0 * tanh, "{site:?}: sign {sign:e} against tanh {tanh:e}");
    }
}
