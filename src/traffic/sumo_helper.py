# flowsim's in-process helper around libsumo: one Python call per step gathers everything the
# observation needs, which is far cheaper than one pyo3 round trip per getter.
import os
import sys

import libsumo as ls

_known = set()
_tls = None
# Where SUMO's messages go instead of the process's stderr (a file descriptor), if set.
_log = None


def set_log(path):
    """SUMO prints its errors (a car that cannot depart, a teleport) on stderr, whatever its
    options; with a log, the calls that make them write them to the file at `path` instead."""
    global _log
    if _log is not None:
        os.close(_log)
        _log = None
    if path:
        _log = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)


def _quiet(f, *args):
    if _log is None:
        return f(*args)
    sys.stderr.flush()
    saved = os.dup(2)
    os.dup2(_log, 2)
    try:
        return f(*args)
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def start(args):
    _quiet(ls.start, args)


def step():
    _quiet(ls.simulationStep)


def observe():
    """(time, vehicle ids, [x, y, z, angle, speed] * n, new vehicles' (id, vClass, vType, length,
    width), the same three for persons, light states, collisions). Static facts travel once."""
    global _tls
    v = ls.vehicle
    ids = v.getIDList()
    new = []
    for vid in ids:
        if vid not in _known:
            _known.add(vid)
            new.append((vid, v.getVehicleClass(vid), v.getTypeID(vid), v.getLength(vid), v.getWidth(vid)))
    # 3D: a car on a bridge and a car below it share x and y.
    pos, ang, spd = v.getPosition3D, v.getAngle, v.getSpeed
    vals = []
    for vid in ids:
        vals.extend(pos(vid))
        vals.append(ang(vid))
        vals.append(spd(vid))
    p = ls.person
    pids = p.getIDList()
    pnew = []
    pvals = []
    for pid in pids:
        if pid not in _known:
            _known.add(pid)
            pnew.append((pid, "pedestrian", "pedestrian", p.getLength(pid), p.getWidth(pid)))
        pvals.extend(p.getPosition3D(pid))
        pvals.append(p.getAngle(pid))
        pvals.append(p.getSpeed(pid))
    if _tls is None:
        _tls = sorted(ls.trafficlight.getIDList())
    tls = [ls.trafficlight.getRedYellowGreenState(t) for t in _tls]
    collisions = []
    if ls.simulation.getCollidingVehiclesNumber() > 0:
        collisions = sorted((c.collider, c.victim) for c in ls.simulation.getCollisions())
    return ls.simulation.getTime(), ids, vals, new, pids, pvals, pnew, _tls, tls, collisions


def reset():
    global _tls
    _known.clear()
    _tls = None


def add_ego(ego_id, route_id, edges, type_id, depart_speed):
    _quiet(_add_ego, ego_id, route_id, edges, type_id, depart_speed)


def _add_ego(ego_id, route_id, edges, type_id, depart_speed):
    ls.route.add(route_id, edges)
    ls.vehicle.add(ego_id, route_id, typeID=type_id, depart="now", departLane="best", departSpeed=str(depart_speed))
    # flowsim drives it: no SUMO speed or lane-change control.
    ls.vehicle.setSpeedMode(ego_id, 0)
    ls.vehicle.setLaneChangeMode(ego_id, 0)


def move_ego(ego_id, x, y, angle_deg, speed):
    # keepRoute=3: stay on the route's lanes where possible, but accept any position.
    ls.vehicle.moveToXY(ego_id, "", -1, x, y, angle_deg, 3)
    ls.vehicle.setSpeed(ego_id, speed)
    ls.vehicle.setPreviousSpeed(ego_id, speed)


def add_stopped(vid, route_id, edge, lane_index, pos):
    ls.vehicle.add(vid, route_id, depart="now", departLane=str(lane_index), departPos=str(pos), departSpeed="0")
    ls.vehicle.setStop(vid, edge, pos=pos, laneIndex=lane_index, duration=1e6)


def set_light_state(tl_id, state):
    ls.trafficlight.setRedYellowGreenState(tl_id, state)


def set_max_speed(vid, speed):
    ls.vehicle.setMaxSpeed(vid, speed)


def add_at(vid, route_id, lane_index, pos, speed, max_speed):
    ls.vehicle.add(vid, route_id, depart="now", departLane=str(lane_index), departPos=str(pos), departSpeed=str(speed))
    ls.vehicle.setMaxSpeed(vid, max_speed)
