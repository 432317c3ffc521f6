#!/usr/bin/env bash
# schema.sh: the versioned outputs.  Real summary.json files (full and modal runs,
# `run --json` on stdout) conform to docs/summary.schema.json and real
# `validate --json` reports to docs/validate.schema.json, checked by
# scripts/json-schema-check.py (python3 standard library only); the checker itself
# rejects a summary without its schema version, with a wrong type or a missing
# statistic, and accepts one with a key the schema does not list (keys are added).
# Writes only into a temporary directory.  Last line: "schema: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
CHECK="python3 scripts/json-schema-check.py"
SUM=docs/summary.schema.json
VAL=docs/validate.schema.json
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-schema.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
# conforms NAME SCHEMA FILE: the checker accepts FILE
conforms() { local o; if o=$($CHECK "$2" "$3" 2>&1); then ok "$1"; else fail "$1" "$(echo "$o" | head -5 | tr '\n' ' ')"; fi; }
# rejects NAME SCHEMA FILE SUBSTRING: the checker refuses FILE naming SUBSTRING
rejects() {
    local o; o=$($CHECK "$2" "$3" 2>&1); local rc=$?
    if [ $rc -eq 1 ] && echo "$o" | grep -qF -- "$4"; then ok "$1"; else fail "$1" "exit $rc: $o"; fi
}
if [ ! -x "$OLESIM" ]; then fail "olesim built" "$OLESIM not found (make)"; echo "schema: $passed passed, $failed failed"; exit 1; fi
FAST=(--set simulation.element_max_m=0.5 --integrator newmark --no-plots --quiet)

"$OLESIM" run tests/cli/small.yaml "${FAST[@]}" --json --out "$TMP/run" > "$TMP/stdout.json" 2> "$TMP/err" ||
    fail "run small.yaml" "$(cat "$TMP/err")"
conforms "summary.json of a full Newmark run conforms to $SUM" $SUM "$TMP/run/summary.json"
conforms "run --json (stdout) conforms to $SUM" $SUM "$TMP/stdout.json"
"$OLESIM" run tests/cli/small.yaml "${FAST[@]}" --reduction modal --modes 20 --out "$TMP/modal" 2> "$TMP/err" ||
    fail "modal run of small.yaml" "$(cat "$TMP/err")"
conforms "summary.json of a modal run (modes: a number) conforms to $SUM" $SUM "$TMP/modal/summary.json"
( cd "$TMP" && "$OLESIM" validate "$ROOT/tests/cli/case_ok.yaml" "$ROOT/tests/cli/case_fail.yaml" --no-plots --quiet \
      --set simulation.element_max_m=0.5 --json "$TMP/validate.json" > /dev/null 2> "$TMP/err" )
[ -s "$TMP/validate.json" ] || fail "validate --json written" "$(cat "$TMP/err")"
conforms "validate --json (a passing and a failing case) conforms to $VAL" $VAL "$TMP/validate.json"
python3 - "$TMP/run/summary.json" "$TMP/validate.json" <<'EOF' && ok "schema_version \"1\" in summary.json and validate --json" || fail "schema_version" "missing or not \"1\""
import json, sys
assert all(json.load(open(f)).get("schema_version") == "1" for f in sys.argv[1:])
EOF

# the checker checks: mutated copies of the real summary
mutate() {   # OUT PYTHON-STATEMENT-ON-s
    python3 -c "import json,sys; s=json.load(open(sys.argv[1])); $2; json.dump(s, open(sys.argv[2], 'w'))" \
        "$TMP/run/summary.json" "$1"
}
mutate "$TMP/nover.json" 'del s["schema_version"]'
rejects "a summary without schema_version is refused" $SUM "$TMP/nover.json" 'required key "schema_version" missing'
mutate "$TMP/v2.json" 's["schema_version"] = "2"'
rejects "a summary of another schema version is refused" $SUM "$TMP/v2.json" '$.schema_version: "2" is not "1"'
mutate "$TMP/type.json" 's["pantographs"][0]["std_N"] = "31"'
rejects "a statistic given as a string is refused" $SUM "$TMP/type.json" '$.pantographs[0].std_N: "31" is not of type number or null'
mutate "$TMP/miss.json" 'del s["pantographs"][0]["stat_max_N"]'
rejects "a pantograph without stat_max_N is refused" $SUM "$TMP/miss.json" 'required key "stat_max_N" missing'
mutate "$TMP/extra.json" 's["dropper_force_max_N"] = 321.0; s["pantographs"][0]["contact_range_mm"] = 12.5'
conforms "a summary with keys added (another issue's) still conforms" $SUM "$TMP/extra.json"

echo "schema: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
