"""The field model: the 2005 four-legged field and the ERS-7, numbers from shared/FIELD.md."""

from spqr.field.geometry import Point, Pose2D, Rect, Segment, normalize_angle, normalized_angles
from spqr.field.model import FIELD, Beacon, Color, Field, FieldLine, Goal
from spqr.field.robot import ERS7, ROBOT, CameraPose, JointLimit, camera_transform

__all__ = [
    "ERS7", "FIELD", "ROBOT", "Beacon", "CameraPose", "Color", "Field", "FieldLine", "Goal",
    "JointLimit", "Point", "Pose2D", "Rect", "Segment", "camera_transform", "normalize_angle",
    "normalized_angles",
]
