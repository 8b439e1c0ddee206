#!/usr/bin/env python3
"""Runs every HexaMill benchmark of a Release build and prints all figures as one JSON object.

    run_benchmarks.py BUILD_DIR [--quick] [--huge] [--out FILE] [--gui auto|xvfb|offscreen|off]

Each benchmark executable runs in its own process; its peak resident memory comes from the
kernel (wait4), so every area gets its own peak RSS. The summary maps the figures onto the
targets of the performance issue and says which are met. --huge adds the 10^7-line sizes
(minutes, several GB); --quick runs each benchmark once for a smoke check (figures noisy).
"""

import argparse
import datetime
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile

# (executable, benchmark filter): validation runs one size per process, so that each size's
# peak RSS is its own (the benchmark keeps every generated program text it has made).
BENCHMARKS = [
    ("bench_kinematics", None),
    ("bench_parse", None),
    ("bench_validate", "BM_Validate/10000/"),
    ("bench_validate", "BM_Validate/100000/"),
    ("bench_validate", "BM_Validate/1000000/"),
    ("bench_validate", "BM_ValidateHuge/"),
    # Streamed (validateReport(), what `hexamill validate` runs): the memory targets.
    ("bench_validate", "BM_ValidateStream/100000/"),
    ("bench_validate", "BM_ValidateStream/1000000/"),
    ("bench_validate", "BM_ValidateStreamHuge/"),
    ("bench_validate", "BM_Workspace"),
    # Canned cycles against plain G1 moves: one process, so that the ratio compares like with like.
    ("bench_validate", "BM_Validate(DrillCycles|DrillExplicit|PlainG1)/"),
    ("bench_validate", "BM_ValidateProfile/"),
    ("bench_simulate", None),
    ("bench_pathgeometry", None),
]


def base_name(name):
    """A benchmark's name without the option parts Google Benchmark appends."""
    parts = [p for p in name.split("/")
             if ":" not in p and p not in ("process_time", "real_time")]
    return "/".join(parts)


def run_measured(cmd, env=None, timeout=3600):
    """Runs cmd; returns (exit code, stdout, stderr, peak RSS in MB, wall seconds)."""
    start = datetime.datetime.now()
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, stdout=out, stderr=err, env=env)
        try:
            _, status, usage = os.wait4(proc.pid, 0)
        except KeyboardInterrupt:
            proc.kill()
            raise
        proc.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        wall = (datetime.datetime.now() - start).total_seconds()
        return (proc.returncode, out.read().decode(errors="replace"),
                err.read().decode(errors="replace"), usage.ru_maxrss / 1024.0, wall)


def machine_info():
    info = {"os": platform.platform(), "python": platform.python_version()}
    try:
        with open("/proc/cpuinfo") as f:
            text = f.read()
        model = re.search(r"^model name\s*:\s*(.*)$", text, re.M)
        info["cpu"] = model.group(1) if model else platform.processor()
        flags = re.search(r"^flags\s*:\s*(.*)$", text, re.M)
        if flags:
            fl = flags.group(1).split()
            info["simd"] = [f for f in ("sse4_2", "avx", "avx2", "fma", "avx512f") if f in fl]
    except OSError:
        pass
    info["logical_cpus"] = os.cpu_count()
    try:
        with open("/proc/meminfo") as f:
            total = re.search(r"MemTotal:\s*(\d+)", f.read())
            info["memory_GiB"] = round(int(total.group(1)) / 1024 / 1024, 1)
    except OSError:
        pass
    try:
        load = os.getloadavg()
        info["load_average_1min_at_start"] = round(load[0], 2)
    except OSError:
        pass
    return info


def find(results, bench, name):
    for key, r in results.items():
        if key.split("[")[0] != bench:
            continue
        for b in r.get("benchmarks", []):
            if base_name(b.get("name", "")) == name and not b.get("error_occurred"):
                return b
    return None


def to_seconds(b, key="real_time"):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
    return b[key] * scale


def run_memory(bench_dir, sizes, env, failed):
    """bench_memory per size (its own process each): bytes per area, heap peaks, peak RSS."""
    exe = os.path.join(bench_dir, "bench_memory")
    if not os.access(exe, os.X_OK):
        failed.append("bench_memory: not built")
        return {}
    memory = {}
    for lines, mode in [(n, m) for n in sizes for m in ("whole", "stream")]:
        print(f"run_benchmarks: bench_memory {lines} {mode} ...", file=sys.stderr, flush=True)
        code, out, err, rss, wall = run_measured(
            [exe, str(lines)] + (["--stream"] if mode == "stream" else []), env)
        try:
            data = json.loads(out)
        except json.JSONDecodeError:
            data = None
        if code != 0 or data is None:
            failed.append(f"bench_memory {lines}: exit {code}: {err.strip()[-400:]}")
            continue
        # Its own figure (getrusage at the end): wait4's counts the forked Python before exec.
        data["peak_rss_MB"] = data.get("peakRssMB", rss)
        data["wall_s"] = wall
        memory[str(lines) if mode == "whole" else f"{lines} stream"] = data
    return memory


def summarise(results, gui, memory=None):
    """The figures the issue asks for, with their targets."""
    s = {}
    targets = []

    def target(name, value, limit, better="lower", unit=""):
        if value is None:
            targets.append({"figure": name, "value": None, "target": limit, "met": None})
            return
        met = value <= limit if better == "lower" else value >= limit
        targets.append({"figure": name, "value": round(value, 4), "target": limit,
                        "unit": unit, "met": met})

    b = find(results, "bench_kinematics", "BM_IkScalar")
    s["ik_scalar_ns_per_pose"] = b and to_seconds(b, "cpu_time") * 1e9
    b = find(results, "bench_kinematics", "BM_IkReference")
    s["ik_reference_eigen_ns_per_pose"] = b and to_seconds(b, "cpu_time") * 1e9
    b = find(results, "bench_kinematics", "BM_IkBatched/4096")
    s["ik_batched_ns_per_pose"] = b and to_seconds(b, "cpu_time") * 1e9 / 4096
    s["ik_batched_isa"] = b and {0: "scalar", 1: "avx2", 2: "avx512"}.get(int(b.get("isa", 0)))
    b = find(results, "bench_kinematics", "BM_FkWarm")
    s["fk_warm_us"] = b and to_seconds(b, "cpu_time") * 1e6
    s["fk_warm_iterations"] = b and b.get("iterations")
    s["fk_warm_failures"] = b and b.get("failures")
    b = find(results, "bench_kinematics", "BM_FkCold")
    s["fk_cold_us"] = b and to_seconds(b, "cpu_time") * 1e6
    s["fk_cold_iterations"] = b and b.get("iterations")
    s["fk_cold_failures"] = b and b.get("failures")
    b = find(results, "bench_parse", "BM_ParseProgram")
    s["parse_MB_per_s"] = b and b.get("MB/s")
    b = find(results, "bench_parse", "BM_LanguageWhileLoop/1000000")
    s["language_while_1M_moves_s"] = b and to_seconds(b)
    b = find(results, "bench_parse", "BM_LanguageExpressions")
    s["language_expressions_MB_per_s"] = b and b.get("MB/s")
    b = find(results, "bench_parse", "BM_ParseFile")
    s["parse_file_MB_per_s"] = b and b.get("MB/s")
    scaling = []
    for lines in (10000, 100000, 1000000, 10000000):
        p = find(results, "bench_parse", f"BM_ParseScaling/{lines}")
        v = find(results, "bench_validate", f"BM_Validate/{lines}") or find(
            results, "bench_validate", f"BM_ValidateHuge/{lines}")
        if not p and not v:
            continue
        row = {"lines": lines}
        if p:
            row["parse_s"] = to_seconds(p, "cpu_time")
            row["parse_ns_per_line"] = row["parse_s"] / lines * 1e9
        if v:
            row["validate_s"] = to_seconds(v)
            row["validate_cpu_s"] = to_seconds(v, "cpu_time")
            row["validate_us_per_line"] = row["validate_s"] / lines * 1e6
            row["validate_peak_rss_MB"] = v.get("peakRssMB")
        vs = find(results, "bench_validate", f"BM_ValidateStream/{lines}") or find(
            results, "bench_validate", f"BM_ValidateStreamHuge/{lines}")
        if vs:
            row["stream_validate_s"] = to_seconds(vs)
            row["stream_validate_cpu_s"] = to_seconds(vs, "cpu_time")
            row["stream_validate_peak_rss_MB"] = vs.get("peakRssMB")
            row["stream_largest_window_pieces"] = vs.get("largestWindow")
        scaling.append(row)
    s["scaling"] = scaling
    v1m = next((r for r in scaling if r["lines"] == 1000000 and "validate_s" in r), None)
    s["validate_1M_lines_s"] = v1m and v1m["validate_s"]
    s["validate_1M_lines_whole_peak_rss_MB"] = v1m and v1m["validate_peak_rss_MB"]
    # The memory targets are for `hexamill validate`, which streams (validateReport()).
    v1s = next((r for r in scaling if r["lines"] == 1000000 and "stream_validate_s" in r), None)
    s["validate_1M_lines_peak_rss_MB"] = v1s and v1s["stream_validate_peak_rss_MB"]
    s["validate_1M_lines_stream_over_whole_cpu"] = v1m and v1s and (
        v1s["stream_validate_cpu_s"] / v1m["validate_cpu_s"])
    # Canned cycles: CPU time per motion against plain G1 in the same process (a ratio, so that
    # a loaded machine does not matter much); per hole too (a G81 hole is three motions here).
    drill = find(results, "bench_validate", "BM_ValidateDrillCycles/100000")
    explicit = find(results, "bench_validate", "BM_ValidateDrillExplicit/100000")
    g1 = find(results, "bench_validate", "BM_ValidatePlainG1/300000")

    def per_motion(b):
        return to_seconds(b, "cpu_time") / b["motions"]

    s["drill_1e5_holes_validate_cpu_s"] = drill and to_seconds(drill, "cpu_time")
    s["drill_per_motion_over_g1"] = drill and g1 and per_motion(drill) / per_motion(g1)
    s["drill_per_hole_over_g1_move"] = drill and g1 and (
        to_seconds(drill, "cpu_time") / drill["holes"] / per_motion(g1))
    s["drill_explicit_per_motion_over_g1"] = explicit and g1 and (
        per_motion(explicit) / per_motion(g1))
    b = find(results, "bench_validate", "BM_Workspace")
    s["workspace_points_per_s"] = b and b.get("pointsPerS")
    # Cutter compensation: 10^5 compensated G1 moves against the same moves plain, in one run
    # (a ratio, which means something on a loaded machine too).
    plain = find(results, "bench_validate", "BM_ValidateProfile/100000/0")
    comp = find(results, "bench_validate", "BM_ValidateProfile/100000/1")
    s["validate_compensated_over_plain_per_move"] = (
        plain and comp and to_seconds(comp) / to_seconds(plain))
    for case in ("square", "fiveAxis"):
        b = find(results, "bench_simulate", f"BM_Simulate/{case}")
        s[f"simulate_{case}_real_time_factor"] = b and b.get("realTimeFactor")
        b = find(results, "bench_simulate", f"BM_SimulateRealistic/{case}")
        s[f"simulate_{case}_realistic_real_time_factor"] = b and b.get("realTimeFactor")
    ideal = s["simulate_fiveAxis_real_time_factor"]
    real = s["simulate_fiveAxis_realistic_real_time_factor"]
    s["simulate_realistic_over_ideal"] = ideal and real and real / ideal
    b = find(results, "bench_pathgeometry", "BM_BuildPathGeometry/0")
    s["path_geometry_1M_lines_single_thread_s"] = (
        to_seconds(find(results, "bench_pathgeometry", "BM_BuildPathGeometry/1"))
        if find(results, "bench_pathgeometry", "BM_BuildPathGeometry/1") else None)
    p = find(results, "bench_pathgeometry", "BM_PickPath")
    s["path_pick_ms"] = p and to_seconds(p) * 1e3
    s["path_geometry_1M_lines_s"] = b and to_seconds(b)
    s["path_geometry_MB"] = b and b.get("geometry_MB")
    # The display level of detail (issue 17 item 1): the index over the whole path, one level,
    # and the error measured on the drawn level against a pixel at its camera.
    b = find(results, "bench_pathgeometry", "BM_PathLodIndex")
    s["path_lod_index_ms"] = b and to_seconds(b) * 1e3
    b = find(results, "bench_pathgeometry", "BM_PathLodLevel")
    s["path_lod_level_ms"] = b and to_seconds(b) * 1e3
    s["path_lod_vertices_drawn"] = b and b.get("vertices_drawn")
    s["path_lod_vertices_full"] = b and b.get("vertices_full")
    s["path_lod_measured_error_px"] = b and b.get("measured_error_px")
    s["path_lod_error_bound_px"] = b and b.get("error_bound_px")
    for name, r in results.items():
        s.setdefault("peak_rss_MB", {})[name] = round(r.get("peak_rss_MB", 0), 1)
    # Where a validation's memory goes (bench_memory): bytes per program line by area, and the
    # peak beyond the program text (the file's bytes, which a validation from a file maps).
    for lines, m in (memory or {}).items():
        s.setdefault("memory", {})[lines] = {
            "peak_rss_MB": round(m["peak_rss_MB"], 1),
            "heap_peak_bytes_per_line_beyond_text": m["heap"]["validatePeakPerLine"],
            "bytes_per_line": {a["area"]: a["bytesPerLine"] for a in m["areas"]},
            "sizeof": m.get("sizeof"),
            "stream": m.get("stream"),
            "report_digest": m.get("reportDigest"),
        }
    m1 = (memory or {}).get("1000000 stream")
    s["validate_1M_lines_heap_bytes_per_line"] = m1 and m1["heap"]["validatePeakPerLine"]
    mw = (memory or {}).get("1000000")
    s["validate_1M_lines_whole_heap_bytes_per_line"] = mw and mw["heap"]["validatePeakPerLine"]
    s["validate_1M_lines_stream_report_equal"] = mw and m1 and (
        mw.get("reportDigest") == m1.get("reportDigest"))
    v10s = next((r for r in scaling if r["lines"] == 10000000 and "stream_validate_s" in r),
                None)
    m10 = (memory or {}).get("10000000 stream")
    s["validate_10M_lines_peak_rss_MB"] = (v10s and v10s["stream_validate_peak_rss_MB"]) or (
        m10 and m10["peak_rss_MB"])
    v10m = next((r for r in scaling if r["lines"] == 10000000 and "validate_s" in r), None)
    s["validate_10M_lines_whole_peak_rss_MB"] = v10m and v10m["validate_peak_rss_MB"]
    if gui:
        s["gui"] = gui

    target("IK scalar [ns/pose]", s["ik_scalar_ns_per_pose"], 40)
    target("IK batched [ns/pose]", s["ik_batched_ns_per_pose"], 8)
    target("FK warm [us]", s["fk_warm_us"], 1.0)
    target("FK warm iterations", s["fk_warm_iterations"], 3)
    target("FK cold, home start [us]", s["fk_cold_us"], 2.0)
    target("FK failures", (s["fk_warm_failures"] or 0) + (s["fk_cold_failures"] or 0)
           if s["fk_warm_us"] is not None else None, 0)
    target("parse [MB/s]", s["parse_MB_per_s"], 300, "higher")
    target("language: 10^6-move while loop [s]", s["language_while_1M_moves_s"], 0.3)
    target("validate 10^6 lines [s]", s["validate_1M_lines_s"], 2.0)
    target("validate 10^6 lines peak RSS, streamed [MB]", s["validate_1M_lines_peak_rss_MB"], 150)
    target("validate 10^6 lines, streamed: peak heap per line beyond the file [B]",
           s["validate_1M_lines_heap_bytes_per_line"], 150)
    target("validate 10^7 lines peak RSS, streamed [MB]", s["validate_10M_lines_peak_rss_MB"],
           1500)
    target("validate 10^6 lines: streamed report = whole report (digest)",
           1 if s["validate_1M_lines_stream_report_equal"] else 0, 1, "higher")
    target("validate 10^6 lines: streamed / whole CPU time",
           s["validate_1M_lines_stream_over_whole_cpu"], 1.05)
    target("10^5 G81 holes: validation CPU per motion / plain G1",
           s["drill_per_motion_over_g1"], 2.0)
    target("10^5 G81 holes: validation CPU per hole / plain G1 move",
           s["drill_per_hole_over_g1_move"], 2.0)
    target("validate 10^5 compensated moves / plain G1 moves",
           s["validate_compensated_over_plain_per_move"], 2.0)
    # Both with forward kinematics on every 1 ms control sample: issue 17 (ideal drive) and
    # issue 19 (the realistic profile: noise, ADC, friction, backlash, current limit, load).
    target("path level of detail: measured error [px]", s["path_lod_measured_error_px"], 1.0)
    target("path level of detail: one level of 10^6 lines [ms]", s["path_lod_level_ms"], 100)
    target("path level of detail: index of 10^6 lines [ms]", s["path_lod_index_ms"], 1000)
    target("simulation real-time factor, ideal, FK every sample (five-axis)",
           s["simulate_fiveAxis_real_time_factor"], 3000, "higher")
    target("simulation real-time factor, realistic, FK every sample (five-axis)",
           s["simulate_fiveAxis_realistic_real_time_factor"], 2000, "higher")
    for mode, g in (gui or {}).items():
        if not g.get("runs"):
            continue
        run = g["runs"][0]
        drawn = run.get("drop_to_path_drawn_s", -1)
        validated = run.get("drop_to_validated_s", -1)
        what = "validated" + (" and drawn" if g.get("view3d") else ", no 3D view")
        target(f"GUI {mode}: drop to {what} [s]",
               max(validated, drawn) if validated >= 0 else None, 3.0)
        target(f"GUI {mode}: worst event-loop gap [ms]", run.get("worst_event_loop_gap_ms"), 100)
        if "orbit_worst_event_loop_gap_ms" in run:
            # Issue 17 item 1: a 5 s orbit of the drawn path, one drag move every 16 ms.
            target(f"GUI {mode}: orbit, worst event-loop gap [ms]",
                   run.get("orbit_worst_event_loop_gap_ms"), 100)
            moves = run.get("orbit_moves")
            target(f"GUI {mode}: orbit, drag moves handled in {run.get('orbit_s', 5):g} s",
                   moves, int(0.8 * run.get("orbit_s", 5) * 1000 / 16), "higher")
            target(f"GUI {mode}: drawn path, error bound [px]", run.get("error_bound_px"), 1.0)
        target(f"GUI {mode}: peak RSS [MB]", g.get("peak_rss_MB"),
               500 if mode == "xvfb" else 350)
    return s, targets


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build_dir")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--huge", action="store_true")
    ap.add_argument("--out")
    ap.add_argument("--gui", default="auto", choices=["auto", "xvfb", "offscreen", "off"])
    args = ap.parse_args()

    bench_dir = os.path.join(args.build_dir, "tests", "bench")
    env = dict(os.environ)
    if args.huge:
        env["HEXAMILL_BENCH_HUGE"] = "1"
    results = {}
    failed = []
    for name, bench_filter in BENCHMARKS:
        if bench_filter in ("BM_ValidateHuge/", "BM_ValidateStreamHuge/") and not args.huge:
            continue
        exe = os.path.join(bench_dir, name)
        key = f"{name}[{bench_filter}]" if bench_filter else name
        if not os.access(exe, os.X_OK):
            failed.append(f"{name}: not built")
            continue
        cmd = [exe, "--benchmark_format=json"]
        if bench_filter:
            cmd.append(f"--benchmark_filter={bench_filter}")
        if args.quick:
            cmd += ["--benchmark_min_time=0.01"]
        print(f"run_benchmarks: {key} ...", file=sys.stderr, flush=True)
        code, out, err, rss, wall = run_measured(cmd, env)
        try:
            data = json.loads(out)
        except json.JSONDecodeError:
            data = {}
        for b in data.get("benchmarks", []):
            if b.get("error_occurred") and "HEXAMILL_BENCH_HUGE" not in b.get("error_message", ""):
                failed.append(f"{name}: {b['name']}: {b.get('error_message')}")
        if code != 0:
            failed.append(f"{name}: exit {code}: {err.strip()[-400:]}")
        results[key] = {"benchmarks": data.get("benchmarks", []),
                         "context": data.get("context", {}),
                         "peak_rss_MB": rss, "wall_s": wall}

    # The GUI end to end: offscreen (no OpenGL: validation and the window, the 3D view off) and
    # under xvfb (Mesa's software rasteriser draws the path on the GUI thread).
    gui = {}
    exe = os.path.join(bench_dir, "bench_gui_open")
    modes = []
    if args.gui in ("auto", "offscreen"):
        modes.append("offscreen")
    if args.gui in ("auto", "xvfb") and shutil.which("xvfb-run"):
        modes.append("xvfb")
    if modes and not os.access(exe, os.X_OK):
        failed.append("bench_gui_open: not built (needs the ui library)")
        modes = []
    for mode in modes:
        print(f"run_benchmarks: bench_gui_open ({mode}) ...", file=sys.stderr, flush=True)
        lines = "100000" if args.quick else "1000000"
        genv = dict(env)
        if mode == "xvfb":
            genv["QT_QPA_PLATFORM"] = "xcb"
            cmd = ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", exe, lines]
            # With openbox when it is installed (frames and focus as on a desktop).
            wm = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "ui",
                              "with_window_manager.sh")
            if shutil.which("openbox") and os.path.exists(wm):
                cmd = ["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24", "sh", wm, exe, lines]
        else:
            genv["QT_QPA_PLATFORM"] = "offscreen"
            cmd = [exe, lines]
        code, out, err, rss, wall = run_measured(cmd, genv)
        try:
            data = json.loads(out[out.index("{"):])
        except (ValueError, json.JSONDecodeError):
            data = None
        if code != 0 or data is None:
            failed.append(f"bench_gui_open ({mode}): exit {code}: {err.strip()[-400:]}")
        else:
            gui[mode] = data

    memory = run_memory(bench_dir, [1000000] + ([10000000] if args.huge else []), env, failed)
    summary, targets = summarise(results, gui, memory)
    report = {
        "hexamill_benchmarks": 1,
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": machine_info(),
        "build": {"dir": os.path.abspath(args.build_dir),
                  "library_build_type": next((r["context"].get("library_build_type")
                                              for r in results.values() if r["context"]), None)},
        "mode": "quick" if args.quick else ("huge" if args.huge else "full"),
        "summary": summary,
        "targets": targets,
        "failures": failed,
        "results": results,
        "memory": memory,
    }
    text = json.dumps(report, indent=2)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + "\n")
    print(text)
    for t in targets:
        mark = {True: "met", False: "MISSED", None: "n/a"}[t["met"]]
        print(f"  {t['figure']:<44} {t['value']!s:>12}  target {t['target']:<8} {mark}",
              file=sys.stderr)
    for f in failed:
        print(f"run_benchmarks: FAILED {f}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
