# olesim build.  `make` builds build/olesim; `make test` runs the whole suite.
CC      ?= cc
PKGS    := arpack fftw3 yaml-0.1 lapacke
PKG_CFLAGS := $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   := $(shell pkg-config --libs $(PKGS) 2>/dev/null || echo -larpack -lfftw3 -lyaml -llapacke)
CFLAGS  ?= -O2 -g
# override: CFLAGS given on the command line (make sanitize / fuzz) keep these
override CFLAGS += -std=c11 -D_POSIX_C_SOURCE=200809L -Wall -Wextra -Iinclude -Isrc -I/usr/include/suitesparse $(PKG_CFLAGS)
LDLIBS  := -lsundials_ida -lsundials_cvode -lsundials_sunlinsolklu -lsundials_sunmatrixsparse \
           -lsundials_nvecserial -lsundials_generic -lklu -lamd -lcolamd -lbtf -lsuitesparseconfig \
           $(PKG_LIBS) -lopenblas -lm -pthread
BUILD   := build
VERSION := $(shell sed -n 's/^\#define OLESIM_VERSION "\(.*\)"/\1/p' include/olesim.h)
SOMAJOR := $(firstword $(subst ., ,$(VERSION)))

# install layout (make install PREFIX=... DESTDIR=...); the program finds its data in DATADIR
PREFIX  ?= /usr/local
BINDIR  ?= $(PREFIX)/bin
LIBDIR  ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
DATADIR ?= $(PREFIX)/share/olesim
MANDIR  ?= $(PREFIX)/share/man/man1
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
PYTHONDIR ?= $(PREFIX)/lib/python3/dist-packages

# src/ in folders by layer (docs/architecture.md), lowest first; a folder includes only from those before it
LAYERS  := base numeric input model system reduce integrate post validate output api cli
SRC_HDR := $(foreach l,$(LAYERS),$(wildcard src/$(l)/*.h))
LIB_SRC := $(filter-out src/cli/%,$(foreach l,$(LAYERS),$(wildcard src/$(l)/*.c)))
CLI_SRC := $(wildcard src/cli/*.c)
LIB_OBJ := $(patsubst src/%.c,$(BUILD)/obj/%.o,$(LIB_SRC))
PIC_OBJ := $(patsubst src/%.c,$(BUILD)/pobj/%.o,$(LIB_SRC))
CLI_OBJ := $(patsubst src/%.c,$(BUILD)/obj/%.o,$(CLI_SRC))
TEST_SRC := $(wildcard tests/*.c)
TEST_OBJ := $(TEST_SRC:tests/%.c=$(BUILD)/tobj/%.o)
BENCH_SRC := $(wildcard bench/*.c)

.PHONY: bench-cms bench-montecarlo bench-modal all test demo demo-all validate route-example bench clean deps sanitize fuzz shared install uninstall dist FORCE
all: $(BUILD)/olesim

deps:
	@bash scripts/install-deps.sh

# the vector kernels and the band solver are streaming loops: let the compiler vectorize them
FAST_OBJ := numeric/nvector_ops.o numeric/band.o integrate/integrate_newmark.o integrate/cms_newmark.o reduce/cms_system.o reduce/cms_newton.o
$(addprefix $(BUILD)/obj/,$(FAST_OBJ)) $(addprefix $(BUILD)/pobj/,$(FAST_OBJ)): CFLAGS += -O3 -ffp-contract=fast
# the build-time data folder (src/base/datadir.c); the stamp changes only when DATADIR does
$(BUILD)/obj/base/datadir.o $(BUILD)/pobj/base/datadir.o: CFLAGS += -DOLESIM_DATADIR_DEFAULT='"$(DATADIR)"'
$(BUILD)/obj/base/datadir.o $(BUILD)/pobj/base/datadir.o: $(BUILD)/datadir.stamp
$(BUILD)/datadir.stamp: FORCE | $(BUILD)/obj
	@echo '$(DATADIR)' | cmp -s - $@ || echo '$(DATADIR)' > $@
$(BUILD)/obj/%.o: src/%.c $(wildcard include/*.h) $(SRC_HDR) | $(BUILD)/obj
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -c $< -o $@
# the shared library's objects: position-independent (the program and libolesim.a use the others)
$(BUILD)/pobj/%.o: src/%.c $(wildcard include/*.h) $(SRC_HDR) | $(BUILD)/pobj
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -fPIC -c $< -o $@
$(BUILD)/tobj/%.o: tests/%.c $(wildcard include/*.h tests/*.h tests/fuzz/*.c) $(SRC_HDR) $(BUILD)/test_list.h | $(BUILD)/tobj
	$(CC) $(CFLAGS) -I$(BUILD) -c $< -o $@
$(BUILD)/obj $(BUILD)/tobj $(BUILD)/pobj:
	mkdir -p $@
$(BUILD)/libolesim.a: $(LIB_OBJ)
	ar rcs $@ $^
$(BUILD)/libolesim.so.$(VERSION): $(PIC_OBJ)
	$(CC) $(CFLAGS) -shared -Wl,-soname,libolesim.so.$(SOMAJOR) -o $@ $^ $(LDLIBS)
shared: $(BUILD)/libolesim.so.$(VERSION)
$(BUILD)/olesim.pc: olesim.pc.in Makefile FORCE | $(BUILD)/obj
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(LIBDIR)|g' -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|g' \
	    -e 's|@DATADIR@|$(DATADIR)|g' -e 's|@VERSION@|$(VERSION)|g' -e 's|@PKGS@|$(PKGS)|g' \
	    -e 's|@LIBS_PRIVATE@|$(filter-out $(PKG_LIBS),$(LDLIBS))|g' $< > $@.tmp && mv $@.tmp $@
$(BUILD)/olesim: $(CLI_OBJ) $(BUILD)/libolesim.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
# test registry: every TEST(name) in tests/*.c
$(BUILD)/test_list.h: $(TEST_SRC) | $(BUILD)/obj
	grep -ho '^TEST([a-z0-9_]*)' $(TEST_SRC) | sed 's/^TEST(\(.*\))/T(\1)/' > $@.tmp && mv $@.tmp $@
$(BUILD)/unit_tests: $(TEST_OBJ) $(BUILD)/libolesim.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
# the step API's co-simulation example (examples/cosim.c), against this build's library
$(BUILD)/cosim: examples/cosim.c examples/outside_pantograph.h include/olesim.h $(BUILD)/libolesim.a
	$(CC) $(CFLAGS) -o $@ examples/cosim.c $(BUILD)/libolesim.a $(LDLIBS)
$(BUILD)/bench_%: bench/%.c $(BUILD)/libolesim.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

test: deps $(BUILD)/olesim $(BUILD)/unit_tests $(BUILD)/libolesim.so.$(VERSION) $(BUILD)/cosim
	@bash scripts/run-tests.sh

demo: deps $(BUILD)/olesim
	@mkdir -p out
	$(BUILD)/olesim validate --json out/validation.json
	@echo "JSON: out/validation.json; plots: out/en50318-2002-250/ and out/en50318-2002-300/"

# every model in models/, each run with its plots (OLESIM_DEMO_ARGS="--integrator newmark" for a quick look)
demo-all: deps $(BUILD)/olesim
	@bash scripts/demo-all.sh


# the 20 km imitation route with one and with two pantographs (scripts/route-example.sh)
route-example: $(BUILD)/olesim
	bash scripts/route-example.sh

validate: $(BUILD)/olesim
	$(BUILD)/olesim validate --json $(BUILD)/validate.json

bench: $(BUILD)/olesim $(BENCH_SRC:bench/%.c=$(BUILD)/bench_%)
	@bash bench/run.sh

# the component-mode benchmarks alone (bench/cms.sh): the targets against the full model, basis cost, long line, profile
bench-cms: $(BUILD)/olesim $(BENCH_SRC:bench/%.c=$(BUILD)/bench_%)
	@out=bench/results/$$(date -u +%Y%m%dT%H%MZ)-cms; \
	{ echo "# olesim component-mode benchmark $$(basename $$out)"; echo; \
	  echo "machine: $$(nproc) cores, $$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); one core per case"; } > $$out.md; \
	bash bench/cms.sh $$out && cat $$out.md

# the Monte Carlo's targets alone (bench/montecarlo.sh): per-sample overhead, 100 samples at -j 2, the ideal line's percentile
bench-montecarlo: $(BUILD)/olesim $(BUILD)/bench_generator
	@bash bench/montecarlo.sh

# the modal path's benchmarks alone (bench/modal.sh): eigen-solve, cache, modal against full, crossing
bench-modal: $(BUILD)/olesim $(BENCH_SRC:bench/%.c=$(BUILD)/bench_%)
	@out=bench/results/$$(date -u +%Y%m%dT%H%MZ)-modal; \
	{ echo "# olesim modal benchmark $$(basename $$out)"; echo; \
	  echo "machine: $$(nproc) cores, $$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); one core per case"; } > $$out.md; \
	bash bench/modal.sh $$out && cat $$out.md

# the unit tests and tests/cli.sh under AddressSanitizer + UndefinedBehaviorSanitizer, built in build-san/
SAN_CFLAGS := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
sanitize:
	$(MAKE) BUILD=build-san CFLAGS="$(SAN_CFLAGS)" build-san/olesim build-san/unit_tests
	@bash scripts/sanitize.sh build-san

# libFuzzer on the model-file reader, --set and the compiler (tests/fuzz/), built with clang in build-fuzz/
FUZZ_SECONDS ?= 60
FUZZ_CC ?= clang
FUZZ_CFLAGS := -O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
build-fuzz/fuzz_model: tests/fuzz/fuzz_model.c $(LIB_SRC) $(wildcard include/*.h) $(SRC_HDR)
	$(MAKE) BUILD=build-fuzz CC=$(FUZZ_CC) CFLAGS="$(FUZZ_CFLAGS)" build-fuzz/libolesim.a
	$(FUZZ_CC) $(CFLAGS) $(FUZZ_CFLAGS) -fsanitize=fuzzer -o $@ tests/fuzz/fuzz_model.c \
	    build-fuzz/libolesim.a $(LDLIBS)
fuzz: build-fuzz/fuzz_model
	@bash tests/fuzz/run.sh $(FUZZ_SECONDS)

# ---------------------------------------------------------------- install, dist
# what goes under DATADIR: the plot scripts, the shipped models, the validation cases
DATA_FILES := $(wildcard scripts/plot-*.sh) $(wildcard scripts/plots/*.gp) $(wildcard models/*.yaml) $(wildcard models/route/*.yaml) \
              $(wildcard validation/en50318/*.yaml) validation/en50318/answers.csv $(wildcard validation/en50318-2018/*.yaml) \
              $(wildcard validation/measured/*.yaml) $(wildcard validation/measured/*.csv) $(wildcard validation/measured/*.sh)
MAN_PAGE := $(wildcard docs/olesim.1)
PY_FILES := $(wildcard python/olesim/*.py)
D := $(DESTDIR)
install: $(BUILD)/olesim $(BUILD)/libolesim.a $(BUILD)/libolesim.so.$(VERSION) $(BUILD)/olesim.pc
	install -d $(D)$(BINDIR) $(D)$(LIBDIR) $(D)$(INCLUDEDIR) $(D)$(PKGCONFIGDIR)
	install -m 755 $(BUILD)/olesim $(D)$(BINDIR)/olesim
	install -m 644 $(BUILD)/libolesim.a $(D)$(LIBDIR)/libolesim.a
	install -m 755 $(BUILD)/libolesim.so.$(VERSION) $(D)$(LIBDIR)/libolesim.so.$(VERSION)
	ln -sf libolesim.so.$(VERSION) $(D)$(LIBDIR)/libolesim.so.$(SOMAJOR)
	ln -sf libolesim.so.$(SOMAJOR) $(D)$(LIBDIR)/libolesim.so
	install -m 644 include/olesim.h $(D)$(INCLUDEDIR)/olesim.h
	install -m 644 $(BUILD)/olesim.pc $(D)$(PKGCONFIGDIR)/olesim.pc
	for f in $(DATA_FILES); do install -D -m $$(test -x $$f && echo 755 || echo 644) $$f $(D)$(DATADIR)/$$f || exit 1; done
	$(if $(MAN_PAGE),install -D -m 644 $(MAN_PAGE) $(D)$(MANDIR)/olesim.1)
	for f in $(PY_FILES); do install -D -m 644 $$f $(D)$(PYTHONDIR)/$${f#python/} || exit 1; done
	printf '# written by make install: where this install put the library and its data\nLIBRARY = "%s"\nDATADIR = "%s"\n' \
	    '$(LIBDIR)/libolesim.so.$(SOMAJOR)' '$(DATADIR)' > $(D)$(PYTHONDIR)/olesim/_install.py
uninstall:
	rm -f $(D)$(BINDIR)/olesim $(D)$(LIBDIR)/libolesim.a $(D)$(LIBDIR)/libolesim.so.$(VERSION) \
	    $(D)$(LIBDIR)/libolesim.so.$(SOMAJOR) $(D)$(LIBDIR)/libolesim.so $(D)$(INCLUDEDIR)/olesim.h \
	    $(D)$(PKGCONFIGDIR)/olesim.pc $(D)$(MANDIR)/olesim.1
	rm -f $(addprefix $(D)$(DATADIR)/,$(DATA_FILES))
	rm -f $(addprefix $(D)$(PYTHONDIR)/,$(PY_FILES:python/%=%)) $(D)$(PYTHONDIR)/olesim/_install.py
	rm -rf $(D)$(PYTHONDIR)/olesim/__pycache__
	-rmdir $(D)$(PYTHONDIR)/olesim 2> /dev/null
	-rmdir $(D)$(DATADIR)/scripts/plots $(D)$(DATADIR)/scripts $(D)$(DATADIR)/models/route $(D)$(DATADIR)/models \
	    $(D)$(DATADIR)/validation/en50318 $(D)$(DATADIR)/validation/measured $(D)$(DATADIR)/validation $(D)$(DATADIR) 2> /dev/null
# the source tarball: every file git tracks, from the working tree
dist:
	@git rev-parse --is-inside-work-tree > /dev/null 2>&1 || { echo "make dist: needs the git checkout"; exit 1; }
	mkdir -p $(BUILD)
	git ls-files -z | tar --null -T - --transform 's,^,olesim-$(VERSION)/,' -czf $(BUILD)/olesim-$(VERSION).tar.gz
	@echo "$(BUILD)/olesim-$(VERSION).tar.gz"

clean:
	rm -rf $(BUILD) build-san build-fuzz out
