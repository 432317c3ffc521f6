#!/usr/bin/env bash
# dist.sh: `make dist` makes build/olesim-VERSION.tar.gz from the files git tracks; unpacked
# in a temporary folder (no git there) it builds with `make` and passes `make test`.  Run by
# .ci/run.  Last line: "dist: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-dist.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
V=$(sed -n 's/^#define OLESIM_VERSION "\(.*\)"/\1/p' include/olesim.h)
tarball=build/olesim-$V.tar.gz
if make -s dist > "$TMP/log" 2>&1 && [ -s "$tarball" ]; then ok "make dist: $tarball ($(tar tzf "$tarball" | wc -l) files)"
else fail "make dist" "$(tail -3 "$TMP/log")"; echo "dist: $passed passed, $failed failed"; exit 1; fi
missing=$(git ls-files | sed "s|^|olesim-$V/|" | sort | comm -23 - <(tar tzf "$tarball" | sort))
[ -z "$missing" ] && ok "the tarball holds every tracked file" || fail "tarball contents" "missing: $missing"
tar xzf "$tarball" -C "$TMP"
if (cd "$TMP/olesim-$V" && make -s -j2 > "$TMP/build.log" 2>&1); then ok "the unpacked tarball builds (make)"
else fail "make in the unpacked tarball" "$(tail -5 "$TMP/build.log" | tr '\n' ' ')"; fi
(cd "$TMP/olesim-$V" && make test > "$TMP/test.log" 2>&1)
rc=$?
line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$TMP/test.log" | tail -n 1)
if [ $rc -eq 0 ] && [ -n "$line" ]; then ok "make test in the unpacked tarball: $line"
else fail "make test in the unpacked tarball" "exit $rc, ${line:-no count}; $(grep -E '^FAIL|  FAIL' "$TMP/test.log" | head -5 | tr '\n' ' ')"; fi
echo "dist: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
