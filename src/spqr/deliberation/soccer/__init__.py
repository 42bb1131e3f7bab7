"""Soccer on Petri Net Plans: the conditions and actions the team's plans are written in, the
plan library of `deliberation/plans/`, and the `plan_behavior` module that runs them."""
