#!/usr/bin/env python3
"""Differential test of HexaMill's RS274/NGC interpreter against LinuxCNC's own (`rs274 -g`).

For every program, both interpreters print the canonical machine commands: LinuxCNC's `rs274 -g`
and `hexamill interpret --canon`, which writes the same text form. The script compares what
reaches the machine, in order:

  * STRAIGHT_TRAVERSE, STRAIGHT_FEED, STRAIGHT_PROBE and ARC_FEED with their end points (and the arc's centre and
    turns), each feed move with the feed rate in force, within --tolerance in program units;
  * NURBS_FEED (G5, G5.1, G5.2 splines) with its number of control points and the feed rate:
    rs274 -g prints nothing more of a spline (HexaMill's own arcs are checked by its unit tests;
    the feature programs read the position after each spline back with (DEBUG, #5420 ...));
  * DWELL seconds, MESSAGE texts and the bare lines (PRINT, ...) writes;
  * whether the program is refused: when rs274 stops with an error, HexaMill must report an
    error too, and the motions before it must agree; for the error programs of tests/data/ngc
    (a file name with "error" in it) HexaMill's first error must be on rs274's line.

State changes that do not move the machine (SELECT_PLANE, COMMENT, SET_G5X_OFFSET, spindle and
coolant calls, ...) are not compared: HexaMill's canon writer only prints what its planner uses.

Both run in the program's folder, with that folder (and any --subroutine-path) as LinuxCNC's
SUBROUTINE_PATH, so that `o<name> call` finds the same files. HexaMill starts at the program
origin (--start 0 0 0) as rs274 does.

Usage:
  compare_rs274.py --hexamill BIN [--rs274 BIN] [--require] [--random N --seed S]
                   [--subroutine-path DIR:DIR] [--report FILE.json] PATH...

PATHs are programs or folders (searched for *.ngc, *.nc, *.gcode, *.tap). Without rs274 the
script says so and exits 0, unless --require (CI sets it) makes that a failure.
Exit status: 0 when every program agrees, 1 when some differ, 2 for a usage error.
"""

import argparse
import atexit
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

SUFFIXES = (".ngc", ".nc", ".gcode", ".tap")
CANON = re.compile(r"^\s*\d+ N\S*\s+([A-Z_0-9]+)\((.*)\)\s*$")
COMPARED = {"STRAIGHT_TRAVERSE", "STRAIGHT_FEED", "STRAIGHT_PROBE", "ARC_FEED", "NURBS_FEED",
            "DWELL", "MESSAGE"}
TIMEOUT_S = 60
ZERO_MOVE = 2e-4  # [program units] twice the resolution of the printed numbers


def numbers(args):
    out = []
    for part in re.split(r"[ ,]+", args.strip()):
        if not part:
            continue
        try:
            out.append(float(part))
        except ValueError:
            out.append(part)
    return out


def canon_events(text):
    """The compared events of a canon listing: (kind, values) in order."""
    events = []
    feed = None
    # A straight move to where the machine already is moves nothing: rs274 emits one for a G0
    # or G1 without axis words, HexaMill does not. Such moves are marked (a third element,
    # True) and skipped where the streams differ. (After a change of units the position is
    # not tracked until the next move, and nothing is marked.)
    last = [0.0] * 6
    units = None
    plane = "CANON_PLANE_XY"
    for line in text.splitlines():
        m = CANON.match(line)
        if not m:
            if line.strip():
                events.append(("PRINT", line.strip(), False))
            continue
        kind, args = m.group(1), m.group(2)
        if kind == "USE_LENGTH_UNITS":
            if units is not None and args != units:
                last = None
            units = args
        if kind == "SELECT_PLANE":
            plane = args.strip()
        if kind == "ARC_FEED":
            # ARC_FEED(first end, second end, first centre, second centre, rotation,
            #          end along the normal, a, b, c) in the plane's axis order.
            v = numbers(args)
            order = {"CANON_PLANE_XY": (0, 1, 2), "CANON_PLANE_XZ": (2, 0, 1),
                     "CANON_PLANE_YZ": (1, 2, 0)}.get(plane)
            if order and len(v) >= 9:
                end = [0.0] * 6
                end[order[0]], end[order[1]], end[order[2]] = v[0], v[1], v[5]
                end[3:6] = v[6:9]
                last = end
        if kind == "NURBS_FEED":
            # A spline: rs274 -g prints only its number of control points ("NURBS_FEED(4,
            # ...)"), not where it ends; the next move's start is not tracked.
            last = None
        if kind == "SET_FEED_RATE":
            feed = float(args)
            continue
        if kind not in COMPARED:
            continue
        if kind == "MESSAGE":
            text = args.strip()
            if text.startswith('"') and text.endswith('"'):
                text = text[1:-1]
            # Blanks around a message are not compared: HexaMill trims them for the display.
            events.append((kind, text.strip(), False))
            continue
        values = numbers(args)
        zero = False
        if kind in ("STRAIGHT_TRAVERSE", "STRAIGHT_FEED", "STRAIGHT_PROBE"):
            zero = last is not None and all(abs(x - y) <= ZERO_MOVE for x, y in
                                            zip(values[:6], last))
            last = values[:6]
        if kind in ("STRAIGHT_FEED", "STRAIGHT_PROBE", "ARC_FEED"):
            values.append(feed)
        events.append((kind, values, zero))
    return events


def same_event(a, b, tolerance):
    if a[0] != b[0]:
        return False
    if isinstance(a[1], str) or isinstance(b[1], str):
        return a[1] == b[1]
    if len(a[1]) != len(b[1]):
        return False
    for x, y in zip(a[1], b[1]):
        if x is None or y is None or isinstance(x, str) or isinstance(y, str):
            if x != y:
                return False
        elif abs(x - y) > tolerance * max(1.0, abs(x) * 1e-6):
            return False
    return True


def run(cmd, cwd, env=None):
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=TIMEOUT_S, env=env)
    except subprocess.TimeoutExpired:
        return None, "", f"timed out after {TIMEOUT_S} s"
    return (p.returncode, p.stdout.decode("utf-8", "replace"),
            p.stderr.decode("utf-8", "replace"))


_RS274_HOME = None


def rs274_env():
    """rs274 keeps its tool table in $HOME/.tool.mmap, shared by every LinuxCNC process of that
    HOME: two oracle runs at once (ctest -j) or a running LinuxCNC would swap tables under each
    other (a program with tools then "refused" at random). Each run of this script gets a HOME
    of its own."""
    global _RS274_HOME
    if _RS274_HOME is None:
        _RS274_HOME = tempfile.mkdtemp(prefix="hexamill-rs274-home-")
        atexit.register(shutil.rmtree, _RS274_HOME, True)
    env = dict(os.environ)
    env["HOME"] = _RS274_HOME
    return env


def tool_table(path):
    """A LinuxCNC tool table with tools 1 ... 999, all of zero length and diameter: rs274 refuses
    a T word for a tool not in its table, HexaMill warns; both read the same table here (unless
    the program's folder has its own tooltable.tbl)."""
    with open(path, "w") as f:
        for t in range(1, 1000):
            f.write(f"T{t} P{t} Z0 D0 ;oracle tool {t}\n")


def compare(path, hexamill, rs274, extra_path, tolerance, tools):
    """One program: a dict with the verdict and, when they differ, the first difference."""
    folder = os.path.dirname(os.path.abspath(path)) or "."
    # A tooltable.tbl beside the program (the cutter compensation programs need diameters)
    # replaces the table of zero-size tools.
    own_table = os.path.join(folder, "tooltable.tbl")
    if os.path.isfile(own_table):
        tools = own_table
    sub_path = ":".join([folder] + extra_path)
    with tempfile.NamedTemporaryFile("w", suffix=".ini", delete=False) as ini:
        ini.write(f"[RS274NGC]\nSUBROUTINE_PATH = {sub_path}\n")
        ini_name = ini.name
    try:
        t0 = time.monotonic()
        # Now and then (under load) rs274 exits non-zero with no message at all; such a run
        # says nothing about the program, and is repeated.
        for _attempt in range(3):
            rrc, rout, rerr = run([rs274, "-i", ini_name, "-t", tools, "-g",
                                   os.path.abspath(path)], folder, rs274_env())
            if rrc == 0 or rrc is None or rerr.strip() not in ("", "executing"):
                break
        t1 = time.monotonic()
    finally:
        os.unlink(ini_name)
    # rs274 reads a tool table in inches (its stand-alone machine is an inch one).
    cmd = [hexamill, "interpret", "--canon", "--start", "0", "0", "0", "--home", "0", "0", "0",
           "--tool-table", tools, "--tool-units", "inch", os.path.abspath(path)]
    if extra_path:
        cmd[3:3] = ["--subroutine-path", ":".join(extra_path)]
    hrc, hout, herr = run(cmd, folder)
    t2 = time.monotonic()
    result = {"file": path, "rs274_s": round(t1 - t0, 3), "hexamill_s": round(t2 - t1, 3),
              "rs274_exit": rrc}
    if rrc is None or hrc is None:
        result.update(verdict="differ", why="timeout: " + (rerr if rrc is None else herr))
        return result
    # rs274's standalone driver insists on M2, M30 or a closing '%' ("File ended with no
    # percent sign or program end"); LinuxCNC's task runs such a file to its end, and so does
    # HexaMill. Not counted as a refusal.
    # (But when HexaMill finds an O-word block never closed, rs274 ran off the end of the file
    # looking for its end: that is a refusal of both.)
    no_end = "File ended with no percent sign or program end" in rerr
    r_refused = rrc != 0 and (not no_end or "gcode.o-word" in herr)
    h_refused = hrc != 0
    h_messages = [l for l in herr.splitlines() if ": error: " in l]
    result["rs274_refused"] = r_refused
    result["hexamill_refused"] = h_refused
    if r_refused:
        result["rs274_error"] = rerr.strip().splitlines()[:2]
    if h_refused:
        result["hexamill_error"] = h_messages[:2] or herr.strip().splitlines()[:2]
    if hrc not in (0, 1):
        result.update(verdict="differ", why=f"hexamill exited {hrc}: {herr.strip()[:300]}")
        return result
    r_events = canon_events(rout)
    h_events = canon_events(hout)
    result["motions"] = len(r_events)
    if r_refused != h_refused:
        result.update(verdict="differ",
                      why="rs274 refuses it, HexaMill accepts it" if r_refused
                      else "HexaMill refuses it, rs274 accepts it")
        return result
    # A refused program: the commands before LinuxCNC's error must agree (HexaMill may go on
    # past an error to report more of them; rs274 stops at the first).
    i = j = 0
    while i < len(r_events) and (j < len(h_events) or not r_refused):
        a = r_events[i] if i < len(r_events) else None
        b = h_events[j] if j < len(h_events) else None
        if a is not None and b is not None and same_event(a, b, tolerance):
            i, j = i + 1, j + 1
        elif a is not None and a[2]:
            i += 1
        elif b is not None and b[2]:
            j += 1
        else:
            result.update(verdict="differ",
                          why=f"event {i + 1}: rs274 {a and a[:2]} / hexamill {b and b[:2]}")
            return result
    while not r_refused and j < len(h_events):
        if not h_events[j][2]:
            result.update(verdict="differ", why=f"event {i + 1}: rs274 None / hexamill "
                          f"{h_events[j][:2]}")
            return result
        j += 1
    if r_refused and "error" in os.path.basename(path):
        why = same_error_line(path, rerr, h_messages)
        if why:
            result.update(verdict="differ", why=why)
            return result
    result["verdict"] = "refused-by-both" if r_refused else "agree"
    return result


def same_error_line(path, rerr, h_messages):
    """None when HexaMill's first error is on the line rs274 stopped at, else why not. rs274
    prints the text of that line last; HexaMill "FILE:LINE:COLUMN: error: ..."."""
    r_text = rerr.strip().splitlines()[-1].strip() if rerr.strip() else ""
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = [l.strip() for l in f.read().splitlines()]
    r_lines = {i + 1 for i, l in enumerate(lines) if l == r_text}
    m = re.search(r":(\d+):\d+: error: ", h_messages[0]) if h_messages else None
    h_line = int(m.group(1)) if m else None
    if h_line in r_lines:
        return None
    return f"the first error is on line {h_line} for HexaMill, on {sorted(r_lines)} for rs274"


def programs(paths):
    out = []
    for p in paths:
        if os.path.isdir(p):
            for root, _dirs, files in os.walk(p):
                for f in sorted(files):
                    if f.lower().endswith(SUFFIXES):
                        out.append(os.path.join(root, f))
        elif os.path.isfile(p):
            out.append(p)
    return sorted(set(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hexamill", required=True)
    ap.add_argument("--rs274", default=shutil.which("rs274"))
    ap.add_argument("--require", action="store_true",
                    help="fail (instead of skipping) when rs274 is missing")
    ap.add_argument("--subroutine-path", default="")
    ap.add_argument("--tolerance", type=float, default=1e-3)
    ap.add_argument("--random", type=int, default=0, help="also compare N generated programs")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--expect-differ", default="",
                    help="a file listing programs known to differ (one per line, # comments)")
    ap.add_argument("--allow-random-differ", type=float, default=0.0,
                    help="the fraction of generated programs that may differ (their error paths "
                         "hit rs274 quirks not yet pinned down; see the README of tests/oracle)")
    ap.add_argument("--report")
    ap.add_argument("paths", nargs="*")
    a = ap.parse_args()
    a.hexamill = os.path.abspath(a.hexamill)

    if not a.rs274 or not os.access(a.rs274, os.X_OK):
        msg = "compare_rs274: LinuxCNC's rs274 is not installed (package linuxcnc-uspace)"
        if a.require or os.environ.get("HEXAMILL_ORACLE_REQUIRE") == "true":
            print(msg, file=sys.stderr)
            return 1
        print(msg + "; skipped")
        return 0
    extra = [os.path.abspath(d) for d in a.subroutine_path.split(":") if d]
    files = programs(a.paths)
    tmp = None
    if a.random:
        import gen_ngc
        tmp = tempfile.mkdtemp(prefix="hexamill-oracle-")
        rng = random.Random(a.seed)
        for i in range(a.random):
            name = os.path.join(tmp, f"random_{a.seed}_{i:04d}.ngc")
            with open(name, "w") as f:
                f.write(gen_ngc.program(rng))
            files.append(name)
    expected = set()
    if a.expect_differ:
        with open(a.expect_differ) as f:
            for line in f:
                line = line.split("#", 1)[0].strip()
                if line:
                    expected.add("/" + line.lstrip("/"))

    tools_dir = tempfile.mkdtemp(prefix="hexamill-tools-")
    tools = os.path.join(tools_dir, "oracle.tbl")
    tool_table(tools)
    try:
        results = [compare(p, a.hexamill, a.rs274, extra, a.tolerance, tools) for p in files]
    finally:
        shutil.rmtree(tools_dir, ignore_errors=True)
    counts = {}
    unexpected = []
    for r in results:
        counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
        known = any(r["file"].endswith(e) for e in expected)
        if r["verdict"] == "differ":
            print(f"{'KNOWN ' if known else ''}DIFFER {r['file']}: {r['why']}")
            if not known:
                unexpected.append(r)
        elif known:
            print(f"NOW AGREES {r['file']}: delete its line from {a.expect_differ}")
            unexpected.append(r)
    print("compare_rs274: {} programs: {} agree, {} refused by both, {} differ ({} known)".format(
        len(results), counts.get("agree", 0), counts.get("refused-by-both", 0),
        counts.get("differ", 0), counts.get("differ", 0) - len(unexpected)))
    if a.report:
        with open(a.report, "w") as f:
            json.dump({"counts": counts, "results": results}, f, indent=1)
    if tmp and not unexpected:
        shutil.rmtree(tmp, ignore_errors=True)
    elif tmp:
        print(f"compare_rs274: the generated programs are kept in {tmp}")
    generated = [r for r in unexpected if tmp and r["file"].startswith(tmp)]
    if generated and len(generated) <= a.allow_random_differ * a.random:
        print(f"compare_rs274: {len(generated)} of {a.random} generated programs differ, within "
              f"the allowed {a.allow_random_differ:.0%}")
        unexpected = [r for r in unexpected if r not in generated]
    return 1 if unexpected else 0


if __name__ == "__main__":
    sys.exit(main())
