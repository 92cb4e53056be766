"""`smc-cosim analyze`: where the observer pays off, from sweeps of ClosedLoop.fmu."""

import numpy as np
import pyarrow.parquet as pq
import pytest

from smc_cosim.analysis import cli, dwell, modes, pareto
from smc_cosim.analysis.shared import DESIGNS


def test_the_crossover_is_where_the_observer_stays_better_up_the_grid():
    def designs(with_observer, without):
        grid = np.arange(len(with_observer), dtype=float)
        return {
            "paper-with-observer": (grid, {"e_rms": np.array([with_observer])}),
            "paper-without-observer": (grid, {"e_rms": np.array([without])}),
        }

    assert dwell.crossover(designs([3, 1, 3, 1, 1], [2, 2, 2, 2, 2])) == 3.0
    assert dwell.crossover(designs([1, 1, 1], [2, 2, 2])) == 0.0
    assert dwell.crossover(designs([1, 1, 3], [2, 2, 2])) is None


@pytest.fixture(scope="module")
def analysed(tmp_path_factory):
    results = tmp_path_factory.mktemp("analysis")
    cli.main(["all", "--workers", "2", "--results", str(results)])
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
    tracked = {(float(f"{e:.3g}"), float(f"{v:.3g}")) for e, v in front if e <= pareto.TRACKING}
    assert listed == tracked


# --- physical and modes: every number recomputed from runs of the master made here ----------


def table_rows(text: str, header: str) -> list[list[str]]:
    """The cells of the Markdown table whose header row starts with `header`."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(header))
    rows = []
    for line in lines[start + 2 :]:
        if not line.startswith("|"):
            break
        rows.append([cell.strip() for cell in line.strip("|").split("|")])
    return rows


def close(cell: str, value: float) -> bool:
    """A table's number, written to 3 significant digits, against the value it stands for."""
    return float(cell) == pytest.approx(value, rel=6e-3, abs=1e-300)


def test_the_average_dwell_excess_is_the_worst_interval_of_the_switches():
    def brute_force(times, tau_a):
        return max(
            ((j - i + 1) - (times[j] - times[i]) / tau_a for i in range(len(times)) for j in range(i, len(times))),
            default=0.0,
        )

    rng = np.random.default_rng(3)
    for _ in range(20):
        times = np.sort(rng.uniform(0, 20, rng.integers(0, 40)))
        assert modes.dwell_excess(times, 0.5) == pytest.approx(brute_force(times, 0.5), abs=1e-12)
    assert modes.dwell_excess(np.array([1.0, 1.0, 1.0]), 0.5) == pytest.approx(3.0)


def test_the_physical_table_holds_the_description_s_parameters_and_the_runs_measures(analysed):
    from fmpy import read_model_description

    from smc_cosim import master, scenarios

    folder = analysed / "physical"
    assert (folder / "physical_plant.png").stat().st_size > 50_000
    text = (folder / "physical.md").read_text()
    # the parameters, against the plant archive's own description
    described = {v.name: v for v in read_model_description(str(master.archive("SwitchedManipulator"))).modelVariables}
    rows = {row[0]: row for row in table_rows(text, "| parameter |")}
    for stem in ("I", "dI", "d", "dd", "delta0", "m", "l", "F_v", "F_c"):
        name = stem + "_" if stem == "delta0" else stem
        for mode in (1, 2):
            variable = described[f"{name}{mode}"]
            assert rows[stem][1] == variable.unit and close(rows[stem][1 + mode], float(variable.start))
    # the paper's nominal a = 1/I = 6, 8 and b = d/I = 12, 15
    for mode, (a, b) in enumerate(((6, 12), (8, 15)), start=1):
        assert close(rows["a = 1/I"][1 + mode], a) and close(rows["b = d/I"][1 + mode], b)
    # the designs, run again here: the paper's two and the Pareto front's best
    paper = scenarios.load()
    designs = [
        ("paper-with-observer", {}),
        ("paper-without-observer", {}),
        ("paper-with-observer", {"reaching_law": 2, "k_f": 5.0, "phi": 0.00464}),
    ]
    measured = table_rows(text, "| design |")
    assert len(measured) == len(designs)
    for (base, changes), row in zip(designs, measured, strict=True):
        scenario = paper[base]
        result = master.run({**scenario.plant, "plant_model": 2}, {**scenario.controller, **changes})
        t, e, u = result["time"], result["e"], result["u"]
        late, settled = t >= 2.0, t >= 10.0
        controller = result.settings["effective"]["controller"]
        fed_back = result["f_hat"] if controller["use_observer"] else 0.0
        expected = [
            np.sqrt(np.mean(e[late] ** 2)),
            np.max(np.abs(e[settled])),
            np.sum(np.abs(np.diff(u[late]))) / (t[-1] - 2.0),
            np.sqrt(np.mean((result["f_hat"] - result["f"])[late] ** 2)),
            np.mean(np.abs(result["f"] - fed_back)[late] >= controller["k_f"]),
            np.max(np.abs(u)),
        ]
        assert all(close(cell, value) for cell, value in zip(row[1:], expected, strict=True)), (row, expected)
    # the observer matters on the physics: the Pareto best tracks, the paper's sign laws do not
    assert float(measured[2][1]) < 0.01 < float(measured[0][1]) < float(measured[1][1])


def check_modes(folder, seeds: int) -> None:
    """The modes table against the runs of every seed, each made again here."""
    from smc_cosim import master, scenarios

    runs = pq.read_table(folder / "modes-runs.parquet").to_pylist()
    assert len(runs) == 2 * 2 * seeds
    paper = scenarios.load()
    tau_a = paper["paper-with-observer"].plant["tau_D"] / (2 + 2)
    assert tau_a == 0.5
    text = (folder / "modes.md").read_text()
    assert "tau_a = tau_D / (N0 + 2) = 2 / (2 + 2) = 0.5 s" in text
    rows = {(int(row[0]), row[1]): row for row in table_rows(text, "| modes |")}
    names = {"paper-with-observer": "with observer", "paper-without-observer": "without observer"}
    for n_modes in (2, 4):
        for base, name in names.items():
            mine = sorted((r for r in runs if r["n_modes"] == n_modes and r["base"] == base), key=lambda r: r["seed"])
            assert [r["seed"] for r in mine] == list(range(1, seeds + 1))
            measured = {"e_rms": [], "e_10": [], "variation": []}
            for row in mine:
                scenario = paper[base]
                result = master.run(
                    {"switching_law": 2, "tau_a": tau_a, "N0": 2, "seed": row["seed"], "n_modes": n_modes},
                    {**scenario.controller, "n_modes": n_modes},
                )
                t, e, u, sigma = result["time"], result["e"], result["u"], result["sigma"]
                # every mode visited, by the recorded switching signal itself
                assert set(np.unique(sigma)) == set(range(1, n_modes + 1)) and row["modes_visited"] == n_modes
                late = t >= 2.0
                measured["e_rms"].append(np.sqrt(np.mean(e[late] ** 2)))
                measured["e_10"].append(np.max(np.abs(e[t >= 10.0])))
                measured["variation"].append(np.sum(np.abs(np.diff(u[late]))) / (t[-1] - 2.0))
                for key, column in (
                    ("e_rms", "e_rms"),
                    ("e_10", "e_abs_max_after_10s"),
                    ("variation", "u_variation_per_s"),
                ):
                    assert row[column] == pytest.approx(measured[key][-1], rel=1e-9)
                # and inside the average-dwell-time class with N0 = 2
                assert modes.dwell_excess(t[1:][np.diff(sigma) != 0], tau_a) <= 2 + 1e-9
            cells = rows[n_modes, name]
            for cell, key in zip(cells[2:5], ("e_rms", "e_10", "variation"), strict=True):
                median, low, high = (float(x) for x in cell.replace("[", "").replace("]", "").replace(",", "").split())
                q1, q2, q3 = np.percentile(measured[key], [25, 50, 75])
                assert close(str(median), q2) and close(str(low), q1) and close(str(high), q3), (cell, key)
            assert cells[6] == f"{seeds} of {seeds}"
    assert f"Of the {2 * seeds} runs with 4 modes, {2 * seeds} visited all 4" in text
    assert (folder / "modes.png").stat().st_size > 50_000


def test_the_modes_table_is_the_quartiles_of_its_runs_each_of_which_visited_every_mode(tmp_path):
    cli.main(["modes", "--seeds", "4", "--workers", "2", "--results", str(tmp_path)])
    check_modes(tmp_path / "modes", 4)


def test_the_full_modes_analysis_ran_every_seed_and_visited_every_mode(analysed):
    runs = pq.read_table(analysed / "modes" / "modes-runs.parquet").to_pylist()
    assert len(runs) == 2 * 2 * modes.SEEDS
    assert all(r["modes_visited"] == r["n_modes"] for r in runs)
    assert max(r["dwell_excess"] for r in runs) <= 2 + 1e-9
    text = (analysed / "modes" / "modes.md").read_text()
    for (n_modes, design), row in {(int(r[0]), r[1]): r for r in table_rows(text, "| modes |")}.items():
        base = next(b for b, name in DESIGNS.items() if name == design)
        mine = [r["e_rms"] for r in runs if r["n_modes"] == n_modes and r["base"] == base]
        assert close(row[2].split()[0], float(np.median(mine)))


def test_the_stick_slip_analysis_draws_the_phases_the_plant_logged(analysed):
    folder = analysed / "stick-slip"
    assert (folder / "stick_slip.png").stat().st_size > 10_000
    rows = [line.split("|")[1:4] for line in (folder / "stick-slip.md").read_text().splitlines()[2:]]
    kinds = [kind.strip() for kind, _, _ in rows]
    # held at the start and three times more, each stuck phase between two slides
    assert kinds.count("stuck") == 4
    assert all((a == "stuck") != (b == "stuck") for a, b in zip(kinds, kinds[1:], strict=False))
    # contiguous: each phase starts where the one before ended
    assert all(float(end) == float(start) for (_, _, end), (_, start, _) in zip(rows, rows[1:], strict=False))
