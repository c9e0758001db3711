# howmodels: build, test and run the paper's experiment.
#
#   make demo    the main job: the paper's experiment end to end (in-memory knowledge base)
#   make test    every test: Rust unit/integration tests and the plunit suites
#   make build   release build of everything (CLI + SWI-Prolog foreign library, with RocksDB)
#   make bench   criterion benchmarks (speed); see README
#
# The cargo target directory is kept outside the clone so that the long RocksDB build is done
# once per machine; override with HOWMODELS_TARGET_DIR or CARGO_TARGET_DIR.

HOWMODELS_TARGET_DIR ?= $(HOME)/.cache/howmodels/target
export CARGO_TARGET_DIR ?= $(HOWMODELS_TARGET_DIR)
CARGO ?= cargo
# Everything, as CI builds and tests it.
FEATURES ?= prolog,rocksdb
# The main job runs on the in-memory store: no RocksDB build on a newcomer's first run.
DEMO_FEATURES ?= prolog
OUT ?= out
RELEASE := $(CARGO_TARGET_DIR)/release

.PHONY: all setup build build-demo test test-rust test-prolog demo bench clean-out

all: build

setup:
	@bash scripts/setup.sh

build: setup
	$(CARGO) build --release --features $(FEATURES)
	@echo "CLI: $(RELEASE)/howmodels   foreign library: $(RELEASE)/libhowmodels.so"

build-demo: setup
	$(CARGO) build --release --features $(DEMO_FEATURES)

test: build test-rust test-prolog

test-rust:
	$(CARGO) test --release --features $(FEATURES)

test-prolog:
	@if [ -x prolog/run_tests.sh ]; then prolog/run_tests.sh $(RELEASE)/libhowmodels.so; else echo "no plunit suites yet"; fi

demo: build-demo
	bash scripts/demo.sh $(RELEASE) $(OUT)

bench: setup
	$(CARGO) bench --bench kernels

clean-out:
	rm -rf $(OUT)
