//! The model cores alone, at the paper's h = 1 ms: one controller step (the sliding-mode law),
//! one observer propagation, one plant step. `cargo bench --bench cores`.

use criterion::{criterion_group, criterion_main, Criterion};
use smc_controller::observer::{DisturbanceObserver, ObserverGains, ObserverInputs};
use smc_controller::reaching_law::ReachingLaw;
use smc_controller::reference::SineReference;
use smc_controller::sliding_mode::{NominalMode, SlidingModeLaw};
use smc_fmu::core::plant::{Disturbance, JointState, ModeDynamics};
use std::hint::black_box;

const H: f64 = 1e-3;

fn cores(c: &mut Criterion) {
    let reference = SineReference {
        amplitude: 1.0,
        frequency: 1.0,
        phase: 0.0,
    };
    let (k_f, phi) = (0.25, 0.05);
    for (name, reaching) in [
        ("sign", ReachingLaw::Sign { k_f }),
        ("saturation", ReachingLaw::Saturation { k_f, phi }),
        ("tanh", ReachingLaw::Tanh { k_f, phi }),
        ("exponential", ReachingLaw::Exponential { k_f, q: 5.0 }),
        (
            "super_twisting",
            ReachingLaw::SuperTwisting {
                alpha: 1.5,
                beta: 1.1,
            },
        ),
    ] {
        let law = SlidingModeLaw { c: 2.5, reaching };
        c.bench_function(
            &format!("controller law, {name} (reference + eq. 6)"),
            |b| {
                let mut t = 0.0;
                b.iter(|| {
                    t += H;
                    let sample = reference.sample(black_box(t));
                    let mode = NominalMode { a: 6.0, b: 12.0 };
                    black_box(law.control(mode, sample, 0.3, 0.2, 3.0, 0.1))
                })
            },
        );
    }

    let gains = ObserverGains {
        k1: 1200.0,
        k2: 250.0,
    };
    let inputs = ObserverInputs {
        e_dot: 0.1,
        r_ddot: -0.5,
        omega: 0.3,
        u: 0.8,
        a: 6.0,
        b: 12.0,
    };
    c.bench_function("observer propagation (cached discretization)", |b| {
        let mut observer = DisturbanceObserver::new(0.0, 0.0);
        b.iter(|| {
            let (f, x) = observer.propagated(gains, black_box(&inputs), H).unwrap();
            observer.f_hat = f * 0.5;
            observer.x_hat = x * 0.5;
            black_box(f)
        })
    });
    c.bench_function(
        "observer discretization (matrix exponential, new step size)",
        |b| {
            let mut step = H;
            b.iter(|| {
                step = if step == H { H * 1.000_001 } else { H };
                let mut observer = DisturbanceObserver::new(0.0, 0.0);
                black_box(observer.propagated(gains, &inputs, black_box(step)))
            })
        },
    );

    let plant = ModeDynamics {
        a: 6.0,
        b: 12.0,
        disturbance: Disturbance {
            offset: 3.0,
            amplitude: 0.3,
            frequency: 1.0,
        },
    };
    c.bench_function("plant step (closed form, one mode)", |b| {
        let mut state = JointState {
            theta: 0.0,
            omega: 0.0,
        };
        let mut t = 0.0;
        b.iter(|| {
            state = plant.advance(state, black_box(0.8), t, H);
            t += H;
            black_box(state)
        })
    });
}

criterion_group!(benches, cores);
criterion_main!(benches);
