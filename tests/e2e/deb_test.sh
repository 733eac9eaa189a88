#!/usr/bin/env bash
# The Debian package, for real: made by CPack from this build, installed with apt into a clean
# Debian root (debootstrap --variant=minbase from the machine's Debian mirror), its dependencies
# fetched from Debian's archive; then, inside that root and from PATH, a short run, --eval of its
# best (the same fitness) and bipedevo-status asking a running master. Needs root (chroot).
source "$(dirname "$0")/lib.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" -eq 0 ] || { echo "skipped: needs root for chroot"; exit 0; }
build=$(cd "$(dirname "$MASTER")/.." && pwd)
root="$TMP/root"
mounted=()
teardown() {
  for m in "${mounted[@]}"; do umount -l "$m" 2>/dev/null || true; done
  cleanup
}
trap teardown EXIT

# 1. The package, and what it depends on: runtime libraries only, never a -dev package or the tests'.
cpack --config "$build/CPackConfig.cmake" -B "$TMP/pkg" >"$TMP/cpack.log" 2>&1 || { tail "$TMP/cpack.log"; fail "cpack"; }
deb=$(ls "$TMP"/pkg/bipedevo_*_amd64.deb)
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libode libzmq5 libprotobuf libspdlog; do
  grep -q "$lib" <<<"$depends" || fail "the package does not depend on $lib: $depends"
done
if grep -Eq -- '-dev|gtest|benchmark|chromium|prometheus \(' <<<"$depends"; then fail "the package depends on a build or test package: $depends"; fi
pass "$(basename "$deb"): $(stat -c %s "$deb" | awk '{printf "%.1f MB", $1 / 1e6}'), depends on $(tr ',' '\n' <<<"$depends" | wc -l) packages"

# 2. A clean Debian root with the machine's apt sources (the same archive the package was built against).
source "$top/tools/debian_root.sh"
debian_root "$root" "$TMP/debootstrap.log" || { tail "$TMP/debootstrap.log"; fail "debootstrap"; }
mount -t proc proc "$root/proc" && mounted+=("$root/proc")
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/local/bin:/usr/bin:/bin HOME=/root "$@"; }
before=$(in_root dpkg-query -W -f='${Package}\n' | wc -l)

# 3. apt installs it with its dependencies.
cp "$deb" "$root/tmp/bipedevo.deb"
in_root apt-get update -qq >"$TMP/apt.log" 2>&1 || { tail "$TMP/apt.log"; fail "apt-get update in the root"; }
in_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends /tmp/bipedevo.deb \
  >>"$TMP/apt.log" 2>&1 || { tail -20 "$TMP/apt.log"; fail "apt-get install of the package"; }
after=$(in_root dpkg-query -W -f='${Package}\n' | wc -l)
pass "installed into a clean Debian root with $((after - before - 1)) dependencies ($before packages before)"

# 4. From PATH: a short run, --eval of its best, bipedevo-status of a running master.
for program in bipedevo-master bipedevo-worker bipedevo-status bipedevo-dashboard; do
  in_root sh -c "command -v $program" >/dev/null || fail "$program is not on PATH in the root"
done
in_root bipedevo-master "${SHORT_GA[@]}" --seed 5 --generations 3 --local-threads 1 --out /tmp/run --log-level warn \
  >"$TMP/run.log" 2>&1 || { tail "$TMP/run.log"; fail "a short run from PATH"; }
recorded=$(/usr/bin/python3 -c 'import json,sys; print(repr(json.load(open(sys.argv[1]))["fitness"]))' "$root/tmp/run/best.json")
in_root bipedevo-worker --eval /tmp/run/best.json >"$TMP/eval.json" 2>"$TMP/eval.log" || { cat "$TMP/eval.log"; fail "--eval from PATH"; }
again=$(/usr/bin/python3 -c 'import json,sys; print(repr(json.load(open(sys.argv[1]))["fitness"]))' "$TMP/eval.json")
[ "$recorded" = "$again" ] || fail "--eval gives $again, the run recorded $recorded"
pass "a short run and --eval of its best from PATH (fitness $again, bit for bit)"
chroot "$root" /usr/bin/env -i PATH=/usr/bin:/bin bipedevo-master "${SHORT_GA[@]}" --seed 6 --generations 100000 \
  --local-threads 1 --out /tmp/live --status-bind ipc:///tmp/status.ipc --log-level warn >"$TMP/live.log" 2>&1 &
PIDS+=($!)
wait_for test -S "$root/tmp/status.ipc" || fail "the live master's status socket"
wait_for in_root bipedevo-status --connect ipc:///tmp/status.ipc || fail "bipedevo-status from PATH"
in_root bipedevo-status --connect ipc:///tmp/status.ipc >"$TMP/status.txt" 2>&1 || fail "bipedevo-status from PATH"
grep -q -i "generation" "$TMP/status.txt" || { cat "$TMP/status.txt"; fail "bipedevo-status printed no generation"; }
pass "bipedevo-status from PATH answered a running master: $(head -1 "$TMP/status.txt")"
