//! Fallible allocation of the buffers whose size a caller chooses (a batch's arrays and results,
//! samples, a mesh's vertices and faces).
//!
//! Rust's infallible allocation aborts the process when the allocator refuses ("memory
//! allocation of N bytes failed", SIGABRT), which in the wheel kills the Python interpreter.
//! Every caller-sized buffer is reserved here instead with `try_reserve_exact`, and a refusal is
//! [`GraspqError::AllocationFailed`] naming the buffer and its size (Python: `MemoryError`).
//! Small fixed-size buffers (a contact's edges, a grasp's `m` columns once its arrays exist) are
//! not routed through here: their inputs have already been allocated.
use crate::error::{GraspqError, Result};
use crate::par::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// The error of a refused request for `count` elements of `T` for `item`.
pub fn failed<T>(item: &str, count: u128) -> GraspqError {
    let elem_bytes = std::mem::size_of::<T>().max(1);
    GraspqError::AllocationFailed {
        item: item.to_string(),
        count,
        elem_bytes,
        bytes: count.saturating_mul(elem_bytes as u128),
    }
}

/// An empty `Vec` with room for `count` elements, or `AllocationFailed` naming `item`.
pub fn with_capacity<T>(item: &str, count: usize) -> Result<Vec<T>> {
    let mut v = Vec::new();
    reserve(&mut v, item, count)?;
    Ok(v)
}

/// Room for `additional` more elements in `v`, or `AllocationFailed` naming `item`.
pub fn reserve<T>(v: &mut Vec<T>, item: &str, additional: usize) -> Result<()> {
    v.try_reserve_exact(additional)
        .map_err(|_| failed::<T>(item, v.len() as u128 + additional as u128))
}

/// `count` copies of `value`, or `AllocationFailed` naming `item`.
pub fn filled<T: Clone>(item: &str, count: usize, value: T) -> Result<Vec<T>> {
    let mut v = with_capacity(item, count)?;
    v.resize(count, value);
    Ok(v)
}

/// The items of an iterator whose length is known (`count`, an upper bound is fine), collected
/// into one reservation, or `AllocationFailed` naming `item`.
pub fn collect<T>(item: &str, count: usize, it: impl IntoIterator<Item = T>) -> Result<Vec<T>> {
    let mut v = with_capacity(item, count)?;
    v.extend(it);
    Ok(v)
}

/// `f(0..count)` on rayon, one item per task (per-item costs are heavy-tailed), in order, into
/// one fallible reservation (rayon's own `collect` allocates infallibly): the values, or an
/// error of an item that failed. After a failure the items not yet started are skipped, as
/// rayon's `collect::<Result<_>>` would.
pub fn par_map<T: Send>(
    item: &str,
    count: usize,
    f: impl Fn(usize) -> Result<T> + Sync,
) -> Result<Vec<T>> {
    let stop = AtomicBool::new(false);
    let mut rows: Vec<Option<Result<T>>> = with_capacity(item, count)?;
    // `collect_into_vec` reserves only when the capacity is short (it is not).
    (0..count)
        .into_par_iter()
        .with_max_len(1)
        .map(|k| {
            if stop.load(Ordering::Relaxed) {
                return None;
            }
            let r = f(k);
            if r.is_err() {
                stop.store(true, Ordering::Relaxed);
            }
            Some(r)
        })
        .collect_into_vec(&mut rows);
    if stop.into_inner() {
        let e = rows.into_iter().find_map(|r| r.and_then(|r| r.err()));
        return Err(e.expect("a failed item left its error"));
    }
    let mut out = with_capacity(item, count)?;
    for r in rows.into_iter().flatten() {
        out.push(r?);
    }
    Ok(out)
}

/// `Ok(())` when `count · size_of::<T>()` bytes can be allocated now, else `AllocationFailed`
/// naming `item`: a probe (reserved and released at once) before work whose buffers are
/// allocated by other libraries (parry's acceleration structures), so a request the system
/// cannot hold fails before it starts. It is an estimate, not a reservation.
pub fn probe<T>(item: &str, count: u128) -> Result<()> {
    let n = usize::try_from(count).map_err(|_| failed::<T>(item, count))?;
    with_capacity::<T>(item, n).map(drop)
}

/// `a · b` elements, or `AllocationFailed` naming `item` when the product overflows `usize`.
pub fn product<T>(item: &str, a: usize, b: usize) -> Result<usize> {
    a.checked_mul(b)
        .ok_or_else(|| failed::<T>(item, a as u128 * b as u128))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_the_allocator_refuses_is_an_error_naming_the_buffer() {
        let e = with_capacity::<f64>("points", usize::MAX / 16).unwrap_err();
        let count = (usize::MAX / 16) as u128;
        assert_eq!(
            e,
            GraspqError::AllocationFailed {
                item: "points".into(),
                count,
                elem_bytes: 8,
                bytes: count * 8,
            }
        );
        assert_eq!(e.kind(), "AllocationFailed");
        assert_eq!(
            e.to_string(),
            format!("cannot allocate 9223372.0 TB for points ({count} × 8 B)")
        );
    }

    #[test]
    fn an_overflowing_size_is_refused_without_allocating() {
        let e = product::<f64>("points", usize::MAX / 2, 3).unwrap_err();
        let count = (usize::MAX / 2) as u128 * 3;
        assert!(matches!(
            e,
            GraspqError::AllocationFailed { count: c, bytes, .. } if c == count && bytes == count * 8
        ));
        assert!(probe::<u8>("mesh", u128::MAX).is_err());
    }

    #[test]
    fn requests_that_fit_behave_like_std() {
        let v = filled("d", 5, 1.5).unwrap();
        assert_eq!(v, vec![1.5; 5]);
        let w = collect("u", 3, [1, 2, 3]).unwrap();
        assert_eq!(w, vec![1, 2, 3]);
        assert!(w.capacity() >= 3);
        probe::<u64>("mesh", 1024).unwrap();
        let sq = par_map("squares", 100, |k| Ok(k * k)).unwrap();
        assert_eq!(sq, (0..100).map(|k| k * k).collect::<Vec<_>>());
        let bad = par_map("squares", 100, |k| {
            if k == 37 {
                Err(GraspqError::Interrupted)
            } else {
                Ok(k)
            }
        });
        assert_eq!(bad, Err(GraspqError::Interrupted));
    }
}
