<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_fast_04, osm/parma.osm cropped to bbox 10.3860690,44.7610920,10.3898710,44.7637910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-609703.85,-4957413.82" convBoundary="0.00,0.00,281.24,98.76" origBoundary="10.386196,44.761704,10.389744,44.762549" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1530000_0" function="internal">
        <lane id=":1530000_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.10" shape="109.19,68.62 112.29,68.68"/>
        <lane id=":1530000_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.10" shape="109.14,71.82 112.24,71.88"/>
        <lane id=":1530000_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.10" shape="109.09,75.02 112.18,75.08"/>
    </edge>
    <edge id=":1530000_3" function="internal">
        <lane id=":1530000_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.62" length="3.10" shape="109.25,65.45 112.35,65.48"/>
    </edge>
    <edge id=":1530000#1-AddedOnRampNode_0" function="internal">
        <lane id=":1530000#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="8.00" shape="206.78,70.29 214.78,70.43"/>
        <lane id=":1530000#1-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="8.00" shape="206.73,73.49 214.72,73.62"/>
        <lane id=":1530000#1-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="8.00" shape="206.67,76.69 214.67,76.82"/>
    </edge>

    <edge id="1530000#0" from="1530002" to="1530000" name="Via highway_fast 04 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1530000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="108.75" shape="0.46,66.77 109.19,68.62"/>
        <lane id="1530000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="108.75" shape="0.41,69.97 109.14,71.82"/>
        <lane id="1530000#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="108.75" shape="0.36,73.17 109.09,75.02"/>
    </edge>
    <edge id="1530000#1" from="1530000#1-AddedOnRampNode" to="1530003" name="Via highway_fast 04 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1530000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="66.52" shape="214.78,70.43 281.29,71.56"/>
        <lane id="1530000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="66.52" shape="214.72,73.62 281.24,74.76"/>
        <lane id="1530000#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="66.52" shape="214.67,76.82 281.19,77.96"/>
    </edge>
    <edge id="1530000#1-AddedOnRampEdge" from="1530000" to="1530000#1-AddedOnRampNode" name="Via highway_fast 04 1" priority="14" type="highway.motorway" spreadType="center" shape="110.77,70.25 210.75,71.96">
        <lane id="1530000#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="94.50" acceleration="1" shape="112.35,65.48 206.84,67.09"/>
        <lane id="1530000#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="94.50" shape="112.29,68.68 206.78,70.29"/>
        <lane id="1530000#1-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="94.50" shape="112.24,71.88 206.73,73.49"/>
        <lane id="1530000#1-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="94.50" shape="112.18,75.08 206.67,76.69"/>
    </edge>
    <edge id="1530001" from="1530004" to="1530000" name="Via highway_fast 04 2" priority="9" type="highway.motorway_link" spreadType="center" shape="1.60,0.00 31.26,25.51 60.93,51.00 85.76,65.43 110.85,65.45">
        <lane id="1530001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="130.44" shape="1.60,0.00 31.26,25.51 60.93,51.00 85.76,65.43 109.25,65.45"/>
    </edge>
    <edge id="1530002" from="1530008" to="1530009" name="Via highway_fast 04 3" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1530002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="280.87" shape="280.78,101.96 -0.05,97.17"/>
        <lane id="1530002_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="280.87" shape="280.83,98.76 0.00,93.97"/>
        <lane id="1530002_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="280.87" shape="280.88,95.56 0.05,90.77"/>
    </edge>

    <junction id="1530000" type="priority" x="110.74" y="71.85" incLanes="1530000#0_0 1530000#0_1 1530000#0_2 1530001_0" intLanes=":1530000_0_0 :1530000_0_1 :1530000_0_2 :1530000_3_0" shape="112.15,76.67 112.37,63.88 109.28,63.85 109.06,76.62">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1530000#1-AddedOnRampNode" type="priority" x="210.73" y="73.56" incLanes="1530000#1-AddedOnRampEdge_0 1530000#1-AddedOnRampEdge_1 1530000#1-AddedOnRampEdge_2 1530000#1-AddedOnRampEdge_3" intLanes=":1530000#1-AddedOnRampNode_0_0 :1530000#1-AddedOnRampNode_0_1 :1530000#1-AddedOnRampNode_0_2" shape="214.64,78.42 214.81,68.83 211.79,67.94 209.88,66.37 208.65,65.76 206.86,65.49 206.64,78.29">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1530002" type="dead_end" x="0.41" y="69.97" incLanes="" intLanes="" shape="0.33,74.77 0.49,65.17"/>
    <junction id="1530003" type="dead_end" x="281.24" y="74.76" incLanes="1530000#1_0 1530000#1_1 1530000#1_2" intLanes="" shape="281.32,69.96 281.16,79.56"/>
    <junction id="1530004" type="dead_end" x="1.60" y="0.00" incLanes="" intLanes="" shape="0.56,1.21 2.64,-1.21"/>
    <junction id="1530008" type="dead_end" x="280.83" y="98.76" incLanes="" intLanes="" shape="280.91,93.96 280.75,103.56"/>
    <junction id="1530009" type="dead_end" x="0.00" y="93.97" incLanes="1530002_0 1530002_1 1530002_2" intLanes="" shape="-0.08,98.77 0.08,89.17"/>

    <connection from="1530000#0" to="1530000#1-AddedOnRampEdge" fromLane="0" toLane="1" via=":1530000_0_0" dir="s" state="M"/>
    <connection from="1530000#0" to="1530000#1-AddedOnRampEdge" fromLane="1" toLane="2" via=":1530000_0_1" dir="s" state="M"/>
    <connection from="1530000#0" to="1530000#1-AddedOnRampEdge" fromLane="2" toLane="3" via=":1530000_0_2" dir="s" state="M"/>
    <connection from="1530000#1-AddedOnRampEdge" to="1530000#1" fromLane="1" toLane="0" via=":1530000#1-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="1530000#1-AddedOnRampEdge" to="1530000#1" fromLane="2" toLane="1" via=":1530000#1-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="1530000#1-AddedOnRampEdge" to="1530000#1" fromLane="3" toLane="2" via=":1530000#1-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="1530001" to="1530000#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":1530000_3_0" dir="s" state="M"/>

    <connection from=":1530000_0" to="1530000#1-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1530000_0" to="1530000#1-AddedOnRampEdge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1530000_0" to="1530000#1-AddedOnRampEdge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1530000_3" to="1530000#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1530000#1-AddedOnRampNode_0" to="1530000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1530000#1-AddedOnRampNode_0" to="1530000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1530000#1-AddedOnRampNode_0" to="1530000#1" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
