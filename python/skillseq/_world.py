"""skillseq.World: the physics scene (world::World) without skills or rewards."""

import numpy as np

from . import _skillseq as _core
from ._env import resolve_path


class World(_core.WorldCore):
    """The Baxter arm, table, cabinet, drawer and block, stepped by ODE.

    ``reset(seed)`` builds the scene of `seed` with the arm at home;
    ``step(n)`` advances n physics steps of ``dt`` seconds (the GIL is released);
    ``set_arm_target(q, qd=None)`` sets the 7 joint servo targets [rad] (and
    feed-forward velocities [rad/s]); ``open_gripper()``, ``close_gripper()`` and
    ``set_gripper_target(m)`` drive the fingers; ``state()`` is a dict of the
    block, drawer, cabinet and arm state; ``state_hash`` compares simulations.
    """

    def __init__(self, scene=None):
        self.scene = resolve_path(scene, _core.default_scene_path())
        super().__init__(self.scene)

    def set_arm_target(self, q, qd=None):
        q = np.asarray(q, dtype=np.float64).ravel().tolist()
        qd = None if qd is None else np.asarray(qd, dtype=np.float64).ravel().tolist()
        super().set_arm_target(q, qd)

    def __repr__(self):
        return f"<skillseq.World scene={self.scene!r}>"
