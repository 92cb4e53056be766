#!/usr/bin/env bash
# The benchmarks, apart from the tests: the model cores (criterion), the native closed loop
# through the FMI C ABI against the direct loop (times, and instructions counted by
# callgrind), scaling and memory, the Python side, the sweeps on Dask and the WebAssembly
# component against the native binary.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# valgrind: the instruction counts of the native loops
ensure_debian_packages valgrind
ensure_python
package_fmus
step "The PythonFMU peer (dist/peer/SmcDoControllerPeer.fmu)"
mkdir -p dist/peer
pythonfmu build -f benches/peer/SmcDoControllerPeer.py -d dist/peer
# the peer's binary embeds Python: a native host loads libpython first, and the peer's
# script imports numpy and scipy from the virtual environment
SMC_LIBPYTHON="$(python -c 'import os, sysconfig; print(os.path.join(sysconfig.get_config_var("LIBDIR"), sysconfig.get_config_var("LDLIBRARY")))')"
PYTHONPATH="$(python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
export SMC_LIBPYTHON PYTHONPATH

step "Model cores (criterion)"
cargo bench --quiet --bench cores
step "Native closed loop, scaling, memory"
cargo bench --quiet --bench closed_loop
step "Instructions per step of the native loops (callgrind)"
bash benches/instructions.sh
step "Python side"
python -m benches.fmpy_master
step "The physical plant against the lumped one"
python -m benches.plant_models
step "ClosedLoop.fmu as Model Exchange under fmpy against co-simulation"
python -m benches.model_exchange
step "Sweeps on Dask: throughput with 1 and 2 workers, batch and per-task costs"
python -m benches.sweep
ensure_node_packages
step "The fmi-ls-wasm component in V8 against the native binary"
python -m benches.component
