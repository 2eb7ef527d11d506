<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_tjunction_01, osm/parma.osm cropped to bbox 10.2940980,44.8068710,10.2979020,44.8095700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602344.46,-4962323.49" convBoundary="0.00,0.00,280.82,142.17" origBoundary="10.294224,44.806961,10.297776,44.808221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1080000_0" function="internal">
        <lane id=":1080000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="147.09,141.64 133.69,141.42"/>
    </edge>
    <edge id=":1080000_1" function="internal">
        <lane id=":1080000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="3.68" shape="147.09,141.64 143.47,141.00"/>
    </edge>
    <edge id=":1080000_6" function="internal">
        <lane id=":1080000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="10.53" shape="143.47,141.00 140.90,139.21 139.39,136.28 138.94,132.20"/>
    </edge>
    <edge id=":1080000_2" function="internal">
        <lane id=":1080000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.05" shape="142.14,132.25 142.41,134.93 143.34,136.85 144.91,138.02 147.14,138.44"/>
    </edge>
    <edge id=":1080000_3" function="internal">
        <lane id=":1080000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="14.20" shape="142.14,132.25 141.55,136.32 139.95,139.20 137.33,140.90 133.69,141.42"/>
    </edge>
    <edge id=":1080000_4" function="internal">
        <lane id=":1080000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="133.74,138.22 135.98,137.88 137.59,136.76 137.89,136.18"/>
    </edge>
    <edge id=":1080000_5" function="internal">
        <lane id=":1080000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="133.74,138.22 147.14,138.44"/>
    </edge>
    <edge id=":1080000_7" function="internal">
        <lane id=":1080000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="137.89,136.18 138.58,134.87 138.94,132.20"/>
    </edge>
    <edge id=":1080000_c0" function="crossing" crossingEdges="1080000#2 -1080000#2">
        <lane id=":1080000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.16,136.81 145.06,143.20" outlineShape="147.16,136.84 147.06,143.24 143.06,143.17 143.17,136.77 144.03,134.57 144.09,134.79 144.56,135.67 145.23,136.31 146.10,136.70"/>
    </edge>
    <edge id=":1080000_c1" function="crossing" crossingEdges="1080001#0 -1080001#0">
        <lane id=":1080000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.31,134.17 143.71,134.28" outlineShape="137.34,132.18 143.74,132.28 143.84,132.28 143.74,132.28 143.81,133.66 144.09,134.79 144.56,135.67 145.23,136.30 135.72,136.15 136.41,135.54 136.91,134.67 137.22,133.55"/>
    </edge>
    <edge id=":1080000_c2" function="crossing" crossingEdges="-1080000#1 1080000#1">
        <lane id=":1080000_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.66,143.05 135.77,136.66" outlineShape="133.66,143.02 133.77,136.62 134.84,136.52 135.72,136.15 136.41,135.54 136.91,134.67 136.97,134.46 137.77,136.69 137.66,143.09 133.66,143.12 133.62,146.02 147.01,146.24 147.06,143.24 143.06,143.17 137.66,143.09"/>
    </edge>
    <edge id=":1080000_w0" function="walkingarea">
        <lane id=":1080000_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.47" width="4.00" shape="137.66,143.09 133.66,143.02 133.62,146.02 147.01,146.24 147.06,143.24 143.06,143.17"/>
    </edge>
    <edge id=":1080000_w1" function="walkingarea">
        <lane id=":1080000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="147.16,136.84 147.21,133.84 145.74,132.31 143.74,132.28 143.81,133.66 144.09,134.79 144.56,135.67 145.23,136.31 146.10,136.70"/>
    </edge>
    <edge id=":1080000_w2" function="walkingarea">
        <lane id=":1080000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="137.34,132.17 135.34,132.14 133.81,133.62 133.77,136.62 134.84,136.52 135.72,136.15 136.41,135.54 136.91,134.67 137.22,133.55"/>
    </edge>
    <edge id=":1080001_0" function="internal">
        <lane id=":1080001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="87.73,140.69 83.73,140.63"/>
    </edge>
    <edge id=":1080001_1" function="internal">
        <lane id=":1080001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="83.79,137.43 87.79,137.49"/>
    </edge>
    <edge id=":1080001_c0" function="crossing" crossingEdges="1080000#1 -1080000#1">
        <lane id=":1080001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="85.81,135.86 85.71,142.26" outlineShape="87.81,135.89 87.71,142.29 83.71,142.23 87.71,142.29 83.71,142.23 83.81,135.83"/>
    </edge>
    <edge id=":1080001_c1" function="crossing" crossingEdges="-1080000#0 1080000#0">
        <lane id=":1080001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="85.71,142.26 85.81,135.86" outlineShape="83.71,142.23 83.81,135.83 87.81,135.89 87.86,132.89 83.86,132.83 83.81,135.73 87.81,135.89 87.71,142.29 83.71,142.23 83.66,145.23 87.66,145.29 87.71,142.29"/>
    </edge>
    <edge id=":1080001_w0" function="walkingarea">
        <lane id=":1080001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="87.71,142.29 83.71,142.23 83.66,145.23 87.66,145.29 87.71,142.29 83.71,142.23"/>
    </edge>
    <edge id=":1080001_w1" function="walkingarea">
        <lane id=":1080001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="83.81,135.83 87.81,135.89 87.86,132.89 83.86,132.83 83.81,135.83 87.81,135.89"/>
    </edge>
    <edge id=":1080002_w0" function="walkingarea">
        <lane id=":1080002_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,134.50 0.10,131.50 -0.10,143.90 -0.05,140.90"/>
    </edge>
    <edge id=":1080003_w0" function="walkingarea">
        <lane id=":1080003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.77,145.37 280.72,148.37 280.92,135.97 280.87,138.97"/>
    </edge>
    <edge id=":1080005_0" function="internal">
        <lane id=":1080005_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="143.20,65.05 143.14,69.05"/>
    </edge>
    <edge id=":1080005_1" function="internal">
        <lane id=":1080005_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="139.94,68.99 140.00,64.99"/>
    </edge>
    <edge id=":1080005_c0" function="crossing" crossingEdges="1080001#1 -1080001#1">
        <lane id=":1080005_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.37,66.97 144.77,67.07" outlineShape="138.40,64.97 144.80,65.07 144.74,69.07 144.80,65.07 144.74,69.07 138.34,68.97"/>
    </edge>
    <edge id=":1080005_c1" function="crossing" crossingEdges="-1080001#0 1080001#0">
        <lane id=":1080005_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.77,67.07 138.37,66.97" outlineShape="144.74,69.07 138.34,68.97 138.40,64.97 136.40,64.94 136.34,68.94 138.24,68.97 138.40,64.97 144.80,65.07 144.74,69.07 146.74,69.10 146.80,65.10 144.80,65.07"/>
    </edge>
    <edge id=":1080005_w0" function="walkingarea">
        <lane id=":1080005_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="144.80,65.07 144.74,69.07 146.74,69.10 146.80,65.10 144.80,65.07 144.74,69.07"/>
    </edge>
    <edge id=":1080005_w1" function="walkingarea">
        <lane id=":1080005_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="138.34,68.97 138.40,64.97 136.40,64.94 136.34,68.94 138.34,68.97 138.40,64.97"/>
    </edge>
    <edge id=":1080006_w0" function="walkingarea">
        <lane id=":1080006_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="145.84,0.05 147.84,0.08 137.44,-0.08 139.44,-0.05"/>
    </edge>

    <edge id="-1080000#0" from="1080001" to="1080002" name="Via tjunction 01 1" priority="10" type="highway.tertiary">
        <lane id="-1080000#0_0" index="0" allow="pedestrian" speed="13.89" length="83.77" width="3.00" shape="83.69,143.73 -0.07,142.40"/>
        <lane id="-1080000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.77" shape="83.73,140.63 -0.03,139.30"/>
    </edge>
    <edge id="-1080000#1" from="1080000" to="1080001" name="Via tjunction 01 1" priority="10" type="highway.tertiary">
        <lane id="-1080000#1_0" index="0" allow="pedestrian" speed="13.89" length="45.96" width="3.00" shape="133.64,144.52 87.68,143.79"/>
        <lane id="-1080000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.96" shape="133.69,141.42 87.73,140.69"/>
    </edge>
    <edge id="-1080000#2" from="1080003" to="1080000" name="Via tjunction 01 1" priority="10" type="highway.tertiary">
        <lane id="-1080000#2_0" index="0" allow="pedestrian" speed="13.89" length="133.72" width="3.00" shape="280.75,146.87 147.04,144.74"/>
        <lane id="-1080000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.72" shape="280.79,143.77 147.09,141.64"/>
    </edge>
    <edge id="-1080001#0" from="1080005" to="1080000" name="Via tjunction 01 2" priority="3" type="highway.residential" shape="141.57,67.02 140.51,133.94 140.41,139.93">
        <lane id="-1080001#0_0" index="0" allow="pedestrian" speed="8.33" length="63.22" width="2.00" shape="145.74,69.09 144.74,132.30"/>
        <lane id="-1080001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="63.22" shape="143.14,69.05 142.14,132.25"/>
    </edge>
    <edge id="-1080001#1" from="1080006" to="1080005" name="Via tjunction 01 2" priority="3" type="highway.residential">
        <lane id="-1080001#1_0" index="0" allow="pedestrian" speed="8.33" length="65.03" width="2.00" shape="146.84,0.07 145.80,65.09"/>
        <lane id="-1080001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.03" shape="144.24,0.03 143.20,65.05"/>
    </edge>
    <edge id="1080000#0" from="1080002" to="1080001" name="Via tjunction 01 1" priority="10" type="highway.tertiary">
        <lane id="1080000#0_0" index="0" allow="pedestrian" speed="13.89" length="83.77" width="3.00" shape="0.07,133.00 83.83,134.33"/>
        <lane id="1080000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.77" shape="0.03,136.10 83.79,137.43"/>
    </edge>
    <edge id="1080000#1" from="1080001" to="1080000" name="Via tjunction 01 1" priority="10" type="highway.tertiary">
        <lane id="1080000#1_0" index="0" allow="pedestrian" speed="13.89" length="45.96" width="3.00" shape="87.83,134.39 133.79,135.12"/>
        <lane id="1080000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.96" shape="87.79,137.49 133.74,138.22"/>
    </edge>
    <edge id="1080000#2" from="1080000" to="1080003" name="Via tjunction 01 1" priority="10" type="highway.tertiary">
        <lane id="1080000#2_0" index="0" allow="pedestrian" speed="13.89" length="133.72" width="3.00" shape="147.19,135.34 280.89,137.47"/>
        <lane id="1080000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.72" shape="147.14,138.44 280.85,140.57"/>
    </edge>
    <edge id="1080001#0" from="1080000" to="1080005" name="Via tjunction 01 2" priority="3" type="highway.residential" shape="140.41,139.93 140.51,133.94 141.57,67.02">
        <lane id="1080001#0_0" index="0" allow="pedestrian" speed="8.33" length="63.21" width="2.00" shape="136.34,132.16 137.34,68.95"/>
        <lane id="1080001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="63.21" shape="138.94,132.20 139.94,68.99"/>
    </edge>
    <edge id="1080001#1" from="1080005" to="1080006" name="Via tjunction 01 2" priority="3" type="highway.residential">
        <lane id="1080001#1_0" index="0" allow="pedestrian" speed="8.33" length="65.03" width="2.00" shape="137.40,64.95 138.44,-0.07"/>
        <lane id="1080001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.03" shape="140.00,64.99 141.04,-0.03"/>
    </edge>

    <junction id="1080000" type="priority" x="140.41" y="139.93" incLanes="-1080000#2_0 -1080000#2_1 -1080001#0_0 -1080001#0_1 1080000#1_0 1080000#1_1 :1080000_w1_0 :1080000_w2_0 :1080000_w0_0" intLanes=":1080000_0_0 :1080000_6_0 :1080000_2_0 :1080000_3_0 :1080000_7_0 :1080000_5_0 :1080000_c0_0 :1080000_c1_0 :1080000_c2_0" shape="147.01,146.24 147.21,133.84 146.38,133.66 146.09,133.44 145.89,133.15 145.77,132.77 145.74,132.31 135.34,132.14 135.16,132.98 134.94,133.27 134.65,133.47 134.27,133.59 133.81,133.62 133.62,146.02">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="1080001" type="priority" x="85.76" y="139.06" incLanes="-1080000#1_0 -1080000#1_1 1080000#0_0 1080000#0_1 :1080001_w1_0 :1080001_w0_0" intLanes=":1080001_0_0 :1080001_1_0 :1080001_c0_0 :1080001_c1_0" shape="87.66,145.29 87.86,132.89 83.86,132.83 83.66,145.23">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1080002" type="dead_end" x="0.00" y="137.70" incLanes="-1080000#0_0 -1080000#0_1" intLanes="" shape="0.00,137.70 -0.10,143.90 0.00,137.70"/>
    <junction id="1080003" type="dead_end" x="280.82" y="142.17" incLanes="1080000#2_0 1080000#2_1" intLanes="" shape="280.82,142.17 280.92,135.97 280.82,142.17"/>
    <junction id="1080005" type="priority" x="141.57" y="67.02" incLanes="-1080001#1_0 -1080001#1_1 1080001#0_0 1080001#0_1 :1080005_w1_0 :1080005_w0_0" intLanes=":1080005_0_0 :1080005_1_0 :1080005_c0_0 :1080005_c1_0" shape="146.80,65.10 136.40,64.94 136.34,68.94 146.74,69.10">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1080006" type="dead_end" x="142.64" y="0.00" incLanes="1080001#1_0 1080001#1_1" intLanes="" shape="142.64,0.00 137.44,-0.08 142.64,0.00"/>

    <junction id=":1080000_6_0" type="internal" x="143.47" y="141.00" incLanes=":1080000_1_0 1080000#1_1" intLanes=":1080000_3_0 :1080000_4_0 :1080000_5_0 :1080000_c0_0 :1080000_c1_0"/>
    <junction id=":1080000_7_0" type="internal" x="137.89" y="136.18" incLanes=":1080000_4_0" intLanes=":1080000_1_0 :1080000_c1_0 :1080000_c2_0"/>

    <connection from="-1080000#1" to="-1080000#0" fromLane="1" toLane="1" via=":1080001_0_0" dir="s" state="M"/>
    <connection from="-1080000#2" to="-1080000#1" fromLane="1" toLane="1" via=":1080000_0_0" dir="s" state="M"/>
    <connection from="-1080000#2" to="1080001#0" fromLane="1" toLane="1" via=":1080000_1_0" dir="l" state="m"/>
    <connection from="-1080001#0" to="1080000#2" fromLane="1" toLane="1" via=":1080000_2_0" dir="r" state="m"/>
    <connection from="-1080001#0" to="-1080000#1" fromLane="1" toLane="1" via=":1080000_3_0" dir="l" state="m"/>
    <connection from="-1080001#1" to="-1080001#0" fromLane="1" toLane="1" via=":1080005_0_0" dir="s" state="M"/>
    <connection from="1080000#0" to="1080000#1" fromLane="1" toLane="1" via=":1080001_1_0" dir="s" state="M"/>
    <connection from="1080000#1" to="1080001#0" fromLane="1" toLane="1" via=":1080000_4_0" dir="r" state="m"/>
    <connection from="1080000#1" to="1080000#2" fromLane="1" toLane="1" via=":1080000_5_0" dir="s" state="M"/>
    <connection from="1080001#0" to="1080001#1" fromLane="1" toLane="1" via=":1080005_1_0" dir="s" state="M"/>

    <connection from=":1080000_0" to="-1080000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1080000_1" to="1080001#0" fromLane="0" toLane="1" via=":1080000_6_0" dir="l" state="m"/>
    <connection from=":1080000_6" to="1080001#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1080000_2" to="1080000#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1080000_3" to="-1080000#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1080000_4" to="1080001#0" fromLane="0" toLane="1" via=":1080000_7_0" dir="r" state="m"/>
    <connection from=":1080000_7" to="1080001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1080000_5" to="1080000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1080001_0" to="-1080000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1080001_1" to="1080000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1080005_0" to="-1080001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1080005_1" to="1080001#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1080000_c0" to=":1080000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080000_c1" to=":1080000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080000_c2" to=":1080000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080000_w0" to=":1080000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1080000_w0" to="-1080000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1080000#2" to=":1080000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080000_w1" to=":1080000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1080000_w1" to="1080000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1080001#0" to=":1080000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080000_w2" to=":1080000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1080000_w2" to="1080001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1080000#1" to=":1080000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080001_c0" to=":1080001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080001_c1" to=":1080001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080001_w0" to=":1080001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1080001_w0" to="-1080000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1080000#1" to=":1080001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080001_w1" to=":1080001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1080001_w1" to="1080000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1080000#0" to=":1080001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080002_w0" to="1080000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1080000#0" to=":1080002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080003_w0" to="-1080000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1080000#2" to=":1080003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080005_c0" to=":1080005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080005_c1" to=":1080005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080005_w0" to=":1080005_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1080005_w0" to="-1080001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1080001#1" to=":1080005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080005_w1" to=":1080005_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1080005_w1" to="1080001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1080001#0" to=":1080005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1080006_w0" to="-1080001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1080001#1" to=":1080006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
