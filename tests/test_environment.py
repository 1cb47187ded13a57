"""The record of what a run's numbers depend on beyond its inputs: package versions and machine."""

import json
import os

import numpy
import scipy

from surrogate_mdo.environment import environment, machine, package_versions


def test_versions_are_those_of_the_installed_packages():
    v = package_versions()
    assert v["numpy"] == numpy.__version__
    assert v["scipy"] == scipy.__version__
    assert v["python"].count(".") == 2


def test_machine_names_the_core_count_and_is_json():
    m = machine()
    assert m["cpu_count"] == os.cpu_count()
    assert m["machine"]
    assert json.loads(json.dumps(environment())) == environment()


def test_the_environment_is_written_beside_the_runs(tmp_path):
    from surrogate_mdo.environment import write_environment

    assert json.loads(write_environment(tmp_path).read_text()) == environment()
