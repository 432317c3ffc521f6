"""olesim from Python: the pantograph - overhead contact line simulator's library (libolesim.so)
through ctypes, no compiled extension (docs/python.md).

    import olesim
    r = olesim.run("models/en50318_2002.yaml", speed_kmh=250, integrator="newmark",
                   set={"simulation.rtol": 1e-5})
    r.pantographs[0]["std_N"]          # the keys of summary.json
    r.x_m, r.force_N, r.force_filtered_N   # numpy arrays, pantograph 0's

A run is made as `olesim run` makes it (the same options, the same numbers to the last digit);
`olesim.validate()` runs the EN 50318 validation cases as `olesim validate` does.
"""
import ctypes
import glob
import json
import os

import numpy as np

from . import _lib
from ._lib import Error, InputError, NumericalError, OutputError

__all__ = ["Model", "Run", "Case", "run", "validate", "cases", "datadir", "Error", "InputError",
           "NumericalError", "OutputError", "EVENT_KINDS", "__version__"]

__version__ = "0.1.0"
_libversion = _lib.lib.ole_version().decode()
if _libversion != __version__:
    raise ImportError("olesim %s: the library found is version %s" % (__version__, _libversion))

EVENT_KINDS = ("dropper_slack", "dropper_taut", "contact_loss", "contact_restore")   # events[:, 2]


def _yaml(v):
    """A value as the YAML text of a --set KEY=VALUE."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_yaml(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join("%s: %s" % (k, _yaml(x)) for k, x in v.items()) + "}"
    if isinstance(v, (float, np.floating)):
        return repr(float(v))            # the shortest text that reads back as the same double
    return str(v)


def _sets(set):
    if set is None:
        return []
    if isinstance(set, dict):
        return ["%s=%s" % (k, _yaml(v)) for k, v in set.items()]
    return [str(s) for s in set]         # "KEY=VALUE" strings, as the command line's


def _opt(v):
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, (list, tuple, np.ndarray)):
        return ",".join(_opt(x) for x in v)
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    return str(v)


def _options(opts):
    """run options (olesim.h, ole_hrun_new) as "KEY=VALUE"; None values left out"""
    return ["%s=%s" % (k, _opt(v)) for k, v in opts.items() if v is not None]


class Model:
    """A model file read, its keys set (`set`: {KEY: VALUE} or ["KEY=VALUE", ...], in order, as
    --set), its first `pantographs` pantographs (0: all), compiled with its static equilibrium.
    `info`: name, path, speed_kmh, integrator, window_m, pantographs, spans, unknowns, line_m,
    wave_speed_m_s, mast_x_m, dropper_x_m."""

    def __init__(self, path, set=None, pantographs=0):
        sv, n = _lib.strings(_sets(set))
        self._h = _lib.opened(_lib.lib.ole_hmodel_open, os.fspath(path).encode(), sv, n, int(pantographs))
        self.info = json.loads(_lib.lib.ole_hmodel_info(self._h).decode())
        self.path = self.info["path"]
        self.name = self.info["name"]

    def run(self, **opts):
        """A run: speed_kmh, integrator ("ida", "newmark", "cvode"), reduction ("none", "modal", "cms"),
        modes, fmax_hz, static_correction_m, modal_static, modes_cache (a folder; default none),
        modes_cache_max ("4G"), rtol, atol_m, all_forces, allow_short_window, snapshots ([x, ...]);
        each as olesim run's option of that meaning; unset: the model's value."""
        sv, n = _lib.strings(_options(opts))
        return Run(_lib.opened(_lib.lib.ole_hrun_new, self._h, sv, n), self)

    def close(self):
        if getattr(self, "_h", None):
            _lib.lib.ole_hmodel_free(self._h)
            self._h = None

    __del__ = close

    def __repr__(self):
        return "olesim.Model(%r: %d spans, %d unknowns)" % (self.path, self.info["spans"], self.info["unknowns"])


class Run:
    """A run and its post-processing, as `olesim run` makes them.

    summary: summary.json as a dict; pantographs: its list (summary["pantographs"][p]["std_N"]);
    t_s, x_m, force_N, force_filtered_N, head_m, head_filtered_m, wire_m: pantograph 0's records
    (numpy arrays, one value per output sample; series(name) has every pantograph's);
    uplift_m (masts x samples), mast_x_m, dropper_N (droppers x samples), dropper_x_m, support_N,
    arm_N; events (events x 4: t_s, x_m, kind (EVENT_KINDS), index)."""

    _PANTO = ("x_m", "force_N", "force_filtered_N", "head_m", "head_filtered_m", "wire_m")
    _WHOLE = ("t_s", "uplift_m", "dropper_N", "support_N", "arm_N", "events")
    _ROW = ("mast_x_m", "dropper_x_m")

    def __init__(self, handle, owner=None):
        self._h = handle
        self._owner = owner                # the model handle this run reads: kept alive with it
        self.summary = json.loads(_lib.lib.ole_hrun_summary(handle).decode())
        self.pantographs = self.summary["pantographs"]
        v = _lib.lib.ole_hrun_verdict(handle)
        self.verdict = json.loads(v.decode()) if v else None
        self._cache = {}

    def series(self, name):
        """A recorded quantity as a 2-D numpy array (a copy): rows x samples (names: olesim.h, ole_hrun_array)."""
        if name not in self._cache:
            rows, cols = ctypes.c_int(), ctypes.c_long()
            p = _lib.lib.ole_hrun_array(self._h, name.encode(), ctypes.byref(rows), ctypes.byref(cols))
            if not p:
                raise KeyError("%s: no such record (%s)" % (name, _lib.lib.ole_hrun_arrays().decode()))
            n = rows.value * cols.value
            a = np.ctypeslib.as_array(p, shape=(n,)).copy() if n else np.zeros(0)
            self._cache[name] = a.reshape(rows.value, cols.value)
        return self._cache[name]

    def __getattr__(self, name):
        if name in Run._PANTO:
            return self.series(name)[0]
        if name in Run._WHOLE:
            a = self.series(name)
            return a[0] if name == "t_s" else a
        if name in Run._ROW:
            return self.series(name)[0]
        raise AttributeError(name)

    def write(self, folder):
        """The run's output folder as `olesim run` writes it, without the plots."""
        _lib.call(_lib.lib.ole_hrun_write, self._h, os.fspath(folder).encode())

    def close(self):
        if getattr(self, "_h", None):
            _lib.lib.ole_hrun_free(self._h)
            self._h = None

    __del__ = close

    def __repr__(self):
        s = self.pantographs[0]
        return "olesim.Run(%s at %g km/h, %s: mean %.2f N, sigma %.2f N)" % (
            self.summary["name"], self.summary["speed_kmh"], self.summary["integrator"], s["mean_N"], s["std_N"])


def run(model, set=None, pantographs=0, **opts):
    """olesim.Model(model, set, pantographs).run(**opts)"""
    m = model if isinstance(model, Model) else Model(model, set=set, pantographs=pantographs)
    return m.run(**opts)


def datadir():
    """The folder of the shipped models and validation cases: $OLESIM_DATADIR, the install's
    DATADIR (PREFIX/share/olesim), the checkout this package is in, else the library's own choice."""
    env = os.environ.get("OLESIM_DATADIR")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    places = [os.path.join(here, "..", "..", "..", "..", "share", "olesim"), os.path.join(here, "..", "..")]
    try:
        from . import _install
        places.insert(0, _install.DATADIR)
    except ImportError:
        pass
    for d in places:
        if os.path.exists(os.path.join(d, "scripts", "plot-run.sh")):
            return os.path.normpath(d)
    buf = ctypes.create_string_buffer(4096)
    _lib.lib.ole_datadir(buf, 4096)
    return buf.value.decode()


def cases():
    """The EN 50318 validation cases shipped: DATADIR/validation/en50318/*.yaml, sorted."""
    return sorted(glob.glob(os.path.join(datadir(), "validation", "en50318", "*.yaml")))


class Case:
    """A validation case file. info: name, model, speed_kmh, sets, measured, bands."""

    def __init__(self, path):
        self._h = _lib.opened(_lib.lib.ole_hcase_open, os.fspath(path).encode())
        self.info = json.loads(_lib.lib.ole_hcase_info(self._h).decode())
        self.name = self.info["name"]

    def run(self, set=None, **opts):
        """The case as `olesim validate` runs it (its keys, then `set`; its speed): a Run whose
        verdict is the case's object of `validate --json` (rows, pass)."""
        sv, n = _lib.strings(_sets(set))
        ov, no = _lib.strings(_options(opts))
        return Run(_lib.opened(_lib.lib.ole_hcase_run, self._h, sv, n, ov, no), self)

    def close(self):
        if getattr(self, "_h", None):
            _lib.lib.ole_hcase_free(self._h)
            self._h = None

    __del__ = close


class Validation(list):
    """The verdicts of validation cases (each the case's object of `olesim validate --json`), and
    their runs (`runs`, in the same order)."""

    def __init__(self, runs):
        super().__init__(r.verdict for r in runs)
        self.runs = runs

    @property
    def passed(self):
        return all(v["pass"] for v in self)

    def table(self):
        """The table `olesim validate` prints (band cases: value, band, verdict per row)."""
        lines = []
        for v in self:
            lines.append("%s (%g km/h)" % (v["name"], v["speed_kmh"]))
            lines.append("  %-14s %10s   %-16s %s" % ("quantity", "value", "band", "verdict"))
            for row in v["rows"]:
                val = row["value"]
                band = "[%6.1f, %6.1f]" % (row["min"], row["max"]) if row.get("min") is not None else "%-16s" % "-"
                verdict = "pass" if row["pass"] else ("not assessed" if row["pass"] is None else "FAIL")
                lines.append("  %-14s %10s   %s   %s" % (row["quantity"], "-" if val is None else "%.2f" % val, band, verdict))
            lines.append("  => %s" % ("PASS" if v["pass"] else "FAIL"))
            lines.append("")
        lines.append("validation: %s" % ("every row passes" if self.passed else "FAILED"))
        return "\n".join(lines)


def validate(files=None, set=None, **opts):
    """Each validation case (default: cases()) run as `olesim validate` runs it; a Validation."""
    runs = [Case(f).run(set=set, **opts) for f in (files if files is not None else cases())]
    return Validation(runs)
