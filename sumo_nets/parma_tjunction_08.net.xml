<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_tjunction_08, osm/parma.osm cropped to bbox 10.3313880,44.8068710,10.3351930,44.8095700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-605293.32,-4962371.18" convBoundary="0.00,0.00,280.82,142.24" origBoundary="10.331515,44.806961,10.335066,44.808221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1150001_w0" function="walkingarea">
        <lane id=":1150001_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,131.23 0.15,128.23 -0.15,147.03 -0.10,144.03"/>
    </edge>
    <edge id=":1150002_w0" function="walkingarea">
        <lane id=":1150002_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.71,148.64 280.67,151.64 280.97,132.84 280.93,135.84"/>
    </edge>
    <edge id=":1150004_0" function="internal">
        <lane id=":1150004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="143.81,29.81 143.75,33.81"/>
    </edge>
    <edge id=":1150004_1" function="internal">
        <lane id=":1150004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.55,33.75 140.61,29.75"/>
    </edge>
    <edge id=":1150004_c0" function="crossing" crossingEdges="1150001#2 -1150001#2">
        <lane id=":1150004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.98,31.73 145.38,31.83" outlineShape="139.01,29.73 145.41,29.83 145.35,33.83 145.41,29.83 145.35,33.83 138.95,33.73 138.91,29.73 136.01,29.68 135.95,33.68 138.95,33.73"/>
    </edge>
    <edge id=":1150004_c1" function="crossing" crossingEdges="-1150001#1 1150001#1">
        <lane id=":1150004_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.38,31.83 138.98,31.73" outlineShape="145.35,33.83 138.85,33.73 139.01,29.73 136.01,29.68 135.95,33.68 138.95,33.73 139.01,29.73 145.41,29.83 145.35,33.83 148.35,33.88 148.41,29.88 145.41,29.83"/>
    </edge>
    <edge id=":1150004_w0" function="walkingarea">
        <lane id=":1150004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="145.41,29.83 145.35,33.83 148.35,33.88 148.41,29.88 145.41,29.83 145.35,33.83"/>
    </edge>
    <edge id=":1150004_w1" function="walkingarea">
        <lane id=":1150004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="138.95,33.73 139.01,29.73 136.01,29.68 135.95,33.68 138.95,33.73 139.01,29.73"/>
    </edge>
    <edge id=":1150005_w0" function="walkingarea">
        <lane id=":1150005_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="145.91,0.05 148.91,0.10 136.51,-0.10 139.51,-0.05"/>
    </edge>
    <edge id=":cluster_1150000_1150003_0" function="internal">
        <lane id=":cluster_1150000_1150003_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="148.03,144.86 132.63,144.60"/>
        <lane id=":cluster_1150000_1150003_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="148.08,141.66 132.69,141.40"/>
    </edge>
    <edge id=":cluster_1150000_1150003_2" function="internal">
        <lane id=":cluster_1150000_1150003_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.48" length="3.11" shape="148.08,141.66 145.07,140.88"/>
    </edge>
    <edge id=":cluster_1150000_1150003_8" function="internal">
        <lane id=":cluster_1150000_1150003_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.48" length="17.21" shape="145.07,140.88 144.03,140.62 141.17,137.65 139.51,132.75 139.04,125.92"/>
    </edge>
    <edge id=":cluster_1150000_1150003_3" function="internal">
        <lane id=":cluster_1150000_1150003_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.52" length="7.90" shape="142.24,125.98 142.56,130.00 143.65,132.89 144.22,133.42"/>
    </edge>
    <edge id=":cluster_1150000_1150003_4" function="internal">
        <lane id=":cluster_1150000_1150003_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.47" length="16.13" shape="142.24,125.98 141.55,132.78 139.72,137.62 136.77,140.50"/>
    </edge>
    <edge id=":cluster_1150000_1150003_9" function="internal">
        <lane id=":cluster_1150000_1150003_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.52" length="4.52" shape="144.22,133.42 145.53,134.64 148.19,135.26"/>
    </edge>
    <edge id=":cluster_1150000_1150003_10" function="internal">
        <lane id=":cluster_1150000_1150003_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.47" length="4.18" shape="136.77,140.50 132.69,141.40"/>
    </edge>
    <edge id=":cluster_1150000_1150003_5" function="internal">
        <lane id=":cluster_1150000_1150003_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.52" length="8.39" shape="132.79,135.00 135.47,134.47 137.40,132.78 138.59,129.93"/>
    </edge>
    <edge id=":cluster_1150000_1150003_6" function="internal">
        <lane id=":cluster_1150000_1150003_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="132.79,135.00 148.19,135.26"/>
        <lane id=":cluster_1150000_1150003_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="132.74,138.20 148.14,138.46"/>
    </edge>
    <edge id=":cluster_1150000_1150003_11" function="internal">
        <lane id=":cluster_1150000_1150003_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.52" length="4.04" shape="138.59,129.93 139.04,125.92"/>
    </edge>
    <edge id=":cluster_1150000_1150003_c0" function="crossing" crossingEdges="1150000#1 -1150000#1">
        <lane id=":cluster_1150000_1150003_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="146.21,133.62 146.00,146.42" outlineShape="148.21,133.66 148.00,146.56 144.00,146.39 144.27,130.22 144.87,131.71 145.73,132.77 146.84,133.42"/>
    </edge>
    <edge id=":cluster_1150000_1150003_c1" function="crossing" crossingEdges="1150001#1 -1150001#1">
        <lane id=":cluster_1150000_1150003_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.41,127.90 143.81,128.00" outlineShape="137.34,125.90 143.94,126.00 143.93,128.32 144.23,130.01 136.92,129.89 137.28,128.21"/>
    </edge>
    <edge id=":cluster_1150000_1150003_c2" function="crossing" crossingEdges="-1150000#0 1150000#0">
        <lane id=":cluster_1150000_1150003_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="134.61,146.24 134.82,133.44" outlineShape="132.61,146.20 132.82,133.40 134.20,133.22 135.33,132.60 136.22,131.56 136.87,130.10 136.61,146.27 132.61,146.20 132.61,146.30"/>
    </edge>
    <edge id=":cluster_1150000_1150003_w0" function="walkingarea">
        <lane id=":cluster_1150000_1150003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.79" width="4.00" shape="136.61,146.27 132.61,146.20 132.56,149.20 147.95,149.46 148.00,146.46 144.00,146.39"/>
    </edge>
    <edge id=":cluster_1150000_1150003_w1" function="walkingarea">
        <lane id=":cluster_1150000_1150003_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.27" width="4.00" shape="148.21,133.66 148.26,130.66 146.84,126.05 143.84,126.00 143.93,128.32 144.27,130.22 144.87,131.71 145.73,132.77 146.84,133.42"/>
    </edge>
    <edge id=":cluster_1150000_1150003_w2" function="walkingarea">
        <lane id=":cluster_1150000_1150003_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.27" width="4.00" shape="137.44,125.90 134.44,125.85 132.87,130.41 132.82,133.40 134.20,133.22 135.33,132.60 136.22,131.56 136.87,130.10 137.28,128.21"/>
    </edge>

    <edge id="-1150000#0" from="cluster_1150000_1150003" to="1150001" name="Via tjunction 08 1" priority="11" type="highway.secondary" shape="140.41,139.93 0.00,137.63">
        <lane id="-1150000#0_0" index="0" allow="pedestrian" speed="13.89" length="132.73" width="3.00" shape="132.58,147.70 -0.13,145.53"/>
        <lane id="-1150000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="132.63,144.60 -0.08,142.43"/>
        <lane id="-1150000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="132.69,141.40 -0.03,139.23"/>
    </edge>
    <edge id="-1150000#1" from="1150002" to="cluster_1150000_1150003" name="Via tjunction 08 1" priority="11" type="highway.secondary" shape="280.82,142.24 140.41,139.93">
        <lane id="-1150000#1_0" index="0" allow="pedestrian" speed="13.89" length="132.73" width="3.00" shape="280.69,150.14 147.98,147.96"/>
        <lane id="-1150000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="280.74,147.04 148.03,144.86"/>
        <lane id="-1150000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="280.79,143.84 148.08,141.66"/>
    </edge>
    <edge id="-1150001#1" from="1150004" to="cluster_1150000_1150003" name="Via tjunction 08 2" priority="10" type="highway.tertiary" shape="142.18,31.78 140.64,125.95">
        <lane id="-1150001#1_0" index="0" allow="pedestrian" speed="13.89" length="92.18" width="3.00" shape="146.85,33.86 145.34,126.03"/>
        <lane id="-1150001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="92.18" shape="143.75,33.81 142.24,125.98"/>
    </edge>
    <edge id="-1150001#2" from="1150005" to="1150004" name="Via tjunction 08 2" priority="10" type="highway.tertiary">
        <lane id="-1150001#2_0" index="0" allow="pedestrian" speed="13.89" length="29.78" width="3.00" shape="147.41,0.08 146.91,29.86"/>
        <lane id="-1150001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.78" shape="144.31,0.03 143.81,29.81"/>
    </edge>
    <edge id="1150000#0" from="1150001" to="cluster_1150000_1150003" name="Via tjunction 08 1" priority="11" type="highway.secondary" shape="0.00,137.63 140.41,139.93">
        <lane id="1150000#0_0" index="0" allow="pedestrian" speed="13.89" length="132.73" width="3.00" shape="0.13,129.73 132.84,131.90"/>
        <lane id="1150000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="0.08,132.83 132.79,135.00"/>
        <lane id="1150000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="0.03,136.03 132.74,138.20"/>
    </edge>
    <edge id="1150000#1" from="cluster_1150000_1150003" to="1150002" name="Via tjunction 08 1" priority="11" type="highway.secondary" shape="140.41,139.93 280.82,142.24">
        <lane id="1150000#1_0" index="0" allow="pedestrian" speed="13.89" length="132.73" width="3.00" shape="148.24,132.16 280.95,134.34"/>
        <lane id="1150000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="148.19,135.26 280.90,137.44"/>
        <lane id="1150000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="148.14,138.46 280.85,140.64"/>
    </edge>
    <edge id="1150001#1" from="cluster_1150000_1150003" to="1150004" name="Via tjunction 08 2" priority="10" type="highway.tertiary" shape="140.64,125.95 142.18,31.78">
        <lane id="1150001#1_0" index="0" allow="pedestrian" speed="13.89" length="92.18" width="3.00" shape="135.94,125.87 137.45,33.70"/>
        <lane id="1150001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="92.18" shape="139.04,125.92 140.55,33.75"/>
    </edge>
    <edge id="1150001#2" from="1150004" to="1150005" name="Via tjunction 08 2" priority="10" type="highway.tertiary">
        <lane id="1150001#2_0" index="0" allow="pedestrian" speed="13.89" length="29.78" width="3.00" shape="137.51,29.70 138.01,-0.08"/>
        <lane id="1150001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.78" shape="140.61,29.75 141.11,-0.03"/>
    </edge>

    <tlLogic id="cluster_1150000_1150003" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrgGGrGr"/>
        <phase duration="5"  state="GGgrrgGGrrr"/>
        <phase duration="3"  state="yyyrryyyrrr"/>
        <phase duration="37" state="rrrggrrrGrG"/>
        <phase duration="5"  state="rrrggrrrrrr"/>
        <phase duration="3"  state="rrryyrrrrrr"/>
    </tlLogic>

    <junction id="1150001" type="dead_end" x="0.00" y="137.63" incLanes="-1150000#0_0 -1150000#0_1 -1150000#0_2" intLanes="" shape="-0.00,137.63 -0.15,147.03 -0.00,137.63"/>
    <junction id="1150002" type="dead_end" x="280.82" y="142.24" incLanes="1150000#1_0 1150000#1_1 1150000#1_2" intLanes="" shape="280.82,142.24 280.97,132.84 280.82,142.24"/>
    <junction id="1150004" type="priority" x="142.18" y="31.78" incLanes="-1150001#2_0 -1150001#2_1 1150001#1_0 1150001#1_1 :1150004_w1_0 :1150004_w0_0" intLanes=":1150004_0_0 :1150004_1_0 :1150004_c0_0 :1150004_c1_0" shape="148.41,29.88 136.01,29.68 135.95,33.68 148.35,33.88">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1150005" type="dead_end" x="142.71" y="0.00" incLanes="1150001#2_0 1150001#2_1" intLanes="" shape="142.71,-0.00 136.51,-0.10 142.71,-0.00"/>
    <junction id="cluster_1150000_1150003" type="traffic_light" x="140.53" y="132.94" incLanes="-1150000#1_0 -1150000#1_1 -1150000#1_2 -1150001#1_0 -1150001#1_1 1150000#0_0 1150000#0_1 1150000#0_2 :cluster_1150000_1150003_w1_0 :cluster_1150000_1150003_w2_0 :cluster_1150000_1150003_w0_0" intLanes=":cluster_1150000_1150003_0_0 :cluster_1150000_1150003_0_1 :cluster_1150000_1150003_8_0 :cluster_1150000_1150003_9_0 :cluster_1150000_1150003_10_0 :cluster_1150000_1150003_11_0 :cluster_1150000_1150003_6_0 :cluster_1150000_1150003_6_1 :cluster_1150000_1150003_c0_0 :cluster_1150000_1150003_c1_0 :cluster_1150000_1150003_c2_0" shape="147.95,149.46 148.26,130.66 147.44,130.14 147.16,129.49 146.96,128.60 146.86,127.45 146.84,126.05 134.44,125.85 134.23,128.39 134.01,129.28 133.71,129.91 133.33,130.29 132.87,130.41 132.56,149.20">
        <request index="0"  response="10100000000" foes="10100010000" cont="0"/>
        <request index="1"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="2"  response="01111110000" foes="01111110000" cont="1"/>
        <request index="3"  response="01111000000" foes="01111000000" cont="1"/>
        <request index="4"  response="11011000111" foes="11011000111" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="10100011000" foes="10100011100" cont="0"/>
        <request index="7"  response="10100010000" foes="10100011100" cont="0"/>
        <request index="8"  response="00000000000" foes="00011001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>

    <junction id=":cluster_1150000_1150003_8_0" type="internal" x="145.07" y="140.88" incLanes=":cluster_1150000_1150003_2_0 1150000#0_1 1150000#0_2" intLanes=":cluster_1150000_1150003_4_0 :cluster_1150000_1150003_5_0 :cluster_1150000_1150003_6_0 :cluster_1150000_1150003_6_1 :cluster_1150000_1150003_c0_0 :cluster_1150000_1150003_c1_0"/>
    <junction id=":cluster_1150000_1150003_9_0" type="internal" x="144.22" y="133.42" incLanes=":cluster_1150000_1150003_3_0" intLanes=":cluster_1150000_1150003_6_0 :cluster_1150000_1150003_6_1 :cluster_1150000_1150003_c0_0 :cluster_1150000_1150003_c1_0"/>
    <junction id=":cluster_1150000_1150003_10_0" type="internal" x="136.77" y="140.50" incLanes=":cluster_1150000_1150003_4_0" intLanes=":cluster_1150000_1150003_0_0 :cluster_1150000_1150003_0_1 :cluster_1150000_1150003_2_0 :cluster_1150000_1150003_6_0 :cluster_1150000_1150003_6_1 :cluster_1150000_1150003_c1_0 :cluster_1150000_1150003_c2_0"/>
    <junction id=":cluster_1150000_1150003_11_0" type="internal" x="138.59" y="129.93" incLanes=":cluster_1150000_1150003_5_0" intLanes=":cluster_1150000_1150003_2_0 :cluster_1150000_1150003_c1_0 :cluster_1150000_1150003_c2_0"/>

    <connection from="-1150000#1" to="-1150000#0" fromLane="1" toLane="1" via=":cluster_1150000_1150003_0_0" tl="cluster_1150000_1150003" linkIndex="0" dir="s" state="o"/>
    <connection from="-1150000#1" to="-1150000#0" fromLane="2" toLane="2" via=":cluster_1150000_1150003_0_1" tl="cluster_1150000_1150003" linkIndex="1" dir="s" state="o"/>
    <connection from="-1150000#1" to="1150001#1" fromLane="2" toLane="1" via=":cluster_1150000_1150003_2_0" tl="cluster_1150000_1150003" linkIndex="2" dir="l" state="o"/>
    <connection from="-1150001#1" to="1150000#1" fromLane="1" toLane="1" via=":cluster_1150000_1150003_3_0" tl="cluster_1150000_1150003" linkIndex="3" dir="r" state="o"/>
    <connection from="-1150001#1" to="-1150000#0" fromLane="1" toLane="2" via=":cluster_1150000_1150003_4_0" tl="cluster_1150000_1150003" linkIndex="4" dir="l" state="o"/>
    <connection from="-1150001#2" to="-1150001#1" fromLane="1" toLane="1" via=":1150004_0_0" dir="s" state="M"/>
    <connection from="1150000#0" to="1150001#1" fromLane="1" toLane="1" via=":cluster_1150000_1150003_5_0" tl="cluster_1150000_1150003" linkIndex="5" dir="r" state="o"/>
    <connection from="1150000#0" to="1150000#1" fromLane="1" toLane="1" via=":cluster_1150000_1150003_6_0" tl="cluster_1150000_1150003" linkIndex="6" dir="s" state="o"/>
    <connection from="1150000#0" to="1150000#1" fromLane="2" toLane="2" via=":cluster_1150000_1150003_6_1" tl="cluster_1150000_1150003" linkIndex="7" dir="s" state="o"/>
    <connection from="1150001#1" to="1150001#2" fromLane="1" toLane="1" via=":1150004_1_0" dir="s" state="M"/>

    <connection from=":1150004_0" to="-1150001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1150004_1" to="1150001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_0" to="-1150000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_0" to="-1150000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_2" to="1150001#1" fromLane="0" toLane="1" via=":cluster_1150000_1150003_8_0" dir="l" state="m"/>
    <connection from=":cluster_1150000_1150003_8" to="1150001#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1150000_1150003_3" to="1150000#1" fromLane="0" toLane="1" via=":cluster_1150000_1150003_9_0" dir="r" state="m"/>
    <connection from=":cluster_1150000_1150003_9" to="1150000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1150000_1150003_4" to="-1150000#0" fromLane="0" toLane="2" via=":cluster_1150000_1150003_10_0" dir="l" state="m"/>
    <connection from=":cluster_1150000_1150003_10" to="-1150000#0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1150000_1150003_5" to="1150001#1" fromLane="0" toLane="1" via=":cluster_1150000_1150003_11_0" dir="r" state="m"/>
    <connection from=":cluster_1150000_1150003_11" to="1150001#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1150000_1150003_6" to="1150000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_6" to="1150000#1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1150001_w0" to="1150000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1150000#0" to=":1150001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1150002_w0" to="-1150000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1150000#1" to=":1150002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1150004_c0" to=":1150004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1150004_c1" to=":1150004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1150004_w0" to=":1150004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1150004_w0" to="-1150001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1150001#2" to=":1150004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1150004_w1" to=":1150004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1150004_w1" to="1150001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1150001#1" to=":1150004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1150005_w0" to="-1150001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1150001#2" to=":1150005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_c0" to=":cluster_1150000_1150003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_c1" to=":cluster_1150000_1150003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_c2" to=":cluster_1150000_1150003_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_w0" to=":cluster_1150000_1150003_c2" fromLane="0" toLane="0" tl="cluster_1150000_1150003" linkIndex="10" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_w0" to="-1150000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1150000#1" to=":cluster_1150000_1150003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_w1" to=":cluster_1150000_1150003_c0" fromLane="0" toLane="0" tl="cluster_1150000_1150003" linkIndex="8" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_w1" to="1150000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1150001#1" to=":cluster_1150000_1150003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_w2" to=":cluster_1150000_1150003_c1" fromLane="0" toLane="0" tl="cluster_1150000_1150003" linkIndex="9" dir="s" state="M"/>
    <connection from=":cluster_1150000_1150003_w2" to="1150001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1150000#0" to=":cluster_1150000_1150003_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
