<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_highway_04, osm/parma.osm cropped to bbox 10.3860690,44.7686500,10.3898710,44.7713500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-609689.87,-4958257.44" convBoundary="0.00,0.00,281.59,74.76" origBoundary="10.386196,44.769298,10.389745,44.769928" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>

    <edge id=":1430000_0" function="internal">
        <lane id=":1430000_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="18.05" length="21.76" shape="86.63,65.76 90.58,66.96 95.30,68.39 100.99,69.62 107.84,70.21"/>
    </edge>
    <edge id=":1430000_1" function="internal">
        <lane id=":1430000_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="21.76" shape="86.08,69.84 107.84,70.21"/>
        <lane id=":1430000_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="21.76" shape="86.03,73.04 107.79,73.41"/>
    </edge>
    <edge id=":1430001_0" function="internal">
        <lane id=":1430001_0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="18.05" length="21.75" shape="203.12,71.83 209.98,71.48 215.71,70.44 220.47,69.17 224.46,68.11"/>
    </edge>
    <edge id=":1430001_1" function="internal">
        <lane id=":1430001_1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="21.76" shape="203.12,71.83 224.87,72.20"/>
        <lane id=":1430001_1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="21.76" shape="203.06,75.03 224.82,75.40"/>
    </edge>

    <edge id="1430000#0" from="1430002" to="1430000" name="Via highway 04 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1430000#0_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="86.07" shape="0.03,68.37 86.08,69.84"/>
        <lane id="1430000#0_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="86.07" shape="-0.03,71.57 86.03,73.04"/>
    </edge>
    <edge id="1430000#1" from="1430000" to="1430001" name="Via highway 04 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1430000#1_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="95.29" shape="107.84,70.21 203.12,71.83"/>
        <lane id="1430000#1_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="95.29" shape="107.79,73.41 203.06,75.03"/>
    </edge>
    <edge id="1430000#2" from="1430001" to="1430003" name="Via highway 04 1" priority="14" type="highway.motorway" spreadType="center">
        <lane id="1430000#2_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="55.99" shape="224.87,72.20 280.86,73.16"/>
        <lane id="1430000#2_1" index="1" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="19.44" length="55.99" shape="224.82,75.40 280.80,76.36"/>
    </edge>
    <edge id="1430001" from="1430004" to="1430000" name="Via highway 04 2" priority="9" type="highway.motorway_link" spreadType="center" shape="1.19,0.00 30.85,25.51 60.52,51.00 85.35,65.43 110.32,71.85">
        <lane id="1430001_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="108.28" shape="1.19,0.00 30.85,25.51 60.52,51.00 85.35,65.43 86.63,65.76"/>
    </edge>
    <edge id="1430002" from="1430001" to="1430010" name="Via highway 04 3" priority="9" type="highway.motorway_link" spreadType="center" shape="200.59,73.39 225.77,67.82 251.08,54.25 281.59,29.79">
        <lane id="1430002_0" index="0" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" speed="16.67" length="69.17" shape="224.46,68.11 225.77,67.82 251.08,54.25 281.59,29.79"/>
    </edge>

    <junction id="1430000" type="priority" x="110.32" y="71.85" incLanes="1430001_0 1430000#0_0 1430000#0_1" intLanes=":1430000_0_0 :1430000_1_0 :1430000_1_1" shape="107.76,75.01 107.87,68.61 103.34,68.40 100.03,67.98 97.32,67.34 94.65,66.49 91.42,65.44 87.03,64.21 86.23,67.31 86.11,68.24 86.00,74.64">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="1430001" type="priority" x="200.59" y="73.39" incLanes="1430000#1_0 1430000#1_1" intLanes=":1430001_0_0 :1430001_1_0 :1430001_1_1" shape="224.79,77.00 224.90,70.60 224.80,69.67 224.11,66.55 219.69,67.63 216.42,68.57 213.72,69.32 211.00,69.87 207.67,70.18 203.15,70.23 203.04,76.63">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="1430002" type="dead_end" x="0.00" y="69.97" incLanes="" intLanes="" shape="-0.05,73.17 0.05,66.77"/>
    <junction id="1430003" type="dead_end" x="280.83" y="74.76" incLanes="1430000#2_0 1430000#2_1" intLanes="" shape="280.88,71.56 280.78,77.96"/>
    <junction id="1430004" type="dead_end" x="1.19" y="0.00" incLanes="" intLanes="" shape="0.15,1.21 2.23,-1.21"/>
    <junction id="1430010" type="dead_end" x="281.59" y="29.79" incLanes="1430002_0" intLanes="" shape="280.59,28.54 282.59,31.04"/>

    <connection from="1430000#0" to="1430000#1" fromLane="0" toLane="0" via=":1430000_1_0" dir="s" state="M"/>
    <connection from="1430000#0" to="1430000#1" fromLane="1" toLane="1" via=":1430000_1_1" dir="s" state="M"/>
    <connection from="1430000#1" to="1430002" fromLane="0" toLane="0" via=":1430001_0_0" dir="R" state="M"/>
    <connection from="1430000#1" to="1430000#2" fromLane="0" toLane="0" via=":1430001_1_0" dir="s" state="M"/>
    <connection from="1430000#1" to="1430000#2" fromLane="1" toLane="1" via=":1430001_1_1" dir="s" state="M"/>
    <connection from="1430001" to="1430000#1" fromLane="0" toLane="0" via=":1430000_0_0" dir="s" state="m"/>

    <connection from=":1430000_0" to="1430000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1430000_1" to="1430000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1430000_1" to="1430000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1430001_0" to="1430002" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1430001_1" to="1430000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1430001_1" to="1430000#2" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
