"""The plain-Python spaces (gymnasium.spaces' behaviour without gymnasium) and
the task's observation and action spaces."""

import numpy as np
import pytest

import skillseq
from skillseq import _spaces
from skillseq._spaces import plain


def test_box_shape_bounds_and_dtype():
    box = plain.Box(np.array([0.0, -1.0]), np.array([1.0, 0.0]), dtype=np.float64)
    assert box.shape == (2,) and box.dtype == np.float64
    assert box.low.shape == box.high.shape == box.shape
    assert plain.Box(0.0, 1.0).shape == (1,)  # scalar bounds give shape (1,)
    with pytest.raises(ValueError):
        plain.Box(1.0, 0.0)
    with pytest.raises(ValueError):
        plain.Box(np.nan, 1.0)


def test_box_contains_needs_dtype_shape_and_bounds():
    box = plain.Box(np.zeros(2), np.ones(2), dtype=np.float32)
    assert box.contains(np.array([0.5, 0.5], dtype=np.float32))
    assert not box.contains(np.array([0.5, 0.5]))  # float64 does not cast safely to float32
    assert not box.contains(np.array([0.5], dtype=np.float32))
    assert not box.contains(np.array([1.5, 0.5], dtype=np.float32))
    assert np.array([0.5, 0.5], dtype=np.float32) in box


def test_box_sample_is_seeded_and_inside():
    box = plain.Box(np.zeros(3), np.ones(3), dtype=np.float64)
    box.seed(123)
    a = [box.sample() for _ in range(5)]
    box.seed(123)
    b = [box.sample() for _ in range(5)]
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    assert all(box.contains(x) for x in a)
    box.seed(124)
    assert not np.array_equal(box.sample(), a[0])
    box.seed(np.random.default_rng(5))  # a Generator is taken as the stream
    assert np.array_equal(box.sample(), np.random.default_rng(5).uniform(np.zeros(3), np.ones(3)))


def test_discrete_members_and_samples():
    d = plain.Discrete(4)
    assert d.shape == () and d.dtype == np.int64
    assert d.contains(3) and d.contains(np.int64(0)) and d.contains(np.array(2))
    assert not d.contains(4) and not d.contains(1.0) and not d.contains(np.array([1]))
    d.seed(7)
    s = [d.sample() for _ in range(20)]
    d.seed(7)
    assert s == [d.sample() for _ in range(20)]
    assert all(isinstance(x, np.int64) and d.contains(x) for x in s)


def test_tuple_seeds_its_subspaces():
    t = plain.Tuple((plain.Discrete(4), plain.Box(np.zeros(2), np.ones(2), dtype=np.float64)))
    assert t.shape is None and t.dtype is None and len(t) == 2
    t.seed(123)
    a = [t.sample() for _ in range(4)]
    t.seed(123)
    b = [t.sample() for _ in range(4)]
    assert all(x[0] == y[0] and np.array_equal(x[1], y[1]) for x, y in zip(a, b))
    assert all(t.contains(x) for x in a)
    assert not t.contains((0,)) and not t.contains((5, np.zeros(2)))


def test_multi_discrete_samples_and_members():
    m = plain.MultiDiscrete([4, 4, 4])
    m.seed(1)
    s = m.sample()
    assert s.shape == (3,) and s.dtype == np.int64 and m.contains(s)
    assert not m.contains(np.array([4, 0, 0])) and not m.contains(np.array([0.0, 0.0, 0.0]))


def test_task_spaces(env):
    obs_space, act_space = env.observation_space, env.action_space
    assert obs_space.shape == (6,) and obs_space.dtype == np.float64
    assert np.all(obs_space.low < obs_space.high)
    assert len(act_space) == 2 and act_space[0].n == 4
    assert act_space[1].shape == (2,) and act_space[1].dtype == np.float64
    # The parameter box spans each skill's bounds.
    for (x_lo, x_hi), (y_lo, y_hi) in env.param_bounds:
        assert act_space[1].low[0] <= x_lo < x_hi <= act_space[1].high[0]
        assert act_space[1].low[1] <= y_lo < y_hi <= act_space[1].high[1]
    act_space.seed(123)
    a = act_space.sample()
    act_space.seed(123)
    assert act_space.sample()[0] == a[0] and act_space.contains(a)
    assert skillseq.parse_action(a)[0] == int(a[0])


def test_gymnasium_is_used_when_importable(env):
    if _spaces.gymnasium is None:
        assert isinstance(env.observation_space, _spaces.Box)
        pytest.skip("gymnasium not installed: the plain spaces stand in (checked above)")
    import gymnasium

    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.observation_space, gymnasium.spaces.Box)
    assert isinstance(env.action_space, gymnasium.spaces.Tuple)
    from gymnasium.utils.env_checker import check_env

    with pytest.warns(UserWarning, match="symmetric and normalized space"):  # metres: test_gymnasium.py
        check_env(env, skip_render_check=True)


_STUB = '''
import numpy as np

class Env:
    reset_seeds = []

    def reset(self, *, seed=None, options=None):
        Env.reset_seeds.append(seed)
        if seed is not None:
            self._np_random = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))
'''
_STUB_SPACES = '''
import numpy as np

class Box:
    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.low, self.high = np.asarray(low, dtype), np.asarray(high, dtype)
        self.shape, self.dtype = self.low.shape, np.dtype(dtype)

class Discrete:
    def __init__(self, n, seed=None, start=0):
        self.n = n

class MultiDiscrete:
    def __init__(self, nvec, dtype=np.int64, seed=None):
        self.nvec = np.asarray(nvec)

class Tuple:
    def __init__(self, spaces, seed=None):
        self.spaces = tuple(spaces)
'''
_STUB_CHECK = '''
import numpy as np
import gymnasium, gymnasium.spaces
import skillseq
env = skillseq.TaskEnv()
assert isinstance(env, gymnasium.Env)
assert isinstance(env.observation_space, gymnasium.spaces.Box)
assert isinstance(env.action_space, gymnasium.spaces.Tuple)
assert isinstance(env.action_space.spaces[0], gymnasium.spaces.Discrete)
obs, info = env.reset(seed=3)
assert gymnasium.Env.reset_seeds == [3] and info["scene_seed"] == 3
expected = np.random.Generator(np.random.PCG64(np.random.SeedSequence(3)))
assert env.np_random.bit_generator.state == expected.bit_generator.state
print("ok")
'''


def test_with_gymnasium_the_env_and_spaces_are_gymnasiums(tmp_path):
    # A stand-in gymnasium package (the real one need not be installed): TaskEnv
    # must subclass its Env, call Env.reset(seed=...) and build its spaces.
    import os
    import subprocess
    import sys

    (tmp_path / "gymnasium" / "spaces").mkdir(parents=True)
    (tmp_path / "gymnasium" / "__init__.py").write_text(_STUB)
    (tmp_path / "gymnasium" / "spaces" / "__init__.py").write_text(_STUB_SPACES)
    package_dir = os.path.dirname(os.path.dirname(os.path.abspath(skillseq.__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), package_dir]))
    r = subprocess.run([sys.executable, "-c", _STUB_CHECK], env=env, capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr
