<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_01, osm/parma.osm cropped to bbox 10.3700990,44.7686500,10.3739010,44.7713500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-608425.88,-4958236.03" convBoundary="0.00,0.00,281.10,90.70" origBoundary="10.370226,44.769298,10.373774,44.770072" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1400000_0" function="internal">
        <lane id=":1400000_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="3.00" shape="109.16,66.93 112.15,67.06"/>
    </edge>
    <edge id=":1400000_1" function="internal">
        <lane id=":1400000_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.00" shape="109.10,70.20 112.10,70.26"/>
        <lane id=":1400000_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.00" shape="109.05,73.40 112.04,73.45"/>
    </edge>
    <edge id=":1400000#1-AddedOnRampNode_0" function="internal">
        <lane id=":1400000#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.00" shape="206.61,71.85 214.61,71.99"/>
        <lane id=":1400000#1-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.00" shape="206.56,75.05 214.56,75.19"/>
    </edge>

    <edge id="1400000#0" from="1400002" to="1400000" name="Via highway 01 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1400000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="108.82" shape="0.30,68.37 109.10,70.20"/>
        <lane id="1400000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="108.82" shape="0.24,71.57 109.05,73.40"/>
    </edge>
    <edge id="1400000#1" from="1400000#1-AddedOnRampNode" to="1400003" name="Via highway 01 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1400000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="66.52" shape="214.61,71.99 281.13,73.11"/>
        <lane id="1400000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="66.52" shape="214.56,75.19 281.07,76.31"/>
    </edge>
    <edge id="1400000#1-AddedOnRampEdge" from="1400000" to="1400000#1-AddedOnRampNode" name="Via highway 01 1" priority="14" type="highway.motorway" spreadType="center" shape="110.63,70.23 210.61,71.92">
        <lane id="1400000#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.53" acceleration="1" shape="112.15,67.06 206.67,68.65"/>
        <lane id="1400000#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.53" shape="112.10,70.26 206.61,71.85"/>
        <lane id="1400000#1-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.53" shape="112.04,73.45 206.56,75.05"/>
    </edge>
    <edge id="1400001" from="1400004" to="1400000" name="Via highway 01 2" priority="9" type="highway.motorway_link" spreadType="center" shape="1.45,0.00 31.12,25.50 60.79,50.99 85.63,65.41 110.68,67.03">
        <lane id="1400001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="130.53" shape="1.45,0.00 31.12,25.50 60.79,50.99 85.63,65.41 109.16,66.93"/>
    </edge>
    <edge id="1400002" from="1400008" to="1400009" name="Via highway 01 3" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1400002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="280.87" shape="280.80,92.30 -0.03,87.57"/>
        <lane id="1400002_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="280.87" shape="280.86,89.10 0.03,84.37"/>
    </edge>

    <junction id="1400000" type="priority" x="110.60" y="71.83" incLanes="1400001_0 1400000#0_0 1400000#0_1" intLanes=":1400000_0_0 :1400000_1_0 :1400000_1_1" shape="112.02,75.05 112.18,65.46 109.18,65.33 109.02,75.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1400000#1-AddedOnRampNode" type="priority" x="210.59" y="73.52" incLanes="1400000#1-AddedOnRampEdge_0 1400000#1-AddedOnRampEdge_1 1400000#1-AddedOnRampEdge_2" intLanes=":1400000#1-AddedOnRampNode_0_0 :1400000#1-AddedOnRampNode_0_1" shape="214.53,76.79 214.64,70.39 211.62,69.51 209.71,67.93 208.48,67.32 206.69,67.05 206.53,76.65">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1400002" type="dead_end" x="0.27" y="69.97" incLanes="" intLanes="" shape="0.22,73.17 0.32,66.77"/>
    <junction id="1400003" type="dead_end" x="281.10" y="74.71" incLanes="1400000#1_0 1400000#1_1" intLanes="" shape="281.15,71.51 281.05,77.91"/>
    <junction id="1400004" type="dead_end" x="1.45" y="0.00" incLanes="" intLanes="" shape="0.41,1.21 2.49,-1.21"/>
    <junction id="1400008" type="dead_end" x="280.83" y="90.70" incLanes="" intLanes="" shape="280.88,87.50 280.78,93.90"/>
    <junction id="1400009" type="dead_end" x="0.00" y="85.97" incLanes="1400002_0 1400002_1" intLanes="" shape="-0.05,89.17 0.05,82.77"/>

    <connection from="1400000#0" to="1400000#1-AddedOnRampEdge" fromLane="0" toLane="1" via=":1400000_1_0" dir="s" state="M"/>
    <connection from="1400000#0" to="1400000#1-AddedOnRampEdge" fromLane="1" toLane="2" via=":1400000_1_1" dir="s" state="M"/>
    <connection from="1400000#1-AddedOnRampEdge" to="1400000#1" fromLane="1" toLane="0" via=":1400000#1-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="1400000#1-AddedOnRampEdge" to="1400000#1" fromLane="2" toLane="1" via=":1400000#1-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="1400001" to="1400000#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":1400000_0_0" dir="s" state="M"/>

    <connection from=":1400000_0" to="1400000#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1400000_1" to="1400000#1-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1400000_1" to="1400000#1-AddedOnRampEdge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1400000#1-AddedOnRampNode_0" to="1400000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1400000#1-AddedOnRampNode_0" to="1400000#1" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
