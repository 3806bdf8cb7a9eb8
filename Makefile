# Thin wrapper around CMake. `make eval` is the main job, `make test` the test suite;
# every target installs missing Debian packages first (scripts/install_deps.sh).
BUILD_DIR ?= build
JOBS      ?= 2
SEED      ?= 1
SYNTH_DIR ?= data/synthdexter
DATA      ?= $(SYNTH_DIR)
OUT       ?= results/latest
HANDTRACK := $(BUILD_DIR)/eval/handtrack
MAKEFLAGS += --no-print-directory

.PHONY: all deps build eval ablation real-frames test bench scaling data clean

all: build

deps:
	@bash scripts/install_deps.sh

build: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DHT_BUILD_TESTS=ON -DHT_BUILD_BENCHMARKS=ON > $(BUILD_DIR).configure.log 2>&1 || \
	  (cat $(BUILD_DIR).configure.log; exit 1)
	@cmake --build $(BUILD_DIR) -j$(JOBS)

# The synthetic benchmark, regenerated only when the generator, its inputs or the seed change.
data: build
	@bash scripts/make_synthdexter.sh $(HANDTRACK) $(SYNTH_DIR) $(SEED)

eval: build $(if $(filter $(SYNTH_DIR),$(DATA)),data)
	@$(HANDTRACK) eval --data $(DATA) --out $(OUT) \
	  --config eval/configs/paper.json --config eval/configs/no_recovery.json \
	  --config eval/configs/wrong_start.json
	@if [ -f $(DATA)/contact_sheet.png ]; then cp $(DATA)/contact_sheet.png $(OUT)/; fi
	@/usr/bin/python3 scripts/plot_results.py $(OUT)

# The paper's term ablation (Fig. 6) and leave-one-out, all sequences, into $(OUT)/ablation.
ablation: build $(if $(filter $(SYNTH_DIR),$(DATA)),data)
	@$(HANDTRACK) ablate --data $(DATA) --out $(OUT)/ablation
	@/usr/bin/python3 scripts/plot_results.py $(OUT)

# Single real frames of other sensors (tests/data/real_frames), into results/real_frames.
REAL_OUT ?= results/real_frames
real-frames: build
	@$(HANDTRACK) real-frames --data tests/data/real_frames --out $(REAL_OUT)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

bench: build
	@for b in $(BUILD_DIR)/bench/*_benchmark; do [ -x "$$b" ] && "$$b" --benchmark_min_time=0.2; done; true

# How the frame time grows with image Gaussians, iterations and model Gaussians
# (committed as results/scaling/).
scaling: build
	@$(BUILD_DIR)/bench/tracker_benchmark --benchmark_filter='BM_Scale' --benchmark_min_time=0.3 \
	  --benchmark_repetitions=3 --benchmark_out=results/scaling/scaling.json --benchmark_out_format=json
	@/usr/bin/python3 scripts/plot_scaling.py results/scaling/scaling.json results/scaling/scaling.png

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log
