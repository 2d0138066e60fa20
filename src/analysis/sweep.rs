//! Eigenvalue sweeps over speed: the analysis at each speed (in parallel), mode tracking by
//! shape similarity, names settled per tracked branch, and critical speeds by root bracketing.
//!
//! # Points in parallel, results independent of the thread count
//!
//! The speeds are sorted and cut into chunks of [`CHUNK`] consecutive speeds. Each chunk starts
//! cold (the model's own start, e.g. a trim continued from rest) and continues warm from its
//! previous speed; chunks run on rayon's pool. The chunking does not depend on the number of
//! threads, so neither do the results.
//!
//! # Tracking
//!
//! One root per conjugate pair (Im λ ≥ 0) and per real root. Between neighbouring speeds, roots
//! are paired greedily by the cost (1 − MAC) + |Δλ| / max(|λ|, |λ′|, 1) (MAC of the
//! [`ModeShape`]s), cheapest first, pairs costing more than [`MATCH_LIMIT`] not at all. A root
//! left unpaired starts a branch, a branch left unpaired ends. Where two real roots merge into a
//! pair, the pair continues the more similar real root's branch and the other ends; where a
//! pair splits, one real root continues it.
//!
//! # Names
//!
//! Each root gets a name and confidence from its shape alone ([`classify`]). The name a root
//! carries is the one with the largest summed confidence over a window of ±[`NAME_WINDOW`]
//! speeds along its branch (so a single ambiguous shape does not flicker), and at each speed a
//! name only one mode may carry ([`ModeName::is_unique`]) that two roots both take stays with
//! the larger sum; the other takes its next candidate free at that speed, else `other`.
//!
//! Names thus follow the shape, branches the eigenvalue: through a crossing of two modes of
//! different shapes both keep their names and branches; where two modes veer (an avoided
//! crossing, in which the shapes are exchanged between the two eigenvalue curves) the names
//! change branch with the shapes. Names do not depend on the speed range swept beyond the
//! window. [`Sweep::branches`] gives each branch the name it carries at most of its speeds.
//!
//! In a steady turn the shapes mix lateral and in-plane motion and stop being a reliable guide;
//! a model that can give a *naming path* ([`SpeedModel::naming_path`]: straight running, then
//! the turn reached in steps, at one speed) has its modes tracked along that path at every
//! speed, each keeping the name it had in straight running at that speed
//! ([`track_inheriting`]), so weave and wobble in a turn are the modes that were weave and
//! wobble upright — and `wobble modes` in a turn names them the same way. The speeds are then
//! independent (run in parallel, one path each); branches over speed are only linked.
//!
//! # Critical speeds
//!
//! Where any tracked branch's real part changes sign between neighbouring speeds (neutral
//! roots left out), the crossing is refined by the Illinois variant of regula falsi on Re λ(V),
//! the root at each trial speed being the one most similar to the branch's root at the
//! bracket's nearer end; where the model fails between the two speeds, Re λ is interpolated
//! linearly instead.

use rayon::prelude::*;
use serde::Serialize;

use super::cornering::SteadyTurn;
use super::eigen::Complex64;
use std::collections::BTreeMap;

use super::modes::{
    classify, is_oscillatory, name_share, oscillation_names, ModeName, ModeShape, EFFECT_PRESENCE,
    NEUTRAL,
};

/// Speeds per chunk (see the module docs).
pub const CHUNK: usize = 16;

/// Largest pairing cost of two roots at neighbouring speeds that still continues a branch.
pub const MATCH_LIMIT: f64 = 1.2;

/// One eigenvalue (one per conjugate pair) at one speed. Serialized as its `real` (1/s) and
/// `imag` (rad/s) parts, `mode`, `uncertain`, `confidence`, `branch`, `frequency_hz` and
/// `damping_ratio` (the shape is left out: `wobble modes --json` prints it).
#[derive(Debug, Clone, PartialEq)]
pub struct Root {
    /// λ (1/s), Im λ ≥ 0.
    pub value: Complex64,
    /// Im λ / 2π (Hz).
    pub frequency_hz: f64,
    /// −Re λ / |λ|.
    pub damping_ratio: f64,
    /// The mode shape in physical coordinates.
    pub shape: ModeShape,
    /// The name from the shape alone, and its confidence.
    pub guess: (ModeName, f64),
    /// The settled name (after tracking; the guess until then).
    pub name: ModeName,
    /// True where the name is in doubt: in a steady turn, a name kept from straight running
    /// although the shape alone fits another name at least as well (printed `wobble?`).
    pub uncertain: bool,
    /// Index of the tracked branch (after tracking).
    pub branch: usize,
}

impl Root {
    /// A root from an eigenvalue and its shape, named from the shape.
    pub fn new(value: Complex64, shape: ModeShape) -> Self {
        let guess = classify(value, &shape);
        let modulus = value.norm();
        Root {
            value,
            frequency_hz: value.im.abs() / (2.0 * std::f64::consts::PI),
            damping_ratio: if modulus >= NEUTRAL {
                -value.re / modulus
            } else {
                0.0
            },
            shape,
            guess,
            name: guess.0,
            uncertain: false,
            branch: usize::MAX,
        }
    }

    /// Re λ > 0 and |λ| ≥ [`NEUTRAL`].
    pub fn is_unstable(&self) -> bool {
        self.value.re > 0.0 && !self.is_neutral()
    }

    /// |λ| < [`NEUTRAL`]: a motion that neither grows nor decays (the speed mode of a model
    /// without speed-dependent resistance); its damping ratio is reported as 0.
    pub fn is_neutral(&self) -> bool {
        self.value.norm() < NEUTRAL
    }

    /// How well the shape fits the settled name, in [0, 1] ([`name_share`]).
    pub fn confidence(&self) -> f64 {
        name_share(self.name, &self.shape)
    }

    /// The name as printed in tables: with a `?` where it is [uncertain](Root::uncertain).
    pub fn label(&self) -> String {
        if self.uncertain {
            format!("{}?", self.name)
        } else {
            self.name.to_string()
        }
    }

    /// Pairing cost with `other` (see the module docs).
    pub fn cost(&self, other: &Root) -> f64 {
        let scale = self.value.norm().max(other.value.norm()).max(1.0);
        (1.0 - self.shape.mac(&other.shape)) + (self.value - other.value).norm() / scale
    }
}

impl Serialize for Root {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        #[derive(Serialize)]
        struct Record {
            real: f64,
            imag: f64,
            mode: ModeName,
            uncertain: bool,
            confidence: f64,
            branch: usize,
            frequency_hz: f64,
            damping_ratio: f64,
        }
        Record {
            real: self.value.re,
            imag: self.value.im,
            mode: self.name,
            uncertain: self.uncertain,
            confidence: self.confidence(),
            branch: self.branch,
            frequency_hz: self.frequency_hz,
            damping_ratio: self.damping_ratio,
        }
        .serialize(serializer)
    }
}

/// The eigen analysis at one speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpeedPoint {
    /// Forward speed (m/s).
    pub speed: f64,
    /// The roots, sorted by frequency then real part.
    #[serde(rename = "eigenvalues")]
    pub roots: Vec<Root>,
    /// The linearization's relative truncation-error estimate.
    pub linearization_error: f64,
    /// States left out of the eigen analysis because they cannot move (their rows of A are
    /// zero; see [`crate::analysis::eigen::eigen_without_frozen`]).
    #[serde(skip)]
    pub frozen: Vec<String>,
}

/// The points of a naming path (straight running first, the operating point last) and the
/// operating point's equilibrium.
pub type NamingPath<W> = (Vec<SpeedPoint>, W);

/// A model whose straight running (or steady turn) can be analysed at any speed.
pub trait SpeedModel: Sync {
    /// What carries over from one speed to the next (a trim to start from).
    type Warm: Clone + Send + Sync;
    /// Why a speed could not be analysed.
    type Error: std::error::Error + Send + Sync + 'static;

    /// The eigen analysis at `speed` (m/s), started from `warm` (a neighbouring speed's) if
    /// given; returns what the next speed can start from.
    fn analyse(
        &self,
        speed: f64,
        warm: Option<&Self::Warm>,
    ) -> Result<(SpeedPoint, Self::Warm), Self::Error>;

    /// Points at `speed` leading from an operating point whose modes are named well by their
    /// shapes (straight running) to this model's operating point, the last one being it, with
    /// that point's equilibrium. When given, the modes at each speed inherit their names along
    /// this path (see the module docs); `None` (the default): names come from the shapes. A
    /// model gives a path at every speed or at none.
    fn naming_path(&self, _speed: f64) -> Option<Result<NamingPath<Self::Warm>, Self::Error>> {
        None
    }

    /// The steady turn an equilibrium is, for models about steady turns (`None`: straight
    /// running).
    fn steady_turn<'w>(&self, _warm: &'w Self::Warm) -> Option<&'w SteadyTurn> {
        None
    }
}

/// The eigen analysis at one `speed` (m/s) with the names settled among its roots —
/// inherited along the model's naming path if it has one, else from the shapes — and its
/// equilibrium: what `wobble modes` shows, named as a sweep through that speed names it.
pub fn analyse_point<M: SpeedModel>(
    model: &M,
    speed: f64,
) -> Result<(SpeedPoint, M::Warm), M::Error> {
    if let Some(path) = model.naming_path(speed) {
        return Ok(named_operating_point(path?));
    }
    let (point, warm) = model.analyse(speed, None)?;
    let mut points = [point];
    track(&mut points);
    let [point] = points;
    Ok((point, warm))
}

/// The operating point of a naming path (its last point) with the names inherited along the
/// path ([`track_inheriting`]), and its equilibrium.
fn named_operating_point<W>((mut path, warm): NamingPath<W>) -> (SpeedPoint, W) {
    track_inheriting(&mut path);
    let point = path.pop().expect("a path ends at its operating point");
    (point, warm)
}

/// A speed of a sweep that could not be analysed, and why; the sweep goes on without it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpeedFailure {
    /// The speed (m/s).
    pub speed: f64,
    /// Why (the model's error, in words).
    pub reason: String,
}

/// A point where a mode's real part crosses zero.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalSpeed {
    /// The mode (its name on the unstable side of the crossing).
    pub mode: ModeName,
    /// The tracked branch that crosses ([`Root::branch`]).
    pub branch: usize,
    /// Speed of the crossing (m/s).
    pub speed: f64,
    /// True when the mode is unstable above this speed (Re λ rising through 0).
    pub unstable_above: bool,
    /// Frequency at the crossing (Hz).
    pub frequency_hz: f64,
    /// False when the crossing could not be refined (the model failed between the two
    /// bracketing speeds): `speed` is then the linear interpolation of Re λ between them.
    pub refined: bool,
}

/// A tracked sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sweep {
    /// The points, by increasing speed.
    pub points: Vec<SpeedPoint>,
    /// The name each branch carries at most of its speeds (index = [`Root::branch`]).
    pub branches: Vec<ModeName>,
    /// Critical speeds, by increasing speed.
    #[serde(rename = "critical_speeds")]
    pub critical: Vec<CriticalSpeed>,
    /// The speeds that could not be analysed (left out of `points`), by increasing speed.
    pub failures: Vec<SpeedFailure>,
}

/// The header of a sweep's CSV (`wobble sweep --csv`): speed (m/s), mode, real (1/s), imag
/// (rad/s), frequency_hz (Hz), damping_ratio (-), branch (tracked-root index).
pub const CSV_HEADER: &str = "speed,mode,real,imag,frequency_hz,damping_ratio,branch";

impl Sweep {
    /// One CSV row per root (one per conjugate pair, imag ≥ 0), each after `lead` (a leading
    /// column with its comma, or empty), by speed then root order; numbers in the shortest
    /// form that reads back to the same `f64`. The rows of `wobble sweep --csv` under
    /// [`CSV_HEADER`].
    pub fn write_csv_rows(&self, lead: &str, w: &mut dyn std::io::Write) -> std::io::Result<()> {
        for p in &self.points {
            for r in &p.roots {
                writeln!(
                    w,
                    "{lead}{},{},{},{},{},{},{}",
                    p.speed,
                    r.name,
                    r.value.re,
                    r.value.im,
                    r.frequency_hz,
                    r.damping_ratio,
                    r.branch
                )?;
            }
        }
        Ok(())
    }
}

/// The outcome of one speed: its point and what the next speed starts from, or why it failed.
type Outcome<W> = Result<(SpeedPoint, W), SpeedFailure>;

/// Runs `model` at every speed (sorted ascending, duplicates removed), tracks and names the
/// modes and finds the critical speeds. A speed that cannot be analysed is listed in
/// [`Sweep::failures`] and left out; the others are kept (a chunk goes on from its last good
/// speed). `progress` is called once per finished speed (from any thread). Runs on the current
/// rayon pool.
pub fn sweep<M: SpeedModel>(model: &M, speeds: &[f64], progress: &(dyn Fn() + Sync)) -> Sweep {
    let mut sorted = speeds.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    let failure = |speed: f64, e: M::Error| SpeedFailure {
        speed,
        reason: e.to_string(),
    };
    // a model that names by path does so at every speed: the first speed's path, computed
    // once, says which kind this is and is the first point
    let first_path = sorted.first().and_then(|&v| model.naming_path(v));
    let named_by_path = first_path.is_some();
    let outcomes: Vec<Outcome<M::Warm>> = if let Some(first) = first_path {
        // every speed on its own: the path from straight running, names inherited along it
        let inherit = |speed: f64, path: Result<NamingPath<M::Warm>, M::Error>| {
            let result = path
                .map(named_operating_point)
                .map_err(|e| failure(speed, e));
            progress();
            result
        };
        let mut out = vec![inherit(sorted[0], first)];
        out.par_extend(sorted[1..].par_iter().map(|&speed| {
            let path = model
                .naming_path(speed)
                .expect("a model gives a naming path at every speed or at none");
            inherit(speed, path)
        }));
        out
    } else {
        let chunks: Vec<Vec<Outcome<M::Warm>>> = sorted
            .par_chunks(CHUNK)
            .map(|chunk| {
                let mut out: Vec<Outcome<M::Warm>> = Vec::with_capacity(chunk.len());
                let mut warm: Option<M::Warm> = None;
                for &speed in chunk {
                    let result = model.analyse(speed, warm.as_ref());
                    if let Ok((_, w)) = &result {
                        warm = Some(w.clone());
                    }
                    out.push(result.map_err(|e| failure(speed, e)));
                    progress();
                }
                out
            })
            .collect();
        chunks.into_iter().flatten().collect()
    };
    let mut points = Vec::with_capacity(outcomes.len());
    let mut warms = Vec::with_capacity(outcomes.len());
    let mut failures = Vec::new();
    for outcome in outcomes {
        match outcome {
            Ok((point, warm)) => {
                points.push(point);
                warms.push(warm);
            }
            Err(f) => failures.push(f),
        }
    }
    let branches = if named_by_path {
        let count = link(&mut points);
        branch_names(&points, count)
    } else {
        track(&mut points)
    };
    let critical = critical_speeds(model, &points, &warms);
    Sweep {
        points,
        branches,
        critical,
        failures,
    }
}

/// Links the roots of neighbouring points into branches and settles the names (see the module
/// docs); returns the name each branch carries at most of its speeds.
pub fn track(points: &mut [SpeedPoint]) -> Vec<ModeName> {
    let count = link(points);
    settle_names(points, count);
    branch_names(points, count)
}

/// Links the roots of neighbouring points into branches (sets [`Root::branch`], see the module
/// docs); returns the number of branches. Names are left as they are.
pub fn link(points: &mut [SpeedPoint]) -> usize {
    for r in points.iter_mut().flat_map(|p| &mut p.roots) {
        r.branch = usize::MAX;
    }
    let mut next_branch = 0;
    for k in 0..points.len() {
        if k == 0 {
            for r in &mut points[0].roots {
                r.branch = next_branch;
                next_branch += 1;
            }
            continue;
        }
        let (before, after) = points.split_at_mut(k);
        let prev = &before[k - 1].roots;
        let cur = &mut after[0].roots;
        let mut costs: Vec<(f64, usize, usize)> = Vec::with_capacity(prev.len() * cur.len());
        for (i, p) in prev.iter().enumerate() {
            for (j, c) in cur.iter().enumerate() {
                costs.push((p.cost(c), i, j));
            }
        }
        costs.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        let mut prev_used = vec![false; prev.len()];
        for (cost, i, j) in costs {
            if cost > MATCH_LIMIT || prev_used[i] || cur[j].branch != usize::MAX {
                continue;
            }
            prev_used[i] = true;
            cur[j].branch = prev[i].branch;
        }
        for r in cur.iter_mut().filter(|r| r.branch == usize::MAX) {
            r.branch = next_branch;
            next_branch += 1;
        }
    }
    next_branch
}

/// Links the points into branches like [`track`], then gives every branch the name it has at
/// its first point (so names set where shapes are clear carry along the whole path); a unique
/// name already carried at a point by an inherited branch is not given to a branch that starts
/// later (it takes `other`). At the last point (the operating point) a clear shape then
/// overrules an inherited name it contradicts ([`reconcile_with_shapes`]). Returns each
/// branch's inherited name.
pub fn track_inheriting(points: &mut [SpeedPoint]) -> Vec<ModeName> {
    let count = link(points);
    settle_names(points, count);
    let mut names: Vec<Option<ModeName>> = vec![None; count];
    for p in points.iter_mut() {
        let inherited: Vec<ModeName> = p
            .roots
            .iter()
            .filter_map(|r| names[r.branch])
            .filter(|n| n.is_unique())
            .collect();
        for r in &mut p.roots {
            let name = *names[r.branch].get_or_insert_with(|| {
                if r.name.is_unique() && inherited.contains(&r.name) {
                    ModeName::Other
                } else {
                    r.name
                }
            });
            r.name = name;
        }
    }
    if let Some(last) = points.last_mut() {
        reconcile_with_shapes(&mut last.roots);
    }
    names
        .into_iter()
        .map(|n| n.unwrap_or(ModeName::Other))
        .collect()
}

/// Weight of a name inherited from straight running against the shape's own guess, as a
/// share of the squared amplitude: the shape overrules the inherited name only when it fits
/// its guess by more than this margin better.
pub const INHERITANCE_WEIGHT: f64 = 0.2;

/// Settles the names at one point between the names the roots inherited and their shapes'
/// guesses (decision 20). Each root claims its inherited name with the score
/// `name_share + INHERITANCE_WEIGHT` and its guess — when that is a motion name (not
/// `tyre-lag` or `other`) — with its `name_share`; claims are granted strongest first, a name
/// only one mode may carry once. A root whose claims were both taken is `other`. A root keeps
/// its inherited name against a guess that fits its shape at least as well only by the
/// inheritance weight: it is marked [uncertain](Root::uncertain).
pub fn reconcile_with_shapes(roots: &mut [Root]) {
    let mut claims: Vec<(f64, usize, ModeName)> = Vec::new();
    for (j, r) in roots.iter().enumerate() {
        claims.push((name_share(r.name, &r.shape) + INHERITANCE_WEIGHT, j, r.name));
        let guess = r.guess.0;
        if guess != r.name && !matches!(guess, ModeName::TyreLag | ModeName::Other) {
            claims.push((name_share(guess, &r.shape), j, guess));
        }
    }
    claims.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    let mut chosen: Vec<Option<ModeName>> = vec![None; roots.len()];
    let mut taken: Vec<ModeName> = Vec::new();
    for (_, j, name) in claims {
        if chosen[j].is_some() || (name.is_unique() && taken.contains(&name)) {
            continue;
        }
        chosen[j] = Some(name);
        taken.push(name);
    }
    for (r, name) in roots.iter_mut().zip(chosen) {
        let name = name.unwrap_or(ModeName::Other);
        let guess = r.guess.0;
        r.uncertain = name != guess
            && !matches!(guess, ModeName::TyreLag | ModeName::Other)
            && name_share(guess, &r.shape) >= name_share(name, &r.shape);
        r.name = name;
    }
}

/// Half-width (points) of the window along a branch over which the shape names are pooled.
pub const NAME_WINDOW: usize = 2;

/// Sets every root's name (see the module docs): the name with the largest summed confidence
/// over the root's window of its branch, then at each speed a unique name claimed twice stays
/// with the larger sum and the other root takes its next name free at that speed, else `other`.
fn settle_names(points: &mut [SpeedPoint], count: usize) {
    // the (point, root) indices of each branch, by speed
    let mut members: Vec<Vec<(usize, usize)>> = vec![Vec::new(); count];
    for (k, p) in points.iter().enumerate() {
        for (j, r) in p.roots.iter().enumerate() {
            members[r.branch].push((k, j));
        }
    }
    // ranked[k][j]: the pooled (name, score) candidates of root j at point k, best first
    let mut ranked: Vec<Vec<Vec<(ModeName, f64)>>> = points
        .iter()
        .map(|p| vec![Vec::new(); p.roots.len()])
        .collect();
    for branch in &members {
        for (pos, &(k, j)) in branch.iter().enumerate() {
            let window =
                &branch[pos.saturating_sub(NAME_WINDOW)..(pos + NAME_WINDOW + 1).min(branch.len())];
            let mut score: BTreeMap<ModeName, f64> = BTreeMap::new();
            for &(kk, jj) in window {
                let (name, confidence) = points[kk].roots[jj].guess;
                *score.entry(name).or_default() += confidence.max(1e-6);
            }
            let mut candidates: Vec<(ModeName, f64)> = score.into_iter().collect();
            // best first; ties go to the root's own guess, then to the name order
            let own = points[k].roots[j].guess.0;
            candidates.sort_by(|a, b| {
                b.1.total_cmp(&a.1)
                    .then((b.0 == own).cmp(&(a.0 == own)))
                    .then(a.0.cmp(&b.0))
            });
            ranked[k][j] = candidates;
        }
    }
    for (p, ranked) in points.iter_mut().zip(&ranked) {
        let mut claims: Vec<(f64, usize, usize, ModeName)> = ranked
            .iter()
            .enumerate()
            .flat_map(|(j, c)| {
                c.iter()
                    .enumerate()
                    .map(move |(rank, (n, s))| (*s, rank, j, *n))
            })
            .collect();
        // strongest claims first; at equal strength a root's better-ranked name first
        claims.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        let mut named = vec![false; p.roots.len()];
        let mut taken: Vec<ModeName> = Vec::new();
        for (_, _, j, name) in claims {
            if named[j] || (name.is_unique() && taken.contains(&name)) {
                continue;
            }
            p.roots[j].name = name;
            named[j] = true;
            taken.push(name);
        }
        for (r, named) in p.roots.iter_mut().zip(named) {
            if !named {
                r.name = second_chance(r, &mut taken);
            }
        }
    }
}

/// The name of a root that lost every name it claimed: if it oscillates, the mode of the
/// largest effect coordinate in its shape that moves at least [`EFFECT_PRESENCE`] of its largest
/// tyre lag and whose name no other root took (a rider or structural mode that drags the
/// steering along, so that steer outweighs its own coordinate, or two compliances that move
/// together); else the free oscillation name of its plane with the largest share of the shape
/// (at least a quarter: where wobble and rear wobble exchange their shapes, two roots may both
/// claim `wobble`); an oscillation whose largest amplitude is a tyre lag, `tyre-lag`; else
/// `other`.
fn second_chance(root: &Root, taken: &mut Vec<ModeName>) -> ModeName {
    if root.value.norm() < NEUTRAL || !is_oscillatory(root.value) {
        return ModeName::Other;
    }
    let lag = root.shape.largest_lag();
    let mut effects: Vec<_> = root
        .shape
        .effects()
        .iter()
        .filter(|e| e.value.norm() >= EFFECT_PRESENCE * lag)
        .collect();
    effects.sort_by(|a, b| b.value.norm().total_cmp(&a.value.norm()));
    let free = effects
        .iter()
        .map(|e| ModeName::Effect(e.mode))
        .find(|n| !taken.contains(n));
    // else the free oscillation name of its plane that fits its shape best
    let free = free.or_else(|| {
        oscillation_names(root.shape.is_lateral())
            .iter()
            .filter(|n| !taken.contains(n))
            .map(|n| (*n, name_share(*n, &root.shape)))
            .filter(|(_, share)| *share >= SECOND_CHANCE_SHARE)
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(n, _)| n)
    });
    match free {
        Some(name) => {
            taken.push(name);
            name
        }
        // an oscillation of a tyre's lag against a compliance or the frame
        None if lag >= root.shape.largest_mechanical() => ModeName::TyreLag,
        None => ModeName::Other,
    }
}

/// Smallest share of its squared amplitude a root that lost its claims must have in the
/// coordinates that define a free name to take it ([`second_chance`]).
const SECOND_CHANCE_SHARE: f64 = 0.25;

/// The name each branch carries at most of its speeds (ties: the name first in
/// [`ModeName`]'s order).
fn branch_names(points: &[SpeedPoint], count: usize) -> Vec<ModeName> {
    let mut tally: Vec<BTreeMap<ModeName, usize>> = vec![BTreeMap::new(); count];
    for p in points {
        for r in &p.roots {
            *tally[r.branch].entry(r.name).or_default() += 1;
        }
    }
    tally
        .iter()
        .map(|t| {
            t.iter()
                .rev()
                .max_by_key(|(_, n)| **n)
                .map_or(ModeName::Other, |(name, _)| *name)
        })
        .collect()
}

/// The critical speeds of every branch (see the module docs); neutral roots (the speed mode)
/// are left out.
fn critical_speeds<M: SpeedModel>(
    model: &M,
    points: &[SpeedPoint],
    warms: &[M::Warm],
) -> Vec<CriticalSpeed> {
    let mut found = Vec::new();
    for k in 1..points.len() {
        for left in &points[k - 1].roots {
            let Some(right) = points[k].roots.iter().find(|r| r.branch == left.branch) else {
                continue;
            };
            if left.is_neutral() || right.is_neutral() {
                continue;
            }
            let (a, b) = (left.value.re, right.value.re);
            if (a > 0.0) == (b > 0.0) {
                continue;
            }
            let unstable_side = if b > 0.0 { right } else { left };
            let ends = [(points[k - 1].speed, left), (points[k].speed, right)];
            let (speed, frequency_hz, refined) =
                match refine(model, ends, [&warms[k - 1], &warms[k]]) {
                    Ok((v, f)) => (v, f, true),
                    Err(_) => {
                        let (va, vb) = (ends[0].0, ends[1].0);
                        let t = a / (a - b);
                        let f = left.frequency_hz + t * (right.frequency_hz - left.frequency_hz);
                        (va + t * (vb - va), f, false)
                    }
                };
            found.push(CriticalSpeed {
                mode: unstable_side.name,
                branch: left.branch,
                speed,
                unstable_above: b > 0.0,
                frequency_hz,
                refined,
            });
        }
    }
    found.sort_by(|a, b| a.speed.total_cmp(&b.speed).then(a.branch.cmp(&b.branch)));
    found
}

/// Speed (m/s) and frequency (Hz) where the branch through the two bracketing roots crosses
/// Re λ = 0.
fn refine<M: SpeedModel>(
    model: &M,
    ends: [(f64, &Root); 2],
    warms: [&M::Warm; 2],
) -> Result<(f64, f64), M::Error> {
    let (mut va, mut ra) = (ends[0].0, ends[0].1.clone());
    let (mut vb, mut rb) = (ends[1].0, ends[1].1.clone());
    let (mut fa, mut fb) = (ra.value.re, rb.value.re);
    let mut side = 0_i8;
    for _ in 0..60 {
        if (vb - va).abs() <= 1e-10 * va.abs().max(1.0) {
            break;
        }
        let v = (va * fb - vb * fa) / (fb - fa);
        let v = if v > va.min(vb) && v < va.max(vb) {
            v
        } else {
            0.5 * (va + vb)
        };
        let near_a = (v - va).abs() <= (vb - v).abs();
        let (reference, warm) = if near_a {
            (&ra, warms[0])
        } else {
            (&rb, warms[1])
        };
        let (point, _) = model.analyse(v, Some(warm))?;
        let Some(root) = point
            .roots
            .into_iter()
            .min_by(|x, y| reference.cost(x).total_cmp(&reference.cost(y)))
        else {
            break;
        };
        let f = root.value.re;
        if f == 0.0 {
            return Ok((v, root.frequency_hz));
        }
        if (f > 0.0) == (fa > 0.0) {
            va = v;
            fa = f;
            ra = root;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            vb = v;
            fb = f;
            rb = root;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    let (v, r) = if fa.abs() <= fb.abs() {
        (va, &ra)
    } else {
        (vb, &rb)
    };
    Ok((v, r.frequency_hz))
}
