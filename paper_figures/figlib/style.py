"""The look every figure shares: a heading with the figure number, the thesis' caption and what this
reproduction shows underneath, a footer naming the runs, PNG (100 dpi) and PDF written atomically."""
import os
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

WIDTH, HEIGHT = 12.0, 7.5  # inches: 1200 × 750 pixels at 100 dpi
ACTION_COLOURS = ["#3b6fb6", "#bbbbbb", "#c8443a"]  # low action blue, middle grey, high action red (the thesis' shades)
READING_STYLES = {"defaults": dict(color="#1f4e96", ls="-"), "bias_absorbing": dict(color="#c8443a", ls="--"),
                  "terminal_bootstrap": dict(color="#2a8a4a", ls="-."), "lspi": dict(color="#7a4fa0", ls=":"),
                  "q_learning": dict(color="#d08a1e", ls=":")}


def new_figure(figure, rows=1, cols=1, **kw):
    fig, axes = plt.subplots(rows, cols, figsize=(WIDTH, HEIGHT), squeeze=False, **kw)
    fig.suptitle(_heading(figure), fontsize=13, fontweight="bold")
    return fig, axes


def _heading(figure):
    if figure.number[0].isdigit():
        return f"Fig. {figure.number} (apibrm reproduction): {figure.title}"
    if figure.stem.startswith("results_"):
        return f"Results ({figure.number}): {figure.title}"
    return f"Theory check ({figure.number}): {figure.title}"


def colorbar(fig, im, axes, label):
    """A colour bar for the image im, drawn beside the axes (a row) once the layout is done."""
    if not hasattr(fig, "_apibrm_colorbars"):
        fig._apibrm_colorbars = []
    fig._apibrm_colorbars.append((im, list(axes), label))


def finish(fig, figure, runs, out_dir, version):
    label = f"Thesis Fig. {figure.number}" if figure.number[0].isdigit() else "Thesis"
    text = f"{label} (line {figure.thesis_line}): {figure.caption}\nThis figure: {figure.shows}"
    wrapped = "\n".join(textwrap.fill(part, 170) for part in text.split("\n"))
    lines = wrapped.count("\n") + 1
    names = ", ".join(sorted(runs))
    source = f"runs: {names if len(names) < 120 else f'{len(runs)} (named in the sidecar)'}" if runs else "the recorded studies under docs/results (named in the sidecar)"
    footer = f"apibrm {version} · {source} · sidecar {figure.stem}.json"
    bottom = 0.04 + 0.022 * (lines + 1)
    bars = getattr(fig, "_apibrm_colorbars", [])
    fig.tight_layout(rect=(0, bottom, 0.9 if bars else 1, 0.95))
    for im, axes, label in bars:  # beside the row they belong to, in the margin kept for them
        boxes = [a.get_position() for a in axes]
        y0, y1 = min(b.y0 for b in boxes), max(b.y1 for b in boxes)
        cax = fig.add_axes([0.915, y0, 0.012, y1 - y0])
        fig.colorbar(im, cax=cax, label=label)
    fig.text(0.01, bottom - 0.01, wrapped, fontsize=8.5, va="top", ha="left", wrap=False)
    fig.text(0.99, 0.008, footer, fontsize=7, color="#666666", ha="right", va="bottom")
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, f"{figure.stem}.{ext}")
        tmp = f"{path}.tmp.{ext}"
        fig.savefig(tmp, dpi=100, format=ext, metadata=None if ext == "png" else {"CreationDate": None})
        os.replace(tmp, path)
    plt.close(fig)
