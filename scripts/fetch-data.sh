#!/usr/bin/env bash
# Unpacks the real test data that the tests need from Debian packages into
# .cache/data/ (apt-get download + dpkg -x; nothing is installed).
# Modules add their files to the list below. Idempotent: files already there
# are kept.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CACHE="${HOROPTER_DATA_CACHE:-$ROOT/.cache/data}"
mkdir -p "$CACHE"

# package|path inside the package|name in the cache
FILES=(
  # --- stereo ---
  # --- end stereo ---
  # --- sim ---
  # --- end sim ---
  # --- slam ---
  # --- end slam ---
  # --- binocular ---
  # --- end binocular ---
)

need=()
for entry in "${FILES[@]}"; do
  IFS='|' read -r pkg path name <<<"$entry"
  [ -e "$CACHE/$name" ] || need+=("$entry")
done
((${#need[@]})) || exit 0

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
declare -A fetched=()
for entry in "${need[@]}"; do
  IFS='|' read -r pkg path name <<<"$entry"
  if [ -z "${fetched[$pkg]:-}" ]; then
    (cd "$work" && apt-get download -qq "$pkg" >/dev/null 2>&1 || { apt-get update -qq && apt-get download -qq "$pkg"; })
    mkdir -p "$work/$pkg"
    dpkg -x "$work/${pkg}"_*.deb "$work/$pkg"
    fetched[$pkg]=1
  fi
  mkdir -p "$(dirname "$CACHE/$name")"
  cp "$work/$pkg/$path" "$CACHE/$name.tmp" && mv "$CACHE/$name.tmp" "$CACHE/$name"
done
echo "horopter: test data in $CACHE"
