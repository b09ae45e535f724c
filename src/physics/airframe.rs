//! Airframe parameter sets, each value with its unit and source.

/// Standard gravity [m/s^2] (the plant's and the controller's default g).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// The physical parameters of a "+"-layout quadrotor (rotor 1 front, 2 left, 3 back, 4 right).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Airframe {
    /// Mass [kg].
    pub mass: f64,
    /// Principal moments of inertia about body x, y, z [kg m^2].
    pub inertia: [f64; 3],
    /// Distance from the center to each rotor axis, l [m].
    pub arm_length: f64,
    /// Thrust coefficient, T_i = k_f w_i^2 [N s^2/rad^2].
    pub k_f: f64,
    /// Drag-torque coefficient, tau_i = k_m w_i^2 [N m s^2/rad^2].
    pub k_m: f64,
    /// Motor time constant of the first-order lag [s].
    pub tau_motor: f64,
    /// Rotor speed limits [rad/s].
    pub w_min: f64,
    pub w_max: f64,
    /// Linear body-frame air-drag coefficients along x, y, z [N s/m].
    pub drag: [f64; 3],
    /// Rotor radius rho, for ground and ceiling effect [m].
    pub rotor_radius: f64,
    /// Distance between adjacent rotor centers d, for the multirotor ground effect [m].
    pub rotor_spacing: f64,
}

impl Airframe {
    /// A 1.5 kg Iris-class quadrotor.
    ///
    /// Source: PX4 SITL Gazebo model `iris.sdf` (PX4/PX4-SITL_gazebo-classic, models/iris):
    /// mass 1.5 kg; inertia 0.029125, 0.029125, 0.055225 kg m^2; motorConstant
    /// 5.84e-6 N s^2/rad^2; momentConstant 0.06 (k_m = 0.06 k_f); maxRotVelocity 1100 rad/s;
    /// timeConstantUp 0.0125 s; rotors at (+-0.13, +-0.22) m, i.e. 0.255 m from the center,
    /// used here as the "+" arm length; 10-inch propellers (radius 0.127 m).
    /// The drag coefficients are an assumption (no identified value is published for Iris):
    /// 0.25 N s/m horizontally, 0.30 N s/m vertically, the order of the rotor-drag terms
    /// identified for similar airframes.
    pub const IRIS: Self = Self {
        mass: 1.5,
        inertia: [0.029125, 0.029125, 0.055225],
        arm_length: 0.255,
        k_f: 5.84e-6,
        k_m: 0.06 * 5.84e-6,
        tau_motor: 0.0125,
        w_min: 0.0,
        w_max: 1100.0,
        drag: [0.25, 0.25, 0.30],
        rotor_radius: 0.127,
        rotor_spacing: 0.255 * std::f64::consts::SQRT_2,
    };

    /// Bitcraze Crazyflie 2.x (about 30 g).
    ///
    /// Source: rotorpy `rotorpy/vehicles/crazyflie_params.py` (mass 0.03 kg, Ixx = Iyy =
    /// 1.43e-5, Izz = 2.89e-5 kg m^2, arm length 0.043 m, k_eta 2.3e-8 N s^2/rad^2, k_m
    /// 7.8e-10 N m s^2/rad^2, rotor speeds 0-2500 rad/s, tau_m 0.072 s), after Förster,
    /// "System Identification of the Crazyflie 2.0 Nano Quadrocopter" (ETH 2015). rotorpy's
    /// rotor layout is "x"; here the same arm length is used in the "+" layout. Linear drag:
    /// rotorpy's rotor-drag coefficients k_d = 1.025e-6 and k_z = 7.55e-7 kg/rad times the
    /// summed hover rotor speed (4 x 1788 rad/s), i.e. 7.3e-3 and 5.4e-3 N s/m. Rotor radius
    /// 0.0231 m (46 mm propeller).
    pub const CRAZYFLIE_2: Self = Self {
        mass: 0.03,
        inertia: [1.43e-5, 1.43e-5, 2.89e-5],
        arm_length: 0.043,
        k_f: 2.3e-8,
        k_m: 7.8e-10,
        tau_motor: 0.072,
        w_min: 0.0,
        w_max: 2500.0,
        drag: [7.3e-3, 7.3e-3, 5.4e-3],
        rotor_radius: 0.0231,
        rotor_spacing: 0.043 * std::f64::consts::SQRT_2,
    };

    /// The rotor speed at which the four rotors carry the weight: w = sqrt(m g / (4 k_f)).
    pub fn hover_speed(&self, gravity: f64) -> f64 {
        (self.mass * gravity / (4.0 * self.k_f)).sqrt()
    }
}
