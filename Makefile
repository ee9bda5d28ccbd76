# NNSVolume: the README's commands.
#
#   make demo      renders the built-in dataset to a PNG and prints its path
#   make bench     builds, runs the benchmarks and writes docs/benchmarks.md (BENCH_QUICK=1: quick)
#   make test      builds and runs the whole test suite headless (under Xvfb)
#   make build     installs missing Debian packages, configures and builds into build/
#   make install   installs into /usr/local, or PREFIX=... (also on an existing build)
#   make test-vtk91  builds and tests against Debian's plain VTK 9.1 (part of make test)
#   make test-sanitize  the whole suite with AddressSanitizer + UBSan (build-asan/)
#   make test-fuzz   replays the fuzz corpus, then fuzzes the sort FUZZ_RUNS inputs (build-fuzz/)
#
# Debian's VTK and ParaView are built for X only (no OSMesa, no EGL), so every render, in
# the tests too, runs on Mesa's llvmpipe inside an Xvfb server: each command below that
# renders starts its own, on a display Xvfb picks itself (Module/with-xvfb.sh says why not
# xvfb-run -a).  ctest runs every test once: a test that fails fails `make test`.

BUILD_DIR ?= build
PREFIX ?= /usr/local
PYTHON := /usr/bin/python3
CMAKE_ARGS ?=
JOBS ?= $(shell nproc)
XVFB := sh $(CURDIR)/Module/with-xvfb.sh
DEMO_PNG := $(BUILD_DIR)/nnsvolume-demo.png
# The plain-VTK configuration: Debian's VTK 9.1 unpacked into a private prefix.
MULTIARCH := $(shell gcc -print-multiarch 2>/dev/null || echo x86_64-linux-gnu)
VTK91 := $(CURDIR)/$(BUILD_DIR)/vtk9.1
VTK91_LIB := $(VTK91)/prefix/usr/lib/$(MULTIARCH)
VTK91_ENV := LD_LIBRARY_PATH=$(VTK91_LIB)

.PHONY: all deps fuzz-deps configure build demo bench test test-vtk91 test-sanitize test-fuzz install clean

all: build

deps:
	@sh Module/install-dependencies.sh

$(BUILD_DIR)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD_DIR) -G Ninja \
	  -DCMAKE_BUILD_TYPE=Release \
	  -DCMAKE_INSTALL_PREFIX=$(PREFIX) \
	  -DPython3_EXECUTABLE=$(PYTHON) \
	  -DBUILD_TESTING=ON \
	  $(CMAKE_ARGS)

configure: deps $(BUILD_DIR)/build.ninja

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	@$(XVFB) $(BUILD_DIR)/bin/nnsvolume render -o $(DEMO_PNG)

bench: build
	$(XVFB) $(PYTHON) Testing/Benchmarks/run_benchmarks.py --build-dir $(BUILD_DIR) $(if $(filter 1,$(BENCH_QUICK)),--quick)

test: build
	cd $(BUILD_DIR) && $(XVFB) ctest --output-on-failure -j $(JOBS)
	$(MAKE) test-vtk91

# The same sources against Debian's plain VTK 9.1, for VTK users without ParaView.
test-vtk91: deps
	sh Module/setup-vtk91.sh $(VTK91)/prefix
	$(VTK91_ENV) cmake -S . -B $(VTK91)/build -G Ninja \
	  -DCMAKE_BUILD_TYPE=Release \
	  -DPython3_EXECUTABLE=$(PYTHON) \
	  -DBUILD_TESTING=ON \
	  -DVTK_DIR=$(VTK91_LIB)/cmake/vtk-9.1 \
	  -DNNSVOLUME_TEST_PYTHONPATH=$(VTK91)/prefix/usr/lib/python3/dist-packages \
	  -DNNSVOLUME_TEST_LIBRARY_PATH=$(VTK91_LIB)
	$(VTK91_ENV) cmake --build $(VTK91)/build -j $(JOBS)
	cd $(VTK91)/build && $(VTK91_ENV) $(XVFB) ctest --output-on-failure -j $(JOBS)

# Our code built with ASan and UBSan (VTK's libraries are not instrumented); Python and
# pvpython tests preload the runtimes (with detect_leaks=0: the interpreter does not free
# its objects at exit).  The C++ tests run with LeakSanitizer on and no suppression
# (Testing/Sanitizers/lsan.supp holds only VTK reader leaks that the fuzzer reaches).
SANITIZE_DIR := build-asan
SANITIZE_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/Testing/Sanitizers/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
test-sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -G Ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DPython3_EXECUTABLE=$(PYTHON) \
	  -DBUILD_TESTING=ON \
	  -DNNSVOLUME_SANITIZE=ON
	$(SANITIZE_ENV) cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && $(SANITIZE_ENV) $(XVFB) ctest --output-on-failure -j $(JOBS)

# libFuzzer on the sort (Testing/Fuzz/FuzzSort.cxx), our code built by Clang with ASan and
# UBSan; only the harness and the Sorting module are built.  The corpus in the repository
# is replayed first (every seed must pass), then the fuzzer runs FUZZ_RUNS inputs from
# FUZZ_SEED on a scratch copy of it, so new inputs never land in the source tree.  Any
# crash, leak, UBSan report, broken check (abort), timeout or out-of-memory fails the
# target; the input is left in $(FUZZ_DIR)/findings/.
FUZZ_DIR := build-fuzz
# The run is reproducible: a fixed seed and a fixed number of inputs (FUZZ_SECONDS only
# caps it).  FUZZ_SEED=0 FUZZ_RUNS=-1 FUZZ_SECONDS=600 make test-fuzz explores at random.
FUZZ_SEED ?= 1
FUZZ_RUNS ?= 12000
FUZZ_SECONDS ?= 300
FUZZ_JOBS ?= 2
FUZZ_HARNESS := $(FUZZ_DIR)/Testing/Fuzz/NNSVolumeFuzzSort
FUZZ_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/Testing/Sanitizers/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
FUZZ_FLAGS := -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
fuzz-deps: deps
	@sh Module/install-dependencies.sh --fuzz
test-fuzz: fuzz-deps
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(FUZZ_DIR) -G Ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DPython3_EXECUTABLE=$(PYTHON) \
	  -DBUILD_TESTING=OFF \
	  -DNNSVOLUME_WRAP_PYTHON=OFF \
	  -DNNSVOLUME_BUILD_PARAVIEW_PLUGIN=OFF \
	  -DNNSVOLUME_FUZZ=ON
	cmake --build $(FUZZ_DIR) -j $(FUZZ_JOBS) --target NNSVolumeFuzzSort
	$(FUZZ_ENV) $(FUZZ_HARNESS) $(FUZZ_FLAGS) Testing/Fuzz/corpus/*
	rm -rf $(FUZZ_DIR)/corpus $(FUZZ_DIR)/findings
	mkdir -p $(FUZZ_DIR)/corpus $(FUZZ_DIR)/findings
	cp Testing/Fuzz/corpus/* $(FUZZ_DIR)/corpus/
	$(FUZZ_ENV) $(FUZZ_HARNESS) $(FUZZ_FLAGS) -seed=$(FUZZ_SEED) -runs=$(FUZZ_RUNS) \
	  -max_total_time=$(FUZZ_SECONDS) \
	  -artifact_prefix=$(CURDIR)/$(FUZZ_DIR)/findings/ $(FUZZ_DIR)/corpus

# PREFIX on an existing build tree too: the tree is configured again for it (the
# library's RPATH and the Python package's folder depend on the prefix), then installed.
install: build
	cmake -S . -B $(BUILD_DIR) -DCMAKE_INSTALL_PREFIX=$(PREFIX)
	cmake --build $(BUILD_DIR) -j $(JOBS)
	cmake --install $(BUILD_DIR)
	-ldconfig

clean:
	rm -rf $(BUILD_DIR)
