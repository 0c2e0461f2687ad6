"""Optional dependencies: import one, or say which pip extra installs it.

``import visualservo`` needs numpy alone. Images (OpenCV), figures (matplotlib, Pillow),
campaigns (pandas, pyarrow, tqdm), clusters (Dask) and the MuJoCo simulator are extras of the
package, imported only inside the functions that use them, through `require`.
"""

from __future__ import annotations

import importlib
from types import ModuleType

#: The pip extra that installs each optional top-level module, and the distribution it is in.
EXTRAS: dict[str, tuple[str, str]] = {
    "cv2": ("imaging", "opencv-python-headless"),
    "matplotlib": ("plot", "matplotlib"),
    "PIL": ("plot", "pillow"),
    "pandas": ("campaign", "pandas"),
    "pyarrow": ("campaign", "pyarrow"),
    "tqdm": ("campaign", "tqdm"),
    "dask": ("cluster", "dask[distributed]"),
    "distributed": ("cluster", "dask[distributed]"),
    "mujoco": ("mujoco", "mujoco"),
}


def require(module: str) -> ModuleType:
    """Import an optional dependency, or raise an ImportError naming the extra that installs it.

    Parameters
    ----------
    module : str
        The dotted module name, e.g. ``"cv2"`` or ``"matplotlib.pyplot"``; its top-level
        package must be a key of `EXTRAS`.

    Returns
    -------
    module
        The imported module.

    Raises
    ------
    ValueError
        If `module`'s top-level package is not an optional dependency of visualservo.
    ImportError
        If it is not installed; the message gives the ``pip install 'visualservo[extra]'``
        command.
    """
    if not isinstance(module, str):
        raise TypeError(f"module must be a str, got {type(module).__name__}")
    top = module.partition(".")[0]
    if top not in EXTRAS:
        raise ValueError(f"module '{module}' is not an optional dependency of visualservo")
    try:
        return importlib.import_module(module)
    except ImportError as error:
        extra, distribution = EXTRAS[top]
        raise ImportError(
            f"this part of visualservo needs {distribution} (module '{module}' is missing): "
            f"pip install 'visualservo[{extra}]' (or pip install 'visualservo[all]')"
        ) from error
