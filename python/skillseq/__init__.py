"""skillseq: the skill-sequence drawer task (Baxter, ODE, OMPL) from Python.

    import skillseq
    env = skillseq.TaskEnv()                  # data/task.yaml; overrides={"planner.planner": "PRM"}
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.expert_action())

TaskEnv is a gymnasium.Env (with gymnasium.spaces) when gymnasium is
importable, and needs only numpy otherwise. For parallel rollouts, one TaskEnv
per process (ODE and OMPL keep global state): VectorEnv runs n of them in
worker processes.
"""

from . import _skillseq
from ._env import TERMINAL_REASONS, TaskEnv, parse_action
from ._runs import load_run, train
from ._skillseq import ConfigError, Error
from ._spaces import Box, Discrete, MultiDiscrete, Tuple
from ._vector import VectorEnv
from ._world import World

__all__ = [
    "TaskEnv", "VectorEnv", "World", "train", "load_run", "planners", "methods", "skill_names",
    "Error", "ConfigError", "Box", "Discrete", "MultiDiscrete", "Tuple", "parse_action", "TERMINAL_REASONS",
    "default_task_path", "data_dir", "git_revision",
]

__version__ = _skillseq.__version__
skill_names = _skillseq.skill_names
default_task_path = _skillseq.default_task_path
data_dir = _skillseq.data_dir
git_revision = _skillseq.git_revision


def planners():
    """Names of the planner registry: the values of the task key planner.planner."""
    return list(_skillseq.planners())


def methods():
    """Training methods of skillseq.train (the agent registry)."""
    return list(_skillseq.methods())
