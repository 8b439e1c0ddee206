#!/usr/bin/env python3
"""Checks `hexamill export-linuxcnc` without LinuxCNC: the output is byte-identical when
exported twice, the genhexkins pins hold B_i + M and T_i + C of the machine file, the joint
limits are the strokes, the home legs are `hexamill ik` of the home pose, and the folder rules
(unwritable, foreign non-empty, previous export, --force) give the documented results.

  check_export.py --hexamill BIN --machine resources/machines/paper.json

Exit status 0 when every check passes, 1 otherwise.
"""

import argparse
import configparser
import filecmp
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

FAILURES = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        FAILURES.append(what)


def export(hexamill, out, *extra):
    return subprocess.run([hexamill, "export-linuxcnc", "--out", out, *extra],
                          capture_output=True, text=True, timeout=60)


def joints_of(layout):
    if "jointsMm" in layout:  # six explicit points
        return [tuple(p) for p in layout["jointsMm"]]
    r, z = layout["radiusMm"], layout.get("zMm", 0.0)
    return [(r * math.cos(math.radians(a)), r * math.sin(math.radians(a)), z)
            for a in layout["anglesDeg"]]


def hal_pins(text):
    pins = {}
    for m in re.finditer(r"^setp genhexkins\.(base|platform)\.(\d)\.([xyz]) (\S+)$", text, re.M):
        pins[(m.group(1), int(m.group(2)), "xyz".index(m.group(3)))] = float(m.group(4))
    return pins


def check_geometry(hexamill, machine_file, out):
    with open(machine_file) as f:
        machine = json.load(f)
    with open(os.path.join(out, "hexamill.hal")) as f:
        pins = hal_pins(f.read())
    check(len(pins) == 36, f"36 genhexkins base/platform pins set (got {len(pins)})")
    m = machine["machineOffsetMm"]
    c = machine["toolOffsetMm"]
    worst = 0.0
    for i, b in enumerate(joints_of(machine["base"])):
        for k in range(3):
            worst = max(worst, abs(pins.get(("base", i, k), 1e9) - (b[k] + m[k])))
    for i, t in enumerate(joints_of(machine["platform"])):
        for k in range(3):
            worst = max(worst, abs(pins.get(("platform", i, k), 1e9) - (t[k] + c[k])))
    check(worst < 1e-6, f"pins are B_i + M and T_i + C (worst {worst:.2e} mm)")

    ini = configparser.ConfigParser(strict=False, inline_comment_prefixes=None)
    ini.optionxform = str
    ini.read(os.path.join(out, "hexamill.ini"))
    check(ini["KINS"]["KINEMATICS"] == "genhexkins" and ini["KINS"]["JOINTS"] == "6",
          "KINS genhexkins with 6 joints")
    check(ini["TRAJ"]["COORDINATES"].split() == list("XYZABC"), "COORDINATES = X Y Z A B C")
    check(ini["TRAJ"]["LINEAR_UNITS"] == "mm", "LINEAR_UNITS = mm")
    home = machine["home"]["positionMm"] + machine["home"]["anglesDeg"]
    check([float(v) for v in ini["TRAJ"]["HOME"].split()] == [float(v) for v in home],
          "TRAJ HOME is the machine file's home pose")
    ik = subprocess.run([hexamill, "ik", *map(str, home), "--machine", machine_file],
                        capture_output=True, text=True, timeout=60)
    legs = [float(v) for v in ik.stdout.split()]
    act = machine["actuators"]
    for j in range(6):
        s = ini[f"JOINT_{j}"]
        check(abs(float(s["HOME"]) - legs[j]) < 1e-6 and s["HOME"] == s["HOME_OFFSET"],
              f"JOINT_{j} HOME = HOME_OFFSET = ik leg {j + 1} ({legs[j]:.6f})")
        check(float(s["MIN_LIMIT"]) == act["strokeMinMm"]
              and float(s["MAX_LIMIT"]) == act["strokeMaxMm"]
              and float(s["MAX_VELOCITY"]) == act["maxVelocityMmPerS"]
              and float(s["MAX_ACCELERATION"]) == act["maxAccelerationMmPerS2"],
              f"JOINT_{j} limits are the actuator's stroke, velocity and acceleration")


def check_other_machine(hexamill, machine_file, work):
    """A machine with explicit base points, an offset M off the axis and a longer tool: the
    pins follow the file; a home pose out of stroke is refused before anything is written."""
    with open(machine_file) as f:
        machine = json.load(f)
    machine["base"] = {"jointsMm": [[x + 3.0 * i, y - 2.0 * i, 5.0 * (i % 2)]
                                    for i, (x, y, _) in enumerate(joints_of(machine["base"]))]}
    machine["machineOffsetMm"] = [10.0, -5.0, 1093.0]
    machine["toolOffsetMm"] = [0.0, 0.0, 180.0]
    machine["home"]["positionMm"] = [5.0, 0.0, 440.0]
    other = os.path.join(work, "other.json")
    with open(other, "w") as f:
        json.dump(machine, f)
    out = os.path.join(work, "other")
    r = export(hexamill, out, "--machine", other)
    check(r.returncode == 0, f"export of a machine with explicit points exits 0 ({r.stderr.strip()})")
    if r.returncode == 0:
        check_geometry(hexamill, other, out)
    machine["home"]["positionMm"] = [0.0, 0.0, 200.0]
    with open(other, "w") as f:
        json.dump(machine, f)
    r = export(hexamill, os.path.join(work, "unreachable"), "--machine", other)
    check(r.returncode == 2 and "home" in r.stderr and "stroke" in r.stderr
          and not os.path.exists(os.path.join(work, "unreachable")),
          f"a home pose out of stroke is refused before writing ({r.stderr.strip()[:80]}...)")


def check_folders(hexamill, work):
    a, b = os.path.join(work, "a"), os.path.join(work, "b")
    r1, r2 = export(hexamill, a), export(hexamill, b)
    check(r1.returncode == 0 and r2.returncode == 0, "export into new folders exits 0")
    names = sorted(os.listdir(a))
    same = names == sorted(os.listdir(b)) and all(
        filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False) for n in names)
    check(same, f"two exports are byte-identical ({', '.join(names)})")

    # A previous export (with LinuxCNC's run-time files next to it) is rewritten; a user's
    # file in it is kept.
    with open(os.path.join(a, "hexamill.var"), "w") as f:
        f.write("5220 1\n")
    with open(os.path.join(a, "hexamill.ini"), "a") as f:
        f.write("# edited\n")
    r = export(hexamill, a)
    check(r.returncode == 0 and filecmp.cmp(os.path.join(a, "hexamill.ini"),
                                            os.path.join(b, "hexamill.ini"), shallow=False)
          and os.path.exists(os.path.join(a, "hexamill.var")),
          "a previous export is rewritten without --force, other files kept")

    foreign = os.path.join(work, "foreign")
    os.makedirs(foreign)
    with open(os.path.join(foreign, "notes.txt"), "w") as f:
        f.write("mine\n")
    r = export(hexamill, foreign)
    check(r.returncode == 1 and "--force" in r.stderr
          and sorted(os.listdir(foreign)) == ["notes.txt"],
          "a foreign non-empty folder is refused, untouched, and the message names --force")
    r = export(hexamill, foreign, "--force")
    check(r.returncode == 0 and os.path.exists(os.path.join(foreign, "hexamill.ini"))
          and os.path.exists(os.path.join(foreign, "notes.txt")),
          "--force writes into a foreign folder")

    afile = os.path.join(work, "afile")
    open(afile, "w").close()
    r = export(hexamill, afile)
    check(r.returncode == 1 and "not a folder" in r.stderr, "--out naming a file is refused")

    r = export(hexamill, os.path.join(work, "p"), "--port", "70000")
    check(r.returncode == 2 and "--port" in r.stderr, "a bad --port is a usage error")
    r = export(hexamill, os.path.join(work, "p"), "--port", "5123")
    with open(os.path.join(work, "p", "hexamill.ini")) as f:
        check("DISPLAY = linuxcncrsh -p 5123\n" in f.read(), "--port goes into DISPLAY")
    r = subprocess.run([hexamill, "export-linuxcnc"], capture_output=True, text=True)
    check(r.returncode == 2 and "--out" in r.stderr, "missing --out is a usage error")
    check_permissions(hexamill, work)


def check_permissions(hexamill, work):
    # An existing folder without write permission: as root, run the export as `nobody`
    # (root ignores the mode); the files cannot be written and nothing is left behind.
    locked = os.path.join(work, "locked")
    os.makedirs(locked)
    os.chmod(locked, 0o555)
    os.chmod(work, 0o755)
    prefix = []
    if os.geteuid() == 0:
        if not shutil.which("setpriv"):
            print("note: root without setpriv (util-linux): permission checks skipped")
            return
        prefix = ["setpriv", "--reuid=nobody", "--regid=nogroup", "--clear-groups"]
    r = subprocess.run(prefix + [hexamill, "export-linuxcnc", "--out", locked],
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 1 and "cannot write" in r.stderr and "Permission denied" in r.stderr
          and os.listdir(locked) == [],
          f"an unwritable --out fails with a clear message ({r.stderr.strip()})")
    r = subprocess.run(prefix + [hexamill, "export-linuxcnc", "--out",
                                 os.path.join(locked, "sub")],
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 1 and "cannot create" in r.stderr,
          f"an --out that cannot be created fails with a clear message ({r.stderr.strip()})")
    os.chmod(locked, 0o700)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hexamill", required=True)
    ap.add_argument("--machine", required=True)
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="hexamill-export-")
    try:
        out = os.path.join(work, "m")
        r = export(a.hexamill, out, "--machine", a.machine)
        check(r.returncode == 0, f"export --machine exits 0 ({r.stderr.strip()})")
        check_geometry(a.hexamill, a.machine, out)
        check_other_machine(a.hexamill, a.machine, work)
        check_folders(a.hexamill, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
