"""`pip install --no-build-isolation .` of the repository into a fresh venv gives a working rlbridge:
in a fresh interpreter, `import gymnasium; gymnasium.make("rlbridge/grid-v0")` works without
importing rlbridge (the installed rlbridge-gymnasium.pth), and make_vec gives the native VectorEnv."""

import os
import subprocess
import sys
import sysconfig
from pathlib import Path

FRESH_INTERPRETER = """
import gymnasium, sys
env = gymnasium.make("rlbridge/grid-v0", max_episode_steps=5)
env.reset(seed=0)
env.step(0)
envs = gymnasium.make_vec("rlbridge/grid-v0", num_envs=2, vectorization_mode="vector_entry_point")
import rlbridge
assert type(envs).__name__ == "RlbridgeVectorEnv", type(envs)
print(rlbridge.__file__)
"""


def run(argv, **kwargs):
    return subprocess.run(argv, capture_output=True, text=True, timeout=1400, **kwargs)


def test_pip_install_gives_gymnasium_ids_in_a_fresh_interpreter(tmp_path):
    source = os.environ["RLBRIDGE_SOURCE_DIR"]
    build_dir = os.environ.get("RLBRIDGE_SKBUILD_DIR") or str(tmp_path / "skbuild")
    venv = tmp_path / "venv"
    made = run([sys.executable, "-m", "venv", str(venv)])
    assert made.returncode == 0, made.stderr
    python = venv / "bin" / "python"
    # The project venv's packages (nanobind, scikit-build-core, gymnasium, numpy) after the fresh
    # venv's own: the build and run dependencies, without a download.
    fresh_site = run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"]).stdout.strip()
    Path(fresh_site, "project-venv.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "RLBRIDGE_NATIVE_DIR")}
    installed = run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-deps", "--no-index",
                     "--disable-pip-version-check", f"--config-settings=build-dir={build_dir}", source], env=env)
    assert installed.returncode == 0, installed.stdout[-4000:] + installed.stderr[-4000:]
    used = run([str(python), "-c", FRESH_INTERPRETER], env=env, cwd=tmp_path)
    assert used.returncode == 0, used.stderr
    assert used.stdout.strip().startswith(str(venv)), used.stdout
