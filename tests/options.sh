#!/usr/bin/env bash
# options.sh: every command accepts the options its help lists and no other.  For each command
# of `olesim --help`, each option named at the start of a line of `olesim CMD --help` is not
# refused as foreign to it, and each option of any other command is refused: exit 2 and a
# message naming the option ("option '--speed' does not apply to static"), before any file is
# read.  An unknown option: exit 2, "unknown option".  Last line: "options: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-options.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
cd "$TMP" || exit 1
passed=0; failed=0
check() { if [ -z "$2" ]; then passed=$((passed + 1)); echo "ok - $1"; else failed=$((failed + 1)); echo "FAIL - $1: ${2%; }"; fi; }

# the options a help text lists: the leading "--opt [VALUE], --opt ..." list of each options line
options_of() {
    sed -n '/^options:/,/^exit codes:/p' | grep -E '^ +--' | sed -E 's/^ +//; s/   +.*//; s/  [a-z(].*//' |
        tr ',' '\n' | sed -E 's/^ +//' | grep -oE '^--[a-z][a-z-]*' | sort -u
}
# the arguments that make command C parse its options and then stop at a missing file
base_args() {
    case "$1" in
        validate) echo "nosuch-case.yaml" ;;
        sweep) echo "nosuch.yaml --vary simulation.speed_kmh=200 --list --out $TMP/sw" ;;
        compare) echo "nosuch.yaml --modes 10" ;;
        rainflow) echo "nosuch.csv --column a" ;;
        *) echo "nosuch.yaml" ;;
    esac
}
cmds=$("$OLESIM" --help | sed -n 's/^ *olesim \([a-z][a-z]*\) .*/\1/p' | sort -u)
for c in $cmds; do "$OLESIM" "$c" --help | options_of > "$TMP/$c.opts"; done
cat "$TMP"/*.opts | sort -u > "$TMP/all"
check "olesim --help lists commands, their help their options ($(echo $cmds | wc -w) commands, $(wc -l < "$TMP/all") options)" \
    "$([ -s "$TMP/all" ] && [ -s "$TMP/run.opts" ] && [ -s "$TMP/static.opts" ] || echo "none found")"

for c in $cmds; do
    p=""; n=0
    while IFS= read -r o; do       # its own: never refused as foreign (a value given: "1")
        n=$((n + 1))
        "$OLESIM" "$c" $(base_args "$c") "$o" 1 > /dev/null 2> "$TMP/err"
        grep -qE "does not apply|unknown option" "$TMP/err" && p+="$o refused: $(head -1 "$TMP/err"); "
    done < "$TMP/$c.opts"
    check "$c accepts the $n options its help lists" "$p"
    p=""; n=0
    while IFS= read -r o; do       # every other command's: exit 2 naming it, before the file is read
        grep -qxF -- "$o" "$TMP/$c.opts" && continue
        n=$((n + 1))
        "$OLESIM" "$c" $(base_args "$c") "$o" 1 > /dev/null 2> "$TMP/err"; rc=$?
        [ $rc -eq 2 ] && grep -qF "option '$o' does not apply to $c" "$TMP/err" || p+="$o: exit $rc: $(head -1 "$TMP/err"); "
        grep -q "nosuch" "$TMP/err" && p+="$o: the file was read first; "
    done < "$TMP/all"
    check "$c refuses the $n options of the other commands (exit 2, naming the option)" "$p"
done

"$OLESIM" static nosuch.yaml --no-such-option > /dev/null 2> "$TMP/err"; rc=$?
check "an unknown option: exit 2, 'unknown option'" \
    "$([ $rc -eq 2 ] && grep -qF "unknown option '--no-such-option'" "$TMP/err" || echo "exit $rc: $(cat "$TMP/err")")"
"$OLESIM" static "$ROOT/models/en50318_2002.yaml" --speed 300 > /dev/null 2> "$TMP/err"; rc=$?
check "olesim static MODEL --speed 300: exit 2" "$([ $rc -eq 2 ] || echo "exit $rc")"

echo "options: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
