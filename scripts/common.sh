# Shared by scripts/run, scripts/test and scripts/bench: installs the Debian 12 packages the build
# needs (only those missing) and configures/builds one CMake preset. Sourced, not executed.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Every build and test dependency, by Debian 12 package name.
required_packages=(
  cmake ninja-build g++ pkg-config ccache mold
  qt6-base-dev qt6-svg-dev libqcustomplot-dev
  libeigen3-dev libceres-dev libvisp-dev libopencv-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
# What the tests need beyond the build: a one-node Slurm cluster for the study test
# (tests/integration/slurm/one_node_cluster.sh). scripts/test installs them.
test_packages=(slurm-wlm munge)

# install_missing_packages [EXTRA_PACKAGE ...]: the build's packages and any extra ones.
install_missing_packages() {
  local missing=()
  for package in "${required_packages[@]}" "$@"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "Installing missing Debian packages: ${missing[*]}"
  local runner=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      runner=(sudo)
    else
      echo "error: these Debian packages are missing: ${missing[*]}" >&2
      echo "       and this user is not root and has no sudo. Install them as root with:" >&2
      echo "       apt-get install ${missing[*]}" >&2
      exit 1
    fi
  fi
  "${runner[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  "${runner[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}

# build_preset NAME [--target T]: configure and build the CMake preset NAME into build/NAME
# (every target, or only T).
build_preset() {
  local preset="$1"
  shift
  cd "$repo_root"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" "$@" -- -j"$(nproc)"
}
