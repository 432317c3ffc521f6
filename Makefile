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
           $(PKG_LIBS) -lopenblas -lm
BUILD   := build

LIB_SRC := $(filter-out src/main.c,$(wildcard src/*.c))
LIB_OBJ := $(LIB_SRC:src/%.c=$(BUILD)/obj/%.o)
TEST_SRC := $(wildcard tests/*.c)
TEST_OBJ := $(TEST_SRC:tests/%.c=$(BUILD)/tobj/%.o)
BENCH_SRC := $(wildcard bench/*.c)

.PHONY: all test demo demo-all validate bench clean deps sanitize fuzz
all: $(BUILD)/olesim

deps:
	@bash scripts/install-deps.sh

# the vector kernels and the band solver are streaming loops: let the compiler vectorize them
$(BUILD)/obj/nvector_ops.o $(BUILD)/obj/band.o $(BUILD)/obj/integrate_newmark.o: CFLAGS += -O3 -ffp-contract=fast
$(BUILD)/obj/%.o: src/%.c $(wildcard include/*.h src/*.h) | $(BUILD)/obj
	$(CC) $(CFLAGS) -c $< -o $@
$(BUILD)/tobj/%.o: tests/%.c $(wildcard include/*.h src/*.h tests/*.h tests/fuzz/*.c) $(BUILD)/test_list.h | $(BUILD)/tobj
	$(CC) $(CFLAGS) -I$(BUILD) -c $< -o $@
$(BUILD)/obj $(BUILD)/tobj:
	mkdir -p $@
$(BUILD)/libolesim.a: $(LIB_OBJ)
	ar rcs $@ $^
$(BUILD)/olesim: $(BUILD)/obj/main.o $(BUILD)/libolesim.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
# test registry: every TEST(name) in tests/*.c
$(BUILD)/test_list.h: $(TEST_SRC) | $(BUILD)/obj
	grep -ho '^TEST([a-z0-9_]*)' $(TEST_SRC) | sed 's/^TEST(\(.*\))/T(\1)/' > $@.tmp && mv $@.tmp $@
$(BUILD)/unit_tests: $(TEST_OBJ) $(BUILD)/libolesim.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)
$(BUILD)/bench_%: bench/%.c $(BUILD)/libolesim.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

test: deps $(BUILD)/olesim $(BUILD)/unit_tests
	@bash scripts/run-tests.sh

demo: deps $(BUILD)/olesim
	@mkdir -p out
	$(BUILD)/olesim validate --json out/validation.json
	@echo "JSON: out/validation.json; plots: out/en50318-2002-250/ and out/en50318-2002-300/"

# every model in models/, each run with its plots (OLESIM_DEMO_ARGS="--integrator newmark" for a quick look)
demo-all: deps $(BUILD)/olesim
	@bash scripts/demo-all.sh


validate: $(BUILD)/olesim
	$(BUILD)/olesim validate --json $(BUILD)/validate.json

bench: $(BUILD)/olesim $(BENCH_SRC:bench/%.c=$(BUILD)/bench_%)
	@bash bench/run.sh

# the unit tests and tests/cli.sh under AddressSanitizer + UndefinedBehaviorSanitizer, built in build-san/
SAN_CFLAGS := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
sanitize:
	$(MAKE) BUILD=build-san CFLAGS="$(SAN_CFLAGS)" build-san/olesim build-san/unit_tests
	@bash scripts/sanitize.sh build-san

# libFuzzer on the model-file reader, --set and the compiler (tests/fuzz/), built with clang in build-fuzz/
FUZZ_SECONDS ?= 60
FUZZ_CC ?= clang
FUZZ_CFLAGS := -O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
build-fuzz/fuzz_model: tests/fuzz/fuzz_model.c $(LIB_SRC) $(wildcard include/*.h src/*.h)
	$(MAKE) BUILD=build-fuzz CC=$(FUZZ_CC) CFLAGS="$(FUZZ_CFLAGS)" build-fuzz/libolesim.a
	$(FUZZ_CC) $(CFLAGS) $(FUZZ_CFLAGS) -fsanitize=fuzzer -o $@ tests/fuzz/fuzz_model.c \
	    build-fuzz/libolesim.a $(LDLIBS)
fuzz: build-fuzz/fuzz_model
	@bash tests/fuzz/run.sh $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD) build-san build-fuzz out
