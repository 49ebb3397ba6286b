#!/bin/bash
# lmp_sf_opt.sh ARGS...: the lmp executable $GS_LMP with "-sf opt" (suffix opt) first, so
# that scripts written for lmp (restart_roundtrip.sh) run the opt variants of the styles
exec "$GS_LMP" -sf opt "$@"
