#!/bin/bash
# bench/timestep/stability_map.sh [BUILD] [POINT ...]
# The largest stable timestep of the quick scene by bisection, against compute dt/granular:
# see bench/timestep/stability_map.py (definition of stable) and doc/timestep.md.  Resumable: points
# already in BUILD/bench-timestep/stability_map.json are not run again.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-build}
shift || true
exec nice -n 5 /usr/bin/python3 "$top/bench/timestep/stability_map.py" "$build" "$@"
