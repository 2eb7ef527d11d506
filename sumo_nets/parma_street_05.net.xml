<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_05, osm/parma.osm cropped to bbox 10.3154060,44.8106500,10.3192110,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604022.72,-4962908.06" convBoundary="0.00,0.00,280.82,4.55" origBoundary="10.315533,44.812000,10.319085,44.812000" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1040000_0" function="internal">
        <lane id=":1040000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="142.38,3.90 138.38,3.84"/>
    </edge>
    <edge id=":1040000_1" function="internal">
        <lane id=":1040000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="138.44,0.64 142.44,0.70"/>
    </edge>
    <edge id=":1040000_c0" function="crossing" crossingEdges="1040000#1 -1040000#1">
        <lane id=":1040000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="140.46,-0.93 140.36,5.47" outlineShape="142.46,-0.90 142.36,5.50 138.36,5.44 142.36,5.50 138.36,5.44 138.46,-0.96 142.46,-1.00 142.51,-3.90 138.51,-3.96 138.46,-0.96"/>
    </edge>
    <edge id=":1040000_c1" function="crossing" crossingEdges="-1040000#0 1040000#0">
        <lane id=":1040000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="140.36,5.47 140.46,-0.93" outlineShape="138.36,5.44 138.46,-0.96 142.46,-0.90 142.51,-3.90 138.51,-3.96 138.46,-1.06 142.46,-0.90 142.36,5.50 138.36,5.44 138.31,8.44 142.31,8.50 142.36,5.50"/>
    </edge>
    <edge id=":1040000_w0" function="walkingarea">
        <lane id=":1040000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="142.36,5.50 138.36,5.44 138.31,8.44 142.31,8.50 142.36,5.50 138.36,5.44"/>
    </edge>
    <edge id=":1040000_w1" function="walkingarea">
        <lane id=":1040000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="138.46,-0.96 142.46,-0.90 142.51,-3.90 138.51,-3.96 138.46,-0.96 142.46,-0.90"/>
    </edge>
    <edge id=":1040001_0" function="internal">
        <lane id=":1040001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="247.66,5.61 243.66,5.55"/>
    </edge>
    <edge id=":1040001_1" function="internal">
        <lane id=":1040001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="243.72,2.35 247.72,2.41"/>
    </edge>
    <edge id=":1040001_c0" function="crossing" crossingEdges="1040000#2 -1040000#2">
        <lane id=":1040001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="245.74,0.78 245.64,7.18" outlineShape="247.74,0.81 247.64,7.21 243.64,7.15 243.59,10.15 247.59,10.21 247.64,7.31 243.64,7.15 243.74,0.75 247.74,0.81 247.79,-2.19 243.79,-2.25 243.74,0.75"/>
    </edge>
    <edge id=":1040001_c1" function="crossing" crossingEdges="-1040000#1 1040000#1">
        <lane id=":1040001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="245.64,7.18 245.74,0.78" outlineShape="243.64,7.15 243.74,0.75 247.74,0.71 247.79,-2.19 243.79,-2.25 243.74,0.75 247.74,0.81 243.74,0.75 247.74,0.81 247.64,7.21"/>
    </edge>
    <edge id=":1040001_w0" function="walkingarea">
        <lane id=":1040001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="247.64,7.21 243.64,7.15 243.59,10.15 247.59,10.21 247.64,7.21 243.64,7.15"/>
    </edge>
    <edge id=":1040001_w1" function="walkingarea">
        <lane id=":1040001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="243.74,0.75 247.74,0.81 247.79,-2.19 243.79,-2.25 243.74,0.75 247.74,0.81"/>
    </edge>
    <edge id=":1040002_w0" function="walkingarea">
        <lane id=":1040002_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,-3.20 0.10,-6.20 -0.10,6.20 -0.05,3.20"/>
    </edge>
    <edge id=":1040003_w0" function="walkingarea">
        <lane id=":1040003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.77,7.75 280.72,10.75 280.92,-1.65 280.87,1.35"/>
    </edge>

    <edge id="-1040000#0" from="1040000" to="1040002" name="Via street 05 1" priority="10" type="highway.tertiary">
        <lane id="-1040000#0_0" index="0" allow="pedestrian" speed="13.89" length="138.43" width="3.00" shape="138.33,6.94 -0.08,4.70"/>
        <lane id="-1040000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="138.43" shape="138.38,3.84 -0.03,1.60"/>
    </edge>
    <edge id="-1040000#1" from="1040001" to="1040000" name="Via street 05 1" priority="10" type="highway.tertiary">
        <lane id="-1040000#1_0" index="0" allow="pedestrian" speed="13.89" length="101.29" width="3.00" shape="243.61,8.65 142.33,7.00"/>
        <lane id="-1040000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="101.29" shape="243.66,5.55 142.38,3.90"/>
    </edge>
    <edge id="-1040000#2" from="1040003" to="1040001" name="Via street 05 1" priority="10" type="highway.tertiary">
        <lane id="-1040000#2_0" index="0" allow="pedestrian" speed="13.89" length="33.13" width="3.00" shape="280.74,9.25 247.61,8.71"/>
        <lane id="-1040000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.13" shape="280.79,6.15 247.66,5.61"/>
    </edge>
    <edge id="1040000#0" from="1040002" to="1040000" name="Via street 05 1" priority="10" type="highway.tertiary">
        <lane id="1040000#0_0" index="0" allow="pedestrian" speed="13.89" length="138.43" width="3.00" shape="0.08,-4.70 138.49,-2.46"/>
        <lane id="1040000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="138.43" shape="0.03,-1.60 138.44,0.64"/>
    </edge>
    <edge id="1040000#1" from="1040000" to="1040001" name="Via street 05 1" priority="10" type="highway.tertiary">
        <lane id="1040000#1_0" index="0" allow="pedestrian" speed="13.89" length="101.29" width="3.00" shape="142.49,-2.40 243.77,-0.75"/>
        <lane id="1040000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="101.29" shape="142.44,0.70 243.72,2.35"/>
    </edge>
    <edge id="1040000#2" from="1040001" to="1040003" name="Via street 05 1" priority="10" type="highway.tertiary">
        <lane id="1040000#2_0" index="0" allow="pedestrian" speed="13.89" length="33.13" width="3.00" shape="247.77,-0.69 280.90,-0.15"/>
        <lane id="1040000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.13" shape="247.72,2.41 280.85,2.95"/>
    </edge>

    <junction id="1040000" type="priority" x="140.41" y="2.27" incLanes="-1040000#1_0 -1040000#1_1 1040000#0_0 1040000#0_1 :1040000_w1_0 :1040000_w0_0" intLanes=":1040000_0_0 :1040000_1_0 :1040000_c0_0 :1040000_c1_0" shape="142.31,8.50 142.51,-3.90 138.51,-3.96 138.31,8.44">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1040001" type="priority" x="245.69" y="3.98" incLanes="-1040000#2_0 -1040000#2_1 1040000#1_0 1040000#1_1 :1040001_w1_0 :1040001_w0_0" intLanes=":1040001_0_0 :1040001_1_0 :1040001_c0_0 :1040001_c1_0" shape="247.59,10.21 247.79,-2.19 243.79,-2.25 243.59,10.15">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1040002" type="dead_end" x="0.00" y="0.00" incLanes="-1040000#0_0 -1040000#0_1" intLanes="" shape="-0.00,-0.00 -0.10,6.20 -0.00,-0.00"/>
    <junction id="1040003" type="dead_end" x="280.82" y="4.55" incLanes="1040000#2_0 1040000#2_1" intLanes="" shape="280.82,4.55 280.92,-1.65 280.82,4.55"/>

    <connection from="-1040000#1" to="-1040000#0" fromLane="1" toLane="1" via=":1040000_0_0" dir="s" state="M"/>
    <connection from="-1040000#2" to="-1040000#1" fromLane="1" toLane="1" via=":1040001_0_0" dir="s" state="M"/>
    <connection from="1040000#0" to="1040000#1" fromLane="1" toLane="1" via=":1040000_1_0" dir="s" state="M"/>
    <connection from="1040000#1" to="1040000#2" fromLane="1" toLane="1" via=":1040001_1_0" dir="s" state="M"/>

    <connection from=":1040000_0" to="-1040000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1040000_1" to="1040000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1040001_0" to="-1040000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1040001_1" to="1040000#2" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1040000_c0" to=":1040000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1040000_c1" to=":1040000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1040000_w0" to=":1040000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1040000_w0" to="-1040000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1040000#1" to=":1040000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1040000_w1" to=":1040000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1040000_w1" to="1040000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1040000#0" to=":1040000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1040001_c0" to=":1040001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1040001_c1" to=":1040001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1040001_w0" to=":1040001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1040001_w0" to="-1040000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1040000#2" to=":1040001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1040001_w1" to=":1040001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1040001_w1" to="1040000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1040000#1" to=":1040001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1040002_w0" to="1040000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1040000#0" to=":1040002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1040003_w0" to="-1040000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1040000#2" to=":1040003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
