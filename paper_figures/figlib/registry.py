"""The figure table: every fig<N>_*.py, theory_*.py and results_*.py module of paper_figures/ defines
FIGURE = Figure(...), found here.

A Figure has the thesis' figure number (or a theory name), a file stem (fig5_6_pendulum_policies),
the thesis' caption and line, what this project's version shows, runs(quick) → the RunSpecs it
reads, and draw(runs, ax_maker) → the plotted series {label: values}, for the sidecar."""
import importlib
import os
import pkgutil
import re
from dataclasses import dataclass
from typing import Callable


@dataclass
class Figure:
    number: str            # "5.6", or a theory name: "mixing", "rate", "concentrability", "capacity", "bound"
    stem: str              # the file name without extension: fig5_6_pendulum_policies
    title: str             # a short title for the figure's heading
    caption: str           # the thesis' caption (its reference), or the theory check it draws
    thesis_line: int       # where the caption (or the statement checked) is in the thesis text
    shows: str             # what this project's figure shows against the thesis' figure
    runs: Callable         # runs(quick: bool) -> {name: RunSpec}
    draw: Callable         # draw(runs: {name: RunFolder}, fig) -> {series label: list of numbers}
    headline: bool = False  # committed under docs/figures/ and shown in README's gallery
    recorded: Callable = None  # a figure drawn from the recorded studies: () -> {path: SHA-256} of the files its last draw read


def all_figures():
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    found = []
    for info in pkgutil.iter_modules([here]):
        if re.match(r"^(fig\d|theory_|results_)", info.name):
            module = importlib.import_module(info.name)
            found.append(module.FIGURE)
    return sorted(found, key=_order)


def _order(f):
    parts = f.number.split(".")
    if parts[0].isdigit():
        return (0, int(parts[0]), int(parts[1]), f.stem)
    return (1, 0, 0, f.stem)


def select(figures, only):
    """The figures named in --only (numbers like 5.6 or theory names), or all; an unknown name is an error."""
    if not only:
        return figures
    wanted = [w.strip() for w in only.split(",") if w.strip()]
    known = {f.number for f in figures}
    unknown = [w for w in wanted if w not in known]
    if unknown:
        raise ValueError(f"--only {only}: no figure {', '.join(unknown)} (figures: {', '.join(f.number for f in figures)})")
    return [f for f in figures if f.number in wanted]
