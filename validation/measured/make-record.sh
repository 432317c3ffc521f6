#!/usr/bin/env bash
# make-record.sh: regenerates the SYNTHETIC "measured" record of this folder and its case
# file.  No measured record of a real line is public, so this one is made by olesim from a
# DIFFERENT model than the one the case validates: models/melton_like.yaml with
#   - contact-wire height irregularities (a table of errors of up to +-15 mm in spans 4-9),
#   - another pantograph setting (static force 80 N instead of 70 N),
# run with Newmark at 185 km/h; then "measured" like an instrumented pantograph would:
#   - every second sample (500 Hz), positions with an odometry offset of +1.2 m,
#   - Gaussian measurement noise of 4 N on the force and 1 mm on the head height from a fixed-seed
#     generator (Park-Miller LCG, seed 20261215, Box-Muller), so the file is the same on every run,
#   - columns named and scaled like a logger's: distance_m, time_s, F_contact_N, head_height_mm;
# and the measured maximum uplift at the supports in the window (masts at 243, 301, 356, 406,
# 452 m) is the synthetic line's own, plus 0.5 mm noise, rounded to 0.1 mm.
# Writes record.csv and melton-synthetic.yaml next to this script (or into $MAKE_RECORD_OUT: the
# test that the committed files are what the script makes).  Usage: bash make-record.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
dest=${MAKE_RECORD_OUT:-$here}
olesim="$root/${OLESIM_BUILD:-build}/olesim"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/make-record.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
irreg='catenary.irregularities={x_m: [180, 200, 230, 260, 290, 320, 350, 380, 410, 440, 470, 500], height_mm: [0, 8, -6, 12, -10, 15, -8, 10, -12, 6, -5, 0]}'
"$olesim" run "$root/models/melton_like.yaml" --integrator newmark --set "$irreg" \
    --set pantographs.0.static_force_N=80 --out "$tmp/line" --no-plots --quiet
awk -F, -v seed=20261215 '
    function uni() { seed = (seed * 16807) % 2147483647; return seed / 2147483647 }
    function gauss(   u, v) { u = uni(); v = uni(); return sqrt(-2 * log(u)) * cos(2 * 3.14159265358979 * v) }
    BEGIN { print "# SYNTHETIC record made by validation/measured/make-record.sh (olesim, melton_like.yaml with"
            print "# height irregularities and an 80 N static force; 500 Hz; +1.2 m odometry offset; noise 4 N, 1 mm)."
            print "# It is NOT a measurement of any real line."
            print "distance_m,time_s,F_contact_N,head_height_mm" }
    NR > 1 && NR % 2 == 0 { printf "%.4f,%.4f,%.2f,%.2f\n", $2 + 1.2, $1, $3 + 4 * gauss(), 1000 * $5 + gauss() }' \
    "$tmp/line/contact.csv" > "$tmp/record.csv"
uplift=$(tr -d '\n' < "$tmp/line/summary.json" | grep -o '"supports": \[[^]]*\]' | grep -o '"x_m": [0-9.]*, "uplift_max_mm": [-0-9.e+]*' |
    awk -v seed=7 'function uni() { seed = (seed * 16807) % 2147483647; return seed / 2147483647 }
        function gauss(   u, v) { u = uni(); v = uni(); return sqrt(-2 * log(u)) * cos(2 * 3.14159265358979 * v) }
        { gsub(/[",:]/, ""); printf "%s%s: %.1f", n++ ? ", " : "", $2, $4 + 0.5 * gauss() }')
cat > "$tmp/case.yaml" <<EOC
# melton-synthetic.yaml: EN 50318 second stage, validation against measurements on a line, shown
# on a SYNTHETIC record (record.csv, made by make-record.sh: olesim's own output of a different model,
# with noise; not a measurement).  Written by make-record.sh; rerun it to regenerate both files.
name: melton-synthetic
model: ../../models/melton_like.yaml    # the model validated, relative to this file
speed_kmh: 185                          # km/h [spec] the Melton run's speed
set: ["simulation.integrator=newmark"]  # [assumed] IDA stops on this model at t = 2.1 s (root finding), Newmark runs
filter: {kind: fft, cutoff_hz: 20}      # EN 50318's 20 Hz low pass, for model and record alike
measured:
  file: record.csv                      # relative to this file
  columns: {x_m: distance_m, t_s: time_s, force_N: F_contact_N, height_m: head_height_mm}
  scale: {height_m: 0.001}              # the logger writes mm
  offset_m: 0                           # the +1.2 m odometry offset is left for the alignment to find
  search_m: 5                           # m: best shift searched within +- 5 m
  uplift_max_mm: {$uplift}   # mm at the supports (m), synthetic
tolerance_pct: 20                       # % EN 50318:2002, second stage
EOC
mkdir -p "$dest"
mv "$tmp/record.csv" "$dest/record.csv"
mv "$tmp/case.yaml" "$dest/melton-synthetic.yaml"
echo "wrote $dest/record.csv and $dest/melton-synthetic.yaml"
