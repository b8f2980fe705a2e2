//! Performance and chattering indices (spec §6, §12.2, §12.7–§12.9).
//!
//! IAE, ISE, ITAE by the trapezoidal rule on the samples `t_0 … t_N`; TV(u), TV(Ω) and the
//! 10 Hz high-pass RMS on the control samples `t_0 … t_{N−1}`.
//!
//! Every accumulator saturates at `f64::MAX` (issue 11): a run may be finite in every state and
//! input and still square or sum its way past the largest double (an input of 1e160 N squared),
//! and an index must stay a number, never infinity or NaN (which JSON prints as `null`). An index
//! that reads `f64::MAX` (1.7976931348623157e308) means "at least that": the run has long lost
//! every meaning a number could give it. The scenario bounds ([`super::scenario::bounds`]) keep
//! such runs rare; saturation keeps the report honest when one happens anyway.

use super::channels::{Channel, Channels, Output, Outputs};
use serde::Serialize;
use std::f64::consts::PI;

/// High-pass corner of HF-RMS (Hz), spec §6.
pub const HF_CORNER_HZ: f64 = 10.0;
/// Start of the second HF-RMS window (s), spec §6.
pub const HF_LATE_WINDOW_S: f64 = 5.0;

/// `x`, or `f64::MAX` where `x` is above it, infinite or NaN: what every accumulator here adds
/// and reports, so that none reaches a non-finite value.
#[inline]
pub fn saturate(x: f64) -> f64 {
    if x <= f64::MAX { x } else { f64::MAX }
}

/// Integral error indices of one output.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ErrorIndices {
    /// ∫|e| dt.
    pub iae: f64,
    /// ∫e² dt.
    pub ise: f64,
    /// ∫t|e| dt (absolute time, also in the post-fault window, spec §12.8).
    pub itae: f64,
}

/// Trapezoidal accumulation of the three indices for six outputs on a uniform grid.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct IndexIntegrator {
    prev: Option<(f64, Outputs<f64>)>,
    sums: Outputs<ErrorIndices>,
}

impl IndexIntegrator {
    /// Adds the sample `e` at `t_s`; `dt_s` is the grid step to the previous sample.
    #[inline]
    pub fn add(&mut self, t_s: f64, dt_s: f64, e: &Outputs<f64>) {
        if let Some((t0, e0)) = &self.prev {
            let half = 0.5 * dt_s;
            for o in Output::ALL {
                let (a, b) = (*e0.get(o), *e.get(o));
                let s = self.sums.get_mut(o);
                s.iae = saturate(s.iae + half * (a.abs() + b.abs()));
                s.ise = saturate(s.ise + half * (a * a + b * b));
                s.itae = saturate(s.itae + half * (t0 * a.abs() + t_s * b.abs()));
            }
        }
        self.prev = Some((t_s, *e));
    }

    /// The indices so far (zero with fewer than two samples).
    pub fn indices(&self) -> Outputs<ErrorIndices> {
        self.sums
    }
}

/// First-order high-pass `y_k = a (y_{k−1} + u_k − u_{k−1})`, `y_0 = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct HighPass {
    a: f64,
    y: f64,
    u_prev: Option<f64>,
}

impl HighPass {
    fn new(h_s: f64) -> Self {
        let tau = 1.0 / (2.0 * PI * HF_CORNER_HZ);
        HighPass { a: tau / (tau + h_s), y: 0.0, u_prev: None }
    }

    #[inline]
    fn push(&mut self, u: f64) -> f64 {
        if let Some(p) = self.u_prev {
            self.y = self.a * (self.y + u - p);
        }
        self.u_prev = Some(u);
        self.y
    }
}

/// Mean-square accumulator over a window of samples.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct MeanSquare {
    sum: f64,
    count: u64,
}

impl MeanSquare {
    fn rms(&self) -> f64 {
        if self.count == 0 { 0.0 } else { (self.sum / self.count as f64).sqrt() }
    }
}

/// Chattering figures of one run (spec §6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Chattering {
    /// TV(u_i) = Σ|u_i(t_{k+1}) − u_i(t_k)| (N or N m).
    pub tv_u: Channels<f64>,
    /// TV(u_i) per second of flight.
    pub tv_u_per_s: Channels<f64>,
    /// TV(Ω) = Σ_k Σ_j |Ω_j(t_{k+1}) − Ω_j(t_k)| (rad/s).
    pub tv_omega: f64,
    /// RMS of the 10 Hz high-passed u_i on [t_f, T], or on [5 s, T] when nothing faults.
    pub hf_rms_u: Channels<f64>,
    /// RMS of the 10 Hz high-passed u_i on [5 s, T].
    pub hf_rms_u_from_5s: Channels<f64>,
    /// TV of each channel's sliding variable (δ, σ or s), the paper's visual chattering
    /// measure (Figs. 2, 5; spec §6); 0 for PID, which has none.
    pub tv_surface: Channels<f64>,
}

/// Running indices of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    h_s: f64,
    fault_time_s: Option<f64>,
    whole: IndexIntegrator,
    post_fault: IndexIntegrator,
    u_prev: Option<Channels<f64>>,
    omega_prev: Option<[f64; 4]>,
    tv_u: Channels<f64>,
    tv_omega: f64,
    surface_prev: Option<Channels<f64>>,
    tv_surface: Channels<f64>,
    high_pass: Channels<HighPass>,
    hf_post: Channels<MeanSquare>,
    hf_late: Channels<MeanSquare>,
    max_rotor_speed_radps: f64,
}

impl Metrics {
    /// Empty indices for step `h_s` and post-fault window start `fault_time_s`.
    pub fn new(h_s: f64, fault_time_s: Option<f64>) -> Self {
        Metrics {
            h_s,
            fault_time_s,
            whole: IndexIntegrator::default(),
            post_fault: IndexIntegrator::default(),
            u_prev: None,
            omega_prev: None,
            tv_u: Channels::default(),
            tv_omega: 0.0,
            surface_prev: None,
            tv_surface: Channels::default(),
            high_pass: Channels::from_fn(|_| HighPass::new(h_s)),
            hf_post: Channels::default(),
            hf_late: Channels::default(),
            max_rotor_speed_radps: 0.0,
        }
    }

    /// Accumulates the tracking errors of the sample at `t_s` (spec §12.2: every `t_0 … t_N`).
    #[inline]
    pub fn add_errors(&mut self, t_s: f64, e: &Outputs<f64>) {
        self.whole.add(t_s, self.h_s, e);
        if self.fault_time_s.is_some_and(|tf| t_s >= tf) {
            self.post_fault.add(t_s, self.h_s, e);
        }
    }

    /// Accumulates the control sample at `t_s` (spec §12.2: `t_0 … t_{N−1}`): inputs `u`,
    /// rotor speeds `omega` and the sliding variables `surface` (0 where a law has none).
    #[inline]
    pub fn add_control(&mut self, t_s: f64, u: &Channels<f64>, omega: &[f64; 4], surface: &Channels<f64>) {
        if let Some(p) = &self.surface_prev {
            for c in Channel::ALL {
                let tv = self.tv_surface.get_mut(c);
                *tv = saturate(*tv + (surface.get(c) - p.get(c)).abs());
            }
        }
        self.surface_prev = Some(*surface);
        if let Some(p) = &self.u_prev {
            for c in Channel::ALL {
                let tv = self.tv_u.get_mut(c);
                *tv = saturate(*tv + (u.get(c) - p.get(c)).abs());
            }
        }
        if let Some(p) = &self.omega_prev {
            self.tv_omega = saturate(self.tv_omega + (0..4).map(|j| (omega[j] - p[j]).abs()).sum::<f64>());
        }
        // Without a fault the post-fault window is the late one: accumulated once, below.
        let post = self.fault_time_s.is_some_and(|tf| t_s >= tf);
        let late = t_s >= HF_LATE_WINDOW_S;
        for c in Channel::ALL {
            let y = self.high_pass.get_mut(c).push(*u.get(c));
            if post {
                let m = self.hf_post.get_mut(c);
                m.sum = saturate(m.sum + y * y);
                m.count += 1;
            }
            if late {
                let m = self.hf_late.get_mut(c);
                m.sum = saturate(m.sum + y * y);
                m.count += 1;
            }
        }
        self.max_rotor_speed_radps = omega.iter().fold(self.max_rotor_speed_radps, |m, &w| m.max(w));
        self.u_prev = Some(*u);
        self.omega_prev = Some(*omega);
    }

    /// Whole-run indices.
    pub fn indices(&self) -> Outputs<ErrorIndices> {
        self.whole.indices()
    }

    /// Indices on `[t_f, T]` (zero without a fault).
    pub fn post_fault_indices(&self) -> Outputs<ErrorIndices> {
        self.post_fault.indices()
    }

    /// Chattering figures, per second over `flown_s` (T, or t_fail).
    pub fn chattering(&self, flown_s: f64) -> Chattering {
        let per_s = if flown_s > 0.0 { 1.0 / flown_s } else { 0.0 };
        Chattering {
            tv_u: self.tv_u,
            tv_u_per_s: self.tv_u.map(|v| saturate(v * per_s)),
            tv_omega: self.tv_omega,
            hf_rms_u: if self.fault_time_s.is_some() { &self.hf_post } else { &self.hf_late }.map(MeanSquare::rms),
            hf_rms_u_from_5s: self.hf_late.map(MeanSquare::rms),
            tv_surface: self.tv_surface,
        }
    }

    /// The largest applied rotor speed so far (rad/s).
    pub fn max_rotor_speed_radps(&self) -> f64 {
        self.max_rotor_speed_radps
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn integrate(h: f64, n: usize, f: impl Fn(f64) -> f64) -> ErrorIndices {
        let mut m = IndexIntegrator::default();
        for k in 0..=n {
            let t = k as f64 * h;
            let v = f(t);
            m.add(t, h, &Outputs { x: v, y: v, z: v, phi: v, theta: v, psi: v });
        }
        m.indices().x
    }

    #[test]
    fn unit_error_gives_t_t_and_half_t_squared() {
        let (h, n) = (1e-3, 60_000);
        let i = integrate(h, n, |_| 1.0);
        let t = n as f64 * h;
        assert!((i.iae - t).abs() < 1e-9);
        assert!((i.ise - t).abs() < 1e-9);
        assert!((i.itae - t * t / 2.0).abs() < 1e-6);
    }

    proptest! {
        /// IAE³ ≤ (9/4) ISE ITAE for any error signal the grid resolves (spec §6, §12.16).
        #[test]
        fn iae_cubed_bound(a in proptest::collection::vec(-3.0f64..3.0, 6), w in proptest::collection::vec(0.05f64..3.0, 3)) {
            let f = |t: f64| a[0] + a[1] * (w[0] * t).sin() + a[2] * (w[1] * t + a[3]).cos() + a[4] * (-w[2] * t).exp() + a[5] * t.sin() * 0.1;
            let i = integrate(1e-3, 20_000, f);
            prop_assert!(i.iae.powi(3) <= 2.25 * i.ise * i.itae * (1.0 + 1e-9));
        }
    }

    #[test]
    fn total_variation_and_high_pass_of_a_constant_are_zero() {
        let mut m = Metrics::new(1e-3, Some(1.0));
        for k in 0..10_000 {
            m.add_control(
                k as f64 * 1e-3,
                &Channels { z: 10.0, phi: 0.1, theta: 0.0, psi: 0.0 },
                &[300.0; 4],
                &Channels::default(),
            );
        }
        let c = m.chattering(10.0);
        assert_eq!(c.tv_u, Channels::default());
        assert_eq!(c.tv_omega, 0.0);
        assert_eq!(c.hf_rms_u, Channels::default());
        assert_eq!(m.max_rotor_speed_radps(), 300.0);
    }

    #[test]
    fn total_variation_of_a_square_wave_counts_every_jump() {
        let mut m = Metrics::new(1e-3, None);
        for k in 0..100 {
            let u = if k % 2 == 0 { 1.0 } else { -1.0 };
            m.add_control(
                k as f64 * 1e-3,
                &Channels { z: u, phi: 0.0, theta: 0.0, psi: 0.0 },
                &[0.0; 4],
                &Channels { z: 0.0, phi: u, theta: 0.0, psi: 0.0 },
            );
        }
        assert_eq!(m.chattering(0.1).tv_u.z, 2.0 * 99.0);
        assert_eq!(m.chattering(0.1).tv_surface.phi, 2.0 * 99.0);
    }

    #[test]
    fn high_pass_keeps_fast_and_removes_slow_signals() {
        let rms = |f_hz: f64| {
            let mut m = Metrics::new(1e-4, None);
            for k in 0..200_000 {
                let t = k as f64 * 1e-4;
                let u = (2.0 * PI * f_hz * t).sin();
                m.add_control(t, &Channels { z: u, phi: 0.0, theta: 0.0, psi: 0.0 }, &[0.0; 4], &Channels::default());
            }
            m.chattering(20.0).hf_rms_u.z
        };
        let (slow, fast) = (rms(0.1), rms(200.0));
        assert!(slow < 0.02, "0.1 Hz leaks {slow}");
        assert!((fast - 0.5f64.sqrt()).abs() < 0.01, "200 Hz passes {fast}");
    }

    #[test]
    fn indices_saturate_at_the_largest_double_instead_of_overflowing() {
        // Finite inputs whose squares and differences overflow (issue 11: JSON printed null).
        let mut m = Metrics::new(0.5, Some(0.0));
        for k in 0..6 {
            let big = if k % 2 == 0 { 1e300 } else { -1e300 };
            let u = Channels { z: big * 1e8, phi: f64::MAX, theta: -f64::MAX, psi: big };
            m.add_errors(f64::from(k) * 0.5, &Outputs { x: 1e200, psi: big, ..Outputs::default() });
            m.add_control(f64::from(k) * 0.5, &u, &[1e300, -1e300, 0.0, f64::MAX], &u);
        }
        let c = m.chattering(0.25);
        let numbers = [
            m.indices().x.ise,
            m.indices().psi.itae,
            m.post_fault_indices().psi.ise,
            c.tv_u.phi,
            c.tv_u_per_s.theta,
            c.tv_omega,
            c.hf_rms_u.z,
            c.hf_rms_u_from_5s.phi,
            c.tv_surface.psi,
        ];
        for v in numbers.into_iter().chain(c.tv_u_per_s.to_array()).chain(c.hf_rms_u.to_array()) {
            assert!(v.is_finite(), "{v} in {c:?}");
        }
        assert_eq!(m.indices().x.ise, f64::MAX);
        assert_eq!(saturate(f64::NAN), f64::MAX);
        assert_eq!(saturate(-3.0), -3.0);
    }

    #[test]
    fn post_fault_window_starts_at_the_fault() {
        let mut m = Metrics::new(0.5, Some(1.0));
        for k in 0..=4 {
            let t = f64::from(k) * 0.5;
            m.add_errors(t, &Outputs { x: 1.0, ..Outputs::default() });
        }
        assert_eq!(m.indices().x.iae, 2.0);
        assert_eq!(m.post_fault_indices().x.iae, 1.0);
        assert_eq!(m.post_fault_indices().x.itae, 0.5 * 0.5 * (1.0 + 1.5) + 0.5 * 0.5 * (1.5 + 2.0));
    }
}
