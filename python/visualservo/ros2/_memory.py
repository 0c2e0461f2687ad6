"""Keep freed image-sized buffers in the process's heap, for the latency of large messages.

glibc's malloc serves a block above its mmap threshold (at first 128 KiB, raised as such blocks
are freed) by mapping fresh pages, and gives the top of its heaps back to the system above its
trim threshold (twice the mmap one). A 640 x 480 rgb8 image is 900 KiB, and each message is
copied a few times (the CDR, Cyclone's sample, the bytes taken, the numpy image): the blocks
freed after one message are handed back, and the next message's copies fault every page in
anew, some 225 page faults a copy. With both thresholds raised the freed blocks stay and are
reused: a 640 x 480 image over loopback went from a median of 2.5 ms to 1.5 ms
(benchmarks/python/ros2_bench.py).
"""

import ctypes
import ctypes.util

__all__ = ["reuse_freed_memory"]

_M_TRIM_THRESHOLD = -1  # mallopt's parameters (malloc.h)
_M_MMAP_THRESHOLD = -3
_MMAP_THRESHOLD_MAX = 32 << 20  # glibc's HEAP_MAX / 2 on 64-bit machines


def reuse_freed_memory(mmap_threshold: int = 16 << 20, trim_threshold: int = 64 << 20) -> bool:
    """Let this process reuse freed blocks of up to ``mmap_threshold`` bytes (glibc ``mallopt``).

    Process-wide: blocks below ``mmap_threshold`` come from the heap, and up to
    ``trim_threshold`` bytes of freed memory at the top of a heap stay mapped instead of going
    back to the system. The ``visualservo ros2`` nodes call it; a program of its own that
    moves images calls it once (or sets glibc's ``GLIBC_TUNABLES=glibc.malloc.mmap_threshold=
    16777216:glibc.malloc.trim_threshold=67108864``).

    Parameters
    ----------
    mmap_threshold : int, default 16 MiB
        Bytes; blocks of this size and above are still mapped of their own (at most 32 MiB).
    trim_threshold : int, default 64 MiB
        Bytes of free memory a heap keeps at its top (>= ``mmap_threshold``).

    Returns
    -------
    bool
        True if set; False where the C library is not glibc (nothing changes).

    Raises
    ------
    ValueError
        If ``mmap_threshold`` is not in 128 KiB .. 32 MiB or ``trim_threshold`` is below it.
    TypeError
        If either is not an int.
    """
    for name, value in (("mmap_threshold", mmap_threshold), ("trim_threshold", trim_threshold)):
        if isinstance(value, bool) or not isinstance(value, int):
            raise TypeError(f"{name}: expected an int (bytes), got {type(value).__name__}")
    if not 128 << 10 <= mmap_threshold <= _MMAP_THRESHOLD_MAX:
        raise ValueError(f"mmap_threshold: {mmap_threshold} bytes is outside 128 KiB .. 32 MiB")
    if trim_threshold < mmap_threshold:
        raise ValueError(
            f"trim_threshold: {trim_threshold} bytes is below mmap_threshold ({mmap_threshold})"
        )
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name)
        mallopt = libc.mallopt
        libc.gnu_get_libc_version  # noqa: B018 - glibc's own symbol: another libc is left alone
    except (OSError, AttributeError, TypeError):
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    mallopt.restype = ctypes.c_int
    set_mmap = mallopt(_M_MMAP_THRESHOLD, mmap_threshold)
    set_trim = mallopt(_M_TRIM_THRESHOLD, min(trim_threshold, 2**31 - 1))
    return bool(set_mmap and set_trim)
