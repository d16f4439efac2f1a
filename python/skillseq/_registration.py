"""Gymnasium ids of the skillseq tasks, registered on `import skillseq` when
gymnasium is importable (nothing happens without it)."""

from . import _skillseq as _core
from . import _spaces


def _env_id(task):
    """two_blocks -> skillseq/TwoBlocks-v0."""
    return "skillseq/" + "".join(part.capitalize() for part in task.split("_")) + "-v0"


#: id -> shipped task name (None: the default data/task.yaml, the paper's task,
#: which drawer_block writes out). One id per shipped task.
ENV_IDS = {"skillseq/DrawerBlock-v0": None}
ENV_IDS.update({_env_id(t): t for t in _core.shipped_tasks() if t != "drawer_block"})


def register_envs():
    """Registers every id of ENV_IDS with gymnasium (idempotent); returns the ids.

    ``gymnasium.make(id, **kwargs)`` builds ``skillseq.TaskEnv(**kwargs)`` inside
    Gymnasium's TimeLimit, with max_episode_steps the task's env.max_steps (the
    env ends its episodes there itself, so both agree). With another ``task=``
    file, pass its ``max_episode_steps=`` too.
    """
    if _spaces.gymnasium is None:
        return []
    try:
        from gymnasium.envs.registration import register, registry
    except ImportError:  # a gymnasium without a registry (a test's stand-in)
        return []

    for env_id, task in ENV_IDS.items():
        if env_id in registry:
            continue
        path = _core.resolve_task_path(task) if task else _core.default_task_path()
        register(id=env_id, entry_point="skillseq._env:TaskEnv", max_episode_steps=int(_core.task_max_steps(path)),
                 kwargs={} if task is None else {"task": task})
    return list(ENV_IDS)
