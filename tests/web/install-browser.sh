#!/usr/bin/env bash
# The browser for tests/web: Debian's Chromium (Playwright drives it; its own browser download
# is never used). Playwright itself comes from PyPI with the test extras.
set -euo pipefail
if [ ! -x /usr/bin/chromium ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
fi
/usr/bin/chromium --version
