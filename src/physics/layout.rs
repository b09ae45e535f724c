//! The rotor layout, one table for the plant's forward geometry ([`RotorLayout::torques`]),
//! the mixer's allocation ([`RotorLayout::attitude_thrusts`]) and the variable descriptions
//! ([`RotorLayout::rotor_sentence`], which `crate::fmus::ports` puts in every rotor row).
//!
//! Rotors are numbered counter-clockwise seen from above, at arm length l from the center:
//! - "+" (seed 000, "Actuation"): 1 front (+l, 0), 2 left (0, +l), 3 back (-l, 0), 4 right (0, -l);
//! - "x": the "+" table turned 45 deg clockwise seen from above: 1 front-right (+c, -c),
//!   2 front-left (+c, +c), 3 back-left (-c, +c), 4 back-right (-c, -c), c = l / sqrt(2).
//!
//! Opposite rotors spin the same way and neighbours the other way (any other pattern leaves
//! the yaw torque dependent on the roll and pitch torques); `rotor_1_clockwise` picks which.

use nalgebra::Vector3;

use crate::model::Real;

/// Where the rotors sit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// Rotor 1 on the nose.
    Plus,
    /// Rotor 1 front-right, 45 deg off the nose.
    X,
}

impl Layout {
    /// The layout named by the `layout` parameter ("+" or "x").
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "+" => Some(Self::Plus),
            "x" => Some(Self::X),
            _ => None,
        }
    }

    /// Unit arm directions (body x, y; FLU) of rotors 1 to 4.
    pub fn arm_directions(self) -> [[f64; 2]; 4] {
        let c = std::f64::consts::FRAC_1_SQRT_2;
        match self {
            Self::Plus => [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]],
            Self::X => [[c, -c], [c, c], [-c, c], [-c, -c]],
        }
    }
}

/// The layout and the spin directions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RotorLayout {
    pub layout: Layout,
    /// Rotor 1 (and 3) spin clockwise seen from above; rotors 2 and 4 the other way.
    pub rotor_1_clockwise: bool,
}

impl RotorLayout {
    /// Seed 000's vehicle: "+", rotors 1 and 3 clockwise.
    pub const PLUS: Self = Self {
        layout: Layout::Plus,
        rotor_1_clockwise: true,
    };

    /// Every layout and spin choice.
    pub const ALL: [Self; 4] = [
        Self::PLUS,
        Self {
            layout: Layout::Plus,
            rotor_1_clockwise: false,
        },
        Self {
            layout: Layout::X,
            rotor_1_clockwise: true,
        },
        Self {
            layout: Layout::X,
            rotor_1_clockwise: false,
        },
    ];

    /// The layout of the `layout` text and the `rotor_1_clockwise` flag; "+" for a text
    /// that is neither (the models refuse it before they evaluate).
    pub fn from_parameters(layout: &str, rotor_1_clockwise: bool) -> Self {
        Self {
            layout: Layout::parse(layout).unwrap_or(Layout::Plus),
            rotor_1_clockwise,
        }
    }

    /// +1 for a rotor turning clockwise seen from above (its drag torque on the body is
    /// about +z), -1 for counter-clockwise.
    pub fn yaw_signs(self) -> [f64; 4] {
        if self.rotor_1_clockwise {
            [1.0, -1.0, 1.0, -1.0]
        } else {
            [-1.0, 1.0, -1.0, 1.0]
        }
    }

    /// Body torques of the rotor thrusts T_i and speeds w_i: tau = sum r_i x (0, 0, T_i) +
    /// (0, 0, sum s_i k_m w_i^2), with s_i of [`Self::yaw_signs`]. "+": tau_x = l (T2 - T4),
    /// tau_y = l (T3 - T1); "x": tau_x = c ((T2 + T3) - (T1 + T4)), tau_y = c ((T3 + T4) -
    /// (T1 + T2)), c = l / sqrt(2).
    #[inline]
    pub fn torques<T: Real>(self, thrusts: &[T; 4], speeds: &[T; 4], arm_length: T, k_m: T) -> Vector3<T> {
        let [t1, t2, t3, t4] = *thrusts;
        let [w1, w2, w3, w4] = *speeds;
        let reaction = k_m * (w1 * w1 - w2 * w2 + w3 * w3 - w4 * w4);
        let yaw = if self.rotor_1_clockwise { reaction } else { -reaction };
        match self.layout {
            Layout::Plus => Vector3::new(arm_length * (t2 - t4), arm_length * (t3 - t1), yaw),
            Layout::X => {
                let c = arm_length * T::from(std::f64::consts::FRAC_1_SQRT_2);
                Vector3::new(c * ((t2 + t3) - (t1 + t4)), c * ((t3 + t4) - (t1 + t2)), yaw)
            }
        }
    }

    /// The differential rotor thrusts that give the roll and pitch torques (tau_x, tau_y) and
    /// no collective thrust or yaw torque: the inverse of [`Self::torques`]' first two rows on
    /// the thrusts orthogonal to (1, 1, 1, 1) and to the yaw signs.
    pub fn attitude_thrusts<T: Real>(self, torque_x: T, torque_y: T, arm_length: T) -> [T; 4] {
        match self.layout {
            Layout::Plus => {
                let two_l = arm_length * T::from(2.0);
                [-torque_y / two_l, torque_x / two_l, torque_y / two_l, -torque_x / two_l]
            }
            Layout::X => {
                let four_c = arm_length * T::from(4.0 * std::f64::consts::FRAC_1_SQRT_2);
                let (sum, difference) = (torque_x + torque_y, torque_x - torque_y);
                [-sum / four_c, difference / four_c, sum / four_c, -difference / four_c]
            }
        }
    }

    /// Where rotor `i` (1 to 4) sits: "front, body (+l, 0, 0)" (c = l / sqrt(2) in "x").
    pub fn position(self, i: usize) -> &'static str {
        let k = i.clamp(1, 4) - 1;
        match self.layout {
            Layout::Plus => [
                "front, body (+l, 0, 0)",
                "left, body (0, +l, 0)",
                "back, body (-l, 0, 0)",
                "right, body (0, -l, 0)",
            ][k],
            Layout::X => [
                "front-right, body (+c, -c, 0)",
                "front-left, body (+c, +c, 0)",
                "back-left, body (-c, +c, 0)",
                "back-right, body (-c, -c, 0)",
            ][k],
        }
    }

    /// "clockwise" or "counter-clockwise" (seen from above) for rotor `i` (1 to 4).
    pub fn spin(self, i: usize) -> &'static str {
        if self.yaw_signs()[i.clamp(1, 4) - 1] > 0.0 {
            "clockwise"
        } else {
            "counter-clockwise"
        }
    }

    /// The rotor table of docs/conventions.md (a test holds the file to it).
    pub fn markdown_table() -> String {
        let (plus, x) = (
            Self::PLUS,
            Self {
                layout: Layout::X,
                ..Self::PLUS
            },
        );
        let mut table = String::from(
            "| rotor | \"+\" position (l = `arm_length`) | \"x\" position (c = l / sqrt(2)) | spin seen from above | drag torque on the body |\n|---|---|---|---|---|\n",
        );
        for i in 1..=4 {
            let reaction = if plus.yaw_signs()[i - 1] > 0.0 { "+z" } else { "-z" };
            table.push_str(&format!(
                "| {i} | {} | {} | {} | {reaction} |\n",
                plus.position(i),
                x.position(i),
                plus.spin(i)
            ));
        }
        table
    }

    /// The sentence every rotor variable's description carries: both layouts' positions
    /// and the default spin (the shared rotor rows of `crate::fmus::ports` are built from it).
    pub fn rotor_sentence(i: usize) -> String {
        let (plus, x) = (
            Self::PLUS,
            Self {
                layout: Layout::X,
                ..Self::PLUS
            },
        );
        format!(
            "'+': {}; 'x': {}, c = l/sqrt(2); spins {} seen from above, the other way when rotor_1_clockwise = false",
            plus.position(i),
            x.position(i),
            plus.spin(i)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// tau = sum r_i x (0, 0, T_i) + yaw reaction, from the arm directions.
    fn cross_product_torques(rotors: RotorLayout, thrusts: &[f64; 4], speeds: &[f64; 4], l: f64, k_m: f64) -> [f64; 3] {
        let mut tau = [0.0; 3];
        for (i, [dx, dy]) in rotors.layout.arm_directions().iter().enumerate() {
            tau[0] += l * dy * thrusts[i];
            tau[1] -= l * dx * thrusts[i];
            tau[2] += rotors.yaw_signs()[i] * k_m * speeds[i] * speeds[i];
        }
        tau
    }

    #[test]
    fn torques_are_the_cross_products_of_the_table() {
        let (thrusts, speeds) = ([1.0, 2.5, 3.0, 0.5], [400.0, 650.0, 700.0, 300.0]);
        for rotors in RotorLayout::ALL {
            let tau: Vector3<f64> = rotors.torques(&thrusts, &speeds, 0.2, 1e-7);
            let expected = cross_product_torques(rotors, &thrusts, &speeds, 0.2, 1e-7);
            for k in 0..3 {
                assert!(
                    (tau[k] - expected[k]).abs() < 1e-12,
                    "{rotors:?}: {tau:?} vs {expected:?}"
                );
            }
        }
    }

    #[test]
    fn attitude_thrusts_invert_the_torques_without_thrust_or_yaw() {
        for rotors in RotorLayout::ALL {
            let a: [f64; 4] = rotors.attitude_thrusts(0.3, -0.7, 0.2);
            let tau = cross_product_torques(rotors, &a, &[0.0; 4], 0.2, 0.0);
            assert!(
                (tau[0] - 0.3).abs() < 1e-12 && (tau[1] + 0.7).abs() < 1e-12,
                "{rotors:?}"
            );
            assert!(a.iter().sum::<f64>().abs() < 1e-12);
            let yaw: f64 = a.iter().zip(rotors.yaw_signs()).map(|(t, s)| t * s).sum();
            assert!(yaw.abs() < 1e-12);
        }
    }

    #[test]
    fn descriptions_follow_the_table() {
        assert_eq!(
            RotorLayout::rotor_sentence(1),
            "'+': front, body (+l, 0, 0); 'x': front-right, body (+c, -c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false"
        );
        let x = RotorLayout::from_parameters("x", false);
        assert_eq!(
            (x.position(4), x.spin(4)),
            ("back-right, body (-c, -c, 0)", "clockwise")
        );
        assert_eq!(RotorLayout::from_parameters("?", true), RotorLayout::PLUS);
        // the positions are the arm directions' signs
        for layout in [Layout::Plus, Layout::X] {
            let rotors = RotorLayout {
                layout,
                rotor_1_clockwise: true,
            };
            for (i, [dx, dy]) in layout.arm_directions().iter().enumerate() {
                let sign = |v: f64| {
                    if v > 1e-9 {
                        '+'
                    } else if v < -1e-9 {
                        '-'
                    } else {
                        '0'
                    }
                };
                let text = rotors.position(i + 1);
                let coordinates = text.split_once('(').map_or("", |(_, rest)| rest);
                let signs: Vec<char> = coordinates
                    .chars()
                    .filter(|c| matches!(c, '+' | '-' | '0'))
                    .take(2)
                    .collect();
                assert_eq!(signs, vec![sign(*dx), sign(*dy)], "{text}");
            }
        }
    }
}
