#!/usr/bin/env bash
# spans.sh: per-span statistics of a run (src/post/spans.c): spans.csv has one row per span wholly
# inside the window (small.yaml made four spans, window over the middle two), summary.json's spans / worst_spans agree with it, and a
# span's mean and sigma recomputed with awk from contact.csv's filtered force agree.  Writes
# only into a temporary directory; the last line is "spans: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-spans.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }

if "$OLESIM" run tests/cli/small.yaml --out "$TMP/run" --no-plots --quiet --integrator newmark \
        --set catenary.spans.0.repeat=4 --set simulation.window_m=[60,180] 2>"$TMP/err"; then
    D=$TMP/run
    read -r w0 w1 < <(sed -n 's/.*"window_m": \[\([-0-9.e]*\), \([-0-9.e]*\)\].*/\1 \2/p' "$D/summary.json")
    want=$(awk -F, -v a="$w0" -v b="$w1" '$1 == "mast" { x[n++] = $2 }
        END { for (i = 0; i + 1 < n; i++) if (x[i] >= a - 1e-6 && x[i + 1] <= b + 1e-6) c++; print c + 0 }' "$D/geometry.csv")
    rows=$(($(wc -l < "$D/spans.csv") - 1))
    if [ "$want" -gt 0 ] && [ "$rows" -eq "$want" ]; then ok "spans.csv: one row per span inside the window ($rows)"
    else fail "spans.csv rows" "$rows rows, $want spans inside [$w0, $w1]"; fi
    nj=$(grep -o '"span": [0-9]*, "x0_m"' "$D/summary.json" | wc -l)
    nw=$(sed -n '/"worst_spans"/,$p' "$D/summary.json" | grep -c '"rank": ')
    if [ "$nj" -eq "$rows" ] && [ "$nw" -eq $((rows < 5 ? rows : 5)) ]; then
        ok "summary.json: $rows spans and $nw worst spans"
    else fail "summary.json spans" "$nj span objects, $nw ranked, $rows rows"; fi
    IFS=, read -r sp _ x0 x1 mean std _ < <(sed -n 2p "$D/spans.csv")
    got=$(awk -F, -v a="$x0" -v b="$x1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "force_filtered_N_0") c = i; next }
        $2 >= a - 1e-7 && $2 <= b + 1e-7 { s += $c; q += $c * $c; n++ }
        END { m = s / n; printf "%.6f %.6f", m, sqrt(q / n - m * m) }' "$D/contact.csv")
    if awk -v g="$got" -v m="$mean" -v s="$std" 'BEGIN { split(g, v, " "); exit !((v[1] - m) ^ 2 < 1e-8 && (v[2] - s) ^ 2 < 1e-6) }'
    then ok "span $sp: mean and sigma from contact.csv ($got) = spans.csv ($mean $std)"
    else fail "span $sp statistics against contact.csv" "$got vs $mean $std"; fi
else fail "run tests/cli/small.yaml, four spans" "$(head -c 300 "$TMP/err")"; fi

echo "spans: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
