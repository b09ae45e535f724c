//! What a controller knows of the airframe it flies: mass, gravity, inertia, arm, rotor
//! coefficients and speed limits. One parameter set; its defaults are the Iris preset the
//! Quadrotor plant starts with ([`Airframe::IRIS`]), so the two agree unless told otherwise.

use nalgebra::Vector3;

use crate::model::{ModelError, Real, Variable};
use crate::physics::airframe::{Airframe, STANDARD_GRAVITY};
use crate::physics::layout::RotorLayout;
use crate::physics::vehicle::RotorCraft;

const IRIS: Airframe = Airframe::IRIS;

crate::parameter_set! {
    /// The controller's model of the airframe (the plant's values by default).
    pub struct AirframeModel {
        mass = Variable::parameter("mass", IRIS.mass, "kg", "Vehicle mass (Quadrotor default)").min(0.001).max(1000.0),
        g = Variable::parameter("g", STANDARD_GRAVITY, "m/s2", "Gravitational acceleration").min(0.0).max(100.0),
        Ixx = Variable::parameter("Ixx", IRIS.inertia[0], "kg.m2", "Inertia about body x (Quadrotor default)").min(1e-09).max(1000.0),
        Iyy = Variable::parameter("Iyy", IRIS.inertia[1], "kg.m2", "Inertia about body y (Quadrotor default)").min(1e-09).max(1000.0),
        Izz = Variable::parameter("Izz", IRIS.inertia[2], "kg.m2", "Inertia about body z (Quadrotor default)").min(1e-09).max(1000.0),
        arm_length = Variable::parameter("arm_length", IRIS.arm_length, "m", "Arm length l of the mixer (Quadrotor default)").min(0.001).max(10.0),
        k_f = Variable::parameter("k_f", IRIS.k_f, "N.s2/rad2", "Rotor thrust coefficient (Quadrotor default)").min(1e-12).max(1.0),
        k_m = Variable::parameter("k_m", IRIS.k_m, "N.m.s2/rad2", "Rotor drag-torque coefficient (Quadrotor default)").min(0.0).max(1.0),
        w_min = Variable::parameter("w_min", IRIS.w_min, "rad/s", "Minimum rotor speed command (Quadrotor default)").min(0.0).max(100000.0),
        w_max = Variable::parameter("w_max", IRIS.w_max, "rad/s", "Maximum rotor speed command (Quadrotor default)").min(0.0).max(100000.0),
    }
}

impl<T: Real> AirframeModel<T> {
    /// The four rotors as this model sees them, in the layout given (the allocation's vehicle).
    pub fn rotor_craft(&self, rotors: RotorLayout) -> RotorCraft<T> {
        RotorCraft {
            rotors,
            arm_length: self.arm_length,
            k_f: self.k_f,
            k_m: self.k_m,
            speed_limits: (self.w_min, self.w_max),
            thrust_factor: T::one(),
        }
    }

    /// The diagonal inertia (Ixx, Iyy, Izz) [kg m^2].
    pub fn inertia(&self) -> Vector3<T> {
        Vector3::new(self.Ixx, self.Iyy, self.Izz)
    }
}

impl AirframeModel<f64> {
    /// Refuses an empty rotor speed range (w_max must exceed w_min), the relation between
    /// these parameters that their own bounds cannot express.
    pub fn check(&self) -> Result<(), ModelError> {
        if self.w_max <= self.w_min {
            return Err(ModelError::invalid(
                "w_max",
                self.w_max,
                format!("must exceed w_min = {:?}", self.w_min),
            ));
        }
        Ok(())
    }
}
