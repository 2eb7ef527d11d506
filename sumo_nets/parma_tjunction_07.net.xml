<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_tjunction_07, osm/parma.osm cropped to bbox 10.3260610,44.8068710,10.3298660,44.8095700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604872.05,-4962364.29" convBoundary="0.00,0.00,280.83,142.23" origBoundary="10.326188,44.806961,10.329739,44.808221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1140001_0" function="internal">
        <lane id=":1140001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="172.70,142.06 168.70,142.00"/>
    </edge>
    <edge id=":1140001_1" function="internal">
        <lane id=":1140001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="168.76,138.80 172.76,138.86"/>
    </edge>
    <edge id=":1140001_c0" function="crossing" crossingEdges="1140000#2 -1140000#2">
        <lane id=":1140001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="170.78,137.23 170.68,143.63" outlineShape="172.78,137.26 172.68,143.76 168.68,143.60 168.63,146.60 172.63,146.66 172.68,143.66 168.68,143.60 168.78,137.20 168.82,135.20 168.78,137.20"/>
    </edge>
    <edge id=":1140001_c1" function="crossing" crossingEdges="-1140000#1 1140000#1">
        <lane id=":1140001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="170.68,143.63 170.78,137.23" outlineShape="168.68,143.60 168.78,137.20 172.78,137.26 168.78,137.20 172.78,137.26 172.68,143.66 168.68,143.60 168.68,143.70"/>
    </edge>
    <edge id=":1140001_w0" function="walkingarea">
        <lane id=":1140001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="172.68,143.66 168.68,143.60 168.63,146.60 172.63,146.66 172.68,143.66 168.68,143.60"/>
    </edge>
    <edge id=":1140001_w1" function="walkingarea">
        <lane id=":1140001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="168.78,137.20 172.78,137.26 172.83,134.26 168.83,134.20 168.78,137.20 172.78,137.26"/>
    </edge>
    <edge id=":1140002_w0" function="walkingarea">
        <lane id=":1140002_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,134.44 0.10,131.44 -0.10,143.84 -0.05,140.84"/>
    </edge>
    <edge id=":1140003_w0" function="walkingarea">
        <lane id=":1140003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.78,145.43 280.73,148.43 280.93,136.03 280.88,139.03"/>
    </edge>
    <edge id=":1140005_0" function="internal">
        <lane id=":1140005_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="142.84,89.42 142.78,93.42"/>
    </edge>
    <edge id=":1140005_1" function="internal">
        <lane id=":1140005_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="139.58,93.36 139.64,89.36"/>
    </edge>
    <edge id=":1140005_c0" function="crossing" crossingEdges="1140001#2 -1140001#2">
        <lane id=":1140005_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.01,91.34 144.41,91.44" outlineShape="138.04,89.34 144.44,89.44 146.38,93.47 147.38,93.49 147.44,89.49 144.44,89.44 144.38,93.44 144.44,89.44 144.38,93.44 137.98,93.34 137.94,89.34 135.04,89.29 134.98,93.29 137.98,93.34"/>
    </edge>
    <edge id=":1140005_c1" function="crossing" crossingEdges="-1140001#1 1140001#1">
        <lane id=":1140005_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.41,91.44 138.01,91.34" outlineShape="144.38,93.44 137.98,93.34 138.04,89.34 135.04,89.29 134.98,93.29 137.88,93.34 138.04,89.34 144.44,89.44 144.38,93.44 147.38,93.49 147.44,89.49 144.44,89.44"/>
    </edge>
    <edge id=":1140005_w0" function="walkingarea">
        <lane id=":1140005_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="144.44,89.44 144.38,93.44 147.38,93.49 147.44,89.49 144.44,89.44 144.38,93.44"/>
    </edge>
    <edge id=":1140005_w1" function="walkingarea">
        <lane id=":1140005_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="137.98,93.34 138.04,89.34 135.04,89.29 134.98,93.29 137.98,93.34 138.04,89.34"/>
    </edge>
    <edge id=":1140006_w0" function="walkingarea">
        <lane id=":1140006_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="145.90,0.05 148.90,0.10 136.50,-0.10 139.50,-0.05"/>
    </edge>
    <edge id=":cluster_1140000_1140004_0" function="internal">
        <lane id=":cluster_1140000_1140004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="148.09,141.66 132.70,141.40"/>
    </edge>
    <edge id=":cluster_1140000_1140004_1" function="internal">
        <lane id=":cluster_1140000_1140004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.48" length="3.11" shape="148.09,141.66 145.08,140.88"/>
    </edge>
    <edge id=":cluster_1140000_1140004_6" function="internal">
        <lane id=":cluster_1140000_1140004_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.48" length="17.21" shape="145.08,140.88 144.04,140.62 141.18,137.65 139.52,132.75 139.05,125.92"/>
    </edge>
    <edge id=":cluster_1140000_1140004_2" function="internal">
        <lane id=":cluster_1140000_1140004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.28" length="10.37" shape="142.25,125.98 142.54,131.40 143.62,135.29 144.19,136.00"/>
    </edge>
    <edge id=":cluster_1140000_1140004_3" function="internal">
        <lane id=":cluster_1140000_1140004_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.47" length="16.13" shape="142.25,125.98 141.56,132.78 139.74,137.62 136.78,140.50"/>
    </edge>
    <edge id=":cluster_1140000_1140004_7" function="internal">
        <lane id=":cluster_1140000_1140004_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.28" length="4.88" shape="144.19,136.00 145.49,137.64 148.15,138.46"/>
    </edge>
    <edge id=":cluster_1140000_1140004_8" function="internal">
        <lane id=":cluster_1140000_1140004_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.47" length="4.18" shape="136.78,140.50 132.70,141.40"/>
    </edge>
    <edge id=":cluster_1140000_1140004_4" function="internal">
        <lane id=":cluster_1140000_1140004_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.27" length="11.24" shape="132.75,138.20 135.43,137.47 137.37,135.18 138.58,131.33 138.70,129.92"/>
    </edge>
    <edge id=":cluster_1140000_1140004_5" function="internal">
        <lane id=":cluster_1140000_1140004_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="132.75,138.20 148.15,138.46"/>
    </edge>
    <edge id=":cluster_1140000_1140004_9" function="internal">
        <lane id=":cluster_1140000_1140004_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.27" length="4.01" shape="138.70,129.92 139.05,125.92"/>
    </edge>
    <edge id=":cluster_1140000_1140004_c0" function="crossing" crossingEdges="1140000#1 -1140000#1">
        <lane id=":cluster_1140000_1140004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.17,136.82 146.07,143.22" outlineShape="148.17,136.86 148.07,143.26 144.07,143.19 144.17,136.79 144.98,134.36 145.69,135.62 146.80,136.54"/>
    </edge>
    <edge id=":cluster_1140000_1140004_c1" function="crossing" crossingEdges="1140001#1 -1140001#1">
        <lane id=":cluster_1140000_1140004_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.42,127.90 143.82,128.00" outlineShape="137.35,125.90 143.85,126.00 143.92,129.30 144.01,130.00 137.16,129.89 137.27,129.19"/>
    </edge>
    <edge id=":cluster_1140000_1140004_c2" function="crossing" crossingEdges="-1140000#0 1140000#0">
        <lane id=":cluster_1140000_1140004_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="134.67,143.04 134.78,136.64" outlineShape="132.67,143.00 132.78,136.60 134.16,136.33 135.30,135.45 136.05,134.21 136.78,136.67 136.67,143.07 132.67,143.10 132.62,146.00 148.02,146.26 148.07,143.26 144.07,143.19 136.67,143.07"/>
    </edge>
    <edge id=":cluster_1140000_1140004_w0" function="walkingarea">
        <lane id=":cluster_1140000_1140004_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.79" width="4.00" shape="136.67,143.07 132.67,143.00 132.62,146.00 148.02,146.26 148.07,143.26 144.07,143.19"/>
    </edge>
    <edge id=":cluster_1140000_1140004_w1" function="walkingarea">
        <lane id=":cluster_1140000_1140004_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.21" width="4.00" shape="148.17,136.86 148.22,133.86 146.85,126.05 143.85,126.00 143.92,129.30 144.25,132.00 144.84,134.11 145.69,135.62 146.80,136.54"/>
    </edge>
    <edge id=":cluster_1140000_1140004_w2" function="walkingarea">
        <lane id=":cluster_1140000_1140004_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.21" width="4.00" shape="137.45,125.90 134.45,125.85 132.82,133.61 132.78,136.60 134.16,136.33 135.30,135.45 136.19,133.96 136.85,131.88 137.27,129.19"/>
    </edge>

    <edge id="-1140000#0" from="cluster_1140000_1140004" to="1140002" name="Via tjunction 07 1" priority="10" type="highway.tertiary" shape="140.42,139.93 0.00,137.64">
        <lane id="-1140000#0_0" index="0" allow="pedestrian" speed="13.89" length="132.74" width="3.00" shape="132.65,144.50 -0.08,142.34"/>
        <lane id="-1140000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.74" shape="132.70,141.40 -0.03,139.24"/>
    </edge>
    <edge id="-1140000#1" from="1140001" to="cluster_1140000_1140004" name="Via tjunction 07 1" priority="10" type="highway.tertiary" shape="170.73,140.43 140.42,139.93">
        <lane id="-1140000#1_0" index="0" allow="pedestrian" speed="13.89" length="20.61" width="3.00" shape="168.65,145.10 148.04,144.76"/>
        <lane id="-1140000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.61" shape="168.70,142.00 148.09,141.66"/>
    </edge>
    <edge id="-1140000#2" from="1140003" to="1140001" name="Via tjunction 07 1" priority="10" type="highway.tertiary">
        <lane id="-1140000#2_0" index="0" allow="pedestrian" speed="13.89" length="108.11" width="3.00" shape="280.75,146.93 172.65,145.16"/>
        <lane id="-1140000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.11" shape="280.80,143.83 172.70,142.06"/>
    </edge>
    <edge id="-1140001#1" from="1140005" to="cluster_1140000_1140004" name="Via tjunction 07 2" priority="10" type="highway.tertiary" shape="141.21,91.39 140.65,125.95">
        <lane id="-1140001#1_0" index="0" allow="pedestrian" speed="13.89" length="32.56" width="3.00" shape="145.88,93.47 145.35,126.03"/>
        <lane id="-1140001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.56" shape="142.78,93.42 142.25,125.98"/>
    </edge>
    <edge id="-1140001#2" from="1140006" to="1140005" name="Via tjunction 07 2" priority="10" type="highway.tertiary">
        <lane id="-1140001#2_0" index="0" allow="pedestrian" speed="13.89" length="89.40" width="3.00" shape="147.40,0.08 145.94,89.47"/>
        <lane id="-1140001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.40" shape="144.30,0.03 142.84,89.42"/>
    </edge>
    <edge id="1140000#0" from="1140002" to="cluster_1140000_1140004" name="Via tjunction 07 1" priority="10" type="highway.tertiary" shape="0.00,137.64 140.42,139.93">
        <lane id="1140000#0_0" index="0" allow="pedestrian" speed="13.89" length="132.74" width="3.00" shape="0.08,132.94 132.80,135.11"/>
        <lane id="1140000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.74" shape="0.03,136.04 132.75,138.20"/>
    </edge>
    <edge id="1140000#1" from="cluster_1140000_1140004" to="1140001" name="Via tjunction 07 1" priority="10" type="highway.tertiary" shape="140.42,139.93 170.73,140.43">
        <lane id="1140000#1_0" index="0" allow="pedestrian" speed="13.89" length="20.61" width="3.00" shape="148.20,135.36 168.81,135.70"/>
        <lane id="1140000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.61" shape="148.15,138.46 168.76,138.80"/>
    </edge>
    <edge id="1140000#2" from="1140001" to="1140003" name="Via tjunction 07 1" priority="10" type="highway.tertiary">
        <lane id="1140000#2_0" index="0" allow="pedestrian" speed="13.89" length="108.11" width="3.00" shape="172.81,135.76 280.91,137.53"/>
        <lane id="1140000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.11" shape="172.76,138.86 280.86,140.63"/>
    </edge>
    <edge id="1140001#1" from="cluster_1140000_1140004" to="1140005" name="Via tjunction 07 2" priority="10" type="highway.tertiary" shape="140.65,125.95 141.21,91.39">
        <lane id="1140001#1_0" index="0" allow="pedestrian" speed="13.89" length="32.56" width="3.00" shape="135.95,125.87 136.48,93.31"/>
        <lane id="1140001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.56" shape="139.05,125.92 139.58,93.36"/>
    </edge>
    <edge id="1140001#2" from="1140005" to="1140006" name="Via tjunction 07 2" priority="10" type="highway.tertiary">
        <lane id="1140001#2_0" index="0" allow="pedestrian" speed="13.89" length="89.40" width="3.00" shape="136.54,89.31 138.00,-0.08"/>
        <lane id="1140001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.40" shape="139.64,89.36 141.10,-0.03"/>
    </edge>

    <tlLogic id="cluster_1140000_1140004" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>

    <junction id="1140001" type="priority" x="170.73" y="140.43" incLanes="-1140000#2_0 -1140000#2_1 1140000#1_0 1140000#1_1 :1140001_w1_0 :1140001_w0_0" intLanes=":1140001_0_0 :1140001_1_0 :1140001_c0_0 :1140001_c1_0" shape="172.63,146.66 172.83,134.26 168.83,134.20 168.63,146.60">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1140002" type="dead_end" x="0.00" y="137.64" incLanes="-1140000#0_0 -1140000#0_1" intLanes="" shape="-0.00,137.64 -0.10,143.84 -0.00,137.64"/>
    <junction id="1140003" type="dead_end" x="280.83" y="142.23" incLanes="1140000#2_0 1140000#2_1" intLanes="" shape="280.83,142.23 280.93,136.03 280.83,142.23"/>
    <junction id="1140005" type="priority" x="141.21" y="91.39" incLanes="-1140001#2_0 -1140001#2_1 1140001#1_0 1140001#1_1 :1140005_w1_0 :1140005_w0_0" intLanes=":1140005_0_0 :1140005_1_0 :1140005_c0_0 :1140005_c1_0" shape="147.44,89.49 135.04,89.29 134.98,93.29 147.38,93.49">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1140006" type="dead_end" x="142.70" y="0.00" incLanes="1140001#2_0 1140001#2_1" intLanes="" shape="142.70,0.00 136.50,-0.10 142.70,0.00"/>
    <junction id="cluster_1140000_1140004" type="traffic_light" x="140.53" y="132.94" incLanes="-1140000#1_0 -1140000#1_1 -1140001#1_0 -1140001#1_1 1140000#0_0 1140000#0_1 :cluster_1140000_1140004_w1_0 :cluster_1140000_1140004_w2_0 :cluster_1140000_1140004_w0_0" intLanes=":cluster_1140000_1140004_0_0 :cluster_1140000_1140004_6_0 :cluster_1140000_1140004_7_0 :cluster_1140000_1140004_8_0 :cluster_1140000_1140004_9_0 :cluster_1140000_1140004_5_0 :cluster_1140000_1140004_c0_0 :cluster_1140000_1140004_c1_0 :cluster_1140000_1140004_c2_0" shape="148.02,146.26 148.22,133.86 147.40,132.98 147.13,131.89 146.95,130.38 146.85,128.43 146.85,126.05 134.45,125.85 134.37,128.23 134.21,130.17 133.98,131.68 133.67,132.75 133.29,133.40 132.82,133.61 132.62,146.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>

    <junction id=":cluster_1140000_1140004_6_0" type="internal" x="145.08" y="140.88" incLanes=":cluster_1140000_1140004_1_0 1140000#0_1" intLanes=":cluster_1140000_1140004_3_0 :cluster_1140000_1140004_4_0 :cluster_1140000_1140004_5_0 :cluster_1140000_1140004_c0_0 :cluster_1140000_1140004_c1_0"/>
    <junction id=":cluster_1140000_1140004_7_0" type="internal" x="144.19" y="136.00" incLanes=":cluster_1140000_1140004_2_0" intLanes=":cluster_1140000_1140004_5_0 :cluster_1140000_1140004_c0_0 :cluster_1140000_1140004_c1_0"/>
    <junction id=":cluster_1140000_1140004_8_0" type="internal" x="136.78" y="140.50" incLanes=":cluster_1140000_1140004_3_0" intLanes=":cluster_1140000_1140004_0_0 :cluster_1140000_1140004_1_0 :cluster_1140000_1140004_5_0 :cluster_1140000_1140004_c1_0 :cluster_1140000_1140004_c2_0"/>
    <junction id=":cluster_1140000_1140004_9_0" type="internal" x="138.70" y="129.92" incLanes=":cluster_1140000_1140004_4_0" intLanes=":cluster_1140000_1140004_1_0 :cluster_1140000_1140004_c1_0 :cluster_1140000_1140004_c2_0"/>

    <connection from="-1140000#1" to="-1140000#0" fromLane="1" toLane="1" via=":cluster_1140000_1140004_0_0" tl="cluster_1140000_1140004" linkIndex="0" dir="s" state="o"/>
    <connection from="-1140000#1" to="1140001#1" fromLane="1" toLane="1" via=":cluster_1140000_1140004_1_0" tl="cluster_1140000_1140004" linkIndex="1" dir="l" state="o"/>
    <connection from="-1140000#2" to="-1140000#1" fromLane="1" toLane="1" via=":1140001_0_0" dir="s" state="M"/>
    <connection from="-1140001#1" to="1140000#1" fromLane="1" toLane="1" via=":cluster_1140000_1140004_2_0" tl="cluster_1140000_1140004" linkIndex="2" dir="r" state="o"/>
    <connection from="-1140001#1" to="-1140000#0" fromLane="1" toLane="1" via=":cluster_1140000_1140004_3_0" tl="cluster_1140000_1140004" linkIndex="3" dir="l" state="o"/>
    <connection from="-1140001#2" to="-1140001#1" fromLane="1" toLane="1" via=":1140005_0_0" dir="s" state="M"/>
    <connection from="1140000#0" to="1140001#1" fromLane="1" toLane="1" via=":cluster_1140000_1140004_4_0" tl="cluster_1140000_1140004" linkIndex="4" dir="r" state="o"/>
    <connection from="1140000#0" to="1140000#1" fromLane="1" toLane="1" via=":cluster_1140000_1140004_5_0" tl="cluster_1140000_1140004" linkIndex="5" dir="s" state="o"/>
    <connection from="1140000#1" to="1140000#2" fromLane="1" toLane="1" via=":1140001_1_0" dir="s" state="M"/>
    <connection from="1140001#1" to="1140001#2" fromLane="1" toLane="1" via=":1140005_1_0" dir="s" state="M"/>

    <connection from=":1140001_0" to="-1140000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1140001_1" to="1140000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1140005_0" to="-1140001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1140005_1" to="1140001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_0" to="-1140000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_1" to="1140001#1" fromLane="0" toLane="1" via=":cluster_1140000_1140004_6_0" dir="l" state="m"/>
    <connection from=":cluster_1140000_1140004_6" to="1140001#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1140000_1140004_2" to="1140000#1" fromLane="0" toLane="1" via=":cluster_1140000_1140004_7_0" dir="r" state="m"/>
    <connection from=":cluster_1140000_1140004_7" to="1140000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1140000_1140004_3" to="-1140000#0" fromLane="0" toLane="1" via=":cluster_1140000_1140004_8_0" dir="l" state="m"/>
    <connection from=":cluster_1140000_1140004_8" to="-1140000#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1140000_1140004_4" to="1140001#1" fromLane="0" toLane="1" via=":cluster_1140000_1140004_9_0" dir="r" state="m"/>
    <connection from=":cluster_1140000_1140004_9" to="1140001#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1140000_1140004_5" to="1140000#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1140001_c0" to=":1140001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140001_c1" to=":1140001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140001_w0" to=":1140001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1140001_w0" to="-1140000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1140000#2" to=":1140001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140001_w1" to=":1140001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1140001_w1" to="1140000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1140000#1" to=":1140001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140002_w0" to="1140000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1140000#0" to=":1140002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140003_w0" to="-1140000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1140000#2" to=":1140003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140005_c0" to=":1140005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140005_c1" to=":1140005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140005_w0" to=":1140005_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1140005_w0" to="-1140001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1140001#2" to=":1140005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140005_w1" to=":1140005_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1140005_w1" to="1140001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1140001#1" to=":1140005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1140006_w0" to="-1140001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1140001#2" to=":1140006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_c0" to=":cluster_1140000_1140004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_c1" to=":cluster_1140000_1140004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_c2" to=":cluster_1140000_1140004_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_w0" to=":cluster_1140000_1140004_c2" fromLane="0" toLane="0" tl="cluster_1140000_1140004" linkIndex="8" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_w0" to="-1140000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1140000#1" to=":cluster_1140000_1140004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_w1" to=":cluster_1140000_1140004_c0" fromLane="0" toLane="0" tl="cluster_1140000_1140004" linkIndex="6" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_w1" to="1140000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1140001#1" to=":cluster_1140000_1140004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_w2" to=":cluster_1140000_1140004_c1" fromLane="0" toLane="0" tl="cluster_1140000_1140004" linkIndex="7" dir="s" state="M"/>
    <connection from=":cluster_1140000_1140004_w2" to="1140001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1140000#0" to=":cluster_1140000_1140004_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
