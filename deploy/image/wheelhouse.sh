#!/usr/bin/env bash
# Every wheel the Dockerfile's build installs, made on this host with its own pip configuration
# (index, proxy, certificates), for a build that reaches no index:
#   deploy/image/wheelhouse.sh DIR [pip wheel options, e.g. --constraint FILE]
#   docker build --build-context wheelhouse=DIR .      (make image WHEELHOUSE=DIR)
# The project's own wheel is not among them: the build stage builds it from the sources.
# Two resolves, as pip makes them in the build: the build requirements (setuptools, grpcio-tools)
# for the isolated build environment, the runtime dependencies for the image.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 DIR [pip wheel options]" >&2; exit 2; }
dir=$1
shift
cd "$(dirname "$0")/../.."
PYTHON=${PYTHON:-python3}
# Wheels with compiled code are made for the Python that makes them: the image's is 3.11.
"$PYTHON" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' || {
  echo "$0: the image runs Python 3.11; run this with one (PYTHON=python3.11 $0 ...)" >&2; exit 2; }
requirements() {
  "$PYTHON" -c 'import sys, tomllib; p = tomllib.load(open("pyproject.toml", "rb"))
print("\n".join(p["build-system"]["requires"] if sys.argv[1] == "build" else p["project"]["dependencies"]))' "$1"
}
for part in build runtime; do
  mapfile -t reqs < <(requirements "$part")
  "$PYTHON" -m pip wheel --quiet --disable-pip-version-check --wheel-dir "$dir" "$@" "${reqs[@]}"
done
