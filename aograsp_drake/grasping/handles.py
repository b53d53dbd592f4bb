"""Grasp geometry from the object metadata: the grasp on a handle, a part's joint motion.

Pure numpy (4x4 homogeneous transforms), no pydrake: the floating-gripper protocol, scripted
episodes and tests all place grasps with these.
"""

import math

import numpy as np


def rotation_about_axis(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix of `angle` about the unit vector `axis` (Rodrigues)."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * K @ K


def homogeneous_transform(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    """The 4x4 pose with rotation R and translation p."""
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = R, p
    return X


def handle_grasp(handle: dict, X_OP: np.ndarray | None = None) -> np.ndarray:
    """The grasp X_OG (4x4) on a metadata handle: TCP at its centre, approach z_G = -normal,
    fingers closing across the grip (y_G = normal x grasp_axis).

    `X_OP` moves the handle with its part (`joint_motion` of an opened joint); default closed.
    """
    normal = np.asarray(handle["normal"], float)
    y_G = np.cross(normal, np.asarray(handle["grasp_axis"], float))
    z_G = -normal / np.linalg.norm(normal)
    y_G /= np.linalg.norm(y_G)
    X_OG = homogeneous_transform(
        np.column_stack([np.cross(y_G, z_G), y_G, z_G]), np.asarray(handle["center"], float)
    )
    return X_OG if X_OP is None else np.asarray(X_OP, float) @ X_OG


def joint_motion(joint: dict, q: float) -> np.ndarray:
    """The rigid motion X_OP (4x4, in O) of the part on a metadata joint moved from closed to q.

    For a part whose parent is the base; applied on the left of a closed-state pose in O.
    """
    axis = np.asarray(joint["axis"], float)
    axis = axis / np.linalg.norm(axis)
    if joint["type"] == "prismatic":
        return homogeneous_transform(np.eye(3), axis * q)
    origin = np.asarray(joint["origin"], float)
    R = rotation_about_axis(axis, q)
    return homogeneous_transform(R, origin - R @ origin)
