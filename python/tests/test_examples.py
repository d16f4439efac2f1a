"""The examples in python/examples/ run (tiny arguments: a smoke test)."""

import os
import subprocess
import sys

import pytest

import skillseq

EXAMPLES = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "examples")


@pytest.mark.parametrize("script, args, expect", [
    ("random_agent.py", ["--episodes", "1"], "episode 1 (scene 1)"),
    ("oracle.py", ["--episodes", "1"], "stage success"),
    ("q_table.py", ["--episodes", "1"], "greedy on a new scene"),
    ("overhead.py", ["--episodes", "1", "--vector-steps", "2"], "same results: True"),
    ("sb3_ppo.py", ["--steps", "128", "--eval-every", "64", "--eval-episodes", "2", "--out", "{tmp}/sb3"],
     "sb3 ppo seed 1: 128 steps"),
])
def test_example_runs(script, args, expect, tmp_path):
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    package_dir = os.path.dirname(os.path.dirname(os.path.abspath(skillseq.__file__)))
    env = dict(os.environ, PYTHONPATH=package_dir)
    r = subprocess.run([sys.executable, os.path.join(EXAMPLES, script)] + args, env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert expect in r.stdout
