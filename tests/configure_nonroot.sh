#!/bin/bash
# configure_nonroot.sh SOURCE_DIR LAMMPS_SOURCE_DIR LAMMPS_BINARY_DIR
# Configures the project against a given LAMMPS as a user without root (as root: as the
# user nobody, with a fresh empty home) into a fresh build folder.  Passes when configure
# succeeds, never touches apt (no _deps/ in the build folder), and writes nothing outside
# the build folder: nothing new owned by that user in its home, /tmp, /var/tmp or /dev/shm,
# which (with the build folder) are all the places nobody can write to.
set -u
src=$1 lsrc=$2 lbin=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chmod 755 "$work"
mkdir "$work/build" "$work/home"
touch "$work/stamp"
sleep 1    # -newer compares modification times, at a resolution of 1 s on some filesystems
if [ "$(id -u)" -eq 0 ]; then
  user=nobody
  command -v runuser > /dev/null || { echo "SKIP: no runuser"; exit 77; }
  chown "$user" "$work/build" "$work/home"
  as_user=(runuser -u "$user" --)
  if ! "${as_user[@]}" test -r "$src/CMakeLists.txt" -a -r "$lsrc/version.h" -a -x "$work/build"
  then
    echo "SKIP: $user cannot read $src or $lsrc"; exit 77
  fi
else
  user=$(id -un)
  as_user=()
fi
out=$("${as_user[@]}" env -i HOME="$work/home" PATH="$PATH" \
      cmake -S "$src" -B "$work/build" -D LAMMPS_SOURCE_DIR="$lsrc" \
            -D LAMMPS_BINARY_DIR="$lbin" 2>&1)
rc=$?
if [ $rc -ne 0 ]; then
  echo "FAIL: configure as $user: status $rc"; echo "$out" | tail -15; exit 1
fi
if [ -e "$work/build/_deps" ]; then
  echo "FAIL: configure with LAMMPS_SOURCE_DIR made $work/build/_deps: $(ls -A "$work/build/_deps")"; exit 1
fi
# the scripts that take a build folder find the given LAMMPS' lmp (scripts/lmp-path)
found=$(env -u LMP "$src/scripts/lmp-path" "$work/build" 2>&1)
[ "$found" = "$lbin/lmp" ] \
  || { echo "FAIL: scripts/lmp-path $work/build gives '$found', not $lbin/lmp"; exit 1; }
grep -q "^LAMMPS_SOURCE_DIR:PATH=$lsrc$" "$work/build/CMakeCache.txt" \
  || { echo "FAIL: LAMMPS_SOURCE_DIR not in the cache"; exit 1; }
outside=$(find "$work/home" /tmp /var/tmp /dev/shm -xdev -user "$user" -newer "$work/stamp" \
            -not -path "$work/build" -not -path "$work/build/*" -not -path "$work/home" \
            2> /dev/null)
if [ -n "$outside" ]; then
  echo "FAIL: configure as $user wrote outside its build folder:"; echo "$outside" | head -20
  exit 1
fi
echo "ok: configured as $user ($(grep -c . "$work/build/CMakeCache.txt") cache lines);" \
     "nothing written outside the build folder"
