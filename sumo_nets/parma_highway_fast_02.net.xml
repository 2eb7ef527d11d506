<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_fast_02, osm/parma.osm cropped to bbox 10.3754220,44.7610920,10.3792240,44.7637910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-608861.27,-4957399.52" convBoundary="0.00,0.00,282.00,98.72" origBoundary="10.375549,44.761704,10.379098,44.762549" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1510000_0" function="internal">
        <lane id=":1510000_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="3.09" shape="109.20,68.61 112.29,68.67"/>
        <lane id=":1510000_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="3.09" shape="109.14,71.81 112.24,71.87"/>
        <lane id=":1510000_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="3.09" shape="109.09,75.01 112.18,75.06"/>
    </edge>
    <edge id=":1510000_3" function="internal">
        <lane id=":1510000_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.39" length="3.09" shape="109.25,65.44 112.35,65.47"/>
    </edge>
    <edge id=":1510001_0" function="internal">
        <lane id=":1510001_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="26.39" length="3.18" shape="199.57,66.94 202.75,67.02"/>
    </edge>
    <edge id=":1510001_1" function="internal">
        <lane id=":1510001_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="3.08" shape="199.52,70.14 202.65,70.20"/>
        <lane id=":1510001_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="3.08" shape="199.47,73.34 202.54,73.40"/>
        <lane id=":1510001_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="3.08" shape="199.41,76.54 202.44,76.59"/>
    </edge>

    <edge id="1510000#0" from="1510002" to="1510000" name="Via highway_fast 02 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1510000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="108.75" shape="0.46,66.77 109.20,68.61"/>
        <lane id="1510000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="108.75" shape="0.41,69.97 109.14,71.81"/>
        <lane id="1510000#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="108.75" shape="0.36,73.17 109.09,75.01"/>
    </edge>
    <edge id="1510000#1" from="1510000" to="1510001" name="Via highway_fast 02 1" priority="14" type="highway.motorway" spreadType="center" shape="110.77,70.24 201.03,71.77">
        <lane id="1510000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="87.24" acceleration="1" shape="112.35,65.47 199.57,66.94"/>
        <lane id="1510000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="87.24" shape="112.29,68.67 199.52,70.14"/>
        <lane id="1510000#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="87.24" shape="112.24,71.87 199.47,73.34"/>
        <lane id="1510000#1_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="87.24" shape="112.18,75.06 199.41,76.54"/>
    </edge>
    <edge id="1510000#2" from="1510001" to="1510003" name="Via highway_fast 02 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1510000#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="78.71" shape="202.65,70.20 281.29,71.53"/>
        <lane id="1510000#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="78.71" shape="202.54,73.40 281.24,74.73"/>
        <lane id="1510000#2_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="78.71" shape="202.44,76.59 281.19,77.93"/>
    </edge>
    <edge id="1510001" from="1510004" to="1510000" name="Via highway_fast 02 2" priority="9" type="highway.motorway_link" spreadType="center" shape="1.59,0.00 31.26,25.50 60.92,50.99 85.76,65.41 110.85,65.44">
        <lane id="1510001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="130.44" shape="1.59,0.00 31.26,25.50 60.92,50.99 85.76,65.41 109.25,65.44"/>
    </edge>
    <edge id="1510002" from="1510001" to="1510010" name="Via highway_fast 02 3" priority="9" type="highway.motorway_link" spreadType="center" shape="201.11,66.97 226.18,67.79 251.49,54.22 282.00,29.75">
        <lane id="1510002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="91.27" shape="202.75,67.02 226.18,67.79 251.49,54.22 282.00,29.75"/>
    </edge>
    <edge id="1510003" from="1510011" to="1510012" name="Via highway_fast 02 4" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1510003_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="280.87" shape="280.78,101.92 -0.05,97.17"/>
        <lane id="1510003_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="280.87" shape="280.83,98.72 -0.00,93.97"/>
        <lane id="1510003_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="36.11" length="280.87" shape="280.88,95.52 0.05,90.77"/>
    </edge>

    <junction id="1510000" type="priority" x="110.74" y="71.84" incLanes="1510000#0_0 1510000#0_1 1510000#0_2 1510001_0" intLanes=":1510000_0_0 :1510000_0_1 :1510000_0_2 :1510000_3_0" shape="112.16,76.66 112.37,63.87 109.28,63.84 109.06,76.61">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1510001" type="priority" x="201.00" y="73.37" incLanes="1510000#1_0 1510000#1_1 1510000#1_2 1510000#1_3" intLanes=":1510001_0_0 :1510001_1_0 :1510001_1_1 :1510001_1_2" shape="202.38,78.19 202.80,65.43 199.60,65.35 199.38,78.14">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1510002" type="dead_end" x="0.41" y="69.97" incLanes="" intLanes="" shape="0.33,74.77 0.49,65.17"/>
    <junction id="1510003" type="dead_end" x="281.24" y="74.73" incLanes="1510000#2_0 1510000#2_1 1510000#2_2" intLanes="" shape="281.32,69.93 281.16,79.53"/>
    <junction id="1510004" type="dead_end" x="1.59" y="0.00" incLanes="" intLanes="" shape="0.55,1.21 2.63,-1.21"/>
    <junction id="1510010" type="dead_end" x="282.00" y="29.75" incLanes="1510002_0" intLanes="" shape="281.00,28.50 283.00,31.00"/>
    <junction id="1510011" type="dead_end" x="280.83" y="98.72" incLanes="" intLanes="" shape="280.91,93.92 280.75,103.52"/>
    <junction id="1510012" type="dead_end" x="0.00" y="93.97" incLanes="1510003_0 1510003_1 1510003_2" intLanes="" shape="-0.08,98.77 0.08,89.17"/>

    <connection from="1510000#0" to="1510000#1" fromLane="0" toLane="1" via=":1510000_0_0" dir="s" state="M"/>
    <connection from="1510000#0" to="1510000#1" fromLane="1" toLane="2" via=":1510000_0_1" dir="s" state="M"/>
    <connection from="1510000#0" to="1510000#1" fromLane="2" toLane="3" via=":1510000_0_2" dir="s" state="M"/>
    <connection from="1510000#1" to="1510002" fromLane="0" toLane="0" via=":1510001_0_0" dir="s" state="M"/>
    <connection from="1510000#1" to="1510000#2" fromLane="1" toLane="0" via=":1510001_1_0" dir="s" state="M"/>
    <connection from="1510000#1" to="1510000#2" fromLane="2" toLane="1" via=":1510001_1_1" dir="s" state="M"/>
    <connection from="1510000#1" to="1510000#2" fromLane="3" toLane="2" via=":1510001_1_2" dir="s" state="M"/>
    <connection from="1510001" to="1510000#1" fromLane="0" toLane="0" via=":1510000_3_0" dir="s" state="M"/>

    <connection from=":1510000_0" to="1510000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1510000_0" to="1510000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1510000_0" to="1510000#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1510000_3" to="1510000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1510001_0" to="1510002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1510001_1" to="1510000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1510001_1" to="1510000#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1510001_1" to="1510000#2" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
