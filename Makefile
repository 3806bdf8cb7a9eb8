# Thin wrapper around CMake. `make eval` is the main job, `make test` the test suite;
# every target installs missing Debian packages first (scripts/install_deps.sh).
BUILD_DIR ?= build
JOBS      ?= 2
SEED      ?= 1
SYNTH_DIR ?= data/synthdexter
DEV_DIR   ?= data/synthdev
DEV_FAST_DIR ?= data/synthdev_fast
SYNTH2_DIR ?= data/synthtwohands
SYNTH2_ALONE_DIR ?= data/synthtwohands_alone
SYNTH2_DEV_DIR ?= data/synthtwohands_dev
SYNTH2_DEV_ALONE_DIR ?= data/synthtwohands_dev_alone
DATA      ?= $(SYNTH_DIR)
OUT       ?= results/latest
HANDTRACK := $(BUILD_DIR)/eval/handtrack
MAKEFLAGS += --no-print-directory

SAN_DIR   ?= build-asan
FUZZ_DIR  ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := fuzz_labels fuzz_depth_png
# A sanitizer error stops the test that hit it, with a stack trace.
SAN_ENV   := ASAN_OPTIONS=abort_on_error=0:detect_leaks=1:strict_string_checks=1 \
             UBSAN_OPTIONS=print_stacktrace=1

.PHONY: all deps build eval eval-two-hands eval-two-hands-dev ablation label-motion real-frames real-sequences htrack-dexter1 test test-sanitize fuzz slurm-check bench scaling data dev-data dev-seeds dev-fast-data sweep-dev sweep-dev-alone sweep-dev-fast sweep-two-hands-dev sweep-dev-check sensitivity two-hands-data two-hands-alone-data two-hands-dev-data two-hands-dev-alone-data clean

all: build

deps:
	@bash scripts/install_deps.sh

build: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DHT_BUILD_TESTS=ON -DHT_BUILD_BENCHMARKS=ON > $(BUILD_DIR).configure.log 2>&1 || \
	  (cat $(BUILD_DIR).configure.log; exit 1)
	@cmake --build $(BUILD_DIR) -j$(JOBS)

# The synthetic test set (synthdexter) and the two-hand set (synthtwohands), each
# regenerated only when the generator, its inputs or the seed change.
data: build
	@bash scripts/make_synthetic.sh $(HANDTRACK) $(SYNTH_DIR) $(SEED)
	@bash scripts/make_synthetic.sh $(HANDTRACK) $(SYNTH2_DIR) $(SEED) -1 --two-hands

# The two-hand set alone (synthtwohands: a left and a right hand, subjects 7 and 8, Dexter 1
# motion on scripted paths, a held ball).
two-hands-data: build
	@bash scripts/make_synthetic.sh $(HANDTRACK) $(SYNTH2_DIR) $(SEED) -1 --two-hands

# Each hand of synthtwohands alone (synthtwohands_alone: <seq>_right, <seq>_left, the other
# hand removed from the same scene), the single-hand reference of the two-hand tracker.
two-hands-alone-data: build
	@bash scripts/make_synthetic.sh $(HANDTRACK) $(SYNTH2_ALONE_DIR) $(SEED) -1 --two-hands --alone

# The development set (synthdev: its own subjects and procedural motion) and the two-hand
# development set (synthtwohands_dev): tune here, never on synthdexter or synthtwohands.
dev-data: build two-hands-dev-data
	@bash scripts/make_synthetic.sh $(HANDTRACK) $(DEV_DIR) $(SEED) -1 --dev

# The two-hand development set (synthtwohands_dev: subjects 2 and 5, procedural motion, the
# four kinds of scene of synthtwohands on paths of their own) and each of its hands alone.
two-hands-dev-data: build
	@bash scripts/make_synthetic.sh $(HANDTRACK) $(SYNTH2_DEV_DIR) $(SEED) -1 --two-hands --dev
two-hands-dev-alone-data: build
	@bash scripts/make_synthetic.sh $(HANDTRACK) $(SYNTH2_DEV_ALONE_DIR) $(SEED) -1 --two-hands --dev --alone

# synthdev drawn again with other seeds (data/synthdev_seed<N>): the same subjects and
# kinds of motion, other random motion and sensor noise, to judge a setting on more than
# one draw of the development set.
DEV_SEEDS ?= 2 3 4
DEV_SEED_DIRS := $(DEV_DIR) $(foreach s,$(DEV_SEEDS),data/synthdev_seed$(s))
dev-seeds: dev-data
	@for s in $(DEV_SEEDS); do \
	  bash scripts/make_synthetic.sh $(HANDTRACK) data/synthdev_seed$$s $$s -1 --dev || exit 1; done

# One sweep on synthdev and its other seeds, side by side in $(SWEEP_OUT)/across.md
# (scripts/sweep_across.py). PARAMS: handtrack sweep's --param values, the current setting
# first, e.g. make sweep-dev PARAMS="iterations=10,15 alpha=0.5,0.8". SWEEP_JITTER: jitter
# seeds (e.g. 1,2): each point run on each draw jittered by 0.01 mm with each seed instead
# (preprocess.jitter_mm: make sensitivity), its figures their mean: a plain run is one
# sample of a chaotic figure, and the defaults were chosen on the plain ones.
SWEEP_OUT ?= results/latest/sweep_dev
SWEEP_JITTER ?=
SWEEP_JITTER_PARAMS := $(if $(SWEEP_JITTER),--param preprocess.jitter_mm=0.01 --param preprocess.jitter_seed=$(SWEEP_JITTER))
sweep-dev: dev-seeds
	@test -n "$(PARAMS)" || { echo 'sweep-dev: set PARAMS, e.g. make sweep-dev PARAMS="iterations=10,15"'; exit 2; }
	@for d in $(DEV_SEED_DIRS); do \
	  $(HANDTRACK) sweep --data $$d --out $(SWEEP_OUT)/$$(basename $$d) $(foreach p,$(PARAMS),--param $(p)) \
	    $(SWEEP_JITTER_PARAMS) || exit 1; done
	@/usr/bin/python3 scripts/sweep_across.py $(foreach d,$(DEV_SEED_DIRS),$(SWEEP_OUT)/$(notdir $(d))) \
	  $(if $(SWEEP_JITTER),--average-over preprocess.jitter_mm --average-over preprocess.jitter_seed) \
	  --out $(SWEEP_OUT)/across.md
	@cat $(SWEEP_OUT)/across.md

# synthdev_fast: the development set's generator with its global motion 1.5 times faster
# (handtrack synth --dev --pace 1.5), whose palm then moves about as fast as in Dexter 1's
# labels (results/label_motion.md), where synthdev's is about 1.5 times slower; drawn with
# seeds of its own (9, and DEV_FAST_SEEDS for data/synthdev_fast_seed<N>). Without recovery
# synthdev scores about as it does with it, synthdexter 1.7 times worse: tune what needs
# fast motion (recovery, its triggers) here. sweep-dev-fast: sweep-dev on these draws,
# into $(SWEEP_OUT)_fast.
DEV_FAST_SEEDS ?= 10
DEV_FAST_DIRS := $(DEV_FAST_DIR) $(foreach s,$(DEV_FAST_SEEDS),data/synthdev_fast_seed$(s))
dev-fast-data: build
	@bash scripts/make_synthetic.sh $(HANDTRACK) $(DEV_FAST_DIR) 9 -1 --dev --pace=1.5
	@for s in $(DEV_FAST_SEEDS); do \
	  bash scripts/make_synthetic.sh $(HANDTRACK) data/synthdev_fast_seed$$s $$s -1 --dev --pace=1.5 \
	    || exit 1; done
sweep-dev-fast: dev-fast-data
	@$(MAKE) --no-print-directory sweep-dev DEV_SEEDS= DEV_SEED_DIRS="$(DEV_FAST_DIRS)" \
	  SWEEP_OUT=$(SWEEP_OUT)_fast

# The same sweep of the two-hand tracker (from eval/configs/two_hands.json) on the two-hand
# development set and a second draw of it (data/synthtwohands_dev_seed2), into
# $(SWEEP2_OUT); every figure of both hands (their mean error). SWEEP_JITTER as above.
SWEEP2_OUT ?= results/latest/sweep_two_hands_dev
SWEEP2_DIRS := $(SYNTH2_DEV_DIR) data/synthtwohands_dev_seed2
sweep-two-hands-dev: two-hands-dev-data
	@test -n "$(PARAMS)" || { echo 'sweep-two-hands-dev: set PARAMS, e.g. PARAMS="recovery.shifts=2,1"'; exit 2; }
	@bash scripts/make_synthetic.sh $(HANDTRACK) data/synthtwohands_dev_seed2 2 -1 --two-hands --dev
	@for d in $(SWEEP2_DIRS); do \
	  $(HANDTRACK) sweep --data $$d --out $(SWEEP2_OUT)/$$(basename $$d) \
	    --config eval/configs/two_hands.json $(foreach p,$(PARAMS),--param $(p)) \
	    $(SWEEP_JITTER_PARAMS) || exit 1; done
	@/usr/bin/python3 scripts/sweep_across.py $(foreach d,$(SWEEP2_DIRS),$(SWEEP2_OUT)/$(notdir $(d))) \
	  $(if $(SWEEP_JITTER),--average-over preprocess.jitter_mm --average-over preprocess.jitter_seed) \
	  --out $(SWEEP2_OUT)/across.md
	@cat $(SWEEP2_OUT)/across.md

# The same sweep on each hand alone of the two-hand development set
# (synthtwohands_dev_alone: scenes synthdev lacks, a held ball, a hand taken out of the
# scene), the default tracker told each hand's side: into $(SWEEP_OUT)_alone/right and
# .../left, side by side in $(SWEEP_OUT)_alone/across.md. A change judged on sweep-dev
# alone can be worse here (README: no second look).
sweep-dev-alone: two-hands-dev-alone-data
	@test -n "$(PARAMS)" || { echo 'sweep-dev-alone: set PARAMS, e.g. make sweep-dev-alone PARAMS="iterations=10,15"'; exit 2; }
	@for side in right left; do \
	  seqs=$$(cd $(SYNTH2_DEV_ALONE_DIR) && ls -d *_$$side | paste -sd, -) || exit 1; \
	  $(HANDTRACK) sweep --data $(SYNTH2_DEV_ALONE_DIR) --out $(SWEEP_OUT)_alone/$$side \
	    --sequences $$seqs \
	    --param hands.side=$$side $(foreach p,$(PARAMS),--param $(p)) $(SWEEP_JITTER_PARAMS) \
	    || exit 1; done
	@/usr/bin/python3 scripts/sweep_across.py $(SWEEP_OUT)_alone/right $(SWEEP_OUT)_alone/left \
	  --average-over hands.side \
	  $(if $(SWEEP_JITTER),--average-over preprocess.jitter_mm --average-over preprocess.jitter_seed) \
	  --out $(SWEEP_OUT)_alone/across.md
	@cat $(SWEEP_OUT)_alone/across.md

# The same sweep on four other draws (seeds 5-8, CHECK_SEEDS), into $(SWEEP_OUT)_check: kept
# apart from the choosing, run once for a change chosen on sweep-dev, to see that it holds
# on draws it was not chosen on.
CHECK_SEEDS ?= 5 6 7 8
sweep-dev-check:
	@$(MAKE) --no-print-directory sweep-dev DEV_SEEDS="$(CHECK_SEEDS)" \
	  DEV_SEED_DIRS="$(foreach s,$(CHECK_SEEDS),data/synthdev_seed$(s))" SWEEP_OUT=$(SWEEP_OUT)_check

# How far a figure moves when the depth moves by far less than any sensor's noise: the
# default tracker and the paper's method on SENS_DATA (synthdev), each as it is and with
# preprocess.jitter_mm = JITTER_MM for each of JITTER_SEEDS (handtrack sweep, into
# $(SENSITIVITY_OUT)/runs/<config> and <config>_plain), summarised in
# $(SENSITIVITY_OUT)/spread.md (.json) by scripts/jitter_spread.py.
SENS_DATA ?= $(DEV_DIR)
JITTER_MM ?= 0.01
JITTER_SEEDS ?= 1,2,3,4,5,6,7,8
SENSITIVITY_OUT ?= results/latest/sensitivity
sensitivity: $(if $(filter $(DEV_DIR),$(SENS_DATA)),dev-data,build)
	@for c in default paper; do \
	  $(HANDTRACK) sweep --data $(SENS_DATA) --config eval/configs/$$c.json \
	    --out $(SENSITIVITY_OUT)/runs/$${c}_plain --param preprocess.jitter_mm=0 || exit 1; \
	  $(HANDTRACK) sweep --data $(SENS_DATA) --config eval/configs/$$c.json \
	    --out $(SENSITIVITY_OUT)/runs/$$c --param preprocess.jitter_mm=$(JITTER_MM) \
	    --param preprocess.jitter_seed=$(JITTER_SEEDS) || exit 1; done
	@/usr/bin/python3 scripts/jitter_spread.py \
	  default=$(SENSITIVITY_OUT)/runs/default_plain,$(SENSITIVITY_OUT)/runs/default \
	  paper=$(SENSITIVITY_OUT)/runs/paper_plain,$(SENSITIVITY_OUT)/runs/paper \
	  --out $(SENSITIVITY_OUT)/spread.md

# The rows (eval/configs/README.md): the project's default tracker (the primary, "tracker"),
# the paper's method as published ("paper"), the default without recovery and from a wrong
# start, then the baseline.
# EVAL_FLAGS: more options of handtrack eval, e.g. --no-pictures (the committed reference
# results carry no pictures: 24 MB a run).
EVAL_FLAGS ?=
eval: build $(if $(filter $(SYNTH_DIR),$(DATA)),data)
	@$(HANDTRACK) eval --data $(DATA) --out $(OUT) \
	  --config eval/configs/default.json --config eval/configs/paper.json \
	  --config eval/configs/no_recovery.json --config eval/configs/wrong_start.json $(EVAL_FLAGS)
	@if [ -f $(DATA)/contact_sheet.png ]; then cp $(DATA)/contact_sheet.png $(OUT)/; fi
	@/usr/bin/python3 scripts/plot_results.py $(OUT)
	@$(if $(TWO_HANDS_EVAL),$(MAKE) eval-two-hands OUT=$(OUT) EVAL_FLAGS="$(EVAL_FLAGS)")

# The two-hand set (synthtwohands) into $(OUT)/synthtwohands: the two-hand tracker
# (two_hands.json, the primary) and the single-hand default beside it, for accuracy and
# frame time in one run; then each hand alone (synthtwohands_alone), the default tracker told
# its side (eval/configs/right_hand.json, left_hand.json), into $(OUT)/synthtwohands_alone/right
# and .../left; the frame time of both against each hand alone in one process
# (handtrack time-two-hands); and the two against each other on the same frames
# (scripts/two_hands_vs_alone.py: $(OUT)/synthtwohands/vs_alone.md and .json). `make eval`
# runs it after the eval of the default DATA (TWO_HANDS_EVAL empty: not).
TWO_HANDS_EVAL ?= $(if $(filter $(SYNTH_DIR),$(DATA)),yes)
# $(call eval-alone,DATA,OUT): the hands alone of a two-hand set, the <seq>_right sequences
# with hands.side = right into OUT/right, the <seq>_left ones with left into OUT/left.
eval-alone = for side in right left; do \
	  seqs=$$(ls $(1) | grep "_$$side$$" | paste -sd, -); \
	  $(HANDTRACK) eval --data $(1) --out $(2)/$$side --sequences $$seqs \
	    --config eval/configs/$${side}_hand.json $(EVAL_FLAGS) && \
	  /usr/bin/python3 scripts/plot_results.py $(2)/$$side || exit 1; \
	done
# $(call time-two-hands,DATA,ALONE_DATA,OUT): the frame time of both against each hand
# alone, timed in one process (eval/run_time_two_hands.h), into OUT/frame_time_paired.json.
time-two-hands = $(HANDTRACK) time-two-hands --data $(1) --alone $(2) \
	  --config eval/configs/two_hands.json --right-config eval/configs/right_hand.json \
	  --left-config eval/configs/left_hand.json --out $(3)/frame_time_paired.json
eval-two-hands: build two-hands-data two-hands-alone-data
	@$(HANDTRACK) eval --data $(SYNTH2_DIR) --out $(OUT)/synthtwohands \
	  --config eval/configs/two_hands.json --config eval/configs/default.json $(EVAL_FLAGS)
	@/usr/bin/python3 scripts/plot_results.py $(OUT)/synthtwohands
	@$(call eval-alone,$(SYNTH2_ALONE_DIR),$(OUT)/synthtwohands_alone)
	@$(call time-two-hands,$(SYNTH2_DIR),$(SYNTH2_ALONE_DIR),$(OUT)/synthtwohands)
	@/usr/bin/python3 scripts/two_hands_vs_alone.py $(OUT)/synthtwohands \
	  $(OUT)/synthtwohands_alone/right $(OUT)/synthtwohands_alone/left \
	  --paired-time $(OUT)/synthtwohands/frame_time_paired.json

# The same on the two-hand development set: synthtwohands_dev into $(OUT)/synthtwohands_dev,
# each hand alone into $(OUT)/synthtwohands_dev_alone, vs_alone.md in the former.
eval-two-hands-dev: build two-hands-dev-data two-hands-dev-alone-data
	@$(HANDTRACK) eval --data $(SYNTH2_DEV_DIR) --out $(OUT)/synthtwohands_dev \
	  --config eval/configs/two_hands.json --config eval/configs/default.json $(EVAL_FLAGS)
	@/usr/bin/python3 scripts/plot_results.py $(OUT)/synthtwohands_dev
	@$(call eval-alone,$(SYNTH2_DEV_ALONE_DIR),$(OUT)/synthtwohands_dev_alone)
	@$(call time-two-hands,$(SYNTH2_DEV_DIR),$(SYNTH2_DEV_ALONE_DIR),$(OUT)/synthtwohands_dev)
	@/usr/bin/python3 scripts/two_hands_vs_alone.py $(OUT)/synthtwohands_dev \
	  $(OUT)/synthtwohands_dev_alone/right $(OUT)/synthtwohands_dev_alone/left \
	  --paired-time $(OUT)/synthtwohands_dev/frame_time_paired.json

# The paper's term ablation (Fig. 6) and leave-one-out, all sequences: of the project's
# default tracker into $(OUT)/ablation, of the paper's method as published into
# $(OUT)/ablation_paper.
ablation: build $(if $(filter $(SYNTH_DIR),$(DATA)),data)
	@$(HANDTRACK) ablate --data $(DATA) --out $(OUT)/ablation --config eval/configs/default.json
	@$(HANDTRACK) ablate --data $(DATA) --out $(OUT)/ablation_paper --config eval/configs/paper.json
	@/usr/bin/python3 scripts/plot_results.py $(OUT)

# How fast the labelled hands move, the development sets beside the test sets and the real
# Dexter 1 labels they were made from (scripts/label_motion.py), into $(OUT)/label_motion.md.
label-motion: data dev-data dev-fast-data two-hands-data
	@mkdir -p $(OUT)
	@/usr/bin/python3 scripts/label_motion.py $(DEV_DIR) $(DEV_FAST_DIR) $(SYNTH_DIR) datasets/dexter1_annotations \
	  $(SYNTH2_DEV_DIR) $(SYNTH2_DIR) --out $(OUT)/label_motion.md

# Single real frames of other sensors (tests/data/real_frames), into results/real_frames.
REAL_OUT ?= results/real_frames
real-frames: build
	@$(HANDTRACK) real-frames --data tests/data/real_frames --out $(REAL_OUT)

# htrack's published outputs on the real Dexter 1 (datasets/htrack_dexter1/) scored against
# the vendored labels (datasets/dexter1_annotations/) into results/htrack_dexter1: the
# figures of every report's "Published results on the real Dexter 1" table.
HTRACK_OUT ?= results/htrack_dexter1
htrack-dexter1: build
	@$(HANDTRACK) score --data datasets/dexter1_annotations --pred datasets/htrack_dexter1/htrack \
	  --out $(HTRACK_OUT) --name htrack --tips 8,24,20,16,12 --pred-axes neg-x
	@/usr/bin/python3 scripts/plot_results.py $(HTRACK_OUT)

# Real depth sequences without labels (tests/data/real_sequences), tracked into
# results/real_sequences: fingertips, poses, diagnostics, report, galleries, animations,
# fig_mask_iou.png (the model against the hand masks over time).
REAL_SEQ_OUT ?= results/real_sequences
# Then the same with the depth jittered by JITTER_MM, once per REAL_JITTER_SEEDS, into
# $(REAL_SEQ_OUT)/jitter/ (not committed), and how far each figure moved
# (scripts/track_spread.py: $(REAL_SEQ_OUT)/spread.md): one run of a real sequence is one
# sample of a chaotic figure.
REAL_JITTER_SEEDS ?= 1 2 3 4
real-sequences: build
	@$(HANDTRACK) track --data tests/data/real_sequences --out $(REAL_SEQ_OUT)
	@/usr/bin/python3 scripts/plot_results.py $(REAL_SEQ_OUT)
	@mkdir -p $(REAL_SEQ_OUT)/jitter
	@for s in $(REAL_JITTER_SEEDS); do \
	  echo "{\"preprocess\": {\"jitter_mm\": $(JITTER_MM), \"jitter_seed\": $$s}}" \
	    > $(REAL_SEQ_OUT)/jitter/seed$$s.json; \
	  $(HANDTRACK) track --data tests/data/real_sequences --out $(REAL_SEQ_OUT)/jitter/seed$$s \
	    --config $(REAL_SEQ_OUT)/jitter/seed$$s.json --no-pictures > /dev/null || exit 1; done
	@/usr/bin/python3 scripts/track_spread.py $(REAL_SEQ_OUT) \
	  $(foreach s,$(REAL_JITTER_SEEDS),$(REAL_SEQ_OUT)/jitter/seed$(s)) --out $(REAL_SEQ_OUT)/spread.md

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

# The unit tests (all but the long accuracy regression) built with AddressSanitizer and
# UndefinedBehaviorSanitizer, in their own build folder: -O1 with line tables (-g1) and
# assertions on (Eigen's index checks included); -O2 -g takes 1.5x as long to build.
test-sanitize: deps
	@cmake -S . -B $(SAN_DIR) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DHT_SANITIZE=ON -DHT_BUILD_TESTS=ON -DHT_BUILD_BENCHMARKS=OFF > $(SAN_DIR).configure.log 2>&1 || \
	  (cat $(SAN_DIR).configure.log; exit 1)
	@cmake --build $(SAN_DIR) -j$(JOBS)
	@cd $(SAN_DIR) && $(SAN_ENV) ctest --output-on-failure -j$(JOBS) -LE accuracy

# Each libFuzzer target (tests/fuzz) for FUZZ_SECONDS, from the committed seed corpus;
# new inputs go to $(FUZZ_DIR)/corpus, a crashing input to $(FUZZ_DIR)/artifacts.
fuzz:
	@bash scripts/install_deps.sh fuzz
	@cmake -S . -B $(FUZZ_DIR) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHT_FUZZ=ON -DHT_BUILD_TESTS=OFF -DHT_BUILD_BENCHMARKS=OFF > $(FUZZ_DIR).configure.log 2>&1 || \
	  (cat $(FUZZ_DIR).configure.log; exit 1)
	@cmake --build $(FUZZ_DIR) -j$(JOBS) --target $(FUZZ_TARGETS)
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_DIR)/corpus/$$t $(FUZZ_DIR)/artifacts && \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s" && \
	  $(SAN_ENV) $(FUZZ_DIR)/tests/fuzz/$$t -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_DIR)/artifacts/$$t- $(FUZZ_DIR)/corpus/$$t tests/fuzz/corpus/$$t \
	    > $(FUZZ_DIR)/$$t.log 2>&1 || { tail -n 60 $(FUZZ_DIR)/$$t.log; echo "fuzz: $$t FAILED (log: $(FUZZ_DIR)/$$t.log)"; exit 1; }; \
	  grep -E "^(stat::number_of_executed_units|Done)" $(FUZZ_DIR)/$$t.log; \
	done

# The README's Slurm job array (scripts/sweep_array.sbatch), 4 shards on a one-node Slurm
# started here (munged, slurmctld, slurmd; stopped afterwards): the merged sweep.csv must
# equal the unsharded one.
slurm-check: build
	@bash scripts/install_deps.sh slurm
	@bash scripts/slurm_check.sh $(HANDTRACK)

bench: build
	@for b in $(BUILD_DIR)/bench/*_benchmark; do [ -x "$$b" ] && "$$b" --benchmark_min_time=0.2; done; true

# How the frame time grows with image Gaussians, iterations and model Gaussians
# (committed as results/scaling/).
scaling: build
	@$(BUILD_DIR)/bench/tracker_benchmark --benchmark_filter='BM_Scale' --benchmark_min_time=0.3 \
	  --benchmark_repetitions=3 --benchmark_out=results/scaling/scaling.json --benchmark_out_format=json
	@/usr/bin/python3 scripts/plot_scaling.py results/scaling/scaling.json results/scaling/scaling.png

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log $(SAN_DIR) $(SAN_DIR).configure.log \
	  $(FUZZ_DIR) $(FUZZ_DIR).configure.log
