#!/usr/bin/env bash
# fatigue.sh: command-line tests of issue 13's outputs: `olesim rainflow` on the
# ASTM E1049-85 example history (rows in closing order, Table 4's totals) and its
# bad-input errors (exit 2 naming file, line and column).  Writes only into a
# temporary directory; the last line is "fatigue: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-fatigue.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
# expect NAME RC PATTERN CMD...: exit code RC and stderr matching PATTERN
expect() {
    local name=$1 want=$2 pat=$3; shift 3
    "$@" >"$TMP/out" 2>"$TMP/err"; local rc=$?
    if [ "$rc" -ne "$want" ]; then fail "$name" "exit $rc, expected $want: $(head -c 300 "$TMP/err")"
    elif ! grep -qE "$pat" "$TMP/err"; then fail "$name" "stderr lacks /$pat/: $(head -c 300 "$TMP/err")"
    else ok "$name"; fi
}

# ASTM E1049-85 Fig. 6 history, with an extra column and CRLF line ends
printf 't,load_N\r\n0,-2\r\n1,1\r\n2,-3\r\n3,5\r\n4,-1\r\n5,3\r\n6,-4\r\n7,4\r\n8,-2\r\n' > "$TMP/astm.csv"
"$OLESIM" rainflow "$TMP/astm.csv" --column load_N > "$TMP/rf.csv" 2>"$TMP/err"
want=$'range,mean,count\n3,-0.5,0.5\n4,-1,0.5\n4,1,1\n8,1,0.5\n9,0.5,0.5\n8,0,0.5\n6,1,0.5'
if [ "$(cat "$TMP/rf.csv")" = "$want" ]; then ok "rainflow ASTM example rows"; else fail "rainflow ASTM example rows" "$(tr '\n' ' ' < "$TMP/rf.csv")"; fi
tot=$(awk -F, 'NR > 1 { c[$1] += $3 } END { printf "%s %s %s %s %s", c[3], c[4], c[6], c[8], c[9] }' "$TMP/rf.csv")
if [ "$tot" = "0.5 1.5 0.5 1 0.5" ]; then ok "rainflow ASTM Table 4 totals"; else fail "rainflow ASTM Table 4 totals" "$tot"; fi

printf 'a,b\n1,2\n2,oops\n' > "$TMP/bad.csv"
printf 'a,b\n1,2\n2\n' > "$TMP/short.csv"
expect "rainflow missing file" 2 "nofile.csv: cannot read" "$OLESIM" rainflow "$TMP/nofile.csv" --column b
expect "rainflow missing column" 2 "bad.csv:1: no column 'c'" "$OLESIM" rainflow "$TMP/bad.csv" --column c
expect "rainflow non-numeric cell" 2 "bad.csv:3: column 'b': not a number: 'oops'" "$OLESIM" rainflow "$TMP/bad.csv" --column b
expect "rainflow short row" 2 "short.csv:3: column 'b': not a number" "$OLESIM" rainflow "$TMP/short.csv" --column b
expect "rainflow no --column" 2 "usage: olesim rainflow" "$OLESIM" rainflow "$TMP/bad.csv"
expect "rainflow unknown option" 2 "unknown option '--col'" "$OLESIM" rainflow "$TMP/bad.csv" --col b

echo "fatigue: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
