"""skillseq.TaskEnv: the drawer task (skills::TaskEnv) behind the Gymnasium API."""

import json
import operator
import os

import numpy as np

from . import _skillseq as _core
from . import _spaces

_Base = _spaces.gymnasium.Env if _spaces.gymnasium is not None else object

#: Steps end the episode with one of these; "step_limit" is a truncation (a terminal step at the limit is both).
TERMINAL_REASONS = ("task_done", "block_off_table", "physics_diverged")


def resolve_path(path, default):
    """None -> `default`; a relative path missing from the working directory is
    also looked up from the project root (the parent of the data directory)."""
    if path is None:
        return default
    path = os.fspath(path)
    if not os.path.isabs(path) and not os.path.exists(path):
        root = os.path.dirname(os.path.normpath(_core.data_dir()))
        if os.path.exists(os.path.join(root, path)):
            return os.path.join(root, path)
    return os.path.abspath(path)


def override_list(overrides):
    """{"planner.planner": "PRM"} -> [("planner.planner", '"PRM"')]: values as
    YAML (JSON is YAML) for the C++ reader, which validates key and value."""
    if not overrides:
        return []
    if not isinstance(overrides, dict):
        raise TypeError(f"overrides must be a dict of dotted task keys to values (got {type(overrides).__name__})")
    out = []
    for key, value in overrides.items():
        if isinstance(value, np.generic):
            value = value.item()
        elif isinstance(value, np.ndarray):
            value = value.tolist()
        out.append((str(key), json.dumps(value)))
    return out


def resolve_task(task):
    """None -> the default task; a shipped task's name ("two_blocks": no path
    separator, no such file here) -> its file; else a path as resolve_path."""
    if task is None:
        return _core.default_task_path()
    text = os.fspath(task)
    if os.sep not in text and not text.endswith(".yaml") and not os.path.exists(text):
        return _core.resolve_task_path(text)
    return resolve_path(text, _core.default_task_path())


def _skill_of(skill, names=None):
    """An index, a skill instance's name of `names` ("grasp:red"), or a skill
    ("grasp") the task has exactly one instance of -> the index."""
    if isinstance(skill, str):
        if names is None:
            return _core.skill_index(skill)
        if skill in names:
            return names.index(skill)
        of_kind = [i for i, n in enumerate(names) if n.split(":")[0] == skill]
        if len(of_kind) == 1:
            return of_kind[0]
        if of_kind:
            raise ValueError(f"skill {skill!r} has {len(of_kind)} instances in this task: "
                             f"{', '.join(names[i] for i in of_kind)}; name one")
        raise ValueError(f"unknown skill {skill!r} for this task; its skill instances: {', '.join(names)}")
    if isinstance(skill, (bool, np.bool_)):
        raise ValueError(f"action skill must be an int index or a name (got {skill!r})")
    if isinstance(skill, (float, np.floating)) and float(skill).is_integer():
        return int(skill)  # a flat float array (skill, x, y)
    try:
        index = operator.index(skill)
    except TypeError:
        raise ValueError(f"action skill must be an int index or a name of {names or _core.skill_names} "
                         f"(got {skill!r})") from None
    if not -2**31 <= index < 2**31:  # beyond a C int: the C++ check's message, not pybind11's TypeError
        raise ValueError(f"unknown skill index {index}; known: 0 pull, 1 grasp, 2 push, 3 put")
    return index


def parse_action(action, names=None):
    """(skill, x, y), (skill, [x, y]) or an array [skill, x, y] -> (int, float, float);
    a skill name is looked up in `names` (a task's skill instances) when given.

    Bounds are not enforced (a parameter outside them usually fails the skill);
    NaN and infinite parameters are rejected by the C++ layer.
    """
    shape_error = ValueError("action must be (skill, x, y) or (skill, [x, y]) with skill an index or name "
                             f"(got {action!r})")
    if isinstance(action, dict):
        try:
            action = (action["skill"], action["x"], action["y"])
        except KeyError:
            raise shape_error from None
    if isinstance(action, np.ndarray):
        if action.shape != (3,):
            raise shape_error
        action = tuple(action.tolist())
    if not isinstance(action, (tuple, list)):
        raise shape_error
    if len(action) == 2:
        params = np.asarray(action[1])
        if params.shape != (2,):
            raise shape_error
        skill, x, y = action[0], params[0], params[1]
    elif len(action) == 3:
        skill, x, y = action
    else:
        raise shape_error
    try:
        x, y = float(x), float(y)
    except (TypeError, ValueError):
        raise shape_error from None
    return _skill_of(skill, names), x, y


class TaskEnv(_Base):
    """The long-horizon drawer task: 4 skills with an (x, y) parameter each.

    Observation: float64 (block x, y, z, handle x, y, z) [m], world frame.
    Action: (skill, x, y) with skill an index into ``skill_names`` or a name, or
    (skill, [x, y]) as ``action_space.sample()`` gives it.
    reset(seed=S) plays the scene of seed S (C++ ``TaskEnv::reset(S)``); without a
    seed the scene seed is drawn from ``np_random``. ``options={"scene_seed": S}``
    picks a scene without touching ``np_random``.
    Envs used in turn in one process give the results each gives alone (the
    parity tests run after other episodes); for parallel rollouts use processes
    (VectorEnv), as ODE and OMPL keep process-global state. Calls from several
    threads are serialized by a process-wide lock (the GIL is released meanwhile).

    ``overrides``: task-file keys in dotted form over ``task`` (e.g.
    ``{"planner.planner": "PRM", "env.max_steps": 4}``), validated like the file.
    ``info_timing``: add the skill's wall times (ik_ms, plan_ms, physics_ms,
    skill_ms, step_ms) to each step's info. Off by default because Gymnasium's
    env checker wants equal infos from equal seeds; ``last_timing`` always has them.
    ``normalize_actions``: parameters in [-1, 1], mapped linearly onto the chosen
    skill's own box (``param_bounds``), as the project's PPO samples them; the
    action space is then Tuple(Discrete(4), Box(-1, 1, (2,))). Off by default:
    (x, y) in metres in the world frame. ``expert_action()`` and
    ``sample_action()`` answer in the env's own form either way.
    Hashes (``info["result_hash"]``, ``result_hash``, ``state_hash``) are 16
    lower-case hex digits: as integers they exceed int64.
    """

    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    skill_names = _core.skill_names

    def __init__(self, task=None, overrides=None, *, info_timing=False, normalize_actions=False):
        self.task = resolve_task(task)
        self._core = _core.TaskEnvCore(self.task, override_list(overrides))
        self._spec = self._core.spec()
        #: The task's skill instances ("pull:drawer", "grasp:red", ...): the discrete actions, in index order.
        self.skill_names = tuple(self._spec["skill_names"])
        #: The task's goal stages, in order.
        self.stage_names = tuple(self._spec["stage_names"])
        self.normalize_actions = bool(normalize_actions)
        self.observation_space = _spaces.observation_space(self._spec)
        self.action_space = _spaces.action_space(self._spec, normalized=self.normalize_actions)
        #: Each skill's exploration region ((x_lo, x_hi), (y_lo, y_hi)) [m], by skill index.
        self.param_bounds = tuple(tuple(tuple(axis) for axis in b) for b in self._spec["bounds"])
        self.max_steps = int(self._spec["max_steps"])
        self.planner = self._spec["planner"]
        self.info_timing = bool(info_timing)
        self.last_timing = {}
        self._np_random = None
        self._np_random_seed = None

    # -- Gymnasium API -----------------------------------------------------
    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random, self._np_random_seed = _spaces._generator(None)
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    @property
    def unwrapped(self):
        return self

    def reset(self, *, seed=None, options=None):
        """Starts an episode; returns (observation, info)."""
        if _Base is not object:
            super().reset(seed=seed)
        elif seed is not None:
            self._np_random, self._np_random_seed = _spaces._generator(seed)
        options = options or {}
        if "scene_seed" in options:
            scene_seed = int(options["scene_seed"])
        elif seed is not None:
            scene_seed = int(seed)
        else:
            scene_seed = int(self.np_random.integers(0, 2**63))
        if not 0 <= scene_seed < 2**64:
            raise ValueError(f"scene seed must be in [0, 2^64) (got {scene_seed})")
        obs = self._core.reset(scene_seed)
        return obs, {"stage": 0, "scene_seed": scene_seed, "result_hash": self._core.result_hash}

    def step(self, action):
        """Runs one skill; returns (observation, reward, terminated, truncated, info).

        Raises ValueError for a malformed action and skillseq.Error after the
        episode ended (reset first).
        """
        skill, x, y = parse_action(action, self.skill_names)
        if self.normalize_actions:
            x, y = self.to_metres(skill, x, y)
        r = self._core.step(skill, x, y)
        end = r["end_reason"]
        self.last_timing = {"ik_ms": r["ik_ms"], "plan_ms": r["plan_ms"], "physics_ms": r["physics_ms"],
                            "skill_ms": r["ik_ms"] + r["plan_ms"] + r["physics_ms"], "step_ms": r["step_ms"]}
        info = {
            "skill": self.skill_names[skill],
            "stage": r["stage"],
            "new_stage": r["new_stage"],
            "invalid": r["invalid"],
            "collision": r["collision"],
            "end_reason": end,
            "status": r["status"],
            "reason": r["reason"],
            "collision_pair": r["collision_pair"],
            "sim_steps": r["sim_steps"],
            "result_hash": r["result_hash"],
        }
        if self.info_timing:
            info.update(self.last_timing)
        # Truncated whenever the step limit is reached, also on a step that ended
        # the task: Gymnasium's TimeLimit rule, so gymnasium.make's TimeLimit
        # (max_episode_steps = the same limit) never changes a flag.
        truncated = end == "step_limit" or (end in TERMINAL_REASONS and self._core.steps >= self.max_steps)
        return r["observation"], float(r["reward"]), end in TERMINAL_REASONS, truncated, info

    def render(self):
        return None

    def close(self):
        """Writes an open recording; safe to call twice."""
        if getattr(self, "_core", None) is not None:
            self._core.stop_recording()

    # -- skillseq extras ---------------------------------------------------
    def expert_action(self):
        """The oracle's next action (skill index, x, y) in the current state, in
        the env's action form (normalized with ``normalize_actions``)."""
        skill, x, y = self._core.expert_action()
        return (skill, *self.to_normalized(skill, x, y)) if self.normalize_actions else (skill, x, y)

    def expert_parameters(self, skill):
        """The oracle's (x, y) for `skill` (index or name) in the current state, in the env's form."""
        skill = _skill_of(skill, self.skill_names)
        x, y = self._core.expert_parameters(skill)
        return self.to_normalized(skill, x, y) if self.normalize_actions else (x, y)

    def sample_action(self, rng=None):
        """A uniform skill with a uniform parameter in that skill's bounds (a numpy
        Generator, else ``np_random``), in the env's action form."""
        rng = self.np_random if rng is None else rng
        skill = int(rng.integers(len(self.param_bounds)))
        (x_lo, x_hi), (y_lo, y_hi) = self.param_bounds[skill]
        x, y = float(rng.uniform(x_lo, x_hi)), float(rng.uniform(y_lo, y_hi))
        return (skill, *self.to_normalized(skill, x, y)) if self.normalize_actions else (skill, x, y)

    def to_metres(self, skill, u, v):
        """Normalized parameters (u, v) of `skill` -> (x, y) [m]: [-1, 1] spans the
        skill's box; beyond it the map goes on linearly (bounds are not enforced)."""
        (x_lo, x_hi), (y_lo, y_hi) = self.param_bounds[_skill_of(skill, self.skill_names)]
        return x_lo + (float(u) + 1.0) * 0.5 * (x_hi - x_lo), y_lo + (float(v) + 1.0) * 0.5 * (y_hi - y_lo)

    def to_normalized(self, skill, x, y):
        """(x, y) [m] of `skill` -> its normalized parameters (the inverse of to_metres)."""
        (x_lo, x_hi), (y_lo, y_hi) = self.param_bounds[_skill_of(skill, self.skill_names)]
        return 2.0 * (float(x) - x_lo) / (x_hi - x_lo) - 1.0, 2.0 * (float(y) - y_lo) / (y_hi - y_lo) - 1.0

    def state(self):
        """Block, drawer, cabinet and arm state (nested dicts of float64 arrays),
        stage flags, contacts, and the world's and the episode's hashes."""
        return self._core.state()

    def record(self, path, rate_hz=30.0):
        """Records the episode just reset to `path`, an episode file for
        ``skillseq viewer``; written when the episode ends (or at the next
        reset, stop_recording() or close()). Call after reset(), before step()."""
        path = os.path.abspath(os.fspath(path))
        self._core.record(path, float(rate_hz))
        return path

    def stop_recording(self):
        """Writes an open recording now; returns its path (None if none was open)."""
        return self._core.stop_recording() or None

    @property
    def stage(self):
        return self._core.stage

    @property
    def steps(self):
        return self._core.steps

    @property
    def done(self):
        return self._core.done

    @property
    def scene_seed(self):
        return self._core.seed

    @property
    def result_hash(self):
        """FNV-1a over the scene and every step result (C++ TaskEnv::resultHash), 16 hex digits."""
        return self._core.result_hash

    @property
    def state_hash(self):
        """The world's state hash now (C++ World::stateHash), 16 hex digits."""
        return self._core.state_hash

    def __repr__(self):
        return f"<skillseq.TaskEnv task={getattr(self, 'task', None)!r} planner={getattr(self, 'planner', None)!r}>"
