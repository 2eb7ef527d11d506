<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_08, osm/parma.osm cropped to bbox 10.3313880,44.8106500,10.3351930,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-605286.43,-4962928.63" convBoundary="0.00,0.00,280.83,4.61" origBoundary="10.331515,44.812000,10.335066,44.812000" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>

    <edge id=":1070000_0" function="internal">
        <lane id=":1070000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="50.95,0.84 54.95,0.90"/>
    </edge>
    <edge id=":1070000_c0" function="crossing" crossingEdges="1070000#1">
        <lane id=":1070000_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="52.98,-0.73 52.92,2.47" outlineShape="54.98,-0.70 54.92,2.50 50.89,4.44 54.89,4.50 54.92,2.50 50.92,2.44 50.98,-0.76 51.01,-2.76 50.98,-0.76"/>
    </edge>
    <edge id=":1070000_c1" function="crossing" crossingEdges="1070000#0">
        <lane id=":1070000_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="52.92,2.47 52.98,-0.73" outlineShape="50.92,2.54 50.98,-0.76 54.98,-0.70 50.98,-0.76 54.98,-0.70 54.92,2.50 50.92,2.44 50.89,4.44 54.89,4.50 54.92,2.50"/>
    </edge>
    <edge id=":1070000_w0" function="walkingarea">
        <lane id=":1070000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="54.92,2.50 50.92,2.44 50.89,4.44 54.89,4.50 54.92,2.50 50.92,2.44"/>
    </edge>
    <edge id=":1070000_w1" function="walkingarea">
        <lane id=":1070000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="50.98,-0.76 54.98,-0.70 55.01,-2.70 51.01,-2.76 50.98,-0.76 54.98,-0.70"/>
    </edge>
    <edge id=":1070001_w0" function="walkingarea">
        <lane id=":1070001_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="2.00" shape="0.03,-1.60 0.06,-3.60 -0.06,3.60 -0.03,1.60"/>
    </edge>
    <edge id=":1070002_w0" function="walkingarea">
        <lane id=":1070002_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="2.00" shape="280.80,6.21 280.77,8.21 280.89,1.01 280.86,3.01"/>
    </edge>

    <edge id="-1070000#0" from="1070000" to="1070001" name="Via street 08 1" priority="3" type="highway.residential" spreadType="roadCenter">
        <lane id="-1070000#0_0" index="0" allow="pedestrian" speed="8.33" length="50.96" width="2.00" shape="50.91,3.44 -0.04,2.60"/>
    </edge>
    <edge id="-1070000#1" from="1070002" to="1070000" name="Via street 08 1" priority="3" type="highway.residential" spreadType="roadCenter">
        <lane id="-1070000#1_0" index="0" allow="pedestrian" speed="8.33" length="225.91" width="2.00" shape="280.79,7.21 54.91,3.50"/>
    </edge>
    <edge id="1070000#0" from="1070001" to="1070000" name="Via street 08 1" priority="3" type="highway.residential" spreadType="roadCenter">
        <lane id="1070000#0_0" index="0" allow="pedestrian" speed="8.33" length="50.96" width="2.00" shape="0.04,-2.60 50.99,-1.76"/>
        <lane id="1070000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="50.96" shape="0.00,0.00 50.95,0.84"/>
    </edge>
    <edge id="1070000#1" from="1070000" to="1070002" name="Via street 08 1" priority="3" type="highway.residential" spreadType="roadCenter">
        <lane id="1070000#1_0" index="0" allow="pedestrian" speed="8.33" length="225.91" width="2.00" shape="54.99,-1.70 280.87,2.01"/>
        <lane id="1070000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="225.91" shape="54.95,0.90 280.83,4.61"/>
    </edge>

    <junction id="1070000" type="priority" x="52.95" y="0.87" incLanes="-1070000#1_0 1070000#0_0 1070000#0_1 :1070000_w1_0 :1070000_w0_0" intLanes=":1070000_0_0 :1070000_c0_0 :1070000_c1_0" shape="54.89,4.50 55.01,-2.70 51.01,-2.76 50.89,4.44">
        <request index="0" response="000" foes="110" cont="0"/>
        <request index="1" response="001" foes="001" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>
    <junction id="1070001" type="dead_end" x="0.00" y="0.00" incLanes="-1070000#0_0" intLanes="" shape="-0.03,1.60 -0.06,3.60 -0.03,1.60"/>
    <junction id="1070002" type="dead_end" x="280.83" y="4.61" incLanes="1070000#1_0 1070000#1_1" intLanes="" shape="280.80,6.21 280.89,1.01 280.80,6.21"/>

    <connection from="1070000#0" to="1070000#1" fromLane="1" toLane="1" via=":1070000_0_0" dir="s" state="M"/>

    <connection from=":1070000_0" to="1070000#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1070000_c0" to=":1070000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1070000_c1" to=":1070000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1070000_w0" to=":1070000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1070000_w0" to="-1070000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1070000#1" to=":1070000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1070000_w1" to=":1070000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1070000_w1" to="1070000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1070000#0" to=":1070000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1070001_w0" to="1070000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1070000#0" to=":1070001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1070002_w0" to="-1070000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1070000#1" to=":1070002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
