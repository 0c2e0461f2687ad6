"""Building the documentation executes the notebooks; what they write (figures, GIFs, camera
files) goes to a temporary directory, never beside the notebooks, whose committed copies stay as
they are. A tiny site built with docs/conf.py's notebook settings shows it."""

import ast
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _notebook_settings() -> dict:
    """The nb_* settings of docs/conf.py (read, not executed: conf.py imports the package)."""
    tree = ast.parse((ROOT / "docs" / "conf.py").read_text())
    settings = {}
    for node in tree.body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1:
            target = node.targets[0]
            if isinstance(target, ast.Name) and target.id.startswith("nb_"):
                settings[target.id] = ast.literal_eval(node.value)
    return settings


def _notebook(source: str) -> dict:
    return {
        "cells": [
            {
                "cell_type": "code",
                "execution_count": None,
                "id": "write",
                "metadata": {},
                "outputs": [],
                "source": source,
            }
        ],
        "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3"}},
        "nbformat": 4,
        "nbformat_minor": 5,
    }


def test_the_docs_settings_execute_the_notebooks():
    settings = _notebook_settings()
    assert settings["nb_execution_mode"] == "force"
    assert settings["nb_execution_raise_on_error"] is True


def test_a_docs_build_leaves_the_notebooks_folder_as_it_was(tmp_path):
    pytest.importorskip("myst_nb", reason='myst-nb not installed (pip install "visualservo[docs]")')
    from sphinx.cmd.build import build_main

    source = tmp_path / "docs"
    notebooks = source / "notebooks"
    notebooks.mkdir(parents=True)
    conf = ["extensions = ['myst_nb']", "exclude_patterns = ['_build']"]
    conf += [f"{name} = {value!r}" for name, value in _notebook_settings().items()]
    (source / "conf.py").write_text("\n".join(conf) + "\n")
    (source / "index.md").write_text("# Site\n\n```{toctree}\nnotebooks/writes\n```\n")
    # A notebook that writes a figure into its working directory, as the project's do.
    (notebooks / "writes.ipynb").write_text(
        json.dumps(_notebook("open('figure.svg', 'w').write('<svg/>')\nprint('wrote')"))
    )
    before = sorted(p.name for p in notebooks.iterdir())
    status = build_main(["-q", "-b", "html", str(source), str(tmp_path / "html")])
    assert status == 0
    assert sorted(p.name for p in notebooks.iterdir()) == before  # no figure.svg beside it
    page = (tmp_path / "html" / "notebooks" / "writes.html").read_text()
    assert "wrote" in page  # the notebook did execute, and wrote its figure elsewhere
