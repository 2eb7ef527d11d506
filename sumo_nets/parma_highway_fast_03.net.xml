<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_fast_03, osm/parma.osm cropped to bbox 10.3807460,44.7610920,10.3845480,44.7637910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-609282.90,-4957410.65" convBoundary="0.00,0.00,281.59,74.74" origBoundary="10.380873,44.761740,10.384421,44.762369" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1520000_0" function="internal">
        <lane id=":1520000_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="3.00" shape="108.88,66.94 111.87,67.07"/>
    </edge>
    <edge id=":1520000_1" function="internal">
        <lane id=":1520000_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.00" shape="108.82,70.21 111.82,70.27"/>
        <lane id=":1520000_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.00" shape="108.77,73.41 111.76,73.46"/>
    </edge>
    <edge id=":1520001_0" function="internal">
        <lane id=":1520001_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="2.79" shape="199.28,68.56 202.07,68.54"/>
    </edge>
    <edge id=":1520001_1" function="internal">
        <lane id=":1520001_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.02" shape="199.22,71.76 202.17,71.81"/>
        <lane id=":1520001_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.02" shape="199.17,74.96 202.26,75.01"/>
    </edge>

    <edge id="1520000#0" from="1520002" to="1520000" name="Via highway_fast 03 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1520000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="108.81" shape="0.03,68.37 108.82,70.21"/>
        <lane id="1520000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="108.81" shape="-0.03,71.57 108.77,73.41"/>
    </edge>
    <edge id="1520000#1" from="1520000" to="1520001" name="Via highway_fast 03 1" priority="14" type="highway.motorway" spreadType="center" shape="110.35,70.24 200.62,71.78">
        <lane id="1520000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="87.42" acceleration="1" shape="111.87,67.07 199.28,68.56"/>
        <lane id="1520000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="87.42" shape="111.82,70.27 199.22,71.76"/>
        <lane id="1520000#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="87.42" shape="111.76,73.46 199.17,74.96"/>
    </edge>
    <edge id="1520000#2" from="1520001" to="1520003" name="Via highway_fast 03 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1520000#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="78.62" shape="202.17,71.81 280.85,73.14"/>
        <lane id="1520000#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="78.62" shape="202.26,75.01 280.79,76.34"/>
    </edge>
    <edge id="1520001" from="1520004" to="1520000" name="Via highway_fast 03 2" priority="9" type="highway.motorway_link" spreadType="center" shape="1.19,0.00 30.85,25.50 60.52,51.00 85.35,65.42 110.40,67.04">
        <lane id="1520001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="130.53" shape="1.19,-0.00 30.85,25.50 60.52,51.00 85.35,65.42 108.88,66.94"/>
    </edge>
    <edge id="1520002" from="1520001" to="1520010" name="Via highway_fast 03 3" priority="9" type="highway.motorway_link" spreadType="center" shape="200.67,68.58 225.76,67.81 251.07,54.24 281.59,29.77">
        <lane id="1520002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="91.54" shape="202.07,68.54 225.76,67.81 251.07,54.24 281.59,29.77"/>
    </edge>

    <junction id="1520000" type="priority" x="110.32" y="71.84" incLanes="1520001_0 1520000#0_0 1520000#0_1" intLanes=":1520000_0_0 :1520000_1_0 :1520000_1_1" shape="111.74,75.06 111.90,65.47 108.90,65.34 108.74,75.01">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1520001" type="priority" x="200.59" y="73.38" incLanes="1520000#1_0 1520000#1_1 1520000#1_2" intLanes=":1520001_0_0 :1520001_1_0 :1520001_1_1" shape="202.31,76.61 202.02,66.94 199.30,66.96 199.14,76.56">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1520002" type="dead_end" x="0.00" y="69.97" incLanes="" intLanes="" shape="-0.05,73.17 0.05,66.77"/>
    <junction id="1520003" type="dead_end" x="280.82" y="74.74" incLanes="1520000#2_0 1520000#2_1" intLanes="" shape="280.87,71.54 280.77,77.94"/>
    <junction id="1520004" type="dead_end" x="1.19" y="0.00" incLanes="" intLanes="" shape="0.15,1.21 2.23,-1.21"/>
    <junction id="1520010" type="dead_end" x="281.59" y="29.77" incLanes="1520002_0" intLanes="" shape="280.59,28.52 282.59,31.02"/>

    <connection from="1520000#0" to="1520000#1" fromLane="0" toLane="1" via=":1520000_1_0" dir="s" state="M"/>
    <connection from="1520000#0" to="1520000#1" fromLane="1" toLane="2" via=":1520000_1_1" dir="s" state="M"/>
    <connection from="1520000#1" to="1520002" fromLane="0" toLane="0" via=":1520001_0_0" dir="s" state="M"/>
    <connection from="1520000#1" to="1520000#2" fromLane="1" toLane="0" via=":1520001_1_0" dir="s" state="M"/>
    <connection from="1520000#1" to="1520000#2" fromLane="2" toLane="1" via=":1520001_1_1" dir="s" state="M"/>
    <connection from="1520001" to="1520000#1" fromLane="0" toLane="0" via=":1520000_0_0" dir="s" state="M"/>

    <connection from=":1520000_0" to="1520000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1520000_1" to="1520000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1520000_1" to="1520000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1520001_0" to="1520002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1520001_1" to="1520000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1520001_1" to="1520000#2" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
