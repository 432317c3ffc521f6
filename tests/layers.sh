#!/usr/bin/env bash
# layers.sh: the source tree's shape (docs/architecture.md).  src/ holds one folder per layer,
# listed lowest first in the Makefile's LAYERS; a file includes only headers of its own layer or
# of a layer below it, by the folder-qualified name ("model/mesh.h"); no source file is over 800
# lines; the library's headers and sources never include the command line's.  The checks are
# shown to catch what they look for on made-up files.  Last line: "layers: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
passed=0; failed=0
check() { if [ -z "$2" ]; then passed=$((passed + 1)); echo "ok - $1"; else failed=$((failed + 1)); echo "FAIL - $1: $2"; fi; }

layers=$(sed -n 's/^LAYERS *:= *//p' Makefile)
check "the Makefile lists the layers" "$([ -n "$layers" ] || echo "no LAYERS line")"
rank() { local i=0 l; for l in $layers; do [ "$l" = "$1" ] && { echo $i; return; }; i=$((i + 1)); done; echo -1; }

# upward: FILE's includes of src headers that are not in its own layer or below (one line each)
upward() {
    local file=$1 own=$2 inc lay r0 r
    r0=$(rank "$own")
    for inc in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$file"); do
        [ "$inc" = olesim.h ] && continue
        case "$inc" in
            */*) lay=${inc%%/*} ;;
            *) echo "$file: \"$inc\" without its folder"; continue ;;
        esac
        r=$(rank "$lay")
        if [ "$r" -lt 0 ] || [ ! -e "src/$inc" ]; then echo "$file: \"$inc\" is no header of src/"
        elif [ "$r" -gt "$r0" ]; then echo "$file ($own) includes \"$inc\" ($lay, a higher layer)"; fi
    done
}

folders=""; bad=""
for d in src/*/; do
    d=${d%/}; d=${d#src/}; folders+="$d "
    [ "$(rank "$d")" -ge 0 ] || bad+="src/$d is no layer of the Makefile; "
done
check "every folder of src/ is a layer" "$bad"
check "src/ holds no loose source file" "$(ls src/*.[ch] 2>/dev/null | tr '\n' ' ')"

hits=""
for d in $folders; do
    for f in src/"$d"/*.[ch]; do [ -e "$f" ] && hits+=$(upward "$f" "$d"; echo); done
done
check "no include from a lower layer to a higher one, every include by its folder" "$(echo "$hits" | sed '/^$/d' | tr '\n' ';')"

big=$(wc -l src/*/*.[ch] | awk '$2 != "total" && $1 > 800 { printf "%s (%d) ", $2, $1 }')
check "no source file is over 800 lines" "$big"

# the checks catch what they look for
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-layers.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
printf '#include "olesim.h"\n#include "cli/sweep.h"\n#include "base/error.h"\n' > "$TMP/a.c"
check "a model file including the command line's header is caught" \
    "$(upward "$TMP/a.c" model | grep -q 'cli/sweep.h' || echo "not caught")"
check "an include of its own layer or below passes" "$(upward "$TMP/a.c" cli)"
printf '#include "mesh.h"\n' > "$TMP/b.c"
check "an include without its folder is caught" "$(upward "$TMP/b.c" model | grep -q 'without its folder' || echo "not caught")"

echo "layers: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
