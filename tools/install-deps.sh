#!/usr/bin/env bash
# Installs everything bipedevo needs on a fresh Debian 12 machine. Idempotent:
# packages already present are skipped, so a second run costs ~1 s.
#   tools/install-deps.sh           everything: build, tests, figures, browser, cluster tests
#   tools/install-deps.sh --main    only what building and running the programs needs (the main job,
#                                   the container image; --image is the same)
set -euo pipefail

# The design card's libraries, the build tools, and the few extras named in README.md:
# CLI11 (flags + config file), nlohmann-json (JSON files), liburdfdom (bodies from URDF files), matplotlib (figures), clang and its
# libFuzzer runtime (the fuzz test); ZeroMQ, protobuf and DEAP for Python (the evaluation service's client
# and its examples); Chromium, ffmpeg and Prometheus for the replay's video and
# the browser and metrics tests; prometheus-cpp (the master's /metrics) and cpp-httplib (the dashboard).
packages=(
  build-essential cmake pkg-config
  libode-dev liburdfdom-dev libeigen3-dev cppzmq-dev libzmq3-dev
  libprotobuf-dev protobuf-compiler libspdlog-dev libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev
  clang libclang-rt-14-dev
  python3-matplotlib python3-numpy python3-zmq python3-protobuf python3-deap python3-venv python3-setuptools python3-wheel
  chromium ffmpeg prometheus prometheus-cpp-dev libcpp-httplib-dev
)
if [ "${1:-}" = --main ] || [ "${1:-}" = --image ]; then
  packages=(build-essential cmake pkg-config libode-dev liburdfdom-dev libeigen3-dev cppzmq-dev libzmq3-dev libprotobuf-dev
            protobuf-compiler libspdlog-dev libcli11-dev nlohmann-json3-dev prometheus-cpp-dev libcpp-httplib-dev)
fi
# Node.js and npm build the viewer (viewer/, npm ci from package-lock.json); the machine's own
# are used when present, Debian's otherwise.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
source "$(dirname "$0")/setup_steps.sh"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
step "apt: package lists" "${sudo_cmd[@]}" apt-get update -qq
step "apt: ${#missing[@]} of ${#packages[@]} packages (${missing[*]})" apt_install "${missing[@]}"
