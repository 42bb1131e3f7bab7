"""The cognition schedule: 30 Hz frames on the 125 Hz (8 ms) simulator clock, exactly.

Frame k starts at tick floor(k * 25 / 6), so six frames take 25 ticks: 4,4,4,4,4,5 ticks.
"""

TICKS_PER_SECOND = 125
FRAMES_PER_SECOND = 30


def frame_tick(frame: int) -> int:
    return frame * TICKS_PER_SECOND // FRAMES_PER_SECOND


def ticks_in_frame(frame: int) -> int:
    return frame_tick(frame + 1) - frame_tick(frame)
