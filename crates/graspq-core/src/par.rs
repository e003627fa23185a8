//! Parallel iteration: rayon's when the `parallel` feature is on, otherwise the same calls run
//! in order on the calling thread (a pool of one). Every parallel loop of the core imports
//! `crate::par::prelude::*` instead of rayon's, so it builds either way.
#[cfg(feature = "parallel")]
pub(crate) use rayon::prelude;
#[cfg(feature = "parallel")]
pub(crate) use rayon::{ThreadPool, ThreadPoolBuilder};

#[cfg(not(feature = "parallel"))]
pub(crate) mod prelude {
    //! The subset of rayon's parallel-iterator API the core uses, as plain iterators.

    /// `into_par_iter()`: the items in order.
    pub(crate) trait IntoParallelIterator: IntoIterator + Sized {
        fn into_par_iter(self) -> Self::IntoIter {
            self.into_iter()
        }
    }
    impl<T: IntoIterator> IntoParallelIterator for T {}

    /// `par_iter()` of a slice: its items in order.
    pub(crate) trait ParallelSlice<T> {
        fn par_iter(&self) -> std::slice::Iter<'_, T>;
    }
    impl<T> ParallelSlice<T> for [T] {
        fn par_iter(&self) -> std::slice::Iter<'_, T> {
            self.iter()
        }
    }

    /// rayon's adapters that a sequential iterator does not have.
    pub(crate) trait ParallelIterator: Iterator + Sized {
        /// Leaf size is meaningless on one thread.
        fn with_max_len(self, _max: usize) -> Self {
            self
        }
        /// The first `Some` in order (rayon's `find_map_first`).
        fn find_map_first<B>(mut self, f: impl FnMut(Self::Item) -> Option<B>) -> Option<B> {
            self.find_map(f)
        }
        /// The items, in order, into `v` (replacing what it held).
        fn collect_into_vec(self, v: &mut Vec<Self::Item>) {
            v.clear();
            v.extend(self);
        }
    }
    impl<I: Iterator> ParallelIterator for I {}
}

/// A pool of one thread (the caller's) when the `parallel` feature is off.
#[cfg(not(feature = "parallel"))]
pub(crate) struct ThreadPool;

#[cfg(not(feature = "parallel"))]
impl ThreadPool {
    /// Runs `work` on the calling thread.
    pub(crate) fn install<T>(&self, work: impl FnOnce() -> T) -> T {
        work()
    }
}
