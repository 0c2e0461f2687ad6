"""This test process's DDS inside a network namespace of its own, only loopback up, as root.

The DDS tests that start participants in the pytest process itself (their subprocesses go
through ``unshare -n``) call :func:`loopback_namespace` around them: where the tests run as root
(CI does), the calling thread enters a fresh network namespace (``unshare(CLONE_NEWNET)``, a
per-thread attribute that the threads it starts, Cyclone's among them, inherit) in which only
``lo`` exists, brought up, and goes back to its own namespace afterwards. Elsewhere it does
nothing and the loopback-only configuration is the only guard.
"""

import contextlib
import ctypes
import os
import shutil
import socket
import subprocess

CLONE_NEWNET = 0x40000000  # sched.h


def interface_names() -> list:
    """The network interfaces the calling thread sees."""
    return sorted(name for _, name in socket.if_nameindex())


@contextlib.contextmanager
def loopback_namespace():
    """Run the block in a network namespace with only loopback up; yields True if it is one."""
    if not hasattr(os, "geteuid") or os.geteuid() != 0 or not shutil.which("ip"):
        yield False
        return
    libc = ctypes.CDLL(None, use_errno=True)
    original = os.open("/proc/thread-self/ns/net", os.O_RDONLY)
    try:
        if libc.unshare(CLONE_NEWNET) != 0:  # no CAP_SYS_ADMIN (a container without it)
            yield False
            return
        try:
            subprocess.run(["ip", "link", "set", "lo", "up"], check=True, capture_output=True)
            names = interface_names()
            if names != ["lo"]:
                raise RuntimeError(f"the test's network namespace has {names}, expected ['lo']")
            yield True
        finally:
            if libc.setns(original, CLONE_NEWNET) != 0:
                raise OSError(ctypes.get_errno(), "setns back to the test's own namespace")
    finally:
        os.close(original)
