# SPDX-License-Identifier: Apache-2.0
"""What every experiment shares: its arguments (--model, --out, --processes) and its results
file. An experiment writes to --out, by default build/experiments/<name>/ in the repository;
experiments/<name>/ holds the committed results (pass --out experiments/<name> to refresh)."""
from __future__ import annotations

import argparse
import contextlib
import sys
from pathlib import Path
from typing import Iterator, List, Optional

ROOT = Path(__file__).resolve().parents[1]


def reset_only() -> dict:
    """The paper's reset-only network as the benchmarks run it (cpg.robustness.NETWORKS:
    k_c 0, Kp knee 6, r0 0.7 and every optional term of the walking defaults off), so that an
    experiment's "reset only" is the same network everywhere (a fresh dict: callers add to it)."""
    from cpg.robustness import NETWORKS  # the sim: only the experiments that walk import it
    return dict(NETWORKS["reset-only"])


def parser(name: str, doc: str) -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog=name, description=doc.split("\n\n")[0])
    ap.add_argument("--model", type=Path,
                    help="learned .cpgmodel (default: the sim's, data/models/subject01.cpgmodel, which is "
                         "what `cpg fit` learns from the bundled demonstration, as run_demo.sh does)")
    ap.add_argument("--out", type=Path, default=ROOT / "build" / "experiments" / name,
                    help="output directory (default: build/experiments/%s in the repository)" % name)
    ap.add_argument("--processes", type=int, help="walks in parallel (default: every core)")
    return ap


def parse(ap: argparse.ArgumentParser, argv: Optional[List[str]] = None) -> argparse.Namespace:
    """Parse; a missing model file is a usage error; --out is created."""
    a = ap.parse_args(argv)
    if a.model is not None and not a.model.is_file():
        ap.error("--model %s: no such file (python -m cpg fit DEMO.csv --out FILE makes one)" % a.model)
    a.out.mkdir(parents=True, exist_ok=True)
    return a


class _Tee:
    def __init__(self, *streams) -> None:
        self.streams = streams

    def write(self, text: str) -> int:
        for s in self.streams:
            s.write(text)
        return len(text)

    def flush(self) -> None:
        for s in self.streams:
            s.flush()


@contextlib.contextmanager
def results(path: Path) -> Iterator[None]:
    """Print to stdout and to `path` (the experiment's results.txt) at once."""
    with open(path, "w") as f:
        out, sys.stdout = sys.stdout, _Tee(sys.stdout, f)
        try:
            yield
        finally:
            sys.stdout = out
