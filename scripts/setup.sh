#!/usr/bin/env bash
# Sets up a fresh Debian machine for PeriGuru: system fonts and tools, then the Python packages.
# Safe to run again; everything it installs comes from Debian's and PyPI's registries.
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(fonts-roboto fonts-material-design-icons-iconfont fonts-dejavu-core
              tesseract-ocr tesseract-ocr-eng libgl1 libglib2.0-0)
missing=()
for package in "${APT_PACKAGES[@]}"; do
  dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

PIP="python3 -m pip"
export PIP_DISABLE_PIP_VERSION_CHECK=1
$PIP install -q -e ".[test,sweep,report,train]"
for plugin in plugins/*/; do
  [ -f "$plugin/pyproject.toml" ] || continue
  [ -f "$plugin/setup-hook.sh" ] && bash "$plugin/setup-hook.sh"
  $PIP install -q -e "$plugin"
done
echo "setup: done. Try: periguru   (or: periguru plugins)"
