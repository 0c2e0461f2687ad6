"""Importing MuJoCo headless: choose the OpenGL back end before ``mujoco`` is imported.

MuJoCo reads ``MUJOCO_GL`` once, when it is imported. When the user has not set it, EGL is
taken if an EGL device initialises (Mesa's llvmpipe does, no GPU needed), else OSMesa if its
library is installed. The probe uses ctypes only (a few milliseconds), so that importing MuJoCo
for physics alone never pays for a renderer.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys

EXTRA = 'pip install "visualservo[mujoco]"'
INSTALL_GL = (
    "install EGL (Debian/Ubuntu: apt-get install libegl1 libgl1-mesa-dri) or OSMesa "
    "(apt-get install libosmesa6) and set MUJOCO_GL=egl or MUJOCO_GL=osmesa"
)


def _egl_starts() -> bool:
    """True when an EGL device display initialises (what MuJoCo's EGL context does)."""
    try:
        name = ctypes.util.find_library("EGL") or "libEGL.so.1"
        egl = ctypes.CDLL(name)
        egl.eglGetProcAddress.restype = ctypes.c_void_p
        egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
        query = egl.eglGetProcAddress(b"eglQueryDevicesEXT")
        platform = egl.eglGetProcAddress(b"eglGetPlatformDisplayEXT")
        if not query or not platform:
            return False
        query_devices = ctypes.CFUNCTYPE(
            ctypes.c_uint,
            ctypes.c_int,
            ctypes.POINTER(ctypes.c_void_p),
            ctypes.POINTER(ctypes.c_int),
        )(query)
        devices = (ctypes.c_void_p * 8)()
        count = ctypes.c_int(0)
        if not query_devices(8, devices, ctypes.byref(count)) or count.value < 1:
            return False
        get_display = ctypes.CFUNCTYPE(
            ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p, ctypes.c_void_p
        )(platform)
        egl_platform_device = 0x313F
        for k in range(count.value):
            display = get_display(egl_platform_device, devices[k], None)
            if not display:
                continue
            egl.eglInitialize.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
            if egl.eglInitialize(display, None, None):
                egl.eglTerminate.argtypes = [ctypes.c_void_p]
                egl.eglTerminate(display)
                return True
        return False
    except (OSError, AttributeError, TypeError, ValueError):
        return False


def _osmesa_installed() -> bool:
    return ctypes.util.find_library("OSMesa") is not None


def choose_backend() -> str:
    """Set ``MUJOCO_GL`` when it is unset (egl, else osmesa) and return it."""
    chosen = os.environ.get("MUJOCO_GL")
    if chosen:
        return chosen
    if "mujoco" in sys.modules:  # too late to choose: MuJoCo picked its own default
        return "(chosen by mujoco at import)"
    chosen = "egl" if _egl_starts() else ("osmesa" if _osmesa_installed() else "egl")
    os.environ["MUJOCO_GL"] = chosen
    if chosen == "osmesa":
        os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    return chosen


def import_mujoco():
    """The ``mujoco`` module, imported headless; ImportError naming the extra when missing."""
    if "mujoco" not in sys.modules:
        choose_backend()
    try:
        import mujoco
    except ImportError as error:
        raise ImportError(
            f"visualservo.sim.mujoco needs the MuJoCo package: {EXTRA} ({error})"
        ) from None
    return mujoco


def make_renderer(mujoco, model, height: int, width: int):
    """A ``mujoco.Renderer`` of (height, width) or RuntimeError saying what to install."""
    try:
        return mujoco.Renderer(model, height=height, width=width)
    except Exception as error:
        backend = os.environ.get("MUJOCO_GL")
        hint = (
            f"MUJOCO_GL={backend}"
            if backend
            else "MUJOCO_GL unset: mujoco was imported before visualservo.sim.mujoco could set it"
        )
        raise RuntimeError(
            f"MuJoCo could not start a headless renderer ({hint}): {error}; {INSTALL_GL}"
        ) from None


_RENDERER_ERROR: list = []


def renderer_error() -> str | None:
    """None when a headless renderer starts here, else what went wrong and what to install
    (tried once per process, on an empty model)."""
    if not _RENDERER_ERROR:
        mujoco = import_mujoco()
        model = mujoco.MjModel.from_xml_string("<mujoco><worldbody/></mujoco>")
        try:
            make_renderer(mujoco, model, 8, 8).close()
            _RENDERER_ERROR.append(None)
        except RuntimeError as error:
            _RENDERER_ERROR.append(str(error))
    return _RENDERER_ERROR[0]
