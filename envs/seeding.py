"""Episode seeding for many envs at once, bit-identical to ``episode_streams``.

``episode_streams(entropy)`` spawns three children of ``numpy.random.SeedSequence(entropy)`` and
seeds a PCG64 generator with each. Building those SeedSequence objects one env at a time costs
tens of microseconds per env and episode; here their hash (O'Neill's ``seed_seq`` design as
implemented by ``numpy.random.SeedSequence``, pool size 4) is computed for all envs at once with
uint32 array arithmetic, and each generator is seeded from its precomputed words through
``PCG64``'s ``ISeedSequence`` interface, so the generators are exactly those of
``episode_streams``. ``batched_streams_match()`` checks that against NumPy; the vector env falls
back to ``episode_streams`` if it ever fails.
"""

from __future__ import annotations

import functools

import numpy as np
from numpy.random.bit_generator import ISeedSequence
from numpy.typing import NDArray

_INIT_A, _MULT_A = np.uint32(0x43B0D7E5), np.uint32(0x931E8875)
_INIT_B, _MULT_B = np.uint32(0x8B51F9DD), np.uint32(0x58F38DED)
_MIX_L, _MIX_R = np.uint32(0xCA01F9DD), np.uint32(0x4973F715)
_SHIFT = np.uint32(16)
_POOL = 4


class _Words(ISeedSequence):
    """An ``ISeedSequence`` that hands PCG64 the state words already computed for it."""

    __slots__ = ("_words",)

    def __init__(self, words: NDArray[np.uint64]) -> None:
        self._words = words

    def generate_state(self, n_words: int, dtype: type = np.uint32) -> NDArray:
        if n_words != 4 or dtype is not np.uint64:  # only PCG64's request is precomputed
            raise ValueError("precomputed seed words serve PCG64 only (4 x uint64)")
        return self._words


def _hash_constants(count: int, init: np.uint32, mult: np.uint32) -> list[np.uint32]:
    consts, h = [], init
    for _ in range(count):
        consts.append(h)
        h = h * mult
    return consts


def _pcg64_words(entropy: NDArray[np.uint64], child: int) -> NDArray[np.uint64]:
    """``SeedSequence(e).spawn(3)[child].generate_state(4, uint64)`` for each ``e`` (< 2^63)."""
    with np.errstate(over="ignore"):
        words = [
            (entropy & np.uint64(0xFFFFFFFF)).astype(np.uint32),
            (entropy >> np.uint64(32)).astype(np.uint32),
        ]
        zero = np.zeros_like(words[0])
        assembled = [*words, zero, zero, np.full_like(zero, child)]  # run entropy padded, spawn key
        a = iter(_hash_constants(_POOL + _POOL * (_POOL - 1) + _POOL, _INIT_A, _MULT_A))

        def hashmix(value: NDArray[np.uint32]) -> NDArray[np.uint32]:
            h = next(a)
            value = (value ^ h) * (h * _MULT_A)
            return value ^ (value >> _SHIFT)

        def mix(x: NDArray[np.uint32], y: NDArray[np.uint32]) -> NDArray[np.uint32]:
            r = _MIX_L * x - _MIX_R * y
            return r ^ (r >> _SHIFT)

        pool = [hashmix(assembled[i]) for i in range(_POOL)]
        for src in range(_POOL):
            for dst in range(_POOL):
                if src != dst:
                    pool[dst] = mix(pool[dst], hashmix(pool[src]))
        for src in range(_POOL, len(assembled)):
            for dst in range(_POOL):
                pool[dst] = mix(pool[dst], hashmix(assembled[src]))
        out = np.empty((entropy.shape[0], 8), dtype=np.uint32)
        for i, h in enumerate(_hash_constants(8, _INIT_B, _MULT_B)):
            value = (pool[i % _POOL] ^ h) * (h * _MULT_B)
            out[:, i] = value ^ (value >> _SHIFT)
    return out.view("<u8")


def batched_streams(entropy: list[int], children: tuple[int, ...]) -> list[list]:
    """``[[episode_streams(e)[c] for e in entropy] for c in children]``, computed in bulk.

    Args:
        entropy: Episode entropies, each in ``[0, 2^63)``.
        children: Which of the three streams (0: x0, 1: w, 2: v) to build.
    """
    e = np.asarray(entropy, dtype=np.uint64)
    out = []
    for c in children:
        words = _pcg64_words(e, c)
        out.append([np.random.Generator(np.random.PCG64(_Words(w))) for w in words])
    return out


@functools.cache
def batched_streams_match() -> bool:
    """Whether ``batched_streams`` reproduces ``episode_streams`` on this NumPy (checked once)."""
    from lqbench.envs.linear_env import episode_streams

    entropy = [0, 1, 2**32 - 1, 2**32, 123456789012345678, 2**63 - 2]
    fast = batched_streams(entropy, (0, 1, 2))
    for i, e in enumerate(entropy):
        for c, ref in enumerate(episode_streams(e)):
            if not np.array_equal(fast[c][i].standard_normal(8), ref.standard_normal(8)):
                return False
    return True
