"""Shared helpers: the C++ reference (skillseq_replay), the CLI, small task envs."""

import json
import os
import subprocess

import pytest

import skillseq

_BIN = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(skillseq.__file__)))), "bin")


def binary(env_var, name):
    """The program ctest passes in `env_var`, else build/bin/NAME next to the package."""
    path = os.environ.get(env_var) or os.path.join(_BIN, name)
    return path if os.path.exists(path) else None


REPLAY = binary("SKILLSEQ_REPLAY", "skillseq_replay")
CLI = binary("SKILLSEQ_CLI", "skillseq")


class Replay:
    """skillseq_replay: the same seeds and actions through C++ TaskEnvironment."""

    def __init__(self, task=None):
        if REPLAY is None:
            pytest.skip("skillseq_replay not built")
        args = [REPLAY] + ([task] if task else [])
        self.proc = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)

    def command(self, line):
        self.proc.stdin.write(line + "\n")
        self.proc.stdin.flush()
        out = self.proc.stdout.readline()
        assert out, f"skillseq_replay ended on {line!r}"
        return json.loads(out)

    def reset(self, seed):
        return self.command(f"reset {seed}")

    def step(self, skill, x, y):
        return self.command(f"step {skill} {x!r} {y!r}")

    def oracle(self):
        return self.command("oracle")

    def close(self):
        self.proc.stdin.close()
        assert self.proc.wait(timeout=30) == 0


@pytest.fixture
def replay():
    r = Replay()
    yield r
    r.close()


@pytest.fixture(scope="module")
def env():
    """One TaskEnv per test module (building one loads the robot and scene)."""
    e = skillseq.TaskEnv()
    yield e
    e.close()


def next_step_rows(env, seed, actions, reset_key="result_hash"):
    """A lone env under Gymnasium's NEXT_STEP autoreset, written out: after an
    episode ends, the next step resets (np_random's next scene), ignores its
    action and gives reward 0 and both flags False. Returns the first reset's
    (obs, info) and one (obs, reward, terminated, truncated, tag) per action,
    tag being info[reset_key] on a reset and info["result_hash"] on a step."""
    first = env.reset(seed=seed)
    rows, ended = [], False
    for action in actions:
        if ended:
            obs, info = env.reset()
            rows.append((obs, 0.0, False, False, info[reset_key]))
            ended = False
        else:
            obs, reward, terminated, truncated, info = env.step(action)
            rows.append((obs, reward, terminated, truncated, info["result_hash"]))
            ended = terminated or truncated
    return first, rows
