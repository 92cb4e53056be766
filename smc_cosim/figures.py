"""PNG figures of a run, mapped to the paper's Figs. 1-7, plus the disturbance estimate against
the true disturbance and the comparison of tracking errors on a logarithmic axis.

Every time plot shades the intervals in which a mode other than 1 is active, so that each
transient can be read against the switch that caused it."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from .master import Result  # noqa: E402

# what a heading says of the observer, as the paper's captions do, where it differs from
# "with/without disturbance observer"
OBSERVER_NOTES = {"switching_signal": ("", ""), "disturbance_estimate": ("", " (the estimate is not fed back)")}
# light enough that thin lines stay legible on top; mode 1 is left unshaded
MODE_COLOURS = ("#fbd9a8", "#c9e7c3", "#d9d2ee", "#f5c6c6", "#c8e2f0")
SMALL = 8
# long against the chattering period, short against the reference and the dwell times
MEAN_WINDOW = 0.05
# chattering, as the rms of u about its running mean against u's whole range, worth a mean curve
CHATTER = 0.02
# dense dots and dashes: sparse dotted lines vanish on a log axis full of dips
COMPARE_STYLES = ("-", (0, (4, 1.5)), (0, (1, 1)), (0, (5, 1.5, 1, 1.5)))


def _number(x: float) -> str:
    return f"{x:.4g}"


def _reference_label(controller: dict) -> str:
    """r's formula from the parameters in force, or just "r" when they are not known or the
    reference comes from outside the controller."""
    amplitude, frequency = controller.get("r_amplitude"), controller.get("r_frequency")
    if amplitude is None or frequency is None or not controller.get("internal_reference", True):
        return "r"
    if amplitude == 0:
        return "r = 0"
    phase = controller.get("r_phase", 0.0)
    argument = "t" if frequency == 1 else f"{_number(frequency)}t"
    if phase:
        argument += f" {'+' if phase > 0 else '−'} {_number(abs(phase))}"
    factor = {1: "", -1: "−"}.get(amplitude, f"{_number(amplitude)} ")
    return f"r = {factor}sin({argument})"


def _parameters(result: Result) -> dict:
    """The controller's parameters in force; a run rebuilt from a time series has none."""
    return result.settings.get("effective", {}).get("controller", {})


def _heading(stem: str, what: str, result: Result, paper_figures: dict | None) -> str:
    observer = _parameters(result).get("use_observer")
    if observer is not None:
        with_observer, without = OBSERVER_NOTES.get(
            stem, (" with disturbance observer", " without disturbance observer")
        )
        what += with_observer if observer else without
    number = (paper_figures or {}).get(stem)
    return f"Fig. {number} (paper): {what}" if number is not None else what


def _subtitle(title: str, result: Result) -> str:
    controller = _parameters(result)
    gains = ", ".join(f"{name} = {_number(controller[name])}" for name in ("c", "k_f") if name in controller)
    return f"{title}  ({gains})" if gains else title


def _mode_spans(t: np.ndarray, sigma: np.ndarray) -> dict[int, list[tuple[float, float]]]:
    """Each mode's intervals [start, end), from the runs of sigma: the mode recorded at t_k
    holds until t_(k+1)."""
    changes = np.flatnonzero(np.diff(sigma)) + 1
    starts = np.r_[0, changes]
    ends = np.r_[changes, len(t) - 1]
    spans: dict[int, list[tuple[float, float]]] = {}
    for start, end in zip(starts, ends, strict=True):
        spans.setdefault(int(round(sigma[start])), []).append((t[start], t[end]))
    return spans


def _shade(axes, spans: dict) -> list[Patch]:
    """One collection per mode, however many switches, spanning the axes' full height."""
    handles = []
    for index, mode in enumerate(sorted(m for m in spans if m != 1)):
        colour = MODE_COLOURS[index % len(MODE_COLOURS)]
        rectangles = [[(a, 0), (a, 1), (b, 1), (b, 0)] for a, b in spans[mode]]
        axes.add_collection(
            PolyCollection(
                rectangles, transform=axes.get_xaxis_transform(), facecolor=colour, edgecolor="none", zorder=0
            ),
            autolim=False,
        )
        handles.append(Patch(facecolor=colour, label=f"shaded: mode {mode}"))
    return handles


def _time_figure(result: Result, heading: str, subtitle: str, rows: int = 1, height_ratios=None):
    """A figure of `rows` time axes sharing t, each shaded by mode."""
    figure, axes = plt.subplots(
        rows,
        1,
        sharex=True,
        squeeze=False,
        figsize=(7.5, 3.6 + 1.6 * (rows - 1)),
        layout="constrained",
        gridspec_kw={"height_ratios": height_ratios},
    )
    axes = list(axes[:, 0])
    t = result["time"]
    spans = _mode_spans(t, result["sigma"])
    for each in axes:
        shading = _shade(each, spans)
        each.grid(True, alpha=0.3)
        each.set_xlim(t[0], t[-1])
    axes[-1].set_xlabel("t (s)")
    figure.suptitle(heading)
    axes[0].set_title(subtitle, fontsize=SMALL, color="0.35")
    return figure, axes, shading


def _save(figure, path: Path, handles: list, columns: int | None = None) -> Path:
    # below the axes, where it cannot cover a curve
    legend = figure.legend(
        handles=handles, loc="outside lower center", ncols=columns or len(handles), fontsize=SMALL, frameon=False
    )
    # the thin lines that keep chattering readable would be invisible as legend keys
    for line in legend.get_lines():
        line.set_linewidth(max(line.get_linewidth(), 1.5))
        line.set_alpha(1.0)
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def _log_floor(magnitude: np.ndarray) -> float:
    """A lower limit that keeps the steady state in view without zooming into the isolated
    near-zero dips where e changes sign."""
    positive = magnitude[magnitude > 0]
    if positive.size == 0:
        return 1e-12
    return 10.0 ** np.floor(np.log10(max(np.percentile(positive, 1), positive.max() * 1e-9)))


def scenario_figures(result: Result, title: str, directory: Path, paper_figures: dict | None = None) -> list[Path]:
    """The scenario's figures in `directory`; `paper_figures` maps a file stem to the number of
    the paper's figure it reproduces, which its heading then names."""
    t = result["time"]
    subtitle = _subtitle(title, result)

    def start(stem: str, what: str, rows: int = 1, height_ratios=None):
        return _time_figure(result, _heading(stem, what, result, paper_figures), subtitle, rows, height_ratios)

    written = []
    figure, (axes,), shading = start("switching_signal", "Switching signal")
    axes.step(t, result["sigma"], where="post", linewidth=1.0, color="C0", label=r"$\sigma(t)$")
    modes = np.unique(np.round(result["sigma"])).astype(int)
    axes.set_yticks(modes)
    axes.set_ylim(modes.min() - 0.3, modes.max() + 0.3)
    axes.set_ylabel(r"mode $\sigma$")
    written.append(_save(figure, directory / "switching_signal.png", axes.get_legend_handles_labels()[0] + shading))

    figure, (axes,), shading = start("tracking", "Position tracking")
    axes.plot(t, result["r"], label=_reference_label(_parameters(result)), linewidth=2.5, color="0.65")
    axes.plot(t, result["theta"], label=r"$\theta$", linewidth=1.0, color="C0")
    axes.set_ylabel(r"$\theta$, r (rad)")
    written.append(_save(figure, directory / "tracking.png", axes.get_legend_handles_labels()[0] + shading))

    # the linear panel is the paper's view; the logarithmic one shows the steady state it hides
    figure, (linear, logarithmic), shading = start("tracking_error", "Position tracking error", 2)
    e = result["e"]
    linear.plot(t, e, linewidth=0.8, color="C3", label=r"$e = r - \theta$")
    linear.axhline(0.0, color="0.3", linewidth=0.5)
    linear.set_ylabel("e (rad)")
    magnitude = np.abs(e)
    logarithmic.semilogy(t, np.where(magnitude > 0, magnitude, np.nan), linewidth=0.6, color="C3")
    logarithmic.set_ylim(bottom=_log_floor(magnitude))
    logarithmic.set_ylabel("|e| (rad), log")
    written.append(_save(figure, directory / "tracking_error.png", linear.get_legend_handles_labels()[0] + shading))

    # under chattering u fills a band: a thin, translucent line keeps the band's envelope and
    # the shading readable, and the running mean shows what the plant effectively receives
    figure, (axes,), shading = start("control_input", "Control input")
    u = result["u"]
    axes.plot(t, u, linewidth=0.3, color="C0", alpha=0.6, label="u")
    window = max(1, int(round(MEAN_WINDOW / result.settings.get("step", t[1] - t[0]))))
    if 1 < window < len(u):
        mean = np.convolve(u, np.ones(window) / window, mode="valid")
        centred = slice(window // 2, window // 2 + len(mean))
        # without chattering the mean would only hide u
        if np.sqrt(np.mean((u[centred] - mean) ** 2)) > CHATTER * np.ptp(u):
            axes.plot(
                t[centred], mean, linewidth=1.0, color="C1", label=f"u, mean over {_number(MEAN_WINDOW * 1e3)} ms"
            )
    axes.set_ylabel("u (N·m)")
    written.append(_save(figure, directory / "control_input.png", axes.get_legend_handles_labels()[0] + shading))

    written.append(_disturbance(result, start, directory / "disturbance_estimate.png"))
    return written


def _disturbance(result: Result, start, path: Path) -> Path:
    """f and its estimate; when the estimate's transient leaves f's range, a full-range panel
    on top and the main panel zoomed on f, so that neither the peak nor the tracking is lost."""
    t, f, f_hat = result["time"], result["f"], result["f_hat"]
    margin = 0.25 * max(f.max() - f.min(), 0.1 * max(abs(f.max()), 1.0))
    zoom = (f.min() - margin, f.max() + margin)
    zoomed = f_hat.min() < zoom[0] or f_hat.max() > zoom[1]
    figure, axes, shading = start(
        "disturbance_estimate", "Disturbance and its estimate", 2 if zoomed else 1, [1, 2] if zoomed else None
    )
    for each, scale in zip(axes, ("full range", "zoomed on f") if zoomed else ("",), strict=True):
        each.plot(t, f, label="f (active mode)", linewidth=2.5, color="0.65")
        each.plot(t, f_hat, label=r"$\hat f$", linewidth=0.8, color="C2")
        each.set_ylabel(f"{scale}\n(rad/s$^2$)" if scale else r"rad/s$^2$")
    if zoomed:
        axes[1].set_ylim(*zoom)
    if f_hat.max() > zoom[1]:
        # a start-up peak sits against the left spine, where a bare line is easily missed
        peak = int(np.argmax(f_hat))
        axes[0].annotate(
            rf"$\hat f$ peaks at {_number(f_hat[peak])}, t = {_number(t[peak])} s",
            (t[peak], f_hat[peak]),
            xytext=(14, -6),
            textcoords="offset points",
            va="top",
            fontsize=SMALL,
            arrowprops={"arrowstyle": "->", "linewidth": 0.6},
        )
    return _save(figure, path, axes[0].get_legend_handles_labels()[0] + shading)


def compare_errors(results: dict[str, Result], path: Path) -> Path:
    """|e| of several runs on one logarithmic axis: the largest errors are drawn first so that
    smaller ones stay on top, and line styles and transparency keep overlapping runs apart."""
    figure, axes = plt.subplots(figsize=(7.5, 4.2 + 0.18 * len(results)), layout="constrained")
    # colour and style follow the order given, so that a run looks the same in every comparison
    looks = {name: (f"C{i % 10}", COMPARE_STYLES[i % len(COMPARE_STYLES)]) for i, name in enumerate(results)}
    floors, lines = [], {}
    for name, result in sorted(results.items(), key=lambda item: -np.median(np.abs(item[1]["e"]))):
        magnitude = np.abs(result["e"])
        floors.append(_log_floor(magnitude))
        colour, style = looks[name]
        (lines[name],) = axes.semilogy(
            result["time"],
            np.where(magnitude > 0, magnitude, np.nan),
            label=name,
            linewidth=1.0,
            linestyle=style,
            alpha=0.8,
            color=colour,
        )
    axes.set_xlim(min(r["time"][0] for r in results.values()), max(r["time"][-1] for r in results.values()))
    axes.set_ylim(bottom=min(floors, default=1e-12))
    axes.set_title("Tracking error |e| of each run, logarithmic")
    axes.set_xlabel("t (s)")
    axes.set_ylabel("|e| (rad)")
    axes.grid(True, which="both", alpha=0.2)
    # the legend lists the runs in the order given, not the drawing order
    return _save(figure, path, [lines[name] for name in results], min(3, len(results)))
