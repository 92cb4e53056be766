//! Running measures of a run's tracking and control effort over the samples from a settle
//! time on: the rms and the largest `|e|`, and the total variation of `u` per second. A tool
//! reads them at the end of a run, whatever its communication step, instead of recording
//! every sample.
//!
//! The sums are compensated (Neumaier), so that over 10^5 samples they stay within a few
//! ulps of the exact sum of the same samples, which a master can compute from its record.

use crate::time::same_instant_tolerance;
use serde::{Deserialize, Serialize};

/// A sum with the rounding error of every addition carried beside it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct CompensatedSum {
    sum: f64,
    compensation: f64,
}

impl CompensatedSum {
    fn add(&mut self, value: f64) {
        let sum = self.sum + value;
        self.compensation += if self.sum.abs() >= value.abs() {
            (self.sum - sum) + value
        } else {
            (value - sum) + self.sum
        };
        self.sum = sum;
    }

    fn value(self) -> f64 {
        self.sum + self.compensation
    }
}

/// Whether `time` is at or after `start`, an instant within the same-instant tolerance
/// counting as `start` itself.
fn reached(start: f64, time: f64) -> bool {
    time >= start - same_instant_tolerance(start, f64::INFINITY)
}

/// The samples taken so far; a sample is taken when the step from it begins.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrackingMonitor {
    samples: u64,
    e_squares: CompensatedSum,
    e_abs_max: f64,
    u_variation: CompensatedSum,
    last_u: Option<f64>,
}

/// The measures over the samples `t_k >= start` up to now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingMeasures {
    /// `sqrt(sum e_k^2 / n)`; 0 before the first sample.
    pub e_rms: f64,
    pub e_abs_max: f64,
    /// `sum |u_k - u_(k-1)|` over consecutive samples, divided by `now - start`; 0 until
    /// then.
    pub u_variation_per_s: f64,
}

impl TrackingMonitor {
    /// Takes the sample `(e, u)` at `time` if it lies in the window from `start` (a sample
    /// at a running sum's `1.99999999999989` is the one at 2).
    pub fn record(&mut self, start: f64, time: f64, e: f64, u: f64) {
        if !reached(start, time) {
            return;
        }
        self.samples += 1;
        self.e_squares.add(e * e);
        self.e_abs_max = self.e_abs_max.max(e.abs());
        if let Some(last) = self.last_u {
            self.u_variation.add((u - last).abs());
        }
        self.last_u = Some(u);
    }

    /// The measures with the sample at `time` included, which `record` takes only once the
    /// step from it begins: the outputs at a point count that point.
    pub fn measures(&self, start: f64, time: f64, e: f64, u: f64) -> TrackingMeasures {
        let mut with_now = self.clone();
        with_now.record(start, time, e, u);
        let e_rms = if with_now.samples == 0 {
            0.0
        } else {
            libm::sqrt(with_now.e_squares.value() / with_now.samples as f64)
        };
        let u_variation_per_s = if time > start && reached(start, time) {
            with_now.u_variation.value() / (time - start)
        } else {
            0.0
        };
        TrackingMeasures {
            e_rms,
            e_abs_max: with_now.e_abs_max,
            u_variation_per_s,
        }
    }

    /// Whether every number held is finite, as a restored state must be.
    pub fn is_finite(&self) -> bool {
        [
            self.e_squares.sum,
            self.e_squares.compensation,
            self.e_abs_max,
            self.u_variation.sum,
            self.u_variation.compensation,
        ]
        .into_iter()
        .chain(self.last_u)
        .all(f64::is_finite)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_starts_at_the_settle_time_and_counts_the_current_point() {
        let mut monitor = TrackingMonitor::default();
        monitor.record(1.0, 0.5, 10.0, 100.0);
        assert_eq!(monitor, TrackingMonitor::default());
        monitor.record(1.0, 1.0, 3.0, 1.0);
        monitor.record(1.0, 1.5, -4.0, 2.0);
        let measures = monitor.measures(1.0, 2.0, 0.0, -1.0);
        // e: 3, -4, 0; u: 1, 2, -1
        assert_eq!(measures.e_rms, libm::sqrt(25.0 / 3.0));
        assert_eq!(measures.e_abs_max, 4.0);
        assert_eq!(measures.u_variation_per_s, 4.0 / 1.0);
        // asking does not take the sample
        assert_eq!(monitor.samples, 2);
    }

    #[test]
    fn a_sample_a_rounding_before_the_start_is_the_one_at_the_start() {
        // 2000 steps of 1 ms summed one by one
        let summed = (0..2000).fold(0.0, |t: f64, _| t + 1e-3);
        assert!(summed < 2.0);
        let mut monitor = TrackingMonitor::default();
        monitor.record(2.0, summed, 3.0, 1.0);
        assert_eq!(monitor.samples, 1);
        monitor.record(2.0, 1.999, 3.0, 1.0);
        assert_eq!(
            monitor.samples, 1,
            "a millisecond early is before the window"
        );
    }

    #[test]
    fn before_the_window_every_measure_is_zero() {
        let monitor = TrackingMonitor::default();
        let measures = monitor.measures(2.0, 1.0, 5.0, 5.0);
        assert_eq!(
            (
                measures.e_rms,
                measures.e_abs_max,
                measures.u_variation_per_s
            ),
            (0.0, 0.0, 0.0)
        );
    }

    #[test]
    fn the_compensated_sum_keeps_what_a_plain_sum_loses() {
        let mut sum = CompensatedSum::default();
        let mut plain = 0.0;
        for value in [1.0, 1e100, 1.0, -1e100] {
            sum.add(value);
            plain += value;
        }
        assert_eq!(sum.value(), 2.0);
        assert_eq!(plain, 0.0);
    }
}
