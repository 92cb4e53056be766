#!/usr/bin/env bash
# The main job: build the FMUs into dist/ (the plant, the controller and the closed loop of
# both), their FMI 3.0 twins into dist/fmi3/ and the SSP dist/ClosedLoop.ssp, check them with
# fmpy, run the paper's scenarios into results/ and through the FMI 3.0 archives into
# results/fmi3/, run the example sweeps into results/sweeps/ and the analysis of where the
# observer pays off into results/analysis/, and run the controller as Cortex-M firmware in the
# loop under QEMU into results/pil/, and build the page that runs the closed loop in the
# browser from the FMI 3.0 archive's WebAssembly binary into dist/web/.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

ensure_python
package_fmus
for fmu in dist/*.fmu dist/fmi3/*.fmu; do
  step "fmpy validate $fmu"
  fmpy validate "$fmu"
done

step "Paper scenarios through the FMUs (results/)"
python -m smc_cosim

# the same binaries behind the other standard: a metric that differs is a bug in one of them
step "Paper scenarios through the FMI 3.0 FMUs (results/fmi3/), against the FMI 2.0 metrics"
python -m smc_cosim --fmi 3 --expect-metrics results

step "Example sweeps on Dask (results/sweeps/)"
python -m smc_cosim sweep scenarios/monte-carlo.sweep.toml --quiet
python -m smc_cosim sweep scenarios/gain-grid.sweep.toml --quiet

build_firmware
for core in m7 m4f; do
  step "The controller firmware in the loop on the $core (results/pil/$core/), against the FMU loop"
  python -m smc_cosim pil --core "$core" --scenario paper-with-observer
done

step "Where the observer pays off: dwell times and Pareto fronts (results/analysis/)"
python -m smc_cosim analyze all

build_web
step "The page is in dist/web/: serve it with python3 -m http.server --directory dist/web and open http://localhost:8000/"
