//! A bounded history of samples for the plots: the newest `capacity` samples, older ones
//! dropped and counted.

use std::collections::VecDeque;

use crate::sim::telemetry::Sample;

/// The newest samples, at most `capacity`.
#[derive(Clone, Debug)]
pub struct History {
    samples: VecDeque<Sample>,
    capacity: usize,
    evicted: u64,
}

impl History {
    /// An empty history holding at most `capacity` samples (at least 1).
    pub fn new(capacity: usize) -> History {
        History { samples: VecDeque::with_capacity(capacity.min(1 << 20)), capacity: capacity.max(1), evicted: 0 }
    }

    /// Append samples, evicting the oldest beyond the capacity.
    pub fn extend(&mut self, batch: impl IntoIterator<Item = Sample>) {
        for s in batch {
            if self.samples.len() == self.capacity {
                self.samples.pop_front();
                self.evicted += 1;
            }
            self.samples.push_back(s);
        }
    }

    /// The samples, oldest first.
    pub fn samples(&self) -> &VecDeque<Sample> {
        &self.samples
    }

    /// How many samples were evicted to stay within the capacity.
    pub fn evicted(&self) -> u64 {
        self.evicted
    }

    /// Forget everything (on reset).
    pub fn clear(&mut self) {
        self.samples.clear();
        self.evicted = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_newest_and_counts_the_rest() {
        let mut h = History::new(3);
        let s = |t: f64| Sample { t_s: t, ..sample() };
        h.extend((0..5).map(|k| s(k as f64)));
        assert_eq!(h.samples().iter().map(|s| s.t_s).collect::<Vec<_>>(), vec![2.0, 3.0, 4.0]);
        assert_eq!(h.evicted(), 2);
    }

    fn sample() -> Sample {
        use crate::sim::control::ControllerKind;
        use crate::sim::scenario::builtin_default;
        use crate::sim::simulator::Sim;
        let s = builtin_default().unwrap_or_else(|e| panic!("{e}"));
        Sim::new(&s, ControllerKind::Abftsmc)
            .unwrap_or_else(|e| panic!("{e}"))
            .step()
            .unwrap_or_else(|| panic!("a step"))
    }
}
