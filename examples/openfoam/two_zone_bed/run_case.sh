#!/usr/bin/env bash
# Runs the two-zone packed bed in OpenFOAM's porousSimpleFoam with the zones' DarcyForchheimer
# coefficients written by porebed from a Phi model, and checks the pressure drop of each zone
# against the closure (check.py).
#   run_case.sh POREBED WORK_DIR [MODEL]     MODEL: a model.json or a built-in (default paper-A)
# Exits 77 (skipped) when OpenFOAM is not installed (Debian package openfoam).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
porebed=$1
work=$2
model=${3:-paper-A}
if ! command -v porousSimpleFoam > /dev/null; then
  echo "run_case.sh: porousSimpleFoam not found (install the Debian package openfoam): skipped"
  exit 77
fi
# Debian installs the binaries in /usr/bin and the OpenFOAM etc files in /usr/share/openfoam.
if [ -z "${WM_PROJECT_DIR:-}" ] && [ -d /usr/share/openfoam/etc ]; then export WM_PROJECT_DIR=/usr/share/openfoam; fi
rm -rf "$work"
mkdir -p "$work"
# Water at 20 C, as constant/transportProperties says; the zones of a segregated bed.
zones=upstream:0.2mm,downstream:1.0mm
"$porebed" closure --model "$model" --law ergun --zones "$zones" --mu 1.002e-3 --rho 998.2 --velocity 0.01 \
  --json > "$work/zones.json"
# The case on 100 and on 200 cells: check.py also follows the total drop as the mesh is refined.
for cells in 100 200; do
  case_dir="$work/cells$cells"
  mkdir -p "$case_dir"
  cp -R "$here/0" "$here/constant" "$here/system" "$case_dir/"
  sed -i "s/(100 1 1)/($cells 1 1)/" "$case_dir/system/blockMeshDict"
  (
    cd "$case_dir"
    "$porebed" closure --model "$model" --law ergun --zones "$zones" --mu 1.002e-3 --rho 998.2 --velocity 0.01 \
      --openfoam --out constant/porosityProperties
    for step in blockMesh topoSet porousSimpleFoam; do
      "$step" > "log.$step" 2>&1 || { echo "run_case.sh: $step failed in $case_dir:"; tail -20 "log.$step"; exit 1; }
    done
  )
done
python3 "$here/check.py" "$work"
