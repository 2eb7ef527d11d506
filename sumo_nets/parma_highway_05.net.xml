<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_05, osm/parma.osm cropped to bbox 10.3913920,44.7686500,10.3951950,44.7713500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-610110.77,-4958260.63" convBoundary="0.00,0.00,281.24,98.78" origBoundary="10.391519,44.769262,10.395068,44.770108" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1440000_0" function="internal">
        <lane id=":1440000_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.10" shape="109.19,68.63 112.28,68.69"/>
        <lane id=":1440000_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.10" shape="109.13,71.83 112.23,71.89"/>
        <lane id=":1440000_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="3.10" shape="109.08,75.03 112.17,75.09"/>
    </edge>
    <edge id=":1440000_3" function="internal">
        <lane id=":1440000_3_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="20.84" length="3.10" shape="109.24,65.46 112.34,65.49"/>
    </edge>
    <edge id=":1440000#1-AddedOnRampNode_0" function="internal">
        <lane id=":1440000#1-AddedOnRampNode_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.00" shape="206.77,70.30 214.77,70.44"/>
        <lane id=":1440000#1-AddedOnRampNode_0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.00" shape="206.72,73.50 214.71,73.64"/>
        <lane id=":1440000#1-AddedOnRampNode_0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="8.00" shape="206.66,76.70 214.66,76.84"/>
    </edge>

    <edge id="1440000#0" from="1440002" to="1440000" name="Via highway 05 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1440000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="108.74" shape="0.46,66.77 109.19,68.63"/>
        <lane id="1440000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="108.74" shape="0.41,69.97 109.13,71.83"/>
        <lane id="1440000#0_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="108.74" shape="0.36,73.17 109.08,75.03"/>
    </edge>
    <edge id="1440000#1" from="1440000#1-AddedOnRampNode" to="1440003" name="Via highway 05 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1440000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="66.54" shape="214.77,70.44 281.29,71.58"/>
        <lane id="1440000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="66.54" shape="214.71,73.64 281.24,74.78"/>
        <lane id="1440000#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="66.54" shape="214.66,76.84 281.19,77.98"/>
    </edge>
    <edge id="1440000#1-AddedOnRampEdge" from="1440000" to="1440000#1-AddedOnRampNode" name="Via highway 05 1" priority="14" type="highway.motorway" spreadType="center" shape="110.76,70.26 210.74,71.97">
        <lane id="1440000#1-AddedOnRampEdge_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.50" acceleration="1" shape="112.34,65.49 206.83,67.10"/>
        <lane id="1440000#1-AddedOnRampEdge_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.50" shape="112.28,68.69 206.77,70.30"/>
        <lane id="1440000#1-AddedOnRampEdge_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.50" shape="112.23,71.89 206.72,73.50"/>
        <lane id="1440000#1-AddedOnRampEdge_3" index="3" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="94.50" shape="112.17,75.09 206.66,76.70"/>
    </edge>
    <edge id="1440001" from="1440004" to="1440000" name="Via highway 05 2" priority="9" type="highway.motorway_link" spreadType="center" shape="1.61,0.00 31.27,25.51 60.92,51.02 85.76,65.43 110.84,65.46">
        <lane id="1440001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="130.43" shape="1.61,0.00 31.27,25.51 60.92,51.02 85.76,65.43 109.24,65.46"/>
    </edge>
    <edge id="1440002" from="1440008" to="1440009" name="Via highway 05 3" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1440002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="280.86" shape="280.77,101.98 -0.05,97.17"/>
        <lane id="1440002_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="280.86" shape="280.82,98.78 -0.00,93.97"/>
        <lane id="1440002_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="25.00" length="280.86" shape="280.87,95.58 0.05,90.77"/>
    </edge>

    <junction id="1440000" type="priority" x="110.73" y="71.86" incLanes="1440000#0_0 1440000#0_1 1440000#0_2 1440001_0" intLanes=":1440000_0_0 :1440000_0_1 :1440000_0_2 :1440000_3_0" shape="112.14,76.68 112.36,63.89 109.27,63.86 109.05,76.63">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1440000#1-AddedOnRampNode" type="priority" x="210.72" y="73.57" incLanes="1440000#1-AddedOnRampEdge_0 1440000#1-AddedOnRampEdge_1 1440000#1-AddedOnRampEdge_2 1440000#1-AddedOnRampEdge_3" intLanes=":1440000#1-AddedOnRampNode_0_0 :1440000#1-AddedOnRampNode_0_1 :1440000#1-AddedOnRampNode_0_2" shape="214.63,78.44 214.80,68.84 211.78,67.96 209.87,66.39 208.64,65.77 206.85,65.50 206.63,78.30">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1440002" type="dead_end" x="0.41" y="69.97" incLanes="" intLanes="" shape="0.33,74.77 0.49,65.17"/>
    <junction id="1440003" type="dead_end" x="281.24" y="74.78" incLanes="1440000#1_0 1440000#1_1 1440000#1_2" intLanes="" shape="281.32,69.98 281.16,79.58"/>
    <junction id="1440004" type="dead_end" x="1.61" y="0.00" incLanes="" intLanes="" shape="0.57,1.21 2.65,-1.21"/>
    <junction id="1440008" type="dead_end" x="280.82" y="98.78" incLanes="" intLanes="" shape="280.90,93.98 280.74,103.58"/>
    <junction id="1440009" type="dead_end" x="0.00" y="93.97" incLanes="1440002_0 1440002_1 1440002_2" intLanes="" shape="-0.08,98.77 0.08,89.17"/>

    <connection from="1440000#0" to="1440000#1-AddedOnRampEdge" fromLane="0" toLane="1" via=":1440000_0_0" dir="s" state="M"/>
    <connection from="1440000#0" to="1440000#1-AddedOnRampEdge" fromLane="1" toLane="2" via=":1440000_0_1" dir="s" state="M"/>
    <connection from="1440000#0" to="1440000#1-AddedOnRampEdge" fromLane="2" toLane="3" via=":1440000_0_2" dir="s" state="M"/>
    <connection from="1440000#1-AddedOnRampEdge" to="1440000#1" fromLane="1" toLane="0" via=":1440000#1-AddedOnRampNode_0_0" dir="s" state="M"/>
    <connection from="1440000#1-AddedOnRampEdge" to="1440000#1" fromLane="2" toLane="1" via=":1440000#1-AddedOnRampNode_0_1" dir="s" state="M"/>
    <connection from="1440000#1-AddedOnRampEdge" to="1440000#1" fromLane="3" toLane="2" via=":1440000#1-AddedOnRampNode_0_2" dir="s" state="M"/>
    <connection from="1440001" to="1440000#1-AddedOnRampEdge" fromLane="0" toLane="0" via=":1440000_3_0" dir="s" state="M"/>

    <connection from=":1440000_0" to="1440000#1-AddedOnRampEdge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1440000_0" to="1440000#1-AddedOnRampEdge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1440000_0" to="1440000#1-AddedOnRampEdge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1440000_3" to="1440000#1-AddedOnRampEdge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1440000#1-AddedOnRampNode_0" to="1440000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1440000#1-AddedOnRampNode_0" to="1440000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1440000#1-AddedOnRampNode_0" to="1440000#1" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
