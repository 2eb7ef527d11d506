<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_03, osm/parma.osm cropped to bbox 10.3047520,44.8106500,10.3085570,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.join tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603180.24,-4962894.48" convBoundary="0.00,0.00,280.83,4.51" origBoundary="10.304879,44.812000,10.308430,44.812000" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1020000_w0" function="walkingarea">
        <lane id=":1020000_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,-6.40 0.15,-9.40 -0.15,9.40 -0.10,6.40"/>
    </edge>
    <edge id=":1020001_w0" function="walkingarea">
        <lane id=":1020001_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.73,10.91 280.68,13.91 280.98,-4.89 280.93,-1.89"/>
    </edge>
    <edge id="-1020000" from="1020001" to="1020000" name="Via street 03 1" priority="11" type="highway.secondary">
        <lane id="-1020000_0" index="0" allow="pedestrian" speed="13.89" length="280.87" width="3.00" shape="280.70,12.41 -0.13,7.90"/>
        <lane id="-1020000_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="280.87" shape="280.75,9.31 -0.08,4.80"/>
        <lane id="-1020000_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="280.87" shape="280.80,6.11 -0.03,1.60"/>
    </edge>
    <edge id="1020000" from="1020000" to="1020001" name="Via street 03 1" priority="11" type="highway.secondary">
        <lane id="1020000_0" index="0" allow="pedestrian" speed="13.89" length="280.87" width="3.00" shape="0.13,-7.90 280.96,-3.39"/>
        <lane id="1020000_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="280.87" shape="0.08,-4.80 280.91,-0.29"/>
        <lane id="1020000_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="280.87" shape="0.03,-1.60 280.86,2.91"/>
    </edge>

    <junction id="1020000" type="dead_end" x="0.00" y="0.00" incLanes="-1020000_0 -1020000_1 -1020000_2" intLanes="" shape="0.00,-0.00 -0.15,9.40 0.00,-0.00"/>
    <junction id="1020001" type="dead_end" x="280.83" y="4.51" incLanes="1020000_0 1020000_1 1020000_2" intLanes="" shape="280.83,4.51 280.98,-4.89 280.83,4.51"/>

    <connection from=":1020000_w0" to="1020000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1020000" to=":1020000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1020001_w0" to="-1020000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1020000" to=":1020001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
