"""The shared library libolesim.so through ctypes: where it is found, the handle API's
signatures (include/olesim.h, "Handles"), and its errors as exceptions.

The library is looked for, in order: $OLESIM_LIBRARY (a path to libolesim.so); where `make
install` put it (olesim/_install.py, written by the install); beside an installed package
(PREFIX/lib/python3/dist-packages/olesim -> PREFIX/lib); the checkout's build/ folder
(python/olesim -> build/libolesim.so.VERSION); the system's loader (libolesim.so.0).
"""
import ctypes
import glob
import os

__all__ = ["lib", "Error", "InputError", "NumericalError", "OutputError", "call", "strings"]

ERRLEN = 512
_HERE = os.path.dirname(os.path.abspath(__file__))


class Error(Exception):
    """A failure of the library: the message it gave, and its exit code (docs/commands.md)."""

    def __init__(self, message, code):
        super().__init__(message)
        self.code = code


class InputError(Error, ValueError):
    """Bad input (exit code 2): a model or case file, a key, an option."""


class NumericalError(Error, ArithmeticError):
    """A numerical failure (exit code 3): the message says when and where."""


class OutputError(Error, OSError):
    """An output file or folder that cannot be written (exit code 4)."""


_ERRORS = {2: InputError, 3: NumericalError, 4: OutputError}


def _candidates():
    env = os.environ.get("OLESIM_LIBRARY")
    if env:
        yield env
    try:
        from . import _install
        yield _install.LIBRARY
    except ImportError:
        pass
    installed = os.path.normpath(os.path.join(_HERE, "..", "..", ".."))      # PREFIX/lib
    yield os.path.join(installed, "libolesim.so.0")
    build = os.path.normpath(os.path.join(_HERE, "..", "..", "build"))
    yield from sorted(glob.glob(os.path.join(build, "libolesim.so.*")), reverse=True)
    yield "libolesim.so.0"


def _load():
    tried = []
    for path in _candidates():
        if os.sep in path and not os.path.exists(path):
            tried.append(path)
            continue
        try:
            return ctypes.CDLL(path)
        except OSError as e:
            tried.append("%s (%s)" % (path, e))
    raise ImportError("olesim: libolesim.so not found (tried %s); set OLESIM_LIBRARY to its path, "
                      "or build it with `make shared`" % ", ".join(tried))


lib = _load()

# one BLAS thread unless asked otherwise, as the command line does (results bit for bit as its)
if "OPENBLAS_NUM_THREADS" not in os.environ and hasattr(lib, "openblas_set_num_threads"):
    lib.openblas_set_num_threads.argtypes = [ctypes.c_int]
    lib.openblas_set_num_threads(1)

_vp, _cp, _i, _sz = ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_size_t
_strv = ctypes.POINTER(ctypes.c_char_p)
_out = ctypes.POINTER(ctypes.c_void_p)
for name, res, args in [
    ("ole_version", _cp, []),
    ("ole_datadir", _i, [_cp, _sz]),
    ("ole_hmodel_open", _i, [_cp, _strv, _i, _i, _out, _cp, _sz]),
    ("ole_hmodel_free", None, [_vp]),
    ("ole_hmodel_info", _cp, [_vp]),
    ("ole_hrun_new", _i, [_vp, _strv, _i, _out, _cp, _sz]),
    ("ole_hrun_free", None, [_vp]),
    ("ole_hrun_summary", _cp, [_vp]),
    ("ole_hrun_verdict", _cp, [_vp]),
    ("ole_hrun_array", ctypes.POINTER(ctypes.c_double), [_vp, _cp, ctypes.POINTER(_i), ctypes.POINTER(ctypes.c_long)]),
    ("ole_hrun_arrays", _cp, []),
    ("ole_hrun_write", _i, [_vp, _cp, _cp, _sz]),
    ("ole_hcase_open", _i, [_cp, _out, _cp, _sz]),
    ("ole_hcase_free", None, [_vp]),
    ("ole_hcase_info", _cp, [_vp]),
    ("ole_hcase_run", _i, [_vp, _strv, _i, _strv, _i, _out, _cp, _sz]),
]:
    f = getattr(lib, name)
    f.restype = res
    f.argtypes = args


def strings(items):
    """A list of str as a C array of char * (and its length)."""
    items = [s.encode() for s in items]
    return (ctypes.c_char_p * max(len(items), 1))(*items), len(items)


def call(fn, *args):
    """fn(*args, err, errlen) -> status; an exception of the status's kind unless it is 0."""
    err = ctypes.create_string_buffer(ERRLEN)
    rc = fn(*args, err, ERRLEN)
    if rc:
        raise _ERRORS.get(rc, Error)(err.value.decode(errors="replace"), rc)


def opened(fn, *args):
    """A handle opened by fn(*args, &out, err, errlen)."""
    out = ctypes.c_void_p()
    call(fn, *args, ctypes.byref(out))
    return out
