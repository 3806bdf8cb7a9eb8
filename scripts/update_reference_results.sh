#!/usr/bin/env bash
# Regenerates every committed result under results/ after a deliberate change of the
# tracker or its defaults: synthdexter (the test set: eval and ablation), synthtwohands
# (the two-hand set) and synthtwohands_alone (each of its hands alone, with vs_alone.md),
# synthdev (the development set), synthdev_fast (the same with Dexter 1's palm speed),
# synthtwohands_dev and synthtwohands_dev_alone (the two-hand development set), the
# sensitivity of synthdev's and synthdexter's figures to a jitter of the depth (make
# sensitivity), the regression reference, the real frames and the real sequences.
# Run from a clean work tree (the results record the git revision; a dirty tree shows as
# "-dirty"), then review and commit results/.
# Usage: scripts/update_reference_results.sh   (after `make build`)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "$(git status --porcelain -- tracker eval datasets)" ]; then
  echo "update_reference_results: tracker/, eval/ or datasets/ has uncommitted changes;" \
       "commit first so that the results name the code that made them" >&2
  exit 1
fi
step() { echo "== $*"; "$@"; }
# The two-hand set into results/synthtwohands and results/synthtwohands_alone, not under
# results/synthdexter.
step make eval OUT=results/synthdexter EVAL_FLAGS=--no-pictures TWO_HANDS_EVAL=
step make eval-two-hands OUT=results EVAL_FLAGS=--no-pictures
step make ablation OUT=results/synthdexter
step make dev-data
step make eval DATA=data/synthdev OUT=results/synthdev EVAL_FLAGS=--no-pictures
step make dev-fast-data
step make eval DATA=data/synthdev_fast OUT=results/synthdev_fast EVAL_FLAGS=--no-pictures
step make sensitivity SENSITIVITY_OUT=results/synthdev/sensitivity
step make sensitivity SENS_DATA=data/synthdexter SENSITIVITY_OUT=results/synthdexter/sensitivity
step make eval-two-hands-dev OUT=results EVAL_FLAGS=--no-pictures
step bash scripts/regression_run.sh build/eval/handtrack build/regression_data --update
step make label-motion OUT=results
step make real-frames
step make real-sequences
git status --short results
