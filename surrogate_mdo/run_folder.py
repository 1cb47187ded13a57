"""What a run folder holds, what identifies the run in it, and its manifest.

    RUN/experiment.toml    the experiment as started (command-line overrides merged in); its
                           mission_file and design_space_file point to the copies beside it
    RUN/mission.toml       copy of the mission the run was started with
    RUN/design_space.toml  copy of the design space the run was started with
    RUN/manifest.json      identity, package versions, sessions (machine, start, end, outcome), counts
    RUN/archive.sqlite     every true evaluation and its outputs (the optimizer's archive)
    RUN/evaluations.csv, pareto.csv, history.csv, *.png   drawn from the archive alone

The folder is self-contained: it can be copied to another path or machine and resumed there.
The run's identity (package version, a hash of the model's source code, hashes of the three
input files) is kept in the archive; a resume with any of them changed is refused unless forced.
Every file is written atomically: a stop at any moment leaves the old file or the new one.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import tomllib
from pathlib import Path

from surrogate_mdo.errors import InputError

ARCHIVE = "archive.sqlite"
CONFIG = "experiment.toml"
MISSION = "mission.toml"
SPACE = "design_space.toml"
MANIFEST = "manifest.json"
LOCK = ".lock"
TABLES = ("evaluations.csv", "pareto.csv", "history.csv")
# what a run writes (and ``--force`` may remove); anything else in the folder is left alone
RUN_FILES = (CONFIG, MISSION, SPACE, MANIFEST, ARCHIVE, ARCHIVE + "-wal", ARCHIVE + "-shm",
             ARCHIVE + ".lock", *TABLES)

PACKAGE_DIR = Path(__file__).resolve().parent
# the code whose edits can change an evaluation or a proposal: everything but the presentation
_PRESENTATION = ("commands", "plots", "cli.py", "study.py", "run_folder.py", "data/demo.toml")
_SOURCE_SUFFIXES = (".py", ".json", ".npz", ".toml", ".csv")

IDENTITY_NAMES = {"package_version": "the package version", "model_source": "the model's source code",
                  "mission": f"the mission ({MISSION})", "design_space": f"the design space ({SPACE})",
                  "experiment": f"the experiment settings ({CONFIG})"}


def write_atomic(path: Path, text: str) -> None:
    """Write, fsync, rename, fsync the folder: a reader sees the old file or the new one."""
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    try:
        fd = os.open(path.parent, os.O_RDONLY)
    except OSError:  # pragma: no cover - platforms without directory handles
        return
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def source_hash() -> str:
    """SHA-256 over the package's model and optimizer files (paths and contents)."""
    h = hashlib.sha256()
    for path in sorted(PACKAGE_DIR.rglob("*")):
        rel = path.relative_to(PACKAGE_DIR).as_posix()
        if (path.suffix not in _SOURCE_SUFFIXES or "__pycache__" in rel
                or any(rel == p or rel.startswith(p + "/") for p in _PRESENTATION)):
            continue
        h.update(rel.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def _settings_hash(path: Path, leave_out: tuple[str, ...] = ()) -> str:
    """Hash of a TOML file as parsed: comments and layout do not count, values do."""
    data = tomllib.loads(path.read_text())
    for key in leave_out:
        data.pop(key, None)
    return _sha256(json.dumps(data, sort_keys=True, default=str).encode())


def identity(run_dir: Path) -> dict:
    """What the run depends on besides seed, budget and optimizer settings (which the optimizer
    checks itself). The experiment's [executor] is left out: where a run evaluates may change
    between sessions, since serial, process-pool and Dask runs give the same archive."""
    from surrogate_mdo import __version__
    return {"package_version": __version__, "model_source": source_hash(),
            "mission": _settings_hash(run_dir / MISSION), "design_space": _settings_hash(run_dir / SPACE),
            "experiment": _settings_hash(run_dir / CONFIG, leave_out=("executor",))}


def identity_changes(stored: dict, current: dict) -> list[str]:
    """The names of the identity entries that differ, in words."""
    return [IDENTITY_NAMES.get(k, k) for k in sorted(set(stored) | set(current)) if stored.get(k) != current.get(k)]


# ------------------------------------------------------------------ a new run folder

def check_free(run_dir: Path, force: bool) -> list[str]:
    """Refuse a folder that holds anything, unless forced; returns the run files to remove."""
    if run_dir.exists() and not run_dir.is_dir():
        raise InputError(str(run_dir), "--out", "is a file, not a folder")
    held = sorted(p.name for p in run_dir.iterdir()) if run_dir.is_dir() else []
    held = [n for n in held if n != LOCK]
    if not held or force:
        return [n for n in held if n in RUN_FILES]
    if ARCHIVE in held:
        raise InputError(str(run_dir), ARCHIVE, f"a run already exists here; use `surrogate-mdo resume "
                         f"{run_dir}`, choose another --out, or --force to start over")
    shown = ", ".join(held[:4]) + (", ..." if len(held) > 4 else "")
    raise InputError(str(run_dir), "--out", f"the folder holds other files ({shown}); choose an empty or "
                     "new folder, or --force to start a run over them")


def populate(run_dir: Path, config_path: Path, overrides: dict) -> None:
    """Write the run's copies of its inputs, the experiment last."""
    from surrogate_mdo.experiment import load_experiment
    from surrogate_mdo.inputs.design import MODE_DESIGN_SPACE_FILES
    from surrogate_mdo.inputs.mission import DEFAULT_MISSION_FILE

    exp = load_experiment(config_path)
    write_atomic(run_dir / MISSION, Path(exp.mission_path or DEFAULT_MISSION_FILE).read_text())
    # no space file given: the recovery mode's shipped one (it overrides the mode's space alike)
    shipped = MODE_DESIGN_SPACE_FILES[exp.mission.recovery.mode]
    write_atomic(run_dir / SPACE, Path(exp.design_space_path or shipped).read_text())
    local = {"mission_file": MISSION, "design_space_file": SPACE, **overrides}
    write_atomic(run_dir / CONFIG, merge_overrides(config_path.read_text(), local))
    load_experiment(run_dir / CONFIG)  # the copy must describe the same experiment, or fail here


def merge_overrides(text: str, overrides: dict) -> str:
    """Top-level keys replace theirs before the first table; executor keys get their own table."""
    if not overrides:
        return text
    top = {k: v for k, v in overrides.items() if k != "executor"}
    body = text
    if top:
        first_table = re.search(r"(?m)^\s*\[", body)
        cut = first_table.start() if first_table else len(body)
        head, tables = body[:cut], body[cut:]
        for k in top:
            head = re.sub(rf"(?m)^\s*{k}\s*=.*\n?", "", head)
        body = "\n".join(f"{k} = {json.dumps(v)}" for k, v in top.items()) + "\n" + head + tables
    if "executor" in overrides:
        body = re.sub(r"(?ms)^\[executor\].*?(?=^\[|\Z)", "", body)
        body += "\n[executor]\n" + "\n".join(f"{k} = {json.dumps(v)}" for k, v in overrides["executor"].items()) + "\n"
    return body


# ------------------------------------------------------------------ manifest

def read_manifest(run_dir: Path) -> dict:
    path = run_dir / MANIFEST
    if not path.exists():
        return {}
    try:
        data = json.loads(path.read_text())
    except (ValueError, UnicodeDecodeError) as exc:
        raise InputError(str(path), "-", f"cut short or not JSON ({exc}); restore it from a copy, or delete "
                         "it to resume without the record of earlier sessions") from None
    if not isinstance(data, dict):
        raise InputError(str(path), "-", "not a manifest (expected a JSON object); restore or delete it")
    return data


def write_manifest(run_dir: Path, data: dict) -> None:
    write_atomic(run_dir / MANIFEST, json.dumps(data, indent=2, allow_nan=False, default=str) + "\n")
