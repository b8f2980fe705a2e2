//! One closed-loop run: the per-step order of spec §1 and §12.2, lost-control detection
//! (spec §5.2, §12.7) and the run report.

use crate::sim::channels::{Channel, Channels, Outputs};
use crate::sim::control::gains::ControllerGains;
use crate::sim::control::model::{ChannelModel, cancel};
use crate::sim::control::{Controller, ControllerKind};
use crate::sim::disturbance::Disturbance;
use crate::sim::faults::{Fault, FaultSite, effectiveness};
use crate::sim::metrics::Metrics;
use crate::sim::mixer::{Mixer, residual_speed};
use crate::sim::outer_loop::{CommandFilter, OuterLoop};
use crate::sim::plant::{Plant, actuate, euler_trig};
use crate::sim::reference::{RefPoint, Reference};
use crate::sim::scenario::{Mode, Scenario, Violation, validate};
use crate::sim::state::State;
use crate::sim::telemetry::{Sample, tracking_errors};
use crate::sim::vehicle::{Uncertainty, Vehicle};

mod edit;
mod report;

pub use edit::{Edit, LoggedEdit, log_edit};
pub use report::{LostControl, LostReason, MAX_POSITION_ERROR_M, MAX_TILT_RAD, RunReport, Status};

/// A closed-loop simulation of one scenario under one controller.
#[derive(Clone, Debug)]
pub struct Sim {
    mode: Mode,
    site: FaultSite,
    reference: Reference,
    faults: Vec<Fault>,
    nominal: Vehicle,
    uncertainty: Uncertainty,
    outer_gains: super::outer_loop::OuterLoopGains,
    filter_gains: super::outer_loop::CommandFilterGains,
    gravity_mps2: f64,
    h_s: f64,
    n_steps: u64,
    k: u64,
    state: State,
    plant: Plant,
    mixer: Mixer,
    model: ChannelModel,
    controller: Controller,
    gains: ControllerGains,
    outer: OuterLoop,
    filter_phi: CommandFilter,
    filter_theta: CommandFilter,
    omega_r_hat_radps: f64,
    metrics: Metrics,
    status: Status,
}

impl Sim {
    /// A run of `scenario` under `controller`, at rest at the origin ([R-18]). The scenario is
    /// validated again here (cheap), so a scenario built or changed in code cannot start a run
    /// that never ends (h = 0) or computes on nonsense.
    ///
    /// ```
    /// use quadlab::sim::control::ControllerKind;
    /// use quadlab::sim::scenario::builtin_default;
    /// use quadlab::sim::simulator::Sim;
    ///
    /// let mut scenario = builtin_default()?; // paper scenario 1
    /// scenario.duration_s = 0.5; // 5000 steps of 0.1 ms; its fault (at 20 s) would now never start
    /// assert!(Sim::new(&scenario, ControllerKind::Abftsmc).is_err(), "a fault after the end is refused");
    /// scenario.faults.clear();
    /// let sim = Sim::new(&scenario, ControllerKind::Abftsmc)?;
    /// assert_eq!((sim.step_index(), sim.time_s()), (0, 0.0));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn new(scenario: &Scenario, controller: ControllerKind) -> Result<Sim, Violation> {
        validate(scenario)?;
        let nominal = scenario.vehicle;
        let truth = scenario.uncertainty.true_vehicle(&nominal);
        Ok(Sim {
            mode: scenario.mode,
            site: scenario.site,
            reference: scenario.reference.clone(),
            faults: scenario.faults.clone(),
            nominal,
            uncertainty: scenario.uncertainty,
            outer_gains: scenario.outer_loop,
            filter_gains: scenario.command_filter,
            gravity_mps2: nominal.gravity_mps2,
            h_s: scenario.h_s,
            n_steps: scenario.steps(),
            k: 0,
            state: State::default(),
            plant: Plant::new(&truth, scenario.uncertainty.linear_drag_nspm, scenario.disturbance),
            mixer: Mixer::new(&nominal, scenario.omega_max_radps),
            model: ChannelModel::new(&nominal),
            controller: Controller::new(controller, &scenario.gains),
            gains: scenario.gains,
            outer: OuterLoop::new(scenario.outer_loop, controller, &scenario.gains),
            filter_phi: CommandFilter::new(scenario.command_filter),
            filter_theta: CommandFilter::new(scenario.command_filter),
            omega_r_hat_radps: 0.0,
            metrics: Metrics::new(scenario.h_s, scenario.fault_time_s()),
            status: Status::Running,
        })
    }

    /// The current sample time `t_k = k h` (s).
    pub fn time_s(&self) -> f64 {
        self.k as f64 * self.h_s
    }

    /// The index k of the next step (the number of steps taken).
    pub fn step_index(&self) -> u64 {
        self.k
    }

    /// The current state `X_k`.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Where the run stands.
    pub fn status(&self) -> Status {
        self.status
    }

    /// The controller, with its internal states.
    pub fn controller(&self) -> &Controller {
        &self.controller
    }

    fn lost(&self, r: &Outputs<RefPoint>) -> Option<LostReason> {
        let x = &self.state;
        if !x.is_finite() {
            return Some(LostReason::NonFiniteState);
        }
        if x.euler_rad.x.abs() >= MAX_TILT_RAD {
            return Some(LostReason::RollLimit(x.euler_rad.x));
        }
        if x.euler_rad.y.abs() >= MAX_TILT_RAD {
            return Some(LostReason::PitchLimit(x.euler_rad.y));
        }
        let p = &x.position_m;
        match self.mode {
            Mode::Position => {
                let (dx, dy, dz) = (p.x - r.x.value, p.y - r.y.value, p.z - r.z.value);
                let err = (dx * dx + dy * dy + dz * dz).sqrt();
                if err > MAX_POSITION_ERROR_M {
                    return Some(LostReason::PositionError(err));
                }
            }
            // x and y are not controlled in attitude mode (they drift by design), but z is: a
            // vehicle that falls away from z_d has lost control too (quadlab's addition to
            // spec §12.7, which checks position only in position mode).
            Mode::Attitude => {
                let err = (p.z - r.z.value).abs();
                if err > MAX_POSITION_ERROR_M {
                    return Some(LostReason::AltitudeError(err));
                }
            }
        }
        None
    }

    /// Apply `edit` before the next step. The outer loop keeps its own state and gains (with
    /// `law = "same_method"` it goes on with the scenario's controller); the post-fault
    /// indices keep the scenario's first fault time.
    pub fn apply(&mut self, edit: &Edit) {
        match edit {
            Edit::Controller(kind) => self.controller.switch(*kind, &self.gains),
            Edit::Gains(g) => {
                self.gains = g.gains();
                self.controller.retune(&self.gains);
            }
            Edit::InjectFault(f) => self.faults.push(*f),
            Edit::ClearFaults => self.faults.clear(),
            Edit::ClearFault(r) => self.faults.retain(|f| f.actuator != *r),
            Edit::Disturbance(d) => self.plant.set_disturbance(*d),
            Edit::Uncertainty(u) => {
                self.uncertainty = *u;
                let truth = u.true_vehicle(&self.nominal);
                self.plant = Plant::new(&truth, u.linear_drag_nspm, self.plant.disturbance());
            }
            Edit::Reference(r) => self.reference = r.clone(),
            Edit::Mode(m) if *m != self.mode => {
                self.mode = *m;
                if *m == Mode::Position {
                    // The outer loop's x and y laws follow the controller flown now.
                    self.outer = OuterLoop::new(self.outer_gains, self.controller.kind(), &self.gains);
                    let x = &self.state;
                    self.filter_phi =
                        CommandFilter::starting_at(self.filter_gains, x.euler_rad.x, x.euler_rate_radps.x);
                    self.filter_theta =
                        CommandFilter::starting_at(self.filter_gains, x.euler_rad.y, x.euler_rate_radps.y);
                }
            }
            Edit::Mode(_) => {}
            Edit::Site(site) => self.site = *site,
        }
    }

    /// The flight mode in force.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The fault site in force.
    pub fn site(&self) -> FaultSite {
        self.site
    }

    /// The desired trajectory in force.
    pub fn reference(&self) -> &Reference {
        &self.reference
    }

    /// The parametric uncertainty in force.
    pub fn uncertainty(&self) -> Uncertainty {
        self.uncertainty
    }

    /// The gains the controller runs with now.
    pub fn gains(&self) -> &ControllerGains {
        &self.gains
    }

    /// The disturbance settings in force.
    pub fn disturbance(&self) -> Disturbance {
        self.plant.disturbance()
    }

    /// The faults in force (the scenario's, then any injected).
    pub fn faults(&self) -> &[Fault] {
        &self.faults
    }

    /// Advances one control step; returns the step's sample, or `None` once the run is over.
    pub fn step(&mut self) -> Option<Sample> {
        let mut out = None;
        self.advance(&mut |s: &Sample| out = Some(*s));
        out
    }

    /// Runs to the end, handing every sample to `on_sample`, and returns the report.
    ///
    /// ```
    /// use quadlab::sim::control::ControllerKind;
    /// use quadlab::sim::scenario::builtin_default;
    /// use quadlab::sim::simulator::{Sim, Status};
    ///
    /// let mut scenario = builtin_default()?;
    /// (scenario.duration_s, scenario.faults) = (0.5, Vec::new());
    /// let mut sim = Sim::new(&scenario, ControllerKind::Abftsmc)?;
    /// let mut z_m = Vec::new();
    /// let report = sim.run(|sample| z_m.push(sample.state.position_m.z));
    /// assert_eq!(report.steps, 5000);
    /// assert_eq!(z_m.len(), 5000); // one sample per control step, t = 0 .. T - h
    /// assert!(report.lost_control.is_none() && sim.status() == Status::Finished);
    /// assert!(report.indices.z.iae > 0.0); // it took off from rest towards the reference
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn run(&mut self, mut on_sample: impl FnMut(&Sample)) -> RunReport {
        while self.advance(&mut on_sample) {}
        self.report()
    }

    /// One control step; hands its sample to `on_sample` and says whether a step was taken.
    /// Generic and inlined so that a sink that ignores the sample costs nothing.
    #[inline(always)]
    fn advance<F: FnMut(&Sample)>(&mut self, on_sample: &mut F) -> bool {
        if self.status != Status::Running {
            return false;
        }
        let h = self.h_s;
        let t = self.time_s();
        let mut r = self.reference.at(t);
        if self.k >= 1
            && let Some(reason) = self.lost(&r)
        {
            self.status = Status::Lost(LostControl { t_fail_s: t, reason });
            return false;
        }
        let trig = euler_trig(&self.state);
        let cmd = (self.mode == Mode::Position)
            .then(|| self.outer.command(t, &self.state, &trig[2], &r.x, &r.y, r.z.accel, self.gravity_mps2));
        if let Some(c) = &cmd {
            r.phi = self.filter_phi.sample(c.phi_raw_rad);
            r.theta = self.filter_theta.sample(c.theta_raw_rad);
        }
        let e = tracking_errors(&self.state, &r);
        if self.k == self.n_steps {
            self.metrics.add_errors(t, &e);
            self.status = Status::Finished;
            return false;
        }

        let x = &self.state;
        let e_dot = Channels {
            z: x.velocity_mps.z - r.z.rate,
            phi: x.euler_rate_radps.x - r.phi.rate,
            theta: x.euler_rate_radps.y - r.theta.rate,
            psi: x.euler_rate_radps.z - r.psi.rate,
        };
        let e_ch = Channels { z: e.z, phi: e.phi, theta: e.theta, psi: e.psi };
        let cos_tilt = trig[0].cos * trig[1].cos;
        let terms = self.model.terms(x, cos_tilt, self.omega_r_hat_radps);
        let signals = self.controller.control(t, &e_ch, &e_dot);
        let r_ddot = Channels { z: r.z.accel, phi: r.phi.accel, theta: r.theta.accel, psi: r.psi.accel };
        let u_cmd = cancel(&terms, &r_ddot, &signals.map(|s| s.v));
        if let Some(c) = Channel::ALL.into_iter().find(|&c| !u_cmd.get(c).is_finite()) {
            // A failing sample is not accumulated (spec §12.7).
            self.status = Status::Lost(LostControl { t_fail_s: t, reason: LostReason::NonFiniteCommand(c) });
            return false;
        }
        self.metrics.add_errors(t, &e);
        let l = effectiveness(&self.faults, t);
        let act = actuate(&self.mixer, self.site, &u_cmd, &l);
        if !(act.rotor_speed_radps.iter().all(|w| w.is_finite())
            && act.applied.to_array().iter().all(|v| v.is_finite()))
        {
            // Finite inputs can still overflow the rotor speeds (absurd gains or coefficients).
            self.status = Status::Lost(LostControl { t_fail_s: t, reason: LostReason::NonFiniteRotorSpeed });
            return false;
        }
        let next_omega_r_hat = match self.site {
            FaultSite::Rotor => act.residual_speed_radps,
            FaultSite::Channel => residual_speed(&self.mixer.rotor_speeds(&u_cmd)),
        };
        on_sample(&Sample {
            t_s: t,
            state: self.state,
            reference: r,
            u_cmd,
            u_applied: act.applied,
            rotor_speed_radps: act.rotor_speed_radps,
            effectiveness: l,
            channels: signals,
            outer_integrators: self.outer.integrators(),
        });

        self.state = self.plant.rk4(&self.state, &trig, &act, t, h);
        self.controller.advance(h);
        if let Some(c) = &cmd {
            self.outer.advance(h, c);
            self.filter_phi.advance(h);
            self.filter_theta.advance(h);
        }
        self.metrics.add_control(t, &u_cmd, &act.rotor_speed_radps, &signals.map(|s| s.surface.unwrap_or(0.0)));
        self.omega_r_hat_radps = next_omega_r_hat;
        self.k += 1;
        true
    }

    /// The report of the run so far.
    pub fn report(&self) -> RunReport {
        let lost = match self.status {
            Status::Lost(l) => Some(l),
            _ => None,
        };
        let barrier = |c: Channel| self.controller.laws().get(c).barrier();
        RunReport {
            controller: self.controller.kind(),
            lost_control: lost,
            indices: self.metrics.indices(),
            post_fault_indices: self.metrics.post_fault_indices(),
            fault_time_s: crate::sim::faults::first_fault_time_s(&self.faults),
            chattering: self.metrics.chattering(self.time_s()),
            t_bar_s: Channels::from_fn(|c| barrier(c).and_then(|b| b.t_bar_s())),
            breaches: Channels::from_fn(|c| barrier(c).map_or(0, |b| b.breaches())),
            max_gain: Channels::from_fn(|c| self.controller.laws().get(c).adaptive_gain().map(|g| g.1)),
            final_gain: Channels::from_fn(|c| self.controller.laws().get(c).adaptive_gain().map(|g| g.0)),
            max_rotor_speed_radps: self.metrics.max_rotor_speed_radps(),
            steps: self.k,
            flown_s: self.time_s(),
        }
    }
}
