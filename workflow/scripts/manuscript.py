"""Typeset the reproduction note paper/ms.tex into results/paper/ms.pdf."""

from pathlib import Path

from leishsim.manuscript import build_pdf
from leishsim.runtime import snakemake_job

with snakemake_job(snakemake):  # noqa: F821 (injected by Snakemake)
    output = Path(snakemake.output[0])
    build_pdf(snakemake.input.tex, output.parent, log=Path(snakemake.log[0]).with_suffix(".latexmk.log"),
              bibliography_directory=Path(snakemake.input.bib).parent)
