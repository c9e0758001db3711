# howmodels: build, test and run the paper's experiment.
#
#   make demo    the main job: the paper's experiment end to end (in-memory knowledge base)
#   make test    every test: the lint gate (rustfmt, clippy -D warnings), Rust unit/integration
#                tests and the plunit suites, one summary
#   make build   release build of everything (CLI + SWI-Prolog foreign library, with RocksDB)
#   make bench   criterion benchmarks (speed); see README
#   make bench-kb the knowledge base against SWI-Prolog's rdf_db (bench/kb/bench.pl), 50k/500k/5M,
#                 each row beside oxigraph's in-memory store alone on the same triples (the floor)
#
# The cargo target directory is kept outside the clone so that the long RocksDB build is done
# once per machine; override with HOWMODELS_TARGET_DIR or CARGO_TARGET_DIR. `make build` links
# target/release/libhowmodels.so to the built library, so that `swipl` started at the repo root
# finds it with use_module(prolog/how_models).
#
# pack_install/1,2 (see pack.pl) runs `make`, `make check` and `make install` here with
# PACKSODIR and SOEXT set. Then: the set-up only checks (a pack build never runs apt-get or sudo;
# it stops naming what to install), only the foreign library is built (without RocksDB), `make
# check` is a smoke test of seconds (prolog/tests/smoke.pl), and `make install` copies the
# library, stripped of debug info, to $(PACKSODIR)/howmodels.$(SOEXT), which prolog/how_models.pl
# loads when it is loaded from the installed pack. Every script is run through its interpreter,
# since pack_install's copy of a checkout loses the run bits.

HOWMODELS_TARGET_DIR ?= $(HOME)/.cache/howmodels/target
export CARGO_TARGET_DIR ?= $(HOWMODELS_TARGET_DIR)
CARGO ?= cargo
SOEXT ?= so
ifdef PACKSODIR
FEATURES ?= prolog
SETUP_FLAGS := --check
# The pack needs the foreign library only (the root package), not the CLI.
PACKAGES := -p howmodels
else
# Everything, as CI builds and tests it.
FEATURES ?= prolog,rocksdb
endif
# The main job runs on the in-memory store: no RocksDB build on a newcomer's first run.
DEMO_FEATURES ?= prolog
OUT ?= out
RELEASE := $(CARGO_TARGET_DIR)/release
LIB := $(RELEASE)/libhowmodels.$(SOEXT)

.PHONY: all setup build build-demo link test lint test-rust test-prolog check demo bench bench-kb install clean distclean

all: build

setup:
	@bash scripts/setup.sh $(SETUP_FLAGS)

# The workspace's default members: every crate (the root package is the foreign library).
PACKAGES ?=

build: setup
	$(CARGO) build --release $(PACKAGES) --features $(FEATURES)
ifndef PACKSODIR
	@$(MAKE) --no-print-directory link
endif
	@echo "CLI: $(RELEASE)/howmodels   foreign library: $(LIB)"

build-demo: setup
	$(CARGO) build --release --features $(DEMO_FEATURES)
	@$(MAKE) --no-print-directory link

link:
	@if [ "$(abspath $(RELEASE))" != "$(abspath target/release)" ]; then \
	  mkdir -p target/release && ln -sf "$(abspath $(LIB))" target/release/libhowmodels.$(SOEXT); fi

# Installs the test prerequisites (scripts/setup-test.sh), runs both suites and prints one
# summary of what ran and what was skipped, ending "N passed, M failed" (scripts/test.sh).
test: build
	@CARGO="$(CARGO)" bash scripts/test.sh $(FEATURES) $(LIB)

# rustfmt's style, clippy and rustdoc with warnings as errors, the docs' paths and no import
# circle between files (part of `make test`).
lint:
	$(CARGO) fmt --all --check
	$(CARGO) clippy --release --workspace --all-targets --features $(FEATURES) -- -D warnings
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --release --workspace --no-deps --features $(FEATURES)
	python3 scripts/check_doc_paths.py
	python3 scripts/check_import_cycles.py

test-rust:
	$(CARGO) test --release --features $(FEATURES)

test-prolog:
	sh prolog/run_tests.sh $(LIB)

# In a pack build: the smoke test (seconds); in a checkout: the plunit suites.
ifdef PACKSODIR
check:
	HOWMODELS_FOREIGN="$(abspath $(LIB))" swipl -q prolog/tests/smoke.pl
else
check: test-prolog
endif

demo: build-demo
	bash scripts/demo.sh $(RELEASE) $(OUT)

bench: setup
	$(CARGO) bench -p howmodels-core --bench kernels

KB_BENCH_SIZES ?= 50000 500000 5000000
# Each size in a process of its own; first oxigraph's store alone on the same triples (the floor,
# crates/kb/examples/oxigraph_floor.rs), whose figures bench.pl prints beside its own rows.
bench-kb: build-demo
	@$(CARGO) build -q --release -p howmodels-kb --example oxigraph_floor
	@floor=$$(mktemp); trap 'rm -f $$floor' EXIT; \
	for n in $(KB_BENCH_SIZES); do \
	  $(RELEASE)/examples/oxigraph_floor --tsv $$n > $$floor || exit 1; \
	  HOWMODELS_FLOOR=$$floor HOWMODELS_FOREIGN=$(abspath $(LIB)) swipl bench/kb/bench.pl $$n || exit 1; \
	done

# The installed library without debug info (the build keeps line tables for backtraces).
install:
	@if [ -n "$(PACKSODIR)" ]; then \
	  mkdir -p $(PACKSODIR) && cp $(LIB) $(PACKSODIR)/howmodels.$(SOEXT) && \
	  { strip --strip-debug $(PACKSODIR)/howmodels.$(SOEXT) 2>/dev/null || \
	    echo "install: no strip on the PATH; $(PACKSODIR)/howmodels.$(SOEXT) keeps its debug info" >&2; }; fi

clean:
	rm -rf lib $(OUT)

distclean: clean
