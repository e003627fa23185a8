//! The one error type of graspq. Every public fallible function returns [`Result`].
//!
//! Policy: a user's input never panics, hangs or yields a silent NaN.
//! Each variant names the offending item (e.g. `"normals"`), its index and the offending value,
//! so the message alone tells the user what to fix. Outcomes such as "not force closure" or
//! "no admissible edge triplet" are values in results, never errors.
//!
//! Every variant has a stable [`GraspqError::kind`] name; the Python bindings raise a
//! `ValueError` subclass of that name carrying the same message, except `Io` (an `OSError`
//! chosen by the error number: `FileNotFoundError`, `PermissionError`, ...), `AllocationFailed`
//! (`MemoryError`) and `Interrupted` (`KeyboardInterrupt`). [`GraspqError::InGrasp`] is context, not a kind: it has the kind of
//! the error it wraps.

/// Result alias used throughout graspq.
pub type Result<T> = std::result::Result<T, GraspqError>;

/// Everything that can be wrong with a caller's input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GraspqError {
    // ---- generic input shape and values -------------------------------------------------
    /// A number that must be finite is NaN or infinite.
    #[error("{item}[{index}] is not finite (got {value})")]
    NonFinite {
        /// What the number belongs to, e.g. `"K"`, `"normals"`.
        item: String,
        /// Flat index of the offending entry (row-major for matrices).
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// A NaN or infinite entry of a matrix or a stack of vectors, at its index as the caller
    /// wrote it: `K[3, 5]`, `vertices[5, 2]` (row, column, ...). Its kind is `NonFinite` (the
    /// same Python class); [`GraspqError::at_shape`] turns a flat index into this.
    #[error("{item}[{}] is not finite (got {value})", join_index(index))]
    NonFiniteAt {
        /// What the array is, e.g. `"K"`, `"vertices"`.
        item: String,
        /// The entry's index, one number per axis.
        index: Vec<usize>,
        /// The offending value.
        value: f64,
    },
    /// An array does not have the shape the call needs.
    #[error("{item} has shape {got}, expected {expected}")]
    Shape {
        /// Name of the array.
        item: String,
        /// The shape required, e.g. `"(n, 2) or (n, 3)"`.
        expected: String,
        /// The shape received.
        got: String,
    },
    /// A list that must be nonempty is empty.
    #[error("{item} is empty: at least {min} needed")]
    Empty {
        /// Name of the list.
        item: String,
        /// The minimum count required.
        min: usize,
    },
    // ---- stiffness ----------------------------------------------------------------------
    /// A matrix that must be symmetric is not (beyond a relative tolerance).
    #[error(
        "{item} is not symmetric: entry ({row}, {col}) differs from ({col}, {row}) by {value:e}"
    )]
    NotSymmetric {
        /// Name of the matrix.
        item: String,
        /// Row of the worst asymmetric pair.
        row: usize,
        /// Column of the worst asymmetric pair.
        col: usize,
        /// The absolute difference `|A_ij − A_ji|`.
        value: f64,
    },
    /// A matrix that must be symmetric positive definite is not.
    #[error("{item} is not positive definite: eigenvalue {index} (ascending) is {value:e}")]
    NotPositiveDefinite {
        /// Name of the matrix.
        item: String,
        /// Index of the offending eigenvalue in ascending order.
        index: usize,
        /// The eigenvalue.
        value: f64,
    },
    /// A stiffness (or other physical constant that must be nonnegative/positive) is out of range.
    #[error("{item}[{index}] must be {requirement} (got {value})")]
    OutOfRange {
        /// Name of the quantity, e.g. `"kn"`, `"mu"`, `"young_modulus"`.
        item: String,
        /// Index of the offending entry (0 for scalars).
        index: usize,
        /// The requirement, e.g. `">= 0"`, `"> 0"`.
        requirement: String,
        /// The offending value.
        value: f64,
    },
    /// A direction that must be a unit vector is zero or too far from unit length.
    #[error("{item}[{index}] has norm {value}; expected a unit vector (tolerance {tolerance:e})")]
    NotUnit {
        /// Name of the vectors, e.g. `"normals"`.
        item: String,
        /// Index of the offending vector.
        index: usize,
        /// Its norm.
        value: f64,
        /// The accepted relative deviation from 1.
        tolerance: f64,
    },
    /// A vertex set (object geometry) is empty or degenerate for the use made of it.
    #[error("{item} is degenerate: {reason}")]
    Degenerate {
        /// Name of the set, e.g. `"vertices"`.
        item: String,
        /// What is degenerate, including the offending index and value.
        reason: String,
    },
    // ---- wrench (ZQ) --------------------------------------------------------------------
    /// A vector that must be orthogonal to another (a contact tangent to its normal) is not.
    #[error(
        "{item}[{index}] is not orthogonal to the normal: dot product {value:e} (tolerance {tolerance:e})"
    )]
    NotOrthogonal {
        /// Name of the vectors, e.g. `"tangents"`.
        item: String,
        /// Index of the offending vector.
        index: usize,
        /// The dot product with the normal.
        value: f64,
        /// The accepted absolute dot product.
        tolerance: f64,
    },
    // ---- names, files, resources, interruption -------------------------------------------
    /// A name (criterion, contact model, objective, ...) that graspq does not know.
    #[error("{item} {got:?} is not known; expected one of {expected}")]
    UnknownName {
        /// What the name selects, e.g. `"criterion"`, `"contact"`.
        item: String,
        /// The string given, verbatim.
        got: String,
        /// The accepted names, e.g. `"\"w1\", \"wm\""`.
        expected: String,
    },
    /// A file that cannot be opened, read or written (Python: `OSError`, e.g.
    /// `FileNotFoundError`; the CLI: one line).
    #[error("cannot {operation} {path}: {message}")]
    Io {
        /// The path as given.
        path: String,
        /// `"read"` or `"write"`.
        operation: String,
        /// The kind of I/O failure.
        io_kind: std::io::ErrorKind,
        /// The operating system's error number, when there is one.
        errno: Option<i32>,
        /// The system's description, e.g. `"No such file or directory"`.
        message: String,
    },
    /// A file (or text) that was read but is not valid input, e.g. a malformed OBJ.
    #[error("cannot parse {item}: {reason}")]
    Parse {
        /// What was parsed, e.g. the path of a mesh file.
        item: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A request that would allocate or spawn more than a documented limit
    /// ([`crate::limits`]); refused before any allocation.
    #[error("{item} = {requested} exceeds the limit of {limit}: {cost}")]
    ResourceLimit {
        /// The argument, e.g. `"n"`, `"cone_edges"`, `"threads"`.
        item: String,
        /// What was asked for (a count).
        requested: u128,
        /// The largest count accepted.
        limit: u128,
        /// What the request would cost, e.g. `"1000000000 samples would need 48.0 GB"`.
        cost: String,
    },
    /// A buffer whose size the caller chose (a batch's arrays, samples, a mesh) could not be
    /// allocated: the request was refused by the allocator (or its size overflows), and nothing
    /// was written. Python: `MemoryError` with this message ([`crate::alloc`]).
    #[error("cannot allocate {} for {item} ({count} × {elem_bytes} B)", human_bytes(*bytes))]
    AllocationFailed {
        /// The buffer, e.g. `"points"`, `"distance_batch results"`, `"samples"`.
        item: String,
        /// Elements requested.
        count: u128,
        /// Bytes per element.
        elem_bytes: usize,
        /// Total bytes requested (`count · elem_bytes`, computed without overflow).
        bytes: u128,
    },
    /// The work was cancelled through its [`crate::control::Control`] (Python:
    /// `KeyboardInterrupt`; Ctrl-C).
    #[error("interrupted")]
    Interrupted,
    /// An error of an entry that the caller names `at` where the core names it `item[index]`:
    /// a JSON document's `contacts[2].normal` for the core's `normals[2]`. The message is the
    /// source's with that name replaced (`contacts[2].normal has norm 2; ...`); its
    /// [`GraspqError::kind`] is the kind of `source`.
    #[error("{}", named_message(at, source))]
    Named {
        /// The entry as the caller names it.
        at: String,
        /// The error the core reported.
        source: Box<GraspqError>,
    },
    /// An error of one grasp of a batch: `source` names the contact within the grasp, the
    /// message names both as the caller indexed them (e.g. `normals[7, 2]`, or
    /// `grasp 7: contacts is degenerate: ...`). Its [`GraspqError::kind`] is the kind of
    /// `source`, so it is raised as the same Python class.
    #[error("{}", in_grasp_message(*grasp, source))]
    InGrasp {
        /// Index of the grasp in the batch.
        grasp: usize,
        /// The error of that grasp.
        source: Box<GraspqError>,
    },
}

/// `i, j, k` of a multi-dimensional index.
fn join_index(index: &[usize]) -> String {
    index
        .iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The index of entry `flat` of a row-major array of `shape` (every axis nonempty), one number
/// per axis.
pub fn unravel(flat: usize, shape: &[usize]) -> Vec<usize> {
    let mut index = vec![0; shape.len()];
    let mut rest = flat;
    for (axis, &len) in shape.iter().enumerate().rev() {
        index[axis] = rest % len.max(1);
        rest /= len.max(1);
    }
    index
}

/// The message of [`GraspqError::Named`]: the source's leading `item[index]` replaced by `at`.
fn named_message(at: &str, source: &GraspqError) -> String {
    let text = source.to_string();
    if let Some((item, index)) = indexed_item(source)
        && let Some(rest) = text.strip_prefix(&format!("{item}[{index}]"))
    {
        return format!("{at}{rest}");
    }
    format!("{at}: {text}")
}

/// `item[index]` of the variants whose message starts with it, else `None`.
fn indexed_item(e: &GraspqError) -> Option<(&str, usize)> {
    match e {
        GraspqError::NonFinite { item, index, .. }
        | GraspqError::OutOfRange { item, index, .. }
        | GraspqError::NotUnit { item, index, .. }
        | GraspqError::NotOrthogonal { item, index, .. } => Some((item, *index)),
        _ => None,
    }
}

/// The message of [`GraspqError::InGrasp`]: `item[g, i] ...` for an error of contact `i`,
/// `grasp g: ...` otherwise.
fn in_grasp_message(grasp: usize, source: &GraspqError) -> String {
    let text = source.to_string();
    if let Some((item, index)) = indexed_item(source) {
        let prefix = format!("{item}[{index}]");
        if let Some(rest) = text.strip_prefix(&prefix) {
            return format!("{item}[{grasp}, {index}]{rest}");
        }
    }
    format!("grasp {grasp}: {text}")
}

impl GraspqError {
    /// Stable name of the variant; the Python exception class has this name plus `Error`.
    pub fn kind(&self) -> &'static str {
        match self {
            GraspqError::NonFinite { .. } | GraspqError::NonFiniteAt { .. } => "NonFinite",
            GraspqError::Shape { .. } => "Shape",
            GraspqError::Empty { .. } => "Empty",
            GraspqError::NotSymmetric { .. } => "NotSymmetric",
            GraspqError::NotPositiveDefinite { .. } => "NotPositiveDefinite",
            GraspqError::OutOfRange { .. } => "OutOfRange",
            GraspqError::NotUnit { .. } => "NotUnit",
            GraspqError::Degenerate { .. } => "Degenerate",
            GraspqError::NotOrthogonal { .. } => "NotOrthogonal",
            GraspqError::UnknownName { .. } => "UnknownName",
            GraspqError::Io { .. } => "Io",
            GraspqError::Parse { .. } => "Parse",
            GraspqError::ResourceLimit { .. } => "ResourceLimit",
            GraspqError::AllocationFailed { .. } => "AllocationFailed",
            GraspqError::Interrupted => "Interrupted",
            GraspqError::InGrasp { source, .. } | GraspqError::Named { source, .. } => {
                source.kind()
            }
        }
    }

    /// Every kind name, in declaration order (the Python bindings create one class per entry).
    pub const KINDS: &'static [&'static str] = &[
        "NonFinite",
        "Shape",
        "Empty",
        "NotSymmetric",
        "NotPositiveDefinite",
        "OutOfRange",
        "NotUnit",
        "Degenerate",
        "NotOrthogonal",
        "UnknownName",
        "Io",
        "Parse",
        "ResourceLimit",
        "AllocationFailed",
        "Interrupted",
    ];

    /// An [`GraspqError::Io`] error of `operation` (`"read"`, `"write"`) on `path`.
    pub fn io(path: &std::path::Path, operation: &str, e: &std::io::Error) -> GraspqError {
        let errno = e.raw_os_error();
        let mut message = e.to_string();
        // std appends " (os error N)"; the number is kept in `errno`.
        if let Some(n) = errno
            && let Some(m) = message.strip_suffix(&format!(" (os error {n})"))
        {
            message = m.to_string();
        }
        GraspqError::Io {
            path: path.display().to_string(),
            operation: operation.to_string(),
            io_kind: e.kind(),
            errno,
            message,
        }
    }

    /// An [`GraspqError::UnknownName`] error listing `accepted` (quoted, in order).
    pub fn unknown_name(item: &str, got: &str, accepted: &[&str]) -> GraspqError {
        GraspqError::UnknownName {
            item: item.to_string(),
            got: got.to_string(),
            expected: accepted
                .iter()
                .map(|a| format!("{a:?}"))
                .collect::<Vec<_>>()
                .join(", "),
        }
    }

    /// This error with the flat (row-major) index of a `NonFinite` entry of `item` expressed
    /// as the caller indexed the array of `shape` ([`GraspqError::NonFiniteAt`]: `K[3, 5]`,
    /// not `K[23]`); any other error, or a one-dimensional shape, is returned unchanged.
    pub fn at_shape(self, item: &str, shape: &[usize]) -> GraspqError {
        match self {
            GraspqError::NonFinite {
                item: ref it,
                index,
                value,
            } if it == item && shape.len() >= 2 && shape.iter().product::<usize>() > index => {
                GraspqError::NonFiniteAt {
                    item: item.to_string(),
                    index: unravel(index, shape),
                    value,
                }
            }
            e => e,
        }
    }

    /// This error, when it is about `item[index]` (a `NonFinite`, `OutOfRange`, `NotUnit` or
    /// `NotOrthogonal` entry), as the error of the entry the caller names `at`
    /// ([`GraspqError::Named`]); any other error is returned unchanged.
    pub fn named(self, item: &str, index: usize, at: &str) -> GraspqError {
        if indexed_item(&self) == Some((item, index)) {
            return GraspqError::Named {
                at: at.to_string(),
                source: Box::new(self),
            };
        }
        self
    }

    /// This error as the error of grasp `grasp` of a batch ([`GraspqError::InGrasp`]).
    pub fn in_grasp(self, grasp: usize) -> GraspqError {
        GraspqError::InGrasp {
            grasp,
            source: Box::new(self),
        }
    }
}

/// `bytes` as a short human figure (`"48.0 GB"`).
pub(crate) fn human_bytes(bytes: u128) -> String {
    let b = bytes as f64;
    match b {
        b if b >= 1e12 => format!("{:.1} TB", b / 1e12),
        b if b >= 1e9 => format!("{:.1} GB", b / 1e9),
        b if b >= 1e6 => format!("{:.1} MB", b / 1e6),
        b if b >= 1e3 => format!("{:.1} kB", b / 1e3),
        b => format!("{b} bytes"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_are_listed_once() {
        let mut k = GraspqError::KINDS.to_vec();
        k.sort_unstable();
        k.dedup();
        assert_eq!(k.len(), GraspqError::KINDS.len());
    }

    #[test]
    fn messages_name_item_index_and_value() {
        let e = GraspqError::NonFinite {
            item: "normals".into(),
            index: 4,
            value: f64::NAN,
        };
        assert_eq!(e.to_string(), "normals[4] is not finite (got NaN)");
        assert_eq!(e.kind(), "NonFinite");
        assert!(GraspqError::KINDS.contains(&e.kind()));
    }

    #[test]
    fn a_flat_index_is_named_as_the_caller_indexed_the_array() {
        let flat = |index| GraspqError::NonFinite {
            item: "K".into(),
            index,
            value: f64::INFINITY,
        };
        let e = flat(23).at_shape("K", &[6, 6]);
        assert_eq!(e.to_string(), "K[3, 5] is not finite (got inf)");
        assert_eq!(e.kind(), "NonFinite");
        assert_eq!(
            flat(14).at_shape("K", &[2, 3, 4]).to_string(),
            "K[1, 0, 2] is not finite (got inf)"
        );
        // another item, a vector, or an index outside the shape: unchanged
        assert_eq!(flat(23).at_shape("T", &[6, 6]), flat(23));
        assert_eq!(flat(23).at_shape("K", &[36]), flat(23));
        assert_eq!(flat(40).at_shape("K", &[6, 6]), flat(40));
    }

    #[test]
    fn an_entry_is_named_as_the_document_names_it() {
        let e = GraspqError::NotUnit {
            item: "normals".into(),
            index: 2,
            value: 2.0,
            tolerance: 1e-6,
        };
        let named = e.clone().named("normals", 2, "contacts[2].normal");
        assert_eq!(
            named.to_string(),
            "contacts[2].normal has norm 2; expected a unit vector (tolerance 1e-6)"
        );
        assert_eq!(named.kind(), "NotUnit");
        // another entry: unchanged
        assert_eq!(e.clone().named("normals", 1, "contacts[1].normal"), e);
        assert_eq!(e.clone().named("points", 2, "contacts[2].point"), e);
    }
}
