//! The benchmark floor (`benches/floor/plant.rs`, a hand-written f64 RK4 of the plant) is the
//! same step as the Quadrotor model's RK4: equal at random states and commands to 1e-12
//! relative (RK4 on the same equations, summed in another order: round-off only, about 1e-16).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../benches/floor/plant.rs"]
mod plant;

use quadfmu::fmus::by_identifier;
use quadfmu::math::rng::SplitMix64;
use quadfmu::model::Context;
use quadfmu::model::stepper::Rk4;

const STATES: [&str; 17] = [
    "x",
    "y",
    "z",
    "vx",
    "vy",
    "vz",
    "qw",
    "qx",
    "qy",
    "qz",
    "p",
    "q",
    "r",
    "rotor_speed_1",
    "rotor_speed_2",
    "rotor_speed_3",
    "rotor_speed_4",
];

#[test]
fn the_floor_is_the_models_rk4_step() {
    let floor = plant::FloorPlant::iris();
    let info = by_identifier("Quadrotor").unwrap();
    let index = |name: &str| info.variables.iter().position(|v| v.name == name).unwrap();
    let states = STATES.map(index);
    let commands = [
        "rotor_speed_cmd_1",
        "rotor_speed_cmd_2",
        "rotor_speed_cmd_3",
        "rotor_speed_cmd_4",
    ]
    .map(index);
    assert_eq!(
        info.states.iter().map(|s| s.0).collect::<Vec<_>>(),
        states.to_vec(),
        "the model's state vector is the floor's"
    );
    let mut rng = SplitMix64::new(0xf100);
    let mut worst = 0.0_f64;
    for _ in 0..1000 {
        let mut model = info.new_model();
        let mut store = info.defaults();
        model.initialize(&mut store, &Context::default()).unwrap();
        let mut s: plant::State = [0.0; 17];
        for (k, value) in s.iter_mut().enumerate() {
            *value = match k {
                2 => rng.uniform(1.0, 5.0), // above the ground: no contact
                6..=9 => rng.uniform(-1.0, 1.0),
                10..=12 => rng.uniform(-3.0, 3.0),
                13..=16 => rng.uniform(0.0, 1100.0),
                _ => rng.uniform(-5.0, 5.0),
            };
        }
        let command: [f64; 4] = std::array::from_fn(|_| rng.uniform(-100.0, 1200.0));
        for (slot, value) in states.iter().zip(s) {
            store.reals[*slot] = value;
        }
        for (slot, value) in commands.iter().zip(command) {
            store.reals[*slot] = value;
        }
        let mut rk4 = Rk4::new(&info.states);
        rk4.integrate(model.as_ref(), &mut store, (0.001, 0.001), true);
        plant::rk4_step(&floor, &mut s, &command, 0.001);
        for (k, (slot, expected)) in states.iter().zip(s).enumerate() {
            let got = store.reals[*slot];
            let error = (got - expected).abs() / expected.abs().max(1.0);
            worst = worst.max(error);
            assert!(error <= 1e-12, "{}: model {got:e}, floor {expected:e}", STATES[k]);
        }
    }
    println!("largest relative difference over 1000 random steps: {worst:e}");
}
