"""pareto: chattering against tracking over the switching gain k_f of the sign law and the
boundary layer phi of the saturation law, both designs, in the paper's switched scenario; the
configurations that no other beats on both."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .shared import COLOURS, DESIGNS  # noqa: E402

# the sweeps it runs, of scenarios/analysis/
SPECS = ("pareto-sign", "pareto-saturation")
# rms e (rad) below which a configuration counts as tracking at all
TRACKING = 0.05


# how far above the least chattering the right panel reaches, N.m/s
NEAR_SMOOTH = 0.5


def pareto(tables: dict, output: Path) -> list[str]:
    points = []
    for name, law in (("pareto-sign", "sign"), ("pareto-saturation", "saturation")):
        columns = tables[name]
        for k in range(len(columns["run"])):
            phi = float(columns["controller.phi"][k]) if law == "saturation" else None
            points.append({"design": str(columns["base"][k]), "law": law, "k_f": float(columns["controller.k_f"][k]),
                           "phi": phi, "e_rms": float(columns["e_rms"][k]),
                           "u_variation_per_s": float(columns["u_variation_per_s"][k])})
    for point in points:
        point["front"] = not any(
            other["e_rms"] <= point["e_rms"] and other["u_variation_per_s"] <= point["u_variation_per_s"]
            and (other["e_rms"] < point["e_rms"] or other["u_variation_per_s"] < point["u_variation_per_s"])
            for other in points)
    # the boundary-layer laws' front sits within a few tenths of N.m/s of u's smooth part: a
    # logarithmic axis squeezes it into a vertical line, so it gets a linear panel of its own
    figure, (axes, near) = plt.subplots(1, 2, figsize=(13, 6), width_ratios=[1.35, 1])
    front = sorted((p for p in points if p["front"]), key=lambda p: p["u_variation_per_s"])
    close = min(p["u_variation_per_s"] for p in points) + NEAR_SMOOTH
    markers = {"sign": "o", "saturation": "s"}
    for panel, shown in ((axes, points), (near, [p for p in points if p["u_variation_per_s"] <= close])):
        for design in DESIGNS:
            for law in markers:
                mine = [p for p in shown if p["design"] == design and p["law"] == law]
                panel.scatter([p["u_variation_per_s"] for p in mine], [p["e_rms"] for p in mine], s=18,
                              marker=markers[law], color=COLOURS[design], alpha=0.6,
                              label=f"{DESIGNS[design]}, {law} law")
        on_panel = [p for p in front if p in shown]
        panel.plot([p["u_variation_per_s"] for p in on_panel], [p["e_rms"] for p in on_panel], color="k",
                   linewidth=1, label="not beaten on both (Pareto front)")
        panel.set_yscale("log")
        panel.grid(True, which="both", alpha=0.3)
        panel.set_ylabel("tracking: rms e, t >= 2 s (rad)")
    for design, k_f in (("paper-with-observer", 0.25), ("paper-without-observer", 5.0)):
        paper = next(p for p in points if p["design"] == design and p["law"] == "sign" and p["k_f"] == k_f)
        axes.annotate(f"paper, {DESIGNS[design]}", (paper["u_variation_per_s"], paper["e_rms"]), fontsize=8,
                      xytext=(6, 6), textcoords="offset points")
    axes.axvspan(axes.get_xlim()[0], close, color="0.9", zorder=0, label="the right panel's range")
    axes.set_xscale("log")
    axes.set_xlabel("chattering: total variation of u per second, t >= 2 s (N.m/s)")
    axes.set_title("Chattering against tracking, the paper's switched scenario (tau_D = 2 s)", fontsize=10)
    axes.legend(fontsize=8)
    near.set_xlabel(f"the same, linear: within {NEAR_SMOOTH:g} N.m/s of the least (N.m/s)")
    near.set_title("Near u's smooth part, which alone varies by about 1.25 N.m/s:\n"
                   "the boundary-layer (saturation) laws' front", fontsize=10)
    figure.tight_layout()
    figure.savefig(output / "pareto.png", dpi=110)
    plt.close(figure)
    # the front's far end is runs that do not track at all: the table keeps those that do
    tracking = [p for p in front if p["e_rms"] <= TRACKING]
    lines = [f"The front, {len(front)} configurations, of which these {len(tracking)} keep rms e within "
             f"{TRACKING} rad:", "",
             "| design | law | k_f | phi | rms e (rad) | u variation /s |", "|---|---|---|---|---|---|"]
    for p in sorted(tracking, key=lambda p: p["e_rms"]):
        phi = "-" if p["phi"] is None else f"{p['phi']:g}"
        lines.append(f"| {DESIGNS[p['design']]} | {p['law']} | {p['k_f']:g} | {phi} | {p['e_rms']:.3g} | "
                     f"{p['u_variation_per_s']:.3g} |")
    for design, k_f in (("paper-with-observer", 0.25), ("paper-without-observer", 5.0)):
        paper = next(p for p in points if p["design"] == design and p["law"] == "sign" and p["k_f"] == k_f)
        beaten = sum(p["e_rms"] < paper["e_rms"] and p["u_variation_per_s"] < paper["u_variation_per_s"]
                     for p in points)
        lines += ["", f"The paper's design {DESIGNS[design]} (sign law, k_f = {k_f:g}): rms e "
                      f"{paper['e_rms']:.3g} rad at {paper['u_variation_per_s']:.3g} N.m/s; {beaten} of the "
                      f"{len(points)} configurations beat it on both"]
    return lines
