#!/usr/bin/env bash
# What each of the README's two set-ups costs on a fresh Debian 12 machine: a clean root
# (debootstrap --variant=minbase from the machine's Debian mirror) per set-up, the committed tree
# (git archive HEAD) copied in, then inside it the set-up alone, timed: the main job's
# (tools/install-deps.sh --main, tools/build.sh --main) and the tests' (tools/install-deps.sh,
# tools/build.sh). Prints one table row per set-up: packages installed beyond the clean root, their
# size on disk, the minutes of install and of build, the compile units built. Needs root (chroot)
# and the package archive; the two set-ups run one after the other on this machine.
#   bash bench/install_cost.sh [main|tests ...]       (default: both)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
[ "$(id -u)" -eq 0 ] || { echo "install_cost.sh: needs root (chroot)" >&2; exit 2; }
which=("$@")
[ ${#which[@]} -gt 0 ] || which=(main tests)
work=$(mktemp -d /tmp/bipedevo-install-cost.XXXXXX)
mounted=()
teardown() {
  for m in "${mounted[@]}"; do umount -l "$m" 2>/dev/null || true; done
  rm -rf "$work"
}
trap teardown EXIT
source "$top/tools/debian_root.sh"

clean_root() {  # clean_root DIR: a minbase Debian with the machine's apt sources, /proc and /dev mounted
  local root=$1
  debian_root "$root" "$work/debootstrap.log" || { tail "$work/debootstrap.log"; exit 1; }
  mount -t proc proc "$root/proc" && mounted+=("$root/proc")
  mount --bind /dev "$root/dev" && mounted+=("$root/dev")
  mkdir -p "$root/src"
  git -C "$top" archive HEAD | tar -x -C "$root/src"
}

in_root() {
  chroot "$1" /usr/bin/env -i PATH=/usr/local/bin:/usr/bin:/bin HOME=/root TERM=dumb \
    ${NODE_EXTRA_CA_CERTS:+NODE_EXTRA_CA_CERTS=$NODE_EXTRA_CA_CERTS} bash -c "$2"
}

seconds() { local t0 t1; t0=$(date +%s.%N); "$@" || return $?; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }

echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo), $(. /etc/os-release && echo "$PRETTY_NAME"), $(date -u +%Y-%m-%d)"
echo "| set-up | packages added | their size on disk | install (min) | build (min) | compile units |"
echo "|---|---|---|---|---|---|"
for setup in "${which[@]}"; do
  case $setup in
    main) deps="tools/install-deps.sh --main" build="tools/build.sh --main" ;;
    tests) deps="tools/install-deps.sh" build="tools/build.sh" ;;
    *) echo "install_cost.sh: no set-up '$setup' (main or tests)" >&2; exit 2 ;;
  esac
  root="$work/$setup"
  clean_root "$root"
  before=$(in_root "$root" "dpkg-query -W -f='\${binary:Package}\n' | wc -l")
  size_before=$(in_root "$root" "dpkg-query -W -f='\${Installed-Size}\n' | awk '{s += \$1} END {print s}'")
  install=$(seconds in_root "$root" "cd /src && bash $deps" 2>"$work/$setup-install.log") \
    || { tail "$work/$setup-install.log"; echo "install_cost.sh: $setup: $deps failed" >&2; exit 1; }
  built=$(seconds in_root "$root" "cd /src && bash $build > /tmp/build.log 2>&1") \
    || { tail -30 "$root/tmp/build.log"; echo "install_cost.sh: $setup: $build failed" >&2; exit 1; }
  after=$(in_root "$root" "dpkg-query -W -f='\${binary:Package}\n' | wc -l")
  size_after=$(in_root "$root" "dpkg-query -W -f='\${Installed-Size}\n' | awk '{s += \$1} END {print s}'")
  units=$(grep -c 'Building CXX object' "$root/tmp/build.log" || true)
  printf "| %s (\`%s\`, \`%s\`) | %d | %.0f MB | %.1f | %.1f | %d |\n" "$setup" "$deps" "$build" $((after - before)) \
    "$(echo "($size_after - $size_before) / 1024" | bc -l)" "$(echo "$install / 60" | bc -l)" "$(echo "$built / 60" | bc -l)" "$units"
  for m in "$root/dev" "$root/proc"; do umount -l "$m" 2>/dev/null || true; done
  rm -rf "$root"
done
