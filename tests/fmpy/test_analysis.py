"""`smc-cosim analyze`: where the observer pays off, from sweeps of ClosedLoop.fmu."""

import numpy as np
import pyarrow.parquet as pq
import pytest

from smc_cosim import analysis


def test_the_crossover_is_where_the_observer_stays_better_up_the_grid():
    def designs(with_observer, without):
        grid = np.arange(len(with_observer), dtype=float)
        return {"paper-with-observer": (grid, {"e_rms": np.array([with_observer])}),
                "paper-without-observer": (grid, {"e_rms": np.array([without])})}

    assert analysis.crossover(designs([3, 1, 3, 1, 1], [2, 2, 2, 2, 2])) == 3.0
    assert analysis.crossover(designs([1, 1, 1], [2, 2, 2])) == 0.0
    assert analysis.crossover(designs([1, 1, 3], [2, 2, 2])) is None


@pytest.fixture(scope="module")
def analysed(tmp_path_factory):
    results = tmp_path_factory.mktemp("analysis")
    analysis.main(["all", "--workers", "2", "--results", str(results)])
    return results


def test_the_dwell_analysis_writes_its_runs_figure_and_table(analysed):
    folder = analysed / "dwell"
    assert (folder / "dwell.png").stat().st_size > 10_000
    runs = pq.read_table(folder / "dwell-random.parquet")
    # two designs, 17 average dwell times, 20 seeds each, every run done
    assert runs.num_rows == 2 * 17 * 20 and set(runs.column("status").to_pylist()) == {"ok"}
    table = (folder / "dwell.md").read_text()
    assert "| periodic switching | with observer |" in table and "random switching: the design" in table


def test_the_pareto_front_holds_exactly_the_configurations_no_other_beats_on_both(analysed):
    folder = analysed / "pareto"
    points = []
    for name in ("pareto-sign", "pareto-saturation"):
        runs = pq.read_table(folder / f"{name}.parquet").to_pydict()
        points += list(zip(runs["e_rms"], runs["u_variation_per_s"], strict=True))
    # configurations with equal metrics do not beat each other: each is on the front
    front = [p for p in points if not any(q[0] <= p[0] and q[1] <= p[1] and q != p for q in points)]
    table = (folder / "pareto.md").read_text()
    assert f"The front, {len(front)} configurations" in table
    # the table's rows are the front's tracking configurations, by their metrics
    rows = [line.split("|") for line in table.splitlines() if line.startswith("| with") or line.startswith("| without")]
    listed = {(float(row[5]), float(row[6])) for row in rows}
    tracked = {(float(f"{e:.3g}"), float(f"{v:.3g}")) for e, v in front if e <= analysis.TRACKING}
    assert listed == tracked
