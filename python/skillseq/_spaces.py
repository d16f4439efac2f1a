"""Observation and action spaces: gymnasium.spaces when gymnasium is importable,
else small plain-Python stand-ins with the same constructor, attributes and
behaviour for what skillseq uses (Box, Discrete, MultiDiscrete, Tuple)."""

from types import SimpleNamespace

import numpy as np

try:  # optional: never required
    import gymnasium as _gymnasium
except ImportError:  # pragma: no cover - depends on the machine
    _gymnasium = None

gymnasium = _gymnasium


def _generator(seed):
    """numpy Generator as gymnasium.utils.seeding.np_random builds it."""
    if seed is not None and (not isinstance(seed, (int, np.integer)) or isinstance(seed, bool) or seed < 0):
        raise ValueError(f"seed must be a non-negative int or None (got {seed!r})")
    seed_seq = np.random.SeedSequence(None if seed is None else int(seed))
    return np.random.Generator(np.random.PCG64(seed_seq)), int(seed_seq.entropy)


class Space:
    """Base of the plain spaces: shape, dtype, seed(), np_random, sample(), contains()."""

    def __init__(self, shape, dtype, seed=None):
        self._shape = None if shape is None else tuple(shape)
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def shape(self):
        return self._shape

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        """Seeds the sampling stream (an int, None for OS entropy, or a numpy Generator)."""
        if isinstance(seed, np.random.Generator):
            self._np_random = seed
            return [None]
        self._np_random, used = _generator(seed)
        return [used]

    def contains(self, x):
        raise NotImplementedError

    def __contains__(self, x):
        return self.contains(x)


class Box(Space):
    """A box in R^n: low <= x <= high elementwise."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        dtype = np.dtype(dtype)
        if dtype.kind not in "iufb":
            raise ValueError(f"Box dtype must be integer, float or bool (got {dtype})")
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape or (1,)
        low = np.broadcast_to(np.asarray(low, dtype=np.float64), shape)
        high = np.broadcast_to(np.asarray(high, dtype=np.float64), shape)
        if np.any(np.isnan(low)) or np.any(np.isnan(high)):
            raise ValueError("Box bounds must not be NaN")
        if np.any(low > high):
            raise ValueError(f"Box low must be <= high (got low={low}, high={high})")
        super().__init__(shape, dtype, seed)
        self.low = low.astype(dtype)
        self.high = high.astype(dtype)

    def is_bounded(self):
        return bool(np.all(np.isfinite(self.low)) and np.all(np.isfinite(self.high)))

    def sample(self):
        rng = self.np_random
        low, high = self.low.astype(np.float64), self.high.astype(np.float64)
        out = np.empty(self.shape, dtype=np.float64)
        both = np.isfinite(low) & np.isfinite(high)
        lo_only = np.isfinite(low) & ~np.isfinite(high)
        hi_only = ~np.isfinite(low) & np.isfinite(high)
        neither = ~np.isfinite(low) & ~np.isfinite(high)
        out[both] = rng.uniform(low[both], high[both])
        out[lo_only] = low[lo_only] + rng.exponential(size=int(lo_only.sum()))
        out[hi_only] = high[hi_only] - rng.exponential(size=int(hi_only.sum()))
        out[neither] = rng.normal(size=int(neither.sum()))
        return out.astype(self.dtype)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (TypeError, ValueError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))


class Discrete(Space):
    """{start, ..., start + n - 1}."""

    def __init__(self, n, seed=None, start=0, dtype=np.int64):
        if int(n) <= 0:
            raise ValueError(f"Discrete n must be > 0 (got {n})")
        super().__init__((), dtype, seed)
        self.n = np.int64(n)
        self.start = np.int64(start)

    def sample(self):
        return np.int64(self.start + self.np_random.integers(self.n))

    def contains(self, x):
        if isinstance(x, (bool, np.bool_)):
            return False
        if isinstance(x, int):
            v = x
        elif isinstance(x, (np.generic, np.ndarray)) and x.dtype.kind in "iu" and x.shape == ():
            v = int(x)
        else:
            return False
        return bool(self.start <= v < self.start + self.n)

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start


class MultiDiscrete(Space):
    """A vector of Discrete values: entry i in [0, nvec[i])."""

    def __init__(self, nvec, dtype=np.int64, seed=None):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        if np.any(self.nvec <= 0):
            raise ValueError(f"MultiDiscrete nvec must be > 0 (got {self.nvec})")
        super().__init__(self.nvec.shape, dtype, seed)

    def sample(self):
        return self.np_random.integers(self.nvec).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return bool(x.shape == self.shape and x.dtype.kind in "iu" and np.all(x >= 0) and np.all(x < self.nvec))

    def __repr__(self):
        return f"MultiDiscrete({self.nvec})"

    def __eq__(self, other):
        return isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec)


class Tuple(Space):
    """A product of spaces; samples and members are tuples."""

    def __init__(self, spaces, seed=None):
        self.spaces = tuple(spaces)
        if not self.spaces:
            raise ValueError("Tuple needs at least one space")
        super().__init__(None, None, None)
        if seed is not None:
            self.seed(seed)

    def seed(self, seed=None):
        """An int seeds this space and derives one seed per subspace; a list seeds each."""
        if isinstance(seed, (list, tuple)):
            if len(seed) != len(self.spaces):
                raise ValueError(f"Tuple.seed: {len(self.spaces)} seeds expected (got {len(seed)})")
            return [s for space, sd in zip(self.spaces, seed) for s in space.seed(sd)]
        used = super().seed(seed)
        subseeds = self._np_random.integers(np.iinfo(np.int32).max, size=len(self.spaces))
        return used + [s for space, sd in zip(self.spaces, subseeds) for s in space.seed(int(sd))]

    def sample(self):
        return tuple(space.sample() for space in self.spaces)

    def contains(self, x):
        if isinstance(x, (list, np.ndarray)):
            x = tuple(x)
        return (isinstance(x, tuple) and len(x) == len(self.spaces)
                and all(space.contains(part) for space, part in zip(self.spaces, x)))

    def __getitem__(self, i):
        return self.spaces[i]

    def __len__(self):
        return len(self.spaces)

    def __repr__(self):
        return "Tuple(" + ", ".join(repr(s) for s in self.spaces) + ")"

    def __eq__(self, other):
        return isinstance(other, Tuple) and self.spaces == other.spaces


#: The stand-ins themselves, also where gymnasium's spaces replace them below (their tests use these).
plain = SimpleNamespace(Box=Box, Discrete=Discrete, MultiDiscrete=MultiDiscrete, Tuple=Tuple)

if gymnasium is not None:  # pragma: no cover - depends on the machine
    from gymnasium.spaces import Box, Discrete, MultiDiscrete, Tuple  # noqa: F811  (the real ones win)


def observation_space(spec):
    """Box of the observation entries (each block's xyz, then each handle's) [m],
    float64, and with env.observe_block_yaw each block's folded yaw [rad] after them.

    The learners' normalization box (the table's extent, z from the table top to
    0.5 m above it) widened by 0.5 m in x and y and down to 1 m below the table
    top (below the floor), so a falling block's last observation stays inside;
    the yaw keeps its fold [-pi/4, pi/4].
    """
    low = np.asarray(spec["observation_low"], dtype=np.float64)
    high = np.asarray(spec["observation_high"], dtype=np.float64)
    objects = spec["position_entries"] // 3  # blocks and handles; folded yaws follow
    extra = len(low) - 3 * objects
    low = low - np.array([0.5, 0.5, 1.0] * objects + [0.0] * extra)
    high = high + np.array([0.5, 0.5, 0.0] * objects + [0.0] * extra)
    return Box(low, high, dtype=np.float64)


def action_space(spec, normalized=False):
    """Tuple(Discrete(skill instances), Box(2) parameter (x, y) [m]); the box spans every
    skill's bounds. normalized: Box(-1, 1, (2,)), each skill's box mapped onto it."""
    bounds = np.asarray(spec["bounds"], dtype=np.float64)  # (skill, axis, lo/hi)
    if normalized:
        return Tuple((Discrete(len(bounds)), Box(-1.0, 1.0, shape=(2,), dtype=np.float64)))
    low = bounds[:, :, 0].min(axis=0)
    high = bounds[:, :, 1].max(axis=0)
    return Tuple((Discrete(len(bounds)), Box(low, high, dtype=np.float64)))


def batch_action_space(single, n):
    """Gymnasium's batching of Tuple(Discrete(k), Box(2)): Tuple(MultiDiscrete([k] * n), Box((n, 2)))."""
    skills, params = single.spaces
    low = np.broadcast_to(params.low, (n,) + params.shape)
    high = np.broadcast_to(params.high, (n,) + params.shape)
    return Tuple((MultiDiscrete([int(skills.n)] * n), Box(low, high, dtype=params.dtype)))
