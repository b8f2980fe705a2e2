//! One background job of the window (a sweep, a tune): a named thread doing `work`, a stop flag
//! it looks at between its steps, and its progress behind a mutex that the window reads each
//! frame. Starting a second while one runs is refused; an ended job is collected (its thread
//! joined) once; dropping the slot (the window closing) stops the job and waits for it.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::thread::JoinHandle;

/// A job in flight.
struct Running<T, P> {
    stop: Arc<AtomicBool>,
    progress: Arc<Mutex<P>>,
    thread: JoinHandle<Result<T, String>>,
}

/// Where a window job stands this frame.
#[derive(Debug)]
pub enum Polled<T, P> {
    /// None runs.
    Idle,
    /// It runs: its progress, and whether a cancel was asked for.
    Running(P, bool),
    /// It ended: its result, or why it stopped.
    Ended(Result<T, String>),
}

/// The window's slot for one kind of background job.
pub struct JobSlot<T, P> {
    running: Option<Running<T, P>>,
}

impl<T, P> Default for JobSlot<T, P> {
    fn default() -> Self {
        JobSlot { running: None }
    }
}

impl<T: Send + 'static, P: Clone + Send + 'static> JobSlot<T, P> {
    /// Start `work` on the thread `name` (`what`: how errors name it), its progress starting
    /// at `progress`; refused while a job runs.
    pub fn start(
        &mut self,
        name: &str,
        what: &str,
        progress: P,
        work: impl FnOnce(&AtomicBool, &Mutex<P>) -> Result<T, String> + Send + 'static,
    ) -> Result<(), String> {
        if self.running.is_some() {
            return Err(format!("a {what} is running already"));
        }
        let stop = Arc::new(AtomicBool::new(false));
        let progress = Arc::new(Mutex::new(progress));
        let (s, p) = (Arc::clone(&stop), Arc::clone(&progress));
        let thread = std::thread::Builder::new()
            .name(name.into())
            .spawn(move || work(&s, &p))
            .map_err(|e| format!("cannot start the {what}'s thread: {e}"))?;
        self.running = Some(Running { stop, progress, thread });
        Ok(())
    }

    /// Ask the job to stop at its next step.
    pub fn cancel(&self) {
        if let Some(r) = &self.running {
            r.stop.store(true, Ordering::Relaxed);
        }
    }

    /// Where it stands; an ended job is collected and said once (a panic is said as one).
    pub fn poll(&mut self) -> Polled<T, P> {
        let Some(r) = &self.running else { return Polled::Idle };
        if !r.thread.is_finished() {
            let p = r.progress.lock().unwrap_or_else(PoisonError::into_inner).clone();
            return Polled::Running(p, r.stop.load(Ordering::Relaxed));
        }
        let Some(r) = self.running.take() else { return Polled::Idle };
        Polled::Ended(r.thread.join().unwrap_or_else(|_| Err("its thread panicked".into())))
    }

    /// Waits for the job to end, then polls (tests).
    pub fn wait(&mut self) -> Polled<T, P> {
        if let Some(r) = &self.running {
            while !r.thread.is_finished() {
                std::thread::sleep(std::time::Duration::from_millis(5));
            }
        }
        self.poll()
    }
}

impl<T, P> Drop for JobSlot<T, P> {
    /// The window closes: the job stops at its next step and is waited for.
    fn drop(&mut self) {
        if let Some(r) = self.running.take() {
            r.stop.store(true, Ordering::Relaxed);
            let _ = r.thread.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_start_is_refused_a_panic_is_said_and_a_cancel_reaches_the_work() {
        let mut slot: JobSlot<u32, u32> = JobSlot::default();
        slot.start("quadlab-test-job", "test", 0, |stop, p| {
            while !stop.load(Ordering::Relaxed) {
                *p.lock().unwrap_or_else(PoisonError::into_inner) += 1;
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
            Ok(7)
        })
        .unwrap();
        assert_eq!(slot.start("x", "test", 0, |_, _| Ok(1)).unwrap_err(), "a test is running already");
        slot.cancel();
        assert!(matches!(slot.wait(), Polled::Ended(Ok(7))));
        assert!(matches!(slot.poll(), Polled::Idle));
        slot.start("quadlab-test-job", "test", 0, |_, _| -> Result<u32, String> { panic!("boom") }).unwrap();
        assert!(matches!(slot.wait(), Polled::Ended(Err(e)) if e.contains("panicked")));
    }
}
