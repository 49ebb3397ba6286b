#!/bin/bash
# bench/boost.sh CMD ARGS...: run CMD in a scheduling group of its own at the highest
# priority (root only).  With autogroup scheduling (kernel.sched_autogroup_enabled = 1,
# Debian's default) nice alone does not act across sessions: a timed run started from a
# shell then gets only its session's share of a core on the shared machine.
echo -20 > /proc/self/autogroup 2> /dev/null || true
exec nice -n -20 "$@"
