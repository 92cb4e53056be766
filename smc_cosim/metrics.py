"""The per-scenario metrics written to results/<scenario>/metrics.json."""

from __future__ import annotations

import numpy as np

from .master import Result

METRIC_KEYS = (
    "rms_e_after_2s",
    "max_abs_e_after_2s",
    "u_total_variation_per_s",
    "max_abs_u",
    "rms_f_error_after_2s",
    "steps",
    "wall_seconds",
)


def _rms(values: np.ndarray) -> float | None:
    """None for an empty window (a run that ends before the window starts)."""
    return float(np.sqrt(np.mean(values**2))) if values.size else None


def _max_abs(values: np.ndarray) -> float | None:
    return float(np.max(np.abs(values))) if values.size else None


def metrics(result: Result) -> dict:
    t, e, u = result["time"], result["e"], result["u"]
    late = t >= 2.0
    f_error = result["f"] - result["f_hat"]
    return {
        "rms_e_after_2s": _rms(e[late]),
        "max_abs_e_after_2s": _max_abs(e[late]),
        "u_total_variation_per_s": float(np.sum(np.abs(np.diff(u))) / result.stop),
        "max_abs_u": _max_abs(u),
        "rms_f_error_after_2s": _rms(f_error[late]),
        "steps": int(result.steps),
        "wall_seconds": float(result.wall_seconds),
    }


def diagnostics(result: Result) -> dict:
    """What explains the metrics: the steady error, and how often the sliding condition of
    eq. (12), k_f > |f - f_hat| (f_hat taken as 0 when the law does not use it), fails."""
    t = result["time"]
    gains = result.settings["controller_gains"]
    f_hat_used = result["f_hat"] if gains["use_observer"] else 0.0
    unmatched = np.abs(result["f"] - f_hat_used)
    late = t >= 2.0
    return {
        "max_abs_e_after_10s": _max_abs(result["e"][t >= 10.0]),
        "sliding_condition_failing_after_2s": (
            float(np.mean(unmatched[late] >= gains["k_f"])) if late.any() else None
        ),
        "max_unmatched_disturbance_after_2s": _max_abs(unmatched[late]),
        "switches": int(np.count_nonzero(np.diff(result["sigma"]))),
    }
