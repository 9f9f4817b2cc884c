#!/usr/bin/env bash
# The paper's dropout point (13.5 cm, Coh 95, 1 kPa) at the paper's resolution, 10 nodes per diameter,
# on nine packings for 1 s: at the screening resolution (7 nodes) its packings are still undecided after
# 2 s and one of two drops out by 4 s, while at 10 nodes four of nine drop out by 0.53 s
# (docs/results/paper_cases.md). The regime model reads these runs beside the screened ones: where the two
# resolutions disagree, the finer one is the model's. Resumable (the ensemble keeps finished runs).
# With `float`, the same packings (the first SEEDS of the nine, default 4) with the populations stored in
# float, into paper_dropout_10nodes_float: float against double on the same packings at the paper's lattice.
#   data/atlas/paper_resolution.sh BINARY RUNS_DIR [float [SEEDS]]
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
precision=${3:-double}
seeds=${4:-4}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
common=(--set run.duration=1.0 --set output.vtk=false --set output.interval=0.1 --store "$runs/atlas.sqlite")
case "$precision" in
  double) "$bin" ensemble "$here/../scenes/paper_dropout.toml" --seeds 9 "${common[@]}" --out "$runs/paper_dropout_10nodes" ;;
  float) "$bin" ensemble "$here/../scenes/paper_dropout.toml" --seeds "$seeds" --set 'lattice.precision="float"' \
           "${common[@]}" --out "$runs/paper_dropout_10nodes_float" ;;
  *) echo "paper_resolution.sh: the precision is double or float, not '$precision'" >&2; exit 2 ;;
esac
