"""Batched arithmetic of one step, shared by the single and the vector env.

Both envs run the same code on arrays laid out ``(rows, batch)``: the single env with
``batch = 1``, the vector env with ``batch = num_envs``. Every product is accumulated with
elementwise numpy operations in a fixed order (no BLAS, no pairwise reductions), and IEEE
arithmetic rounds each elementwise operation identically whatever the batch size, so env ``i``
of a vector env computes bit for bit what a single env computes from the same state and noise.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from lqbench.envs.problem import LQProblem


def columns(M: NDArray[np.float64]) -> list[NDArray[np.float64]]:
    """The columns of M as contiguous (rows, 1) arrays, for broadcasting over a batch."""
    return [np.ascontiguousarray(M[:, j : j + 1]) for j in range(M.shape[1])]


def affine_columns(
    offset: NDArray[np.float64], cols: list[NDArray[np.float64]], z: NDArray[np.float64]
) -> NDArray[np.float64]:
    """``offset + M z`` for a batch, ``(rows, batch)``, accumulated column by column in order.

    Args:
        offset: (rows, 1) or (rows, batch).
        cols: The (rows, 1) columns of M (``columns(M)``).
        z: (len(cols), batch).
    """
    out = cols[0] * z[0]
    for j in range(1, len(cols)):
        out += cols[j] * z[j]
    out += offset
    return out


#: The attributes of ``StepKernel._views``.
_VIEWS = ("_z_rows", "_prod_rows", "_x", "_next", "_weighted")


class StepKernel:
    r"""``x+ = A x + B u + w`` and ``c = [x; u]' [[Q, N], [N', R]] [x; u]`` for a batch.

    The stacked matrix ``G = [[A, B], [Q, N], [N', R]]`` (``n + K`` rows, ``K = n + m``) is
    applied column by column: ``acc = sum_j G[:, j] z_j`` in order ``j = 0..K-1``, then
    ``c = sum_i z_i (acc_{n+i})`` in order ``i = 0..K-1``.

    Attributes:
        z: (K, batch) buffer holding ``[x; u]``; callers write ``u`` into ``z[n:]`` before
            ``step`` and read the next state from ``z[:n]`` after it.
    """

    def __init__(self, problem: LQProblem, batch: int) -> None:
        pb = problem
        self.n, self.K = pb.n, pb.n + pb.m
        G = np.block([[pb.A, pb.B], [pb.Q, pb.N], [pb.N.T, pb.R]])
        self._G = columns(G)
        self._P = columns(np.asarray(pb.terminal_weight))
        self._C = columns(np.asarray(pb.C))
        self.z = np.zeros((self.K, batch))
        self._acc = np.empty((self.n + self.K, batch))
        self._tmp = np.empty_like(self._acc)
        self._prod = np.empty((self.K, batch))
        self._cost = np.empty(batch)
        self._views()

    def _views(self) -> None:
        """Views of the buffers made once: slicing them at every step costs more than the
        arithmetic. A copy (``copy.deepcopy``, pickling) rebuilds them on its own buffers."""
        self._z_rows, self._prod_rows = list(self.z), list(self._prod)
        self._x, self._next = self.z[: self.n], self._acc[: self.n]
        self._weighted = self._acc[self.n :]

    def __getstate__(self) -> dict:
        return {k: v for k, v in self.__dict__.items() if k not in _VIEWS}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._views()

    @property
    def x(self) -> NDArray[np.float64]:
        """(n, batch) view of the state."""
        return self.z[: self.n]

    def step(self, w: NDArray[np.float64] | None) -> NDArray[np.float64]:
        """Advance ``z[:n]`` in place by one step with noise ``w`` (n, batch) or none.

        Returns:
            (batch,) stage costs on the pre-step state (a buffer, overwritten next call).
        """
        acc, tmp, G, z = self._acc, self._tmp, self._G, self._z_rows
        np.multiply(G[0], z[0], out=acc)
        for j in range(1, self.K):
            np.multiply(G[j], z[j], out=tmp)
            np.add(acc, tmp, out=acc)
        prod = self._prod_rows
        np.multiply(self.z, self._weighted, out=self._prod)
        cost = self._cost
        np.copyto(cost, prod[0])
        for i in range(1, self.K):
            np.add(cost, prod[i], out=cost)
        if w is None:
            np.copyto(self._x, self._next)
        else:
            np.add(self._next, w, out=self._x)
        return cost

    def terminal_cost(self) -> NDArray[np.float64]:
        """(batch,) ``x' P x`` with ``P`` the terminal weight (a new array)."""
        x = self.x
        Px = self._P[0] * x[0]
        for j in range(1, self.n):
            Px += self._P[j] * x[j]
        Px *= x
        out = Px[0].copy()
        for i in range(1, self.n):
            out += Px[i]
        return out

    def output(self, v: NDArray[np.float64] | None) -> NDArray[np.float64]:
        """(p, batch) ``C x + v`` (a new array); ``v`` (p, batch) or none."""
        x = self.x
        y = self._C[0] * x[0]
        for j in range(1, self.n):
            y += self._C[j] * x[j]
        if v is not None:
            y += v
        return y
