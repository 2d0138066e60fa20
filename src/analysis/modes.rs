//! Mode names from mode shapes: which physical motion an eigenpair is.
//!
//! An eigenvector of a state matrix mixes units (rad, m, rad/s, m/s, slips), so it is first
//! turned into a [`ModeShape`]: the complex amplitude of each physical [`Coordinate`] in
//! comparable, dimensionless units — angles in rad, slips as they are (tan α′ and κ′ are slip
//! angles and ratios), lengths divided by the wheelbase, wheel spin angles times the wheel
//! radius over the wheelbase. Ignorable coordinates that are not states (yaw, lateral and
//! forward displacement, spin angles) come from their rates divided by λ. A model supplies the
//! conversion ([`crate::analysis::sweep::SpeedModel`]); [`classify`] then names the shape.
//!
//! # Rules
//!
//! With |·| the amplitude of a coordinate, *frame* = max(|roll|, |yaw|):
//! - |λ| below 1e-6 1/s: `other` (a neutral motion such as the speed mode).
//! - Out-of-plane when the lateral coordinates (roll, yaw, steer, lateral, front and rear
//!   tan α′) carry at least half of the squared amplitude, otherwise in-plane.
//! - Out-of-plane, oscillatory: `weave` for a model with knife-edge wheels (the benchmark
//!   bicycle: its one lateral oscillation); else `wobble` when steer ≥ 3·frame and steer ≥ rear tan α′ (the
//!   front assembly oscillates, the frame hardly follows); `rear-wobble` when rear tan α′ ≥
//!   steer and ≥ frame (the rear tyre's lag drives a yaw–lateral oscillation of the frame);
//!   otherwise `weave` (roll, yaw and steer together).
//! - Out-of-plane, real: `tyre-lag` when a tan α′ dominates; `castor` when steer ≥ 3·frame;
//!   otherwise `capsize`.
//! - In-plane: `tyre-lag` when a longitudinal lag κ′ exceeds the body motion or a wheel spin is
//!   more than twice it (spin follows pitch and bounce kinematically);
//!   `front-hop` / `rear-hop` when a wheel moves more than the frame above it (tyre deflection
//!   rather than suspension travel); otherwise `bounce` when the frame above both axles moves in
//!   phase (Re(w_f·w̄_r) ≥ 0), `pitch` when in anti-phase.
//!
//! - Before all of these: a mode whose largest mechanical amplitude (tyre lags left out) is a
//!   coordinate an effect adds, at least a tenth of the largest lag, is that effect's mode ([`ModeName::Effect`]: `frame-twist`,
//!   `rider-lean`, …).
//!
//! Each name comes with a confidence in [0, 1] (the share of the squared amplitude in the
//! coordinates that decided it), used to settle which of two candidates keeps a name that
//! only one mode may have (see [`ModeName::is_unique`]). Names along a speed sweep are then
//! settled per tracked branch (see [`crate::analysis::sweep`]).

use super::eigen::Complex64;
use crate::vehicle::effects::Plane;

/// The names a mode can have (serialized as printed: `rear-wobble`, `tyre-lag`, …).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ModeName {
    /// Low-frequency roll–yaw–steer oscillation.
    Weave,
    /// Front-assembly steer oscillation.
    Wobble,
    /// Rear-frame yaw–lateral oscillation driven by the rear tyre's lag.
    RearWobble,
    /// Real, roll/yaw: the slow fall over (or recovery) of the whole machine.
    Capsize,
    /// Real, steer: the fast self-alignment of the front assembly.
    Castor,
    /// In-plane, the frame above both axles moving in phase.
    Bounce,
    /// In-plane, the frame above the axles moving in anti-phase.
    Pitch,
    /// Front wheel moving on its tyre more than the frame above it.
    FrontHop,
    /// Rear wheel likewise.
    RearHop,
    /// Dominated by the coordinate an effect adds (`frame-twist`, `rider-lean`, …): the mode
    /// name the effect gives its joint.
    Effect(&'static str),
    /// Dominated by a tyre's slip lag or a wheel's spin against its slip.
    TyreLag,
    /// Anything else (the neutral speed mode, unclear shapes).
    Other,
    /// A mode identified from a measured time history that no model mode was matched to:
    /// `mode1`, `mode2`, … (1 ≤ k ≤ [`MAX_IDENTIFIED`]; see [`crate::identify`]). Only a
    /// measurement file carries it, never a model root.
    Identified(u16),
}

/// The largest k of [`ModeName::Identified`] (`mode1` … `mode99`).
pub const MAX_IDENTIFIED: u16 = 99;

/// `modeK` for k = 1 … [`MAX_IDENTIFIED`], made once (a name is a `&'static str`).
fn identified_name(k: u16) -> &'static str {
    static NAMES: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    let names = NAMES.get_or_init(|| (1..=MAX_IDENTIFIED).map(|k| format!("mode{k}")).collect());
    &names[usize::from(k.clamp(1, MAX_IDENTIFIED) - 1)]
}

impl ModeName {
    /// Every name of the base model, in the order used for tables and legends (the effects'
    /// names, [`ModeName::Effect`], come after the rear hop).
    pub const ALL: [ModeName; 11] = [
        ModeName::Weave,
        ModeName::Wobble,
        ModeName::RearWobble,
        ModeName::Capsize,
        ModeName::Castor,
        ModeName::Bounce,
        ModeName::Pitch,
        ModeName::FrontHop,
        ModeName::RearHop,
        ModeName::TyreLag,
        ModeName::Other,
    ];

    /// The name as printed (`rear-wobble`, `tyre-lag`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            ModeName::Weave => "weave",
            ModeName::Wobble => "wobble",
            ModeName::RearWobble => "rear-wobble",
            ModeName::Capsize => "capsize",
            ModeName::Castor => "castor",
            ModeName::Bounce => "bounce",
            ModeName::Pitch => "pitch",
            ModeName::FrontHop => "front-hop",
            ModeName::RearHop => "rear-hop",
            ModeName::Effect(name) => name,
            ModeName::TyreLag => "tyre-lag",
            ModeName::Other => "other",
            ModeName::Identified(k) => identified_name(k),
        }
    }

    /// The name printed as `name` (`weave`, `rear-wobble`, an effect's mode such as
    /// `frame-twist`), if there is one.
    pub fn parse(name: &str) -> Option<ModeName> {
        ModeName::ALL
            .iter()
            .copied()
            .find(|n| n.as_str() == name)
            .or_else(|| {
                crate::vehicle::effects::mode_names()
                    .into_iter()
                    .find(|m| *m == name)
                    .map(ModeName::Effect)
            })
    }

    /// As [`ModeName::parse`], also taking the names of identified modes without a model
    /// partner (`mode1` … `mode99`, [`ModeName::Identified`]): what a measurement file may hold.
    pub fn parse_measured(name: &str) -> Option<ModeName> {
        ModeName::parse(name).or_else(|| {
            let k: u16 = name.strip_prefix("mode")?.parse().ok()?;
            let named = ModeName::Identified(k);
            ((1..=MAX_IDENTIFIED).contains(&k) && named.as_str() == name).then_some(named)
        })
    }

    /// Every name a mode can have, as printed: the base names, then the effects' modes.
    pub fn all_names() -> Vec<&'static str> {
        let mut out: Vec<&'static str> = ModeName::ALL.iter().map(|n| n.as_str()).collect();
        out.extend(crate::vehicle::effects::mode_names());
        out
    }

    /// True for names at most one mode may carry at a speed. Castor is not unique: a machine
    /// can have two real steer roots (they merge into the wobble pair as the speed rises).
    pub fn is_unique(self) -> bool {
        !matches!(
            self,
            ModeName::Castor | ModeName::TyreLag | ModeName::Other | ModeName::Identified(_)
        )
    }

    /// The coordinate that mode-shape phases are given relative to (for an effect's mode, the
    /// effect's coordinate: see [`ModeShape::dominant`]).
    pub fn reference(self) -> Coordinate {
        match self {
            ModeName::Wobble | ModeName::Castor => Coordinate::Steer,
            ModeName::Weave | ModeName::Capsize | ModeName::RearWobble => Coordinate::Roll,
            ModeName::Bounce => Coordinate::RearSprung,
            ModeName::Pitch => Coordinate::Pitch,
            ModeName::FrontHop => Coordinate::FrontWheel,
            ModeName::RearHop => Coordinate::RearWheel,
            ModeName::TyreLag | ModeName::Other | ModeName::Effect(_) | ModeName::Identified(_) => {
                Coordinate::Roll
            }
        }
    }
}

impl serde::Serialize for ModeName {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

impl std::fmt::Display for ModeName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A physical coordinate of a mode shape (all dimensionless, see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Coordinate {
    /// Roll angle of the rear frame (rad).
    Roll,
    /// Yaw angle (rad).
    Yaw,
    /// Steer angle (rad).
    Steer,
    /// Lateral displacement of the rear-frame origin / wheelbase.
    Lateral,
    /// Front lagged tan α′.
    FrontSlipLag,
    /// Rear lagged tan α′.
    RearSlipLag,
    /// Pitch angle (rad).
    Pitch,
    /// Vertical displacement of the rear frame above the front axle / wheelbase.
    FrontSprung,
    /// Vertical displacement of the rear frame above the rear axle / wheelbase.
    RearSprung,
    /// Vertical displacement of the front wheel centre / wheelbase.
    FrontWheel,
    /// Vertical displacement of the rear wheel centre / wheelbase.
    RearWheel,
    /// Front lagged κ′.
    FrontSpinLag,
    /// Rear lagged κ′.
    RearSpinLag,
    /// Front wheel spin angle relative to its carrier × radius / wheelbase.
    FrontSpin,
    /// Rear wheel spin angle × radius / wheelbase.
    RearSpin,
    /// Forward displacement / wheelbase.
    Forward,
}

impl Coordinate {
    /// Every coordinate, in the order of a shape vector.
    pub const ALL: [Coordinate; 16] = [
        Coordinate::Roll,
        Coordinate::Yaw,
        Coordinate::Steer,
        Coordinate::Lateral,
        Coordinate::FrontSlipLag,
        Coordinate::RearSlipLag,
        Coordinate::Pitch,
        Coordinate::FrontSprung,
        Coordinate::RearSprung,
        Coordinate::FrontWheel,
        Coordinate::RearWheel,
        Coordinate::FrontSpinLag,
        Coordinate::RearSpinLag,
        Coordinate::FrontSpin,
        Coordinate::RearSpin,
        Coordinate::Forward,
    ];

    /// Name as printed.
    pub fn as_str(self) -> &'static str {
        match self {
            Coordinate::Roll => "roll",
            Coordinate::Yaw => "yaw",
            Coordinate::Steer => "steer",
            Coordinate::Lateral => "lateral",
            Coordinate::FrontSlipLag => "front_tan_alpha_lag",
            Coordinate::RearSlipLag => "rear_tan_alpha_lag",
            Coordinate::Pitch => "pitch",
            Coordinate::FrontSprung => "frame_above_front_axle",
            Coordinate::RearSprung => "frame_above_rear_axle",
            Coordinate::FrontWheel => "front_wheel_vertical",
            Coordinate::RearWheel => "rear_wheel_vertical",
            Coordinate::FrontSpinLag => "front_kappa_lag",
            Coordinate::RearSpinLag => "rear_kappa_lag",
            Coordinate::FrontSpin => "front_spin",
            Coordinate::RearSpin => "rear_spin",
            Coordinate::Forward => "forward",
        }
    }

    /// True for the four tyre lags (tan α′ and κ′ front and rear).
    pub fn is_lag(self) -> bool {
        matches!(
            self,
            Coordinate::FrontSlipLag
                | Coordinate::RearSlipLag
                | Coordinate::FrontSpinLag
                | Coordinate::RearSpinLag
        )
    }

    /// True for the out-of-plane (lateral) coordinates.
    pub fn is_lateral(self) -> bool {
        matches!(
            self,
            Coordinate::Roll
                | Coordinate::Yaw
                | Coordinate::Steer
                | Coordinate::Lateral
                | Coordinate::FrontSlipLag
                | Coordinate::RearSlipLag
        )
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// A coordinate an effect adds to the model, in a mode shape: keyed by its layout name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EffectCoordinate {
    /// Name in the state layout (`frame_twist`).
    pub name: &'static str,
    /// The mode a shape dominated by it is (`frame-twist`).
    pub mode: &'static str,
    /// In or out of the plane of symmetry.
    pub plane: Plane,
    /// Amplitude (rad, or m / wheelbase).
    pub value: Complex64,
}

/// The amplitudes of every [`Coordinate`] in one mode (zero where a model lacks one), and of
/// the coordinates the model's effects add.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShape {
    amplitudes: [Complex64; 16],
    effects: Vec<EffectCoordinate>,
    /// A shape of a model with knife-edge wheels (no tyre slip, no lags: the benchmark
    /// bicycle), whose one lateral oscillation is the weave.
    knife_edge: bool,
}

impl Default for ModeShape {
    fn default() -> Self {
        ModeShape {
            amplitudes: [Complex64::new(0.0, 0.0); 16],
            effects: Vec::new(),
            knife_edge: false,
        }
    }
}

impl ModeShape {
    /// An empty shape of a model with knife-edge wheels (see [`ModeShape`]).
    pub fn knife_edge() -> Self {
        ModeShape {
            knife_edge: true,
            ..ModeShape::default()
        }
    }

    /// True for a shape of a model with knife-edge wheels ([`ModeShape::knife_edge`]).
    pub fn is_knife_edge(&self) -> bool {
        self.knife_edge
    }

    /// Sets the amplitude of `c`.
    pub fn set(&mut self, c: Coordinate, value: Complex64) {
        self.amplitudes[c.index()] = value;
    }

    /// Adds the amplitude of an effect's coordinate.
    pub fn push_effect(&mut self, c: EffectCoordinate) {
        self.effects.push(c);
    }

    /// The amplitude of `c`.
    pub fn get(&self, c: Coordinate) -> Complex64 {
        self.amplitudes[c.index()]
    }

    /// The effects' coordinates.
    pub fn effects(&self) -> &[EffectCoordinate] {
        &self.effects
    }

    /// |amplitude| of `c`.
    pub fn magnitude(&self, c: Coordinate) -> f64 {
        self.get(c).norm()
    }

    /// Σ |amplitude|² over the coordinates `pick` selects and the effect coordinates
    /// `pick_effect` selects.
    fn energy_of(
        &self,
        pick: impl Fn(Coordinate) -> bool,
        pick_effect: impl Fn(&EffectCoordinate) -> bool,
    ) -> f64 {
        let base: f64 = Coordinate::ALL
            .iter()
            .filter(|c| pick(**c))
            .map(|c| self.get(*c).norm_sqr())
            .sum();
        base + self
            .effects
            .iter()
            .filter(|e| pick_effect(e))
            .map(|e| e.value.norm_sqr())
            .sum::<f64>()
    }

    /// Σ |amplitude|² over every coordinate.
    fn total_energy(&self) -> f64 {
        self.energy_of(|_| true, |_| true)
    }

    /// Modal assurance criterion |aᴴb|² / (|a|²|b|²) in [0, 1] (1: the same shape).
    pub fn mac(&self, other: &ModeShape) -> f64 {
        let mut dot = Complex64::new(0.0, 0.0);
        for (a, b) in self.amplitudes.iter().zip(&other.amplitudes) {
            dot += a.conj() * b;
        }
        for (a, b) in self.effects.iter().zip(&other.effects) {
            dot += a.value.conj() * b.value;
        }
        let (na, nb) = (self.total_energy(), other.total_energy());
        if na > 0.0 && nb > 0.0 {
            dot.norm_sqr() / (na * nb)
        } else {
            0.0
        }
    }

    /// True when the out-of-plane coordinates carry at least half of the squared amplitude.
    pub fn is_lateral(&self) -> bool {
        self.energy_of(Coordinate::is_lateral, |e| e.plane == Plane::Out)
            >= 0.5 * self.total_energy()
    }

    /// The largest amplitude of the four tyre lags (tan α′, κ′ front and rear).
    pub fn largest_lag(&self) -> f64 {
        Coordinate::ALL
            .iter()
            .filter(|c| c.is_lag())
            .map(|c| self.magnitude(*c))
            .fold(0.0, f64::max)
    }

    /// The largest amplitude of the mechanical coordinates (every base coordinate but the
    /// tyre lags, and the effects').
    pub fn largest_mechanical(&self) -> f64 {
        let base = Coordinate::ALL
            .iter()
            .filter(|c| !c.is_lag())
            .map(|c| self.magnitude(*c))
            .fold(0.0, f64::max);
        self.effects
            .iter()
            .map(|e| e.value.norm())
            .fold(base, f64::max)
    }

    /// Every coordinate by name with its amplitude: the base ones, then the effects'.
    /// Every coordinate with its amplitude: the 16 of [`Coordinate::ALL`] by their names
    /// ([`Coordinate::as_str`]; zero where the model lacks one), then the effects' by their
    /// layout names.
    pub fn named(&self) -> impl Iterator<Item = (&'static str, Complex64)> + '_ {
        Coordinate::ALL
            .iter()
            .map(|c| (c.as_str(), self.get(*c)))
            .chain(self.effects.iter().map(|e| (e.name, e.value)))
    }

    /// The coordinates whose magnitude is at least `fraction` of the largest, largest first,
    /// each relative to the reference coordinate of `name` (magnitude ratio, phase in
    /// degrees; an effect's mode is referred to its coordinate); relative to the largest
    /// coordinate when the reference moves less than a fifth of it. Returns the name of the
    /// reference used with the list (no list for a zero shape).
    pub fn dominant(
        &self,
        name: ModeName,
        fraction: f64,
    ) -> (&'static str, Vec<(&'static str, f64, f64)>) {
        let reference = match name {
            ModeName::Effect(mode) => self
                .effects
                .iter()
                .find(|e| e.mode == mode)
                .map_or(("roll", self.get(Coordinate::Roll)), |e| (e.name, e.value)),
            other => {
                let c = other.reference();
                (c.as_str(), self.get(c))
            }
        };
        let largest = self
            .named()
            .max_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
            .unwrap_or(("roll", Complex64::new(0.0, 0.0)));
        let max = largest.1.norm();
        if max == 0.0 {
            return (reference.0, Vec::new());
        }
        let reference = if reference.1.norm() >= 0.2 * max {
            reference
        } else {
            largest
        };
        let mut out: Vec<(&'static str, f64, f64)> = self
            .named()
            .filter(|(_, v)| v.norm() >= fraction * max)
            .map(|(n, v)| {
                let ratio = v / reference.1;
                (n, ratio.norm(), ratio.arg().to_degrees())
            })
            .collect();
        out.sort_by(|a, b| b.1.total_cmp(&a.1));
        (reference.0, out)
    }
}

/// Damping ratio |ζ| at and above which a complex pair counts as not oscillating: its period
/// is more than 70 times its decay (or growth) time, which no test could see. Near the speed
/// where two real roots merge into a pair (or a pair splits) the imaginary part passes
/// through zero, and a fine speed step may land on points where it is 1e-2 rad/s against a
/// real part of tens of 1/s; naming such a root as an oscillation made names and summary
/// ranges depend on the step.
pub const OSCILLATION_DAMPING_LIMIT: f64 = 0.9999;

/// True when `value` is an oscillation: Im λ ≠ 0 and |ζ| < [`OSCILLATION_DAMPING_LIMIT`].
pub fn is_oscillatory(value: Complex64) -> bool {
    let ratio_limit = (1.0 - OSCILLATION_DAMPING_LIMIT * OSCILLATION_DAMPING_LIMIT).sqrt();
    value.im.abs() > ratio_limit * value.norm()
}

/// Smallest |λ| (1/s) of a mode that is named; below it the mode is `other` (neutral).
pub const NEUTRAL: f64 = 1e-6;

/// Wheel-spin-to-body amplitude ratio above which an in-plane mode is `tyre-lag`.
pub const SPIN_DOMINANCE: f64 = 2.0;

/// Steer-to-frame amplitude ratio above which a steer mode is `wobble` or `castor`.
pub const STEER_DOMINANCE: f64 = 3.0;

/// The coordinates whose share of a shape's squared amplitude is a name's confidence: the
/// motion that defines the mode.
fn defining(name: ModeName) -> &'static [Coordinate] {
    use Coordinate as C;
    match name {
        ModeName::Wobble => &[C::Steer, C::FrontSlipLag],
        ModeName::RearWobble => &[C::RearSlipLag, C::Yaw, C::Lateral],
        ModeName::Weave => &[C::Roll, C::Yaw, C::Steer],
        ModeName::TyreLag => &[
            C::FrontSlipLag,
            C::RearSlipLag,
            C::FrontSpinLag,
            C::RearSpinLag,
            C::FrontSpin,
            C::RearSpin,
        ],
        ModeName::Castor => &[C::Steer],
        ModeName::Capsize => &[C::Roll, C::Yaw],
        ModeName::FrontHop => &[C::FrontWheel],
        ModeName::RearHop => &[C::RearWheel],
        ModeName::Bounce | ModeName::Pitch => &[C::FrontSprung, C::RearSprung, C::Pitch],
        ModeName::Other | ModeName::Effect(_) | ModeName::Identified(_) => &[],
    }
}

/// How well `shape` fits `name`, in [0, 1]: the share of its squared amplitude in the
/// coordinates that define the mode (steer and front lag for wobble, roll, yaw and steer for
/// weave, …); 0 for `other` and for a zero shape. [`classify`] gives this as the confidence of
/// the name it picks.
pub fn name_share(name: ModeName, shape: &ModeShape) -> f64 {
    let total = shape.total_energy();
    if total == 0.0 {
        return 0.0;
    }
    let coordinates = defining(name);
    let own = |e: &EffectCoordinate| matches!(name, ModeName::Effect(m) if m == e.mode);
    shape.energy_of(|c| coordinates.contains(&c), own) / total
}

/// The unique names of oscillations out of the plane of symmetry (`lateral`) or in it.
pub fn oscillation_names(lateral: bool) -> &'static [ModeName] {
    if lateral {
        &[ModeName::Weave, ModeName::Wobble, ModeName::RearWobble]
    } else {
        &[
            ModeName::Bounce,
            ModeName::Pitch,
            ModeName::FrontHop,
            ModeName::RearHop,
        ]
    }
}

/// The effect coordinate of `shape` that moves more than every other mechanical coordinate
/// (the tyre lags left out: a stiff compliance vibrates against the tyre's lateral spring, so
/// its mode carries a large lagged slip and a small angle), if any: the mode is then that
/// effect's own (a structural or rider mode).
fn dominant_effect(shape: &ModeShape) -> Option<&EffectCoordinate> {
    let effect = shape
        .effects
        .iter()
        .max_by(|a, b| a.value.norm().total_cmp(&b.value.norm()))?;
    let base = Coordinate::ALL
        .iter()
        .filter(|c| !c.is_lag())
        .map(|c| shape.magnitude(*c))
        .fold(0.0, f64::max);
    let e = effect.value.norm();
    (e > base && e >= EFFECT_PRESENCE * shape.largest_lag()).then_some(effect)
}

/// Smallest amplitude of an effect's coordinate, relative to the largest tyre lag, for a mode
/// to be named after it: below, the mode is a tyre's lag that drags the compliance along.
pub const EFFECT_PRESENCE: f64 = 0.1;

/// The name of the mode with eigenvalue `value` and shape `shape`, with its confidence in
/// [0, 1] (see the module docs for the rules).
pub fn classify(value: Complex64, shape: &ModeShape) -> (ModeName, f64) {
    use Coordinate as C;
    let total = shape.total_energy();
    if value.norm() < NEUTRAL || total == 0.0 {
        return (ModeName::Other, 1.0);
    }
    let named = |name: ModeName| (name, name_share(name, shape));
    if let Some(effect) = dominant_effect(shape) {
        return named(ModeName::Effect(effect.mode));
    }
    let a = |c: Coordinate| shape.magnitude(c);
    let oscillatory = is_oscillatory(value);
    if shape.is_lateral() {
        let frame = a(C::Roll).max(a(C::Yaw));
        let steer = a(C::Steer);
        let rear_lag = a(C::RearSlipLag);
        let lag = a(C::FrontSlipLag).max(rear_lag);
        if oscillatory {
            // with knife-edge wheels the only lateral oscillation is the weave, however much
            // it steers (a steer-torque controller makes it steer-heavy)
            if shape.knife_edge {
                named(ModeName::Weave)
            } else if steer >= STEER_DOMINANCE * frame && steer >= rear_lag {
                named(ModeName::Wobble)
            } else if rear_lag >= steer && rear_lag >= frame {
                named(ModeName::RearWobble)
            } else {
                named(ModeName::Weave)
            }
        } else if lag >= frame.max(steer) {
            named(ModeName::TyreLag)
        } else if steer >= STEER_DOMINANCE * frame {
            named(ModeName::Castor)
        } else {
            named(ModeName::Capsize)
        }
    } else {
        let slip = [C::FrontSpinLag, C::RearSpinLag, C::FrontSpin, C::RearSpin];
        let body = [
            C::Pitch,
            C::FrontSprung,
            C::RearSprung,
            C::FrontWheel,
            C::RearWheel,
        ];
        let max_of = |cs: &[Coordinate]| cs.iter().map(|c| a(*c)).fold(0.0, f64::max);
        let body_motion = max_of(&body);
        // a wheel's spin follows the frame's pitch and bounce kinematically, so it marks a
        // tyre mode only when it clearly outweighs the body motion
        if max_of(&slip[..2]) > body_motion || max_of(&slip[2..]) > SPIN_DOMINANCE * body_motion {
            return named(ModeName::TyreLag);
        }
        let wheel = a(C::FrontWheel).max(a(C::RearWheel));
        let sprung = a(C::FrontSprung).max(a(C::RearSprung));
        if wheel > sprung {
            if a(C::FrontWheel) >= a(C::RearWheel) {
                named(ModeName::FrontHop)
            } else {
                named(ModeName::RearHop)
            }
        } else {
            let in_phase = (shape.get(C::FrontSprung) * shape.get(C::RearSprung).conj()).re;
            if in_phase >= 0.0 {
                named(ModeName::Bounce)
            } else {
                named(ModeName::Pitch)
            }
        }
    }
}
