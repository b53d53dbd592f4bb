"""Reusable furniture parts: carcasses, hinged doors / lids / flaps, drawers and handles.

Each builder appends collision pieces and visual meshes to a `LinkSpec` and returns the
specs (joint, part, handle) that the metadata needs. Geometry is described in small local
frames (a door's hinge frame D, a handle's frame H) and mapped to O by `LocalFrame`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from aograsp_drake.objects import geometry as geo
from aograsp_drake.objects.spec import HandleSpec, JointSpec, LinkSpec, PartSpec

METAL_DENSITY = 2700.0  # Aluminium / hollow steel handles.
PLASTIC_DENSITY = 1100.0


@dataclass
class LocalFrame:
    """A frame F given by R_OF, p_OF; helpers add geometry given in F coordinates to a link."""

    R: np.ndarray
    p: np.ndarray

    def point(self, p_F) -> np.ndarray:
        return self.p + self.R @ np.asarray(p_F, float)

    def vector(self, v_F) -> np.ndarray:
        return self.R @ np.asarray(v_F, float)

    def box(self, link: LinkSpec, lo_F, hi_F, rgba=None, density=500.0, tag="body", collide=True):
        lo_F, hi_F = np.minimum(lo_F, hi_F), np.maximum(lo_F, hi_F)
        center = self.point((lo_F + hi_F) / 2)
        size_F = hi_F - lo_F
        if np.allclose(np.abs(self.R), np.round(np.abs(self.R))):
            # Axis-permuting frame: write an axis-aligned box (zero rpy in the file).
            size = np.abs(np.round(self.R)) @ size_F
            return link.add_box(center, size, rgba, density, tag, collide=collide)
        return link.add_box(center, size_F, rgba, density, tag, R=self.R, collide=collide)

    def cylinder(
        self, link: LinkSpec, center_F, radius, length, axis_F, rgba=None, density=500.0, tag="body"
    ):
        return link.add_cylinder(
            self.point(center_F), radius, length, self.vector(axis_F), rgba, density, tag
        )

    def transform_mesh(self, mesh):
        mesh = mesh.copy()
        mesh.apply_transform(geo.homogeneous(self.R, self.p))
        return mesh


# ----------------------------------------------------------------------------------------
# Carcasses
# ----------------------------------------------------------------------------------------
def add_shell(link: LinkSpec, lo, hi, wall, rgba, density=600.0, open_faces=("+x",), back_wall=None):
    """A hollow box between corners lo and hi with walls of thickness `wall` inside them.

    `open_faces` lists the faces left open ("+x" front, "+z" top, ...). Sides run the full
    height, top and bottom fit between the sides, the back fits between all of them.
    """
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    back_wall = wall if back_wall is None else back_wall
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    front = x1 if "+x" in open_faces else x1 - wall
    if "-y" not in open_faces:
        link.add_box_between([x0, y0, z0], [x1, y0 + wall, z1], rgba, density)
    if "+y" not in open_faces:
        link.add_box_between([x0, y1 - wall, z0], [x1, y1, z1], rgba, density)
    if "-z" not in open_faces:
        link.add_box_between([x0, y0 + wall, z0], [x1, y1 - wall, z0 + wall], rgba, density)
    if "+z" not in open_faces:
        link.add_box_between([x0, y0 + wall, z1 - wall], [x1, y1 - wall, z1], rgba, density)
    zb = z0 if "-z" in open_faces else z0 + wall
    zt = z1 if "+z" in open_faces else z1 - wall
    if "-x" not in open_faces:
        link.add_box_between([x0, y0 + wall, zb], [x0 + back_wall, y1 - wall, zt], rgba, density)
    if "+x" not in open_faces:
        link.add_box_between([front, y0 + wall, zb], [x1, y1 - wall, zt], rgba, density)


# ----------------------------------------------------------------------------------------
# Handles
# ----------------------------------------------------------------------------------------
@dataclass
class HandleDesign:
    """A handle style and its dimensions (metres). Unused fields are ignored by a style."""

    type: str  # bar | bar_square | lshaped | knob | recessed | hold_smooth | hold_textured | tab | wheel
    length: float = 0.15  # along the grip axis
    radius: float = 0.006  # bar radius / half thickness
    clearance: float = 0.03  # free space behind the grip (wrap) or protrusion (pinch)
    width: float = 0.02  # l-shaped arm width, recess width, hold / tab width
    standoff_radius: float = 0.005
    head_radius: float = 0.016  # knob / wheel spoke length
    rgba: tuple = (0.75, 0.75, 0.76, 1.0)
    seed: int = 0  # shape noise of holds
    extra: dict = field(default_factory=dict)


def add_handle(link: LinkSpec, design: HandleDesign, p_surface_O, normal_O, axis_O) -> HandleSpec:
    """Adds a protruding handle whose base sits on the surface point `p_surface_O`.

    Handle frame H: x_H = outward surface normal, y_H = grip axis, z_H = x_H × y_H.
    """
    H = LocalFrame(geo.rotation_from_axes(normal_O, axis_O), np.asarray(p_surface_O, float))
    builder = _HANDLE_BUILDERS[design.type]
    center_H, length, width, depth, clearance, style = builder(link, H, design)
    return HandleSpec(
        type=design.type,
        link=link.name,
        center=H.point(center_H),
        normal=geo.unit(normal_O),
        grasp_axis=geo.unit(axis_O),
        length=float(length),
        width=float(width),
        depth=float(depth),
        clearance=float(clearance),
        grip_style=style,
    )


def _bar(link, H, d):
    c, r, L = d.clearance, d.radius, d.length
    inset = d.extra.get("standoff_inset", min(0.02, L / 6))
    for y in (-(L / 2 - inset), L / 2 - inset):
        H.cylinder(
            link, [(c + r) / 2, y, 0], d.standoff_radius, c + r, [1, 0, 0], d.rgba, METAL_DENSITY, "handle"
        )
    if d.type == "bar_square":
        H.box(link, [c, -L / 2, -r], [c + 2 * r, L / 2, r], d.rgba, METAL_DENSITY, "grip")
    else:
        H.cylinder(link, [c + r, 0, 0], r, L, [0, 1, 0], d.rgba, METAL_DENSITY, "grip")
    return [c + r, 0, 0], L, 2 * r, c + 2 * r, c, "wrap"


def _lshaped(link, H, d):
    """A lever: one post from the surface, then an arm along +y_H at the clearance."""
    c, L, post, thick, w = d.clearance, d.length, 0.016, 2 * d.radius, d.width
    y0 = -L / 2
    H.box(link, [0, y0, -post / 2], [c, y0 + post, post / 2], d.rgba, METAL_DENSITY, "handle")
    H.box(link, [c, y0, -w / 2], [c + thick, L / 2, w / 2], d.rgba, METAL_DENSITY, "grip")
    free_centre = (y0 + post + L / 2) / 2
    return [c + thick / 2, free_centre, 0], L - post, w, c + thick, c, "wrap"


def _knob(link, H, d):
    c, rh, th = d.clearance, d.head_radius, 2 * d.radius
    H.cylinder(
        link, [c / 2 + 0.002, 0, 0], d.standoff_radius, c + 0.004, [1, 0, 0], d.rgba, METAL_DENSITY, "handle"
    )
    head = H.transform_mesh(geo.mushroom_knob_mesh(d.standoff_radius, c, rh, th))
    link.add_convex(head, d.rgba, METAL_DENSITY, "grip")
    return [c + th / 2, 0, 0], 2 * rh, 2 * rh, c + th, c, "wrap"


def _hold(link, H, d):
    """A climbing hold: an irregular convex blob that flares outward (an undercut)."""
    rng = np.random.default_rng(d.seed)
    footprint = (d.length / 2 / 1.25, d.width / 2 / 1.25)
    visual, hull = geo.climbing_hold_mesh(
        rng, footprint, d.clearance, flare=0.25, textured=d.type == "hold_textured"
    )
    link.add_convex(
        H.transform_mesh(hull), d.rgba, PLASTIC_DENSITY, "grip", visual_mesh_O=H.transform_mesh(visual)
    )
    extent = hull.bounds
    centre = (extent[0] + extent[1]) / 2
    return (
        centre,
        extent[1][1] - extent[0][1],
        extent[1][2] - extent[0][2],
        extent[1][0],
        extent[1][0],
        "pinch",
    )


def _tab(link, H, d):
    """A flat tab sticking out of an edge (box lids): pinched on its two faces."""
    c, L, th = d.clearance, d.length, 2 * d.radius
    H.box(link, [0, -L / 2, -th / 2], [c, L / 2, th / 2], d.rgba, PLASTIC_DENSITY, "grip")
    return [c / 2, 0, 0], L, th, c, c, "pinch"


def _wheel(link, H, d):
    """A safe's spoke wheel: short hub, three spokes with ball ends (a hard handle)."""
    c, spoke = d.clearance, d.head_radius
    H.cylinder(link, [c / 2, 0, 0], 0.014, c, [1, 0, 0], d.rgba, METAL_DENSITY, "handle")
    for k in range(3):
        angle = 2 * np.pi * k / 3 + np.pi / 2
        direction = np.array([0, np.cos(angle), np.sin(angle)])
        H.cylinder(
            link,
            [c + d.radius, *(direction[1:] * spoke / 2)],
            d.radius,
            spoke,
            direction,
            d.rgba,
            METAL_DENSITY,
            "grip",
        )
        # Ball ends as deep as the spokes' backs, so the clearance is the same everywhere.
        link.add_sphere(
            H.point([c + 1.6 * d.radius, *(direction[1:] * spoke)]),
            1.6 * d.radius,
            d.rgba,
            METAL_DENSITY,
            "grip",
        )
    return [c + d.radius, 0, spoke / 2], 2 * d.radius, 2 * d.radius, c + 3.2 * d.radius, c, "wrap"


_HANDLE_BUILDERS = {
    "bar": _bar,
    "bar_square": _bar,
    "lshaped": _lshaped,
    "knob": _knob,
    "hold_smooth": _hold,
    "hold_textured": _hold,
    "tab": _tab,
    "wheel": _wheel,
}
HANDLE_TYPES = tuple(_HANDLE_BUILDERS) + ("recessed",)


# ----------------------------------------------------------------------------------------
# Panels (door leaves, drawer fronts, lids), optionally with a recessed bar pull
# ----------------------------------------------------------------------------------------
def add_panel(
    link: LinkSpec, F: LocalFrame, lo_F, hi_F, rgba, density, recess=None, recess_rgba=(0.2, 0.2, 0.2, 1.0)
):
    """A panel box in frame F whose front face is at x_F = hi_F[0] (normal +x_F).

    `recess` = (centre_yz, size_yz, depth, bar_radius, bar_axis) cuts a pocket of `depth`
    into the front face, bridged by a flush bar along `bar_axis` ("y" or "z"); a pocket
    deeper than the panel gets a cup behind it. The panel is tiled by boxes around the
    pocket, so collision and visual stay exact and convex. Returns the recessed HandleSpec
    data (centre_F, clearance) or None.
    """
    lo_F, hi_F = np.asarray(lo_F, float), np.asarray(hi_F, float)
    if recess is None:
        F.box(link, lo_F, hi_F, rgba, density)
        return None
    (cy, cz), (sy, sz), depth, bar_r, bar_axis = recess
    y0, y1, z0, z1 = cy - sy / 2, cy + sy / 2, cz - sz / 2, cz + sz / 2
    x_back, x_front = lo_F[0], hi_F[0]
    # Four tiles around the pocket.
    F.box(link, [x_back, lo_F[1], lo_F[2]], [x_front, y0, hi_F[2]], rgba, density)
    F.box(link, [x_back, y1, lo_F[2]], [x_front, hi_F[1], hi_F[2]], rgba, density)
    F.box(link, [x_back, y0, lo_F[2]], [x_front, y1, z0], rgba, density)
    F.box(link, [x_back, y0, z1], [x_front, y1, hi_F[2]], rgba, density)
    x_pocket = x_front - depth
    wall = 0.004
    if x_pocket > x_back:
        F.box(link, [x_back, y0, z0], [x_pocket, y1, z1], recess_rgba, density)
    else:  # A cup behind the panel.
        F.box(
            link,
            [x_pocket - wall, y0 - wall, z0 - wall],
            [x_pocket, y1 + wall, z1 + wall],
            recess_rgba,
            density,
        )
        for lo, hi in [
            ([x_pocket, y0 - wall, z0 - wall], [x_back, y0, z1 + wall]),
            ([x_pocket, y1, z0 - wall], [x_back, y1 + wall, z1 + wall]),
            ([x_pocket, y0, z0 - wall], [x_back, y1, z0]),
            ([x_pocket, y0, z1], [x_back, y1, z1 + wall]),
        ]:
            F.box(link, lo, hi, recess_rgba, density)
    bar_x = x_front - bar_r - 0.002
    if bar_axis == "y":
        F.cylinder(link, [bar_x, cy, cz], bar_r, sy, [0, 1, 0], recess_rgba, METAL_DENSITY, "grip")
    else:
        F.cylinder(link, [bar_x, cy, cz], bar_r, sz, [0, 0, 1], recess_rgba, METAL_DENSITY, "grip")
    clearance = (bar_x - bar_r) - x_pocket
    return np.array([bar_x, cy, cz]), clearance


def recessed_handle_spec(
    link: LinkSpec, F: LocalFrame, centre_F, clearance, design, bar_axis_F, pocket_size_F
):
    length, width = pocket_size_F
    return HandleSpec(
        type="recessed",
        link=link.name,
        center=F.point(centre_F),
        normal=F.vector([1, 0, 0]),
        grasp_axis=geo.unit(F.vector(bar_axis_F)),
        length=float(length),
        width=float(width),
        depth=-float(clearance + 2 * design.radius),
        clearance=float(clearance),
        grip_style="wrap",
    )


# ----------------------------------------------------------------------------------------
# Hinged parts (doors, lids, flaps) and drawers
# ----------------------------------------------------------------------------------------
@dataclass
class HingedPanel:
    """A leaf hinged at one edge. Frame D: origin on the hinge line (mid-way along it),
    x_D = outward normal n, y_D = e (hinge → free edge), z_D = n × e. The leaf spans
    x_D ∈ [-pivot_depth, thickness - pivot_depth], y_D ∈ [0, length], |z_D| ≤ width/2:
    pivot_depth = 0 puts the hinge line on the back face (overlay doors), = thickness on the
    front face (inset doors, which then clear their frame when they swing).
    """

    name: str
    kind: str  # door | lid | flap | pedal
    pivot: np.ndarray
    normal: np.ndarray
    to_free_edge: np.ndarray
    length: float
    width: float
    thickness: float
    upper: float
    damping: float
    rgba: tuple
    density: float
    handle: HandleDesign | None = None
    handle_at: tuple = (None, 0.0)  # (distance from hinge along e, offset along z_D)
    handle_axis: str = "z"  # grip axis in D: "z" (parallel to the hinge) or "y"
    handle_face: str = "front"  # "front" (normal n) or "edge" (the free edge, normal e)
    shape: str = "box"  # "box" | "disc" (round lids: a disc of diameter `length`)
    pivot_depth: float = 0.0
    parent: str = "base"
    decorate: object = None  # callable(link, D, leaf) adding windows, trims


def add_hinged_panel(links, joints, parts, leaf: HingedPanel) -> PartSpec:
    n, e = geo.unit(leaf.normal), geo.unit(leaf.to_free_edge)
    D = LocalFrame(geo.rotation_from_axes(n, e), np.asarray(leaf.pivot, float))
    link = LinkSpec(leaf.name)
    t, L, W = leaf.thickness, leaf.length, leaf.width
    x0, x1 = -leaf.pivot_depth, t - leaf.pivot_depth
    handles = []
    along, across = leaf.handle_at
    along = L - 0.06 if along is None else along
    recess = None
    h = leaf.handle
    if h is not None and h.type == "recessed":
        size = (h.length, h.width) if leaf.handle_axis == "y" else (h.width, h.length)
        recess = ((along, across), size, h.clearance + 2 * h.radius + 0.002, h.radius, leaf.handle_axis)
    if leaf.shape == "disc":
        D.cylinder(link, [(x0 + x1) / 2, L / 2, 0], L / 2, t, [1, 0, 0], leaf.rgba, leaf.density)
        result = None
    else:
        result = add_panel(link, D, [x0, 0, -W / 2], [x1, L, W / 2], leaf.rgba, leaf.density, recess)
    axis_D = [0, 1, 0] if leaf.handle_axis == "y" else [0, 0, 1]
    if result is not None:
        centre_F, clearance = result
        handles.append(recessed_handle_spec(link, D, centre_F, clearance, h, axis_D, (h.length, h.width)))
    elif h is not None and leaf.handle_face == "edge":
        handles.append(add_handle(link, h, D.point([(x0 + x1) / 2, L, across]), e, D.vector([0, 0, 1])))
    elif h is not None:
        handles.append(add_handle(link, h, D.point([x1, along, across]), n, D.vector(axis_D)))
    if leaf.decorate is not None:
        leaf.decorate(link, D, leaf)
    links.append(link)
    joint = JointSpec(
        name=f"{leaf.name}_hinge",
        type="revolute",
        parent=leaf.parent,
        child=leaf.name,
        origin=D.p.copy(),
        axis=np.cross(e, n),
        upper=leaf.upper,
        damping=leaf.damping,
    )
    joints.append(joint)
    hold_closed_against_gravity(link, joint)
    part = PartSpec(link=leaf.name, joint=joint.name, kind=leaf.kind, handles=handles)
    parts.append(part)
    return part


def add_drawer(
    links,
    joints,
    parts,
    name,
    opening,
    front_rect,
    x_front,
    box_depth,
    front_thickness,
    gap,
    clearance,
    wall,
    rgba,
    box_rgba,
    density,
    handle,
    upper,
    damping,
    handle_axis="y",
    parent="base",
):
    """A drawer: a front panel plus an open-top box sliding along +x out of `opening`.

    opening = (y0, y1, z0, z1) of the carcass hole on the front plane x = x_front;
    front_rect = (y0, y1, z0, z1) of the drawer front (already shrunk by the gaps).
    """
    y0, y1, z0, z1 = opening
    link = LinkSpec(name)
    F = LocalFrame(np.eye(3), np.zeros(3))
    fy0, fy1, fz0, fz1 = front_rect
    xf0, xf1 = x_front + gap, x_front + gap + front_thickness
    cy, cz = (fy0 + fy1) / 2, (fz0 + fz1) / 2
    handles = []
    recess = None
    axis = [0, 1, 0] if handle_axis == "y" else [0, 0, 1]
    if handle is not None and handle.type == "recessed":
        size = (handle.length, handle.width) if handle_axis == "y" else (handle.width, handle.length)
        recess = ((cy, cz), size, handle.clearance + 2 * handle.radius + 0.002, handle.radius, handle_axis)
    result = add_panel(link, F, [xf0, fy0, fz0], [xf1, fy1, fz1], rgba, density, recess)
    if result is not None:
        centre, clr = result
        handles.append(
            recessed_handle_spec(link, F, centre, clr, handle, axis, (handle.length, handle.width))
        )
    elif handle is not None:
        handles.append(add_handle(link, handle, [xf1, cy, cz], [1, 0, 0], axis))
    # The box inside the opening, with side clearance; its sides stop below the top.
    bx0, bx1 = x_front - box_depth, xf0
    by0, by1 = y0 + clearance, y1 - clearance
    bz0, bz1 = z0 + clearance, z1 - max(clearance, 0.15 * (z1 - z0))
    link.add_box_between([bx0, by0, bz0], [bx1, by1, bz0 + wall], box_rgba, density)
    link.add_box_between([bx0, by0, bz0 + wall], [bx1, by0 + wall, bz1], box_rgba, density)
    link.add_box_between([bx0, by1 - wall, bz0 + wall], [bx1, by1, bz1], box_rgba, density)
    link.add_box_between([bx0, by0 + wall, bz0 + wall], [bx0 + wall, by1 - wall, bz1], box_rgba, density)
    links.append(link)
    joint = JointSpec(
        name=f"{name}_slide",
        type="prismatic",
        parent=parent,
        child=name,
        origin=np.array([x_front, cy, cz]),
        axis=np.array([1.0, 0, 0]),
        upper=upper,
        damping=damping,
    )
    joints.append(joint)
    part = PartSpec(link=name, joint=joint.name, kind="drawer", handles=handles)
    parts.append(part)
    return part


def rotate_about_axis(v, axis, angles):
    """v rotated by each angle about the unit `axis` (Rodrigues), shape (len(angles), 3)."""
    angles = np.asarray(angles, float)[:, None]
    k = geo.unit(axis)
    return (
        v * np.cos(angles)
        + np.cross(k, v) * np.sin(angles)
        + np.outer(1 - np.cos(angles[:, 0]), k) * np.dot(k, v)
    )


def gravity_torque(link: LinkSpec, joint: JointSpec, angles, g=9.81) -> np.ndarray:
    """Gravity torque about the joint axis (positive = opening) at each joint angle."""
    mass, p_Ocm, _ = link.mass_properties()
    r = rotate_about_axis(p_Ocm - joint.origin, joint.axis, angles)
    force = np.array([0.0, 0.0, -mass * g])
    return np.cross(r, force) @ geo.unit(joint.axis)


def hold_closed_against_gravity(link: LinkSpec, joint: JointSpec, preload=1.5):
    """Gives a revolute joint that gravity would open (bottom-hinged doors, pedals) a torsion
    spring, like the counterbalance springs of real dishwashers and ovens.

    The spring presses the part into its closed stop with `preload` N·m beyond gravity and
    balances about 70% of the largest gravity torque over the range, so the part stays shut,
    opens with a 10–40 N pull at the handle, and settles open without slamming.
    """
    angles = np.linspace(0.0, joint.upper, 64)
    tau = gravity_torque(link, joint, angles)
    if tau[0] <= 0.0:
        return  # Gravity already holds it shut.
    stiffness = max(0.7 * tau.max() / max(joint.upper, np.pi / 2), 0.2)
    joint.spring_stiffness = float(round(stiffness, 4))
    joint.spring_reference = float(round(-(tau[0] + preload) / joint.spring_stiffness, 4))
