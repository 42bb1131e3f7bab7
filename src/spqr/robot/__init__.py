"""The agent: wires modules from a config and runs cognition each camera frame."""
