"""rlbridge.run: the native loop on a Python environment, writing `rlbridge run`'s reports."""

import os
import subprocess

import gymnasium
import numpy as np
import pytest

import rlbridge

SPEC = "file=episodes.csv,every=episode,columns=episode;episode_length;episode_return;total_steps"


def read(path):
    return path.read_text().splitlines()


@pytest.mark.skipif(not os.environ.get("RLBRIDGE_CLI"), reason="RLBRIDGE_CLI (the rlbridge executable) not set")
def test_run_writes_what_rlbridge_run_writes_for_the_same_seed(tmp_path):
    # The native CartPole-v1 wrapped as a Gymnasium env: its reset(seed=s) seeds as the experiment
    # of seed s does, plus gymnasium_seed=s, which the CLI run sets by hand. Same agent stream both
    # ways, so the same seed must give the same file, byte for byte. (The random agent: the native
    # CartPole-v1 describes no velocity bounds or deviations, which the neural agents need.)
    cli = tmp_path / "cli"
    subprocess.run([os.environ["RLBRIDGE_CLI"], "run", "--env", "CartPole-v1", "--agent", "random",
                    "--episodes", "8", "--max-steps", "500", "--seed", "5", "--env.gymnasium_seed", "5",
                    "--report", SPEC, "--out", str(cli)], check=True, capture_output=True)
    result = rlbridge.run(env=gymnasium.make("rlbridge/CartPole-v1"), agent="random", episodes=8, seed=5,
                          report=SPEC, out=tmp_path / "py")
    assert result.files == [tmp_path / "py" / "episodes.csv"]
    assert read(result.files[0]) == read(cli / "episodes.csv")
    assert read(result.files[0])[0] == "episode,episode_length,episode_return,total_steps"
    run = result.runs[0]
    assert (run.outcome, run.episodes, len(run.returns)) == ("completed", 8, 8)
    assert run.total_steps == int(np.sum(run.lengths))


def test_runs_write_per_run_files_and_the_aggregate(tmp_path):
    result = rlbridge.run(env="CartPole-v1", agent="random", episodes=3, seed=1, runs=2, report=SPEC, out=tmp_path)
    names = [path.name for path in result.files]
    assert names == ["episodes-1.csv", "episodes-2.csv", "episodes-aggregate.csv", "episodes-aggregate.tex"]
    assert [run.seed for run in result.runs] == [1, 2]
    assert not np.array_equal(result.runs[0].returns, result.runs[1].returns)


def test_truncation_ends_an_episode_like_a_step_limit(tmp_path):
    result = rlbridge.run(env=lambda: gymnasium.make("CartPole-v1", max_episode_steps=7), agent="random",
                          episodes=4, seed=0, out=tmp_path)
    assert (result.runs[0].lengths <= 7).all() and result.runs[0].episodes == 4
    capped = rlbridge.run(env="CartPole-v1", agent="random", episodes=4, max_steps=3, seed=0, out=tmp_path,
                          report="file=capped.csv")
    assert (capped.runs[0].lengths == 3).all()


def test_total_steps_alone_limits_the_run(tmp_path):
    result = rlbridge.run(env="CartPole-v1", agent="random", total_steps=50, seed=0, out=tmp_path)
    assert result.runs[0].total_steps == 50


class Failing(gymnasium.Wrapper):
    def __init__(self, env, at_step, error):
        super().__init__(env)
        self.steps, self.at_step, self.error = 0, at_step, error

    def step(self, action):
        self.steps += 1
        if self.steps == self.at_step:
            raise self.error
        return super().step(action)


def test_an_exception_in_env_step_surfaces_with_context(tmp_path):
    env = Failing(gymnasium.make("CartPole-v1"), 30, ZeroDivisionError("env broke"))
    with pytest.raises(ZeroDivisionError, match="env broke") as caught:
        rlbridge.run(env=env, agent="random", episodes=50, seed=0, out=tmp_path)
    assert any("rlbridge.run: run 1" in note and "episode" in note for note in caught.value.__notes__)


def test_keyboard_interrupt_stops_cleanly_keeping_complete_rows(tmp_path):
    env = Failing(gymnasium.make("CartPole-v1"), 200, KeyboardInterrupt())
    with pytest.raises(KeyboardInterrupt):
        rlbridge.run(env=env, agent="random", episodes=1000, seed=0, out=tmp_path, report=SPEC)
    rows = read(tmp_path / "episodes.csv")
    assert rows[0].startswith("episode,") and len(rows) > 2
    assert all(len(row.split(",")) == 4 for row in rows)


def test_after_ctrl_c_a_rerun_in_the_same_folder_completes_and_replaces_the_rows(tmp_path):
    # What a user does next: Ctrl-C, then the same call again, same interpreter, same folder.
    with pytest.raises(KeyboardInterrupt):
        rlbridge.run(env=Failing(gymnasium.make("CartPole-v1"), 200, KeyboardInterrupt()), agent="random",
                     episodes=50, seed=0, out=tmp_path, report=SPEC)
    interrupted = read(tmp_path / "episodes.csv")
    result = rlbridge.run(env="CartPole-v1", agent="random", episodes=50, seed=0, out=tmp_path, report=SPEC)
    assert result.runs[0].outcome == "completed" and result.runs[0].episodes == 50
    rows = read(tmp_path / "episodes.csv")
    assert len(rows) == 51 and len(rows) > len(interrupted)
    assert [int(row.split(",")[0]) for row in rows[1:]] == list(range(1, 51))


@pytest.mark.parametrize("kwargs,error,match", [
    ({"agent": "actor-critc"}, ValueError, "did you mean 'actor-critic'"),
    ({"agent_parameters": {"a_step_sise": 0.1}}, ValueError, "a_step_sise"),
    ({"a_step_size": 5.0}, ValueError, "agent.a_step_size"),
    ({"episodes": -1}, ValueError, "episodes"),
    ({"runs": 0}, ValueError, "runs"),
    ({"report": "file=x.csv,columns=nonsense"}, ValueError, "nonsense"),
    ({"env": 42}, TypeError, "env must be"),
    ({"env": "CartPol-v1"}, ValueError, "CartPol"),
    ({"env": "FrozenLake-v1", "agent": "actor-critic", "a_step_size": 5.0}, ValueError, "a_step_size"),
    ({"env": lambda: gymnasium.make("Blackjack-v1"), "observation_stats": None}, ValueError, "Tuple"),
    ({"observation_stats": None}, ValueError, "dimension 1"),
])
def test_bad_input_raises_before_running(tmp_path, kwargs, error, match):
    arguments = {"env": "CartPole-v1", "agent": "actor-critic", "episodes": 2, "out": tmp_path,
                 "observation_stats": 200, **kwargs}
    with pytest.raises(error, match=match):
        rlbridge.run(**arguments)


def test_ctrl_c_stops_between_steps_and_raises_keyboard_interrupt(tmp_path):
    # A real SIGINT to a real interpreter: Python's handler runs in the loop (PyErr_CheckSignals
    # after each Python step), the reports close with complete rows, KeyboardInterrupt comes out.
    import signal
    import sys
    import time

    script = ("import rlbridge\n"
              f"rlbridge.run(env='CartPole-v1', agent='random', episodes=10**7, seed=0, out={str(tmp_path)!r})\n")
    process = subprocess.Popen([sys.executable, "-c", script], stderr=subprocess.PIPE, text=True)
    report = tmp_path / "episodes.csv"
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and (not report.exists() or len(read(report)) < 3):
        time.sleep(0.05)  # polling for readiness (rows written), not a fixed wait
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=30)
    assert process.returncode != 0 and "KeyboardInterrupt" in stderr
    assert "rlbridge.run: stopped" in stderr
    rows = read(report)
    assert len(rows) >= 3 and all(len(row.split(",")) == 3 for row in rows)
