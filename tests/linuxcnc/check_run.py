#!/usr/bin/env python3
"""Runs the reachable paper square on the real LinuxCNC with `hexamill run --linuxcnc`:
exports the machine, starts LinuxCNC headless (as check_linuxcnc.py does: linuxcncrsh on a
free port, uspace, RTAPI_UID as root, a HOME of its own), lets `hexamill run` bring it up
(estop off, machine on, home, consistency check) and run the program to its end, then checks
the exit status, LinuxCNC's final pose and that it reported no error, and prints the max
deviation of LinuxCNC's joints from HexaMill's planned legs.

  check_run.py --hexamill BIN --program FILE [--machine F] [--timeout S] [--report FILE.json]

Skipped (77) without LinuxCNC unless CI=true or HEXAMILL_ORACLE_REQUIRE=true. Exit status:
0 pass, 1 fail. LinuxCNC is shut down whatever happens (check_linuxcnc.shut_down), and the
script fails if any of its processes is left.
"""

import argparse
import json
import socket
import os
import shutil
import subprocess
import sys
import tempfile
import time

import check_linuxcnc as lc

# The square ends with G00 X0 Y0 Z500: the home pose.
FINAL_POSE = (0, 0, 500, 0, 0, 0)


def run_program(a, port, deadline, report):
    args = [a.hexamill, "run", a.program, "--linuxcnc", f"127.0.0.1:{port}", "--json"]
    if a.machine:
        args += ["--machine", a.machine]
    # linuxcncrsh listens a few seconds after start: wait for it (hexamill run does not retry).
    while True:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=1).close()
            break
        except OSError:
            if time.monotonic() > deadline:
                raise RuntimeError(f"linuxcncrsh did not listen on port {port} in time")
            time.sleep(0.5)
    start = time.monotonic()
    r = subprocess.run(args, capture_output=True, text=True,
                       timeout=max(10, deadline - time.monotonic()))
    report["run_s"] = round(time.monotonic() - start, 1)
    report["exit"] = r.returncode
    print(r.stderr.strip())
    if r.returncode != 0:
        raise RuntimeError(f"hexamill run exited {r.returncode}: {r.stdout[-2000:]}")
    metrics = json.loads(r.stdout)
    report["metrics"] = metrics
    return metrics


def check_after(rsh):
    errors = lc.pending_errors(rsh)
    if errors:
        raise RuntimeError(f"LinuxCNC reported errors: {'; '.join(errors)}")
    status = rsh.ask("get program_status")
    if not status.endswith("IDLE"):
        raise RuntimeError(f"LinuxCNC is not idle after the run: {status}")
    pose = rsh.numbers("abs_act_pos")[:6]
    dev = max(abs(p - q) for p, q in zip(pose, FINAL_POSE))
    print(f"LinuxCNC's final pose {pose} (|pose - {FINAL_POSE}| = {dev:.2e})")
    if dev > 1e-3:
        raise RuntimeError(f"final pose {pose} is not {FINAL_POSE}")
    return pose


def run(a, work, report):
    port = lc.free_port()
    cfg = os.path.join(work, "cfg")
    args = [a.hexamill, "export-linuxcnc", "--out", cfg, "--port", str(port)]
    if a.machine:
        args += ["--machine", a.machine]
    subprocess.run(args, check=True, capture_output=True, timeout=60)
    if os.geteuid() == 0:
        os.chmod(work, 0o755)  # rtapi_app runs as the fallback uid
    env = lc.rtapi_env(work)
    before = set(lc.running_lcnc_pids())
    log = open(os.path.join(work, "linuxcnc.log"), "w")
    start = time.monotonic()
    wall_start = time.time()
    deadline = start + a.timeout
    proc = subprocess.Popen(["linuxcnc", os.path.join(cfg, "hexamill.ini")], cwd=cfg,
                            env=env, stdin=subprocess.DEVNULL, stdout=log,
                            stderr=subprocess.STDOUT, start_new_session=True)
    rsh = None
    ok = False
    try:
        m = run_program(a, port, deadline, report)
        rsh = lc.Rsh(port, deadline)
        rsh.sock.sendall(b"hello EMC hexamill-test 1.0\r\n")
        while not rsh.line().startswith("HELLO"):
            pass
        rsh.sock.sendall(b"set echo off\r\nset verbose on\r\n")
        rsh.drain(1.0)
        rsh.set("enable EMCTOO")
        report["final_pose"] = check_after(rsh)
        dev = m["overall"]["maxAbsErrorMm"]
        report["max_joint_deviation_mm"] = dev
        print(f"max |HexaMill planned leg - LinuxCNC joint| = {dev:.4f} mm, rms "
              f"{m['overall']['rmsErrorMm']:.4f} mm over {m['linuxcnc']['polls']} polls at "
              f"{m['linuxcnc']['pollRateHz']:.1f} Hz; LinuxCNC cycle {m['cycleTimeS']:.1f} s; "
              f"max tool-tip deviation {m['maxTipErrorMm']:.4f} mm")
        if m["linuxcnc"]["pollRateHz"] < 20:
            raise RuntimeError("polled at less than 20 Hz")
        # Sim drives follow the commanded joints exactly: what is left is where the two
        # planners' paths differ (corner blends). A mismatched configuration or a matching
        # gone wrong gives millimetres.
        if dev > a.max_deviation:
            raise RuntimeError(f"joint deviation {dev} mm over {a.max_deviation} mm")
        ok = True
    except (RuntimeError, OSError, ValueError, KeyError, subprocess.TimeoutExpired) as e:
        print(f"FAIL: {e}")
    finally:
        logs = "" if ok else lc.script_logs(wall_start)
        lc.shut_down(proc, rsh, before, env)
        log.close()
        report["runtime_s"] = round(time.monotonic() - start, 1)
    left = lc.running_lcnc_pids()
    if left:
        print(f"FAIL: LinuxCNC processes left running: {left}")
        ok = False
    if not ok:
        with open(os.path.join(work, "linuxcnc.log")) as f:
            print("--- linuxcnc output ---\n" + f.read()[-4000:] + logs)
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hexamill", required=True)
    ap.add_argument("--program", required=True)
    ap.add_argument("--machine", default="")
    ap.add_argument("--max-deviation", type=float, default=0.5,
                    help="max |planned leg - LinuxCNC joint| [mm]")
    ap.add_argument("--timeout", type=float, default=100,
                    help="seconds for start-up and the run; a forced shutdown takes at most ~75 s more")
    ap.add_argument("--report")
    a = ap.parse_args()

    require = "true" in (os.environ.get("CI", ""), os.environ.get("HEXAMILL_ORACLE_REQUIRE", ""))
    if not shutil.which("linuxcnc") or not shutil.which("linuxcncrsh"):
        msg = "LinuxCNC (linuxcnc, linuxcncrsh) is not installed: scripts/install-deps test"
        print(msg + ("" if require else "; skipped"))
        return 1 if require else 77
    if os.path.exists(lc.LOCKFILE):
        if lc.running_lcnc_pids():
            print(f"FAIL: another LinuxCNC is running ({lc.LOCKFILE}); not starting a second one")
            return 1
        os.remove(lc.LOCKFILE)
    a.program = os.path.abspath(a.program)
    work = tempfile.mkdtemp(prefix="hexamill-linuxcnc-run-")
    report = {}
    try:
        ok = run(a, work, report)
    finally:
        if a.report:
            with open(a.report, "w") as f:
                json.dump(report, f, indent=1)
        shutil.rmtree(work, ignore_errors=True)
    print(f"runtime {report.get('runtime_s')} s")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
