#!/usr/bin/env bash
# Generates the synthetic Dexter benchmark into DIR unless DIR already holds the output of
# the same generator sources, label files and seed (recorded in DIR/.stamp).
# Usage: make_synthdexter.sh HANDTRACK_BINARY DIR SEED [MAX_FRAMES]
set -euo pipefail
bin=$1 dir=$2 seed=$3 max_frames=${4:--1}
root=$(cd "$(dirname "$0")/.." && pwd)
# The generator's sources and all of datasets/*.{h,cc}: it writes through several of
# the readers' files, and hashing them all cannot miss one that moves or is added.
stamp=$(cd "$root" && cat datasets/synth/*.h datasets/synth/*.cc \
          datasets/*.h datasets/*.cc tracker/hand_skeleton.* tracker/hand_pose.* tracker/depth_image.* \
          datasets/dexter1_annotations/*.txt | sha256sum | cut -d' ' -f1)-seed$seed-frames$max_frames
if [ -f "$dir/.stamp" ] && [ "$(cat "$dir/.stamp")" = "$stamp" ]; then
  echo "synthdexter: $dir is up to date (seed $seed)"
  exit 0
fi
rm -rf "$dir"
"$bin" synth --out "$dir" --seed "$seed" --max-frames "$max_frames"
echo "$stamp" > "$dir/.stamp"
