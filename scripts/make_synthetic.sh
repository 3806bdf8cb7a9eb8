#!/usr/bin/env bash
# Generates a synthetic dataset into DIR unless DIR already holds the output of the same
# generator sources, label files, seed and options (recorded in DIR/.stamp): synthdexter,
# the test set, with --dev synthdev, the development set, with --two-hands synthtwohands.
# Usage: make_synthetic.sh HANDTRACK_BINARY DIR SEED [MAX_FRAMES] [--dev|--two-hands]
# The stamp hashes the generator and its readers/writers (datasets/, the plain image and
# camera types tracker/depth_image.*, the hand side tracker/hand_side.h) and the Dexter 1
# labels; nothing else of the tracker.
set -euo pipefail
bin=$1 dir=$2 seed=$3 max_frames=${4:--1} dev=${5:-}
root=$(cd "$(dirname "$0")/.." && pwd)
stamp=$(cd "$root" && cat datasets/*.h datasets/*.cc datasets/synth/*.h datasets/synth/*.cc \
          tracker/depth_image.* tracker/hand_side.h datasets/dexter1_annotations/*.txt | sha256sum | cut -d' ' -f1)-seed$seed-frames$max_frames$dev
case "$dev" in
  --dev) name=synthdev ;;
  --two-hands) name=synthtwohands ;;
  *) name=synthdexter ;;
esac
if [ -f "$dir/.stamp" ] && [ "$(cat "$dir/.stamp")" = "$stamp" ]; then
  echo "$name: $dir is up to date (seed $seed)"
  exit 0
fi
rm -rf "$dir"
"$bin" synth --out "$dir" --seed "$seed" --max-frames "$max_frames" $dev
echo "$stamp" > "$dir/.stamp"
