# Prometheus metrics: a real Prometheus server (Debian's) scrapes a running master and
# bipedevo_evaluations_total read back through its query API increases; promtool accepts the
# output; hostile requests to the metrics port change nothing (results identical to a run without
# metrics); a port in use is named. bash metrics_test.sh MASTER WORKER STATUS ROGUE
source "$(dirname "$0")/lib.sh"
GA=(--seed 5 --generations 40 --steps 500 --heartbeat-interval-ms 200 --heartbeat-timeout-ms 1000)
timeout 120 "$MASTER" "${GA[@]}" --local-threads 1 --status-bind "" --out "$TMP/reference" >/dev/null 2>&1 ||
  fail "reference run"

metrics_port=$(free_port)
"$MASTER" "${GA[@]}" --out "$TMP/run" --bind "tcp://127.0.0.1:*" --status-bind "" \
  --metrics-bind "127.0.0.1:$metrics_port" >"$TMP/master.log" 2>&1 &
PIDS+=($!); master=$!
wait_for grep -q "waiting for workers on" "$TMP/master.log" || fail "master did not start"
work=$(grep -o "waiting for workers on tcp://[0-9.:]*" "$TMP/master.log" | awk '{print $5}')
grep -q "Prometheus metrics on http://127.0.0.1:$metrics_port/metrics" "$TMP/master.log" || fail "no metrics line"

prom_port=$(free_port)
cat > "$TMP/prometheus.yml" <<YML
global: {scrape_interval: 1s, evaluation_interval: 1s}
scrape_configs:
  - job_name: bipedevo
    static_configs: [{targets: ["127.0.0.1:$metrics_port"]}]
YML
prometheus --config.file="$TMP/prometheus.yml" --storage.tsdb.path="$TMP/tsdb" \
  --web.listen-address="127.0.0.1:$prom_port" >"$TMP/prometheus.log" 2>&1 &
PIDS+=($!)
wait_for curl -sf "http://127.0.0.1:$prom_port/-/ready" || fail "prometheus did not start: $(tail -5 "$TMP/prometheus.log")"
start_worker w1 "$work"

query() {  # the value of a PromQL expression now, or "none"
  curl -sf --get "http://127.0.0.1:$prom_port/api/v1/query" --data-urlencode "query=$1" |
    /usr/bin/python3 -c 'import json,sys; r=json.load(sys.stdin)["data"]["result"]; print(r[0]["value"][1] if r else "none")'
}
first=none
for _ in $(seq 1 150); do
  first=$(query 'sum(bipedevo_evaluations_total)')
  [ "$first" != none ] && [ "${first%.*}" -gt 0 ] && break
  sleep 0.2
done
[ "$first" != none ] || fail "Prometheus never read bipedevo_evaluations_total"

# Hostile requests to the metrics port while the run goes on.
head -c 2000000 /dev/zero | tr '\0' 'a' > "$TMP/big"
curl -s -m 10 -o /dev/null -X POST --data-binary @"$TMP/big" "http://127.0.0.1:$metrics_port/metrics" || true
curl -s -m 10 -o /dev/null -H "X-Junk: $(head -c 100000 /dev/zero | tr '\0' 'b')" "http://127.0.0.1:$metrics_port/metrics" || true
(exec 3<>"/dev/tcp/127.0.0.1/$metrics_port" && printf 'GARBAGE \0\1\2\r\n\r\n' >&3 && timeout 5 cat <&3 >/dev/null) || true
[ "$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$metrics_port/nothing")" = 404 ] || fail "unknown URL"

second=$first
for _ in $(seq 1 100); do
  second=$(query 'sum(bipedevo_evaluations_total)')
  [ "$second" != none ] && /usr/bin/python3 -c "import sys; sys.exit(0 if float('$second') > float('$first') else 1)" && break
  sleep 0.2
done
/usr/bin/python3 -c "import sys; sys.exit(0 if float('$second') > float('$first') else 1)" ||
  fail "bipedevo_evaluations_total did not increase ($first -> $second)"
pass "Prometheus scraped the master: sum(bipedevo_evaluations_total) $first -> $second"
curl -sf "http://127.0.0.1:$metrics_port/metrics" > "$TMP/metrics.txt"
promtool check metrics < "$TMP/metrics.txt" || fail "promtool check metrics"
for name in bipedevo_evaluations_total bipedevo_generation bipedevo_best_fitness bipedevo_mean_fitness \
  bipedevo_workers_connected bipedevo_evaluations_in_flight bipedevo_evaluations_queued bipedevo_redispatched_total \
  bipedevo_late_results_total bipedevo_rejected_messages_total bipedevo_liars_excluded_total \
  bipedevo_evaluation_seconds_bucket; do
  grep -q "^$name" "$TMP/metrics.txt" || fail "missing metric $name"
done
grep -q '^bipedevo_workers_connected 1$' "$TMP/metrics.txt" || fail "workers_connected should be 1"
pass "promtool check metrics passes; every documented metric is there"
echo "scrape duration (Prometheus's scrape_duration_seconds): $(query 'max_over_time(scrape_duration_seconds{job="bipedevo"}[1m])') s"

wait "$master" || fail "the run with metrics failed"
same_results "$TMP/reference" "$TMP/run"
pass "hostile requests to the metrics port changed nothing: results identical to the run without metrics"

# A port in use, and a malformed address.
"$MASTER" --out "$TMP/x" --local-threads 1 --status-bind "" --metrics-bind "127.0.0.1:$prom_port" >/dev/null 2>"$TMP/err" &&
  fail "accepted a metrics port in use"
grep -q "cannot serve metrics on 127.0.0.1:$prom_port" "$TMP/err" || fail "port in use message: $(cat "$TMP/err")"
"$MASTER" --out "$TMP/y" --local-threads 1 --metrics-bind "9464" >/dev/null 2>"$TMP/err" && fail "accepted a bare port"
grep -q "HOST:PORT" "$TMP/err" || fail "bad --metrics-bind message"
pass "a port in use and a malformed address are refused by name"
no_errors "$TMP/master.log"
echo "metrics: all passed"
