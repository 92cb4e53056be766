//! Switching signals sigma(t) for a plant of 1 to [`MAX_MODES`] modes.
//!
//! - periodic: the mode cycles `1, 2, ..., n` every `dwell` seconds (the paper's Fig. 1 with
//!   two modes and tau_D = 2);
//! - average dwell time: random switching that satisfies, on every interval,
//!   `N(t0, t) <= N0 + (t - t0) / tau_a` (Hespanha's average-dwell-time class), to a mode
//!   drawn uniformly among the other ones;
//! - external: the mode is commanded from outside.
//!
//! The random law draws dwell times from an exponential distribution with mean `tau_a`, and
//! admits a switch only when a token bucket (capacity `N0`, refilled at `1 / tau_a`, one token
//! per switch) holds a whole token, delaying the switch until it does. Any interval then holds
//! at most the bucket's content at its start plus its refill: `N0 + (t - t0) / tau_a`.
//! The n-th dwell is a pure function of `(seed, n)`, and so is the n-th mode drawn, from a
//! stream of its own: the signal is reproducible, its whole state is a handful of numbers, and
//! with two modes (where the draw has one outcome) it is the two-mode law's signal exactly.

use serde::{Deserialize, Serialize};

pub use smc_controller::MAX_MODES;

/// A mode's number as FMI variables carry it: 1 to [`MAX_MODES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Mode(u8);

impl Mode {
    pub const FIRST: Mode = Mode(1);

    pub fn number(self) -> i32 {
        i32::from(self.0)
    }

    /// The position of the mode's parameters: 0 for mode 1.
    pub fn index(self) -> usize {
        usize::from(self.0 - 1)
    }

    pub fn from_number(number: i32) -> Option<Mode> {
        u8::try_from(number)
            .ok()
            .filter(|&n| (1..=MAX_MODES as u8).contains(&n))
            .map(Mode)
    }

    /// The mode after this one in the cycle `1, 2, ..., count`.
    fn next_in_cycle(self, count: u8) -> Mode {
        Mode(self.0 % count + 1)
    }
}

/// A number of modes, 1 to [`MAX_MODES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ModeCount(u8);

impl ModeCount {
    pub const TWO: ModeCount = ModeCount(2);

    pub fn new(count: i32) -> Option<ModeCount> {
        Mode::from_number(count).map(|Mode(n)| ModeCount(n))
    }

    pub fn get(self) -> i32 {
        i32::from(self.0)
    }

    pub fn contains(self, mode: Mode) -> bool {
        mode.0 <= self.0
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum SwitchingLaw {
    Periodic {
        dwell: f64,
    },
    AverageDwell {
        average_dwell: f64,
        chatter_bound: u32,
        seed: u64,
    },
    External,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SwitchingSignal {
    law: SwitchingLaw,
    modes: ModeCount,
    start_time: f64,
    mode: Mode,
    switches: u64,
    last_switch: f64,
    /// Average-dwell law: the bucket's content right after the last switch.
    tokens: f64,
    next_switch: f64,
}

impl SwitchingSignal {
    /// A signal over the modes `1..=modes`, starting in `mode`.
    pub fn new(law: SwitchingLaw, modes: ModeCount, mode: Mode, start_time: f64) -> Self {
        let tokens = match law {
            SwitchingLaw::AverageDwell { chatter_bound, .. } => f64::from(chatter_bound),
            _ => 0.0,
        };
        let mut signal = SwitchingSignal {
            law,
            modes,
            start_time,
            mode,
            switches: 0,
            last_switch: start_time,
            tokens,
            next_switch: f64::INFINITY,
        };
        signal.next_switch = signal.schedule();
        signal
    }

    pub fn mode(&self) -> Mode {
        self.mode
    }

    pub fn law(&self) -> SwitchingLaw {
        self.law
    }

    /// The number of modes the signal ranges over.
    pub fn modes(&self) -> ModeCount {
        self.modes
    }

    /// The next switching instant (`+inf` for the external law).
    pub fn next_switch(&self) -> f64 {
        self.next_switch
    }

    /// Commands the mode under the external law; the other laws ignore it.
    pub fn command(&mut self, mode: Mode) {
        if self.law == SwitchingLaw::External {
            self.mode = mode;
        }
    }

    /// Performs the switch scheduled at `next_switch()` and schedules the one after it.
    pub fn switch(&mut self) {
        let now = self.next_switch;
        if let SwitchingLaw::AverageDwell {
            average_dwell,
            chatter_bound,
            ..
        } = self.law
        {
            let refilled = self.tokens + (now - self.last_switch) / average_dwell;
            self.tokens = refilled.min(f64::from(chatter_bound)) - 1.0;
        }
        self.mode = self.successor();
        self.switches += 1;
        self.last_switch = now;
        self.next_switch = self.schedule();
    }

    /// The mode the switch in progress enters.
    fn successor(&self) -> Mode {
        let count = self.modes.0;
        match self.law {
            SwitchingLaw::AverageDwell { seed, .. } if count > 2 => {
                // uniform among the count - 1 other modes: draw a position, skip the current
                let draw = unit_uniform(seed ^ MODE_STREAM, self.switches);
                let position = ((draw * f64::from(count - 1)) as u8).min(count - 2) + 1;
                Mode(if position >= self.mode.0 {
                    position + 1
                } else {
                    position
                })
            }
            _ => self.mode.next_in_cycle(count),
        }
    }

    fn schedule(&self) -> f64 {
        if self.modes.0 == 1 {
            // one mode: nothing to switch to
            return f64::INFINITY;
        }
        match self.law {
            // from the count, not a running sum, so that instant n is exactly t0 + n tau_D
            SwitchingLaw::Periodic { dwell } => {
                self.start_time + (self.switches + 1) as f64 * dwell
            }
            SwitchingLaw::AverageDwell {
                average_dwell,
                seed,
                ..
            } => {
                let dwell = -average_dwell * libm::log(1.0 - unit_uniform(seed, self.switches));
                let tokens_then = self.tokens + dwell / average_dwell;
                if tokens_then >= 1.0 {
                    self.last_switch + dwell
                } else {
                    self.last_switch + (1.0 - self.tokens) * average_dwell
                }
            }
            SwitchingLaw::External => f64::INFINITY,
        }
    }

    pub fn is_consistent(&self) -> bool {
        let law_ok = match self.law {
            SwitchingLaw::Periodic { dwell } => dwell.is_finite() && dwell > 0.0,
            SwitchingLaw::AverageDwell {
                average_dwell,
                chatter_bound,
                ..
            } => {
                average_dwell.is_finite()
                    && average_dwell > 0.0
                    && chatter_bound >= 1
                    && self.tokens.is_finite()
            }
            SwitchingLaw::External => true,
        };
        law_ok
            && (1..=MAX_MODES as u8).contains(&self.modes.0)
            && self.modes.contains(self.mode)
            && self.mode.0 >= 1
            && self.start_time.is_finite()
            && self.last_switch.is_finite()
            && !self.next_switch.is_nan()
    }
}

impl Default for SwitchingSignal {
    fn default() -> Self {
        SwitchingSignal::new(SwitchingLaw::External, ModeCount::TWO, Mode::FIRST, 0.0)
    }
}

/// Offsets the seed of the modes' stream from the dwell times' one.
const MODE_STREAM: u64 = 0x6D6F_6465_5F64_7261;

/// The n-th number of a counter-based generator (SplitMix64's finaliser) in [0, 1).
fn unit_uniform(seed: u64, n: u64) -> f64 {
    let mut z = seed.wrapping_add(n.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mode(number: i32) -> Mode {
        Mode::from_number(number).unwrap()
    }

    fn count(modes: i32) -> ModeCount {
        ModeCount::new(modes).unwrap()
    }

    /// The modes entered at the switches up to `until`.
    fn entered(signal: &mut SwitchingSignal, until: f64) -> Vec<i32> {
        let mut modes = Vec::new();
        while signal.next_switch() <= until {
            signal.switch();
            modes.push(signal.mode().number());
        }
        modes
    }

    fn instants(signal: &mut SwitchingSignal, until: f64) -> Vec<f64> {
        let mut times = Vec::new();
        while signal.next_switch() <= until {
            times.push(signal.next_switch());
            signal.switch();
        }
        times
    }

    /// The largest `N(t0, t) - (t - t0) / tau_a` over all closed intervals [t0, t], found in
    /// one pass: for switches i <= j it is (j - i + 1) - (s_j - s_i) / tau_a.
    fn worst_excess(times: &[f64], tau_a: f64) -> f64 {
        let mut worst = f64::NEG_INFINITY;
        let mut best_start = f64::INFINITY; // min over i of (i - s_i / tau_a)
        for (j, &s) in times.iter().enumerate() {
            let g = j as f64 - s / tau_a;
            best_start = best_start.min(g);
            worst = worst.max(g - best_start + 1.0);
        }
        worst
    }

    #[test]
    fn periodic_law_alternates_every_dwell_time_from_mode_one() {
        let mut signal = SwitchingSignal::new(
            SwitchingLaw::Periodic { dwell: 2.0 },
            ModeCount::TWO,
            Mode::FIRST,
            0.0,
        );
        let mut modes = vec![signal.mode()];
        let mut times = Vec::new();
        while signal.next_switch() <= 20.0 {
            times.push(signal.next_switch());
            signal.switch();
            modes.push(signal.mode());
        }
        assert_eq!(times, (1..=10).map(|k| 2.0 * k as f64).collect::<Vec<_>>());
        let alternating: Vec<Mode> = (0..=10)
            .map(|k| mode(if k % 2 == 0 { 1 } else { 2 }))
            .collect();
        assert_eq!(modes, alternating);
    }

    #[test]
    fn average_dwell_bound_holds_on_every_interval_of_long_runs() {
        for (tau_a, n0, seed) in [(0.5, 2, 1), (0.5, 1, 7), (0.1, 5, 42), (2.0, 3, 12345)] {
            let law = SwitchingLaw::AverageDwell {
                average_dwell: tau_a,
                chatter_bound: n0,
                seed,
            };
            let mut signal = SwitchingSignal::new(law, ModeCount::TWO, Mode::FIRST, 0.0);
            let horizon = 20_000.0 * tau_a;
            let times = instants(&mut signal, horizon);
            assert!(times.len() > 5_000, "too few switches: {}", times.len());
            let excess = worst_excess(&times, tau_a);
            assert!(
                excess <= f64::from(n0) + 1e-9,
                "tau_a {tau_a}, N0 {n0}: N - dt/tau_a reached {excess}"
            );
            // the bound is reached, not merely respected from afar: chatter happens
            assert!(excess > f64::from(n0) - 1.0, "excess {excess}");
            // and the long-run average dwell is of the order of tau_a
            let average = horizon / times.len() as f64;
            assert!(
                average >= tau_a && average < 3.0 * tau_a,
                "average {average}"
            );
        }
    }

    #[test]
    fn average_dwell_law_is_reproducible_from_its_seed() {
        let law = |seed| SwitchingLaw::AverageDwell {
            average_dwell: 0.5,
            chatter_bound: 2,
            seed,
        };
        let a = instants(
            &mut SwitchingSignal::new(law(3), ModeCount::TWO, Mode::FIRST, 0.0),
            100.0,
        );
        let b = instants(
            &mut SwitchingSignal::new(law(3), ModeCount::TWO, Mode::FIRST, 0.0),
            100.0,
        );
        let c = instants(
            &mut SwitchingSignal::new(law(4), ModeCount::TWO, Mode::FIRST, 0.0),
            100.0,
        );
        assert_eq!(a, b);
        assert_ne!(a, c);
    }

    #[test]
    fn external_law_never_schedules_and_follows_commands() {
        let mut signal =
            SwitchingSignal::new(SwitchingLaw::External, ModeCount::TWO, Mode::FIRST, 0.0);
        assert_eq!(signal.next_switch(), f64::INFINITY);
        signal.command(mode(2));
        assert_eq!(signal.mode(), mode(2));
    }

    #[test]
    fn mode_numbers_run_from_one_to_the_most_modes() {
        assert_eq!(Mode::from_number(0), None);
        assert_eq!(Mode::from_number(9), None);
        assert_eq!(Mode::from_number(-1), None);
        assert_eq!(mode(8).index(), 7);
        assert_eq!(ModeCount::new(9), None);
        assert!(count(3).contains(mode(3)) && !count(3).contains(mode(4)));
    }

    #[test]
    fn periodic_law_cycles_through_every_mode_in_order() {
        for modes in 1..=8 {
            let law = SwitchingLaw::Periodic { dwell: 0.5 };
            let mut signal = SwitchingSignal::new(law, count(modes), Mode::FIRST, 0.0);
            let expected: Vec<i32> = (1..=20).map(|k| k % modes + 1).collect();
            let entered = entered(&mut signal, 10.0);
            if modes == 1 {
                assert!(entered.is_empty(), "one mode switched: {entered:?}");
            } else {
                assert_eq!(entered, expected, "{modes} modes");
            }
        }
    }

    #[test]
    fn random_law_enters_each_other_mode_about_equally_often() {
        for modes in [3, 4, 8] {
            let law = SwitchingLaw::AverageDwell {
                average_dwell: 0.5,
                chatter_bound: 2,
                seed: 11,
            };
            let mut signal = SwitchingSignal::new(law, count(modes), mode(2), 0.0);
            let mut previous = 2;
            let mut visits = vec![0u32; modes as usize];
            let mut transitions = vec![vec![0u32; modes as usize]; modes as usize];
            while signal.next_switch() <= 20_000.0 {
                signal.switch();
                let now = signal.mode().number();
                assert_ne!(now, previous, "a switch stayed in mode {now}");
                assert!((1..=modes).contains(&now));
                visits[now as usize - 1] += 1;
                transitions[previous as usize - 1][now as usize - 1] += 1;
                previous = now;
            }
            let total: u32 = visits.iter().sum();
            for (index, &v) in visits.iter().enumerate() {
                let share = f64::from(v) / f64::from(total);
                let expected = 1.0 / f64::from(modes);
                assert!(
                    (share - expected).abs() < 0.2 * expected,
                    "mode {}: {share}",
                    index + 1
                );
            }
            // from each mode, every other one is entered with probability 1 / (modes - 1)
            for (from, row) in transitions.iter().enumerate() {
                let leaving: u32 = row.iter().sum();
                for (to, &n) in row.iter().enumerate().filter(|&(to, _)| to != from) {
                    let share = f64::from(n) / f64::from(leaving);
                    let expected = 1.0 / f64::from(modes - 1);
                    assert!(
                        (share - expected).abs() < 0.25 * expected,
                        "{from} -> {to}: {share}"
                    );
                }
            }
        }
    }

    /// The dwell times do not depend on the number of modes: more modes change where the
    /// signal goes, never when, so the average-dwell bound holds for every count.
    #[test]
    fn random_law_switches_at_the_same_instants_whatever_the_number_of_modes() {
        let law = SwitchingLaw::AverageDwell {
            average_dwell: 0.3,
            chatter_bound: 3,
            seed: 5,
        };
        let two = instants(
            &mut SwitchingSignal::new(law, count(2), Mode::FIRST, 0.0),
            500.0,
        );
        for modes in 3..=8 {
            let many = instants(
                &mut SwitchingSignal::new(law, count(modes), Mode::FIRST, 0.0),
                500.0,
            );
            assert_eq!(two, many, "{modes} modes");
        }
        let one = instants(
            &mut SwitchingSignal::new(law, count(1), Mode::FIRST, 0.0),
            500.0,
        );
        assert!(one.is_empty());
    }

    #[test]
    fn uniform_numbers_cover_the_unit_interval() {
        let values: Vec<f64> = (0..10_000).map(|n| unit_uniform(9, n)).collect();
        assert!(values.iter().all(|&u| (0.0..1.0).contains(&u)));
        let mean = values.iter().sum::<f64>() / values.len() as f64;
        assert!((mean - 0.5).abs() < 0.02, "mean {mean}");
    }
}
