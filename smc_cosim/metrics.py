"""The per-scenario metrics written to results/<scenario>/metrics.json: every number the
comparison's summary shows; and the tracking measures of ClosedLoop's monitor, which the
sweeps take as their metrics, computed again from a recorded run."""

from __future__ import annotations

import math

import numpy as np

from .master import Result

METRIC_KEYS = (
    "rms_e_after_2s",
    "max_abs_e_after_2s",
    "max_abs_e_after_10s",
    "u_total_variation_per_s",
    "max_abs_u",
    "rms_f_error_after_2s",
    "sliding_condition_failing_after_2s",
    "max_unmatched_disturbance_after_2s",
    "switches",
    "steps",
    "wall_seconds",
)
# the sweeps' metrics -> the output of ClosedLoop's monitor that computes each, over the
# controller samples from controller.monitor_start on
MONITOR_METRICS = {
    "e_rms": "controller.e_rms",
    "e_abs_max": "controller.e_abs_max",
    "u_variation_per_s": "controller.u_variation_per_s",
}


def _rms(values: np.ndarray) -> float | None:
    """None for an empty window (a run that ends before the window starts)."""
    return float(np.sqrt(np.mean(values**2))) if values.size else None


def _max_abs(values: np.ndarray) -> float | None:
    return float(np.max(np.abs(values))) if values.size else None


def metrics(result: Result) -> dict:
    """Tracking, control effort and the observer's error, and what explains them: the steady
    error, and how often the sliding condition of eq. (12), k_f > |f - f_hat| (f_hat taken as
    0 when the law does not use it), fails. The disturbance's measures need a plant with
    `f` and a controller with `f_hat` (the sliding condition's also `k_f` and
    `use_observer`); with others they are None. The variation of `u` is over the whole run,
    per second of it: the controller's own `u_variation_per_s` counts from its settle time
    only."""
    t, e, u = result["time"], result["e"], result["u"]
    late = t >= 2.0
    controller = result.settings.get("effective", {}).get("controller", {})
    estimated = {"f", "f_hat"} <= result.signals.keys()
    sliding_failing = unmatched_max = None
    if estimated and {"k_f", "use_observer"} <= controller.keys():
        f_hat_used = result["f_hat"] if controller["use_observer"] else 0.0
        unmatched = np.abs(result["f"] - f_hat_used)[late]
        if unmatched.size:
            sliding_failing = float(np.mean(unmatched >= controller["k_f"]))
            unmatched_max = float(np.max(unmatched))
    return {
        "rms_e_after_2s": _rms(e[late]),
        "max_abs_e_after_2s": _max_abs(e[late]),
        "max_abs_e_after_10s": _max_abs(e[t >= 10.0]),
        "u_total_variation_per_s": float(np.sum(np.abs(np.diff(u))) / (t[-1] - t[0])),
        "max_abs_u": _max_abs(u),
        "rms_f_error_after_2s": _rms((result["f"] - result["f_hat"])[late]) if estimated else None,
        "sliding_condition_failing_after_2s": sliding_failing,
        "max_unmatched_disturbance_after_2s": unmatched_max,
        "switches": int(np.count_nonzero(np.diff(result["sigma"]))),
        "steps": int(result.steps),
        "wall_seconds": float(result.wall_seconds),
    }


def reference_metrics(time: np.ndarray, e: np.ndarray, u: np.ndarray, monitor_start: float) -> dict[str, float]:
    """The monitor's metrics from a recorded run, exactly summed: over the samples
    t_k >= monitor_start (within the FMUs' same-instant tolerance), rms and maximum |e|, and
    the total variation of u between consecutive samples of that window per second after
    monitor_start (0 without samples)."""
    # the FMUs' same-instant tolerance (smc-controller's time.rs): a clock summed step by step
    # reaches the start a rounding early
    window = np.asarray(time) >= monitor_start - 1e-10 * max(abs(monitor_start), 1.0)
    e, u = np.asarray(e)[window], np.asarray(u)[window]
    elapsed = float(time[-1]) - monitor_start
    return {
        "e_rms": math.sqrt(math.fsum(x * x for x in e.tolist()) / e.size) if e.size else 0.0,
        "e_abs_max": float(np.max(np.abs(e))) if e.size else 0.0,
        "u_variation_per_s": math.fsum(np.abs(np.diff(u)).tolist()) / elapsed if elapsed > 0 else 0.0,
    }
