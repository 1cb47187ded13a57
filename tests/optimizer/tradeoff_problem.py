"""The small problem of the infill tests: the trade-off between the two objectives is in x0, the
other inputs have their optimum at 0.5 (ZDT-like), and with ``limit`` its one constraint is
x0 <= limit."""

import numpy as np
from pymoo.core.problem import Problem


class TradeOff(Problem):
    def __init__(self, limit: float | None = None, d: int = 3):
        super().__init__(n_var=d, n_obj=2, n_ieq_constr=int(limit is not None), xl=np.zeros(d), xu=np.ones(d))
        self.limit = limit

    def _evaluate(self, X, out, *args, **kwargs):
        g = 1 + np.sum((X[:, 1:] - 0.5) ** 2, axis=1)
        out["F"] = np.column_stack([g * X[:, 0], g * (1 - X[:, 0])])
        if self.limit is not None:
            out["G"] = X[:, :1] - self.limit
