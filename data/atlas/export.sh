#!/usr/bin/env bash
# The atlas's shipped data: every finished sinkhole run of the atlas store analysed again with BINARY (so
# that every row has the same analysis: the trough, the porosity), then the store exported with the groups,
# kappa from the traction test run KAPPA_RUN of the same store.
#   data/atlas/export.sh BINARY RUNS_DIR KAPPA_RUN     e.g. build/app/suffosion /work/atlas_runs 10
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
kappa_run=${3:?the run id of the traction test whose kappa the groups use}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
store="$runs/atlas.sqlite"
# The last finished run of each folder: a run continued to a longer duration is analysed by its continuation.
# A run imported from an earlier export (`suffosion import`) keeps the analysis it came with: its folder
# was another machine's.
for id in $(sqlite3 "$store" "SELECT id FROM runs r WHERE kind = 'sinkhole' AND status = 'finished' AND imported_from
              IS NULL AND id = (SELECT MAX(id) FROM runs s WHERE s.out_dir = r.out_dir AND s.status = 'finished')
              ORDER BY id"); do
  "$bin" analyse "$id" --store "$store" > /dev/null
done
"$bin" export --store "$store" --kappa-run "$kappa_run" --out "$here/atlas_runs.csv"
