# flowsim's in-process helper around libsumo: one Python call per step gathers everything the
# observation needs, which is far cheaper than one pyo3 round trip per getter.
import os
import sys

import libsumo as ls

_known = set()
_tls = None
# Where SUMO's messages go instead of the process's stderr (a file descriptor), if set.
_log = None
# The episode's calls into libsumo as a Python script that replays them without flowsim (a
# file descriptor, unbuffered: a crash inside SUMO loses nothing written before it), if set.
_rec = None
_steps = 0
# Tests only: the step at which this process raises SIGSEGV inside simulationStep, as SUMO's own
# crashes do (0: never).
_crash_at = 0


def crash_at(step):
    global _crash_at
    _crash_at = step


def record(path, portable_args):
    """Writes every call that changes the simulation to `path`, from `ls.start` on: with the
    net and demand beside it, the script reproduces the episode in plain SUMO. Each call is
    written before it runs and followed by `# returned` after, so the last line shows whether
    the process died inside SUMO."""
    global _rec, _steps
    if _rec is not None:
        os.close(_rec)
        _rec = None
    _steps = 0
    if path:
        _rec = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        _w("# flowsim's calls into libsumo for one episode; replay them in this folder with")
        _w("#   python3 replay.py   (pip install libsumo==%s)" % ls.getVersion()[1].split()[-1])
        _w("import os")
        _w("os.chdir(os.path.dirname(os.path.abspath(__file__)))")
        _w("import libsumo as ls")
        _w("ls.start(%r)" % (portable_args,))


def _w(line):
    if _rec is not None:
        os.write(_rec, (line + "\n").encode())


def _call(line, f, *args):
    _w(line)
    out = f(*args)
    _w("# returned")
    return out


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
    global _steps
    _steps += 1
    _call("ls.simulationStep()  # step %d, t %.2f s" % (_steps, ls.simulation.getTime()), _stepped)


def _stepped():
    if _crash_at and _steps == _crash_at:
        import signal
        # Rust's runtime catches SIGSEGV (for stack overflows) and lets a sent one pass.
        signal.signal(signal.SIGSEGV, signal.SIG_DFL)
        os.kill(os.getpid(), signal.SIGSEGV)
    _quiet(ls.simulationStep)


def observe():
    """(time, vehicle ids, [x, y, z, angle, speed] * n, new vehicles' (id, vClass, vType, length,
    width), the same three for persons, light states, collisions, vehicles that began a
    teleport). Static facts travel once."""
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
    # --no-warnings hides SUMO's own teleport messages; flowsim records each one itself.
    teleports = sorted(ls.simulation.getStartingTeleportIDList())
    return ls.simulation.getTime(), ids, vals, new, pids, pvals, pnew, _tls, tls, collisions, teleports


def reset():
    global _tls
    _known.clear()
    _tls = None


def close():
    """Ends the episode's simulation and its record."""
    _call("ls.close()", ls.close)
    record(None, None)


def add_ego(ego_id, route_id, edges, type_id, depart_speed):
    _quiet(_add_ego, ego_id, route_id, edges, type_id, depart_speed)


def _add_ego(ego_id, route_id, edges, type_id, depart_speed):
    _call("ls.route.add(%r, %r)" % (route_id, edges), ls.route.add, route_id, edges)
    _call("ls.vehicle.add(%r, %r, typeID=%r, depart='now', departLane='best', departSpeed=%r)"
          % (ego_id, route_id, type_id, str(depart_speed)),
          lambda: ls.vehicle.add(ego_id, route_id, typeID=type_id, depart="now", departLane="best",
                                 departSpeed=str(depart_speed)))
    # flowsim drives it: no SUMO speed or lane-change control.
    _call("ls.vehicle.setSpeedMode(%r, 0); ls.vehicle.setLaneChangeMode(%r, 0)" % (ego_id, ego_id),
          lambda: (ls.vehicle.setSpeedMode(ego_id, 0), ls.vehicle.setLaneChangeMode(ego_id, 0)))


# moveToXY's keepRoute: 1 maps the ego onto the closest lane of its own route. 3 (the route
# preferred, any position accepted) let SUMO put the ego on another connection's lane inside a
# junction where the ego cut its curve (on the Kingsway fixture, a bus-only internal lane 0.9 m
# away while the route's straight internal lane was 2.9 m away), and simulationStep then
# crashed with SIGSEGV. Junction foes must see the ego on the connection it takes anyway.
KEEP_ROUTE = 1


def move_ego(ego_id, x, y, angle_deg, speed):
    def f():
        ls.vehicle.moveToXY(ego_id, "", -1, x, y, angle_deg, KEEP_ROUTE)
        ls.vehicle.setSpeed(ego_id, speed)
        ls.vehicle.setPreviousSpeed(ego_id, speed)
    _call("ls.vehicle.moveToXY(%r, '', -1, %r, %r, %r, %d); ls.vehicle.setSpeed(%r, %r); ls.vehicle.setPreviousSpeed(%r, %r)"
          % (ego_id, x, y, angle_deg, KEEP_ROUTE, ego_id, speed, ego_id, speed), f)


def add_stopped(vid, route_id, edge, lane_index, pos):
    def f():
        ls.vehicle.add(vid, route_id, depart="now", departLane=str(lane_index), departPos=str(pos), departSpeed="0")
        ls.vehicle.setStop(vid, edge, pos=pos, laneIndex=lane_index, duration=1e6)
    _call("ls.vehicle.add(%r, %r, depart='now', departLane=%r, departPos=%r, departSpeed='0'); "
          "ls.vehicle.setStop(%r, %r, pos=%r, laneIndex=%r, duration=1e6)"
          % (vid, route_id, str(lane_index), str(pos), vid, edge, pos, lane_index), f)


def set_light_state(tl_id, state):
    _call("ls.trafficlight.setRedYellowGreenState(%r, %r)" % (tl_id, state),
          ls.trafficlight.setRedYellowGreenState, tl_id, state)


def set_max_speed(vid, speed):
    _call("ls.vehicle.setMaxSpeed(%r, %r)" % (vid, speed), ls.vehicle.setMaxSpeed, vid, speed)


def add_at(vid, route_id, lane_index, pos, speed, max_speed):
    def f():
        ls.vehicle.add(vid, route_id, depart="now", departLane=str(lane_index), departPos=str(pos), departSpeed=str(speed))
        ls.vehicle.setMaxSpeed(vid, max_speed)
    _call("ls.vehicle.add(%r, %r, depart='now', departLane=%r, departPos=%r, departSpeed=%r); ls.vehicle.setMaxSpeed(%r, %r)"
          % (vid, route_id, str(lane_index), str(pos), str(speed), vid, max_speed), f)


def view(ego_id, radius):
    """What SUMO itself holds about the ego and everyone within `radius` m of it, for `explain`:
    lanes and positions, each vehicle's leader and junction foes, each person's lane (crossings
    and walking areas included) and whether the ego's lane is a foe of that person's crossing.
    Read-only: nothing here changes the simulation, so an explained episode plays as it did.
    Returned as JSON text: one pyo3 crossing for a nested record."""
    import json
    import math
    v = ls.vehicle
    out = {"time_secs": ls.simulation.getTime(), "ego": None, "vehicles": [], "persons": []}
    vids = v.getIDList()
    if ego_id not in vids:
        return json.dumps(out)
    ex, ey = v.getPosition(ego_id)
    ego_lane = v.getLaneID(ego_id)

    def foes(vid):
        return sorted({f[0] if isinstance(f, tuple) else f.foeId for f in v.getJunctionFoes(vid, 60.0)})

    def leader(vid):
        lead = v.getLeader(vid, 60.0)
        if lead is None or not lead[0]:
            return None
        return [lead[0], lead[1]]

    out["ego"] = {"lane": ego_lane, "lane_pos_m": v.getLanePosition(ego_id), "front_x_m": ex,
                  "front_y_m": ey, "lateral_m": v.getLateralLanePosition(ego_id),
                  "junction_foes": foes(ego_id)}
    for vid in sorted(vids):
        if vid == ego_id:
            continue
        x, y = v.getPosition(vid)
        if math.hypot(x - ex, y - ey) > radius:
            continue
        out["vehicles"].append({"id": vid, "lane": v.getLaneID(vid), "lane_pos_m": v.getLanePosition(vid),
                                "speed_mps": v.getSpeed(vid), "waiting_secs": v.getWaitingTime(vid),
                                "leader": leader(vid), "junction_foes": foes(vid)})
    p = ls.person
    for pid in sorted(p.getIDList()):
        x, y = p.getPosition(pid)
        if math.hypot(x - ex, y - ey) > radius:
            continue
        lane = p.getLaneID(pid)
        crossing_foes = None
        if lane.startswith(":"):
            try:
                crossing_foes = sorted(ls.lane.getInternalFoes(lane))
            except Exception:
                crossing_foes = None
        out["persons"].append({"id": pid, "lane": lane, "lane_pos_m": p.getLanePosition(pid),
                               "speed_mps": p.getSpeed(pid), "waiting_secs": p.getWaitingTime(pid),
                               "lane_internal_foes": crossing_foes})
    return json.dumps(out)


def clear_gridlock(ego_id, after_secs):
    """Removes each background vehicle that has stood more than `after_secs` at the head of its
    lane while no red or yellow light holds it: SUMO's own remedy for a gridlock
    (--time-to-teleport) would teleport the ego too, which flowsim alone moves. Returns
    [(id, lane, waited s)], sorted by id."""
    v = ls.vehicle
    stuck = []
    for vid in v.getIDList():
        if vid == ego_id:
            continue
        waited = v.getWaitingTime(vid)
        if waited <= after_secs:
            continue
        lane = v.getLaneID(vid)
        if not lane:
            continue
        on_lane = ls.lane.getLastStepVehicleIDs(lane)
        if max(on_lane, key=v.getLanePosition) != vid:
            continue
        lights = v.getNextTLS(vid)
        if lights and lights[0][3] in "rRyYu":
            continue
        stuck.append((vid, lane, waited))
    stuck.sort()
    for vid, _, _ in stuck:
        _call("ls.vehicle.remove(%r)  # stood at the head of its lane" % (vid,), v.remove, vid)
    return stuck


def remove_vehicle(vid):
    _call("ls.vehicle.remove(%r)" % (vid,), ls.vehicle.remove, vid)
