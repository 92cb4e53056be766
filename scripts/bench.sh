#!/usr/bin/env bash
# The benchmarks, apart from the tests: the model cores (criterion), the native closed loop
# through the FMI C ABI against the direct loop, scaling and memory, and the Python side.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

package_fmus
ensure_python
python -m smc_cosim.container > /dev/null

step "Model cores (criterion)"
cargo bench --quiet --bench cores
step "Native closed loop, scaling, memory"
cargo bench --quiet --bench closed_loop
step "Python side"
python benches/fmpy_master.py
