//! The shared outer position loop and the attitude command filter of `position` mode
//! (spec §5.3, [R-16], §12.10, §12.11).

use super::channels::Channel;
use super::control::gains::ControllerGains;
use super::control::{ChannelLaw, ControllerKind};
use super::reference::RefPoint;
use super::state::State;
use super::trig::SinCos;

/// Lower bound on `g + z̈_d` in the thrust-direction inversion, as a fraction of g.
pub const MIN_VERTICAL_ACCEL_G: f64 = 0.1;

/// Which law makes the horizontal accelerations a_x, a_y (spec §5.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OuterLaw {
    /// The shared PID loop, the same for every inner-loop method (default: the comparison then
    /// isolates the inner loop).
    Pid,
    /// Option `outer = same_method`: x and y flown by the method's own law with `F = 0, G = 1`
    /// and the z-channel gains (spec §5.3: not validated, time-scale separation not guaranteed).
    SameMethod,
}

/// Gains of the outer x/y loop (spec §5.3 defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OuterLoopGains {
    /// The law of the loop; the gains below other than the two limits serve `Pid` only.
    pub law: OuterLaw,
    /// k_p (1/s²), positive.
    pub kp: f64,
    /// k_d (1/s), positive.
    pub kd: f64,
    /// k_i (1/s³), ≥ 0.
    pub ki: f64,
    /// Horizontal acceleration limit a_max (m/s²), positive.
    pub a_max_mps2: f64,
    /// Attitude command limit (rad), in (0, 1.5).
    pub ang_max_rad: f64,
}

impl Default for OuterLoopGains {
    fn default() -> Self {
        OuterLoopGains { law: OuterLaw::Pid, kp: 1.0, kd: 2.0, ki: 0.2, a_max_mps2: 5.0, ang_max_rad: 0.6 }
    }
}

/// The critically damped second-order command filter (spec §5.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CommandFilterGains {
    /// Natural frequency ω_c (rad/s), positive.
    pub omega_radps: f64,
    /// Damping ratio ζ_c, positive.
    pub damping: f64,
}

impl Default for CommandFilterGains {
    fn default() -> Self {
        CommandFilterGains { omega_radps: 10.0, damping: 1.0 }
    }
}

/// What the outer loop asks of the attitude at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeCommand {
    /// φ_raw (rad), before the filter.
    pub phi_raw_rad: f64,
    /// θ_raw (rad), before the filter.
    pub theta_raw_rad: f64,
    /// x error used for the integrator (m).
    pub e_x_m: f64,
    /// y error used for the integrator (m).
    pub e_y_m: f64,
}

/// The outer loop: the PID with its integrators, or the inner method's own law on x and y.
#[derive(Clone, Debug, PartialEq)]
pub struct OuterLoop {
    gains: OuterLoopGains,
    int_x: f64,
    int_y: f64,
    same_method: Option<[ChannelLaw; 2]>,
}

impl OuterLoop {
    /// A loop at its initial state. With [`OuterLaw::SameMethod`] it flies `kind`'s law with the
    /// z-channel gains of `controller_gains` on x and on y.
    pub fn new(gains: OuterLoopGains, kind: ControllerKind, controller_gains: &ControllerGains) -> Self {
        let same_method = (gains.law == OuterLaw::SameMethod)
            .then(|| [0, 1].map(|_| ChannelLaw::new(kind, Channel::Z, controller_gains)));
        OuterLoop { gains, int_x: 0.0, int_y: 0.0, same_method }
    }

    /// The attitude command at `t_s` of state `x` tracking `(x_d, y_d)` with measured yaw, gravity
    /// `g` and `z̈_d`; `yaw` holds sin ψ and cos ψ of the measured yaw (exact inversion of the
    /// thrust direction `R e3`).
    #[allow(clippy::too_many_arguments)] // the loop's inputs, each a different physical signal
    pub fn command(
        &mut self,
        t_s: f64,
        x: &State,
        yaw: &SinCos,
        xd: &RefPoint,
        yd: &RefPoint,
        zdd: f64,
        gravity_mps2: f64,
    ) -> AttitudeCommand {
        let k = &self.gains;
        let e_x = x.position_m.x - xd.value;
        let e_y = x.position_m.y - yd.value;
        let ed_x = x.velocity_mps.x - xd.rate;
        let ed_y = x.velocity_mps.y - yd.rate;
        let (a_x, a_y) = match &mut self.same_method {
            // u = (−F + r̈ + v)/G with F = 0, G = 1.
            Some([lx, ly]) => (xd.accel + lx.control(t_s, e_x, ed_x).v, yd.accel + ly.control(t_s, e_y, ed_y).v),
            None => (
                xd.accel - k.kd * ed_x - k.kp * e_x - k.ki * self.int_x,
                yd.accel - k.kd * ed_y - k.kp * e_y - k.ki * self.int_y,
            ),
        };
        let a_x = a_x.clamp(-k.a_max_mps2, k.a_max_mps2);
        let a_y = a_y.clamp(-k.a_max_mps2, k.a_max_mps2);
        let (s_psi, c_psi) = (yaw.sin, yaw.cos);
        // The reference's z̈_d (0 for Table 2, as spec §12.11 has it). Asked to fall at nearly g
        // or faster the thrust direction is undefined (N → 0): keep a_z ≥ 0.1 g (quadlab's guard).
        let a_z = (gravity_mps2 + zdd).max(MIN_VERTICAL_ACCEL_G * gravity_mps2);
        let n = (a_x * a_x + a_y * a_y + a_z * a_z).sqrt();
        let phi = ((a_x * s_psi - a_y * c_psi) / n).clamp(-1.0, 1.0).asin();
        let theta = (a_x * c_psi + a_y * s_psi).atan2(a_z);
        AttitudeCommand {
            phi_raw_rad: phi.clamp(-k.ang_max_rad, k.ang_max_rad),
            theta_raw_rad: theta.clamp(-k.ang_max_rad, k.ang_max_rad),
            e_x_m: e_x,
            e_y_m: e_y,
        }
    }

    /// Euler update of the integrators with the errors at `t_k`, clamped to `±a_max / k_i` (or of
    /// the x and y laws' own states).
    pub fn advance(&mut self, h_s: f64, cmd: &AttitudeCommand) {
        if let Some(laws) = &mut self.same_method {
            laws.iter_mut().for_each(|l| l.advance(h_s));
            return;
        }
        let k = &self.gains;
        let limit = if k.ki > 0.0 { k.a_max_mps2 / k.ki } else { f64::INFINITY };
        self.int_x = (self.int_x + h_s * cmd.e_x_m).clamp(-limit, limit);
        self.int_y = (self.int_y + h_s * cmd.e_y_m).clamp(-limit, limit);
    }

    /// The integrator states `(∫e_x, ∫e_y)` (m s).
    pub fn integrators(&self) -> (f64, f64) {
        (self.int_x, self.int_y)
    }
}

/// One axis of the command filter, state `(r, ṙ)` from `(0, 0)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CommandFilter {
    gains: CommandFilterGains,
    r: f64,
    r_dot: f64,
    r_ddot: f64,
}

impl CommandFilter {
    /// A filter at rest at zero.
    pub fn new(gains: CommandFilterGains) -> Self {
        CommandFilter { gains, r: 0.0, r_dot: 0.0, r_ddot: 0.0 }
    }

    /// A filter whose state starts at `(r, ṙ)` (a switch into position mode starts it at the
    /// attitude flown, so that the command does not jump).
    pub fn starting_at(gains: CommandFilterGains, r: f64, r_dot: f64) -> Self {
        CommandFilter { gains, r, r_dot, r_ddot: 0.0 }
    }

    /// The reference `(r, ṙ, r̈)` for this sample, with `r̈ = ω²(raw − r) − 2ζω ṙ` from `raw_k`.
    pub fn sample(&mut self, raw: f64) -> RefPoint {
        let w = self.gains.omega_radps;
        self.r_ddot = w * w * (raw - self.r) - 2.0 * self.gains.damping * w * self.r_dot;
        RefPoint { value: self.r, rate: self.r_dot, accel: self.r_ddot }
    }

    /// `(r, ṙ)` advance together by explicit Euler from the old values (spec §12.10).
    pub fn advance(&mut self, h_s: f64) {
        let r = self.r + h_s * self.r_dot;
        self.r_dot += h_s * self.r_ddot;
        self.r = r;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pid_loop() -> OuterLoop {
        OuterLoop::new(OuterLoopGains::default(), ControllerKind::Abftsmc, &ControllerGains::default())
    }

    #[test]
    fn filter_settles_on_a_constant_command() {
        let mut f = CommandFilter::new(CommandFilterGains::default());
        for _ in 0..20_000 {
            f.sample(0.3);
            f.advance(1e-4);
        }
        let s = f.sample(0.3);
        assert!((s.value - 0.3).abs() < 1e-6 && s.rate.abs() < 1e-5);
    }

    #[test]
    fn level_hover_on_target_asks_for_level_attitude() {
        let mut ol = pid_loop();
        let x = State::default();
        let c = ol.command(0.0, &x, &SinCos::of(0.0), &RefPoint::constant(0.0), &RefPoint::constant(0.0), 0.0, 9.81);
        assert_eq!((c.phi_raw_rad, c.theta_raw_rad), (0.0, 0.0));
    }

    #[test]
    fn forward_error_pitches_forward_and_lateral_error_rolls() {
        let mut ol = pid_loop();
        let x = State::default();
        // Target ahead in +x: pitch positive (R e3 tilts toward +x), no roll.
        let c = ol.command(0.0, &x, &SinCos::of(0.0), &RefPoint::constant(1.0), &RefPoint::constant(0.0), 0.0, 9.81);
        assert!(c.theta_raw_rad > 0.0 && c.phi_raw_rad.abs() < 1e-15);
        // Target in +y: with ψ = 0, R e3's y component is −sφ, so φ must be negative.
        let c = ol.command(0.0, &x, &SinCos::of(0.0), &RefPoint::constant(0.0), &RefPoint::constant(1.0), 0.0, 9.81);
        assert!(c.phi_raw_rad < 0.0 && c.theta_raw_rad.abs() < 1e-15);
        // A reference falling faster than g does not make the inversion singular.
        let c = ol.command(0.0, &x, &SinCos::of(0.0), &RefPoint::constant(0.0), &RefPoint::constant(0.0), -20.0, 9.81);
        assert!(c.phi_raw_rad.is_finite() && c.theta_raw_rad.is_finite());
        // Far away: limited to ang_max.
        let c = ol.command(0.0, &x, &SinCos::of(0.0), &RefPoint::constant(1e3), &RefPoint::constant(0.0), 0.0, 9.81);
        assert!(c.theta_raw_rad <= 0.6);
    }
}
