#!/usr/bin/env bash
# route-example.sh: `make route-example`: the 20 km imitation route (models/route_20km_like.yaml,
# 18 tension sections) at its 200 km/h with one pantograph and with two (200 m apart), into
# out/route_20km_like-1p/ and out/route_20km_like-2p/, each with its plots.  Extra arguments go
# to both runs (e.g. --integrator ida, --no-plots).
set -eu
cd "$(dirname "$0")/.."
for n in 1 2; do
    ./build/olesim run models/route_20km_like.yaml --pantographs "$n" --out "out/route_20km_like-${n}p" "$@"
done
