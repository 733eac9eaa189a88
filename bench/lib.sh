# What the benchmark scripts share: the build, the binaries, a temporary folder, the processes
# they start (all stopped at exit), BENCH_QUICK, and the machine line every table begins with.
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$top/tools/build.sh" >/dev/null
b=$top/build
master=$b/master/bipedevo-master
worker=$b/worker/bipedevo-worker
tmp=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
quick=${BENCH_QUICK:-0}
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(date -u +%Y-%m-%d)"
echo
