//! The models as [`Ode`]s: the motorcycle's full state with a rider's states appended, and the
//! knife-edge benchmark bicycle's minimal state.

use super::integrate::Ode;
use crate::model::knife_edge::{state, KnifeEdgeBicycle, KnifeEdgeError, KnifeEdgeWorkspace};
use crate::model::{Inputs, ModelError, ModelWorkspace, MotorcycleModel};

/// Who holds the handlebar and the throttle: inputs from time, the model's full state and the
/// controller's own states (integrators, filters), and those states' rates.
pub trait Rider {
    /// Number of the rider's states (appended to the model's full state).
    fn len(&self) -> usize;
    /// True without states.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The inputs at time `t` (s) for the model's full state `x` and the rider's states `z`,
    /// with the rates of `z` in `dz`. A function of its arguments (no hidden state), so that
    /// an observer can ask again what the rider did at a sample.
    fn act(&self, model: &MotorcycleModel, t: f64, x: &[f64], z: &[f64], dz: &mut [f64]) -> Inputs;
}

/// Nobody: the drive torque held, the steer torque a given function of time (a pulse, zero).
pub struct OpenLoop<F: Fn(f64) -> f64> {
    /// Drive torque (N m).
    pub drive_torque: f64,
    /// Steer torque at t (N m).
    pub steer_torque: F,
}

impl<F: Fn(f64) -> f64> Rider for OpenLoop<F> {
    fn len(&self) -> usize {
        0
    }

    fn act(&self, _: &MotorcycleModel, t: f64, _: &[f64], _: &[f64], _: &mut [f64]) -> Inputs {
        Inputs {
            steer_torque: (self.steer_torque)(t),
            drive_torque: self.drive_torque,
            ..Inputs::default()
        }
    }
}

/// The motorcycle with its rider: state = the model's full state, then the rider's.
pub struct Riding<'a, R: Rider> {
    /// The model.
    pub model: &'a MotorcycleModel,
    /// Its buffers.
    pub ws: ModelWorkspace,
    /// The rider.
    pub rider: &'a R,
    /// The inputs of the last evaluation.
    pub inputs: Inputs,
}

impl<'a, R: Rider> Riding<'a, R> {
    /// `model` ridden by `rider`.
    pub fn new(model: &'a MotorcycleModel, rider: &'a R) -> Self {
        Riding {
            model,
            ws: ModelWorkspace::new(model),
            rider,
            inputs: Inputs::default(),
        }
    }

    /// Length of the model's full state.
    pub fn model_len(&self) -> usize {
        self.model.layout().full_len()
    }
}

impl<R: Rider> Ode for Riding<'_, R> {
    type Error = ModelError;

    fn len(&self) -> usize {
        self.model_len() + self.rider.len()
    }

    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), ModelError> {
        let n = self.model_len();
        let (xm, z) = x.split_at(n);
        let (dxm, dz) = dx.split_at_mut(n);
        self.inputs = self.rider.act(self.model, t, xm, z, dz);
        self.model.f_full(&mut self.ws, xm, &self.inputs, dxm)
    }
}

/// The knife-edge benchmark bicycle with a steer torque and a roll torque given in time.
pub struct Coasting<'a, F: FnMut(f64) -> (f64, f64)> {
    /// The bicycle.
    pub bike: &'a KnifeEdgeBicycle,
    /// Its buffers.
    pub ws: KnifeEdgeWorkspace,
    /// (steer torque, roll torque) at t (N m).
    pub torques: F,
}

impl<'a, F: FnMut(f64) -> (f64, f64)> Coasting<'a, F> {
    /// `bike` with `torques`.
    pub fn new(bike: &'a KnifeEdgeBicycle, torques: F) -> Self {
        Coasting {
            bike,
            ws: KnifeEdgeWorkspace::new(bike),
            torques,
        }
    }
}

impl<F: FnMut(f64) -> (f64, f64)> Ode for Coasting<'_, F> {
    type Error = KnifeEdgeError;

    fn len(&self) -> usize {
        state::N
    }

    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), KnifeEdgeError> {
        let (steer, roll) = (self.torques)(t);
        let x: [f64; state::N] = x.try_into().expect("the minimal state's length");
        dx.copy_from_slice(&self.bike.f_min(&mut self.ws, &x, steer, roll)?);
        Ok(())
    }
}
