#!/usr/bin/env bash
# Installs what is missing, builds, runs the default scene and says where the frames are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
./build/tinydem run pour --out out/pour
echo
echo "Frames of the default scene are in $(pwd)/out/pour (particles000000.csv ... , energy.csv)."
echo "Other scenes: ./build/tinydem scenes"
