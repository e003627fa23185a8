//! The one batch driver: the rows of a batch on a rayon pool, with progress and interrupts
//! ([`Control`]) and per-row errors. Every batch call of the core runs on it
//! ([`crate::distance::batch`], [`crate::load::min_friction`], [`crate::load::robust_quality`]).
//!
//! A row is checked before any work ([`run`]'s `check`, cheap next to a row's evaluation), and
//! its evaluation may fail too. A bad row is either the batch's error ([`OnError::Raise`]: the
//! first bad row by index, so the message does not depend on the thread schedule; rows that
//! fail the check are found before any evaluation) or left out and reported by index with its
//! error ([`OnError::Skip`]). An interrupt, or an allocation the system refuses, ends the whole
//! batch whatever `on_error` says ([`ends_the_batch`]).
use crate::alloc;
use crate::control::Control;
use crate::error::{GraspqError, Result};
use crate::par::ThreadPool;
use crate::par::prelude::*;
use std::sync::Arc;
#[cfg(feature = "parallel")]
use std::sync::Mutex;

/// What a batch does with a row whose input is bad.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OnError {
    /// The first bad row (by index) is the batch's error.
    #[default]
    Raise,
    /// Bad rows are left out: the batch returns the other rows, and the bad ones by index with
    /// their errors.
    Skip,
}

impl std::str::FromStr for OnError {
    type Err = GraspqError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "raise" => Ok(OnError::Raise),
            "skip" => Ok(OnError::Skip),
            _ => Err(GraspqError::unknown_name("on_error", s, &["raise", "skip"])),
        }
    }
}

/// The rows of a batch: `values[g]` is `None` exactly for the rows in `errors`.
#[derive(Debug, Clone, PartialEq)]
pub struct Rows<T> {
    /// One value per row, `None` for a bad row.
    pub values: Vec<Option<T>>,
    /// The bad rows, by index, in increasing order, with their errors.
    pub errors: Vec<(usize, GraspqError)>,
}

/// Whether `e` ends a whole batch (an interrupt, a refused allocation) rather than one row.
pub fn ends_the_batch(e: &GraspqError) -> bool {
    matches!(e.kind(), "Interrupted" | "AllocationFailed")
}

impl<T> Rows<T> {
    /// Every row's value, or the error of the first bad row (what [`OnError::Raise`] returns).
    /// `item` names the buffer in an allocation error.
    pub fn into_all(self, item: &str) -> Result<Vec<T>> {
        if let Some((_, e)) = self.errors.into_iter().next() {
            return Err(e);
        }
        let mut out = alloc::with_capacity(item, self.values.len())?;
        out.extend(self.values.into_iter().flatten());
        Ok(out)
    }
}

/// `eval(g)` for the rows `g` of `0..count` that `check(g)` accepts, in parallel on `threads`
/// threads ([`on_threads`]), one progress step of `control` per evaluated row. Errors of `check`
/// and of `eval` are the rows' own, handled as `on_error` says, except those that
/// [`ends_the_batch`]. `item` names the buffers in an allocation error.
pub fn run<T: Send>(
    item: &str,
    count: usize,
    threads: Option<usize>,
    control: &Control,
    on_error: OnError,
    check: impl Fn(usize) -> Result<()> + Sync,
    eval: impl Fn(usize) -> Result<T> + Sync,
) -> Result<Rows<T>> {
    let work = || -> Result<Rows<T>> {
        let mut errors: Vec<(usize, GraspqError)> = match on_error {
            OnError::Raise => {
                if let Some(e) = (0..count)
                    .into_par_iter()
                    .find_map_first(|g| check(g).err())
                {
                    return Err(e);
                }
                Vec::new()
            }
            OnError::Skip => (0..count)
                .into_par_iter()
                .filter_map(|g| check(g).err().map(|e| (g, e)))
                .collect(),
        };
        control.begin((count - errors.len()) as u64);
        let bad = |g: usize| errors.binary_search_by_key(&g, |(i, _)| *i).is_ok();
        let results = alloc::par_map(item, count, |g| {
            if bad(g) {
                return Ok(None);
            }
            match eval(g) {
                Ok(v) => Ok(Some(Ok(v))),
                Err(e) if ends_the_batch(&e) => Err(e),
                Err(e) => Ok(Some(Err(e))),
            }
        })?;
        let mut values = alloc::with_capacity(item, count)?;
        let mut failed = Vec::new();
        for (g, r) in results.into_iter().enumerate() {
            match r {
                Some(Ok(v)) => values.push(Some(v)),
                Some(Err(e)) => {
                    if on_error == OnError::Raise {
                        return Err(e);
                    }
                    failed.push((g, e));
                    values.push(None);
                }
                None => values.push(None),
            }
        }
        if !failed.is_empty() {
            errors.extend(failed);
            errors.sort_by_key(|(g, _)| *g);
        }
        Ok(Rows { values, errors })
    };
    on_threads(threads, work)
}

/// Runs `work` on the shared pool of `threads` threads ([`shared_pool`]), or on the current
/// (global) pool when `threads` is `None` or the pool cannot be built. For callers whose own
/// parallel loops (e.g. [`crate::grasp_search::score_batch_checked`]) take no thread count: a
/// Dask worker with one thread must not run a pool of every core.
pub fn on_threads<T: Send>(threads: Option<usize>, work: impl FnOnce() -> T + Send) -> T {
    match threads.and_then(shared_pool) {
        Some(pool) => pool.install(work),
        None => work(),
    }
}

/// A process-wide rayon pool of `threads` threads, built on first use and kept: building one per
/// call costs thread start-ups, which on a virtual machine sometimes take milliseconds and then
/// dominate a small batch. A few sizes are kept; `None` when the pool cannot be built.
#[cfg(feature = "parallel")]
fn shared_pool(threads: usize) -> Option<Arc<ThreadPool>> {
    static POOLS: Mutex<Vec<(usize, Arc<ThreadPool>)>> = Mutex::new(Vec::new());
    let mut pools = POOLS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, p)) = pools.iter().find(|(n, _)| *n == threads) {
        return Some(p.clone());
    }
    let pool = Arc::new(
        crate::par::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .ok()?,
    );
    if pools.len() >= 8 {
        pools.remove(0);
    }
    pools.push((threads, pool.clone()));
    Some(pool)
}

/// Without the `parallel` feature every batch runs on the calling thread.
#[cfg(not(feature = "parallel"))]
fn shared_pool(_threads: usize) -> Option<Arc<ThreadPool>> {
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn odd_is_bad(g: usize) -> Result<()> {
        if g % 2 == 1 {
            Err(GraspqError::NonFinite {
                item: "points".into(),
                index: g,
                value: f64::NAN,
            })
        } else {
            Ok(())
        }
    }

    #[test]
    fn raise_reports_the_first_bad_row_and_skip_returns_the_others() {
        let c = Control::default();
        let e = run("t", 10, Some(2), &c, OnError::Raise, odd_is_bad, |g| {
            Ok(g * 10)
        })
        .unwrap_err();
        assert_eq!(e.to_string(), "points[1] is not finite (got NaN)");
        let r = run("t", 6, Some(2), &c, OnError::Skip, odd_is_bad, |g| {
            Ok(g * 10)
        })
        .unwrap();
        assert_eq!(r.values, [Some(0), None, Some(20), None, Some(40), None]);
        assert_eq!(
            r.errors.iter().map(|(g, _)| *g).collect::<Vec<_>>(),
            [1, 3, 5]
        );
        let clean = run("t", 3, None, &c, OnError::Raise, |_| Ok(()), Ok).unwrap();
        assert_eq!(clean.values, [Some(0), Some(1), Some(2)]);
        assert!(clean.errors.is_empty());
    }

    #[test]
    fn an_evaluation_that_fails_is_its_rows_error() {
        let c = Control::default();
        let eval = |g: usize| {
            if g == 2 {
                Err(GraspqError::Degenerate {
                    item: "contacts".into(),
                    reason: "all at one point".into(),
                })
            } else {
                Ok(g)
            }
        };
        let r = run("t", 4, Some(2), &c, OnError::Skip, odd_is_bad, eval).unwrap();
        assert_eq!(r.values, [Some(0), None, None, None]);
        assert_eq!(
            r.errors.iter().map(|(g, _)| *g).collect::<Vec<_>>(),
            [1, 2, 3]
        );
        let e = run("t", 4, Some(2), &c, OnError::Raise, |_| Ok(()), eval).unwrap_err();
        assert_eq!(e.kind(), "Degenerate");
    }

    #[test]
    fn an_interrupt_ends_the_batch_whatever_on_error_says() {
        let c = Control::default();
        for on_error in [OnError::Raise, OnError::Skip] {
            let e = run(
                "t",
                4,
                Some(1),
                &c,
                on_error,
                |_| Ok(()),
                |g| {
                    if g == 2 {
                        Err(GraspqError::Interrupted)
                    } else {
                        Ok(g)
                    }
                },
            )
            .unwrap_err();
            assert_eq!(e.kind(), "Interrupted");
        }
    }

    #[test]
    fn on_error_is_read_from_its_name() {
        assert_eq!("skip".parse::<OnError>().unwrap(), OnError::Skip);
        let e = "ignore".parse::<OnError>().unwrap_err();
        assert_eq!(e.kind(), "UnknownName");
    }
}
