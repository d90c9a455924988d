#!/usr/bin/env bash
# Installs the Debian 12 packages mvdc needs (docs/dependencies.md says why each one is there).
# Idempotent: installs only what is missing, and touches nothing when everything is present.
# Runs as root (or through passwordless sudo), non-interactively. Debian packages only: the build
# downloads nothing.
set -euo pipefail

packages=(
  build-essential   # g++ 12, make
  cmake             # >= 3.25
  pkg-config        # finds Bullet's bullet-float64.pc
  libeigen3-dev     # Eigen 3.4: every vector and matrix of the framework
  libyaml-cpp-dev   # yaml-cpp 0.7: graph and scenario files
  libfmt-dev        # fmt 9: messages and formatting
  libgtest-dev      # GoogleTest 1.12
  googletest        # GoogleTest/GMock sources (CMake package files)
  libgmock-dev      # GMock 1.12
  libbenchmark-dev  # Google Benchmark: step() timing
  libcli11-dev      # CLI11: the mvdc command line
  libbullet-dev     # Bullet 3.24 incl. the double-precision build (bullet-float64.pc)
  liburdfdom-dev    # URDF robot models
  liborocos-kdl-dev # Orocos KDL 1.5: tests only, an independent oracle of the URDF chain's kinematics and dynamics
  gnuplot-nox       # plots of simulation results (no X11)
  fonts-dejavu-core # a font for the text in gnuplot's PNG plots
  clang             # clang 14: libFuzzer harnesses and the sanitizer build (scripts/fuzz.sh, sanitize.sh)
  clang-format      # clang-format 14: scripts/format.sh (the tree's .clang-format)
  libclang-rt-14-dev # clang's libFuzzer, ASan and UBSan runtimes
  python3-dev       # Python 3.11 headers: the Python module mvdc (python/)
  pybind11-dev      # pybind11 2.10 headers and CMake package: the Python module's bindings
  python3-pybind11  # pybind11 for Debian's python3 (its CMake dir as python3 sees it)
  python3-numpy     # numpy: the module's arrays (Controller, traces)
  python3-pytest    # pytest: tests/python/
  python3-matplotlib # matplotlib: the notebook's figure (examples/notebooks/)
  python3-nbclient  # executes examples/notebooks/damping_sweep.ipynb in the tests
  python3-nbformat  # reads and writes the notebook
  python3-ipykernel # the python3 Jupyter kernel nbclient runs the notebook in
  slurmctld         # Slurm controller: the single-node cluster of tests/cluster/slurm_test.sh
  slurmd            # Slurm compute-node daemon for that test
  slurm-client      # sbatch, squeue, sinfo, scontrol (scripts/slurm/)
  munge             # Slurm's authentication daemon (munged) and its munge/unmunge check
  nodejs            # node: npm's runtime for the viewer's packages (viewer/, mvdc view)
  esbuild           # bundles the viewer's script at build time (viewer/CMakeLists.txt)
  chromium          # headless Chromium: the viewer's browser test (tests/viewer/)
  stress-ng         # mvdc rt-check --load: CPU load on the other cores
  rt-tests          # cyclictest: mvdc rt-check's wake-up latency baseline
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ $status == installed ]] || missing+=("$p")
done
# npm: Debian's package, unless the installed node brings its own (a nodejs that ships npm conflicts with it)
command -v npm >/dev/null 2>&1 || missing+=(npm)

# The viewer's npm packages, exactly as viewer/package-lock.json pins them, into viewer/node_modules;
# again only when the lock file changed since the last install.
install_viewer_packages() {
  local viewer
  viewer="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/viewer"
  if cmp -s "$viewer/package-lock.json" "$viewer/node_modules/.mvdc-installed-lock.json"; then
    echo "setup: viewer packages present"
    return 0
  fi
  echo "setup: installing the viewer's npm packages (npm ci in viewer/)"
  # without them only the viewer's page is missing: the build skips its bundle (and its test), and
  # mvdc view says that it was not built
  if ! (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error); then
    echo "setup: warning: npm ci failed in viewer/: mvdc view will have no page to write" >&2
    return 0
  fi
  cp "$viewer/package-lock.json" "$viewer/node_modules/.mvdc-installed-lock.json"
}

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  install_viewer_packages
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo=()
if ((EUID != 0)); then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    sudo=(sudo -n)
  else
    echo "setup: error: missing packages (${missing[*]}); run this script as root" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
install_viewer_packages
echo "setup: done"
