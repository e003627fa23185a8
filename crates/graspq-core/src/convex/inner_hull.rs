//! The inner polytope of the EPA-style inscribed-radius search: an incremental (beneath–beyond)
//! convex hull in `D ≤ 6` dimensions whose facets carry outward unit normals and conservative
//! offsets, kept in a min-heap on the offset.
//!
//! Not a paper equation; the geometry behind ZQ eqs. 36–37's force-closure branch. Two details
//! make it fast and robust:
//!
//! * a new facet (a horizon ridge plus the new point `p`) gets its hyperplane from the pencil of
//!   the two old facets through the ridge, `L = L_f(p)·L_g − L_g(p)·L_f` (`f` visible, `g` not),
//!   which costs `O(D)` instead of a `D × D` solve and needs no interior point; the result is
//!   checked against the facet's vertices and recomputed by a solve only if it drifted;
//! * a facet's offset is the *smallest* `nᵀv` over its vertices, so `min offset` never
//!   overstates the inradius of the polytope by rounding.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use crate::convex::nearest_point::{Nearest, PointHull, nearest_point};
use crate::wrench_set::linalg::{dot, norm, solve, sub};
use std::any::Any;
use std::cell::RefCell;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// One facet: vertex ids (ascending), neighbour facet across the ridge without vertex `a` in
/// `nb[a]`, outward unit normal and plane constant `beta` (mean `nᵀv`).
#[derive(Clone, Copy)]
pub(crate) struct Facet<const D: usize> {
    pub v: [u32; D],
    pub nb: [u32; D],
    pub normal: [f64; D],
    pub beta: f64,
    /// Smallest `nᵀv` over the vertices: the visibility threshold.
    pub low: f64,
    /// The lower bound of the facet's distance from the origin (the heap key): `low`, or the
    /// simplex's minimum-norm distance for sliver facets (see [`Hull::new_plane`]).
    pub offset: f64,
    /// The direction in which to query the support mapping: `normal`, or for slivers the
    /// direction of the simplex's minimum-norm point.
    pub query: [f64; D],
    pub alive: bool,
}

/// A new facet's `(normal, beta, low, offset, query)` (see [`Facet`]).
type NewPlane<const D: usize> = ([f64; D], f64, f64, f64, [f64; D]);

#[derive(PartialEq)]
struct Key(f64, u32);
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Key {
    fn cmp(&self, o: &Self) -> Ordering {
        // min-heap on the offset
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

/// The growable buffers of a hull, kept per thread between hulls: a distance call builds one
/// hull and a batch thousands, and growing these vectors anew each time (reallocation copies)
/// was ~9% of the instructions. The round counter carries on with them, since the sub-ridge
/// table and the visit stamps are valid only for the current round.
#[derive(Default)]
struct Buffers<const D: usize> {
    facets: Vec<Facet<D>>,
    heap: Vec<Key>,
    stamp: Vec<u32>,
    vis: Vec<bool>,
    new: Vec<Facet<D>>,
    keys: Vec<(u128, u32, u8)>,
    table: Vec<(u128, u32, u8, u32)>,
    stack: Vec<u32>,
    visible: Vec<u32>,
    horizon: Vec<(u32, usize, u32)>,
    free: Vec<u32>,
    ids: Vec<u32>,
    round: u32,
}

impl<const D: usize> Buffers<D> {
    /// A spare set of this thread's, or new ones.
    fn take() -> Self {
        SPARE
            .try_with(|s| {
                let mut s = s.try_borrow_mut().ok()?;
                let pos = s.iter().position(|b| b.is::<Buffers<D>>())?;
                s.swap_remove(pos).downcast::<Buffers<D>>().ok().map(|b| *b)
            })
            .ok()
            .flatten()
            .unwrap_or_default()
    }
}

/// Facet capacity above which a hull's buffers are freed rather than kept (~3 MB for `D = 6`).
const SPARE_FACETS: usize = 1 << 14;

thread_local! {
    static SPARE: RefCell<Vec<Box<dyn Any>>> = const { RefCell::new(Vec::new()) };
}

impl<const D: usize> Drop for Hull<D> {
    fn drop(&mut self) {
        if self.facets.capacity() > SPARE_FACETS {
            return;
        }
        let mut b = Buffers {
            facets: std::mem::take(&mut self.facets),
            heap: std::mem::take(&mut self.heap).into_vec(),
            stamp: std::mem::take(&mut self.stamp),
            vis: std::mem::take(&mut self.vis),
            new: std::mem::take(&mut self.new),
            keys: std::mem::take(&mut self.keys),
            table: std::mem::take(&mut self.table),
            stack: std::mem::take(&mut self.stack),
            visible: std::mem::take(&mut self.visible),
            horizon: std::mem::take(&mut self.horizon),
            free: std::mem::take(&mut self.free),
            ids: std::mem::take(&mut self.ids),
            round: self.round,
        };
        b.free.clear();
        b.facets.clear();
        b.heap.clear();
        b.stamp.clear();
        b.vis.clear();
        let _ = SPARE.try_with(|s| {
            if let Ok(mut s) = s.try_borrow_mut() {
                if s.len() < 2 {
                    s.push(Box::new(b));
                }
            }
        });
    }
}

/// The hull, with scratch buffers reused across insertions.
pub(crate) struct Hull<const D: usize> {
    pub pts: Vec<[f64; D]>,
    pub facets: Vec<Facet<D>>,
    heap: BinaryHeap<Key>,
    /// An interior point (centroid of the initial simplex), for the fallback plane solve.
    c: [f64; D],
    /// Scale of the coordinates, for the drift check.
    scale: f64,
    stamp: Vec<u32>,
    vis: Vec<bool>,
    round: u32,
    stack: Vec<u32>,
    visible: Vec<u32>,
    horizon: Vec<(u32, usize, u32)>,
    new: Vec<Facet<D>>,
    keys: Vec<(u128, u32, u8)>,
    /// Slots of dead facets, reused by later insertions (the hull's memory stays the size of
    /// the live boundary; heap keys of reused slots are recognised by their offset).
    free: Vec<u32>,
    ids: Vec<u32>,
    /// Sub-ridge table `(key, new facet, sub-ridge, round)`: a slot is empty unless it was
    /// written in the current insertion's round, so the table is never cleared.
    table: Vec<(u128, u32, u8, u32)>,
    /// New facets with an offset at or above this are not queued: the caller's bound is
    /// already met over their part of the sphere (see [`Hull::frozen_min`]).
    pub freeze: f64,
    /// The smallest offset of a facet that was not queued (`+∞` if none): together with the
    /// queue's minimum a lower bound of the polytope's inradius.
    pub frozen_min: f64,
    /// Live facets.
    pub live: usize,
}

impl<const D: usize> Hull<D> {
    /// The hyperplane through the facet's vertices by a solve against the interior point.
    fn plane(&self, v: &[u32; D]) -> Option<([f64; D], f64, f64)> {
        let mut a = [[0.0; D]; D];
        for (row, &i) in a.iter_mut().zip(v) {
            *row = sub(&self.pts[i as usize], &self.c);
        }
        let w = solve(a, [1.0; D], D, 1e-15)?;
        let n = norm(&w);
        if !n.is_finite() || n == 0.0 {
            return None;
        }
        let mut normal = w;
        for x in normal.iter_mut() {
            *x /= n;
        }
        let (beta, offset) = self.constants(&normal, v);
        Some((normal, beta, offset))
    }

    /// Mean and minimum of `nᵀv` over the vertices.
    fn constants(&self, normal: &[f64; D], v: &[u32; D]) -> (f64, f64) {
        let (mut s, mut lo) = (0.0, f64::INFINITY);
        for &i in v {
            let t = dot(normal, &self.pts[i as usize]);
            s += t;
            lo = lo.min(t);
        }
        (s / D as f64, lo)
    }

    fn push(&mut self, f: Facet<D>) -> u32 {
        self.live += 1;
        let id = self.facets.len() as u32;
        self.heap.push(Key(f.offset, id));
        self.facets.push(f);
        self.stamp.push(0);
        self.vis.push(false);
        id
    }

    /// Initial simplex of `D + 1` affinely independent points.
    pub fn simplex(pts: Vec<[f64; D]>) -> Option<Self> {
        debug_assert!(pts.len() == D + 1 && D <= 6);
        let mut c = [0.0; D];
        let mut scale = 0.0f64;
        for p in &pts {
            for k in 0..D {
                c[k] += p[k] / (D + 1) as f64;
            }
            scale = scale.max(norm(p));
        }
        let b = Buffers::<D>::take();
        let mut h = Hull {
            pts,
            facets: b.facets,
            heap: BinaryHeap::from(b.heap),
            c,
            scale: scale.max(f64::MIN_POSITIVE),
            stamp: b.stamp,
            vis: b.vis,
            round: b.round,
            stack: b.stack,
            visible: b.visible,
            horizon: b.horizon,
            new: b.new,
            keys: b.keys,
            free: b.free,
            ids: b.ids,
            table: b.table,
            freeze: f64::INFINITY,
            frozen_min: f64::INFINITY,
            live: 0,
        };
        for k in 0..=D {
            let mut v = [0u32; D];
            let mut nb = [0u32; D];
            let mut j = 0;
            for i in 0..=D {
                if i != k {
                    v[j] = i as u32;
                    nb[j] = i as u32; // facet i is the one without vertex i
                    j += 1;
                }
            }
            let (normal, beta, offset) = h.plane(&v)?;
            h.push(Facet {
                v,
                nb,
                normal,
                beta,
                low: offset,
                offset,
                query: normal,
                alive: true,
            });
        }
        Some(h)
    }

    /// The live facet of smallest offset.
    pub fn min_facet(&mut self) -> Option<u32> {
        while let Some(Key(off, id)) = self.heap.peek() {
            let f = &self.facets[*id as usize];
            if f.alive && f.offset.to_bits() == off.to_bits() {
                return Some(*id);
            }
            self.heap.pop();
        }
        None
    }

    /// Takes facet `f` out of the heap (it stays in the hull): used for facets that cannot be
    /// refined numerically; the caller keeps their offset as a floor of the lower bound.
    pub fn retire(&mut self, f: u32) {
        if let Some(Key(_, id)) = self.heap.peek()
            && *id == f
        {
            self.heap.pop();
        }
    }

    /// The plane of the facet `ridge(f without a) + p` from the pencil of `f` and `g`, checked
    /// for drift against its vertices; a solve when the pencil is ill-conditioned. `lower` is
    /// the inradius bound before the insertion; once it is positive (the origin strictly inside)
    /// every new facet lies at least that far from the origin (the polytope grows, and the
    /// inradius with it), so an offset below it is rounding on a sliver facet, whose
    /// hyperplane the vertices cannot pin down. Such a facet keeps that plane for visibility
    /// tests, but takes as its bound and query direction the distance and direction of its
    /// simplex's minimum-norm point — well conditioned, and still a valid bound
    /// (`‖x‖ ≥ nᵀx ≥ min_v nᵀv` for every `x` in the simplex and any unit `n`).
    fn new_plane(
        &self,
        f: u32,
        g: u32,
        v: &[u32; D],
        p: &[f64; D],
        lower: f64,
    ) -> Option<NewPlane<D>> {
        let (n, beta, low) = self.pencil_plane(f, g, v, p).or_else(|| self.plane(v))?;
        if lower <= 0.0 || low >= lower * (1.0 - 1e-9) {
            return Some((n, beta, low, low, n));
        }
        let verts: Vec<[f64; D]> = v.iter().map(|&i| self.pts[i as usize]).collect();
        match nearest_point(&PointHull(&verts), 1e-12, 64) {
            Nearest::Separated { u, lower: dist, .. } if dist > low => {
                let (_, offset) = self.constants(&u, v);
                Some((n, beta, low, offset.max(low), u))
            }
            _ => Some((n, beta, low, low, n)),
        }
    }

    /// The pencil construction of [`Hull::new_plane`]; `None` when it drifted.
    fn pencil_plane(
        &self,
        f: u32,
        g: u32,
        v: &[u32; D],
        p: &[f64; D],
    ) -> Option<([f64; D], f64, f64)> {
        let (ff, fg) = (&self.facets[f as usize], &self.facets[g as usize]);
        // Heights within rounding of a plane (`p` on a flat face of `W` that many facets share,
        // see the coplanarity rule of the caller) count as zero: the pencil then gives that
        // plane itself, and the drift check below still guards the result.
        let lf = (dot(&ff.normal, p) - ff.beta).max(0.0);
        let lg = (dot(&fg.normal, p) - fg.beta).min(0.0);
        if lf - lg > 0.0 {
            let mut n = [0.0; D];
            for k in 0..D {
                n[k] = lf * fg.normal[k] - lg * ff.normal[k];
            }
            let len = norm(&n);
            if len.is_finite() && len > 0.0 {
                for x in n.iter_mut() {
                    *x /= len;
                }
                let beta = (lf * fg.beta - lg * ff.beta) / len;
                let mut drift = 0.0f64;
                let mut lo = f64::INFINITY;
                for &i in v {
                    let t = dot(&n, &self.pts[i as usize]);
                    drift = drift.max((t - beta).abs());
                    lo = lo.min(t);
                }
                if drift <= 1e-12 * self.scale {
                    return Some((n, beta, lo));
                }
            }
        }
        None
    }

    /// Beneath–beyond insertion of `p`, visible from facet `seed`, with `lower` the current
    /// inradius bound (see [`Hull::new_plane`]). `false` (and no change) when `seed` cannot
    /// see `p`, when a new facet would be numerically degenerate or when the horizon is
    /// inconsistent.
    pub fn insert(&mut self, p: [f64; D], seed: u32, eps: f64, lower: f64) -> bool {
        // the seed must see `p` by the same rule as its neighbours below: a point forced onto
        // a facet that cannot see it makes the polytope non-convex
        let fs = &self.facets[seed as usize];
        // (a NaN sees nothing)
        if dot(&fs.normal, &p).partial_cmp(&(fs.low - eps)) != Some(Ordering::Greater) {
            return false;
        }
        self.round = self.round.wrapping_add(1);
        if self.round == 0 {
            // the rounds carry on between hulls (see `Buffers`): after 2³² of them, start over
            self.table.iter_mut().for_each(|e| e.3 = 0);
            self.stamp.iter_mut().for_each(|t| *t = 0);
            self.round = 1;
        }
        let round = self.round;
        let pid = self.pts.len() as u32;
        let mut stack = std::mem::take(&mut self.stack);
        let mut visible = std::mem::take(&mut self.visible);
        let mut horizon = std::mem::take(&mut self.horizon);
        let mut new = std::mem::take(&mut self.new);
        let mut keys = std::mem::take(&mut self.keys);
        stack.clear();
        visible.clear();
        horizon.clear();
        new.clear();
        keys.clear();
        stack.push(seed);
        self.stamp[seed as usize] = round;
        self.vis[seed as usize] = true;
        while let Some(f) = stack.pop() {
            visible.push(f);
            for a in 0..D {
                let g = self.facets[f as usize].nb[a];
                let gi = g as usize;
                if self.stamp[gi] != round {
                    self.stamp[gi] = round;
                    let fg = &self.facets[gi];
                    // (eps > 0: a facet coplanar with p counts as visible; eps < 0: hidden)
                    self.vis[gi] = dot(&fg.normal, &p) > fg.low - eps;
                    if self.vis[gi] {
                        stack.push(g);
                    }
                }
                if !self.vis[gi] {
                    horizon.push((f, a, g));
                }
            }
        }
        // New facets: ridge (f without vertex a) + p; planes before mutating.
        self.pts.push(p);
        let mut ok = true;
        for &(f, a, g) in &horizon {
            let fv = self.facets[f as usize].v;
            let mut v = [0u32; D];
            let mut j = 0;
            for (i, &x) in fv.iter().enumerate() {
                if i != a {
                    v[j] = x;
                    j += 1;
                }
            }
            v[D - 1] = pid;
            let Some((normal, beta, low, offset, query)) = self.new_plane(f, g, &v, &p, lower)
            else {
                ok = false;
                break;
            };
            let mut nb = [u32::MAX; D];
            nb[D - 1] = g;
            new.push(Facet {
                v,
                nb,
                normal,
                beta,
                low,
                offset,
                query,
                alive: true,
            });
        }
        // Link new facets to each other through their sub-ridges (D − 2 ridge vertices + p),
        // each keyed by its vertex ids packed into a u128 (D − 2 ≤ 4 ids of 32 bits). Vertex
        // ids of every facet are ascending (the initial simplex's are, and a new facet is an
        // old one's ridge plus the newest point), so the keys need no sorting.
        if ok {
            for (k, f) in new.iter().enumerate() {
                for b in 0..D - 1 {
                    let mut ids = [u32::MAX; D];
                    let mut j = 0;
                    for (i, &x) in f.v[..D - 1].iter().enumerate() {
                        if i != b {
                            ids[j] = x;
                            j += 1;
                        }
                    }
                    debug_assert!(ids[..j].is_sorted());
                    let key = ids[..j].iter().fold(0u128, |s, &x| (s << 32) | x as u128);
                    keys.push((key, k as u32, b as u8));
                }
            }
            // slots for the new facets: dead ones first (not this round's: the horizon's
            // neighbour lists still name them), then fresh ones appended as placeholders
            let mut ids = std::mem::take(&mut self.ids);
            ids.clear();
            for _ in 0..new.len() {
                let id = match self.free.pop() {
                    Some(id) => id,
                    None => {
                        self.facets.push(new[0]);
                        self.facets.last_mut().expect("just pushed").alive = false;
                        self.stamp.push(0);
                        self.vis.push(false);
                        self.facets.len() as u32 - 1
                    }
                };
                ids.push(id);
            }
            // each sub-ridge is shared by exactly two new facets: pair them in an
            // open-addressing table (no sort, no clearing: slots of older rounds are empty)
            let cap = (2 * keys.len()).next_power_of_two().max(16);
            let mut table = std::mem::take(&mut self.table);
            if table.len() < cap {
                table.resize(cap, (0, 0, 0, 0)); // round 0 is never current
            }
            for &(key, k, b) in &keys {
                let h = (key as u64 ^ (key >> 64) as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
                let mut slot = (h >> 32) as usize & (cap - 1);
                loop {
                    let e = table[slot];
                    if e.3 != round {
                        table[slot] = (key, k, b, round);
                        break;
                    }
                    // (a sub-ridge on four new facets — a horizon pinched at a coplanar
                    // point — pairs them in order, first with second, third with fourth)
                    if e.0 == key && e.1 != u32::MAX {
                        let (k1, b1) = (e.1 as usize, e.2 as usize);
                        let (k2, b2) = (k as usize, b as usize);
                        new[k1].nb[b1] = ids[k2];
                        new[k2].nb[b2] = ids[k1];
                        table[slot].1 = u32::MAX;
                        break;
                    }
                    slot = (slot + 1) & (cap - 1);
                }
            }
            self.table = table;
            ok = !new.iter().any(|f| f.nb.contains(&u32::MAX));
            if ok {
                for &f in &visible {
                    self.facets[f as usize].alive = false;
                }
                for k in 0..new.len() {
                    let f = new[k];
                    let g = f.nb[D - 1] as usize;
                    let old = horizon[k].0;
                    for x in self.facets[g].nb.iter_mut() {
                        if *x == old {
                            *x = ids[k];
                            break;
                        }
                    }
                    if f.offset < self.freeze {
                        self.heap.push(Key(f.offset, ids[k]));
                    } else {
                        self.frozen_min = self.frozen_min.min(f.offset);
                    }
                    self.facets[ids[k] as usize] = f;
                }
                self.free.extend_from_slice(&visible);
                self.live = self.live + new.len() - visible.len();
            } else {
                // give the slots back (the placeholders stay dead)
                self.free.extend(ids.iter().rev());
            }
            self.ids = ids;
        }
        if !ok {
            self.pts.pop();
        }
        self.stack = stack;
        self.visible = visible;
        self.horizon = horizon;
        self.new = new;
        self.keys = keys;
        ok
    }
}

#[cfg(test)]
#[path = "inner_hull_tests.rs"]
mod tests;
