# Shared by scripts/test.sh and scripts/demo.sh: install what is missing, configure, build.
# Sourced, not run. Works from any current directory.

SWARM_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SWARM_BUILD="${SWARM_BUILD:-$SWARM_ROOT/build}"

# Debian 12 packages the project builds and runs with.
SWARM_PACKAGES=(
  build-essential cmake git python3
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  googletest libgtest-dev
  clang-14 libclang-rt-14-dev  # scripts/check.sh: sanitizer and libFuzzer builds (runtimes)
  libcpp-httplib-dev pkg-config chromium chromium-driver python3-selenium
  libsodium-dev  # Ed25519 signatures of models deployed over the air (docs/deploy.md)
  zlib1g-dev     # swarm-report reads the committed train.csv.gz (docs/results.md's plots)
  nftables       # packet loss and link cuts in the network-namespace tests (tests/netns)
)

swarm_log() { printf '[swarm] %s\n' "$*" >&2; }

# After a failed ctest run in build folder DIR: each failed test's result and the end of its
# output once more, at the end of the output (scripts/ctest_digest.py); never fails itself.
swarm_ctest_digest() {
  python3 "$SWARM_ROOT/scripts/ctest_digest.py" "$1/Testing/Temporary/LastTest.log" >&2 || true
}

# The options of the evaluation scripts (recon_eval.sh, shield_eval.sh): --episodes N and
# --out DIR set `episodes` and `out` (the caller sets their defaults first); -h|--help
# prints the script's header comment; any other option exits 2.
swarm_eval_options() {
  while [ $# -gt 0 ]; do
    case "$1" in
      --episodes) episodes=$2; shift 2 ;;
      --out) out=$2; shift 2 ;;
      -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
      *) swarm_log "unknown option $1 (see --help)"; exit 2 ;;
    esac
  done
}

swarm_install_deps() {
  local missing=()
  local pkg
  for pkg in "${SWARM_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$pkg")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    swarm_log "all ${#SWARM_PACKAGES[@]} Debian packages are present"
    return 0
  fi
  swarm_log "installing missing Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { swarm_log "error: not root and no sudo; install: ${missing[*]}"; return 1; }
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

swarm_build() {
  swarm_log "configuring in $SWARM_BUILD"
  mkdir -p "$SWARM_BUILD"
  cmake -S "$SWARM_ROOT" -B "$SWARM_BUILD" -DCMAKE_BUILD_TYPE=Release >"$SWARM_BUILD/configure.log" 2>&1 ||
    { cat "$SWARM_BUILD/configure.log" >&2; swarm_log "error: cmake configure failed"; return 1; }
  swarm_log "building with $(nproc) cores"
  cmake --build "$SWARM_BUILD" -j"$(nproc)"
}

# Keep every Fast DDS participant on this host (the QoS profile's only transport is UDP
# on 127.0.0.1).
export FASTRTPS_DEFAULT_PROFILES_FILE="${FASTRTPS_DEFAULT_PROFILES_FILE:-$SWARM_ROOT/config/qos/swarm_profiles.xml}"
