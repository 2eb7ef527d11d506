<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_06, osm/parma.osm cropped to bbox 10.3700990,44.7648710,10.3739010,44.7675700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-608433.30,-4957841.94" convBoundary="0.00,0.00,281.58,44.99" origBoundary="10.370226,44.765708,10.373774,44.766113" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1450000#0-AddedOffRampNode_0" function="internal">
        <lane id=":1450000#0-AddedOffRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.20" shape="96.65,38.68 99.12,38.22 100.68,37.15 102.23,36.07 104.70,35.61"/>
        <lane id=":1450000#0-AddedOffRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.20" shape="96.65,38.68 104.65,38.81"/>
        <lane id=":1450000#0-AddedOffRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.20" shape="96.59,41.88 104.59,42.01"/>
        <lane id=":1450000#0-AddedOffRampNode_0_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.20" shape="96.54,45.08 104.54,45.21"/>
    </edge>
    <edge id=":1450001_0" function="internal">
        <lane id=":1450001_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="3.18" shape="199.15,37.21 202.33,37.29"/>
    </edge>
    <edge id=":1450001_1" function="internal">
        <lane id=":1450001_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.08" shape="199.10,40.40 202.23,40.46"/>
        <lane id=":1450001_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.08" shape="199.04,43.60 202.12,43.66"/>
        <lane id=":1450001_1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.08" shape="198.99,46.80 202.02,46.85"/>
    </edge>

    <edge id="1450000#0" from="1450002" to="1450000#0-AddedOffRampNode" name="Via highway 06 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1450000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="96.61" shape="0.05,37.05 96.65,38.68"/>
        <lane id="1450000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="96.61" shape="-0.00,40.25 96.59,41.88"/>
        <lane id="1450000#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="96.61" shape="-0.05,43.45 96.54,45.08"/>
    </edge>
    <edge id="1450000#0-AddedOffRampEdge" from="1450000#0-AddedOffRampNode" to="1450001" name="Via highway 06 1" priority="14" type="highway.motorway" spreadType="center" shape="100.62,40.35 200.61,42.03">
        <lane id="1450000#0-AddedOffRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.46" shape="104.70,35.61 199.15,37.21"/>
        <lane id="1450000#0-AddedOffRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.46" shape="104.65,38.81 199.10,40.40"/>
        <lane id="1450000#0-AddedOffRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.46" shape="104.59,42.01 199.04,43.60"/>
        <lane id="1450000#0-AddedOffRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.46" shape="104.54,45.21 198.99,46.80"/>
    </edge>
    <edge id="1450000#1" from="1450001" to="1450003" name="Via highway 06 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1450000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="78.71" shape="202.23,40.46 280.87,41.79"/>
        <lane id="1450000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="78.71" shape="202.12,43.66 280.82,44.99"/>
        <lane id="1450000#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="78.71" shape="202.02,46.85 280.77,48.19"/>
    </edge>
    <edge id="1450001" from="1450001" to="1450006" name="Via highway 06 2" priority="9" type="highway.motorway_link" spreadType="center" shape="200.69,37.23 225.76,38.06 251.07,24.49 281.58,0.00">
        <lane id="1450001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="91.28" shape="202.33,37.29 225.76,38.06 251.07,24.49 281.58,-0.00"/>
    </edge>

    <junction id="1450000#0-AddedOffRampNode" type="priority" x="100.59" y="41.95" incLanes="1450000#0_0 1450000#0_1 1450000#0_2" intLanes=":1450000#0-AddedOffRampNode_0_0 :1450000#0-AddedOffRampNode_0_1 :1450000#0-AddedOffRampNode_0_2 :1450000#0-AddedOffRampNode_0_3" shape="104.51,46.81 104.73,34.01 101.68,34.79 99.72,36.30 98.47,36.87 96.68,37.08 96.51,46.68">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1450001" type="priority" x="200.58" y="43.63" incLanes="1450000#0-AddedOffRampEdge_0 1450000#0-AddedOffRampEdge_1 1450000#0-AddedOffRampEdge_2 1450000#0-AddedOffRampEdge_3" intLanes=":1450001_0_0 :1450001_1_0 :1450001_1_1 :1450001_1_2" shape="201.96,48.45 202.39,35.69 199.18,35.61 198.96,48.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1450002" type="dead_end" x="0.00" y="40.25" incLanes="" intLanes="" shape="-0.08,45.05 0.08,35.45"/>
    <junction id="1450003" type="dead_end" x="280.82" y="44.99" incLanes="1450000#1_0 1450000#1_1 1450000#1_2" intLanes="" shape="280.90,40.19 280.74,49.79"/>
    <junction id="1450006" type="dead_end" x="281.58" y="0.00" incLanes="1450001_0" intLanes="" shape="280.58,-1.25 282.58,1.25"/>

    <connection from="1450000#0" to="1450000#0-AddedOffRampEdge" fromLane="0" toLane="0" via=":1450000#0-AddedOffRampNode_0_0" dir="s" state="M"/>
    <connection from="1450000#0" to="1450000#0-AddedOffRampEdge" fromLane="0" toLane="1" via=":1450000#0-AddedOffRampNode_0_1" dir="s" state="M"/>
    <connection from="1450000#0" to="1450000#0-AddedOffRampEdge" fromLane="1" toLane="2" via=":1450000#0-AddedOffRampNode_0_2" dir="s" state="M"/>
    <connection from="1450000#0" to="1450000#0-AddedOffRampEdge" fromLane="2" toLane="3" via=":1450000#0-AddedOffRampNode_0_3" dir="s" state="M"/>
    <connection from="1450000#0-AddedOffRampEdge" to="1450001" fromLane="0" toLane="0" via=":1450001_0_0" dir="s" state="M"/>
    <connection from="1450000#0-AddedOffRampEdge" to="1450000#1" fromLane="1" toLane="0" via=":1450001_1_0" dir="s" state="M"/>
    <connection from="1450000#0-AddedOffRampEdge" to="1450000#1" fromLane="2" toLane="1" via=":1450001_1_1" dir="s" state="M"/>
    <connection from="1450000#0-AddedOffRampEdge" to="1450000#1" fromLane="3" toLane="2" via=":1450001_1_2" dir="s" state="M"/>

    <connection from=":1450000#0-AddedOffRampNode_0" to="1450000#0-AddedOffRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1450000#0-AddedOffRampNode_0" to="1450000#0-AddedOffRampEdge" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1450000#0-AddedOffRampNode_0" to="1450000#0-AddedOffRampEdge" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1450000#0-AddedOffRampNode_0" to="1450000#0-AddedOffRampEdge" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":1450001_0" to="1450001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1450001_1" to="1450000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1450001_1" to="1450000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1450001_1" to="1450000#1" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
