"""Deliberation: choosing and executing plans. `pnp` is the standalone Petri Net Plans library."""
