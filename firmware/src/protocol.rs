//! The frames the firmware and its host exchange, and what they carry. Pure code: the
//! semihosting I/O is `link`'s.
//!
//! A frame is `0xA5, kind, length (u16, little-endian), payload, CRC-32 (u32,
//! little-endian)`, the CRC (ISO-HDLC, as zlib's) over kind, length and payload. Payloads are
//! little-endian `f64`s, except the ready frame's and the error frame's text.
//!
//! - firmware to host, once at start: `R`, the text `smc-firmware 1;` and the settings'
//!   names, comma-separated, in the order a configure frame carries them;
//! - `C` (host): the settings' values; answered by `A` (no payload);
//! - `S` (host): a sample, [`SAMPLE_FIELDS`]; answered by `O`, [`OUTPUT_FIELDS`];
//! - `Q` (host): the footprint; answered by `F`, [`FOOTPRINT_FIELDS`];
//! - `E` (firmware): an error, its [`ErrorCode`] as the first byte, then a message. A frame
//!   answered by `E` changes nothing.

use smc_controller::actuator::ActuatorLimits;
use smc_controller::controller::{ObserverMode, ObserverStart, Settings};
use smc_controller::observer::ObserverGains;
use smc_controller::reaching_law::ReachingLaw;
use smc_controller::reference::SineReference;
use smc_controller::MAX_MODES;

pub const MAGIC: u8 = 0xA5;
pub const MAX_PAYLOAD: usize = 512;
pub const CHECKSUM: crc::Crc<u32> = crc::Crc::<u32>::new(&crc::CRC_32_ISO_HDLC);

pub const READY: u8 = b'R';
pub const CONFIGURE: u8 = b'C';
pub const ACKNOWLEDGED: u8 = b'A';
pub const SAMPLE: u8 = b'S';
pub const OUTPUTS: u8 = b'O';
pub const QUERY: u8 = b'Q';
pub const FOOTPRINT: u8 = b'F';
pub const ERROR: u8 = b'E';

pub const GREETING: &str = "smc-firmware 1;";

/// The settings in the order a configure frame carries them, named as the SmcDoController
/// FMU's parameters; Enumerations and Booleans by their FMU values.
pub const SETTINGS: [&str; 38] = [
    "c",
    "k_f",
    "k1",
    "k2",
    "use_observer",
    "a1",
    "a2",
    "a3",
    "a4",
    "a5",
    "a6",
    "a7",
    "a8",
    "b1",
    "b2",
    "b3",
    "b4",
    "b5",
    "b6",
    "b7",
    "b8",
    "f_hat_start",
    "x_hat_start",
    "observer_init",
    "observer_mode",
    "internal_reference",
    "r_amplitude",
    "r_frequency",
    "r_phase",
    "reaching_law",
    "phi",
    "q",
    "st_alpha",
    "st_beta",
    "u_min",
    "u_max",
    "du_max",
    "monitor_start",
];

pub const SAMPLE_FIELDS: [&str; 8] = [
    "time", "theta", "omega", "sigma", "r", "r_dot", "r_ddot", "step",
];

/// The outputs, then the SysTick ticks the sample's computation took.
pub const OUTPUT_FIELDS: [&str; 12] = [
    "u",
    "u_demand",
    "u_saturated",
    "e",
    "e_dot",
    "s",
    "f_hat",
    "x_hat",
    "e_rms",
    "e_abs_max",
    "u_variation_per_s",
    "ticks",
];

/// The deepest the stack has reached, and SysTick's ticks for 4,096 `nop`s: the host turns
/// ticks into instructions with it.
pub const FOOTPRINT_FIELDS: [&str; 2] = ["stack_bytes", "ticks_per_4096_nops"];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum ErrorCode {
    Checksum = 1,
    Length = 2,
    Kind = 3,
    NotConfigured = 4,
    Value = 5,
    Step = 6,
}

/// Why a frame was refused: its code and a message.
pub struct Refusal {
    pub code: ErrorCode,
    pub message: &'static str,
}

pub fn refusal(code: ErrorCode, message: &'static str) -> Refusal {
    Refusal { code, message }
}

/// The `N` values of a payload of `N` doubles.
pub fn doubles<const N: usize>(payload: &[u8]) -> Result<[f64; N], Refusal> {
    if payload.len() != 8 * N {
        return Err(refusal(
            ErrorCode::Length,
            "the payload's length is not the frame's",
        ));
    }
    let mut values = [0.0; N];
    for (value, bytes) in values.iter_mut().zip(payload.chunks_exact(8)) {
        let mut word = [0; 8];
        word.copy_from_slice(bytes);
        *value = f64::from_le_bytes(word);
    }
    Ok(values)
}

/// The controller's settings from a configure frame's values.
pub fn settings(v: &[f64; SETTINGS.len()]) -> Result<Settings, Refusal> {
    if v.iter().any(|x| x.is_nan()) {
        return Err(refusal(ErrorCode::Value, "a setting is NaN"));
    }
    let flag = |x: f64| match x {
        0.0 => Ok(false),
        1.0 => Ok(true),
        _ => Err(refusal(
            ErrorCode::Value,
            "a Boolean setting is neither 0 nor 1",
        )),
    };
    let (k_f, phi, q) = (v[1], v[30], v[31]);
    // the FMU's Enumeration ReachingLaw: sign, saturation, tanh, exponential, super_twisting
    let reaching = match v[29] {
        1.0 => ReachingLaw::Sign { k_f },
        2.0 => ReachingLaw::Saturation { k_f, phi },
        3.0 => ReachingLaw::Tanh { k_f, phi },
        4.0 => ReachingLaw::Exponential { k_f, q },
        5.0 => ReachingLaw::SuperTwisting {
            alpha: v[32],
            beta: v[33],
        },
        _ => return Err(refusal(ErrorCode::Value, "reaching_law is not an item")),
    };
    let mut a = [0.0; MAX_MODES];
    let mut b = [0.0; MAX_MODES];
    a.copy_from_slice(&v[5..13]);
    b.copy_from_slice(&v[13..21]);
    Ok(Settings {
        c: v[0],
        reaching,
        gains: ObserverGains { k1: v[2], k2: v[3] },
        use_observer: flag(v[4])?,
        a,
        b,
        f_hat_start: v[21],
        x_hat_start: v[22],
        // the FMU's Enumerations ObserverInit (zero 1, measured 2) and ObserverMode (single 1,
        // per_mode 2)
        observer_start: match v[23] {
            1.0 => ObserverStart::Given,
            2.0 => ObserverStart::Measured,
            _ => return Err(refusal(ErrorCode::Value, "observer_init is not an item")),
        },
        observer_mode: match v[24] {
            1.0 => ObserverMode::Shared,
            2.0 => ObserverMode::PerMode,
            _ => return Err(refusal(ErrorCode::Value, "observer_mode is not an item")),
        },
        reference: flag(v[25])?.then_some(SineReference {
            amplitude: v[26],
            frequency: v[27],
            phase: v[28],
        }),
        limits: ActuatorLimits {
            u_min: v[34],
            u_max: v[35],
            du_max: v[36],
        },
        monitor_start: v[37],
    })
}

/// The mode's position for a sample's `sigma`, 1 to 8.
pub fn mode_index(sigma: f64) -> Result<usize, Refusal> {
    (1..=MAX_MODES)
        .find(|&mode| mode as f64 == sigma)
        .map(|mode| mode - 1)
        .ok_or(refusal(ErrorCode::Value, "sigma is not a mode 1 to 8"))
}
