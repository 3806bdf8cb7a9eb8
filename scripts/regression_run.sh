#!/usr/bin/env bash
# The accuracy regression test of `make test` (registered with ctest): the first 150 frames
# of every synthdexter sequence, tracked and compared with results/synthdexter/regression.json
# (what fails: eval/regression.h; any difference of data, sequences or frame counts does).
# Usage: regression_run.sh HANDTRACK_BINARY DATA_DIR [--update]
set -euo pipefail
bin=$1 dir=$2
root=$(cd "$(dirname "$0")/.." && pwd)
frames=150
bash "$root/scripts/make_synthetic.sh" "$bin" "$dir" 1 "$frames"
"$bin" regress --data "$dir" --reference "$root/results/synthdexter/regression.json" --frames "$frames" "${@:3}"
