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


def metrics(result: Result) -> dict:
    t, e, u = result["time"], result["e"], result["u"]
    late = t >= 2.0
    f_error = result["f"] - result["f_hat"]
    return {
        "rms_e_after_2s": float(np.sqrt(np.mean(e[late] ** 2))),
        "max_abs_e_after_2s": float(np.max(np.abs(e[late]))),
        "u_total_variation_per_s": float(np.sum(np.abs(np.diff(u))) / result.stop),
        "max_abs_u": float(np.max(np.abs(u))),
        "rms_f_error_after_2s": float(np.sqrt(np.mean(f_error[late] ** 2))),
        "steps": int(result.steps),
        "wall_seconds": float(result.wall_seconds),
    }
