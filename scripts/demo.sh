#!/usr/bin/env bash
# Installs what is missing, builds, runs the default scene and says where the frames are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
./build/tinydem run pour --out out/pour
echo
echo "Frames of the default scene are in $(pwd)/out/pour: pictures frame000000.png ..., particle states particles000000.csv ..., energies energy.csv."
echo "Make an MP4 of them: ./build/tinydem movie out/pour"
echo "Other scenes: ./build/tinydem scenes"
