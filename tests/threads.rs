//! Instances share nothing: 16 instances on 16 threads, each running a different scenario,
//! half of them through FMI 3.0, produce exactly what the same scenarios produce one after
//! the other through FMI 2.0.

// This file plays the host: its unsafe blocks call the C ABI with arguments it owns.
#![allow(unsafe_code, clippy::undocumented_unsafe_blocks)]

mod common;

use common::{Host, Model, Standard, OK};

/// A closed loop of both FMUs for `seconds`, with the scenario's plant law and gains;
/// returns theta and u at every communication point, as bits.
fn scenario(index: usize, standard: Standard) -> Vec<(u64, u64)> {
    let host = Host::new();
    let plant = host.instantiate_in(standard, &Model::plant(), &format!("plant{index}"));
    let controller = host.instantiate_in(
        standard,
        &Model::controller(),
        &format!("controller{index}"),
    );
    assert_eq!(
        plant.set_integer("switching_law", 1 + (index % 3) as i32),
        OK
    );
    assert_eq!(plant.set_integer("seed", index as i32), OK);
    assert_eq!(plant.set_real("tau_D", 0.5 + 0.1 * index as f64), OK);
    assert_eq!(controller.set_real("c", 2.0 + 0.1 * index as f64), OK);
    assert_eq!(
        controller.set_real("k_f", 0.25 * (1 + index % 4) as f64),
        OK
    );
    assert_eq!(
        controller.set_boolean("use_observer", index.is_multiple_of(2)),
        OK
    );
    plant.initialize(0.0, None);
    controller.initialize(0.0, None);
    let h = 1e-3;
    (0..3000)
        .map(|k| {
            let t = k as f64 * h;
            let theta = plant.real("theta");
            assert_eq!(controller.set_real("theta", theta), OK);
            assert_eq!(controller.set_real("omega", plant.real("omega")), OK);
            assert_eq!(controller.set_integer("sigma", plant.integer("sigma")), OK);
            let u = controller.real("u");
            assert_eq!(plant.set_real("u", u), OK);
            assert_eq!(plant.step(t, h), OK);
            assert_eq!(controller.step(t, h), OK);
            (theta.to_bits(), u.to_bits())
        })
        .collect()
}

#[test]
fn sixteen_instances_on_sixteen_threads_equal_serial_runs_bit_for_bit() {
    let serial: Vec<_> = (0..16)
        .map(|index| scenario(index, Standard::Fmi2))
        .collect();
    let threads: Vec<_> = (0..16)
        .map(|index| std::thread::spawn(move || scenario(index, Standard::BOTH[index % 2])))
        .collect();
    let parallel: Vec<_> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    for (index, (a, b)) in serial.iter().zip(&parallel).enumerate() {
        assert_eq!(a, b, "scenario {index}");
    }
    // the scenarios differ, so equality is not an accident of identical inputs
    let distinct: std::collections::HashSet<_> = serial.iter().map(|run| run[2999]).collect();
    assert_eq!(distinct.len(), 16);
}
