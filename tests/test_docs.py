"""The model documentation in docs/ against the code.

* Every assumption that ``surrogate-mdo assumptions`` prints has one row in an assumption table
  of docs/ (and docs/ documents no assumption that does not exist), with the value the code
  holds and a source. A row is a Markdown table row whose first cell is the printed key in
  backquotes: | `assumptions.<discipline>.<name>` | value | unit | meaning | source |
* Nothing in the repository points outside it (a user's clone has only the repository).
* Every relative link of the README and docs/ leads to a file of the repository.
"""

from __future__ import annotations

import importlib.util
import math
import re
from pathlib import Path

import pytest

from surrogate_mdo.inputs import load_mission
from surrogate_mdo.params import describe

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
ROW = re.compile(r"^\|\s*`(assumptions\.[A-Za-z0-9_.]+)`\s*\|(.*)\|\s*$")


def documented_rows(docs: Path = DOCS) -> dict[str, tuple[str, list[str]]]:
    """key -> (file, cells after the key); a key documented twice is an error."""
    rows: dict[str, tuple[str, list[str]]] = {}
    for path in sorted(docs.rglob("*.md")):
        for line in path.read_text(encoding="utf-8").splitlines():
            m = ROW.match(line.strip())
            if not m:
                continue
            key, cells = m.group(1), [c.strip() for c in m.group(2).split("|")]
            assert key not in rows, f"{key} documented twice ({rows[key][0]}, {path.name})"
            rows[key] = (path.name, cells)
    return rows


def listed_assumptions() -> dict[str, dict]:
    """What ``surrogate-mdo assumptions`` prints, by key."""
    return {r["key"]: r for r in describe(load_mission().assumptions, "assumptions.")}


def _same_value(documented: str, value) -> bool:
    text = documented.strip("`'\" ")
    if isinstance(value, bool):
        return text.lower() == str(value).lower()
    if isinstance(value, (int, float)):
        try:
            return math.isclose(float(text.replace(" ", "")), float(value), rel_tol=1e-12)
        except ValueError:
            return False
    return text == str(value)


def test_docs_and_assumptions_listing_agree():
    listed, documented = listed_assumptions(), documented_rows()
    missing = sorted(set(listed) - set(documented))
    unknown = sorted(set(documented) - set(listed))
    assert not missing, ("assumptions without a row in docs/ (add `| `key` | value | unit | meaning "
                         f"| source |` to the discipline's page): {missing}")
    assert not unknown, f"docs/ documents assumptions the code does not have: {unknown}"
    for key, (page, cells) in documented.items():
        assert len(cells) == 4, f"{page}: {key} needs 4 cells after the key, has {len(cells)}"
        value, _unit, _meaning, source = cells
        assert _same_value(value, listed[key]["value"]), \
            f"{page}: {key} documented as {value}, the code holds {listed[key]['value']!r}"
        assert source, f"{page}: {key} has no source"


def test_docs_rows_are_parsed_and_a_stale_value_is_caught(tmp_path):
    """The checker itself: a table row is read, a wrong value and a missing source fail."""
    page = tmp_path / "page.md"
    page.write_text("| key | value | unit | meaning | source |\n|---|---|---|---|---|\n"
                    "| `assumptions.cost.f3_team` | 1.0 | | team | TRANSCOST |\n"
                    "| `assumptions.cost.f6_schedule` | 1.5 | | schedule | |\n")
    rows = documented_rows(tmp_path)
    assert set(rows) == {"assumptions.cost.f3_team", "assumptions.cost.f6_schedule"}
    assert _same_value(rows["assumptions.cost.f3_team"][1][0], 1.0)
    assert not _same_value(rows["assumptions.cost.f6_schedule"][1][0], 1.0)
    assert rows["assumptions.cost.f6_schedule"][1][3] == ""
    assert _same_value("'ogive'", "ogive") and _same_value("True", True)
    assert not _same_value("1.0", True)


MODULE_CELL = re.compile(r"`([a-z_/]+\.py)`")


def _module_map() -> set[str]:
    """The modules named in the first cell of docs/README.md's module map."""
    text = (DOCS / "README.md").read_text(encoding="utf-8").split("## Module map", 1)[1]
    table = text.split("\n## ", 1)[0]
    return {m for line in table.splitlines() if line.startswith("| `")
            for m in MODULE_CELL.findall(line.split("|")[1])}


def test_module_map_names_every_module():
    """docs/ covers every module: each file of the package has its row in the module map, and
    the map names no file that does not exist."""
    package = ROOT / "surrogate_mdo"
    modules = {str(p.relative_to(package)) for p in package.rglob("*.py")
               if p.name != "__init__.py" and "__pycache__" not in p.parts}
    mapped = _module_map()
    assert not sorted(modules - mapped), ("modules without a row in docs/README.md's module map: "
                                          f"{sorted(modules - mapped)}")
    assert not sorted(mapped - modules), f"module map names missing files: {sorted(mapped - modules)}"


# Built from parts so that this file does not match itself.
OUTSIDE_POINTERS = ("../" + "shared", "shared/" + "reference", "microlauncher-" + "models",
                    "validation-and-" + "hints", "/work/" + "shared", "models " + "file")
TEXT_SUFFIXES = {".py", ".md", ".toml", ".json", ".csv", ".txt", ".cfg", ".ini", ""}


def _repository_text_files():
    for top in ("README.md", "pyproject.toml", "docs", "surrogate_mdo", "tests", "experiments",
                "results", ".ci"):
        path = ROOT / top
        files = [path] if path.is_file() else sorted(path.rglob("*")) if path.exists() else []
        for f in files:
            if f.is_file() and f.suffix in TEXT_SUFFIXES and "__pycache__" not in f.parts:
                yield f


def test_nothing_points_outside_the_repository():
    hits = []
    for f in _repository_text_files():
        try:
            text = f.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for pattern in OUTSIDE_POINTERS:
            if pattern in text:
                hits.append(f"{f.relative_to(ROOT)}: {pattern!r}")
    assert not hits, "pointers outside the repository (carry the facts into docs/): " + "; ".join(hits)


# A path of the machine that produced a result means nothing in a user's clone.
MACHINE_PATHS = ("/" + "work/", "/" + "tmp/", "/" + "home/", "/" + "root/", "C:" + "\\Users")


def test_results_and_docs_name_no_machine_path():
    hits = []
    for f in _repository_text_files():
        top = f.relative_to(ROOT).parts[0]
        if top not in ("README.md", "docs", "results"):
            continue
        text = f.read_text(encoding="utf-8", errors="replace")
        hits += [f"{f.relative_to(ROOT)}: {pattern!r}" for pattern in MACHINE_PATHS if pattern in text]
    assert not hits, "paths of the machine that wrote them (name the commit instead): " + "; ".join(hits)


LINK = re.compile(r"\[[^\]]*\]\(([^)#\s]+)(?:#[^)]*)?\)")


@pytest.mark.parametrize("page", ["README.md"] + sorted(
    str(p.relative_to(ROOT)) for p in DOCS.rglob("*.md")))
def test_relative_links_resolve(page):
    path = ROOT / page
    broken = [target for target in LINK.findall(path.read_text(encoding="utf-8"))
              if "://" not in target and not target.startswith("mailto:")
              and not (path.parent / target).exists()]
    assert not broken, f"{page}: links to missing files {broken}"


def _block(page: Path, name: str) -> str:
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    text = page.read_text(encoding="utf-8")
    assert begin in text and end in text, f"{page.name} lacks the markers of {name}"
    return text.split(begin, 1)[1].split(end, 1)[0].strip()


@pytest.mark.parametrize("page, name, written", [
    ("README.md", "reuse_vs_expendable", "results/reuse_vs_expendable/summary.md"),
    ("docs/cost.md", "cost_calibration", "results/cost/calibration.md"),
])
def test_pages_show_the_committed_tables(page, name, written):
    """A page's generated block is the table its script last wrote under results/."""
    assert (ROOT / written).exists(), f"{written} is not committed"
    assert _block(ROOT / page, name) == (ROOT / written).read_text(encoding="utf-8").strip(), \
        f"{page}'s {name} block differs from {written}: rerun the script that writes it"


def _experiment_script(name: str):
    spec = importlib.util.spec_from_file_location(f"experiment_{name}",
                                                  ROOT / "experiments" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def baseline_inputs():
    from surrogate_mdo.inputs import load_design
    return load_mission(), load_design()


def test_committed_cost_calibration_is_current(baseline_inputs):
    """results/cost/calibration.md (and so docs/cost.md) shows what the code gives today on the
    baseline: a change of the baseline, the sizing or the cost model must regenerate it."""
    script = _experiment_script("cost_calibration")
    today = script.calibration_report(*baseline_inputs)
    committed = (ROOT / "results" / "cost" / "calibration.md").read_text(encoding="utf-8")
    assert committed == today, ("results/cost/calibration.md is stale: run "
                                "python experiments/cost_calibration.py")


def test_committed_cost_crossover_is_current(baseline_inputs):
    """results/cost/cost_crossover.txt and the break-evens of docs/cost.md are today's."""
    from surrogate_mdo.vehicle.sizing import size_launcher
    script = _experiment_script("cost_crossover")
    mission, design = baseline_inputs
    launchers = [size_launcher(design, mission, reusable=r) for r in (True, False)]
    committed = (ROOT / "results" / "cost" / "cost_crossover.txt").read_text(encoding="utf-8")
    hint = "stale: run python experiments/cost_crossover.py"
    assert committed == script.crossover_text(*launchers, mission), f"cost_crossover.txt is {hint}"
    assert _block(DOCS / "cost.md", "cost_crossover") == script.docs_block(committed).strip(), \
        f"docs/cost.md's break-evens are {hint}"
