# SPDX-License-Identifier: BSD-3-Clause
"""mrs: self-reconfigurable modular robots, checked.

Designs (cells as numpy (n, 3) integer arrays), the catalogue, embedding with checked witnesses, labelled
sliding-cube planning with checked plans, the independent checkers, RUN clustering, the sensing decisions and
campaigns, over the same C++ library as the `mrs` tool. Bad input raises mrs.InputError, a ValueError whose
message is the tool's. Long calls release the GIL and stop on Ctrl-C. See docs/python.md.
"""

from ._mrs import (  # noqa: F401
    Check,
    ClusterResult,
    Design,
    EmbedResult,
    FewerPlanResult,
    InputError,
    PlanCheck,
    PlanResult,
    __version__,
    check_embedding,
    check_plan,
    cluster,
    decide,
    embed,
    generate,
    kinds,
    plan,
    random_contraction,
    sweep,
)

__all__ = [
    "Check", "ClusterResult", "Design", "EmbedResult", "FewerPlanResult", "InputError", "PlanCheck", "PlanResult",
    "check_embedding", "check_plan", "cluster", "decide", "embed", "generate", "kinds", "plan", "random_contraction",
    "sweep",
]
