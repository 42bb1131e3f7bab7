"""Column layout of the world's state arrays, shared by the Python world and the numba kernel.

Robots are rows of one float64 array so that the physics kernel runs without Python objects.
"""

from __future__ import annotations

# robot columns: pose (global), actual and commanded velocities (robot frame)
X, Y, TH, VX, VY, VW, CVX, CVY, CVW = range(9)
# posture code (POSTURE_*), seconds left in the current static action, seconds elapsed in it
POSTURE, TIMER, ELAPSED = 9, 10, 11
# gait limits of the active walk
MAX_FWD, MAX_BWD, MAX_SIDE, MAX_TURN, ACC, ACC_TURN = 12, 13, 14, 15, 16, 17
# active kick: contact time, ball window (robot frame), exit speed and direction (pre-sampled)
K_CONTACT, K_XMIN, K_XMAX, K_YMIN, K_YMAX, K_SPEED, K_DIR, K_DONE = range(18, 26)
TEAM, = (26,)  # 0 red, 1 blue
ROBOT_COLUMNS = 27

POSTURE_STANDING, POSTURE_WALKING, POSTURE_KICKING, POSTURE_BLOCKING = 0, 1, 2, 3
POSTURE_FALLEN, POSTURE_PENALIZED = 4, 5

# ball: position and velocity (global)
BX, BY, BVX, BVY = range(4)
BALL_COLUMNS = 4

# physics constants passed to the kernel as one array
(P_DT, P_HALF_LENGTH, P_RADIUS, P_BLOCK_HALF, P_BALL_R, P_BALL_DECEL, P_BALL_REST_ROBOT,
 P_BALL_REST_GOAL, P_BALL_MAX, P_CARPET_X, P_CARPET_Y, P_GOAL_X, P_GOAL_HALF, P_GOAL_DEPTH,
 P_POST_R) = range(15)
PARAM_COUNT = 15

# per-step event counters returned by the kernel
E_GOAL, E_LAST_TOUCH = 0, 1
EVENT_COUNT = 2
