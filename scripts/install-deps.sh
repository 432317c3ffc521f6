#!/usr/bin/env bash
# install-deps.sh: installs the Debian packages olesim needs, when missing (python3-numpy: the
# Python package python/olesim and its test; python3-matplotlib, optional, for its example's plot).
# As root it runs apt-get non-interactively; otherwise it prints what it would install.
set -eu
PKGS="build-essential make pkg-config libsundials-dev libsuitesparse-dev liblapacke-dev libopenblas-dev
      libarpack2-dev libfftw3-dev libyaml-dev gnuplot-nox python3-numpy"
missing=""
for p in $PKGS; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: missing Debian packages:$missing" >&2
    echo "install-deps: run as root: apt-get install -y$missing" >&2
    exit 1
fi
echo "install-deps: installing$missing" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends $missing >/dev/null
