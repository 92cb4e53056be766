"""PNG figures of a run: the paper's set, plus the comparison of tracking errors on a
logarithmic axis and the disturbance estimate against the true disturbance."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .master import Result  # noqa: E402


def _save(figure, path: Path) -> Path:
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


def _axes(title: str, ylabel: str):
    figure, axes = plt.subplots(figsize=(7.0, 3.2))
    axes.set_title(title)
    axes.set_xlabel("t (s)")
    axes.set_ylabel(ylabel)
    axes.grid(True, alpha=0.3)
    return figure, axes


def scenario_figures(result: Result, title: str, directory: Path) -> list[Path]:
    t = result["time"]
    written = []
    figure, axes = _axes(f"Switching signal - {title}", "sigma")
    axes.step(t, result["sigma"], where="post")
    axes.set_yticks([1, 2])
    written.append(_save(figure, directory / "switching_signal.png"))

    figure, axes = _axes(f"Position tracking - {title}", "rad")
    axes.plot(t, result["r"], label="r = sin t", linewidth=2.0, color="0.7")
    axes.plot(t, result["theta"], label="theta", linewidth=1.0)
    axes.legend(loc="upper right")
    written.append(_save(figure, directory / "tracking.png"))

    figure, axes = _axes(f"Tracking error - {title}", "e = r - theta (rad)")
    axes.plot(t, result["e"], linewidth=0.8)
    written.append(_save(figure, directory / "tracking_error.png"))

    figure, axes = _axes(f"Control input - {title}", "u (N.m)")
    axes.plot(t, result["u"], linewidth=0.5)
    written.append(_save(figure, directory / "control_input.png"))

    figure, axes = _axes(f"Disturbance and its estimate - {title}", "rad/s2")
    axes.plot(t, result["f"], label="f (active mode)", linewidth=2.0, color="0.7")
    axes.plot(t, result["f_hat"], label="f_hat", linewidth=0.8)
    axes.set_ylim(min(result["f"].min(), 0.0) - 0.5, result["f"].max() + 1.0)
    axes.legend(loc="upper right")
    written.append(_save(figure, directory / "disturbance_estimate.png"))
    return written


def compare_errors(results: dict[str, Result], path: Path) -> Path:
    figure, axes = _axes("Tracking error |e|, logarithmic", "|e| (rad)")
    for name, result in results.items():
        magnitude = np.maximum(np.abs(result["e"]), 1e-12)
        axes.semilogy(result["time"], magnitude, label=name, linewidth=0.6)
    axes.set_ylim(1e-9, 2.0)
    axes.legend(loc="lower right", fontsize=7)
    return _save(figure, path)
