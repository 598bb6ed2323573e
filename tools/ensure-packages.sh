#!/usr/bin/env bash
# Installs the Debian packages of the named groups (tools/debian-packages.txt) that are missing.
# As root it runs apt-get; otherwise it prints the exact command and fails.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
missing=()
for group in "$@"; do
  while read -r g pkg; do
    [[ -z "$g" || "$g" == \#* || "$g" != "$group" ]] && continue
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done < "$here/debian-packages.txt"
done
[[ ${#missing[@]} -eq 0 ]] && exit 0
cmd="apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "knudsen: missing Debian packages. As root, run:" >&2
  echo "  apt-get update && $cmd" >&2
  exit 1
fi
echo "knudsen: installing missing Debian packages: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
$cmd
