#!/usr/bin/env bash
# The documented Python install command (docs/python.md): make a venv with Debian's numpy
# (--system-site-packages), `pip install --no-build-isolation SOURCE_DIR` into it (the in-tree
# PEP 517 backend builds only the Python module with CMake, offline), import porebed and run
# examples/python/direct.py from outside the source tree, then `pip uninstall` and check that
# nothing is left (issue 20).
# Usage: run_python_install_test.sh SOURCE_DIR WORK_DIR PYTHON
# Exits 77 (ctest: skipped) only when PYTHON has no venv/ensurepip (Debian: python3-venv).
set -euo pipefail
src=$1 work=$2 python=$3
step() { echo "== $*"; }

if ! "$python" -c "import ensurepip, venv" 2> /dev/null; then
  echo "python_install: $python has no venv/ensurepip (Debian: apt-get install python3-venv); skipped"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work/elsewhere"
venv=$work/venv
export PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_CACHE_DIR=1 PIP_NO_INPUT=1
unset PYTHONPATH PYTHONHOME PYTHONUSERBASE   # only the venv may provide porebed
export PB_WHEEL_BUILD_DIR=$work/build     # the CMake build, kept for a look after a failure

step "venv (--system-site-packages, numpy from Debian)"
"$python" -m venv --system-site-packages "$venv"
vpy=$venv/bin/python
"$vpy" -c "import numpy" || { echo "numpy not importable in the venv"; exit 1; }

step "pip install --no-build-isolation $src"
start=$(date +%s)
# --no-index: nothing may come from the network; a dependency not already present fails here.
if ! "$vpy" -m pip install --no-build-isolation --no-index "$src" > "$work/pip-install.log" 2>&1; then
  tail -n 60 "$work/pip-install.log"; exit 1
fi
echo "built and installed in $(( $(date +%s) - start )) s"
test ! -e "$src/porebed.egg-info" || { echo "the install wrote into the source tree"; exit 1; }

step "import from outside the source tree"
cd "$work/elsewhere"
"$vpy" - "$venv" <<'EOF'
import os, sys
import porebed
venv = os.path.realpath(sys.argv[1])
where = os.path.realpath(porebed.__file__)
print("porebed", porebed.__version__, "from", where)
assert where.startswith(venv + os.sep), "porebed imported from %s, not the venv" % where
package = os.path.dirname(where)
for name in ("py.typed", "__init__.pyi", "capi.py"):
    assert os.path.isfile(os.path.join(package, name)), "missing %s in the installed package" % name
assert any(f.startswith("libporebed.so.") for f in os.listdir(package)), "no libporebed.so.<abi>"
assert porebed.abi_version() == porebed.capi.PB_ABI_VERSION
EOF

step "examples/python/direct.py with the venv's python"
"$vpy" "$src/examples/python/direct.py" > "$work/direct.out"
grep -E "^S0_carman = 969\.7[0-9]* 1/m$" "$work/direct.out" \
  || { cat "$work/direct.out"; echo "unexpected output of direct.py"; exit 1; }

step "pip uninstall -y porebed"
site=$("$vpy" -c "import sysconfig; print(sysconfig.get_paths()['platlib'])")
"$vpy" -m pip uninstall -y porebed > "$work/pip-uninstall.log" 2>&1 \
  || { cat "$work/pip-uninstall.log"; exit 1; }
if "$vpy" -c "import porebed" 2> /dev/null; then
  echo "porebed still importable after pip uninstall"; exit 1
fi
left=$(find "$site" -maxdepth 1 -iname 'porebed*')
[ -z "$left" ] || { echo "left after uninstall: $left"; exit 1; }
rm -rf "$work/build"     # kept only after a failure
echo "python install test: OK"
