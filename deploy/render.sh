#!/usr/bin/env bash
# Renders the Helm chart into the plain manifests committed for users without Helm:
#   bash deploy/render.sh          writes deploy/manifests/bodyformer.yaml
#   bash deploy/render.sh --check  fails if the committed file differs from a fresh render
# tests/deploy/test_helm.py renders with the same command (RENDER below); keep them in step.
set -euo pipefail
cd "$(dirname "$0")/.."
HELM="${HELM:-.venv/bin/helm}"
[ -x "$HELM" ] || HELM="$(command -v helm)" || { echo "render.sh: no helm; run deploy/install-tools.sh" >&2; exit 1; }
OUT=deploy/manifests/bodyformer.yaml

# --kube-version: helm built by `go install` assumes Kubernetes 1.20 without it, below the
# chart's kubeVersion; 1.33 is also the version tests/deploy validates the output against.
render() { "$HELM" template bodyformer deploy/helm/bodyformer --kube-version 1.33.0; }

if [ "${1:-}" = "--check" ]; then
  diff -u "$OUT" <(render) && echo "render.sh: $OUT is up to date"
else
  render > "$OUT"
  echo "render.sh: wrote $OUT"
fi
