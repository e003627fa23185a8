//! The evaluations a search makes, in unit-box coordinates, and the two ways it avoids them: a
//! screen that rejects a line-search point from a value attained near it, and a local look that
//! gives a gradient sample (module docs of [`super`]).

/// A point of the search (unit-box coordinates) with its value, gradient and the caller's hint
/// for screening points near it.
pub(super) struct Point<H> {
    pub s: Vec<f64>,
    pub f: f64,
    pub g: Vec<f64>,
    pub hint: H,
}

/// A value, its gradient and the caller's hint.
pub(super) type Valued<H> = Option<(f64, Vec<f64>, H)>;

/// A gradient from a local look near a hint's point.
pub(super) type Look<'a, H> = &'a dyn Fn(&[f64], &H) -> Option<Vec<f64>>;

/// The evaluations and screens of one search, in unit-box coordinates.
pub(super) struct Oracle<'a, H> {
    pub eval: &'a dyn Fn(&[f64]) -> Valued<H>,
    /// `exceeds(s, hint, t)`: whether a value attained at `s` is above `t` (the hint comes from
    /// an evaluated point nearby); `false` when it cannot tell.
    pub exceeds: &'a dyn Fn(&[f64], &H, f64) -> bool,
    /// `near(s, hint)`: a gradient at `s` from a local look near the hint's point (that of
    /// the local maximum found, not certified); `None` when it has none.
    pub near: Look<'a, H>,
    pub evaluations: usize,
    pub local_looks: usize,
    pub screened: usize,
}

impl<H> Oracle<'_, H> {
    pub fn eval(&mut self, s: Vec<f64>) -> Option<Point<H>> {
        self.evaluations += 1;
        let (f, g, hint) = (self.eval)(&s)?;
        Some(Point { s, f, g, hint })
    }

    /// A gradient sample at `s`: from a local look near `hint` where the caller has one, else
    /// a full evaluation.
    pub fn sample(&mut self, s: Vec<f64>, hint: &H) -> Option<Vec<f64>> {
        if let Some(g) = (self.near)(&s, hint) {
            self.local_looks += 1;
            return Some(g);
        }
        self.eval(s).map(|q| q.g)
    }

    /// The point if it may lie below `threshold` (evaluated), `None` if it does not (screened
    /// out, or evaluated above it) or is undefined.
    pub fn below(&mut self, s: Vec<f64>, near: &H, threshold: f64) -> Option<Point<H>> {
        if (self.exceeds)(&s, near, threshold) {
            self.screened += 1;
            return None;
        }
        self.eval(s).filter(|q| q.f <= threshold)
    }
}

pub(super) fn norm_inf(v: &[f64]) -> f64 {
    v.iter().map(|x| x.abs()).fold(0.0, f64::max)
}

pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
