//! The simulation thread: owns the `Sim`, applies commands between steps, paces to wall clock ×
//! speed, and never blocks on the UI (latest-wins state, telemetry batches dropped and counted
//! when the UI does not keep up).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender, TryRecvError, TrySendError, sync_channel};
use std::sync::{Arc, Mutex, PoisonError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::sim::control::ControllerKind;
use crate::sim::ghost::{Ghost, GhostSpec, MAX_VEHICLES};
use crate::sim::scenario::{Scenario, Violation};
use crate::sim::simulator::{RunReport, Sim, Status};
use crate::sim::telemetry::Sample;

use super::command::{Command, LoggedEdit, Speed};

/// Commands queued at most (the UI's sends fail beyond, and say so).
pub const COMMAND_QUEUE: usize = 256;
/// Telemetry batches queued at most; further batches are dropped and counted.
pub const TELEMETRY_QUEUE: usize = 64;
/// Samples held back while the telemetry queue is full (about 10 s at 10 kHz); beyond this the
/// held batch is dropped and counted.
pub const MAX_HELD_SAMPLES: usize = 100_000;
/// Wall time of stepping between two looks at the commands and the clock.
const SLICE: Duration = Duration::from_millis(4);

/// Consecutive samples of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Batch {
    /// The run they belong to (see [`Snapshot::run`]).
    pub run: u64,
    /// The samples, in step order.
    pub samples: Vec<Sample>,
    /// The ghosts' samples of the same steps (a ghost that lost control has fewer).
    pub ghosts: Vec<GhostBatch>,
}

/// One ghost's samples in a [`Batch`].
#[derive(Clone, Debug, PartialEq)]
pub struct GhostBatch {
    /// The ghost ([`GhostState::id`]).
    pub id: u32,
    /// Its samples, in step order.
    pub samples: Vec<Sample>,
}

/// What the UI sees of one ghost.
#[derive(Clone, Debug, PartialEq)]
pub struct GhostState {
    /// Its number, unique within the session.
    pub id: u32,
    /// What it flies.
    pub spec: GhostSpec,
    /// Its name in legends (see [`GhostSpec::label`]).
    pub label: String,
    /// Its latest sample.
    pub sample: Option<Sample>,
    /// Its report so far.
    pub report: RunReport,
    /// Where its run stands.
    pub status: Status,
    /// Its colour: index into the vehicles' colours (1..6; 0 is the primary vehicle's), kept
    /// while other ghosts come and go.
    pub colour: usize,
}

impl GhostState {
    /// What `ghost` looks like now, in a run whose scenario has `scenario_gains`.
    pub fn of(ghost: &Ghost, scenario_gains: &crate::sim::control::gains::ControllerGains) -> GhostState {
        GhostState {
            id: ghost.id,
            colour: ghost.colour,
            spec: ghost.spec,
            label: ghost.spec.label(scenario_gains),
            sample: ghost.last().copied(),
            report: ghost.report(),
            status: ghost.status(),
        }
    }
}

/// What the UI sees of the simulation, replaced wholesale at every publication.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    /// Which run this is: 0 at start, one more at every reset or load. Batches of an earlier
    /// run may still be queued after a reset; the UI tells them apart by this number.
    pub run: u64,
    /// The latest sample of the primary vehicle (`None` before the first step).
    pub sample: Option<Sample>,
    /// The run's clock `k h` (s): the primary vehicle's time, or past it while ghosts fly on
    /// after it ended.
    pub time_s: f64,
    /// The report so far.
    pub report: RunReport,
    /// Where the run stands.
    pub status: Status,
    /// Paused by a command, or every vehicle's run has ended.
    pub paused: bool,
    /// The pace asked for.
    pub speed: Speed,
    /// Simulated seconds per wall second over the last publication interval.
    pub real_time_factor: f64,
    /// How many edits the log holds ([`SimHandle::log`] returns them). Only the count travels
    /// with every snapshot: a long tuning session logs thousands of edits, and the snapshot is
    /// published hundreds of times a second.
    pub log_len: usize,
    /// Telemetry batches dropped because the UI did not drain them.
    pub dropped_batches: u64,
    /// The ghosts flying beside the primary vehicle, in the order they were added.
    pub ghosts: Vec<GhostState>,
}

/// The UI's end of the simulation thread.
pub struct SimHandle {
    commands: SyncSender<Command>,
    latest: Arc<Mutex<Option<Snapshot>>>,
    /// Telemetry batches, in order; drain with `try_recv`.
    pub telemetry: Receiver<Batch>,
    dropped: Arc<AtomicU64>,
    log: Arc<Mutex<Vec<LoggedEdit>>>,
    thread: Option<JoinHandle<()>>,
}

impl SimHandle {
    /// Queue a command; `false` if the queue is full or the thread has ended.
    pub fn send(&self, c: Command) -> bool {
        self.commands.try_send(c).is_ok()
    }

    /// The newest snapshot, if any was published yet.
    pub fn latest(&self) -> Option<Snapshot> {
        self.latest.lock().unwrap_or_else(PoisonError::into_inner).clone()
    }

    /// Every edit so far, with its step and time (a copy).
    pub fn log(&self) -> Vec<LoggedEdit> {
        self.log.lock().unwrap_or_else(PoisonError::into_inner).clone()
    }

    /// Telemetry batches dropped so far.
    pub fn dropped_batches(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }

    /// Ask the thread to end and wait for it.
    pub fn quit(mut self) {
        self.shutdown();
    }

    fn shutdown(&mut self) {
        let _ = self.commands.try_send(Command::Quit);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

impl Drop for SimHandle {
    fn drop(&mut self) {
        self.shutdown();
    }
}

struct Worker {
    scenario: Scenario,
    controller: ControllerKind,
    sim: Sim,
    paused: bool,
    speed: Speed,
    log: Arc<Mutex<Vec<LoggedEdit>>>,
    latest: Arc<Mutex<Option<Snapshot>>>,
    telemetry: SyncSender<Batch>,
    dropped: Arc<AtomicU64>,
    run: u64,
    batch: Vec<Sample>,
    last: Option<Sample>,
    /// The ghosts with the samples not yet sent.
    ghosts: Vec<(Ghost, Vec<Sample>)>,
    next_ghost_id: u32,
    /// Pacing origin: wall instant and simulation time when the pace last changed.
    origin: (Instant, f64),
    rtf: (Instant, f64, f64),
}

/// Start the thread `quadlab-sim` flying `scenario` under `controller`, paused if `paused`.
pub fn spawn(
    scenario: &Scenario,
    controller: ControllerKind,
    speed: Speed,
    paused: bool,
) -> Result<SimHandle, Violation> {
    let sim = Sim::new(scenario, controller)?;
    let (commands, rx) = sync_channel(COMMAND_QUEUE);
    let (telemetry_tx, telemetry) = sync_channel(TELEMETRY_QUEUE);
    let latest = Arc::new(Mutex::new(None));
    let dropped = Arc::new(AtomicU64::new(0));
    let log = Arc::new(Mutex::new(Vec::new()));
    let now = Instant::now();
    let mut worker = Worker {
        scenario: scenario.clone(),
        controller,
        sim,
        paused,
        speed: speed.clamped(),
        log: Arc::clone(&log),
        latest: Arc::clone(&latest),
        telemetry: telemetry_tx,
        dropped: Arc::clone(&dropped),
        run: 0,
        batch: Vec::new(),
        last: None,
        ghosts: Vec::new(),
        next_ghost_id: 0,
        origin: (now, 0.0),
        rtf: (now, 0.0, 0.0),
    };
    let thread = std::thread::Builder::new()
        .name("quadlab-sim".into())
        .spawn(move || worker.run(rx))
        .map_err(|e| Violation::new("runtime", format!("cannot start the simulation thread: {e}")))?;
    Ok(SimHandle { commands, latest, telemetry, dropped, log, thread: Some(thread) })
}

impl Worker {
    fn run(&mut self, rx: Receiver<Command>) {
        self.publish();
        loop {
            // Commands first, only ever between steps.
            loop {
                match rx.try_recv() {
                    Ok(Command::Quit) | Err(TryRecvError::Disconnected) => return,
                    Ok(c) => self.handle(c),
                    Err(TryRecvError::Empty) => break,
                }
            }
            if self.paused || !self.any_running() {
                self.publish();
                match rx.recv_timeout(Duration::from_millis(50)) {
                    Ok(Command::Quit) | Err(RecvTimeoutError::Disconnected) => return,
                    Ok(c) => self.handle(c),
                    Err(RecvTimeoutError::Timeout) => {}
                }
                continue;
            }
            self.step_slice();
            self.publish();
        }
    }

    fn handle(&mut self, c: Command) {
        match c {
            Command::Pause => self.paused = true,
            Command::Resume => {
                self.paused = false;
                self.repace();
            }
            Command::Step => {
                self.paused = true;
                self.step_once();
            }
            Command::Reset => self.restart(),
            Command::Load(scenario) => {
                // The UI validated the file; a scenario Sim::new refuses keeps the old one.
                if Sim::new(&scenario, scenario.controller).is_ok() {
                    self.controller = scenario.controller;
                    self.scenario = *scenario;
                }
                self.restart();
            }
            Command::SetSpeed(s) => {
                self.speed = s.clamped();
                self.repace();
            }
            Command::Edit(e) => {
                // Stamped with the run's clock: once the primary vehicle has ended, ghosts still
                // fly, and a ghost joining later replays the edits at these steps.
                let k = self.clock_k();
                let entry = LoggedEdit { step: k, t_s: k as f64 * self.scenario.h_s, edit: e.clone() };
                // A full log (MAX_EDITS) takes no more edits, and they are not applied: every
                // saved log must read back and replay to the same run (Snapshot::log_len shows it).
                if !crate::sim::simulator::log_edit(&mut self.log.lock().unwrap_or_else(PoisonError::into_inner), entry)
                {
                    log::warn!(
                        "edit not applied: the session log holds {} edits, the most a log may hold \
                         (save the log, then reset or load to go on editing)",
                        crate::sim::scenario::MAX_EDITS
                    );
                    return;
                }
                self.sim.apply(&e);
                for (g, _) in &mut self.ghosts {
                    g.apply(&e);
                }
            }
            Command::AddGhost(spec) => self.add_ghost(*spec),
            Command::RemoveGhost(id) => self.ghosts.retain(|(g, _)| g.id != id),
            Command::Quit => {}
        }
    }

    /// The run's clock: the step index of the vehicles still flying (each ended vehicle
    /// stopped at its own, earlier or equal, index).
    fn clock_k(&self) -> u64 {
        self.ghosts.iter().map(|(g, _)| g.sim().step_index()).fold(self.sim.step_index(), u64::max)
    }

    fn clock_s(&self) -> f64 {
        self.clock_k() as f64 * self.scenario.h_s
    }

    /// Whether any vehicle still flies.
    fn any_running(&self) -> bool {
        self.sim.status() == Status::Running || self.ghosts.iter().any(|(g, _)| g.status() == Status::Running)
    }

    /// A ghost joining the run where it stands (the UI checked its gains; a spec the scenario
    /// rules refuse, or one past `MAX_VEHICLES`, is dropped). Once every vehicle's run has
    /// ended, it flies its whole run at once. Its latest sample is sent, so the views show it.
    fn add_ghost(&mut self, spec: GhostSpec) {
        if self.ghosts.len() + 1 >= MAX_VEHICLES {
            return;
        }
        let at = if self.any_running() { self.clock_k() } else { u64::MAX };
        let log = self.log.lock().unwrap_or_else(PoisonError::into_inner).clone();
        let colour = (1..MAX_VEHICLES).find(|c| self.ghosts.iter().all(|(g, _)| g.colour != *c)).unwrap_or(1);
        if let Ok(mut g) = Ghost::joining(self.next_ghost_id, &self.scenario, spec, &log, at) {
            g.colour = colour;
            self.next_ghost_id += 1;
            let batch = g.last().copied().into_iter().collect();
            self.ghosts.push((g, batch));
        }
    }

    /// Back to t = 0 with the current scenario: a new run, an empty log. The ghosts fly again
    /// from t = 0 too, keeping their numbers; one the new scenario refuses is dropped.
    fn restart(&mut self) {
        if let Ok(sim) = Sim::new(&self.scenario, self.controller) {
            self.sim = sim;
        }
        let scenario = &self.scenario;
        self.ghosts = std::mem::take(&mut self.ghosts)
            .into_iter()
            .filter_map(|(old, _)| {
                let mut g = Ghost::new(old.id, scenario, old.spec).ok()?;
                g.colour = old.colour;
                Some((g, Vec::new()))
            })
            .collect();
        self.log.lock().unwrap_or_else(PoisonError::into_inner).clear();
        self.last = None;
        self.batch.clear();
        self.run += 1;
        self.repace();
    }

    fn repace(&mut self) {
        self.origin = (Instant::now(), self.clock_s());
    }

    /// One step of every vehicle still flying, in lockstep; `false` once none flies. Each
    /// vehicle ends on its own (the call that ends a run takes its final sample's errors): a
    /// ghost flies on after the primary vehicle lost control, as its solo run would.
    fn step_once(&mut self) -> bool {
        let mut any = false;
        if let Some(s) = self.sim.step() {
            self.batch.push(s);
            self.last = Some(s);
            any = true;
        }
        for (g, batch) in &mut self.ghosts {
            if let Some(gs) = g.step() {
                batch.push(gs);
                any = true;
            }
        }
        any
    }

    /// Step until simulated time catches up with wall time × speed, or for one slice of wall time.
    fn step_slice(&mut self) {
        let start = Instant::now();
        let target = match self.speed {
            Speed::Factor(f) => Some(self.origin.1 + self.origin.0.elapsed().as_secs_f64() * f),
            Speed::Max => None,
        };
        let mut n = 0u32;
        loop {
            if target.is_some_and(|t| self.clock_s() >= t) {
                // Ahead of the clock: sleep a little rather than spin.
                std::thread::sleep(Duration::from_millis(1));
                break;
            }
            if !self.step_once() {
                break;
            }
            n += 1;
            if n.is_multiple_of(256) && start.elapsed() >= SLICE {
                break;
            }
        }
        if target.is_some_and(|t| t - self.clock_s() > 0.25) {
            // More than a quarter second behind (a slow machine at 100x): drop the backlog
            // instead of running flat out for ever.
            self.repace();
        }
    }

    fn publish(&mut self) {
        if !self.batch.is_empty() || self.ghosts.iter().any(|(_, b)| !b.is_empty()) {
            let ghosts = self
                .ghosts
                .iter_mut()
                .map(|(g, samples)| GhostBatch { id: g.id, samples: std::mem::take(samples) })
                .collect();
            let batch = Batch { run: self.run, samples: std::mem::take(&mut self.batch), ghosts };
            match self.telemetry.try_send(batch) {
                Ok(()) | Err(TrySendError::Disconnected(_)) => {}
                // The UI is behind: keep the batch and send it with the next one, up to a bound;
                // beyond it the oldest batch is dropped and counted.
                Err(TrySendError::Full(back)) if back.samples.len() < MAX_HELD_SAMPLES => {
                    self.batch = back.samples;
                    for gb in back.ghosts {
                        if let Some((_, samples)) = self.ghosts.iter_mut().find(|(g, _)| g.id == gb.id) {
                            *samples = gb.samples;
                        }
                    }
                }
                Err(TrySendError::Full(_)) => {
                    self.dropped.fetch_add(1, Ordering::Relaxed);
                }
            }
        }
        let now = Instant::now();
        let (t0, sim0, last_rtf) = self.rtf;
        let wall = now.duration_since(t0).as_secs_f64();
        let rtf = if wall >= 0.25 {
            let r = (self.clock_s() - sim0) / wall;
            self.rtf = (now, self.clock_s(), r);
            r
        } else {
            last_rtf
        };
        let snapshot = Snapshot {
            run: self.run,
            sample: self.last,
            time_s: self.clock_s(),
            report: self.sim.report(),
            status: self.sim.status(),
            paused: self.paused || !self.any_running(),
            speed: self.speed,
            real_time_factor: rtf,
            log_len: self.log.lock().unwrap_or_else(PoisonError::into_inner).len(),
            dropped_batches: self.dropped.load(Ordering::Relaxed),
            ghosts: self.ghosts.iter().map(|(g, _)| GhostState::of(g, &self.scenario.gains)).collect(),
        };
        *self.latest.lock().unwrap_or_else(PoisonError::into_inner) = Some(snapshot);
    }
}
