#!/usr/bin/env bash
# The committed claims decisions (results/claims/, written by scripts/reproduce.py through `rgbd-bench claims`)
# are what the claims engine gives from the committed reference runs, byte for byte.
#   claims_recompute.sh RGBD_BENCH SCRATCH
set -euo pipefail
bench=$1 scratch=$2
cd "$(dirname "$0")/.."
rm -rf "$scratch"
"$bench" claims results --output "$scratch" >/dev/null
if diff -r results/claims "$scratch"; then
  echo PASS
else
  echo "FAIL: results/claims differs from what the engine gives (see the diff above)"
  exit 1
fi
