"""Names for mode shapes: which body moves most, and how (pure functions, no Exudyn).

A mode shape is a dict ``coordinate -> complex amplitude`` with coordinate names
``<body>.<component>`` (``body.y``, ``bogie1.yaw``, ``ws2.y``, ...), and its kinetic-energy shares
per coordinate. The label names the body of the largest share and its motion:

- car body: ``body lower sway`` / ``body upper sway`` (lateral and roll, the roll centre below
  or above the centre of mass: ``Re(y / roll) < 0`` or ``> 0`` with roll positive about +x, a
  point at height h above the centre moving by ``-h * roll``), or ``body yaw``;
- bogie frame i: ``bogie{i} lateral``, ``bogie{i} roll``, ``bogie{i} yaw``;
- hunting: when the wheelsets hold at least 10 % of the energy and yaw with them (the
  kinematic oscillation: summed ``|yaw| * 1 m`` at least a tenth of summed ``|y|``; yaw carries
  little kinetic energy, so amplitudes are compared), the mode is ``body hunting`` if the car
  body holds at least 30 % of the energy (low-conicity 'primary' hunting), else
  ``bogie{i} hunting`` for the frame with most energy;
- wheelsets otherwise: ``ws{j} lateral`` / ``ws{j} yaw``.

Two frames sharing the energy about equally are named together with their relative phase
(``bogies in phase`` / ``bogies anti-phase``).

An overdamped mode (a real eigenvalue, damping ratio 1: no oscillation, e.g. the creep-damped
wheelset motions) is named ``overdamped <body> <motion>`` by :func:`describe_overdamped`, never
as hunting.
"""

from __future__ import annotations

LATERAL_COMPONENTS = ("y", "roll", "yaw")

#: Lever [m] turning a wheelset yaw amplitude into a length comparable with its lateral one.
HUNTING_LEVER = 1.0

_MOTION = {"y": "lateral", "roll": "roll", "yaw": "yaw", "x": "longitudinal", "z": "vertical",
           "pitch": "pitch"}


def _group(name: str) -> str:
    return name.split(".", 1)[0]


def dominant_coordinate(energy: dict) -> str:
    """Coordinate holding the largest kinetic-energy share."""
    return max(energy, key=energy.get)


def describe_overdamped(energy: dict) -> str:
    """Label of an overdamped mode (real eigenvalue): ``overdamped <body> <motion>`` of the
    coordinate with the largest kinetic-energy share (``overdamped ws1 lateral``)."""
    top = dominant_coordinate(energy)
    return f"overdamped {_group(top)} {_MOTION.get(top.rsplit('.', 1)[-1], top)}"


def describe_mode(shape: dict, energy: dict) -> str:
    """Label of a mode from its shape and kinetic-energy shares (see module docstring)."""
    groups: dict[str, float] = {}
    for name, e in energy.items():
        groups[_group(name)] = groups.get(_group(name), 0.0) + e
    frames = {g: e for g, e in groups.items() if g.startswith("bogie")}
    wheelsets = {g: e for g, e in groups.items() if g.startswith("ws")}
    body_e = groups.get("body", 0.0)
    frame_e, ws_e = sum(frames.values()), sum(wheelsets.values())
    top = dominant_coordinate(energy)
    ws_yaw = sum(abs(v) for k, v in shape.items() if k.startswith("ws") and k.endswith(".yaw"))
    ws_lat = sum(abs(v) for k, v in shape.items() if k.startswith("ws") and k.endswith(".y"))
    hunting = ws_e >= 0.1 and ws_yaw * HUNTING_LEVER >= 0.1 * ws_lat > 0.0
    if hunting and body_e >= 0.3:
        return "body hunting"
    if hunting and frames:
        return f"{max(frames, key=frames.get)} hunting"
    if body_e >= max(frame_e, ws_e):
        sway = energy.get("body.y", 0.0) + energy.get("body.roll", 0.0)
        if energy.get("body.yaw", 0.0) > sway:
            return "body yaw"
        roll = shape.get("body.roll", 0.0)
        centre = (shape.get("body.y", 0.0) / roll).real if abs(roll) > 1e-12 else -1.0
        return "body lower sway" if centre < 0.0 else "body upper sway"
    if ws_e > frame_e:
        return f"{_group(top)} {_MOTION[top.rsplit('.', 1)[-1]]}"
    motion = _MOTION[top.rsplit(".", 1)[-1]]
    ranked = sorted(frames, key=frames.get, reverse=True)
    if len(ranked) >= 2 and frames[ranked[1]] > 0.6 * frames[ranked[0]]:
        comp = top.rsplit(".", 1)[-1]
        a, b = shape.get(f"{ranked[0]}.{comp}", 0.0), shape.get(f"{ranked[1]}.{comp}", 0.0)
        phase = "in phase" if (a * b.conjugate()).real >= 0.0 else "anti-phase"
        return f"bogies {motion} {phase}"
    return f"{ranked[0]} {motion}" if ranked else f"{_group(top)} {motion}"
