//! The validated motorcycle description, [`MotorcycleSpec`]: plain data in SI units and radians,
//! every position in the ground frame (ISO 8855: x forward, y left, z up; origin on the ground
//! under the rear-wheel contact point) at the design position, every inertia about the body's
//! centre of mass in ground axes. This is what the model builder reads; nothing here needs the
//! file any more (the file's units, reference points and part frames are resolved on load).
//!
//! Topology (DESIGN.md §4): the main body (rear frame, plus rider, engine, tank and seat fixed to
//! it) floats; the steering head turns about the steer axis; the fork sliders slide along it
//! (the fork is parallel to the steer axis); the front wheel spins on the sliders; the swingarm
//! turns about its pivot on the rear frame; the rear wheel spins on the swingarm.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::tyre::tir::TirError;
use crate::tyre::TyreProperties;
use crate::vehicle::effects::EnabledEffect;

/// A vector in the ground frame (m unless said otherwise).
pub type Vec3 = [f64; 3];
/// A 3×3 matrix, row-major.
pub type Mat3 = [[f64; 3]; 3];

/// A motorcycle read from a vehicle file and checked.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotorcycleSpec {
    /// The file it was read from.
    pub file: PathBuf,
    /// Name from `[motorcycle]`.
    pub name: String,
    /// Gravitational acceleration (m/s², > 0), acting along −z.
    pub gravity: f64,
    /// Layout parameters, as given (SI, radians) plus the derived trail.
    pub geometry: Geometry,
    /// Points and the steer axis derived from the geometry, ground frame, design position.
    pub points: HardPoints,
    /// Mass properties of every rigid body.
    pub bodies: Bodies,
    /// Front wheel: radius, mass, inertias, tyre.
    pub front_wheel: Wheel,
    /// Rear wheel: radius, mass, inertias, tyre.
    pub rear_wheel: Wheel,
    /// Telescopic fork: spring, damper and stops along the steer axis.
    pub front_suspension: FrontSuspension,
    /// Shock absorber(s) between the swingarm and the rear frame.
    pub rear_suspension: RearSuspension,
    /// Chain drive.
    pub drive: ChainDrive,
    /// Brake torque split.
    pub brakes: Brakes,
    /// Aerodynamic forces; `None` when the file has no `[aero]`.
    pub aero: Option<Aero>,
    /// The effects the file enables (`[effects.NAME]`), by name.
    pub effects: Vec<EnabledEffect>,
    /// The simulated rider (`[rider]`; the defaults without one).
    pub rider: crate::sim::rider::RiderSettings,
}

/// The layout of the motorcycle at the design position (seed 003's Table 1 quantities).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Geometry {
    /// Distance between the tyre contact points (m).
    pub wheelbase: f64,
    /// Steer axis tilt from the vertical, top rearward (rad), in (0, π/3).
    pub caster: f64,
    /// Perpendicular distance from the steer axis to the front wheel centre, positive ahead (m).
    pub fork_offset: f64,
    /// Distance from the swingarm pivot to the rear wheel centre (m).
    pub swingarm_length: f64,
    /// Angle of the pivot-to-axle line below the horizontal, positive when the pivot is above
    /// the rear wheel centre (rad).
    pub swingarm_angle: f64,
    /// Height of the steering-head reference point on the steer axis (m).
    pub steering_head_height: f64,
    /// Steering lock: the largest steer angle either way, about the steer axis (rad). Steady
    /// turns that need more are refused.
    pub steer_lock: f64,
    /// Distance between the two steering-head bearings along the steer axis, centred on the
    /// steering-head reference point (m); `None` when the file does not give it (the joint's
    /// load is then not split into bearing loads).
    pub head_bearing_spacing: Option<f64>,
    /// Mechanical trail, derived: distance from the front contact point back to where the steer
    /// axis meets the ground, positive when the axis meets the ground ahead of the contact (m).
    pub trail: f64,
}

/// Points of the motorcycle in the ground frame at the design position (m).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HardPoints {
    /// Rear tyre contact point: the origin.
    pub rear_contact: Vec3,
    /// Front tyre contact point, `[wheelbase, 0, 0]`.
    pub front_contact: Vec3,
    /// Rear wheel centre, `[0, 0, rear radius]`.
    pub rear_wheel_centre: Vec3,
    /// Front wheel centre, `[wheelbase, 0, front radius]`.
    pub front_wheel_centre: Vec3,
    /// Swingarm pivot axis (the pivot turns about y through this point).
    pub swingarm_pivot: Vec3,
    /// Steering-head reference point: on the steer axis at `steering_head_height`.
    pub steering_head: Vec3,
    /// Unit vector along the steer axis, pointing up: `[−sin ε, 0, cos ε]`. The fork sliders
    /// move along it (compression = sliders moving up).
    pub steer_axis: Vec3,
    /// Where the steer axis meets the ground.
    pub steer_axis_ground: Vec3,
}

/// Mass, centre of mass and inertia of one rigid body.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RigidBody {
    /// Mass (kg), > 0.
    pub mass: f64,
    /// Centre of mass in the ground frame at the design position (m).
    pub cg: Vec3,
    /// Inertia tensor about the centre of mass in ground axes (kg m²): symmetric positive
    /// definite, products entered as tensor entries (`inertia[0][2] = −∫ x z dm`).
    pub inertia: Mat3,
}

impl RigidBody {
    /// The composite body of `parts` (mass, centre of mass, inertia about it by the parallel-axis
    /// theorem); `None` if there are no parts or their total mass is not positive.
    pub fn combine<'b>(parts: impl IntoIterator<Item = &'b RigidBody>) -> Option<RigidBody> {
        let parts: Vec<&RigidBody> = parts.into_iter().collect();
        let mass: f64 = parts.iter().map(|b| b.mass).sum();
        if parts.is_empty() || mass.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        let mut cg = [0.0; 3];
        for b in &parts {
            for (c, x) in cg.iter_mut().zip(b.cg) {
                *c += b.mass * x / mass;
            }
        }
        let mut inertia = [[0.0; 3]; 3];
        for b in &parts {
            let d = [b.cg[0] - cg[0], b.cg[1] - cg[1], b.cg[2] - cg[2]];
            let d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            for (i, row) in inertia.iter_mut().enumerate() {
                for (j, e) in row.iter_mut().enumerate() {
                    let delta = if i == j { 1.0 } else { 0.0 };
                    *e += b.inertia[i][j] + b.mass * (d2 * delta - d[i] * d[j]);
                }
            }
        }
        Some(RigidBody { mass, cg, inertia })
    }
}

/// The rigid bodies of DESIGN.md §4's tree.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Bodies {
    /// Rear frame: the floating main body (frame, and whatever the file does not list apart).
    pub rear_frame: RigidBody,
    /// Rider, fixed to the rear frame (the `rider-seat` and `rider-lean` effects free it).
    pub rider: Option<RigidBody>,
    /// Engine / power train, fixed to the rear frame.
    pub engine: Option<RigidBody>,
    /// Fuel tank, fixed to the rear frame.
    pub tank: Option<RigidBody>,
    /// Seat, fixed to the rear frame (the `rider-seat` effect frees it with the rider).
    pub seat: Option<RigidBody>,
    /// Steering head: upper fork, yokes, handlebar — everything turning with the steer angle
    /// but not moving with the fork travel.
    pub steering_head: RigidBody,
    /// Fork sliders: the lower fork, unsprung, moving along the steer axis.
    pub fork_sliders: RigidBody,
    /// Front wheel (with tyre, disc and whatever spins with it); centre of mass at its centre.
    pub front_wheel: RigidBody,
    /// Swingarm (with what swings with it).
    pub swingarm: RigidBody,
    /// Rear wheel (with tyre, sprocket, disc); centre of mass at its centre.
    pub rear_wheel: RigidBody,
}

impl Bodies {
    /// Every body present, with its name as in the file's `[bodies.<name>]`.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, &RigidBody)> {
        [
            ("rear_frame", Some(&self.rear_frame)),
            ("rider", self.rider.as_ref()),
            ("engine", self.engine.as_ref()),
            ("tank", self.tank.as_ref()),
            ("seat", self.seat.as_ref()),
            ("steering_head", Some(&self.steering_head)),
            ("fork_sliders", Some(&self.fork_sliders)),
            ("front_wheel", Some(&self.front_wheel)),
            ("swingarm", Some(&self.swingarm)),
            ("rear_wheel", Some(&self.rear_wheel)),
        ]
        .into_iter()
        .filter_map(|(name, body)| body.map(|b| (name, b)))
    }

    /// The floating main body of the tree: rear frame with rider, engine, tank and seat.
    pub fn main_body(&self) -> RigidBody {
        let parts = [
            Some(&self.rear_frame),
            self.rider.as_ref(),
            self.engine.as_ref(),
            self.tank.as_ref(),
            self.seat.as_ref(),
        ];
        RigidBody::combine(parts.into_iter().flatten()).unwrap_or_else(|| self.rear_frame.clone())
    }
}

/// Static vertical tyre loads of a vehicle standing on level ground.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StaticLoads {
    /// Front tyre load (N).
    pub front: f64,
    /// Rear tyre load (N).
    pub rear: f64,
    /// Front load over total weight (−).
    pub front_share: f64,
}

/// Static tyre loads of a rigid vehicle of `mass` (kg) with its centre of mass at `cg_x` (m),
/// standing on level ground on contact points at `rear_contact_x` and `front_contact_x` (m),
/// in gravity `gravity` (m/s²): the moment balance about each contact point. Exact for any
/// configuration if the positions are those of that configuration.
pub fn static_wheel_loads(
    mass: f64,
    cg_x: f64,
    rear_contact_x: f64,
    front_contact_x: f64,
    gravity: f64,
) -> StaticLoads {
    let weight = mass * gravity;
    let span = front_contact_x - rear_contact_x;
    let front_share = (cg_x - rear_contact_x) / span;
    StaticLoads {
        front: weight * front_share,
        rear: weight * (front_contact_x - cg_x) / span,
        front_share,
    }
}

impl MotorcycleSpec {
    /// Total mass, centre of mass and inertia about it of the whole motorcycle (rider included)
    /// at the design position.
    pub fn mass_properties(&self) -> RigidBody {
        RigidBody::combine(self.bodies.iter().map(|(_, b)| b))
            .unwrap_or_else(|| self.bodies.rear_frame.clone())
    }

    /// Static tyre loads at the design position (tyres undeflected, suspension at its design
    /// travel), from the centre of mass and the contact points.
    pub fn static_loads(&self) -> StaticLoads {
        let total = self.mass_properties();
        static_wheel_loads(
            total.mass,
            total.cg[0],
            self.points.rear_contact[0],
            self.points.front_contact[0],
            self.gravity,
        )
    }
}

/// A wheel: rim, tyre and everything spinning with it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Wheel {
    /// Wheel-centre height at the design position (m): the tyre's radius there.
    pub radius: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Moment of inertia about the spin axis (kg m²).
    pub inertia_polar: f64,
    /// Moment of inertia about any diameter (kg m²).
    pub inertia_diametral: f64,
    /// The tyre mounted on it.
    pub tyre: TyreSpec,
}

/// A tyre property file and the parameters the vehicle file overrides in it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TyreSpec {
    /// The `.tir` file (resolved against the vehicle file's directory).
    pub file: PathBuf,
    /// Parameters to replace, by `.tir` key (upper case), values in SI.
    pub overrides: BTreeMap<String, f64>,
    /// The file's properties with the overrides applied, read once when the vehicle file is
    /// loaded: the tyre the model uses.
    #[serde(skip)]
    pub properties: TyreProperties,
    /// What the user should know about this tyre as the vehicle uses it (overrides applied):
    /// absent optional coefficient groups and the reader's warnings
    /// ([`TyreProperties::load_warnings`]), each prefixed with the file name.
    pub warnings: Vec<String>,
}

impl TyreSpec {
    /// Reads the property file `file` and applies `overrides` (see [`TyreSpec::properties`]).
    pub fn read(
        file: &Path,
        overrides: &BTreeMap<String, f64>,
    ) -> Result<TyreProperties, TirError> {
        let mut props = TyreProperties::read(file)?;
        for (key, &value) in overrides {
            override_parameter(&mut props, key, value);
        }
        props.check_divisors().map_err(|(key, message)| {
            TirError::at(file, 0, format!("with the override {key}: {message}"))
        })?;
        Ok(props)
    }

    /// Overrides one parameter (`.tir` key in upper case, value in SI) of the mounted tyre: kept
    /// in [`TyreSpec::overrides`] and applied to [`TyreSpec::properties`]. Checks are the
    /// caller's (a spec changed in code is not re-validated).
    pub fn set(&mut self, key: &str, value: f64) {
        self.overrides.insert(key.to_string(), value);
        override_parameter(&mut self.properties, key, value);
    }
}

fn override_parameter(props: &mut TyreProperties, key: &str, value: f64) {
    props.params.set(key, value);
    props.given.insert(key.to_string());
}

impl MotorcycleSpec {
    /// The warnings of both tyres ([`TyreSpec::warnings`]), front first.
    pub fn warnings(&self) -> Vec<String> {
        let tyres = [&self.front_wheel.tyre, &self.rear_wheel.tyre];
        tyres.iter().flat_map(|t| t.warnings.clone()).collect()
    }
}

/// A force–displacement or force–velocity characteristic.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Characteristic {
    /// `force = slope · x` (N/m for springs, N s/m for dampers).
    Linear {
        /// Stiffness or damping coefficient, ≥ 0.
        slope: f64,
    },
    /// A measured curve, to be interpolated monotonically: `x` strictly increasing (m or m/s),
    /// `force` non-decreasing (N), as many of each.
    Table {
        /// Abscissae: travel (m) or extension velocity (m/s).
        x: Vec<f64>,
        /// Force at each abscissa (N).
        force: Vec<f64>,
    },
}

/// A suspension spring: force pushing the ends apart as a function of compression.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spring {
    /// Force at zero travel, added to the characteristic (N, ≥ 0).
    pub preload: f64,
    /// Force (beyond the preload) against travel, travel in m measured from full extension.
    pub force: Characteristic,
}

/// A suspension damper: force resisting extension as a function of extension velocity
/// (velocity > 0 extending, i.e. `−d(travel)/dt`; the force has the sign of the velocity).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Damper {
    /// Force against extension velocity (m/s).
    pub force: Characteristic,
}

/// The spring–damper of one suspension, for one of `count` identical units in parallel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Suspension {
    /// Usable travel from full extension to full compression (m).
    pub travel: f64,
    /// Compression at the design position (m), in [0, travel].
    pub design_travel: f64,
    /// Number of identical units acting in parallel (2 for twin shocks given per shock).
    pub count: u32,
    /// Spring of one unit.
    pub spring: Spring,
    /// Damper of one unit.
    pub damper: Damper,
    /// Stiffness of the bump stop beyond full compression, per unit (N/m).
    pub bump_stop_stiffness: f64,
    /// Stiffness of the top-out stop beyond full extension, per unit (N/m).
    pub top_out_stiffness: f64,
}

/// Telescopic fork: the sliders move along the steer axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrontSuspension {
    /// Unit vector of compression (sliders moving up), ground frame: the steer axis.
    pub axis: Vec3,
    /// Spring, damper, stops; travel measured along `axis`.
    pub element: Suspension,
}

/// Shock absorber(s) between a mount on the swingarm and a mount on the rear frame; travel is the
/// shortening of the mount-to-mount distance.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RearSuspension {
    /// Mount on the swingarm, ground frame at the design position (m).
    pub lower_mount: Vec3,
    /// Mount on the rear frame, ground frame at the design position (m).
    pub upper_mount: Vec3,
    /// Spring, damper, stops of one shock.
    pub element: Suspension,
}

impl RearSuspension {
    /// Mount-to-mount length at the design position (m).
    pub fn design_length(&self) -> f64 {
        norm(sub(self.upper_mount, self.lower_mount))
    }

    /// Shock compression rate per unit upward speed of the wheel centre at the design position,
    /// for the swingarm turning about `pivot` with the wheel centre at `wheel_centre` (−; > 0
    /// when the shock shortens as the wheel rises).
    pub fn motion_ratio(&self, pivot: Vec3, wheel_centre: Vec3) -> f64 {
        // Swingarm turning at unit rate about +y: v = ω × r = (r_z, 0, −r_x).
        let r_l = sub(self.lower_mount, pivot);
        let v_l = [r_l[2], 0.0, -r_l[0]];
        let r_w = sub(wheel_centre, pivot);
        let wheel_up = -r_w[0];
        let along = sub(self.lower_mount, self.upper_mount);
        let lengthening = dot(v_l, along) / norm(along);
        -lengthening / wheel_up
    }
}

/// Chain drive from the engine sprocket (on the main body) to the rear sprocket (on the rear
/// wheel, coaxial with it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChainDrive {
    /// Engine (driving) sprocket centre, ground frame (m); its y is the chain line.
    pub front_sprocket_centre: Vec3,
    /// Pitch radius of the engine sprocket (m).
    pub front_sprocket_radius: f64,
    /// Pitch radius of the rear (driven) sprocket (m).
    pub rear_sprocket_radius: f64,
}

impl ChainDrive {
    /// Angle of the upper (pulling) chain run above the horizontal, rising toward the front
    /// (rad), with the rear sprocket centred at `rear_wheel_centre`.
    pub fn upper_run_angle(&self, rear_wheel_centre: Vec3) -> f64 {
        let dx = self.front_sprocket_centre[0] - rear_wheel_centre[0];
        let dz = self.front_sprocket_centre[2] - rear_wheel_centre[2];
        let centres = dz.atan2(dx);
        let distance = dx.hypot(dz);
        centres - ((self.rear_sprocket_radius - self.front_sprocket_radius) / distance).asin()
    }
}

/// How the brake torque demand is shared.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Brakes {
    /// Fraction of the total brake torque applied at the front wheel, in [0, 1].
    pub front_share: f64,
}

/// Aerodynamic drag and lift acting at a centre of pressure fixed to the main body.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Aero {
    /// Frontal area (m²).
    pub frontal_area: f64,
    /// Drag coefficient on the frontal area (−).
    pub drag_coefficient: f64,
    /// Lift coefficient on the frontal area, positive up (−).
    pub lift_coefficient: f64,
    /// Air density (kg/m³).
    pub air_density: f64,
    /// Centre of pressure, ground frame at the design position (m).
    pub centre_of_pressure: Vec3,
}

pub(crate) fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(crate) fn scale(s: f64, a: Vec3) -> Vec3 {
    [s * a[0], s * a[1], s * a[2]]
}

pub(crate) fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

/// The hard points of a layout: wheel centres at their radii above the ground, pivot from the
/// swingarm length and angle, steer axis through the point `fork_offset` behind the front wheel
/// centre, tilted back by the caster angle.
pub fn hard_points(geometry: &Geometry, front_radius: f64, rear_radius: f64) -> HardPoints {
    let (sin_e, cos_e) = geometry.caster.sin_cos();
    let w = geometry.wheelbase;
    let front_wheel_centre = [w, 0.0, front_radius];
    let up = [-sin_e, 0.0, cos_e];
    let ahead = [cos_e, 0.0, sin_e];
    let on_axis = sub(front_wheel_centre, scale(geometry.fork_offset, ahead));
    let at_height = |z: f64| add(on_axis, scale((z - on_axis[2]) / cos_e, up));
    let (sin_b, cos_b) = geometry.swingarm_angle.sin_cos();
    HardPoints {
        rear_contact: [0.0; 3],
        front_contact: [w, 0.0, 0.0],
        rear_wheel_centre: [0.0, 0.0, rear_radius],
        front_wheel_centre,
        swingarm_pivot: [
            geometry.swingarm_length * cos_b,
            0.0,
            rear_radius + geometry.swingarm_length * sin_b,
        ],
        steering_head: at_height(geometry.steering_head_height),
        steer_axis: up,
        steer_axis_ground: at_height(0.0),
    }
}

/// Mechanical trail (m) of a front wheel of `front_radius` with `caster` (rad) and
/// `fork_offset` (m).
pub fn trail(caster: f64, fork_offset: f64, front_radius: f64) -> f64 {
    (front_radius * caster.sin() - fork_offset) / caster.cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combine_uses_the_parallel_axis_theorem() {
        let a = RigidBody {
            mass: 1.0,
            cg: [1.0, 0.0, 0.0],
            inertia: [[0.0; 3]; 3],
        };
        let b = RigidBody {
            mass: 1.0,
            cg: [-1.0, 0.0, 0.0],
            inertia: [[0.0; 3]; 3],
        };
        let c = RigidBody::combine([&a, &b]).unwrap();
        assert_eq!(c.mass, 2.0);
        assert_eq!(c.cg, [0.0; 3]);
        assert_eq!(c.inertia[0][0], 0.0);
        assert_eq!(c.inertia[1][1], 2.0);
        assert_eq!(c.inertia[2][2], 2.0);
    }

    #[test]
    fn trail_and_steer_axis_agree() {
        let g = Geometry {
            wheelbase: 1.0,
            caster: 0.3,
            fork_offset: 0.04,
            swingarm_length: 0.5,
            swingarm_angle: 0.1,
            steering_head_height: 0.8,
            steer_lock: 0.6,
            head_bearing_spacing: None,
            trail: 0.0,
        };
        let p = hard_points(&g, 0.3, 0.3);
        let t = trail(g.caster, g.fork_offset, 0.3);
        assert!((p.steer_axis_ground[0] - (1.0 + t)).abs() < 1e-12);
        assert!(p.steer_axis_ground[2].abs() < 1e-12);
        assert!((p.steering_head[2] - 0.8).abs() < 1e-12);
    }

    #[test]
    fn static_loads_balance_the_weight() {
        let l = static_wheel_loads(100.0, 0.4, 0.0, 1.0, 10.0);
        assert!((l.front - 400.0).abs() < 1e-9 && (l.rear - 600.0).abs() < 1e-9);
        assert!((l.front_share - 0.4).abs() < 1e-12);
    }
}
