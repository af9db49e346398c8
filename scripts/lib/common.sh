# Shared by scripts/demo and scripts/test: progress messages and Debian package installation.
# shellcheck shell=bash

wb_step() { printf '\n\033[1m==> %s\033[0m\n' "$*"; }
wb_info() { printf '    %s\n' "$*"; }
wb_fail() { printf '\nerror: %s\n' "$*" >&2; exit 1; }

# The Debian packages the library and its tool need (see README, "Dependencies").
WB_BUILD_PACKAGES=(cmake g++ ninja-build libeigen3-dev libnlopt-cxx-dev libnlopt-dev
                   libyaml-cpp-dev libcli11-dev nlohmann-json3-dev)
# Added for the tests, which also build and test the optional components: the YuMi adapter
# (protobuf + protoc for EGM, libcurl for RWS; cpp-httplib, OpenSSL's MD5 and pkg-config for its
# fake RWS server), the MuJoCo backend (libmujoco-dev; its CMake config needs libqhull-dev), the
# URDF loader (liburdfdom-dev) and KDL as the independent kinematics of the URDF tests.
WB_TEST_PACKAGES=(libgtest-dev libgmock-dev libprotobuf-dev protobuf-compiler
                  libcurl4-openssl-dev libcpp-httplib-dev libssl-dev pkg-config
                  libmujoco-dev libqhull-dev liburdfdom-dev liborocos-kdl-dev)

wb_missing_packages() {
  local pkg
  for pkg in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      printf '%s ' "$pkg"
    fi
  done
}

# Installs the named packages when missing: as root directly, else with sudo when it works
# without a password prompt failing; otherwise stops with the exact command to run.
wb_ensure_packages() {
  command -v dpkg-query >/dev/null 2>&1 || wb_fail "this script expects Debian (dpkg-query not found)"
  local missing
  missing=$(wb_missing_packages "$@")
  if [[ -z $missing ]]; then
    wb_info "all required Debian packages are installed"
    return 0
  fi
  wb_info "missing Debian packages: $missing"
  local sudo=()
  if [[ $(id -u) -ne 0 ]]; then
    if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
      sudo=(sudo)
    elif command -v sudo >/dev/null 2>&1 && [[ -t 0 ]]; then
      sudo=(sudo)
    else
      wb_fail "these packages are missing and this user cannot install them. Run, as root:
    apt-get update && apt-get install -y --no-install-recommends $missing"
    fi
  fi
  wb_info "installing them with apt-get (this happens only once)"
  # shellcheck disable=SC2086
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq &&
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null ||
    wb_fail "apt-get install failed. Run it yourself to see why:
    apt-get update && apt-get install -y --no-install-recommends $missing"
}

wb_jobs() { nproc 2>/dev/null || echo 2; }

# Configures (once) and builds a CMake preset; extra arguments are build targets.
wb_build_preset() {
  local preset=$1
  shift
  if [[ ! -f build/$preset/CMakeCache.txt ]]; then
    cmake --preset "$preset" >"build-$preset.log" 2>&1 || { cat "build-$preset.log"; wb_fail "cmake --preset $preset failed"; }
    rm -f "build-$preset.log"
  fi
  local targets=()
  local t
  for t in "$@"; do targets+=(--target "$t"); done
  cmake --build --preset "$preset" -j "$(wb_jobs)" "${targets[@]}" ||
    wb_fail "the $preset build failed (see the compiler messages above)"
}
