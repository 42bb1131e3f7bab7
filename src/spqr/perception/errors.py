"""Errors of perception: bad images, bad colour tables, bad datasets; messages name the input."""

import numpy as np

from spqr.core.errors import SpqrError


class PerceptionError(SpqrError):
    """A perception input is unusable (wrong shape or dtype, an empty or corrupt table)."""


def check_yuv(yuv: object, where: str = "image") -> None:
    """A camera image must be H x W x 3 uint8 (YUV)."""
    if not isinstance(yuv, np.ndarray):
        raise PerceptionError(f"{where}: expected a numpy array, got {type(yuv).__name__}")
    if yuv.ndim != 3 or yuv.shape[2] != 3 or yuv.shape[0] == 0 or yuv.shape[1] == 0:
        raise PerceptionError(f"{where}: expected an H x W x 3 YUV image, got shape {yuv.shape}")
    if yuv.dtype != np.uint8:
        raise PerceptionError(f"{where}: expected uint8 YUV, got dtype {yuv.dtype}")


def check_classes(classes: object, where: str = "class image") -> None:
    """A class image must be H x W uint8 (its codes are checked by the pass that reads every
    pixel anyway: `find_blobs`)."""
    if not isinstance(classes, np.ndarray):
        raise PerceptionError(f"{where}: expected a numpy array, got {type(classes).__name__}")
    if classes.ndim != 2 or classes.shape[0] == 0 or classes.shape[1] == 0:
        raise PerceptionError(f"{where}: expected an H x W class image, got shape {classes.shape}")
    if classes.dtype != np.uint8:
        raise PerceptionError(f"{where}: expected uint8 colour-class codes, got dtype {classes.dtype}")
