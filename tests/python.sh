#!/usr/bin/env bash
# python.sh: the Python package (python/olesim, ctypes over build/libolesim.so) against the
# command line (tests/python/test_olesim.py) and the example examples/validate_table.py.  The
# interpreter is $OLESIM_PYTHON, else the first of /usr/bin/python3 and python3 that has numpy
# (Debian's python3-numpy: scripts/install-deps.sh).  Last line: "python: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
B=${OLESIM_BUILD:-build}
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-python.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
PY=${OLESIM_PYTHON:-}
if [ -z "$PY" ]; then
    for c in /usr/bin/python3 python3; do
        if command -v "$c" > /dev/null && "$c" -c "import numpy" 2> /dev/null; then PY=$c; break; fi
    done
fi
if [ -z "$PY" ]; then
    echo "FAIL - a Python 3 with numpy: none of /usr/bin/python3, python3 imports numpy (apt-get install python3-numpy)"
    echo "python: 0 passed, 1 failed"; exit 1
fi
lib=$(ls "$B"/libolesim.so.* 2> /dev/null | head -n 1)
if [ -z "$lib" ]; then
    echo "FAIL - $B/libolesim.so.*: not built (make shared)"; echo "python: 0 passed, 1 failed"; exit 1
fi
echo "  interpreter: $PY ($("$PY" -c 'import sys, numpy; print(sys.version.split()[0], "numpy", numpy.__version__)')), library: $lib"
export OLESIM_LIBRARY="$ROOT/$lib" PYTHONDONTWRITEBYTECODE=1
"$PY" tests/python/test_olesim.py "$ROOT/$B/olesim" "$TMP" > "$TMP/log" 2>&1
cat "$TMP/log"
line=$(grep -E '^python: [0-9]+ passed, [0-9]+ failed$' "$TMP/log" | tail -n 1)
p=${line#python: }; p=${p%% *}; f=${line##*passed, }; f=${f%% *}
[ -n "$line" ] || { echo "FAIL - tests/python/test_olesim.py printed no count"; p=0; f=1; }

# the example: the EN 50318 table as olesim validate prints it, and its plot when matplotlib is there
(cd "$TMP" && MPLBACKEND=Agg "$PY" "$ROOT/examples/validate_table.py" --integrator newmark --plot "$TMP/force.png") \
    > "$TMP/ex.out" 2> "$TMP/ex.err"; rc=$?
q=""
[ $rc -eq 0 ] || q+="exit $rc: $(tail -3 "$TMP/ex.err" | tr '\n' ' '); "
grep -q "validation: every row passes" "$TMP/ex.out" || q+="no verdict line; "
[ "$(grep -c '   pass$' "$TMP/ex.out")" = 16 ] || q+="$(grep -c '   pass$' "$TMP/ex.out") passing rows, not 16; "
if "$PY" -c "import matplotlib" 2> /dev/null; then
    [ -s "$TMP/force.png" ] && head -c 8 "$TMP/force.png" | od -An -c | grep -q 'P   N   G' || q+="no PNG plot; "
fi
sed 's/^/    /' "$TMP/ex.out"
if [ -z "$q" ]; then p=$((p + 1)); echo "ok - examples/validate_table.py: the 16 EN 50318 rows pass, the plot written"
else f=$((f + 1)); echo "FAIL - examples/validate_table.py: ${q%; }"; fi
echo "python: $p passed, $f failed"
[ "$f" -eq 0 ]
