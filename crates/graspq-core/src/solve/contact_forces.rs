//! Contact forces as second-order cone programs: ray shooting and the balance of an external
//! wrench, solved by clarabel.
//!
//! Each contact `i` has the variables `x_i = (f_n, g, σ)` with tangential force
//! `f_t = μ (g_1 o + g_2 n × o)` and spin moment `s = μ_s σ`, so that its wrench is
//! `G_i x_i = f_n a + μ g_1 b + μ g_2 c + μ_s σ s` (columns of ZQ eqs. 5–7) and its friction cone
//! (ZQ eqs. 1–4) becomes a unit cone:
//!
//! * FPC (eq. 1): `f_n ≥ 0`;
//! * PCwF (eq. 2): `‖g‖ ≤ f_n` (a 3-D second-order cone; in the plane `|g_1| ≤ f_n`);
//! * SFCl (eq. 3): `‖g‖ + |σ| ≤ f_n`, with an auxiliary `ρ`: `‖g‖ ≤ ρ`, `ρ ± σ ≤ f_n`;
//! * SFCe (eq. 4): `‖(g, σ)‖ ≤ f_n` (a 4-D second-order cone).
//!
//! A zero `μ` or `μ_s` drops its variables. The two problems:
//!
//! ```text
//! ray:      maximise t   s.t. Σ G_i x_i = t w,        x_i ∈ K_i,  Σ f_n ≤ 1 (w1) or f_n ≤ 1 (wm)
//! balance:  minimise Σ f_n or max f_n   s.t. Σ G_i x_i + w_ext = 0,   x_i ∈ K_i
//! ```
//!
//! Before the solve the torque rows are divided by the largest moment arm `L` of the columns and
//! the wrench by its largest entry and then its norm `ν` (all rounded to powers of two and
//! computed without squares that could overflow, [`super::load_scale`], so scaling back is exact
//! for any representable load), which makes the data of order one and clarabel's tolerances
//! relative. After the solve every contact's
//! variables are projected onto their cone (and, for the ray, onto the normal-force bound), so
//! the returned forces satisfy the cones up to rounding; the equality residual left by the solver
//! is of the order of its tolerance (1e-10 of `‖w‖`).
use super::load_scale::{ScaledLoad, exponent, safe_norm, scale_load, times_pow2};
use crate::wrench_set::contact::ContactModel;
use crate::wrench_set::grasp_matrix::ContactColumns;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
    SupportedConeT::{NonnegativeConeT, SecondOrderConeT, ZeroConeT},
};

/// The clarabel gap and feasibility tolerances (of the scaled problem, so relative).
const TOL: f64 = 1e-10;

/// A ray's `t` below this (in the scaled problem, whose data are of order one) is zero: the grasp
/// cannot push along `w` at all.
const ZERO_T: f64 = 1e-9;

/// How the normal forces are bounded in a ray (the criterion `w1` or `wm`, ZQ eqs. 25–26).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum NormalBound {
    /// `Σ f_n ≤ 1` (`W_c^1`).
    Sum,
    /// `f_n ≤ 1` for every contact (`W_c^M`).
    Each,
}

impl NormalBound {
    /// The bound of a criterion: `Σ f_n ≤ 1` for `W_c^1`, every `f_n ≤ 1` for `W_c^M`.
    pub(crate) fn of(criterion: crate::wrench_set::aggregate::Criterion) -> Self {
        match criterion {
            crate::wrench_set::aggregate::Criterion::W1 => NormalBound::Sum,
            crate::wrench_set::aggregate::Criterion::WM => NormalBound::Each,
        }
    }
}

/// What the balance minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum BalanceObjective {
    /// `Σ f_n`.
    Sum,
    /// `max_i f_n` (through an epigraph variable).
    Max,
}

/// One contact's forces in the user's units: normal force `f_n`, tangential force components
/// along `o` and `n × o`, and spin moment `s`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ContactLoad {
    /// Normal force `f_n ≥ 0`.
    pub normal: f64,
    /// Tangential force along `o` and along `n × o`.
    pub tangential: [f64; 2],
    /// Spin moment about the normal.
    pub spin: f64,
}

/// The outcome of one conic solve.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ConicAnswer {
    /// The primal objective in the user's units (`t`, or the minimal force; `+inf` if
    /// infeasible).
    pub value: f64,
    /// `|primal − dual objective|` in the user's units (`0` for a certified infeasibility,
    /// `+inf` when the solver gave no interval).
    pub gap: f64,
    /// Every contact's forces (zeros when infeasible or `t = 0`).
    pub loads: Vec<ContactLoad>,
    /// Whether clarabel reached its full tolerance (or certified infeasibility).
    pub solved: bool,
    /// Whether clarabel certified (or nearly certified) infeasibility.
    pub infeasible: bool,
}

/// The variables of one contact: where they start, and how many tangential and spin variables.
#[derive(Debug, Clone, Copy)]
pub(super) struct Layout {
    start: usize,
    tangents: usize,
    spin: bool,
    /// SFCl with both friction terms: the auxiliary `ρ` after the others.
    aux: bool,
    /// The column coefficients `μ` and `μ_s` (user units).
    mu: f64,
    mu_s: f64,
}

impl Layout {
    fn len(&self) -> usize {
        1 + self.tangents + usize::from(self.spin) + usize::from(self.aux)
    }
}

/// Nearest power of two of a positive finite number (1 otherwise), kept a normal number whose
/// reciprocal is one too.
pub(super) fn pow2(x: f64) -> f64 {
    times_pow2(1.0, exponent(x).clamp(-1022, 1022))
}

fn norm(v: &[f64]) -> f64 {
    safe_norm(v)
}

/// The sparse model `A x + s = b`, `s ∈ K`, built row by row.
pub(super) struct Model {
    pub(super) n: usize,
    pub(super) ri: Vec<usize>,
    pub(super) ci: Vec<usize>,
    pub(super) vals: Vec<f64>,
    pub(super) b: Vec<f64>,
    pub(super) cones: Vec<SupportedConeT<f64>>,
}

impl Model {
    fn row(&mut self, entries: &[(usize, f64)], b: f64) {
        let r = self.b.len();
        for &(j, v) in entries {
            if v != 0.0 {
                self.ri.push(r);
                self.ci.push(j);
                self.vals.push(v);
            }
        }
        self.b.push(b);
    }

    /// The rows of `Σ f_n ≤ 1` ([`NormalBound::Sum`]) or of every `f_n ≤ 1`
    /// ([`NormalBound::Each`]).
    pub(super) fn bound_normals(&mut self, layouts: &[Layout], bound: NormalBound) {
        match bound {
            NormalBound::Sum => {
                let e: Vec<(usize, f64)> = layouts.iter().map(|l| (l.start, 1.0)).collect();
                self.row(&e, 1.0);
                self.cones.push(NonnegativeConeT(1));
            }
            NormalBound::Each => {
                for lay in layouts {
                    self.row(&[(lay.start, 1.0)], 1.0);
                }
                self.cones.push(NonnegativeConeT(layouts.len()));
            }
        }
    }

    /// `s = x_j` for the listed variables, in the second-order cone (or `|x_1| ≤ x_0` as two
    /// linear rows when there are two of them).
    fn soc(&mut self, vars: &[usize]) {
        if vars.len() == 2 {
            let (h, y) = (vars[0], vars[1]);
            self.row(&[(h, -1.0), (y, 1.0)], 0.0);
            self.row(&[(h, -1.0), (y, -1.0)], 0.0);
            self.cones.push(NonnegativeConeT(2));
        } else {
            for &j in vars {
                self.row(&[(j, -1.0)], 0.0);
            }
            self.cones.push(SecondOrderConeT(vars.len()));
        }
    }
}

/// The variables and the cone rows of every contact, with the equality rows `Σ G_i x_i (+ extra)
/// = rhs` first; torque rows (index `≥ force_rows`) divided by `l`.
pub(super) fn contact_model<const D: usize>(
    cols: &[ContactColumns<D>],
    force_rows: usize,
    l: f64,
    extra: usize,
) -> (Model, Vec<Layout>) {
    let mut layouts = Vec::with_capacity(cols.len());
    let mut n = 0;
    for c in cols {
        let (mu, mu_s) = (c.model.mu(), c.model.mu_s());
        let tangents = if mu > 0.0 { D / 3 } else { 0 };
        let spin = D == 6 && c.model.is_soft() && mu_s > 0.0;
        let aux = matches!(c.model, ContactModel::Sfcl { .. }) && tangents > 0 && spin;
        let lay = Layout {
            start: n,
            tangents,
            spin,
            aux,
            mu,
            mu_s,
        };
        n += lay.len();
        layouts.push(lay);
    }
    let mut m = Model {
        n: n + extra,
        ri: Vec::new(),
        ci: Vec::new(),
        vals: Vec::new(),
        b: Vec::new(),
        cones: Vec::new(),
    };
    // equality rows: Σ G_i x_i, the caller adds its own entries and right-hand side
    for r in 0..D {
        let unit = if r < force_rows { 1.0 } else { 1.0 / l };
        let mut e = Vec::new();
        for (c, lay) in cols.iter().zip(&layouts) {
            e.push((lay.start, c.a[r] * unit));
            for (k, col) in [&c.b, &c.c].into_iter().take(lay.tangents).enumerate() {
                e.push((lay.start + 1 + k, col[r] * unit * lay.mu));
            }
            if lay.spin {
                e.push((lay.start + 1 + lay.tangents, c.s[r] * unit * lay.mu_s));
            }
        }
        m.row(&e, 0.0);
    }
    m.cones.push(ZeroConeT(D));
    for lay in &layouts {
        let fn_ = lay.start;
        let g: Vec<usize> = (0..lay.tangents).map(|k| fn_ + 1 + k).collect();
        let sigma = fn_ + 1 + lay.tangents;
        if lay.aux {
            let rho = sigma + 1;
            let mut v = vec![rho];
            v.extend(&g);
            m.soc(&v);
            m.row(&[(fn_, -1.0), (rho, 1.0), (sigma, 1.0)], 0.0);
            m.row(&[(fn_, -1.0), (rho, 1.0), (sigma, -1.0)], 0.0);
            m.cones.push(NonnegativeConeT(2));
        } else if lay.tangents == 0 && !lay.spin {
            m.row(&[(fn_, -1.0)], 0.0);
            m.cones.push(NonnegativeConeT(1));
        } else {
            let mut v = vec![fn_];
            v.extend(&g);
            if lay.spin {
                v.push(sigma);
            }
            m.soc(&v);
        }
    }
    (m, layouts)
}

/// Solves the model with objective `q`; `Err(status)` on a solver that could not even start.
pub(super) fn run(m: &Model, q: &[f64]) -> Option<(Vec<f64>, f64, f64, SolverStatus)> {
    let a =
        CscMatrix::new_from_triplets(m.b.len(), m.n, m.ri.clone(), m.ci.clone(), m.vals.clone());
    let p = CscMatrix::zeros((m.n, m.n));
    let settings = DefaultSettings {
        verbose: false,
        max_threads: 1,
        tol_gap_abs: TOL,
        tol_gap_rel: TOL,
        tol_feas: TOL,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(&p, q, &a, &m.b, &m.cones, settings).ok()?;
    solver.solve();
    let s = &solver.solution;
    Some((s.x.clone(), s.obj_val, s.obj_val_dual, s.status))
}

/// Projects a contact's variables onto its cone and returns them in the user's units (every
/// force is multiplied by `2^e`, exactly).
fn load_of(x: &[f64], lay: &Layout, e: i32) -> ContactLoad {
    let fn_ = x[lay.start].max(0.0);
    let mut g = [0.0; 2];
    g[..lay.tangents].copy_from_slice(&x[lay.start + 1..lay.start + 1 + lay.tangents]);
    let mut sigma = if lay.spin {
        x[lay.start + 1 + lay.tangents]
    } else {
        0.0
    };
    let used = if lay.aux {
        norm(&g) + sigma.abs()
    } else {
        norm(&[g[0], g[1], sigma])
    };
    if used > fn_ {
        let k = if used > 0.0 { fn_ / used } else { 0.0 };
        g = g.map(|v| v * k);
        sigma *= k;
    }
    ContactLoad {
        normal: times_pow2(fn_, e),
        tangential: [times_pow2(lay.mu * g[0], e), times_pow2(lay.mu * g[1], e)],
        spin: times_pow2(lay.mu_s * sigma, e),
    }
}

/// The largest moment arm in the torque rows of the columns (a power of two; 1 if none).
pub(super) fn arm<const D: usize>(cols: &[ContactColumns<D>], force_rows: usize) -> f64 {
    let l = cols
        .iter()
        .flat_map(|c| [&c.a, &c.b, &c.c])
        .map(|v| norm(&v[force_rows..]))
        .fold(0.0, f64::max);
    pow2(l)
}

fn is_solved(status: SolverStatus) -> bool {
    status == SolverStatus::Solved
}

fn interval(p: f64, d: f64) -> f64 {
    let g = (p - d).abs();
    if g.is_finite() { g } else { f64::INFINITY }
}

/// Ray shooting: `max t` with `t w` produced by admissible forces under `bound` (module docs).
/// `cols` are physical columns (user units, torques about the caller's point); `force_rows` is
/// 3 (spatial) or 2 (planar); `w` finite and nonzero (checked by the caller).
pub(crate) fn ray<const D: usize>(
    cols: &[ContactColumns<D>],
    force_rows: usize,
    w: &[f64; D],
    bound: NormalBound,
) -> ConicAnswer {
    let l = arm(cols, force_rows);
    let ScaledLoad {
        unit: ws,
        exponent: e,
    } = scale_load(w, force_rows, l);
    let (mut m, layouts) = contact_model(cols, force_rows, l, 1);
    let t = m.n - 1;
    for (r, &v) in ws.iter().enumerate() {
        if v != 0.0 {
            m.ri.push(r);
            m.ci.push(t);
            m.vals.push(-v);
        }
    }
    m.bound_normals(&layouts, bound);
    let mut q = vec![0.0; m.n];
    q[t] = -1.0;
    let zeros = vec![ContactLoad::default(); cols.len()];
    let Some((x, p, d, status)) = run(&m, &q) else {
        return ConicAnswer {
            value: 0.0,
            gap: f64::INFINITY,
            loads: zeros,
            solved: false,
            infeasible: false,
        };
    };
    let certificate = matches!(
        status,
        SolverStatus::PrimalInfeasible
            | SolverStatus::AlmostPrimalInfeasible
            | SolverStatus::DualInfeasible
            | SolverStatus::AlmostDualInfeasible
    );
    if certificate || x.iter().any(|v| !v.is_finite()) {
        // x = 0, t = 0 is always feasible and t is bounded: a certificate here, or a NaN, is
        // numerical trouble, not an answer
        return ConicAnswer {
            value: 0.0,
            gap: f64::INFINITY,
            loads: zeros,
            solved: false,
            infeasible: false,
        };
    }
    let ts = x[t];
    // t w = t·2^e·(w 2^−e): the user's t is the scaled one times 2^−e
    let gap = times_pow2(interval(p, d), -e);
    if !ts.is_finite() || ts <= ZERO_T {
        return ConicAnswer {
            value: 0.0,
            gap: gap + times_pow2(ts.max(0.0), -e),
            loads: zeros,
            solved: is_solved(status),
            infeasible: false,
        };
    }
    let mut loads: Vec<ContactLoad> = layouts.iter().map(|lay| load_of(&x, lay, 0)).collect();
    // the normal-force bound, restored exactly (the cones are cones, so scaling keeps them)
    let shrink = |l: &mut ContactLoad, k: f64| {
        l.normal *= k;
        l.tangential = l.tangential.map(|v| v * k);
        l.spin *= k;
    };
    match bound {
        NormalBound::Sum => {
            let s: f64 = loads.iter().map(|l| l.normal).sum();
            if s > 1.0 {
                loads.iter_mut().for_each(|l| shrink(l, 1.0 / s));
            }
        }
        NormalBound::Each => loads
            .iter_mut()
            .filter(|l| l.normal > 1.0)
            .for_each(|l| shrink(l, 1.0 / l.normal)),
    }
    ConicAnswer {
        value: times_pow2(ts, -e),
        gap,
        loads,
        solved: is_solved(status),
        infeasible: false,
    }
}

/// The least contact forces that balance `w_ext` (`Σ G_i x_i + w_ext = 0`), minimising `Σ f_n`
/// or `max f_n` (module docs). `w_ext = 0` is feasible with zero forces.
pub(crate) fn balance<const D: usize>(
    cols: &[ContactColumns<D>],
    force_rows: usize,
    w_ext: &[f64; D],
    objective: BalanceObjective,
) -> ConicAnswer {
    let zeros = vec![ContactLoad::default(); cols.len()];
    if w_ext.iter().all(|&v| v == 0.0) {
        return ConicAnswer {
            value: 0.0,
            gap: 0.0,
            loads: zeros,
            solved: true,
            infeasible: false,
        };
    }
    let l = arm(cols, force_rows);
    let ScaledLoad {
        unit: ws,
        exponent: e,
    } = scale_load(w_ext, force_rows, l);
    let extra = usize::from(objective == BalanceObjective::Max);
    let (mut m, layouts) = contact_model(cols, force_rows, l, extra);
    for (r, &v) in ws.iter().enumerate() {
        m.b[r] = -v;
    }
    let mut q = vec![0.0; m.n];
    match objective {
        BalanceObjective::Sum => layouts.iter().for_each(|lay| q[lay.start] = 1.0),
        BalanceObjective::Max => {
            let tau = m.n - 1;
            q[tau] = 1.0;
            for lay in &layouts {
                m.row(&[(lay.start, 1.0), (tau, -1.0)], 0.0);
            }
            m.cones.push(NonnegativeConeT(layouts.len()));
        }
    }
    let Some((x, p, d, status)) = run(&m, &q) else {
        return ConicAnswer {
            value: f64::INFINITY,
            gap: f64::INFINITY,
            loads: zeros,
            solved: false,
            infeasible: false,
        };
    };
    match status {
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            return ConicAnswer {
                value: f64::INFINITY,
                gap: 0.0,
                loads: zeros,
                solved: status == SolverStatus::PrimalInfeasible,
                infeasible: true,
            };
        }
        // the objective is bounded below by 0: a dual-infeasibility certificate is trouble
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
            return ConicAnswer {
                value: f64::INFINITY,
                gap: f64::INFINITY,
                loads: zeros,
                solved: false,
                infeasible: false,
            };
        }
        _ if x.iter().all(|v| v.is_finite()) => {}
        _ => {
            return ConicAnswer {
                value: f64::INFINITY,
                gap: f64::INFINITY,
                loads: zeros,
                solved: false,
                infeasible: false,
            };
        }
    }
    let loads: Vec<ContactLoad> = layouts.iter().map(|lay| load_of(&x, lay, e)).collect();
    let value = match objective {
        BalanceObjective::Sum => loads.iter().map(|l| l.normal).sum(),
        BalanceObjective::Max => loads.iter().map(|l| l.normal).fold(0.0, f64::max),
    };
    ConicAnswer {
        value,
        gap: times_pow2(interval(p, d), e),
        loads,
        solved: is_solved(status),
        infeasible: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrench_set::contact::PlanarContact;
    use crate::wrench_set::grasp_matrix::PlanarGrasp;
    use crate::wrench_set::grasp_matrix::TorqueFrame;
    use nalgebra::Vector2;

    /// Two opposed frictionless fingers on a segment: pushing along +x needs the left finger.
    fn pinch() -> Vec<ContactColumns<3>> {
        let c = [
            PlanarContact::fpc(Vector2::new(-1.0, 0.0), Vector2::new(1.0, 0.0)).unwrap(),
            PlanarContact::fpc(Vector2::new(1.0, 0.0), Vector2::new(-1.0, 0.0)).unwrap(),
        ];
        let g = PlanarGrasp::new(
            c.to_vec(),
            TorqueFrame::Classic {
                origin: Vector2::zeros(),
                length: 1.0,
            },
        )
        .unwrap();
        g.columns().to_vec()
    }

    #[test]
    fn a_pinch_pushes_along_its_axis_only() {
        let cols = pinch();
        let r = ray(&cols, 2, &[2.0, 0.0, 0.0], NormalBound::Sum);
        assert!(r.solved && (r.value - 0.5).abs() < 1e-9, "{r:?}");
        assert!((r.loads[0].normal - 1.0).abs() < 1e-9 && r.loads[1].normal.abs() < 1e-9);
        let r = ray(&cols, 2, &[0.0, 1.0, 0.0], NormalBound::Each);
        assert_eq!(r.value, 0.0);
        assert!(r.loads.iter().all(|l| l.normal == 0.0));
    }

    #[test]
    fn balance_is_feasible_along_the_axis_and_infeasible_across() {
        let cols = pinch();
        let b = balance(&cols, 2, &[-3.0, 0.0, 0.0], BalanceObjective::Sum);
        assert!(
            b.solved && !b.infeasible && (b.value - 3.0).abs() < 1e-8,
            "{b:?}"
        );
        let b = balance(&cols, 2, &[0.0, 1.0, 0.0], BalanceObjective::Max);
        assert!(
            b.infeasible && b.value == f64::INFINITY && b.gap == 0.0,
            "{b:?}"
        );
    }
}
