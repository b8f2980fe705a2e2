//! Stepping through a lesson (`crate::lesson`) in the window: entering a step carries out its set-up (a load
//! or a jump first, waiting for its run; then the ghosts, a fault, the tab, camera, speed and
//! gains, as a script's actions would), shows its caption, and under `--auto` moves on after
//! the step's seconds of flight (of wall clock while nothing flies).

use std::collections::VecDeque;
use std::time::Instant;

use super::script::Action;
use super::session::Session;
use crate::lesson::Lesson;
use crate::runtime::Command;
use crate::sim::channels::Rotor;
use crate::sim::control::ControllerKind;
use crate::sim::faults::{Fault, FaultShape};
use crate::sim::scenario::Scenario;
use crate::sim::simulator::Edit;

/// One part of a step's set-up, in the order it is carried out.
#[derive(Clone, Debug)]
enum Part {
    Load(Box<Scenario>),
    Ghosts(Vec<ControllerKind>),
    Fault(Rotor, f64),
    Act(Action),
}

/// A lesson under way.
#[derive(Debug)]
pub struct LessonRun {
    /// The lesson.
    pub lesson: Lesson,
    /// The step shown (0-based).
    pub step: usize,
    /// Move on by time.
    pub auto: bool,
    pending: VecDeque<Part>,
    /// After a load or a jump: the run its next parts wait for.
    wait_run: Option<u64>,
    /// After a jump: the time its run must reach first (it flies there at speed max).
    wait_t: Option<f64>,
    /// When the step's set-up was done: simulated time and wall clock.
    entered: Option<(f64, Instant)>,
    /// An `--auto` lesson's last step has run its seconds.
    over: bool,
}

impl LessonRun {
    /// `lesson` from its first step (entered at the first frame).
    pub fn new(lesson: Lesson, auto: bool) -> LessonRun {
        LessonRun {
            lesson,
            step: 0,
            auto,
            pending: VecDeque::new(),
            wait_run: None,
            wait_t: None,
            entered: None,
            over: false,
        }
    }

    /// The parts of step `k`: a load, a jump, the ghosts, a fault, then the rest of its set-up
    /// as the script actions the window already carries out.
    fn parts(&self, k: usize) -> VecDeque<Part> {
        let s = &self.lesson.steps[k];
        let u = &s.setup;
        let mut parts = VecDeque::new();
        if let Some(l) = &s.load {
            parts.push_back(Part::Load(l.clone()));
        }
        if let Some(t) = u.seek_s {
            parts.push_back(Part::Act(Action::Seek(t)));
        }
        if let Some(g) = &s.ghosts {
            parts.push_back(Part::Ghosts(g.clone()));
        }
        if let Some((r, l)) = s.fault_now {
            parts.push_back(Part::Fault(r, l));
        }
        let edit = |e| Action::Sim(Command::Edit(e));
        let actions = [
            u.controller.map(|c| edit(Edit::Controller(c))),
            u.epsilon.map(Action::SetEpsilon),
            u.zeta.map(Action::SetZeta),
            u.tab.map(Action::Plot),
            u.camera.map(Action::Camera),
            u.speed.map(|v| Action::Sim(Command::SetSpeed(v))),
            u.freeze.map(Action::Freeze),
            u.pause.map(|p| Action::Sim(if p { Command::Pause } else { Command::Resume })),
        ];
        parts.extend(actions.into_iter().flatten().map(Part::Act));
        parts
    }
}

impl Session {
    /// Start `lesson` from its first step.
    pub(crate) fn lesson_start(&mut self, lesson: Lesson, auto: bool) {
        self.lesson = Some(LessonRun::new(lesson, auto));
        self.lesson_enter(0);
    }

    /// Enter step `k`: its set-up starts this frame.
    fn lesson_enter(&mut self, k: usize) {
        let Some(l) = &mut self.lesson else { return };
        l.step = k;
        l.pending = l.parts(k);
        l.wait_run = None;
        l.wait_t = None;
        l.entered = None;
    }

    /// Whether an `--auto` lesson has run its last step.
    pub(crate) fn lesson_over(&self) -> bool {
        self.lesson.as_ref().is_some_and(|l| l.over)
    }

    /// Each frame: carry out what the step's set-up still has to do; under `--auto`, move on.
    pub(crate) fn lesson_frame(&mut self) {
        let Some(l) = &self.lesson else { return };
        if l.wait_run.is_some_and(|r| self.run < r) || l.wait_t.is_some_and(|t| self.snapshot.time_s < t - 1e-9) {
            return;
        }
        while let Some(part) = self.lesson.as_mut().and_then(|l| {
            (l.wait_run, l.wait_t) = (None, None);
            l.pending.pop_front()
        }) {
            match part {
                Part::Load(s) => {
                    self.dispatch(Command::Load(s));
                    self.lesson_wait();
                    return;
                }
                Part::Act(Action::Seek(t)) => {
                    self.dispatch(Command::Seek((t / self.scenario.h_s).round() as u64));
                    self.lesson_wait();
                    if let Some(l) = &mut self.lesson {
                        l.wait_t = Some(t);
                    }
                    return;
                }
                Part::Ghosts(want) => self.lesson_ghosts(want),
                Part::Fault(rotor, l) => {
                    self.dispatch(Command::Edit(Edit::ClearFaults));
                    let shape = FaultShape::Step { effectiveness: l };
                    let fault = Fault { actuator: rotor, start_s: self.snapshot.time_s, end_s: None, shape };
                    self.dispatch(Command::Edit(Edit::InjectFault(fault)));
                }
                Part::Act(a) => self.apply(a),
            }
        }
        let (t, tab) = (self.snapshot.time_s, self.ui.plot_tab.name());
        let Some(l) = &mut self.lesson else { return };
        if l.entered.is_none() {
            // Set up: said on stderr, for a recording's log and the tests.
            let (name, n, k) = (&l.lesson.name, l.lesson.steps.len(), l.step);
            eprintln!("lesson {name}: step {}/{n} on tab {tab} at t = {t:.3} s: {}", k + 1, l.lesson.steps[k].caption);
        }
        let (t0, wall0) = *l.entered.get_or_insert((t, Instant::now()));
        let seconds = l.lesson.steps[l.step].seconds;
        // Paused, or every run ended: the wall clock measures the step instead.
        let idle = self.snapshot.paused;
        let done = t - t0 >= seconds - 1e-9 || (idle && wall0.elapsed().as_secs_f64() >= seconds);
        if l.auto && done {
            if l.step + 1 < l.lesson.steps.len() {
                let k = l.step + 1;
                self.lesson_enter(k);
            } else {
                l.over = true;
            }
        }
    }

    /// After a load or a jump: the next parts wait for its run.
    fn lesson_wait(&mut self) {
        let run = self.run;
        if let Some(l) = &mut self.lesson {
            l.wait_run = Some(run + 1);
        }
    }

    /// Fly exactly the ghosts `want` (by controller): keep those already flying, remove the
    /// others, add what is missing.
    fn lesson_ghosts(&mut self, mut want: Vec<ControllerKind>) {
        let flying: Vec<(u32, ControllerKind)> =
            self.snapshot.ghosts.iter().map(|g| (g.id, g.spec.controller)).collect();
        for (id, k) in flying {
            match want.iter().position(|w| *w == k) {
                Some(i) => {
                    want.remove(i);
                }
                None => self.dispatch(Command::RemoveGhost(id)),
            }
        }
        for k in want {
            self.apply(Action::AddGhost(k));
        }
    }

    /// Carry out what the lessons menu, the caption or an arrow key asked for: a built-in
    /// lesson starts on its own scenario; leaving one keeps the run as it is.
    pub(crate) fn lesson_requested(&mut self, r: crate::ui::lesson::LessonRequest) {
        use crate::ui::lesson::LessonRequest as R;
        let (k, n) = self.lesson.as_ref().map_or((0, 0), |l| (l.step, l.lesson.steps.len()));
        match r {
            R::Start(name) => match crate::lesson::load(&name) {
                Ok(lesson) => {
                    self.dispatch(Command::Load(Box::new(lesson.scenario.clone())));
                    self.lesson_start(lesson, false);
                    // Its first step waits for the scenario's run.
                    self.lesson_wait();
                }
                Err(e) => self.ui.status = Some(format!("lesson {name}: {e}")),
            },
            R::Next if k + 1 < n => self.lesson_enter(k + 1),
            R::Previous if k > 0 => self.lesson_enter(k - 1),
            R::Stop => self.lesson = None,
            R::Next | R::Previous => {}
        }
    }

    /// What the lesson's caption shows, if a lesson is under way.
    pub(crate) fn lesson_view(&self) -> Option<crate::ui::lesson::LessonView> {
        let l = self.lesson.as_ref()?;
        Some(crate::ui::lesson::LessonView {
            title: l.lesson.title.clone(),
            step: l.step,
            steps: l.lesson.steps.len(),
            caption: l.lesson.steps[l.step].caption.clone(),
            auto: l.auto,
            buttons: true,
        })
    }
}
