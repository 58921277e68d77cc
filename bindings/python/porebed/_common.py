"""Shared pieces of the porebed package: the Error exception, argument conversion, and the base
class of the objects that own a C handle. Everything public is re-exported by porebed."""

import collections.abc
import contextlib
import operator
import threading

import numpy as _np

from . import capi

INT32 = (-(2 ** 31), 2 ** 31 - 1)
INT64 = (-(2 ** 63), 2 ** 63 - 1)


def status_arg(status):
    """A status value as an int that C can take (values outside int32 are unknown anyway)."""
    status = operator.index(status)
    return status if INT32[0] <= status <= INT32[1] else -1


class Error(Exception):
    """A porebed call failed.

    Attributes:
        status: the ``pb_status`` code (int), e.g. ``PB_ERR_OUT_OF_RANGE`` (3).
        status_name: its symbolic name, e.g. ``"PB_ERR_OUT_OF_RANGE"``.
        message: what went wrong, naming the argument and its allowed range; for a failed C
            call the text of ``pb_last_error()`` right after it, e.g. ``"pb_psd_create_gaussian:
            sigma = -1 is out of range; it must be >= 0 (metres)"``.
        report: for a bed generation that did not converge (PB_ERR_NOT_CONVERGED) or was
            cancelled (PB_ERR_CANCELLED), the report dict of the run (see Bed.generate()); for
            PhiModel.closure_cells(..., extrapolate=True) failing at some cells
            (PB_ERR_OUT_OF_RANGE), the CellClosures of all cells, NaN and PHI_VALUE_INVALID at
            the failed ones; None for every other error.
    """

    def __init__(self, status, message=None, report=None):
        status = int(status)
        if message is None:
            message = capi.pb_last_error()
        self.status = status
        self.status_name = capi.pb_status_name(status_arg(status))
        self.message = message
        self.report = report
        super().__init__(status, message)

    def __str__(self):
        return "%s: %s" % (self.status_name, self.message)

    def __reduce__(self):
        return (type(self), (self.status, self.message, self.report))


Error.__module__ = "porebed"


def check(status, note=""):
    """Raise Error for a non-zero C status, with pb_last_error() (+ note) as the message."""
    if status != capi.PB_OK:
        raise Error(status, capi.pb_last_error() + note)


def integer(function, name, value, limits):
    """value as a Python int that fits the C integer type with the given (lo, hi) limits."""
    try:
        result = operator.index(value)
    except TypeError:
        raise TypeError("%s: %s must be an integer, not %s"
                        % (function, name, type(value).__name__)) from None
    if not limits[0] <= result <= limits[1]:
        bits = 32 if limits == INT32 else 64
        raise Error(capi.PB_ERR_OUT_OF_RANGE,
                    "%s: %s = %d is out of range; it must fit in int%d_t"
                    % (function, name, result, bits))
    return result


def real(function, name, value):
    """value as a Python float (NaN and inf pass through, for C to judge)."""
    if isinstance(value, (str, bytes)):
        raise TypeError("%s: %s must be a real number, not %s"
                        % (function, name, type(value).__name__))
    try:
        return float(value)
    except (TypeError, ValueError):
        raise TypeError("%s: %s must be a real number, not %s"
                        % (function, name, type(value).__name__)) from None


def require_options_mapping(function, options):
    """Refuses anything but a dict-like `options` (None is the caller's business)."""
    if not isinstance(options, collections.abc.Mapping):
        raise TypeError("%s: options must be a dict of option key -> value, or None, not %s"
                        % (function, type(options).__name__))


def apply_options(function, setter, handle, options):
    """Sets every key -> value of the dict `options` on a C options handle through `setter`
    (pb_rem_options_set, pb_ptm_options_set; named `function` in messages)."""
    for key, value in options.items():
        if not isinstance(key, str):
            raise TypeError("%s: an option key must be a str, not %s" % (function, type(key).__name__))
        if "\0" in key:
            raise Error(capi.PB_ERR_INVALID_ARGUMENT,
                        "%s: key = %r contains a NUL character" % (function, key))
        check(setter(handle, key, real(function, key, value)))


def read_options(getter, handle, keys):
    """Dict key -> value (float) of the options `keys` of a C options handle, read through
    `getter` (pb_pore_options_get, ...)."""
    result = {}
    for key in keys:
        status, value = getter(handle, key)
        check(status)
        result[key] = value
    return result


def new_options(create, destroy, setter, function, options):
    """A new C options handle (from `create`) with every key -> value of the dict `options`
    (None: none) set through `setter`, named `function` in messages; destroyed with `destroy`
    if that fails. The caller destroys it."""
    if options is not None:
        require_options_mapping(function, options)
    status, handle = create()
    check(status)
    try:
        apply_options(function, setter, handle, options or {})
    except BaseException:
        destroy(handle)
        raise
    return handle


def array(function, name, values):
    """values as a 1-D C-contiguous float64 numpy array."""
    result = _np.ascontiguousarray(values, dtype=_np.float64)
    if result.ndim != 1:
        raise Error(capi.PB_ERR_INVALID_ARGUMENT,
                    "%s: %s must be a 1-D array; it has shape %s"
                    % (function, name, result.shape))
    return result


def same_length(function, name_a, a, name_b, b):
    """Raise Error(PB_ERR_INVALID_ARGUMENT) unless the arrays a and b have the same length."""
    if a.size != b.size:
        raise Error(capi.PB_ERR_INVALID_ARGUMENT,
                    "%s: %s has %d values but %s has %d; the two arrays must have the same "
                    "length" % (function, name_a, a.size, name_b, b.size))


class OwnedHandle:
    """Base of the objects that own one C handle (Distribution, Fit, Bed).

    The handle is freed by close(), by leaving a ``with`` block, or on garbage collection.
    After close every call raises Error(PB_ERR_NULL_POINTER) (C is given NULL and says so).
    A call running in another thread keeps the handle alive: close() then defers the free to
    the end of that call. Copies are the object itself (it is immutable); pickling is refused.
    """

    _construct_hint = "this class is created by porebed functions"

    def __init__(self, *args, **kwargs):
        raise TypeError(self._construct_hint)

    @staticmethod
    def _destroy(handle):  # pragma: no cover - every subclass overrides it
        raise NotImplementedError

    @classmethod
    def _adopt(cls, status, handle):
        """A new object owning handle, or Error if status is not PB_OK."""
        check(status)
        self = cls.__new__(cls)
        self._handle = handle
        self._lock = threading.Lock()
        self._borrowers = 0
        self._closing = False
        return self

    def close(self):
        """Free the C handle. Idempotent. If another thread is using the object right now, the
        handle is freed when that call returns."""
        lock = getattr(self, "_lock", None)
        if lock is None:  # never fully constructed
            return
        with lock:
            if self._closing:
                return
            self._closing = True
            if self._borrowers:
                return  # the last borrower frees it
            handle, self._handle = self._handle, None
        self._destroy(handle)

    @property
    def closed(self):
        """True once close() was called."""
        return getattr(self, "_closing", True)

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # pragma: no cover - e.g. during interpreter shutdown
            pass

    # Copies would share (and then free twice) the handle; an immutable object is its own copy.
    def __copy__(self):
        return self

    def __deepcopy__(self, memo):
        return self

    def __reduce__(self):
        raise TypeError("a porebed.%s cannot be pickled" % type(self).__name__)

    @contextlib.contextmanager
    def _borrow(self):
        """The handle (None once closed), kept alive until the block ends."""
        with self._lock:
            handle = None if self._closing else self._handle
            if handle is not None:
                self._borrowers += 1
        try:
            yield handle
        finally:
            if handle is not None:
                with self._lock:
                    self._borrowers -= 1
                    release = self._closing and self._borrowers == 0 and self._handle is not None
                    if release:
                        self._handle = None
                if release:
                    self._destroy(handle)

    def _closed_note(self, handle):
        return "" if handle is not None else " (this porebed.%s was closed)" % type(self).__name__

    def _call(self, function, *args):
        """function(handle, *args) -> status or (status, ...); raises Error on failure."""
        with self._borrow() as handle:
            result = function(handle, *args)
            status = result[0] if isinstance(result, tuple) else result
            if status != capi.PB_OK:
                raise Error(status, capi.pb_last_error() + self._closed_note(handle))
            return result
