"""Approximation functions: the six models of Table 2 (Sobieski & Lipinski 2019, section 2.2.4)
fitted to a data set y(x), ranked by AIC, with whiteness tests and sensitivity indicators.

The models, in x (usually sigma, in whatever unit the caller chooses; the parameters then
refer to that unit):

    M1  p1 + p2*x                   M4  p1 + p2*exp(p3*x)
    M2  p1 + p2*x + p3*x^2          M5  p1 + p2*x^p3        (x > 0)
    M3  p1 + p2*x + p3*x^2 + p4*x^3 M6  p1 + p2/x           (x > 0)

Everything here is re-exported by the porebed package.
"""

import collections

import numpy as _np

from . import capi
from ._common import INT32, Error, OwnedHandle, array, check, integer, real, same_length

MODEL_COUNT = capi.PB_MODEL_MASK_ALL.bit_length()  # 6: bit m-1 of a mask selects model m

ModelInfo = collections.namedtuple(
    "ModelInfo", "model status n_params converged whiteness exact_fit note")
ModelInfo.__doc__ = (
    "State of one fitted model: model number 1..6, status (a PB_FIT_* value), n_params (k), "
    "converged (bool), whiteness (a PB_WHITENESS_* value), exact_fit (bool: residuals at "
    "round-off level) and note (why the model is not PB_FIT_OK, or a remark; '' if none).")

_FIT_STAT_COUNT = capi.pb_fit_statistic_count()
_FIT_STAT_KEYS = tuple(capi.pb_fit_statistic_key(i) for i in range(_FIT_STAT_COUNT))


def fit_statistic_keys():
    """Keys of the fit statistics in PB_FIT_STAT_* order, e.g. ("rss", "rss_floored", "aic",
    ...) (pb_fit_statistic_count, pb_fit_statistic_key)."""
    return _FIT_STAT_KEYS


def _model_number(function, model):
    """A valid model number 1..MODEL_COUNT, or Error(PB_ERR_OUT_OF_RANGE)."""
    m = integer(function, "model", model, INT32)
    if not 1 <= m <= MODEL_COUNT:
        raise Error(capi.PB_ERR_OUT_OF_RANGE, "%s: model = %d is out of range; it must be 1..%d"
                    % (function, m, MODEL_COUNT))
    return m


def _points(function, name, x):
    """(shape, flat float64 array) of the evaluation points x (any shape, or a scalar)."""
    a = _np.asarray(x, dtype=_np.float64)
    return a.shape, _np.ascontiguousarray(a.reshape(-1))


def _shaped(values, shape):
    return float(values[0]) if shape == () else values.reshape(shape)


def model_param_count(model):
    """Number of parameters k of model 1..6 (pb_model_param_count)."""
    m = _model_number("pb_model_param_count", model)
    return capi.pb_model_param_count(m)


def model_formula(model):
    """Formula of model 1..6 in x, e.g. "p1 + p2*exp(p3*x)" (pb_model_formula)."""
    m = _model_number("pb_model_formula", model)
    return capi.pb_model_formula(m)


def model_eval(model, params, x):
    """Evaluate model 1..6 with the given parameters at x (pb_model_eval), e.g. a function
    printed in the paper: ``model_eval(4, [1002.89, -12.962, 1.58], sigma_mm)``.

    params has pb_model_param_count(model) values; x is a scalar or an array (the result has
    its shape). M5 and M6 need x > 0.
    """
    f = "pb_model_eval"
    m = integer(f, "model", model, INT32)
    p = array(f, "params", params)
    shape, xs = _points(f, "x", x)
    out = _np.empty_like(xs)
    check(capi.pb_model_eval(m, p, xs, out))
    return _shaped(out, shape)


def sensitivity(x, y, x_base, y_base):
    """Sensitivity indicator of tabulated data (pb_sensitivity; paper Eqs. 21-24):
    ((y - y_base)/y_base) / ((x - x_base)/x_base), elementwise. x_base and y_base must be
    non-zero and every x must differ from x_base. Returns a float64 array like x."""
    f = "pb_sensitivity"
    xs = array(f, "x", x)
    ys = array(f, "y", y)
    same_length(f, "x", xs, "y", ys)
    out = _np.empty_like(xs)
    check(capi.pb_sensitivity(real(f, "x_base", x_base), real(f, "y_base", y_base), xs, ys, out))
    return out


def _mask_of(function, model_mask, models):
    if models is None:
        return integer(function, "model_mask", model_mask, INT32)
    mask = 0
    for model in models:
        mask |= 1 << (_model_number(function, model) - 1)
    return mask


def fit_models(x, y, weights=None, model_mask=capi.PB_MODEL_MASK_ALL, *, models=None):
    """Fit the Table 2 models to y(x) by Levenberg-Marquardt, rank them by AIC and test their
    residuals for whiteness (pb_fit_models). Returns a :class:`Fit`.

    Args:
        x, y: 1-D arrays of the same length n (3..10^7), finite.
        weights: None for unit weights, or n finite weights > 0 (e.g. 1/variance).
        model_mask: bit m-1 selects model m (1..63; MODEL_MASK_ALL for all six).
        models: instead of model_mask, an iterable of model numbers, e.g. (2, 4).

    A model that cannot be fitted to these data is flagged (PB_FIT_NOT_APPLICABLE, with a
    note) rather than failing the call; Error(PB_ERR_OUT_OF_RANGE) if none of the selected can.
    """
    f = "pb_fit_models"
    xs = array(f, "x", x)
    ys = array(f, "y", y)
    same_length(f, "x", xs, "y", ys)
    ws = None
    if weights is not None:
        ws = array(f, "weights", weights)
        same_length(f, "weights", ws, "x", xs)
    fit = Fit._adopt(*capi.pb_fit_models(xs, ys, ws, _mask_of(f, model_mask, models)))
    fit._n_points = xs.size
    return fit


class Fit(OwnedHandle):
    """The models of Table 2 fitted to one data set y(x). Immutable; create with
    :func:`fit_models`.

    Methods take ``model``: 1..6, or MODEL_BEST (the default) for the model selected by AIC.
    Like a Distribution it owns a C handle (``pb_fit``): close() / ``with`` / garbage collection
    free it; afterwards every method raises Error(PB_ERR_NULL_POINTER).
    """

    _construct_hint = "use porebed.fit_models(x, y, ...) to create a Fit"

    @staticmethod
    def _destroy(handle):
        capi.pb_fit_destroy(handle)

    @property
    def n_points(self):
        """Number of data points n."""
        return self._n_points

    @property
    def best(self):
        """Number 1..6 of the model selected by AIC: the smallest AIC, ties (within 2) going
        to fewer parameters, then the lower number (pb_fit_best). Error(PB_ERR_NOT_CONVERGED)
        if no selected model was fitted."""
        return self._call(capi.pb_fit_best)[1]

    def _model(self, model):
        return integer("Fit", "model", model, INT32)

    def note(self, model=capi.PB_MODEL_BEST):
        """Why a model is not PB_FIT_OK, or a remark on it; "" if none (pb_fit_model_note)."""
        m = self._model(model)
        with self._borrow() as handle:
            # pb_fit_model_note returns NULL without a status; pb_fit_model_info checks the same
            # arguments and says which status it is.
            self._call(capi.pb_fit_model_info, m)
            note = capi.pb_fit_model_note(handle, m)
        if note is None:  # pragma: no cover - the check above fails first
            raise Error(capi.PB_ERR_INTERNAL, capi.pb_last_error())
        return note

    def model_info(self, model=capi.PB_MODEL_BEST):
        """A :class:`ModelInfo` for model 1..6 or MODEL_BEST (pb_fit_model_info)."""
        m = self._model(model)
        _, status, n_params, converged, whiteness, exact_fit = self._call(
            capi.pb_fit_model_info, m)
        number = self.best if m == capi.PB_MODEL_BEST else m
        return ModelInfo(number, status, n_params, bool(converged), whiteness, bool(exact_fit),
                         self.note(m))

    def models(self):
        """Dict model number -> ModelInfo of all six models."""
        return {m: self.model_info(m) for m in range(1, MODEL_COUNT + 1)}

    def formula(self, model=capi.PB_MODEL_BEST):
        """Formula of the model in x, e.g. "p1 + p2*exp(p3*x)"."""
        m = self._model(model)
        return model_formula(self.best if m == capi.PB_MODEL_BEST else m)

    def _n_params(self, m):
        return self._call(capi.pb_fit_model_info, m)[2]

    def params(self, model=capi.PB_MODEL_BEST):
        """Parameters p1..pk in the printed form of Table 2, a float64 array (pb_fit_params).
        Error(PB_ERR_OUT_OF_RANGE) if the model was not fitted."""
        m = self._model(model)
        out = _np.empty(self._n_params(m), dtype=_np.float64)
        self._call(capi.pb_fit_params, m, out)
        return out

    def stderrs(self, model=capi.PB_MODEL_BEST):
        """Standard errors of p1..pk (NaN where the Jacobian is rank deficient; see note())
        (pb_fit_stderrs)."""
        m = self._model(model)
        out = _np.empty(self._n_params(m), dtype=_np.float64)
        self._call(capi.pb_fit_stderrs, m, out)
        return out

    def covariance(self, model=capi.PB_MODEL_BEST):
        """Covariance of p1..pk in the printed form, a (k, k) float64 array (pb_fit_covariance):
        the covariance of the internal parameters scaled by RSS/(n - k) and carried to the
        printed form by the Jacobian of the map between the two; its diagonal is the square of
        stderrs(). NaN everywhere where the Jacobian is rank deficient (see note()).
        Error(PB_ERR_OUT_OF_RANGE) if the model was not fitted."""
        m = self._model(model)
        k = self._n_params(m)
        out = _np.empty(k * k, dtype=_np.float64)
        self._call(capi.pb_fit_covariance, m, out)
        return out.reshape(k, k)

    def statistics(self, model=capi.PB_MODEL_BEST):
        """Dict of the fit statistics keyed by fit_statistic_keys(): rss, aic, aicc, delta_aic,
        weight (Akaike), whiteness_zeta, whiteness_critical, ljung_box_q, ljung_box_p, ...
        (pb_fit_statistics)."""
        m = self._model(model)
        out = _np.empty(max(_FIT_STAT_COUNT, capi.PB_FIT_STAT_COUNT), dtype=_np.float64)
        self._call(capi.pb_fit_statistics, m, out)
        return {key: float(value) for key, value in zip(_FIT_STAT_KEYS, out)}

    def residuals(self, model=capi.PB_MODEL_BEST):
        """Residuals y - f(x) in input order, a float64 array of length n (pb_fit_residuals)."""
        m = self._model(model)
        out = _np.empty(self._n_points, dtype=_np.float64)
        self._call(capi.pb_fit_residuals, m, out)
        return out

    def eval(self, x, model=capi.PB_MODEL_BEST):
        """The fitted model at x, a scalar or an array of any shape (the result has its shape)
        (pb_fit_eval; accurate also where the printed parameters lose digits)."""
        m = self._model(model)
        shape, xs = _points("pb_fit_eval", "x", x)
        out = _np.empty_like(xs)
        self._call(capi.pb_fit_eval, m, xs, out)
        return _shaped(out, shape)

    def sensitivity(self, x, x_base, model=capi.PB_MODEL_BEST):
        """Sensitivity indicator of the fitted quantity (pb_fit_sensitivity; paper Eqs. 21-24):
        ((f(x) - f(x_base))/f(x_base)) / ((x - x_base)/x_base) at x (scalar or array; every x
        must differ from x_base). The paper uses x_base = sigma_e = 0.05 mm."""
        m = self._model(model)
        shape, xs = _points("pb_fit_sensitivity", "x", x)
        out = _np.empty_like(xs)
        self._call(capi.pb_fit_sensitivity, m, real("pb_fit_sensitivity", "x_base", x_base),
                   xs, out)
        return _shaped(out, shape)

    def __repr__(self):
        if self.closed:
            return "<porebed.Fit (closed)>"
        try:
            best = "best M%d" % self.best
        except Error:
            best = "no model fitted"
        return "<porebed.Fit: %d points, %s>" % (self._n_points, best)


__all__ = ["Fit", "ModelInfo", "MODEL_COUNT", "fit_models", "fit_statistic_keys",
           "model_param_count", "model_formula", "model_eval", "sensitivity"]
