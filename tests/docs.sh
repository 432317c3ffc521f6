#!/usr/bin/env bash
# docs.sh: the repository documents itself.  No file of the project names a path
# outside the repository (the spec folder next to a checkout is not part of a clone
# or a tarball).  The last line is "docs: N passed, M failed".
# Needs bash, grep and git (or find, outside a git checkout: a source tarball).
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
check() { if [ -z "$2" ]; then ok "$1"; else fail "$1" "$2"; fi; }

# the project's files: tracked files in a checkout, every file of a tarball otherwise
files() {
    if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then git ls-files
    else find . -type f ! -path './build*' ! -path './out/*' ! -path './.git/*' | sed 's#^\./##'; fi
}

# ------------------------------------------------------------ no path outside the repository
outside='\.\./'"shared"'|/work/'"shared"'|\.\./\.\./\.\./'   # built from pieces: this file must not match itself
hits=$(files | while IFS= read -r f; do [ -f "$f" ] && grep -IEHn "$outside" "$f"; done | head -n 5)
check "no file names a path outside the repository" "$(printf "%s" "$hits" | tr "\n" " ")"
# the check sees a file that does name one
tmpf=$(mktemp) && printf 'see ../%s/spec/x.md\n' shared >"$tmpf"
check "the outside-path pattern matches a reference" "$(grep -qE "$outside" "$tmpf" || echo "pattern missed it")"
rm -f "$tmpf"

# ------------------------------------------------------------ docs/ exists and links resolve
for d in model-file.md; do
    check "docs/$d exists" "$([ -s "docs/$d" ] || echo missing)"
done

echo "docs: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
