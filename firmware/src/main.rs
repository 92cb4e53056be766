//! The controller of the `smc-controller` crate as firmware for QEMU's MPS2 Cortex-M boards:
//! it answers each sample frame from its host with the controller's outputs and then steps
//! the controller, as the SmcDoController FMU does at a communication point. No heap; the
//! stack is painted at start, so that the host can ask how deep it went.

#![no_std]
#![no_main]

mod link;
mod protocol;
mod stack;

use cortex_m::peripheral::{syst::SystClkSource, SYST};
use cortex_m_rt::entry;
use panic_halt as _;
use protocol::{refusal, ErrorCode, Refusal, SAMPLE_FIELDS, SETTINGS};
use smc_controller::controller::{Controller, Inputs, Settings};
use smc_controller::reference::ReferenceSample;

#[entry]
fn main() -> ! {
    stack::paint();
    let mut systick = cortex_m::Peripherals::take()
        .expect("taken once, at start")
        .SYST;
    systick.set_clock_source(SystClkSource::Core);
    systick.set_reload(0x00FF_FFFF);
    systick.clear_current();
    systick.enable_counter();
    let nops = ticks_per_4096_nops();

    let mut link = link::Link::open();
    let mut names = [0u8; protocol::MAX_PAYLOAD];
    let greeting = greeting(&mut names);
    link.send(protocol::READY, &[greeting]);
    let mut configured: Option<(Settings, Controller)> = None;
    loop {
        let answer = match link.receive() {
            Ok(frame) => answer(frame.kind, frame.payload, &mut configured, nops),
            Err(refused) => Err(refused),
        };
        match answer {
            Ok(Answer::Acknowledged) => link.send(protocol::ACKNOWLEDGED, &[]),
            Ok(Answer::Outputs(values)) => link.send_doubles(protocol::OUTPUTS, &values),
            Ok(Answer::Footprint(values)) => link.send_doubles(protocol::FOOTPRINT, &values),
            Err(refused) => link.refuse(&refused),
        }
    }
}

enum Answer {
    Acknowledged,
    Outputs([f64; protocol::OUTPUT_FIELDS.len()]),
    Footprint([f64; protocol::FOOTPRINT_FIELDS.len()]),
}

fn answer(
    kind: u8,
    payload: &[u8],
    configured: &mut Option<(Settings, Controller)>,
    nops: u32,
) -> Result<Answer, Refusal> {
    match kind {
        protocol::CONFIGURE => {
            let settings = protocol::settings(&protocol::doubles::<{ SETTINGS.len() }>(payload)?)?;
            *configured = Some((settings, Controller::new(&settings)));
            Ok(Answer::Acknowledged)
        }
        protocol::SAMPLE => {
            let fields: [f64; SAMPLE_FIELDS.len()] = protocol::doubles(payload)?;
            let [time, theta, omega, sigma, r, r_dot, r_ddot, step] = fields;
            let inputs = Inputs {
                theta,
                omega,
                mode: protocol::mode_index(sigma)?,
                reference: ReferenceSample { r, r_dot, r_ddot },
            };
            let Some((settings, controller)) = configured.as_mut() else {
                return Err(refusal(ErrorCode::NotConfigured, "no configure frame yet"));
            };
            // a failed step changes nothing, and the outputs are computed again at every
            // sample: a refused sample leaves the controller as it was
            let began = SYST::get_current();
            let outputs = controller.outputs(settings, time, &inputs);
            let stepped = controller.step(settings, step);
            let ticks = began.wrapping_sub(SYST::get_current()) & 0x00FF_FFFF;
            stepped.map_err(|_| refusal(ErrorCode::Step, "the controller's step failed"))?;
            let m = outputs.measures;
            Ok(Answer::Outputs([
                outputs.u,
                outputs.u_demand,
                f64::from(u8::from(outputs.u_saturated)),
                outputs.e,
                outputs.e_dot,
                outputs.s,
                outputs.f_hat,
                outputs.x_hat,
                m.e_rms,
                m.e_abs_max,
                m.u_variation_per_s,
                f64::from(ticks),
            ]))
        }
        protocol::QUERY => Ok(Answer::Footprint([
            stack::deepest() as f64,
            f64::from(nops),
        ])),
        _ => Err(refusal(ErrorCode::Kind, "unknown frame kind")),
    }
}

/// The ready frame's text: the greeting and the settings' names.
fn greeting(buffer: &mut [u8]) -> &[u8] {
    let mut length = 0;
    let mut put = |bytes: &[u8]| {
        buffer[length..length + bytes.len()].copy_from_slice(bytes);
        length += bytes.len();
    };
    put(protocol::GREETING.as_bytes());
    for (index, name) in SETTINGS.iter().enumerate() {
        if index > 0 {
            put(b",");
        }
        put(name.as_bytes());
    }
    &buffer[..length]
}

/// SysTick's ticks over 4,096 `nop`s: under QEMU's `-icount` the tick rate per instruction
/// is fixed, and this gives it.
fn ticks_per_4096_nops() -> u32 {
    let began = SYST::get_current();
    // SAFETY: `nop`s touch neither memory nor registers.
    unsafe { core::arch::asm!(".rept 4096", "nop", ".endr", options(nomem, nostack)) };
    began.wrapping_sub(SYST::get_current()) & 0x00FF_FFFF
}
