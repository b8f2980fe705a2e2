//! Chattering made visible (issue 6): the spectrum of the inputs u and of the rotor speeds over
//! the latest samples at the full control rate, where sign switching shows as high-frequency
//! energy that tanh removes.

use std::collections::VecDeque;
use std::sync::Arc;

use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

use crate::sim::telemetry::Sample;

/// Samples kept at the full rate: 2^14, 1.6 s at h = 1e-4 s.
pub const FULL_RATE_SAMPLES: usize = 1 << 14;
/// Welch segment length (samples): 0.4 s at 10 kHz, a 2.4 Hz resolution.
pub const SEGMENT: usize = 1 << 12;

/// The latest samples of u (4 channels) and Ω (4 rotors) at the control rate.
#[derive(Clone, Debug, Default)]
pub struct FullRate {
    /// Sample step (s) of the samples held (the scenario's h).
    h_s: f64,
    u: [VecDeque<f64>; 4],
    omega: [VecDeque<f64>; 4],
    pushed: u64,
    /// The last spectra and the push count they were made at (recomputed every
    /// [`RECOMPUTE_EVERY`] samples: a frame must not pay for eight FFT sets).
    cache: std::cell::RefCell<Option<(u64, Spectra)>>,
}

/// The spectra of u per channel and of Ω per rotor.
pub type Spectra = ([Vec<[f64; 2]>; 4], [Vec<[f64; 2]>; 4]);

/// New samples between two spectra: 0.2 s at h = 1e-4 s.
pub const RECOMPUTE_EVERY: u64 = 2000;

impl FullRate {
    /// Take in one sample (the oldest goes once [`FULL_RATE_SAMPLES`] are held).
    pub fn push(&mut self, s: &Sample, h_s: f64) {
        self.h_s = h_s;
        self.pushed += 1;
        let u = s.u_cmd.to_array();
        for j in 0..4 {
            for (q, v) in [(&mut self.u[j], u[j]), (&mut self.omega[j], s.rotor_speed_radps[j])] {
                if q.len() == FULL_RATE_SAMPLES {
                    q.pop_front();
                }
                q.push_back(v);
            }
        }
    }

    /// Forget everything (reset, load).
    pub fn clear(&mut self) {
        self.u.iter_mut().chain(self.omega.iter_mut()).for_each(VecDeque::clear);
        self.cache.replace(None);
    }

    /// Samples held.
    pub fn len(&self) -> usize {
        self.u[0].len()
    }

    /// Whether nothing is held.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The power spectra of u per channel and of Ω per rotor: `(f_hz, power)` points, DC left
    /// out; empty until a segment's worth of samples is held.
    pub fn spectra(&self) -> Spectra {
        if let Some((at, s)) = &*self.cache.borrow()
            && self.pushed < at + RECOMPUTE_EVERY
        {
            return s.clone();
        }
        let s = self.compute();
        self.cache.replace(Some((self.pushed, s.clone())));
        s
    }

    fn compute(&self) -> Spectra {
        let fs = if self.h_s > 0.0 { 1.0 / self.h_s } else { 0.0 };
        let spec = |q: &VecDeque<f64>| {
            let x: Vec<f64> = q.iter().copied().collect();
            welch(&x, fs, SEGMENT)
        };
        (std::array::from_fn(|j| spec(&self.u[j])), std::array::from_fn(|j| spec(&self.omega[j])))
    }
}

/// Welch's power spectrum of `x` sampled at `fs_hz`: Hann-windowed segments of `segment`
/// samples (a power of two), half overlapping and aligned to the newest sample, each with its
/// own mean removed, averaged. Returns
/// `(f_hz, power)` for the bins 1 ..= segment/2, or nothing for fewer than `segment` samples.
pub fn welch(x: &[f64], fs_hz: f64, segment: usize) -> Vec<[f64; 2]> {
    if segment < 4 || x.len() < segment || !(fs_hz.is_finite() && fs_hz > 0.0) {
        return Vec::new();
    }
    let window: Vec<f64> =
        (0..segment).map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / segment as f64).cos()).collect();
    let norm = window.iter().map(|w| w * w).sum::<f64>() * fs_hz;
    let fft: Arc<dyn rustfft::Fft<f64>> = FftPlanner::new().plan_fft_forward(segment);
    let mut power = vec![0.0; segment / 2 + 1];
    let mut buf = vec![Complex::new(0.0, 0.0); segment];
    let mut count = 0usize;
    // Segments end at the newest sample (a partly filled record drops its oldest samples).
    let mut start = (x.len() - segment) % (segment / 2);
    while start + segment <= x.len() {
        // Each segment's own mean goes (a step in Ω does not leak into the low bins).
        let seg = &x[start..start + segment];
        let mean = seg.iter().sum::<f64>() / segment as f64;
        for (i, b) in buf.iter_mut().enumerate() {
            *b = Complex::new((seg[i] - mean) * window[i], 0.0);
        }
        fft.process(&mut buf);
        for (k, p) in power.iter_mut().enumerate() {
            *p += buf[k].norm_sqr();
        }
        count += 1;
        start += segment / 2;
    }
    let df = fs_hz / segment as f64;
    (1..=segment / 2)
        .map(|k| {
            // One-sided density: the bins between DC and Nyquist count twice.
            let two = if k == segment / 2 { 1.0 } else { 2.0 };
            [k as f64 * df, two * power[k] / (count as f64 * norm)]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sinusoid_peaks_at_its_frequency() {
        let fs = 10_000.0;
        for f0 in [7.0, 37.0, 1234.0] {
            let x: Vec<f64> = (0..16_384).map(|k| 0.3 + (std::f64::consts::TAU * f0 * k as f64 / fs).sin()).collect();
            let s = welch(&x, fs, 4096);
            let peak = s.iter().max_by(|a, b| a[1].total_cmp(&b[1])).map_or(0.0, |p| p[0]);
            let df = fs / 4096.0;
            assert!((peak - f0).abs() <= df, "{f0} Hz: peak at {peak} Hz");
        }
    }

    #[test]
    fn the_spectrum_integrates_to_the_variance() {
        // Parseval: ∫ S df ≈ var(x) = 1/2 for a unit sinusoid (Hann's leakage is counted in).
        let fs = 1000.0;
        let x: Vec<f64> = (0..8192).map(|k| (std::f64::consts::TAU * 50.0 * k as f64 / fs).sin()).collect();
        let s = welch(&x, fs, 1024);
        let df = fs / 1024.0;
        let total: f64 = s.iter().map(|p| p[1] * df).sum();
        assert!((total - 0.5).abs() < 0.01, "{total}");
    }

    #[test]
    fn too_few_samples_give_nothing() {
        assert!(welch(&[1.0; 100], 1000.0, 256).is_empty());
    }
}
