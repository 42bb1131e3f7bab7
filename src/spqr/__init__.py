"""spqr: cognitive soccer robots (SPQR, RoboCup 2005 four-legged league) and their simulator."""

__version__ = "0.1.0"
