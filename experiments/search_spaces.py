"""Search spaces of ``lqbench tune``: what is tuned for each learner, rl-baselines3-zoo style.

A search space is a function ``search_space(trial, method) -> values``: it draws values with
the Optuna ``trial``'s ``suggest_*`` methods and returns the entries of a tuned override, a
mapping with any of the keys ``TUNABLE`` (``hyperparams``: the learner's keywords;
``n_envs``; ``action_noise``: ``{"kind": ..., "sigma": ...}``), in the form a config takes
them. ``method`` is the learned method being tuned, resolved for the tuned env with
``total_timesteps`` set to the steps of a trial, so a space can keep its values inside the
budget.

The extension point is the learner class: a learner declares its space as a class method
``search_space(trial, method)``. IdentifiedLQR, for instance::

    @classmethod
    def search_space(cls, trial, method):
        return {"hyperparams": {"exploration": trial.suggest_float("exploration", 0.1, 3.0,
                                                                   log=True)}}

``search_space_for`` finds it; a learner without one cannot be tuned (``ConfigError``: "no
search space for X"). The SB3 learner serves several algorithms with one class, so its spaces
are the functions of ``SB3_SEARCH_SPACES`` here, one per algorithm, which
``search_space_for`` hands out for it as if the class declared them.

Ranges follow rl-baselines3-zoo's ``hyperparams_opt.py``, with these changes for a fixed
budget on LQ tasks: the discount comes from ``GAMMAS`` (close to 1: what discounting costs is
reported separately, DESIGN.md); an on-policy rollout (``n_steps x n_envs``) is at most the
budget, and ``batch_size`` at most the rollout (the SB3 learner refuses more); off-policy
``learning_starts`` is a share of the budget; a TD3/DDPG noise level of 0 stands for no noise;
a learning rate keeps the shape of the config's (``learning_rate``: a ``lin_`` schedule's start
where the config decays it); ARS's step sizes are its own (``ARS_LEARNING_RATES``). Every range
holds the learner's own default.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from lqbench.experiments.learners import learner_class
from lqbench.experiments.specs import ConfigError, MethodSpec, linear_schedule_start

#: A search space: ``(trial, method) -> values`` (see the module).
SearchSpace = Callable[[Any, MethodSpec], dict[str, Any]]
#: The entries a search space may set.
TUNABLE = ("n_envs", "action_noise", "hyperparams")
#: The discounts tried.
GAMMAS = (0.98, 0.99, 0.995, 0.998, 0.999)
#: Parallel training envs tried by the on-policy algorithms.
N_ENVS = (1, 2, 4, 8)
#: Network sizes by name (separate actor and critic networks of these layers).
ON_POLICY_NETS = {"tiny": [64], "small": [64, 64], "medium": [256, 256]}
OFF_POLICY_NETS = {"small": [64, 64], "medium": [256, 256], "big": [400, 300]}
#: The learning rates tried (log-uniform), rl-baselines3-zoo's range: it holds the defaults of
#: PPO, A2C, RecurrentPPO, SAC, TD3 and DDPG (3e-4 to 1e-3).
LEARNING_RATES = (1e-5, 2e-3)
#: ARS's step sizes: around its default, 0.02 (sb3-contrib; Mania, Guy and Recht use 0.01 to
#: 0.03). rl-baselines3-zoo's range for it, that of the gradient learners, stops at a tenth of
#: the default: tuned in it, ARS lost every CartPole episode at 100k steps, where the tuned
#: values with a step of 0.02 reach 10-16 x E[J*], and the double integrator at 2.2 x E[J*],
#: where ARS's defaults reach 0.1-1.4 %.
ARS_LEARNING_RATES = (1e-4, 0.1)
#: Activations tried, by their ``torch.nn`` names (the SB3 learner takes these names, for SBX
#: too).
ACTIVATIONS = ("Tanh", "ReLU")


def learning_rates(method: MethodSpec) -> tuple[float, float]:
    """The range a method's learning rate is drawn from (log-uniform): ``LEARNING_RATES``,
    ARS's ``ARS_LEARNING_RATES``."""
    return ARS_LEARNING_RATES if method.name == "ARS" else LEARNING_RATES


def learning_rate(trial: Any, method: MethodSpec) -> float | str:
    """The learning rate drawn (``learning_rates``) in the shape of the method's own:
    ``lin_<x>``, the start of a linear decay to 0 over the run, where the config gives one
    (tuning sets the start, never the decay), else the constant. A constant drawn for a
    ``lin_`` method would keep a rate picked on a trial's steps at full size to the end of a
    run several times longer: PPO's CartPole rate, picked on 20k steps, destabilised four of
    five seeds late in their 100k-step runs."""
    rate = trial.suggest_float("learning_rate", *learning_rates(method), log=True)
    return f"lin_{rate!r}" if _linear(method) else rate


def learning_rate_drawn(method: MethodSpec) -> str | None:
    """How ``learning_rate`` draws a method's rate, for a study's settings; None for the
    way every study drew it before (a constant in ``LEARNING_RATES``), so those studies
    resume and the ones drawn otherwise (a constant where the config decays the rate, ARS
    below its own default) do not."""
    if _linear(method):
        return "the start of the config's linear schedule"
    low, high = learning_rates(method)
    return None if (low, high) == LEARNING_RATES else f"log-uniform in [{low:g}, {high:g}]"


def _linear(method: MethodSpec) -> bool:
    return linear_schedule_start(method.hyperparams.get("learning_rate")) is not None


def _largest_power_of_two(limit: int) -> int:
    """The largest power of two at most ``limit`` (1 below 2)."""
    return 1 << (max(int(limit), 1).bit_length() - 1)


def _on_policy(trial: Any, method: MethodSpec, n_steps_pows: tuple[int, int]) -> dict[str, Any]:
    """What PPO, RecurrentPPO and A2C share: envs, rollout length, discount, advantage
    estimate, learning rate, entropy bonus, gradient clipping, network and initial spread."""
    n_envs = trial.suggest_categorical("n_envs", N_ENVS)
    n_steps = 2 ** trial.suggest_int("n_steps_pow", *n_steps_pows)
    n_steps = min(n_steps, _largest_power_of_two(method.total_timesteps // n_envs))
    net = trial.suggest_categorical("net_arch", list(ON_POLICY_NETS))
    hyperparams = {
        "n_steps": n_steps,
        "gamma": trial.suggest_categorical("gamma", GAMMAS),
        "gae_lambda": trial.suggest_categorical("gae_lambda", (0.8, 0.9, 0.92, 0.95, 0.98, 1.0)),
        "learning_rate": learning_rate(trial, method),
        "ent_coef": trial.suggest_float("ent_coef", 1e-8, 0.1, log=True),
        "max_grad_norm": trial.suggest_float("max_grad_norm", 0.3, 5.0, log=True),
        "policy_kwargs": {
            "net_arch": list(ON_POLICY_NETS[net]),
            "activation_fn": trial.suggest_categorical("activation_fn", ACTIVATIONS),
            "log_std_init": trial.suggest_float("log_std_init", -4.0, 1.0),
        },
    }
    return {"n_envs": n_envs, "hyperparams": hyperparams}


def ppo_space(trial: Any, method: MethodSpec) -> dict[str, Any]:
    """PPO: the on-policy space, minibatch size (a power of two up to the rollout), epochs
    and clip range."""
    values = _on_policy(trial, method, (5, 11))
    hp = values["hyperparams"]
    rollout = hp["n_steps"] * values["n_envs"]
    hp["batch_size"] = min(2 ** trial.suggest_int("batch_size_pow", 3, 10), rollout)
    hp["n_epochs"] = trial.suggest_categorical("n_epochs", (1, 5, 10, 20))
    hp["clip_range"] = trial.suggest_categorical("clip_range", (0.1, 0.2, 0.3, 0.4))
    return values


def recurrent_ppo_space(trial: Any, method: MethodSpec) -> dict[str, Any]:
    """RecurrentPPO: PPO's space and the LSTM's size."""
    values = ppo_space(trial, method)
    lstm = trial.suggest_categorical("lstm_hidden_size", (16, 32, 64, 128))
    values["hyperparams"]["policy_kwargs"]["lstm_hidden_size"] = lstm
    return values


def a2c_space(trial: Any, method: MethodSpec) -> dict[str, Any]:
    """A2C: the on-policy space with short rollouts, value-loss weight and advantage
    normalisation."""
    values = _on_policy(trial, method, (3, 10))
    hp = values["hyperparams"]
    hp["vf_coef"] = trial.suggest_float("vf_coef", 0.0, 1.0)
    hp["normalize_advantage"] = trial.suggest_categorical("normalize_advantage", (False, True))
    return values


def _off_policy(trial: Any, method: MethodSpec) -> dict[str, Any]:
    """What SAC, TD3 and DDPG share: discount, learning rate, minibatch, update frequency
    (one gradient step per step collected), soft-update rate, warm-up share and network."""
    train_freq = trial.suggest_int("train_freq", 1, 10)
    share = trial.suggest_categorical("learning_starts_share", (0.0, 0.01, 0.05, 0.1))
    net = trial.suggest_categorical("net_arch", list(OFF_POLICY_NETS))
    hyperparams = {
        "gamma": trial.suggest_categorical("gamma", GAMMAS),
        "learning_rate": learning_rate(trial, method),
        "batch_size": 2 ** trial.suggest_int("batch_size_pow", 5, 10),
        "train_freq": train_freq,
        "gradient_steps": train_freq,
        "tau": trial.suggest_float("tau", 0.001, 0.08, log=True),
        "learning_starts": int(share * method.total_timesteps),
        "policy_kwargs": {"net_arch": list(OFF_POLICY_NETS[net])},
    }
    return {"hyperparams": hyperparams}


def sac_space(trial: Any, method: MethodSpec) -> dict[str, Any]:
    """SAC: the off-policy space and the entropy coefficient (learned, from a tried start)."""
    values = _off_policy(trial, method)
    start = trial.suggest_categorical("ent_coef_start", (1.0, 0.1, 0.01))
    values["hyperparams"]["ent_coef"] = f"auto_{start:g}"
    return values


def td3_space(trial: Any, method: MethodSpec) -> dict[str, Any]:
    """TD3 and DDPG: the off-policy space and the exploration noise (kind and level)."""
    values = _off_policy(trial, method)
    kind = trial.suggest_categorical("noise_type", ("normal", "ornstein-uhlenbeck"))
    values["action_noise"] = {"kind": kind, "sigma": trial.suggest_float("noise_std", 0.0, 0.5)}
    return values


def ars_space(trial: Any, method: MethodSpec) -> dict[str, Any]:
    """ARS (sb3-contrib): directions per update, the share of them kept, step size and
    exploration spread."""
    n_delta = 2 ** trial.suggest_int("n_delta_pow", 2, 6)
    top = trial.suggest_float("top_frac_size", 0.05, 1.0)
    hyperparams = {
        "n_delta": n_delta,
        "n_top": max(int(top * n_delta), 1),
        "learning_rate": learning_rate(trial, method),
        "delta_std": trial.suggest_float("delta_std", 0.01, 0.3),
    }
    return {"hyperparams": hyperparams}


#: The SB3 learner's spaces by algorithm (ARS: for when the SB3 learner serves it).
SB3_SEARCH_SPACES: dict[str, SearchSpace] = {
    "PPO": ppo_space,
    "RecurrentPPO": recurrent_ppo_space,
    "A2C": a2c_space,
    "SAC": sac_space,
    "TD3": td3_space,
    "DDPG": td3_space,
    "ARS": ars_space,
    # SBX's JAX implementations: the spaces of their SB3 namesakes
    "SBX-SAC": sac_space,
    "SBX-TD3": td3_space,
    "SBX-DDPG": td3_space,
}


def search_space_for(method: MethodSpec, where: str) -> SearchSpace:
    """The search space of a learned method's learner (see the module).

    Args:
        method: The method.
        where: Its key path for the message, ``"cfg.yaml: methods[1]"``.

    Raises:
        ConfigError: The learner declares no ``search_space`` (and is not the SB3 learner of
            an algorithm with one here): "no search space for X".
    """
    from lqbench.experiments.agents import SB3Learner

    cls = learner_class(method.name)
    declared = getattr(cls, "search_space", None)
    if callable(declared):
        return declared
    if cls is SB3Learner and method.name in SB3_SEARCH_SPACES:
        return SB3_SEARCH_SPACES[method.name]
    raise ConfigError(
        f"{where}.name: no search space for {method.name}: its learner {cls.__qualname__} "
        "declares none (a learner is tuned once it has a class method search_space(trial, "
        "method) returning {'hyperparams': {...}}; see lqbench.experiments.search_spaces)"
    )
