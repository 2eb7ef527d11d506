<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_04, osm/parma.osm cropped to bbox 10.3860690,44.7686500,10.3898710,44.7713500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.join tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-609689.87,-4958257.44" convBoundary="0.00,0.00,281.59,74.76" origBoundary="10.386196,44.769298,10.389745,44.769928" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1430000_0" function="internal">
        <lane id=":1430000_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="3.00" shape="108.88,66.95 111.87,67.08"/>
    </edge>
    <edge id=":1430000_1" function="internal">
        <lane id=":1430000_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.00" shape="108.82,70.22 111.82,70.28"/>
        <lane id=":1430000_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.00" shape="108.76,73.42 111.76,73.47"/>
    </edge>
    <edge id=":1430001_0" function="internal">
        <lane id=":1430001_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="22.23" length="2.79" shape="199.28,68.57 202.07,68.55"/>
    </edge>
    <edge id=":1430001_1" function="internal">
        <lane id=":1430001_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.02" shape="199.22,71.77 202.17,71.82"/>
        <lane id=":1430001_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="3.02" shape="199.17,74.97 202.26,75.02"/>
    </edge>

    <edge id="1430000#0" from="1430002" to="1430000" name="Via highway 04 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1430000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="108.81" shape="0.03,68.37 108.82,70.22"/>
        <lane id="1430000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="108.81" shape="-0.03,71.57 108.76,73.42"/>
    </edge>
    <edge id="1430000#1" from="1430000" to="1430001" name="Via highway 04 1" priority="14" type="highway.motorway" spreadType="center" shape="110.35,70.25 200.62,71.79">
        <lane id="1430000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="87.42" acceleration="1" shape="111.87,67.08 199.28,68.57"/>
        <lane id="1430000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="87.42" shape="111.82,70.28 199.22,71.77"/>
        <lane id="1430000#1_2" index="2" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="87.42" shape="111.76,73.47 199.17,74.97"/>
    </edge>
    <edge id="1430000#2" from="1430001" to="1430003" name="Via highway 04 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1430000#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="78.63" shape="202.17,71.82 280.86,73.16"/>
        <lane id="1430000#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="27.78" length="78.63" shape="202.26,75.02 280.80,76.36"/>
    </edge>
    <edge id="1430001" from="1430004" to="1430000" name="Via highway 04 2" priority="9" type="highway.motorway_link" spreadType="center" shape="1.19,0.00 30.85,25.51 60.52,51.00 85.35,65.43 110.40,67.05">
        <lane id="1430001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="130.53" shape="1.19,0.00 30.85,25.51 60.52,51.00 85.35,65.43 108.88,66.95"/>
    </edge>
    <edge id="1430002" from="1430001" to="1430010" name="Via highway 04 3" priority="9" type="highway.motorway_link" spreadType="center" shape="200.67,68.59 225.77,67.82 251.08,54.25 281.59,29.79">
        <lane id="1430002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="91.54" shape="202.07,68.55 225.77,67.82 251.08,54.25 281.59,29.79"/>
    </edge>

    <junction id="1430000" type="priority" x="110.32" y="71.85" incLanes="1430001_0 1430000#0_0 1430000#0_1" intLanes=":1430000_0_0 :1430000_1_0 :1430000_1_1" shape="111.74,75.07 111.90,65.48 108.90,65.35 108.74,75.02">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1430001" type="priority" x="200.59" y="73.39" incLanes="1430000#1_0 1430000#1_1 1430000#1_2" intLanes=":1430001_0_0 :1430001_1_0 :1430001_1_1" shape="202.31,76.62 202.02,66.95 199.30,66.97 199.14,76.57">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1430002" type="dead_end" x="0.00" y="69.97" incLanes="" intLanes="" shape="-0.05,73.17 0.05,66.77"/>
    <junction id="1430003" type="dead_end" x="280.83" y="74.76" incLanes="1430000#2_0 1430000#2_1" intLanes="" shape="280.88,71.56 280.78,77.96"/>
    <junction id="1430004" type="dead_end" x="1.19" y="0.00" incLanes="" intLanes="" shape="0.15,1.21 2.23,-1.21"/>
    <junction id="1430010" type="dead_end" x="281.59" y="29.79" incLanes="1430002_0" intLanes="" shape="280.59,28.54 282.59,31.04"/>

    <connection from="1430000#0" to="1430000#1" fromLane="0" toLane="1" via=":1430000_1_0" dir="s" state="M"/>
    <connection from="1430000#0" to="1430000#1" fromLane="1" toLane="2" via=":1430000_1_1" dir="s" state="M"/>
    <connection from="1430000#1" to="1430002" fromLane="0" toLane="0" via=":1430001_0_0" dir="s" state="M"/>
    <connection from="1430000#1" to="1430000#2" fromLane="1" toLane="0" via=":1430001_1_0" dir="s" state="M"/>
    <connection from="1430000#1" to="1430000#2" fromLane="2" toLane="1" via=":1430001_1_1" dir="s" state="M"/>
    <connection from="1430001" to="1430000#1" fromLane="0" toLane="0" via=":1430000_0_0" dir="s" state="M"/>

    <connection from=":1430000_0" to="1430000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1430000_1" to="1430000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1430000_1" to="1430000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1430001_0" to="1430002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1430001_1" to="1430000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1430001_1" to="1430000#2" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
