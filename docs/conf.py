"""Sphinx configuration of the visualservo documentation (API from the docstrings, notebooks).

Build: pip install ".[docs]" && python -m sphinx -W --keep-going -b html docs docs/_build/html
"""

import importlib.util
import sys
from pathlib import Path

import visualservo

# The C++ API page, generated at every build from the headers' comments (scripts/mkdoc.py),
# so that it cannot fall behind them (git-ignored).
_here = Path(__file__).resolve().parent
_spec = importlib.util.spec_from_file_location("mkdoc", _here.parent / "scripts" / "mkdoc.py")
_mkdoc = importlib.util.module_from_spec(_spec)
sys.modules["mkdoc"] = _mkdoc  # dataclasses look their module up there
_spec.loader.exec_module(_mkdoc)
_cpp_api = _mkdoc.render_cpp_api(_mkdoc.read_all())
if not (_here / "cpp_api.rst").is_file() or (_here / "cpp_api.rst").read_text() != _cpp_api:
    (_here / "cpp_api.rst").write_text(_cpp_api)

project = "visualservo"
author = "visualservo developers"
copyright = "the visualservo developers"
release = visualservo.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_nb",  # Markdown pages (MyST) and the notebooks
]
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
exclude_patterns = ["_build", "figures", "**/.ipynb_checkpoints"]

# The API: the docstrings as written (numpydoc), members in source order.
autodoc_default_options = {"members": True, "member-order": "bysource"}
autodoc_typehints = "none"  # the docstrings give the types, shapes, frames and units
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False

# The notebooks: executed while the docs are built (a few seconds each), so that the pages show
# their outputs; a failing cell fails the build.
nb_execution_mode = "force"
# In a temporary working directory: what the notebooks write (figures, GIFs, camera files) does
# not overwrite the copies committed beside them, so a build leaves the source tree as it was.
nb_execution_in_temp = True
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_merge_streams = True

html_theme = "alabaster"
html_static_path = []
html_title = f"visualservo {release}"
