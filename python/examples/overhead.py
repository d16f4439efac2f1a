"""Measures (1) the Python layer's overhead per env step against C++ on the same
random episode sequence, and (2) VectorEnv(2) throughput against one env.

(1) runs the episodes in TaskEnv, timing each env.step() from Python and, inside
the binding, the C++ TaskEnvironment::step call alone (info step_ms); overhead =
the difference, per step. Then it replays the same seeds and actions through
build/bin/skillseq_replay (C++ only) and checks the result hashes agree.
(2) runs two random streams (seeds S and S + 1, N/2 steps each) one after the
other in one TaskEnv, then side by side in VectorEnv(2): the same N env steps
stepped in lockstep (step), and N steps of the same two streams stepped
asynchronously (send/recv: each env goes on as soon as its own step is done,
until N are done in all).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/overhead.py [--episodes 4] [--vector-steps 24] [--repeat 1]
"""

import argparse
import json
import os
import statistics
import subprocess
import time

import numpy as np

import skillseq


def replay_binary():
    build = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(skillseq.__file__))))
    return os.environ.get("SKILLSEQ_REPLAY") or os.path.join(build, "bin", "skillseq_replay")


def python_episodes(env, seeds, rng):
    script, wall_ms, inner_ms, hashes = [], [], [], []
    for seed in seeds:
        env.reset(seed=seed)
        script.append(f"reset {seed}")
        done = False
        while not done:
            action = env.sample_action(rng)
            t0 = time.perf_counter()
            _, _, terminated, truncated, info = env.step(action)
            wall_ms.append((time.perf_counter() - t0) * 1e3)
            inner_ms.append(env.last_timing["step_ms"])
            hashes.append(info["result_hash"])
            script.append(f"step {action[0]} {action[1]!r} {action[2]!r}")
            done = terminated or truncated
    return script, wall_ms, inner_ms, hashes


def cpp_episodes(script):
    t0 = time.perf_counter()
    out = subprocess.run([replay_binary()], input="\n".join(script) + "\n", capture_output=True, text=True,
                         check=True).stdout
    total_s = time.perf_counter() - t0
    rows = [json.loads(line) for line in out.splitlines()]
    steps = [r for r in rows if "step_ms" in r]
    return [r["step_ms"] for r in steps], [r["result_hash"] for r in steps], total_s


def _stream(env, seed, n_steps):
    """What sub-env i of VectorEnv(seeds=[..., seed, ...]) runs, alone: n_steps
    iterations of a random action from Generator(seed), an ended episode
    resetting at the next one (NEXT_STEP autoreset). Returns the result hash
    and each iteration's wall time [s]."""
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    ended, times = False, []
    for _ in range(n_steps):
        action = env.sample_action(rng)
        t0 = time.perf_counter()
        if ended:
            env.reset()
            ended = False
        else:
            _, _, terminated, truncated, _ = env.step(action)
            ended = terminated or truncated
        times.append(time.perf_counter() - t0)
    return env.result_hash, times


def throughput(n_steps, seed):
    """The same work both ways: streams seed and seed + 1, n_steps // 2 each.
    Also the bound of lockstep stepping on two idle cores: each VectorEnv step
    waits for the slower sub-env, so at best sum(a + b) / sum(max(a, b))."""
    half = n_steps // 2
    env = skillseq.TaskEnv()
    t0 = time.perf_counter()
    (hash_a, a), (hash_b, b) = (_stream(env, seed + i, half) for i in range(2))
    single = time.perf_counter() - t0
    bound = (sum(a) + sum(b)) / sum(max(x, y) for x, y in zip(a, b))
    inner = np.zeros(2)  # the sub-envs' own C++ step time [s] (resets not counted)
    with skillseq.VectorEnv(2, seeds=[seed, seed + 1], info_timing=True) as venv:
        venv.reset()
        rngs = [np.random.default_rng(seed + i) for i in range(2)]
        t0 = time.perf_counter()
        for _ in range(half):
            _, _, _, _, infos = venv.step([env.sample_action(r) for r in rngs])
            if "step_ms" in infos:
                inner += np.where(infos["_step_ms"], infos["step_ms"], 0.0) / 1e3
        vector = time.perf_counter() - t0
        same = venv.call("result_hash") == [hash_a, hash_b]
    # > 1: a worker's steps took longer than the same steps alone (CPU contention).
    slowdown = inner.sum() / (sum(a) + sum(b))
    # send/recv: each env runs on in its own stream until 2 * half steps are done
    # in all (a fixed split would leave one worker idle at the end, as a slow
    # stream finishes after a fast one).
    with skillseq.VectorEnv(2, seeds=[seed, seed + 1]) as venv:
        venv.reset()
        rngs = [np.random.default_rng(seed + i) for i in range(2)]
        sent = 2
        t0 = time.perf_counter()
        venv.send([env.sample_action(r) for r in rngs])
        while venv._in_flight.any():
            for i in venv.recv()[5]:
                if sent < 2 * half:
                    venv.send([env.sample_action(rngs[i])], env_ids=[i])
                    sent += 1
        asynchronous = time.perf_counter() - t0
    return 2 * half / single, 2 * half / vector, 2 * half / asynchronous, same, bound, slowdown


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=4)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--vector-steps", type=int, default=24, help="env steps for the throughput comparison")
    p.add_argument("--repeat", type=int, default=1, help="throughput comparisons to run")
    args = p.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f} ({os.cpu_count()} CPUs)")

    env = skillseq.TaskEnv()
    script, wall, inner, py_hashes = python_episodes(env, [args.seed + e for e in range(args.episodes)],
                                                     np.random.default_rng(args.seed))
    cpp_step, cpp_hashes, cpp_total = cpp_episodes(script)
    overhead_us = [(w - i) * 1e3 for w, i in zip(wall, inner)]
    print(f"(1) {len(wall)} env steps in {args.episodes} random episodes from seed {args.seed}")
    print(f"    Python env.step wall     mean {statistics.mean(wall):8.2f} ms   median {statistics.median(wall):8.2f} ms")
    print(f"    C++ step inside binding  mean {statistics.mean(inner):8.2f} ms   median {statistics.median(inner):8.2f} ms")
    print(f"    C++ step, skillseq_replay mean {statistics.mean(cpp_step):7.2f} ms   "
          f"median {statistics.median(cpp_step):8.2f} ms (separate process, same actions)")
    print(f"    Python overhead per step  mean {statistics.mean(overhead_us):7.1f} us   "
          f"median {statistics.median(overhead_us):7.1f} us   max {max(overhead_us):7.1f} us")
    print(f"    result hashes equal to C++: {py_hashes == cpp_hashes}")

    ratios, async_ratios = [], []
    for rep in range(args.repeat):  # alternating, as other load on the machine comes and goes
        single, vector, asynchronous, same, bound, slowdown = throughput(args.vector_steps, args.seed)
        ratios.append(vector / single)
        async_ratios.append(asynchronous / single)
        print(f"(2) {args.vector_steps} random env steps (2 streams): one TaskEnv {single:.2f} steps/s, "
              f"VectorEnv(2) step {vector:.2f} steps/s (x{vector / single:.2f}), "
              f"send/recv {asynchronous:.2f} steps/s (x{asynchronous / single:.2f}); same results: {same}")
        print(f"    lockstep bound on 2 idle cores x{bound:.2f}; the workers' steps took x{slowdown:.2f} "
              "their time alone")
    if args.repeat > 1:
        print(f"    VectorEnv(2) / one env: step median x{statistics.median(ratios):.2f}, send/recv median "
              f"x{statistics.median(async_ratios):.2f} over {args.repeat} runs")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
