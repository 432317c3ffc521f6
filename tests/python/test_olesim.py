"""test_olesim.py: the Python package (python/olesim) against the command line: the same run
gives the same summary.json (every key but the wall times), the arrays print as contact.csv and
supports.csv do, a written folder's files are the command line's byte for byte; full Newmark,
IDA and modal runs, two pantographs, validate against `olesim validate --json`; bad input raises
InputError (code 2) with the library's message.  Run by tests/python.sh:
    python3 tests/python/test_olesim.py BUILD_DIR/olesim TMPDIR
Prints "ok - ..." / "FAIL - ..." and the last line "python: N passed, M failed"."""
import json
import os
import subprocess
import sys

OLESIM, TMP = sys.argv[1], sys.argv[2]
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "python"))
os.chdir(ROOT)
import numpy as np  # noqa: E402
import olesim       # noqa: E402

passed = failed = 0


def check(name, problems):
    global passed, failed
    if not problems:
        passed += 1
        print("ok - " + name)
    else:
        failed += 1
        print("FAIL - %s: %s" % (name, "; ".join(problems)[:2000]))


def cli(*args):
    p = subprocess.run([OLESIM] + list(args), capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def untimed(s):
    s = dict(s)
    for k in ("wall_s", "timing_s"):
        s.pop(k, None)
    return s


def diff(a, b, path=""):
    """the keys where two JSON values differ"""
    if isinstance(a, dict) and isinstance(b, dict):
        out = ["%s.%s: only one side" % (path, k) for k in set(a) ^ set(b)]
        for k in set(a) & set(b):
            out += diff(a[k], b[k], path + "." + k)
        return out
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return ["%s: %d against %d items" % (path, len(a), len(b))]
        return [d for i in range(len(a)) for d in diff(a[i], b[i], "%s[%d]" % (path, i))]
    return [] if a == b or (a != a and b != b) else ["%s: %r against %r" % (path, a, b)]


def csv(path):
    with open(path) as f:
        head = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f]
    return head, rows


SMALL = "tests/cli/small.yaml"
SHORT = {"simulation.end_x_m": 40, "simulation.window_m": [10, 35]}
SHORT_CLI = ["--set", "simulation.end_x_m=40", "--set", "simulation.window_m=[10, 35]"]


def same_as_cli(name, model, py_set, py_opts, cli_args, arrays=True):
    out = os.path.join(TMP, name)
    rc, _, err = cli("run", model, "--out", out, "--quiet", "--no-plots", *cli_args)
    problems = [] if rc == 0 else ["olesim run: exit %d: %s" % (rc, err[:300])]
    try:
        r = olesim.run(model, set=py_set, **py_opts)
    except olesim.Error as e:
        check(name, problems + ["olesim.run: %s" % e])
        return None
    if not problems:
        with open(os.path.join(out, "summary.json")) as f:
            problems += diff(untimed(r.summary), untimed(json.load(f)))
    if not problems and arrays:
        head, rows = csv(os.path.join(out, "contact.csv"))
        ns = len(rows)
        if len(r.t_s) != ns:
            problems.append("%d samples against contact.csv's %d" % (len(r.t_s), ns))
        else:
            cols = {"t_s": (r.t_s, "%.6f"), "x_m": (r.x_m, "%.6f")}
            for p in range(len(r.pantographs)):
                cols["force_N_%d" % p] = (r.series("force_N")[p], "%.6f")
                cols["force_filtered_N_%d" % p] = (r.series("force_filtered_N")[p], "%.6f")
                cols["head_m_%d" % p] = (r.series("head_m")[p], "%.9f")
            for c, (a, fmt) in cols.items():
                j = head.index(c)
                bad = [k for k in range(ns) if fmt % a[k] != rows[k][j]]
                if bad:
                    problems.append("%s: %d of %d samples print otherwise (first at %d: %s against %s)"
                                    % (c, len(bad), ns, bad[0], fmt % a[bad[0]], rows[bad[0]][j]))
        head, rows = csv(os.path.join(out, "supports.csv"))
        up = r.uplift_m
        bad = sum("%.9f" % up[i][k] != rows[k][1 + i] for i in range(up.shape[0]) for k in range(len(rows)))
        if bad:
            problems.append("uplift_m: %d values print otherwise than supports.csv" % bad)
    check("%s: summary.json equal to olesim run's (every key but the wall times)%s"
          % (name, ", arrays print as contact.csv and supports.csv" if arrays else ""), problems)
    return r


# the interface, on the reference model
r = same_as_cli("reference 250 km/h Newmark, rtol 1e-5", "models/en50318_2002.yaml", {"simulation.rtol": 1e-5},
                {"speed_kmh": 250, "integrator": "newmark"},
                ["--speed", "250", "--integrator", "newmark", "--set", "simulation.rtol=1e-5"])
if r is not None:
    p = []
    if not isinstance(r.pantographs[0]["std_N"], float):
        p.append("std_N %r" % r.pantographs[0]["std_N"])
    for a in ("x_m", "force_N", "force_filtered_N"):
        v = getattr(r, a)
        if not isinstance(v, np.ndarray) or v.shape != r.t_s.shape or v.dtype != np.float64:
            p.append("%s: %r" % (a, type(v)))
    if r.dropper_N.shape != (len(r.dropper_x_m), len(r.t_s)) or r.uplift_m.shape != (len(r.mast_x_m), len(r.t_s)):
        p.append("dropper_N %s, uplift_m %s" % (r.dropper_N.shape, r.uplift_m.shape))
    if r.events.shape[1] != 4 or int(r.summary["events"]["dropper_slack"]) != int((r.events[:, 2] == 0).sum()):
        p.append("events %s against summary's %s" % (r.events.shape, r.summary["events"]))
    check("r.pantographs[0]['std_N'] = %.4f N; r.x_m, r.force_N, r.force_filtered_N numpy arrays of %d samples; "
          "dropper_N, uplift_m, events shaped" % (r.pantographs[0]["std_N"], len(r.t_s)), p)
    out = os.path.join(TMP, "written")
    r.write(out)
    ref = os.path.join(TMP, "reference 250 km/h Newmark, rtol 1e-5")
    p = []
    for f in sorted(os.listdir(ref)):
        if f.endswith(".csv") and open(os.path.join(ref, f), "rb").read() != open(os.path.join(out, f), "rb").read():
            p.append(f + " differs")
    with open(os.path.join(out, "summary.json")) as a, open(os.path.join(ref, "summary.json")) as b:
        p += diff(untimed(json.load(a)), untimed(json.load(b)))
    check("Run.write(DIR): every CSV file the command line's byte for byte, summary.json equal", p)

same_as_cli("small model IDA", SMALL, SHORT, {"integrator": "ida"}, ["--integrator", "ida"] + SHORT_CLI)
same_as_cli("small model modal Newmark, 40 modes", SMALL, SHORT,
            {"integrator": "newmark", "reduction": "modal", "modes": 40},
            ["--integrator", "newmark", "--reduction", "modal", "--modes", "40", "--no-modes-cache"] + SHORT_CLI)
same_as_cli("small model modal IDA, 40 modes, no static correction", SMALL, SHORT,
            {"integrator": "ida", "reduction": "modal", "modes": 40, "modal_static": False},
            ["--integrator", "ida", "--reduction", "modal", "--modes", "40", "--no-static-correction",
             "--no-modes-cache"] + SHORT_CLI)
two = same_as_cli("two pantographs, Newmark, 0.5 m elements", "models/en50318_2002_two_pantographs.yaml",
                  {"simulation.element_max_m": 0.5}, {"integrator": "newmark"},
                  ["--integrator", "newmark", "--set", "simulation.element_max_m=0.5"])
if two is not None:
    check("two pantographs: series('force_N') has a row each, summary two entries",
          [] if two.series("force_N").shape[0] == 2 == len(two.pantographs) else ["%s" % (two.series("force_N").shape,)])

# validate: the case objects of validate --json
jf = os.path.join(TMP, "v.json")
rc, table, err = cli("validate", "--integrator", "newmark", "--json", jf, "--quiet", "--no-plots")
p = [] if rc == 0 else ["olesim validate: exit %d %s" % (rc, err[:300])]
v = olesim.validate(integrator="newmark")
if not p:
    with open(jf) as f:
        want = json.load(f)["cases"]
    if [c["name"] for c in want] != [c["name"] for c in v]:
        p.append("cases %s against %s" % ([c["name"] for c in v], [c["name"] for c in want]))
    for a, b in zip(v, want):
        for ra, rb in zip(a["rows"], b["rows"]):
            if ra["quantity"] != rb["quantity"] or ra["pass"] != rb["pass"] or "%.6g" % ra["value"] != "%.6g" % rb["value"]:
                p.append("%s %s: %r against %r" % (a["name"], ra["quantity"], ra, rb))
        if a["pass"] != b["pass"]:
            p.append("%s: pass %r against %r" % (a["name"], a["pass"], b["pass"]))
    rows_py = [line.split() for line in v.table().splitlines() if line.startswith("  ") and "[" in line]
    rows_cli = [line.split() for line in table.splitlines() if line.startswith("  ") and "[" in line]
    if rows_py != rows_cli:
        p.append("table rows differ: %s against %s" % (rows_py[:2], rows_cli[:2]))
check("olesim.validate(integrator='newmark'): %d cases, %d rows as olesim validate --json and its table, passed %s"
      % (len(v), sum(len(c["rows"]) for c in v), v.passed), p)

# bad input: the library's message, code 2
p = []
try:
    olesim.run(SMALL, set={"catenary.contact_wire.tension_N": -5})
    p.append("no error for a negative tension")
except olesim.InputError as e:
    if e.code != 2 or "catenary.contact_wire.tension_N" not in str(e) or "must be > 0" not in str(e):
        p.append("message %r, code %r" % (str(e), e.code))
try:
    olesim.run(SMALL, set=SHORT, speed="300")
    p.append("no error for an unknown run option")
except olesim.InputError as e:
    if "unknown run option 'speed'" not in str(e):
        p.append("message %r" % str(e))
try:
    olesim.run(SMALL, set=SHORT, reduction="modal")
    p.append("no error for modal without modes")
except olesim.InputError as e:
    if "modes" not in str(e):
        p.append("message %r" % str(e))
try:
    olesim.Model("nosuch.yaml")
    p.append("no error for a missing file")
except olesim.InputError as e:
    if "nosuch.yaml" not in str(e):
        p.append("message %r" % str(e))
check("bad input: InputError (code 2) naming the field, the option, the file", p)

print("python: %d passed, %d failed" % (passed, failed))
sys.exit(1 if failed else 0)
