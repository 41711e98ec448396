#!/usr/bin/env bash
# Debian packages the project needs: check, or install what is missing.
#   deps.sh install PKG...   install missing packages (apt-get update only if needed)
#   deps.sh check PKG...     exit 1 and name the missing ones if any is absent
#   deps.sh ensure PKG...    check; if something is missing and we can install, install
set -euo pipefail
mode=${1:?usage: deps.sh install|check|ensure PKG...}
shift

missing=()
for p in "$@"; do
    if ! dpkg -s "$p" 2>/dev/null | grep -q '^Status: install ok installed'; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    [ "$mode" = install ] && echo "deps: all ${#} Debian packages present"
    exit 0
fi

if [ "$mode" = check ]; then
    echo "deps: missing Debian packages: ${missing[*]}" >&2
    echo "deps: run 'make deps' (as root or with sudo) to install them" >&2
    exit 1
fi

if [ "$(id -u)" -eq 0 ]; then
    sudo=()
elif command -v sudo >/dev/null 2>&1; then
    sudo=(sudo)
else
    echo "deps: missing ${missing[*]}, and not root and no sudo: install them by hand" >&2
    exit 1
fi

echo "deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
