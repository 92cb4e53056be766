#!/usr/bin/env bash
# The main job: build both FMUs into dist/, check them with fmpy, run the paper's scenarios
# into results/ and build the closed-loop container dist/ClosedLoop.fmu and the SSP
# dist/ClosedLoop.ssp.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

package_fmus
ensure_python
for fmu in dist/SwitchedManipulator.fmu dist/SmcDoController.fmu; do
  step "fmpy validate $fmu"
  fmpy validate "$fmu"
done

step "Paper scenarios through the FMUs (results/)"
python -m smc_cosim

step "Closed-loop container FMU and SSP (dist/ClosedLoop.fmu, dist/ClosedLoop.ssp)"
python -m smc_cosim.container
fmpy validate dist/ClosedLoop.fmu
python -m smc_cosim.ssp
