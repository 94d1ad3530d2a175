#!/usr/bin/env bash
# The tuning protocol that chose the readings of configs/methods/*.yaml (docs/fidelity.md):
# coordinate descent on the tuning environments only (environments/tuning/, never reported).
#   scripts/tune.sh [--out DIR] [--trials N] [--jobs N]      (default DIR results/tuning)
set -euo pipefail
exec python3 "$(dirname "$0")/tune.py" "$@"
