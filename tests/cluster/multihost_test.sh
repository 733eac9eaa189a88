#!/usr/bin/env bash
# A multi-host run on one machine: the master and two workers in their own network namespaces,
# joined by veth pairs to a bridge in a fourth; workers connect over tcp by address. One worker
# host is taken off the network mid-run and brought back; the other then loses 20% of its packets
# in both directions (nftables random drop; this kernel has no netem) for a while. Results must
# equal a local run.
# Only addresses inside the namespaces this test creates are used; it removes them at the end.
source "$(dirname "$0")/../e2e/lib.sh"
[ "$(id -u)" -eq 0 ] || { echo "skipped: needs root for network namespaces"; exit 0; }
command -v nft >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nftables >/dev/null
started=$(date +%s)
prefix="bdv$$"
NAMESPACES=("$prefix-br" "$prefix-m" "$prefix-w1" "$prefix-w2")
teardown() {
  cleanup
  for ns in "${NAMESPACES[@]}"; do ip netns del "$ns" 2>/dev/null || true; done
}
trap teardown EXIT

# The network: 10.231.0.1 master, .2 and .3 workers, all on one bridge.
for ns in "${NAMESPACES[@]}"; do ip netns add "$ns"; ip -n "$ns" link set lo up; done
ip -n "$prefix-br" link add br0 type bridge
ip -n "$prefix-br" link set br0 up
address=1
for host in m w1 w2; do
  ip -n "$prefix-br" link add "v$host" type veth peer name eth0 netns "$prefix-$host"
  ip -n "$prefix-br" link set "v$host" master br0 up
  ip -n "$prefix-$host" addr add "10.231.0.$address/24" dev eth0
  ip -n "$prefix-$host" link set eth0 up
  address=$((address + 1))
done
pass "3 hosts in network namespaces on a bridge"

GA=(--population 40 --survivors 20 --crossover-pairs 5 --mutated-copies 10 --steps 2000 --seed 5 --generations 100
    --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000)
timeout 120 "$MASTER" "${GA[@]}" --local-threads 2 --out "$TMP/local" >"$TMP/local.log" 2>&1 || fail "local run"

ip netns exec "$prefix-m" "$MASTER" "${GA[@]}" --out "$TMP/net" --bind tcp://10.231.0.1:5555 \
  --status-bind tcp://10.231.0.1:5556 >"$TMP/master.log" 2>&1 &
PIDS+=($!); master=$!
for w in w1 w2; do
  ip netns exec "$prefix-$w" "$WORKER" --connect tcp://10.231.0.1:5555 --heartbeat-interval-ms 200 \
    --heartbeat-timeout-ms 1000 --reconnect-max-ms 500 --max-runtime-s 300 >"$TMP/$w.log" 2>&1 &
  PIDS+=($!)
done
wait_for rows_at_least "$TMP/net/stats.csv" 4 || fail "no progress over the network"
ip -n "$prefix-w1" link set eth0 down
sleep 2.5
ip -n "$prefix-w1" link set eth0 up
rows_at_least "$TMP/net/stats.csv" 101 && fail "the run ended while w1 was off the network: make it longer"
# 20% packet loss on w2, both ways, over the next generations.
lossy=$(wc -l < "$TMP/net/stats.csv")
ip netns exec "$prefix-w2" nft -f - <<'NFT'
table inet bdvloss {
  chain input { type filter hook input priority 0; numgen random mod 100 < 20 drop; }
  chain output { type filter hook output priority 0; numgen random mod 100 < 20 drop; }
}
NFT
wait_for rows_at_least "$TMP/net/stats.csv" $((lossy + 15)) || fail "no progress under packet loss"
dropped=$(ip netns exec "$prefix-w2" nft list ruleset | grep -c drop)
ip netns exec "$prefix-w2" nft delete table inet bdvloss
rows_at_least "$TMP/net/stats.csv" 101 && fail "the run ended during the packet loss: make it longer"
wait "$master" || fail "the networked run failed"
same_results "$TMP/local" "$TMP/net"
grep -qE "lost \((heartbeat timeout|unreachable)\)" "$TMP/master.log" || fail "the master never lost w1"
[ "$(grep -c "joined" "$TMP/master.log")" -ge 3 ] || fail "w1 did not rejoin after its link came back"
[ "$dropped" -eq 2 ] || fail "the packet-loss rules were not in place"
pass "worker host off the network for 2.5 s and back (it rejoined), the other at 20% packet loss for 15 generations: results identical to the local run"
echo "multi-host test: all passed in $(( $(date +%s) - started )) s"
