#!/usr/bin/env bash
# Install the Debian packages FIBERFRIC needs, only those that are missing.
# As root they are installed directly; otherwise the exact apt-get line is printed.
set -eu
pkgs="g++ cmake make openmpi-bin libopenmpi-dev libgtest-dev libeigen3-dev libpng-dev ccache xz-utils python3-numpy python3-matplotlib"
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "FIBERFRIC needs these Debian packages:$missing" >&2
  echo "Install them with:  sudo apt-get install -y$missing" >&2
  exit 1
fi
echo "Installing:$missing"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends $missing
