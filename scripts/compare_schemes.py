#!/usr/bin/env python3
"""Compares the built-in schemes under the faults of scenarios/compare/: runs every
scenario there with each scheme for seeds 1..N (`formsim check --seeds 1..N --set
control.scheme=NAME --out DIR`), and writes the table of docs/schemes.md (between its
`compare:begin` and `compare:end` markers) and the figure docs/images/schemes_compare.png.

Per scheme and fault, over the seeds: the recovery time (median, and how many runs
recovered: the formation error back below the scenario's [recovery] threshold for its
hold), the peak formation error during the fault (median and worst) and the settled
formation error at the end of the run (median).

Usage: scripts/compare_schemes.py FORMSIM [--seeds N] [--check] [--no-figure]
  --check: exit 1, writing nothing, when docs/schemes.md's table differs from the one the
  runs give (the runs are deterministic, so it never should).
"""
import argparse, json, pathlib, statistics, subprocess, sys, tempfile, tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "schemes.md"
FIGURE = ROOT / "docs" / "images" / "schemes_compare.png"
BEGIN, END = "<!-- compare:begin -->", "<!-- compare:end -->"
SCHEMES = ["sorensen_ren", "leader_follower", "reference_broadcast"]
FAULTS = ["leader_loss", "link_dropout", "byzantine_leader", "partition"]


def run(formsim, scheme, seeds, out):
    files = [ROOT / "scenarios" / "compare" / f"{f}.toml" for f in FAULTS]
    subprocess.run([formsim, "check", *map(str, files), "--seeds", f"1..{seeds}", "--jobs", "2", "--quiet",
                    "--no-warnings", "--set", f"control.scheme={scheme}", "--out", str(out)],
                   check=True, stdout=subprocess.DEVNULL)


def measure(out, seeds):
    """{fault: [(recovery_s or None, peak_m, final_m) per seed]}"""
    results = {}
    for fault in FAULTS:
        name = tomllib.loads((ROOT / "scenarios" / "compare" / f"{fault}.toml").read_text())["scenario"]["name"]
        runs = []
        for seed in range(1, seeds + 1):
            summary = json.loads((out / name / f"seed-{seed}" / "summary.json").read_text())
            f = summary["faults"][0]
            runs.append((f["recovery_time_s"], f["peak_formation_error_m"], summary["metrics"]["formation_error_m"]["final"]))
        results[fault] = runs
    return results


def cm(metres):
    return f"{100 * metres:.2f}"


def table(measured, seeds):
    lines = [f"| fault | scheme | recovered | recovery time, s (median) | peak formation error, cm (median / worst) "
             f"| at the end, cm (median) |", "|---|---|---|---|---|---|"]
    for fault in FAULTS:
        for scheme in SCHEMES:
            runs = measured[scheme][fault]
            recovered = [r for r, _, _ in runs if r is not None]
            recovery = f"{statistics.median(recovered):.2f}" if recovered else "never"
            peaks = [p for _, p, _ in runs]
            lines.append(f"| {fault.replace('_', ' ')} | `{scheme}` | {len(recovered)} of {seeds} | {recovery} | "
                         f"{cm(statistics.median(peaks))} / {cm(max(peaks))} | "
                         f"{cm(statistics.median([e for _, _, e in runs]))} |")
    return "\n".join(lines)


def figure(measured):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"sorensen_ren": "#1f77b4", "leader_follower": "#d62728", "reference_broadcast": "#7f7f7f"}
    fig, ax = plt.subplots(figsize=(8, 3.6), dpi=120)
    width = 0.26
    for k, scheme in enumerate(SCHEMES):
        medians, lows, highs = [], [], []
        for fault in FAULTS:
            peaks = [100 * p for _, p, _ in measured[scheme][fault]]
            m = statistics.median(peaks)
            medians.append(m)
            lows.append(m - min(peaks))
            highs.append(max(peaks) - m)
        xs = [i + (k - 1) * width for i in range(len(FAULTS))]
        ax.bar(xs, medians, width, label=scheme, color=colours[scheme], yerr=[lows, highs], capsize=3)
        for x, m in zip(xs, medians):
            ax.annotate(f"{m:.0f}" if m >= 10 else f"{m:.2g}", (x, m), textcoords="offset points", xytext=(0, 3), ha="center", fontsize=7)
    ax.set_xticks(range(len(FAULTS)), [f.replace("_", " ") for f in FAULTS])
    # Errors from hundredths of a centimetre to metres: a log axis shows both ends.
    ax.set_yscale("log")
    ax.set_ylim(0.003, 1000)
    ax.set_ylabel("peak formation error, cm")
    ax.set_title("The same faults, three schemes: median over seeds, bars from best to worst seed", fontsize=10)
    ax.legend(frameon=False, fontsize=9)
    ax.spines[["top", "right"]].set_visible(False)
    fig.tight_layout()
    FIGURE.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(FIGURE)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("formsim")
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--no-figure", action="store_true")
    args = parser.parse_args()
    measured = {}
    with tempfile.TemporaryDirectory() as tmp:
        for scheme in SCHEMES:
            out = pathlib.Path(tmp) / scheme
            run(args.formsim, scheme, args.seeds, out)
            measured[scheme] = measure(out, args.seeds)
    text = DOC.read_text()
    begin, end = text.index(BEGIN) + len(BEGIN), text.index(END)
    updated = text[:begin] + "\n" + table(measured, args.seeds) + "\n" + text[end:]
    if args.check:
        if updated != text:
            print(f"{DOC}: the comparison table differs from what the runs give; run {sys.argv[0]} FORMSIM")
            return 1
        return 0
    DOC.write_text(updated)
    if not args.no_figure:
        figure(measured)
    return 0


if __name__ == "__main__":
    sys.exit(main())
