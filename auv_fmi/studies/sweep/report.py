"""What a sweep writes: ``runs.csv`` (one row per run), the summary tables (one per
system) and the summary plot."""

from __future__ import annotations

import csv
import itertools
import math
from pathlib import Path

import numpy as np

FIRST = ("system", "run", "status", "error", "worker", "fmu_loads", "wall_time")


def write_runs(rows: list[dict], parameters: list[str], path: Path) -> Path:
    """``runs.csv``: identification and outcome, the parameter values of the run, then
    every metric (empty for a failed run; nan where a metric is undefined)."""
    columns = [*FIRST, *parameters]
    for row in rows:
        columns += [key for key in row if key not in columns]
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, columns, restval="")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: repr(v) if isinstance(v, float) else v for k, v in row.items()})
    return path


def read_runs(path: Path) -> list[dict]:
    """Rows of a ``runs.csv``, numbers as floats (run as int), other text (a fixed
    Boolean or String parameter, ``--param controller.force_inputs=false``) as it is,
    empty cells left out."""
    rows = []
    with path.open(newline="", encoding="utf-8") as f:
        for raw in csv.DictReader(f):
            row: dict = {}
            for key, text in raw.items():
                if text == "":
                    continue
                if key in ("system", "status", "error", "worker"):
                    row[key] = text
                elif key in ("run", "fmu_loads"):
                    row[key] = int(text)
                else:
                    try:
                        row[key] = float(text)
                    except ValueError:
                        row[key] = text
            rows.append(row)
    return rows


def _by_system(rows: list[dict]) -> dict[str, list[dict]]:
    groups: dict[str, list[dict]] = {}
    for row in rows:
        groups.setdefault(row["system"], []).append(row)
    return groups


def rank_correlation(x: np.ndarray, y: np.ndarray) -> float:
    """Spearman's rank correlation (no ties expected: continuous draws and errors)."""
    if x.size < 3:
        return math.nan
    rx, ry = np.argsort(np.argsort(x)), np.argsort(np.argsort(y))
    return float(np.corrcoef(rx, ry)[0, 1])


def _value(value) -> str:
    """A parameter value for the tables: whole numbers (a seed) as they are, other
    numbers to 4 digits, text (a --param value) as given."""
    if isinstance(value, float) and not isinstance(value, bool):
        if value.is_integer() and abs(value) < 1e15:  # a seed read back from runs.csv
            return str(int(value))
        return f"{value:.4g}"
    return str(value)


def _window(rows: list[dict]) -> str:
    """The metric window of successful runs, as text ("[60, 300] s")."""
    spans = {(r.get("window_start"), r.get("window_end")) for r in rows
             if r.get("window_start") is not None}
    if len(spans) == 1:
        a, b = spans.pop()
        return f"[{a:g}, {b:g}] s"
    return "each run's own window (see runs.csv: window_start, window_end)" if spans else \
        "no window (no successful run)"


def summary_tables(rows: list[dict], parameters: list[str], threshold: float = 0.02) -> str:
    """Markdown: per system, the metric window, the share of runs whose max horizontal
    error over it is below ``threshold`` (failed runs count as not below), its
    distribution, the worst run with its parameter values, and the rank correlation of
    the error with each parameter (which one drives it)."""
    parts = []
    for system, group in _by_system(rows).items():
        ok = [r for r in group if r["status"] == "ok"]
        usable = [r for r in ok if not math.isnan(r["horizontal_max"])]
        lines = [f"### {system}", "", f"Errors over {_window(ok)}.", "",
                 "| runs | failed | crashed | max horiz. error < "
                 f"{threshold:g} m | median [m] | 95th percentile [m] | worst [m] |",
                 "|---|---|---|---|---|---|---|"]
        crashed = sum(1 for r in group if r["status"] == "crashed")
        failed = len(group) - len(ok) - crashed  # an FMU error, a bad value, ...
        if usable:
            error = np.array([r["horizontal_max"] for r in usable])
            below = int(np.sum(error < threshold))
            lines.append(f"| {len(group)} | {failed} | {crashed} | {below} of {len(group)} "
                         f"({100 * below / len(group):.1f} %) | {np.median(error):.4f} | "
                         f"{np.percentile(error, 95):.4f} | {error.max():.4f} |")
            worst = usable[int(np.argmax(error))]
            values = ", ".join(f"{p} = {_value(worst[p])}" for p in parameters if p in worst)
            lines += ["", f"Worst run: #{worst['run']} ({values}): max "
                      f"{worst['horizontal_max']:.4f} m, RMS {worst['horizontal_rms']:.4f} m, "
                      f"depth {worst['depth_max']:.5f} m."]
            varied = [p for p in parameters if all(p in r for r in usable)
                      and len({r[p] for r in usable}) > 1]
            if len(usable) >= 3 and varied:
                lines += ["", "| rank correlation with the max error | " +
                          " | ".join(varied) + " |", "|---|" + "---|" * len(varied),
                          "| Spearman | " + " | ".join(
                              f"{rank_correlation(np.array([r[p] for r in usable]), error):+.2f}"
                              for p in varied) + " |"]
        else:
            lines.append(f"| {len(group)} | {failed} | {crashed} | 0 of {len(group)} | - | "
                         "- | - |")
            lines.append("\nNo run gave a max horizontal error: "
                         + ("every run failed (below)." if not ok else
                            "the metric window holds no row of these runs."))
        failures = [r for r in group if r["status"] != "ok"]
        for r in failures[:5]:
            how = "Crashed" if r["status"] == "crashed" else "Failed"
            lines.append(f"\n{how} run #{r['run']}: {r.get('error', '')}")
        if len(failures) > 5:
            lines.append(f"\n... and {len(failures) - 5} more failed runs (see runs.csv)")
        parts.append("\n".join(lines))
    systems = list(_by_system(rows))
    for other in systems[1:]:  # the first system against each other, set by set
        worse = worse_runs(rows, systems[0], other)
        runs = ", ".join(f"#{r}" for r in worse[:20]) + (" ..." if len(worse) > 20 else "")
        parts.append(f"Runs in which {systems[0]} is not better than {other} on the same "
                     f"parameter set (max horizontal error): {len(worse)}"
                     + (f" ({runs})" if worse else "") + ".")
    return "\n\n".join(parts) + "\n"


def plot_sweep(rows: list[dict], path: Path, threshold: float = 0.02) -> Path:
    """Distribution of the max horizontal error per system, and the estimate errors of
    the adaptive controllers (disturbances in N, masses in % of the true value)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups = _by_system(rows)
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    ax = axes[0]
    for system, group in groups.items():
        errors = np.sort([r["horizontal_max"] for r in group if r["status"] == "ok"
                          and not math.isnan(r["horizontal_max"])])
        if errors.size:
            ax.step(errors, np.arange(1, errors.size + 1) / len(group), where="post",
                    label=f"{Path(system).stem} ({errors.size} runs)")
    ax.axvline(threshold, color="k", linestyle="--", linewidth=1,
               label=f"{threshold:g} m")
    ax.set_xscale("log")
    ax.set_ylim(0.0, 1.02)
    ax.set_xlabel(f"max horizontal error over {_window([r for r in rows if r['status'] == 'ok'])}"
                  " [m]")
    ax.set_ylabel("share of runs")
    ax.set_title("tracking error, empirical CDF")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    panels = ((axes[1], ("sigma_u", "sigma_v", "W_plus_sigma_w"), "estimate - true [N]",
               "disturbance estimates", False),
              (axes[2], ("m_u", "m_v", "m_r", "m_w"), "(estimate - true) / true [%]",
               "mass estimates", True))
    for ax, names, label, title, relative in panels:
        data, ticks = [], []
        for system, group in groups.items():
            for name in names:
                values = [100 * r[f"error_{name}"] / r[f"true_{name}"] if relative
                          else r[f"error_{name}"]
                          for r in group if r["status"] == "ok" and f"error_{name}" in r]
                if values:
                    data.append(values)
                    ticks.append(name.replace("_plus_", "+") + (
                        f"\n{Path(system).stem}" if len(groups) > 1 else ""))
        if data:
            ax.boxplot(data)
            ax.set_xticks(range(1, len(data) + 1), ticks, fontsize=8)
            ax.axhline(0.0, color="k", linewidth=0.8)
        else:
            ax.text(0.5, 0.5, "no adaptive controller", ha="center", transform=ax.transAxes)
        ax.set_ylabel(label)
        ax.set_title(title + " (mean over the last 100 s)")
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def binned_table(rows: list[dict], value, edges: list[float], label: str,
                 threshold: float = 0.02) -> str:
    """Markdown: the runs split into bins of ``value(row)`` (a function of a row, e.g. a
    mass ratio) at ``edges``; per bin and system the runs, the share below
    ``threshold``, the median and the worst max horizontal error. Failed runs count as
    not below and are left out of median and worst."""
    groups = _by_system(rows)
    bounds = [-math.inf, *edges, math.inf]
    head = f"| {label} | runs |"
    for system in groups:
        name = Path(system).stem
        head += f" {name} below {threshold:g} m | {name} median [m] | {name} worst [m] |"
    lines = [head, "|---|---|" + "---|---|---|" * len(groups)]
    for low, high in itertools.pairwise(bounds):
        name = (f"< {high:g}" if low == -math.inf else f">= {low:g}" if high == math.inf
                else f"{low:g} to {high:g}")
        cells, count = [], 0
        for group in groups.values():
            inside = [r for r in group if low <= value(r) < high]
            count = len(inside)
            error = np.array([r["horizontal_max"] for r in inside
                              if r["status"] == "ok" and not math.isnan(r["horizontal_max"])])
            below = int(np.sum(error < threshold))
            cells.append(f"{below} of {count}" + (f" | {np.median(error):.4f} | "
                                                  f"{error.max():.4f}" if error.size else
                                                  " | - | -"))
        lines.append(f"| {name} | {count} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def parse_split(text: str) -> tuple[str, str | None, list[float]]:
    """``--by`` text: "plant.m_u/plant.m_v=0.7,0.85,1" (a ratio of two columns of
    runs.csv) or "plant.m_u=180,250" (one column), then the bin edges, ascending."""
    expression, sep, edges_text = text.partition("=")
    if not sep or not expression:
        raise ValueError(f"--by {text}: give COLUMN=EDGES or COLUMN/COLUMN=EDGES, "
                         "e.g. plant.m_u/plant.m_v=0.7,0.85,1,1.2")
    numerator, _, denominator = expression.partition("/")
    try:
        edges = [float(e) for e in edges_text.split(",") if e.strip()]
    except ValueError:
        raise ValueError(f"--by {text}: the edges {edges_text!r} are not numbers") from None
    if not edges or edges != sorted(edges) or len(set(edges)) != len(edges):
        raise ValueError(f"--by {text}: give one or more edges in increasing order")
    return numerator, denominator or None, edges


def split_table(rows: list[dict], numerator: str, denominator: str | None,
                edges: list[float], thresholds: list[float],
                rate_bound: float | None = None) -> str:
    """Markdown, per system: its runs split by the value of ``numerator`` (over
    ``denominator``: a ratio such as the drawn vehicle's m_u / m_v) at ``edges``, and all
    of them: per bin the runs, the median, 95th percentile and worst max horizontal error,
    the share of runs below each of ``thresholds``, the median mean absolute yaw-moment
    rate and, with ``rate_bound``, the share of runs within it. Failed runs count as not
    below and not within, and are left out of the distributions."""
    def value(row):  # a zero denominator puts the run in no bin (but in "all")
        if denominator is None:
            return row[numerator]
        return row[numerator] / row[denominator] if row[denominator] else math.nan

    label = f"{numerator} / {denominator}" if denominator else numerator
    columns = ["runs", "median max [m]", "95th percentile [m]", "worst [m]",
               *(f"< {t:g} m" for t in thresholds), "median yaw thrust rate [N m/s]"]
    if rate_bound is not None:
        columns.append(f"yaw thrust rate <= {rate_bound:g} N m/s")
    bounds = [-math.inf, *edges, math.inf]
    parts = []
    for system, group in _by_system(rows).items():
        known = [r for r in group if numerator in r and (denominator is None
                                                         or denominator in r)]
        if not known:
            raise ValueError(f"--by: {system}'s runs have no column {numerator}"
                             + (f" or {denominator}" if denominator else ""))
        lines = [f"#### {system}", "", f"| {label} | " + " | ".join(columns) + " |",
                 "|---|" + "---|" * len(columns)]
        bins = [(f"< {high:g}" if low == -math.inf else f">= {low:g}" if high == math.inf
                 else f"{low:g} to {high:g}",
                 [r for r in known if low <= value(r) < high])
                for low, high in itertools.pairwise(bounds)]
        for name, inside in [*bins, ("all", known)]:
            if not inside:
                continue
            ok = [r for r in inside if r["status"] == "ok"
                  and not math.isnan(r["horizontal_max"])]
            error = np.array([r["horizontal_max"] for r in ok])
            rates = np.array([r["thrust_rate_r"] for r in ok])
            cells = [str(len(inside))]
            if error.size:
                cells += [f"{np.median(error):.3f}", f"{np.percentile(error, 95):.3f}",
                          f"{error.max():.3f}"]
            else:
                cells += ["-", "-", "-"]
            cells += [f"{100 * np.sum(error < t) / len(inside):.1f} %" for t in thresholds]
            cells.append(f"{np.median(rates):.0f}" if rates.size else "-")
            if rate_bound is not None:
                cells.append(f"{100 * np.sum(rates <= rate_bound) / len(inside):.1f} %")
            name = f"**{name}**" if name == "all" else name
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
        parts.append("\n".join(lines))
    return "\n\n".join(parts) + "\n"


def worse_runs(rows: list[dict], system: str, reference: str) -> list[int]:
    """The runs (by number) in which ``system``'s max horizontal error is not below
    ``reference``'s on the same parameter set (a failed run of ``system`` counts)."""
    by_run = {(r["system"], r["run"]): r for r in rows}
    worse = []
    for (name, run), row in sorted(by_run.items()):
        other = by_run.get((reference, run))
        if name != system or other is None or other["status"] != "ok":
            continue
        if row["status"] != "ok" or not row["horizontal_max"] < other["horizontal_max"]:
            worse.append(run)
    return worse


def largest_differences(rows: list[dict], system: str, other: str) -> dict[str, float]:
    """Per metric, the largest |difference| between ``system``'s and ``other``'s runs on
    the same parameter set (runs that failed in either are left out; a metric NaN in
    both is no difference, NaN in one only is infinite): how far two implementations of
    one system (the pythonfmu FMUs and the C ones) are apart, run by run."""
    by_run = {(r["system"], r["run"]): r for r in rows}
    skip = {"system", "run", "status", "error", "worker", "fmu_loads", "wall_time"}
    worst: dict[str, float] = {}
    for (name, run), row in sorted(by_run.items()):
        twin = by_run.get((other, run))
        if name != system or twin is None or row["status"] != "ok" or twin["status"] != "ok":
            continue
        for key, value in row.items():
            if key in skip or key.startswith(("plant.", "controller.", "reference.")) \
                    or not isinstance(value, float):
                continue
            theirs = twin.get(key, math.nan)
            if math.isnan(value) and math.isnan(theirs):
                gap = 0.0
            elif math.isnan(value) or math.isnan(theirs):
                gap = math.inf
            else:
                gap = abs(value - theirs)
            worst[key] = max(worst.get(key, 0.0), gap)
    return worst
