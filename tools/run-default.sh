#!/usr/bin/env bash
# Quick start 1: installs what is missing, builds Release, runs the default scenario
# (assets/scenes/table_assembly.json: 3 tables, pil2) into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
bash tools/build.sh release
./build/pilsim run assets/scenes/table_assembly.json --out out
