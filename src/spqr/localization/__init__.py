"""Monte Carlo localization with sensor resetting (seed report §4), in the team frame.

`MonteCarloFilter` is the filter (parameters in, data through methods); the `monte_carlo`
module (`spqr.localization.module`) runs it in the robot stack and provides `RobotPose` and
`ParticleCloud`.
"""

from spqr.localization.filter import Correction, MonteCarloFilter
from spqr.localization.params import MclParams

__all__ = ["Correction", "MclParams", "MonteCarloFilter"]
