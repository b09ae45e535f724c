//! The `FollowController` FMU: safe following (trail setpoint, obstacle memory, safety filter,
//! blocked state) around seed 000's cascade, with seed 000's field and rigid setpoint
//! selectable. Laws: [`crate::control`]; this file maps the variables.
//!
//! Time: in Co-Simulation it samples every `sample_period` with its inputs held, runs the
//! discrete update at each sample (hysteresis and rho, the memory, the trail, the blocked state)
//! and steps its continuous states (altitude integral, smoothed force) by forward Euler at the
//! period, which is exactly the seed's discrete smoothing with a = period / time constant. Model
//! Exchange exposes the same states and derivatives; the discrete update runs at a time event
//! every `sample_period` and at the hysteresis events of `switching_function`.
//!
//! A non-finite input is refused when it is set (Error, logged, nothing changes): the
//! controller keeps the last good input, so its command stays the last good command.

use nalgebra::Vector3;

use super::follow_state;
use crate::control::cascade::Cascade;
use crate::control::follow::{
    Discrete, DiscreteParams, FieldParams, Heuristics, Inputs, Mode, Options, Params, SetpointMode, evaluate,
    next_discrete_state,
};
use crate::control::memory::MemoryParams;
use crate::control::safety::{SafetyParams, sampling_margin};
use crate::control::trail::TRAIL_CAPACITY;
use crate::math::attitude::{attitude_input, zero_attitude_warning};
use crate::model::{CoSim, Context, DefaultExperiment, Model, ModelError, Real, Store, Variable};
use crate::physics::layout::RotorLayout;
use crate::variable_table;

variable_table! {
    pub enum V {
        follow_dist = Variable::parameter("follow_dist", 1.2, "m", "Follow distance behind the person (seed 000: 1.2 m)").min(0.0).max(100.0),
        lateral_offset = Variable::parameter("lateral_offset", 0.0, "m", "Lateral offset of the setpoint, to the person's left").min(-100.0).max(100.0),
        altitude = Variable::parameter("altitude", 1.5, "m", "Desired altitude above the person's ground (seed 000: 1.5 m)").min(0.0).max(100.0),
        kp_z = Variable::parameter("kp_z", 9.0, "1/s2", "Altitude P gain [m/s^2 per m]: with kd_z a 3 rad/s, 0.9-damped vertical loop").min(0.0).max(10000.0),
        ki_z = Variable::parameter("ki_z", 2.0, "1/s3", "Altitude I gain [m/s^2 per m s]: removes the hover thrust error").min(0.0).max(10000.0),
        kd_z = Variable::parameter("kd_z", 5.4, "1/s", "Altitude D gain [m/s^2 per m/s] on the vertical velocity").min(0.0).max(10000.0),
        integral_limit = Variable::parameter("integral_limit", 2.0, "m.s", "Anti-windup: bound of the altitude integral").min(0.0).max(10000.0),
        kp_xy = Variable::parameter("kp_xy", 2.25, "1/s2", "Horizontal P gain: a 1.5 rad/s outer loop, well below the attitude loop").min(0.0).max(10000.0),
        kd_xy = Variable::parameter("kd_xy", 2.7, "1/s", "Horizontal D gain on the velocity error (0.9 damping)").min(0.0).max(10000.0),
        max_tilt = Variable::parameter("max_tilt", 0.35, "rad", "Tilt limit of the desired roll and pitch (20 deg)").min(0.0).max(1.2),
        error_max = Variable::parameter("error_max", 2.0, "m", "Bound of the horizontal position error before the avoidance force is added (lets the field outweigh a distant setpoint)").min(0.001).max(1000.0),
        kp_att = Variable::parameter("kp_att", 150.0, "1/s2", "Roll/pitch P gain [rad/s^2 per rad]: a 12 rad/s inner loop").min(0.0).max(1000000.0),
        kd_att = Variable::parameter("kd_att", 20.0, "1/s", "Roll/pitch D gain on the body rate (0.8 damping)").min(0.0).max(100000.0),
        kp_yaw = Variable::parameter("kp_yaw", 9.0, "1/s2", "Yaw P gain on the wrapped heading error").min(0.0).max(1000000.0),
        kd_yaw = Variable::parameter("kd_yaw", 6.0, "1/s", "Yaw D gain on the yaw rate error").min(0.0).max(100000.0),
        yaw_accel_max = Variable::parameter("yaw_accel_max", 4.0, "1/s2", "Bound of the yaw acceleration the heading PD asks for [rad/s^2]: 4 rad/s^2 is 0.22 N.m on the Iris, a quarter of its yaw authority at hover, so a sharp turn of the heading does not run rotors at their limit").min(0.0).max(1e6),
        k_rep = Variable::parameter("k_rep", 3.0, "m", "Repulsive gain k_rep: reference shift at full strength (seed 000: 0.7 in CoppeliaSim units)").min(0.0).max(1000.0),
        k_vor = Variable::parameter("k_vor", 1.5, "m", "Vortex gain k_vor: tangential reference shift at full strength (seed 000: 0.7)").min(0.0).max(1000.0),
        d_influence = Variable::parameter("d_influence", 2.5, "m", "Influence radius d0 of the field, from the vehicle center").min(0.001).max(1000.0),
        d_full = Variable::parameter("d_full", 0.8, "m", "Distance at which sigma(d) reaches 1 (full strength)").min(0.0).max(1000.0),
        d_on = Variable::parameter("d_on", 1.5, "m", "Avoidance turns on when d_min falls below d_on (seed 000: 0.3 in its units)").min(0.0).max(1000.0),
        d_off = Variable::parameter("d_off", 2.2, "m", "Avoidance turns off when d_min exceeds d_off; must exceed d_on (seed 000: 1.0)").min(0.0).max(1000.0),
        d_soft = Variable::parameter("d_soft", 0.2, "m", "Blending buffer d_soft").min(0.0).max(1000.0),
        smoothing_factor = Variable::parameter("smoothing_factor", 0.02, "1", "Force smoothing a in F_k = (1 - a) F_k-1 + a F_raw at the sample period (time constant period / a = 0.1 s; the seed's 0.4 at its 50 ms step is 0.125 s)").min(1e-06).max(1.0),
        sample_period = Variable::parameter("sample_period", 0.002, "s", "Controller sample period. Co-Simulation: the discrete update (memory, trail, blocked, hysteresis) and one Euler step of the continuous states happen at the instants k * sample_period only, whatever the communication step; between samples the states hold, and every output is recomputed from the current inputs and the held states when it is read (read outputs after doStep, after setting the inputs). Model Exchange: a time event at every k * sample_period").min(1e-05).max(1.0),
        f_max = Variable::parameter("f_max", 2.5, "m", "Saturation F_max of the avoidance reference shift").min(0.0).max(1000.0),
        mass = Variable::parameter("mass", 1.5, "kg", "Vehicle mass (Quadrotor default)").min(0.001).max(1000.0),
        g = Variable::parameter("g", 9.80665, "m/s2", "Gravitational acceleration").min(0.0).max(100.0),
        Ixx = Variable::parameter("Ixx", 0.029125, "kg.m2", "Inertia about body x (Quadrotor default)").min(1e-09).max(1000.0),
        Iyy = Variable::parameter("Iyy", 0.029125, "kg.m2", "Inertia about body y (Quadrotor default)").min(1e-09).max(1000.0),
        Izz = Variable::parameter("Izz", 0.055225, "kg.m2", "Inertia about body z (Quadrotor default)").min(1e-09).max(1000.0),
        arm_length = Variable::parameter("arm_length", 0.255, "m", "Arm length l of the mixer (Quadrotor default)").min(0.001).max(10.0),
        k_f = Variable::parameter("k_f", 5.84e-06, "N.s2/rad2", "Rotor thrust coefficient (Quadrotor default)").min(1e-12).max(1.0),
        k_m = Variable::parameter("k_m", 3.5039999999999996e-07, "N.m.s2/rad2", "Rotor drag-torque coefficient (Quadrotor default)").min(0.0).max(1.0),
        w_min = Variable::parameter("w_min", 0.0, "rad/s", "Minimum rotor speed command (Quadrotor default)").min(0.0).max(100000.0),
        w_max = Variable::parameter("w_max", 1100.0, "rad/s", "Maximum rotor speed command (Quadrotor default)").min(0.0).max(100000.0),
        safety_filter = Variable::flag("safety_filter", true, "Safety filter on the commanded horizontal acceleration: keeps every remembered obstacle point (the memory takes every detected one at each sample) beyond body_radius + safety_margin (exponential CBF, exact projection)"),
        setpoint_mode = Variable::text("setpoint_mode", "trail", "Setpoint: trail (follow_dist of path length behind the person along the trail they walked) or behind (seed 000's rigid point behind the person along the heading)"),
        body_radius = Variable::parameter("body_radius", 0.35, "m", "Radius of the drone's body for the safety filter (Quadrotor: arm 0.255 m + a 10-inch rotor's 0.127 m, less the overlap)").min(0.0).max(10.0),
        safety_margin = Variable::parameter("safety_margin", 0.05, "m", "Margin added to body_radius by the safety filter; gaps narrower than 2 (body_radius + safety_margin) block the drone").min(0.0).max(10.0),
        cbf_rate = Variable::parameter("cbf_rate", 4.0, "1/s", "Safety filter: double pole lambda of the barrier dynamics h'' + 2 lambda h' + lambda^2 h >= 0 (approach speed towards a point at most about lambda h)").min(0.01).max(100.0),
        cbf_delay = Variable::parameter("cbf_delay", 0.1, "s", "Safety filter: the conditions hold at the state predicted this far ahead with the present tilt's acceleration (the attitude loop's and motors' delay)").min(0.0).max(1.0),
        memory_merge = Variable::parameter("memory_merge", 0.05, "m", "Obstacle memory: a hit closer than this to a remembered point refreshes that point (and is not kept)").min(0.001).max(10.0),
        memory_age = Variable::parameter("memory_age", 30.0, "s", "Obstacle memory: a point not detected again for this long is forgotten").min(0.0).max(1e6),
        trail_spacing = Variable::parameter("trail_spacing", 0.1, "m", "Trail: spacing of the person's breadcrumbs (raised to (follow_dist + 2 m) / 127 when smaller, so the 128-crumb trail covers the follow distance)").min(0.01).max(10.0),
        stall_time = Variable::parameter("stall_time", 0.3, "s", "Blocked: how long the safety filter must hold the drone without progress (slower than 0.2 m/s, setpoint farther than 0.3 m, correction above 0.5 m/s2)").min(0.0).max(100.0),
        yaw_scan = Variable::parameter("yaw_scan", std::f64::consts::FRAC_PI_8, "rad", "Amplitude of a yaw scan added to the person's heading, yaw_scan sin(2 pi t / yaw_scan_period): pi/8 (half the 45 deg ray spacing) sweeps every bearing, so thin obstacles between rays are detected and remembered early").min(0.0).max(1.6).display("deg"),
        yaw_scan_period = Variable::parameter("yaw_scan_period", 2.5, "s", "Period of the yaw scan").min(0.01).max(1000.0),
        avoidance_enabled = Variable::flag("avoidance_enabled", false, "Apply seed 000's repulsive + vortex field (off by default: with the safety filter it only pushes the drone off the trail; on with safety_filter off and setpoint_mode behind is seed 000's method)"),
        blending = Variable::flag("blending", true, "Heuristic: blend the field in with the cubic weight w(d_min)"),
        hysteresis = Variable::flag("hysteresis", true, "Heuristic: switch avoidance on below d_on and off above d_off (off: on whenever d_min < d_on)"),
        smoothing = Variable::flag("smoothing", true, "Heuristic: low-pass the field (exponential smoothing)"),
        saturation = Variable::flag("saturation", true, "Heuristic: bound the field by f_max"),
        x = Variable::input("x", 0.0, "m", "Vehicle position, world ENU x (Quadrotor.x)"),
        y = Variable::input("y", 0.0, "m", "Vehicle position, world ENU y (Quadrotor.y)"),
        z = Variable::input("z", 1.5, "m", "Vehicle position, world ENU z (Quadrotor.z)"),
        vx = Variable::input("vx", 0.0, "m/s", "Vehicle velocity, world ENU x (Quadrotor.vx)"),
        vy = Variable::input("vy", 0.0, "m/s", "Vehicle velocity, world ENU y (Quadrotor.vy)"),
        vz = Variable::input("vz", 0.0, "m/s", "Vehicle velocity, world ENU z (Quadrotor.vz)"),
        qw = Variable::input("qw", 1.0, "1", "Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w (Quadrotor.qw)"),
        qx = Variable::input("qx", 0.0, "1", "Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x (Quadrotor.qx)"),
        qy = Variable::input("qy", 0.0, "1", "Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y (Quadrotor.qy)"),
        qz = Variable::input("qz", 0.0, "1", "Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z (Quadrotor.qz)"),
        p = Variable::input("p", 0.0, "rad/s", "Angular rate about body FLU x (forward), in the body frame (Quadrotor.p)"),
        q = Variable::input("q", 0.0, "rad/s", "Angular rate about body FLU y (left), in the body frame (Quadrotor.q)"),
        r = Variable::input("r", 0.0, "rad/s", "Angular rate about body FLU z (up), in the body frame (Quadrotor.r)"),
        person_x = Variable::input("person_x", 1.2, "m", "Person position, world ENU x (PersonTarget.x)"),
        person_y = Variable::input("person_y", 0.0, "m", "Person position, world ENU y (PersonTarget.y)"),
        person_z = Variable::input("person_z", 0.0, "m", "Person ground level (PersonTarget.z)"),
        person_vx = Variable::input("person_vx", 0.0, "m/s", "Person velocity, world ENU x (PersonTarget.vx)"),
        person_vy = Variable::input("person_vy", 0.0, "m/s", "Person velocity, world ENU y (PersonTarget.vy)"),
        person_yaw = Variable::input("person_yaw", 0.0, "rad", "Person heading, counter-clockwise from world +x (east), unwrapped (PersonTarget.yaw)"),
        person_yaw_rate = Variable::input("person_yaw_rate", 0.0, "rad/s", "Person heading rate (PersonTarget.yaw_rate)"),
        hit_N = Variable::flag_input("hit_N", "Ray N has a return (ProximitySensors.hit_N); false = no return, and hit_N_x/y/z are then ignored"),
        hit_NE = Variable::flag_input("hit_NE", "Ray NE has a return (ProximitySensors.hit_NE); false = no return, and hit_NE_x/y/z are then ignored"),
        hit_E = Variable::flag_input("hit_E", "Ray E has a return (ProximitySensors.hit_E); false = no return, and hit_E_x/y/z are then ignored"),
        hit_SE = Variable::flag_input("hit_SE", "Ray SE has a return (ProximitySensors.hit_SE); false = no return, and hit_SE_x/y/z are then ignored"),
        hit_S = Variable::flag_input("hit_S", "Ray S has a return (ProximitySensors.hit_S); false = no return, and hit_S_x/y/z are then ignored"),
        hit_SW = Variable::flag_input("hit_SW", "Ray SW has a return (ProximitySensors.hit_SW); false = no return, and hit_SW_x/y/z are then ignored"),
        hit_W = Variable::flag_input("hit_W", "Ray W has a return (ProximitySensors.hit_W); false = no return, and hit_W_x/y/z are then ignored"),
        hit_NW = Variable::flag_input("hit_NW", "Ray NW has a return (ProximitySensors.hit_NW); false = no return, and hit_NW_x/y/z are then ignored"),
        hit_N_x = Variable::input("hit_N_x", 0.0, "m", "Detected point of ray N, world ENU x; read only while hit_N is true (ProximitySensors.hit_N_x)"),
        hit_N_y = Variable::input("hit_N_y", 0.0, "m", "Detected point of ray N, world ENU y; read only while hit_N is true (ProximitySensors.hit_N_y)"),
        hit_N_z = Variable::input("hit_N_z", 0.0, "m", "Detected point of ray N, world ENU z; read only while hit_N is true (ProximitySensors.hit_N_z)"),
        hit_NE_x = Variable::input("hit_NE_x", 0.0, "m", "Detected point of ray NE, world ENU x; read only while hit_NE is true (ProximitySensors.hit_NE_x)"),
        hit_NE_y = Variable::input("hit_NE_y", 0.0, "m", "Detected point of ray NE, world ENU y; read only while hit_NE is true (ProximitySensors.hit_NE_y)"),
        hit_NE_z = Variable::input("hit_NE_z", 0.0, "m", "Detected point of ray NE, world ENU z; read only while hit_NE is true (ProximitySensors.hit_NE_z)"),
        hit_E_x = Variable::input("hit_E_x", 0.0, "m", "Detected point of ray E, world ENU x; read only while hit_E is true (ProximitySensors.hit_E_x)"),
        hit_E_y = Variable::input("hit_E_y", 0.0, "m", "Detected point of ray E, world ENU y; read only while hit_E is true (ProximitySensors.hit_E_y)"),
        hit_E_z = Variable::input("hit_E_z", 0.0, "m", "Detected point of ray E, world ENU z; read only while hit_E is true (ProximitySensors.hit_E_z)"),
        hit_SE_x = Variable::input("hit_SE_x", 0.0, "m", "Detected point of ray SE, world ENU x; read only while hit_SE is true (ProximitySensors.hit_SE_x)"),
        hit_SE_y = Variable::input("hit_SE_y", 0.0, "m", "Detected point of ray SE, world ENU y; read only while hit_SE is true (ProximitySensors.hit_SE_y)"),
        hit_SE_z = Variable::input("hit_SE_z", 0.0, "m", "Detected point of ray SE, world ENU z; read only while hit_SE is true (ProximitySensors.hit_SE_z)"),
        hit_S_x = Variable::input("hit_S_x", 0.0, "m", "Detected point of ray S, world ENU x; read only while hit_S is true (ProximitySensors.hit_S_x)"),
        hit_S_y = Variable::input("hit_S_y", 0.0, "m", "Detected point of ray S, world ENU y; read only while hit_S is true (ProximitySensors.hit_S_y)"),
        hit_S_z = Variable::input("hit_S_z", 0.0, "m", "Detected point of ray S, world ENU z; read only while hit_S is true (ProximitySensors.hit_S_z)"),
        hit_SW_x = Variable::input("hit_SW_x", 0.0, "m", "Detected point of ray SW, world ENU x; read only while hit_SW is true (ProximitySensors.hit_SW_x)"),
        hit_SW_y = Variable::input("hit_SW_y", 0.0, "m", "Detected point of ray SW, world ENU y; read only while hit_SW is true (ProximitySensors.hit_SW_y)"),
        hit_SW_z = Variable::input("hit_SW_z", 0.0, "m", "Detected point of ray SW, world ENU z; read only while hit_SW is true (ProximitySensors.hit_SW_z)"),
        hit_W_x = Variable::input("hit_W_x", 0.0, "m", "Detected point of ray W, world ENU x; read only while hit_W is true (ProximitySensors.hit_W_x)"),
        hit_W_y = Variable::input("hit_W_y", 0.0, "m", "Detected point of ray W, world ENU y; read only while hit_W is true (ProximitySensors.hit_W_y)"),
        hit_W_z = Variable::input("hit_W_z", 0.0, "m", "Detected point of ray W, world ENU z; read only while hit_W is true (ProximitySensors.hit_W_z)"),
        hit_NW_x = Variable::input("hit_NW_x", 0.0, "m", "Detected point of ray NW, world ENU x; read only while hit_NW is true (ProximitySensors.hit_NW_x)"),
        hit_NW_y = Variable::input("hit_NW_y", 0.0, "m", "Detected point of ray NW, world ENU y; read only while hit_NW is true (ProximitySensors.hit_NW_y)"),
        hit_NW_z = Variable::input("hit_NW_z", 0.0, "m", "Detected point of ray NW, world ENU z; read only while hit_NW is true (ProximitySensors.hit_NW_z)"),
        d_min = Variable::input("d_min", 5.0, "m", "Nearest detection over the eight rays (ProximitySensors.d_min); with no return on any ray feed the sensors' max_range (any value >= d_off means nothing near); finite, as every input"),
        altitude_integral = Variable::local_state("altitude_integral", 0.0, "m.s", "State: integral of the altitude error"),
        force_x = Variable::local_state("force_x", 0.0, "m", "State: smoothed avoidance reference shift, x"),
        force_y = Variable::local_state("force_y", 0.0, "m", "State: smoothed avoidance reference shift, y"),
        der_altitude_integral = Variable::derivative("der(altitude_integral)", V::altitude_integral.i(), "m", "Altitude error (anti-windup applied)"),
        der_force_x = Variable::derivative("der(force_x)", V::force_x.i(), "m/s", "Rate of the smoothed force, x"),
        der_force_y = Variable::derivative("der(force_y)", V::force_y.i(), "m/s", "Rate of the smoothed force, y"),
        rotor_speed_cmd_1 = Variable::output("rotor_speed_cmd_1", "rad/s", "Speed command of rotor 1 ('+': front, body (+l, 0, 0); 'x': front-right, body (+c, -c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false; the plant's layout and spins must match this controller's)"),
        rotor_speed_cmd_2 = Variable::output("rotor_speed_cmd_2", "rad/s", "Speed command of rotor 2 ('+': left, body (0, +l, 0); 'x': front-left, body (+c, +c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false; the plant's layout and spins must match this controller's)"),
        rotor_speed_cmd_3 = Variable::output("rotor_speed_cmd_3", "rad/s", "Speed command of rotor 3 ('+': back, body (-l, 0, 0); 'x': back-left, body (-c, +c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false; the plant's layout and spins must match this controller's)"),
        rotor_speed_cmd_4 = Variable::output("rotor_speed_cmd_4", "rad/s", "Speed command of rotor 4 ('+': right, body (0, -l, 0); 'x': back-right, body (-c, -c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false; the plant's layout and spins must match this controller's)"),
        setpoint_x = Variable::output("setpoint_x", "m", "Virtual setpoint x"),
        setpoint_y = Variable::output("setpoint_y", "m", "Virtual setpoint y"),
        setpoint_z = Variable::output("setpoint_z", "m", "Virtual setpoint z"),
        roll_des = Variable::output("roll_des", "rad", "Desired roll").display("deg"),
        pitch_des = Variable::output("pitch_des", "rad", "Desired pitch").display("deg"),
        yaw_des = Variable::output("yaw_des", "rad", "Desired yaw (the person's heading)").display("deg"),
        thrust_cmd = Variable::output("thrust_cmd", "N", "Collective thrust command"),
        torque_x = Variable::output("torque_x", "N.m", "Roll torque command"),
        torque_y = Variable::output("torque_y", "N.m", "Pitch torque command"),
        torque_z = Variable::output("torque_z", "N.m", "Yaw torque command"),
        f_rep_x = Variable::output("f_rep_x", "m", "Raw repulsive component, x"),
        f_rep_y = Variable::output("f_rep_y", "m", "Raw repulsive component, y"),
        f_vor_x = Variable::output("f_vor_x", "m", "Raw vortex component, x"),
        f_vor_y = Variable::output("f_vor_y", "m", "Raw vortex component, y"),
        force_applied_x = Variable::output("force_applied_x", "m", "Avoidance shift applied to the reference, x (after blending, smoothing, saturation)"),
        force_applied_y = Variable::output("force_applied_y", "m", "Avoidance shift applied to the reference, y"),
        blend_weight = Variable::output("blend_weight", "1", "Blend weight w"),
        error_x = Variable::output("error_x", "m", "Tracking error to the setpoint, x"),
        error_y = Variable::output("error_y", "m", "Tracking error to the setpoint, y"),
        error_z = Variable::output("error_z", "m", "Tracking error to the setpoint, z"),
        barrier = Variable::output("barrier", "m", "Safety barrier h: the smallest distance from the vehicle center to a remembered obstacle point, less body_radius + safety_margin (d_min less that while the memory is empty)"),
        filter_correction = Variable::output("filter_correction", "m/s2", "Change the safety filter made to the commanded horizontal acceleration (0 with the filter off or inactive)"),
        accel_cmd_x = Variable::output("accel_cmd_x", "m/s2", "Commanded horizontal acceleration after the safety filter, world x"),
        accel_cmd_y = Variable::output("accel_cmd_y", "m/s2", "Commanded horizontal acceleration after the safety filter, world y"),
        blocked = Variable::flag_output("blocked", "The trail ahead leads through a gap narrower than 2 (body_radius + safety_margin), or the filter held the drone without progress for stall_time: the drone holds its position; changed at samples (CS) and time events (ME)"),
        memory_count = Variable::discrete_counter("memory_count", "Obstacle memory: the number of live points (memory_1 .. memory_count)"),
        trail_head = Variable::discrete_counter("trail_head", "Trail: the ring slot of the newest crumb (0-based: trail_{head+1})"),
        trail_count = Variable::discrete_counter("trail_count", "Trail: the number of crumbs laid"),
        hold_x = Variable::discrete_local("hold_x", "m", "Blocked: where the drone holds, world x"),
        hold_y = Variable::discrete_local("hold_y", "m", "Blocked: where the drone holds, world y"),
        stall_timer = Variable::discrete_local("stall_timer", "s", "Blocked: how long the stall condition has held"),
        blocked_timer = Variable::discrete_local("blocked_timer", "s", "Blocked: how long the drone has been blocked"),
        update_time = Variable::discrete_local("update_time", "s", "Time of the last discrete update"),
        avoidance_active = Variable::flag_output("avoidance_active", "Avoidance mode (hysteresis state), changed at samples (CS) and events (ME)"),
        rho = Variable::discrete_local("rho", "1", "Vortex direction: +1 counter-clockwise, -1 clockwise, chosen when avoidance engages"),
        switching_function = Variable::local("switching_function", "m", "Event indicator of the hysteresis: d_min - d_off while active, d_min - d_on otherwise"),
        layout = Variable::text("layout", "+", "Rotor layout of the mixer: '+' (rotor 1 on the nose, seed 000) or 'x' (rotor 1 front-right, 45 deg off the nose); rotors count counter-clockwise seen from above; must be the plant's"),
        rotor_1_clockwise = Variable::flag("rotor_1_clockwise", true, "Mixer: rotors 1 and 3 spin clockwise seen from above, 2 and 4 counter-clockwise; false: the other way round; must be the plant's"),
    }
    then follow_state::rows()
}

const HIT_FLAGS: [V; 8] = [
    V::hit_N,
    V::hit_NE,
    V::hit_E,
    V::hit_SE,
    V::hit_S,
    V::hit_SW,
    V::hit_W,
    V::hit_NW,
];
const HIT_POINTS: [[V; 3]; 8] = [
    [V::hit_N_x, V::hit_N_y, V::hit_N_z],
    [V::hit_NE_x, V::hit_NE_y, V::hit_NE_z],
    [V::hit_E_x, V::hit_E_y, V::hit_E_z],
    [V::hit_SE_x, V::hit_SE_y, V::hit_SE_z],
    [V::hit_S_x, V::hit_S_y, V::hit_S_z],
    [V::hit_SW_x, V::hit_SW_y, V::hit_SW_z],
    [V::hit_W_x, V::hit_W_y, V::hit_W_z],
    [V::hit_NW_x, V::hit_NW_y, V::hit_NW_z],
];

/// The controller model; its state lives in the store.
#[derive(Clone, Debug, Default)]
pub struct FollowController;

fn vec3<T: Real>(v: &[T], a: V, b: V, c: V) -> Vector3<T> {
    Vector3::new(v[a.i()], v[b.i()], v[c.i()])
}

fn params<T: Real>(store: &Store, v: &[T]) -> Params<T> {
    let r = |slot: V| v[slot.i()];
    Params {
        follow_dist: r(V::follow_dist),
        lateral_offset: r(V::lateral_offset),
        altitude: r(V::altitude),
        yaw_scan: r(V::yaw_scan),
        yaw_scan_period: r(V::yaw_scan_period),
        field: FieldParams {
            k_rep: r(V::k_rep),
            k_vor: r(V::k_vor),
            d_influence: r(V::d_influence),
            d_full: r(V::d_full),
            d_on: r(V::d_on).re(),
            d_off: r(V::d_off).re(),
            d_soft: r(V::d_soft),
            smoothing_factor: r(V::smoothing_factor),
            sample_period: r(V::sample_period),
            f_max: r(V::f_max),
        },
        cascade: Cascade {
            kp_z: r(V::kp_z),
            ki_z: r(V::ki_z),
            kd_z: r(V::kd_z),
            integral_limit: r(V::integral_limit),
            kp_xy: r(V::kp_xy),
            kd_xy: r(V::kd_xy),
            max_tilt: r(V::max_tilt),
            error_max: r(V::error_max),
            kp_att: r(V::kp_att),
            kd_att: r(V::kd_att),
            kp_yaw: r(V::kp_yaw),
            kd_yaw: r(V::kd_yaw),
            yaw_accel_max: r(V::yaw_accel_max),
            mass: r(V::mass),
            gravity: r(V::g),
            inertia: vec3(v, V::Ixx, V::Iyy, V::Izz),
            k_f: r(V::k_f),
            w_min: r(V::w_min),
            w_max: r(V::w_max),
        },
        safety: SafetyParams {
            radius: r(V::body_radius) + r(V::safety_margin),
            sampling_margin: T::from(sampling_margin(
                (r(V::body_radius) + r(V::safety_margin)).re(),
                2.0 * r(V::memory_merge).re(),
            )),
            rate: r(V::cbf_rate),
            accel_limit: r(V::g) * r(V::max_tilt),
            delay: r(V::cbf_delay),
        },
        arm_length: r(V::arm_length),
        k_m: r(V::k_m),
        rotors: rotor_layout(store),
    }
}

fn rotor_layout(store: &Store) -> RotorLayout {
    RotorLayout::from_parameters(&store.strings[V::layout.i()], store.booleans[V::rotor_1_clockwise.i()])
}

fn options(store: &Store) -> Options {
    Options {
        heuristics: heuristics(store),
        safety_filter: store.booleans[V::safety_filter.i()],
        setpoint: if store.strings[V::setpoint_mode.i()] == "behind" {
            SetpointMode::Behind
        } else {
            SetpointMode::Trail
        },
    }
}

fn discrete_params(store: &Store) -> DiscreteParams {
    let r = |slot: V| store.reals[slot.i()];
    DiscreteParams {
        memory: MemoryParams {
            merge_radius: r(V::memory_merge),
            max_age: r(V::memory_age),
        },
        trail_spacing: trail_spacing(r(V::trail_spacing), r(V::follow_dist)),
        stall_time: r(V::stall_time),
    }
}

/// The crumb spacing in use: the parameter, raised so the trail covers follow_dist + 2 m.
fn trail_spacing(parameter: f64, follow_dist: f64) -> f64 {
    parameter.max((follow_dist + 2.0) / (TRAIL_CAPACITY - 1) as f64)
}

/// The discrete state; `reals` is the real-valued slots (the store's own are taken while the
/// equations run).
fn discrete<T: Real>(store: &Store, reals: &[T]) -> Discrete {
    let count = |slot: V| usize::try_from(store.integers[slot.i()]).unwrap_or(0);
    let r = |slot: V| reals[slot.i()].re();
    let mut d = Discrete::new(r(V::update_time));
    d.mode = Mode {
        active: store.booleans[V::avoidance_active.i()],
        rho: r(V::rho),
    };
    d.memory_count = count(V::memory_count);
    d.trail_head = count(V::trail_head);
    d.trail_count = count(V::trail_count);
    d.blocked.blocked = store.booleans[V::blocked.i()];
    d.blocked.hold = [r(V::hold_x), r(V::hold_y)];
    d.blocked.stall_time = r(V::stall_timer);
    d.blocked.blocked_time = r(V::blocked_timer);
    follow_state::read(reals, V::COUNT, &mut d);
    d
}

fn store_discrete(store: &mut Store, d: &Discrete) {
    let to_int = |n: usize| i32::try_from(n).unwrap_or(i32::MAX);
    store.booleans[V::avoidance_active.i()] = d.mode.active;
    store.integers[V::memory_count.i()] = to_int(d.memory_count);
    store.integers[V::trail_head.i()] = to_int(d.trail_head);
    store.integers[V::trail_count.i()] = to_int(d.trail_count);
    store.booleans[V::blocked.i()] = d.blocked.blocked;
    let r = &mut store.reals;
    r[V::rho.i()] = d.mode.rho;
    r[V::hold_x.i()] = d.blocked.hold[0];
    r[V::hold_y.i()] = d.blocked.hold[1];
    r[V::stall_timer.i()] = d.blocked.stall_time;
    r[V::blocked_timer.i()] = d.blocked.blocked_time;
    r[V::update_time.i()] = d.updated;
    follow_state::write(r, V::COUNT, d);
}

fn heuristics(store: &Store) -> Heuristics {
    let b = |slot: V| store.booleans[slot.i()];
    Heuristics {
        avoidance: b(V::avoidance_enabled),
        blending: b(V::blending),
        hysteresis: b(V::hysteresis),
        smoothing: b(V::smoothing),
        saturation: b(V::saturation),
    }
}

fn inputs<T: Real>(store: &Store, v: &[T]) -> Inputs<T> {
    Inputs {
        time: v[0],
        position: vec3(v, V::x, V::y, V::z),
        velocity: vec3(v, V::vx, V::vy, V::vz),
        attitude: attitude_input(v[V::qw.i()], v[V::qx.i()], v[V::qy.i()], v[V::qz.i()]),
        rates: vec3(v, V::p, V::q, V::r),
        person: vec3(v, V::person_x, V::person_y, V::person_z),
        person_velocity: [v[V::person_vx.i()], v[V::person_vy.i()]],
        person_yaw: v[V::person_yaw.i()],
        person_yaw_rate: v[V::person_yaw_rate.i()],
        hits: HIT_POINTS.map(|p| p.map(|c| v[c.i()])),
        hit: HIT_FLAGS.map(|f| store.booleans[f.i()]),
        d_min: v[V::d_min.i()],
    }
}

impl Model for FollowController {
    const IDENTIFIER: &'static str = "FollowController";
    const DESCRIPTION: &'static str = "Safe person following: setpoint on the person's trail, a safety filter (exponential CBF on remembered range points) on the commanded acceleration, a blocked state; seed 000's cascade (altitude PID, position PD, attitude PD, yaw PD, priority mixer); seed 000's repulsive + vortex field and rigid setpoint selectable";

    fn variables() -> Vec<Variable> {
        variable_table()
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-6,
            step_size: 2e-3,
        }
    }

    fn new() -> Self {
        Self
    }

    fn check_parameters(&self, store: &Store) -> Result<(), ModelError> {
        super::check_layout(&store.strings[V::layout.i()])?;
        let mode = &store.strings[V::setpoint_mode.i()];
        if mode != "trail" && mode != "behind" {
            return Err(ModelError::InvalidValue {
                name: "setpoint_mode",
                value: format!("{mode:?}"),
                reason: "must be \"trail\" or \"behind\"".to_owned(),
            });
        }
        let r = &store.reals;
        if r[V::d_off.i()] <= r[V::d_on.i()] {
            return Err(ModelError::invalid(
                "d_off",
                r[V::d_off.i()],
                format!("must exceed d_on = {:?}", r[V::d_on.i()]),
            ));
        }
        if r[V::d_influence.i()] <= r[V::d_full.i()] {
            return Err(ModelError::invalid(
                "d_influence",
                r[V::d_influence.i()],
                format!("must exceed d_full = {:?}", r[V::d_full.i()]),
            ));
        }
        if r[V::w_max.i()] <= r[V::w_min.i()] {
            return Err(ModelError::invalid(
                "w_max",
                r[V::w_max.i()],
                format!("must exceed w_min = {:?}", r[V::w_min.i()]),
            ));
        }
        Ok(())
    }

    fn initialize(&mut self, store: &mut Store, _context: &Context) -> Result<(), ModelError> {
        store_discrete(store, &Discrete::new(store.time()));
        Ok(())
    }

    fn equations<T: Real>(&self, store: &Store, v: &mut [T]) {
        let p = params(store, v);
        let o = options(store);
        let x = inputs(store, v);
        let d = discrete(store, v);
        let spacing = trail_spacing(v[V::trail_spacing.i()].re(), v[V::follow_dist.i()].re());
        let out = evaluate(
            &p,
            &o,
            &x,
            v[V::altitude_integral.i()],
            [v[V::force_x.i()], v[V::force_y.i()]],
            &d,
            spacing,
        );
        let h = o.heuristics;
        let m = d.mode;
        for (slot, w) in [
            V::rotor_speed_cmd_1,
            V::rotor_speed_cmd_2,
            V::rotor_speed_cmd_3,
            V::rotor_speed_cmd_4,
        ]
        .iter()
        .zip(out.rotor_speeds)
        {
            v[slot.i()] = w;
        }
        let write = |v: &mut [T], pairs: &[(V, T)]| pairs.iter().for_each(|(slot, value)| v[slot.i()] = *value);
        write(
            v,
            &[
                (V::setpoint_x, out.setpoint.x),
                (V::setpoint_y, out.setpoint.y),
                (V::setpoint_z, out.setpoint.z),
                (V::roll_des, out.roll_des),
                (V::pitch_des, out.pitch_des),
                (V::yaw_des, out.yaw_des),
                (V::thrust_cmd, out.thrust),
                (V::torque_x, out.torque.x),
                (V::torque_y, out.torque.y),
                (V::torque_z, out.torque.z),
                (V::f_rep_x, out.f_rep[0]),
                (V::f_rep_y, out.f_rep[1]),
                (V::f_vor_x, out.f_vor[0]),
                (V::f_vor_y, out.f_vor[1]),
                (V::force_applied_x, out.applied_force[0]),
                (V::force_applied_y, out.applied_force[1]),
                (V::blend_weight, out.weight),
                (V::error_x, out.error.x),
                (V::error_y, out.error.y),
                (V::error_z, out.error.z),
                (V::der_altitude_integral, out.integral_rate),
                (V::der_force_x, out.force_rate[0]),
                (V::der_force_y, out.force_rate[1]),
                (V::barrier, out.barrier),
                (V::filter_correction, out.filter_correction),
                (V::accel_cmd_x, out.acceleration[0]),
                (V::accel_cmd_y, out.acceleration[1]),
            ],
        );
        // the hysteresis' event indicator: d_min - d_off while active, d_min - d_on otherwise
        let threshold = if m.active && h.hysteresis {
            v[V::d_off.i()]
        } else {
            v[V::d_on.i()]
        };
        v[V::switching_function.i()] = if h.avoidance { x.d_min - threshold } else { T::one() };
    }

    fn update_discrete_states(&self, store: &mut Store) {
        let r = &store.reals;
        let (p, o, x) = (params(store, r), options(store), inputs(store, r));
        let next = next_discrete_state(
            &p,
            &o,
            &discrete_params(store),
            &x,
            r[V::altitude_integral.i()],
            [r[V::force_x.i()], r[V::force_y.i()]],
            &discrete(store, r),
            store.time(),
        );
        store_discrete(store, &next);
    }

    fn next_event_time(&self, store: &Store) -> Option<f64> {
        // Model Exchange: the discrete update (memory, trail, blocked) at every sample tick
        let period = store.reals[V::sample_period.i()];
        let now = store.time();
        let mut next = ((now / period).floor() + 1.0) * period;
        if next <= now {
            next += period;
        }
        next.is_finite().then_some(next)
    }

    fn event_indicators() -> Vec<usize> {
        vec![V::switching_function.i()]
    }

    fn input_warning(&self, store: &Store) -> Option<String> {
        let q = [V::qw, V::qx, V::qy, V::qz].map(|v| store.reals[v.i()]);
        zero_attitude_warning(q[0], q[1], q[2], q[3])
    }

    fn check_discrete_states(&self, store: &Store) -> Result<(), ModelError> {
        for (slot, name) in [
            (V::memory_count, "memory_count"),
            (V::trail_head, "trail_head"),
            (V::trail_count, "trail_count"),
        ] {
            let n = store.integers[slot.i()];
            if n < 0 {
                return Err(ModelError::Failed(format!("{name} = {n} cannot be negative")));
            }
        }
        match discrete(store, &store.reals).inconsistency(store.time()) {
            Some(reason) => Err(ModelError::Failed(reason)),
            None => Ok(()),
        }
    }

    fn symmetric_knowns() -> Vec<Vec<usize>> {
        // the eight rays' hit points enter the same memory and filter: x and y alike, z alike
        let planar = HIT_POINTS.iter().flat_map(|p| [p[0].i(), p[1].i()]).collect();
        let heights = HIT_POINTS.iter().map(|p| p[2].i()).collect();
        let flags = HIT_FLAGS.iter().map(|f| f.i()).collect();
        vec![planar, heights, flags]
    }

    fn symmetric_unknowns() -> Vec<Vec<usize>> {
        // one priority mixer computes all four commands from the same thrust and torques
        vec![
            [
                V::rotor_speed_cmd_1,
                V::rotor_speed_cmd_2,
                V::rotor_speed_cmd_3,
                V::rotor_speed_cmd_4,
            ]
            .iter()
            .map(|v| v.i())
            .collect(),
        ]
    }

    fn co_simulation(&self, store: &Store) -> CoSim {
        CoSim::Sampled(store.reals[V::sample_period.i()])
    }

    fn probe_points(defaults: &Store) -> Vec<Store> {
        // hover near the person with an obstacle point in range and avoidance on, so the
        // field's dependencies show; a tilted, turning state for the attitude terms
        let mut rng = crate::math::rng::SplitMix64::new(0x5eed_0005);
        (0..4)
            .map(|k| {
                let mut s = defaults.clone();
                super::vary_rotor_layout(&mut s, V::layout.i(), V::rotor_1_clockwise.i(), k);
                let q = crate::math::attitude::quaternion_from_euler(
                    rng.uniform(-0.2, 0.2),
                    rng.uniform(-0.2, 0.2),
                    rng.uniform(-1.0, 1.0),
                );
                for (v, value) in [V::qw, V::qx, V::qy, V::qz].iter().zip([q.w, q.i, q.j, q.k]) {
                    s.reals[v.i()] = value;
                }
                for v in [
                    V::x,
                    V::y,
                    V::vx,
                    V::vy,
                    V::vz,
                    V::p,
                    V::q,
                    V::r,
                    V::person_vx,
                    V::person_vy,
                    V::person_yaw_rate,
                    V::force_x,
                    V::force_y,
                ] {
                    s.reals[v.i()] = rng.uniform(-0.5, 0.5);
                }
                s.reals[V::z.i()] = rng.uniform(1.2, 1.8);
                s.reals[V::person_yaw.i()] = rng.uniform(-1.0, 1.0);
                s.reals[V::altitude_integral.i()] = rng.uniform(-0.2, 0.2);
                s.booleans[V::avoidance_active.i()] = true;
                s.reals[V::rho.i()] = 1.0;
                for (k, (flag, point)) in HIT_FLAGS.iter().zip(HIT_POINTS).enumerate() {
                    s.booleans[flag.i()] = true;
                    let angle = k as f64 * std::f64::consts::FRAC_PI_4;
                    let range = rng.uniform(1.0, 2.0);
                    s.reals[point[0].i()] = s.reals[V::x.i()] + range * angle.cos();
                    s.reals[point[1].i()] = s.reals[V::y.i()] + range * angle.sin();
                    s.reals[point[2].i()] = s.reals[V::z.i()];
                }
                s.reals[V::d_min.i()] = rng.uniform(1.0, 1.6);
                s
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn table_defaults_equal_the_control_modules_iris_defaults() {
        let store = Store::from_table(&variable_table());
        let from_table = params(&store, &store.reals);
        let iris = Params::iris();
        assert_eq!(format!("{from_table:?}"), format!("{iris:?}"));
    }
}
