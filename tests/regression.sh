#!/usr/bin/env bash
# regression.sh: whole runs against committed answers.  Runs the EN 50318
# validation cases (full length, both speeds), checks every row lies in its
# band (the standard) and every value matches validation/en50318/answers.csv
# within its tolerance (regression), and the wear-and-fatigue headline numbers
# of each case's summary.json against validation/en50318/line_answers.csv.
# Ends with "regression: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok()  { pass=$((pass + 1)); echo "ok - $1"; }
bad() { fail=$((fail + 1)); echo "FAIL - $1"; }

./"${OLESIM_BUILD:-build}"/olesim validate --json "$tmp/v.json" --quiet --no-plots > "$tmp/table.txt" 2> "$tmp/err.txt"
rc=$?
cat "$tmp/table.txt"
if [ $rc -eq 0 ]; then ok "validate: every row of every case inside its EN 50318 band"
else bad "validate exited $rc: $(cat "$tmp/err.txt")"; fi

# case,quantity,value lines from the JSON (one row per line as olesim writes it)
awk '/"name":/ { match($0, /"name": "[^"]*"/); c = substr($0, RSTART + 9, RLENGTH - 10) }
     /"quantity":/ { match($0, /"quantity": "[^"]*"/); q = substr($0, RSTART + 13, RLENGTH - 14);
                     match($0, /"value": [-+0-9.eE]+/); v = substr($0, RSTART + 9, RLENGTH - 9);
                     print c "," q "," v }' "$tmp/v.json" > "$tmp/got.csv"

while IFS=, read -r case q want tol; do
    case "$case" in ""|\#*|case) continue ;; esac
    got=$(awk -F, -v c="$case" -v q="$q" '$1 == c && $2 == q { print $3 }' "$tmp/got.csv")
    if [ -z "$got" ]; then bad "$case $q: no value"; continue; fi
    if awk -v g="$got" -v w="$want" -v t="$tol" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(d <= t) }'; then
        ok "$case $q = $got (answer $want +- $tol)"
    else
        bad "$case $q = $got, answer $want +- $tol"
    fi
done < validation/en50318/answers.csv

# the wear-and-fatigue headline numbers of each case's summary.json (validate runs into out/NAME/)
while IFS=, read -r case k want tol; do
    case "$case" in ""|\#*|case) continue ;; esac
    got=$(grep -o "\"$k\": [-+0-9.eE]*" "out/$case/summary.json" 2>/dev/null | head -1 | awk '{ print $2 }')
    if [ -z "$got" ]; then bad "$case $k: no value in out/$case/summary.json"; continue; fi
    if awk -v g="$got" -v w="$want" -v t="$tol" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(d <= t) }'; then
        ok "$case $k = $got (answer $want +- $tol)"
    else
        bad "$case $k = $got, answer $want +- $tol"
    fi
done < validation/en50318/line_answers.csv
echo "regression: $pass passed, $fail failed"
[ $fail -eq 0 ]
