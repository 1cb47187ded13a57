"""The compiler for the package's numerical kernels.

The flight kernel (atmosphere, gravity, equations of motion, integrator) and the aerodynamic
table lookup it calls are written as plain scalar functions on floats and numpy arrays, so
that numba compiles them to machine code. This module sits below both ``flight`` and
``vehicle`` (it imports neither), so that imports keep running one way. Set
``SURROGATE_MDO_NOJIT=1`` to run the same code as plain Python (for debugging and for the
speed comparison in ``experiments/bench_true_model.py``).

Compiled code is cached on disk. Numba checks only the source file of the function it loads,
not the files of the functions it calls: after an edit of guidance.py, the cached kernel of
kernel.py would still run the old guidance. So the cache lives in a directory named by a hash
of every source file that compiles with ``njit``: any edit of any of them starts a fresh cache.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

JIT_ENABLED = os.environ.get("SURROGATE_MDO_NOJIT", "") in ("", "0")
PACKAGE_DIR = Path(__file__).resolve().parent


def compiled_sources() -> list[Path]:
    """The package's source files that compile with njit, in a fixed order."""
    return sorted(p for p in PACKAGE_DIR.rglob("*.py")
                  if p.name == "jit.py" or "import njit" in p.read_text(encoding="utf-8"))


def cache_dir() -> Path:
    """Where this version of the compiled kernel is cached: under NUMBA_CACHE_DIR if set, else
    under the package's __pycache__, else (read-only install) under ~/.cache."""
    digest = hashlib.sha256()
    for path in compiled_sources():
        digest.update(path.relative_to(PACKAGE_DIR).as_posix().encode())
        digest.update(path.read_bytes())
    name = f"kernel-{digest.hexdigest()[:16]}"
    roots = [os.environ.get("NUMBA_CACHE_DIR"), PACKAGE_DIR / "__pycache__",
             Path.home() / ".cache" / "surrogate_mdo"]
    for root in filter(None, roots):
        path = Path(root) / name
        try:
            path.mkdir(parents=True, exist_ok=True)
        except OSError:
            continue
        if os.access(path, os.W_OK):
            return path
    return Path(roots[-1]) / name


if JIT_ENABLED:
    import numba

    numba.config.CACHE_DIR = str(cache_dir())

    def njit(fn=None, *, inline: bool = False):
        """Compile ``fn``; ``inline=True`` inlines it into its compiled callers, for a small
        helper inside a hot loop (a call there cost the loop its vectorisation)."""
        def compile_(f):
            return numba.njit(cache=True, nogil=True, inline="always" if inline else "never")(f)
        return compile_ if fn is None else compile_(fn)
else:
    def njit(fn=None, *, inline: bool = False):
        return (lambda f: f) if fn is None else fn
