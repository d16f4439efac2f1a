"""skillseq.VectorEnv: n TaskEnvs in n worker processes.

ODE's and OMPL's process-global state (ODE's dRand seed, OMPL's seed
generator and RNG construction order) make one env per process the rule, so
each sub-env lives in its own process, started with the 'spawn' (or
'forkserver') context and driven over a pipe. Env i sees exactly the calls a
lone TaskEnv would, so the same seeds and actions give the same results as n
envs stepped one after another.

Two ways to step: step(actions) moves every env and waits for the slowest
(Gymnasium's lockstep), and send(actions, env_ids) / recv(min_envs) (envpool's
asynchronous mode) return whichever envs have finished, so a skill that takes
ten times longer in one env does not idle the other workers. Each env's results
depend only on its own seeds and actions, in either mode.
"""

import multiprocessing as mp
import multiprocessing.connection
import pickle
import traceback

import numpy as np

from . import _spaces


def _worker(conn, task, overrides, info_timing, normalize_actions):
    from ._env import TaskEnv  # imported in the child: a fresh ODE/OMPL state

    try:
        env = TaskEnv(task, overrides, info_timing=info_timing, normalize_actions=normalize_actions)
    except BaseException as e:  # noqa: BLE001 - sent to the parent, re-raised there
        conn.send(("error", _pack(e)))
        conn.close()
        return
    conn.send(("ok", None))
    try:
        while True:
            try:
                cmd, arg = conn.recv()
            except EOFError:
                break
            try:
                if cmd == "reset":
                    out = env.reset(**arg)
                elif cmd == "step":
                    out = env.step(arg)
                elif cmd == "call":
                    name, args, kwargs = arg
                    attr = getattr(env, name)
                    out = attr(*args, **kwargs) if callable(attr) else attr
                elif cmd == "close":
                    env.close()
                    conn.send(("ok", None))
                    break
                else:
                    raise ValueError(f"unknown worker command {cmd!r}")
                conn.send(("ok", out))
            except Exception as e:  # noqa: BLE001
                conn.send(("error", _pack(e)))
    finally:
        conn.close()


def _pack(e):
    """The exception itself if it pickles (skillseq.Error, ValueError, ...), else its text."""
    try:
        blob = pickle.dumps(e)
        pickle.loads(blob)
        return ("pickle", blob, traceback.format_exc())
    except Exception:  # noqa: BLE001
        return ("text", f"{type(e).__name__}: {e}", traceback.format_exc())


def _unpack(packed, index):
    kind, payload, tb = packed
    if kind == "pickle":
        e = pickle.loads(payload)
        if hasattr(e, "add_note"):  # Python >= 3.11
            e.add_note(f"(raised in VectorEnv worker {index})")
        return e
    return RuntimeError(f"VectorEnv worker {index}: {payload}\n{tb}")


def batch_infos(infos):
    """Gymnasium's vector info layout: key k -> array over envs, "_k" -> bool mask."""
    n = len(infos)
    out = {}
    keys = []
    for info in infos:
        keys += [k for k in info if k not in keys]
    for k in keys:
        mask = np.array([k in info for info in infos])
        values = [info[k] for info in infos if k in info]
        if all(isinstance(v, (bool, np.bool_)) for v in values):
            arr = np.zeros(n, dtype=bool)
        elif all(isinstance(v, (int, np.integer)) for v in values):
            # An int beyond int64 (e.g. a scene seed >= 2^63) keeps Python ints
            # (object); Gymnasium's own vector envs raise OverflowError there.
            fits = all(-2**63 <= int(v) < 2**63 for v in values)
            arr = np.zeros(n, dtype=np.int64) if fits else np.zeros(n, dtype=object)
        elif all(isinstance(v, (int, float, np.number)) for v in values):
            arr = np.zeros(n, dtype=np.float64)
        else:
            arr = np.full(n, None, dtype=object)
        for i, info in enumerate(infos):
            if k in info:
                arr[i] = info[k]
        out[k] = arr
        out["_" + k] = mask
    return out


class VectorEnv:
    """n skillseq.TaskEnvs, one per worker process, stepped in parallel.

    ``single_observation_space`` / ``single_action_space`` are a TaskEnv's;
    ``observation_space`` (Box (n, 6)) and ``action_space`` (Tuple(MultiDiscrete,
    Box (n, 2))) are batched as Gymnasium batches them.

    ``seeds``: the scene seeds of the first reset() (one per env); later,
    ``reset(seed=s)`` seeds env i with s + i (Gymnasium's rule) and a list seeds
    each. step(actions) takes one action per env. Autoreset is Gymnasium's
    NEXT_STEP mode: after an env's episode ends, its next step() resets it (from
    its own np_random), ignores its action and returns the reset observation
    with reward 0 and both flags False.
    """

    metadata = {"autoreset_mode": "NextStep"}

    def __init__(self, n, task=None, seeds=None, overrides=None, *, info_timing=False, normalize_actions=False,
                 context="spawn"):
        if int(n) < 1:
            raise ValueError(f"VectorEnv needs n >= 1 (got {n})")
        if seeds is not None and len(seeds) != n:
            raise ValueError(f"VectorEnv: {n} seeds expected (got {len(seeds)})")
        if context not in ("spawn", "forkserver"):
            raise ValueError("context must be 'spawn' or 'forkserver' (fork would copy ODE/OMPL state)")
        self.num_envs = int(n)
        self._seeds = None if seeds is None else [int(s) for s in seeds]
        self._closed = False
        self._in_flight = np.zeros(self.num_envs, dtype=bool)  # send() without recv() yet
        self._resetting = np.zeros(self.num_envs, dtype=bool)  # ... and it was an autoreset
        self._conns, self._procs = [], []
        ctx = mp.get_context(context)
        for _ in range(self.num_envs):
            parent, child = ctx.Pipe()
            proc = ctx.Process(target=_worker, args=(child, task, overrides, info_timing, normalize_actions), daemon=True)
            proc.start()
            child.close()
            self._conns.append(parent)
            self._procs.append(proc)
        try:
            self._receive_all()
            # The spaces of one sub-env (the workers read the same task file).
            spec = self.call_one(0, "_spec")
        except BaseException:
            self.close()
            raise
        self.single_observation_space = _spaces.observation_space(spec)
        self.single_action_space = _spaces.action_space(spec, normalized=bool(normalize_actions))
        low = np.broadcast_to(self.single_observation_space.low, (n,) + self.single_observation_space.shape)
        high = np.broadcast_to(self.single_observation_space.high, (n,) + self.single_observation_space.shape)
        self.observation_space = _spaces.Box(low, high, dtype=np.float64)
        self.action_space = _spaces.batch_action_space(self.single_action_space, self.num_envs)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)

    # -- plumbing ------------------------------------------------------------
    def _send(self, i, cmd, arg):
        if self._closed:
            raise RuntimeError("VectorEnv is closed")
        try:
            self._conns[i].send((cmd, arg))
        except (BrokenPipeError, ConnectionResetError):
            raise RuntimeError(f"VectorEnv worker {i} died (exit code {self._procs[i].exitcode})") from None

    def _receive(self, i):
        try:
            status, payload = self._conns[i].recv()
        except (EOFError, ConnectionResetError):
            raise RuntimeError(f"VectorEnv worker {i} died (exit code {self._procs[i].exitcode})") from None
        if status == "error":
            return _unpack(payload, i), True
        return payload, False

    def _receive_all(self, indices=None):
        results, first_error = [], None
        for i in (range(self.num_envs) if indices is None else indices):
            value, failed = self._receive(i)
            self._in_flight[i] = False
            if failed and first_error is None:
                first_error = value
            results.append(value)
        if first_error is not None:
            raise first_error
        return results

    def _require_idle(self, what, ids=None):
        busy = [int(i) for i in np.flatnonzero(self._in_flight) if ids is None or i in ids]
        if busy:
            raise RuntimeError(f"{what}: envs {busy} have a send() in flight; recv() them first")

    def call_one(self, i, name, *args, **kwargs):
        """Calls method (or reads attribute) `name` of env i (others may be in flight)."""
        self._require_idle("call_one", [i])
        self._send(i, "call", (name, args, kwargs))
        return self._receive_all([i])[0]

    def call(self, name, *args, **kwargs):
        """Calls `name` on every env (in parallel); a list of the results."""
        self._require_idle("call")
        for i in range(self.num_envs):
            self._send(i, "call", (name, args, kwargs))
        return self._receive_all()

    # -- Gymnasium vector API ------------------------------------------------
    def reset(self, *, seed=None, options=None):
        """Resets every env; returns (observations (n, 6), infos)."""
        self._require_idle("reset")
        if seed is None and self._seeds is not None:
            seeds, self._seeds = self._seeds, None
        elif seed is None or isinstance(seed, (list, tuple)):
            seeds = [None] * self.num_envs if seed is None else list(seed)
        else:
            seeds = [int(seed) + i for i in range(self.num_envs)]
        if len(seeds) != self.num_envs:
            raise ValueError(f"reset: {self.num_envs} seeds expected (got {len(seeds)})")
        options = dict(options or {})
        mask = np.asarray(options.pop("reset_mask", np.ones(self.num_envs, dtype=bool)), dtype=bool)
        indices = [i for i in range(self.num_envs) if mask[i]]
        for i in indices:
            self._send(i, "reset", {"seed": seeds[i], "options": options})
        results = self._receive_all(indices)
        obs = np.zeros((self.num_envs,) + self.single_observation_space.shape, dtype=np.float64)
        infos = [{} for _ in range(self.num_envs)]
        for i, (o, info) in zip(indices, results):
            obs[i], infos[i] = o, info
            self._autoreset[i] = False
        return obs, batch_infos(infos)

    def step(self, actions):
        """One action per env (a list), or a batched action as ``action_space``
        samples it (skills (n,), params (n, 2)); returns (obs (n, 6), rewards (n,),
        terminated (n,), truncated (n,), infos)."""
        actions = self._batch_to_list(actions)
        if len(actions) != self.num_envs:
            raise ValueError(f"step: {self.num_envs} actions expected (got {len(actions)})")
        self._require_idle("step")
        self._dispatch(range(self.num_envs), actions)
        results = self._receive_all()
        return self._collect(range(self.num_envs), results)[:5]

    def send(self, actions, env_ids=None):
        """Starts one step in each env of `env_ids` (default: all) and returns at
        once; recv() collects them. An env whose episode ended resets instead, as
        in step(). An env may have one send() in flight at a time."""
        ids = list(range(self.num_envs)) if env_ids is None else [int(i) for i in np.atleast_1d(env_ids)]
        actions = self._batch_to_list(actions, len(ids))
        if len(actions) != len(ids):
            raise ValueError(f"send: {len(ids)} actions expected (got {len(actions)})")
        for i in ids:
            if not 0 <= i < self.num_envs:
                raise ValueError(f"send: env id {i} out of range [0, {self.num_envs})")
        if len(set(ids)) != len(ids):
            raise ValueError(f"send: repeated env ids {ids}")
        if self._in_flight[ids].any():
            raise RuntimeError(f"send: envs {[i for i in ids if self._in_flight[i]]} already have a step in flight")
        self._dispatch(ids, actions)

    def recv(self, min_envs=1, timeout=None):
        """Waits until at least `min_envs` envs in flight have finished (all of
        them if fewer are in flight) and returns every finished one, in env-id
        order: (obs (k, 6), rewards (k,), terminated (k,), truncated (k,), infos,
        env_ids (k,)). Which envs come back together depends on timing; what each
        env returns does not. `timeout` [s]: RuntimeError if nothing finished by then."""
        pending = [int(i) for i in np.flatnonzero(self._in_flight)]
        if not pending:
            raise RuntimeError("recv: no env has a step in flight; send() first")
        want = min(max(int(min_envs), 1), len(pending))
        ready = set()
        while len(ready) < want:
            waiting = [self._conns[i] for i in pending if i not in ready]
            done = multiprocessing.connection.wait(waiting, timeout)
            if not done:
                raise RuntimeError(f"recv: no env finished within {timeout} s")
            ready.update(i for i in pending if self._conns[i] in done)
        ids = sorted(ready)
        results = self._receive_all(ids)  # marks them received even if one failed
        return self._collect(ids, results) + (np.asarray(ids, dtype=np.int64),)

    def _batch_to_list(self, actions, n=None):
        """A list of per-env actions from a list, or from the batched form (skills (n,), params (n, 2))."""
        n = self.num_envs if n is None else n
        if (isinstance(actions, tuple) and len(actions) == 2 and isinstance(actions[0], np.ndarray)
                and actions[0].shape == (n,) and np.shape(actions[1]) == (n, 2)):
            return [(skill, params) for skill, params in zip(actions[0], np.asarray(actions[1]))]
        return list(actions)

    def _dispatch(self, ids, actions):
        for i, a in zip(ids, actions):
            self._resetting[i] = self._autoreset[i]
            if self._autoreset[i]:
                self._send(i, "reset", {"seed": None, "options": None})
            else:
                self._send(i, "step", a)
            self._in_flight[i] = True

    def _collect(self, ids, results):
        k = len(results)
        obs = np.zeros((k,) + self.single_observation_space.shape, dtype=np.float64)
        rewards = np.zeros(k, dtype=np.float64)
        terminated = np.zeros(k, dtype=bool)
        truncated = np.zeros(k, dtype=bool)
        infos = []
        for j, (i, r) in enumerate(zip(ids, results)):
            if self._resetting[i]:
                obs[j], info = r
                self._autoreset[i] = False
            else:
                obs[j], rewards[j], terminated[j], truncated[j], info = r
                self._autoreset[i] = terminated[j] or truncated[j]
            infos.append(info)
        return obs, rewards, terminated, truncated, batch_infos(infos)

    def expert_actions(self):
        """Each env's oracle action, a list of (skill, x, y)."""
        return self.call("expert_action")

    def close(self):
        """Stops the workers; safe to call twice."""
        if self._closed:
            return
        for i, conn in enumerate(self._conns):
            try:
                conn.send(("close", None))
                if conn.poll(10):
                    conn.recv()
            except (OSError, EOFError, BrokenPipeError):
                pass
        for proc in self._procs:
            proc.join(timeout=10)
            if proc.is_alive():
                proc.terminate()
                proc.join(timeout=5)
        for conn in self._conns:
            conn.close()
        self._closed = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown
            pass

    def __repr__(self):
        return f"<skillseq.VectorEnv num_envs={self.num_envs}>"
