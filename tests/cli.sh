#!/usr/bin/env bash
# cli.sh: command-line tests of olesim against docs/commands.md:
# usage and exit codes, messages for bad model files and bad --set overrides,
# the outputs of info / static / modes / elasticity, the output folder of a
# short run, determinism, and validate on small case files.
#
# Needs only bash, coreutils, grep and awk (no python).  Runs build/olesim from
# the repository root (so relative model paths work) and writes only into a
# temporary directory, removed on exit.  Fixtures: tests/cli/*.yaml; the bad
# model files are made from tests/cli/small.yaml one line at a time (see
# make_bad), so the line numbers the messages must name are fixed here.
# Each check prints "ok - NAME" or "FAIL - NAME: details"; the last line is
# "cli: N passed, M failed" and the exit status is non-zero if any check failed.
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"   # OLESIM_BUILD=build-san: the sanitizer build
FIX=tests/cli
REF=models/en50318_2002.yaml
SMALL=$FIX/small.yaml
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-cli.XXXXXX") || exit 1
BGPIDS=""
cleanup() {
    local p
    for p in $BGPIDS; do kill "$p" 2>/dev/null; done
    wait 2>/dev/null
    chmod -R u+rwx "$TMP" 2>/dev/null
    rm -rf "$TMP"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
T_START=$(date +%s.%N)

passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
skip() { echo "skip - $1: $2"; }
# check NAME PROBLEMS: ok when PROBLEMS is empty
check() { if [ -z "$2" ]; then ok "$1"; else fail "$1" "${2%; }"; fi; }

# x ARGS...: run olesim; RC, stdout in $TMP/out, stderr in $TMP/err
x() { "$OLESIM" "$@" >"$TMP/out" 2>"$TMP/err"; RC=$?; }
# the first lines of stderr on one line, for failure details
errtxt() { head -n 3 "$TMP/err" | tr '\n' ' ' | cut -c 1-400; }
has() { case "$1" in *"$2"*) return 0 ;; esac; return 1; }   # has TEXT SUBSTRING (literal)

if [ ! -x "$OLESIM" ]; then
    fail "build/olesim exists" "$OLESIM not found or not executable (run make)"
    echo "cli: $passed passed, $failed failed"
    exit 1
fi

# ------------------------------------------------------------------ JSON
# json_flat < FILE: prints "path<TAB>value" per scalar (e.g. pantographs[0].mean_N
# 117.3; strings without their quotes); exit 1 with a message on stderr when the
# text is not one well-formed JSON value (RFC 8259: no nan, inf, trailing commas,
# duplicate keys).
JSON_AWK='
function die(m) { printf "invalid JSON: %s at character %d near \"%s\"\n", m, pos, substr(s, pos, 30) > "/dev/stderr"; bad = 1; exit 1 }
function ws() { while (pos <= n && index(" \t\r\n", substr(s, pos, 1))) pos++ }
function str(   out, c) {
    pos++; out = ""
    while (pos <= n) {
        c = substr(s, pos, 1)
        if (c == "\"") { pos++; return out }
        if (c == "\\") { out = out substr(s, pos, 2); pos += 2; continue }
        if (c < " ") die("control character in a string")
        out = out c; pos++
    }
    die("unterminated string")
}
function emit(path, v) { if (path in seen) die("duplicate key " path); seen[path] = 1; print path "\t" v }
function value(path,   c, t) {
    if (++depth > 100) die("too deep")
    ws(); c = substr(s, pos, 1)
    if (c == "{") obj(path)
    else if (c == "[") arr(path)
    else if (c == "\"") emit(path, str())
    else if (match(substr(s, pos, 64), /^-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][-+]?[0-9]+)?/)) {
        t = substr(s, pos, RLENGTH); pos += RLENGTH; emit(path, t)
    }
    else if (substr(s, pos, 4) == "true" || substr(s, pos, 4) == "null") { emit(path, substr(s, pos, 4)); pos += 4 }
    else if (substr(s, pos, 5) == "false") { emit(path, "false"); pos += 5 }
    else die("unexpected character")
    depth--
}
function obj(path,   k, c) {
    pos++; ws()
    if (substr(s, pos, 1) == "}") { pos++; emit(path, "{}"); return }
    for (;;) {
        ws()
        if (substr(s, pos, 1) != "\"") die("expected a key")
        k = str(); ws()
        if (substr(s, pos, 1) != ":") die("expected :")
        pos++
        value(path == "" ? k : path "." k)
        ws(); c = substr(s, pos, 1); pos++
        if (c == "}") return
        if (c != ",") { pos--; die("expected , or }") }
    }
}
function arr(path,   i, c) {
    pos++; ws()
    if (substr(s, pos, 1) == "]") { pos++; emit(path, "[]"); return }
    for (i = 0; ; i++) {
        value(path "[" i "]")
        ws(); c = substr(s, pos, 1); pos++
        if (c == "]") return
        if (c != ",") { pos--; die("expected , or ]") }
    }
}
{ s = s $0 "\n" }
END {
    if (bad) exit 1
    n = length(s); pos = 1; depth = 0
    ws(); if (pos > n) die("empty")
    value("")
    ws(); if (pos <= n) die("text after the value")
}'
json_flat() { awk "$JSON_AWK"; }
# jget FLAT PATH: the value at PATH in a json_flat listing (empty when absent)
jget() { awk -F '\t' -v k="$2" '$1 == k { print $2; exit }' "$1"; }
is_num() { [[ "$1" =~ ^-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][-+]?[0-9]+)?$ ]]; }
# fcmp A OP B: floating-point comparison with awk (OP: < <= > >= ==)
fcmp() { awk -v a="$1" -v b="$3" -v op="$2" 'BEGIN { r = op == "<" ? a < b : op == "<=" ? a <= b : op == ">" ? a > b : op == ">=" ? a >= b : a == b; exit !r }'; }

# ------------------------------------------------------------------ background runs
# The two short runs of the reference model take ~2 s each: start them first
# and check their folders at the end.  60 m ... 70 m of line at 250 km/h (1.008 s
# simulated), analysis window [20, 65] m, which holds the mast at 60 m.
# 0.5 m elements: the 4791 unknowns of docs/commands.md (the model file's default is 0.25 m)
SHORT=(--set simulation.end_x_m=70 --set "simulation.window_m=[20, 65]" --set simulation.element_max_m=0.5)
SHORT_END=70; SHORT_SPEED=250
( exec "$OLESIM" run "$REF" "${SHORT[@]}" --out "$TMP/runA" --no-plots --quiet >"$TMP/runA.stdout" 2>"$TMP/runA.stderr"; ) &
PID_A=$!
( exec "$OLESIM" run "$REF" "${SHORT[@]}" --out "$TMP/runB" --no-plots --json >"$TMP/runB.stdout" 2>"$TMP/runB.stderr"; ) &
PID_B=$!
BGPIDS="$PID_A $PID_B"

# ------------------------------------------------------------------ help, version, usage errors
x --help
p=""; [ "$RC" -eq 0 ] || p+="exit $RC; "; grep -q usage "$TMP/out" || p+="no 'usage' on stdout; "
[ -s "$TMP/err" ] && p+="stderr not empty: $(errtxt); "
check "--help: exit 0, usage on stdout" "$p"

x -h
p=""; [ "$RC" -eq 0 ] || p+="exit $RC; "; grep -q usage "$TMP/out" || p+="no 'usage' on stdout; "
check "-h: exit 0, usage on stdout" "$p"

x --version
p=""; [ "$RC" -eq 0 ] || p+="exit $RC; "
grep -qE '^olesim [0-9]+\.[0-9]+\.[0-9]+' "$TMP/out" || p+="stdout is '$(head -c 80 "$TMP/out")', want 'olesim X.Y.Z'; "
check "--version: exit 0, prints 'olesim X.Y.Z'" "$p"

for c in run validate static modes elasticity info; do
    x "$c" --help
    p=""; [ "$RC" -eq 0 ] || p+="exit $RC; "
    grep -q usage "$TMP/out" || p+="no 'usage' on stdout; "
    grep -q "olesim $c" "$TMP/out" || p+="usage does not show 'olesim $c'; "
    check "$c --help: exit 0, usage on stdout" "$p"
done

# usage_error NAME PATTERN ARGS...: exit 2, nothing on stdout, stderr matches the ERE PATTERN
usage_error() {
    local name=$1 pat=$2 p=""
    shift 2
    x "$@"
    [ "$RC" -eq 2 ] || p+="exit $RC (want 2); "
    [ -s "$TMP/out" ] && p+="stdout not empty; "
    if [ ! -s "$TMP/err" ]; then p+="no message on stderr; "
    elif ! grep -qE -- "$pat" "$TMP/err"; then p+="stderr does not match /$pat/: $(errtxt); "
    fi
    check "$name" "$p"
}
usage_error "no arguments: exit 2, usage on stderr" 'usage'
usage_error "unknown command: exit 2, named" "unknown command 'frobnicate'" frobnicate "$REF"
usage_error "unknown option: exit 2, named" "unknown option '--bogus'" info "$REF" --bogus
usage_error "unknown option of run: exit 2, named" "unknown option '--sped'" run "$REF" --sped 250
usage_error "missing MODEL: exit 2" 'MODEL' static
usage_error "extra argument: exit 2, named" "unexpected argument 'extra.yaml'" info "$REF" extra.yaml
usage_error "--speed without a value: exit 2" '--speed needs a value' run "$REF" --speed
usage_error "--set without a value: exit 2" '--set needs a value' info "$REF" --set
usage_error "--out without a value: exit 2" '--out needs a value' run "$REF" --out
usage_error "--csv without a value: exit 2" '--csv needs a value' static "$REF" --csv
usage_error "validate --json without a value: exit 2" '--json needs a value' validate --json
usage_error "--speed abc: exit 2, not a number" "--speed.*not a number.*abc" run "$REF" --speed abc
usage_error "--speed 250x: exit 2, not a number" "--speed.*not a number.*250x" run "$REF" --speed 250x
usage_error "--speed nan: exit 2" "--speed.*nan" run "$REF" --speed nan
usage_error "--speed 1e999: exit 2" "--speed.*1e999" run "$REF" --speed 1e999
usage_error "--speed 0: exit 2, must be > 0" "--speed must be > 0" run "$REF" --speed 0
usage_error "--speed -250: exit 2, must be > 0" "--speed must be > 0" run "$REF" --speed -250
usage_error "--integrator foo: exit 2, named" "--integrator.*foo" run "$REF" --integrator foo
usage_error "--reduction foo: exit 2, named" "--reduction.*foo" run "$REF" --reduction foo
usage_error "--reduction cms without --fmax: exit 2, named" "--reduction cms needs --fmax" run "$REF" --reduction cms --integrator newmark
usage_error "--reduction cms with --modes: exit 2, named" "--reduction cms needs --fmax" run "$REF" --reduction cms --modes 100 --fmax 80
usage_error "--reduction cms --snapshot: exit 2" "snapshot" run "$REF" --reduction cms --fmax 80 --snapshot 100 --no-modes-cache
usage_error "--reduction cms, HHT: exit 2, named" "HHT" run "$REF" --reduction cms --fmax 30 --integrator newmark --set simulation.hht_alpha=-0.05 --set simulation.end_x_m=2 --set "simulation.window_m=[0,1]" --no-modes-cache --no-plots
usage_error "compare --fmax without --reduction cms: exit 2" "with --reduction cms" compare "$REF" --fmax 80
usage_error "compare --reduction cms without --fmax: exit 2" "needs --fmax" compare "$REF" --reduction cms
usage_error "--count 0: exit 2" "--count" modes "$REF" --count 0
usage_error "--count 2.5: exit 2" "--count" modes "$REF" --count 2.5
usage_error "--fmax -1: exit 2" "--fmax" modes "$REF" --fmax -1
usage_error "--span 0: exit 2" "--span" elasticity "$REF" --span 0
usage_error "--force abc: exit 2" "--force.*abc" elasticity "$REF" --force abc
rm -rf "$TMP/nodir"
x run "$REF" --speed 0 --out "$TMP/nodir" --no-plots
p=""; [ "$RC" -eq 2 ] || p+="exit $RC; "; [ -e "$TMP/nodir" ] && p+="the output folder was created; "
check "run with a bad option writes no output folder" "$p"

# ------------------------------------------------------------------ bad model files
# bad_model NAME CMD FILE LINE FIELD [ARGS...]: `olesim CMD FILE ARGS` exits 2,
# prints nothing on stdout and one line on stderr holding FILE, "FILE:LINE:"
# (unless LINE is -) and FIELD (a literal text: the dotted path of the field).
bad_model() {
    local name=$1 cmd=$2 file=$3 line=$4 field=$5 p="" msg nl
    shift 5
    x "$cmd" "$file" "$@"
    msg=$(cat "$TMP/err"); nl=$(wc -l <"$TMP/err")
    [ "$RC" -eq 2 ] || p+="exit $RC (want 2); "
    [ -s "$TMP/out" ] && p+="stdout not empty; "
    [ "$nl" -eq 1 ] || p+="$nl lines on stderr (want 1 message); "
    has "$msg" "$file" || p+="the file name '$file' is missing; "
    [ "$line" = - ] || has "$msg" "$file:$line:" || p+="'$file:$line:' is missing; "
    [ "$field" = - ] || has "$msg" "$field" || p+="'$field' is missing; "
    [ -n "$p" ] && p+="message: $(errtxt)"
    check "$name" "$p"
}
BAD="$TMP/bad"
mkdir -p "$BAD"
# make_bad NAME LINE KEY TEXT: $BAD/NAME.yaml is small.yaml with line LINE (which
# must contain KEY) replaced by TEXT, or removed when TEXT is DELETE
make_bad() {
    if ! sed -n "${2}p" "$SMALL" | grep -qF -- "$3"; then
        fail "fixture $1" "line $2 of $SMALL no longer holds '$3': update make_bad in tests/cli.sh"
        return 1
    fi
    awk -v n="$2" -v t="$4" 'NR == n { if (t != "DELETE") print t; next } { print }' "$SMALL" >"$BAD/$1.yaml"
}
# NAME | LINE | KEY on that line | replacement | line in the message | field in the message
CASES=(
  "invalid_yaml|15|mass_kg_m|      mass_kg_m: 1.35|15|invalid YAML"
  "tab_indent|19|mass_kg_m|	mass_kg_m: 1.07|19|invalid YAML"
  "unknown_key|14|tension_N|    tension_NN: 20000|14|catenary.contact_wire.tension_NN"
  "unknown_top_key|28|pantographs|pantograph:|28|pantograph"
  "missing_key|15|mass_kg_m|DELETE|14|catenary.contact_wire.mass_kg_m"
  "missing_speed|36|speed_kmh|DELETE|36|simulation.speed_kmh"
  "wrong_type_seq|10|length_m|      length_m: [60]|10|catenary.spans[0].length_m"
  "wrong_type_str|22|stiffness_N_m|    stiffness_N_m: 100 kN/m|22|catenary.droppers.stiffness_N_m"
  "empty_value|14|tension_N|    tension_N:|14|catenary.contact_wire.tension_N"
  "out_of_range|18|tension_N|    tension_N: -16000|18|catenary.messenger_wire.tension_N"
  "zero_speed|36|speed_kmh|  speed_kmh: 0|36|simulation.speed_kmh"
  "non_finite_inf|19|mass_kg_m|    mass_kg_m: .inf|19|catenary.messenger_wire.mass_kg_m"
  "non_finite_nan|16|EI_Nm2|    EI_Nm2: .nan|16|catenary.contact_wire.EI_Nm2"
  "dropper_outside_span|11|droppers_m|      droppers_m: [5.0, 17.0, 30.0, 43.0, 65.0]|11|catenary.spans[0].droppers_m[4]"
  "dropper_at_mast|11|droppers_m|      droppers_m: [0.0, 17.0, 30.0, 43.0, 55.0]|11|catenary.spans[0].droppers_m[0]"
  "droppers_unordered|11|droppers_m|      droppers_m: [5.0, 30.0, 17.0, 43.0, 55.0]|11|catenary.spans[0].droppers_m[2]"
  "presag_count|12|presag_mm|      presag_mm: [0, 0, 0, 0]|12|catenary.spans[0].presag_mm"
  "repeat_not_integer|9|repeat|    - repeat: 1.5|9|catenary.spans[0].repeat"
  "duplicate_key|16|EI_Nm2|    mass_kg_m: 1.5|16|catenary.contact_wire.mass_kg_m"
  "yaml_alias|19|mass_kg_m|    mass_kg_m: *m|19|catenary.messenger_wire.mass_kg_m"
  "mass_index|33|static_force_mass|    static_force_mass: 2|33|pantographs[0].static_force_mass"
  "bad_choice|37|window_m|  filter: fir|37|simulation.filter"
  "window_order|37|window_m|  window_m: [100, 20]|37|simulation.window_m[1]"
)
for c in "${CASES[@]}"; do
    IFS='|' read -r name ln key text mline field <<<"$c"
    make_bad "$name" "$ln" "$key" "$text" || continue
    for cmd in info static; do
        bad_model "bad model ($name): $cmd exits 2, names file:$mline and field" "$cmd" "$BAD/$name.yaml" "$mline" "$field"
    done
done
: >"$BAD/empty.yaml"
printf -- '- 1\n- 2\n' >"$BAD/not_mapping.yaml"
{ cat "$SMALL"; printf -- '---\nname: second\n'; } >"$BAD/two_documents.yaml"
for cmd in info static; do
    bad_model "bad model (empty file): $cmd exits 2, names file:1" "$cmd" "$BAD/empty.yaml" 1 mapping
    bad_model "bad model (a list, not a mapping): $cmd exits 2, names file:1" "$cmd" "$BAD/not_mapping.yaml" 1 mapping
    bad_model "bad model (two YAML documents): $cmd exits 2, names file:38" "$cmd" "$BAD/two_documents.yaml" 38 document
    bad_model "missing model file: $cmd exits 2, names it" "$cmd" "$TMP/no/such/model.yaml" - "No such file"
    bad_model "model path is a directory: $cmd exits 2, names it" "$cmd" "$BAD" - "cannot read"
done
cp "$SMALL" "$BAD/unreadable.yaml"; chmod 000 "$BAD/unreadable.yaml"
if [ -r "$BAD/unreadable.yaml" ]; then
    skip "unreadable model file" "running as root: permissions are not enforced"
else
    for cmd in info static; do
        bad_model "unreadable model file: $cmd exits 2, names it" "$cmd" "$BAD/unreadable.yaml" - "cannot read"
    done
fi
chmod 644 "$BAD/unreadable.yaml"
# --set: the value comes from the command line (no line number), but the message
# must still name the model file and the field
SETS=(
  "bad path (index into a sequence is not a number)|catenary.spans.x=1|catenary.spans"
  "bad path (a scalar has no items)|name.first=1|name.first"
  "bad path (index out of range)|catenary.spans.3.length_m=50|catenary.spans"
  "unknown key|catenary.contact_wire.tension_NN=1|catenary.contact_wire.tension_NN"
  "unknown top-level key|simulaton.speed_kmh=300|simulaton"
  "not a number|catenary.contact_wire.tension_N=abc|catenary.contact_wire.tension_N"
  "non-finite|catenary.contact_wire.tension_N=.nan|catenary.contact_wire.tension_N"
  "out of range|catenary.contact_wire.tension_N=-1|catenary.contact_wire.tension_N"
  "no '='|catenary.contact_wire.tension_N|catenary.contact_wire.tension_N"
  "invalid YAML value|simulation.window_m=[1|simulation.window_m"
)
for c in "${SETS[@]}"; do
    IFS='|' read -r what arg field <<<"$c"
    for cmd in info static; do
        bad_model "--set $what: $cmd exits 2, names the model file and field" "$cmd" "$SMALL" - "$field" --set "$arg"
    done
done
x info "$SMALL" --set catenary.contact_wire.tension_N=25000 --set simulation.speed_kmh=300
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
grep -qE 'wave speed +136\.0[0-9]* m/s' "$TMP/out" || p+="wave speed is not sqrt(25000/1.35) = 136.08 m/s: $(grep 'wave speed' "$TMP/out"); "
grep -qE '300 km/h' "$TMP/out" || p+="speed 300 km/h not shown; "
check "--set of valid values is applied (info)" "$p"
x info "$SMALL" --set catenary.spans.0.length_m=70
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
grep -qE '^line +140\.000 m, 2 spans' "$TMP/out" || p+="line is '$(grep -m1 '^line' "$TMP/out")', want 140 m (2 x 70 m); "
check "--set into a sequence item (catenary.spans.0.length_m=70) is applied" "$p"
# the messages print paths as catenary.spans[0].length_m: --set should take that spelling too
x info "$SMALL" --set 'catenary.spans[0].length_m=70'
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
grep -qE '^line +140\.000 m, 2 spans' "$TMP/out" || p+="not applied; "
check "--set accepts the field path as messages print it (catenary.spans[0].length_m=70)" "$p"

# ------------------------------------------------------------------ info, static, modes, elasticity
x info "$REF" --set simulation.element_max_m=0.5
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
grep -qE '^unknowns +4791( |$)' "$TMP/out" || p+="unknowns line is '$(grep -m1 unknowns "$TMP/out")', want 4791; "
grep -qE '^wave speed +121\.7[0-9]* m/s' "$TMP/out" || p+="wave speed line is '$(grep -m1 'wave speed' "$TMP/out")', want 121.7x m/s; "
check "info: 4791 unknowns, wave speed 121.7x m/s" "$p"
# state of the dynamic system: displacements and velocities of the 4791 catenary
# DOFs and of the 2 pantograph masses: 2 x (4791 + 2) = 9586
grep -qE '^unknowns .* 9586 with velocities and pantographs' "$TMP/out"
check "info: state size with velocities and pantographs is 2 x (4791 + 2) = 9586" \
      "$([ $? -eq 0 ] || echo "got '$(grep -m1 unknowns "$TMP/out")'")"

x static "$REF" --csv "$TMP/static.csv" --set simulation.element_max_m=0.5
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
if [ -f "$TMP/static.csv" ]; then
    h=$(head -n 1 "$TMP/static.csv"); [ "$h" = "wire,x_m,height_m" ] || p+="header is '$h'; "
    n=$(($(wc -l <"$TMP/static.csv") - 1)); [ "$n" -eq 2402 ] || p+="$n data rows, want 2402; "
    bad_rows=$(awk -F, 'NR > 1 && (NF != 3 || ($1 != "contact" && $1 != "messenger") || $3 + 0 <= 0) { c++ } END { print c + 0 }' "$TMP/static.csv")
    [ "$bad_rows" -eq 0 ] || p+="$bad_rows malformed rows; "
    grep -qx 'contact,0.000000,5.300000000' "$TMP/static.csv" || p+="contact wire not at 6.5 - 1.2 = 5.3 m at the first mast; "
    grep -q '^messenger,0.000000,6.5' "$TMP/static.csv" || p+="messenger not at 6.5 m at the first mast; "
else p+="no CSV written; "; fi
ls -A "$TMP" | grep -q '^static.csv.tmp' && p+="temporary file left: $(ls -A "$TMP" | grep '^static.csv.tmp'); "
check "static --csv: header wire,x_m,height_m, 2402 rows, exit 0" "$p"
grep -qE '^ +1 +1 +5\.000' "$TMP/out"
check "static: prints the dropper table" "$([ $? -eq 0 ] || echo "no row for span 1 dropper 1 at 5.000 m")"

x static "$REF" --csv "$TMP/no/such/dir/static.csv"
p=""; [ "$RC" -eq 4 ] || p+="exit $RC (want 4); "; grep -q "$TMP/no/such/dir/static.csv" "$TMP/err" || p+="path not named: $(errtxt); "
check "static --csv into a missing folder: exit 4 (I/O error), names the file" "$p"

x modes "$REF" --count 5 --csv "$TMP/modes.csv"
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
if [ -f "$TMP/modes.csv" ]; then
    n=$(($(wc -l <"$TMP/modes.csv") - 1)); [ "$n" -eq 5 ] || p+="$n data rows, want 5; "
    f1=$(awk -F, 'NR == 2 { print $2 }' "$TMP/modes.csv")
    { is_num "$f1" && fcmp "$f1" '>=' 0.5 && fcmp "$f1" '<=' 2; } || p+="first frequency '$f1' Hz not in [0.5, 2]; "
    awk -F, 'NR > 2 && $2 + 0 < prev { exit 1 } NR > 1 { prev = $2 + 0 }' "$TMP/modes.csv" || p+="frequencies not ascending; "
else p+="no CSV written; "; fi
check "modes --count 5 --csv: 5 rows, first frequency in [0.5, 2] Hz" "$p"

x modes "$REF" --fmax 2
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
awk '/ Hz$/ && $2 + 0 > 2 { exit 1 }' "$TMP/out" || p+="a frequency above 2 Hz is listed; "
[ "$(grep -c ' Hz$' "$TMP/out")" -ge 1 ] || p+="no frequency listed; "
check "modes --fmax 2: lists only frequencies <= 2 Hz" "$p"

x elasticity "$REF" --span 5 --csv "$TMP/elast.csv"
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
mid=$(sed -nE 's/.*mid-span.*: ([-0-9.eE+]+) mm\/N.*/\1/p' "$TMP/out")
drop=$(sed -nE 's/.*first dropper.*: ([-0-9.eE+]+) mm\/N.*/\1/p' "$TMP/out")
uni=$(sed -nE 's/.*uniformity.*: ([-0-9.eE+]+) %.*/\1/p' "$TMP/out")
{ is_num "$mid" && fcmp "$mid" '>' 0; } || p+="no positive mid-span elasticity in mm/N ('$mid'); "
{ is_num "$drop" && fcmp "$drop" '>' 0; } || p+="no positive first-dropper elasticity in mm/N ('$drop'); "
{ is_num "$uni" && fcmp "$uni" '>=' 0 && fcmp "$uni" '<=' 100; } || p+="no uniformity in 0..100 % ('$uni'); "
is_num "$mid" && is_num "$drop" && { fcmp "$mid" '>' "$drop" || p+="mid-span ($mid) not softer than at the first dropper ($drop); "; }
if [ -f "$TMP/elast.csv" ]; then
    h=$(head -n 1 "$TMP/elast.csv"); [ "$h" = "x_m,elasticity_mm_N" ] || p+="CSV header is '$h'; "
    n=$(($(wc -l <"$TMP/elast.csv") - 1)); [ "$n" -eq 121 ] || p+="$n CSV rows, want 121 (240 to 300 m by 0.5 m); "
    cm=$(awk -F, '$1 + 0 == 270 { printf "%.4f", $2 }' "$TMP/elast.csv")
    [ "$cm" = "$mid" ] || p+="CSV mid-span value '$cm' differs from the printed '$mid'; "
else p+="no CSV written; "; fi
check "elasticity --span 5 --csv: mid-span, first dropper (mm/N), uniformity" "$p"

usage_error "elasticity --span 99: exit 2, says how many spans" "10 spans" elasticity "$REF" --span 99

x info "$FIX/no_pantograph.yaml"
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "; grep -qE '^pantographs +0' "$TMP/out" || p+="no 'pantographs 0' line; "
check "info of a model without pantographs: exit 0, 0 pantographs" "$p"

# ------------------------------------------------------------------ run: refusals, small runs
# no_pantograph_run NAME ARGS...: exit 2, one clear message, naming the file once, no output folder
no_pantograph_run() {
    local name=$1 file=$2 p="" msg
    shift 2
    rm -rf "$TMP/np"
    x run "$file" "$@" --out "$TMP/np" --no-plots --quiet
    msg=$(cat "$TMP/err")
    [ "$RC" -eq 2 ] || p+="exit $RC (want 2); "
    [ "$(wc -l <"$TMP/err")" -eq 1 ] || p+="$(wc -l <"$TMP/err") lines on stderr (want 1); "
    has "$msg" pantograph || p+="the message does not mention pantographs; "
    has "$msg" "$file" || p+="the file is not named; "
    [ "$(grep -oF -- "$file" "$TMP/err" | wc -l)" -le 1 ] || p+="the file is named more than once; "
    [ -e "$TMP/np" ] && p+="an output folder was written; "
    [ -n "$p" ] && p+="message: $(errtxt)"
    check "$name" "$p"
}
no_pantograph_run "run of a model file without pantographs: exit 2, clear message" "$FIX/no_pantograph.yaml"
no_pantograph_run "run with --set pantographs=[]: exit 2, clear message" "$SMALL" --set 'pantographs=[]'

# the Newmark step and HHT alpha are model-file keys: --set reaches the integrator and summary.json says so
x run "$SMALL" --speed 300 --integrator newmark --set simulation.end_x_m=30 --set "simulation.window_m=[20, 30]" --set simulation.newmark_dt_s=5e-4 \
    --set simulation.hht_alpha=-0.05 --out "$TMP/nmdt" --no-plots --quiet
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
if [ -f "$TMP/nmdt/summary.json" ]; then
    json_flat <"$TMP/nmdt/summary.json" >"$TMP/nmdt.flat" 2>/dev/null || p+="summary.json is not JSON; "
    dt=$(awk -F'\t' '$1 == "newmark_dt_s" { print $2 }' "$TMP/nmdt.flat")
    al=$(awk -F'\t' '$1 == "hht_alpha" { print $2 }' "$TMP/nmdt.flat")
    st=$(awk -F'\t' '$1 == "solver.steps" { print $2 }' "$TMP/nmdt.flat")
    ss=$(awk -F'\t' '$1 == "simulated_s" { print $2 }' "$TMP/nmdt.flat")
    [ "$dt" = "0.0005" ] || p+="newmark_dt_s = '$dt'; "
    [ "$al" = "-0.05" ] || p+="hht_alpha = '$al'; "
    awk -v st="$st" -v ss="$ss" 'BEGIN { exit !(st > 0 && (st * 5e-4 - ss) ^ 2 < 1e-6) }' || p+="$st steps for $ss s; "
else p+="no summary.json; "; fi
check "simulation.newmark_dt_s / hht_alpha by --set: the step count follows, summary.json records them" "$p"
x run "$SMALL" --integrator newmark --set simulation.hht_alpha=-0.5 --set simulation.end_x_m=30 --set "simulation.window_m=[20, 30]" --out "$TMP/nmbad" --no-plots --quiet
p=""; [ "$RC" -eq 2 ] || p+="exit $RC (want 2); "
has "$(cat "$TMP/err")" "simulation.hht_alpha" || p+="the field is not named: $(errtxt); "
[ -e "$TMP/nmbad" ] && p+="an output folder was written; "
check "simulation.hht_alpha outside [-1/3, 0]: exit 2 naming the field, no output" "$p"

touch "$TMP/a_file"
x run "$SMALL" --set simulation.end_x_m=30 --set "simulation.window_m=[20, 30]" --out "$TMP/a_file" --no-plots --quiet
p=""; [ "$RC" -eq 4 ] || p+="exit $RC (want 4): $(errtxt); "
check "run --out onto an existing file: exit 4 (I/O error)" "$p"

mkdir -p "$TMP/cwd"
# also: an analysis window [20, 30] m that holds no mast (not --quiet: the summary line on stderr)
( cd "$TMP/cwd" && exec "$OLESIM" run "$ROOT/$SMALL" --speed 300 --set simulation.end_x_m=30 \
      --set 'simulation.window_m=[20, 30]' --no-plots ) >"$TMP/out" 2>"$TMP/err"
RC=$?
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
[ -f "$TMP/cwd/out/small-300kmh/summary.json" ] || p+="no out/small-300kmh/summary.json; found: $(cd "$TMP/cwd" && find . -name summary.json | tr '\n' ' '); "
check "run without --out writes out/<model>-<speed>kmh/" "$p"
p=""; sed 's/output in .*//' "$TMP/err" | grep -qiE '(^|[^a-z])(-?inf|nan)([^a-z]|$)' && p+="stderr shows a non-number: $(errtxt)"
if [ -f "$TMP/cwd/out/small-300kmh/summary.json" ]; then
    json_flat <"$TMP/cwd/out/small-300kmh/summary.json" >/dev/null 2>"$TMP/jerr" || p+="summary.json: $(cat "$TMP/jerr")"
fi
check "run with no mast in the analysis window: summary line and summary.json without inf/nan" "$p"

# ------------------------------------------------------------------ validate
# validate runs write out/<case name>/ under the current folder: run them in $TMP/cwd
# with the case files given by absolute path (their model paths are relative to them).
v() { ( cd "$TMP/cwd" && exec "$OLESIM" validate "$@" ) >"$TMP/out" 2>"$TMP/err"; RC=$?; }

v "$ROOT/$FIX/case_no_model.yaml" --json "$TMP/v_nomodel.json" --no-plots
p=""; [ "$RC" -eq 2 ] || p+="exit $RC (want 2); "
grep -q 'does/not/exist.yaml' "$TMP/err" || p+="the missing model file is not named; "
[ -e "$TMP/v_nomodel.json" ] && p+="--json file written for a failed validation; "
ls -A "$TMP" | grep -q 'v_nomodel.json.' && p+="temporary file left: $(ls -A "$TMP" | grep 'v_nomodel.json.'); "
[ -n "$p" ] && p+="message: $(errtxt)"
check "validate, case whose model does not exist: exit 2, model named, no --json file" "$p"
p=""; grep -q 'case_no_model.yaml' "$TMP/err" || p+="the case file is not named: $(errtxt)"
check "validate, case whose model does not exist: the case file is named" "$p"

bad_model "validate, case with an unknown key: exit 2, names file:5 and key" validate "$ROOT/$FIX/case_unknown_key.yaml" 5 speed --no-plots
bad_model "validate, case with an unknown band quantity: exit 2, names file:7" validate "$ROOT/$FIX/case_bad_band.yaml" 7 bands.mean_NN --no-plots
bad_model "validate, missing case file: exit 2, names it" validate "$TMP/no_case.yaml" - "No such file" --no-plots
bad_model "validate, case whose set: names an unknown key: exit 2, names the case file and key" validate "$ROOT/$FIX/case_bad_set.yaml" - catenary.bogus_m --no-plots

# validate_json NAME FILE: FILE is well-formed JSON with the keys of docs/commands.md
validate_json() {
    local p="" flat="$TMP/vflat" q i
    if ! json_flat <"$2" >"$flat" 2>"$TMP/jerr"; then
        check "$1" "$(cat "$TMP/jerr")"; return
    fi
    for q in pass cases[0].name cases[0].speed_kmh cases[0].pass; do [ -n "$(jget "$flat" "$q")" ] || p+="no $q; "; done
    for i in 0 1 2 3 4 5 6 7; do
        for q in quantity value min max pass; do
            [ -n "$(jget "$flat" "cases[0].rows[$i].$q")" ] || { p+="no cases[0].rows[$i].$q; "; break 2; }
        done
    done
    check "$1" "$p"
}

v "$ROOT/$FIX/case_ok.yaml" --json "$TMP/v_ok.json" --no-plots
p=""; [ "$RC" -eq 0 ] || p+="exit $RC (want 0): $(errtxt); "
grep -q 'validation: every row passes' "$TMP/out" || p+="no 'every row passes' line; "
[ "$(grep -cE '^ +(mean_N|std_N|stat_max_N|stat_min_N|max_N|min_N|uplift_max_mm|loss_pct) .* pass$' "$TMP/out")" -eq 8 ] || p+="the table has not 8 passing rows; "
check "validate, passing case: exit 0, table of 8 passing rows" "$p"
if [ -f "$TMP/v_ok.json" ]; then
    validate_json "validate --json FILE (passing case): well-formed, keys of docs/commands.md" "$TMP/v_ok.json"
    json_flat <"$TMP/v_ok.json" >"$TMP/vflat" 2>/dev/null
    [ "$(jget "$TMP/vflat" pass)" = true ] && [ "$(jget "$TMP/vflat" 'cases[0].pass')" = true ]
    check "validate --json FILE (passing case): pass true" "$([ $? -eq 0 ] || echo "pass is not true")"
else
    fail "validate --json FILE (passing case): written" "no $TMP/v_ok.json"
fi

v "$ROOT/$FIX/case_fail.yaml" --json "$TMP/v_fail.json" --no-plots
p=""; [ "$RC" -eq 1 ] || p+="exit $RC (want 1): $(errtxt); "
grep -qE '^ +mean_N .* FAIL$' "$TMP/out" || p+="no failing mean_N row; "
json_flat <"$TMP/v_fail.json" >"$TMP/vflat" 2>/dev/null && [ "$(jget "$TMP/vflat" pass)" = false ] || p+="--json pass is not false; "
check "validate, failing band: exit 1, FAIL row, --json pass false" "$p"

v "$ROOT/$FIX/case_partial.yaml" --json "$TMP/v_partial.json" --no-plots
p=""; [ "$RC" -eq 0 ] || p+="exit $RC (want 0): $(errtxt); "
check "validate, case with bands for some quantities only: exit 0" "$p"
if [ -f "$TMP/v_partial.json" ]; then
    validate_json "validate --json FILE (bands for some quantities only): well-formed JSON" "$TMP/v_partial.json"
else
    fail "validate --json FILE (bands for some quantities only): written" "no $TMP/v_partial.json"
fi

# ------------------------------------------------------------------ the two reference runs
wait "$PID_A"; RC_A=$?
wait "$PID_B"; RC_B=$?
BGPIDS=""
A="$TMP/runA"; B="$TMP/runB"
p=""; [ "$RC_A" -eq 0 ] || p+="run A: exit $RC_A: $(head -c 300 "$TMP/runA.stderr"); "
[ "$RC_B" -eq 0 ] || p+="run B: exit $RC_B: $(head -c 300 "$TMP/runB.stderr"); "
check "run of the short reference variant (--out DIR --no-plots): exit 0" "$p"
p=""; [ -s "$TMP/runA.stderr" ] && p+="$(head -c 300 "$TMP/runA.stderr")"
check "run --quiet: nothing on stderr" "$p"

p=""
for f in summary.json contact.csv supports.csv geometry.csv events.csv; do [ -f "$A/$f" ] || p+="no $f; "; done
check "run: DIR holds summary.json, contact.csv, supports.csv, geometry.csv, events.csv" "$p"
left=$(ls -A "$A" 2>/dev/null | grep -E '^\.|\.tmp' | tr '\n' ' ')
check "run: no temporary files left in DIR" "$([ -z "$left" ] || echo "left: $left")"

# summary.json
FLAT="$TMP/summary.flat"
if json_flat <"$A/summary.json" >"$FLAT" 2>"$TMP/jerr"; then ok "summary.json is well-formed JSON"
else fail "summary.json is well-formed JSON" "$(cat "$TMP/jerr")"; : >"$FLAT"; fi
p=""
for k in olesim_version model speed_kmh integrator reduction modes unknowns simulated_s wall_s \
         timing_s.setup timing_s.static timing_s.eigen timing_s.integration timing_s.post \
         sample_hz filter 'window_m[0]' 'window_m[1]' 'pantographs[0].index' \
         'pantographs[0].mean_N' 'pantographs[0].std_N' 'pantographs[0].stat_max_N' 'pantographs[0].stat_min_N' \
         'pantographs[0].max_N' 'pantographs[0].min_N' 'pantographs[0].loss_pct' uplift_max_mm \
         'supports[0].x_m' 'supports[0].uplift_max_mm' \
         events.dropper_slack events.dropper_taut events.contact_loss events.contact_restore \
         solver.steps solver.residual_evals solver.jacobian_evals solver.factorizations; do
    [ -n "$(jget "$FLAT" "$k")" ] || p+="$k; "
done
check "summary.json has every key of docs/commands.md" "$([ -z "$p" ] || echo "missing: $p")"
p=""
[ "$(jget "$FLAT" model)" = "$REF" ] || p+="model '$(jget "$FLAT" model)'; "
fcmp "$(jget "$FLAT" speed_kmh)" == 250 || p+="speed_kmh '$(jget "$FLAT" speed_kmh)'; "
[ "$(jget "$FLAT" integrator)" = ida ] || p+="integrator '$(jget "$FLAT" integrator)'; "
[ "$(jget "$FLAT" reduction)" = none ] || p+="reduction '$(jget "$FLAT" reduction)'; "
[ "$(jget "$FLAT" modes)" = null ] || p+="modes '$(jget "$FLAT" modes)' (want null without modal reduction); "
[ "$(jget "$FLAT" unknowns)" = 4791 ] || p+="unknowns '$(jget "$FLAT" unknowns)'; "
fcmp "$(jget "$FLAT" simulated_s)" == 1.008 || p+="simulated_s '$(jget "$FLAT" simulated_s)' (want 70 m / 250 km/h = 1.008 s); "
fcmp "$(jget "$FLAT" sample_hz)" == 1000 || p+="sample_hz '$(jget "$FLAT" sample_hz)'; "
[ "$(jget "$FLAT" filter)" = fft-20Hz ] || p+="filter '$(jget "$FLAT" filter)'; "
{ fcmp "$(jget "$FLAT" 'window_m[0]')" == 20 && fcmp "$(jget "$FLAT" 'window_m[1]')" == 65; } || p+="window_m not [20, 65]; "
for k in mean_N std_N stat_max_N stat_min_N max_N min_N loss_pct; do
    is_num "$(jget "$FLAT" "pantographs[0].$k")" || p+="pantographs[0].$k '$(jget "$FLAT" "pantographs[0].$k")' not a number; "
done
m=$(jget "$FLAT" 'pantographs[0].mean_N')
is_num "$m" && { fcmp "$m" '>' 50 && fcmp "$m" '<' 200; } || p+="mean_N '$m' not near the 120 N static force; "
is_num "$(jget "$FLAT" uplift_max_mm)" || p+="uplift_max_mm '$(jget "$FLAT" uplift_max_mm)' not a number (the window holds the mast at 60 m); "
fcmp "$(jget "$FLAT" 'supports[0].x_m')" == 60 || p+="supports[0].x_m '$(jget "$FLAT" 'supports[0].x_m')', want 60 (the only mast in the window); "
[ -z "$(jget "$FLAT" 'supports[1].x_m')" ] || p+="supports lists masts outside the window; "
fcmp "$(jget "$FLAT" solver.steps)" '>' 0 || p+="solver.steps not > 0; "
check "summary.json values: model, speed, ida, none, 4791, 1.008 s, 1000 Hz, fft-20Hz, window, stats" "$p"
wall=$(jget "$FLAT" wall_s)
sum=$(awk -F '\t' '$1 ~ /^timing_s\./ { s += $2 } END { print s + 0 }' "$FLAT")
p=""; is_num "$wall" || p+="wall_s '$wall'; "
awk -v w="$wall" -v s="$sum" 'BEGIN { d = w - s; if (d < 0) d = -d; exit !(d <= 0.001 + 1e-3 * w) }' || p+="timing_s parts add up to $sum s, wall_s is $wall s; "
fcmp "$(jget "$FLAT" timing_s.integration)" '>' 0 || p+="timing_s.integration not > 0; "
check "summary.json timing_s parts add up to wall_s" "$p"

# contact.csv
rows_want=$(awk -v L="$SHORT_END" -v v="$SHORT_SPEED" 'BEGIN { d = L / (v / 3.6); printf "%d", int(d * 1000 + 1e-6) + 1 }')
p=""
h=$(head -n 1 "$A/contact.csv" 2>/dev/null)
[ "$h" = "t_s,x_m,force_N_0,force_filtered_N_0,head_m_0" ] || p+="header is '$h'; "
n=$(($(wc -l <"$A/contact.csv") - 1)); [ "$n" -eq "$rows_want" ] || p+="$n rows, want $rows_want (1.008 s x 1000 + 1); "
check "contact.csv: header t_s,x_m,force_N_0,force_filtered_N_0,head_m_0 and $rows_want rows" "$p"
p=$(awk -F, -v v="$SHORT_SPEED" 'NR > 1 {
        k = NR - 2; t = $1 + 0; xx = $2 + 0
        if (NF != 5) { printf "row %d has %d fields; ", NR, NF; exit }
        d = t - k / 1000; if (d < 0) d = -d
        if (d > 1e-6) { printf "row %d: t_s %s, want %.6f; ", NR, $1, k / 1000; exit }
        d = xx - t * v / 3.6; if (d < 0) d = -d
        if (d > 1e-5) { printf "row %d: x_m %s, want %.6f; ", NR, $2, t * v / 3.6; exit }
        if ($3 == "" || $3 ~ /nan|inf/) { printf "row %d: force %s; ", NR, $3; exit } }' "$A/contact.csv")
check "contact.csv: t_s every 1 ms from 0, x_m = speed x t, finite forces" "$p"

# supports.csv: t_s and one column per mast (11 masts, every 60 m)
want="t_s"; for xm in 0 60 120 180 240 300 360 420 480 540 600; do want+=",uplift_m_$xm"; done
p=""; h=$(head -n 1 "$B/supports.csv" 2>/dev/null)
[ "$h" = "$want" ] || p+="header is '$h', want '$want'; "
n=$(($(wc -l <"$A/supports.csv") - 1)); [ "$n" -eq "$rows_want" ] || p+="$n rows, want $rows_want; "
check "supports.csv: t_s and uplift_m_<x> for each of the 11 masts, one row per sample" "$p"

# geometry.csv, events.csv
p=""; h=$(head -n 1 "$A/geometry.csv" 2>/dev/null)
nm=$(grep -c '^mast,' "$A/geometry.csv"); nd=$(grep -c '^dropper,' "$A/geometry.csv")
[ "$nm" -eq 11 ] && [ "$nd" -eq 90 ] || p+="$nm masts and $nd droppers, want 11 and 90; "
check "geometry.csv: 11 masts, 90 droppers" "$p"
p=""; h=$(head -n 1 "$A/events.csv" 2>/dev/null)
[ "$h" = "t_s,x_m,event,index" ] || p+="header is '$h'; "
ne=$(($(wc -l <"$A/events.csv") - 1))
se=$(awk -F '\t' '$1 ~ /^events\./ { s += $2 } END { print s + 0 }' "$FLAT")
[ "$ne" -eq "$se" ] || p+="$ne rows, but the summary counts $se events; "
awk -F, 'NR > 1 && $3 !~ /^(dropper_slack|dropper_taut|contact_loss|contact_restore)$/ { exit 1 }' "$A/events.csv" || p+="unknown event kind; "
awk -F, 'NR > 2 && $1 + 0 < prev { exit 1 } NR > 1 { prev = $1 + 0 }' "$A/events.csv" || p+="events not in time order; "
check "events.csv: header, one row per counted event, in time order" "$p"

# --json on stdout
p=""
[ "$(head -c 1 "$TMP/runB.stdout")" = "{" ] || p+="stdout does not start with '{': $(head -c 60 "$TMP/runB.stdout"); "
grep -q '"mean_N"' "$TMP/runB.stdout" || p+="no mean_N; "
json_flat <"$TMP/runB.stdout" >/dev/null 2>"$TMP/jerr" || p+="$(cat "$TMP/jerr"); "
cmp -s "$TMP/runB.stdout" "$B/summary.json" || p+="differs from DIR/summary.json; "
check "run --json: the summary on stdout, well-formed, same as summary.json" "$p"

# determinism
p=""
for f in contact.csv supports.csv events.csv geometry.csv; do cmp -s "$A/$f" "$B/$f" || p+="$f differs; "; done
mask() { tr '\n' ' ' <"$1" | sed -E 's/"wall_s": *[-+0-9.eE]+/"wall_s": T/; s/"timing_s": *\{[^}]*\}/"timing_s": T/'; }
[ "$(mask "$A/summary.json")" = "$(mask "$B/summary.json")" ] || p+="summary.json differs beyond wall_s and timing_s; "
check "determinism: two identical runs give identical CSV files and summaries (timings aside)" "$p"

# compare: the wall-time columns (eigen first time, from the private cache, Newmark and IDA integration)
# col FILE ROW NAME: the value of column NAME in the row whose first field is ROW
col() { awk -F, -v r="$2" -v n="$3" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $1 == r { print $(c[n]); exit }' "$1"; }
pos() { awk -v v="$1" 'BEGIN { exit !(v != "" && v + 0 > 0) }'; }
same_t() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; exit !(a != "" && d < 6e-4 && d > -6e-4) }'; }   # 4 and 3 decimals
CMP="$TMP/cmp"
x compare "$SMALL" --set simulation.element_max_m=0.5 --modes 10,30 --integrator newmark --no-plots --quiet --out "$CMP"
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(head -c 300 "$TMP/err"); "
C="$CMP/compare.csv"
for n in eigen_first_s eigen_cached_s newmark_integration_s ida_integration_s; do
    head -n 1 "$C" 2>/dev/null | tr ',' '\n' | grep -qx "$n" || p+="no column $n; "
done
for k in newmark_integration_s ida_integration_s; do pos "$(col "$C" full $k)" || p+="full: $k '$(col "$C" full $k)'; "; done
[ -z "$(col "$C" full eigen_first_s)$(col "$C" full eigen_cached_s)" ] || p+="full row: eigen columns not empty; "
for N in 10 30; do
    for k in eigen_first_s eigen_cached_s newmark_integration_s ida_integration_s; do
        pos "$(col "$C" $N $k)" || p+="$N modes: $k '$(col "$C" $N $k)'; "
    done
    awk -v a="$(col "$C" $N eigen_cached_s)" -v b="$(col "$C" $N eigen_first_s)" 'BEGIN { exit !(a < b) }' \
        || p+="$N modes: eigen from the cache $(col "$C" $N eigen_cached_s) s not below the first $(col "$C" $N eigen_first_s) s; "
    same_t "$(col "$C" $N newmark_integration_s)" "$(col "$C" $N integration_s)" || p+="$N modes: integration_s is not Newmark's; "
done
grep -q 'eigen first s | eigen cached s | integration s | Newmark s | IDA s' "$CMP/compare.md" || p+="compare.md lacks the time columns; "
[ -z "$(ls -A "$CMP" | grep -v -x -e compare.csv -e compare.md)" ] || p+="left in DIR: $(ls -A "$CMP" | tr '\n' ' '); "
check "compare: eigen first / from the cache, Newmark and IDA wall times, positive, for the full run and each N; no cache left" "$p"
x compare "$SMALL" --set simulation.element_max_m=0.5 --modes 10,30 --integrator ida --shared-basis --no-plots --quiet --out "$CMP-s"
p=""; [ "$RC" -eq 0 ] || p+="exit $RC: $(head -c 300 "$TMP/err"); "
C="$CMP-s/compare.csv"
for N in 10 30; do
    for k in eigen_first_s newmark_integration_s ida_integration_s; do pos "$(col "$C" $N $k)" || p+="$N modes: $k '$(col "$C" $N $k)'; "; done
    [ -z "$(col "$C" $N eigen_cached_s)" ] || p+="$N modes: eigen_cached_s with a given basis; "
    same_t "$(col "$C" $N ida_integration_s)" "$(col "$C" $N integration_s)" || p+="$N modes: integration_s is not IDA's; "
done
check "compare --shared-basis --integrator ida: no cached column (the basis is given), both integrators timed" "$p"

# ------------------------------------------------------------------ end
T_END=$(date +%s.%N)
echo "# run time $(awk -v a="$T_START" -v b="$T_END" 'BEGIN { printf "%.1f", b - a }') s (reference runs: $(jget "$FLAT" wall_s) s wall each)"
echo "cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
