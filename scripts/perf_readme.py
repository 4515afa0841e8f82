#!/usr/bin/env python3
"""Regenerates the measured tables at the top of the README's Performance section (between
its `performance:begin` and `performance:end` markers) from the CSV files the benchmarks
write, and says which machine and build they came from.

Usage: scripts/perf_readme.py [--build BUILD_DIR] [--csv-dir DIR] [--note TEXT] [--check]
  DIR holds step_bench.csv (formsim_step_bench), threads_bench.csv (formsim_threads_bench)
  and scale_bench.csv (formsim_scale_bench); a missing file leaves its table out.
  --note: a sentence about the conditions (e.g. the machine's load while measuring).
  --check: exit 1, writing nothing, when the README differs from what would be written.
"""
import argparse, csv, os, pathlib, platform, re, sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BEGIN, END = "<!-- performance:begin -->", "<!-- performance:end -->"


def rows(path):
    if not path.exists():
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def machine():
    model = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} hardware threads, {platform.system()} {platform.release()}"


def build_type(build):
    cache = build / "CMakeCache.txt"
    values = {}
    if cache.exists():
        for line in cache.read_text().splitlines():
            m = re.match(r"(CMAKE_BUILD_TYPE|CMAKE_CXX_FLAGS_RELWITHDEBINFO|CMAKE_CXX_FLAGS_RELEASE|"
                         r"CMAKE_CXX_COMPILER|CMAKE_UNITY_BUILD):\w+=(.*)", line)
            if m:
                values[m.group(1)] = m.group(2)
    kind = values.get("CMAKE_BUILD_TYPE", "unknown")
    flags = values.get(f"CMAKE_CXX_FLAGS_{kind.upper()}", "")
    compiler = pathlib.Path(values.get("CMAKE_CXX_COMPILER", "c++")).name
    for found in sorted(build.glob("CMakeFiles/*/CMakeCXXCompiler.cmake")):
        m = re.search(r'set\(CMAKE_CXX_COMPILER_ID "(\w+)"\)', found.read_text())
        v = re.search(r'set\(CMAKE_CXX_COMPILER_VERSION "([\d.]+)"\)', found.read_text())
        if m and v:
            compiler = f"{m.group(1)} {v.group(1)}"
    unity = ", unity build (the engine as one source)" if values.get("CMAKE_UNITY_BUILD", "").upper() in ("ON", "1", "TRUE") else ""
    return f"{kind}" + (f" (`{flags}`)" if flags else "") + f"{unity}, {compiler}"


def num(text, digits):
    return f"{float(text):.{digits}f}"


def step_table(data):
    out = ["Simulation step, ns per robot-step, N robots each its own Box2D island, h = 0.01 s, "
           "T = 0.05 s (`build/bench/formsim_step_bench --benchmark_repetitions=5 "
           "--benchmark_enable_random_interleaving=true`, medians):", "",
           "| robots | stock Box2D | Box2D, quiet timers | formsim full step | formsim / stock Box2D "
           "| formsim / quiet Box2D | x real time |", "|---:|---:|---:|---:|---:|---:|---:|"]
    for r in data:
        out.append(f"| {r['robots']} | {num(r['stock_box2d_ns'], 0)} | {num(r['bare_box2d_ns'], 0)} | "
                   f"{num(r['formsim_ns'], 0)} | {num(r['ratio_to_stock'], 2)} | {num(r['ratio_to_bare'], 2)} | "
                   f"{num(r['formsim_realtime_factor'], 1)} |")
    return out


def threads_table(data, step_data=()):
    out = ["The robot stack on threads (`simulation.threads`), 10,000 robots of the same team "
           "(`build/bench/formsim_threads_bench --benchmark_repetitions=5`, medians):", "",
           "| robots | 1 thread, ns per robot-step | 2 threads | speed-up | bound with Box2D on one thread "
           "| cores' round trip (ns) |",
           "|---:|---:|---:|---:|---:|---:|"]
    # Box2D's step stays on one thread: with b its share of the one-thread step (the bare
    # quiet-timer step over formsim's, from the step benchmark), two threads can at most
    # give 1 / (b + (1 - b) / 2).
    share = {r["robots"]: float(r["bare_box2d_ns"]) / float(r["formsim_ns"]) for r in step_data}
    for r in data:
        b = share.get(r["robots"])
        bound = f"{1.0 / (b + (1.0 - b) / 2.0):.2f}x (Box2D {100 * b:.0f} %)" if b else "-"
        trips = [r.get(k) for k in ("core_round_trip_before_ns", "core_round_trip_after_ns")]
        trip = " / ".join(num(t, 0) for t in trips) if all(trips) else "-"
        out.append(f"| {r['robots']} | {num(r['ns_1_thread'], 0)} | {num(r['ns_2_threads'], 0)} | "
                   f"{num(r['speedup'], 2)}x | {bound} | {trip} |")
    return out


def scale_table(data):
    out = ["Team size, a scenario with k-nearest graphs loaded from TOML (`build/bench/formsim_scale_bench`, "
           "each case in its own process; medians of 3): sparse robots 2 m apart, crowded ones 0.3 m apart "
           "(0.33 m chassis, every robot in contact). Load is parse, graphs and Box2D bodies; peak is the "
           "process's maximum resident memory:", "",
           "| layout | robots | threads | load (s) | ns per robot-step | x real time | peak (MB) |",
           "|---|---:|---:|---:|---:|---:|---:|"]
    for r in data:
        failed = " (stopped: not finite)" if r.get("failed") == "1" else ""
        out.append(f"| {r['layout']} | {r['robots']} | {r['threads']} | {num(r['load_s'], 3)} | "
                   f"{num(r['ns_per_robot_step'], 0)}{failed} | {num(r['realtime_factor'], 2)} | "
                   f"{num(r['peak_mb'], 0)} |")
    return out


def section(csv_dir, build, note):
    parts = [f"Measured on {machine()}; build {build_type(build)}. The machine is shared, so the "
             "figures are medians of repetitions, and they move between runs with its load." + (f" {note}" if note else "")]
    step_data = rows(csv_dir / "step_bench.csv")
    tables = (("step_bench.csv", step_table), ("threads_bench.csv", lambda d: threads_table(d, step_data)),
              ("scale_bench.csv", scale_table))
    for name, table in tables:
        data = rows(csv_dir / name)
        if data:
            parts.append("\n".join(table(data)))
    return "\n\n".join(parts)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--csv-dir", default=".")
    parser.add_argument("--note", default="")
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    readme = ROOT / "README.md"
    text = readme.read_text()
    if BEGIN not in text or END not in text:
        sys.exit(f"{readme}: no {BEGIN} ... {END} markers")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    new = f"{head}{BEGIN}\n{section(pathlib.Path(args.csv_dir), pathlib.Path(args.build), args.note)}\n{END}{tail}"
    if args.check:
        sys.exit(0 if new == text else 1)
    readme.write_text(new)


if __name__ == "__main__":
    main()
