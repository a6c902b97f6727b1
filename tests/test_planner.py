"""The K-shooting planner (onboard/plan): the SPEC objective, argmax against a brute-force
computation on a real model, one session call per step, samplers, CEM/MPPI refinement,
determinism for a seed."""

import numpy as np
import pytest
import torch
from model_helpers import export, images_np

from onboard.infer import InferConfig, ModelExpectation, ModelSession
from onboard.plan import CemConfig, HeldConfig, MppiConfig, Planner, PlannerConfig, objective
from onboard.plan import samplers as S
from trainer.model import ModelConfig


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    cfg = ModelConfig(variant="fusion")
    model, path, _ = export(tmp_path_factory.mktemp("plan"), cfg)
    sess = ModelSession(InferConfig(str(path), ModelExpectation(horizon=12), warmup_runs=1, warmup_k=16))
    g, a = images_np(cfg, seed=7)
    return cfg, model, sess, g, a


class Counting:
    def __init__(self, inner):
        self.inner, self.calls, self.ks = inner, 0, []
        self.horizon, self.class_names = inner.horizon, inner.class_names

    def run(self, g, a, actions):
        self.calls += 1
        self.ks.append(actions.shape[0])
        return self.inner.run(g, a, actions)


def test_objective_is_minus_expected_class_sum():
    p = np.zeros((2, 3, 4), np.float32)
    p[0, :, 0] = 1.0  # all smooth: 0
    p[1, 0] = [0.5, 0, 0, 0.5]  # 1.5
    p[1, 1] = [0, 1, 0, 0]  # 1
    p[1, 2] = [0, 0, 0.25, 0.75]  # 2.75
    assert np.allclose(objective(p), [0.0, -5.25])


def test_class_costs_weigh_the_objective_and_must_fit_the_model(rig):
    p = np.zeros((2, 1, 4), np.float32)
    p[0, 0] = [0.0, 0.0, 1.0, 0.0]  # surely rough: 2 under either cost
    p[1, 0] = [0.7, 0.0, 0.0, 0.3]  # likely smooth, maybe an obstacle: 0.9, or 2.7 at cost 9
    assert np.allclose(objective(p), [-2.0, -0.9]) and np.allclose(objective(p, np.array([0, 1, 2, 9])), [-2.0, -2.7])
    cfg, model, sess, g, a = rig
    costs = (0.0, 1.0, 2.0, 9.0)
    res = Planner(sess, PlannerConfig(k=256, seed=11, class_costs=costs)).plan(g, a)
    seqs = S.uniform(np.random.default_rng(11), 256, 12)
    assert np.array_equal(res.sequence, seqs[int(np.argmax(objective(sess.run(g, a, seqs), np.array(costs))))])
    with pytest.raises(ValueError, match="3 class costs for the model's 4 classes"):
        Planner(sess, PlannerConfig(class_costs=(0.0, 1.0, 2.0)))
    with pytest.raises(ValueError, match="finite and >= 0"):
        PlannerConfig(class_costs=(0.0, 1.0, -2.0, 3.0))


def test_tail_steps_value_a_horizon_that_ends_clear(rig):
    p = np.zeros((2, 2, 4), np.float32)
    p[0] = [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 1.0, 0.0]]  # rough all the way, never an obstacle: 4
    p[1] = [[1.0, 0.0, 0.0, 0.0], [0.6, 0.0, 0.0, 0.4]]  # smooth, then maybe an obstacle at the end: 1.2
    assert np.allclose(objective(p), [-4.0, -1.2]) and np.allclose(objective(p, tail_steps=0.0), objective(p))
    # 4 steps more on smooth ground are worth 4 * 3 = 12 if the end is clear: 0.4 * 12 = 4.8 lost
    assert np.allclose(objective(p, tail_steps=4.0), [-4.0, -6.0])
    assert np.allclose(objective(p, np.array([0, 1, 2, 6]), tail_steps=4.0), [-4.0, -2.4 - 0.4 * 24])
    cfg, model, sess, g, a = rig
    seqs = S.uniform(np.random.default_rng(11), 256, 12)
    probs = sess.run(g, a, seqs)
    pick = {t: int(np.argmax(objective(probs, tail_steps=t))) for t in (0.0, 1000.0)}
    assert pick[0.0] != pick[1000.0]  # a tail this long changes this model's pick
    for t, i in pick.items():
        assert np.array_equal(Planner(sess, PlannerConfig(k=256, seed=11, tail_steps=t)).plan(g, a).sequence, seqs[i]), t
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="tail_steps must be finite and >= 0"):
            PlannerConfig(tail_steps=bad)
    with pytest.raises(ValueError, match="the obstacle .* to cost no less than the smoothest"):
        PlannerConfig(tail_steps=4.0, class_costs=(3.0, 2.0, 1.0, 0.0))


def test_picks_the_argmax_of_a_brute_force_computation(rig):
    cfg, model, sess, g, a = rig
    k = 256
    counting = Counting(sess)
    res = Planner(counting, PlannerConfig(k=k, seed=11)).plan(g, a)
    assert counting.calls == 1 and counting.ks == [k]  # all K sequences in ONE call
    # brute force: the same sequences (same seed), each through the torch model on its own
    seqs = S.uniform(np.random.default_rng(11), k, 12)
    scores = []
    classes = torch.arange(4, dtype=torch.float64)
    for s in seqs:
        p = model.plan_probs(torch.from_numpy(g), torch.from_numpy(a), torch.from_numpy(s[None])).double()[0]
        scores.append(-(p * classes).sum().item())
    scores = np.array(scores)
    best = int(np.argmax(scores))
    assert np.array_equal(res.sequence, seqs[best])
    assert res.action == pytest.approx(float(seqs[best, 0]))
    assert res.score == pytest.approx(scores[best], abs=1e-4)
    assert np.sort(scores)[-1] - np.sort(scores)[-2] > 1e-5  # a unique best, so the argmax is unambiguous
    assert scores.max() - scores.min() > 0.5  # the actions matter on this model
    # the log: distribution and the top few, best first
    st = res.score_stats
    assert st["min"] == pytest.approx(scores.min(), abs=1e-4) and st["max"] == pytest.approx(scores.max(), abs=1e-4)
    assert st["min"] <= st["median"] <= st["max"]
    assert len(res.top) == 5 and res.top[0][0] == pytest.approx(res.score)
    assert [t[0] for t in res.top] == sorted((t[0] for t in res.top), reverse=True)
    assert set(res.timings_ms) >= {"sample_ms", "infer_ms", "score_ms", "total_ms"}
    assert res.to_log()["k"] == k
    # the chosen sequence's obstacle probability per step, as the model gives it
    p_best = model.plan_probs(torch.from_numpy(g), torch.from_numpy(a), torch.from_numpy(seqs[best][None])).double()[0]
    assert np.allclose(res.obstacle_p, p_best[:, -1].numpy(), atol=1e-5)
    assert res.to_log()["obstacle_p"] == [round(float(v), 4) for v in res.obstacle_p]


def test_deterministic_for_a_seed(rig):
    _, _, sess, g, a = rig
    for sampler in ("uniform", "held", "cem", "mppi"):
        cfg = PlannerConfig(k=128, sampler=sampler, seed=3)
        r1 = [Planner(sess, cfg).plan(g, a) for _ in range(2)]
        assert np.array_equal(r1[0].sequence, r1[1].sequence) and r1[0].score == r1[1].score
        p = Planner(sess, cfg)
        first = p.plan(g, a)
        second = p.plan(g, a)  # the stream moves on
        p.reset()
        again = p.plan(g, a)
        assert np.array_equal(again.sequence, first.sequence)
        assert not np.array_equal(second.sequence, first.sequence)
        other = Planner(sess, PlannerConfig(k=128, sampler=sampler, seed=4)).plan(g, a)
        assert not np.array_equal(other.sequence, first.sequence)


def test_uniform_sampler():
    x = S.uniform(np.random.default_rng(0), 20000, 12)
    assert x.dtype == np.float32 and x.shape == (20000, 12)
    assert x.min() >= -1 and x.max() <= 1
    assert abs(x.mean()) < 0.01 and abs(x.std() - 1 / np.sqrt(3)) < 0.01
    assert abs(np.corrcoef(x[:, 0], x[:, 1])[0, 1]) < 0.03  # independent per step


def test_held_segments_hold():
    x = S.held(np.random.default_rng(1), 2000, 16, 3, 5)
    assert x.min() >= -1 and x.max() <= 1
    lengths_seen = set()
    for row in x:
        segs = S.segments(row)
        assert sum(segs) == 16
        assert all(3 <= n <= 5 for n in segs[:-1]), segs  # the last one is cut at the horizon
        assert segs[-1] <= 5
        lengths_seen.update(segs[:-1])
    assert lengths_seen == {3, 4, 5}
    assert len(np.unique(x[:, 0])) > 1900  # fresh values per row


def test_held_planner_plans_held_sequences(rig):
    _, _, sess, g, a = rig
    res = Planner(sess, PlannerConfig(k=64, sampler="held", held=HeldConfig(4, 4))).plan(g, a)
    assert S.segments(res.sequence) == [4, 4, 4]


def test_cem_improves_over_its_iterations(rig):
    _, _, sess, g, a = rig
    counting = Counting(sess)
    res = Planner(counting, PlannerConfig(k=256, sampler="cem", seed=0,
                                          cem=CemConfig(iterations=4, elite_fraction=0.05, init_std=0.8))).plan(g, a)
    it = res.iteration_scores
    assert counting.calls == 4 and len(it) == 4
    means = [i["mean"] for i in it]
    assert means[-1] > means[0] + 0.1, means  # the population moves to better sequences
    assert it[-1]["elite_mean"] >= it[0]["elite_mean"]
    assert res.score == pytest.approx(max(i["best"] for i in it))
    assert -float((sess.run(g, a, res.sequence[None])[0] @ np.arange(4.0)).sum()) == pytest.approx(res.score, abs=1e-5)
    assert np.allclose(sess.run(g, a, res.sequence[None])[0, :, -1], res.obstacle_p, atol=1e-6)  # the best's, not the last call's
    # and it beats plain shooting with the same number of sequences in one call
    uniform = Planner(sess, PlannerConfig(k=256, seed=0)).plan(g, a)
    assert res.score >= uniform.score


def test_mppi_moves_the_mean_to_better_sequences(rig):
    _, _, sess, g, a = rig
    res = Planner(sess, PlannerConfig(k=256, sampler="mppi", seed=0,
                                      mppi=MppiConfig(iterations=4, temperature=0.2, noise_std=0.4))).plan(g, a)
    means = [i["mean"] for i in res.iteration_scores]
    assert means[-1] > means[0], means
    assert np.all(np.abs(res.sequence) <= 1)


def test_warm_start_keeps_the_shifted_previous_plan(rig):
    _, _, sess, g, a = rig
    p = Planner(sess, PlannerConfig(k=64, warm_start=True, seed=5))
    first = p.plan(g, a)
    counting = Counting(sess)
    p.scorer = counting
    second = p.plan(g, a)
    shifted = np.concatenate([first.sequence[1:], first.sequence[-1:]])
    shifted_score = objective(sess.run(g, a, shifted[None].astype(np.float32)))[0]
    assert second.score >= shifted_score - 1e-6  # it was a candidate


def test_config_validation():
    for bad in ({"sampler": "random"}, {"k": 0}):
        with pytest.raises(ValueError):
            PlannerConfig(**bad)
    with pytest.raises(ValueError):
        HeldConfig(5, 3)
    with pytest.raises(ValueError):
        CemConfig(elite_fraction=0)



def test_alternatives_are_the_best_sequences_first_actions(rig):
    """What the pilot steers instead when the best path is blocked: the first actions of the
    best-scored sequences, best first, each distinct, the best plan's own first."""
    cfg, model, sess, g, a = rig
    res = Planner(sess, PlannerConfig(k=256, seed=11, alternatives=32)).plan(g, a)
    seqs = S.uniform(np.random.default_rng(11), 256, 12)
    probs = sess.run(g, a, seqs)
    order = np.argsort(-objective(probs), kind="stable")[:32]
    expect = []
    for s0 in seqs[order, 0]:
        if round(float(s0), 2) not in {round(e, 2) for e in expect}:
            expect.append(float(s0))
    assert res.alternatives[0] == pytest.approx(res.action)
    assert res.alternatives == pytest.approx(expect, abs=1e-6)
    assert Planner(sess, PlannerConfig(k=16, alternatives=0)).plan(g, a).alternatives == []
