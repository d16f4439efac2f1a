"""skillseq: the skill-sequence drawer task (Baxter, ODE, OMPL) from Python.

    import skillseq
    env = skillseq.TaskEnv()                  # data/task.yaml; overrides={"planner.planner": "PRM"}
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.expert_action())

TaskEnv is a gymnasium.Env (with gymnasium.spaces) when gymnasium is
importable, and needs only numpy otherwise; with gymnasium, importing skillseq
registers "skillseq/DrawerBlock-v0" and one id per shipped task ("skillseq/TwoBlocks-v0",
skillseq.ENV_IDS) for gymnasium.make. For parallel rollouts,
one TaskEnv per process (ODE and OMPL keep global state): VectorEnv runs n of
them in worker processes. skillseq.wrappers (needs gymnasium) flattens the
action for libraries without Tuple actions.
"""

import os as _os

# An installed package (pip install ./python) carries data/ beside this file;
# the C++ core reads SKILLSEQ_DATA (set here unless the user set it), so an
# install needs no source tree. The build tree's package reads the source tree's.
_PACKAGE_DATA = _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), "data")
if _os.path.isdir(_PACKAGE_DATA) and not _os.environ.get("SKILLSEQ_DATA"):
    _os.environ["SKILLSEQ_DATA"] = _PACKAGE_DATA

from . import _skillseq
from ._env import TERMINAL_REASONS, TaskEnv, parse_action
from ._runs import load_run, train
from ._skillseq import ConfigError, Error
from ._registration import ENV_IDS, register_envs
from ._spaces import Box, Discrete, MultiDiscrete, Tuple
from ._vector import VectorEnv
from ._world import World

__all__ = [
    "TaskEnv", "VectorEnv", "World", "train", "load_run", "planners", "methods", "skill_names",
    "Error", "ConfigError", "Box", "Discrete", "MultiDiscrete", "Tuple", "parse_action", "TERMINAL_REASONS",
    "default_task_path", "data_dir", "git_revision", "ENV_IDS", "register_envs", "shipped_tasks",
]

__version__ = _skillseq.__version__
skill_names = _skillseq.skill_names
default_task_path = _skillseq.default_task_path
data_dir = _skillseq.data_dir
git_revision = _skillseq.git_revision


def planners():
    """Names of the planner registry: the values of the task key planner.planner."""
    return list(_skillseq.planners())


def shipped_tasks():
    """Names of the shipped tasks (data/tasks/*.yaml, sorted): TaskEnv(task=NAME); ids in ENV_IDS."""
    return list(_skillseq.shipped_tasks())


def methods():
    """Training methods of skillseq.train (the agent registry)."""
    return list(_skillseq.methods())


register_envs()
