"""smc-cosim analyze dwell|pareto|physical|modes|stick-slip|all [--workers N] [--results DIR]
[--seeds N]

Where the observer pays off: the paper's two designs (with the observer, c = 2.5, k_f = 0.25;
without it, c = 2.85, k_f = 5) run as sweeps of ClosedLoop.fmu (smc_cosim.sweep), from the
specifications in scenarios/analysis/, with the controller's tracking measures over t >= 2 s
as the metrics; and, where every signal is needed, as runs of the fmpy master on the two
archives (smc_cosim.master), measured as smc_cosim.metrics does, but for the chattering
index, which counts from t = 2 s here as in the sweeps (metrics' own is over the whole run).

- dwell: the rms error and the chattering index (total variation of u per second) against
  the dwell time, periodic (tau_D) and random (tau_a, 20 seeds per point), from 0.05 s to
  20 s; and the dwell time above which the observer design tracks better, if any.
- pareto: chattering against tracking over the switching gain k_f of the sign law and the
  boundary layer phi of the saturation law, both designs, in the paper's switched scenario;
  the configurations that no other beats on both.
- physical: the physical plant of eq. (1) (plant_model = physical: inertia, viscous and
  Coulomb friction, elasticity and gravity, with errors on I and d), in the paper's periodic
  switching (tau_D = 2 s, 20 s, h = 1 ms), under the paper's two designs and the Pareto
  front's best one (saturation law, k_f = 5, phi = 0.00464, with observer): the modes'
  parameters with units, tracking, chattering and the observer's estimate against the true
  lumped disturbance f of eq. (4) that the physics makes.
- modes: four modes under random switching at the average dwell time of the paper's
  Theorem 1, tau_a = tau_D / (N0 + 2) = 0.5 s with tau_D = 2 s and N0 = 2, both designs over
  --seeds switching signals (default 50), against the same at two modes: the median and
  quartiles of each metric, and whether every run visited every mode.
- stick-slip: the physical plant with stick-slip friction alone under a slow sinusoidal
  torque: theta, theta', the friction torque and the stuck phases, from the plant's log.

Each writes its runs (the sweeps' <spec>.parquet, modes' modes-runs.parquet), a figure and a
Markdown table into results/analysis/<analysis>/."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..locations import RESULTS
from ..sweep.cluster import CLOSED_LOOP, SweepError, connected
from ..sweep.spec import SpecError
from ..values import Parser, positive_count
from . import dwell, modes, pareto, physical, stick_slip
from .shared import run_specs

# analysis -> the sweep specifications it runs; physical and modes run the fmpy master instead,
# for the signals a sweep does not keep (f and f_hat, sigma)
ANALYSES = {
    "dwell": dwell.SPECS,
    "pareto": pareto.SPECS,
    "physical": (),
    "modes": (),
    "stick-slip": (),
}


def main(arguments: list[str]) -> None:
    command = Parser(
        prog="smc-cosim analyze", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    command.add_argument("analysis", choices=(*ANALYSES, "all"))
    command.add_argument("--workers", type=positive_count, metavar="N", help="worker processes (default: one per core)")
    command.add_argument("--results", type=Path, metavar="DIR", help="default results/analysis/")
    command.add_argument(
        "--seeds",
        type=int,
        default=modes.SEEDS,
        metavar="N",
        help=f"switching signals per design and mode count in modes (default {modes.SEEDS})",
    )
    args = command.parse_args(arguments)
    if args.seeds < 1:
        command.error(f"--seeds {args.seeds}: give at least 1")
    if not CLOSED_LOOP.is_file():
        command.error(f"{CLOSED_LOOP} is missing: build the archives with scripts/main.sh")
    chosen = list(ANALYSES) if args.analysis == "all" else [args.analysis]
    try:
        with connected(workers=args.workers) as client:
            for number, analysis in enumerate(chosen, 1):
                output = (args.results or RESULTS / "analysis") / analysis
                output.mkdir(parents=True, exist_ok=True)
                # each analysis says it has begun: the longest take a minute
                print(f"[{number}/{len(chosen)}] {analysis} ...", flush=True)
                if analysis == "physical":
                    lines = physical.physical(output)
                elif analysis == "modes":
                    lines = modes.modes(client, output, args.seeds)
                elif analysis == "stick-slip":
                    lines = stick_slip.stick_slip(output)
                else:
                    tables = run_specs(ANALYSES[analysis], client, output)
                    lines = (dwell.dwell if analysis == "dwell" else pareto.pareto)(tables, output)
                (output / f"{analysis}.md").write_text("\n".join(lines) + "\n")
                print(f"{output}:\n" + "\n".join(lines))
    except (SpecError, SweepError) as error:
        raise SystemExit(f"smc-cosim analyze: {error}") from None
