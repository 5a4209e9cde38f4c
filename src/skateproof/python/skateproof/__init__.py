"""skateproof from Python: the verification suite for Morin & Samson, "Feedback control of a
motorized skateboard" (IEEE TAC 2018), as a module (docs/python.md).

Every function calls the same library code as the ``skateproof`` program: the same readers
(so the same error messages), the same drivers and the same JSON producers. An input is a path
to the TOML file the program reads (``docs/formats.md``), or a dict with the same keys; a dict is
written as TOML text and read by the same validator, and its messages name it ``<params dict>``
(``<scenario dict>``, ...). Relative paths inside a dict are relative to the current directory.

Errors: bad input raises :class:`InputError` (the program's exit 2, one line
``FILE: KEY: problem``); a violated or undecided verdict is a result, not an exception; an
internal error raises ``RuntimeError``. Long calls release the GIL, take ``progress(done,
total)`` where the library reports progress (certify's cases, table's sets, map's cells,
montecarlo's runs, check's files; called on the calling thread) and stop on Ctrl-C: :class:`Interrupted` (a
``KeyboardInterrupt``) then carries what is done in ``.result``, as the program keeps it.

numpy is needed by the functions that return arrays (table, map, simulate, montecarlo) and is
imported by them: certify, bounds, check, verify_certificate and control work without it.
"""

import collections as _collections
import json as _json
import math as _math
import os as _os
import shutil as _shutil
import tempfile as _tempfile

from . import _core
from ._core import InputError

__all__ = [
    "InputError", "Interrupted", "CertifyResult", "BoundsResult", "Trajectory", "certify",
    "verify_certificate", "check", "bounds", "table", "map", "simulate", "control",
    "montecarlo", "MonteCarloResult", "EXIT_CODES",
]

#: The program's exit codes (DESIGN.md), as the results' ``exit_code`` gives them.
EXIT_CODES = {0: "success (certified, verified, ok)", 1: "a checked property is violated",
              2: "bad input or usage", 3: "undecided or incomplete", 4: "internal error"}


def _numpy():
    import numpy
    return numpy


def _input_error_part(i):
    def get(self):
        parts = str(self.args[0] if self.args else "").split(": ", 2)
        return parts[i] if len(parts) == 3 else (parts[-1] if i == 2 else None)
    return property(get)


InputError.__doc__ = ("Bad input: str(e) is the program's one line 'FILE: KEY: problem' "
                      "(exit 2); e.file, e.key and e.problem are its parts.")
InputError.file = _input_error_part(0)
InputError.key = _input_error_part(1)
InputError.problem = _input_error_part(2)


class Interrupted(KeyboardInterrupt):
    """Ctrl-C stopped a long call; ``.result`` holds what is done (the rows certified, the cells
    classified, the runs finished, the trajectory so far), as the program writes it."""

    def __init__(self, what, result):
        super().__init__(what)
        self.result = result


# --- inputs ----------------------------------------------------------------------------------

def _toml_key(k):
    return _json.dumps(k, ensure_ascii=False)


def _toml_value(v, name, key):
    if type(v).__module__ == "numpy" and hasattr(v, "tolist"):
        v = v.tolist()  # a numpy scalar or array: the Python values
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):  # numpy's float64 too; repr is the shortest exact decimal
        return repr(float(v)) if _math.isfinite(v) else ("nan" if v != v else
                                                          ("inf" if v > 0 else "-inf"))
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return _json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x, name, f"{key}[{i}]") for i, x in enumerate(v)) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_toml_key(_str_key(k, name, key))} = "
                               f"{_toml_value(x, name, _join(key, k))}"
                               for k, x in v.items()) + "}"
    raise InputError(f"{name}: {key}: a Python {type(v).__name__} has no TOML form "
                     "(bool, int, float, str, list or dict)")


def _join(prefix, k):
    return f"{prefix}.{k}" if prefix else str(k)


def _str_key(k, name, prefix):
    if not isinstance(k, str):
        raise InputError(f"{name}: {_join(prefix, repr(k))}: keys must be strings")
    return k


def toml_text(d, name="<dict>"):
    """The TOML text of a dict, as the module feeds it to the program's readers (each value
    exact: floats as their shortest round-trip decimal)."""
    return "".join(f"{_toml_key(_str_key(k, name, ''))} = {_toml_value(v, name, k)}\n"
                   for k, v in d.items())


def _source(x, kind):
    """(text, name): (None, path) for a path, (TOML text, '<kind dict>') for a dict."""
    if isinstance(x, dict):
        name = f"<{kind} dict>"
        return toml_text(x, name), name
    if isinstance(x, (str, _os.PathLike)):
        return None, _os.fspath(x)
    raise TypeError(f"{kind}: expected a path to a TOML file or a dict, got {type(x).__name__}")


# --- certify -----------------------------------------------------------------------------------

_CODES = {"certified": 0, "violated": 1, "undecided": 3}


class CertifyResult:
    """The result of :func:`certify`: ``verdict`` ('certified', 'violated' or 'undecided'),
    ``exit_code`` (0, 1, 3 as the program's), and every key of ``certify --json`` as an
    attribute (``det_Hg``, ``det_Hxi``, ``suprema``, ``cases``, ...). ``to_dict()`` is that
    JSON object, key for key and bit for bit (null is None)."""

    def __init__(self, d, code):
        self._d = d
        self.exit_code = code

    def to_dict(self):
        """The object ``skateproof certify --json`` prints, as a fresh dict."""
        return _json.loads(_json.dumps(self._d))

    def __getattr__(self, k):
        try:
            return self.__dict__["_d"][k]
        except KeyError:
            raise AttributeError(k) from None

    @property
    def margin(self):
        """The proven lower bound of min |det H_g_bar| over the domain (0 unless certified)."""
        return self._d["det_Hg"]["min_abs_lower"] if self.verdict == "certified" else 0.0

    def __repr__(self):
        return (f"CertifyResult(verdict={self.verdict!r}, min_abs_lower="
                f"{self._d['det_Hg']['min_abs_lower']!r}, params={self.params!r})")


def certify(params, tolerance=0.01, threads=None, constants=True, *, max_boxes=5_000_000,
            max_seconds=120.0, form="best", progress=None):
    """Hypotheses 1-2 of Prop. 4.1 for a parameter set, as ``skateproof certify --json``.

    params: a parameter file (TOML, docs/formats.md#parameter-set) or a dict with its keys.
    tolerance: wanted relative gap (U - L)/U of min |det H_g_bar| (default 0.01, in [1e-9, 1]).
    threads: worker threads (None or 0: all cores). constants: also the Appendix suprema over
    the certified domain (``suprema``: eps_f, eps_h, sup ||H_g_bar^-1||, sup ||d f_g/d eta_bar||)
    and max |det| (default True).
    max_boxes: box budget per case (5e6); max_seconds: wall-time budget per case (120 s);
    form: 'natural', 'mean-value', 'best' (default) or 'taylor2'. progress(done, total): cases.

    What is proven, when the verdict is 'certified': |det H_g_bar(alpha, eta_bar)| >=
    det_Hg['min_abs_lower'] (a unitless bound, rounded down) for every alpha in T^2, every
    eta_bar of [domain] eta_bar, and every (mu, sign) case, by interval branch and bound with
    directed rounding; det H_xi(beta) lies in [det_Hxi['value_lower'], ['value_upper']] for all
    beta. 'violated': a witness, two proven points where det H_g_bar has opposite signs.
    Returns a :class:`CertifyResult`; Ctrl-C raises KeyboardInterrupt at once (the library's
    certify cannot be cancelled; its thread finishes on its own).
    """
    text, name = _source(params, "params")
    d, code = _core.certify(text, name, float(tolerance), int(max_boxes), float(max_seconds),
                            threads, bool(constants), form, progress)
    return CertifyResult(d, code)


# --- verify-certificate, check, bounds ---------------------------------------------------------

def verify_certificate(path, params=None, reference=None, threads=None):
    """The independent checker (CGAL + Arb, a second transcription), as ``skateproof
    verify-certificate FILE [--params PARAMS] [--reference BOUNDS]``.

    path: the certificate (docs/certificate.md). params: a parameter file whose values must be
    the certificate's, bit for bit. reference: a bounds reference (data/bounds/*.toml) that the
    Appendix records' question must equal, bit for bit. Both are paths: the checker reads the
    files itself, with its own reader. threads: None or 0 all cores. Returns a dict: ``valid`` (bool), ``exit_code`` (0 valid, 1 invalid, 2
    unreadable), ``reason`` (the first failure, '' when valid), ``cases``, ``boxes``,
    ``evaluations``, ``bisected_boxes``, ``L`` (the re-verified min |det H_g_bar|, a proven lower
    bound), ``constants`` (per record kind: count and largest proven upper bound), ``note``;
    with Appendix records, ``question`` (the class and gains they answer), ``reference_bound``
    and ``limsups`` (the regime and limsups the checker recomputes: ``proven`` means kappa
    |eps5| < 1 is proven; the limsups are upper bounds, |z_g| and |g~| only when proven).
    An invalid or unreadable certificate is a result (``valid`` False), not an exception.
    """
    for what, v in (("params", params), ("reference", reference)):
        if v is not None and not isinstance(v, (str, _os.PathLike)):
            raise TypeError(f"{what}: the checker reads the file itself: give its path")
    return _core.verify_certificate(_os.fspath(path), "" if params is None else
                                    _os.fspath(params), "" if reference is None else
                                    _os.fspath(reference), threads)


def check(paths, certificates=None, certify=False, reference=None, progress=None):
    """The CI gate, as ``skateproof check PATHS... [--certificates DIR] [--certify]
    [--reference BOUNDS]``.

    paths: parameter files (a path or a list of paths; the gate is about files and their
    committed certificates ``<stem>.cert``). certificates: the folder of the certificates
    (None: proofs/certificates beside data/params). certify: ignore the certificates.
    reference: the bounds reference of the regime gate of sets with [gate] appendix = "proven"
    (None: their [gate] reference).
    progress(done, total): files. Returns a dict: ``exit_code`` (the program's: 2 bad input
    first, then 1, then 3) and ``outcomes``, one dict per file: ``file``, ``code`` (0 pass, 1
    fail, 2 bad input, 3 undecided), ``message`` (the program's line), ``seconds``,
    ``kappa_eps5_upper`` (the regime gate's proven bound of kappa |eps5|, or None). Ctrl-C stops
    after the file in hand: Interrupted.result holds the outcomes so far (exit_code 3 unless
    one says more).
    """
    if isinstance(paths, (str, _os.PathLike)):
        paths = [paths]
    paths = [_os.fspath(p) for p in paths]
    outs = []
    try:
        for i, p in enumerate(paths):
            outs.append(_core.check_one(p, "" if certificates is None else
                                        _os.fspath(certificates), bool(certify),
                                        "" if reference is None else _os.fspath(reference)))
            if progress is not None:
                progress(i + 1, len(paths))
    except KeyboardInterrupt as e:
        res = {"exit_code": _gate_code(outs) or 3, "outcomes": outs}
        raise Interrupted(f"check: interrupted after {len(outs)} of {len(paths)} files",
                          res) from e
    return {"exit_code": _gate_code(outs), "outcomes": outs}


def _gate_code(outs):
    codes = {o["code"] for o in outs}
    for c in (2, 1, 3):
        if c in codes:
            return c
    return 0


class BoundsResult:
    """The result of :func:`bounds`: ``hypothesis1`` (certify's verdict without constants);
    when 'certified', ``to_dict()`` is the object of ``skateproof bounds --json`` (``regime``,
    ``reason``, ``kappa``, ``limsup``, the suprema, ...), and its keys are attributes; else
    ``to_dict()`` is None and ``exit_code`` is certify's (1 violated, 3 undecided)."""

    def __init__(self, verdict, d, code):
        self.hypothesis1 = verdict
        self._d = d
        self.exit_code = code

    def to_dict(self):
        return None if self._d is None else _json.loads(_json.dumps(self._d))

    def __getattr__(self, k):
        d = self.__dict__.get("_d")
        if d is None or k not in d:
            raise AttributeError(k)
        return d[k]

    def __repr__(self):
        reg = None if self._d is None else self._d.get("regime")
        return f"BoundsResult(hypothesis1={self.hypothesis1!r}, regime={reg!r})"


def bounds(params, reference, *, max_boxes=400_000, threads=None):
    """The Appendix's constants with sharp bounds, as ``skateproof bounds PARAMS --reference
    BOUNDS --json``.

    params: parameter set (path or dict); reference: the bounds file (reference class and step-1
    gains, data/bounds/*.toml; path or dict). max_boxes: box budget per case and supremum
    (400000, never seconds: reproducible). What is proven: every supremum's ``upper`` is a
    rigorous upper bound (rounded up) over (alpha, eta_bar) and the cases; ``regime`` 'proven'
    means kappa |eps5| < 1 is proven, and then the limsups of |x4~|, |x5~| (m^-1, m/s), |z_g|
    and |g~| (m, rad) are upper bounds. Returns a :class:`BoundsResult`. Ctrl-C raises
    KeyboardInterrupt at once.
    """
    pt, pn = _source(params, "params")
    rt, rn = _source(reference, "bounds")
    verdict, d, code = _core.bounds(pt, pn, rt, rn, int(max_boxes), threads)
    return BoundsResult(verdict, d, code)


# --- table and map -----------------------------------------------------------------------------

#: The columns of :func:`table`'s array: those of the table CSV (docs/formats-outputs.md#table)
#: and the set's ``source``. L (lower bound) and U, max_abs_det (upper bounds) of |det H_g_bar|
#: are the exact proven doubles; the CSV prints them rounded outward to 9 digits; NaN where the
#: CSV cell is empty.
_TABLE_FIELDS = ([
    ("eps1", "f8"), ("eps2", "f8"), ("eps3", "f8"), ("eps4", "f8"), ("eps5", "f8"),
    ("eps6", "f8"), ("mu", "i4"), ("sign_switch", "?"), ("eta_lo", "f8"), ("eta_hi", "f8"),
    ("condition_38", "?"), ("verdict", "U11"), ("L", "f8"), ("U", "f8"), ("max_abs_det", "f8"),
    ("boxes", "u8"), ("source", "O")])


def table(grid, *, tolerance=0.01, max_boxes=200_000, constants=False, threads=None,
          progress=None):
    """Certified bounds of |det H_g_bar| over a parameter grid, as ``skateproof table GRID``.

    grid: a grid file (docs/formats.md#grid; path or dict). tolerance: wanted gap (U - L)/U
    per case (0.01); max_boxes: box budget per case (200000; no time budget, so the rows do not
    depend on timing or threads); constants: also prove max |det| (about 2 s per set).
    progress(done, total): sets. Returns a numpy structured array of :data:`TABLE_DTYPE`, one
    row per set, in the CSV's order. Per row: 'certified' proves |det H_g_bar| >= L on
    T^2 x [eta_lo, eta_hi] for both signs when sign_switch. Ctrl-C stops after the sets in
    hand: Interrupted.result holds every row, those not certified with verdict 'interrupted'.
    """
    text, name = _source(grid, "grid")
    rows, interrupted = _core.table(text, name, float(tolerance), int(max_boxes),
                                    bool(constants), threads, progress)
    a = _numpy().array(rows, dtype=__getattr__("TABLE_DTYPE"))
    if interrupted:
        raise Interrupted("table: interrupted; the rows not certified are 'interrupted'", a)
    return a


#: The columns of :func:`map`'s array: those of the map CSV (docs/formats-outputs.md#map), then
#: how the status was proven. margin_N and det_lower (lower bounds) are the exact doubles the
#: CSV prints rounded down to 9 digits; NaN (sign: 0) where the CSV cell is empty.
_MAP_FIELDS = ([
    ("x_lo", "f8"), ("x_hi", "f8"), ("y_lo", "f8"), ("y_hi", "f8"), ("status", "U14"),
    ("depth", "i4"), ("sign", "i4"), ("margin_N", "f8"), ("det_lower", "f8"), ("boxes", "u8"),
    ("a1_pos", "f8"), ("a2_pos", "f8"), ("a1_neg", "f8"), ("a2_neg", "f8"),
    ("by_theorem", "?"), ("bnb_decided", "?")])


_LAZY = {}


def __getattr__(name):
    """TABLE_DTYPE, MAP_DTYPE, PHASE_DTYPE, RUNS_DTYPE and MapArray, made when first used (they
    need numpy)."""
    if name not in _LAZY:
        fields = {"TABLE_DTYPE": _TABLE_FIELDS, "MAP_DTYPE": _MAP_FIELDS,
                  "PHASE_DTYPE": _PHASE_FIELDS, "RUNS_DTYPE": _RUNS_FIELDS}
        np = _numpy()
        if name in fields:
            _LAZY[name] = np.dtype(fields[name])
        elif name == "MapArray":
            class MapArray(np.ndarray):
                """A structured array of MAP_DTYPE with the slice in ``.info`` (axis names and
                ranges, fixed eps, mu, eta_bar range, depths, counts)."""

                def __array_finalize__(self, obj):
                    self.info = getattr(obj, "info", None)
            MapArray.__qualname__, MapArray.__module__ = "MapArray", __name__
            _LAZY[name] = MapArray
        else:
            raise AttributeError(f"module 'skateproof' has no attribute {name!r}")
    return _LAZY[name]


def map(slice, *, threads=None, progress=None):  # noqa: A001 (the program's name)
    """A certified paving of a 2-D slice of parameter space, as ``skateproof map SLICE``.

    slice: a slice file (docs/formats.md#slice; path or dict). progress(done, total): cells of
    the current depth. Returns a :class:`MapArray`, one row per cell of the paving sorted by
    (x_lo, y_lo). status is proven for every parameter of the cell: 'transverse' (det H_g_bar
    != 0 on T^2 for every eta_bar, mu and sign; |det| >= det_lower), 'not_transverse' (two
    alpha with opposite proven signs of N for every parameter), or 'undecided'. Ctrl-C stops
    the refinement after the cells in hand: Interrupted.result holds the paving, the cells not
    classified 'undecided' with 0 boxes.
    """
    text, name = _source(slice, "slice")
    cells, info, interrupted = _core.map(text, name, threads, progress)
    a = _numpy().array(cells, dtype=__getattr__("MAP_DTYPE")).view(__getattr__("MapArray"))
    a.info = info
    if interrupted:
        raise Interrupted("map: interrupted; the cells not classified are undecided", a)
    return a


# --- simulate and control ----------------------------------------------------------------------

#: Units of the trajectory's columns (docs/simulate-csv.md); '' for a pure number.
UNITS = {
    "t": "s", "side": "", "x": "m", "y": "m", "theta": "rad", "eta": "1/m", "v_x": "m/s",
    "psibar_dot": "m^2/s", "psibar": "m^2", "x_r": "m", "y_r": "m", "theta_r": "rad",
    "alpha1": "rad", "alpha2": "rad", "beta": "rad", "eta_bar": "1/m", "eta_bar_dot": "1/(m s)",
    "theta_bar": "rad", "phi": "rad", "psi": "rad", "psi_dot": "rad/s", "gt1": "m", "gt2": "m",
    "gt3": "rad", "zg1": "m", "zg2": "m", "zg3": "rad", "zxi1": "", "zxi2": "", "zxi3": "",
    "x4_star": "1/m", "x5_star": "m/s", "x6_star": "m^2/s", "alpha1_dot": "rad/s",
    "alpha2_dot": "rad/s", "u1": "1/(m s)", "u2": "m^2/s^2", "beta_dot": "rad/s",
    "tau_psi": "N m", "phi_dot": "rad/s", "sat_gain": "", "eps1": "", "mu": ""}

STATE_COLUMNS = ("x", "y", "theta", "eta", "v_x", "psibar_dot", "psibar", "x_r", "y_r",
                 "theta_r", "alpha1", "alpha2", "beta", "eta_bar", "eta_bar_dot", "theta_bar")
CONTROL_COLUMNS = ("alpha1_dot", "alpha2_dot", "u1", "u2", "beta_dot", "tau_psi", "phi_dot",
                   "sat_gain")
_PHASE_FIELDS = ([("t0", "f8"), ("t1", "f8"), ("max_g12", "f8"), ("max_g3", "f8"),
                         ("end_g12", "f8"), ("end_g3", "f8")])


class Trajectory:
    """A closed-loop run of :func:`simulate`. Arrays view the run's samples in place (no copy):

    ``data``: structured array, one field per column of timeseries.csv, same names and order
    (units: :data:`UNITS`); ``t`` (s); ``side``: 0 an ordinary sample, -1 / +1 the left / right
    limit at a jump of the chart or of the (eps1, eps3, mu) mode (two rows at the same t, as in
    the CSV); ``state``: (n, 16) float array, columns :data:`STATE_COLUMNS` (model-(10)
    coordinates, then the controller's states); ``controls``: a view of the fields
    :data:`CONTROL_COLUMNS`; ``column(name)`` one column. ``phases``: the summary's table
    (per reference piece [t0, t1): max and end of |g~12| in m and |g~3| in rad); ``summary``:
    the program's printout; ``csv``: timeseries.csv's text; ``stats``; ``write_plots(dir)``:
    the program's figures (gnuplot) and CSV.
    """

    def __init__(self, core):
        self._core = core
        self.data = core.data
        self.t = self.data["t"]
        self.side = self.data["side"]
        n = len(self.data)
        off = self.data.dtype.fields["x"][1]
        np = _numpy()
        self.state = np.ndarray((n, 16), dtype="f8", buffer=self.data, offset=off,
                                strides=(self.data.dtype.itemsize, 8)) if n else \
            np.zeros((0, 16))
        self.controls = self.data[list(CONTROL_COLUMNS)]
        self.phases = np.array(core.phases, dtype=__getattr__("PHASE_DTYPE"))
        self.units = UNITS
        self.state_columns = STATE_COLUMNS
        self.control_columns = CONTROL_COLUMNS

    def column(self, name):
        """One column of timeseries.csv by name (a view)."""
        return self.data[name]

    def __getattr__(self, k):
        return getattr(self.__dict__["_core"], k)

    def __len__(self):
        return len(self.data)

    def __repr__(self):
        return (f"Trajectory({self._core.source!r}, {len(self)} samples, t in "
                f"[{self.t[0] if len(self) else 0}, {self._core.t_final}])")


def simulate(scenario, t_end=None):
    """The closed loop of Sec. V, as ``skateproof simulate SCENARIO [--t-end T]``.

    scenario: a scenario file (docs/formats.md#scenario; path or dict; the files it names are
    relative to its folder, or to the current directory for a dict). t_end: end time in s
    (default the scenario's; at most the chart's last t1). Nothing is proven: a numerical
    integration (Dormand-Prince with restarts at breakpoints, mode switches and saturation
    events) at the scenario's tolerances. Returns a :class:`Trajectory`. A trajectory that is
    not finite or stopped by the step budget is still returned (``stats['stopped']``). Ctrl-C
    stops the integration: Interrupted.result is the trajectory so far.
    """
    text, name = _source(scenario, "scenario")
    core, interrupted = _core.simulate(text, name, None if t_end is None else float(t_end))
    tr = Trajectory(core)
    if interrupted:
        raise Interrupted(f"simulate: interrupted at t = {core.t_final} s", tr)
    return tr


def control(scenario, state):
    """The controller at one closed-loop state, as ``skateproof control SCENARIO --state
    STATE.json``: a dict equal to that JSON (non-finite values None).

    scenario: path or dict. state: a state file (JSON, docs/formats.md#control-state) or a dict
    with its keys (t in s; x: x1..x7 of model (10); g_r; alpha (rad); beta (rad); eta_bar
    (1/m); eta_bar_dot; theta_bar (rad)). Nothing is proven: the formulas in doubles.
    """
    text, name = _source(scenario, "scenario")
    if isinstance(state, dict):
        s_name, s_text = "<state dict>", _json.dumps(state)
    else:
        s_name = _os.fspath(state)
        with open(s_name, "rb") as f:
            raw = f.read(64 * 1024 + 1)
        s_text = raw.decode("utf-8", errors="replace")
        if len(raw) > 64 * 1024:
            raise InputError(f"{s_name}: (file): larger than 65536 bytes")
    return _core.control(text, name, s_text, s_name)


# --- montecarlo --------------------------------------------------------------------------------

QUANTITIES = ("x4_tilde", "x5_tilde", "z_g", "g_tilde")
class MonteCarloResult(_collections.namedtuple("MonteCarloResult", "summary runs exit_code")):
    """(summary, runs, exit_code) of :func:`montecarlo`."""


_RUNS_FIELDS = ([
    ("index", "i8"), ("seed", "u8"), ("status", "U10"), ("observed", "f8", (4,)),
    ("window_ratio", "f8", (4,)), ("window_violations", "u4"), ("z_g_t1", "f8"),
    ("z_xi_t1", "f8"), ("steps", "i8"), ("t_reached", "f8"), ("kinds", "O"),
    ("referee_levels", "i4"), ("referee_steps", "i8"), ("referee_status", "U10"),
    ("verdict", "U1", (4,)), ("referee_ratio", "f8", (4,)), ("referee_error", "f8", (4,))])


def montecarlo(campaign, runs=None, out=None, *, threads=None, resume=False, progress=None):
    """A Monte-Carlo campaign against the Appendix bounds, as ``skateproof montecarlo CAMPAIGN
    [--out OUT] [--resume]``.

    campaign: a campaign file (docs/formats.md#campaign; path or dict). runs: override the
    campaign's run count. out: the output folder (runs.rec, runs.csv, summary.json,
    histograms, as the program writes them); None: a temporary folder, removed afterwards.
    Each run is seeded from the campaign seed and its index: results do not depend on threads.
    Returns a :class:`MonteCarloResult` (summary, runs, exit_code): ``summary`` the dict of
    summary.json; ``exit_code`` the program's (1 a claimed bound violated, 3 runs missing or
    stopped, else 0); ``runs`` a structured array (:data:`RUNS_DTYPE`, runs.csv's columns; those of ``observed``,
    ``window_ratio``, ``verdict`` (runs.csv's one-letter codes), ``referee_ratio`` and
    ``referee_error`` in the
    order of :data:`QUANTITIES`: |x4~| 1/m, |x5~| m/s, |z_g| m, |g~| m). A bound is proven only
    when the summary's regime says so. Ctrl-C keeps the finished runs: Interrupted.result is
    the MonteCarloResult of them, and with ``out`` the same call with resume=True continues.
    """
    text, name = _source(campaign, "campaign")
    tmp = None
    if out is None:
        tmp = _tempfile.mkdtemp(prefix="skateproof-mc-")
    try:
        summary, recs, interrupted, code = _core.montecarlo(
            text, name, runs, tmp if out is None else _os.fspath(out), out is not None,
            threads, bool(resume), progress)
    finally:
        if tmp is not None:
            _shutil.rmtree(tmp, ignore_errors=True)
    res = MonteCarloResult(summary, _numpy().array(recs, dtype=__getattr__("RUNS_DTYPE")), code)
    if interrupted:
        raise Interrupted(f"montecarlo: interrupted after {len(res.runs)} runs", res)
    return res
