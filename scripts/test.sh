#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test.
#   scripts/test.sh          the suite CI runs
#   scripts/test.sh --long   also the long cases (tagged [long])
set -euo pipefail
cd "$(dirname "$0")/.."
long=0
for a in "$@"; do
  case "$a" in
    --long) long=1 ;;
    *) echo "test.sh: unknown option '$a' (expected --long)" >&2; exit 2 ;;
  esac
done
bash scripts/deps.sh
bash scripts/build.sh
cd build
# Tests run two at a time, each with up to two OpenMP threads: threads that
# wait passively do not steal the cores the other test needs.
export OMP_WAIT_POLICY=passive
if [ "$long" = 1 ]; then
  TINYDEM_LONG=1 ctest --output-on-failure -j2
else
  ctest --output-on-failure -j2
fi
