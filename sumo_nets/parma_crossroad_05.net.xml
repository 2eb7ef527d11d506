<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_05, osm/parma.osm cropped to bbox 10.3154070,44.8030920,10.3192110,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.join tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604036.32,-4961930.76" convBoundary="0.00,0.00,280.82,279.88" origBoundary="10.315533,44.803182,10.319084,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1200002_w0" function="walkingarea">
        <lane id=":1200002_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.77,145.42 280.72,148.42 280.92,136.02 280.87,139.02"/>
    </edge>
    <edge id=":1200003_w0" function="walkingarea">
        <lane id=":1200003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,134.47 0.10,131.47 -0.10,143.87 -0.05,140.87"/>
    </edge>
    <edge id=":1200004_w0" function="walkingarea">
        <lane id=":1200004_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="134.94,279.83 131.94,279.78 144.34,279.98 141.34,279.93"/>
    </edge>
    <edge id=":1200005_w0" function="walkingarea">
        <lane id=":1200005_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="145.88,0.05 148.88,0.10 136.48,-0.10 139.48,-0.05"/>
    </edge>
    <edge id=":cluster_1200000_1200001_0" function="internal">
        <lane id=":cluster_1200000_1200001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="10.43" shape="154.43,141.77 148.98,142.06 145.07,143.14 144.36,143.71"/>
    </edge>
    <edge id=":cluster_1200000_1200001_1" function="internal">
        <lane id=":cluster_1200000_1200001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="154.43,141.77 132.68,141.42"/>
    </edge>
    <edge id=":cluster_1200000_1200001_2" function="internal">
        <lane id=":cluster_1200000_1200001_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.49" length="7.15" shape="154.43,141.77 147.60,141.08 147.34,140.98"/>
    </edge>
    <edge id=":cluster_1200000_1200001_12" function="internal">
        <lane id=":cluster_1200000_1200001_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="4.88" shape="144.36,143.71 142.71,145.01 141.88,147.67"/>
    </edge>
    <edge id=":cluster_1200000_1200001_13" function="internal">
        <lane id=":cluster_1200000_1200001_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.49" length="13.23" shape="147.34,140.98 142.73,139.25 139.85,136.30 138.94,132.22"/>
    </edge>
    <edge id=":cluster_1200000_1200001_3" function="internal">
        <lane id=":cluster_1200000_1200001_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="11.30" shape="142.13,132.27 142.87,134.95 145.17,136.89 149.05,138.10 150.49,138.23"/>
    </edge>
    <edge id=":cluster_1200000_1200001_4" function="internal">
        <lane id=":cluster_1200000_1200001_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="142.13,132.27 141.88,147.67"/>
    </edge>
    <edge id=":cluster_1200000_1200001_5" function="internal">
        <lane id=":cluster_1200000_1200001_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="4.23" shape="142.13,132.27 141.49,136.33 141.43,136.42"/>
    </edge>
    <edge id=":cluster_1200000_1200001_14" function="internal">
        <lane id=":cluster_1200000_1200001_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="4.01" shape="150.49,138.23 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1200000_1200001_15" function="internal">
        <lane id=":cluster_1200000_1200001_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="10.77" shape="141.43,136.42 139.70,139.20 136.76,140.90 132.68,141.42"/>
    </edge>
    <edge id=":cluster_1200000_1200001_6" function="internal">
        <lane id=":cluster_1200000_1200001_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="132.74,138.22 135.41,137.88 137.34,136.76 137.69,136.20"/>
    </edge>
    <edge id=":cluster_1200000_1200001_7" function="internal">
        <lane id=":cluster_1200000_1200001_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="132.74,138.22 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1200000_1200001_8" function="internal">
        <lane id=":cluster_1200000_1200001_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="4.23" shape="132.74,138.22 136.80,138.86 136.90,138.92"/>
    </edge>
    <edge id=":cluster_1200000_1200001_16" function="internal">
        <lane id=":cluster_1200000_1200001_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="137.69,136.20 138.51,134.88 138.94,132.22"/>
    </edge>
    <edge id=":cluster_1200000_1200001_17" function="internal">
        <lane id=":cluster_1200000_1200001_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="10.77" shape="136.90,138.92 139.67,140.65 141.37,143.59 141.88,147.67"/>
    </edge>
    <edge id=":cluster_1200000_1200001_9" function="internal">
        <lane id=":cluster_1200000_1200001_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="138.69,147.62 138.35,144.94 137.23,143.01 136.67,142.66"/>
    </edge>
    <edge id=":cluster_1200000_1200001_10" function="internal">
        <lane id=":cluster_1200000_1200001_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="138.69,147.62 138.94,132.22"/>
    </edge>
    <edge id=":cluster_1200000_1200001_11" function="internal">
        <lane id=":cluster_1200000_1200001_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.49" length="3.10" shape="138.69,147.62 139.46,144.61"/>
    </edge>
    <edge id=":cluster_1200000_1200001_18" function="internal">
        <lane id=":cluster_1200000_1200001_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="136.67,142.66 135.35,141.84 132.68,141.42"/>
    </edge>
    <edge id=":cluster_1200000_1200001_19" function="internal">
        <lane id=":cluster_1200000_1200001_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.49" length="17.28" shape="139.46,144.61 139.73,143.56 142.71,140.70 147.63,139.04 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1200000_1200001_c0" function="crossing" crossingEdges="1200000#1 -1200000#1">
        <lane id=":cluster_1200000_1200001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="152.51,136.94 152.41,143.34" outlineShape="154.51,136.97 154.41,143.37 151.09,143.44 150.41,143.52 150.52,136.69 151.20,136.79"/>
    </edge>
    <edge id=":cluster_1200000_1200001_c1" function="crossing" crossingEdges="1200003 -1200003">
        <lane id=":cluster_1200000_1200001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.30,134.19 143.70,134.29" outlineShape="137.34,132.19 143.73,132.29 144.01,133.67 144.90,134.81 146.13,135.56 143.67,136.29 137.27,136.19 135.27,136.16 136.16,135.55 136.79,134.68 137.19,133.56"/>
    </edge>
    <edge id=":cluster_1200000_1200001_c2" function="crossing" crossingEdges="1200001 -1200001">
        <lane id=":cluster_1200000_1200001_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="134.66,143.05 134.76,136.65" outlineShape="132.66,143.02 132.76,136.62 132.76,136.52 134.14,136.51 135.27,136.16 136.16,135.55 136.79,134.68 136.63,145.08 136.02,144.19 135.15,143.56 134.03,143.16"/>
    </edge>
    <edge id=":cluster_1200000_1200001_c3" function="crossing" crossingEdges="1200002 -1200002">
        <lane id=":cluster_1200000_1200001_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.52,145.69 137.12,145.59" outlineShape="143.48,147.69 137.09,147.59 136.98,146.21 136.63,145.08 136.02,144.19 135.15,143.56 137.15,143.59 143.55,143.69 145.99,144.51 144.73,145.21 143.81,146.32"/>
    </edge>
    <edge id=":cluster_1200000_1200001_w0" function="walkingarea">
        <lane id=":cluster_1200000_1200001_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.26" width="4.00" shape="143.48,147.69 146.48,147.74 154.36,146.37 154.41,143.37 151.09,143.44 148.37,143.77 146.25,144.36 144.73,145.21 143.81,146.32"/>
    </edge>
    <edge id=":cluster_1200000_1200001_w1" function="walkingarea">
        <lane id=":cluster_1200000_1200001_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.26" width="4.00" shape="154.51,136.97 154.56,133.97 146.73,132.34 143.73,132.29 144.01,133.67 144.90,134.81 146.39,135.71 148.49,136.37 151.20,136.79"/>
    </edge>
    <edge id=":cluster_1200000_1200001_w2" function="walkingarea">
        <lane id=":cluster_1200000_1200001_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="137.34,132.19 134.34,132.14 132.81,133.62 132.76,136.62 134.14,136.51 135.27,136.16 136.16,135.55 136.79,134.68 137.19,133.56"/>
    </edge>
    <edge id=":cluster_1200000_1200001_w3" function="walkingarea">
        <lane id=":cluster_1200000_1200001_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="132.66,143.02 132.61,146.01 134.09,147.54 137.09,147.59 136.98,146.21 136.63,145.08 136.02,144.19 135.15,143.56 134.03,143.16"/>
    </edge>

    <edge id="-1200000#1" from="1200002" to="cluster_1200000_1200001" name="Via crossroad 05 1" priority="10" type="highway.tertiary" shape="280.82,142.22 154.46,140.17">
        <lane id="-1200000#1_0" index="0" allow="pedestrian" speed="13.89" length="126.38" width="3.00" shape="280.74,146.92 154.38,144.87"/>
        <lane id="-1200000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.38" shape="280.79,143.82 154.43,141.77"/>
    </edge>
    <edge id="-1200001" from="1200003" to="cluster_1200000_1200001" name="Via crossroad 05 2" priority="10" type="highway.tertiary" shape="0.00,137.67 140.41,139.94">
        <lane id="-1200001_0" index="0" allow="pedestrian" speed="13.89" length="132.73" width="3.00" shape="0.08,132.97 132.79,135.12"/>
        <lane id="-1200001_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="0.03,136.07 132.74,138.22"/>
    </edge>
    <edge id="-1200002" from="1200004" to="cluster_1200000_1200001" name="Via crossroad 05 3" priority="10" type="highway.tertiary" shape="138.14,279.88 140.41,139.94">
        <lane id="-1200002_0" index="0" allow="pedestrian" speed="13.89" length="132.26" width="3.00" shape="133.44,279.80 135.59,147.56"/>
        <lane id="-1200002_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.26" shape="136.54,279.85 138.69,147.62"/>
    </edge>
    <edge id="-1200003" from="1200005" to="cluster_1200000_1200001" name="Via crossroad 05 4" priority="10" type="highway.tertiary" shape="142.68,0.00 140.41,139.94">
        <lane id="-1200003_0" index="0" allow="pedestrian" speed="13.89" length="132.26" width="3.00" shape="147.38,0.08 145.23,132.32"/>
        <lane id="-1200003_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.26" shape="144.28,0.03 142.13,132.27"/>
    </edge>
    <edge id="1200000#1" from="cluster_1200000_1200001" to="1200002" name="Via crossroad 05 1" priority="10" type="highway.tertiary" shape="154.46,140.17 280.82,142.22">
        <lane id="1200000#1_0" index="0" allow="pedestrian" speed="13.89" length="126.38" width="3.00" shape="154.54,135.47 280.90,137.52"/>
        <lane id="1200000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.38" shape="154.49,138.57 280.85,140.62"/>
    </edge>
    <edge id="1200001" from="cluster_1200000_1200001" to="1200003" name="Via crossroad 05 2" priority="10" type="highway.tertiary" shape="140.41,139.94 0.00,137.67">
        <lane id="1200001_0" index="0" allow="pedestrian" speed="13.89" length="132.73" width="3.00" shape="132.63,144.51 -0.08,142.37"/>
        <lane id="1200001_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="132.68,141.42 -0.03,139.27"/>
    </edge>
    <edge id="1200002" from="cluster_1200000_1200001" to="1200004" name="Via crossroad 05 3" priority="10" type="highway.tertiary" shape="140.41,139.94 138.14,279.88">
        <lane id="1200002_0" index="0" allow="pedestrian" speed="13.89" length="132.26" width="3.00" shape="144.98,147.72 142.84,279.96"/>
        <lane id="1200002_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.26" shape="141.88,147.67 139.74,279.91"/>
    </edge>
    <edge id="1200003" from="cluster_1200000_1200001" to="1200005" name="Via crossroad 05 4" priority="10" type="highway.tertiary" shape="140.41,139.94 142.68,0.00">
        <lane id="1200003_0" index="0" allow="pedestrian" speed="13.89" length="132.26" width="3.00" shape="135.84,132.17 137.98,-0.08"/>
        <lane id="1200003_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.26" shape="138.94,132.22 141.08,-0.03"/>
    </edge>

    <tlLogic id="cluster_1200000_1200001" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>

    <junction id="1200002" type="dead_end" x="280.82" y="142.22" incLanes="1200000#1_0 1200000#1_1" intLanes="" shape="280.82,142.22 280.92,136.02 280.82,142.22"/>
    <junction id="1200003" type="dead_end" x="0.00" y="137.67" incLanes="1200001_0 1200001_1" intLanes="" shape="0.00,137.67 -0.10,143.87 0.00,137.67"/>
    <junction id="1200004" type="dead_end" x="138.14" y="279.88" incLanes="1200002_0 1200002_1" intLanes="" shape="138.14,279.88 144.34,279.98 138.14,279.88"/>
    <junction id="1200005" type="dead_end" x="142.68" y="0.00" incLanes="1200003_0 1200003_1" intLanes="" shape="142.68,0.00 136.48,-0.10 142.68,0.00"/>
    <junction id="cluster_1200000_1200001" type="traffic_light" x="147.43" y="140.06" incLanes="-1200000#1_0 -1200000#1_1 -1200003_0 -1200003_1 -1200001_0 -1200001_1 -1200002_0 -1200002_1 :cluster_1200000_1200001_w1_0 :cluster_1200000_1200001_w2_0 :cluster_1200000_1200001_w3_0 :cluster_1200000_1200001_w0_0" intLanes=":cluster_1200000_1200001_12_0 :cluster_1200000_1200001_1_0 :cluster_1200000_1200001_13_0 :cluster_1200000_1200001_14_0 :cluster_1200000_1200001_4_0 :cluster_1200000_1200001_15_0 :cluster_1200000_1200001_16_0 :cluster_1200000_1200001_7_0 :cluster_1200000_1200001_17_0 :cluster_1200000_1200001_18_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_19_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c1_0 :cluster_1200000_1200001_c2_0 :cluster_1200000_1200001_c3_0" shape="154.36,146.37 154.56,133.97 152.16,133.89 150.20,133.73 148.68,133.50 147.59,133.19 146.94,132.80 146.73,132.34 134.34,132.14 134.16,132.97 133.94,133.26 133.65,133.46 133.27,133.58 132.81,133.62 132.61,146.01 133.44,146.20 133.73,146.41 133.93,146.70 134.05,147.08 134.09,147.54 146.48,147.74 147.37,146.92 148.47,146.65 150.00,146.47 151.96,146.37">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011100000100" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100011100" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>

    <junction id=":cluster_1200000_1200001_12_0" type="internal" x="144.36" y="143.71" incLanes=":cluster_1200000_1200001_0_0" intLanes=":cluster_1200000_1200001_4_0 :cluster_1200000_1200001_8_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c3_0"/>
    <junction id=":cluster_1200000_1200001_13_0" type="internal" x="147.34" y="140.98" incLanes=":cluster_1200000_1200001_2_0 -1200001_1" intLanes=":cluster_1200000_1200001_4_0 :cluster_1200000_1200001_5_0 :cluster_1200000_1200001_6_0 :cluster_1200000_1200001_7_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_11_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c1_0"/>
    <junction id=":cluster_1200000_1200001_14_0" type="internal" x="150.49" y="138.23" incLanes=":cluster_1200000_1200001_3_0" intLanes=":cluster_1200000_1200001_7_0 :cluster_1200000_1200001_11_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c1_0"/>
    <junction id=":cluster_1200000_1200001_15_0" type="internal" x="141.43" y="136.42" incLanes=":cluster_1200000_1200001_5_0 -1200002_1" intLanes=":cluster_1200000_1200001_1_0 :cluster_1200000_1200001_2_0 :cluster_1200000_1200001_7_0 :cluster_1200000_1200001_8_0 :cluster_1200000_1200001_9_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_c1_0 :cluster_1200000_1200001_c2_0"/>
    <junction id=":cluster_1200000_1200001_16_0" type="internal" x="137.69" y="136.20" incLanes=":cluster_1200000_1200001_6_0" intLanes=":cluster_1200000_1200001_2_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_c1_0 :cluster_1200000_1200001_c2_0"/>
    <junction id=":cluster_1200000_1200001_17_0" type="internal" x="136.90" y="138.92" incLanes=":cluster_1200000_1200001_8_0 -1200000#1_1" intLanes=":cluster_1200000_1200001_0_0 :cluster_1200000_1200001_1_0 :cluster_1200000_1200001_4_0 :cluster_1200000_1200001_5_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_11_0 :cluster_1200000_1200001_c2_0 :cluster_1200000_1200001_c3_0"/>
    <junction id=":cluster_1200000_1200001_18_0" type="internal" x="136.67" y="142.66" incLanes=":cluster_1200000_1200001_9_0" intLanes=":cluster_1200000_1200001_1_0 :cluster_1200000_1200001_5_0 :cluster_1200000_1200001_c2_0 :cluster_1200000_1200001_c3_0"/>
    <junction id=":cluster_1200000_1200001_19_0" type="internal" x="139.46" y="144.61" incLanes=":cluster_1200000_1200001_11_0 -1200003_1" intLanes=":cluster_1200000_1200001_1_0 :cluster_1200000_1200001_2_0 :cluster_1200000_1200001_3_0 :cluster_1200000_1200001_4_0 :cluster_1200000_1200001_7_0 :cluster_1200000_1200001_8_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c3_0"/>

    <connection from="-1200000#1" to="1200002" fromLane="1" toLane="1" via=":cluster_1200000_1200001_0_0" tl="cluster_1200000_1200001" linkIndex="0" dir="r" state="o"/>
    <connection from="-1200000#1" to="1200001" fromLane="1" toLane="1" via=":cluster_1200000_1200001_1_0" tl="cluster_1200000_1200001" linkIndex="1" dir="s" state="o"/>
    <connection from="-1200000#1" to="1200003" fromLane="1" toLane="1" via=":cluster_1200000_1200001_2_0" tl="cluster_1200000_1200001" linkIndex="2" dir="l" state="o"/>
    <connection from="-1200001" to="1200003" fromLane="1" toLane="1" via=":cluster_1200000_1200001_6_0" tl="cluster_1200000_1200001" linkIndex="6" dir="r" state="o"/>
    <connection from="-1200001" to="1200000#1" fromLane="1" toLane="1" via=":cluster_1200000_1200001_7_0" tl="cluster_1200000_1200001" linkIndex="7" dir="s" state="o"/>
    <connection from="-1200001" to="1200002" fromLane="1" toLane="1" via=":cluster_1200000_1200001_8_0" tl="cluster_1200000_1200001" linkIndex="8" dir="l" state="o"/>
    <connection from="-1200002" to="1200001" fromLane="1" toLane="1" via=":cluster_1200000_1200001_9_0" tl="cluster_1200000_1200001" linkIndex="9" dir="r" state="o"/>
    <connection from="-1200002" to="1200003" fromLane="1" toLane="1" via=":cluster_1200000_1200001_10_0" tl="cluster_1200000_1200001" linkIndex="10" dir="s" state="o"/>
    <connection from="-1200002" to="1200000#1" fromLane="1" toLane="1" via=":cluster_1200000_1200001_11_0" tl="cluster_1200000_1200001" linkIndex="11" dir="l" state="o"/>
    <connection from="-1200003" to="1200000#1" fromLane="1" toLane="1" via=":cluster_1200000_1200001_3_0" tl="cluster_1200000_1200001" linkIndex="3" dir="r" state="o"/>
    <connection from="-1200003" to="1200002" fromLane="1" toLane="1" via=":cluster_1200000_1200001_4_0" tl="cluster_1200000_1200001" linkIndex="4" dir="s" state="o"/>
    <connection from="-1200003" to="1200001" fromLane="1" toLane="1" via=":cluster_1200000_1200001_5_0" tl="cluster_1200000_1200001" linkIndex="5" dir="l" state="o"/>

    <connection from=":cluster_1200000_1200001_0" to="1200002" fromLane="0" toLane="1" via=":cluster_1200000_1200001_12_0" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_12" to="1200002" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_1" to="1200001" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_2" to="1200003" fromLane="0" toLane="1" via=":cluster_1200000_1200001_13_0" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_13" to="1200003" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_3" to="1200000#1" fromLane="0" toLane="1" via=":cluster_1200000_1200001_14_0" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_14" to="1200000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_4" to="1200002" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_5" to="1200001" fromLane="0" toLane="1" via=":cluster_1200000_1200001_15_0" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_15" to="1200001" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_6" to="1200003" fromLane="0" toLane="1" via=":cluster_1200000_1200001_16_0" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_16" to="1200003" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_7" to="1200000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_8" to="1200002" fromLane="0" toLane="1" via=":cluster_1200000_1200001_17_0" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_17" to="1200002" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_9" to="1200001" fromLane="0" toLane="1" via=":cluster_1200000_1200001_18_0" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_18" to="1200001" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_10" to="1200003" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_11" to="1200000#1" fromLane="0" toLane="1" via=":cluster_1200000_1200001_19_0" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_19" to="1200000#1" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":1200002_w0" to="-1200000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200000#1" to=":1200002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200003_w0" to="-1200001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200001" to=":1200003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200004_w0" to="-1200002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200002" to=":1200004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200005_w0" to="-1200003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200003" to=":1200005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_c0" to=":cluster_1200000_1200001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_c1" to=":cluster_1200000_1200001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_c2" to=":cluster_1200000_1200001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_c3" to=":cluster_1200000_1200001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w0" to=":cluster_1200000_1200001_c3" fromLane="0" toLane="0" tl="cluster_1200000_1200001" linkIndex="15" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w0" to="1200002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200000#1" to=":cluster_1200000_1200001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w1" to=":cluster_1200000_1200001_c0" fromLane="0" toLane="0" tl="cluster_1200000_1200001" linkIndex="12" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w1" to="1200000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200003" to=":cluster_1200000_1200001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w2" to=":cluster_1200000_1200001_c1" fromLane="0" toLane="0" tl="cluster_1200000_1200001" linkIndex="13" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w2" to="1200003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200001" to=":cluster_1200000_1200001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w3" to=":cluster_1200000_1200001_c2" fromLane="0" toLane="0" tl="cluster_1200000_1200001" linkIndex="14" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w3" to="1200001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200002" to=":cluster_1200000_1200001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
