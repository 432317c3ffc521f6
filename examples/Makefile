# examples/Makefile: build the examples against an installed olesim through pkg-config
# (run_model: the library's run; cosim: the step API with a pantograph written outside it).
#   make -C examples                      # olesim installed where pkg-config looks
#   PKG_CONFIG_PATH=PREFIX/lib/pkgconfig make -C examples
#   make -C examples STATIC=1             # link libolesim.a (pkg-config --static)
# Run it with the shared library found: LD_LIBRARY_PATH=PREFIX/lib (or install to a
# system library folder and run ldconfig).
PKG_CONFIG ?= pkg-config
CFLAGS ?= -O2
OLESIM_CFLAGS := $(shell $(PKG_CONFIG) --cflags olesim)
ifdef STATIC
OLESIM_LIBS := $(shell $(PKG_CONFIG) --variable=libdir olesim)/libolesim.a \
               $(filter-out -lolesim,$(shell $(PKG_CONFIG) --static --libs olesim))
else
OLESIM_LIBS := $(shell $(PKG_CONFIG) --libs olesim)
endif

run_model: run_model.c
	$(CC) -std=c11 $(CFLAGS) $(OLESIM_CFLAGS) -o $@ $< $(OLESIM_LIBS)

cosim: cosim.c outside_pantograph.h
	$(CC) -std=c11 $(CFLAGS) $(OLESIM_CFLAGS) -o $@ $< $(OLESIM_LIBS) -lm

clean:
	rm -f run_model cosim
