"""``rlfd-teach reproduce NAME``: the paper's figures, their raw data and the claims they test.

Each reproduction writes into ``--out``: the figure (PNG and SVG), the raw per-trial
curves (``curves.npz``), tidy CSVs, and ``summary.json`` / ``summary.md`` stating each
of the paper's claims with the measured numbers, the criterion and whether it held.
Trials are cached (a rerun is instant) and seeded (a rerun gives the same bytes).
"""

from __future__ import annotations

from pathlib import Path

from ..experiments.backends import trial_backend, using
from ..validation import check_choice, check_int, check_n_jobs
from . import ablation, cartpole, holdout, mario, sensitivity, shipped
from .ablation import variants
from .cartpole import FIGURE1_LENGTH, cartpole_demonstrations
from .cartpole_claims import LONGEST_JUDGED, figure1_claims, figure2_claims
from .claims import NEAR_OPTIMAL_FRACTION, claims_markdown, smallest_length, welch_greater
from .mario import PAPER_POINTS
from .sensitivity import claims_heat_map
from .summaries import PAPER_DEMONSTRATIONS, TRIALS_PER_DEMONSTRATION, Scale

__all__ = ["FIGURE1_LENGTH", "LONGEST_JUDGED", "NEAR_OPTIMAL_FRACTION", "PAPER_POINTS", "REPRODUCTIONS", "Scale",
           "cartpole_demonstrations", "claims_heat_map", "claims_markdown", "figure1_claims", "figure2_claims",
           "reproduce", "shipped", "smallest_length", "variants", "welch_greater"]

#: Reproductions: name -> the function that runs it, ``function(out, scale, progress=...)``.
REPRODUCTIONS = {
    "cartpole-fig1": cartpole.figure1,
    "cartpole-fig2": cartpole.figure2,
    "cartpole-ablation": ablation.ablation,
    "cartpole-sensitivity": sensitivity.sensitivity,
    "cartpole-holdout": holdout.holdout,
    "mario-fig3": mario.figure3,
    "mario-fig4": mario.figure4,
}


def reproduce(name: str, out, *, n_trials: int | None = None, n_episodes: int = 1000, n_jobs: int = 2,
              seed: int = 2015, progress: bool = True, scheduler: str | None = None,
              n_demos: int = PAPER_DEMONSTRATIONS) -> dict:
    """Run one reproduction and write its files into ``out``; returns its summary.

    ``n_demos`` distinct demonstrations per type, each used in ``n_trials / n_demos`` trials (default
    ``n_trials``: 10 per demonstration, the paper's design).  More than the paper's 10 is a *powered*
    replication (docs/reproduction.md says how many each claim needs).

    ``scheduler`` says where the trials run (see :mod:`rlfd_teach.experiments.backends`): None for
    ``n_jobs`` joblib processes here, ``"local"`` for a Dask LocalCluster of ``n_jobs`` workers, or the
    address of a Dask scheduler (``tcp://HOST:8786``).  The numbers do not depend on it.
    """
    check_choice("name", name, REPRODUCTIONS, hint="see `rlfd-teach reproduce --help`")
    n_demos = check_int("n_demos", n_demos, 1)
    n_trials = TRIALS_PER_DEMONSTRATION * n_demos if n_trials is None else check_int("n_trials", n_trials, 1)
    scale = Scale(n_trials=n_trials, n_demos=n_demos, n_episodes=check_int("n_episodes", n_episodes, 1),
                  n_jobs=check_n_jobs(n_jobs), seed=check_int("seed", seed, 0))
    with trial_backend(scheduler, scale.n_jobs) as backend, using(backend):
        return REPRODUCTIONS[name](Path(out), scale, progress=progress)


def register(subparsers) -> None:
    """Add the ``reproduce`` command to the ``rlfd-teach`` command line."""
    parser = subparsers.add_parser("reproduce", help="reproduce a figure of the paper and test its claims")
    parser.add_argument("name", choices=sorted(REPRODUCTIONS), help="which figure")
    parser.add_argument("--trials", type=int, default=None,
                        help="trials per method and point (default: 10 per demonstration; paper: 100)")
    parser.add_argument("--demonstrations", type=int, default=PAPER_DEMONSTRATIONS,
                        help="distinct demonstrations per type (paper: 10; more: a powered replication, shipped "
                             "as NAME.Ndemos)")
    parser.add_argument("--episodes", type=int, default=1000, help="learning episodes per trial (paper: 1000)")
    parser.add_argument("--n-jobs", type=int, default=2, help="parallel worker processes (-1: all cores)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="run the trials on Dask: 'local' (a LocalCluster of --n-jobs workers) or a scheduler "
                             "address such as tcp://HOST:8786 (default: joblib on this machine)")
    parser.add_argument("--seed", type=int, default=2015, help="root seed of demonstrations and trials")
    parser.add_argument("--out", type=Path, default=None, help="output folder (default: results/NAME)")
    parser.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    parser.add_argument("--ship", action="store_true",
                        help="copy the compact results into the package (rlfd_teach/data/NAME.npz) for the notebooks")
    parser.set_defaults(func=main)


def main(args) -> int:
    """``rlfd-teach reproduce NAME``: run it, print each claim's verdict, optionally ship the results."""
    import matplotlib

    matplotlib.use("Agg")  # the command line draws into files only; notebooks keep their inline backend
    out = args.out or Path("results") / args.name
    summary = reproduce(args.name, out, n_trials=args.trials, n_episodes=args.episodes, n_jobs=args.n_jobs,
                        seed=args.seed, progress=not args.no_progress, scheduler=args.scheduler,
                        n_demos=args.demonstrations)
    for claim in summary.get("claims", []):
        verdict = {True: "held", False: "did NOT hold", None: "n/a"}[claim["held"]]
        print(f"claim {claim['number']}: {verdict} — {claim['statement']}")
    print(f"wrote {out}/ (figure, curves.npz, CSVs, summary.json, summary.md, package_data.npz)")
    if args.ship:
        print(f"shipped {shipped.ship(shipped.digest_name(args.name, args.demonstrations), out)}")
    return 0
