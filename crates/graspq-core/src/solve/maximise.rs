//! The clarabel call shared by the small conic programs that maximise one variable to near
//! machine precision (the steps and subproblems of the minimal friction `μ*`): `max x_k`
//! subject to `A x + s = b`, `s ∈ K`, solved at gap and feasibility tolerances of `1e−13` (the
//! data are of order one). The answer is a candidate only: every caller checks what it uses in
//! closed form.
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

/// The sparse constraint matrix as `(rows, columns, values)` triplets.
pub(crate) type Triplets = (Vec<usize>, Vec<usize>, Vec<f64>);

/// `x` maximising `x[objective]` (`n` variables, `rows` constraints), or `None` if clarabel did
/// not solve it (or almost) or gave a non-finite `x`.
pub(crate) fn maximise(
    rows: usize,
    n: usize,
    (ri, ci, vals): Triplets,
    b: &[f64],
    cones: &[SupportedConeT<f64>],
    objective: usize,
) -> Option<Vec<f64>> {
    let a = CscMatrix::new_from_triplets(rows, n, ri, ci, vals);
    let p = CscMatrix::zeros((n, n));
    let mut q = vec![0.0; n];
    q[objective] = -1.0;
    let settings = DefaultSettings {
        verbose: false,
        max_threads: 1,
        tol_gap_abs: 1e-13,
        tol_gap_rel: 1e-13,
        tol_feas: 1e-13,
        tol_ktratio: 1e-10,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(&p, &q, &a, b, cones, settings).ok()?;
    solver.solve();
    let solved = matches!(
        solver.solution.status,
        SolverStatus::Solved | SolverStatus::AlmostSolved
    );
    let x = &solver.solution.x;
    (solved && x.iter().all(|v| v.is_finite())).then(|| x.clone())
}
