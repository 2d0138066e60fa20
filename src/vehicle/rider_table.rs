//! The `[rider]` table of a motorcycle file: the PID + preview rider's settings
//! ([`crate::sim::rider::RiderSettings`], `docs/rider.md`), every key optional (the defaults
//! hold where one is left out; gains left out are designed from the linear model).

use std::ops::Bound::{Excluded, Included, Unbounded};

use serde::Deserialize;

use super::error::VehicleError;
use super::validate::Check;
use crate::sim::rider::RiderSettings;

/// The table as written.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RiderTable {
    pub preview_time: Option<f64>,
    pub roll_gain: Option<f64>,
    pub roll_rate_gain: Option<f64>,
    pub steer_damping: Option<f64>,
    pub path_gain: Option<f64>,
    pub roll_integral_time: Option<f64>,
    pub target_roll_lag: Option<f64>,
    pub roll_rate_cutoff: Option<f64>,
    pub roll_decay: Option<f64>,
    pub target_decay: Option<f64>,
    pub max_roll_deg: Option<f64>,
    pub max_steer_torque: Option<f64>,
    pub speed_time: Option<f64>,
    pub speed_integral_time: Option<f64>,
    pub feed_forward: Option<bool>,
    pub feed_forward_time: Option<f64>,
}

/// The settings of `table` (the defaults without one), every number checked.
pub(crate) fn rider(
    check: &Check<'_>,
    table: Option<&RiderTable>,
) -> Result<RiderSettings, VehicleError> {
    let d = RiderSettings::default();
    let Some(t) = table else {
        return Ok(d);
    };
    let positive = (Excluded(0.0), Unbounded);
    let non_negative = (Included(0.0), Unbounded);
    let number = |key: &str, value: Option<f64>, default: f64, range, what: &str, unit: &str| {
        value.map_or(Ok(default), |v| {
            check.number(&format!("rider.{key}"), v, range, what, unit)
        })
    };
    let gain = |key: &str, value: Option<f64>, what: &str, unit: &str| {
        value
            .map(|v| check.number(&format!("rider.{key}"), v, non_negative, what, unit))
            .transpose()
    };
    Ok(RiderSettings {
        preview_time: t
            .preview_time
            .map(|v| {
                check.number(
                    "rider.preview_time",
                    v,
                    (Excluded(0.0), Included(10.0)),
                    "preview time",
                    "s",
                )
            })
            .transpose()?,
        roll_gain: gain("roll_gain", t.roll_gain, "roll gain", "N m/rad")?,
        roll_rate_gain: gain(
            "roll_rate_gain",
            t.roll_rate_gain,
            "roll-rate gain",
            "N m s/rad",
        )?,
        steer_damping: gain(
            "steer_damping",
            t.steer_damping,
            "steer damping",
            "N m s/rad",
        )?,
        path_gain: gain("path_gain", t.path_gain, "path gain", "rad/m")?,
        roll_integral_time: number(
            "roll_integral_time",
            t.roll_integral_time,
            d.roll_integral_time,
            non_negative,
            "integral time (0: none)",
            "s",
        )?,
        target_roll_lag: number(
            "target_roll_lag",
            t.target_roll_lag,
            d.target_roll_lag,
            positive,
            "time constant",
            "s",
        )?,
        roll_rate_cutoff: number(
            "roll_rate_cutoff",
            t.roll_rate_cutoff,
            d.roll_rate_cutoff,
            positive,
            "cut-off",
            "Hz",
        )?,
        roll_decay: number(
            "roll_decay",
            t.roll_decay,
            d.roll_decay,
            positive,
            "decay rate",
            "1/s",
        )?,
        target_decay: number(
            "target_decay",
            t.target_decay,
            d.target_decay,
            positive,
            "decay rate",
            "1/s",
        )?,
        max_roll_deg: number(
            "max_roll_deg",
            t.max_roll_deg,
            d.max_roll_deg,
            (Excluded(0.0), Excluded(90.0)),
            "roll limit",
            "deg",
        )?,
        max_steer_torque: number(
            "max_steer_torque",
            t.max_steer_torque,
            d.max_steer_torque,
            positive,
            "torque limit",
            "N m",
        )?,
        speed_time: number(
            "speed_time",
            t.speed_time,
            d.speed_time,
            positive,
            "time constant",
            "s",
        )?,
        speed_integral_time: number(
            "speed_integral_time",
            t.speed_integral_time,
            d.speed_integral_time,
            non_negative,
            "integral time (0: none)",
            "s",
        )?,
        feed_forward: t.feed_forward.unwrap_or(d.feed_forward),
        feed_forward_time: number(
            "feed_forward_time",
            t.feed_forward_time,
            d.feed_forward_time,
            (Excluded(0.0), Included(10.0)),
            "time",
            "s",
        )?,
    })
}
