#!/usr/bin/env bash
# Generates a synthetic dataset into DIR unless DIR already holds the output of the same
# generator sources, label files, seed and options (recorded in DIR/.stamp): synthdexter,
# the test set, with --dev synthdev, the development set, with --two-hands synthtwohands,
# with --two-hands --dev synthtwohands_dev, and with --alone added to either two-hand set
# each hand of it alone (synthtwohands_alone, synthtwohands_dev_alone); --dev --pace=1.5
# synthdev_fast.
# Usage: make_synthetic.sh HANDTRACK_BINARY DIR SEED [MAX_FRAMES] [FLAG...]
#   FLAG: --dev, --two-hands, --alone (with --two-hands), --mirror (without it),
#         --pace=X (with --dev, without --two-hands)
# The stamp hashes the generator and its readers/writers (datasets/, the plain image and
# camera types tracker/depth_image.*, the hand side tracker/hand_side.h) and the Dexter 1
# labels; nothing else of the tracker. It ends with the seed, the frames and the flags.
set -euo pipefail
bin=$1 dir=$2 seed=$3 max_frames=${4:--1}
shift $(( $# < 4 ? $# : 4 ))
flags=("$@")
dev="" two_hands="" alone="" pace=""
for f in ${flags[@]+"${flags[@]}"}; do
  case "$f" in
    --dev) dev=1 ;;
    --two-hands) two_hands=1 ;;
    --alone) alone=1 ;;
    --mirror) ;;
    --pace=*) pace=1 ;;
    *) echo "make_synthetic.sh: unknown flag '$f' (--dev, --two-hands, --alone, --mirror, --pace=X)" >&2; exit 2 ;;
  esac
done
if [ -n "$alone" ] && [ -z "$two_hands" ]; then
  echo "make_synthetic.sh: --alone needs --two-hands" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
stamp=$(cd "$root" && cat datasets/*.h datasets/*.cc datasets/synth/*.h datasets/synth/*.cc \
          tracker/depth_image.* tracker/hand_side.h datasets/dexter1_annotations/*.txt | sha256sum | cut -d' ' -f1)-seed$seed-frames$max_frames${flags[*]+${flags[*]}}
if [ -n "$two_hands" ]; then
  name=synthtwohands${dev:+_dev}${alone:+_alone}
elif [ -n "$dev" ]; then
  name=synthdev${pace:+_fast}
else
  name=synthdexter
fi
if [ -f "$dir/.stamp" ] && [ "$(cat "$dir/.stamp")" = "$stamp" ]; then
  echo "$name: $dir is up to date (seed $seed)"
  exit 0
fi
rm -rf "$dir"
"$bin" synth --out "$dir" --seed "$seed" --max-frames "$max_frames" ${flags[@]+"${flags[@]}"}
echo "$stamp" > "$dir/.stamp"
