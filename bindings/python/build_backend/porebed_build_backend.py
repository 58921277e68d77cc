"""In-tree PEP 517 build backend of the porebed Python package (pyproject.toml at the root).

``python3 -m pip install --no-build-isolation .`` from the source tree calls build_wheel here,
which
  1. configures CMake in a scratch build directory with only the Python module switched on
     (-DPB_WITH_PYTHON=ON, no Fortran, MPI, tests or benchmarks) for the interpreter running
     pip (-DPython3_EXECUTABLE=sys.executable),
  2. builds the SWIG target porebed_python (libporebed and the core come with it),
  3. installs the CMake component "python" into a staging directory (the package's .py and
     .pyi files, py.typed, capi.py and _capi.<soabi>.so with RPATH $ORIGIN), adds
     libporebed.so.<abi> next to the extension, and zips it all into a wheel.

No third-party Python package is needed (no setuptools, no wheel, no scikit-build): only the
standard library, CMake, a C/C++ toolchain, SWIG and the Debian packages of scripts/install-deps.
numpy must be importable by the interpreter (Debian: python3-numpy; in a venv made with
--system-site-packages); pip's build isolation hides it, hence --no-build-isolation.

Settings (``pip install --config-settings KEY=VALUE``, or the environment):
  build-dir / PB_WHEEL_BUILD_DIR   a build directory to keep and reuse (incremental rebuilds);
                                   default: a temporary one, removed afterwards
  build-type / PB_WHEEL_BUILD_TYPE CMAKE_BUILD_TYPE, default Release
  jobs / PB_WHEEL_JOBS             parallel build jobs, default: the number of CPUs
  cmake-args / CMAKE_ARGS          extra configure arguments (split like a shell would)
The CMake output goes to stderr (pip shows it with -v).
"""

import base64
import hashlib
import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import zipfile

_SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
_NAME = "porebed"
_SUMMARY = "Particle size distribution to packed-bed parameters for CFD (C ABI + Python)"
_STAGE_PYDIR = "python"  # PB_PYTHON_INSTALL_DIR, relative to the staging prefix


def _version():
    with open(os.path.join(_SOURCE_DIR, "CMakeLists.txt"), encoding="utf-8") as f:
        match = re.search(r"project\(\s*porebed\s+VERSION\s+([0-9][0-9.]*)", f.read())
    if not match:
        raise RuntimeError("porebed build backend: no project(porebed VERSION ...) in CMakeLists.txt")
    return match.group(1)


def _setting(config_settings, key, env, default=None):
    value = (config_settings or {}).get(key)
    if value is None:
        value = os.environ.get(env)
    return default if value in (None, "") else value


def _tag():
    """The wheel's compatibility tag, e.g. cp311-cp311-linux_x86_64 (the extension is built for
    exactly this interpreter and platform)."""
    impl = {"cpython": "cp", "pypy": "pp"}.get(sys.implementation.name, sys.implementation.name)
    interpreter = "%s%d%d" % (impl, sys.version_info[0], sys.version_info[1])
    abi = interpreter + getattr(sys, "abiflags", "") if impl == "cp" else "none"
    platform = re.sub(r"[^A-Za-z0-9]", "_", sysconfig.get_platform())
    return "%s-%s-%s" % (interpreter, abi, platform)


def _metadata(version):
    return ("Metadata-Version: 2.1\n"
            "Name: %s\n"
            "Version: %s\n"
            "Summary: %s\n"
            "Requires-Python: >=3.8\n"
            "Requires-Dist: numpy\n" % (_NAME, version, _SUMMARY))


def _wheel_file(tag):
    return ("Wheel-Version: 1.0\n"
            "Generator: porebed_build_backend\n"
            "Root-Is-Purelib: false\n"
            "Tag: %s\n" % tag)


def _log(message):
    print("porebed build backend: " + message, file=sys.stderr, flush=True)


def _run(command):
    _log(" ".join(shlex.quote(c) for c in command))
    # CMake's output on stderr: pip captures the backend's stdout and stderr and shows them
    # only with -v or on failure.
    subprocess.run(command, check=True, stdout=sys.stderr)


def _check_numpy():
    try:
        import numpy  # noqa: F401
    except ImportError:
        raise RuntimeError(
            "porebed build backend: numpy is not importable by %s. Install it (Debian: apt-get "
            "install python3-numpy; in a venv made with --system-site-packages it comes from "
            "Debian) and run pip with --no-build-isolation (pip's build isolation hides it): "
            "python3 -m pip install --no-build-isolation ." % sys.executable) from None


def _build(build_dir, stage, config_settings):
    build_type = _setting(config_settings, "build-type", "PB_WHEEL_BUILD_TYPE", "Release")
    jobs = _setting(config_settings, "jobs", "PB_WHEEL_JOBS", str(os.cpu_count() or 1))
    extra = shlex.split(_setting(config_settings, "cmake-args", "CMAKE_ARGS", ""))
    cmake = shutil.which("cmake")
    if cmake is None:
        raise RuntimeError("porebed build backend: cmake not found on PATH (Debian: scripts/install-deps)")
    configure = [cmake, "-S", _SOURCE_DIR, "-B", build_dir,
                 "-DCMAKE_BUILD_TYPE=" + build_type,
                 "-DPB_WITH_PYTHON=ON", "-DPB_WITH_FORTRAN=OFF", "-DPB_WITH_MPI=OFF",
                 "-DPB_BUILD_TESTS=OFF", "-DPB_BUILD_BENCH=OFF",
                 "-DPython3_EXECUTABLE=" + sys.executable,
                 "-DPB_PYTHON_INSTALL_DIR=" + _STAGE_PYDIR,
                 "-DPB_PYTHON_INSTALL_RPATH=$ORIGIN"]
    if shutil.which("ninja") and not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
        configure += ["-G", "Ninja"]
    _run(configure + extra)
    _run([cmake, "--build", build_dir, "--target", "porebed_python", "--parallel", jobs])
    # Installs the module with its RPATH rewritten to $ORIGIN, the .py/.pyi files and py.typed.
    _run([cmake, "--install", build_dir, "--component", "python", "--prefix", stage])
    package = os.path.join(stage, _STAGE_PYDIR, _NAME)
    # libporebed.so.<abi> (the SONAME the extension asks for), a real file: wheels hold no links.
    libs = [f for f in os.listdir(os.path.join(build_dir, "lib"))
            if re.fullmatch(r"libporebed\.so\.[0-9]+", f)]
    if len(libs) != 1:
        raise RuntimeError("porebed build backend: expected one libporebed.so.<abi> in %s/lib, found %s"
                           % (build_dir, libs))
    shutil.copyfile(os.path.realpath(os.path.join(build_dir, "lib", libs[0])),
                    os.path.join(package, libs[0]))
    return package


def _record_line(arcname, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (arcname, digest, len(data))


def _write_wheel(wheel_directory, package, version):
    tag = _tag()
    dist_info = "%s-%s.dist-info" % (_NAME, version)
    path = os.path.join(wheel_directory, "%s-%s-%s.whl" % (_NAME, version, tag))
    records = []
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as wheel:
        def add(arcname, data, executable=False):
            info = zipfile.ZipInfo(arcname, date_time=(1980, 1, 1, 0, 0, 0))
            info.external_attr = (0o755 if executable else 0o644) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            wheel.writestr(info, data)
            records.append(_record_line(arcname, data))

        for name in sorted(os.listdir(package)):
            full = os.path.join(package, name)
            if not os.path.isfile(full) or name.endswith(".pyc"):
                continue
            with open(full, "rb") as f:
                data = f.read()
            add("%s/%s" % (_NAME, name), data, executable=".so" in name)
        add(dist_info + "/METADATA", _metadata(version).encode())
        add(dist_info + "/WHEEL", _wheel_file(tag).encode())
        add(dist_info + "/top_level.txt", (_NAME + "\n").encode())
        records.append(dist_info + "/RECORD,,")
        info = zipfile.ZipInfo(dist_info + "/RECORD", date_time=(1980, 1, 1, 0, 0, 0))
        info.external_attr = 0o644 << 16
        wheel.writestr(info, "\n".join(records) + "\n")
    return os.path.basename(path)


# ---- PEP 517 hooks ---------------------------------------------------------------------------

def get_requires_for_build_wheel(config_settings=None):
    """Nothing from PyPI: CMake, SWIG and numpy come from Debian."""
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    """Writes <name>-<version>.dist-info without building (the version is the CMake project's)."""
    version = _version()
    dist_info = os.path.join(metadata_directory, "%s-%s.dist-info" % (_NAME, version))
    os.makedirs(dist_info, exist_ok=True)
    with open(os.path.join(dist_info, "METADATA"), "w", encoding="utf-8") as f:
        f.write(_metadata(version))
    return os.path.basename(dist_info)


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    """Builds the Python module with CMake and packs porebed-<version>-<tag>.whl."""
    _check_numpy()
    version = _version()
    kept = _setting(config_settings, "build-dir", "PB_WHEEL_BUILD_DIR")
    scratch = tempfile.mkdtemp(prefix="porebed-wheel-")
    try:
        build_dir = os.path.abspath(kept) if kept else os.path.join(scratch, "build")
        package = _build(build_dir, os.path.join(scratch, "stage"), config_settings)
        os.makedirs(wheel_directory, exist_ok=True)
        return _write_wheel(wheel_directory, package, version)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

