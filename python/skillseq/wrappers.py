"""Wrappers for libraries that take only flat Box actions or float32
observations (stable-baselines3, most PPO/SAC code). Needs gymnasium.

    import skillseq, skillseq.wrappers as w
    env = w.Float32Observation(w.FlatBoxAction(skillseq.TaskEnv(normalize_actions=True)))

FlatBoxAction: one Box of K skill scores, then each skill's (x, y), decoded by
argmax over the scores (the usual stand-in for a hybrid action; SB3 has no Tuple
actions). ``split(flat)`` is that decoding, ``join(action)`` the way back.
Float32Observation: the observation cast to float32 (its Box too).
"""

import numpy as np

from . import _spaces

if _spaces.gymnasium is None:  # pragma: no cover - depends on the machine
    raise ImportError("skillseq.wrappers needs gymnasium (pip install gymnasium; "
                      "python/requirements-test.txt pins the tested version)")

import gymnasium
from gymnasium import spaces


def _tuple_parts(space):
    if not (isinstance(space, spaces.Tuple) and len(space) == 2 and isinstance(space[0], spaces.Discrete)
            and isinstance(space[1], spaces.Box) and len(space[1].shape) == 1):
        raise TypeError(f"FlatBoxAction wraps a Tuple(Discrete(K), Box(n)) action space (got {space})")
    return int(space[0].n), space[1]


class FlatBoxAction(gymnasium.ActionWrapper):
    """Tuple(Discrete(K), Box(n)) actions as one Box: K scores in [-1, 1], then
    the n parameters of every skill (``per_skill_params=True``, K * n values,
    H-PPO's one parameter head per skill) or one shared set (n values).

    The chosen skill is the first index of the highest score; its parameters
    are its own slot (or the shared one). The Box is float32; wrap an env with
    ``normalize_actions=True`` and the whole Box is [-1, 1].
    """

    def __init__(self, env, per_skill_params=True):
        super().__init__(env)
        self.num_skills, self._params = _tuple_parts(env.action_space)
        self.per_skill_params = bool(per_skill_params)
        self.param_size = self._params.shape[0]
        copies = self.num_skills if self.per_skill_params else 1
        low = np.concatenate([-np.ones(self.num_skills), np.tile(self._params.low, copies)])
        high = np.concatenate([np.ones(self.num_skills), np.tile(self._params.high, copies)])
        self.action_space = spaces.Box(low.astype(np.float32), high.astype(np.float32), dtype=np.float32)

    def split(self, flat):
        """A flat action -> (skill as np.int64, its parameters as float64)."""
        flat = np.asarray(flat, dtype=np.float64)
        if flat.shape != self.action_space.shape:
            raise ValueError(f"FlatBoxAction: action of shape {self.action_space.shape} expected (got {flat.shape})")
        skill = int(np.argmax(flat[:self.num_skills]))
        start = self.num_skills + (skill * self.param_size if self.per_skill_params else 0)
        return np.int64(skill), flat[start:start + self.param_size].copy()

    def join(self, action):
        """(skill, params) or (skill, x, y) -> a flat action that split() maps back
        to it: score 1 for the skill and -1 for the others, its parameters in its
        slot, the middle of the box in the other slots."""
        skill, *rest = action
        params = np.asarray(rest[0] if len(rest) == 1 else rest, dtype=np.float64)
        skill = int(skill)
        flat = np.concatenate([-np.ones(self.num_skills),
                               np.tile((self._params.low + self._params.high) / 2,
                                       self.num_skills if self.per_skill_params else 1)])
        flat[skill] = 1.0
        start = self.num_skills + (skill * self.param_size if self.per_skill_params else 0)
        flat[start:start + self.param_size] = params
        return flat.astype(np.float32)

    def action(self, action):
        return self.split(action)


class Float32Observation(gymnasium.ObservationWrapper):
    """A float Box observation as float32 (the Box's bounds too). Rounding to
    float32 keeps an observation inside the rounded bounds (it is monotonic)."""

    def __init__(self, env):
        super().__init__(env)
        space = env.observation_space
        if not isinstance(space, spaces.Box):
            raise TypeError(f"Float32Observation wraps a Box observation space (got {space})")
        self.observation_space = spaces.Box(space.low.astype(np.float32), space.high.astype(np.float32),
                                            dtype=np.float32)

    def observation(self, observation):
        return np.asarray(observation, dtype=np.float32)
