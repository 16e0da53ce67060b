# quadsplit front door. `make demo` and `make test` work on a fresh Debian machine:
# they install missing Debian packages, configure and build Release, then run.
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps test-deps bench-deps build demo test bench bench-scale paper sanitize fuzz-build fuzz fuzz-ci stress clean

all: build

deps:
	@scripts/install-deps.sh build

test-deps:
	@scripts/install-deps.sh test

bench-deps:
	@scripts/install-deps.sh bench

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@scripts/demo.sh $(BUILD)

test: test-deps build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer.
sanitize: test-deps
	cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DQUADSPLIT_SANITIZE=ON -DQUADSPLIT_BUILD_BENCH=OFF
	cmake --build build-asan -j $(JOBS)
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp ctest --test-dir build-asan --output-on-failure -j $(JOBS)

# libFuzzer targets (fuzz/, a separate clang build in build-fuzz): every target
# for FUZZ_SECONDS (make fuzz) or FUZZ_CI_SECONDS (make fuzz-ci, bounded, in CI).
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 600
FUZZ_CI_SECONDS ?= 45
fuzz-build:
	@scripts/install-deps.sh fuzz
	CXX=clang++-14 cmake -S fuzz -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build $(FUZZ_BUILD) -j $(JOBS)

fuzz: fuzz-build
	scripts/run-fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

fuzz-ci: fuzz-build
	FUZZ_SEED=1 scripts/run-fuzz.sh $(FUZZ_BUILD) $(FUZZ_CI_SECONDS)

# The adversarial stress campaign (tests/stress): STRESS_COUNT domains or
# STRESS_SECONDS, whichever ends first, on STRESS_THREADS threads; failures
# are written to stress-failures/ as .poly files.
STRESS_COUNT ?= 100000
STRESS_SECONDS ?= 5400
STRESS_THREADS ?= $(JOBS)
stress: build
	$(BUILD)/tests/stress/quadsplit_stress --count $(STRESS_COUNT) --seconds $(STRESS_SECONDS) \
	  --threads $(STRESS_THREADS) --out stress-failures

# `make bench`: the Google Benchmark stage micro-benchmarks, then the scale series.
bench: build bench-deps
	$(BUILD)/bench/quadsplit_bench
	$(MAKE) bench-scale

# Scale series 1e3..1e6 quads (square, two holes, airfoil) against Gmsh; rewrites docs/benchmarks.md and
# docs/images/benchmarks.png. BENCH_SCALE_FLAGS=--with-1e7 adds 1e7 quads, --no-gmsh skips Gmsh.
bench-scale: build bench-deps
	/usr/bin/python3 scripts/bench-scale.py --cli $(BUILD)/quadsplit $(BENCH_SCALE_FLAGS)

# The paper's Table 1 beside ours: rewrites docs/paper.md and docs/images/paper/.
paper: build bench-deps
	/usr/bin/python3 scripts/paper-table.py --cli $(BUILD)/quadsplit

clean:
	rm -rf $(BUILD)
