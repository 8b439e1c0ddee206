#!/usr/bin/env python3
"""Runs the real LinuxCNC on the configuration `hexamill export-linuxcnc` writes and checks
that its genhexkins agrees with HexaMill's inverse kinematics: LinuxCNC is started headless
(DISPLAY = linuxcncrsh on a free port, uspace, not realtime), enabled, homed and sent MDI
poses across the workspace, tilted ones included; at each, LinuxCNC's joint positions must
equal `hexamill ik` of the pose within --tolerance (1e-3 mm).

  check_linuxcnc.py --hexamill BIN [--machine F] [--tolerance MM] [--report FILE.json]

Without LinuxCNC the script says so and exits 77 (CTest: skipped), unless CI=true or
HEXAMILL_ORACLE_REQUIRE=true, where that is a failure. Exit status: 0 pass, 1 fail.

Root: rtapi_app (setuid root) refuses to run when its real uid is 0 unless RTAPI_UID names a
fallback uid to drop to; as root the script sets RTAPI_UID to the uid of `nobody` (or of
SUDO_UID), and gives LinuxCNC a HOME owned by that uid (rtapi_app binds its socket
$HOME/.rtapi_fifo as the fallback uid). A normal user needs nothing beyond a HOME of its own
(see rtapi_env). Whatever happens, LinuxCNC is shut down (see shut_down: linuxcncrsh
`shutdown`, else ending linuxcncrsh, else killing every LinuxCNC process it started and
`halrun -U`), within --timeout + ~75 s, and the script fails if any of them is left.
"""

import argparse
import glob
import json
import os
import pwd
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

LOCKFILE = "/tmp/linuxcnc.lock"
LCNC_PROCS = ("rtapi_app", "milltask", "linuxcncsvr", "linuxcncrsh", "io")

# Tool-tip poses X Y Z [mm] A B C [deg] across the paper machine's workspace (the home pose
# is near the short end of the strokes, so most lie lower, where the legs are longer): to its
# edges, each angle alone (a swapped or mirrored angle fails), compound tilts (another order
# of the rotations fails), and back home. Every leg stays in [495, 735] mm along the way.
POSES = [
    (0, 0, 420, 0, 0, 0),
    (80, 0, 420, 0, 0, 0),
    (0, -80, 400, 0, 0, 0),
    (-60, 60, 380, 0, 0, 0),
    (0, 0, 400, 12, 0, 0),
    (0, 0, 400, 0, 12, 0),
    (0, 0, 400, 0, 0, 20),
    (40, -30, 410, 10, -8, 12),
    (-45, -35, 390, -9, 11, -15),
    (30, 45, 400, 14, 9, 0),
    (0, 0, 300, 0, 0, 0),
    (50, 50, 330, -10, 10, 10),
    (0, 0, 500, 0, 0, 0),
]


class Rsh:
    """A linuxcncrsh client: one request, one reply line (echo off)."""

    def __init__(self, port, deadline):
        self.buf = b""
        while True:
            try:
                self.sock = socket.create_connection(("127.0.0.1", port), timeout=2)
                break
            except OSError:
                if time.monotonic() > deadline:
                    raise RuntimeError(f"linuxcncrsh did not listen on port {port} in time")
                time.sleep(0.5)
        self.sock.settimeout(10)

    def line(self):
        while b"\n" not in self.buf:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise RuntimeError("linuxcncrsh closed the connection")
            self.buf += chunk
        text, self.buf = self.buf.split(b"\n", 1)
        return text.decode().strip()

    def ask(self, request):
        self.sock.sendall((request + "\r\n").encode())
        reply = self.line()
        while not reply:
            reply = self.line()
        return reply

    def set(self, request):
        reply = self.ask("set " + request)
        if "NAK" in reply:
            raise RuntimeError(f"linuxcncrsh refused 'set {request}': {reply}")
        return reply

    def drain(self, seconds):
        """Reads and drops whatever arrives within `seconds` (echoes of the handshake)."""
        self.sock.settimeout(seconds)
        try:
            while True:
                chunk = self.sock.recv(4096)
                if not chunk:
                    raise RuntimeError("linuxcncrsh closed the connection")
                self.buf += chunk
        except socket.timeout:
            pass
        finally:
            self.sock.settimeout(10)
        self.buf = b""

    def numbers(self, what):
        reply = self.ask("get " + what)
        return [float(v) for v in reply.split()[1:]]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def running_lcnc_pids():
    """LinuxCNC's processes that are alive (a zombie waiting for its parent is not)."""
    pids = []
    for name in LCNC_PROCS:  # one by one: pgrep refuses patterns over 15 characters
        out = subprocess.run(["pgrep", "-x", name], capture_output=True, text=True)
        pids += [int(p) for p in out.stdout.split() if not is_zombie(int(p))]
    return pids


def is_zombie(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] == "Z"
    except (OSError, IndexError):
        return True  # gone


def rtapi_env(work):
    """The environment of LinuxCNC: no X display; as root, rtapi_app's fallback uid and a
    socket folder that uid may write (its default, under $HOME, is root's)."""
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    # A HOME of its own: LinuxCNC keeps its tool table in $HOME/.tool.mmap, shared by milltask
    # and io, and every `rs274` (the oracle tests, run in parallel) rewrites the same file,
    # which kills milltask with SIGBUS. rtapi_app's socket, $HOME/.rtapi_fifo, goes there too.
    home = os.path.join(work, "home")
    os.makedirs(home)
    env["HOME"] = home
    if os.geteuid() == 0 and "RTAPI_UID" not in env:
        uid = int(os.environ.get("SUDO_UID") or pwd.getpwnam("nobody").pw_uid)
        os.chown(home, uid, -1)  # rtapi_app binds its socket as the fallback uid
        env["RTAPI_UID"] = str(uid)
        print(f"running as root: RTAPI_UID={uid} (rtapi_app's fallback uid), HOME={home}")
    return env


def wait_until(rsh, what, want, deadline, poll=0.2):
    while True:
        reply = rsh.ask("get " + what)
        if want(reply):
            return reply
        if time.monotonic() > deadline:
            raise RuntimeError(f"timed out waiting for {what}: last reply '{reply}'")
        time.sleep(poll)


def bring_up(rsh, deadline):
    # Echo is on and verbose off on a new connection: a set then gets its echo but no
    # reply. Turn both round first and drop what they produce; from then on, one line each.
    rsh.sock.sendall(b"hello EMC hexamill-test 1.0\r\n")
    reply = rsh.line()
    while not reply.startswith("HELLO"):
        reply = rsh.line()
    if not reply.startswith("HELLO ACK"):
        raise RuntimeError(f"hello refused: {reply}")
    rsh.sock.sendall(b"set echo off\r\nset verbose on\r\n")
    rsh.drain(1.0)
    rsh.set("enable EMCTOO")
    rsh.set("set_wait done")
    rsh.set("estop off")
    rsh.set("machine on")
    wait_until(rsh, "machine", lambda r: r.endswith("ON"), deadline)
    rsh.set("mode manual")
    rsh.set("home -1")
    wait_until(rsh, "joint_homed", lambda r: r.split()[1:] == ["YES"] * 6, deadline)
    rsh.set("mode mdi")


def check_home(rsh, hexamill, machine, home):
    """After homing, LinuxCNC's pose is the exported home and its joints `hexamill ik` of it."""
    errors = pending_errors(rsh)
    if errors:
        raise RuntimeError(f"LinuxCNC errors after homing: {'; '.join(errors)}")
    pose = rsh.numbers("abs_act_pos")[:6]
    joints = rsh.numbers("joint_pos")[:6]
    if max(abs(p - q) for p, q in zip(pose, home)) > 1e-4:
        raise RuntimeError(f"LinuxCNC's homed pose {pose} is not the home pose {home}")
    dev = max(abs(j - e) for j, e in zip(joints, ik(hexamill, machine, home)))
    print(f"homed at {pose}: |joints - ik| {dev:.2e} mm")
    if dev > 1e-3:
        raise RuntimeError(f"homed joints {joints} differ from hexamill ik by {dev} mm")


def ini_home(ini_path):
    with open(ini_path) as f:
        m = re.search(r"^\[TRAJ\][^[]*?^HOME = ([^\n]+)$", f.read(), re.M | re.S)
    return [float(v) for v in m.group(1).split()]


def ik(hexamill, machine, pose):
    args = [hexamill, "ik", *map(str, pose)] + (["--machine", machine] if machine else [])
    r = subprocess.run(args, capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise RuntimeError(f"hexamill ik {pose} failed: {r.stderr.strip()}")
    return [float(v) for v in r.stdout.split()]


def pending_errors(rsh):
    """LinuxCNC's queued error messages (each `get error` takes one)."""
    errors = []
    reply = rsh.ask("get error")
    while not reply.upper().endswith("ERROR OK") and len(errors) < 20:
        errors.append(reply)
        reply = rsh.ask("get error")
    return errors


def move_and_compare(rsh, hexamill, machine, pose, deadline):
    x, y, z, a, b, c = pose
    pending_errors(rsh)
    rsh.set(f"mdi G1 X{x} Y{y} Z{z} A{a} B{b} C{c} F3000")  # capped at the axis limits
    # The MDI is acknowledged once queued; it is done when the program status is idle again
    # at the target (or LinuxCNC refused it with an error).
    while True:
        status = rsh.ask("get program_status")
        actual = rsh.numbers("abs_act_pos")[:6]
        pose_dev = max(abs(p - q) for p, q in zip(actual, pose))
        if status.endswith("IDLE") and pose_dev <= 1e-4:
            break
        errors = pending_errors(rsh)
        if errors:
            raise RuntimeError(f"LinuxCNC refused or stopped G1 to {pose}: {'; '.join(errors)}")
        if time.monotonic() > deadline:
            raise RuntimeError(f"timed out moving to {pose}: {status}, at {actual}")
        time.sleep(0.1)
    joints = rsh.numbers("joint_pos")[:6]
    expected = ik(hexamill, machine, pose)
    ik_dev = max(abs(j - e) for j, e in zip(joints, expected))
    return pose_dev, ik_dev, joints, expected


def kill_pids(pids, sig):
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass


def shut_down(proc, rsh, before, env):
    """Stops this run's LinuxCNC, whatever state it is in: linuxcncrsh `shutdown` (the
    script then runs its own cleanup); else ending linuxcncrsh, which does the same; else the
    script's process group, and by pid every LinuxCNC process that was not running before
    (rtapi_app and linuxcncsvr run in sessions of their own), then `halrun -U`."""
    if rsh is not None:
        try:
            rsh.sock.settimeout(5)
            rsh.ask("set estop on")
            rsh.sock.sendall(b"shutdown\r\n")
        except (OSError, RuntimeError):
            pass
    try:
        proc.wait(timeout=20)
        return
    except subprocess.TimeoutExpired:
        print("LinuxCNC did not exit after shutdown; ending linuxcncrsh")
    out = subprocess.run(["pgrep", "-P", str(proc.pid), "-x", "linuxcncrsh"],
                         capture_output=True, text=True)
    kill_pids([int(p) for p in out.stdout.split()], signal.SIGTERM)
    try:
        proc.wait(timeout=15)
        return
    except subprocess.TimeoutExpired:
        print("LinuxCNC's script did not clean up; killing its processes")
    try:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait(timeout=10)
        kill_pids([p for p in running_lcnc_pids() if p not in before], signal.SIGTERM)
        time.sleep(2)
        kill_pids([p for p in running_lcnc_pids() if p not in before], signal.SIGKILL)
        subprocess.run(["halrun", "-U"], env=env, capture_output=True, timeout=15)
        remove_stale_shm()
    finally:
        if os.path.exists(LOCKFILE):
            os.remove(LOCKFILE)


def remove_stale_shm():
    """Removes LinuxCNC's shared memory segments that no process holds any more (what its
    script's cleanup does, when the script could not): RTAPI (key 100), HAL ('HAL2', 'HHL4')
    and the NML buffers of linuxcnc.nml."""
    keys = {100, 0x48414C32, 0x48484C34}
    try:
        with open("/usr/share/linuxcnc/linuxcnc.nml") as f:
            for line in f:
                parts = line.split()
                if len(parts) > 9 and parts[0] == "B" and parts[2] == "SHMEM" and parts[9].isdigit():
                    keys.add(int(parts[9]))
    except OSError:
        pass
    out = subprocess.run(["ipcs", "-m"], capture_output=True, text=True).stdout
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 6 and parts[0].startswith("0x") and int(parts[0], 16) in keys \
                and parts[5] == "0":
            subprocess.run(["ipcrm", "-m", parts[1]], capture_output=True)


def script_logs(since):
    text = ""
    for path in sorted(glob.glob("/tmp/linuxcnc.print.*") + glob.glob("/tmp/linuxcnc.debug.*")):
        try:
            if os.path.getmtime(path) >= since - 1:
                with open(path, errors="replace") as f:
                    text += f"--- {path} ---\n" + f.read()[-3000:]
        except OSError:
            pass
    return text


def finished_cleanly(ok, work, logs):
    """The end of every real-LinuxCNC test: fails if a LinuxCNC process is left running, and
    on failure prints the tail of LinuxCNC's output and the scripts' logs."""
    left = running_lcnc_pids()
    if left:
        print(f"FAIL: LinuxCNC processes left running: {left}")
        ok = False
    if not ok:
        with open(os.path.join(work, "linuxcnc.log")) as f:
            print("--- linuxcnc output ---\n" + f.read()[-4000:] + logs)
    return ok


def run(a, work, report):
    port = free_port()
    cfg = os.path.join(work, "cfg")
    args = [a.hexamill, "export-linuxcnc", "--out", cfg, "--port", str(port)]
    if a.machine:
        args += ["--machine", a.machine]
    subprocess.run(args, check=True, capture_output=True, timeout=60)
    if os.geteuid() == 0:
        os.chmod(work, 0o755)  # rtapi_app runs as the fallback uid
    env = rtapi_env(work)
    before = set(running_lcnc_pids())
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
        rsh = Rsh(port, min(deadline, time.monotonic() + 90))
        bring_up(rsh, deadline)
        report["startup_s"] = round(time.monotonic() - start, 1)
        check_home(rsh, a.hexamill, a.machine, ini_home(os.path.join(cfg, "hexamill.ini")))
        worst_ik = worst_pose = 0.0
        for pose in POSES:
            pose_dev, ik_dev, joints, expected = move_and_compare(
                rsh, a.hexamill, a.machine, pose, deadline)
            worst_ik, worst_pose = max(worst_ik, ik_dev), max(worst_pose, pose_dev)
            report["poses"].append({"pose": pose, "linuxcnc_joints": joints,
                                    "hexamill_ik": expected, "ik_dev_mm": ik_dev,
                                    "pose_dev": pose_dev})
            print(f"pose {pose}: |joints - ik| {ik_dev:.2e} mm, |pose - target| {pose_dev:.2e}")
        report["max_ik_dev_mm"] = worst_ik
        report["max_pose_dev"] = worst_pose
        ok = worst_ik <= a.tolerance and worst_pose <= a.tolerance
        print(f"max |LinuxCNC joints - hexamill ik| = {worst_ik:.3e} mm over {len(POSES)} poses "
              f"(tolerance {a.tolerance}); max pose error {worst_pose:.3e}")
    except (RuntimeError, OSError, ValueError) as e:
        print(f"FAIL: {e}")
    finally:
        # LinuxCNC's script logs (without a tty) to /tmp/linuxcnc.{print,debug}.*, removed at
        # its cleanup: keep them for the failure report.
        logs = "" if ok else script_logs(wall_start)
        shut_down(proc, rsh, before, env)
        log.close()
        report["runtime_s"] = round(time.monotonic() - start, 1)
    return finished_cleanly(ok, work, logs)


def run_test(a, run, prefix, report):
    """What every LinuxCNC test does around its run(a, work, report): skips (77) without
    LinuxCNC unless CI=true or HEXAMILL_ORACLE_REQUIRE=true, refuses to start a second
    LinuxCNC, gives the run a work folder, and writes `report` to --report whatever happens."""
    require = "true" in (os.environ.get("CI", ""), os.environ.get("HEXAMILL_ORACLE_REQUIRE", ""))
    if not shutil.which("linuxcnc") or not shutil.which("linuxcncrsh"):
        msg = "LinuxCNC (linuxcnc, linuxcncrsh) is not installed: scripts/install-deps test"
        print(msg + ("" if require else "; skipped"))
        return 1 if require else 77
    if os.path.exists(LOCKFILE):
        if running_lcnc_pids():
            print(f"FAIL: another LinuxCNC is running ({LOCKFILE}); not starting a second one "
                  "(its script would shut the other down)")
            return 1
        os.remove(LOCKFILE)  # stale: no LinuxCNC process is left
    work = tempfile.mkdtemp(prefix=prefix)
    try:
        ok = run(a, work, report)
    finally:
        if a.report:
            with open(a.report, "w") as f:
                json.dump(report, f, indent=1)
        shutil.rmtree(work, ignore_errors=True)
    print(f"runtime {report.get('runtime_s')} s")
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hexamill", required=True)
    ap.add_argument("--machine", default="")
    ap.add_argument("--tolerance", type=float, default=1e-3)
    ap.add_argument("--timeout", type=float, default=100,
                    help="seconds for start-up and moves; a forced shutdown takes at most ~75 s more")
    ap.add_argument("--report")
    a = ap.parse_args()

    return run_test(a, run, "hexamill-linuxcnc-", {"poses": []})


if __name__ == "__main__":
    sys.exit(main())
