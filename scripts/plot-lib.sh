# plot-lib.sh: sourced by the plot scripts (plot-run.sh, plot-comparison.sh, plot-fatigue.sh):
# one way to render a plot to OUTDIR/NAME.png and OUTDIR/NAME.svg, each written under a
# temporary name, checked whole (a PNG ends with its IEND chunk, an SVG with </svg>) and
# renamed, so a plot is whole or absent, and entered in OUTDIR's ledger (olesim-outputs.txt: the
# files olesim wrote there, removed by the next run into OUTDIR; src/base/ledger.c).  OLESIM_GNUPLOT names the gnuplot
# program (tests).

GNUPLOT=${OLESIM_GNUPLOT:-gnuplot}

# a gnuplot single-quoted string literal
gp_quote() { printf "'%s'" "$(printf '%s' "$1" | sed "s/'/''/g")"; }

# sets plot_png (pngcairo when there, else png); fails without gnuplot or its svg terminal
plot_init() {
    command -v "$GNUPLOT" >/dev/null 2>&1 || { echo "gnuplot not found (Debian: apt-get install gnuplot-nox)" >&2; return 1; }
    local terms; terms=$("$GNUPLOT" -e "set terminal" </dev/null 2>&1)
    plot_png=png
    echo "$terms" | grep -qw pngcairo && plot_png=pngcairo
    echo "$terms" | grep -qw svg || { echo "gnuplot has no svg terminal" >&2; return 1; }
}

# FILE EXT: the file is whole
plot_complete() {
    if [ "$2" = png ]; then [ "$(tail -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 49454e44ae426082 ]
    else tail -c 64 "$1" | grep -q '</svg>'; fi
}

# OUTDIR NAME: NAME entered in OUTDIR's ledger (its first line as src/base/ledger.h writes it);
# a script that plots into a folder no run writes (a kept record: bench/results) sets plot_ledger=0
LEDGER_HEAD="# olesim: the files olesim wrote in this folder; the next run into it removes them"
plot_ledger=1
ledger_add() {
    [ "$plot_ledger" = 1 ] || return 0
    local f="$1/olesim-outputs.txt"
    if [ ! -s "$f" ]; then printf '%s\n' "$LEDGER_HEAD" > "$f" || return 1
    elif [ "$(head -n 1 "$f")" != "$LEDGER_HEAD" ]; then echo "$f: not olesim's list of outputs" >&2; return 1; fi
    printf '%s\n' "$2" >> "$f"
}

# OUTDIR NAME WIDTH HEIGHT COMMANDS [SCRIPT]: gnuplot runs COMMANDS (after the terminal and the
# output are set), then SCRIPT when given; a message on stderr and status 1 when a plot is not
# written whole (nothing of it is left).  Each file written whole is added to plot_written
# (" NAME.EXT ...")
plot_written=" "
plot_render() {
    local out=$1 name=$2 w=$3 h=$4 cmds=$5 script=${6:-} ext term part log
    for ext in png svg; do
        if [ "$ext" = png ]; then term="$plot_png size $w,$h noenhanced"
        else term="svg size $w,$h noenhanced background rgb 'white'"; fi
        part="$out/.plot.$name.$ext.tmp.$$"
        log=$("$GNUPLOT" -e "set terminal $term; set output $(gp_quote "$part"); $cmds" ${script:+"$script"} \
              </dev/null 2>&1) || { rm -f "$part"; echo "$log" >&2; echo "gnuplot failed on $name.$ext" >&2; return 1; }
        [ -s "$part" ] || { rm -f "$part"; echo "gnuplot wrote nothing for $name.$ext (file system full?)" >&2; return 1; }
        plot_complete "$part" "$ext" ||
            { rm -f "$part"; echo "gnuplot wrote an incomplete $name.$ext (file system full?)" >&2; return 1; }
        ledger_add "$out" "$name.$ext" && mv -f "$part" "$out/$name.$ext" ||
            { rm -f "$part"; echo "cannot rename $part to $out/$name.$ext" >&2; return 1; }
        plot_written="$plot_written$name.$ext "
    done
}
