# GRANULAR-STRIBECK: thin driver around CMake/CTest.  `make demo`, `make test`.
BUILD  ?= build
NPROC  := $(shell nproc 2>/dev/null || echo 2)
PYTHON := /usr/bin/python3

# ccache hits across clones in other folders; Open MPI as root (CI runs as root)
export CCACHE_BASEDIR := $(CURDIR)
export OMPI_ALLOW_RUN_AS_ROOT := 1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM := 1

.PHONY: all deps configure build test demo bench longrun clean test-cluster test-matrix test-asan valgrind

all: build

# what each target needs from Debian, installed when missing (scripts/install-deps.sh)
deps:
	@scripts/install-deps.sh build

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_ARGS)

configure: $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j$(NPROC)

test: build
	@scripts/install-deps.sh analysis test study
	ctest --test-dir $(BUILD) --output-on-failure -j$(NPROC) -LE long
	@grep -h '^SKIP: ' $(BUILD)/Testing/Temporary/LastTest.log 2>/dev/null | sed 's/^/make test: skipped test: /' || true
	@if [ -d analysis/tests ]; then \
	  cd analysis && $(PYTHON) -m pytest -q; fi
	@if [ -f study/pytest.ini ]; then cd study && $(PYTHON) -m pytest -q; fi
	@# the study's own tests (its workflow), on this build: a ctest project of study/
	@if [ -f study/tests/CMakeLists.txt ]; then \
	  cmake -S study/tests -B $(BUILD)/study-tests -DGS_BUILD=$(abspath $(BUILD)) > /dev/null && \
	  ctest --test-dir $(BUILD)/study-tests --output-on-failure -j$(NPROC) && \
	  { grep -h '^SKIP: ' $(BUILD)/study-tests/Testing/Temporary/LastTest.log 2>/dev/null | sed 's/^/make test: skipped study test: /' || true; }; fi

demo: build
	@scripts/install-deps.sh analysis
	scripts/demo.sh $(BUILD)

# throughput of the pair styles, side by side (doc/benchmarks.md); BENCH=quick: ~4 min
BENCH ?= full
bench: build
	@scripts/install-deps.sh analysis
	bench/bench.sh $(BUILD) $(BENCH)

# the long checks (doc/reliability.md), not part of `make test`: the ctest tests labelled
# long (ranks_stats) and a quick-scene SH shear run of 1e6 steps (its 1e5-step version is
# in make test: ctest -R longrun)
LONGRUN_STEPS ?= 1000000
longrun: build
	@scripts/install-deps.sh analysis test study
	nice -n 19 ctest --test-dir $(BUILD) --output-on-failure -L long
	nice -n 19 tests/longrun.sh $(BUILD) $(LONGRUN_STEPS)

# Builds, versions, sanitizers (doc/reliability.md).  Every one has its own build folder
# (each LAMMPS build in it is cold the first time: 15-40 min on 2 busy cores).
# NICE=nice -n 19: what the LAMMPS builds and test runs of these targets run under
NICE ?=
CLUSTER_BUILD    ?= build-cluster
CLUSTER_PACKAGES ?= KSPACE,OPENMP,MOLECULE,RIGID

# the suite against a cluster-style LAMMPS (KSPACE with FFTW3, OPENMP, MOLECULE, RIGID)
test-cluster: deps
	@scripts/install-deps.sh cluster analysis test study
	cmake -S . -B $(CLUSTER_BUILD) -D STOCK_LAMMPS_PACKAGES=$(CLUSTER_PACKAGES) $(CMAKE_ARGS)
	$(NICE) cmake --build $(CLUSTER_BUILD) -j$(NPROC)
	$(NICE) ctest --test-dir $(CLUSTER_BUILD) --output-on-failure -j$(NPROC) -LE long
	@grep -h '^SKIP: ' $(CLUSTER_BUILD)/Testing/Temporary/LastTest.log 2>/dev/null | sed 's/^/make test-cluster: skipped test: /' || true

# the suite against each LAMMPS version of MATRIX (build-matrix/VERSION/ each; the primary
# version reuses $(BUILD)); summary in build-matrix/summary.txt
MATRIX ?= 20220106.git7586adbb6a+ds1-2 20250204+dfsg.1-2 20260704+dfsg-2
test-matrix: deps
	@scripts/install-deps.sh analysis test study
	$(NICE) scripts/test-matrix.sh $(MATRIX)

# the suite with the plugin and the test programs built with -fsanitize=address,undefined,
# against the (unsanitized) LAMMPS of $(BUILD)
ASAN_BUILD ?= build-asan
test-asan: build
	@scripts/install-deps.sh analysis test study
	cmake -S . -B $(ASAN_BUILD) -D GRANULAR_STRIBECK_SANITIZE=on \
	  -D LAMMPS_SOURCE_DIR=$(firstword $(wildcard $(CURDIR)/$(BUILD)/_deps/lammps-*/src)) \
	  -D LAMMPS_BINARY_DIR=$(CURDIR)/$(BUILD)/_deps/lammps-build $(CMAKE_ARGS)
	cmake --build $(ASAN_BUILD) -j$(NPROC)
	$(NICE) ctest --test-dir $(ASAN_BUILD) --output-on-failure -j$(NPROC) -LE long
	@grep -h '^SKIP: ' $(ASAN_BUILD)/Testing/Temporary/LastTest.log 2>/dev/null | sed 's/^/make test-asan: skipped test: /' || true

# a short SH shear run (examples/shear/in.shear) under valgrind memcheck
valgrind: build
	@scripts/install-deps.sh valgrind
	$(NICE) scripts/valgrind-shear.sh $(BUILD)

clean:
	rm -rf $(BUILD)
