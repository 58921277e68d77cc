"""porebed: particle size distribution -> packed-bed parameters for CFD.

The Pythonic layer over the porebed C API (the low-level SWIG module is ``porebed.capi``, one
function per C symbol, returning status codes). Here every failing C call raises
:class:`Error`; results are Python numbers, dicts and numpy float64 arrays.

Units are SI throughout: lengths in metres, areas in m^2, volumes in m^3.

Example -- the Gaussian bed of Sobieski & Lipinski (2019)::

    import porebed
    with porebed.Distribution.gaussian(6.072e-3, 0.6e-3) as psd:   # d_mean, sigma [m]
        props = porebed.direct_properties(psd, 0.413)
        print(props["S0_carman"], porebed.direct_property_units()["S0_carman"])

Approximation functions (the six models of the paper's Table 2, ranked by AIC)::

    fit = porebed.fit_models(sigma_mm, s0_carman)     # a Fit; fit.best, fit.params(), ...
    print(fit.formula(), fit.params(), fit.statistics()["aic"])

Closures for CFD (paper Eq. 1, -dp/dx = A mu v + B rho v^2)::

    c = porebed.closure_for_distribution(psd, porebed.LAW_ERGUN, 0.413,
                                         mu=1e-3, rho=998.0, velocity=0.01)
    print(c["A"], c["B"], porebed.openfoam_entry(c["A"], c["B"], "bed", "bedZone"))

Beds and the Radius Expansion Method (paper sections 2.2.2, 3.3, 3.4)::

    bed = porebed.Bed.from_distribution(psd, 0.413)         # spheres in the box of Eq. 8
    report = bed.generate(0.413, {"expansion_factor": 1e-3, "seed": 3},
                          progress=lambda fraction, stage: print(stage, fraction))
    print(report["porosity"], bed.properties()["porosity_box"], bed.centers.shape)
    bed.write_csv("bed.csv"); bed.write_vtk("bed.vtk")

Geometric tortuosity by the Path Tracking Method (paper sections 2.2.3, 3.5)::

    result = bed.tortuosity(100, 100, variant="S0")         # or porebed.tortuosity_grid(bed)
    print(result.tau_mean, result.paths_ok, result.tau_map.shape)   # tau_map[i, j], (nx, ny)
    result.write_heatmap_svg("tau.svg")

Permeability from the pore network, and the shortest-path tortuosity (docs/method.md#pore-network)::

    result = bed.permeability("z", options={"tau_nx": 50, "tau_ny": 50})  # or porebed.permeability
    print(result.K, result.K_over_ergun, result.summary["tau_shortest"], result.tau_map.shape)
    result.write_vtk("network.vtk")

Phi(sigma) at run time: a study's fitted functions (or the paper's) in a solver::

    model = porebed.PhiModel.load("model.json")              # or PhiModel.builtin("paper-A")
    c = model.closure(porebed.LAW_ERGUN, 6.072e-3, 0.6e-3, mu=1e-3, rho=998.0, velocity=0.01)
    cells = model.closure_cells(porebed.LAW_ERGUN, d_mean, sigma)   # arrays: cells.d, cells.f
    print(c["d"], c["f"], model.eval(6.072e-3, 0.6e-3).values["tau"])

Constants of the C header are exported under their C names (``PB_OK``, ``PB_ERR_OUT_OF_RANGE``,
``PB_LOG_WARNING``, ``PB_COUNTS_FLOOR``, ``PB_PSD_TRUNCATE``, ``PB_CUMULATIVE_BY_MASS``,
``PB_DIRECT_S0_CARMAN``, ``PB_DIRECT_COUNT``, ``PB_BED_PERIODIC_X``, ``PB_BED_POROSITY_BOX``,
``PB_REM_POROSITY``, ``PB_PATH_OK``, ``PB_AXIS_Z``, ``PB_PTM_TAU_MEAN``, ``PB_PORE_K``,
``PB_LAW_NETWORK_ERGUN``, ``PB_PHI_S0_CARMAN``, ``PB_PHI_EXTRAPOLATE``, ``PB_PHI_VALUE_INVALID``,
``PB_PHI_FIELD_NAME``, ``PB_PHI_SETUP_POROSITY``, ...) and without the ``PB_`` prefix (``OK``,
``ERR_OUT_OF_RANGE``, ``LOG_WARNING``, ``COUNTS_FLOOR``, ``PATH_OK``, ``PHI_S0_CARMAN``, ...).
"""

import atexit
import collections
import threading

from . import capi
from ._common import INT32 as _INT32, INT64 as _INT64
from ._common import Error  # noqa: F401 (re-exported)
from ._common import check as _check, integer as _integer, status_arg as _status_arg

# ---------------------------------------------------------------------------------------------
# Constants: every PB_* constant of the SWIG module (from the header's enums and macros), under
# its C name and without the PB_ prefix.
# ---------------------------------------------------------------------------------------------

_constant_names = []
for _name in sorted(dir(capi)):
    _value = getattr(capi, _name)
    if _name.startswith("PB_") and _name.isupper() and isinstance(_value, (int, str)):
        globals()[_name] = _value
        globals()[_name[3:]] = _value
        _constant_names += [_name, _name[3:]]
del _name, _value

#: Version string of the running libporebed, e.g. "0.1.0".
__version__ = capi.pb_version_string()

#: Version (major, minor, patch) of the header the binding was compiled against.
HEADER_VERSION = (capi.PB_VERSION_MAJOR, capi.PB_VERSION_MINOR, capi.PB_VERSION_PATCH)

if capi.pb_abi_version() != capi.PB_ABI_VERSION:  # cannot happen with a matching soname
    raise ImportError(
        "porebed: the binding was built for ABI %d but libporebed has ABI %d"
        % (capi.PB_ABI_VERSION, capi.pb_abi_version()))

# ---------------------------------------------------------------------------------------------
# Status codes, versions, errors
# ---------------------------------------------------------------------------------------------

VersionInfo = collections.namedtuple("VersionInfo", "major minor patch")
VersionInfo.__doc__ = ("Version of libporebed as returned by version(): major, minor and patch "
                       "numbers (ints), e.g. VersionInfo(major=0, minor=4, patch=0).")


def version():
    """Version of the running libporebed as VersionInfo(major, minor, patch) (pb_version)."""
    status, major, minor, patch = capi.pb_version()
    _check(status)
    return VersionInfo(major, minor, patch)


def version_string():
    """Version string of the running libporebed, e.g. "0.1.0" (pb_version_string)."""
    return capi.pb_version_string()


def abi_version():
    """ABI number of the running libporebed, the <abi> of libporebed.so.<abi> (pb_abi_version)."""
    return capi.pb_abi_version()


def build_info():
    """Version, compiler, build type and enabled features of libporebed (pb_build_info)."""
    return capi.pb_build_info()


def status_name(status):
    """Symbolic name of a status code, e.g. "PB_ERR_OUT_OF_RANGE"; "PB_UNKNOWN_STATUS" for an
    unknown value (pb_status_name)."""
    return capi.pb_status_name(_status_arg(status))


def status_string(status):
    """One-line English description of a status code (pb_status_string)."""
    return capi.pb_status_string(_status_arg(status))


def last_error():
    """Message of the last failed C call on this thread, "" if none (pb_last_error).

    Errors detected in Python before C is called (closed Distribution, mismatched array
    lengths, integers too large for C) are only in the raised Error, not here."""
    return capi.pb_last_error()


def clear_error():
    """Forget this thread's last error message (pb_clear_error)."""
    capi.pb_clear_error()


def set_memory_limit(bytes):
    """Set the process-wide memory limit in bytes (pb_set_memory_limit); 0 restores the default.

    Requests whose memory can be estimated up front (beds, Radius Expansion Method runs,
    tortuosity grids, pore networks, fits) are refused with Error(status=ERR_RESOURCE_LIMIT)
    before anything is allocated when the estimate exceeds it. The default is the environment
    variable PB_MEMORY_LIMIT (bytes, or with a K/M/G suffix), else 3/4 of the physical memory.
    Otherwise 1048576 (1 MiB) <= bytes <= 2**50."""
    _check(capi.pb_set_memory_limit(_integer("set_memory_limit", "bytes", bytes, _INT64)))


def memory_limit():
    """The memory limit in force, in bytes (pb_memory_limit)."""
    return capi.pb_memory_limit()


# ---------------------------------------------------------------------------------------------
# Logging
# ---------------------------------------------------------------------------------------------

_log_lock = threading.RLock()  # re-entrant: the old callback may run during the C call
_log_callback = None


def set_log_callback(callback, min_level=capi.PB_LOG_WARNING):
    """Send porebed's log messages to ``callback(level, message)``, or stop with None.

    Args:
        callback: a callable taking (level: int, one of LOG_DEBUG..LOG_ERROR; message: str), or
            None to remove the current one (the default state).
        min_level: messages below this level are not delivered (LOG_DEBUG..LOG_ERROR).

    Returns the previously installed callable (or None).

    The callback is process-wide (pb_set_log_callback). It runs with the GIL held, on whichever
    thread called porebed, during that call, so it must be thread-safe and quick. Every failed
    call logs its error message at LOG_ERROR. An exception raised by the callback is reported
    through sys.unraisablehook and never reaches the C library or the caller.
    """
    global _log_callback
    level = _integer("set_log_callback", "min_level", min_level, _INT32)
    with _log_lock:
        _check(capi.pb_set_log_callback(callback, level))  # TypeError if not callable
        previous, _log_callback = _log_callback, callback
    return previous


@atexit.register
def _remove_log_callback_at_exit():
    # No Python callable may be reached from C once the interpreter is going away.
    if _log_callback is not None:
        try:
            capi.pb_set_log_callback(None, capi.PB_LOG_WARNING)
        except Exception:  # pragma: no cover - best effort at shutdown
            pass


# ---------------------------------------------------------------------------------------------
# Distributions and direct properties (porebed.distribution), approximation functions
# (porebed.fitting), closures and tortuosity correlations (porebed.closures), beds and the
# Radius Expansion Method (porebed.beds), geometric tortuosity by the Path Tracking Method
# (porebed.ptm; porebed.tortuosity is the correlation function of porebed.closures), permeability
# and shortest-path tortuosity from the pore network (porebed.pore), Phi models at run time
# (porebed.phi_model)
# ---------------------------------------------------------------------------------------------

from . import beds, closures, distribution, fitting, phi_model, pore, ptm  # noqa: E402
from .distribution import (Distribution, Moments, direct_properties,  # noqa: E402,F401
                           direct_property_keys, direct_property_units)
from .fitting import (MODEL_COUNT, Fit, ModelInfo, fit_models,  # noqa: E402,F401
                      fit_statistic_keys, model_eval, model_formula, model_param_count,
                      sensitivity)
from .closures import (Coefficients, TortuosityCorrelation, closure_coefficients,  # noqa: E402,F401
                       closure_for_distribution, closure_runtime, closure_value_keys,
                       closure_value_units, kozeny_carman, openfoam_entry, pressure_gradient,
                       tortuosity, tortuosity_correlations)
from .beds import (Bed, bed_property_keys, bed_property_units, rem_option_defaults,  # noqa: E402,F401
                   rem_option_keys, rem_report_keys)
from .ptm import (TortuosityResult, path_status_name, ptm_option_defaults,  # noqa: E402,F401
                  ptm_option_keys, ptm_summary_keys, ptm_summary_units, ptm_variants,
                  tortuosity_grid)
from .pore import (PermeabilityResult, permeability, pore_boundary_name,  # noqa: E402,F401
                   pore_option_defaults, pore_option_keys, pore_summary_keys, pore_summary_units)
from .phi_model import (CellClosures, PhiModel, PhiParams, PhiQuantity,  # noqa: E402,F401
                        PhiValues, phi_model_builtin_names, phi_quantity_keys,
                        phi_quantity_length_power, phi_quantity_units, phi_setup_keys,
                        phi_setup_units)

__all__ = sorted(set(_constant_names) | set(distribution.__all__) | set(fitting.__all__)
                 | set(closures.__all__) | set(beds.__all__) | set(ptm.__all__)
                 | set(pore.__all__) | set(phi_model.__all__) | {
    "Error", "VersionInfo", "HEADER_VERSION",
    "version", "version_string", "abi_version", "build_info", "status_name", "status_string",
    "last_error", "clear_error", "set_log_callback", "set_memory_limit", "memory_limit",
})
