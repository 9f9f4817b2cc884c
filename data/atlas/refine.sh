#!/usr/bin/env bash
# The regime atlas where the hazard module is least sure, with the screening settings of coarse.sh:
#  1. around the paper's cavity / dropout frontier (13.5 cm, Coh 95) at 750 and 1250 Pa, 2 s, so that the
#     regime model sees the frontier between the cavity at 500 Pa and the subsidence at 2 kPa;
#  2. a narrow orifice (2 cm under 18.5 cm: Π_Δ = 0.11, a field site's range) at Coh 30 and 95, 1 kPa, 1 s;
#  3. a stronger cover (Coh 150) at 1 and 2 kPa, 2 s, between Coh 95 and the paper's Coh 190 subsidence.
# Resumable (suffosion map keeps finished runs, resumes interrupted ones).
#   data/atlas/refine.sh BINARY RUNS_DIR
set -euo pipefail
bin=${1:?the suffosion binary}
runs=${2:?the folder of the atlas runs and its store}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
screening=(--set lattice.nodes_per_diameter=7 --set dem.substeps=3 --set lattice.raise_speed=true
  --set lattice.smagorinsky=0.2 --set output.vtk=false --set output.interval=0.25 --seeds 2
  --store "$runs/atlas.sqlite")
"$bin" map "$here/../scenes/paper_dropout.toml" --vary sample.cohesion_number=95 \
  --vary fluid.inlet_pressure=750,1250 --set sample.height=0.135 --set run.duration=2.0 "${screening[@]}" \
  --out "$runs/refine_frontier_H0.135"
"$bin" map "$here/../scenes/paper_dropout.toml" --vary sample.cohesion_number=30,95 \
  --vary fluid.inlet_pressure=1000 --set sample.height=0.185 --set geometry.orifice=0.02 \
  --set run.duration=1.0 "${screening[@]}" --out "$runs/refine_orifice0.02_H0.185"
"$bin" map "$here/../scenes/paper_dropout.toml" --vary sample.cohesion_number=150 \
  --vary fluid.inlet_pressure=1000,2000 --set sample.height=0.135 --set run.duration=2.0 "${screening[@]}" \
  --out "$runs/refine_strong_H0.135"
