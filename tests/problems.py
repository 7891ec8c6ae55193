"""Random test problems (seeded), env factories of a problem, and episodes run one after
another on one env."""

from __future__ import annotations

import numpy as np

from lqbench.envs import LinearQuadraticEnv, LinearQuadraticVectorEnv, LQProblem


def random_problem(seed: int, n: int = 4, m: int = 2, **kwargs) -> LQProblem:
    """A random stabilisable problem with a cross term and noise (seeded)."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n)) / np.sqrt(n) * 1.1
    B = rng.normal(size=(n, m))
    F = rng.normal(size=(n + m, n + m))
    M = F @ F.T + 0.1 * np.eye(n + m)
    G = rng.normal(size=(n, n))
    return LQProblem(
        A,
        B,
        M[:n, :n],
        M[n:, n:],
        N=M[:n, n:],
        W=0.1 * G @ G.T,
        x0_mean=rng.normal(size=n),
        x0_cov=np.eye(n) * 0.5,
        **kwargs,
    )


class ProblemEnvs:
    """Envs of one problem for ``episode_costs``: a fresh single env when called, and the
    natively batched vector env (bit-identical to the single env), in which the episodes
    then step side by side."""

    def __init__(self, problem: LQProblem):
        self.problem = problem

    def __call__(self) -> LinearQuadraticEnv:
        return LinearQuadraticEnv(self.problem)

    def native_vector_env(self, num_envs: int) -> LinearQuadraticVectorEnv:
        return LinearQuadraticVectorEnv(self.problem, num_envs)


def sequential_episode_costs(policy, env, seeds, *, reset_memory: bool = True) -> list[float]:
    """Episode costs of ``policy`` on one env, episode after episode, its recurrent state
    carried across them; ``episode_start`` marks each reset unless ``reset_memory`` is False."""
    state, costs = None, []
    for s in seeds:
        obs, _ = env.reset(seed=s)
        start, J, done = True, 0.0, False
        while not done:
            flags = np.array([start]) if reset_memory else None
            action, state = policy.predict(obs, state, episode_start=flags)
            obs, _, terminated, truncated, info = env.step(action)
            J, start, done = J + info["cost"], False, terminated or truncated
        costs.append(J + info["terminal_cost"])
    return costs
