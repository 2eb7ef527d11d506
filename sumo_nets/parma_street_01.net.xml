<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_01, osm/parma.osm cropped to bbox 10.2940970,44.8106500,10.2979030,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602337.77,-4962881.01" convBoundary="0.00,0.00,280.82,4.48" origBoundary="10.294224,44.812000,10.297776,44.812000" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>

    <edge id=":1000000_0" function="internal">
        <lane id=":1000000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="242.04,5.46 238.04,5.40"/>
    </edge>
    <edge id=":1000000_1" function="internal">
        <lane id=":1000000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="238.10,2.20 242.10,2.26"/>
    </edge>
    <edge id=":1000000_c0" function="crossing" crossingEdges="1000000#1 -1000000#1">
        <lane id=":1000000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="240.12,0.63 240.02,7.03" outlineShape="242.12,0.66 242.02,7.06 237.99,9.00 241.99,9.06 242.02,7.06 238.02,7.00 238.12,0.60 238.15,-1.40 238.12,0.60"/>
    </edge>
    <edge id=":1000000_c1" function="crossing" crossingEdges="-1000000#0 1000000#0">
        <lane id=":1000000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="240.02,7.03 240.12,0.63" outlineShape="238.02,7.00 238.12,0.60 242.15,-1.34 238.15,-1.40 238.12,0.60 242.12,0.66 238.12,0.60 242.12,0.66 242.02,7.06 238.02,7.10 237.99,9.00 241.99,9.06"/>
    </edge>
    <edge id=":1000000_w0" function="walkingarea">
        <lane id=":1000000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="242.02,7.06 238.02,7.00 237.99,9.00 241.99,9.06 242.02,7.06 238.02,7.00"/>
    </edge>
    <edge id=":1000000_w1" function="walkingarea">
        <lane id=":1000000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="238.12,0.60 242.12,0.66 242.15,-1.34 238.15,-1.40 238.12,0.60 242.12,0.66"/>
    </edge>
    <edge id=":1000001_w0" function="walkingarea">
        <lane id=":1000001_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="0.05,-3.20 0.08,-5.20 -0.08,5.20 -0.05,3.20"/>
    </edge>
    <edge id=":1000002_w0" function="walkingarea">
        <lane id=":1000002_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="280.77,7.68 280.74,9.68 280.90,-0.72 280.87,1.28"/>
    </edge>

    <edge id="-1000000#0" from="1000000" to="1000001" name="Via street 01 1" priority="3" type="highway.residential">
        <lane id="-1000000#0_0" index="0" allow="pedestrian" speed="8.33" length="238.10" width="2.00" shape="238.00,8.00 -0.07,4.20"/>
        <lane id="-1000000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="238.10" shape="238.04,5.40 -0.03,1.60"/>
    </edge>
    <edge id="-1000000#1" from="1000002" to="1000000" name="Via street 01 1" priority="3" type="highway.residential">
        <lane id="-1000000#1_0" index="0" allow="pedestrian" speed="8.33" length="38.76" width="2.00" shape="280.75,8.68 242.00,8.06"/>
        <lane id="-1000000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="38.76" shape="280.79,6.08 242.04,5.46"/>
    </edge>
    <edge id="1000000#0" from="1000001" to="1000000" name="Via street 01 1" priority="3" type="highway.residential">
        <lane id="1000000#0_0" index="0" allow="pedestrian" speed="8.33" length="238.10" width="2.00" shape="0.07,-4.20 238.14,-0.40"/>
        <lane id="1000000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="238.10" shape="0.03,-1.60 238.10,2.20"/>
    </edge>
    <edge id="1000000#1" from="1000000" to="1000002" name="Via street 01 1" priority="3" type="highway.residential">
        <lane id="1000000#1_0" index="0" allow="pedestrian" speed="8.33" length="38.76" width="2.00" shape="242.14,-0.34 280.89,0.28"/>
        <lane id="1000000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="38.76" shape="242.10,2.26 280.85,2.88"/>
    </edge>

    <junction id="1000000" type="priority" x="240.07" y="3.83" incLanes="-1000000#1_0 -1000000#1_1 1000000#0_0 1000000#0_1 :1000000_w1_0 :1000000_w0_0" intLanes=":1000000_0_0 :1000000_1_0 :1000000_c0_0 :1000000_c1_0" shape="241.99,9.06 242.15,-1.34 238.15,-1.40 237.99,9.00">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1000001" type="dead_end" x="0.00" y="0.00" incLanes="-1000000#0_0 -1000000#0_1" intLanes="" shape="0.00,0.00 -0.08,5.20 0.00,0.00"/>
    <junction id="1000002" type="dead_end" x="280.82" y="4.48" incLanes="1000000#1_0 1000000#1_1" intLanes="" shape="280.82,4.48 280.90,-0.72 280.82,4.48"/>

    <connection from="-1000000#1" to="-1000000#0" fromLane="1" toLane="1" via=":1000000_0_0" dir="s" state="M"/>
    <connection from="1000000#0" to="1000000#1" fromLane="1" toLane="1" via=":1000000_1_0" dir="s" state="M"/>

    <connection from=":1000000_0" to="-1000000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1000000_1" to="1000000#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1000000_c0" to=":1000000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1000000_c1" to=":1000000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1000000_w0" to=":1000000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1000000_w0" to="-1000000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1000000#1" to=":1000000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1000000_w1" to=":1000000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1000000_w1" to="1000000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1000000#0" to=":1000000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1000001_w0" to="1000000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1000000#0" to=":1000001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1000002_w0" to="-1000000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1000000#1" to=":1000002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
