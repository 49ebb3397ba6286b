#!/bin/bash
# Obtain the source of a pinned, unmodified Debian LAMMPS release and unpack it.
#
#   cmake/get-stock-lammps.sh DEBIAN_VERSION DEST_DIR
#
# Downloads with `apt-get source --download-only lammps=DEBIAN_VERSION` through a private
# apt configuration in DEST_DIR/apt (its own sources list, package lists and cache: no root
# needed, nothing written under /etc or /var), checks the upstream ("orig") tarball against
# a pinned SHA-256 and unpacks it into DEST_DIR.  Debian's
# patches are not applied: the LAMMPS built from it is stock upstream code.  The tarball is
# kept in ${GRANULAR_STRIBECK_CACHE:-$HOME/.cache/granular-stribeck} so a fresh clone does
# not download it again.  Prints the path of the unpacked tree (holding src/ and cmake/).
set -euo pipefail

version=${1:?usage: get-stock-lammps.sh DEBIAN_VERSION DEST_DIR}
dest=${2:?usage: get-stock-lammps.sh DEBIAN_VERSION DEST_DIR}

# pinned releases: Debian version -> suite, upstream tarball, its SHA-256, the folder it
# unpacks to (flat=1: the tarball has no top folder, unpack into one of that name)
flat=0
case "$version" in
  20250204+dfsg.1-2)    # LAMMPS 4Feb2025, trixie: the primary target
    suite=trixie
    orig=lammps_20250204+dfsg.1.orig.tar.xz
    sha=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
    top=lammps-4Feb2025 ;;
  20220106.git7586adbb6a+ds1-2)    # LAMMPS 29Sep2021 update 2, bookworm
    suite=bookworm
    orig=lammps_20220106.git7586adbb6a+ds1.orig.tar.xz
    sha=65146c615ad24d8b8bc64f4e05e86226a7f1fdb45c0b5ea9416562b9f3863082
    top=lammps-0~20220106.git7586adbb6a ;;
  20260704+dfsg-2)      # LAMMPS 4Jul2026, sid (its .dsc answers 404: the tarball downloads)
    suite=sid
    orig=lammps_20260704+dfsg.orig.tar.gz
    sha=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
    top=lammps-4Jul2026
    flat=1 ;;
  *)
    echo "get-stock-lammps: no pinned checksum for lammps $version" >&2
    echo "get-stock-lammps: known: 20250204+dfsg.1-2 20220106.git7586adbb6a+ds1-2" \
         "20260704+dfsg-2; or pass -D LAMMPS_SOURCE_DIR" >&2
    exit 1 ;;
esac

if [ -f "$dest/$top/src/version.h" ]; then
  echo "$dest/$top"
  exit 0
fi

cache=${GRANULAR_STRIBECK_CACHE:-$HOME/.cache/granular-stribeck}
mkdir -p "$cache" "$dest"

have_tarball() {
  [ -f "$cache/$orig" ] && echo "$sha  $cache/$orig" | sha256sum --quiet -c - 2>/dev/null
}

if ! have_tarball; then
  rm -f "$cache/$orig"
  # a private apt: the system's keyring and dpkg status are read, nothing system-wide is
  # written (APT::Sandbox::User: apt as root would drop to the _apt user, who cannot write
  # into the build folder of an ordinary user)
  apt=$dest/apt
  mkdir -p "$apt/sources.list.d" "$apt/lists/partial" "$apt/cache/archives/partial"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg]" \
       "http://deb.debian.org/debian $suite main" > "$apt/sources.list"
  aptopts=(-o Dir::Etc::sourcelist="$apt/sources.list"
           -o Dir::Etc::sourceparts="$apt/sources.list.d"
           -o Dir::State::Lists="$apt/lists"
           -o Dir::Cache="$apt/cache" -o Dir::Cache::pkgcache= -o Dir::Cache::srcpkgcache=
           -o APT::Sandbox::User="$(id -un)")
  # apt's own output goes to a log, shown only when the download fails: the .dsc of some
  # releases is missing from the archive (apt prints a 404 and exits non-zero) while the
  # orig tarball downloads, so the tarball and its checksum decide, not apt's exit status
  log=$apt/download.log
  echo "get-stock-lammps: downloading the source of lammps $version from Debian ($suite)" >&2
  dsc_ok=1
  if apt-get "${aptopts[@]}" update -q > "$log" 2>&1; then
    (cd "$cache" && apt-get "${aptopts[@]}" source --download-only "lammps=$version") \
      >> "$log" 2>&1 || dsc_ok=0
  fi
  if ! have_tarball; then
    cat "$log" >&2
    echo "get-stock-lammps: could not download $orig with the expected SHA-256" >&2
    exit 1
  fi
  [ "$dsc_ok" -eq 1 ] || echo "get-stock-lammps: the .dsc of this release is missing from" \
    "the archive (not an error: the tarball is what is built, checked by SHA-256; apt's log:" \
    "$log)" >&2
fi

echo "get-stock-lammps: unpacking $orig" >&2
if [ "$flat" -eq 1 ]; then
  mkdir -p "$dest/$top"
  tar -C "$dest/$top" -xf "$cache/$orig"
else
  tar -C "$dest" -xf "$cache/$orig"
fi
echo "$dest/$top"
