#!/usr/bin/env bash
# Builds the .deb from build/, installs it with dpkg (as root), and runs the installed programs
# without a display: exostudio --version and one exostudio-cli command.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here/build"
rm -f exostudio_*.deb
cpack -G DEB >/dev/null
deb=$(ls exostudio_*.deb)
echo "package-check: built $deb ($(du -k "$deb" | cut -f1) KiB)"
dpkg-deb --field "$deb" Depends
export DEBIAN_FRONTEND=noninteractive
dpkg -i "$deb" >/dev/null || { apt-get install -y -f -qq >/dev/null; dpkg -i "$deb" >/dev/null; }
(unset DISPLAY WAYLAND_DISPLAY; /usr/bin/exostudio --version)
(unset DISPLAY WAYLAND_DISPLAY; /usr/bin/exostudio-cli load --height 1.75 --weight 85 --json) \
  | grep -q '"target_torque_Nm"'
test -f /usr/share/applications/exostudio.desktop
test -f /usr/share/mime/packages/exostudio.xml
test -f /usr/share/icons/hicolor/scalable/apps/exostudio.svg
echo "package-check: installed exostudio and exostudio-cli run without a display"
