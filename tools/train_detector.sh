#!/usr/bin/env bash
# Makes the shipped gesture detector, assets/models/gesture_detector.yml.gz (docs/vision.md):
# 7200 ideal training images (seed 1, the train split; half of them with a leg Robin holds
# across the line of sight, where the in-range sets have one in ten), each put through the
# head camera's sensor at noise scales 0, 0.5, 1, 1.5 and 2, trained on. The same renderer gives the same bytes.
# Usage: tools/train_detector.sh [PILSIM] [WORK_DIR]   (defaults: build/pilsim, a temporary folder)
set -euo pipefail
cd "$(dirname "$0")/.."
pilsim=${1:-build/pilsim}
work=${2:-$(mktemp -d)}
"$pilsim" dataset --out "$work/train" --n 7200 --seed 1 --split train --noise-scale 0 \
  --held-leg-share 0.5 -q
"$pilsim" train-detector "$work/train" --noise-scale 0,0.5,1,1.5,2 --out assets/models/gesture_detector.yml.gz
