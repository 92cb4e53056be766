#!/usr/bin/env bash
# The main job: build both FMUs into dist/ and check them with fmpy.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

package_fmus
ensure_python
for fmu in dist/SwitchedManipulator.fmu dist/SmcDoController.fmu; do
  step "fmpy validate $fmu"
  fmpy validate "$fmu"
done
