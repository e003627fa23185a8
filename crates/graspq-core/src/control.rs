//! Cancellation and progress of long calls: a cheap, cloneable [`Control`] handle.
//!
//! A caller keeps one clone and hands another to the work (in the options of
//! [`crate::fixture::optimal_fixture`], the grasp searches, the batch calls). The work calls
//! [`Control::check`] between units (an edge combination, a search start, a grasp), which
//! returns [`GraspqError::Interrupted`] once [`Control::cancel`] was called, and reports
//! progress as `(done, total)` units through [`Control::step`] to the callback, if any. A
//! default `Control` is never cancelled and reports nowhere; a check is one relaxed atomic load.
use crate::error::{GraspqError, Result};
use std::fmt;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// Receives `(done, total)` units of work; called from worker threads.
pub type ProgressFn = dyn Fn(u64, u64) + Send + Sync;

#[derive(Default)]
struct Inner {
    cancelled: AtomicBool,
    done: AtomicU64,
    total: AtomicU64,
    progress: Option<Box<ProgressFn>>,
}

/// A cancellation flag and an optional progress callback, shared by its clones.
#[derive(Clone, Default)]
pub struct Control {
    inner: Arc<Inner>,
}

impl fmt::Debug for Control {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Control")
            .field("cancelled", &self.is_cancelled())
            .field("progress", &self.inner.progress.is_some())
            .finish()
    }
}

/// Clones of one handle are equal (so options that hold a `Control` stay comparable).
impl PartialEq for Control {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.inner, &other.inner)
            || (self.inner.progress.is_none()
                && other.inner.progress.is_none()
                && self.is_cancelled() == other.is_cancelled())
    }
}

impl Control {
    /// A handle that reports progress to `f(done, total)`.
    pub fn with_progress(f: impl Fn(u64, u64) + Send + Sync + 'static) -> Control {
        Control {
            inner: Arc::new(Inner {
                progress: Some(Box::new(f)),
                ..Inner::default()
            }),
        }
    }

    /// Asks the work to stop: its next [`Control::check`] fails with `Interrupted`.
    pub fn cancel(&self) {
        self.inner.cancelled.store(true, Ordering::Relaxed);
    }

    /// Whether [`Control::cancel`] was called.
    pub fn is_cancelled(&self) -> bool {
        self.inner.cancelled.load(Ordering::Relaxed)
    }

    /// `Err(Interrupted)` once cancelled.
    pub fn check(&self) -> Result<()> {
        if self.is_cancelled() {
            Err(GraspqError::Interrupted)
        } else {
            Ok(())
        }
    }

    /// Announces `total` units of work about to start (resets the count of done units).
    pub fn begin(&self, total: u64) {
        self.inner.done.store(0, Ordering::Relaxed);
        self.inner.total.store(total, Ordering::Relaxed);
        if let Some(f) = &self.inner.progress {
            f(0, total);
        }
    }

    /// One more unit done: reports it, then checks for cancellation.
    pub fn step(&self) -> Result<()> {
        let done = self.inner.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(f) = &self.inner.progress {
            f(done, self.inner.total.load(Ordering::Relaxed));
        }
        self.check()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    #[test]
    fn a_cancelled_clone_interrupts_the_others() {
        let c = Control::default();
        let work = c.clone();
        assert_eq!(work.check(), Ok(()));
        c.cancel();
        assert_eq!(work.check(), Err(GraspqError::Interrupted));
        assert_eq!(work.step(), Err(GraspqError::Interrupted));
        assert_eq!(c, work);
    }

    #[test]
    fn progress_counts_the_steps_of_the_announced_total() {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let s = seen.clone();
        let c = Control::with_progress(move |d, t| s.lock().unwrap().push((d, t)));
        c.begin(2);
        c.step().unwrap();
        c.step().unwrap();
        assert_eq!(*seen.lock().unwrap(), vec![(0, 2), (1, 2), (2, 2)]);
    }
}
