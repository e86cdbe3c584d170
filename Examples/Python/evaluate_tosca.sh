#!/usr/bin/env bash
# Every TOSCA pair of ../shared/data (same triangulation, then independently re-meshed), through
# evaluate_correspondence.py. Usage: bash Examples/Python/evaluate_tosca.sh [DATA_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
data="${1:-$here/../../../shared/data}"
export PYTHONPATH="$here/../../build/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
pairs="wolf0:wolf1 wolf0:wolf2 wolf1:wolf2 centaur0:centaur1 centaur0:centaur2 centaur1:centaur2 cat0:cat1 horse0:horse5"
for pair in $pairs; do
  a=${pair%%:*}; b=${pair##*:}
  /usr/bin/python3 "$here/evaluate_correspondence.py" "$data/tosca/$a.off" "$data/tosca/$b.off"
done
for pair in $pairs; do
  a=${pair%%:*}; b=${pair##*:}
  /usr/bin/python3 "$here/evaluate_correspondence.py" "$data/tosca_remeshed/${a}_r.off" "$data/tosca_remeshed/${b}_r.off" \
    --remeshed --original-b "$data/tosca/$b.off"
done
