//! The run report's per-channel figures agree with the telemetry they summarise.

mod common;

use common::scenario;
use quadlab::sim::channels::{Channel, Channels};
use quadlab::sim::control::ControllerKind;
use quadlab::sim::simulator::Sim;

#[test]
fn final_and_max_gains_are_those_the_samples_carried() {
    let mut s = scenario("paper-scenario-1.toml");
    s.duration_s = 21.0; // past the fault at 20 s
    for k in ControllerKind::ALL {
        let mut last: Channels<Option<f64>> = Channels::default();
        let mut max: Channels<Option<f64>> = Channels::default();
        let r = Sim::new(&s, k).unwrap().run(|x| {
            for c in Channel::ALL {
                if let Some(g) = x.channels.get(c).gain {
                    *last.get_mut(c) = Some(g);
                    let m = max.get_mut(c);
                    *m = Some(m.map_or(g, |old: f64| old.max(g)));
                }
            }
        });
        assert_eq!(r.final_gain, last, "{k}");
        assert_eq!(r.max_gain, max, "{k}");
        let adaptive = k.has_barrier() || k == ControllerKind::Asmc;
        assert_eq!(r.max_gain.z.is_some(), adaptive, "{k}");
    }
}
