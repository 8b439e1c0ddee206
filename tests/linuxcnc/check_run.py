#!/usr/bin/env python3
"""Runs the reachable paper square on the real LinuxCNC with `hexamill run --linuxcnc`:
exports the machine, starts LinuxCNC headless (as check_linuxcnc.py does: linuxcncrsh on a
free port, uspace, RTAPI_UID as root, a HOME of its own), lets `hexamill run` bring it up
(estop off, machine on, home, consistency check) and run the program to its end, then checks
the exit status, LinuxCNC's final pose and that it reported no error, and prints the max
deviation of LinuxCNC's joints from HexaMill's planned legs. Then two faults on the same
LinuxCNC: a machine file 0.05 mm off (refused by the consistency check) and linuxcncrsh
frozen mid-run (reported as a disconnect within 2 s).

  check_run.py --hexamill BIN --program FILE --default-machine paper.json [--machine F]
               [--timeout S] [--report FILE.json]

Skipped (77) without LinuxCNC unless CI=true or HEXAMILL_ORACLE_REQUIRE=true. Exit status:
0 pass, 1 fail. LinuxCNC is shut down whatever happens (check_linuxcnc.shut_down), and the
script fails if any of its processes is left.
"""

import argparse
import json
import signal
import socket
import os
import subprocess
import sys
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


def run_args(a, port, machine=None, program=None):
    args = [a.hexamill, "run", program or a.program, "--linuxcnc", f"127.0.0.1:{port}"]
    if machine or a.machine:
        args += ["--machine", machine or a.machine]
    return args


def check_mismatch(a, port, work, report):
    """A machine file that differs from the exported one by 0.05 mm of tool length: hexamill
    run must refuse before opening anything (LinuxCNC then still has no program)."""
    with open(a.machine or a.default_machine) as f:
        machine = json.load(f)
    machine["toolOffsetMm"][2] += 0.05
    other = os.path.join(work, "other-tool.json")
    with open(other, "w") as f:
        json.dump(machine, f)
    r = subprocess.run(run_args(a, port, machine=other), capture_output=True, text=True,
                       timeout=60)
    report["mismatch"] = {"exit": r.returncode, "stderr": r.stderr.strip()}
    print(f"mismatched machine file: exit {r.returncode}: {r.stderr.strip()}")
    if r.returncode != 1 or "does not match the machine file" not in r.stderr:
        raise RuntimeError("hexamill run did not refuse a machine file LinuxCNC does not match")


def check_hang(a, proc, port, report):
    """linuxcncrsh frozen (SIGSTOP) 3 s into a run: hexamill run must stop with a timeout
    within about a second, and not re-send anything (it cannot: it exits)."""
    run = subprocess.Popen(run_args(a, port), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True)
    time.sleep(6)  # bring-up (already homed: ~1 s), then into the run
    out = subprocess.run(["pgrep", "-P", str(proc.pid), "-x", "linuxcncrsh"],
                         capture_output=True, text=True).stdout.split()
    if not out:
        run.kill()
        raise RuntimeError("linuxcncrsh not found to freeze")
    pid = int(out[0])
    os.kill(pid, signal.SIGSTOP)
    frozen = time.monotonic()
    try:
        _, err = run.communicate(timeout=10)
        took = time.monotonic() - frozen
    finally:
        os.kill(pid, signal.SIGCONT)
        if run.poll() is None:
            run.kill()
    report["hang"] = {"exit": run.returncode, "seconds_to_exit": round(took, 2),
                      "stderr": err.strip()}
    print(f"linuxcncrsh frozen mid-run: hexamill run exited {run.returncode} after "
          f"{took:.2f} s: {err.strip().splitlines()[-1] if err.strip() else ''}")
    if run.returncode != 1 or "disconnected" not in err or took > 2.0:
        raise RuntimeError("a hung linuxcncrsh was not reported as a disconnect in time")


def login(port, deadline):
    """A second client beside hexamill's (linuxcncrsh takes several), logged in and enabled."""
    rsh = lc.Rsh(port, deadline)
    rsh.sock.sendall(b"hello EMC hexamill-test 1.0\r\n")
    while not rsh.line().startswith("HELLO"):
        pass
    rsh.sock.sendall(b"set echo off\r\nset verbose on\r\n")
    rsh.drain(1.0)
    rsh.set("enable EMCTOO")
    return rsh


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
        rsh = login(port, deadline)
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
        rsh.sock.close()
        rsh = None
        check_mismatch(a, port, work, report)
        check_hang(a, proc, port, report)
        rsh = login(port, deadline + 30)  # for shut_down's `set estop on`
        ok = True
    except (RuntimeError, OSError, ValueError, KeyError, subprocess.TimeoutExpired) as e:
        print(f"FAIL: {e}")
    finally:
        logs = "" if ok else lc.script_logs(wall_start)
        lc.shut_down(proc, rsh, before, env)
        log.close()
        report["runtime_s"] = round(time.monotonic() - start, 1)
    return lc.finished_cleanly(ok, work, logs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hexamill", required=True)
    ap.add_argument("--program", required=True)
    ap.add_argument("--machine", default="")
    ap.add_argument("--default-machine", required=True,
                    help="the built-in machine's file (for the mismatch case without --machine)")
    # LinuxCNC blends corners its own way (G64 without P), HexaMill within the machine's
    # blendToleranceMm (0.05 mm for the paper machine): a poll inside a corner may see them
    # differ by up to about that; elsewhere the paths are the same line.
    ap.add_argument("--max-deviation", type=float, default=0.05,
                    help="max |planned leg - LinuxCNC joint| [mm]")
    ap.add_argument("--timeout", type=float, default=100,
                    help="seconds for start-up and the run; a forced shutdown takes at most ~75 s more")
    ap.add_argument("--report")
    a = ap.parse_args()

    a.program = os.path.abspath(a.program)
    return lc.run_test(a, run, "hexamill-linuxcnc-run-", {})


if __name__ == "__main__":
    sys.exit(main())
