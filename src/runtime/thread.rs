//! The simulation thread: owns the vehicles (a `sim::fleet::Fleet`), applies commands between
//! steps, paces to wall clock × speed, and never blocks on the UI (latest-wins state, telemetry
//! batches dropped and counted when the UI does not keep up).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender, TryRecvError, TrySendError, sync_channel};
use std::sync::{Arc, Mutex, PoisonError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::sim::control::ControllerKind;
use crate::sim::fleet::{Fleet, Seat};
use crate::sim::ghost::GhostSpec;
use crate::sim::scenario::{Scenario, Violation};
use crate::sim::telemetry::Sample;

use super::command::{Command, LoggedEdit, Speed};
use super::snapshot::{Batch, GhostBatch, GhostState, Snapshot};

mod seek;

/// Commands queued at most (the UI's sends fail beyond, and say so).
pub const COMMAND_QUEUE: usize = 256;
/// Telemetry batches queued at most; further batches are dropped and counted.
pub const TELEMETRY_QUEUE: usize = 64;
/// Samples held back while the telemetry queue is full (about 10 s at 10 kHz); beyond this the
/// held batch is dropped and counted.
pub const MAX_HELD_SAMPLES: usize = 100_000;
/// Wall time of stepping between two looks at the commands and the clock.
const SLICE: Duration = Duration::from_millis(4);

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
    /// The vehicle and its ghosts, in lockstep.
    fleet: Fleet,
    paused: bool,
    /// Step no further than this step ([`Command::HoldAt`]).
    hold: Option<u64>,
    /// A jump to a time under way ([`Command::Seek`]).
    seek: Option<seek::Seek>,
    speed: Speed,
    log: Arc<Mutex<Vec<LoggedEdit>>>,
    latest: Arc<Mutex<Option<Snapshot>>>,
    telemetry: SyncSender<Batch>,
    dropped: Arc<AtomicU64>,
    run: u64,
    batch: Vec<Sample>,
    last: Option<Sample>,
    /// Each ghost's samples not yet sent, in the order of [`Fleet::ghosts`].
    ghost_batches: Vec<Vec<Sample>>,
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
    let fleet = Fleet::new(scenario, controller, &[])?;
    let (commands, rx) = sync_channel(COMMAND_QUEUE);
    let (telemetry_tx, telemetry) = sync_channel(TELEMETRY_QUEUE);
    let latest = Arc::new(Mutex::new(None));
    let dropped = Arc::new(AtomicU64::new(0));
    let log = Arc::new(Mutex::new(Vec::new()));
    let now = Instant::now();
    let mut worker = Worker {
        fleet,
        paused,
        hold: None,
        seek: None,
        speed: speed.clamped(),
        log: Arc::clone(&log),
        latest: Arc::clone(&latest),
        telemetry: telemetry_tx,
        dropped: Arc::clone(&dropped),
        run: 0,
        batch: Vec::new(),
        last: None,
        ghost_batches: Vec::new(),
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
            // (A jump to where the run already stands ends at once.)
            if self.seek.is_some() && (self.held() || !self.fleet.any_running()) {
                self.seek_done();
            }
            if self.paused || self.held() || !self.fleet.any_running() {
                self.publish();
                match rx.recv_timeout(Duration::from_millis(50)) {
                    Ok(Command::Quit) | Err(RecvTimeoutError::Disconnected) => return,
                    Ok(c) => self.handle(c),
                    Err(RecvTimeoutError::Timeout) => {}
                }
                continue;
            }
            self.step_slice();
            // A jump that reached its target ends before the snapshot says so: no snapshot at
            // the target shows the jump's own pace.
            if self.seek.is_some() && (self.held() || !self.fleet.any_running()) {
                self.seek_done();
            }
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
            Command::Reset => {
                self.fleet.restart();
                self.restarted();
            }
            Command::Load(scenario) => {
                // The UI validated the file; a scenario the vehicle refuses keeps the old one.
                if self.fleet.load(&scenario).is_err() {
                    self.fleet.restart();
                }
                self.restarted();
            }
            Command::SetSpeed(s) => {
                self.speed = s.clamped();
                self.repace();
            }
            Command::Edit(e) => {
                // An edit the scenario's rules refuse is neither applied nor logged: every
                // logged edit must read back from a saved log (whose reader checks it the same
                // way) and replay to the same run.
                if let Err(v) = self.fleet.check(&e) {
                    log::warn!("edit refused, not applied: {v}");
                    return;
                }
                self.log_and_apply(e);
            }
            Command::AddGhost(spec) => self.add_ghost(*spec),
            Command::RemoveGhost(id) => {
                if let Some(i) = self.fleet.remove_ghost(id) {
                    self.ghost_batches.remove(i);
                }
            }
            Command::HoldAt(k) => {
                let was = self.held();
                self.hold = Some(k);
                if was && !self.held() {
                    self.repace();
                }
            }
            Command::Release => {
                // Held, it fell behind the wall clock: it goes on from here, not in a rush.
                if self.held() {
                    self.repace();
                }
                self.hold = None;
            }
            Command::Seek(k) => self.seek(k),
            Command::Quit => {}
        }
    }

    /// Log `e` at the run's clock and apply it: once the primary vehicle has ended, ghosts still
    /// fly, and a ghost joining later replays the edits at these steps.
    fn log_and_apply(&mut self, e: crate::sim::simulator::Edit) {
        let k = self.fleet.clock_k();
        let entry = LoggedEdit { step: k, t_s: k as f64 * self.fleet.scenario().h_s, edit: e.clone() };
        // A full log (MAX_EDITS) takes no more edits, and they are not applied: every saved log
        // must read back and replay to the same run (Snapshot::log_len shows it).
        if !crate::sim::simulator::log_edit(&mut self.log.lock().unwrap_or_else(PoisonError::into_inner), entry) {
            log::warn!(
                "edit not applied: the session log holds {} edits, the most a log may hold \
                 (save the log, then reset or load to go on editing)",
                crate::sim::scenario::MAX_EDITS
            );
            return;
        }
        self.fleet.apply(&e);
    }

    /// Whether the hold stops the run where it stands.
    fn held(&self) -> bool {
        self.hold.is_some_and(|k| self.fleet.clock_k() >= k)
    }

    /// A ghost joining the run where it stands ([`Fleet::add_ghost`]; the UI checked its
    /// gains, and a spec the scenario rules refuse, or one past `MAX_VEHICLES`, is dropped).
    /// Its latest sample is sent, so the views show it.
    fn add_ghost(&mut self, spec: GhostSpec) {
        let log = self.log.lock().unwrap_or_else(PoisonError::into_inner).clone();
        if let Ok(i) = self.fleet.add_ghost(spec, &log) {
            let batch = self.fleet.ghosts()[i].last().copied().into_iter().collect();
            self.ghost_batches.push(batch);
        }
    }

    /// After the fleet went back to t = 0: a new run, an empty log.
    fn restarted(&mut self) {
        self.ghost_batches = vec![Vec::new(); self.fleet.ghosts().len()];
        self.log.lock().unwrap_or_else(PoisonError::into_inner).clear();
        self.last = None;
        self.batch.clear();
        self.run += 1;
        self.repace();
    }

    fn repace(&mut self) {
        self.origin = (Instant::now(), self.fleet.clock_s());
    }

    /// One step of every vehicle still flying, in lockstep ([`Fleet::step`]); `false` once
    /// none flies.
    fn step_once(&mut self) -> bool {
        let (batch, last, ghost_batches) = (&mut self.batch, &mut self.last, &mut self.ghost_batches);
        self.fleet.step(|seat, s| match seat {
            Seat::Primary => {
                batch.push(*s);
                *last = Some(*s);
            }
            Seat::Ghost { index, .. } => ghost_batches[index].push(*s),
        })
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
            if self.held() {
                break;
            }
            if target.is_some_and(|t| self.fleet.clock_s() >= t) {
                // Ahead of the clock: sleep a little rather than spin.
                std::thread::sleep(Duration::from_millis(1));
                break;
            }
            self.replay_due();
            if !self.step_once() {
                break;
            }
            n += 1;
            if n.is_multiple_of(256) && start.elapsed() >= SLICE {
                break;
            }
        }
        if target.is_some_and(|t| t - self.fleet.clock_s() > 0.25) {
            // More than a quarter second behind (a slow machine at 100x): drop the backlog
            // instead of running flat out for ever.
            self.repace();
        }
    }

    fn publish(&mut self) {
        if !self.batch.is_empty() || self.ghost_batches.iter().any(|b| !b.is_empty()) {
            let ghosts = self
                .fleet
                .ghosts()
                .iter()
                .zip(&mut self.ghost_batches)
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
                        if let Some(i) = self.fleet.ghosts().iter().position(|g| g.id == gb.id) {
                            self.ghost_batches[i] = gb.samples;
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
            let r = (self.fleet.clock_s() - sim0) / wall;
            self.rtf = (now, self.fleet.clock_s(), r);
            r
        } else {
            last_rtf
        };
        let snapshot = Snapshot {
            run: self.run,
            sample: self.last,
            time_s: self.fleet.clock_s(),
            report: self.fleet.report(),
            status: self.fleet.status(),
            paused: self.paused || !self.fleet.any_running(),
            speed: self.speed,
            real_time_factor: rtf,
            log_len: self.log.lock().unwrap_or_else(PoisonError::into_inner).len(),
            dropped_batches: self.dropped.load(Ordering::Relaxed),
            ghosts: GhostState::all(self.fleet.ghosts()),
        };
        *self.latest.lock().unwrap_or_else(PoisonError::into_inner) = Some(snapshot);
    }
}
