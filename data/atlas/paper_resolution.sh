#!/usr/bin/env bash
# The paper's dropout point (13.5 cm, Coh 95, 1 kPa) at the paper's resolution, 10 nodes per diameter,
# on nine packings for 1 s: at the screening resolution (7 nodes) its packings are still undecided after
# 2 s and one of two drops out by 4 s, while at 10 nodes four of nine drop out by 0.53 s
# (docs/results/paper_cases.md). The regime model reads these runs beside the screened ones: where the two
# resolutions disagree, the finer one is the model's. Resumable (the ensemble keeps finished runs).
#   data/atlas/paper_resolution.sh BINARY RUNS_DIR
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
"$bin" ensemble "$here/../scenes/paper_dropout.toml" --seeds 9 --set run.duration=1.0 --set output.vtk=false \
  --set output.interval=0.1 --store "$runs/atlas.sqlite" --out "$runs/paper_dropout_10nodes"
