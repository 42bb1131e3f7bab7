"""The representations the stack and the simulator exchange (B-Human's Representations/).

They sit above `core` and `field` and below `sim`, `robot` and every module, so the simulator
and the robot stack speak the same records without importing each other.
"""
