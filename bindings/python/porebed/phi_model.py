"""Phi(sigma) at run time: a study's fitted functions in a solver (docs/runtime.md).

A Phi model holds, for each quantity it knows (porosity, S0_carman, tau, K, ...: see
phi_quantity_keys()), one function of the dimensionless width x = sigma/d_mean of the size
distribution - a Table 2 model, with its parameter covariance and the x range it was fitted on -
and the setup of the beds it describes. A quantity of dimension length^p (p from
phi_quantity_length_power()) is stored as Q/d_mean^p, so Q(d_mean, sigma) =
d_mean^p y(sigma/d_mean): beds packed by the Radius Expansion Method are geometrically similar
(scaled by s they keep their porosity and tortuosity, S0 scales by 1/s, K by s^2), so a model
made at one d_mean serves any other.

Units SI: d_mean and sigma [m], every value in the unit of phi_quantity_units(). Everything here
is re-exported by the porebed package. Example::

    model = porebed.PhiModel.builtin("paper-A")          # or PhiModel.load("model.json")
    c = model.closure(porebed.LAW_ERGUN, 6.072e-3, 0.6e-3, mu=1e-3, rho=998.0, velocity=0.01)
    print(c["d"], c["f"], c["porosity"])                 # OpenFOAM DarcyForchheimer d, f
    cells = model.closure_cells(porebed.LAW_ERGUN, d_mean_of_cells, sigma_of_cells)
    print(cells.d, cells.f, cells.porosity, cells.flags)  # numpy arrays, one value per cell

Range policy: a value needs every function it is computed from; when sigma/d_mean lies outside
the range of one of them the call raises Error(PB_ERR_OUT_OF_RANGE) naming that range, unless
``extrapolate=True``: then it is computed and flagged PHI_VALUE_EXTRAPOLATED.

Quantities are named by key (a str, e.g. "S0_carman", as in the model file) or by their index
PHI_* (e.g. PHI_S0_CARMAN); setup values by key ("porosity") or PHI_SETUP_* index; text fields
by name ("name", "source_sha256") or PHI_FIELD_* value; closure laws by their LAW_* value.
"""

import collections
import contextlib
import operator
import threading

import numpy as _np

from . import capi
from ._common import INT32, INT64, Error, OwnedHandle, check, integer, real
from .beds import _path
from .closures import _CLOSURE_COUNT, _CLOSURE_KEYS, _text
from .fitting import Fit

# ---------------------------------------------------------------------------------------------
# Keys of the C lists
# ---------------------------------------------------------------------------------------------

_QUANTITY_COUNT = capi.pb_phi_quantity_count()
_QUANTITY_KEYS = tuple(capi.pb_phi_quantity_key(i) for i in range(_QUANTITY_COUNT))
_QUANTITY_UNITS = tuple(capi.pb_phi_quantity_unit(i) for i in range(_QUANTITY_COUNT))
_QUANTITY_INDEX = {key: i for i, key in enumerate(_QUANTITY_KEYS)}
_SETUP_COUNT = capi.pb_phi_setup_value_count()
_SETUP_KEYS = tuple(capi.pb_phi_setup_key(i) for i in range(_SETUP_COUNT))
_SETUP_UNITS = tuple(capi.pb_phi_setup_unit(i) for i in range(_SETUP_COUNT))
_SETUP_INDEX = {key: i for i, key in enumerate(_SETUP_KEYS)}
_BUILTIN_NAMES = tuple(capi.pb_phi_model_builtin_name(i)
                       for i in range(capi.pb_phi_model_builtin_count()))
# The text fields, from the PB_PHI_FIELD_* constants: name -> value ("name", ..., "origin").
_FIELDS = dict(sorted(((n[len("PB_PHI_FIELD_"):].lower(), getattr(capi, n))
                       for n in dir(capi) if n.startswith("PB_PHI_FIELD_")),
                      key=lambda item: item[1]))


def phi_quantity_keys():
    """Keys of the quantities a Phi model can hold, in PHI_* order (the order of eval()):
    ("porosity", "porosity_bbox", "Vs", "Vp", "V", "lc", "Sp", "S0_kozeny", "S0_carman", "d32",
    "tau", ..., "K", ...) (pb_phi_quantity_count, pb_phi_quantity_key)."""
    return _QUANTITY_KEYS


def phi_quantity_units():
    """Dict key -> SI unit of each quantity, e.g. "S0_carman" -> "1/m", "K" -> "m^2" ("1" means
    dimensionless) (pb_phi_quantity_unit)."""
    return dict(zip(_QUANTITY_KEYS, _QUANTITY_UNITS))


def phi_setup_keys():
    """Keys of the setup of a model's beds in PHI_SETUP_* order: ("d_mean", "porosity",
    "n_particles", "n_fractions", "expansion_factor", "seeds", "beds") (pb_phi_setup_value_count,
    pb_phi_setup_key)."""
    return _SETUP_KEYS


def phi_setup_units():
    """Dict key -> SI unit of each setup value, e.g. "d_mean" -> "m" (pb_phi_setup_unit)."""
    return dict(zip(_SETUP_KEYS, _SETUP_UNITS))


def phi_model_builtin_names():
    """Names of the built-in models, ("paper-A", "paper-B") (pb_phi_model_builtin_count,
    pb_phi_model_builtin_name): the paper's published set-A functions (Eqs. 11-20 and Table 3),
    and what it gives for set B (tau of Eq. 20 and Table 3, no porosity)."""
    return _BUILTIN_NAMES


def _lookup(function, name, value, index, kind):
    """An index for C: a key of `index` (dict key -> index) or an int (C judges its range)."""
    if isinstance(value, str):
        _text(function, name, value)  # no NUL
        try:
            return index[value]
        except KeyError:
            raise Error(capi.PB_ERR_INVALID_ARGUMENT,
                        "%s: %s = %r is not a %s; they are %s"
                        % (function, name, value, kind, ", ".join(index))) from None
    try:
        operator.index(value)
    except TypeError:
        raise TypeError("%s: %s must be a %s (str) or its index (int), not %s"
                        % (function, name, kind, type(value).__name__)) from None
    return integer(function, name, value, INT32)


def _quantity(function, quantity):
    return _lookup(function, "quantity", quantity, _QUANTITY_INDEX, "Phi quantity key")


def _setup_index(function, key):
    return _lookup(function, "index", key, _SETUP_INDEX, "setup key")


def _field(function, field):
    return _lookup(function, "field", field, _FIELDS, "text field name")


def phi_quantity_length_power(quantity):
    """The length power p of a quantity's dimension: its value scales as d_mean^p, e.g. 0 for
    porosity and tau, -1 for S0 [1/m], 2 for K [m^2], 3 for Vs [m^3]
    (pb_phi_quantity_length_power). quantity: a key (str) or a PHI_* index."""
    f = "pb_phi_quantity_length_power"
    status, power = capi.pb_phi_quantity_length_power(_quantity(f, quantity))
    check(status)
    return power


def _flags(extrapolate):
    return capi.PB_PHI_EXTRAPOLATE if extrapolate else 0


# ---------------------------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------------------------

PhiQuantity = collections.namedtuple("PhiQuantity", "model n_params x_min x_max n_points")
PhiQuantity.__doc__ = (
    "One quantity's function in a Phi model (pb_phi_model_quantity): model, its Table 2 model "
    "(1..6); n_params, k; x_min and x_max, the range of x = sigma/d_mean it was fitted on; "
    "n_points, the number of beds it was fitted to (0 when not known, e.g. a published one).")

PhiParams = collections.namedtuple("PhiParams", "params covariance")
PhiParams.__doc__ = (
    "Parameters of a quantity's function in Table 2's printed form, in the model's variables "
    "(x = sigma/d_mean, y = Q/d_mean^p in SI units; porebed.model_eval(model, params, x) "
    "evaluates it): params, a float64 array of k values, and covariance, their k x k "
    "covariance (NaN when the model has none) (pb_phi_model_params).")

PhiValues = collections.namedtuple("PhiValues", "values sd flags")
PhiValues.__doc__ = (
    "Every quantity of a Phi model at one distribution (pb_phi_model_eval), three dicts keyed "
    "by phi_quantity_keys(): values [SI, phi_quantity_units()], NaN for a quantity the model "
    "does not hold; sd, each value's 1-sd uncertainty from its fit by the delta method (NaN "
    "without covariance; each function's own, the fits share beds so they are not "
    "independent); flags, the PHI_VALUE_* bits of each (PHI_VALUE_ABSENT, "
    "PHI_VALUE_EXTRAPOLATED, PHI_VALUE_NO_UNCERTAINTY).")

CellClosures = collections.namedtuple("CellClosures", "d f porosity flags")
CellClosures.__doc__ = (
    "The closure of many cells (pb_phi_model_closure_cells), numpy arrays of the cells' shape: "
    "d, OpenFOAM's DarcyForchheimer d = A [1/m^2]; f = 2B [1/m]; porosity; flags, int32 "
    "PHI_VALUE_* bits per cell (PHI_VALUE_EXTRAPOLATED, PHI_VALUE_INVALID).")


# ---------------------------------------------------------------------------------------------
# The model
# ---------------------------------------------------------------------------------------------

class _SharedUse:
    """Many readers (the evaluation calls, thread-safe in C on a model nobody changes) or one
    writer (a builder call) at a time."""

    def __init__(self):
        self._condition = threading.Condition(threading.Lock())
        self._readers = 0
        self._writing = False

    @contextlib.contextmanager
    def reading(self):
        with self._condition:
            while self._writing:
                self._condition.wait()
            self._readers += 1
        try:
            yield
        finally:
            with self._condition:
                self._readers -= 1
                if not self._readers:
                    self._condition.notify_all()

    @contextlib.contextmanager
    def writing(self):
        with self._condition:
            while self._writing or self._readers:
                self._condition.wait()
            self._writing = True
        try:
            yield
        finally:
            with self._condition:
                self._writing = False
                self._condition.notify_all()


class PhiModel(OwnedHandle):
    """A Phi model: one function of x = sigma/d_mean per quantity it holds, the x range each was
    fitted on, their parameter covariance and the setup of the beds they describe (a C
    ``pb_phi_model``).

    Create one with :meth:`load` (a model.json that ``porebed study`` wrote), :meth:`builtin`
    (the paper's published functions) or :meth:`create` (an empty model to build with
    :meth:`add_fit` / :meth:`add_function`, :meth:`set_text`, :meth:`set_setup` and write with
    :meth:`write`).

    Evaluation (:meth:`eval`, :meth:`closure`, :meth:`closure_cells`) may run in any number of
    threads at once on one model (the GIL is released); a builder call waits until those
    running have returned, and they wait for it. It owns its handle like a Fit: close(), a
    ``with`` block or garbage collection free it; afterwards every call raises
    Error(PB_ERR_NULL_POINTER). copy.copy() gives the object itself; pickling is refused.
    """

    _construct_hint = ("use PhiModel.load(path), PhiModel.builtin(name) or "
                       "PhiModel.create(d_mean) to create a PhiModel")

    @staticmethod
    def _destroy(handle):
        capi.pb_phi_model_destroy(handle)

    @classmethod
    def _adopt(cls, status, handle):
        self = super()._adopt(status, handle)
        self._use = _SharedUse()
        return self

    def _read(self, function, *args):
        with self._use.reading():
            return self._call(function, *args)

    def _change(self, function, *args):
        with self._use.writing():
            return self._call(function, *args)

    # -- constructors ------------------------------------------------------------------------

    @classmethod
    def load(cls, path):
        """Read a model file (JSON, "format": "porebed-phi-model"; pb_phi_model_load), e.g. the
        model.json that ``porebed study`` writes. path is a str, bytes or os.PathLike.

        Raises Error: PB_ERR_IO if the file cannot be opened, PB_ERR_PARSE for a malformed or
        truncated file (the message names the file and the key), PB_ERR_UNSUPPORTED for a
        format_version newer than this library reads. Quantities this library does not know
        (written by a newer porebed) are skipped with a LOG_WARNING message.
        """
        return cls._adopt(*capi.pb_phi_model_load(_path("pb_phi_model_load", path)))

    @classmethod
    def builtin(cls, name):
        """A built-in model of the paper's published functions (pb_phi_model_builtin), one of
        phi_model_builtin_names(): "paper-A" (set A, REM k = 1e-4: Eqs. 11-20 and Table 3's
        direct functions) or "paper-B" (set B, k = 1e-3: tau of Eq. 20 and Table 3; no porosity,
        so the closures refuse it with PB_ERR_UNSUPPORTED). Both at the paper's
        d_mean = 6.072 mm over sigma = 0.0001 .. 1.15 mm, without covariance."""
        f = "pb_phi_model_builtin"
        return cls._adopt(*capi.pb_phi_model_builtin(_text(f, "name", name)))

    @classmethod
    def create(cls, d_mean):
        """A new, empty model (builder; pb_phi_model_create) at the reference mean diameter
        d_mean [m] (finite, > 0) of the beds its functions describe: it makes them
        dimensionless, and is the setup's d_mean."""
        return cls._adopt(*capi.pb_phi_model_create(real("pb_phi_model_create", "d_mean",
                                                         d_mean)))

    # -- what it holds -----------------------------------------------------------------------

    def _info(self):
        return self._read(capi.pb_phi_model_info)

    @property
    def format_version(self):
        """The file format version it was read from, or the one it would be written in (int;
        pb_phi_model_info)."""
        return self._info()[1]

    @property
    def range(self):
        """(x_min, x_max): the range of x = sigma/d_mean common to all its functions (the
        intersection of their fitted ranges; NaN, NaN for a model without functions)
        (pb_phi_model_info). In sigma at a given d_mean: x_min * d_mean .. x_max * d_mean [m]."""
        _, _, _, x_min, x_max = self._info()
        return (x_min, x_max)

    @property
    def quantities(self):
        """Keys of the quantities it holds, a tuple in phi_quantity_keys() order
        (pb_phi_model_quantity)."""
        with self._use.reading():
            return tuple(key for index, key in enumerate(_QUANTITY_KEYS)
                         if self._call(capi.pb_phi_model_quantity, index)[1])

    def quantity(self, quantity):
        """A :class:`PhiQuantity` (model, n_params, x_min, x_max, n_points) describing the
        function of `quantity` (a key or a PHI_* index), or None when the model has none
        (pb_phi_model_quantity)."""
        q = _quantity("pb_phi_model_quantity", quantity)
        _, present, model, n_params, x_min, x_max, n_points = self._read(
            capi.pb_phi_model_quantity, q)
        if not present:
            return None
        return PhiQuantity(model, n_params, x_min, x_max, n_points)

    def params(self, quantity):
        """The printed parameters of `quantity`'s function (a key or a PHI_* index) and their
        covariance, a :class:`PhiParams` (params: k values; covariance: k x k, NaN when the
        model has none), in the model's variables: y = f(x; params) with x = sigma/d_mean and
        y = Q/d_mean^p [SI] (pb_phi_model_params). Error(PB_ERR_OUT_OF_RANGE) for a quantity the
        model does not hold."""
        q = _quantity("pb_phi_model_params", quantity)
        with self._use.reading():
            k = self._call(capi.pb_phi_model_quantity, q)[3]
            params = _np.full(k, _np.nan)
            covariance = _np.full(k * k, _np.nan)
            self._call(capi.pb_phi_model_params, q, params, covariance)
        return PhiParams(params, covariance.reshape(k, k))

    def text(self, field):
        """A text field (pb_phi_model_text), by name - "name", "description", "producer",
        "source", "source_sha256", "set", "container", "ptm_variant", "pore_walls", "origin" -
        or PHI_FIELD_* value; "" when the model does not say. The same as the properties of
        those names."""
        f = "pb_phi_model_text"
        value = _field(f, field)
        with self._use.reading(), self._borrow() as handle:
            # pb_phi_model_text returns NULL without a status; pb_phi_model_info checks the same
            # handle and says which status it is, so a NULL after it is the field's.
            self._call(capi.pb_phi_model_info)
            text = capi.pb_phi_model_text(handle, value)
            if text is None:
                raise Error(capi.PB_ERR_OUT_OF_RANGE, capi.pb_last_error())
        return text

    def _text_field(name):
        return property(lambda self: self.text(name),
                        doc="The text field %r (pb_phi_model_text; \"\" when the model does not "
                            "say)." % name)

    name = _text_field("name")
    description = _text_field("description")
    producer = _text_field("producer")
    source = _text_field("source")
    source_sha256 = _text_field("source_sha256")
    set = _text_field("set")
    container = _text_field("container")
    ptm_variant = _text_field("ptm_variant")
    pore_walls = _text_field("pore_walls")
    origin = _text_field("origin")
    del _text_field

    @property
    def setup(self):
        """The setup of the model's beds, a new dict keyed by phi_setup_keys() (floats, NaN
        where unknown): d_mean [m], porosity (the REM target), n_particles, n_fractions,
        expansion_factor, seeds, beds (pb_phi_model_get_setup)."""
        out = _np.full(max(_SETUP_COUNT, capi.PB_PHI_SETUP_COUNT), _np.nan)
        self._read(capi.pb_phi_model_get_setup, out)
        return {key: float(value) for key, value in zip(_SETUP_KEYS, out)}

    # -- evaluation --------------------------------------------------------------------------

    def eval(self, d_mean, sigma, extrapolate=False):
        """Every quantity at the distribution (d_mean, sigma) [m] (pb_phi_model_eval): a
        :class:`PhiValues` of three dicts keyed by phi_quantity_keys() - values [SI], sd (1-sd
        uncertainties) and flags (PHI_VALUE_* bits) -; a quantity the model does not hold is
        NaN with PHI_VALUE_ABSENT.

        Args:
            d_mean: mean diameter [m], finite and > 0.
            sigma: standard deviation [m], finite and >= 0.
            extrapolate: evaluate also outside a function's fitted range (flagged
                PHI_VALUE_EXTRAPOLATED) instead of raising Error(PB_ERR_OUT_OF_RANGE).
        """
        f = "pb_phi_model_eval"
        args = (real(f, "d_mean", d_mean), real(f, "sigma", sigma), _flags(extrapolate))
        n = max(_QUANTITY_COUNT, capi.PB_PHI_COUNT)
        values, sd = _np.full(n, _np.nan), _np.full(n, _np.nan)
        flags = _np.zeros(n, dtype=_np.int32)
        self._read(capi.pb_phi_model_eval, *args, n, values, sd, flags)
        return PhiValues(dict(zip(_QUANTITY_KEYS, map(float, values))),
                         dict(zip(_QUANTITY_KEYS, map(float, sd))),
                         dict(zip(_QUANTITY_KEYS, map(int, flags))))

    def closure(self, law, d_mean, sigma, *, mu, rho, velocity, extrapolate=False):
        """Everything a CFD code needs for a packed-bed zone of the distribution (d_mean,
        sigma) [m], from the model's functions (pb_phi_model_closure): a dict keyed by
        closure_value_keys() as closure_for_distribution() gives it - A [1/m^2], B [1/m],
        K = 1/A [m^2], OpenFOAM d [1/m^2] and f [1/m], d32 = 6/S0_carman [m], S0_carman [1/m],
        porosity (the model's porosity(sigma)), tau (its tau(sigma) for LAW_KOZENY_CARMAN_PAPER,
        else 1), pressure_gradient [Pa/m] at the velocity, reynolds - plus "extrapolated": True
        when a function used was evaluated outside its fitted range.

        Args:
            law: a LAW_* value; the network-calibrated LAW_NETWORK_ERGUN,
                LAW_NETWORK_MACDONALD_SMOOTH and LAW_NETWORK_MACDONALD_ROUGH take A = 1/K(sigma)
                from the model's pore-network permeability and B from the named inertial law.
            d_mean, sigma: the distribution [m], d_mean > 0, sigma >= 0.
            mu, rho, velocity: fluid viscosity [Pa s] > 0, density [kg/m^3] > 0, superficial
                velocity [m/s].
            extrapolate: as for eval().

        Raises Error: PB_ERR_UNSUPPORTED when the model lacks a function the law needs (e.g.
        porosity in paper-B, K for a network law in paper-A); PB_ERR_OUT_OF_RANGE outside a
        needed function's range (without extrapolate) or when the model's values leave the
        law's domain there (porosity outside (0, 1), S0 or K not > 0, tau < 1).
        """
        f = "pb_phi_model_closure"
        args = (integer(f, "law", law, INT32), real(f, "d_mean", d_mean), real(f, "sigma", sigma),
                _flags(extrapolate), real(f, "mu", mu), real(f, "rho", rho),
                real(f, "velocity", velocity))
        out = _np.empty(max(_CLOSURE_COUNT, capi.PB_CLOSURE_COUNT), dtype=_np.float64)
        _, value_flags = self._read(capi.pb_phi_model_closure, *args, out)
        result = {key: float(value) for key, value in zip(_CLOSURE_KEYS, out)}
        result["extrapolated"] = bool(value_flags & capi.PB_PHI_VALUE_EXTRAPOLATED)
        return result

    def closure_cells(self, law, d_mean, sigma, extrapolate=False):
        """The closure of many cells at once, each with its own distribution
        (pb_phi_model_closure_cells): a :class:`CellClosures` of numpy arrays (d = A [1/m^2],
        f = 2B [1/m], porosity, and int32 flags), exactly the d, f and porosity closure() gives
        for each cell.

        Args:
            law: a LAW_* value, as for closure().
            d_mean, sigma: the cells' mean diameters [m] (finite, > 0) and standard deviations
                [m] (finite, >= 0): arrays, or scalars, of shapes numpy broadcasts together
                (e.g. one d_mean for every sigma); the results have the broadcast shape. A cell
                is named in messages by its index in the flattened (C order) arrays.
            extrapolate: as for eval(); flags then has PHI_VALUE_EXTRAPOLATED at the cells
                outside a needed function's fitted range.

        Raises Error: PB_ERR_INVALID_ARGUMENT / PB_ERR_OUT_OF_RANGE naming the first bad cell (a
        NaN, a d_mean <= 0 or sigma < 0, or a cell outside the fitted range without
        extrapolate), and PB_ERR_INVALID_ARGUMENT for shapes that do not broadcast. With
        extrapolate, a cell whose extrapolated values leave the law's domain gets NaN and
        PHI_VALUE_INVALID, and Error(PB_ERR_NUMERICAL) names the first such cell; its
        ``report`` is then the CellClosures with every other cell computed.
        The GIL is released for the C call, so threads may evaluate their cells in parallel.
        """
        f = "pb_phi_model_closure_cells"
        law_value = integer(f, "law", law, INT32)
        d = self._cells_array(f, "d_mean", d_mean)
        s = self._cells_array(f, "sigma", sigma)
        try:
            d, s = _np.broadcast_arrays(d, s)
        except ValueError:
            raise Error(capi.PB_ERR_INVALID_ARGUMENT,
                        "%s: d_mean of shape %s and sigma of shape %s do not broadcast to one "
                        "shape; give one d_mean per sigma (or a single d_mean)"
                        % (f, d.shape, s.shape)) from None
        shape = d.shape
        d_flat = _np.ascontiguousarray(d).reshape(-1)
        s_flat = _np.ascontiguousarray(s).reshape(-1)
        n = d_flat.size
        out = CellClosures(_np.full(n, _np.nan), _np.full(n, _np.nan), _np.full(n, _np.nan),
                           _np.zeros(n, dtype=_np.int32))
        with self._use.reading(), self._borrow() as handle:
            status = capi.pb_phi_model_closure_cells(handle, law_value, d_flat, s_flat,
                                                     _flags(extrapolate), *out)
            message = capi.pb_last_error() + self._closed_note(handle)
        shaped = CellClosures(*(a.reshape(shape) for a in out))
        if status != capi.PB_OK:
            partial = (status == capi.PB_ERR_NUMERICAL
                       and bool(_np.any(out.flags & capi.PB_PHI_VALUE_INVALID)))
            raise Error(status, message, report=shaped if partial else None)
        return shaped

    @staticmethod
    def _cells_array(function, name, values):
        try:
            return _np.asarray(values, dtype=_np.float64)
        except (TypeError, ValueError):
            raise TypeError("%s: %s must be an array (or a scalar) of real numbers, not %s"
                            % (function, name, type(values).__name__)) from None

    # -- the builder -------------------------------------------------------------------------

    def set_text(self, field, value):
        """Set a text field (builder; pb_phi_model_set_text): field a name ("name",
        "description", "producer", "source", "source_sha256", "set", "container",
        "ptm_variant", "pore_walls"; "origin" is read-only) or PHI_FIELD_* value; value a str of
        at most 4096 bytes UTF-8 without control characters ("" clears it; "source_sha256"
        takes "" or 64 hexadecimal digits)."""
        f = "pb_phi_model_set_text"
        self._change(capi.pb_phi_model_set_text, _field(f, field), _text(f, "value", value))

    def set_setup(self, key, value):
        """Set one setup value (builder; pb_phi_model_set_setup): key a name of
        phi_setup_keys() other than "d_mean" (fixed by create()) or its PHI_SETUP_* index;
        value NaN to clear it, else porosity and expansion_factor in (0, 1), the counts
        (n_particles, n_fractions, seeds, beds) whole numbers >= 1."""
        f = "pb_phi_model_set_setup"
        self._change(capi.pb_phi_model_set_setup, _setup_index(f, key), real(f, "value", value))

    def add_fit(self, quantity, fit, model=capi.PB_MODEL_BEST, x_unit=1e-3):
        """Add (or replace) `quantity`'s function (a key or PHI_* index) from a
        :class:`porebed.Fit` (builder; pb_phi_model_add_fit): its model `model` (1..6, or
        MODEL_BEST for the one AIC selected), kept exactly as fitted - the model then gives
        fit.eval()'s values. The fit's x must be sigma in units of x_unit metres (1e-3: sigma in
        mm) and its y the quantity in SI units at this model's d_mean; the fitted range is
        that of the fit's x.

        Raises Error(PB_ERR_OUT_OF_RANGE) for a model that was not fitted or is degenerate,
        PB_ERR_NOT_CONVERGED for MODEL_BEST when none converged, PB_ERR_NULL_POINTER for a
        closed fit or None.
        """
        f = "pb_phi_model_add_fit"
        q = _quantity(f, quantity)
        m = integer(f, "model", model, INT32)
        unit = real(f, "x_unit", x_unit)
        if fit is None:
            self._change(capi.pb_phi_model_add_fit, q, None, m, unit)  # C names "fit"
            return
        if not isinstance(fit, Fit):
            raise TypeError("%s: fit must be a porebed.Fit, not %s" % (f, type(fit).__name__))
        with fit._borrow() as fit_handle, self._use.writing(), self._borrow() as handle:
            status = capi.pb_phi_model_add_fit(handle, q, fit_handle, m, unit)
            if status != capi.PB_OK:
                raise Error(status, capi.pb_last_error() + self._closed_note(handle)
                            + fit._closed_note(fit_handle))

    def add_function(self, quantity, model, params, covariance=None, *, x_min, x_max,
                     x_unit=1e-3, n_points=0):
        """Add (or replace) `quantity`'s function (a key or PHI_* index) from printed
        parameters (builder; pb_phi_model_add_function), e.g. a published function:
        y = f(x; params) of Table 2 model `model` (1..6) with x = sigma / x_unit (sigma in mm
        for x_unit = 1e-3) and y the quantity in SI units at this model's d_mean.

        Args:
            params: the model_param_count(model) parameters, finite (M4/M5: p3 = 0 is refused).
            covariance: None (unknown: the uncertainties are NaN), or their k x k covariance,
                symmetric positive definite.
            x_min, x_max: the range of x (in units of x_unit) it holds on, x_min <= x_max,
                x_min > 0 for M5/M6.
            x_unit: the unit of x [m], > 0.
            n_points: the number of points it was fitted to, 0 when not known.
        """
        f = "pb_phi_model_add_function"
        q = _quantity(f, quantity)
        m = integer(f, "model", model, INT32)
        p = _np.ascontiguousarray(params, dtype=_np.float64)
        if p.ndim != 1:
            raise Error(capi.PB_ERR_INVALID_ARGUMENT,
                        "%s: params must be a 1-D array; it has shape %s" % (f, p.shape))
        c = None
        if covariance is not None:
            c = _np.ascontiguousarray(covariance, dtype=_np.float64)
            if c.shape != (p.size, p.size):
                raise Error(capi.PB_ERR_INVALID_ARGUMENT,
                            "%s: covariance must be a k x k array for the k = %d params; it has "
                            "shape %s" % (f, p.size, c.shape))
        self._change(capi.pb_phi_model_add_function, q, m, p, c, real(f, "x_unit", x_unit),
                     real(f, "x_min", x_min), real(f, "x_max", x_max),
                     integer(f, "n_points", n_points, INT64))

    def write(self, path):
        """Write the model as JSON in the current format_version (pb_phi_model_write); the file
        is written under a temporary name and renamed, so it is never left half-written, and
        it reads back bit for bit with load(). path is a str, bytes or os.PathLike.
        Raises Error(PB_ERR_OUT_OF_RANGE) for a model without functions, PB_ERR_IO if it cannot
        be written."""
        self._read(capi.pb_phi_model_write, _path("pb_phi_model_write", path))

    def __repr__(self):
        if self.closed:
            return "<porebed.PhiModel (closed)>"
        try:
            x_min, x_max = self.range
            return ("<porebed.PhiModel %r: %d quantities, sigma/d_mean in [%.6g, %.6g]>"
                    % (self.name, len(self.quantities), x_min, x_max))
        except Error:  # pragma: no cover - closed by another thread meanwhile
            return "<porebed.PhiModel>"


__all__ = ["CellClosures", "PhiModel", "PhiParams", "PhiQuantity", "PhiValues",
           "phi_model_builtin_names", "phi_quantity_keys", "phi_quantity_length_power",
           "phi_quantity_units", "phi_setup_keys", "phi_setup_units"]
