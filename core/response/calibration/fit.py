"""Fitting the belt's parameters to measured natural frequencies and to a measured drive-point mobility.

The fit is scipy's bounded nonlinear least squares (``least_squares``, trust-region reflective) on the
logarithms of the free parameters (the loss exponent α itself). A measured mode enters with its relative
frequency error f_fit/f_measured − 1; a mobility line with the complex logarithm of its ratio, ln|Y_fit/Y|
and the phase difference. Unlabelled modes are matched to the model's modes by
``linear_sum_assignment`` on |ln(f_model/f_measured)|, again after every fit, until the match holds.
Measured damping (no mobility) fits the loss law ln η(f) = ln η + α·ln(f/f_ref) by linear least squares.

Frequencies alone fix only the stiffnesses over the mass (m''·ω² is linear in them), so a fit of the mass
needs the belt's mass or a mobility's level; and modes of one lateral order cannot tell B_y, T_y and s
apart. :func:`fit_belt` refuses such fits before it starts (:func:`check_identifiable`) and warns after
it of parameters correlated above 0.99.
"""

import dataclasses
import math
import warnings
from dataclasses import dataclass

import numpy as np
import scipy.optimize

from ...errors import TreadexError, TreadexWarning
from ...spectra import NOMINAL_THIRD_OCTAVE_CENTRES, third_octave_edges
from .model import (
    FITTABLE,
    STIFFNESSES,
    SYMBOLS,
    candidate_orders,
    default_mobility_cutoff,
    drive_point_mobility,
    drive_point_mobility_gradient,
    mobility_modes,
    stiffness_basis,
    stiffness_per_area,
)

#: Correlation above which two fitted parameters are reported as not told apart.
CORRELATION_LIMIT = 0.99
#: A fit ending with a larger RMS relative residual is refused as diverged.
DIVERGENCE_RMS = 0.2
#: Relative singular value of the scaled Jacobian below which a direction of the parameters is unconstrained.
NULL_TOLERANCE = 1e-8
#: Highest mode cutoff of a mobility fit [Hz] (the design's own mode cutoff's bound).
MAX_MOBILITY_CUTOFF = 1e5
_LOSS = ("loss_factor", "loss_exponent")
_MAX_ROUNDS = 20


@dataclass(frozen=True, eq=False)
class BeltFit:
    """A belt fitted to measurements: the parameters with their standard errors, and how well they fit (SI)."""

    belt: object  #: the fitted :class:`~core.response.belt.Belt`
    free: tuple  #: the parameters fitted, in the order of :attr:`correlation`
    fixed: dict  #: parameters held: name → value
    standard_errors: dict  #: name → one standard error, from (JᵀJ)⁻¹·s² at the solution
    correlation: np.ndarray  #: correlation of the fitted parameters, (P, P)
    modes: tuple  #: per measured mode: n, m, labelled, measured_hz, fitted_hz, relative_error
    rms_relative_error: float  #: RMS of the modes' relative frequency errors [-] (None without modes)
    condition_number: float  #: of the Jacobian in the log-parameters at the solution
    unmatched: tuple  #: the model's modes below the highest measured one that no measurement matches
    mobility_bands: tuple  #: per 1/3-octave band: centre_hz, measured_db, fitted_db (dB re 1 m s⁻¹ N⁻¹)
    mobility_rms_error_db: float  #: RMS of 20·log10|Y_fit/Y| over the mobility's lines [dB] (None without)
    drive_lateral: float  #: the mobility's drive position from the centre line [m]
    sources: tuple  #: the files fitted
    evaluations: int  #: residual evaluations of the fit
    warnings: tuple  #: the correlation warnings issued

    @property
    def values(self):
        """The fitted values: name → value (SI)."""
        return {name: getattr(self.belt, name) for name in self.free}

    def to_dict(self):
        """Every figure of the fit as plain values (SI): what ``treadex response fit --json`` prints."""
        return {
            "model": self.belt.model,
            "sources": list(self.sources),
            "parameters": {name: {"value": getattr(self.belt, name), "standard_error": self.standard_errors[name],
                                  "relative_standard_error": _relative(self.standard_errors[name],
                                                                       getattr(self.belt, name))}
                           for name in self.free},
            "fixed": dict(self.fixed),
            "correlation": {"parameters": list(self.free), "matrix": self.correlation.tolist()},
            "belt": self.belt.as_dict() | {"loss_exponent": self.belt.loss_exponent,
                                           "loss_reference_frequency_hz": self.belt.loss_reference_frequency},
            "modes": [dict(row) for row in self.modes],
            "rms_relative_error": self.rms_relative_error,
            "condition_number": self.condition_number,
            "unmatched_model_modes": [dict(row) for row in self.unmatched],
            "mobility": None if self.mobility_rms_error_db is None else {
                "drive_lateral_m": self.drive_lateral, "reference_m_s_n": 1.0,
                "rms_error_db": self.mobility_rms_error_db, "bands": [dict(row) for row in self.mobility_bands]},
            "evaluations": self.evaluations,
            "description": self.description,
            "warnings": list(self.warnings),
        }

    @property
    def description(self):
        """What the belt was fitted to, with the RMS error: "modes.csv (RMS error 0.262 %)"."""
        errors = []
        if self.rms_relative_error is not None:
            errors.append(f"{100 * self.rms_relative_error:.3g} %")
        if self.mobility_rms_error_db is not None:
            errors.append(f"{self.mobility_rms_error_db:.3g} dB")
        return f"{' and '.join(self.sources)} (RMS error {', '.join(errors)})"

    def apply(self, design):
        """``design`` with this fit's belt: its model, the fitted and the held parameters (radius and width kept),
        and ``belt.calibration`` saying what it was fitted to (:attr:`description`)."""
        changes = {"belt.model": self.belt.model, "belt.calibration": self.description}
        changes |= {f"belt.{name}": float(getattr(self.belt, name)) for name in (*self.free, *self.fixed)}
        return design.replace(changes)


def _relative(error, value):
    return error / abs(value) if value != 0 and math.isfinite(error) else math.inf


def _join(names):
    names = list(names)
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _fix_advice(names):
    return " ".join(f"--fix {name}=VALUE" for name in names)


# --------------------------------------------------------------------------- parameters
def free_parameters(model, free=None, fixed=(), mobility=False, damping=False):
    """The parameters a fit varies: ``free`` if given, else the model's stiffnesses, the mass unless held, and the
    loss factor when a mobility or damping values are given; never one of ``fixed``."""
    if model not in STIFFNESSES:
        raise TreadexError(f"belt.model: {model!r} is not one of {', '.join(STIFFNESSES)}")
    allowed = ("mass_per_area", *STIFFNESSES[model], *_LOSS)
    for name in (*(free or ()), *fixed):
        if name not in FITTABLE:
            raise TreadexError(f"belt fit: {name!r} is not a fittable parameter; valid: {', '.join(FITTABLE)}")
        if name not in allowed:
            raise TreadexError(f"belt fit: {name} does not enter the {model}'s frequencies (k_y = 0); "
                               f"valid for the {model}: {', '.join(allowed)}")
    both = sorted(set(free or ()) & set(fixed))
    if both:
        raise TreadexError(f"belt fit: {both[0]} is both free and fixed; give it to one of --free and --fix")
    if free:
        return tuple(dict.fromkeys(free))
    names = [n for n in ("mass_per_area", *STIFFNESSES[model]) if n not in fixed]
    if (mobility or damping) and "loss_factor" not in fixed:
        names.append("loss_factor")
    return tuple(names)


def _to_x(names, values):
    return np.array([v if name == "loss_exponent" else math.log(v) for name, v in zip(names, values)])


def _from_x(names, x):
    return {name: float(v) if name == "loss_exponent" else float(math.exp(v)) for name, v in zip(names, x)}


# --------------------------------------------------------------------------- residuals
class _Problem:
    """The residuals and Jacobian of one fit, in the log-parameters ``names`` (the loss law apart when modal)."""

    def __init__(self, belt, names, modes, mobility, lateral, orders):
        self.base, self.names, self.modes, self.mobility, self.lateral, self.orders = (
            belt, names, modes, mobility, lateral, orders)
        self.n = self.m = None  # the current assignment of every measured mode
        self.evaluations = 0
        self.progress = None  # progress(evaluations), called at each evaluation

    def belt(self, x):
        return dataclasses.replace(self.base, **_from_x(self.names, x))

    def _modal(self, belt):
        stiffness = stiffness_per_area(belt, self.n, self.m)
        fitted = np.sqrt(np.maximum(stiffness, 0) / belt.mass_per_area) / (2 * math.pi)
        return fitted, stiffness

    def residuals(self, x):
        self.evaluations += 1
        if self.progress is not None:
            self.progress(self.evaluations)
        belt = self.belt(x)
        parts = []
        if self.modes is not None:
            fitted, _ = self._modal(belt)
            parts.append(fitted / self.modes.frequency - 1)
        if self.mobility is not None:
            with np.errstate(all="ignore"):
                ratio = drive_point_mobility(belt, self.mobility.frequency, self.lateral, self.orders) \
                    / self.mobility.mobility
            parts += [np.log(np.abs(ratio)), np.angle(ratio)]
        r = np.concatenate(parts)
        return np.where(np.isfinite(r), r, 1e3)

    def jacobian(self, x):
        belt = self.belt(x)
        blocks = []
        if self.modes is not None:
            fitted, stiffness = self._modal(belt)
            basis = dict(zip(STIFFNESSES["plate"], stiffness_basis(belt, self.n, self.m).T))
            scale = fitted / self.modes.frequency
            columns = []
            for name in self.names:
                if name in basis:
                    columns.append(scale * getattr(belt, name) * basis[name] / (2 * stiffness))
                elif name == "mass_per_area":
                    columns.append(-scale / 2)
                else:
                    columns.append(np.zeros_like(scale))
            blocks.append(np.stack(columns, axis=1))
        if self.mobility is not None:
            mobility, gradient = drive_point_mobility_gradient(belt, self.mobility.frequency, self.lateral,
                                                               self.orders, self.names)
            relative = gradient / mobility[:, None]  # ∂ln(Y/Y_measured)/∂x: its real and imaginary parts
            blocks += [relative.real, relative.imag]
        return np.concatenate(blocks, axis=0)


# --------------------------------------------------------------------------- matching
def assign_modes(belt, modes):
    """(n, m) of every measured mode: the labelled as given, the unlabelled matched to the model's modes of ``belt``
    by ``scipy.optimize.linear_sum_assignment`` on |ln(f_model / f_measured)|."""
    n, m = modes.n.copy(), modes.m.copy()
    loose = np.flatnonzero(~modes.labelled)
    if loose.size == 0:
        return n.astype(int), m.astype(int)
    taken = {(int(a), int(b)) for a, b in zip(n[modes.labelled], m[modes.labelled])}
    below = 1.5 * float(modes.frequency.max())
    for _ in range(8):
        cn, cm, cf = candidate_orders(belt, below)
        free = np.array([(int(a), int(b)) not in taken for a, b in zip(cn, cm)], bool)
        cn, cm, cf = cn[free], cm[free], cf[free]
        if cn.size >= loose.size:
            break
        below *= 2
    else:
        raise TreadexError(f"{modes.source}: the model has fewer modes than the {loose.size} unlabelled ones "
                           "below 100 times the highest; label some")
    cost = np.abs(np.log(cf[None, :] / modes.frequency[loose, None]))
    rows, cols = scipy.optimize.linear_sum_assignment(cost)
    n[loose[rows]], m[loose[rows]] = cn[cols], cm[cols]
    return n.astype(int), m.astype(int)


def _unmatched(belt, n, m, top):
    """The model's modes below ``top`` [Hz] that no measured mode is matched to."""
    cn, cm, cf = candidate_orders(belt, top)
    given = set(zip(n.tolist(), m.tolist()))
    return tuple({"n": int(a), "m": int(b), "fitted_hz": float(f)} for a, b, f in zip(cn, cm, cf)
                 if (int(a), int(b)) not in given)


# --------------------------------------------------------------------------- identifiability
def check_identifiable(jacobian, names, modes_n=None, modes_m=None, model="plate", mobility=False):
    """Refuse a fit whose data leave a combination of the free parameters unconstrained (one TreadexError line).

    The columns of the Jacobian in the log-parameters are scaled to unit length; a
    singular value below ``NULL_TOLERANCE`` times the largest is a direction of the
    parameters the data do not see. The parameters with a share in it are named,
    grouped by which cannot be told apart, with the data or ``--fix`` that would
    identify them.
    """
    if not mobility and "mass_per_area" in names:
        raise TreadexError("belt fit: mass_per_area is free, but natural frequencies fix only the stiffnesses over "
                           "the mass (scaling every stiffness and the mass together leaves them unchanged); give "
                           "--belt-mass-kg or --mass-per-area-kg-m2 (or --fix mass_per_area=VALUE), or fit a "
                           "measured mobility too (fit-frf)")
    norms = np.linalg.norm(jacobian, axis=0)
    dead = [name for name, norm in zip(names, norms) if not norm > 0]
    if dead:
        raise TreadexError(f"belt fit: the data do not depend on {_join(dead)}; "
                           f"{_fix_advice(dead)} (or give the data that do)")
    _, singular, vt = np.linalg.svd(jacobian / norms, full_matrices=False)
    null = vt[singular < NULL_TOLERANCE * singular[0]]
    if null.size == 0:
        return
    share = np.abs(null.T @ null)  # the projector on the unseen directions
    involved = [j for j in range(len(names)) if share[j, j] > 1e-6]
    groups, left = [], list(involved)
    while left:
        group = [j for j in left if share[left[0], j] > 1e-6]
        groups.append(group)
        left = [j for j in left if j not in group]
    told = "; ".join(f"{_join(names[j] for j in g)} cannot be told apart" for g in groups)
    fix = [names[j] for g in groups for j in g[1:]]
    if model == "plate" and modes_m is not None and len(set(np.asarray(modes_m).tolist())) == 1:
        why = f"the modes all have m = {int(modes_m[0])}; give modes of other lateral orders"
    elif modes_n is not None and len(set(np.asarray(modes_n).tolist())) < 3:
        why = "the modes span too few circumferential orders n; give modes of more orders"
    else:
        why = "give modes of more orders (n, m)"
    raise TreadexError(f"belt fit: {told}: {why}, or {_fix_advice(fix)}")


def _correlation_warnings(names, correlation):
    lines = []
    for i in range(len(names)):
        for j in range(i + 1, len(names)):
            if abs(correlation[i, j]) > CORRELATION_LIMIT:
                lines.append(f"belt fit: {names[i]} and {names[j]} are correlated ({correlation[i, j]:+.3f}): the "
                             f"data barely tell them apart; give modes of more orders (n, m) or --fix {names[j]}=VALUE")
    return lines


# --------------------------------------------------------------------------- loss law
def _fit_loss(belt, names, modes):
    """The loss law's free parameters from measured loss factors: (values, standard errors, covariance)."""
    y = np.log(modes.loss_factor)
    logf = np.log(modes.frequency / belt.loss_reference_frequency)
    design = []
    if "loss_factor" in names:
        design.append(np.ones_like(y))
    else:
        y = y - math.log(belt.loss_factor)
    if "loss_exponent" in names:
        design.append(logf)
    else:
        y = y - belt.loss_exponent * logf
    a = np.stack(design, axis=1)
    coefficients, *_ = np.linalg.lstsq(a, y, rcond=None)
    dof = y.size - a.shape[1]
    s2 = float(np.sum((y - a @ coefficients) ** 2) / dof) if dof > 0 else math.nan
    covariance = np.linalg.inv(a.T @ a) * s2
    values = dict(zip(names, _from_x(names, coefficients).values()))
    return values, covariance


# --------------------------------------------------------------------------- the fit
def _start(belt, names, modes, n, m):
    """Starting values: the belt's, zeros replaced by the default belt's, stiffnesses by a non-negative linear fit."""
    from ..belt import Belt

    default = Belt()
    start = {name: getattr(belt, name) if getattr(belt, name) > 0 or name == "loss_exponent"
             else getattr(default, name) for name in names}
    stiff = [s for s in STIFFNESSES[belt.model] if s in names]
    if modes is not None and stiff:
        basis = dict(zip(STIFFNESSES["plate"], stiffness_basis(belt, n, m).T))
        target = belt.mass_per_area * (2 * math.pi * modes.frequency) ** 2
        held = sum(getattr(belt, s) * basis[s] for s in STIFFNESSES[belt.model] if s not in names)
        a = np.stack([basis[s] / target for s in stiff], axis=1)
        column = np.linalg.norm(a, axis=0)
        solution, _ = scipy.optimize.nnls(a / column, 1 - held / target)
        for s, value in zip(stiff, solution / column):
            start[s] = max(value, 1e-3 * start[s])
    return start


def fit_belt(belt, modes=None, mobility=None, lateral=0.0, free=None, fixed=None, mobility_cutoff=None,
             progress=None):
    """Fit the belt's parameters to measured natural frequencies, a drive-point mobility, or both.

    Parameters
    ----------
    belt : core.response.belt.Belt
        The starting belt: its model, radius and width (never fitted) and the values of the parameters held.
    modes : ModalData, optional
        Measured natural frequencies (and damping), :func:`~core.response.calibration.data.read_modes`.
    mobility : MobilityData, optional
        A measured drive-point mobility, :func:`~core.response.calibration.data.read_mobility`.
    lateral : float
        The mobility's drive position from the centre line [m].
    free : sequence of str, optional
        The parameters to fit (default: :func:`free_parameters`).
    fixed : dict, optional
        Parameters held at these values (SI), e.g. ``{"mass_per_area": 12.0}`` from a weighed belt.
    mobility_cutoff : float, optional
        Modes summed in the mobility: up to this natural frequency of the starting belt [Hz] (default: 3 times
        the mobility's highest frequency, at least 2 kHz: :func:`~.model.default_mobility_cutoff`). The fit
        sums the fitted belt's own modes up to it (found again after each round), as
        :func:`~.synthetic.synthetic_mobility` does.
    progress : callable, optional
        ``progress(fraction, message)`` at every evaluation of the residuals (a job's ``report``: it may raise to
        stop the fit); the fraction is that of the evaluations allowed.

    Returns
    -------
    BeltFit

    Raises
    ------
    TreadexError
        No data, modes the model does not have, fewer data than free parameters, a fit the data cannot identify
        (:func:`check_identifiable`), or a fit that diverges.

    Warns
    -----
    TreadexWarning
        Two fitted parameters correlated above 0.99.
    """
    if modes is None and mobility is None:
        raise TreadexError("belt fit: give measured modes, a mobility, or both")
    if not (math.isfinite(lateral) and abs(lateral) < belt.width / 2):
        raise TreadexError(f"belt fit: the drive's lateral position must lie inside the belt (|y| < "
                           f"{belt.width / 2 * 1e3:g} mm), got {lateral * 1e3:g} mm")
    if mobility is not None and mobility_cutoff is not None and not (
            float(mobility.frequency.max()) < mobility_cutoff <= MAX_MOBILITY_CUTOFF):
        raise TreadexError(f"belt fit: the mobility's mode cutoff must lie above its highest line "
                           f"({float(mobility.frequency.max()):g} Hz) and at most {MAX_MOBILITY_CUTOFF:g} Hz, got "
                           f"{mobility_cutoff:g} Hz")
    fixed = dict(fixed or {})
    damping = modes is not None and modes.loss_factor is not None
    names = free_parameters(belt.model, free, tuple(fixed), mobility is not None, damping)
    if not names:
        raise TreadexError("belt fit: every parameter is fixed; free one with --free NAME")
    belt = dataclasses.replace(belt, **fixed)
    loss_names = tuple(n for n in names if n in _LOSS) if mobility is None else ()
    fitted_names = tuple(n for n in names if n not in loss_names)
    if loss_names and not damping:
        raise TreadexError(f"belt fit: {_join(loss_names)} free, but neither damping values (a damping_ratio or "
                           f"loss_factor column) nor a mobility are given; {_fix_advice(loss_names)}")
    if modes is not None:
        _check_orders(belt.model, modes)
    data = (modes.count if modes is not None else 0) + (2 * mobility.count if mobility is not None else 0)
    if data < len(fitted_names):
        what = f"{modes.count} modes" if mobility is None else f"{data} data"
        raise TreadexError(f"{modes.source if mobility is None else 'belt fit'}: {what} for {len(fitted_names)} free "
                           f"parameters ({', '.join(fitted_names)}); give at least {len(fitted_names)} or --fix some")
    if damping and "loss_exponent" in loss_names and len(loss_names) > modes.count:
        raise TreadexError(f"{modes.source}: {modes.count} damping values for {len(loss_names)} loss parameters")

    n = m = None
    if modes is not None:
        n, m = assign_modes(belt, modes)
    if fitted_names:
        initial = _start(belt, fitted_names, None, n, m)
        start = _start(belt, fitted_names, modes, n, m)
        if modes is not None and not modes.labelled.all():
            belt_start = dataclasses.replace(belt, **start)
            n, m = assign_modes(belt_start, modes)
            start = _start(belt, fitted_names, modes, n, m)
        orders = None
        if mobility is not None:
            cutoff = mobility_cutoff or default_mobility_cutoff(mobility.frequency)
            orders = mobility_modes(dataclasses.replace(belt, **start), cutoff)
        problem = _Problem(belt, fitted_names, modes, mobility, lateral, orders)
        problem.n, problem.m = n, m
        allowed = (100 * len(fitted_names) + 100) * _MAX_ROUNDS
        if progress is not None:
            problem.progress = lambda count: progress(min(count / allowed, 0.99),
                                                      f"belt fit: {count} evaluations of the residuals")
        # identifiable is a property of the data's orders, not of their values: judged at the design's belt
        reference = _to_x(fitted_names, [initial[k] for k in fitted_names])
        check_identifiable(problem.jacobian(reference), fitted_names, n, m, belt.model, mobility is not None)
        x = _to_x(fitted_names, [start[k] for k in fitted_names])
        span = math.log(1e6)
        lower = np.where([k == "loss_exponent" for k in fitted_names], -1.0, reference - span)
        upper = np.where([k == "loss_exponent" for k in fitted_names], 1.0, reference + span)
        x = np.clip(x, lower + 1e-12, upper - 1e-12)
        rounds = 0
        for rounds in range(1, _MAX_ROUNDS + 1):
            result = scipy.optimize.least_squares(problem.residuals, x, jac=problem.jacobian, bounds=(lower, upper),
                                                  method="trf", x_scale="jac", max_nfev=100 * len(x) + 100)  # per round
            x = result.x
            settled = True
            if modes is not None and not modes.labelled.all():
                again = assign_modes(problem.belt(x), modes)
                settled = np.array_equal(again[0], problem.n) and np.array_equal(again[1], problem.m)
                problem.n, problem.m = again
            if mobility is not None:  # the modes summed are the fitted belt's own up to the cutoff
                again = mobility_modes(problem.belt(x), cutoff)
                same = all(np.array_equal(a, b) for a, b in zip(again, problem.orders))
                settled, problem.orders = settled and same, again
            if settled:
                break
        residual = problem.residuals(x)
        rms = float(np.sqrt(np.mean(residual**2)))
        if result.status <= 0 or not np.all(np.isfinite(x)) or not rms < DIVERGENCE_RMS:
            raise TreadexError(
                f"belt fit: diverged: least_squares (trust-region reflective on the log-parameters "
                f"{', '.join(fitted_names)}, bounds a factor 1e6 about the design's belt) from a non-negative linear "
                f"start, after "
                f"{rounds} matching round(s) and {problem.evaluations} evaluations ends at an RMS residual of "
                f"{100 * rms:.3g} % ({result.message.rstrip('.')}); check the modes' labels and units, or "
                "--fix the parameters known")
        jac = problem.jacobian(x)
        dof = residual.size - x.size
        s2 = float(residual @ residual / dof) if dof > 0 else math.nan
        try:
            covariance = np.linalg.inv(jac.T @ jac) * s2
        except np.linalg.LinAlgError:
            covariance = np.full((x.size, x.size), math.inf)
        condition = float(np.linalg.cond(jac))
        values = _from_x(fitted_names, x)
        evaluations, n, m = problem.evaluations, problem.n, problem.m
    else:
        covariance, condition, values, evaluations = np.zeros((0, 0)), math.nan, {}, 0
    fitted_belt = dataclasses.replace(belt, **values)
    loss_covariance = np.zeros((0, 0))
    if loss_names:
        loss_values, loss_covariance = _fit_loss(fitted_belt, loss_names, modes)
        fitted_belt = dataclasses.replace(fitted_belt, **loss_values)
    order = fitted_names + loss_names
    full = np.zeros((len(order), len(order)))
    full[:len(fitted_names), :len(fitted_names)] = covariance
    full[len(fitted_names):, len(fitted_names):] = loss_covariance
    sd_x = np.sqrt(np.diag(full))
    with np.errstate(invalid="ignore", divide="ignore"):
        correlation = full / np.outer(sd_x, sd_x)
    errors = {name: float(sd if name == "loss_exponent" else getattr(fitted_belt, name) * sd)
              for name, sd in zip(order, sd_x)}
    lines = _correlation_warnings(order, correlation)
    for line in lines:
        warnings.warn(line, TreadexWarning, stacklevel=2)
    return BeltFit(belt=fitted_belt, free=order, fixed=fixed, standard_errors=errors, correlation=correlation,
                   condition_number=condition, sources=tuple(d.source for d in (modes, mobility) if d is not None),
                   evaluations=evaluations, warnings=tuple(lines), drive_lateral=float(lateral),
                   **_modal_report(fitted_belt, modes, (n, m)),
                   **_mobility_report(fitted_belt, mobility, lateral, mobility_cutoff))


def _check_orders(model, modes):
    labelled = modes.labelled
    if model == "ring" and np.any(modes.m[labelled] != 0):
        row = int(np.flatnonzero(labelled & (modes.m != 0))[0]) + 1
        raise TreadexError(f"{modes.source}: row {row} has m = {modes.m[row - 1]:g}; the ring's modes have m = 0 "
                           "(use --belt plate for lateral orders)")
    if model == "plate" and np.any(modes.m[labelled] == 0):
        row = int(np.flatnonzero(labelled & (modes.m == 0))[0]) + 1
        raise TreadexError(f"{modes.source}: row {row} has m = 0; the plate's lateral orders start at m = 1 "
                           "(use --belt ring for the laterally uniform modes)")


def _modal_report(belt, modes, labels):
    if modes is None:
        return {"modes": (), "rms_relative_error": None, "unmatched": ()}
    n, m = labels
    fitted = np.sqrt(stiffness_per_area(belt, n, m) / belt.mass_per_area) / (2 * math.pi)
    error = fitted / modes.frequency - 1
    rows = tuple({"n": int(a), "m": int(b), "labelled": bool(lab), "measured_hz": float(fm), "fitted_hz": float(ff),
                  "relative_error": float(e)}
                 for a, b, lab, fm, ff, e in zip(n, m, modes.labelled, modes.frequency, fitted, error))
    return {"modes": rows, "rms_relative_error": float(np.sqrt(np.mean(error**2))),
            "unmatched": _unmatched(belt, n, m, float(modes.frequency.max()))}


def mobility_bands(frequency, measured, fitted):
    """1/3-octave band levels of two mobilities on the same lines: (centre_hz, measured_db, fitted_db) per band
    holding a line, dB re 1 m s⁻¹ N⁻¹ of the lines' mean square."""
    exact, lower, upper = third_octave_edges(NOMINAL_THIRD_OCTAVE_CENTRES)
    rows = []
    for centre, lo, hi in zip(NOMINAL_THIRD_OCTAVE_CENTRES, lower, upper):
        inside = (frequency >= lo) & (frequency < hi)
        if inside.any():
            rows.append({"centre_hz": float(centre),
                         "measured_db": float(10 * np.log10(np.mean(np.abs(measured[inside]) ** 2))),
                         "fitted_db": float(10 * np.log10(np.mean(np.abs(fitted[inside]) ** 2)))})
    return tuple(rows)


def _mobility_report(belt, mobility, lateral, cutoff):
    if mobility is None:
        return {"mobility_bands": (), "mobility_rms_error_db": None}
    orders = mobility_modes(belt, cutoff or default_mobility_cutoff(mobility.frequency))
    fitted = drive_point_mobility(belt, mobility.frequency, lateral, orders)
    error = 20 * np.log10(np.abs(fitted / mobility.mobility))
    return {"mobility_bands": mobility_bands(mobility.frequency, mobility.mobility, fitted),
            "mobility_rms_error_db": float(np.sqrt(np.mean(error**2)))}


__all__ = ["BeltFit", "CORRELATION_LIMIT", "SYMBOLS", "assign_modes", "check_identifiable", "fit_belt",
           "free_parameters", "mobility_bands"]
