#!/usr/bin/env python3
"""The paper's scenes end to end: `python3 -m fracture simulate` on each, one table.

Runs each named scene (default: all seven) in its own process,

    python3 -m fracture simulate SCENE --out TMP/SCENE --no-pictures [--end-time T]

reads TMP/SCENE/summary.json and prints the mesh before and after, fracture events,
fragments, steps, simulated and wall time, tet-steps per second and the minutes of
computation per simulated second beside Table 1 of O'Brien & Hodgins 1999 (an SGI O2,
195 MHz R10000, one processor) with the ratio paper / ours. The wall time is the
simulation's own (`summary.json`), without TetGen and the process start. A second table
says where it went: forces, fracture test, splits, surface rebuilt after splits, contact,
damping solve, update, and frames with their output.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 bench/bench_scenes.py \
        [SCENE ...] [--end-time T] [--timeout S] [--markdown] [--keep DIR] [--pictures]
        [--compare-damping | --spread C,C,...]

--end-time T  simulated seconds for every scene (default: each scene's own end time).
--timeout S   wall seconds allowed per scene (default 1800); a scene over it is killed.
--markdown    also print the table as Markdown.
--keep DIR    write the scenes' output folders under DIR instead of a temporary folder.
--pictures    also render the pictures, animation and .vdb of each scene (with --keep, to see them).
--compare-damping  instead: each damped scene's first 5 ms (or --end-time) with explicit and with
              implicit damping, in the same run: steps, wall time, fracture events and fragments,
              and the speed-up (the budget: >= 10x, events and fragments within 10 %).

--spread C,C,...  instead: each scene at these Courant numbers (nearly the same set-up, so
              one draw each of how it breaks), each run's frames checked by
              `python3 -m fracture check`: pieces of at least 1 %, the deepest vertex inside
              another piece (median surface edges; the budget 0.1) and in how many frames it is
              over 0.1, the same for the points along the surface edges, inverted tets, frames
              with the remesher's invariants broken; then per
              scene the range of the pieces and how many runs keep the budget.

A scene whose run fails (non-zero exit, or over the timeout) gets a row saying "failed" with
the last error line of its stderr ("fracture simulate X failed: ...").
The SMP backend is the one VTK_SMP_BACKEND_IN_USE names (the command line's default:
STDThread, for loops of at least 20,000 tets or nodes, or 500 contact surface points).
"""
import argparse
import json
import math
import os
import platform
import re
import subprocess
import sys
import tempfile
import time

from fracture.scenes import SCENES

HEADERS = ["scene", "tets before -> after", "nodes after", "fracture events", "fragments",
           "steps", "simulated time (s)", "wall time (s)", "tet-steps/s",
           "min/sim s (ours)", "min/sim s (paper)", "paper/ours"]
RIGHT = [False] + [True] * (len(HEADERS) - 1)  # numbers to the right


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def last_error_line(stderr):
    """The CLI's "fracture ... failed: ..." line, else the last non-empty line of stderr.

    Progress lines are rewritten in place with carriage returns: split on those too."""
    lines = [l.strip() for l in stderr.replace("\r", "\n").split("\n") if l.strip()]
    for i in range(len(lines) - 1, -1, -1):
        line = lines[i]
        if line.startswith("fracture:"):
            return line
        if " failed:" in line:
            # A VTK error runs over two lines, "ERROR: In FILE, line N" then
            # "vtkClass (0x...): text", and the CLI joins the next errors on with spaces.
            location = re.compile(r"ERROR: In .*, line \d+$")
            if location.search(line) and i + 1 < len(lines):
                line = location.sub("", line) + lines[i + 1]
            line = re.sub(r"\b\w+ \(0x[0-9a-fA-F]+\): ", "", line)
            return line.split(" ERROR: In ")[0].strip()
    return lines[-1] if lines else "(no message on stderr)"


def run_scene(name, out, end_time, timeout, pictures=False, extra=()):
    """(summary dict or None, error message or None) of one scene's run."""
    command = [sys.executable, "-m", "fracture", "simulate", name, "--out", out, *extra]
    if not pictures:
        command.append("--no-pictures")
    if end_time is not None:
        command += ["--end-time", repr(end_time)]
    print(f"running {name}: {' '.join(command[1:])}", file=sys.stderr, flush=True)
    start = time.perf_counter()
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              timeout=timeout)
    except subprocess.TimeoutExpired:  # subprocess.run has killed the child
        print(f"  {name}: timed out after {timeout:g} s", file=sys.stderr, flush=True)
        return None, f"timed out after {timeout:g} s (killed)"
    seconds = time.perf_counter() - start
    summary = None
    path = os.path.join(out, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            summary = json.load(f)
    if done.returncode != 0:
        message = last_error_line(done.stderr)
        print(f"  {name}: exit {done.returncode} after {seconds:.1f} s: {message}",
              file=sys.stderr, flush=True)
        return summary, f"exit {done.returncode}: {message}"
    if summary is None:
        return None, "no summary.json written"
    print(f"  {name}: done in {seconds:.1f} s", file=sys.stderr, flush=True)
    return summary, None


def number(value, digits=3):
    """Compact: integers with thousands separators, others with `digits` significant digits."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if isinstance(value, int):
        return f"{value:,}"
    return f"{value:.{digits}g}" if abs(value) < 10 ** digits else f"{value:,.0f}"


def row_of(name, summary, error):
    """The table cells of one scene; a failed one holds its message in the second cell."""
    paper = SCENES[name].paper_minutes_per_second
    if error is not None:
        partial = ""
        if summary and summary.get("steps"):
            partial = (f" (stopped after {summary['steps']:,} steps, "
                       f"t = {number(summary.get('simulated_time'))} s)")
        return [name, f"failed: {error}{partial}"], True
    ours = summary.get("minutes_per_simulated_second")
    ratio = paper / ours if ours and not math.isnan(paper) else None
    return [name,
            f"{summary['tets_initial']:,} -> {summary['tets_final']:,}",
            number(summary["nodes_final"]),
            number(summary["fracture_events"]),
            number(summary["fragments"]),
            number(summary["steps"]),
            number(summary["simulated_time"]),
            number(summary["wall_time"]),
            number(summary.get("tet_steps_per_second")),
            number(ours),
            number(paper),
            number(ratio)], False


def plain_table(rows):
    """Aligned columns; a failed row's message runs on past the columns, not widening them."""
    widths = [len(h) for h in HEADERS]
    for cells, failed in rows:
        for k, cell in enumerate(cells if not failed else cells[:1]):
            widths[k] = max(widths[k], len(cell))

    def line(cells):
        return "  ".join(c.rjust(w) if right else c.ljust(w)
                         for c, w, right in zip(cells, widths, RIGHT)).rstrip()
    out = [line(HEADERS), "  ".join("-" * w for w in widths)]
    for cells, failed in rows:
        out.append(line(cells[:1]) + "  " + cells[1] if failed else line(cells))
    return "\n".join(out)


def markdown_table(rows):
    out = ["| " + " | ".join(HEADERS) + " |",
           "|" + "|".join("---:" if right else ":---" for right in RIGHT) + "|"]
    for cells, failed in rows:
        if failed:
            cells = cells + [""] * (len(HEADERS) - len(cells))
        out.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(out)


def print_runs(headers, rows, markdown, text_columns):
    """One row a run (a failed run's message in its third cell), aligned, then as Markdown with
    the first text_columns to the left; 1 if a run failed, else 0."""
    widths = [max([len(h)] + [len(r[k]) for r in rows if not r[2].startswith("failed")])
              for k, h in enumerate(headers)]
    print("  ".join(h.ljust(w) for h, w in zip(headers, widths)))
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())
    if markdown:
        print()
        print("| " + " | ".join(headers) + " |")
        print("|" + "|".join(":---" if k < text_columns else "---:"
                             for k in range(len(headers))) + "|")
        for r in rows:
            print("| " + " | ".join(r) + " |")
    return 1 if any(r[2].startswith("failed") for r in rows) else 0


def compare_damping(names, root, end_time, timeout, markdown):
    """Explicit against implicit damping on each damped scene, one table."""
    headers = ["scene", "damping", "steps", "wall time (s)", "fracture events", "fragments",
               "speed-up"]
    rows = []
    for name in names:
        scene = SCENES[name]
        if scene.phi == 0 and scene.psi == 0:
            continue
        results = {}
        for mode, extra in (("explicit", ("--explicit-damping",)), ("implicit", ())):
            summary, error = run_scene(name, os.path.join(root, f"{name}-{mode}"), end_time,
                                       timeout, extra=extra)
            results[mode] = (summary, error)
        wall = {m: (s or {}).get("wall_time") for m, (s, e) in results.items()}
        for mode in ("explicit", "implicit"):
            summary, error = results[mode]
            if error is not None or summary is None:
                rows.append([name, mode, f"failed: {error}", "", "", "", ""])
                continue
            speedup = (wall["explicit"] / wall["implicit"]
                       if mode == "implicit" and wall["explicit"] and wall["implicit"] else None)
            rows.append([name, mode, number(summary["steps"]), number(summary["wall_time"]),
                         number(summary["fracture_events"]), number(summary["fragments"]),
                         number(speedup)])
    return print_runs(headers, rows, markdown, text_columns=2)


DEEPEST_BUDGET = 0.1  # median surface edges (issue 13)


def check_frames(pvd):
    """`python3 -m fracture check` on a run: (the deepest vertex of each frame, the deepest
    point along the surface edges of each, the worst line's counts: inverted tets, frames with
    broken invariants), or None when it fails."""
    done = subprocess.run([sys.executable, "-m", "fracture", "check", pvd],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        return None
    frames = [line.split() for line in done.stdout.splitlines()
              if re.match(r"\s*\d+\.\d+\s+\d+\s", line)]
    worst = done.stdout.strip().splitlines()[-1]
    inverted = int(re.search(r"worst: (\d+) inverted", worst).group(1))
    broken = int(re.search(r"broken in (\d+) of", worst).group(1))
    return [float(f[6]) for f in frames], [float(f[7]) for f in frames], inverted, broken


def spread(names, root, courants, end_time, timeout, markdown):
    """Each scene at each Courant number, each run's frames checked: one row a run, then the
    spread per scene."""
    headers = ["scene", "Courant", "fracture events", "pieces (>= 1 %)", "largest",
               "deepest (edges)", "frames over 0.1", "edge points deepest", "frames over 0.1",
               "inverted", "invariants broken"]
    rows, per_scene = [], {}
    for name in names:
        for courant in courants:
            out = os.path.join(root, f"{name}-{courant:g}")
            summary, error = run_scene(name, out, end_time, timeout,
                                       extra=("--courant", repr(courant)))
            checked = check_frames(os.path.join(out, f"{name}.pvd")) if error is None else None
            if checked is None:
                rows.append([name, f"{courant:g}", f"failed: {error or 'the frames check failed'}"]
                            + [""] * (len(headers) - 3))
                continue
            deepest, along, inverted, broken = checked
            rows.append([name, f"{courant:g}", number(summary["fracture_events"]),
                         number(summary["fragments_1pct"]),
                         f"{100 * summary['largest_fragment_fraction']:.1f} %",
                         f"{max(deepest):.3f}",
                         f"{sum(d > DEEPEST_BUDGET for d in deepest)} of {len(deepest)}",
                         f"{max(along):.3f}",
                         f"{sum(d > DEEPEST_BUDGET for d in along)} of {len(along)}",
                         number(inverted), number(broken)])
            per_scene.setdefault(name, []).append((summary["fragments_1pct"], max(deepest),
                                                   max(along)))
    failed = print_runs(headers, rows, markdown, text_columns=1)
    print()
    for name, runs in per_scene.items():
        pieces = [p for p, _, _ in runs]
        kept = sum(d <= DEEPEST_BUDGET for _, d, _ in runs)
        along = sum(d <= DEEPEST_BUDGET for _, _, d in runs)
        print(f"{name}: pieces of at least 1 % {min(pieces)}-{max(pieces)} (median "
              f"{sorted(pieces)[len(pieces) // 2]}); the deepest vertex within {DEEPEST_BUDGET} "
              f"edges in {kept} of {len(runs)} runs (worst {max(d for _, d, _ in runs):.3f}), "
              f"the deepest point along an edge in {along} (worst "
              f"{max(d for _, _, d in runs):.3f})")
    return failed


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scenes", nargs="*", metavar="SCENE",
                        help=f"default: all ({', '.join(SCENES)})")
    parser.add_argument("--end-time", type=float,
                        help="simulated seconds for every scene (default: each scene's own)")
    parser.add_argument("--timeout", type=float, default=1800.0, help="wall seconds per scene")
    parser.add_argument("--markdown", action="store_true", help="also print a Markdown table")
    parser.add_argument("--keep", metavar="DIR", help="keep the output folders under DIR")
    parser.add_argument("--compare-damping", action="store_true",
                        help="explicit against implicit damping, each damped scene's first 5 ms")
    parser.add_argument("--spread", type=lambda t: [float(c) for c in t.split(",")],
                        metavar="C,C,...",
                        help="each scene at these Courant numbers, each run's frames checked")
    parser.add_argument("--pictures", action="store_true",
                        help="also render each scene's PNGs, animation and .vdb (needs a display, "
                             "e.g. xvfb-run; not timed: wall time is the simulation's own)")
    args = parser.parse_args()
    names = args.scenes or list(SCENES)
    unknown = [n for n in names if n not in SCENES]
    if unknown:
        parser.error(f"unknown scene(s) {', '.join(unknown)}: use {', '.join(SCENES)}")

    backend = os.environ.get("VTK_SMP_BACKEND_IN_USE") or "STDThread (loops >= 20,000 tets or nodes, 500 contact points)"
    if args.spread:
        print(f"machine: {os.cpu_count()} CPUs, {cpu_model()}; SMP backend: {backend}")
        with tempfile.TemporaryDirectory(prefix="bench_spread_") as tmp:
            return spread(names, args.keep or tmp, args.spread, args.end_time, args.timeout,
                          args.markdown)
    if args.compare_damping:
        print(f"machine: {os.cpu_count()} CPUs, {cpu_model()}; SMP backend: {backend}")
        with tempfile.TemporaryDirectory(prefix="bench_damping_") as tmp:
            return compare_damping(names, args.keep or tmp,
                                   args.end_time if args.end_time is not None else 0.005,
                                   args.timeout, args.markdown)
    rows, phases = [], []
    with tempfile.TemporaryDirectory(prefix="bench_scenes_") as tmp:
        root = args.keep or tmp
        for name in names:
            summary, error = run_scene(name, os.path.join(root, name), args.end_time, args.timeout,
                                       args.pictures)
            rows.append(row_of(name, summary, error))
            if error is None and summary and "step_seconds" in summary:
                phases.append((name, summary))

    print(f"machine: {os.cpu_count()} CPUs, {cpu_model()}, {platform.platform()}, "
          f"Python {platform.python_version()}")
    print(f"SMP backend: {backend}")
    print("end time: " + (f"{args.end_time:g} s for every scene" if args.end_time is not None
                          else "each scene's own"))
    print("paper: O'Brien & Hodgins 1999, Table 1 (SGI O2, 195 MHz R10000)")
    print()
    print(plain_table(rows))
    if args.markdown:
        print()
        print(markdown_table(rows))
    for name, summary in phases:
        if "knocked_out_1pct" in summary:
            print(f"{name}: {summary['knocked_out_1pct']} pieces of at least 1 % knocked out "
                  f"(centre beyond y = {SCENES[name].knocked_out_beyond:g} m), "
                  f"{summary['knocked_out_on_ground']} of them on the ground")
    if phases:
        print()
        print("where the wall time went (seconds; summary.json step_seconds and "
              "frames_and_output_seconds)")
        print(time_table(phases, args.markdown))
    return 1 if any(failed for _, failed in rows) else 0


def time_table(phases, markdown):
    """Per scene: seconds in each phase of the steps, then frames and output, then the total."""
    names = list(phases[0][1]["step_seconds"])
    headers = ["scene"] + names + ["frames, output", "total"]
    rows = []
    for scene, summary in phases:
        cells = [summary["step_seconds"].get(n, 0.0) for n in names]
        cells.append(summary.get("frames_and_output_seconds", 0.0))
        total = summary["wall_time"]
        rows.append([scene] + [f"{c:.1f} ({100 * c / total:.0f} %)" if total else "-"
                               for c in cells] + [f"{total:.1f}"])
    if markdown:
        out = ["| " + " | ".join(headers) + " |", "|:---|" + "---:|" * (len(headers) - 1)]
        out += ["| " + " | ".join(r) + " |" for r in rows]
        return "\n".join(out)
    widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(headers)]
    out = ["  ".join(h.rjust(w) if k else h.ljust(w) for k, (h, w) in enumerate(zip(headers, widths)))]
    out += ["  ".join(c.rjust(w) if k else c.ljust(w) for k, (c, w) in enumerate(zip(r, widths)))
            for r in rows]
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(main())
