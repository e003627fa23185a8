//! Long calls that Ctrl-C can interrupt: the work runs on a scoped thread with the GIL
//! released while the calling thread waits, waking at least every [`POLL`] to run
//! `Python::check_signals`. A raised signal (`KeyboardInterrupt` from SIGINT) cancels the work's
//! [`Control`]; the work stops at its next check, and the signal's exception is raised.
use graspq_core::control::Control;
use pyo3::prelude::*;
use std::time::Duration;

/// How often the waiting thread checks for signals.
pub const POLL: Duration = Duration::from_millis(50);

/// Runs `work(control)` off the calling thread, interruptible as the module docs say.
pub fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&Control) -> T + Send,
) -> PyResult<T> {
    let control = Control::default();
    let mut raised: Option<PyErr> = None;
    let out = py.detach(|| {
        std::thread::scope(|s| {
            let waiter = std::thread::current();
            let c = control.clone();
            let handle = s.spawn(move || {
                let r = work(&c);
                waiter.unpark();
                r
            });
            while !handle.is_finished() {
                std::thread::park_timeout(POLL);
                if raised.is_none()
                    && let Err(e) = Python::attach(|py| py.check_signals())
                {
                    control.cancel();
                    raised = Some(e);
                }
            }
            handle.join()
        })
    });
    if let Some(e) = raised {
        return Err(e);
    }
    match out {
        Ok(v) => Ok(v),
        Err(panic) => std::panic::resume_unwind(panic),
    }
}
