#!/usr/bin/env bash
# run-tests.sh: the whole suite: unit tests (closed-form checks), command-line
# tests (exit codes, messages, outputs), regression of whole runs against the
# committed answers.  Ends with the line "N passed, N failed".
set -u
cd "$(dirname "$0")/.."
passed=0; failed=0
count() {  # add the "unit: N passed, M failed" line of a sub-suite
    local line; line=$(grep -E '^[a-z-]+: [0-9]+ passed, [0-9]+ failed' "$1" | tail -n 1)
    if [ -z "$line" ]; then failed=$((failed + 1)); echo "  (suite $1 printed no count: counted as one failure)"; return; fi
    local p f; p=$(echo "$line" | sed -E 's/.*: ([0-9]+) passed.*/\1/'); f=$(echo "$line" | sed -E 's/.* ([0-9]+) failed.*/\1/')
    passed=$((passed + p)); failed=$((failed + f))
}
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
for suite in "${OLESIM_BUILD:-build}/unit_tests" "bash tests/cli.sh" "bash tests/hardening.sh" "bash tests/sweep.sh" "bash tests/modes_cache.sh" "bash tests/regression.sh"; do
    name=$(basename "${suite##* }")
    echo "== $suite"
    $suite 2>&1 | tee "$log/$name.out"
    count "$log/$name.out"
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
