"""What a run's numbers depend on beyond its inputs and seed: the package versions and the machine.

The same seed gives the same archive on one machine with one set of packages, whatever the BLAS
thread count and the number of workers. Another machine or another build of the numerical
packages can give another study: the first different rounding in a GP fit or a trajectory sends
the chaotic search elsewhere (results/optimizer/benchmark_validation.md, session 16). So a run
folder's manifest records the package versions and each session's machine, the output folders of
experiments/compare_to_reference.py and benchmark_optimizer.py hold both (environment.json), and a
difference there is the first thing to look for when a study does not repeat.
"""

from __future__ import annotations

import json
import os
import platform
from importlib import metadata
from pathlib import Path

PACKAGES = ("surrogate_mdo", "numpy", "scipy", "pandas", "matplotlib", "pymoo", "scikit-learn", "numba",
            "llvmlite", "threadpoolctl")


def package_versions() -> dict:
    """Python's version and each numerical package's (None where it is not installed)."""
    out = {"python": platform.python_version()}
    for pkg in PACKAGES:
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = None
    return out


def machine() -> dict:
    """The operating system, the architecture, the processor's model name (Linux) and core count."""
    model = platform.processor() or None
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.is_file():
        for line in cpuinfo.read_text(errors="replace").splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    return {"system": platform.system(), "machine": platform.machine(), "processor": model,
            "cpu_count": os.cpu_count()}


def environment() -> dict:
    return {"versions": package_versions(), "machine": machine()}


def write_environment(folder: Path) -> Path:
    """``folder/environment.json``: the environment of the runs written there."""
    path = Path(folder) / "environment.json"
    path.write_text(json.dumps(environment(), indent=1) + "\n")
    return path
