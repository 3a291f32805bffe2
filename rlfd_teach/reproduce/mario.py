"""Section 5.2 of the paper, reproduced on MiniMario: Figures 3 and 4.

Figure 3: "learning curves for RL and RLfD (shaping and HAT), provided with a
demonstration by a suboptimal RL agent. The demonstration consists of a single run
in Mario, either ending in death, time-out or completion of the level."

Figure 4: "four types of demonstrators, ordered by the quality of their
demonstrations" -- suboptimal RL, hand-coded, human, near-optimal RL -- and "(a) ...
average performance over 1000 learning episodes ... (b) the final performance".
No human plays in CI: the human row is a *simulated* human
(:class:`~rlfd_teach.demonstrators.mario.SimulatedHuman`), labelled as such; pass
``human_demonstrations`` (recorded with :func:`rlfd_teach.widgets.mario_player`) to use a
real one.  As in section 5, 10 demonstrations per type are each used in 10 trials.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from ..demonstrators.mario import (
    demonstrations,
    mean_points,
    paper_demonstrators,
    replay_points,
    train_rl_demonstrator,
)
from ..demos import Demonstration
from ..domains.mario.domain import MARIO, SPEC
from ..experiments.agents import make_agent
from ..experiments.progress import TrialBar
from ..experiments.runner import run_trials
from ..experiments.trial import make_trial
from ..methods import paper_methods, rl
from ..plots import colour, plot_learning_curves
from .mario_claims import figure3_claims, figure4_claims
from .report import write_reproduction
from .statistics import Sample
from .summaries import Scale, ci_summary, per_demonstration, rl_band, scale_note, trial_rows

#: Runs that measure each demonstrator's mean points (the numbers in brackets of section 5.2).
DEMONSTRATOR_RUNS = 100
#: The paper's demonstrator points, for the summaries.
PAPER_POINTS = {"suboptimal RL": 962.0, "hand-coded": 1250.4, "human": 1923.6, "near-optimal RL": 2619.4}
#: "A small initial improvement": the first tenth of the learning episodes.
EARLY_FRACTION = 0.1
#: The per-trial windows Figure 3's claims 3 and 4 are judged on, shipped beside average and final.
WINDOW_KINDS = ("early", "late", "last")
LEARNERS = ("RLfD (shaping)", "RLfD (HAT)", "LfD")


def _run(method, scale: Scale, demos, bar):
    return run_trials(MARIO, method, n_trials=scale.n_trials, n_episodes=scale.n_episodes, seed=scale.seed,
                      demonstrations=demos, n_jobs=scale.n_jobs, progress=bar)


def _demonstrator_row(label: str, demonstrator, scale: Scale, index: int) -> dict:
    """A demonstrator's single-run demonstrations and its points over ``DEMONSTRATOR_RUNS`` runs."""
    level = SPEC.level()
    demo_seed, points_seed = (int(s) for s in np.random.SeedSequence([scale.seed, index]).generate_state(2))
    runs = demonstrations(demonstrator, level, scale.demos_used, seed=demo_seed)
    points = mean_points(demonstrator, level, DEMONSTRATOR_RUNS, seed=points_seed)
    return {"label": label, "demonstrations": [run.demonstration for run in runs], "points": points,
            "demonstration_points": [run.points for run in runs], "outcomes": [run.outcome for run in runs]}


def _human_row(human_demonstrations) -> dict:
    """A real human's demonstrations, each scored by replaying it on the level."""
    demos = list(human_demonstrations)
    if not demos or not all(isinstance(d, Demonstration) for d in demos):
        raise TypeError("human_demonstrations must be a non-empty list of Demonstrations recorded with "
                        "rlfd_teach.widgets.mario_player (load them with Demonstration.load)")
    points = [replay_points(d, SPEC.level()) for d in demos]
    return {"label": "human", "demonstrations": demos, "points": np.concatenate(points),
            "demonstration_points": [float(p.mean()) for p in points], "outcomes": ["replayed"] * len(demos)}


def _describe(row: dict) -> dict:
    return {"points": ci_summary(row["points"]), "runs": len(row["points"]),
            "demonstration_points": row["demonstration_points"], "outcomes": row["outcomes"],
            "demonstration_steps": [len(d) for d in row["demonstrations"]]}


TRIAL_HEADER = ["method", "demonstrator"]


def _per_trial(results: dict, early: int) -> dict:
    """Per arm and trial, for Figure 3's claims: average, final, the first ``early`` episodes, the rest, the last."""
    def numbers(r):
        rest = r.curves[:, early:] if early < r.n_episodes else r.curves
        return {"average": r.curves.mean(axis=1), "final": r.final, "early": r.curves[:, :early].mean(axis=1),
                "late": rest.mean(axis=1), "last": r.curves[:, -early:].mean(axis=1)}
    return {label: numbers(r) for label, r in results.items()}


def _arrays(results: dict) -> dict:
    return {f"{label}/{kind}": getattr(r, kind) for label, r in results.items()
            for kind in ("curves", "final", "final_explore")}


def _preamble(scale: Scale, rows: list[dict]) -> str:
    lines = [scale_note(scale), "", f"Level: MiniMario level seed {SPEC.level_seed}, difficulty {SPEC.difficulty}. "
             "Demonstrators' points, mean and 95% CI over their runs (the paper's numbers are for the Mario AI "
             "benchmark, a different game):", "", "| demonstrator | runs | points | paper |", "|---|---|---|---|"]
    for row in rows:
        ci = ci_summary(row["points"])
        paper = PAPER_POINTS.get(row["label"].replace("simulated ", ""), float("nan"))
        lines.append(f"| {row['label']} | {len(row['points'])} | {ci['mean']:.1f} "
                     f"[{ci['ci95'][0]:.1f}, {ci['ci95'][1]:.1f}] | {paper} |")
    return "\n".join(lines)


# ================================================================================
# Figure 3
# ================================================================================
def figure3(out: Path, scale: Scale = Scale(), progress: bool = True) -> dict:
    """Figure 3: learning curves of RL, RLfD (shaping), RLfD (HAT) and the LfD level.

    The demonstrations are single runs of the suboptimal RL agent.
    """
    row = _demonstrator_row("suboptimal RL", train_rl_demonstrator("suboptimal", SPEC, scale.seed), scale, 0)
    methods = paper_methods("mario")
    with TrialBar(len(methods) * scale.n_trials, "mario-fig3", progress) as bar:
        results = {label: _run(method, scale, row["demonstrations"], bar) for label, method in methods.items()}

    figure, ax = plt.subplots(figsize=(6.4, 4.0))
    bands = {label: per_demonstration(label, r, scale.demos_used) for label, r in results.items()}
    plot_learning_curves({k: bands[k] for k in ("RL", "RLfD (shaping)", "RLfD (HAT)")}, ax,
                         levels={"LfD": bands["LfD"]}, ylabel="points",
                         title=f"MiniMario, single-run suboptimal RL demonstrations ({scale.n_trials} trials; 95% CI "
                               f"over {scale.demos_used} demonstrations)")
    speed = {label: r.curves.mean(axis=1) for label, r in results.items()}
    early = max(1, round(EARLY_FRACTION * scale.n_episodes))
    per_trial = _per_trial(results, early)
    claims = figure3_claims(per_trial, scale.demos_used, early)
    windows = {f"{label}/{kind}": values for label, kinds in per_trial.items() for kind, values in kinds.items()
               if kind in WINDOW_KINDS}
    curve_rows = []
    for label, r in results.items():
        mean, low, high = r.mean_curve()
        curve_rows += [[label, e + 1, float(mean[e]), float(low[e]), float(high[e])] for e in range(r.n_episodes)]
    trials = [trial for label, r in results.items() for trial in trial_rows(label, row["label"], r)]
    summary = {"figure": "mario-fig3", "scale": scale.__dict__, "early_episodes": early, "level_seed": SPEC.level_seed,
               "difficulty": SPEC.difficulty, "demonstrator": _describe(row),
               "methods": {label: {"average": ci_summary(speed[label]), "final": ci_summary(r.final),
                                   "final_explore": ci_summary(r.final_explore)} for label, r in results.items()}}
    write_reproduction(out, "figure3", figure, {**_arrays(results), **windows}, TRIAL_HEADER, trials, curve_rows,
                       summary, claims, "MiniMario, Figure 3: the paper's claims tested", _preamble(scale, [row]))
    return summary


# ================================================================================
# Figure 4
# ================================================================================
def _bars(ax, types: list[str], results: dict, learners, metric: str, rl_values, title: str, n_demos: int,
          points=None) -> None:
    """Grouped bars (mean, 95% CI) per demonstrator type; RL as a band; demonstrators' points as diamonds."""
    width = 0.8 / len(learners)
    for k, label in enumerate(learners):
        stats = [ci_summary(Sample.by_demonstration(results[label][t].curves.mean(axis=1) if metric == "average"
                                                    else results[label][t].final, n_demos)) for t in types]
        mean = np.array([s["mean"] for s in stats])
        error = np.abs(np.array([s["ci95"] for s in stats]).T - mean)
        ax.bar(np.arange(len(types)) + (k - (len(learners) - 1) / 2) * width, mean, width, yerr=np.nan_to_num(error),
               capsize=3, label=label, color=colour(label), alpha=0.85)
    if points is not None:
        ax.plot(np.arange(len(types)), [p.mean() for p in points], "kD", ms=5, label="demonstrator")
    rl_band(ax, rl_values)
    ax.set_xticks(np.arange(len(types)), types, fontsize=8)
    ax.set_ylabel("points")
    ax.set_title(title)
    ax.legend(frameon=False, fontsize=7, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.1))
    ax.grid(alpha=0.3, axis="y")


def figure4(out: Path, scale: Scale = Scale(), progress: bool = True, human_demonstrations=None) -> dict:
    """Figure 4: (a) average and (b) final performance for the four demonstrator types.

    ``human_demonstrations``: a list of real human Demonstrations (from the MiniMario player)
    that replaces the simulated human; each is checked and scored by replaying it on the level.
    """
    demonstrators = paper_demonstrators(SPEC, scale.seed)
    rows = []
    for index, (label, demonstrator) in enumerate(demonstrators.items()):
        real_human = label == "simulated human" and human_demonstrations is not None
        rows.append(_human_row(human_demonstrations) if real_human else _demonstrator_row(label, demonstrator, scale,
                                                                                            index))
    types = [row["label"] for row in rows]
    methods = paper_methods("mario")
    results = {label: {} for label in LEARNERS}
    with TrialBar((1 + len(LEARNERS) * len(rows)) * scale.n_trials, "mario-fig4", progress) as bar:
        rl_results = _run(methods["RL"], scale, None, bar)
        for row in rows:
            for label in LEARNERS:
                results[label][row["label"]] = _run(methods[label], scale, row["demonstrations"], bar)

    figure, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(11.5, 4.2))
    _bars(ax_a, types, results, LEARNERS[:2], "average", rl_results.curves.mean(axis=1),
          "(a) average performance over learning", scale.demos_used)
    _bars(ax_b, types, results, LEARNERS, "final", rl_results.final,
          f"(b) final performance (after {scale.n_episodes} episodes)", scale.demos_used,
          points=[row["points"] for row in rows])
    figure.suptitle(f"MiniMario: the effect of the demonstrator ({scale.n_trials} trials per bar; 95% CI over "
                    f"{scale.demos_used} demonstrations)")

    average = {label: {t: r.curves.mean(axis=1) for t, r in per_type.items()} for label, per_type in results.items()}
    final = {label: {t: r.final for t, r in per_type.items()} for label, per_type in results.items()}
    rl_average, rl_final = rl_results.curves.mean(axis=1), rl_results.final
    claims = figure4_claims(types, {label: {t: {"average": average[label][t], "final": final[label][t]} for t in types}
                                    for label in LEARNERS},
                            {"average": rl_average, "final": rl_final},
                            {row["label"]: row["points"] for row in rows}, scale.demos_used)
    arrays = _arrays({"RL": rl_results})
    for label, per_type in results.items():
        arrays.update(_arrays({f"{label}/{t}": r for t, r in per_type.items()}))
    for row in rows:
        arrays[f"demonstrator/{row['label']}/points"] = row["points"]
    trials = trial_rows("RL", "none", rl_results) + [
        trial for label, per_type in results.items() for t, r in per_type.items() for trial in trial_rows(label, t, r)]
    summary = {"figure": "mario-fig4", "scale": scale.__dict__, "level_seed": SPEC.level_seed,
               "difficulty": SPEC.difficulty, "demonstrator_order": types,
               "demonstrators": {row["label"]: _describe(row) for row in rows},
               "RL": {"average": ci_summary(rl_average), "final": ci_summary(rl_final),
                      "final_explore": ci_summary(rl_results.final_explore)},
               "methods": {label: {t: {"average": ci_summary(average[label][t]), "final": ci_summary(final[label][t]),
                                       "final_explore": ci_summary(r.final_explore)} for t, r in per_type.items()}
                           for label, per_type in results.items()}}
    write_reproduction(out, "figure4", figure, arrays, TRIAL_HEADER, trials, None, summary, claims,
                       "MiniMario, Figure 4: the paper's claims tested", _preamble(scale, rows))
    return summary


# ================================================================================
# Benchmark
# ================================================================================
def bench_mario_learning(n_episodes: int = 3000, n_trials: int = 100, fig3_episodes: int = 1000,
                         n_jobs: int = 2) -> dict:
    """How fast MiniMario learns: compiled Q(λ) steps/s on one core, and Figure 3 at the paper's scale.

    Figure 3 runs its 4 methods × ``n_trials`` trials × ``fig3_episodes`` episodes (RL,
    shaping and HAT learn, LfD executes its tree) on ``n_jobs`` worker processes, without the
    cache, workers started afresh (as a real run pays them).  CPU time counts this process and
    its workers (they are shut down, and so reaped, before it is read): on a loaded machine
    wall time overstates the work and CPU time does not.
    """
    import resource
    import time

    from joblib.externals.loky import get_reusable_executor

    def cpu_seconds() -> float:
        return sum(resource.getrusage(who).ru_utime + resource.getrusage(who).ru_stime
                   for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))

    agent = make_agent(make_trial(MARIO, rl()))
    agent.episodes(2, 0)  # compile, or load the compiled kernel
    cpu, wall = time.process_time(), time.perf_counter()
    _, ticks = agent.play(n_episodes, 1)
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    measured = {"learning_steps_per_cpu_s": float(ticks.sum() / cpu),
                "learning_steps_per_wall_s": float(ticks.sum() / wall)}

    scale = Scale(n_trials=n_trials, n_episodes=fig3_episodes, n_jobs=n_jobs)
    row = _demonstrator_row("suboptimal RL", train_rl_demonstrator("suboptimal", SPEC, scale.seed), scale, 0)
    get_reusable_executor().shutdown(wait=True)
    cpu, wall = cpu_seconds(), time.perf_counter()
    for method in paper_methods("mario").values():
        run_trials(MARIO, method, n_trials=n_trials, n_episodes=fig3_episodes, seed=scale.seed,
                   demonstrations=row["demonstrations"], n_jobs=n_jobs, cache=False, progress=False)
    measured["fig3_wall_s"] = time.perf_counter() - wall
    get_reusable_executor().shutdown(wait=True)
    measured["fig3_cpu_s"] = cpu_seconds() - cpu
    return measured
