#!/usr/bin/env bash
# The container image, built and run for real with podman (not in the default CI run: building
# the image from nothing takes ~10 minutes here; run it before changing deploy/k8s):
#   bash tests/cluster/container_test.sh build/master/bipedevo-master build/worker/bipedevo-worker \
#     build/tools/bipedevo-status -
#  1. a Debian base made here (debootstrap from the machine's Debian mirror, imported into podman;
#     kept between runs), then the project's image from deploy/k8s/Dockerfile (podman build
#     --pull=never; podman keeps its layers between runs);
#  2. a short evolution from the image: the master and two workers as containers on a podman
#     network, results on a volume: identical to a local run;
#  3. the Kubernetes manifests played with `podman kube play` (the ConfigMap, the
#     PersistentVolumeClaim, the workers' Deployment, and the master's Job as the Pod of its
#     template: kube play takes no Jobs or Services): the run on the volume equals a local run.
# podman here: runc instead of crun and lowered rlimits (../shared/notes: this sandbox).
source "$(dirname "$0")/../e2e/lib.sh"
top=$(cd "$(dirname "$0")/../.." && pwd)
[ "$(id -u)" -eq 0 ] || { echo "skipped: needs root for podman"; exit 0; }
started=$(date +%s)
image=localhost/bipedevo:0.1.0
prefix=bdvc$$
containers=()
teardown() {
  for c in "${containers[@]}"; do podman rm -f "$c" >/dev/null 2>&1 || true; done
  podman kube down "$TMP/pod.yaml" >/dev/null 2>&1 || true
  podman kube down "$TMP/workers.yaml" >/dev/null 2>&1 || true
  podman volume rm -f "$prefix-results" bipedevo-results bipedevo-run >/dev/null 2>&1 || true
  podman network rm -f "$prefix-net" >/dev/null 2>&1 || true
  cleanup
}
trap teardown EXIT

# 1. podman, a base image, the project's image.
missing=()
for p in podman runc debootstrap catatonit; do command -v "$p" >/dev/null || missing+=("$p"); done
[ -x /usr/lib/cni/dnsname ] || missing+=(golang-github-containernetworking-plugin-dnsname)
[ ${#missing[@]} -eq 0 ] || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
  podman runc debootstrap catatonit golang-github-containernetworking-plugin-dnsname >/dev/null
# (catatonit: the pause process of kube play's pods; dnsname: names on a podman network, so that
# the workers find "bipedevo-master" as they would through the Service)
mkdir -p /etc/containers
if ! grep -q 'runtime = "runc"' /etc/containers/containers.conf 2>/dev/null; then
  cat >> /etc/containers/containers.conf <<'CONF'
[containers]
default_ulimits = ["nofile=1024:1024", "nproc=1000:1000"]
[engine]
runtime = "runc"
CONF
fi
if ! podman image exists localhost/debian:bookworm; then
  mirror=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
  mirror=${mirror:-http://deb.debian.org/debian}
  base=$(mktemp -d /var/tmp/bipedevo-base.XXXXXX)
  debootstrap --variant=minbase bookworm "$base" "$mirror" >"$TMP/debootstrap.log" 2>&1 \
    || { rm -rf "$base"; tail "$TMP/debootstrap.log"; fail "debootstrap"; }
  tar -C "$base" -c . | podman import - localhost/debian:bookworm >/dev/null
  rm -rf "$base"
fi
podman tag localhost/debian:bookworm docker.io/library/debian:bookworm docker.io/library/debian:bookworm-slim
build_started=$(date +%s)
# The machine's CA bundle for npm inside the build (this sandbox intercepts TLS), not kept in the image.
podman build --pull=never -v /etc/ssl/certs/ca-certificates.crt:/run/host-ca.crt:ro \
  --build-arg NODE_EXTRA_CA_CERTS=/run/host-ca.crt -f "$top/deploy/k8s/Dockerfile" -t "$image" "$top" >"$TMP/build.log" 2>&1 \
  || { tail -30 "$TMP/build.log"; fail "podman build"; }
pass "image $image built in $(( $(date +%s) - build_started )) s ($(podman image inspect "$image" --format '{{.Size}}' | awk '{printf "%.0f MB", $1 / 1e6}'))"

# 2. Master and two workers from the image, on a podman network, results on a volume.
GA=(--population 40 --survivors 20 --crossover-pairs 5 --mutated-copies 10 --steps 1000 --seed 3 --generations 8)
timeout 120 "$MASTER" "${GA[@]}" --local-threads 2 --out "$TMP/local" >/dev/null 2>&1 || fail "local reference run"
podman network create "$prefix-net" >/dev/null
podman volume create "$prefix-results" >/dev/null
containers+=("$prefix-master")
podman run -d --name "$prefix-master" --network "$prefix-net" -v "$prefix-results:/results" --user 0 \
  --entrypoint /usr/local/bin/bipedevo-master "$image" "${GA[@]}" --min-workers 2 --out /results/run --bind 'tcp://*:5555' \
  --status-bind 'tcp://*:5556' >/dev/null || fail "master container"
master_ip=$(podman inspect "$prefix-master" --format '{{range .NetworkSettings.Networks}}{{.IPAddress}}{{end}}')
for w in 1 2; do
  containers+=("$prefix-worker$w")
  podman run -d --name "$prefix-worker$w" --network "$prefix-net" "$image" --connect "tcp://$master_ip:5555" \
    >/dev/null || fail "worker container $w"
done
[ "$(podman wait "$prefix-master")" = 0 ] || { podman logs "$prefix-master" | tail; fail "the master container failed"; }
mountpoint=$(podman volume inspect "$prefix-results" --format '{{.Mountpoint}}')
same_results "$TMP/local" "$mountpoint/run"
podman logs "$prefix-master" >"$TMP/master.log" 2>&1
grep -q "2 connected" "$TMP/master.log" || { tail "$TMP/master.log"; fail "the two worker containers did not both join"; }
pass "master + 2 worker containers on a podman network, results on a volume: identical to the local run"

# 3. The manifests, played. The master's Job becomes the Pod of its template (same container,
#    command, volumes); the run parameters come from the ConfigMap, shortened for the test.
bash "$top/deploy/k8s/validate.sh" >/dev/null || fail "the manifests do not validate"  # and installs yaml for node
node - "$top/deploy/k8s" "$TMP" "${GA[*]}" <<'JS' || fail "preparing the manifests"
const fs = require('fs'), path = require('path');
const YAML = require(path.join(process.argv[2], '..', '..', 'build', 'k8s-validate', 'node_modules', 'yaml'));
const [dir, tmp, ga] = process.argv.slice(2);
const load = (f) => YAML.parseAllDocuments(fs.readFileSync(path.join(dir, f), 'utf8')).map((d) => d.toJS());
const config = load('configmap.yaml')[0];
const flags = ga.split(' ');
let toml = '';
for (let i = 0; i < flags.length; i += 2) toml += `${flags[i].slice(2)} = ${flags[i + 1]}\n`;
config.data['run.toml'] = toml + 'controller = "decoupled"\n';
const job = load('master.yaml').find((d) => d.kind === 'Job');
const pod = {apiVersion: 'v1', kind: 'Pod', metadata: {name: 'bipedevo-master', labels: job.spec.template.metadata.labels},
             spec: {...job.spec.template.spec, restartPolicy: 'Never'}};
const workers = load('workers.yaml').find((d) => d.kind === 'Deployment');
workers.spec.replicas = 2;
fs.writeFileSync(path.join(tmp, 'pod.yaml'),
  [config, ...load('pvc.yaml'), pod].map((d) => YAML.stringify(d)).join('---\n'));
fs.writeFileSync(path.join(tmp, 'workers.yaml'), YAML.stringify(workers));
JS
sed -i "s#image: bipedevo:0.1.0#image: $image#" "$TMP/pod.yaml" "$TMP/workers.yaml"
podman kube play --network "$prefix-net" "$TMP/pod.yaml" >"$TMP/play.log" 2>&1 || { cat "$TMP/play.log"; fail "kube play (master)"; }
podman kube play --network "$prefix-net" "$TMP/workers.yaml" >>"$TMP/play.log" 2>&1 || { cat "$TMP/play.log"; fail "kube play (workers)"; }
for _ in $(seq 1 600); do
  state=$(podman inspect bipedevo-master-master --format '{{.State.Status}}' 2>/dev/null || echo missing)
  [ "$state" = exited ] && break
  sleep 0.5
done
[ "$state" = exited ] || { podman logs bipedevo-master-master 2>&1 | tail -5; fail "the master pod did not finish: $state"; }
[ "$(podman inspect bipedevo-master-master --format '{{.State.ExitCode}}')" = 0 ] \
  || { podman logs bipedevo-master-master | tail; fail "the master pod failed"; }
mountpoint=$(podman volume inspect bipedevo-results --format '{{.Mountpoint}}')
same_results "$TMP/local" "$mountpoint/run"
pass "podman kube play of the ConfigMap, the PVC, the master Job's pod template and the workers' Deployment (2 replicas): identical to the local run"
echo "container test: all passed in $(( $(date +%s) - started )) s"
