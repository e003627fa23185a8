//! End-to-end tests of the `graspq` binary, one module per command family, in one test binary
//! (each binary links the whole core).
mod common;
mod docs;
mod fixture;
mod fuzz;
mod mesh;
mod messages;
mod pictures;
mod robust;
mod stiffness;
mod wrench;
