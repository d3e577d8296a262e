#!/usr/bin/env bash
# Debian packages of the three browser engines the tests run in (no browser downloads: the
# machines here reach only the Debian and npm registries). Installs only what is missing.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
need=()
command -v chromium >/dev/null || need+=(chromium)
command -v firefox-esr >/dev/null || need+=(firefox-esr)
command -v Xvfb >/dev/null || need+=(xvfb)
[ -e /usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser ] || need+=(libwebkit2gtk-4.1-0)
command -v WebKitWebDriver >/dev/null || need+=(webkit2gtk-driver)
dpkg -s libgl1-mesa-dri >/dev/null 2>&1 || need+=(libgl1-mesa-dri)
dpkg -s libegl-mesa0 >/dev/null 2>&1 || need+=(libegl-mesa0)
if [ ${#need[@]} -eq 0 ]; then echo "[setup] browsers: all installed"; exit 0; fi
echo "[setup] apt-get install ${need[*]}"
apt-get update -qq
apt-get install -y -qq "${need[@]}"
