"""three_blocks: a second block dropped onto the first perches on it, and
closing the drawer then knocks it in (the sixth pilot's premise, outcomes.yaml).

The expert's steps on scenes 3000000000-3000000015, except that blue is put
where the expert put red (the drawer centre); then push:drawer at the expert's
parameters. Prints, per scene, the put's reward and stage, whether blue then
rests on red alone (touching red and not the drawer: perched), then the push's
reward and stage.

    PYTHONPATH=build/python /usr/bin/python3 docs/results/benchmark_pilot/perched_push.py > docs/results/benchmark_pilot/perched_push.txt
"""
import skillseq

env = skillseq.TaskEnv(task="three_blocks")
print("scene put_reward stage_after_put perched push_reward stage_after_push")
for scene in range(3000000000, 3000000016):
    env.reset(seed=scene)
    env.step(env.expert_action())  # pull:drawer
    env.step(env.expert_action())  # grasp:red
    red_spot = tuple(env.expert_parameters("put:drawer"))
    env.step(("put:drawer",) + red_spot)
    env.step(env.expert_action())  # grasp:blue
    _, put_reward, _, _, _ = env.step(("put:drawer",) + red_spot)
    put_stage = env.stage
    touching = set(env.state()["touching"])
    perched = ("red", "blue") in touching and not any("blue" in pair and "drawer" in pair for pair in touching)
    _, push_reward, _, _, _ = env.step(("push:drawer",) + tuple(env.expert_parameters("push:drawer")))
    print(scene, put_reward, put_stage, "yes" if perched else "no", push_reward, env.stage)
