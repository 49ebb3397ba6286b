# GRANULAR-STRIBECK: thin driver around CMake/CTest.  `make demo`, `make test`.
BUILD  ?= build
NPROC  := $(shell nproc 2>/dev/null || echo 2)
PYTHON := /usr/bin/python3

# ccache hits across clones in other folders; Open MPI as root (CI runs as root)
export CCACHE_BASEDIR := $(CURDIR)
export OMPI_ALLOW_RUN_AS_ROOT := 1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM := 1

.PHONY: all deps configure build test demo bench longrun clean

all: build

deps:
	@scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_ARGS)

configure: $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j$(NPROC)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(NPROC) -LE long
	@grep -h '^SKIP: ' $(BUILD)/Testing/Temporary/LastTest.log 2>/dev/null | sed 's/^/make test: skipped test: /' || true
	@if [ -d analysis/tests ]; then \
	  cd analysis && $(PYTHON) -m pytest -q; fi

demo: build
	scripts/demo.sh $(BUILD)

# throughput of the pair styles, side by side (doc/benchmarks.md); BENCH=quick: ~4 min
BENCH ?= full
bench: build
	bench/bench.sh $(BUILD) $(BENCH)

# the long checks (doc/reliability.md), not part of `make test`: the ctest tests labelled
# long (ranks_stats) and a quick-scene SH shear run of 1e6 steps (its 1e5-step version is
# in make test: ctest -R longrun)
LONGRUN_STEPS ?= 1000000
longrun: build
	nice -n 19 ctest --test-dir $(BUILD) --output-on-failure -L long
	nice -n 19 tests/longrun.sh $(BUILD) $(LONGRUN_STEPS)

clean:
	rm -rf $(BUILD)
