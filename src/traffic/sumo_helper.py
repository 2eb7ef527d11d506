# flowsim's in-process helper around libsumo: one Python call per step gathers everything the
# observation needs, which is far cheaper than one pyo3 round trip per getter.
import libsumo as ls

_static = {}


def observe():
    vehicles = []
    for vid in sorted(ls.vehicle.getIDList()):
        s = _static.get(vid)
        if s is None:
            s = (ls.vehicle.getVehicleClass(vid), ls.vehicle.getTypeID(vid), ls.vehicle.getLength(vid), ls.vehicle.getWidth(vid))
            _static[vid] = s
        x, y = ls.vehicle.getPosition(vid)
        vehicles.append((vid, s[0], s[1], x, y, ls.vehicle.getAngle(vid), ls.vehicle.getSpeed(vid), s[2], s[3]))
    persons = []
    for pid in sorted(ls.person.getIDList()):
        x, y = ls.person.getPosition(pid)
        persons.append((pid, "pedestrian", "pedestrian", x, y, ls.person.getAngle(pid), ls.person.getSpeed(pid), ls.person.getLength(pid), ls.person.getWidth(pid)))
    tls = [(t, ls.trafficlight.getRedYellowGreenState(t)) for t in sorted(ls.trafficlight.getIDList())]
    collisions = sorted((c.collider, c.victim) for c in ls.simulation.getCollisions())
    for vid in ls.simulation.getArrivedIDList():
        _static.pop(vid, None)
    return ls.simulation.getTime(), vehicles, persons, tls, collisions


def reset():
    _static.clear()


def add_ego(ego_id, route_id, edges, type_id, depart_speed):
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
