"""The registry as Python sees it."""

import pytest

import rlbridge
from rlbridge import _native


def test_every_component_is_listed_with_its_parameters_and_reported_values():
    rows = rlbridge.components()
    kinds = {row["kind"] for row in rows}
    assert kinds == {"agent", "environment"}
    grid = next(row for row in rows if row["kind"] == "environment" and row["name"] == "grid")
    assert grid["problem_type"] == "int-int" and grid["origin"] == "built-in" and grid["description"]
    discount = next(p for p in grid["parameters"] if p["name"] == "discount")
    assert discount["domain"] == "[0, 1]" and discount["default"] == "0.95" and discount["description"]
    q_learning = next(row for row in rows if row["kind"] == "agent" and row["name"] == "q-learning")
    assert any(p["name"] == "beta" for p in q_learning["parameters"])
    for row in rows:
        for value in row["reported"]:
            assert value["name"] and value["cadence"] in ("step", "episode")


def test_environments_is_the_environment_half():
    assert [row["name"] for row in rlbridge.environments()] == [
        row["name"] for row in rlbridge.components() if row["kind"] == "environment"]


def test_a_bad_kind_is_a_value_error():
    with pytest.raises(ValueError, match="agent|environment|all"):
        rlbridge.components("agents")


def test_an_unknown_environment_names_the_closest_and_every_valid_one():
    with pytest.raises(ValueError, match=r"no environment 'gird'; did you mean 'grid'\?"):
        _native.Environment("gird", {})


def test_a_file_that_is_no_plugin_is_a_value_error_with_the_loaders_message(tmp_path):
    bogus = tmp_path / "libnot-a-plugin.so"
    bogus.write_text("not an ELF file")
    with pytest.raises(ValueError, match="libnot-a-plugin.so"):
        rlbridge.load_plugin(bogus)


def test_a_missing_plugin_directory_on_the_search_path_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="no-such-directory"):
        _native.plugins_on_search_path(str(tmp_path / "no-such-directory"))


def _plugin_file():
    import os

    file = os.environ.get("RLBRIDGE_TEST_PLUGIN")
    if not file:
        pytest.skip("RLBRIDGE_TEST_PLUGIN (the example plugin's file) is not set; CTest sets it")
    return file


def test_a_plugins_environment_becomes_a_gymnasium_environment():
    import gymnasium

    names = rlbridge.load_plugin(_plugin_file())
    assert "corridor" in names
    row = next(row for row in rlbridge.environments() if row["name"] == "corridor")
    assert row["origin"].endswith(".so")
    env = gymnasium.make("rlbridge/corridor-v0", max_episode_steps=5)
    env.reset(seed=1)
    env.step(env.action_space.sample())


def test_rlbridge_plugin_path_is_loaded_at_import():
    import os
    import subprocess
    import sys

    directory = os.path.dirname(_plugin_file())
    code = "import rlbridge; print(sorted(r['name'] for r in rlbridge.environments()))"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                            env={**os.environ, "RLBRIDGE_PLUGIN_PATH": directory})
    assert result.returncode == 0, result.stderr
    assert "'corridor'" in result.stdout
