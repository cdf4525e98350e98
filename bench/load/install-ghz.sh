#!/usr/bin/env bash
# Install ghz (gRPC load generator) at a pinned version into bench/load/bin/ with `go install`.
# Idempotent: does nothing when that version is already there. Needs Go (1.22+) and the Go module proxy.
#   bash bench/load/install-ghz.sh          # prints the binary's path
set -euo pipefail
GHZ_VERSION="${GHZ_VERSION:-v0.120.0}"
BIN_DIR="${GHZ_BIN_DIR:-$(cd "$(dirname "$0")" && pwd)/bin}"
STAMP="$BIN_DIR/.ghz-version"
if [[ -x "$BIN_DIR/ghz" && -f "$STAMP" && "$(cat "$STAMP")" == "$GHZ_VERSION" ]]; then
  echo "$BIN_DIR/ghz"
  exit 0
fi
command -v go >/dev/null || { echo "install-ghz.sh: go is not installed" >&2; exit 1; }
mkdir -p "$BIN_DIR"
GOBIN="$BIN_DIR" GOFLAGS="${GOFLAGS:--buildvcs=false}" go install "github.com/bojand/ghz/cmd/ghz@${GHZ_VERSION}" >&2
echo "$GHZ_VERSION" >"$STAMP"
echo "$BIN_DIR/ghz"
