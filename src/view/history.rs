//! The plots' history (issue 6): a bounded, decimated record of one vehicle's flight, min/max
//! envelopes per 2 ms bucket, so chattering stays visible however far one zooms out. The
//! full-rate samples are not kept here (see [`super::spectrum::FullRate`]): the indices come from
//! the simulation's own accumulators.

use std::collections::VecDeque;

use crate::sim::telemetry::Sample;

/// Width of one history bucket (s).
pub const BUCKET_S: f64 = 0.002;
/// Buckets kept: 5 minutes of flight.
pub const CAPACITY: usize = 150_000;
/// Points drawn per series at most.
pub const MAX_POINTS: usize = 800;

/// min and max of one signal over a bucket.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// The least value.
    pub lo: f32,
    /// The greatest value.
    pub hi: f32,
}

impl Range {
    fn of(v: f64) -> Range {
        Range { lo: v as f32, hi: v as f32 }
    }

    fn add(&mut self, v: f64) {
        self.lo = self.lo.min(v as f32);
        self.hi = self.hi.max(v as f32);
    }
}

/// One bucket of the history.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bucket {
    /// Its number: it holds [index, index + 1) × [`BUCKET_S`].
    pub index: i64,
    /// The time of its first sample (s).
    pub t_s: f64,
    /// The sliding variables δ per channel (z, φ, θ, ψ).
    pub delta: [Range; 4],
    /// The adaptive gain per channel at the bucket's first sample.
    pub gain: [f32; 4],
    /// The virtual inputs u per channel.
    pub u: [Range; 4],
    /// The rotor speeds Ω per rotor (rad/s).
    pub omega: [Range; 4],
    /// x, y, z (m), φ, θ, ψ (rad) flown.
    pub y: [f32; 6],
    /// The same, desired.
    pub r: [f32; 6],
    /// The channels' error rates ė (z, φ, θ, ψ), for the phase portraits.
    pub e_dot: [f32; 4],
    /// The actuators' effectiveness.
    pub l: [f32; 4],
}

/// The plots' history.
#[derive(Clone, Debug, Default)]
pub struct PlotHistory {
    buckets: VecDeque<Bucket>,
    evicted: u64,
    /// Edits marked on the time axis (issue 16, item 2): (time, what), oldest first.
    edits: VecDeque<(f64, String)>,
    /// The time the windows end at, instead of the latest sample's: a frozen history
    /// (issue 17) follows the live run's clock, so that both show the same span.
    end_override_s: Option<f64>,
}

impl PlotHistory {
    /// Take in one sample.
    pub fn push(&mut self, s: &Sample) {
        let ch = s.channels.to_array();
        let u = s.u_cmd.to_array();
        // Bucket k holds [k, k + 1) × BUCKET_S (the small offset absorbs t = k h round-off).
        let index = (s.t_s / BUCKET_S + 1e-6).floor() as i64;
        let same = self.buckets.back().is_some_and(|b| b.index == index);
        if same {
            if let Some(b) = self.buckets.back_mut() {
                for j in 0..4 {
                    b.delta[j].add(ch[j].surface.unwrap_or(0.0));
                    b.u[j].add(u[j]);
                    b.omega[j].add(s.rotor_speed_radps[j]);
                }
            }
            return;
        }
        if self.buckets.len() == CAPACITY {
            self.buckets.pop_front();
            self.evicted += 1;
            let t_first = self.buckets.front().map_or(f64::NEG_INFINITY, |b| b.t_s);
            while self.edits.front().is_some_and(|(t, _)| *t < t_first) {
                self.edits.pop_front();
            }
        }
        let x = &s.state;
        let r = &s.reference;
        self.buckets.push_back(Bucket {
            index,
            t_s: s.t_s,
            delta: std::array::from_fn(|j| Range::of(ch[j].surface.unwrap_or(0.0))),
            gain: std::array::from_fn(|j| ch[j].gain.unwrap_or(0.0) as f32),
            u: std::array::from_fn(|j| Range::of(u[j])),
            omega: std::array::from_fn(|j| Range::of(s.rotor_speed_radps[j])),
            y: [x.position_m.x, x.position_m.y, x.position_m.z, x.euler_rad.x, x.euler_rad.y, x.euler_rad.z]
                .map(|v| v as f32),
            r: [r.x.value, r.y.value, r.z.value, r.phi.value, r.theta.value, r.psi.value].map(|v| v as f32),
            e_dot: [
                x.velocity_mps.z - r.z.rate,
                x.euler_rate_radps.x - r.phi.rate,
                x.euler_rate_radps.y - r.theta.rate,
                x.euler_rate_radps.z - r.psi.rate,
            ]
            .map(|v| v as f32),
            l: s.effectiveness.map(|v| v as f32),
        });
    }

    /// Forget everything (on reset).
    pub fn clear(&mut self) {
        self.buckets.clear();
        self.evicted = 0;
        self.edits.clear();
    }

    /// Mark an edit (`what`: "gains edited", "controller abftsmc-sign") at the latest sample's
    /// time, where the plots draw it as a vertical line beside the fault onsets.
    pub fn mark_edit(&mut self, what: String) {
        let t = self.buckets.back().map_or(0.0, |b| b.t_s);
        self.edits.push_back((t, what));
    }

    /// End the windows at `t_s` rather than at the latest sample (`None`: at the latest sample).
    pub fn align_end(&mut self, t_s: Option<f64>) {
        self.end_override_s = t_s;
    }

    /// Mark an edit at `t_s` (a jump's replayed edits, before their samples arrive).
    pub fn mark_edit_at(&mut self, t_s: f64, what: String) {
        self.edits.push_back((t_s, what));
    }

    /// The edits marked in the window of the latest `seconds` (all for `None`).
    pub fn edit_marks(&self, seconds: Option<f64>) -> Vec<(f64, &str)> {
        let t0 = self.window(seconds).next().map_or(f64::INFINITY, |b| b.t_s);
        self.edits.iter().filter(|(t, _)| *t >= t0).map(|(t, w)| (*t, w.as_str())).collect()
    }

    /// Buckets held and buckets evicted.
    pub fn len(&self) -> (usize, u64) {
        (self.buckets.len(), self.evicted)
    }

    /// Whether nothing is held.
    pub fn is_empty(&self) -> bool {
        self.buckets.is_empty()
    }

    /// The buckets of the latest `seconds` (all of them for `None`).
    pub fn window(&self, seconds: Option<f64>) -> impl Iterator<Item = &Bucket> + Clone {
        let t_end = self.end_override_s.unwrap_or_else(|| self.buckets.back().map_or(0.0, |b| b.t_s));
        let t0 = seconds.map_or(f64::NEG_INFINITY, |w| t_end - w);
        let start = self.buckets.partition_point(|b| b.t_s < t0);
        self.buckets.range(start..)
    }

    /// An envelope series (min, then max, per merged bucket) of `f` in the window.
    pub fn envelope(&self, seconds: Option<f64>, f: impl Fn(&Bucket) -> Range) -> Vec<[f64; 2]> {
        let n = self.window(seconds).count();
        let merge = n.div_ceil(MAX_POINTS / 2).max(1);
        let mut out = Vec::with_capacity(2 * n / merge + 2);
        let mut acc: Option<(f64, Range)> = None;
        for (k, b) in self.window(seconds).enumerate() {
            let r = f(b);
            acc = Some(match acc {
                None => (b.t_s, r),
                Some((t, mut a)) => {
                    a.lo = a.lo.min(r.lo);
                    a.hi = a.hi.max(r.hi);
                    (t, a)
                }
            });
            if (k + 1) % merge == 0
                && let Some((t, a)) = acc.take()
            {
                out.push([t, f64::from(a.lo)]);
                out.push([t, f64::from(a.hi)]);
            }
        }
        if let Some((t, a)) = acc {
            out.push([t, f64::from(a.lo)]);
            out.push([t, f64::from(a.hi)]);
        }
        out
    }

    /// A plain series of `f` in the window, every `merge`-th bucket.
    pub fn series(&self, seconds: Option<f64>, f: impl Fn(&Bucket) -> f32) -> Vec<[f64; 2]> {
        let n = self.window(seconds).count();
        let merge = n.div_ceil(MAX_POINTS).max(1);
        self.window(seconds).step_by(merge).map(|b| [b.t_s, f64::from(f(b))]).collect()
    }

    /// The phase portrait (e, ė) of channel `j` (z, φ, θ, ψ) in the window, every `merge`-th
    /// bucket.
    pub fn portrait(&self, seconds: Option<f64>, j: usize) -> Vec<[f64; 2]> {
        let n = self.window(seconds).count();
        let merge = n.div_ceil(MAX_POINTS * 2).max(1);
        self.window(seconds)
            .step_by(merge)
            .map(|b| [f64::from(b.y[2 + j] - b.r[2 + j]), f64::from(b.e_dot[j])])
            .collect()
    }

    /// Fault onsets in the window: an actuator's effectiveness dropping below 1 after at least
    /// 0.2 s at 1 (an intermittent |sin| fault touches 1 for an instant each cycle; those are
    /// not new onsets).
    pub fn fault_onsets(&self, seconds: Option<f64>) -> Vec<f64> {
        const HEALTHY_FOR_S: f64 = 0.2;
        let mut out = Vec::new();
        let t_first = self.buckets.front().map_or(0.0, |b| b.t_s);
        // Since when each actuator has been healthy (None: faulty now).
        let mut healthy_since: [Option<f64>; 4] = [Some(t_first - HEALTHY_FOR_S); 4];
        let t_window = self.window(seconds).next().map_or(f64::INFINITY, |b| b.t_s);
        for b in self.buckets.iter() {
            for j in 0..4 {
                let healthy = b.l[j] >= 0.9999;
                match (healthy, healthy_since[j]) {
                    (true, None) => healthy_since[j] = Some(b.t_s),
                    (false, Some(since)) => {
                        if b.t_s - since >= HEALTHY_FOR_S && b.t_s >= t_window {
                            out.push(b.t_s);
                        }
                        healthy_since[j] = None;
                    }
                    _ => {}
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::control::ControllerKind;
    use crate::sim::scenario::builtin_default;
    use crate::sim::simulator::Sim;

    #[test]
    fn an_edit_is_marked_at_the_latest_sample_and_kept_while_its_time_is_in_the_window() {
        let s = builtin_default().unwrap_or_else(|e| panic!("{e}"));
        let mut sim = Sim::new(&s, ControllerKind::Abftsmc).unwrap_or_else(|e| panic!("{e}"));
        let mut h = PlotHistory::default();
        for _ in 0..20_000 {
            let Some(x) = sim.step() else { break };
            h.push(&x);
        }
        h.mark_edit("gains edited".into());
        let marks = h.edit_marks(None);
        assert_eq!(marks.len(), 1);
        assert!((marks[0].0 - 2.0).abs() < 0.05, "{marks:?}");
        assert_eq!(marks[0].1, "gains edited");
        for _ in 0..20_000 {
            let Some(x) = sim.step() else { break };
            h.push(&x);
        }
        assert_eq!(h.edit_marks(Some(1.0)), [], "2 s ago is outside the last second");
        assert_eq!(h.edit_marks(Some(3.0)).len(), 1);
        h.clear();
        assert!(h.edit_marks(None).is_empty());
    }

    #[test]
    fn the_envelope_keeps_every_extreme_however_far_it_merges() {
        let s = builtin_default().unwrap_or_else(|e| panic!("{e}"));
        let mut sim = Sim::new(&s, ControllerKind::AbftsmcSign).unwrap_or_else(|e| panic!("{e}"));
        let mut h = PlotHistory::default();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for _ in 0..100_000 {
            let Some(x) = sim.step() else { break };
            let d = x.channels.phi.surface.unwrap_or(0.0);
            lo = lo.min(d);
            hi = hi.max(d);
            h.push(&x);
        }
        let e = h.envelope(None, |b| b.delta[1]);
        assert!(e.len() <= MAX_POINTS + 4, "{} points", e.len());
        let (elo, ehi) = e.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[1]), b.max(p[1])));
        assert_eq!((elo as f32, ehi as f32), (lo as f32, hi as f32));
        // 10 s at 10 kHz in 2 ms buckets.
        assert_eq!(h.len().0, 5000);
    }
}
