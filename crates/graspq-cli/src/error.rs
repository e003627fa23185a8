//! The CLI's one error type. Every failure prints as one line, `graspq: <message>`, and exits
//! with status 2 ([`crate::main`]). The core's errors keep the core's message (which names the
//! item, index and value); the CLI adds only where they came from: the file (`PATH: ...`) or
//! the flag (`--starts = ...`).
use graspq_core::GraspqError;
use std::fmt;
use std::path::Path;

/// Everything a command can fail with.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// An error of the core; `context` (when set) says where its input came from, e.g. the
    /// JSON file whose contact it names.
    #[error("{}{source}", context.as_deref().map(|c| format!("{c}: ")).unwrap_or_default())]
    Core {
        /// The file (or other origin) of the input.
        context: Option<String>,
        /// The core's error.
        #[source]
        source: GraspqError,
    },
    /// A core error about a command-line flag, printed with the flag's name in place of the
    /// core's item: `--threads must be >= 1 (got 0)`.
    #[error("{}", flag_message(flag, source))]
    Flag {
        /// The flag, e.g. `--starts`.
        flag: String,
        /// The core's error about its value.
        #[source]
        source: GraspqError,
    },
    /// A JSON document that does not parse: bad syntax, a wrong type, an unknown field.
    #[error("{path}: invalid JSON at line {line}, column {column}: {message}")]
    Json {
        /// The file.
        path: String,
        /// 1-based line of the error.
        line: usize,
        /// 1-based column of the error.
        column: usize,
        /// What is wrong, as serde_json says it.
        message: String,
    },
    /// Standard output could not be written (a full disk; a closed pipe ends the run quietly
    /// instead, see [`crate::out`]).
    #[error("cannot write to standard output: {0}")]
    Stdout(#[source] std::io::Error),
    /// An error of the CLI's own, e.g. a flag out of range that the core has no check for.
    #[error("{0}")]
    Message(String),
}

/// The result of a command.
pub type Result<T> = std::result::Result<T, CliError>;

impl From<GraspqError> for CliError {
    fn from(source: GraspqError) -> Self {
        CliError::Core {
            context: None,
            source,
        }
    }
}

impl From<String> for CliError {
    fn from(message: String) -> Self {
        CliError::Message(message)
    }
}

impl From<&str> for CliError {
    fn from(message: &str) -> Self {
        CliError::Message(message.to_string())
    }
}

/// The message of [`CliError::Flag`]: the core's message with its item (`threads[0]`,
/// `starts`) replaced by the flag, or `FLAG: message` when the message is about another item.
fn flag_message(flag: &str, source: &GraspqError) -> String {
    let text = source.to_string();
    let item = flag.trim_start_matches('-').replace('-', "_");
    for prefix in [format!("{item}[0]"), item.clone(), flag.to_string()] {
        if let Some(rest) = text.strip_prefix(&prefix)
            && rest.starts_with([' ', '['])
        {
            return format!("{flag}{rest}");
        }
    }
    format!("{flag}: {text}")
}

/// Context for core results.
pub trait Context<T> {
    /// The error, if any, as coming from `origin` (e.g. a path).
    fn context(self, origin: impl fmt::Display) -> Result<T>;
    /// The error, if any, as an error about the flag `flag`.
    fn flag(self, flag: &str) -> Result<T>;
    /// The error, if any, as an error about the flag named like the error's item
    /// (`max_iter` → `--max-iter`).
    fn flags(self) -> Result<T>;
}

impl<T> Context<T> for graspq_core::Result<T> {
    fn context(self, origin: impl fmt::Display) -> Result<T> {
        self.map_err(|source| CliError::Core {
            context: Some(origin.to_string()),
            source,
        })
    }

    fn flag(self, flag: &str) -> Result<T> {
        self.map_err(|source| CliError::Flag {
            flag: flag.to_string(),
            source,
        })
    }

    fn flags(self) -> Result<T> {
        self.map_err(|source| match item_of(&source) {
            Some(item) => CliError::Flag {
                flag: format!("--{}", item.replace('_', "-")),
                source,
            },
            None => source.into(),
        })
    }
}

/// The item an error names, for the variants that name one.
fn item_of(e: &GraspqError) -> Option<&str> {
    match e {
        GraspqError::NonFinite { item, .. }
        | GraspqError::NonFiniteAt { item, .. }
        | GraspqError::Shape { item, .. }
        | GraspqError::Empty { item, .. }
        | GraspqError::OutOfRange { item, .. }
        | GraspqError::UnknownName { item, .. }
        | GraspqError::ResourceLimit { item, .. } => Some(item),
        _ => None,
    }
}

/// Reads a file to a string; errors are the core's `Io` (`cannot read PATH: ...`).
pub fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| GraspqError::io(path, "read", &e).into())
}

/// Writes a file; errors are the core's `Io` (`cannot write PATH: ...`).
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| GraspqError::io(path, "write", &e).into())
}

/// Parses the JSON document of `path` (its text `text`) as a `T`.
pub fn parse_json<T: serde::de::DeserializeOwned>(path: &Path, text: &str) -> Result<T> {
    serde_json::from_str(text).map_err(|e| {
        let full = e.to_string();
        let suffix = format!(" at line {} column {}", e.line(), e.column());
        let mut message = full.strip_suffix(&suffix).unwrap_or(&full).to_string();
        // A wrong type or value ("invalid value: integer -1, expected usize") is prefixed with
        // the field it is the value of, as the document spells it (`cone_edges: ...`,
        // `contacts[0].mu: ...`); serde's messages about fields already name them.
        let names_field =
            message.starts_with("unknown field") || message.starts_with("missing field");
        if e.is_data()
            && !names_field
            && let Some(at) = crate::json_path::path_at(text, e.line(), e.column())
        {
            message = format!("{at}: {message}");
        }
        CliError::Json {
            path: path.display().to_string(),
            line: e.line(),
            column: e.column(),
            message,
        }
    })
}

/// Reads and parses the JSON document at `path`.
pub fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T> {
    parse_json(path, &read_text(path)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_replace_the_core_item() {
        let e = GraspqError::OutOfRange {
            item: "threads".into(),
            index: 0,
            requirement: ">= 1".into(),
            value: 0.0,
        };
        let flagged = Err::<(), _>(e).flag("--threads").unwrap_err();
        assert_eq!(flagged.to_string(), "--threads must be >= 1 (got 0)");
        let e = graspq_core::limits::check_contacts(5000).unwrap_err();
        let flagged = Err::<(), _>(e).flags().unwrap_err();
        assert!(
            flagged
                .to_string()
                .starts_with("--contacts = 5000 exceeds the limit")
        );
        let e = graspq_core::wrench::Cone::linearised(2).unwrap_err();
        let flagged = Err::<(), _>(e).flag("--edges").unwrap_err();
        assert_eq!(
            flagged.to_string(),
            "--edges: cone_edges[0] must be >= 3 (got 2)"
        );
    }

    #[test]
    fn json_errors_say_where() {
        let e = parse_json::<graspq_core::schema::GraspDoc>(
            Path::new("g.json"),
            "{\"contacts\": [], \"extra\": 1}",
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .starts_with("g.json: invalid JSON at line 1, column 24: unknown field `extra`"),
            "{e}"
        );
        // a wrong type names its field as the document does
        let e = parse_json::<graspq_core::schema::GraspDoc>(
            Path::new("g.json"),
            "{\"contacts\": [{\"point\": [1, 0, 0], \"normal\": [-1, 0, 0], \"mu\": \"x\"}]}",
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .contains(": contacts[0].mu: invalid type: string \"x\", expected f64"),
            "{e}"
        );
    }
}
