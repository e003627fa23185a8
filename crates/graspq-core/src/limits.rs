//! The largest requests graspq accepts, checked before anything is allocated or spawned.
//!
//! Each limit bounds a count that a caller chooses freely (a number of samples, of threads, of
//! cone edges) and that sizes an allocation, a thread pool or a loop. A request beyond a limit
//! is refused with [`GraspqError::ResourceLimit`], whose message says the limit and what the
//! request would have cost. The README's "Limits" section lists them with their costs.
use crate::error::{GraspqError, Result};

/// Surface samples per call of [`crate::mesh::Mesh::sample_contacts`]: 56 bytes each (point,
/// normal, face), so the largest request holds 560 MB (and 480 MB more in numpy). The CLI's
/// `graspq mesh sample` streams instead and takes any count.
pub const MAX_SAMPLES: usize = 10_000_000;

/// Antipodal pairs per call of [`crate::mesh::Mesh::sample_antipodal`]: up to
/// `64 · n` ray casts, 6.4 million at the limit (seconds to a minute on a large mesh).
pub const MAX_ANTIPODAL_PAIRS: usize = 100_000;

/// Edges of a linearised friction cone ([`crate::wrench::Cone::Linearised`]): every support
/// evaluation loops over them, so 2³² edges would take minutes per grasp; 4096 edges already
/// approximate the exact cone to 3·10⁻⁷ relative (use the exact cone instead).
pub const MAX_CONE_EDGES: usize = 4096;

/// Threads of a batch call's rayon pool (a pool of this size is kept for the process).
pub const MAX_THREADS: usize = 256;

/// Candidate edge combinations of [`crate::fixture::optimal_fixture`]: `C(n, 3)` triplets for
/// three fingers, `C(n + 3, 4)` multisets for four, `n` = reachable edge pieces (the polygon's
/// edges for point fingers): at most 311 edges for three fingers, 103 for four; each admissible
/// combination is a conic solve (tens of microseconds to milliseconds), and the call can be
/// interrupted through [`crate::fixture::FixtureOptions::control`].
pub const MAX_FIXTURE_COMBINATIONS: u128 = 5_000_000;

/// Starts of a grasp search ([`crate::grasp_search::SearchOptions::starts`]).
pub const MAX_SEARCH_STARTS: usize = 10_000;

/// Steps per start of a grasp search ([`crate::grasp_search::SearchOptions::max_iter`]).
pub const MAX_SEARCH_ITER: usize = 100_000;

/// Screening candidates of a parametric search (`screen · (starts − 1)`), each a full
/// evaluation held in memory with its parameters.
pub const MAX_SCREEN_CANDIDATES: usize = 1_000_000;

/// Contacts of a searched grasp (the CLI's `graspq mesh search --contacts`, the models of a
/// search): every evaluation is `O(m)` and `W_c^M` searches hold `m`-vectors per step.
pub const MAX_SEARCH_CONTACTS: usize = 1024;

/// `resolution` of a primitive's triangle mesh (about `2 · resolution²` triangles: 2 million at
/// the limit, some 200 MB with the mesh's acceleration structures).
pub const MAX_RESOLUTION: usize = 1024;

/// `Err(ResourceLimit)` when `requested > limit`; `cost` describes what the request would cost
/// (it is only built when the request is refused).
pub fn check(
    item: &str,
    requested: u128,
    limit: u128,
    cost: impl FnOnce() -> String,
) -> Result<()> {
    if requested > limit {
        return Err(GraspqError::ResourceLimit {
            item: item.to_string(),
            requested,
            limit,
            cost: cost(),
        });
    }
    Ok(())
}

/// The candidate edge combinations of a `fingers`-finger fixture over `n` edges (or pieces):
/// `C(n, 3)` for three fingers, `C(n + 3, 4)` for four.
pub fn fixture_combinations(fingers: usize, n: usize) -> u128 {
    match fingers {
        3 => choose(n as u128, 3),
        _ => choose(n as u128 + 3, 4),
    }
}

/// Checks that a `fingers`-finger fixture over `n` edges (`item = "vertices"`, before the
/// polygon is built) or reachable edge pieces (`item = "edge pieces"`) stays within
/// [`MAX_FIXTURE_COMBINATIONS`]; the error gives the largest `n` accepted.
pub fn check_fixture(item: &str, fingers: usize, n: usize) -> Result<()> {
    let count = fixture_combinations(fingers, n);
    if count <= MAX_FIXTURE_COMBINATIONS {
        return Ok(());
    }
    let max_n = (3..n)
        .take_while(|&k| fixture_combinations(fingers, k) <= MAX_FIXTURE_COMBINATIONS)
        .last()
        .unwrap_or(3);
    let what = if fingers == 3 {
        "triplets"
    } else {
        "combinations"
    };
    check(item, n as u128, max_n as u128, || {
        format!(
            "a {fingers}-finger fixture over {n} edges would enumerate {count} edge {what} \
             (at most {MAX_FIXTURE_COMBINATIONS}), each a conic solve"
        )
    })
}

/// `contacts` within [`MAX_SEARCH_CONTACTS`].
pub fn check_contacts(contacts: usize) -> Result<()> {
    check(
        "contacts",
        contacts as u128,
        MAX_SEARCH_CONTACTS as u128,
        || format!("a grasp of {contacts} contacts would be searched"),
    )
}

/// `bytes` as a short human figure (`"48.0 GB"`).
pub fn bytes(bytes: u128) -> String {
    crate::error::human_bytes(bytes)
}

/// `n` choose `k` (saturating).
pub fn choose(n: u128, k: u128) -> u128 {
    if k > n {
        return 0;
    }
    (0..k).fold(1u128, |acc, i| acc.saturating_mul(n - i) / (i + 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_beyond_its_limit_says_the_limit_and_the_cost() {
        assert_eq!(check("n", 10, 10, || unreachable!()), Ok(()));
        let e = check("n", 11, 10, || "11 things".into()).unwrap_err();
        assert_eq!(e.kind(), "ResourceLimit");
        assert_eq!(e.to_string(), "n = 11 exceeds the limit of 10: 11 things");
    }

    #[test]
    fn figures() {
        assert_eq!(bytes(48_000_000_000), "48.0 GB");
        assert_eq!(bytes(512), "512 bytes");
        assert_eq!(choose(200, 3), 1_313_400);
        assert_eq!(choose(87, 4), 2_225_895);
        assert_eq!(choose(2, 3), 0);
    }

    #[test]
    fn fixtures_name_the_largest_polygon_accepted() {
        assert_eq!(check_fixture("vertices", 3, 311), Ok(()));
        let e = check_fixture("vertices", 3, 400).unwrap_err();
        assert!(
            e.to_string().starts_with(
                "vertices = 400 exceeds the limit of 311: a 3-finger fixture over 400 edges \
                 would enumerate 10586800 edge triplets"
            ),
            "{e}"
        );
        assert_eq!(check_fixture("vertices", 4, 103), Ok(()));
        let e = check_fixture("edge pieces", 4, 104).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("edge pieces = 104 exceeds the limit of 103"),
            "{e}"
        );
    }
}
