<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_01, osm/parma.osm cropped to bbox 10.2940970,44.8106500,10.2979030,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.join tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602337.77,-4962881.01" convBoundary="0.00,0.00,280.82,4.48" origBoundary="10.294224,44.812000,10.297776,44.812000" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>

    <edge id=":1000000_w0" function="walkingarea">
        <lane id=":1000000_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="0.05,-3.20 0.08,-5.20 -0.08,5.20 -0.05,3.20"/>
    </edge>
    <edge id=":1000001_w0" function="walkingarea">
        <lane id=":1000001_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="280.77,7.68 280.74,9.68 280.90,-0.72 280.87,1.28"/>
    </edge>
    <edge id="-1000000" from="1000001" to="1000000" name="Via street 01 1" priority="3" type="highway.residential">
        <lane id="-1000000_0" index="0" allow="pedestrian" speed="8.33" length="280.86" width="2.00" shape="280.75,8.68 -0.07,4.20"/>
        <lane id="-1000000_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="280.86" shape="280.79,6.08 -0.03,1.60"/>
    </edge>
    <edge id="1000000" from="1000000" to="1000001" name="Via street 01 1" priority="3" type="highway.residential">
        <lane id="1000000_0" index="0" allow="pedestrian" speed="8.33" length="280.86" width="2.00" shape="0.07,-4.20 280.89,0.28"/>
        <lane id="1000000_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="280.86" shape="0.03,-1.60 280.85,2.88"/>
    </edge>

    <junction id="1000000" type="dead_end" x="0.00" y="0.00" incLanes="-1000000_0 -1000000_1" intLanes="" shape="-0.00,-0.00 -0.08,5.20 -0.00,-0.00"/>
    <junction id="1000001" type="dead_end" x="280.82" y="4.48" incLanes="1000000_0 1000000_1" intLanes="" shape="280.82,4.48 280.90,-0.72 280.82,4.48"/>

    <connection from=":1000000_w0" to="1000000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1000000" to=":1000000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1000001_w0" to="-1000000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1000000" to=":1000001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
