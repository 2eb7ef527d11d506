<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_tjunction_03, osm/parma.osm cropped to bbox 10.3047520,44.8068710,10.3085570,44.8095700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603186.99,-4962336.98" convBoundary="0.00,0.00,280.83,142.19" origBoundary="10.304879,44.806961,10.308430,44.808221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1100000_0" function="internal">
        <lane id=":1100000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="147.03,144.84 133.64,144.62"/>
        <lane id=":1100000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="147.09,141.64 133.69,141.42"/>
    </edge>
    <edge id=":1100000_2" function="internal">
        <lane id=":1100000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="3.42" shape="147.09,141.64 143.75,140.86"/>
    </edge>
    <edge id=":1100000_8" function="internal">
        <lane id=":1100000_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="13.49" shape="143.75,140.86 143.47,140.80 140.91,138.41 139.42,134.48 138.99,129.00"/>
    </edge>
    <edge id=":1100000_3" function="internal">
        <lane id=":1100000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.05" shape="142.19,129.05 142.46,131.73 143.39,133.65 144.96,134.82 147.19,135.24"/>
    </edge>
    <edge id=":1100000_4" function="internal">
        <lane id=":1100000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="16.91" shape="142.19,129.05 141.58,134.51 139.96,138.40 137.33,140.70 133.69,141.42"/>
    </edge>
    <edge id=":1100000_5" function="internal">
        <lane id=":1100000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="133.79,135.02 136.03,134.68 137.64,133.56 137.94,132.99"/>
    </edge>
    <edge id=":1100000_6" function="internal">
        <lane id=":1100000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="133.79,135.02 147.19,135.24"/>
        <lane id=":1100000_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="133.74,138.22 147.14,138.44"/>
    </edge>
    <edge id=":1100000_9" function="internal">
        <lane id=":1100000_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="137.94,132.99 138.63,131.67 138.99,129.00"/>
    </edge>
    <edge id=":1100000_c0" function="crossing" crossingEdges="1100000#1 -1100000#1">
        <lane id=":1100000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="145.22,133.61 145.01,146.40" outlineShape="147.22,133.64 147.01,146.44 143.01,146.37 143.22,133.57 144.09,131.37 144.14,131.59 144.61,132.47 145.28,133.11 146.15,133.50"/>
    </edge>
    <edge id=":1100000_c1" function="crossing" crossingEdges="1100001#0 -1100001#0">
        <lane id=":1100000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.36,130.98 143.76,131.08" outlineShape="137.39,128.98 143.79,129.08 143.86,130.45 144.14,131.59 144.61,132.47 145.27,133.10 135.77,132.95 136.46,132.34 136.96,131.47 137.27,130.35"/>
    </edge>
    <edge id=":1100000_c2" function="crossing" crossingEdges="-1100000#0 1100000#0">
        <lane id=":1100000_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="135.61,146.25 135.82,133.46" outlineShape="133.61,146.22 133.82,133.42 133.82,133.32 133.82,133.42 134.89,133.32 135.77,132.95 136.46,132.34 136.96,131.47 137.02,131.26 137.82,133.49 137.61,146.29 133.61,146.22 133.61,146.32"/>
    </edge>
    <edge id=":1100000_w0" function="walkingarea">
        <lane id=":1100000_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.46" width="4.00" shape="137.61,146.29 133.61,146.22 133.56,149.22 146.96,149.44 147.01,146.44 143.01,146.37"/>
    </edge>
    <edge id=":1100000_w1" function="walkingarea">
        <lane id=":1100000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="147.22,133.64 147.26,130.64 145.79,129.11 143.79,129.07 143.86,130.45 144.14,131.59 144.61,132.47 145.28,133.11 146.15,133.50"/>
    </edge>
    <edge id=":1100000_w2" function="walkingarea">
        <lane id=":1100000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="137.39,128.98 135.39,128.95 133.87,130.42 133.82,133.42 134.89,133.32 135.77,132.95 136.46,132.34 136.96,131.47 137.27,130.35"/>
    </edge>
    <edge id=":1100001_0" function="internal">
        <lane id=":1100001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="193.72,145.59 189.72,145.53"/>
        <lane id=":1100001_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="193.77,142.39 189.77,142.33"/>
    </edge>
    <edge id=":1100001_2" function="internal">
        <lane id=":1100001_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="189.88,135.93 193.88,135.99"/>
        <lane id=":1100001_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="189.83,139.13 193.83,139.19"/>
    </edge>
    <edge id=":1100001_c0" function="crossing" crossingEdges="1100000#2 -1100000#2">
        <lane id=":1100001_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="191.90,134.36 191.70,147.16" outlineShape="193.90,134.39 193.70,147.19 189.70,147.13 189.65,150.13 193.65,150.19 193.70,147.19 189.70,147.13 189.90,134.33 193.90,134.39 193.95,131.39 189.95,131.33 189.90,134.33"/>
    </edge>
    <edge id=":1100001_c1" function="crossing" crossingEdges="-1100000#1 1100000#1">
        <lane id=":1100001_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="191.70,147.16 191.90,134.36" outlineShape="189.70,147.23 189.90,134.33 193.90,134.39 189.90,134.33 193.90,134.39 193.70,147.19 189.70,147.13 189.65,150.13 193.65,150.19 193.70,147.19"/>
    </edge>
    <edge id=":1100001_w0" function="walkingarea">
        <lane id=":1100001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="193.70,147.19 189.70,147.13 189.65,150.13 193.65,150.19 193.70,147.19 189.70,147.13"/>
    </edge>
    <edge id=":1100001_w1" function="walkingarea">
        <lane id=":1100001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="189.90,134.33 193.90,134.39 193.95,131.39 189.95,131.33 189.90,134.33 193.90,134.39"/>
    </edge>
    <edge id=":1100002_w0" function="walkingarea">
        <lane id=":1100002_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,131.28 0.15,128.28 -0.15,147.08 -0.10,144.08"/>
    </edge>
    <edge id=":1100003_w0" function="walkingarea">
        <lane id=":1100003_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.73,148.59 280.68,151.59 280.98,132.79 280.93,135.79"/>
    </edge>
    <edge id=":1100005_0" function="internal">
        <lane id=":1100005_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="143.68,36.18 143.62,40.18"/>
    </edge>
    <edge id=":1100005_1" function="internal">
        <lane id=":1100005_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="140.42,40.12 140.48,36.12"/>
    </edge>
    <edge id=":1100005_c0" function="crossing" crossingEdges="1100001#1 -1100001#1">
        <lane id=":1100005_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.85,38.10 145.25,38.20" outlineShape="138.88,36.10 145.28,36.20 145.22,40.20 145.28,36.20 145.22,40.20 138.82,40.10 138.88,36.10 138.78,36.10"/>
    </edge>
    <edge id=":1100005_c1" function="crossing" crossingEdges="-1100001#0 1100001#0">
        <lane id=":1100005_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.25,38.20 138.85,38.10" outlineShape="145.22,40.20 138.82,40.10 138.88,36.10 136.88,36.07 136.82,40.07 138.72,40.10 138.88,36.10 145.28,36.20 147.28,36.23 145.28,36.20"/>
    </edge>
    <edge id=":1100005_w0" function="walkingarea">
        <lane id=":1100005_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="145.28,36.20 145.22,40.20 147.22,40.23 147.28,36.23 145.28,36.20 145.22,40.20"/>
    </edge>
    <edge id=":1100005_w1" function="walkingarea">
        <lane id=":1100005_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="138.82,40.10 138.88,36.10 136.88,36.07 136.82,40.07 138.82,40.10 138.88,36.10"/>
    </edge>
    <edge id=":1100006_w0" function="walkingarea">
        <lane id=":1100006_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="145.87,0.05 147.87,0.08 137.47,-0.08 139.47,-0.05"/>
    </edge>

    <edge id="-1100000#0" from="1100000" to="1100002" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="-1100000#0_0" index="0" allow="pedestrian" speed="13.89" length="133.73" width="3.00" shape="133.59,147.72 -0.13,145.58"/>
        <lane id="-1100000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="133.64,144.62 -0.08,142.48"/>
        <lane id="-1100000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="133.69,141.42 -0.03,139.28"/>
    </edge>
    <edge id="-1100000#1" from="1100001" to="1100000" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="-1100000#1_0" index="0" allow="pedestrian" speed="13.89" length="42.69" width="3.00" shape="189.67,148.63 146.98,147.94"/>
        <lane id="-1100000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.69" shape="189.72,145.53 147.03,144.84"/>
        <lane id="-1100000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.69" shape="189.77,142.33 147.09,141.64"/>
    </edge>
    <edge id="-1100000#2" from="1100003" to="1100001" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="-1100000#2_0" index="0" allow="pedestrian" speed="13.89" length="87.04" width="3.00" shape="280.70,150.09 193.67,148.69"/>
        <lane id="-1100000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="87.04" shape="280.75,146.99 193.72,145.59"/>
        <lane id="-1100000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="87.04" shape="280.80,143.79 193.77,142.39"/>
    </edge>
    <edge id="-1100001#0" from="1100005" to="1100000" name="Via tjunction 03 2" priority="3" type="highway.residential" shape="142.05,38.15 140.51,133.94 140.42,139.93">
        <lane id="-1100001#0_0" index="0" allow="pedestrian" speed="8.33" length="88.88" width="2.00" shape="146.22,40.22 144.79,129.09"/>
        <lane id="-1100001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="88.88" shape="143.62,40.18 142.19,129.05"/>
    </edge>
    <edge id="-1100001#1" from="1100006" to="1100005" name="Via tjunction 03 2" priority="3" type="highway.residential">
        <lane id="-1100001#1_0" index="0" allow="pedestrian" speed="8.33" length="36.16" width="2.00" shape="146.87,0.07 146.28,36.22"/>
        <lane id="-1100001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="36.16" shape="144.27,0.03 143.68,36.18"/>
    </edge>
    <edge id="1100000#0" from="1100002" to="1100000" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="1100000#0_0" index="0" allow="pedestrian" speed="13.89" length="133.73" width="3.00" shape="0.13,129.78 133.84,131.92"/>
        <lane id="1100000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="0.08,132.88 133.79,135.02"/>
        <lane id="1100000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="0.03,136.08 133.74,138.22"/>
    </edge>
    <edge id="1100000#1" from="1100000" to="1100001" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="1100000#1_0" index="0" allow="pedestrian" speed="13.89" length="42.69" width="3.00" shape="147.24,132.14 189.93,132.83"/>
        <lane id="1100000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.69" shape="147.19,135.24 189.88,135.93"/>
        <lane id="1100000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.69" shape="147.14,138.44 189.83,139.13"/>
    </edge>
    <edge id="1100000#2" from="1100001" to="1100003" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="1100000#2_0" index="0" allow="pedestrian" speed="13.89" length="87.04" width="3.00" shape="193.93,132.89 280.96,134.29"/>
        <lane id="1100000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="87.04" shape="193.88,135.99 280.91,137.39"/>
        <lane id="1100000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="87.04" shape="193.83,139.19 280.86,140.59"/>
    </edge>
    <edge id="1100001#0" from="1100000" to="1100005" name="Via tjunction 03 2" priority="3" type="highway.residential" shape="140.42,139.93 140.51,133.94 142.05,38.15">
        <lane id="1100001#0_0" index="0" allow="pedestrian" speed="8.33" length="88.89" width="2.00" shape="136.39,128.96 137.82,40.08"/>
        <lane id="1100001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="88.89" shape="138.99,129.00 140.42,40.12"/>
    </edge>
    <edge id="1100001#1" from="1100005" to="1100006" name="Via tjunction 03 2" priority="3" type="highway.residential">
        <lane id="1100001#1_0" index="0" allow="pedestrian" speed="8.33" length="36.16" width="2.00" shape="137.88,36.08 138.47,-0.07"/>
        <lane id="1100001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="36.16" shape="140.48,36.12 141.07,-0.03"/>
    </edge>

    <junction id="1100000" type="priority" x="140.42" y="139.93" incLanes="-1100000#1_0 -1100000#1_1 -1100000#1_2 -1100001#0_0 -1100001#0_1 1100000#0_0 1100000#0_1 1100000#0_2 :1100000_w1_0 :1100000_w2_0 :1100000_w0_0" intLanes=":1100000_0_0 :1100000_0_1 :1100000_8_0 :1100000_3_0 :1100000_4_0 :1100000_9_0 :1100000_6_0 :1100000_6_1 :1100000_c0_0 :1100000_c1_0 :1100000_c2_0" shape="146.96,149.44 147.26,130.64 146.43,130.46 146.15,130.24 145.94,129.95 145.82,129.57 145.79,129.10 135.39,128.95 135.21,129.78 135.00,130.07 134.70,130.27 134.32,130.39 133.87,130.42 133.56,149.22">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="1100001" type="priority" x="191.80" y="140.76" incLanes="-1100000#2_0 -1100000#2_1 -1100000#2_2 1100000#1_0 1100000#1_1 1100000#1_2 :1100001_w1_0 :1100001_w0_0" intLanes=":1100001_0_0 :1100001_0_1 :1100001_2_0 :1100001_2_1 :1100001_c0_0 :1100001_c1_0" shape="193.65,150.19 193.95,131.39 189.95,131.33 189.65,150.13">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1100002" type="dead_end" x="0.00" y="137.68" incLanes="-1100000#0_0 -1100000#0_1 -1100000#0_2" intLanes="" shape="0.00,137.68 -0.15,147.08 0.00,137.68"/>
    <junction id="1100003" type="dead_end" x="280.83" y="142.19" incLanes="1100000#2_0 1100000#2_1 1100000#2_2" intLanes="" shape="280.83,142.19 280.98,132.79 280.83,142.19"/>
    <junction id="1100005" type="priority" x="142.05" y="38.15" incLanes="-1100001#1_0 -1100001#1_1 1100001#0_0 1100001#0_1 :1100005_w1_0 :1100005_w0_0" intLanes=":1100005_0_0 :1100005_1_0 :1100005_c0_0 :1100005_c1_0" shape="147.28,36.23 136.88,36.07 136.82,40.07 147.22,40.23">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1100006" type="dead_end" x="142.67" y="0.00" incLanes="1100001#1_0 1100001#1_1" intLanes="" shape="142.67,-0.00 137.47,-0.08 142.67,-0.00"/>

    <junction id=":1100000_8_0" type="internal" x="143.75" y="140.86" incLanes=":1100000_2_0 1100000#0_1 1100000#0_2" intLanes=":1100000_4_0 :1100000_5_0 :1100000_6_0 :1100000_6_1 :1100000_c0_0 :1100000_c1_0"/>
    <junction id=":1100000_9_0" type="internal" x="137.94" y="132.99" incLanes=":1100000_5_0" intLanes=":1100000_2_0 :1100000_c1_0 :1100000_c2_0"/>

    <connection from="-1100000#1" to="-1100000#0" fromLane="1" toLane="1" via=":1100000_0_0" dir="s" state="M"/>
    <connection from="-1100000#1" to="-1100000#0" fromLane="2" toLane="2" via=":1100000_0_1" dir="s" state="M"/>
    <connection from="-1100000#1" to="1100001#0" fromLane="2" toLane="1" via=":1100000_2_0" dir="l" state="m"/>
    <connection from="-1100000#2" to="-1100000#1" fromLane="1" toLane="1" via=":1100001_0_0" dir="s" state="M"/>
    <connection from="-1100000#2" to="-1100000#1" fromLane="2" toLane="2" via=":1100001_0_1" dir="s" state="M"/>
    <connection from="-1100001#0" to="1100000#1" fromLane="1" toLane="1" via=":1100000_3_0" dir="r" state="m"/>
    <connection from="-1100001#0" to="-1100000#0" fromLane="1" toLane="2" via=":1100000_4_0" dir="l" state="m"/>
    <connection from="-1100001#1" to="-1100001#0" fromLane="1" toLane="1" via=":1100005_0_0" dir="s" state="M"/>
    <connection from="1100000#0" to="1100001#0" fromLane="1" toLane="1" via=":1100000_5_0" dir="r" state="m"/>
    <connection from="1100000#0" to="1100000#1" fromLane="1" toLane="1" via=":1100000_6_0" dir="s" state="M"/>
    <connection from="1100000#0" to="1100000#1" fromLane="2" toLane="2" via=":1100000_6_1" dir="s" state="M"/>
    <connection from="1100000#1" to="1100000#2" fromLane="1" toLane="1" via=":1100001_2_0" dir="s" state="M"/>
    <connection from="1100000#1" to="1100000#2" fromLane="2" toLane="2" via=":1100001_2_1" dir="s" state="M"/>
    <connection from="1100001#0" to="1100001#1" fromLane="1" toLane="1" via=":1100005_1_0" dir="s" state="M"/>

    <connection from=":1100000_0" to="-1100000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1100000_0" to="-1100000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1100000_2" to="1100001#0" fromLane="0" toLane="1" via=":1100000_8_0" dir="l" state="m"/>
    <connection from=":1100000_8" to="1100001#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1100000_3" to="1100000#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1100000_4" to="-1100000#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1100000_5" to="1100001#0" fromLane="0" toLane="1" via=":1100000_9_0" dir="r" state="m"/>
    <connection from=":1100000_9" to="1100001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1100000_6" to="1100000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1100000_6" to="1100000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1100001_0" to="-1100000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1100001_0" to="-1100000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1100001_2" to="1100000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1100001_2" to="1100000#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1100005_0" to="-1100001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1100005_1" to="1100001#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1100000_c0" to=":1100000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_c1" to=":1100000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_c2" to=":1100000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_w0" to=":1100000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100000_w0" to="-1100000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1100000#1" to=":1100000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_w1" to=":1100000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100000_w1" to="1100000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1100001#0" to=":1100000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_w2" to=":1100000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100000_w2" to="1100001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1100000#0" to=":1100000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100001_c0" to=":1100001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100001_c1" to=":1100001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100001_w0" to=":1100001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100001_w0" to="-1100000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1100000#2" to=":1100001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100001_w1" to=":1100001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100001_w1" to="1100000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1100000#1" to=":1100001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100002_w0" to="1100000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1100000#0" to=":1100002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100003_w0" to="-1100000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1100000#2" to=":1100003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100005_c0" to=":1100005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100005_c1" to=":1100005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100005_w0" to=":1100005_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100005_w0" to="-1100001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1100001#1" to=":1100005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100005_w1" to=":1100005_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100005_w1" to="1100001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1100001#0" to=":1100005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100006_w0" to="-1100001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1100001#1" to=":1100006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
