"""The two pictures of a mission, after the paper's Fig. 2 and Fig. 3:
the skill executions over time, and the computation time of reasoning and
planning in each decision cycle. Matplotlib with the Agg backend (no
display needed)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

STATUS_COLOURS = {
    "success": "#2e7d32",
    "failure": "#c62828",
    "interrupted": "#ef6c00",
    "running": "#9e9e9e",
    "triggered": "#1565c0",
}
STATUS_LABELS = {
    "success": "success",
    "failure": "failure",
    "interrupted": "interrupted",
    "running": "still running at the end",
    "triggered": "triggered (no status recorded)",
}


def plot_skill_timeline(executions, path, title):
    """One row per skill; a segment per execution from its start to its end
    status, coloured by that status, its arguments written above it."""
    skills = []
    for execution in executions:
        if execution["skill"] not in skills:
            skills.append(execution["skill"])
    height = max(2.5, 0.55 * len(skills) + 1.5)
    figure, axes = plt.subplots(figsize=(11, height))
    rows = {skill: index for index, skill in enumerate(reversed(skills))}
    span = max([e["end"] for e in executions] + [1.0]) - \
        min([e["start"] for e in executions] + [0.0])
    last_label = {}  # row -> x of its latest label, to keep labels apart
    for execution in executions:
        row = rows[execution["skill"]]
        width = max(execution["end"] - execution["start"], span * 0.004)
        colour = STATUS_COLOURS.get(execution["status"], "#000000")
        axes.broken_barh([(execution["start"], width)], (row - 0.3, 0.6),
                         facecolors=colour, edgecolor="black", linewidth=0.5)
        if execution["term"] != execution["skill"]:
            arguments = execution["term"][len(execution["skill"]):]
            crowded = (row in last_label and
                       execution["start"] - last_label[row] < span * 0.08)
            if crowded:  # below the bar, not over the previous label
                axes.text(execution["start"], row - 0.34, arguments,
                          fontsize=7, va="top", ha="left")
            else:
                axes.text(execution["start"], row + 0.34, arguments,
                          fontsize=7, va="bottom", ha="left")
                last_label[row] = execution["start"]
    axes.set_yticks(range(len(skills)))
    axes.set_yticklabels(list(reversed(skills)))
    axes.set_ylim(-0.7, len(skills) - 0.2)
    axes.set_xlabel("simulated time (s)")
    axes.set_title(title)
    axes.grid(axis="x", linestyle=":", linewidth=0.5)
    seen = [s for s in STATUS_COLOURS if any(e["status"] == s
                                              for e in executions)]
    axes.legend(handles=[Patch(facecolor=STATUS_COLOURS[s],
                               edgecolor="black", label=STATUS_LABELS[s])
                         for s in seen],
                loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)


def _mean(values):
    return sum(values) / len(values) if values else 0.0


def plot_computation_time(records, path, title):
    """Milliseconds per cycle of the reasoning (the first extension plus the
    verifying one) and of the planning (problem writing and the planner
    process), with their means dashed. Cycles without planning (a safety
    action, mission complete) leave a gap in the planning curve."""
    cycles = [r["cycle"] for r in records]
    reasoning = [float(r.get("extension_ms", 0.0)) +
                 float(r.get("verification_ms", 0.0)) for r in records]
    planning = [float(r.get("planning_ms", 0.0)) for r in records]
    planned = [p for p in planning if p > 0.0]
    planning_curve = [p if p > 0.0 else float("nan") for p in planning]
    figure, axes = plt.subplots(figsize=(11, 4))
    axes.plot(cycles, reasoning, color="#1565c0", linewidth=1.2,
              label="reasoning: extensions (mean %.1f ms)" % _mean(reasoning))
    axes.plot(cycles, planning_curve, color="#c62828", linewidth=1.2,
              marker=".", markersize=3,
              label="planning: ffplan process (mean %.1f ms)" % _mean(planned))
    axes.axhline(_mean(reasoning), color="#1565c0", linestyle="--",
                 linewidth=1)
    if planned:
        axes.axhline(_mean(planned), color="#c62828", linestyle="--",
                     linewidth=1)
    axes.set_xlabel("decision cycle")
    axes.set_ylabel("computation time (ms)")
    axes.set_ylim(0.0, 1.25 * max(reasoning + planned + [1.0]))
    axes.set_title(title)
    axes.grid(linestyle=":", linewidth=0.5)
    axes.legend(loc="upper right", fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
