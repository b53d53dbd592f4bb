"""Procedural generators for the seven AO-Grasp categories.

Each generator draws its parameters from a `Params` stream (so any of them can be
overridden by name) and builds geometry in the object frame O: origin at the bottom-centre
of the body's footprint, z up, +x out of the front. All movable parts are closed (q = 0).
Dimensions follow real products (cabinets, appliances, bins, boxes) and their ranges.
"""

from __future__ import annotations

import numpy as np

from aograsp_drake.objects import geometry as geo
from aograsp_drake.objects.params import (
    APPLIANCE,
    CARDBOARD,
    DARK,
    GLASS,
    PAINTS,
    WOODS,
    Params,
    pick_colour,
    rgba,
    sample_handle,
)
from aograsp_drake.objects.parts import (
    HingedPanel,
    add_drawer,
    add_hinged_panel,
    add_shell,
)
from aograsp_drake.objects.spec import LinkSpec, ObjectSpec

X, Y, Z = np.eye(3)
GAP = 0.003  # Typical gap between a door and its frame or neighbour.


class Assembly:
    """Links, joints and parts of one object under construction (base link first)."""

    def __init__(self):
        self.base = LinkSpec("base")
        self.links = [self.base]
        self.joints = []
        self.parts = []

    def hinged(self, leaf: HingedPanel):
        return add_hinged_panel(self.links, self.joints, self.parts, leaf)

    def drawer(self, **kwargs):
        return add_drawer(self.links, self.joints, self.parts, **kwargs)

    def finish(self, name, category, seed, params) -> ObjectSpec:
        return ObjectSpec(
            name=name,
            category=category,
            seed=seed,
            params=params,
            links=self.links,
            joints=self.joints,
            parts=self.parts,
        )


def add_feet(link, x_half, y_half, height, radius, colour, inset=0.03):
    for sx in (-1, 1):
        for sy in (-1, 1):
            link.add_cylinder(
                [sx * (x_half - inset), sy * (y_half - inset), height / 2], radius, height, Z, colour, 800.0
            )


def glass_window(margin_along=(0.15, 0.2), margin_across=0.15, rgba=GLASS):
    """Decoration: a dark glass pane on a leaf's front face (visual only, 1 mm proud)."""

    def decorate(link, D, leaf):
        x1 = leaf.thickness - leaf.pivot_depth
        a0, a1 = margin_along[0] * leaf.length, (1 - margin_along[1]) * leaf.length
        w = (0.5 - margin_across) * leaf.width
        D.box(link, [x1, a0, -w], [x1 + 0.001, a1, w], rgba, collide=False)

    return decorate


def side_hinge(hinge, rect, x_back):
    """(pivot, to_free_edge, length, width) of a vertical-plane leaf covering
    rect = (y0, y1, z0, z1) with its back face at x = x_back, hinged on `hinge`."""
    y0, y1, z0, z1 = rect
    yc, zc = (y0 + y1) / 2, (z0 + z1) / 2
    if hinge == "right":  # The viewer's right is +y.
        return np.array([x_back, y1, zc]), -Y, y1 - y0, z1 - z0
    if hinge == "left":
        return np.array([x_back, y0, zc]), Y, y1 - y0, z1 - z0
    if hinge == "up":
        return np.array([x_back, yc, z1]), -Z, z1 - z0, y1 - y0
    if hinge == "down":
        return np.array([x_back, yc, z0]), Z, z1 - z0, y1 - y0
    raise ValueError(hinge)


def across_offset(pivot, to_free_edge, height_O):
    """The z_D offset that puts a handle at world height `height_O` on a side-hinged leaf."""
    z_D = np.cross(X, to_free_edge)
    return float((height_O - pivot[2]) * z_D[2])


# ----------------------------------------------------------------------------------------
# StorageFurniture (and the real-world cabinet / drawer)
# ----------------------------------------------------------------------------------------
FURNITURE_LAYOUTS = ["door", "double_door", "drawers", "drawer_doors", "drawer_columns", "open_top_door"]


MAX_DRAWER_HEIGHT = 0.32


def _furniture_rows(P: Params, layout, width, carcass_height):
    """Rows bottom → top: (height fraction, [cell kinds]). Cells: door_<hinge>, drawer, open.

    Drawer rows are at most MAX_DRAWER_HEIGHT tall; a tall unit puts doors above them.
    """
    C = P.child("layout")
    hinge = C.choice("hinge", ["left", "right"])
    doors = ["door_left", "door_right"] if width > 0.6 else [f"door_{hinge}"]
    if layout == "door":  # Single doors are at most ~65 cm wide; wider units get a pair.
        return [(1.0, [f"door_{hinge}"] if width <= 0.65 else ["door_left", "door_right"])]
    if layout == "double_door":
        return [(1.0, ["door_left", "door_right"])]
    if layout == "open_top_door":
        open_fraction = C.uniform("open_fraction", 0.25, 0.45)
        return [(1 - open_fraction, doors), (open_fraction, ["open"])]
    if layout == "drawer_doors":
        drawer_height = C.uniform("drawer_height", 0.12, 0.2)
        fraction = min(drawer_height / carcass_height, 0.4)
        two_drawers = C.flag("two_drawers", 0.5) and width > 0.7
        return [(1 - fraction, doors), (fraction, ["drawer"] * (2 if two_drawers else 1))]
    if layout in ("drawers", "drawer_columns"):
        if layout == "drawers":
            n = C.integer("n_drawers", 1, 4)
            n = int(np.clip(n, np.ceil(carcass_height / 0.9 / MAX_DRAWER_HEIGHT), 4))
            cells = ["drawer"]
        else:
            n = C.integer("n_rows", 1, 2)
            cells = ["drawer", "drawer"]
        n = max(1, min(n, int(carcass_height // 0.11)))
        graduated = C.flag("graduated", 0.5)
        weights = np.linspace(1.4, 1.0, n) if graduated else np.ones(n)
        drawer_total = min(1.0, n * MAX_DRAWER_HEIGHT / carcass_height)
        rows = [(drawer_total * w / weights.sum(), cells) for w in weights]
        if drawer_total < 1.0:  # Doors above the drawers, keeping at most 4 parts.
            n_parts = n * len(cells)
            top = doors if n_parts + len(doors) <= 4 else [f"door_{hinge}"] if n_parts < 4 else ["open"]
            rows.append((1.0 - drawer_total, top))
        return rows
    raise ValueError(f"unknown layout {layout!r}; one of {FURNITURE_LAYOUTS}")


def storage_furniture(P: Params, name, seed, category="StorageFurniture") -> ObjectSpec:
    tall = P.flag("tall", 0.4)
    width = P.uniform("width", 0.4, 1.2)
    depth = P.uniform("depth", 0.35, 0.6)
    height = P.uniform("height", 0.9, 1.8) if tall else P.uniform("height", 0.45, 0.9)
    layout = P.choice("layout", FURNITURE_LAYOUTS, p=[0.22, 0.18, 0.2, 0.2, 0.1, 0.1])
    wall = P.uniform("wall", 0.016, 0.022)
    front_thickness = P.uniform("front_thickness", 0.016, 0.026)
    base_style = P.choice("base_style", ["plinth", "legs", "none"], p=[0.45, 0.3, 0.25])
    base_height = {
        "plinth": P.uniform("plinth_height", 0.05, 0.1),
        "legs": P.uniform("leg_height", 0.08, 0.18),
        "none": 0.0,
    }[base_style]
    top_overhang = P.uniform("top_overhang", 0.01, 0.03) if P.flag("countertop", 0.4) else 0.0
    top_thickness = P.uniform("top_thickness", 0.02, 0.035) if top_overhang else 0.0
    body = pick_colour(P, "body_colour", WOODS + PAINTS)
    front = body if P.flag("fronts_match_body", 0.6) else pick_colour(P, "front_colour", WOODS + PAINTS)
    handle = sample_handle(
        P, "handle", ["bar", "bar_square", "lshaped", "knob", "recessed"], p=[0.35, 0.15, 0.15, 0.2, 0.15]
    )
    shelves = P.integer("shelves", 0, 2)
    door_upper = np.radians(P.uniform("door_open_deg", 95.0, 125.0))
    door_damping = P.uniform("door_damping", 0.2, 1.0)
    drawer_damping = P.uniform("drawer_damping", 3.0, 12.0)
    drawer_travel = P.uniform("drawer_travel", 0.7, 0.85)
    rows = _furniture_rows(P, layout, width, height - base_height - top_thickness)
    handle_inset = P.uniform("handle_inset", 0.035, 0.06)
    handle_centred = P.flag("handle_centred", 0.2)
    P.finish()

    A = Assembly()
    base = A.base
    z0, z1 = base_height, height - top_thickness
    x_front = depth / 2
    add_shell(
        base,
        [-depth / 2, -width / 2, z0],
        [depth / 2, width / 2, z1],
        wall,
        body,
        back_wall=max(0.006, wall / 2),
    )
    _furniture_base(base, base_style, depth, width, base_height, body)
    if top_thickness:
        base.add_box_between(
            [-depth / 2, -width / 2 - top_overhang / 2, z1],
            [depth / 2 + top_overhang, width / 2 + top_overhang / 2, height],
            body,
            650.0,
        )

    # Row boundaries (outer edges at the carcass, interior ones on divider centres).
    fractions = np.array([f for f, _ in rows])
    bounds = z0 + np.concatenate([[0.0], np.cumsum(fractions)]) * (z1 - z0)
    bounds[-1] = z1
    counter = {"door": 0, "drawer": 0}
    for i, (_, cells) in enumerate(rows):
        r0, r1 = bounds[i], bounds[i + 1]
        if i > 0:  # Horizontal divider under this row.
            base.add_box_between(
                [-depth / 2 + wall / 2, -width / 2 + wall, r0 - wall / 2],
                [x_front, width / 2 - wall, r0 + wall / 2],
                body,
            )
        inner_z0 = r0 + (wall if i == 0 else wall / 2)
        inner_z1 = r1 - (wall if i == len(rows) - 1 else wall / 2)
        n = len(cells)
        ybounds = np.linspace(-width / 2, width / 2, n + 1)
        drawer_row = all(c == "drawer" for c in cells)
        for j, cell in enumerate(cells):
            c0, c1 = ybounds[j], ybounds[j + 1]
            if j > 0 and (drawer_row or "open" in cells):
                base.add_box_between(
                    [-depth / 2 + wall / 2, c0 - wall / 2, inner_z0], [x_front, c0 + wall / 2, inner_z1], body
                )
            inner_y0 = c0 + (wall if j == 0 else wall / 2)
            inner_y1 = c1 - (wall if j == n - 1 else wall / 2)
            front_rect = (c0 + GAP / 2, c1 - GAP / 2, r0 + GAP / 2, r1 - GAP / 2)
            if cell == "open":
                continue
            if cell == "drawer":
                k = counter["drawer"]
                counter["drawer"] += 1
                fw, fh = front_rect[1] - front_rect[0], front_rect[3] - front_rect[2]
                box_depth = depth - wall - 0.02
                A.drawer(
                    name=f"drawer_{k}",
                    opening=(inner_y0, inner_y1, inner_z0, inner_z1),
                    front_rect=front_rect,
                    x_front=x_front,
                    box_depth=box_depth,
                    front_thickness=front_thickness,
                    gap=0.002,
                    clearance=0.006,
                    wall=0.012,
                    rgba=front,
                    box_rgba=body,
                    density=600.0,
                    handle=_fit_handle(handle, fw * 0.6, fh - 0.03),
                    upper=round(drawer_travel * box_depth, 4),
                    damping=drawer_damping,
                )
                continue
            k = counter["door"]
            counter["door"] += 1
            hinge = cell.split("_")[1]
            pivot, e, length, leaf_width = side_hinge(hinge, front_rect, x_front + 0.002)
            # A bottom-hinged door stops at horizontal (it would hit the floor or table).
            upper = min(door_upper, np.pi / 2) if hinge == "down" else door_upper
            if hinge in ("left", "right"):
                handle_height = _door_handle_height(front_rect, handle, handle_centred)
                across = across_offset(pivot, e, handle_height)
            else:
                across = 0.0
            fitted = _fit_handle(handle, leaf_width * 0.6, length)
            along = length - handle_inset - _handle_half_width(fitted)
            A.hinged(
                HingedPanel(
                    name=f"door_{k}",
                    kind="door",
                    pivot=pivot,
                    normal=X,
                    to_free_edge=e,
                    length=length,
                    width=leaf_width,
                    thickness=front_thickness,
                    upper=upper,
                    damping=door_damping,
                    rgba=front,
                    density=650.0,
                    handle=fitted,
                    handle_at=(along, across),
                )
            )
            _shelves(base, shelves, (inner_y0, inner_y1, inner_z0, inner_z1), depth, wall, body)
    return A.finish(name, category, seed, P.values)


def _furniture_base(base, style, depth, width, height, colour):
    if style == "plinth":
        base.add_box_between(
            [-depth / 2 + 0.01, -width / 2 + 0.01, 0],
            [depth / 2 - 0.05, width / 2 - 0.01, height],
            DARK,
            600.0,
        )
    elif style == "legs":
        add_feet(base, depth / 2, width / 2, height, 0.018, colour, inset=0.04)


def _shelves(base, count, opening, depth, wall, colour):
    y0, y1, z0, z1 = opening
    for k in range(1, count + 1):
        z = z0 + (z1 - z0) * k / (count + 1)
        if z1 - z0 < 0.35 * (count + 1) / 2:
            return  # Too low for shelves.
        base.add_box_between(
            [-depth / 2 + wall / 2, y0, z - 0.009], [depth / 2 - 0.02, y1, z + 0.009], colour
        )


def _fit_handle(handle, max_length, max_width):
    if handle is None:
        return None
    from dataclasses import replace

    length = min(handle.length, max_length)
    width = min(handle.width, max_width) if handle.type == "recessed" else handle.width
    return replace(handle, length=round(length, 4), width=round(width, 4))


def _handle_half_width(handle):
    if handle is None:
        return 0.0
    if handle.type == "knob":
        return handle.head_radius
    if handle.type in ("recessed", "lshaped") or handle.type.startswith("hold"):
        return handle.width / 2
    return handle.radius


def _door_handle_height(rect, handle, centred):
    """Kitchen practice: near the top of low doors, at ~1 m on tall ones, else centred."""
    z0, z1 = rect[2], rect[3]
    half = handle.length / 2 if handle is not None and handle.type not in ("knob",) else 0.03
    if centred or z1 - z0 < 0.45:
        return (z0 + z1) / 2
    if z1 <= 1.0:
        return z1 - 0.07 - half
    return float(np.clip(1.0, z0 + 0.1 + half, z1 - 0.1 - half))


# ----------------------------------------------------------------------------------------
# Microwave (and the toaster oven: the same countertop box with a bottom-hinged door)
# ----------------------------------------------------------------------------------------
def microwave(P: Params, name, seed, category="Microwave") -> ObjectSpec:
    width = P.uniform("width", 0.42, 0.6)
    height = P.uniform("height", 0.25, 0.36)
    depth = P.uniform("depth", 0.32, 0.45)
    hinge = P.choice("hinge", ["left", "right"], p=[0.85, 0.15])
    door_fraction = P.uniform("door_fraction", 0.68, 0.8)
    thickness = P.uniform("door_thickness", 0.03, 0.05)
    finish = P.choice("finish", list(APPLIANCE), p=[0.35, 0.3, 0.2, 0.15])
    door_finish = P.choice("door_finish", ["body", "black", "steel"], p=[0.5, 0.35, 0.15])
    handle = sample_handle(P, "handle", ["bar", "recessed", "none"], p=[0.45, 0.35, 0.2])
    feet = P.uniform("feet_height", 0.008, 0.015)
    upper = np.radians(P.uniform("door_open_deg", 95.0, 125.0))
    damping = P.uniform("door_damping", 0.05, 0.3)
    turntable = P.flag("turntable", 0.75)
    dial = P.flag("dial", 0.4)
    P.finish()
    return _countertop_appliance(
        name,
        category,
        seed,
        P.values,
        width,
        height,
        depth,
        hinge,
        door_fraction,
        thickness,
        rgba(APPLIANCE[finish]),
        rgba(APPLIANCE[finish if door_finish == "body" else door_finish]),
        handle,
        feet,
        upper,
        damping,
        turntable,
        dial,
    )


def _countertop_appliance(
    name,
    category,
    seed,
    params,
    width,
    height,
    depth,
    hinge,
    door_fraction,
    thickness,
    body,
    door_colour,
    handle,
    feet,
    upper,
    damping,
    turntable,
    dial,
):
    A = Assembly()
    base = A.base
    wall = 0.015
    z0, z1 = feet, feet + height
    add_feet(base, depth / 2, width / 2, feet, 0.012, DARK)
    add_shell(base, [-depth / 2, -width / 2, z0], [depth / 2, width / 2, z1], wall, body)
    # Door side: -y for a left hinge (or a bottom hinge), +y for a right hinge.
    door_width = door_fraction * width
    sign = 1.0 if hinge == "right" else -1.0
    door_y = sorted([sign * width / 2, sign * (width / 2 - door_width)])
    panel_y = sorted([sign * (width / 2 - door_width), -sign * width / 2])
    divider = sign * (width / 2 - door_width)
    # Cavity / electronics divider, and the control panel flush with the door.
    base.add_box_between(
        [-depth / 2 + wall, divider - wall / 2, z0 + wall], [depth / 2, divider + wall / 2, z1 - wall], body
    )
    if handle is not None and handle.type == "recessed":
        thickness = max(thickness, handle.clearance + 2 * handle.radius + 0.008)
    # The gap between door and panel is on the panel's door side.
    panel_lo = [depth / 2, panel_y[0] + (GAP if sign < 0 else 0.0), z0]
    panel_hi = [depth / 2 + thickness, panel_y[1] - (0.0 if sign < 0 else GAP), z1]
    base.add_box_between(panel_lo, panel_hi, door_colour)
    _control_panel(base, panel_lo, panel_hi, dial)
    if turntable:
        cavity_w = door_width - 1.5 * wall
        radius = 0.42 * min(cavity_w, depth - 2 * wall)
        base.add_cylinder(
            [0.0, (door_y[0] + door_y[1]) / 2, z0 + wall + 0.012],
            radius,
            0.006,
            Z,
            (0.75, 0.8, 0.8, 1.0),
            2500.0,
        )
    rect = (
        door_y[0] + (0.0 if sign < 0 else GAP),
        door_y[1] - (GAP if sign < 0 else 0.0),
        z0 + 0.001,
        z1 - 0.001,
    )
    pivot, e, length, leaf_width = side_hinge(hinge, rect, depth / 2 + 0.001)
    handle = _fit_handle(handle, 0.8 * leaf_width, 0.9 * leaf_width)
    if hinge == "down":
        along = length - 0.04 - _handle_half_width(handle)
        margins = ((0.12, 0.3), 0.1)
    else:
        along = length - 0.03 - _handle_half_width(handle)
        margins = ((0.08, 0.25), 0.14)
    A.hinged(
        HingedPanel(
            name="door_0",
            kind="door",
            pivot=pivot,
            normal=X,
            to_free_edge=e,
            length=length,
            width=leaf_width,
            thickness=thickness,
            upper=upper,
            damping=damping,
            rgba=door_colour,
            density=450.0,
            handle=handle,
            handle_at=(along, 0.0),
            decorate=glass_window(*margins),
        )
    )
    return A.finish(name, category, seed, params)


def _control_panel(base, lo, hi, dial):
    """Display and buttons (visual), and an optional dial knob (collision too)."""
    x = hi[0]
    y0, y1 = lo[1] + 0.015, hi[1] - 0.015
    z_top = hi[2] - 0.02
    base.add_box_between([x, y0, z_top - 0.035], [x + 0.001, y1, z_top], GLASS, collide=False)
    rows, cols = 4, 3
    ys = np.linspace(y0 + 0.01, y1 - 0.01, cols)
    for r in range(rows):
        for c in range(cols):
            z = z_top - 0.06 - r * 0.025
            if z < lo[2] + 0.05:
                break
            base.add_box([x + 0.0015, ys[c], z], [0.003, 0.012, 0.015], (0.3, 0.3, 0.32, 1.0), collide=False)
    if dial:
        base.add_cylinder(
            [x + 0.01, (lo[1] + hi[1]) / 2, lo[2] + 0.06], 0.018, 0.02, X, (0.2, 0.2, 0.22, 1.0), 900.0
        )


# ----------------------------------------------------------------------------------------
# Oven (range): bottom-hinged door(s) with a long bar, maybe a storage drawer below
# ----------------------------------------------------------------------------------------
def oven(P: Params, name, seed, category="Oven") -> ObjectSpec:
    width = P.uniform("width", 0.5, 0.76)
    depth = P.uniform("depth", 0.55, 0.66)
    height = P.uniform("height", 0.85, 0.95)
    layout = P.choice("layout", ["single", "double", "door_drawer"], p=[0.5, 0.2, 0.3])
    finish = P.choice("finish", list(APPLIANCE), p=[0.3, 0.3, 0.3, 0.1])
    thickness = P.uniform("door_thickness", 0.045, 0.065)
    bottom = P.uniform("bottom_height", 0.1, 0.17)
    strip = P.uniform("control_strip", 0.07, 0.11)
    upper = np.radians(P.uniform("door_open_deg", 82.0, 90.0))
    damping = P.uniform("door_damping", 0.5, 2.0)
    handle = sample_handle(P, "handle", ["bar", "bar_square"], p=[0.75, 0.25])
    handle.clearance = P.uniform("bar_clearance", 0.035, 0.05)
    handle.radius = P.uniform("bar_radius", 0.008, 0.012)
    handle.length = round(width * P.uniform("bar_span", 0.65, 0.85), 4)
    handle.extra["standoff_inset"] = 0.025
    knobs = P.integer("knobs", 2, 5)
    upper_fraction = P.uniform("upper_door_fraction", 0.36, 0.45)
    P.finish()

    A = Assembly()
    base = A.base
    body = rgba(APPLIANCE[finish])
    wall = 0.02
    top = 0.03
    x_front = depth / 2
    add_shell(base, [-depth / 2, -width / 2, 0.0], [depth / 2, width / 2, height - top], wall, body)
    # Cooktop with four burners (dark grates, visual) and the front control strip with knobs.
    base.add_box_between(
        [-depth / 2, -width / 2, height - top],
        [depth / 2, width / 2, height],
        DARK if finish != "white" else body,
    )
    for sx in (-1, 1):
        for sy in (-1, 1):
            base.add_cylinder(
                [sx * depth / 4.5, sy * width / 4.2, height + 0.004],
                0.045 + 0.015 * (sx > 0),
                0.008,
                Z,
                (0.05, 0.05, 0.05, 1.0),
                collide=False,
            )
    strip_z0 = height - top - strip
    strip_front = x_front + 0.002 + thickness  # Flush with the doors.
    base.add_box_between([x_front, -width / 2, strip_z0], [strip_front, width / 2, height - top], body)
    for y in np.linspace(-width / 2 + 0.07, width / 2 - 0.07, knobs):
        base.add_cylinder(
            [strip_front + 0.0125, y, strip_z0 + strip / 2], 0.017, 0.025, X, (0.15, 0.15, 0.16, 1.0), 900.0
        )
    # Doors (bottom hinged) and the optional drawer.
    zones = []  # (z0, z1, kind)
    if layout == "single":
        base.add_box_between([x_front - 0.03, -width / 2, 0.0], [x_front, width / 2, bottom], DARK)
        zones.append((bottom, strip_z0, "door"))
    elif layout == "door_drawer":
        zones.append((0.0, bottom + 0.03, "drawer"))
        zones.append((bottom + 0.03, strip_z0, "door"))
        base.add_box_between(
            [-depth / 2 + wall, -width / 2 + wall, bottom + 0.02],
            [x_front, width / 2 - wall, bottom + 0.04],
            body,
        )
    else:
        split = strip_z0 - upper_fraction * (strip_z0 - bottom)
        base.add_box_between([x_front - 0.03, -width / 2, 0.0], [x_front, width / 2, bottom], DARK)
        zones.append((bottom, split, "door"))
        zones.append((split, strip_z0, "door"))
        base.add_box_between(
            [-depth / 2 + wall, -width / 2 + wall, split - 0.01],
            [x_front, width / 2 - wall, split + 0.01],
            body,
        )
    doors = 0
    for z0, z1, kind in zones:
        rect = (-width / 2 + 0.002, width / 2 - 0.002, z0 + GAP / 2, z1 - GAP / 2)
        if kind == "drawer":
            A.drawer(
                name="drawer_0",
                opening=(-width / 2 + wall, width / 2 - wall, z0 + wall, z1 - 0.01),
                front_rect=rect,
                x_front=x_front,
                box_depth=depth - 0.08,
                front_thickness=0.025,
                gap=0.002,
                clearance=0.008,
                wall=0.004,
                rgba=body,
                box_rgba=DARK,
                density=1200.0,
                handle=_fit_handle(handle, 0.8 * width, 1.0),
                upper=0.35,
                damping=8.0,
            )
            continue
        pivot, e, length, leaf_width = side_hinge("down", rect, x_front + 0.002)
        door_handle = _fit_handle(handle, 0.9 * leaf_width, 1.0)
        A.hinged(
            HingedPanel(
                name=f"door_{doors}",
                kind="door",
                pivot=pivot,
                normal=X,
                to_free_edge=e,
                length=length,
                width=leaf_width,
                thickness=thickness,
                upper=upper,
                damping=damping,
                rgba=body,
                density=420.0,
                handle=door_handle,
                handle_at=(length - 0.035 - door_handle.radius, 0.0),
                decorate=glass_window((0.12, 0.3), 0.12),
            )
        )
        doors += 1
        # Racks inside the cavity: a rim (collision) and rods (visual).
        _rack(
            base,
            [-depth / 2 + wall, -width / 2 + wall, z0 + 0.35 * (z1 - z0)],
            [x_front - 0.03, width / 2 - wall],
            (0.6, 0.6, 0.62, 1.0),
        )
    return A.finish(name, category, seed, P.values)


def _rack(base, lo, hi_xy, colour, rods=7):
    x0, y0, z = lo
    x1, y1 = hi_xy
    r = 0.004
    base.add_box_between([x0, y0, z - r], [x1, y0 + 2 * r, z + r], colour)
    base.add_box_between([x0, y1 - 2 * r, z - r], [x1, y1, z + r], colour)
    base.add_box_between([x1 - 2 * r, y0, z - r], [x1, y1, z + r], colour)
    for x in np.linspace(x0 + 0.03, x1 - 0.03, rods):
        base.add_cylinder([x, (y0 + y1) / 2, z], 0.0025, y1 - y0, Y, colour, collide=False)


# ----------------------------------------------------------------------------------------
# Dishwasher: bottom-hinged full-height door, bar or recessed handle on its top edge
# ----------------------------------------------------------------------------------------
def dishwasher(P: Params, name, seed, category="Dishwasher") -> ObjectSpec:
    width = P.choice("nominal_width", [0.45, 0.6], p=[0.3, 0.7]) + P.uniform("width_trim", -0.01, 0.0)
    depth = P.uniform("depth", 0.55, 0.62)
    height = P.uniform("height", 0.81, 0.87)
    kick = P.uniform("kick_height", 0.08, 0.12)
    front_controls = P.flag("front_controls", 0.5)
    strip = P.uniform("control_strip", 0.06, 0.1) if front_controls else 0.0
    thickness = P.uniform("door_thickness", 0.05, 0.07)
    finish = P.choice("finish", list(APPLIANCE), p=[0.35, 0.25, 0.3, 0.1])
    handle = sample_handle(
        P, "handle", ["bar", "bar_square", "recessed"], p=[0.55, 0.15, 0.3], max_length=0.5
    )
    if handle.type.startswith("bar"):
        handle.length = round(width * P.uniform("handle_span", 0.45, 0.8), 4)
    upper = np.radians(P.uniform("door_open_deg", 83.0, 90.0))
    damping = P.uniform("door_damping", 0.5, 2.0)
    P.finish()

    A = Assembly()
    base = A.base
    body = rgba(APPLIANCE[finish])
    wall = 0.015
    x_front = depth / 2
    add_shell(
        base, [-depth / 2, -width / 2, kick], [depth / 2, width / 2, height], wall, (0.78, 0.79, 0.8, 1.0)
    )  # Stainless tub.
    base.add_box_between([-depth / 2, -width / 2, 0.0], [x_front - 0.05, width / 2, kick], DARK)
    door_top = height - strip
    if front_controls:
        base.add_box_between([x_front, -width / 2, door_top], [x_front + thickness, width / 2, height], body)
        base.add_box_between(
            [x_front + thickness, -0.06, door_top + strip * 0.3],
            [x_front + thickness + 0.001, 0.06, door_top + strip * 0.7],
            GLASS,
            collide=False,
        )
    rect = (-width / 2 + 0.002, width / 2 - 0.002, kick + GAP, door_top - GAP / 2)
    pivot, e, length, leaf_width = side_hinge("down", rect, x_front + 0.002)
    if handle.type == "recessed":
        thickness = max(thickness, handle.clearance + 2 * handle.radius + 0.008)
    handle = _fit_handle(handle, 0.85 * leaf_width, 1.0)
    A.hinged(
        HingedPanel(
            name="door_0",
            kind="door",
            pivot=pivot,
            normal=X,
            to_free_edge=e,
            length=length,
            width=leaf_width,
            thickness=thickness,
            upper=upper,
            damping=damping,
            rgba=body,
            density=300.0,
            handle=handle,
            handle_at=(length - 0.035 - _handle_half_width(handle), 0.0),
        )
    )
    z_tub = kick + wall
    for fraction in (0.12, 0.55):
        _rack(
            base,
            [-depth / 2 + wall + 0.02, -width / 2 + wall + 0.01, z_tub + fraction * (height - kick)],
            [x_front - 0.03, width / 2 - wall - 0.01],
            (0.55, 0.57, 0.6, 1.0),
            rods=9,
        )
    return A.finish(name, category, seed, P.values)


# ----------------------------------------------------------------------------------------
# Safe: thick walls, thick inset door, small and shallow handles (meant to be hard)
# ----------------------------------------------------------------------------------------
def safe(P: Params, name, seed, category="Safe") -> ObjectSpec:
    width = P.uniform("width", 0.3, 0.55)
    height = P.uniform("height", 0.3, 0.6)
    depth = P.uniform("depth", 0.3, 0.5)
    wall = P.uniform("wall", 0.03, 0.06)
    thickness = P.uniform("door_thickness", 0.04, 0.075)
    hinge = P.choice("hinge", ["left", "right"])
    colour = pick_colour(
        P, "colour", [(0.15, 0.15, 0.16), (0.35, 0.36, 0.38), (0.78, 0.74, 0.64), (0.22, 0.26, 0.22)]
    )
    handle = sample_handle(
        P, "handle", ["knob", "wheel", "lshaped", "bar"], p=[0.3, 0.2, 0.3, 0.2], hard=True
    )
    dial = P.flag("dial", 0.6)
    shelf = P.flag("shelf", 0.5)
    proud = P.uniform("door_proud", 0.0, 0.005)
    upper = np.radians(P.uniform("door_open_deg", 90.0, 120.0))
    damping = P.uniform("door_damping", 0.5, 2.0)
    P.finish()

    A = Assembly()
    base = A.base
    x_front = depth / 2
    add_shell(base, [-depth / 2, -width / 2, 0.0], [x_front, width / 2, height], wall, colour)
    # The door sits inside the frame opening, flush (or a few mm proud) with the front.
    gap = 0.004
    rect = (-width / 2 + wall + gap, width / 2 - wall - gap, wall + gap, height - wall - gap)
    pivot, e, length, leaf_width = side_hinge(hinge, rect, x_front + proud)
    if shelf:
        base.add_box_between(
            [-depth / 2 + wall, -width / 2 + wall, height / 2 - 0.006],
            [x_front - thickness - 0.01, width / 2 - wall, height / 2 + 0.006],
            colour,
        )
    handle_along = length - 0.05 - (handle.head_radius if handle.type == "wheel" else 0.0)
    handle_along = max(handle_along, length / 2)
    handle_axis = "z"
    if handle.type == "lshaped":  # A lever: post near the middle, arm toward the free edge.
        handle_axis = "y"
        handle_along = length - 0.05 - handle.length / 2

    def decorate(link, D, leaf):
        x1 = leaf.thickness - leaf.pivot_depth
        if dial:
            D.cylinder(
                link,
                [x1 + 0.008, 0.3 * length, 0.25 * leaf_width],
                0.03,
                0.016,
                [1, 0, 0],
                (0.75, 0.72, 0.6, 1.0),
                1500.0,
            )
        else:  # Keypad.
            D.box(
                link,
                [x1, 0.3 * length, 0.1 * leaf_width],
                [x1 + 0.004, 0.5 * length, 0.3 * leaf_width],
                (0.1, 0.1, 0.1, 1.0),
            )
        # Hinge barrels on the hinge edge (visual).
        for s in (-0.35, 0.35):
            D.cylinder(link, [x1 - 0.01, 0.0, s * leaf_width], 0.01, 0.06, [0, 0, 1], (0.3, 0.3, 0.3, 1.0))

    A.hinged(
        HingedPanel(
            name="door_0",
            kind="door",
            pivot=pivot,
            normal=X,
            to_free_edge=e,
            length=length,
            width=leaf_width,
            thickness=thickness,
            upper=upper,
            damping=damping,
            rgba=colour,
            density=3000.0 / 4,
            handle=handle,
            handle_at=(handle_along, -0.1 * leaf_width),
            handle_axis=handle_axis,
            pivot_depth=thickness,
            decorate=decorate,
        )
    )
    return A.finish(name, category, seed, P.values)


# ----------------------------------------------------------------------------------------
# TrashCan: round or rectangular bin, lid hinged at the back, optional (fixed) foot pedal
# ----------------------------------------------------------------------------------------
def trash_can(P: Params, name, seed, category="TrashCan") -> ObjectSpec:
    round_body = P.flag("round", 0.5)
    height = P.uniform("height", 0.3, 0.75)
    width = P.uniform("width", 0.22, 0.45)
    depth = width if round_body else P.uniform("depth", 0.2, 0.4)
    wall = P.uniform("wall", 0.006, 0.012)
    lid_thickness = P.uniform("lid_thickness", 0.012, 0.025)
    overhang = P.uniform("lid_overhang", 0.004, 0.015)
    pedal = P.flag("pedal", 0.4)
    handle = sample_handle(
        P,
        "handle",
        ["tab", "knob", "bar", "none"],
        p=[0.3, 0.15, 0.15, 0.4] if not pedal else [0.2, 0.1, 0.1, 0.6],
        max_length=0.14,
    )
    colour = pick_colour(
        P,
        "colour",
        [APPLIANCE["steel"], APPLIANCE["white"], (0.3, 0.3, 0.32), (0.2, 0.45, 0.3), (0.15, 0.3, 0.6)],
    )
    lid_colour = (
        colour
        if P.flag("lid_matches", 0.6)
        else pick_colour(P, "lid_colour", [(0.1, 0.1, 0.1), (0.9, 0.9, 0.9), (0.6, 0.62, 0.64)])
    )
    upper = np.radians(P.uniform("lid_open_deg", 80.0, 110.0))
    damping = P.uniform("lid_damping", 0.05, 0.3)
    P.finish()

    A = Assembly()
    base = A.base
    if round_body:
        _round_bin(base, width / 2, height, wall, colour)
    else:
        add_shell(
            base,
            [-depth / 2, -width / 2, 0.0],
            [depth / 2, width / 2, height],
            wall,
            colour,
            open_faces=("+z",),
        )
    # Lid: hinged at the back top edge, opening upward (n = +z, free edge toward +x).
    lid_length = depth + 2 * overhang
    pivot = np.array([-depth / 2 - overhang, 0.0, height + 0.002])
    if handle is not None and handle.type == "tab":
        handle_face, handle_at, handle_axis = "edge", (lid_length, 0.0), "z"
    else:
        handle_face, handle_at, handle_axis = "front", (0.8 * lid_length, 0.0), "z"
    A.hinged(
        HingedPanel(
            name="lid_0",
            kind="lid",
            pivot=pivot,
            normal=Z,
            to_free_edge=X,
            length=lid_length,
            width=width + 2 * overhang,
            thickness=lid_thickness,
            upper=upper,
            damping=damping,
            rgba=lid_colour,
            density=700.0,
            handle=handle,
            handle_at=handle_at,
            handle_axis=handle_axis,
            handle_face=handle_face,
            shape="disc" if round_body else "box",
        )
    )
    if pedal:
        # A pedal-bin look: the foot pedal is a fixed part of the body (real pedals drive
        # the lid through a linkage that a single-joint model does not have).
        x_wall = depth / 2 if not round_body else width / 2
        base.add_box_between([x_wall - 0.01, -0.05, 0.02], [x_wall + 0.07, 0.05, 0.034], DARK, 1200.0)
    return A.finish(name, category, seed, P.values)


def _round_bin(base, radius, height, wall, colour, segments=16):
    """A round open-top bin: a smooth tube visual, a ring of boxes + a disc as collision."""
    outer = geo.cylinder_mesh(radius, height, p=[0, 0, height / 2])
    inner = geo.cylinder_mesh(radius - wall, height, p=[0, 0, height / 2 + wall])
    tube = geo.subtract(outer, [inner])
    base.add_visual(tube, colour)
    base.add_cylinder([0, 0, wall / 2], radius, wall, Z, None, 900.0)
    chord = 2 * radius * np.tan(np.pi / segments) + 0.002
    for k in range(segments):
        angle = 2 * np.pi * k / segments
        radial = np.array([np.cos(angle), np.sin(angle), 0.0])
        R = geo.rotation_from_axes(radial, np.cross(Z, radial))
        base.add_box(
            (radius - wall / 2) * radial + [0, 0, height / 2], [wall, chord, height], None, 900.0, R=R
        )


# ----------------------------------------------------------------------------------------
# Box: a lid on a back hinge, two side flaps, or four cardboard flaps
# ----------------------------------------------------------------------------------------
def box(P: Params, name, seed, category="Box") -> ObjectSpec:
    style = P.choice("style", ["lid", "two_flaps", "four_flaps"], p=[0.55, 0.15, 0.3])
    width = P.uniform("width", 0.25, 0.6)
    depth = P.uniform("depth", 0.2, 0.45)
    height = P.uniform("height", 0.12, 0.4)
    cardboard = P.flag("cardboard", 0.4) or style == "four_flaps"
    thin_wall = P.uniform("cardboard_wall", 0.004, 0.006)
    thick_wall = P.uniform("wall", 0.008, 0.015)
    wall = thin_wall if cardboard else thick_wall
    painted = pick_colour(P, "colour", WOODS + PAINTS)
    colour = CARDBOARD if cardboard else painted
    handle = (
        sample_handle(
            P, "handle", ["tab", "knob", "bar", "none"], p=[0.4, 0.2, 0.25, 0.15], max_length=0.6 * width
        )
        if style == "lid"
        else None
    )
    lid_upper = np.radians(P.uniform("lid_open_deg", 95.0, 130.0))
    flap_upper = np.radians(P.uniform("flap_open_deg", 150.0, 175.0))
    overhang = 0.0 if cardboard else P.uniform("lid_overhang", 0.003, 0.01)
    # (The overhang is drawn last, so a skipped draw shifts nothing.)
    damping = P.uniform("damping", 0.01, 0.08)
    P.finish()

    A = Assembly()
    base = A.base
    density = 300.0 if cardboard else 600.0
    add_shell(
        base,
        [-depth / 2, -width / 2, 0.0],
        [depth / 2, width / 2, height],
        wall,
        colour,
        density=density,
        open_faces=("+z",),
    )
    flap_t = wall
    if style == "lid":
        lid_length = depth + 2 * overhang
        if handle is not None and handle.type == "tab":
            face, at = "edge", (lid_length, 0.0)
        else:
            face, at = "front", (lid_length - 0.05, 0.0)
        A.hinged(
            HingedPanel(
                name="lid_0",
                kind="lid",
                pivot=np.array([-depth / 2 - overhang, 0.0, height + 0.001]),
                normal=Z,
                to_free_edge=X,
                length=lid_length,
                width=width + 2 * overhang,
                thickness=max(wall, 0.008),
                upper=lid_upper,
                damping=damping,
                rgba=colour,
                density=density,
                handle=handle,
                handle_at=at,
                handle_face=face,
            )
        )
    elif style == "two_flaps":
        for k, side in enumerate((-1, 1)):
            A.hinged(
                HingedPanel(
                    name=f"flap_{k}",
                    kind="flap",
                    pivot=np.array([0.0, side * width / 2, height + 0.001]),
                    normal=Z,
                    to_free_edge=-side * Y,
                    length=width / 2 - 0.002,
                    width=depth,
                    thickness=flap_t,
                    upper=flap_upper,
                    damping=damping,
                    rgba=colour,
                    density=density,
                )
            )
    else:
        # A regular slotted carton: outer flaps on the long edges meet in the middle; the
        # inner flaps on the short edges lie under them. Every flap reaches half the
        # short side.
        long_normal, short_normal = (X, Y) if width >= depth else (Y, X)
        short_side, long_side = min(width, depth), max(width, depth)
        k = 0
        for layer, axis, edge_length in [(0, short_normal, short_side), (1, long_normal, long_side)]:
            half_span = (long_side if layer == 0 else short_side) / 2
            for side in (-1, 1):
                z = height + 0.001 + layer * (flap_t + 0.001)
                A.hinged(
                    HingedPanel(
                        name=f"flap_{k}",
                        kind="flap",
                        pivot=side * half_span * axis + [0, 0, z],
                        normal=Z,
                        to_free_edge=-side * axis,
                        length=short_side / 2 - 0.003 - 0.02 * (layer == 0),
                        width=edge_length - 0.004,
                        thickness=flap_t,
                        upper=flap_upper,
                        damping=damping,
                        rgba=colour,
                        density=density,
                    )
                )
                k += 1
    return A.finish(name, category, seed, P.values)


GENERATORS = {
    "Box": box,
    "Dishwasher": dishwasher,
    "Microwave": microwave,
    "Safe": safe,
    "TrashCan": trash_can,
    "Oven": oven,
    "StorageFurniture": storage_furniture,
}
CATEGORIES = tuple(GENERATORS)
