//! From the file's tables to a checked [`MotorcycleSpec`]: every number is checked (finite, in
//! range, right sign), units and reference points are resolved, part-frame inertias are turned
//! into ground axes, and the parts are checked against each other (wheels on the ground, shock
//! able to carry the swingarm, curves covering the travel). Each error names the key and the line.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::ops::Bound::{self, Excluded, Included, Unbounded};
use std::path::Path;

use super::error::VehicleError;
use super::file::{
    AeroTable, BodyTable, DamperTable, DriveTable, ForkTable, InertiaTable, MotorcycleFile, Point,
    RefPoint, ShockTable, SpringTable, TyreTable, WheelTable,
};
use super::source::SourceMap;
use super::spec::{
    self, Aero, Bodies, Brakes, ChainDrive, Characteristic, Damper, FrontSuspension, Geometry,
    HardPoints, Mat3, MotorcycleSpec, RearSuspension, RigidBody, Spring, Suspension, TyreSpec,
    Vec3, Wheel,
};
use crate::tyre::params::{override_rule, plausible, relaxation_keys, TyreProperties};
use crate::vehicle::effects::{self, EnabledEffect, VehicleForm};

/// Relative violation of the triangle inequality of principal moments below which no warning is
/// given, for rounded published data (a thin disc sits exactly on the limit).
const TRIANGLE_TOLERANCE: f64 = 1e-3;

/// A principal moment at most this fraction of the largest is taken as zero (a point mass, or a
/// moment a planar table leaves out).
const ZERO_MOMENT: f64 = 1e-12;

/// Largest difference between a wheel's radius and its tyre's unloaded radius, as a fraction of
/// the latter: about one static tyre deflection.
const WHEEL_RADIUS_TOLERANCE: f64 = 0.02;

/// Checks values against the map of where they stand, and collects the warnings of values that
/// are accepted but doubtful.
pub(crate) struct Check<'m> {
    map: &'m SourceMap,
    warnings: RefCell<Vec<String>>,
}

impl<'m> Check<'m> {
    pub(crate) fn new(map: &'m SourceMap) -> Self {
        Check {
            map,
            warnings: RefCell::new(Vec::new()),
        }
    }

    /// Records a warning about the value at `key`: `file:line: key: text`.
    pub(crate) fn warn(&self, key: &str, text: impl AsRef<str>) {
        let at = self.map.locate(key);
        self.warnings
            .borrow_mut()
            .push(format!("{at}: {key}: {}", text.as_ref()));
    }

    /// The warnings recorded so far, in the order they were raised.
    pub(crate) fn into_warnings(self) -> Vec<String> {
        self.warnings.into_inner()
    }

    /// An [`VehicleError::Invalid`] at the place of `key`.
    pub(crate) fn invalid(
        &self,
        key: &str,
        problem: impl Into<String>,
        expected: impl Into<String>,
    ) -> VehicleError {
        VehicleError::Invalid {
            at: self.map.locate(key),
            key: key.to_string(),
            problem: problem.into(),
            expected: expected.into(),
        }
    }

    /// `value` if it is finite and within `(lo, hi)`; `what` and `unit` word the message
    /// ("got -3 kg; expected a mass > 0 kg").
    pub(crate) fn number(
        &self,
        key: &str,
        value: f64,
        (lo, hi): (Bound<f64>, Bound<f64>),
        what: &str,
        unit: &str,
    ) -> Result<f64, VehicleError> {
        let above = match lo {
            Included(a) => value >= a,
            Excluded(a) => value > a,
            Unbounded => true,
        };
        let below = match hi {
            Included(b) => value <= b,
            Excluded(b) => value < b,
            Unbounded => true,
        };
        if value.is_finite() && above && below {
            return Ok(value);
        }
        let unit_sp = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        let finite = if value.is_finite() { "" } else { "finite " };
        Err(self.invalid(
            key,
            format!("got {value}{unit_sp}"),
            format!("a {finite}{what} {}{unit_sp}", interval(lo, hi)),
        ))
    }

    fn point(&self, key: &str, p: Point, what: &str) -> Result<Vec3, VehicleError> {
        for (i, &x) in p.iter().enumerate() {
            self.number(
                &format!("{key}[{i}]"),
                x,
                (Included(-20.0), Included(20.0)),
                &format!("{what} coordinate"),
                "m",
            )?;
        }
        Ok(p)
    }
}

fn interval(lo: Bound<f64>, hi: Bound<f64>) -> String {
    match (lo, hi) {
        (Excluded(a), Unbounded) => format!("> {a}"),
        (Included(a), Unbounded) => format!("≥ {a}"),
        (Unbounded, Excluded(b)) => format!("< {b}"),
        (Unbounded, Included(b)) => format!("≤ {b}"),
        (Unbounded, Unbounded) => "number".into(),
        (lo, hi) => {
            let (open, a) = match lo {
                Included(a) => ('[', a),
                Excluded(a) => ('(', a),
                Unbounded => ('(', f64::NEG_INFINITY),
            };
            let (close, b) = match hi {
                Included(b) => (']', b),
                Excluded(b) => (')', b),
                Unbounded => (')', f64::INFINITY),
            };
            format!("in {open}{a}, {b}{close}")
        }
    }
}

const POSITIVE: (Bound<f64>, Bound<f64>) = (Excluded(0.0), Unbounded);

/// Rotation about +y by `angle` (rad): columns are the rotated x, y, z axes.
fn rotation_y(angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}

/// `r · m · rᵀ`.
pub(crate) fn rotate(r: &Mat3, m: &Mat3) -> Mat3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, e) in row.iter_mut().enumerate() {
            *e = (0..3)
                .flat_map(|k| (0..3).map(move |l| (k, l)))
                .map(|(k, l)| r[i][k] * m[k][l] * r[j][l])
                .sum();
        }
    }
    out
}

/// Whether a zero principal moment is accepted (with a warning) or an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum ZeroMoments {
    /// Positive definite required (a body of the motorcycle tree, where every body moves on its
    /// own joint).
    Refused,
    /// Positive semi-definite accepted with a warning (the benchmark form: a point-mass wheel, a
    /// planar table's IByy = 0); the whole bicycle's mass matrix is checked by the model.
    Warned,
}

/// Checks that `inertia` (kg m²) is a usable inertia tensor: symmetric by construction and
/// positive definite (or semi-definite, per `zero`). Principal moments that break the triangle
/// inequality `I₁ + I₂ ≥ I₃` — which no rigid body does, but measured sets do within their
/// error — load with a warning stating the violation and its size. `key` is where it stands.
pub(crate) fn check_inertia(
    check: &Check<'_>,
    key: &str,
    inertia: &Mat3,
    zero: ZeroMoments,
) -> Result<(), VehicleError> {
    let m = nalgebra::Matrix3::from_fn(|i, j| inertia[i][j]);
    let mut moments: Vec<f64> = m.symmetric_eigenvalues().iter().copied().collect();
    moments.sort_by(f64::total_cmp);
    let list = moments
        .iter()
        .map(|x| format!("{x:.6}"))
        .collect::<Vec<_>>()
        .join(", ");
    let (a, b, c) = (moments[0], moments[1], moments[2]);
    let zero_below = ZERO_MOMENT * c.abs();
    let negative = moments.iter().any(|x| !x.is_finite()) || a < -zero_below;
    let is_zero = a <= zero_below;
    if negative || (is_zero && zero == ZeroMoments::Refused) {
        let wanted = match zero {
            ZeroMoments::Refused => "a positive-definite inertia tensor",
            ZeroMoments::Warned => {
                "a positive semi-definite inertia tensor (no negative principal moment)"
            }
        };
        return Err(check.invalid(
            key,
            format!(
                "the tensor is not positive definite (principal moments {list} kg m²); \
                 products of inertia may be too large or of the wrong sign"
            ),
            format!("{wanted}, products entered as tensor entries (ixz = −∫ x z dm)"),
        ));
    }
    if is_zero {
        check.warn(
            key,
            format!(
                "a principal moment of inertia is zero (principal moments {list} kg m²): a point \
                 mass or a moment the source table leaves out; loaded as given (the bicycle's \
                 mass matrix as a whole must still be positive definite)"
            ),
        );
    }
    if c > (a + b) * (1.0 + TRIANGLE_TOLERANCE) {
        let short = c - (a + b);
        check.warn(
            key,
            format!(
                "the principal moments {list} kg m² break the triangle inequality: \
                 {a:.6} + {b:.6} = {:.6} < {c:.6} by {short:.6} kg m² ({:.2} % of the largest), \
                 which no rigid body does (measurement error?); loaded as given: the models \
                 need only the mass matrix as a whole positive definite",
                a + b,
                100.0 * short / c
            ),
        );
    }
    Ok(())
}

/// The checked motorcycle of a deserialised file and the warnings of its checks; `file` is the
/// vehicle file (tyre paths are relative to its directory).
pub(crate) fn motorcycle(
    raw: MotorcycleFile,
    map: &SourceMap,
    file: &Path,
) -> Result<(MotorcycleSpec, Vec<String>), VehicleError> {
    let check = Check::new(map);
    let dir = file.parent().unwrap_or(Path::new(""));

    let name = raw.motorcycle.name.trim().to_string();
    if name.is_empty() {
        return Err(check.invalid("motorcycle.name", "the name is empty", "a name"));
    }
    let gravity = match raw.motorcycle.gravity {
        Some(g) => check.number(
            "motorcycle.gravity",
            g,
            (Excluded(0.0), Included(100.0)),
            "gravitational acceleration",
            "m/s²",
        )?,
        None => 9.81,
    };

    let (r_f, r_r) = (raw.front_wheel.radius, raw.rear_wheel.radius);
    // the wheels' numbers are checked first (their errors come before the tyres')
    let front_wheel_numbers = wheel_numbers(&check, "front_wheel", &raw.front_wheel)?;
    let rear_wheel_numbers = wheel_numbers(&check, "rear_wheel", &raw.rear_wheel)?;

    let geometry = geometry(&check, &raw.geometry, r_f)?;
    let points = spec::hard_points(&geometry, r_f, r_r);
    if geometry.wheelbase <= r_f + r_r {
        return Err(check.invalid(
            "geometry.wheelbase",
            format!(
                "the wheels overlap: wheelbase {} m ≤ front radius {r_f} m + rear radius {r_r} m",
                geometry.wheelbase
            ),
            "a wheelbase longer than the sum of the wheel radii",
        ));
    }
    if points.swingarm_pivot[0] >= geometry.wheelbase - r_f {
        return Err(check.invalid(
            "geometry.swingarm_length",
            format!(
                "the swingarm pivot (x = {:.3} m) is at or ahead of the front wheel's rear edge",
                points.swingarm_pivot[0]
            ),
            "a pivot between the wheels",
        ));
    }

    let front_tyre = tyre(
        &check,
        "front_tyre",
        &raw.front_tyre,
        dir,
        "front_wheel",
        r_f,
    )?;
    let rear_tyre = tyre(&check, "rear_tyre", &raw.rear_tyre, dir, "rear_wheel", r_r)?;
    let front_wheel = front_wheel_numbers.with(front_tyre);
    let rear_wheel = rear_wheel_numbers.with(rear_tyre);

    let refs = |from: Option<RefPoint>| -> Vec3 {
        match from.unwrap_or(RefPoint::Origin) {
            RefPoint::Origin => [0.0; 3],
            RefPoint::RearWheelCentre => points.rear_wheel_centre,
            RefPoint::FrontWheelCentre => points.front_wheel_centre,
            RefPoint::SwingarmPivot => points.swingarm_pivot,
            RefPoint::SteeringHead => points.steering_head,
        }
    };
    let b = &raw.bodies;
    let body = |name: &str, t: &BodyTable| rigid_body(&check, &format!("bodies.{name}"), t, &refs);
    let optional =
        |name: &str, t: &Option<BodyTable>| t.as_ref().map(|t| body(name, t)).transpose();
    let bodies = Bodies {
        rear_frame: body("rear_frame", &b.rear_frame)?,
        rider: optional("rider", &b.rider)?,
        engine: optional("engine", &b.engine)?,
        tank: optional("tank", &b.tank)?,
        seat: optional("seat", &b.seat)?,
        steering_head: body("steering_head", &b.steering_head)?,
        fork_sliders: body("fork_sliders", &b.fork_sliders)?,
        front_wheel: wheel_body(&front_wheel, points.front_wheel_centre),
        swingarm: body("swingarm", &b.swingarm)?,
        rear_wheel: wheel_body(&rear_wheel, points.rear_wheel_centre),
    };

    let front_suspension = fork(&check, &raw.front_suspension, &points)?;
    let rear_suspension = shock(&check, &raw.rear_suspension, &points, &refs)?;
    let drive = drive(&check, &raw.drive, r_r, &refs)?;
    let brakes = Brakes {
        front_share: check.number(
            "brakes.front_share",
            raw.brakes.front_share,
            (Included(0.0), Included(1.0)),
            "fraction of the brake torque at the front",
            "",
        )?,
    };
    let aero = raw
        .aero
        .as_ref()
        .map(|a| aero(&check, a, &refs))
        .transpose()?;

    let rider = super::rider_table::rider(&check, raw.rider.as_ref())?;
    let effects = effects(&check, raw.effects.as_ref(), VehicleForm::Motorcycle)?;
    warn_unused_aero_keys(&check, raw.effects.as_ref(), aero.is_some());
    let spec = MotorcycleSpec {
        file: file.to_path_buf(),
        name,
        gravity,
        geometry,
        points,
        bodies,
        front_wheel,
        rear_wheel,
        front_suspension,
        rear_suspension,
        drive,
        brakes,
        aero,
        effects,
        rider,
    };
    plausible_machine(&check, &spec)?;
    Ok((spec, check.into_warnings()))
}

/// The effects of the `[effects.NAME]` tables of a file of `form`: every name in the catalog
/// and applying to `form`, every key one of the effect's parameters, every value in its
/// plausible range; absent keys take their defaults.
pub(crate) fn effects(
    check: &Check<'_>,
    tables: Option<&BTreeMap<String, BTreeMap<String, f64>>>,
    form: VehicleForm,
) -> Result<Vec<EnabledEffect>, VehicleError> {
    let mut out = Vec::new();
    for (name, values) in tables.into_iter().flatten() {
        let path = format!("effects.{name}");
        let Some(effect) = effects::find(name) else {
            return Err(VehicleError::UnknownKey {
                at: check.map.locate(&path),
                key: path,
                expected: format!(
                    "an effect of the catalog ({}; `wobble effects`)",
                    effects::names()
                ),
            });
        };
        if !effect.applies_to(form) {
            let forms: Vec<&str> = effect.forms.iter().map(|f| f.label()).collect();
            return Err(VehicleError::Invalid {
                at: check.map.locate(&path),
                key: path,
                problem: format!(
                    "the effect {name} applies to the {} form only, not to a {} file",
                    forms.join(" and "),
                    form.label()
                ),
                expected: format!(
                    "an effect of the {} form ({}; `wobble effects`)",
                    form.label(),
                    effects::names_for(form)
                ),
            });
        }
        if let Some(key) = values
            .keys()
            .find(|k| !effect.parameters.iter().any(|p| p.name == k.as_str()))
        {
            let key = format!("{path}.{key}");
            return Err(VehicleError::UnknownKey {
                at: check.map.locate(&key),
                key,
                expected: format!(
                    "a parameter of {name} ({})",
                    effect
                        .parameters
                        .iter()
                        .map(|p| p.name)
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            });
        }
        let values = effect
            .parameters
            .iter()
            .map(|p| match values.get(p.name) {
                // infinity where the parameter allows it (a rigid joint: the effect off)
                Some(&v) if v == f64::INFINITY && p.max == f64::INFINITY => Ok(v),
                Some(&v) => check.number(
                    &format!("{path}.{}", p.name),
                    v,
                    (Included(p.min), Included(p.max)),
                    p.description,
                    p.unit,
                ),
                None => Ok(p.default),
            })
            .collect::<Result<Vec<f64>, _>>()?;
        out.push(effect.enable(values));
    }
    Ok(out)
}

/// Warns for each `effects.aero` key that only matters without an `[aero]` table when the file
/// has one (its air density and centre of pressure are used).
fn warn_unused_aero_keys(
    check: &Check<'_>,
    tables: Option<&BTreeMap<String, BTreeMap<String, f64>>>,
    has_table: bool,
) {
    let Some(values) = tables.and_then(|t| t.get(effects::aero::EFFECT.name)) else {
        return;
    };
    for key in effects::aero::WITHOUT_TABLE {
        if has_table && values.contains_key(key) {
            check.warn(
                &format!("effects.aero.{key}"),
                "not used: the file's [aero] table gives the air density and centre of pressure",
            );
        }
    }
}

/// Steering lock (deg) of a motorcycle whose file gives none: a typical road motorcycle's
/// (sport machines 25–30°, commuters and tourers 35–40°).
pub const STEER_LOCK_DEFAULT_DEG: f64 = 35.0;

/// Total mass of a single-track vehicle with its rider (kg) accepted: from a light bicycle-like
/// machine to a heavy touring motorcycle with two riders and luggage.
const TOTAL_MASS_RANGE: (f64, f64) = (20.0, 1000.0);

/// Largest mass of the rider body (kg): a heavy rider with passenger.
const RIDER_MASS_MAX: f64 = 300.0;

/// How far (m) a part's centre of mass may lie behind the rear or ahead of the front contact
/// point, to the side of the centre plane, and above the ground.
const PART_ENVELOPE: (f64, f64, f64) = (1.0, 0.5, 2.5);

/// Checks in a rider's words that the vehicle can exist: total and rider mass in range, every
/// part's centre of mass near the machine, and the total centre of mass between the contact
/// points (a static load share of each wheel between 0 and 1). Errors name the body to check.
fn plausible_machine(check: &Check<'_>, spec: &MotorcycleSpec) -> Result<(), VehicleError> {
    let total = spec.mass_properties();
    if let Some(rider) = &spec.bodies.rider {
        if rider.mass > RIDER_MASS_MAX {
            return Err(check.invalid(
                "bodies.rider.mass",
                format!("a {} kg rider", rider.mass),
                format!("a rider (with passenger) of at most {RIDER_MASS_MAX} kg"),
            ));
        }
    }
    let (lo, hi) = TOTAL_MASS_RANGE;
    let heaviest = spec
        .bodies
        .iter()
        .max_by(|a, b| a.1.mass.total_cmp(&b.1.mass))
        .map(|(name, _)| name)
        .unwrap_or("rear_frame");
    if !(lo..=hi).contains(&total.mass) {
        return Err(check.invalid(
            &format!("bodies.{heaviest}.mass"),
            format!(
                "the whole vehicle with its rider weighs {:.1} kg (the heaviest part is \
                 bodies.{heaviest})",
                total.mass
            ),
            format!("a total mass of a single-track vehicle with rider from {lo} kg to {hi} kg"),
        ));
    }
    let (x_rear, x_front) = (spec.points.rear_contact[0], spec.points.front_contact[0]);
    let x = total.cg[0];
    if x <= x_rear || x >= x_front {
        // The part whose first moment about the middle of the wheelbase is largest moved it.
        let middle = 0.5 * (x_rear + x_front);
        let culprit = spec
            .bodies
            .iter()
            .max_by(|a, b| {
                let arm = |r: &RigidBody| (r.mass * (r.cg[0] - middle)).abs();
                arm(a.1).total_cmp(&arm(b.1))
            })
            .map(|(name, _)| name)
            .unwrap_or("rear_frame");
        let (how, tip, contact) = if x >= x_front {
            (
                x - x_front,
                "forward over the front wheel",
                "ahead of the front",
            )
        } else {
            (
                x_rear - x,
                "backward over the rear wheel",
                "behind the rear",
            )
        };
        return Err(check.invalid(
            &format!("bodies.{culprit}.cg"),
            format!(
                "the centre of mass of the whole vehicle is {how:.3} m {contact} contact point \
                 (static front load share {:.2}): the machine would tip {tip}; check \
                 bodies.{culprit}.cg (and its cg_from)",
                spec.static_loads().front_share
            ),
            "a centre of mass between the two contact points (each wheel carrying 0–100 % of \
             the weight)",
        ));
    }
    let (margin, side, height) = PART_ENVELOPE;
    for (name, body) in spec.bodies.iter() {
        let [bx, by, bz] = body.cg;
        let out = if bx < x_rear - margin {
            Some(format!(
                "{:.3} m behind the rear contact point",
                x_rear - bx
            ))
        } else if bx > x_front + margin {
            Some(format!(
                "{:.3} m ahead of the front contact point",
                bx - x_front
            ))
        } else if by.abs() > side {
            Some(format!("{:.3} m to the side of the centre plane", by.abs()))
        } else if bz > height {
            Some(format!("{bz:.3} m above the ground"))
        } else {
            None
        };
        if let Some(out) = out {
            return Err(check.invalid(
                &format!("bodies.{name}.cg"),
                format!("the centre of mass of bodies.{name} is {out}"),
                format!(
                    "a part of the machine: at most {margin} m behind the rear or ahead of the \
                     front contact point, {side} m to the side, {height} m high (check cg_from)"
                ),
            ));
        }
    }
    Ok(())
}

fn geometry(
    check: &Check<'_>,
    g: &super::file::GeometryTable,
    front_radius: f64,
) -> Result<Geometry, VehicleError> {
    let wheelbase = check.number(
        "geometry.wheelbase",
        g.wheelbase,
        (Excluded(0.2), Excluded(5.0)),
        "wheelbase",
        "m",
    )?;
    let caster_deg = check.number(
        "geometry.caster_deg",
        g.caster_deg,
        (Excluded(0.0), Excluded(60.0)),
        "caster angle",
        "deg",
    )?;
    let fork_offset = check.number(
        "geometry.fork_offset",
        g.fork_offset,
        (Included(-0.3), Included(0.3)),
        "fork offset",
        "m",
    )?;
    let swingarm_length = check.number(
        "geometry.swingarm_length",
        g.swingarm_length,
        (Excluded(0.0), Excluded(2.0)),
        "swingarm length",
        "m",
    )?;
    let swingarm_angle_deg = check.number(
        "geometry.swingarm_angle_deg",
        g.swingarm_angle_deg,
        (Excluded(-45.0), Excluded(45.0)),
        "swingarm angle",
        "deg",
    )?;
    let steering_head_height = check.number(
        "geometry.steering_head_height",
        g.steering_head_height,
        (Excluded(0.0), Excluded(3.0)),
        "steering-head height",
        "m",
    )?;
    let steer_lock_deg = match g.steer_lock_deg {
        Some(lock) => check.number(
            "geometry.steer_lock_deg",
            lock,
            (Excluded(5.0), Included(60.0)),
            "steering lock (largest steer angle either way)",
            "deg",
        )?,
        None => STEER_LOCK_DEFAULT_DEG,
    };
    let head_bearing_spacing = g
        .head_bearing_spacing
        .map(|d| {
            check.number(
                "geometry.head_bearing_spacing",
                d,
                (Excluded(0.0), Included(0.5)),
                "distance between the steering-head bearings",
                "m",
            )
        })
        .transpose()?;
    let caster = caster_deg.to_radians();
    Ok(Geometry {
        head_bearing_spacing,
        steer_lock: steer_lock_deg.to_radians(),
        wheelbase,
        caster,
        fork_offset,
        swingarm_length,
        swingarm_angle: swingarm_angle_deg.to_radians(),
        steering_head_height,
        trail: spec::trail(caster, fork_offset, front_radius),
    })
}

/// The wheel's own numbers (the tyre is filled in later).
/// A wheel's checked numbers, before its tyre is mounted.
struct WheelNumbers {
    radius: f64,
    mass: f64,
    inertia_polar: f64,
    inertia_diametral: f64,
}

impl WheelNumbers {
    fn with(self, tyre: TyreSpec) -> Wheel {
        Wheel {
            radius: self.radius,
            mass: self.mass,
            inertia_polar: self.inertia_polar,
            inertia_diametral: self.inertia_diametral,
            tyre,
        }
    }
}

fn wheel_numbers(
    check: &Check<'_>,
    path: &str,
    w: &WheelTable,
) -> Result<WheelNumbers, VehicleError> {
    let key = |k: &str| format!("{path}.{k}");
    let radius = check.number(
        &key("radius"),
        w.radius,
        (Excluded(0.05), Included(1.5)),
        "wheel radius",
        "m",
    )?;
    let mass = check.number(
        &key("mass"),
        w.mass,
        (Excluded(0.0), Included(500.0)),
        "mass",
        "kg",
    )?;
    let polar = check.number(
        &key("inertia_polar"),
        w.inertia_polar,
        POSITIVE,
        "moment of inertia",
        "kg m²",
    )?;
    let diametral = check.number(
        &key("inertia_diametral"),
        w.inertia_diametral,
        POSITIVE,
        "moment of inertia",
        "kg m²",
    )?;
    if polar > 2.0 * diametral * (1.0 + TRIANGLE_TOLERANCE) {
        check.warn(
            &key("inertia_polar"),
            format!(
                "the polar moment {polar} kg m² exceeds twice the diametral moment {diametral} \
                 kg m² by {:.6} kg m² (the triangle inequality; equal for a thin disc or ring), \
                 which no real wheel does (measurement error?); loaded as given",
                polar - 2.0 * diametral
            ),
        );
    }
    Ok(WheelNumbers {
        radius,
        mass,
        inertia_polar: polar,
        inertia_diametral: diametral,
    })
}

fn wheel_body(wheel: &Wheel, centre: Vec3) -> RigidBody {
    let (d, p) = (wheel.inertia_diametral, wheel.inertia_polar);
    RigidBody {
        mass: wheel.mass,
        cg: centre,
        inertia: [[d, 0.0, 0.0], [0.0, p, 0.0], [0.0, 0.0, d]],
    }
}

fn tyre(
    check: &Check<'_>,
    path: &str,
    t: &TyreTable,
    dir: &Path,
    wheel_path: &str,
    wheel_radius: f64,
) -> Result<TyreSpec, VehicleError> {
    let file_key = format!("{path}.file");
    if t.file.trim().is_empty() {
        return Err(check.invalid(&file_key, "the file name is empty", "a .tir file path"));
    }
    let mut overrides = BTreeMap::new();
    for (name, &value) in t.overrides.iter().flatten() {
        let key = format!("{path}.overrides.{name}");
        let Some(rule) = override_rule(name) else {
            return Err(VehicleError::UnknownKey {
                at: check.map.locate(&key),
                key,
                expected: "a Magic Formula parameter name as in a .tir file, in upper case \
                           (LMUY, CROWN_RADIUS, …)"
                    .into(),
            });
        };
        let range = if rule.non_negative {
            (Included(0.0), Unbounded)
        } else {
            (Unbounded, Unbounded)
        };
        let what = if rule.scaling {
            "scaling factor"
        } else {
            "parameter value (SI)"
        };
        let value = check.number(&key, value, range, what, "")?;
        plausible(name, value).map_err(|problem| {
            check.invalid(&key, problem, "a physically meaningful value (SI)")
        })?;
        overrides.insert(name.clone(), value);
    }
    let file = dir.join(t.file.trim());
    let props = TyreSpec::read(&file, &overrides).map_err(|source| VehicleError::Tyre {
        at: check.map.locate(&file_key),
        key: file_key.clone(),
        cause: source,
    })?;
    let mut spec = TyreSpec {
        file,
        overrides,
        properties: props.clone(),
        warnings: Vec::new(),
    };
    props.check_relaxation().map_err(|problem| {
        let key = relaxation_culprit(&spec, &props)
            .map_or(file_key.clone(), |k| format!("{path}.overrides.{k}"));
        check.invalid(&key, problem, "relaxation coefficients giving lengths ≥ 0")
    })?;
    spec.warnings = props
        .load_warnings()
        .into_iter()
        .map(|w| format!("{}: {w}", spec.file.display()))
        .collect();
    let r0 = props.params.unloaded_radius;
    if !(r0.is_finite() && (wheel_radius - r0).abs() <= WHEEL_RADIUS_TOLERANCE * r0) {
        let gap = (wheel_radius - r0) * 1000.0;
        let how = if gap > 0.0 { "float" } else { "sink" };
        return Err(check.invalid(
            &format!("{wheel_path}.radius"),
            format!(
                "the wheel centre stands {wheel_radius} m above the ground but the tyre {} \
                 has an unloaded radius of {r0} m: the wheel would {how} {:.1} mm {} the ground",
                spec.file.display(),
                gap.abs(),
                if gap > 0.0 { "above" } else { "into" },
            ),
            format!(
                "a radius within {:.0} % ({:.1} mm) of the tyre's unloaded radius, or an \
                 UNLOADED_RADIUS override in [{path}.overrides]",
                WHEEL_RADIUS_TOLERANCE * 100.0,
                WHEEL_RADIUS_TOLERANCE * r0 * 1000.0
            ),
        ));
    }
    Ok(spec)
}

/// The relaxation override that makes the lengths negative: the first shape coefficient whose
/// value from the file (0 if the file has none) passes the check — the peak values PTX1, PTY1
/// and the carcass stiffnesses are not tried, since 0 there passes by switching relaxation off;
/// else the first relaxation override; `None` when none is overridden.
fn relaxation_culprit(spec: &TyreSpec, props: &TyreProperties) -> Option<&'static str> {
    let overridden: Vec<&'static str> = relaxation_keys(props.family)
        .iter()
        .copied()
        .filter(|k| spec.overrides.contains_key(*k))
        .collect();
    let from_file = TyreProperties::read(&spec.file).ok();
    let fixes = |key: &str| {
        from_file.as_ref().is_some_and(|file| {
            let mut trial = props.clone();
            trial.params.set(key, file.params.get(key).unwrap_or(0.0));
            trial.check_relaxation().is_ok()
        })
    };
    const PEAKS: [&str; 4] = [
        "PTX1",
        "PTY1",
        "LONGITUDINAL_STIFFNESS",
        "LATERAL_STIFFNESS",
    ];
    overridden
        .iter()
        .copied()
        .find(|k| !PEAKS.contains(k) && fixes(k))
        .or(overridden.first().copied())
}

fn rigid_body(
    check: &Check<'_>,
    path: &str,
    t: &BodyTable,
    refs: &impl Fn(Option<RefPoint>) -> Vec3,
) -> Result<RigidBody, VehicleError> {
    let key = |k: &str| format!("{path}.{k}");
    let mass = check.number(
        &key("mass"),
        t.mass,
        (Excluded(0.0), Included(2000.0)),
        "mass",
        "kg",
    )?;
    let offset = check.point(&key("cg"), t.cg, "centre-of-mass")?;
    let cg = spec::add(refs(t.cg_from), offset);
    if cg[2] <= 0.0 {
        return Err(check.invalid(
            &key("cg"),
            format!(
                "the centre of mass is at z = {:.4} m, on or below the ground",
                cg[2]
            ),
            "a centre of mass above the ground (z > 0 in the ground frame)",
        ));
    }
    let part = inertia(check, &key("inertia"), &t.inertia)?;
    check_inertia(check, &key("inertia"), &part, ZeroMoments::Refused)?;
    let pitch_deg = match t.inertia_frame_pitch_deg {
        Some(p) => check.number(
            &key("inertia_frame_pitch_deg"),
            p,
            (Included(-180.0), Included(180.0)),
            "pitch angle",
            "deg",
        )?,
        None => 0.0,
    };
    let inertia = rotate(&rotation_y(pitch_deg.to_radians()), &part);
    Ok(RigidBody { mass, cg, inertia })
}

fn inertia(check: &Check<'_>, path: &str, t: &InertiaTable) -> Result<Mat3, VehicleError> {
    let moment = |k: &str, v: f64| {
        check.number(
            &format!("{path}.{k}"),
            v,
            POSITIVE,
            "moment of inertia",
            "kg m²",
        )
    };
    let product = |k: &str, v: Option<f64>| match v {
        Some(v) => check.number(
            &format!("{path}.{k}"),
            v,
            (Unbounded, Unbounded),
            "product of inertia",
            "kg m²",
        ),
        None => Ok(0.0),
    };
    let (xx, yy, zz) = (
        moment("ixx", t.ixx)?,
        moment("iyy", t.iyy)?,
        moment("izz", t.izz)?,
    );
    let (xy, xz, yz) = (
        product("ixy", t.ixy)?,
        product("ixz", t.ixz)?,
        product("iyz", t.iyz)?,
    );
    Ok([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
}

/// The spring–damper numbers shared by the fork and the shocks.
struct ElementTables<'t> {
    path: &'t str,
    travel_mm: f64,
    design_travel_mm: f64,
    count: Option<u32>,
    bump_stop_stiffness: f64,
    top_out_stiffness: Option<f64>,
    spring: &'t SpringTable,
    damper: &'t DamperTable,
}

fn element(check: &Check<'_>, t: ElementTables<'_>) -> Result<Suspension, VehicleError> {
    let key = |k: &str| format!("{}.{k}", t.path);
    let travel_mm = check.number(
        &key("travel_mm"),
        t.travel_mm,
        (Excluded(0.0), Included(1000.0)),
        "suspension travel",
        "mm",
    )?;
    let design_travel_mm = check.number(
        &key("design_travel_mm"),
        t.design_travel_mm,
        (Included(0.0), Included(travel_mm)),
        "design travel (compression at the design position, within the travel)",
        "mm",
    )?;
    let count = t.count.unwrap_or(1);
    if !(1..=16).contains(&count) {
        return Err(check.invalid(
            &key("count"),
            format!("got {count}"),
            "a number of identical units in parallel from 1 to 16",
        ));
    }
    let bump_stop_stiffness = check.number(
        &key("bump_stop_stiffness"),
        t.bump_stop_stiffness,
        (Excluded(0.0), Included(1e9)),
        "stop stiffness",
        "N/m",
    )?;
    let top_out_stiffness = match t.top_out_stiffness {
        Some(k) => check.number(
            &key("top_out_stiffness"),
            k,
            (Excluded(0.0), Included(1e9)),
            "stop stiffness",
            "N/m",
        )?,
        None => bump_stop_stiffness,
    };
    Ok(Suspension {
        travel: travel_mm / 1000.0,
        design_travel: design_travel_mm / 1000.0,
        count,
        spring: spring(check, &key("spring"), t.spring, travel_mm)?,
        damper: damper(check, &key("damper"), t.damper)?,
        bump_stop_stiffness,
        top_out_stiffness,
    })
}

/// What a spring or damper table gives.
enum Given<'t> {
    /// The linear coefficient.
    Linear(f64),
    /// Abscissae and forces of a curve.
    Curve(&'t [f64], &'t [f64]),
}

/// Either the linear coefficient or both arrays of a curve; the error names what is missing or
/// doubled.
fn linear_or_curve<'t>(
    check: &Check<'_>,
    path: &str,
    (linear_key, linear): (&str, Option<f64>),
    (x_key, x): (&str, Option<&'t Vec<f64>>),
    y: Option<&'t Vec<f64>>,
) -> Result<Given<'t>, VehicleError> {
    let either = format!(
        "either `{linear_key}` (linear) or `{x_key}` and `force` (a measured curve) in [{path}]"
    );
    match (linear, x, y) {
        (Some(k), None, None) => Ok(Given::Linear(k)),
        (None, Some(x), Some(y)) => Ok(Given::Curve(x, y)),
        (Some(_), _, _) => Err(check.invalid(
            &format!("{path}.{linear_key}"),
            "both a linear coefficient and a curve are given",
            either,
        )),
        (None, None, None) => Err(VehicleError::Missing {
            at: check.map.locate(path),
            key: format!("{path}.{linear_key}"),
            expected: either,
        }),
        (None, Some(_), None) => Err(VehicleError::Missing {
            at: check.map.locate(path),
            key: format!("{path}.force"),
            expected: format!("the forces of the curve `{x_key}` in [{path}]"),
        }),
        (None, None, Some(_)) => Err(VehicleError::Missing {
            at: check.map.locate(path),
            key: format!("{path}.{x_key}"),
            expected: format!("the abscissae of the curve `force` in [{path}]"),
        }),
    }
}

/// Checks a curve: as many forces as abscissae, at least two points, abscissae strictly
/// increasing, forces non-decreasing, all finite.
fn curve(
    check: &Check<'_>,
    path: &str,
    x_key: &str,
    (x, y): (&[f64], &[f64]),
    unit: &str,
) -> Result<(), VehicleError> {
    if x.len() < 2 {
        return Err(check.invalid(
            &format!("{path}.{x_key}"),
            format!("the curve has {} point(s)", x.len()),
            "at least two points",
        ));
    }
    if x.len() != y.len() {
        return Err(check.invalid(
            &format!("{path}.force"),
            format!("{} forces for {} values of `{x_key}`", y.len(), x.len()),
            format!("one force per value of `{x_key}`"),
        ));
    }
    for (i, (&xi, &yi)) in x.iter().zip(y).enumerate() {
        let xk = format!("{path}.{x_key}[{i}]");
        let yk = format!("{path}.force[{i}]");
        check.number(&xk, xi, (Unbounded, Unbounded), "number", unit)?;
        check.number(&yk, yi, (Unbounded, Unbounded), "force", "N")?;
        if i > 0 && xi <= x[i - 1] {
            return Err(check.invalid(
                &xk,
                format!("{xi} {unit} does not come after {} {unit}", x[i - 1]),
                format!("`{x_key}` strictly increasing"),
            ));
        }
        if i > 0 && yi < y[i - 1] {
            return Err(check.invalid(
                &yk,
                format!(
                    "the force falls from {} N to {yi} N; the characteristic must not decrease",
                    y[i - 1]
                ),
                "forces non-decreasing along the curve (monotone interpolation keeps them so)",
            ));
        }
    }
    Ok(())
}

fn spring(
    check: &Check<'_>,
    path: &str,
    s: &SpringTable,
    travel_mm: f64,
) -> Result<Spring, VehicleError> {
    let preload = match s.preload {
        Some(p) => check.number(
            &format!("{path}.preload"),
            p,
            (Included(0.0), Included(1e6)),
            "preload",
            "N",
        )?,
        None => 0.0,
    };
    let force = match linear_or_curve(
        check,
        path,
        ("stiffness", s.stiffness),
        ("travel_mm", s.travel_mm.as_ref()),
        s.force.as_ref(),
    )? {
        Given::Linear(k) => Characteristic::Linear {
            slope: check.number(
                &format!("{path}.stiffness"),
                k,
                (Excluded(0.0), Included(1e8)),
                "spring stiffness",
                "N/m",
            )?,
        },
        Given::Curve(x, y) => {
            curve(check, path, "travel_mm", (x, y), "mm")?;
            let (first, last) = (x[0], x[x.len() - 1]);
            if first > 0.0 || last < travel_mm {
                return Err(check.invalid(
                    &format!("{path}.travel_mm"),
                    format!(
                        "the curve covers {first} mm to {last} mm but the suspension works \
                         from 0 mm to {travel_mm} mm"
                    ),
                    "a curve from 0 mm (full extension) to at least the travel",
                ));
            }
            Characteristic::Table {
                x: x.iter().map(|mm| mm / 1000.0).collect(),
                force: y.to_vec(),
            }
        }
    };
    Ok(Spring { preload, force })
}

fn damper(check: &Check<'_>, path: &str, d: &DamperTable) -> Result<Damper, VehicleError> {
    let force = match linear_or_curve(
        check,
        path,
        ("coefficient", d.coefficient),
        ("extension_velocity", d.extension_velocity.as_ref()),
        d.force.as_ref(),
    )? {
        Given::Linear(c) => Characteristic::Linear {
            slope: check.number(
                &format!("{path}.coefficient"),
                c,
                (Included(0.0), Included(1e7)),
                "damping coefficient",
                "N s/m",
            )?,
        },
        Given::Curve(v, f) => {
            curve(check, path, "extension_velocity", (v, f), "m/s")?;
            if v[0] >= 0.0 || v[v.len() - 1] <= 0.0 {
                return Err(check.invalid(
                    &format!("{path}.extension_velocity"),
                    format!("the curve covers {} m/s to {} m/s", v[0], v[v.len() - 1]),
                    "a curve from compression (velocity < 0) to extension (velocity > 0)",
                ));
            }
            for (i, (&vi, &fi)) in v.iter().zip(f).enumerate() {
                if vi * fi < 0.0 {
                    return Err(check.invalid(
                        &format!("{path}.force[{i}]"),
                        format!(
                            "force {fi} N at extension velocity {vi} m/s: the damper would \
                             feed energy in"
                        ),
                        "forces with the sign of the velocity (positive resisting extension)",
                    ));
                }
            }
            Characteristic::Table {
                x: v.to_vec(),
                force: f.to_vec(),
            }
        }
    };
    Ok(Damper { force })
}

fn fork(
    check: &Check<'_>,
    t: &ForkTable,
    points: &HardPoints,
) -> Result<FrontSuspension, VehicleError> {
    let element = element(
        check,
        ElementTables {
            path: "front_suspension",
            travel_mm: t.travel_mm,
            design_travel_mm: t.design_travel_mm,
            count: t.count,
            bump_stop_stiffness: t.bump_stop_stiffness,
            top_out_stiffness: t.top_out_stiffness,
            spring: &t.spring,
            damper: &t.damper,
        },
    )?;
    Ok(FrontSuspension {
        axis: points.steer_axis,
        element,
    })
}

fn shock(
    check: &Check<'_>,
    t: &ShockTable,
    points: &HardPoints,
    refs: &impl Fn(Option<RefPoint>) -> Vec3,
) -> Result<RearSuspension, VehicleError> {
    let lower = spec::add(
        refs(t.lower_mount_from),
        check.point("rear_suspension.lower_mount", t.lower_mount, "mount")?,
    );
    let upper = spec::add(
        refs(t.upper_mount_from),
        check.point("rear_suspension.upper_mount", t.upper_mount, "mount")?,
    );
    let element = element(
        check,
        ElementTables {
            path: "rear_suspension",
            travel_mm: t.travel_mm,
            design_travel_mm: t.design_travel_mm,
            count: t.count,
            bump_stop_stiffness: t.bump_stop_stiffness,
            top_out_stiffness: t.top_out_stiffness,
            spring: &t.spring,
            damper: &t.damper,
        },
    )?;
    let rear = RearSuspension {
        lower_mount: lower,
        upper_mount: upper,
        element,
    };
    let length = rear.design_length();
    if length < 1e-3 {
        return Err(check.invalid(
            "rear_suspension.upper_mount",
            "the two mounts coincide",
            "an upper mount apart from the lower one",
        ));
    }
    let still = rear.element.travel - rear.element.design_travel;
    if still >= length {
        return Err(check.invalid(
            "rear_suspension.travel_mm",
            format!(
                "the shock is {length:.4} m long at the design position and would have to \
                 shorten by {still:.4} m more to reach full compression"
            ),
            "travel − design travel shorter than the mount-to-mount length",
        ));
    }
    let ratio = rear.motion_ratio(points.swingarm_pivot, points.rear_wheel_centre);
    if !(0.05..=5.0).contains(&ratio) {
        return Err(check.invalid(
            "rear_suspension.lower_mount",
            if ratio < 0.0 {
                format!(
                    "with these mounts the shock lengthens {:.3} m per metre of rear wheel rise, \
                     so it cannot carry the swingarm",
                    -ratio
                )
            } else {
                format!(
                    "with these mounts the shock shortens {ratio:.3} m per metre of rear wheel \
                     rise, so it cannot carry the swingarm"
                )
            },
            "mounts placed so that the shock shortens as the wheel rises (motion ratio \
             0.05 to 5)",
        ));
    }
    Ok(rear)
}

fn drive(
    check: &Check<'_>,
    t: &DriveTable,
    rear_radius: f64,
    refs: &impl Fn(Option<RefPoint>) -> Vec3,
) -> Result<ChainDrive, VehicleError> {
    let front_sprocket_radius = check.number(
        "drive.front_sprocket_radius",
        t.front_sprocket_radius,
        (Excluded(0.0), Excluded(0.5)),
        "sprocket pitch radius",
        "m",
    )?;
    let rear_sprocket_radius = check.number(
        "drive.rear_sprocket_radius",
        t.rear_sprocket_radius,
        (Excluded(0.0), Excluded(rear_radius)),
        "sprocket pitch radius (smaller than the rear wheel)",
        "m",
    )?;
    let centre = spec::add(
        refs(t.front_sprocket_centre_from),
        check.point(
            "drive.front_sprocket_centre",
            t.front_sprocket_centre,
            "sprocket centre",
        )?,
    );
    if centre[2] <= front_sprocket_radius {
        return Err(check.invalid(
            "drive.front_sprocket_centre",
            format!(
                "the sprocket centre is at z = {:.4} m, so the sprocket reaches the ground",
                centre[2]
            ),
            "a sprocket centre higher above the ground than its radius",
        ));
    }
    Ok(ChainDrive {
        front_sprocket_centre: centre,
        front_sprocket_radius,
        rear_sprocket_radius,
    })
}

fn aero(
    check: &Check<'_>,
    t: &AeroTable,
    refs: &impl Fn(Option<RefPoint>) -> Vec3,
) -> Result<Aero, VehicleError> {
    Ok(Aero {
        frontal_area: check.number(
            "aero.frontal_area",
            t.frontal_area,
            (Included(0.0), Included(10.0)),
            "frontal area",
            "m²",
        )?,
        drag_coefficient: check.number(
            "aero.drag_coefficient",
            t.drag_coefficient,
            (Included(0.0), Included(5.0)),
            "drag coefficient",
            "",
        )?,
        lift_coefficient: check.number(
            "aero.lift_coefficient",
            t.lift_coefficient,
            (Included(-5.0), Included(5.0)),
            "lift coefficient",
            "",
        )?,
        air_density: check.number(
            "aero.air_density",
            t.air_density,
            (Excluded(0.0), Included(5.0)),
            "air density",
            "kg/m³",
        )?,
        centre_of_pressure: spec::add(
            refs(t.centre_of_pressure_from),
            check.point(
                "aero.centre_of_pressure",
                t.centre_of_pressure,
                "centre-of-pressure",
            )?,
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intervals_read_naturally() {
        assert_eq!(interval(Excluded(0.0), Unbounded), "> 0");
        assert_eq!(interval(Excluded(0.0), Excluded(60.0)), "in (0, 60)");
        assert_eq!(interval(Included(0.0), Included(1.0)), "in [0, 1]");
    }

    #[test]
    fn rotation_keeps_the_principal_moments() {
        let part = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]];
        let g = rotate(&rotation_y(0.4), &part);
        let trace = g[0][0] + g[1][1] + g[2][2];
        assert!((trace - 6.0).abs() < 1e-12);
        assert!((g[0][2] - g[2][0]).abs() < 1e-15);
        assert!(g[0][2].abs() > 0.1);
        // A quarter turn about y swaps the x and z moments.
        let q = rotate(&rotation_y(std::f64::consts::FRAC_PI_2), &part);
        assert!((q[0][0] - 3.0).abs() < 1e-12 && (q[2][2] - 1.0).abs() < 1e-12);
    }
}
