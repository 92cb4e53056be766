#!/usr/bin/env bash
# The whole test suite: Rust unit and integration tests (the FMI layer's conformance suite on
# every model, built and packaged; the fmi crate importer on the packaged archives) and the
# Python tests of the archives in every importer and on every platform (the fmi-ls-wasm
# component under Node, and the page in headless Chromium among them), of the example model,
# and of the import graph.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# libclang-dev: bindgen in the fmi crate, in fmi-sim and in the check of the committed FMI
# header bindings (fmi-headers); binutils: nm/objdump for the
# binary checks; libtbb12: the ecos engine; gcc and valgrind: the C host and the leak check;
# wine64: the Windows binaries under a C host built with MinGW-w64 (which the packager
# installs); libxml2, libminizip1, zlib1g and libsundials-cvode6: the prebuilt fmusim;
# qemu-user, libc6-arm64-cross and gcc-aarch64-linux-gnu: the aarch64-linux binaries under a C
# host (qemu-system-arm, for the firmware, comes with build_firmware); chromium and
# chromium-driver: the page (web/) in a real browser, driven by Selenium.
ensure_debian_packages libclang-dev binutils libtbb12 gcc valgrind wine64 \
  libxml2 libminizip1 zlib1g libsundials-cvode6 qemu-user libc6-arm64-cross gcc-aarch64-linux-gnu \
  chromium chromium-driver
ensure_python
ensure_fmi_sim

step "cargo fmt --check (the workspace and the firmware)"
cargo fmt --all -- --check
(cd firmware && cargo fmt -- --check)
step "cargo clippy"
cargo clippy --workspace --all-targets --quiet -- -D warnings
step "ruff check (the Python side, configured in pyproject.toml)"
ruff check --quiet .

package_fmus
package_example
build_firmware
build_web

step "cargo test"
cargo test --workspace --quiet

step "pytest tests/fmpy tests/imports tests/example tests/docs"
python -m pytest -q -n auto --dist loadfile --durations=12 tests/fmpy tests/imports tests/example tests/docs
