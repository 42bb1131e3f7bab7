"""The team's plan library: the PNML plans of `deliberation/plans/`, each serving the roles
that play it."""

from __future__ import annotations

from pathlib import Path

from spqr.core.errors import ConfigError
from spqr.deliberation.pnp import PNPError, load
from spqr.deliberation.pnp.library import PlanLibrary

PLANS_DIR = Path(__file__).parent.parent / "plans"

# role -> plan: the defender plays the supporter's plan in its own half
ROLE_PLANS = {"goalkeeper": "goalkeeper", "striker": "striker", "defender": "supporter",
              "supporter": "supporter"}


def soccer_library(folder: str | Path = PLANS_DIR) -> PlanLibrary:
    """Every role's plan from `folder`; ConfigError naming the file that is missing or bad."""
    folder = Path(folder)
    library = PlanLibrary()
    for plan in dict.fromkeys(ROLE_PLANS.values()):
        path = folder / f"{plan}.pnml"
        try:
            net = load(path)
        except (PNPError, OSError) as err:
            raise ConfigError(f"{path}: cannot load the {plan} plan: {err}") from None
        library.add(net, goals=[role for role, p in ROLE_PLANS.items() if p == plan])
    return library
