#!/usr/bin/env bash
# Offline validation of the Kubernetes manifests (no cluster runs here): installs the npm
# packages kubernetes-models and yaml into build/k8s-validate (npm ci from this folder's
# package-lock.json, again only when it changes), validates every manifest, and checks that the
# validator does reject a broken one.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
work=$top/build/k8s-validate
mkdir -p "$work"
cp "$here/validate.mjs" "$work/"
# Its own package.json makes $work the npm project (else npm would take the repository's).
if ! cmp -s "$here/package-lock.json" "$work/package-lock.json"; then
  cp "$here/package.json" "$here/package-lock.json" "$work/"
  (cd "$work" && npm ci --silent --no-audit --no-fund >/dev/null)
fi
node "$work/validate.mjs" "$here"
# A manifest with a wrong type must be refused, or the validation above proves nothing.
broken=$(mktemp -d)
trap 'rm -rf "$broken"' EXIT
sed 's/replicas: 4/replicas: "four"/' "$here/workers.yaml" > "$broken/workers.yaml"
if node "$work/validate.mjs" "$broken" >/dev/null 2>&1; then
  echo "FAIL: the validator accepted replicas: \"four\"" >&2
  exit 1
fi
echo "ok: a broken manifest is rejected"
