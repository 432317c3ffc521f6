#!/usr/bin/env bash
# sanitize.sh [BUILD]: the unit tests, tests/cli.sh, tests/hardening.sh and tests/route.sh on the
# AddressSanitizer + UndefinedBehaviorSanitizer build (make sanitize builds it in
# build-san/).  Leak detection on.  An ASan or LeakSanitizer report makes the
# program exit 86 and is also written to a file (log_path), each counted as one
# more failure; a UBSan report stops the program with exit 87 (built with
# -fno-sanitize-recover; GCC's combined runtime prints it to stderr only, not to
# log_path), which fails the check that ran it, and "runtime error:" in a suite's
# output is counted too.
# tests/regression.sh is not run here: its two full-length validation runs take
# some 30 s each normally and several minutes under the sanitizers.  Suppressions
# for reports inside system libraries (none of ours): scripts/sanitize.supp.
# Ends with "sanitize: N passed, M failed" (N, M: the sub-suites' checks).
set -u
cd "$(dirname "$0")/.."
B=${1:-build-san}
export OLESIM_BUILD=$B
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
mkdir -p "$log/reports"
# reports go to files too (log_path), as the suites keep a program's stderr to themselves
export ASAN_OPTIONS="detect_leaks=1:exitcode=86:detect_stack_use_after_return=1:log_path=$log/reports/asan"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87:suppressions=$PWD/scripts/sanitize.supp"
passed=0; failed=0
for suite in "$B/unit_tests" "bash tests/cli.sh" "bash tests/hardening.sh" "bash tests/route.sh"; do
    name=$(basename "${suite##* }")
    echo "== $suite (sanitizers)"
    $suite > "$log/$name.out" 2>&1
    rc=$?
    line=$(grep -E '^[a-z-]+: [0-9]+ passed, [0-9]+ failed' "$log/$name.out" | tail -n 1)
    grep -E '^(ok|FAIL|skip) - |^  (ok|FAIL) ' "$log/$name.out" | grep -v '^ok\|^  ok' | head -n 40
    echo "$line"
    if [ -z "$line" ]; then failed=$((failed + 1)); echo "  (no count: one failure)"
    else
        passed=$((passed + $(echo "$line" | sed -E 's/.*: ([0-9]+) passed.*/\1/')))
        failed=$((failed + $(echo "$line" | sed -E 's/.* ([0-9]+) failed.*/\1/')))
    fi
    # every sanitizer report of the suite's programs: one more failure each
    n=0
    for r in "$log"/reports/*; do
        [ -e "$r" ] || continue
        n=$((n + 1)); echo "  sanitizer report ($name): $r"; head -n 40 "$r"; mv "$r" "$log/$name.report.$n"
    done
    if grep -q 'runtime error:' "$log/$name.out"; then
        n=$((n + 1)); echo "  UBSan report ($name):"; grep -A 12 'runtime error:' "$log/$name.out" | head -n 40
    fi
    failed=$((failed + n))
    [ $rc -ne 0 ] && [ $n -eq 0 ] && [ -n "$line" ] && echo "  ($suite exited $rc)"
done
echo "sanitize: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
