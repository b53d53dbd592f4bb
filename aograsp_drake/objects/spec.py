"""The in-memory description of a generated articulated object (`ObjectSpec`).

Every pose is expressed in the object frame O with all joints at their closed position
(q = 0). Each link's frame coincides with O in that configuration, which keeps the SDFormat
writer trivial (link pose = identity, geometry poses = their poses in O).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
import trimesh

from aograsp_drake.objects import geometry as geo

# Coulomb friction coefficients (static, dynamic) by surface kind.
FRICTION = {
    "body": (0.6, 0.5),
    "handle": (0.8, 0.7),
}


@dataclass
class Collision:
    """One collision piece: a primitive or a convex mesh (declared convex in the SDFormat)."""

    shape: str  # "box" | "cylinder" | "sphere" | "convex"
    R_OP: np.ndarray
    p_OP: np.ndarray
    size: tuple = ()  # box (lx, ly, lz); cylinder (radius, length along local z); sphere (r,)
    mesh_O: trimesh.Trimesh | None = None  # convex only; vertices in O
    density: float = 500.0
    tag: str = "body"  # "body" | "handle" | "grip" (the part of a handle that is gripped)

    def mesh(self) -> trimesh.Trimesh:
        """This piece as a triangle mesh in O (for mass properties, ray casts, visuals)."""
        if self.shape == "box":
            return geo.box_mesh(self.size, self.R_OP, self.p_OP)
        if self.shape == "cylinder":
            return geo.cylinder_mesh(self.size[0], self.size[1], self.R_OP, self.p_OP)
        if self.shape == "sphere":
            return geo.sphere_mesh(self.size[0], self.p_OP)
        return self.mesh_O

    def mass_properties(self):
        """(mass, p_OScm, I_Scm_O) with the inertia about the piece's own centre of mass."""
        if self.shape == "box":
            lx, ly, lz = self.size
            m = self.density * lx * ly * lz
            I_local = m / 12.0 * np.diag([ly**2 + lz**2, lx**2 + lz**2, lx**2 + ly**2])
        elif self.shape == "cylinder":
            r, length = self.size
            m = self.density * np.pi * r**2 * length
            i_xx = m * (3 * r**2 + length**2) / 12.0
            I_local = np.diag([i_xx, i_xx, m * r**2 / 2.0])
        elif self.shape == "sphere":
            r = self.size[0]
            m = self.density * 4.0 / 3.0 * np.pi * r**3
            I_local = np.eye(3) * 0.4 * m * r**2
        else:
            mesh = self.mesh_O.copy()
            mesh.density = self.density
            return mesh.mass, np.asarray(mesh.center_mass), np.asarray(mesh.moment_inertia)
        R = self.R_OP
        return m, np.asarray(self.p_OP, float), R @ I_local @ R.T


@dataclass
class Visual:
    mesh_O: trimesh.Trimesh
    rgba: tuple


@dataclass
class LinkSpec:
    name: str
    collisions: list[Collision] = field(default_factory=list)
    visuals: list[Visual] = field(default_factory=list)

    # --- building helpers: `visual=True` adds the same primitive as a visual mesh. ---
    def add_box(self, center, size, rgba=None, density=500.0, tag="body", R=np.eye(3), collide=True):
        center, size = np.asarray(center, float), np.asarray(size, float)
        piece = Collision("box", np.asarray(R, float), center, tuple(size), density=density, tag=tag)
        if collide:
            self.collisions.append(piece)
        if rgba is not None:
            self.visuals.append(Visual(piece.mesh(), rgba))
        return piece

    def add_box_between(self, lo, hi, rgba=None, density=500.0, tag="body", collide=True):
        """Axis-aligned box from corner `lo` to corner `hi` (in O)."""
        lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)
        return self.add_box((lo + hi) / 2, hi - lo, rgba, density, tag, collide=collide)

    def add_cylinder(self, center, radius, length, axis, rgba=None, density=500.0, tag="body", collide=True):
        piece = Collision(
            "cylinder",
            geo.rotation_z_to(axis),
            np.asarray(center, float),
            (float(radius), float(length)),
            density=density,
            tag=tag,
        )
        if collide:
            self.collisions.append(piece)
        if rgba is not None:
            self.visuals.append(Visual(piece.mesh(), rgba))
        return piece

    def add_sphere(self, center, radius, rgba=None, density=500.0, tag="body"):
        piece = Collision(
            "sphere", np.eye(3), np.asarray(center, float), (float(radius),), density=density, tag=tag
        )
        self.collisions.append(piece)
        if rgba is not None:
            self.visuals.append(Visual(piece.mesh(), rgba))
        return piece

    def add_convex(self, mesh_O, rgba=None, density=500.0, tag="body", visual_mesh_O=None):
        hull = trimesh.convex.convex_hull(mesh_O.vertices)
        piece = Collision("convex", np.eye(3), np.zeros(3), (), mesh_O=hull, density=density, tag=tag)
        self.collisions.append(piece)
        if rgba is not None:
            self.visuals.append(Visual(visual_mesh_O if visual_mesh_O is not None else hull, rgba))
        return piece

    def add_visual(self, mesh_O, rgba):
        self.visuals.append(Visual(mesh_O, rgba))

    def mass_properties(self):
        """(mass, p_OLcm, I_Lcm_O) summed over collision pieces (parallel-axis theorem)."""
        props = [c.mass_properties() for c in self.collisions]
        masses = np.array([m for m, _, _ in props])
        centres = np.array([p for _, p, _ in props])
        total = masses.sum()
        com = masses @ centres / total
        inertia = np.zeros((3, 3))
        for m, p, I in props:
            d = p - com
            inertia += I + m * (np.dot(d, d) * np.eye(3) - np.outer(d, d))
        return float(total), com, inertia


@dataclass
class JointSpec:
    name: str
    type: str  # "revolute" | "prismatic"
    parent: str
    child: str
    origin: np.ndarray  # p_OJ: a point on the axis, in O, closed configuration
    axis: np.ndarray  # unit, in O; positive q opens
    upper: float  # open limit (rad or m); the closed limit is always 0
    damping: float
    spring_stiffness: float = 0.0  # N·m/rad (revolute only): holds bottom-hinged doors shut
    spring_reference: float = 0.0  # rad; negative = preloaded toward closed


@dataclass
class HandleSpec:
    """Where a part is meant to be gripped. Frame H: x_H = normal, y_H = grasp_axis."""

    type: str  # bar | lshaped | knob | recessed | hold_smooth | hold_textured | tab | wheel
    link: str
    center: np.ndarray  # p_OH: grip centre (closed configuration)
    normal: np.ndarray  # outward normal of the surface the handle sits on
    grasp_axis: np.ndarray  # long axis of the grip (fingers close across it)
    length: float  # extent along grasp_axis
    width: float  # extent across (along normal × grasp_axis)
    depth: float  # protrusion of the whole handle from the surface (negative: recessed)
    clearance: float  # free depth behind the grip (bar-like) or grip depth (pinch-like)
    grip_style: str  # "wrap" (fingers pass behind the grip) | "pinch" (fingers pinch its sides)


@dataclass
class PartSpec:
    """A movable part: its link, its joint, what it is and its handles."""

    link: str
    joint: str
    kind: str  # door | drawer | lid | flap | pedal
    handles: list[HandleSpec] = field(default_factory=list)


@dataclass
class ObjectSpec:
    name: str
    category: str
    seed: int | None
    params: dict
    links: list[LinkSpec]
    joints: list[JointSpec]
    parts: list[PartSpec]

    def link(self, name) -> LinkSpec:
        return next(link for link in self.links if link.name == name)

    def joint(self, name) -> JointSpec:
        return next(j for j in self.joints if j.name == name)

    @property
    def handles(self) -> list[HandleSpec]:
        return [h for part in self.parts for h in part.handles]

    def bounding_box(self) -> np.ndarray:
        """[[xmin, ymin, zmin], [xmax, ymax, zmax]] of all visual geometry, closed, in O."""
        vertices = np.vstack([v.mesh_O.vertices for link in self.links for v in link.visuals])
        return np.array([vertices.min(axis=0), vertices.max(axis=0)])

    def replace(self, **changes) -> ObjectSpec:
        return dataclasses.replace(self, **changes)
