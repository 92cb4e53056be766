# Shared set-up for scripts/main.sh and scripts/test.sh: each installs what it needs by itself.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

# each step with the time since the script started, so that a slow one stands out
step() { printf '\n== [%dm%02ds] %s\n' $((SECONDS / 60)) $((SECONDS % 60)) "$*"; }

# Debian packages, installed only when missing (apt-get update runs at most once).
ensure_debian_packages() {
  local missing=()
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    step "apt-get install ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
  fi
}

# .venv with the pinned requirements; reinstalled when requirements.txt changes.
ensure_python() {
  local stamp=".venv/.requirements.sha256"
  local want
  want="$(sha256sum requirements.txt | cut -d' ' -f1)"
  if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    step "Python venv (.venv) with requirements.txt"
    python3 -m venv .venv
    .venv/bin/python -m pip install -q --upgrade pip
    .venv/bin/python -m pip install -q -r requirements.txt
    echo "$want" > "$stamp"
  fi
  export PATH="$ROOT/.venv/bin:$PATH"
}

# The cross-building toolchains of fmu-package/src/platforms.rs: MinGW-w64 (the Windows
# linker), Debian's rustc-web with its standard library's sources (std for Windows and
# macOS; rust-web-llvm brings the rust-objcopy it strips Apple binaries with) and LLVM 22
# (llvm-lipo for the universal macOS binary), and lld-22, which the rust-lld of rust-web-llvm
# links to: it links the WebAssembly library and the firmware. cargo-zigbuild and zig come
# with the venv.
ensure_cross_toolchains() {
  ensure_debian_packages gcc-mingw-w64-x86-64-win32 rustc-web rust-web-src rust-web-llvm llvm-22 lld-22
  local compiler sources
  compiler="$(dpkg-query -W -f='${Version}' rustc-web)"
  sources="$(dpkg-query -W -f='${Version}' rust-web-src)"
  if [ "$compiler" != "$sources" ]; then
    echo "rustc-web $compiler and rust-web-src $sources differ: -Zbuild-std needs one version" >&2
    exit 1
  fi
}

# Every platform's binary into every archive, and the SSP; needs ensure_python first (zig,
# cargo-zigbuild); jco, from the npm packages, makes the WebAssembly component.
package_fmus() {
  ensure_cross_toolchains
  ensure_node_packages
  step "Build and package the FMUs for linux64, aarch64-linux (FMI 3.0), win64, darwin64 and wasm32-wasip2 (FMI 3.0), and the SSP (dist/)"
  cargo run --quiet --release -p fmu-package
}

# The controller firmware (firmware/) for the Cortex-M7 and the Cortex-M4F, into dist/firmware/,
# with Debian's toolchain: rustc-web builds `core` from rust-web-src for the bare-metal target,
# and its rust-lld (a link to lld-22, which rust-web-llvm does not pull in) links. Debian's
# qemu-system-arm runs it (smc_cosim.pil).
build_firmware() {
  ensure_cross_toolchains
  ensure_debian_packages qemu-system-arm
  step "Build the controller firmware for the Cortex-M7 and the Cortex-M4F (dist/firmware/)"
  mkdir -p dist/firmware
  local core cpu
  for core in m7:cortex-m7 m4f:cortex-m4; do
    cpu="${core#*:}"
    core="${core%%:*}"
    (cd firmware && RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 /usr/bin/cargo build --quiet --release --locked \
      --target-dir "target/$core" --config "target.thumbv7em-none-eabihf.rustflags=[\"-Ctarget-cpu=$cpu\"]")
    cp "firmware/target/$core/thumbv7em-none-eabihf/release/smc-firmware" "dist/firmware/smc-firmware-$core.elf"
  done
}

# The example model of the FMI layer, the first-order lag, packaged by the same packager.
package_example() {
  step "Package the example model, the first-order lag (target/examples/)"
  cargo run --quiet --release -p fmu-package -- --crate fmi-cosim/tests/first-order-lag \
    --out target/examples --platform linux64
}

# fmi-sim, the fmi crate's command-line simulator (tests/fmpy/importers/test_fmi_sim.py), built from
# source into target/tools once; later runs find it there at once. A debug build without
# debug info: about 70 s here, where the release build takes 3.5 min more (mostly arrow) for
# a tool that runs the 20,000 steps in 0.25 s either way. Needs libclang-dev and gcc.
FMI_SIM_VERSION=0.7.0
ensure_fmi_sim() {
  step "fmi-sim $FMI_SIM_VERSION (target/tools)"
  cargo install --quiet --locked --debug --config profile.dev.debug=false \
    --version "$FMI_SIM_VERSION" --root "$ROOT/target/tools" fmi-sim
  export SMC_FMI_SIM="$ROOT/target/tools/bin/fmi-sim"
}

# The npm packages of web/package-lock.json (jco: transpiles the fmi-ls-wasm component for
# JavaScript; uPlot: the page's charts) into web/node_modules, with Node from Debian when the
# machine has none.
ensure_node_packages() {
  command -v node >/dev/null && command -v npm >/dev/null || ensure_debian_packages nodejs npm
  local stamp="web/node_modules/.package-lock.sha256"
  local want
  want="$(sha256sum web/package-lock.json | cut -d' ' -f1)"
  if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    step "npm ci (web/node_modules: jco, uPlot)"
    (cd web && npm ci --no-audit --no-fund --loglevel=error)
    echo "$want" > "$stamp"
  fi
}

# The page (web/) into dist/web/, self-contained: its files, uPlot, and ClosedLoop's
# fmi-ls-wasm component from dist/fmi3/ClosedLoop.fmu, transpiled for the browser by jco,
# with the archive's modelDescription.xml beside it. Needs package_fmus first.
build_web() {
  ensure_node_packages
  step "Build the page (dist/web/) from web/ and dist/fmi3/ClosedLoop.fmu's WebAssembly binary"
  rm -rf dist/web target/web
  mkdir -p dist/web/fmu dist/web/vendor target/web
  python3 -c 'import sys, zipfile
archive = zipfile.ZipFile("dist/fmi3/ClosedLoop.fmu")
for member, target in (("binaries/wasm32-wasip2/ClosedLoop.wasm", "target/web/ClosedLoop.wasm"),
                       ("modelDescription.xml", "dist/web/fmu/modelDescription.xml")):
    open(target, "wb").write(archive.read(member))'
  web/node_modules/.bin/jco transpile target/web/ClosedLoop.wasm --out-dir dist/web/fmu --name ClosedLoop \
    --instantiation async --no-typescript --quiet
  # jco 1.42 writes its TypeScript declarations even so; the page needs none
  rm -rf dist/web/fmu/*.d.ts dist/web/fmu/interfaces
  cp web/index.html web/style.css dist/web/
  cp -r web/src dist/web/src
  cp web/node_modules/uplot/dist/uPlot.iife.min.js web/node_modules/uplot/dist/uPlot.min.css \
    web/node_modules/uplot/LICENSE dist/web/vendor/
}
