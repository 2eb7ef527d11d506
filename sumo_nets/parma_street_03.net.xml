<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_03, osm/parma.osm cropped to bbox 10.3047520,44.8106500,10.3085570,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603180.24,-4962894.48" convBoundary="0.00,0.00,280.83,4.51" origBoundary="10.304879,44.812000,10.308430,44.812000" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1020000_0" function="internal">
        <lane id=":1020000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="54.16,5.67 50.16,5.61"/>
        <lane id=":1020000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="54.21,2.47 50.21,2.41"/>
    </edge>
    <edge id=":1020000_2" function="internal">
        <lane id=":1020000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="50.32,-3.99 54.32,-3.93"/>
        <lane id=":1020000_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="50.27,-0.79 54.27,-0.73"/>
    </edge>
    <edge id=":1020000_c0" function="crossing" crossingEdges="1020000#1 -1020000#1">
        <lane id=":1020000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="52.34,-5.56 52.14,7.24" outlineShape="54.34,-5.53 54.14,7.27 50.14,7.21 50.09,10.21 54.09,10.27 54.14,7.27 50.14,7.21 50.34,-5.59 54.34,-5.53 54.39,-8.53 50.39,-8.59 50.34,-5.59"/>
    </edge>
    <edge id=":1020000_c1" function="crossing" crossingEdges="-1020000#0 1020000#0">
        <lane id=":1020000_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="52.14,7.24 52.34,-5.56" outlineShape="50.14,7.21 50.34,-5.59 54.37,-7.53 54.39,-8.53 50.39,-8.59 50.34,-5.59 54.34,-5.53 50.34,-5.59 54.34,-5.53 54.14,7.27 50.14,7.21 50.09,10.21 54.09,10.27 54.14,7.27"/>
    </edge>
    <edge id=":1020000_w0" function="walkingarea">
        <lane id=":1020000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="54.14,7.27 50.14,7.21 50.09,10.21 54.09,10.27 54.14,7.27 50.14,7.21"/>
    </edge>
    <edge id=":1020000_w1" function="walkingarea">
        <lane id=":1020000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="50.34,-5.59 54.34,-5.53 54.39,-8.53 50.39,-8.59 50.34,-5.59 54.34,-5.53"/>
    </edge>
    <edge id=":1020001_w0" function="walkingarea">
        <lane id=":1020001_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,-6.40 0.15,-9.40 -0.15,9.40 -0.10,6.40"/>
    </edge>
    <edge id=":1020002_w0" function="walkingarea">
        <lane id=":1020002_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.73,10.91 280.68,13.91 280.98,-4.89 280.93,-1.89"/>
    </edge>

    <edge id="-1020000#0" from="1020000" to="1020001" name="Via street 03 1" priority="11" type="highway.secondary">
        <lane id="-1020000#0_0" index="0" allow="pedestrian" speed="13.89" length="50.25" width="3.00" shape="50.11,8.71 -0.13,7.90"/>
        <lane id="-1020000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.25" shape="50.16,5.61 -0.08,4.80"/>
        <lane id="-1020000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.25" shape="50.21,2.41 -0.03,1.60"/>
    </edge>
    <edge id="-1020000#1" from="1020002" to="1020000" name="Via street 03 1" priority="11" type="highway.secondary">
        <lane id="-1020000#1_0" index="0" allow="pedestrian" speed="13.89" length="226.62" width="3.00" shape="280.70,12.41 54.11,8.77"/>
        <lane id="-1020000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="226.62" shape="280.75,9.31 54.16,5.67"/>
        <lane id="-1020000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="226.62" shape="280.80,6.11 54.21,2.47"/>
    </edge>
    <edge id="1020000#0" from="1020001" to="1020000" name="Via street 03 1" priority="11" type="highway.secondary">
        <lane id="1020000#0_0" index="0" allow="pedestrian" speed="13.89" length="50.25" width="3.00" shape="0.13,-7.90 50.37,-7.09"/>
        <lane id="1020000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.25" shape="0.08,-4.80 50.32,-3.99"/>
        <lane id="1020000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.25" shape="0.03,-1.60 50.27,-0.79"/>
    </edge>
    <edge id="1020000#1" from="1020000" to="1020002" name="Via street 03 1" priority="11" type="highway.secondary">
        <lane id="1020000#1_0" index="0" allow="pedestrian" speed="13.89" length="226.62" width="3.00" shape="54.37,-7.03 280.96,-3.39"/>
        <lane id="1020000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="226.62" shape="54.32,-3.93 280.91,-0.29"/>
        <lane id="1020000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="226.62" shape="54.27,-0.73 280.86,2.91"/>
    </edge>

    <junction id="1020000" type="priority" x="52.24" y="0.84" incLanes="-1020000#1_0 -1020000#1_1 -1020000#1_2 1020000#0_0 1020000#0_1 1020000#0_2 :1020000_w1_0 :1020000_w0_0" intLanes=":1020000_0_0 :1020000_0_1 :1020000_2_0 :1020000_2_1 :1020000_c0_0 :1020000_c1_0" shape="54.09,10.27 54.39,-8.53 50.39,-8.59 50.09,10.21">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1020001" type="dead_end" x="0.00" y="0.00" incLanes="-1020000#0_0 -1020000#0_1 -1020000#0_2" intLanes="" shape="-0.00,-0.00 -0.15,9.40 -0.00,-0.00"/>
    <junction id="1020002" type="dead_end" x="280.83" y="4.51" incLanes="1020000#1_0 1020000#1_1 1020000#1_2" intLanes="" shape="280.83,4.51 280.98,-4.89 280.83,4.51"/>

    <connection from="-1020000#1" to="-1020000#0" fromLane="1" toLane="1" via=":1020000_0_0" dir="s" state="M"/>
    <connection from="-1020000#1" to="-1020000#0" fromLane="2" toLane="2" via=":1020000_0_1" dir="s" state="M"/>
    <connection from="1020000#0" to="1020000#1" fromLane="1" toLane="1" via=":1020000_2_0" dir="s" state="M"/>
    <connection from="1020000#0" to="1020000#1" fromLane="2" toLane="2" via=":1020000_2_1" dir="s" state="M"/>

    <connection from=":1020000_0" to="-1020000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1020000_0" to="-1020000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1020000_2" to="1020000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1020000_2" to="1020000#1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1020000_c0" to=":1020000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1020000_c1" to=":1020000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1020000_w0" to=":1020000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1020000_w0" to="-1020000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1020000#1" to=":1020000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1020000_w1" to=":1020000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1020000_w1" to="1020000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1020000#0" to=":1020000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1020001_w0" to="1020000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1020000#0" to=":1020001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1020002_w0" to="-1020000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1020000#1" to=":1020002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
