//! How close two instants must be to count as the same one: the plant's switching instants
//! and the controller's settle time for its tracking measures use the one tolerance, so that
//! a master whose clock is a running sum (`t += h`, as the FMU Compliance Checker's) sees
//! both act at the same sample.

/// Communication points computed by a master as `t0 + k h` or as a running sum differ from
/// the exact instant by floating-point noise that grows with `|t|`; anything within this
/// distance is treated as the same instant. It never exceeds a thousandth of the step, so
/// genuinely different instants inside a step are never merged.
pub fn same_instant_tolerance(t: f64, step: f64) -> f64 {
    (1e-10 * t.abs().max(1.0)).min(1e-3 * step.abs())
}
