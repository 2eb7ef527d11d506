<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_02, osm/parma.osm cropped to bbox 10.3754220,44.7686500,10.3792250,44.7713500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-608847.12,-4958272.89" convBoundary="0.00,0.00,281.86,60.97" origBoundary="10.375549,44.769523,10.379098,44.770072" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1410000#0-AddedOffRampNode_0" function="internal">
        <lane id=":1410000#0-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="8.27" shape="96.90,40.26 99.37,39.80 100.93,38.73 102.49,37.65 104.96,37.19"/>
        <lane id=":1410000#0-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="8.27" shape="96.90,40.26 104.90,40.39"/>
        <lane id=":1410000#0-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="8.27" shape="96.85,43.46 104.85,43.59"/>
    </edge>
    <edge id=":1410001_0" function="internal">
        <lane id=":1410001_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.45" length="3.08" shape="199.40,38.79 202.48,38.77"/>
    </edge>
    <edge id=":1410001_1" function="internal">
        <lane id=":1410001_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.08" shape="199.35,41.99 202.43,42.05"/>
        <lane id=":1410001_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="3.08" shape="199.29,45.19 202.37,45.25"/>
    </edge>

    <edge id="1410000#0" from="1410002" to="1410000#0-AddedOffRampNode" name="Via highway 02 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1410000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="96.62" shape="0.30,38.62 96.90,40.26"/>
        <lane id="1410000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="96.62" shape="0.24,41.82 96.85,43.46"/>
    </edge>
    <edge id="1410000#0-AddedOffRampEdge" from="1410000#0-AddedOffRampNode" to="1410001" name="Via highway 02 1" priority="14" type="highway.motorway" spreadType="center" shape="100.90,40.33 200.89,42.02">
        <lane id="1410000#0-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="94.46" shape="104.96,37.19 199.40,38.79"/>
        <lane id="1410000#0-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="94.46" shape="104.90,40.39 199.35,41.99"/>
        <lane id="1410000#0-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="94.46" shape="104.85,43.59 199.29,45.19"/>
    </edge>
    <edge id="1410000#1" from="1410001" to="1410003" name="Via highway 02 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1410000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="78.71" shape="202.43,42.05 281.13,43.38"/>
        <lane id="1410000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="78.71" shape="202.37,45.25 281.07,46.58"/>
    </edge>
    <edge id="1410001" from="1410001" to="1410006" name="Via highway 02 2" priority="9" type="highway.motorway_link" spreadType="center" shape="200.94,38.82 226.04,38.04 251.35,24.47 281.86,0.00">
        <lane id="1410001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="91.40" shape="202.48,38.77 226.04,38.04 251.35,24.47 281.86,0.00"/>
    </edge>
    <edge id="1410002" from="1410007" to="1410008" name="Via highway 02 3" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1410002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="280.86" shape="280.79,62.57 -0.03,57.82"/>
        <lane id="1410002_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.22" length="280.86" shape="280.85,59.37 0.03,54.62"/>
    </edge>

    <junction id="1410000#0-AddedOffRampNode" type="priority" x="100.87" y="41.93" incLanes="1410000#0_0 1410000#0_1" intLanes=":1410000#0-AddedOffRampNode_0_0 :1410000#0-AddedOffRampNode_0_1 :1410000#0-AddedOffRampNode_0_2" shape="104.82,45.19 104.98,35.59 101.94,36.37 99.97,37.88 98.72,38.45 96.93,38.66 96.82,45.06">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1410001" type="priority" x="200.86" y="43.62" incLanes="1410000#0-AddedOffRampEdge_0 1410000#0-AddedOffRampEdge_1 1410000#0-AddedOffRampEdge_2" intLanes=":1410001_0_0 :1410001_1_0 :1410001_1_1" shape="202.34,46.85 202.45,40.45 202.53,40.37 202.43,37.17 199.43,37.19 199.27,46.79">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1410002" type="dead_end" x="0.27" y="40.22" incLanes="" intLanes="" shape="0.22,43.42 0.32,37.02"/>
    <junction id="1410003" type="dead_end" x="281.10" y="44.98" incLanes="1410000#1_0 1410000#1_1" intLanes="" shape="281.15,41.78 281.05,48.18"/>
    <junction id="1410006" type="dead_end" x="281.86" y="0.00" incLanes="1410001_0" intLanes="" shape="280.86,-1.25 282.86,1.25"/>
    <junction id="1410007" type="dead_end" x="280.82" y="60.97" incLanes="" intLanes="" shape="280.87,57.77 280.77,64.17"/>
    <junction id="1410008" type="dead_end" x="0.00" y="56.22" incLanes="1410002_0 1410002_1" intLanes="" shape="-0.05,59.42 0.05,53.02"/>

    <connection from="1410000#0" to="1410000#0-AddedOffRampEdge" fromLane="0" toLane="0" via=":1410000#0-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="1410000#0" to="1410000#0-AddedOffRampEdge" fromLane="0" toLane="1" via=":1410000#0-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="1410000#0" to="1410000#0-AddedOffRampEdge" fromLane="1" toLane="2" via=":1410000#0-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="1410000#0-AddedOffRampEdge" to="1410001" fromLane="0" toLane="0" via=":1410001_0_0" dir="s" state="M"/>
    <connection from="1410000#0-AddedOffRampEdge" to="1410000#1" fromLane="1" toLane="0" via=":1410001_1_0" dir="s" state="M"/>
    <connection from="1410000#0-AddedOffRampEdge" to="1410000#1" fromLane="2" toLane="1" via=":1410001_1_1" dir="s" state="M"/>

    <connection from=":1410000#0-AddedOffRampNode_0" to="1410000#0-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1410000#0-AddedOffRampNode_0" to="1410000#0-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1410000#0-AddedOffRampNode_0" to="1410000#0-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1410001_0" to="1410001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1410001_1" to="1410000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1410001_1" to="1410000#1" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
