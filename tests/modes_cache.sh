#!/usr/bin/env bash
# modes_cache.sh: the modal basis cache (src/reduce/modes_cache.c) from the command line: a miss
# then hits (another speed reuses the entry, the statistics and contact.csv of a hit equal
# the miss's to the byte), a catenary change misses, a truncated / corrupted / other-version
# entry is detected ("stale"), recomputed and rewritten, --no-modes-cache and --modes-cache
# DIR, no temporary file left, two concurrent writers of one entry leave it valid; the
# component-mode reduction's entries (one per distinct component): hits, reuse, damage.
# Writes only into a temporary directory.  Last line: "modes-cache: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
SMALL=tests/cli/small.yaml
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-cache.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
check() { if [ -z "$2" ]; then passed=$((passed + 1)); echo "ok - $1"; else failed=$((failed + 1)); echo "FAIL - $1: ${2%; }"; fi; }
# run NAME [ARGS...]: a short modal run of the small model into $TMP/r/NAME (cache: $TMP/r/.modes)
run() { local n=$1; shift; "$OLESIM" run "$SMALL" --reduction modal --modes 60 --integrator newmark --quiet --no-plots --out "$TMP/r/$n" --set simulation.end_x_m=40 --set "simulation.window_m=[10, 35]" "$@" >"$TMP/$n.out" 2>&1; }
cache_of() { grep -o '"modes_cache": "[a-z]*"' "$TMP/r/$1/summary.json" | sed 's/.*: "//; s/"//'; }
stats() { tr '\n' ' ' <"$TMP/r/$1/summary.json" | sed -E 's/"wall_s": *[-+0-9.eE]+//; s/"timing_s": *\{[^}]*\}//; s/"modes_cache": "[a-z]*"//'; }
entry() { ls "$TMP/r/.modes"/*.modes 2>/dev/null | head -1; }

p=""; run miss || p+="exit $?; "
[ "$(cache_of miss)" = miss ] || p+="modes_cache '$(cache_of miss)' (want miss); "
[ -n "$(entry)" ] || p+="no entry in DIR/../.modes; "
check "first modal run: a miss, the entry written under the output root" "$p"

p=""; run hit || p+="exit $?; "
[ "$(cache_of hit)" = hit ] || p+="modes_cache '$(cache_of hit)' (want hit); "
[ "$(stats miss)" = "$(stats hit)" ] || p+="statistics differ; "
cmp -s "$TMP/r/miss/contact.csv" "$TMP/r/hit/contact.csv" || p+="contact.csv differs; "
e1=$(grep -o '"eigen": [0-9.e-]*' "$TMP/r/miss/summary.json" | cut -d' ' -f2); e2=$(grep -o '"eigen": [0-9.e-]*' "$TMP/r/hit/summary.json" | cut -d' ' -f2)
awk -v a="$e1" -v b="$e2" 'BEGIN { exit !(b < a) }' || p+="timing_s.eigen $e2 on the hit, not below the miss's $e1; "
check "same run again: a hit, byte-identical contact.csv and statistics, eigen $e1 -> $e2 s" "$p"

p=""; run speed --speed 200 --integrator ida || p+="exit $?; "
[ "$(cache_of speed)" = hit ] || p+="modes_cache '$(cache_of speed)' (want hit); "
check "other speed and integrator (IDA): the entry is reused (hit)" "$p"

p=""; run tension --set catenary.contact_wire.tension_N=21000 || p+="exit $?; "
[ "$(cache_of tension)" = miss ] || p+="modes_cache '$(cache_of tension)' (want miss); "
[ "$(ls "$TMP/r/.modes"/*.modes | wc -l)" = 2 ] || p+="want 2 entries; "
rm -f "$(ls -t "$TMP/r/.modes"/*.modes | head -1)"
check "a catenary change (contact-wire tension): a miss, its own entry" "$p"

# damage DESCRIPTION COMMAND: damage the entry, rerun: stale, same answer, then a hit again
damage() {
    local what=$1 f; f=$(entry); shift
    eval "$1" || { check "$what" "could not damage the file"; return; }
    local p=""; run stale || p+="exit $?; "
    [ "$(cache_of stale)" = stale ] || p+="modes_cache '$(cache_of stale)' (want stale); "
    [ "$(stats miss)" = "$(stats stale)" ] || p+="statistics differ from the first run; "
    cmp -s "$TMP/r/miss/contact.csv" "$TMP/r/stale/contact.csv" || p+="contact.csv differs; "
    run again || p+="rerun exit $?; "
    [ "$(cache_of again)" = hit ] || p+="after recomputing: '$(cache_of again)' (want hit: the entry rewritten); "
    check "$what: detected (stale), recomputed, rewritten" "$p"
}
f=$(entry)
damage "truncated entry" 'truncate -s $(( $(stat -c %s "$f") / 2 )) "$f"'
f=$(entry)
damage "one byte of a mode changed" 'printf "\x55" | dd of="$f" bs=1 seek=$(( $(stat -c %s "$f") / 2 )) conv=notrunc status=none'
f=$(entry)
damage "other program version in the header" 'printf "9.9.9\0" | dd of="$f" bs=1 seek=8 conv=notrunc status=none'
f=$(entry)
damage "empty file" ': > "$f"'

p=""; n0=$(ls "$TMP/r/.modes" | wc -l)
run off --no-modes-cache || p+="exit $?; "
[ "$(cache_of off)" = off ] || p+="modes_cache '$(cache_of off)' (want off); "
[ "$(ls "$TMP/r/.modes" | wc -l)" = "$n0" ] || p+="the cache directory changed; "
run own --modes-cache "$TMP/own cache" || p+="exit $?; "
[ "$(cache_of own)" = miss ] && [ "$(ls "$TMP/own cache"/*.modes 2>/dev/null | wc -l)" = 1 ] || p+="--modes-cache DIR: no entry there; "
check "--no-modes-cache: off, nothing written; --modes-cache DIR: the entry in DIR" "$p"

p=""; rm -rf "$TMP/r/.modes"
run c1 & p1=$!; run c2 & p2=$!
wait $p1 || p+="first exit $?; "; wait $p2 || p+="second exit $?; "
[ "$(ls "$TMP/r/.modes" | wc -l)" = 1 ] || p+="$(ls "$TMP/r/.modes" | tr '\n' ' ') (want one entry, no temporary file); "
run c3 || p+="exit $?; "
[ "$(cache_of c3)" = hit ] || p+="after two concurrent writers: '$(cache_of c3)' (want hit); "
[ "$(stats miss)" = "$(stats c3)" ] || p+="statistics differ; "
check "two concurrent runs writing one entry: one valid entry, no temporary file, then a hit" "$p"

# the component-mode reduction keeps one entry per distinct span's component in the same cache
crun() { local n=$1; shift; "$OLESIM" run "$SMALL" --reduction cms --fmax 60 --integrator newmark --quiet --no-plots --out "$TMP/c/$n" --set simulation.end_x_m=40 --set "simulation.window_m=[10, 35]" "$@" >"$TMP/$n.out" 2>&1; }
ccache() { grep -o '"modes_cache": "[a-z-]*"' "$TMP/c/$1/summary.json" | sed 's/.*: "//; s/"//'; }
ccomp() { grep -o '"components[a-z_]*": [0-9]*' "$TMP/c/$1/summary.json" | tr '\n' ' '; }
cstats() { tr '\n' ' ' <"$TMP/c/$1/summary.json" | sed -E 's/"wall_s": *[-+0-9.eE]+//; s/"timing_s": *\{[^}]*\}//; s/"modes_cache": "[a-z-]*"//; s/"components_cached": [0-9]*//'; }
p=""; crun cmiss || p+="exit $?; "
[ "$(ccache cmiss)" = miss ] || p+="modes_cache '$(ccache cmiss)' (want miss); "
ncomp=$(grep -o '"components": [0-9]*' "$TMP/c/cmiss/summary.json" | cut -d' ' -f2)
[ "$(ls "$TMP/c/.modes"/*.modes 2>/dev/null | wc -l)" = "$ncomp" ] || p+="$(ls "$TMP/c/.modes" 2>/dev/null | wc -l) entries for $ncomp components; "
crun chit || p+="exit $?; "
[ "$(ccache chit)" = hit ] || p+="modes_cache '$(ccache chit)' (want hit); "
case "$(ccomp chit)" in *"components_cached\": $ncomp"*) ;; *) p+="$(ccomp chit) (want every component cached); ";; esac
[ "$(cstats cmiss)" = "$(cstats chit)" ] || p+="statistics differ; "
cmp -s "$TMP/c/cmiss/contact.csv" "$TMP/c/chit/contact.csv" || p+="contact.csv differs; "
crun cspeed --speed 200 --integrator ida || p+="exit $?; "
[ "$(ccache cspeed)" = hit ] || p+="another speed and IDA: '$(ccache cspeed)' (want hit); "
check "cms: one entry per component ($ncomp), then hits with byte-identical contact.csv and statistics, reused by another speed and IDA" "$p"

p=""; e=$(ls "$TMP/c/.modes"/*.modes | head -1); sz=$(stat -c %s "$e")
printf 'X' | dd of="$e" bs=1 seek=$((sz / 2)) conv=notrunc status=none
crun cbad || p+="exit $?; "
[ "$(ccache cbad)" = stale ] || p+="a corrupted component: '$(ccache cbad)' (want stale); "
[ "$(cstats cmiss)" = "$(cstats cbad)" ] || p+="statistics differ after the recomputation; "
crun cagain || p+="exit $?; "
[ "$(ccache cagain)" = hit ] || p+="after the rewrite: '$(ccache cagain)' (want hit); "
head -c $((sz - 8)) "$e" > "$e.cut" && mv "$e.cut" "$e"
crun ccut || p+="exit $?; "
[ "$(ccache ccut)" = stale ] || p+="a truncated component: '$(ccache ccut)' (want stale); "
check "cms: a corrupted or truncated component entry is detected (stale), recomputed, rewritten (then a hit)" "$p"

# a component entry as a machine of the other byte order writes it (its header: 32 bytes of text, then
# 36 64-bit integers, then the FNV-1a checksum of the bytes before it), and the size limit
p=""; e=$(ls "$TMP/c/.modes"/*.modes | head -1)
if command -v python3 > /dev/null; then
    python3 tests/foreign_entry.py "$e" 36 || p+="could not rewrite the header; "
    sum0=$(md5sum < "$e")
    "$OLESIM" run "$SMALL" --reduction cms --fmax 60 --integrator newmark --no-plots --out "$TMP/c/cfor" --set simulation.end_x_m=40 \
        --set "simulation.window_m=[10, 35]" >"$TMP/cfor.out" 2>"$TMP/cfor.err" || p+="exit $?; "
    [ "$(ccache cfor)" = other-byte-order ] || p+="modes_cache '$(ccache cfor)' (want other-byte-order); "
    grep -q "other byte order" "$TMP/cfor.err" || p+="no warning: $(head -2 "$TMP/cfor.err"); "
    [ "$(md5sum < "$e")" = "$sum0" ] || p+="the entry was changed; "
    [ "$(cstats cmiss)" = "$(cstats cfor)" ] || p+="statistics differ; "
    check "cms: a component entry of the other byte order: not read, a warning, 'other-byte-order', the entry left" "$p"
else
    echo "skip - cms: an entry of the other byte order: no python3 to rewrite the header"
fi
p=""; crun clim --modes-cache "$TMP/c/lim" --modes-cache-max 1 || p+="exit $?; "
[ -z "$(ls "$TMP/c/lim" 2>/dev/null)" ] || p+="left: $(ls "$TMP/c/lim" | tr '\n' ' '); "
crun cnolim --modes-cache "$TMP/c/lim" --modes-cache-max 0 || p+="exit $?; "
[ "$(ls "$TMP/c/lim"/*.modes 2>/dev/null | wc -l)" = "$ncomp" ] || p+="no limit: $(ls "$TMP/c/lim" | wc -l) entries for $ncomp components; "
check "cms: the cache's size limit (1 byte: no component kept; 0: every component kept)" "$p"

echo "modes-cache: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
