//! Tyre–road contact of a toroidal tyre on a flat road: where and how a wheel touches the road,
//! its slips, the radial force, first-order relaxation of the slips, and the wrench that the
//! Magic Formula's forces and moments put on the wheel.
//!
//! Vehicle-agnostic: the input is a wheel's kinematic state from any multibody code
//! ([`WheelState`]), the output plain numbers and vectors in ground axes or in the ISO-W contact
//! frame. The road is the plane z = 0 of the ground frame, ISO 8855 axes (x forward, y left,
//! z up).
//!
//! # Pipeline
//!
//! 1. [`Torus::contact`]: wheel-centre position and spin axis → [`ContactGeometry`] (contact
//!    point, ISO-W frame, camber γ, penetration ρ, loaded radius).
//! 2. [`ContactGeometry::kinematics`]: wheel-centre velocity and wheel angular velocity →
//!    [`ContactKinematics`] (contact-centre velocity, axle spin Ω, yaw, camber and penetration
//!    rates).
//! 3. [`radial_force`]: Fz = max(0, Cz·ρ + Kz·ρ̇) when ρ > 0, else 0.
//! 4. [`ContactKinematics::slips`]: with the effective rolling radius Re → [`Slips`] (κ, α, γ,
//!    φt, Vx, Ω), the Magic Formula's inputs; [`Slips::lagged`] replaces κ, α by the relaxed
//!    slips of a [`RelaxationState`], whose time derivatives are [`RelaxationState::rates`].
//! 5. [`Wrench::from_mf`]: the ISO-W forces and moments at the contact point → force and moments
//!    in ground axes, about the contact point and about the wheel centre.
//!
//! [`evaluate`] does all of it with a [`Tyre`] in one call.
//!
//! # Geometry (item 1)
//!
//! The undeformed tyre is a torus: its crown circle, radius R0 − rc, lies in the wheel plane
//! around the wheel centre, and the tread is every point at distance rc (crown radius) from that
//! circle. rc = 0 is a thin disc of radius R0 (knife edge). With ŷw the unit spin axis (the
//! wheel's y axis, pointing to the wheel's left) and n = (0, 0, 1) the road normal:
//!
//! - contact frame (ISO-W / TYDEX W): x = ŷw × n / |ŷw × n| (the line where the wheel plane
//!   meets the road, pointing forward), z = n, y = z × x;
//! - camber: sin γ = ŷw · n, cos γ = |ŷw × n|. γ > 0 when the axle's left end points up, i.e.
//!   the top of the wheel leans towards −y of the contact frame (to the right). That is the sign
//!   of docs/tyre-models-motorcycle.md §2 ("γ > 0 means the top of the wheel leans to the right
//!   (−y)"; camber thrust Fy < 0 for γ > 0), checked in `tests/tyre_contact.rs` with the seed
//!   file;
//! - ẑw = x × ŷw, the in-plane direction pointing most steeply up (ẑw · n = cos γ ≥ 0);
//! - crown centre nearest the road: c = p_wc − (R0 − rc)·ẑw; lowest point of the torus:
//!   c − rc·n. The contact point P is the centre of the chord that the road cuts from the
//!   tyre's cross-section: on the road directly below c while c is above the road (ρ ≤ rc, the
//!   normal case of a motorcycle tyre: ρ ≈ 1 cm, rc ≈ 6–9 cm), so it lies rc·sin γ to the lean
//!   side of the lowest point of a disc of the same R0 (the contact point moves across the
//!   crown with camber); where the wheel plane meets the road once c is below it (ρ > rc, and
//!   always for a disc, rc = 0, in contact), so a disc's P is in the wheel plane. The vertical
//!   projection would put a penetrating disc's P ρ·tan γ beside the wheel plane's line on the
//!   road — 5.8 mm at ρ = 1 cm, γ = 30°, or 8.7 N m of spurious overturning moment at 1500 N.
//!   The two rules meet (P = c) at ρ = rc;
//! - penetration ρ = −(height of the lowest torus point) = (R0 − rc)·cos γ + rc − h, h the
//!   wheel-centre height; positive in contact, negative (the clearance) in the air;
//! - loaded radius Rl = R0 − ρ.
//!
//! The frame is undefined when the axle is normal to the road (cos γ → 0): [`Torus::contact`]
//! then returns [`ContactError::AxleNormalToRoad`] instead of a NaN.
//!
//! # Which point's velocity (item 2)
//!
//! The slips are computed at the contact point, not at the wheel centre. Write the wheel's
//! absolute angular velocity ω = Ω·ŷw + ω⊥ with Ω = ω · ŷw its component along the axle and ω⊥
//! the rest. The contact-centre velocity is the velocity of the wheel-body point at P with the
//! axle spin left out, Vc = v_wc + ω⊥ × (P − p_wc); the material point at P moves with
//! Vc + Ω·ŷw × (P − p_wc) = Vc − Ω·d·x, d the distance of P from the axle. So
//!
//! - Vx = Vc · x, Vsy = Vy = Vc · y, Vsx = Vx − Ω·Re: these are exactly the material slip
//!   velocities of P with the geometric radius d replaced by the effective rolling radius Re of
//!   the Magic Formula (Pacejka 2012 §2.2: Vsx = Vx − Ω·Re, Vsy = Vcy; MFeval's Vsx = −κ|Vx|
//!   (4.E5), Vsy = tan α·|Vx| (2.12));
//! - laterally Vy = (v_wc · y) + h·γ̇: the roll rate moves the contact point sideways with the
//!   wheel-centre height as lever arm. The wheel-centre velocity alone (what a car's MF
//!   application often passes) misses this term: negligible for a car, but for a motorcycle
//!   weaving at γ̇ = 1 rad/s with h = 0.3 m it is 0.3 m/s of side slip velocity (1.7° of slip
//!   angle at 10 m/s), and the no-slip knife-edge limit (infinite slip stiffness, the Whipple
//!   benchmark of DESIGN.md §4) is a constraint on the contact point, not on the wheel centre;
//! - longitudinally Vx = (v_wc · x) + (rc − ρ)·ψ̇·sin γ·cos γ (for ρ ≤ rc; exactly v_wc · x
//!   for a disc, and for a torus without yaw rate), the choice that gives κ = 0 for a torus
//!   rolling without slip when Re = d (the difference from the wheel-centre speed is
//!   1.4 cm/s at rc = 9 cm, ψ̇ = 0.4 rad/s, γ = 27°).
//!
//! Ω is the absolute spin component along the axle (not the spin relative to a carrier body,
//! which this code does not know): the rolling kinematics of P depend on it alone.
//!
//! # Slips (item 2)
//!
//! - κ = −Vsx/|Vx| (Pacejka 2012 §2.2; MFeval's Vsx = −κ|Vx|, (4.E5)): > 0 driving, < 0
//!   braking, −1 locked;
//! - tan α = Vsy/|Vx| (ISO-W form of (2.12), as MFeval): α > 0 when the contact point slides to
//!   the left, and then Fy < 0;
//! - γ as above, not relaxed;
//! - turn slip φt = ψ̇/V′c with ψ̇ = (ω · n − Ω sin γ)/cos²γ the yaw rate of the contact frame
//!   about the upward normal (positive turning left) and V′c the speed the Magic Formula
//!   divides by (VXLOW below |Vx| = VXLOW, else |Vc|, MFeval's `parseInputs`): in a steady turn
//!   of radius R, φt = 1/R. The Magic Formula adds the camber part of the spin itself from
//!   (1 − εγ)·Ω·sin γ ((4.76)), with Ω the spin relative to the contact frame,
//!   ω_s = Ω − ψ̇ sin γ, which is what [`Slips::omega`] carries to [`SlipInput::omega`]; then
//!   φt·V′c + ω_s sin γ = ω · n is the whole spin of the wheel about the road normal. The sign
//!   of φt is fixed by that sum: it must add to the camber part with the same sign, as the
//!   road-normal spin of a yawing wheel and of a cambered wheel add (a cambered wheel rolling
//!   on its natural circle, ψ̇ = −ω_s sin γ, has no spin).
//!
//! Note on the Magic Formula's turn slip (not this module's code): `mf` follows MFeval in
//! computing the spin as φ = (ψ̇ − (1 − εγ)·Ω·sin γ)/V′c with ψ̇ = −φt·V′c, i.e. without the
//! book's minus sign of (4.76). With turn slip switched on, the camber thrust of the MF 6.2
//! reference file then has the opposite sign to the one without turn slip (γ = 0.05 rad at
//! FNOMIN: ΔFy = +343 N with turn slip, −334 N without), so that path's overall sign of φ looks
//! reversed. The φt delivered here is defined so that it adds to the camber part with the right
//! relative sign either way; it is only used with `EvalOptions::turn_slip`, and none of the
//! motorcycle files has turn-slip coefficients.
//!
//! Low speed: κ and tan α divide by max(|Vx|, `v_floor`) ([`SlipOptions`]), so nothing divides
//! by zero at Vx = 0; below VXLOW the Magic Formula's own low-speed model (with limit checks on,
//! the default) then fades κ, α and the shifts, and the relaxation equations below need no
//! floor at all.
//!
//! # Radial force (item 3)
//!
//! Fz = max(0, Cz·ρ + Kz·ρ̇) with Cz = VERTICAL_STIFFNESS, Kz = VERTICAL_DAMPING, and 0 when
//! ρ ≤ 0: the damper never pulls the wheel onto the road.
//!
//! # Relaxation (item 4)
//!
//! The states are the lagged slips κ′ and a′ = tan α′ (dimensionless), with
//! σκ·dκ′/dt + |Vx|·κ′ = −Vsx and σα·da′/dt + |Vx|·a′ = Vsy (Pacejka 2012 ch. 7's first-order
//! contact-point model; (M52) of docs/tyre-models-motorcycle.md, S2's `updatexd`). Written with
//! the slip velocities on the right (|Vx|·κ = −Vsx, |Vx|·tan α = Vsy) the equations stay finite
//! at standstill, where σ·a′ is the lateral deflection of the contact point and integrates the
//! side slip velocity. Slip states rather than deflections: the Magic Formula takes slips, and a
//! state that is itself the steady-state slip makes the trim and the linearization read
//! directly. The steady state is the slip; the time constant is σ/|Vx|. σα, σκ come from the
//! Magic Formula output (`sigma_alpha`, `sigma_kappa`). A length ≤ 1e-6 m means no lag: the
//! rate is 0 and [`Slips::lagged`] uses the instantaneous slip (the state is not used; reset it
//! with [`RelaxationState::steady`] if the length may grow again). Camber and turn slip are not
//! lagged.
//!
//! # Wrench (item 5)
//!
//! The Magic Formula gives (Fx, Fy, Fz) and (Mx, My, Mz) on the tyre from the road, in the ISO-W
//! contact frame at P. [`Wrench`] turns them into ground axes: the force at P, the moment about
//! P, and the moment about the wheel centre r × F + M, r = P − p_wc. With rc > 0 the offset of P
//! from the wheel plane already gives the crown's overturning moment about the wheel-plane line
//! (≈ −rc·tan γ·Fz); a file's camber term of Mx (QSX2, and QSX1) then counts it a second time —
//! docs/tyre-models-motorcycle.md §8 leaves that choice to the vehicle model (e.g. zero
//! `params.qsx1`, `params.qsx2` of a copy of the tyre when rc > 0).
//!
//! # Mirroring (item 6)
//!
//! Everything here is in the ISO-W frame of the actual wheel: α, κ, γ and φt are the actual
//! wheel's. A tyre measured for the other side is mirrored by
//! [`Tyre::evaluate_mounted`](crate::tyre::Tyre::evaluate_mounted) (evaluated at (−α, −γ, −φt)
//! with Fy, Mx, Mz negated); [`evaluate`] calls it with [`ContactOptions::side`]. The contact
//! code itself never mirrors.
//!
//! A mirrored wheel (the image in the x–z plane: positions and velocities with y negated, the
//! axle and the angular velocity as axial vectors, (x, y, z) → (−x, y, −z)) gets the same κ and
//! ρ and the opposite α, γ, φt.

mod geometry;
mod kinematics;
mod relaxation;
mod wrench;

pub use geometry::{crown_radius_from_profile, ContactGeometry, Torus};
pub use kinematics::{ContactKinematics, SlipOptions, Slips};
pub use relaxation::{RelaxationLengths, RelaxationState};
pub use wrench::Wrench;

use nalgebra::Vector3;

use super::model::{MountedSide, Tyre};
use super::slip::{EvalOptions, SlipInput, TyreOutput};

/// What can go wrong in the contact computation. None of these is a NaN in disguise: every
/// non-finite input is reported as such.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContactError {
    /// The torus is not a tyre shape.
    #[error("tyre shape: {0}")]
    Shape(String),
    /// An input vector or number is NaN or infinite.
    #[error("{what} is not finite")]
    NonFinite {
        /// Which input.
        what: &'static str,
    },
    /// The spin axis has zero length.
    #[error("the wheel's spin axis has zero length")]
    ZeroAxle,
    /// The spin axis is normal to the road: the wheel lies flat and has no contact frame.
    #[error(
        "the wheel's spin axis is normal to the road (cos γ = {cos_gamma:e}): the contact frame \
         is undefined"
    )]
    AxleNormalToRoad {
        /// |ŷw × n| = cos γ, below the tolerance.
        cos_gamma: f64,
    },
}

/// The kinematic state of one wheel, as any multibody code can give it. Ground frame (ISO 8855:
/// x forward, y left, z up; the road is z = 0), SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelState {
    /// Position of the wheel centre (m).
    pub p_wc_ground: Vector3<f64>,
    /// The wheel's spin axis (its y axis, pointing to the wheel's left: for an upright wheel
    /// heading along +x it is +y); any length > 0, normalised here.
    pub axle_ground: Vector3<f64>,
    /// Velocity of the wheel centre (m/s).
    pub v_wc_ground: Vector3<f64>,
    /// Absolute angular velocity of the wheel body, spin included (rad/s), ground axes.
    pub omega_ground: Vector3<f64>,
}

/// The radial (normal) force of the tyre (N, ≥ 0): Cz·ρ + Kz·ρ̇ with `stiffness` Cz (N/m) and
/// `damping` Kz (N s/m) while the tyre touches the road (`penetration` ρ > 0, m; rate ρ̇ in m/s),
/// never negative (no sticky pull while the tyre springs back faster than the damper allows),
/// and 0 off the road.
pub fn radial_force(penetration: f64, penetration_rate: f64, stiffness: f64, damping: f64) -> f64 {
    if penetration > 0.0 {
        (stiffness * penetration + damping * penetration_rate).max(0.0)
    } else {
        0.0
    }
}

/// Options of [`evaluate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactOptions {
    /// The Magic Formula switches.
    pub eval: EvalOptions,
    /// Low-speed floors of the slip definitions.
    pub slip: SlipOptions,
    /// The side of the vehicle the tyre is mounted on (for `Tyre::evaluate_mounted`).
    pub side: MountedSide,
    /// Inflation pressure (Pa); `None` uses the file's.
    pub pressure: Option<f64>,
}

impl ContactOptions {
    /// Default Magic Formula options, the file's VXLOW and pressure, mounted on `side`.
    pub fn for_tyre(tyre: &Tyre, side: MountedSide) -> Self {
        ContactOptions {
            eval: EvalOptions::default(),
            slip: SlipOptions::for_tyre(&tyre.props),
            side,
            pressure: None,
        }
    }
}

/// Everything [`evaluate`] computed for one wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreContact {
    /// Where the wheel touches the road.
    pub geometry: ContactGeometry,
    /// Contact-point velocities and rates.
    pub kinematics: ContactKinematics,
    /// Radial force from penetration (N), what the wrench uses as Fz.
    pub fz: f64,
    /// Instantaneous slips.
    pub slips: Slips,
    /// The slips given to the Magic Formula: the lagged κ′, α′ where a relaxation state was
    /// given and its length is > 0, else the instantaneous ones.
    pub used: Slips,
    /// The Magic Formula output at `used` and `fz` (ISO-W at the contact point). Its `fz` may be
    /// limited to FZMAX; the wrench uses the unlimited [`TyreContact::fz`].
    pub output: TyreOutput,
    /// Relaxation lengths of `output`.
    pub lengths: RelaxationLengths,
    /// Time derivatives of the relaxation state (1/s), zero when none was given.
    pub relaxation_rates: RelaxationState,
    /// Force and moments on the wheel, zero when `fz` = 0.
    pub wrench: Wrench,
}

/// One wheel's contact with the road, from its state to the wrench on it: geometry of `torus`
/// at `wheel`, radial force from the file's VERTICAL_STIFFNESS and VERTICAL_DAMPING, the
/// effective rolling radius Re from the Magic Formula at that load and spin, the slips, the
/// lagged slips of `relaxation` (if any), the Magic Formula of `tyre` mounted on `opts.side`, and
/// the wrench.
///
/// Re and the relaxation lengths do not depend on κ and α when the spin is given, so they come
/// from [`Tyre::rolling_and_relaxation_mounted`] at κ = 0 and the instantaneous α (the Magic
/// Formula's input processing only); the one full evaluation, at the (lagged) slips, gives the
/// forces. The relaxation rates use the instantaneous slips and the lengths of that evaluation. Off the road
/// (Fz = 0) the wrench is zero and so are the relaxation rates (the Magic Formula's lengths
/// vanish with the load).
pub fn evaluate(
    tyre: &Tyre,
    torus: &Torus,
    wheel: &WheelState,
    relaxation: Option<&RelaxationState>,
    opts: &ContactOptions,
) -> Result<TyreContact, ContactError> {
    let geometry = torus.contact(&wheel.p_wc_ground, &wheel.axle_ground)?;
    let kinematics = geometry.kinematics(&wheel.v_wc_ground, &wheel.omega_ground)?;
    let p = &tyre.props.params;
    let fz = radial_force(
        geometry.penetration,
        kinematics.penetration_rate,
        p.vertical_stiffness,
        p.vertical_damping,
    );
    // Re(Fz, Ω) and σκ, σα depend on load, spin, camber and pressure, not on κ and α: take them
    // at κ = 0, then evaluate the forces at the (lagged) slips.
    let unloaded = kinematics.slips(torus.unloaded_radius, &opts.slip);
    let provisional = SlipInput {
        kappa: 0.0,
        ..unloaded.input(fz, opts.pressure)
    };
    let rolling = tyre.rolling_and_relaxation_mounted(opts.side, &provisional, &opts.eval);
    let slips = kinematics.with_rolling_radius(&unloaded, rolling.re, &opts.slip);
    let used = match relaxation {
        Some(state) => slips.lagged(state, &RelaxationLengths::from_rolling(&rolling)),
        None => slips,
    };
    let output = tyre.evaluate_mounted(opts.side, &used.input(fz, opts.pressure), &opts.eval);
    let lengths = RelaxationLengths::from_output(&output);
    let relaxation_rates = match relaxation {
        Some(state) => state.rates(&slips, &lengths),
        None => RelaxationState::ZERO,
    };
    let wrench = if fz > 0.0 {
        Wrench::from_mf(&geometry, fz, &output)
    } else {
        Wrench::zero(&geometry)
    };
    Ok(TyreContact {
        geometry,
        kinematics,
        fz,
        slips,
        used,
        output,
        lengths,
        relaxation_rates,
        wrench,
    })
}

/// Returns `Err(NonFinite)` unless every component of `v` is finite.
fn finite(v: &Vector3<f64>, what: &'static str) -> Result<(), ContactError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(ContactError::NonFinite { what })
    }
}
