//! Helpers shared by the end-to-end tests of the `graspq` binary (each test file uses a part).
#![allow(dead_code)]
use std::ffi::OsStr;
use std::ops::Deref;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The `graspq` binary under test.
pub fn graspq() -> Command {
    Command::new(env!("CARGO_BIN_EXE_graspq"))
}

/// A file (or folder) of the repository's `examples/`.
pub fn example(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name)
}

/// A fresh folder `graspq-cli-{what}-XXXXXX` in the temporary directory, removed with all it
/// holds when the value is dropped (also when the test fails). Keep it in a binding for as long
/// as its files are used: `scratch("x").join("f")` alone would remove the folder at once.
pub struct Scratch(tempfile::TempDir);

impl Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        self.0.path()
    }
}

impl AsRef<OsStr> for Scratch {
    fn as_ref(&self) -> &OsStr {
        self.0.path().as_os_str()
    }
}

/// A new [`Scratch`] folder for the test part `what`.
pub fn scratch(what: &str) -> Scratch {
    Scratch(
        tempfile::Builder::new()
            .prefix(&format!("graspq-cli-{what}-"))
            .tempdir()
            .expect("a scratch folder in the temporary directory"),
    )
}

/// Runs `cmd`, asserts it succeeded (the message is its stderr) and returns its stdout.
pub fn ok(cmd: &mut Command) -> String {
    let out = cmd.output().expect("graspq runs");
    assert!(
        out.status.success(),
        "{cmd:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8")
}

/// [`ok`], and parses the stdout as JSON.
pub fn json(cmd: &mut Command) -> serde_json::Value {
    serde_json::from_str(&ok(cmd)).expect("--json prints JSON")
}

/// Runs `cmd`, asserts it exited with status 2 (graspq's error status) and returns its stderr.
pub fn fails(cmd: &mut Command) -> String {
    let out = cmd.output().expect("graspq runs");
    assert_eq!(out.status.code(), Some(2), "{cmd:?}");
    String::from_utf8_lossy(&out.stderr).into_owned()
}
