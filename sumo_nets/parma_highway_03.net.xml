<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_03, osm/parma.osm cropped to bbox 10.3807460,44.7686500,10.3845480,44.7713500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-609268.29,-4958246.28" convBoundary="0.00,0.00,282.00,98.74" origBoundary="10.380872,44.769262,10.384421,44.770108" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1420000_0" function="internal">
        <lane id=":1420000_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.10" shape="109.19,68.62 112.28,68.68"/>
        <lane id=":1420000_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.10" shape="109.13,71.82 112.23,71.88"/>
        <lane id=":1420000_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.10" shape="109.08,75.02 112.17,75.07"/>
    </edge>
    <edge id=":1420000_3" function="internal">
        <lane id=":1420000_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="3.09" shape="109.24,65.45 112.34,65.48"/>
    </edge>
    <edge id=":1420001_0" function="internal">
        <lane id=":1420001_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="3.18" shape="199.56,66.95 202.74,67.04"/>
    </edge>
    <edge id=":1420001_1" function="internal">
        <lane id=":1420001_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.08" shape="199.51,70.15 202.64,70.21"/>
        <lane id=":1420001_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.08" shape="199.45,73.35 202.53,73.41"/>
        <lane id=":1420001_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.08" shape="199.40,76.55 202.43,76.60"/>
    </edge>

    <edge id="1420000#0" from="1420002" to="1420000" name="Via highway 03 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1420000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="108.74" shape="0.46,66.77 109.19,68.62"/>
        <lane id="1420000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="108.74" shape="0.41,69.97 109.13,71.82"/>
        <lane id="1420000#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="108.74" shape="0.36,73.17 109.08,75.02"/>
    </edge>
    <edge id="1420000#1" from="1420000" to="1420001" name="Via highway 03 1" priority="14" type="highway.motorway" spreadType="center" shape="110.76,70.25 201.02,71.78">
        <lane id="1420000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="87.24" acceleration="1" shape="112.34,65.48 199.56,66.95"/>
        <lane id="1420000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="87.24" shape="112.28,68.68 199.51,70.15"/>
        <lane id="1420000#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="87.24" shape="112.23,71.88 199.45,73.35"/>
        <lane id="1420000#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="87.24" shape="112.17,75.07 199.40,76.55"/>
    </edge>
    <edge id="1420000#2" from="1420001" to="1420003" name="Via highway 03 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1420000#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="78.71" shape="202.64,70.21 281.28,71.54"/>
        <lane id="1420000#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="78.71" shape="202.53,73.41 281.23,74.74"/>
        <lane id="1420000#2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="78.71" shape="202.43,76.60 281.18,77.94"/>
    </edge>
    <edge id="1420001" from="1420004" to="1420000" name="Via highway 03 2" priority="9" type="highway.motorway_link" spreadType="center" shape="1.60,0.00 31.26,25.50 60.92,51.01 85.76,65.42 110.84,65.45">
        <lane id="1420001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="130.43" shape="1.60,-0.00 31.26,25.50 60.92,51.01 85.76,65.42 109.24,65.45"/>
    </edge>
    <edge id="1420002" from="1420001" to="1420010" name="Via highway 03 3" priority="9" type="highway.motorway_link" spreadType="center" shape="201.10,66.98 226.17,67.81 251.48,54.25 282.00,29.77">
        <lane id="1420002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="91.28" shape="202.74,67.04 226.17,67.81 251.48,54.25 282.00,29.77"/>
    </edge>
    <edge id="1420003" from="1420011" to="1420012" name="Via highway 03 4" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1420003_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="280.86" shape="280.77,101.94 -0.05,97.17"/>
        <lane id="1420003_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="280.86" shape="280.82,98.74 0.00,93.97"/>
        <lane id="1420003_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="280.86" shape="280.87,95.54 0.05,90.77"/>
    </edge>

    <junction id="1420000" type="priority" x="110.73" y="71.85" incLanes="1420000#0_0 1420000#0_1 1420000#0_2 1420001_0" intLanes=":1420000_0_0 :1420000_0_1 :1420000_0_2 :1420000_3_0" shape="112.15,76.67 112.36,63.88 109.27,63.85 109.05,76.62">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1420001" type="priority" x="200.99" y="73.38" incLanes="1420000#1_0 1420000#1_1 1420000#1_2 1420000#1_3" intLanes=":1420001_0_0 :1420001_1_0 :1420001_1_1 :1420001_1_2" shape="202.37,78.20 202.80,65.44 199.59,65.36 199.37,78.15">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1420002" type="dead_end" x="0.41" y="69.97" incLanes="" intLanes="" shape="0.33,74.77 0.49,65.17"/>
    <junction id="1420003" type="dead_end" x="281.23" y="74.74" incLanes="1420000#2_0 1420000#2_1 1420000#2_2" intLanes="" shape="281.31,69.94 281.15,79.54"/>
    <junction id="1420004" type="dead_end" x="1.60" y="0.00" incLanes="" intLanes="" shape="0.56,1.21 2.64,-1.21"/>
    <junction id="1420010" type="dead_end" x="282.00" y="29.77" incLanes="1420002_0" intLanes="" shape="281.00,28.52 283.00,31.02"/>
    <junction id="1420011" type="dead_end" x="280.82" y="98.74" incLanes="" intLanes="" shape="280.90,93.94 280.74,103.54"/>
    <junction id="1420012" type="dead_end" x="0.00" y="93.97" incLanes="1420003_0 1420003_1 1420003_2" intLanes="" shape="-0.08,98.77 0.08,89.17"/>

    <connection from="1420000#0" to="1420000#1" fromLane="0" toLane="1" via=":1420000_0_0" dir="s" state="M"/>
    <connection from="1420000#0" to="1420000#1" fromLane="1" toLane="2" via=":1420000_0_1" dir="s" state="M"/>
    <connection from="1420000#0" to="1420000#1" fromLane="2" toLane="3" via=":1420000_0_2" dir="s" state="M"/>
    <connection from="1420000#1" to="1420002" fromLane="0" toLane="0" via=":1420001_0_0" dir="s" state="M"/>
    <connection from="1420000#1" to="1420000#2" fromLane="1" toLane="0" via=":1420001_1_0" dir="s" state="M"/>
    <connection from="1420000#1" to="1420000#2" fromLane="2" toLane="1" via=":1420001_1_1" dir="s" state="M"/>
    <connection from="1420000#1" to="1420000#2" fromLane="3" toLane="2" via=":1420001_1_2" dir="s" state="M"/>
    <connection from="1420001" to="1420000#1" fromLane="0" toLane="0" via=":1420000_3_0" dir="s" state="M"/>

    <connection from=":1420000_0" to="1420000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1420000_0" to="1420000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1420000_0" to="1420000#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1420000_3" to="1420000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1420001_0" to="1420002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1420001_1" to="1420000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1420001_1" to="1420000#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1420001_1" to="1420000#2" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
