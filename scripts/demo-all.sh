#!/usr/bin/env bash
# demo-all.sh: runs every model shipped in models/ (`make demo-all`), each into
# out/<model>-<speed>kmh/ with its plots (scripts/plot-run.sh: pantograph 0),
# and prints one summary line per model; a route file (models/route_*.yaml) gets the
# route's run and plots (scripts/plot-route.sh).  Extra run options may be given in
# OLESIM_DEMO_ARGS, e.g. OLESIM_DEMO_ARGS="--integrator newmark" for a quick look.
set -eu
cd "$(dirname "$0")/.."
[ -x build/olesim ] || { echo "demo-all: build/olesim missing (run make)" >&2; exit 1; }
mkdir -p out
failed=0
for model in models/*.yaml; do
    echo "== $model"
    # shellcheck disable=SC2086
    if ! ./build/olesim run "$model" ${OLESIM_DEMO_ARGS:-}; then   # a route file: the route's run and plots
        echo "demo-all: $model FAILED" >&2
        failed=$((failed + 1))
    fi
done
echo "demo-all: $(ls models/*.yaml | wc -l) models, $failed failed; outputs and plots under out/"
[ "$failed" -eq 0 ]
