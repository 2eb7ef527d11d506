<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_06, osm/parma.osm cropped to bbox 10.3207340,44.8030920,10.3245380,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.join tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604457.61,-4961937.60" convBoundary="0.00,0.00,280.82,279.88" origBoundary="10.320861,44.803182,10.324412,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1210002_w0" function="walkingarea">
        <lane id=":1210002_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.72,148.63 280.67,151.63 280.97,132.83 280.92,135.83"/>
    </edge>
    <edge id=":1210003_w0" function="walkingarea">
        <lane id=":1210003_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,131.26 0.15,128.26 -0.15,147.06 -0.10,144.06"/>
    </edge>
    <edge id=":1210004_w0" function="walkingarea">
        <lane id=":1210004_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="134.94,279.83 131.94,279.78 144.34,279.98 141.34,279.93"/>
    </edge>
    <edge id=":1210005_w0" function="walkingarea">
        <lane id=":1210005_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="145.89,0.05 148.89,0.10 136.49,-0.10 139.49,-0.05"/>
    </edge>
    <edge id=":cluster_1210000_1210001_0" function="internal">
        <lane id=":cluster_1210000_1210001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="10.43" shape="154.38,144.97 148.93,145.26 145.02,146.34 144.31,146.91"/>
    </edge>
    <edge id=":cluster_1210000_1210001_1" function="internal">
        <lane id=":cluster_1210000_1210001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="154.38,144.97 132.63,144.61"/>
        <lane id=":cluster_1210000_1210001_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="154.43,141.77 132.69,141.41"/>
    </edge>
    <edge id=":cluster_1210000_1210001_3" function="internal">
        <lane id=":cluster_1210000_1210001_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="6.23" shape="154.43,141.77 148.26,140.96"/>
    </edge>
    <edge id=":cluster_1210000_1210001_14" function="internal">
        <lane id=":cluster_1210000_1210001_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="4.88" shape="144.31,146.91 142.65,148.21 141.83,150.87"/>
    </edge>
    <edge id=":cluster_1210000_1210001_15" function="internal">
        <lane id=":cluster_1210000_1210001_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="16.53" shape="148.26,140.96 147.60,140.88 142.75,138.45 139.88,134.50 138.99,129.02"/>
    </edge>
    <edge id=":cluster_1210000_1210001_4" function="internal">
        <lane id=":cluster_1210000_1210001_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="11.30" shape="142.19,129.07 142.92,131.75 145.23,133.69 149.10,134.90 150.54,135.03"/>
    </edge>
    <edge id=":cluster_1210000_1210001_5" function="internal">
        <lane id=":cluster_1210000_1210001_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="142.19,129.07 141.83,150.87"/>
    </edge>
    <edge id=":cluster_1210000_1210001_6" function="internal">
        <lane id=":cluster_1210000_1210001_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.86" length="5.70" shape="142.19,129.07 141.52,134.53 141.43,134.71"/>
    </edge>
    <edge id=":cluster_1210000_1210001_16" function="internal">
        <lane id=":cluster_1210000_1210001_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="4.01" shape="150.54,135.03 154.54,135.37"/>
    </edge>
    <edge id=":cluster_1210000_1210001_17" function="internal">
        <lane id=":cluster_1210000_1210001_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.86" length="11.96" shape="141.43,134.71 139.71,138.40 136.77,140.70 132.69,141.41"/>
    </edge>
    <edge id=":cluster_1210000_1210001_7" function="internal">
        <lane id=":cluster_1210000_1210001_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="132.79,135.02 135.46,134.68 137.39,133.57 137.74,133.00"/>
    </edge>
    <edge id=":cluster_1210000_1210001_8" function="internal">
        <lane id=":cluster_1210000_1210001_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="132.79,135.02 154.54,135.37"/>
        <lane id=":cluster_1210000_1210001_8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="132.74,138.22 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1210000_1210001_10" function="internal">
        <lane id=":cluster_1210000_1210001_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.86" length="3.80" shape="132.74,138.22 136.46,138.99"/>
    </edge>
    <edge id=":cluster_1210000_1210001_18" function="internal">
        <lane id=":cluster_1210000_1210001_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="137.74,133.00 138.56,131.68 138.99,129.02"/>
    </edge>
    <edge id=":cluster_1210000_1210001_19" function="internal">
        <lane id=":cluster_1210000_1210001_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.86" length="13.86" shape="136.46,138.99 136.79,139.06 139.66,141.45 141.34,145.39 141.83,150.87"/>
    </edge>
    <edge id=":cluster_1210000_1210001_11" function="internal">
        <lane id=":cluster_1210000_1210001_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="138.63,150.81 138.30,148.14 137.18,146.21 136.61,145.86"/>
    </edge>
    <edge id=":cluster_1210000_1210001_12" function="internal">
        <lane id=":cluster_1210000_1210001_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="138.63,150.81 138.99,129.02"/>
    </edge>
    <edge id=":cluster_1210000_1210001_13" function="internal">
        <lane id=":cluster_1210000_1210001_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="4.06" shape="138.63,150.81 139.41,146.83"/>
    </edge>
    <edge id=":cluster_1210000_1210001_20" function="internal">
        <lane id=":cluster_1210000_1210001_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="136.61,145.86 135.30,145.04 132.63,144.61"/>
    </edge>
    <edge id=":cluster_1210000_1210001_21" function="internal">
        <lane id=":cluster_1210000_1210001_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="18.70" shape="139.41,146.83 139.70,145.36 142.70,141.50 147.63,139.24 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1210000_1210001_c0" function="crossing" crossingEdges="1210000#1 -1210000#1">
        <lane id=":cluster_1210000_1210001_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="152.56,133.74 152.36,146.54" outlineShape="154.57,133.67 154.36,146.57 151.04,146.64 150.35,146.72 150.57,133.49 151.25,133.59"/>
    </edge>
    <edge id=":cluster_1210000_1210001_c1" function="crossing" crossingEdges="1210003 -1210003">
        <lane id=":cluster_1210000_1210001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.36,130.99 143.75,131.09" outlineShape="137.39,128.99 143.79,129.09 144.07,130.47 144.95,131.61 146.19,132.36 143.72,133.09 137.32,132.99 135.32,132.96 136.21,132.35 136.85,131.48 137.24,130.36"/>
    </edge>
    <edge id=":cluster_1210000_1210001_c2" function="crossing" crossingEdges="1210001 -1210001">
        <lane id=":cluster_1210000_1210001_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="134.61,146.25 134.81,133.45" outlineShape="132.61,146.21 132.82,133.42 134.19,133.31 135.32,132.96 136.21,132.35 136.85,131.48 136.57,148.28 135.96,147.39 135.10,146.75 133.98,146.36"/>
    </edge>
    <edge id=":cluster_1210000_1210001_c3" function="crossing" crossingEdges="1210002 -1210002">
        <lane id=":cluster_1210000_1210001_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.47,148.89 137.07,148.79" outlineShape="143.43,150.89 137.03,150.79 136.93,149.41 136.57,148.28 135.96,147.39 135.10,146.76 137.10,146.79 143.50,146.89 145.94,147.71 144.68,148.41 143.76,149.52"/>
    </edge>
    <edge id=":cluster_1210000_1210001_w0" function="walkingarea">
        <lane id=":cluster_1210000_1210001_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.26" width="4.00" shape="143.43,150.89 146.43,150.94 154.31,149.57 154.36,146.57 151.04,146.64 148.32,146.97 146.20,147.56 144.68,148.41 143.76,149.52"/>
    </edge>
    <edge id=":cluster_1210000_1210001_w1" function="walkingarea">
        <lane id=":cluster_1210000_1210001_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.26" width="4.00" shape="154.56,133.77 154.61,130.77 146.79,129.14 143.79,129.09 144.07,130.47 144.95,131.61 146.44,132.51 148.54,133.17 151.25,133.59"/>
    </edge>
    <edge id=":cluster_1210000_1210001_w2" function="walkingarea">
        <lane id=":cluster_1210000_1210001_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="137.39,128.99 134.39,128.94 132.86,130.42 132.82,133.42 134.19,133.31 135.32,132.96 136.21,132.35 136.85,131.48 137.24,130.36"/>
    </edge>
    <edge id=":cluster_1210000_1210001_w3" function="walkingarea">
        <lane id=":cluster_1210000_1210001_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="132.61,146.21 132.56,149.21 134.03,150.74 137.03,150.79 136.93,149.41 136.57,148.28 135.96,147.39 135.10,146.75 133.98,146.36"/>
    </edge>

    <edge id="-1210000#1" from="1210002" to="cluster_1210000_1210001" name="Via crossroad 06 1" priority="11" type="highway.secondary" shape="280.82,142.23 154.46,140.17">
        <lane id="-1210000#1_0" index="0" allow="pedestrian" speed="13.89" length="126.38" width="3.00" shape="280.69,150.13 154.33,148.07"/>
        <lane id="-1210000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.38" shape="280.74,147.03 154.38,144.97"/>
        <lane id="-1210000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.38" shape="280.79,143.83 154.43,141.77"/>
    </edge>
    <edge id="-1210001" from="1210003" to="cluster_1210000_1210001" name="Via crossroad 06 2" priority="11" type="highway.secondary" shape="0.00,137.66 140.41,139.94">
        <lane id="-1210001_0" index="0" allow="pedestrian" speed="13.89" length="132.73" width="3.00" shape="0.13,129.76 132.84,131.92"/>
        <lane id="-1210001_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="0.08,132.86 132.79,135.02"/>
        <lane id="-1210001_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="0.03,136.06 132.74,138.22"/>
    </edge>
    <edge id="-1210002" from="1210004" to="cluster_1210000_1210001" name="Via crossroad 06 3" priority="10" type="highway.tertiary" shape="138.14,279.88 140.41,139.94">
        <lane id="-1210002_0" index="0" allow="pedestrian" speed="13.89" length="129.06" width="3.00" shape="133.44,279.80 135.53,150.76"/>
        <lane id="-1210002_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.06" shape="136.54,279.85 138.63,150.81"/>
    </edge>
    <edge id="-1210003" from="1210005" to="cluster_1210000_1210001" name="Via crossroad 06 4" priority="10" type="highway.tertiary" shape="142.69,0.00 140.41,139.94">
        <lane id="-1210003_0" index="0" allow="pedestrian" speed="13.89" length="129.06" width="3.00" shape="147.39,0.08 145.29,129.12"/>
        <lane id="-1210003_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.06" shape="144.29,0.03 142.19,129.07"/>
    </edge>
    <edge id="1210000#1" from="cluster_1210000_1210001" to="1210002" name="Via crossroad 06 1" priority="11" type="highway.secondary" shape="154.46,140.17 280.82,142.23">
        <lane id="1210000#1_0" index="0" allow="pedestrian" speed="13.89" length="126.38" width="3.00" shape="154.59,132.27 280.95,134.33"/>
        <lane id="1210000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.38" shape="154.54,135.37 280.90,137.43"/>
        <lane id="1210000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.38" shape="154.49,138.57 280.85,140.63"/>
    </edge>
    <edge id="1210001" from="cluster_1210000_1210001" to="1210003" name="Via crossroad 06 2" priority="11" type="highway.secondary" shape="140.41,139.94 0.00,137.66">
        <lane id="1210001_0" index="0" allow="pedestrian" speed="13.89" length="132.73" width="3.00" shape="132.58,147.71 -0.13,145.56"/>
        <lane id="1210001_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="132.63,144.61 -0.08,142.46"/>
        <lane id="1210001_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.73" shape="132.69,141.41 -0.03,139.26"/>
    </edge>
    <edge id="1210002" from="cluster_1210000_1210001" to="1210004" name="Via crossroad 06 3" priority="10" type="highway.tertiary" shape="140.41,139.94 138.14,279.88">
        <lane id="1210002_0" index="0" allow="pedestrian" speed="13.89" length="129.06" width="3.00" shape="144.93,150.92 142.84,279.96"/>
        <lane id="1210002_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.06" shape="141.83,150.87 139.74,279.91"/>
    </edge>
    <edge id="1210003" from="cluster_1210000_1210001" to="1210005" name="Via crossroad 06 4" priority="10" type="highway.tertiary" shape="140.41,139.94 142.69,0.00">
        <lane id="1210003_0" index="0" allow="pedestrian" speed="13.89" length="129.06" width="3.00" shape="135.89,128.97 137.99,-0.08"/>
        <lane id="1210003_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.06" shape="138.99,129.02 141.09,-0.03"/>
    </edge>

    <tlLogic id="cluster_1210000_1210001" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="1210002" type="dead_end" x="280.82" y="142.23" incLanes="1210000#1_0 1210000#1_1 1210000#1_2" intLanes="" shape="280.82,142.23 280.97,132.83 280.82,142.23"/>
    <junction id="1210003" type="dead_end" x="0.00" y="137.66" incLanes="1210001_0 1210001_1 1210001_2" intLanes="" shape="0.00,137.66 -0.15,147.06 0.00,137.66"/>
    <junction id="1210004" type="dead_end" x="138.14" y="279.88" incLanes="1210002_0 1210002_1" intLanes="" shape="138.14,279.88 144.34,279.98 138.14,279.88"/>
    <junction id="1210005" type="dead_end" x="142.69" y="0.00" incLanes="1210003_0 1210003_1" intLanes="" shape="142.69,0.00 136.49,-0.10 142.69,0.00"/>
    <junction id="cluster_1210000_1210001" type="traffic_light" x="147.43" y="140.06" incLanes="-1210000#1_0 -1210000#1_1 -1210000#1_2 -1210003_0 -1210003_1 -1210001_0 -1210001_1 -1210001_2 -1210002_0 -1210002_1 :cluster_1210000_1210001_w1_0 :cluster_1210000_1210001_w2_0 :cluster_1210000_1210001_w3_0 :cluster_1210000_1210001_w0_0" intLanes=":cluster_1210000_1210001_14_0 :cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_15_0 :cluster_1210000_1210001_16_0 :cluster_1210000_1210001_5_0 :cluster_1210000_1210001_17_0 :cluster_1210000_1210001_18_0 :cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_19_0 :cluster_1210000_1210001_20_0 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_21_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c1_0 :cluster_1210000_1210001_c2_0 :cluster_1210000_1210001_c3_0" shape="154.31,149.57 154.61,130.77 152.22,130.69 150.25,130.53 148.73,130.30 147.65,129.99 147.00,129.60 146.79,129.14 134.39,128.94 134.21,129.77 134.00,130.06 133.70,130.26 133.32,130.38 132.86,130.42 132.56,149.21 133.39,149.39 133.68,149.61 133.88,149.90 134.00,150.28 134.03,150.74 146.43,150.94 147.32,150.12 148.41,149.85 149.94,149.66 151.91,149.57">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>

    <junction id=":cluster_1210000_1210001_14_0" type="internal" x="144.31" y="146.91" incLanes=":cluster_1210000_1210001_0_0" intLanes=":cluster_1210000_1210001_5_0 :cluster_1210000_1210001_10_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c3_0"/>
    <junction id=":cluster_1210000_1210001_15_0" type="internal" x="148.26" y="140.96" incLanes=":cluster_1210000_1210001_3_0 -1210001_1 -1210001_2" intLanes=":cluster_1210000_1210001_5_0 :cluster_1210000_1210001_6_0 :cluster_1210000_1210001_7_0 :cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_13_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c1_0"/>
    <junction id=":cluster_1210000_1210001_16_0" type="internal" x="150.54" y="135.03" incLanes=":cluster_1210000_1210001_4_0" intLanes=":cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_13_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c1_0"/>
    <junction id=":cluster_1210000_1210001_17_0" type="internal" x="141.43" y="134.71" incLanes=":cluster_1210000_1210001_6_0 -1210002_1" intLanes=":cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_3_0 :cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_10_0 :cluster_1210000_1210001_11_0 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_c1_0 :cluster_1210000_1210001_c2_0"/>
    <junction id=":cluster_1210000_1210001_18_0" type="internal" x="137.74" y="133.00" incLanes=":cluster_1210000_1210001_7_0" intLanes=":cluster_1210000_1210001_3_0 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_c1_0 :cluster_1210000_1210001_c2_0"/>
    <junction id=":cluster_1210000_1210001_19_0" type="internal" x="136.46" y="138.99" incLanes=":cluster_1210000_1210001_10_0 -1210000#1_1 -1210000#1_2" intLanes=":cluster_1210000_1210001_0_0 :cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_5_0 :cluster_1210000_1210001_6_0 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_13_0 :cluster_1210000_1210001_c2_0 :cluster_1210000_1210001_c3_0"/>
    <junction id=":cluster_1210000_1210001_20_0" type="internal" x="136.61" y="145.86" incLanes=":cluster_1210000_1210001_11_0" intLanes=":cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_6_0 :cluster_1210000_1210001_c2_0 :cluster_1210000_1210001_c3_0"/>
    <junction id=":cluster_1210000_1210001_21_0" type="internal" x="139.41" y="146.83" incLanes=":cluster_1210000_1210001_13_0 -1210003_1" intLanes=":cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_3_0 :cluster_1210000_1210001_4_0 :cluster_1210000_1210001_5_0 :cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_10_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c3_0"/>

    <connection from="-1210000#1" to="1210002" fromLane="1" toLane="1" via=":cluster_1210000_1210001_0_0" tl="cluster_1210000_1210001" linkIndex="0" dir="r" state="o"/>
    <connection from="-1210000#1" to="1210001" fromLane="1" toLane="1" via=":cluster_1210000_1210001_1_0" tl="cluster_1210000_1210001" linkIndex="1" dir="s" state="o"/>
    <connection from="-1210000#1" to="1210001" fromLane="2" toLane="2" via=":cluster_1210000_1210001_1_1" tl="cluster_1210000_1210001" linkIndex="2" dir="s" state="o"/>
    <connection from="-1210000#1" to="1210003" fromLane="2" toLane="1" via=":cluster_1210000_1210001_3_0" tl="cluster_1210000_1210001" linkIndex="3" dir="l" state="o"/>
    <connection from="-1210001" to="1210003" fromLane="1" toLane="1" via=":cluster_1210000_1210001_7_0" tl="cluster_1210000_1210001" linkIndex="7" dir="r" state="o"/>
    <connection from="-1210001" to="1210000#1" fromLane="1" toLane="1" via=":cluster_1210000_1210001_8_0" tl="cluster_1210000_1210001" linkIndex="8" dir="s" state="o"/>
    <connection from="-1210001" to="1210000#1" fromLane="2" toLane="2" via=":cluster_1210000_1210001_8_1" tl="cluster_1210000_1210001" linkIndex="9" dir="s" state="o"/>
    <connection from="-1210001" to="1210002" fromLane="2" toLane="1" via=":cluster_1210000_1210001_10_0" tl="cluster_1210000_1210001" linkIndex="10" dir="l" state="o"/>
    <connection from="-1210002" to="1210001" fromLane="1" toLane="1" via=":cluster_1210000_1210001_11_0" tl="cluster_1210000_1210001" linkIndex="11" dir="r" state="o"/>
    <connection from="-1210002" to="1210003" fromLane="1" toLane="1" via=":cluster_1210000_1210001_12_0" tl="cluster_1210000_1210001" linkIndex="12" dir="s" state="o"/>
    <connection from="-1210002" to="1210000#1" fromLane="1" toLane="2" via=":cluster_1210000_1210001_13_0" tl="cluster_1210000_1210001" linkIndex="13" dir="l" state="o"/>
    <connection from="-1210003" to="1210000#1" fromLane="1" toLane="1" via=":cluster_1210000_1210001_4_0" tl="cluster_1210000_1210001" linkIndex="4" dir="r" state="o"/>
    <connection from="-1210003" to="1210002" fromLane="1" toLane="1" via=":cluster_1210000_1210001_5_0" tl="cluster_1210000_1210001" linkIndex="5" dir="s" state="o"/>
    <connection from="-1210003" to="1210001" fromLane="1" toLane="2" via=":cluster_1210000_1210001_6_0" tl="cluster_1210000_1210001" linkIndex="6" dir="l" state="o"/>

    <connection from=":cluster_1210000_1210001_0" to="1210002" fromLane="0" toLane="1" via=":cluster_1210000_1210001_14_0" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_14" to="1210002" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_1" to="1210001" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_1" to="1210001" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_3" to="1210003" fromLane="0" toLane="1" via=":cluster_1210000_1210001_15_0" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_15" to="1210003" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_4" to="1210000#1" fromLane="0" toLane="1" via=":cluster_1210000_1210001_16_0" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_16" to="1210000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_5" to="1210002" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_6" to="1210001" fromLane="0" toLane="2" via=":cluster_1210000_1210001_17_0" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_17" to="1210001" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_7" to="1210003" fromLane="0" toLane="1" via=":cluster_1210000_1210001_18_0" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_18" to="1210003" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_8" to="1210000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_8" to="1210000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_10" to="1210002" fromLane="0" toLane="1" via=":cluster_1210000_1210001_19_0" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_19" to="1210002" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_11" to="1210001" fromLane="0" toLane="1" via=":cluster_1210000_1210001_20_0" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_20" to="1210001" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_12" to="1210003" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_13" to="1210000#1" fromLane="0" toLane="2" via=":cluster_1210000_1210001_21_0" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_21" to="1210000#1" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":1210002_w0" to="-1210000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210000#1" to=":1210002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210003_w0" to="-1210001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210001" to=":1210003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210004_w0" to="-1210002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210002" to=":1210004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210005_w0" to="-1210003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210003" to=":1210005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_c0" to=":cluster_1210000_1210001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_c1" to=":cluster_1210000_1210001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_c2" to=":cluster_1210000_1210001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_c3" to=":cluster_1210000_1210001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w0" to=":cluster_1210000_1210001_c3" fromLane="0" toLane="0" tl="cluster_1210000_1210001" linkIndex="17" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w0" to="1210002" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210000#1" to=":cluster_1210000_1210001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w1" to=":cluster_1210000_1210001_c0" fromLane="0" toLane="0" tl="cluster_1210000_1210001" linkIndex="14" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w1" to="1210000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210003" to=":cluster_1210000_1210001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w2" to=":cluster_1210000_1210001_c1" fromLane="0" toLane="0" tl="cluster_1210000_1210001" linkIndex="15" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w2" to="1210003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210001" to=":cluster_1210000_1210001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w3" to=":cluster_1210000_1210001_c2" fromLane="0" toLane="0" tl="cluster_1210000_1210001" linkIndex="16" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w3" to="1210001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210002" to=":cluster_1210000_1210001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
