#!/usr/bin/env bash
# install.sh: the package as a user gets it (issue 15).  `make install PREFIX=T`
# into a temporary prefix installs the program, libolesim.a, libolesim.so with
# its soname, the header, olesim.pc, the plot scripts, models and validation
# cases (and the man page when docs/olesim.1 exists); the installed program,
# run from another folder with no OLESIM_DATADIR, finds its plot scripts and its
# validation cases; examples/run_model.c builds against the installed library
# with `pkg-config --cflags --libs olesim` (shared, through LD_LIBRARY_PATH, and
# static with --static) and runs; DESTDIR stages under its root; `make
# uninstall` removes every file.  Run by .ci/run (not by make test: it builds the
# position-independent objects of the shared library).  Last line:
# "install: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-install.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
P=$TMP/prefix
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
check() { if [ -z "$2" ]; then ok "$1"; else fail "$1" "${2%; }"; fi; }
V=$(sed -n 's/^#define OLESIM_VERSION "\(.*\)"/\1/p' include/olesim.h)
unset OLESIM_DATADIR

if make -s -j2 install PREFIX="$P" > "$TMP/make.log" 2>&1; then ok "make install PREFIX=$P"
else fail "make install" "$(tail -5 "$TMP/make.log" | tr '\n' ' ')"; echo "install: $passed passed, $failed failed"; exit 1; fi
echo "  installed tree:"; (cd "$P" && find . -type f -o -type l | sort | sed 's/^/    /')
p=""
for f in bin/olesim lib/libolesim.a "lib/libolesim.so.$V" lib/libolesim.so.0 lib/libolesim.so include/olesim.h \
         lib/pkgconfig/olesim.pc share/olesim/scripts/plot-run.sh share/olesim/scripts/plot-sweep.sh \
         share/olesim/scripts/plots/common.gp share/olesim/models/en50318_2002.yaml \
         share/olesim/validation/en50318/en50318-2002-250.yaml share/olesim/validation/en50318/en50318-2002-300.yaml \
         lib/python3/dist-packages/olesim/__init__.py lib/python3/dist-packages/olesim/_lib.py \
         lib/python3/dist-packages/olesim/_install.py; do
    [ -e "$P/$f" ] || p+="$f missing; "
done
[ -f docs/olesim.1 ] && { [ -f "$P/share/man/man1/olesim.1" ] || p+="share/man/man1/olesim.1 missing; "; }
[ -x "$P/bin/olesim" ] && [ -x "$P/share/olesim/scripts/plot-run.sh" ] || p+="program or plot script not executable; "
check "every file in place (program, libraries, header, olesim.pc, scripts, models, cases, Python package)" "$p"
so=$(readelf -d "$P/lib/libolesim.so.$V" 2>/dev/null | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
check "libolesim.so.$V has the soname libolesim.so.0" "$([ "$so" = libolesim.so.0 ] || echo "soname '$so'")"
check "libolesim.so -> libolesim.so.0 -> libolesim.so.$V" \
    "$([ "$(readlink "$P/lib/libolesim.so")" = libolesim.so.0 ] && [ "$(readlink "$P/lib/libolesim.so.0")" = "libolesim.so.$V" ] || echo "links: $(ls -l "$P"/lib/libolesim.so*)")"

# the installed program, from a folder with nothing of the checkout
mkdir -p "$TMP/work"
(cd "$TMP/work" && "$P/bin/olesim" run "$P/share/olesim/models/en50318_2002.yaml" --integrator newmark \
    --set simulation.element_max_m=0.5 --quiet --out run) > "$TMP/out" 2> "$TMP/err"
rc=$?
check "installed olesim run from another folder: exit 0, its plots (PNG and SVG) made from share/olesim" \
    "$([ $rc -eq 0 ] || echo "exit $rc: $(head -3 "$TMP/err")"; for p in force_position force_window uplift_240 histogram head_position; do for e in png svg; do [ -s "$TMP/work/run/$p.$e" ] || echo "no $p.$e"; done; done)"
(cd "$TMP/work" && "$P/bin/olesim" validate --no-plots --set simulation.integrator=newmark \
    --set simulation.element_max_m=0.5 --json v.json) > "$TMP/out" 2> "$TMP/err"
rc=$?
p=""; [ $rc -le 1 ] || p+="exit $rc: $(head -3 "$TMP/err"); "
for c in en50318-2002-250 en50318-2002-300; do grep -q "^$c (" "$TMP/out" || p+="case $c not run; "; done
check "installed olesim validate with no case: the installed EN 50318 cases run" "$p"

# the example against the installed library, through pkg-config
export PKG_CONFIG_PATH="$P/lib/pkgconfig"
flags=$(pkg-config --cflags --libs olesim 2>&1)
check "pkg-config --cflags --libs olesim: $flags" "$(echo "$flags" | grep -q -- "-I$P/include" && echo "$flags" | grep -q -- "-L$P/lib -lolesim" || echo "unexpected")"
cp examples/run_model.c examples/Makefile "$TMP/"
EX=("$P/share/olesim/models/en50318_2002.yaml" -f 110 simulation.element_max_m=0.5)
if make -s -C "$TMP" > "$TMP/ex.log" 2>&1; then
    LD_LIBRARY_PATH="$P/lib" "$TMP/run_model" "${EX[@]}" > "$TMP/ex.out" 2> "$TMP/ex.err"; rc=$?
    echo "  example (shared):"; sed 's/^/    /' "$TMP/ex.out"
    p=""; [ $rc -eq 0 ] || p+="exit $rc: $(cat "$TMP/ex.err"); "
    grep -q "static force 110 N" "$TMP/ex.out" || p+="the changed force not used; "
    grep -qE '^std_N [0-9]+\.[0-9]+$' "$TMP/ex.out" || p+="no std_N; "
    LD_LIBRARY_PATH="$P/lib" ldd "$TMP/run_model" | grep -q "libolesim.so.0 => $P/lib/libolesim.so.0" || p+="not linked to $P/lib/libolesim.so.0; "
    check "example built with pkg-config against the shared library: runs with the changed parameter, prints the statistics" "$p"
else
    fail "example builds against the installed library" "$(tail -5 "$TMP/ex.log" | tr '\n' ' ')"
fi
make -s -C "$TMP" clean > /dev/null 2>&1
if make -s -C "$TMP" STATIC=1 > "$TMP/ex.log" 2>&1; then
    "$TMP/run_model" "${EX[@]}" > "$TMP/ex2.out" 2> "$TMP/ex.err"; rc=$?
    p=""; [ $rc -eq 0 ] || p+="exit $rc: $(cat "$TMP/ex.err"); "
    ldd "$TMP/run_model" | grep -q libolesim && p+="linked to the shared library; "
    cmp -s "$TMP/ex.out" "$TMP/ex2.out" || p+="output differs from the shared build; "
    check "example linked with libolesim.a (pkg-config --static): same output" "$p"
else
    fail "example builds against libolesim.a" "$(tail -5 "$TMP/ex.log" | tr '\n' ' ')"
fi

# the step API's example against the installed library (its pantograph outside the library)
cp examples/cosim.c examples/outside_pantograph.h "$TMP/"
if make -s -C "$TMP" cosim > "$TMP/ex.log" 2>&1; then
    (cd "$TMP/work" && LD_LIBRARY_PATH="$P/lib" "$TMP/cosim" "$P/share/olesim/models/en50318_2002.yaml" simulation.element_max_m=0.5) \
        > "$TMP/cosim.out" 2> "$TMP/ex.err"; rc=$?
    check "examples/cosim.c built against the installed library: the compliant coupling within 0.1 N of the built-in pantograph" \
        "$([ $rc -eq 0 ] || echo "exit $rc: $(tail -3 "$TMP/cosim.out" "$TMP/ex.err" | tr '\n' ' ')")"
else
    fail "examples/cosim.c builds against the installed library" "$(tail -5 "$TMP/ex.log" | tr '\n' ' ')"
fi

# the Python package, installed under PREFIX/lib/python3/dist-packages, on the installed library
PY=""
for c in /usr/bin/python3 python3; do command -v "$c" > /dev/null && "$c" -c "import numpy" 2> /dev/null && { PY=$c; break; }; done
if [ -n "$PY" ]; then
    (cd "$TMP/work" && env -u OLESIM_LIBRARY PYTHONPATH="$P/lib/python3/dist-packages" "$PY" -c "
import sys, olesim
r = olesim.run(sys.argv[1], integrator='newmark', set={'simulation.element_max_m': 0.5})
print(olesim.__file__); print(olesim._lib.lib._name); print(olesim.datadir()); print(len(olesim.cases()))
print('std_N %.4f' % r.pantographs[0]['std_N'])" "$P/share/olesim/models/en50318_2002.yaml") > "$TMP/py.out" 2> "$TMP/py.err"
    rc=$?
    echo "  Python package:"; sed 's/^/    /' "$TMP/py.out"
    p=""; [ $rc -eq 0 ] || p+="exit $rc: $(tail -3 "$TMP/py.err" | tr '\n' ' '); "
    [ "$(sed -n 1p "$TMP/py.out")" = "$P/lib/python3/dist-packages/olesim/__init__.py" ] || p+="not the installed package; "
    [ "$(sed -n 2p "$TMP/py.out")" = "$P/lib/libolesim.so.0" ] || p+="not the installed library; "
    [ "$(sed -n 3p "$TMP/py.out")" = "$P/share/olesim" ] && [ "$(sed -n 4p "$TMP/py.out")" = 2 ] || p+="not the installed cases; "
    grep -qE '^std_N [0-9]+\.[0-9]+$' "$TMP/py.out" || p+="no statistics; "
    check "the installed Python package (PREFIX/lib/python3/dist-packages) runs on the installed library and data" "$p"
else
    fail "the installed Python package" "no Python 3 with numpy (apt-get install python3-numpy)"
fi

# DESTDIR: staged under its root, nothing under PREFIX
make -s install DESTDIR="$TMP/stage" PREFIX=/opt/olesim > "$TMP/make.log" 2>&1
check "make install DESTDIR=... PREFIX=/opt/olesim stages under DESTDIR" \
    "$([ -x "$TMP/stage/opt/olesim/bin/olesim" ] && [ -f "$TMP/stage/opt/olesim/lib/pkgconfig/olesim.pc" ] || echo "not staged: $(tail -3 "$TMP/make.log")"; grep -q '^prefix=/opt/olesim$' "$TMP/stage/opt/olesim/lib/pkgconfig/olesim.pc" 2>/dev/null || echo "olesim.pc prefix not /opt/olesim")"

make -s uninstall PREFIX="$P" > "$TMP/make.log" 2>&1
left=$(find "$P" -type f -o -type l 2>/dev/null)
check "make uninstall PREFIX=$P removes every installed file" "$([ -z "$left" ] || echo "left: $left")"
make -s build/olesim "build/libolesim.so.$V" > /dev/null 2>&1     # the checkout's program and library back to the default data folder

echo "install: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
