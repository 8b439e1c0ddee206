#!/usr/bin/env python3
"""The main window on the real LinuxCNC (issue 18): exports the machine, starts LinuxCNC
headless as check_linuxcnc.py does (linuxcncrsh on a free port, uspace, RTAPI_UID and a HOME
of its own as root), then runs the GUI test `tst_linuxcnc_gui realLinuxcnc` offscreen against
it: connect, Estop Reset and Machine On, Home all, the consistency check, open → validate →
Cycle Start → Feed Hold → Resume → the end, with no LinuxCNC error; then, since the program
ends 1 mm away from its start, it is validated again from where LinuxCNC stands and run a
second time to the end; then MDI lines through LinuxCNC (moves, a tilted pose, a modal-only
line) and world jogs by one increment, each checked against HexaMill's IK of the target
(≤ 1e-3 mm). The window must poll LinuxCNC at ≥ 20 Hz over the two runs (the rate and the
load average are printed and in the report).

  check_gui.py --hexamill BIN --gui-test BIN [--timeout S] [--report FILE.json]

Skipped (77) without LinuxCNC unless CI=true or HEXAMILL_ORACLE_REQUIRE=true. LinuxCNC is
shut down whatever happens (check_linuxcnc.shut_down); the script fails if any of its
processes is left.
"""

import argparse
import os
import re
import socket
import subprocess
import sys
import time

import check_linuxcnc as lc
from check_run import login

# A short program from the home pose (the workspace near home is a few mm wide): ~6 s at
# F30, long enough to hold and resume it. It ends PROGRAM_DX mm in X from its start, so the
# second run starts where the first ended.
PROGRAM = "G91\nG1 X2 F30\nG1 X-1\nG90\nM2\n"
PROGRAM_DX = 1.0
# The window's poll rate over the runs (issue 18: the DRO, legs, line and state at ≥ 20 Hz).
MIN_POLL_HZ = 20.0


def wait_for_port(port, deadline):
    while True:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=1).close()
            return
        except OSError:
            if time.monotonic() > deadline:
                raise RuntimeError(f"linuxcncrsh did not listen on port {port} in time")
            time.sleep(0.5)


def run(a, work, report):
    port = lc.free_port()
    cfg = os.path.join(work, "cfg")
    subprocess.run([a.hexamill, "export-linuxcnc", "--out", cfg, "--port", str(port)],
                   check=True, capture_output=True, timeout=60)
    if os.geteuid() == 0:
        os.chmod(work, 0o755)  # rtapi_app runs as the fallback uid
    program = os.path.join(work, "gui-run.nc")
    with open(program, "w") as f:
        f.write(PROGRAM)
    os.chmod(program, 0o644)
    env = lc.rtapi_env(work)
    before = set(lc.running_lcnc_pids())
    log = open(os.path.join(work, "linuxcnc.log"), "w")
    start = time.monotonic()
    wall_start = time.time()
    deadline = start + a.timeout
    proc = subprocess.Popen(["linuxcnc", os.path.join(cfg, "hexamill.ini")], cwd=cfg,
                            env=env, stdin=subprocess.DEVNULL, stdout=log,
                            stderr=subprocess.STDOUT, start_new_session=True)
    ok = False
    rsh = None
    try:
        wait_for_port(port, deadline)
        test_env = dict(os.environ, QT_QPA_PLATFORM="offscreen",
                        HEXAMILL_LINUXCNC_PORT=str(port), HEXAMILL_LINUXCNC_PROGRAM=program,
                        HEXAMILL_LINUXCNC_PROGRAM_DX=str(PROGRAM_DX))
        t = time.monotonic()
        r = subprocess.run([a.gui_test, "realLinuxcnc"], env=test_env, capture_output=True,
                           text=True, timeout=max(10, deadline - time.monotonic()))
        report["gui_test_s"] = round(time.monotonic() - t, 1)
        report["gui_test_exit"] = r.returncode
        print(r.stdout[-4000:] + r.stderr[-2000:])
        if r.returncode != 0 or "SKIP" in r.stdout:
            raise RuntimeError(f"tst_linuxcnc_gui realLinuxcnc exited {r.returncode}")
        rate = re.search(r"polled at ([0-9.]+) Hz during the runs", r.stdout)
        load = os.getloadavg()
        report["load_average"] = [round(x, 2) for x in load]
        if not rate:
            raise RuntimeError("the GUI test did not report its poll rate")
        report["poll_hz"] = float(rate.group(1))
        print(f"poll rate {report['poll_hz']} Hz (need >= {MIN_POLL_HZ}), "
              f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
        if report["poll_hz"] < MIN_POLL_HZ:
            raise RuntimeError(f"the window polled LinuxCNC at {report['poll_hz']} Hz, "
                               f"under {MIN_POLL_HZ} Hz")
        ok = True
    except (RuntimeError, OSError, subprocess.TimeoutExpired) as e:
        print(f"FAIL: {e}")
    finally:
        logs = "" if ok else lc.script_logs(wall_start)
        try:
            rsh = login(port, time.monotonic() + 10)  # for shut_down's `shutdown`
        except (RuntimeError, OSError):
            rsh = None
        lc.shut_down(proc, rsh, before, env)
        log.close()
        report["runtime_s"] = round(time.monotonic() - start, 1)
    return lc.finished_cleanly(ok, work, logs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hexamill", required=True)
    ap.add_argument("--gui-test", required=True)
    ap.add_argument("--timeout", type=float, default=80,
                    help="seconds for start-up and the GUI test")
    ap.add_argument("--report")
    a = ap.parse_args()
    return lc.run_test(a, run, "hexamill-linuxcnc-gui-", {})


if __name__ == "__main__":
    sys.exit(main())
