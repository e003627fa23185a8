//! Standard output and progress of the CLI.
//!
//! Every line goes through [`line`] (the [`outln!`] macro), never `println!`, which panics when
//! a write fails. A closed pipe (`graspq mesh sample … | head -1`) ends the process quietly with
//! status 0, as `head`-friendly tools do; any other write error (a full disk, `> /dev/full`) is
//! returned as the one-line error `cannot write to standard output: …` (exit status 2).
//! Output is buffered and flushed at the end ([`flush`]), after each line when stdout is a
//! terminal.
//!
//! Progress ([`Progress`]) goes to stderr, only when stderr is a terminal, `--quiet` was not
//! given and the work has taken more than a second.
use crate::error::{CliError, Result};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::cell::RefCell;
use std::io::{self, BufWriter, IsTerminal, Write};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

static QUIET: AtomicBool = AtomicBool::new(false);

thread_local! {
    static OUT: RefCell<BufWriter<io::Stdout>> = RefCell::new(BufWriter::with_capacity(1 << 16, io::stdout()));
}

/// `--quiet`: no progress on stderr.
pub fn set_quiet(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

/// Whether `--quiet` was given.
pub fn quiet() -> bool {
    QUIET.load(Ordering::Relaxed)
}

fn handle(r: io::Result<()>) -> Result<()> {
    match r {
        Ok(()) => Ok(()),
        // The reader is gone (`| head`): nothing more is wanted, a quiet success.
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => Err(CliError::Stdout(e)),
    }
}

/// Writes one line (the text and `\n`) to standard output.
pub fn line(args: std::fmt::Arguments<'_>) -> Result<()> {
    OUT.with(|o| {
        let mut o = o.borrow_mut();
        handle(o.write_fmt(args).and_then(|()| o.write_all(b"\n")))?;
        if io::stdout().is_terminal() {
            handle(o.flush())?;
        }
        Ok(())
    })
}

/// Flushes standard output (the end of every command).
pub fn flush() -> Result<()> {
    OUT.with(|o| handle(o.borrow_mut().flush()))
}

/// Writes one formatted line to standard output; `?`s the error ([`CliError::Stdout`]).
macro_rules! outln {
    () => { $crate::out::line(format_args!(""))? };
    ($($t:tt)*) => { $crate::out::line(format_args!($($t)*))? };
}

/// A progress bar on stderr that appears once the work has run for a second (and only on a
/// terminal, without `--quiet`). Clones share the bar.
#[derive(Clone)]
pub struct Progress {
    bar: ProgressBar,
    start: Instant,
    enabled: bool,
    shown: Arc<AtomicBool>,
}

impl Progress {
    /// A bar of `len` units labelled `what`.
    pub fn new(len: u64, what: &str) -> Progress {
        let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} ({eta})")
                .expect("valid template")
                .progress_chars("=> "),
        );
        bar.set_message(what.to_string());
        Progress {
            bar,
            start: Instant::now(),
            enabled: !quiet() && io::stderr().is_terminal(),
            shown: Arc::new(AtomicBool::new(false)),
        }
    }

    fn reveal(&self) {
        if self.enabled
            && !self.shown.load(Ordering::Relaxed)
            && self.start.elapsed() > Duration::from_secs(1)
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    }

    /// `done` of `total` units.
    pub fn set(&self, done: u64, total: u64) {
        self.bar.set_length(total);
        self.bar.set_position(done);
        self.reveal();
    }

    /// One more unit.
    pub fn inc(&self) {
        self.bar.inc(1);
        self.reveal();
    }

    /// A core [`graspq_core::control::Control`] that reports to this bar.
    pub fn control(&self) -> graspq_core::control::Control {
        let p = self.clone();
        graspq_core::control::Control::with_progress(move |d, t| p.set(d, t))
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
