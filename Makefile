# Builds the SWI-Prolog foreign library for `pack_install/1` (see pack.pl) or by hand.
#   make            cargo build --release --features prolog, copy to lib/$(PACKSODIR)
#   make check      run the plunit suites against the built library
#   make install    (nothing more to do: the library is in the pack's lib directory)
# pack_install sets PACKSODIR (e.g. lib/x86_64-linux) and SOEXT; defaults work by hand.
CARGO ?= cargo
CARGO_TARGET_DIR ?= target
FEATURES ?= prolog
SOEXT ?= so
PACKSODIR ?= lib/$(shell swipl -g "current_prolog_flag(arch,A),write(A)" -t halt)
LIB = $(CARGO_TARGET_DIR)/release/libhowmodels.$(SOEXT)

all: $(PACKSODIR)/howmodels.$(SOEXT)

$(LIB): FORCE
	CARGO_TARGET_DIR=$(CARGO_TARGET_DIR) $(CARGO) build --release --lib --features $(FEATURES)

$(PACKSODIR)/howmodels.$(SOEXT): $(LIB)
	mkdir -p $(PACKSODIR)
	cp $(LIB) $@

check: $(LIB)
	prolog/run_tests.sh $(LIB)

install: all

clean:
	rm -rf lib

distclean: clean

.PHONY: all check install clean distclean FORCE
FORCE:
