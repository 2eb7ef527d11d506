<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_fast_01, osm/parma.osm cropped to bbox 10.3700990,44.7610920,10.3739010,44.7637910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-608440.05,-4957426.14" convBoundary="0.00,0.00,281.85,60.97" origBoundary="10.370226,44.761965,10.373774,44.762513" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1500000#0-AddedOffRampNode_0" function="internal">
        <lane id=":1500000#0-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="8.27" shape="96.90,40.27 99.37,39.81 100.93,38.74 102.48,37.66 104.95,37.20"/>
        <lane id=":1500000#0-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="8.27" shape="96.90,40.27 104.90,40.40"/>
        <lane id=":1500000#0-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="8.27" shape="96.85,43.47 104.85,43.60"/>
    </edge>
    <edge id=":1500001_0" function="internal">
        <lane id=":1500001_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="23.62" length="2.79" shape="199.55,38.80 202.34,38.78"/>
    </edge>
    <edge id=":1500001_1" function="internal">
        <lane id=":1500001_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.02" shape="199.49,42.00 202.44,42.05"/>
        <lane id=":1500001_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="3.02" shape="199.44,45.20 202.53,45.25"/>
    </edge>

    <edge id="1500000#0" from="1500002" to="1500000#0-AddedOffRampNode" name="Via highway_fast 01 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1500000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="96.62" shape="0.30,38.64 96.90,40.27"/>
        <lane id="1500000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="96.62" shape="0.24,41.84 96.85,43.47"/>
    </edge>
    <edge id="1500000#0-AddedOffRampEdge" from="1500000#0-AddedOffRampNode" to="1500001" name="Via highway_fast 01 1" priority="14" type="highway.motorway" spreadType="center" shape="100.90,40.34 200.89,42.02">
        <lane id="1500000#0-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="94.60" shape="104.95,37.20 199.55,38.80"/>
        <lane id="1500000#0-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="94.60" shape="104.90,40.40 199.49,42.00"/>
        <lane id="1500000#0-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="94.60" shape="104.85,43.60 199.44,45.20"/>
    </edge>
    <edge id="1500000#1" from="1500001" to="1500003" name="Via highway_fast 01 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1500000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="78.62" shape="202.44,42.05 281.12,43.38"/>
        <lane id="1500000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="78.62" shape="202.53,45.25 281.06,46.58"/>
    </edge>
    <edge id="1500001" from="1500001" to="1500006" name="Via highway_fast 01 2" priority="9" type="highway.motorway_link" spreadType="center" shape="200.94,38.82 226.03,38.05 251.34,24.47 281.85,0.00">
        <lane id="1500001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="91.54" shape="202.34,38.78 226.03,38.05 251.34,24.47 281.85,0.00"/>
    </edge>
    <edge id="1500002" from="1500007" to="1500008" name="Via highway_fast 01 3" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1500002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="280.86" shape="280.79,62.57 -0.03,57.84"/>
        <lane id="1500002_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="30.56" length="280.86" shape="280.85,59.37 0.03,54.64"/>
    </edge>

    <junction id="1500000#0-AddedOffRampNode" type="priority" x="100.87" y="41.94" incLanes="1500000#0_0 1500000#0_1" intLanes=":1500000#0-AddedOffRampNode_0_0 :1500000#0-AddedOffRampNode_0_1 :1500000#0-AddedOffRampNode_0_2" shape="104.82,45.20 104.98,35.60 101.94,36.38 99.97,37.89 98.72,38.46 96.93,38.67 96.82,45.07">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1500001" type="priority" x="200.86" y="43.62" incLanes="1500000#0-AddedOffRampEdge_0 1500000#0-AddedOffRampEdge_1 1500000#0-AddedOffRampEdge_2" intLanes=":1500001_0_0 :1500001_1_0 :1500001_1_1" shape="202.58,46.85 202.29,37.18 199.57,37.20 199.41,46.80">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1500002" type="dead_end" x="0.27" y="40.24" incLanes="" intLanes="" shape="0.22,43.44 0.32,37.04"/>
    <junction id="1500003" type="dead_end" x="281.09" y="44.98" incLanes="1500000#1_0 1500000#1_1" intLanes="" shape="281.14,41.78 281.04,48.18"/>
    <junction id="1500006" type="dead_end" x="281.85" y="0.00" incLanes="1500001_0" intLanes="" shape="280.85,-1.25 282.85,1.25"/>
    <junction id="1500007" type="dead_end" x="280.82" y="60.97" incLanes="" intLanes="" shape="280.87,57.77 280.77,64.17"/>
    <junction id="1500008" type="dead_end" x="0.00" y="56.24" incLanes="1500002_0 1500002_1" intLanes="" shape="-0.05,59.44 0.05,53.04"/>

    <connection from="1500000#0" to="1500000#0-AddedOffRampEdge" fromLane="0" toLane="0" via=":1500000#0-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="1500000#0" to="1500000#0-AddedOffRampEdge" fromLane="0" toLane="1" via=":1500000#0-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="1500000#0" to="1500000#0-AddedOffRampEdge" fromLane="1" toLane="2" via=":1500000#0-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="1500000#0-AddedOffRampEdge" to="1500001" fromLane="0" toLane="0" via=":1500001_0_0" dir="s" state="M"/>
    <connection from="1500000#0-AddedOffRampEdge" to="1500000#1" fromLane="1" toLane="0" via=":1500001_1_0" dir="s" state="M"/>
    <connection from="1500000#0-AddedOffRampEdge" to="1500000#1" fromLane="2" toLane="1" via=":1500001_1_1" dir="s" state="M"/>

    <connection from=":1500000#0-AddedOffRampNode_0" to="1500000#0-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1500000#0-AddedOffRampNode_0" to="1500000#0-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1500000#0-AddedOffRampNode_0" to="1500000#0-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1500001_0" to="1500001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1500001_1" to="1500000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1500001_1" to="1500000#1" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
