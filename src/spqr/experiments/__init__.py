"""Running matches: one match on one core (`match`), many through a process pool or Ray."""
