//! Instances share nothing, in one thread and on many; and, where a model's facts say so,
//! its steps allocate no memory.

use super::runs::{Drive, STEP};
use super::setup::NAME;
use crate::cases::Cases;
use crate::host::{Host, OK};
use crate::model::Model;
use crate::standard::Standard;
use crate::subject::Subject;
use std::collections::HashSet;

/// Run `index` of `model` through `standard` (see [`Drive`]).
fn run(
    host: &Host,
    model: &Model,
    standard: Standard,
    index: usize,
    steps: usize,
) -> Vec<Vec<u64>> {
    let drive = Drive::new(model, index);
    let instance = host.instantiate(standard, model, &format!("{NAME}{index}"));
    drive.prepare(&instance, model);
    instance.initialize(0.0, None);
    drive.steps(&instance, 0.0, steps)
}

/// Two instances of a model, stepped in turn, give what each gives alone.
pub fn instances_share_nothing(subject: &Subject, cases: &mut Cases, standard: Standard) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        let steps = 300;
        let indices = [1, 2];
        let alone = indices.map(|index| run(host, model, standard, index, steps));
        let drives = indices.map(|index| Drive::new(model, index));
        let instances =
            indices.map(|index| host.instantiate(standard, model, &format!("{NAME}{index}")));
        for (drive, instance) in drives.iter().zip(&instances) {
            drive.prepare(instance, model);
            instance.initialize(0.0, None);
        }
        let mut interleaved = [Vec::new(), Vec::new()];
        for k in 0..steps {
            for (slot, (drive, instance)) in drives.iter().zip(&instances).enumerate() {
                interleaved[slot].push(drive.step(instance, k as f64 * STEP));
            }
        }
        assert!(
            interleaved == alone,
            "{} {standard:?}: the interleaved runs differ",
            model.identifier
        );
        assert!(
            alone[0] != alone[1],
            "{}: the two runs do not differ",
            model.identifier
        );
        cases.passed();
    });
}

/// Sixteen instances on sixteen threads, half through each standard, give what the same
/// runs give one after the other through FMI 2.0.
pub fn threads_equal_serial_runs(subject: &Subject, cases: &mut Cases) {
    for model in &subject.models {
        let steps = 500;
        let serial: Vec<_> = (0..16)
            .map(|index| run(&subject.host(), model, Standard::Fmi2, index, steps))
            .collect();
        let parallel: Vec<_> = std::thread::scope(|scope| {
            let threads: Vec<_> = (0..16)
                .map(|index| {
                    scope.spawn(move || {
                        run(
                            &subject.host(),
                            model,
                            Standard::BOTH[index % 2],
                            index,
                            steps,
                        )
                    })
                })
                .collect();
            threads.into_iter().map(|t| t.join().unwrap()).collect()
        });
        for (index, (a, b)) in serial.iter().zip(&parallel).enumerate() {
            assert!(a == b, "{} run {index}", model.identifier);
        }
        // the runs differ, so that equality is no accident of identical inputs
        let distinct: HashSet<_> = serial.iter().map(|run| run.last().cloned()).collect();
        assert_eq!(
            distinct.len(),
            16,
            "{}: the runs do not differ",
            model.identifier
        );
        cases.passed();
    }
}

/// Steps allocate no memory once the model runs, where its facts say so: the allocations of
/// this thread, the binary's included, over 2,000 steps after 100, each setting the Real
/// input (if any) and reading every Real output as a master does.
pub fn allocations_per_step(subject: &Subject, cases: &mut Cases, standard: Standard) {
    super::setup::for_every_model(subject, cases, |cases, host, model| {
        if !model.facts.allocation_free {
            return cases.skip(format!(
                "{}: its facts do not say its steps are allocation_free",
                model.identifier
            ));
        }
        let instance = host.instantiate(standard, model, NAME);
        super::setup::exercised(&instance, model);
        instance.initialize(0.0, None);
        let outputs: Vec<u32> = model
            .outputs()
            .filter(|v| v.kind == fmi_description::Kind::Real)
            .map(|v| v.value_reference)
            .collect();
        let input = model.real_input().map(|name| model.vr(name));
        let steps = |range: std::ops::Range<usize>| {
            for k in range {
                let t = k as f64 * STEP;
                if let Some(vr) = input {
                    assert_eq!(instance.set_real_vr(vr, (3.0 * t).sin()), OK);
                }
                for &vr in &outputs {
                    assert_eq!(instance.get_real_vr(vr), OK);
                }
                assert_eq!(instance.step(t, STEP), OK);
            }
        };
        // the first steps: what a step prepares once, the first outputs
        steps(0..100);
        let ((), made) = crate::allocations::counted(|| steps(100..2100));
        assert_eq!(
            made, 0,
            "{} {standard:?}: allocations in 2,000 steps",
            model.identifier
        );
        cases.passed();
    });
}
