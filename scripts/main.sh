#!/usr/bin/env bash
# The main job: build the FMUs into dist/ (the plant, the controller and the closed loop of
# both), check them with fmpy, run the paper's scenarios into results/ and build the SSP
# dist/ClosedLoop.ssp.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

ensure_python
package_fmus
for fmu in dist/SwitchedManipulator.fmu dist/SmcDoController.fmu dist/ClosedLoop.fmu; do
  step "fmpy validate $fmu"
  fmpy validate "$fmu"
done

step "Paper scenarios through the FMUs (results/)"
python -m smc_cosim

step "Closed-loop SSP (dist/ClosedLoop.ssp)"
python -m smc_cosim.ssp
