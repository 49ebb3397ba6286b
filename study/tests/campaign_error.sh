#!/bin/bash
# campaign_error.sh REGEX CAMPAIGN DEF BUILD: `CAMPAIGN check DEF` and `CAMPAIGN run DEF` must
# both exit 2 with an ERROR line matching REGEX, and run must create no work folder.
regex=$1 camp=$2 def=$3 build=$4
work=$(mktemp -d)/work
for cmd in check run; do
  out=$("$camp" $cmd "$def" --build "$build" --work "$work" 2>&1)
  rc=$?
  [ $rc -eq 2 ] || { echo "FAIL: $cmd exit status $rc, want 2: $out"; exit 1; }
  echo "$out" | grep -q "^campaign: ERROR: .*$regex" \
    || { echo "FAIL: $cmd: no ERROR matching '$regex' in: $out"; exit 1; }
done
[ -e "$work" ] && { echo "FAIL: run created $work"; exit 1; }
echo "ok: $out"
