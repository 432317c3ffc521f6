#!/usr/bin/env bash
# docs.sh: the repository documents itself.  No file of the project names a path
# outside the repository (the spec folder next to a checkout is not part of a clone
# or a tarball).
# The documents of docs/ exist and every repository path they name exists.  The
# man page docs/olesim.1 carries every synopsis line and option of `olesim --help`
# and `olesim CMD --help` (and docs/commands.md every option), its header the
# program's version, and groff finds nothing to warn about.  Every key of a real
# summary.json and validate --json output is documented in docs/commands.md.
# Needs bash, grep, sed, awk and git (or find, outside a git checkout: a source
# tarball); groff when installed.  The last line is "docs: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
skip() { echo "skip - $1: $2"; }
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

# ------------------------------------------------------------ docs/ exists and its paths resolve
for d in README.md commands.md model-file.md en50318-2002.md theory.md real-lines.md olesim.1; do
    check "docs/$d exists" "$([ -s "docs/$d" ] || echo missing)"
done
# every repository path the documentation names exists (globs, placeholders in capitals
# such as validation/SUITE/CASE.yaml, and output prefixes such as docs/sweep-speed(.png) pass)
p=""
for f in README.md docs/*.md docs/olesim.1; do
    for ref in $(sed 's/\\-/-/g' "$f" | grep -oE '(^|[^A-Za-z0-9_./-])(docs|src|tests|models|scripts|validation|include|bench)/[A-Za-z0-9_.-]+(/[A-Za-z0-9_.-]+)*[*]?' \
                 | sed -E 's/^[^a-z]//; s/[.]$//' | sort -u); do
        case "$ref" in *'*'*) continue ;; esac
        echo "$ref" | grep -qE '[A-Z]{3,}' && continue
        [ -e "$ref" ] || compgen -G "$ref.*" >/dev/null || p+="$f names $ref; "
    done
done
check "every path the documentation names exists" "$p"

# ------------------------------------------------------------ man page against --help
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
MAN=docs/olesim.1
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-docs.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
# the man page as plain lines: roff's \- and font changes removed, blanks trimmed
sed -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' "$MAN" >"$TMP/man.txt"
if [ ! -x "$OLESIM" ]; then
    fail "man page against --help" "$OLESIM not found (run make)"
else
    # the synopsis lines of olesim --help
    "$OLESIM" --help | sed -n '/^usage:/,/^exit codes:/p' | sed '1d;$d' >"$TMP/all.txt"
    p=""
    while IFS= read -r l; do
        l=$(printf '%s' "$l" | sed 's/^[[:space:]]*//; s/[[:space:]]*$//')
        grep -qxF -- "$l" "$TMP/man.txt" || p+="'$l'; "
    done <"$TMP/all.txt"
    check "every synopsis line of olesim --help is in $MAN" "${p:+not in the man page: }$p"
    cmds=$(sed -n "s/^[[:space:]]*olesim \([a-z][a-z]*\) .*/\1/p" "$TMP/all.txt" | sort -u)   # the commands --help lists
    [ -n "$cmds" ] || fail "commands in olesim --help" "none found"
    for c in $cmds; do
        "$OLESIM" "$c" --help >"$TMP/h.txt" 2>&1
        p=""
        sed -n '/^usage:/,/^options:/p' "$TMP/h.txt" | sed '1d;$d' >"$TMP/syn.txt"
        [ -s "$TMP/syn.txt" ] || p+="no synopsis between 'usage:' and 'options:'; "
        while IFS= read -r l; do
            l=$(printf '%s' "$l" | sed 's/^[[:space:]]*//; s/[[:space:]]*$//')
            grep -qxF -- "$l" "$TMP/man.txt" || p+="synopsis line not in the man page: '$l'; "
        done <"$TMP/syn.txt"
        # every option the command's help lists is described in its section of the man page
        awk -v c="$c" '/^\.SS / { on = ($0 ~ ("^\\.SS \"olesim " c " ")) } on' "$TMP/man.txt" >"$TMP/sec.txt"
        [ -s "$TMP/sec.txt" ] || p+="no section .SS \"olesim $c ...\"; "
        for o in $(sed -n '/^options:/,/^exit codes:/p' "$TMP/h.txt" | grep -oE '(^|[ ,])--?[a-z][a-z-]*' | tr -d ' ,' | sort -u); do
            grep -qE -- "(^|[^a-z-])$o([^a-z-]|\$)" "$TMP/sec.txt" || p+="option $o not in the man page's section; "
            grep -qF -- "\`$o" docs/commands.md || p+="option $o not in docs/commands.md; "
        done
        check "olesim $c --help: synopsis and options in $MAN, options in docs/commands.md" "$p"
    done
fi
if [ -x "$OLESIM" ]; then
    v=$("$OLESIM" --version)
    check "the man page's header names $v" "$(grep -q "^\.TH OLESIM 1 .*\"$v\"" "$MAN" || echo "want \"$v\" in: $(grep '^\.TH' "$MAN")")"
fi
# ------------------------------------------------------------ JSON keys of real outputs are documented
# every key name in a real summary.json and validate --json output appears in docs/commands.md
# as `key`, as a part of a dotted `parent.key` or as `key[]` (add a row to its table there)
json_keys_documented() {  # NAME FILE
    local k p=""
    for k in $(grep -oE '"[A-Za-z_][A-Za-z0-9_]*"[[:space:]]*:' "$2" | sed -E 's/^"([^"]*)".*/\1/' | sort -u); do
        grep -qE "[\`.]$k[\`.[]" docs/commands.md || p+="$k; "
    done
    check "$1: every key is documented in docs/commands.md" "${p:+undocumented: }$p"
}
if [ -x "$OLESIM" ]; then
    mkdir -p "$TMP/cwd"
    ( cd "$TMP/cwd" && "$OLESIM" validate "$ROOT/tests/cli/case_ok.yaml" --json "$TMP/v.json" --no-plots --quiet >/dev/null 2>&1 )
    if [ -s "$TMP/cwd/out/cli-case-ok/summary.json" ] && [ -s "$TMP/v.json" ]; then
        json_keys_documented "summary.json of a run" "$TMP/cwd/out/cli-case-ok/summary.json"
        json_keys_documented "validate --json" "$TMP/v.json"
    else
        fail "JSON keys documented" "validate tests/cli/case_ok.yaml wrote no summary.json or --json file"
    fi
fi
if command -v groff >/dev/null 2>&1; then
    groff -man -Tutf8 -ww "$MAN" >/dev/null 2>"$TMP/groff.err"
    check "groff -man -ww: no warnings on $MAN" "$(head -c 300 "$TMP/groff.err")"
else
    skip "groff -man -ww on $MAN" "groff not installed"
fi

echo "docs: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
