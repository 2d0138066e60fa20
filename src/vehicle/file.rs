//! The motorcycle form as written in the file: one struct per table, keys exactly as in
//! `docs/vehicle-format.md`, units as the key names say. Unknown keys are errors
//! (`deny_unknown_fields`). These are turned into [`super::spec`] types by [`super::validate`].

use std::collections::BTreeMap;

use serde::Deserialize;

/// A position `[x, y, z]` (m) in ground axes.
pub type Point = [f64; 3];

/// What a point is measured from (`*_from` keys): offsets are always along the ground axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RefPoint {
    /// The origin: on the ground under the rear contact point (the default).
    Origin,
    /// The rear wheel centre.
    RearWheelCentre,
    /// The front wheel centre.
    FrontWheelCentre,
    /// The swingarm pivot.
    SwingarmPivot,
    /// The steering-head reference point on the steer axis.
    SteeringHead,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorcycleFile {
    pub motorcycle: MotorcycleTable,
    pub geometry: GeometryTable,
    pub bodies: BodiesTable,
    pub front_wheel: WheelTable,
    pub rear_wheel: WheelTable,
    pub front_tyre: TyreTable,
    pub rear_tyre: TyreTable,
    pub front_suspension: ForkTable,
    pub rear_suspension: ShockTable,
    pub drive: DriveTable,
    pub brakes: BrakesTable,
    pub aero: Option<AeroTable>,
    /// `[effects.NAME]` tables: parameter name → value (checked against the catalog).
    pub effects: Option<BTreeMap<String, BTreeMap<String, f64>>>,
    /// The simulated rider's settings.
    pub rider: Option<super::rider_table::RiderTable>,
}

/// The top-level tables of the motorcycle form (any of them marks a file as a motorcycle).
/// `effects` is not among them: both forms take `[effects.NAME]` tables.
pub const MOTORCYCLE_TABLES: &[&str] = &[
    "motorcycle",
    "geometry",
    "bodies",
    "front_wheel",
    "rear_wheel",
    "front_tyre",
    "rear_tyre",
    "front_suspension",
    "rear_suspension",
    "drive",
    "brakes",
    "aero",
    "rider",
];

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorcycleTable {
    pub name: String,
    pub gravity: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometryTable {
    pub wheelbase: f64,
    pub caster_deg: f64,
    pub fork_offset: f64,
    pub swingarm_length: f64,
    pub swingarm_angle_deg: f64,
    pub steering_head_height: f64,
    pub steer_lock_deg: Option<f64>,
    pub head_bearing_spacing: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodiesTable {
    pub rear_frame: BodyTable,
    pub rider: Option<BodyTable>,
    pub engine: Option<BodyTable>,
    pub tank: Option<BodyTable>,
    pub seat: Option<BodyTable>,
    pub steering_head: BodyTable,
    pub fork_sliders: BodyTable,
    pub swingarm: BodyTable,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyTable {
    pub mass: f64,
    pub cg: Point,
    pub cg_from: Option<RefPoint>,
    pub inertia: InertiaTable,
    pub inertia_frame_pitch_deg: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InertiaTable {
    pub ixx: f64,
    pub iyy: f64,
    pub izz: f64,
    pub ixy: Option<f64>,
    pub ixz: Option<f64>,
    pub iyz: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelTable {
    pub radius: f64,
    pub mass: f64,
    pub inertia_polar: f64,
    pub inertia_diametral: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TyreTable {
    pub file: String,
    pub overrides: Option<BTreeMap<String, f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForkTable {
    pub travel_mm: f64,
    pub design_travel_mm: f64,
    pub count: Option<u32>,
    pub bump_stop_stiffness: f64,
    pub top_out_stiffness: Option<f64>,
    pub spring: SpringTable,
    pub damper: DamperTable,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShockTable {
    pub lower_mount: Point,
    pub lower_mount_from: Option<RefPoint>,
    pub upper_mount: Point,
    pub upper_mount_from: Option<RefPoint>,
    pub travel_mm: f64,
    pub design_travel_mm: f64,
    pub count: Option<u32>,
    pub bump_stop_stiffness: f64,
    pub top_out_stiffness: Option<f64>,
    pub spring: SpringTable,
    pub damper: DamperTable,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringTable {
    pub stiffness: Option<f64>,
    pub travel_mm: Option<Vec<f64>>,
    pub force: Option<Vec<f64>>,
    pub preload: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DamperTable {
    pub coefficient: Option<f64>,
    pub extension_velocity: Option<Vec<f64>>,
    pub force: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriveTable {
    pub front_sprocket_radius: f64,
    pub rear_sprocket_radius: f64,
    pub front_sprocket_centre: Point,
    pub front_sprocket_centre_from: Option<RefPoint>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BrakesTable {
    pub front_share: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroTable {
    pub frontal_area: f64,
    pub drag_coefficient: f64,
    pub lift_coefficient: f64,
    pub air_density: f64,
    pub centre_of_pressure: Point,
    pub centre_of_pressure_from: Option<RefPoint>,
}
