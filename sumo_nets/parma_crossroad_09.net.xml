<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_09, osm/parma.osm cropped to bbox 10.2940980,44.7993120,10.2979020,44.8020120, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602357.84,-4961483.86" convBoundary="0.00,0.00,280.83,279.88" origBoundary="10.294225,44.799402,10.297775,44.801922" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1240000_0" function="internal">
        <lane id=":1240000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.60" shape="148.09,141.66 145.42,141.99 143.49,143.11 143.13,143.68"/>
    </edge>
    <edge id=":1240000_1" function="internal">
        <lane id=":1240000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="148.09,141.66 132.69,141.41"/>
    </edge>
    <edge id=":1240000_2" function="internal">
        <lane id=":1240000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="4.23" shape="148.09,141.66 144.03,141.01 143.93,140.95"/>
    </edge>
    <edge id=":1240000_12" function="internal">
        <lane id=":1240000_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="143.13,143.68 142.32,145.00 141.89,147.66"/>
    </edge>
    <edge id=":1240000_13" function="internal">
        <lane id=":1240000_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="10.78" shape="143.93,140.95 141.15,139.22 139.45,136.28 138.94,132.20"/>
    </edge>
    <edge id=":1240000_3" function="internal">
        <lane id=":1240000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.77" length="9.84" shape="142.14,132.26 142.48,134.93 143.59,136.86 145.48,138.03 148.14,138.46"/>
    </edge>
    <edge id=":1240000_4" function="internal">
        <lane id=":1240000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.41" shape="142.14,132.26 141.89,147.66"/>
    </edge>
    <edge id=":1240000_5" function="internal">
        <lane id=":1240000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="15.00" shape="142.14,132.26 141.49,136.32 139.70,139.19 136.77,140.89 132.69,141.41"/>
    </edge>
    <edge id=":1240000_6" function="internal">
        <lane id=":1240000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="132.74,138.21 135.42,137.87 137.34,136.75 137.69,136.18"/>
    </edge>
    <edge id=":1240000_7" function="internal">
        <lane id=":1240000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="132.74,138.21 148.14,138.46"/>
    </edge>
    <edge id=":1240000_8" function="internal">
        <lane id=":1240000_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="4.23" shape="132.74,138.21 136.80,138.85 136.90,138.92"/>
    </edge>
    <edge id=":1240000_14" function="internal">
        <lane id=":1240000_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="137.69,136.18 138.51,134.87 138.94,132.20"/>
    </edge>
    <edge id=":1240000_15" function="internal">
        <lane id=":1240000_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="10.78" shape="136.90,138.92 139.68,140.65 141.38,143.58 141.89,147.66"/>
    </edge>
    <edge id=":1240000_9" function="internal">
        <lane id=":1240000_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.77" length="9.85" shape="138.69,147.61 138.35,144.93 137.24,143.01 135.35,141.83 132.69,141.41"/>
    </edge>
    <edge id=":1240000_10" function="internal">
        <lane id=":1240000_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.41" shape="138.69,147.61 138.94,132.20"/>
    </edge>
    <edge id=":1240000_11" function="internal">
        <lane id=":1240000_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="15.01" shape="138.69,147.61 139.34,143.55 141.13,140.67 144.06,138.97 148.14,138.46"/>
    </edge>
    <edge id=":1240000_c0" function="crossing" crossingEdges="1240000#0 -1240000#0">
        <lane id=":1240000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.17,136.82 146.07,143.22" outlineShape="148.17,136.86 148.06,143.36 146.69,143.36 145.56,143.72 144.67,144.33 144.03,145.19 144.20,134.80 144.81,135.68 145.68,136.32 146.80,136.71"/>
    </edge>
    <edge id=":1240000_c1" function="crossing" crossingEdges="1240003 -1240003">
        <lane id=":1240000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.31,134.18 143.70,134.28" outlineShape="137.34,132.18 143.74,132.28 143.84,132.29 143.74,132.28 143.84,133.66 144.20,134.79 144.81,135.68 145.67,136.31 135.28,136.14 136.16,135.54 136.80,134.67 137.19,133.55"/>
    </edge>
    <edge id=":1240000_c2" function="crossing" crossingEdges="1240001#0 -1240001#0">
        <lane id=":1240000_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="134.66,143.04 134.77,136.64" outlineShape="132.66,143.01 132.77,136.61 134.14,136.50 135.27,136.15 136.16,135.54 136.80,134.67 136.63,145.07 136.02,144.19 135.16,143.55 134.04,143.15"/>
    </edge>
    <edge id=":1240000_c3" function="crossing" crossingEdges="1240002#0 -1240002#0">
        <lane id=":1240000_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.52,145.69 137.13,145.59" outlineShape="143.49,147.69 137.09,147.59 136.99,146.21 136.63,145.07 136.02,144.19 135.17,143.56 145.55,143.72 144.67,144.33 144.03,145.19 143.64,146.31"/>
    </edge>
    <edge id=":1240000_w0" function="walkingarea">
        <lane id=":1240000_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="143.49,147.68 146.49,147.73 148.02,146.26 148.06,143.26 146.69,143.36 145.56,143.72 144.67,144.33 144.03,145.19 143.64,146.31"/>
    </edge>
    <edge id=":1240000_w1" function="walkingarea">
        <lane id=":1240000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="148.17,136.86 148.22,133.86 146.74,132.33 143.74,132.28 143.84,133.66 144.20,134.79 144.81,135.68 145.68,136.32 146.80,136.71"/>
    </edge>
    <edge id=":1240000_w2" function="walkingarea">
        <lane id=":1240000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="137.34,132.17 134.34,132.13 132.81,133.61 132.77,136.61 134.14,136.50 135.27,136.15 136.16,135.54 136.80,134.67 137.19,133.55"/>
    </edge>
    <edge id=":1240000_w3" function="walkingarea">
        <lane id=":1240000_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="132.66,143.01 132.62,146.01 134.09,147.54 137.09,147.59 136.99,146.21 136.63,145.07 136.02,144.19 135.16,143.55 134.04,143.15"/>
    </edge>
    <edge id=":1240001_0" function="internal">
        <lane id=":1240001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="156.42,141.79 152.42,141.73"/>
    </edge>
    <edge id=":1240001_1" function="internal">
        <lane id=":1240001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="152.48,138.53 156.47,138.59"/>
    </edge>
    <edge id=":1240001_c0" function="crossing" crossingEdges="1240000#1 -1240000#1">
        <lane id=":1240001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.50,136.96 154.40,143.36" outlineShape="156.50,136.99 156.40,143.39 152.40,143.33 152.35,146.33 156.35,146.39 156.40,143.49 152.40,143.33 152.50,136.93 152.54,134.93 152.50,136.93"/>
    </edge>
    <edge id=":1240001_c1" function="crossing" crossingEdges="-1240000#0 1240000#0">
        <lane id=":1240001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.40,143.36 154.50,136.96" outlineShape="152.40,143.33 152.50,136.93 156.53,134.99 156.55,133.99 152.55,133.93 152.50,136.93 156.50,136.99 152.50,136.93 156.50,136.99 156.40,143.39 152.40,143.33 152.35,146.33 156.35,146.39 156.40,143.39"/>
    </edge>
    <edge id=":1240001_w0" function="walkingarea">
        <lane id=":1240001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.40,143.39 152.40,143.33 152.35,146.33 156.35,146.39 156.40,143.39 152.40,143.33"/>
    </edge>
    <edge id=":1240001_w1" function="walkingarea">
        <lane id=":1240001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="152.50,136.93 156.50,136.99 156.55,133.99 152.55,133.93 152.50,136.93 156.50,136.99"/>
    </edge>
    <edge id=":1240002_0" function="internal">
        <lane id=":1240002_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="197.75,142.44 193.76,142.38"/>
    </edge>
    <edge id=":1240002_1" function="internal">
        <lane id=":1240002_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="193.81,139.18 197.81,139.24"/>
    </edge>
    <edge id=":1240002_c0" function="crossing" crossingEdges="1240000#2 -1240000#2">
        <lane id=":1240002_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="195.83,137.61 195.73,144.01" outlineShape="197.83,137.54 197.73,144.04 193.73,144.08 193.68,146.98 197.68,147.04 197.73,144.04 193.73,143.98 197.73,144.04 193.73,143.98 193.83,137.58"/>
    </edge>
    <edge id=":1240002_c1" function="crossing" crossingEdges="-1240000#1 1240000#1">
        <lane id=":1240002_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="195.73,144.01 195.83,137.61" outlineShape="193.73,143.98 193.83,137.58 197.83,137.64 197.88,134.64 193.88,134.58 193.83,137.48 197.83,137.64 197.73,144.04 197.70,146.04 197.73,144.04"/>
    </edge>
    <edge id=":1240002_w0" function="walkingarea">
        <lane id=":1240002_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="197.73,144.04 193.73,143.98 193.68,146.98 197.68,147.04 197.73,144.04 193.73,143.98"/>
    </edge>
    <edge id=":1240002_w1" function="walkingarea">
        <lane id=":1240002_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="193.83,137.58 197.83,137.64 197.88,134.64 193.88,134.58 193.83,137.58 197.83,137.64"/>
    </edge>
    <edge id=":1240003_w0" function="walkingarea">
        <lane id=":1240003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.78,145.37 280.73,148.37 280.93,135.97 280.88,138.97"/>
    </edge>
    <edge id=":1240004_0" function="internal">
        <lane id=":1240004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="75.25,140.49 71.25,140.43"/>
    </edge>
    <edge id=":1240004_1" function="internal">
        <lane id=":1240004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="71.31,137.23 75.31,137.29"/>
    </edge>
    <edge id=":1240004_c0" function="crossing" crossingEdges="-1240001#0 1240001#0">
        <lane id=":1240004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="73.33,135.66 73.23,142.06" outlineShape="75.33,135.59 75.23,142.09 71.23,142.03 75.23,142.09 71.23,142.03 71.33,135.63"/>
    </edge>
    <edge id=":1240004_c1" function="crossing" crossingEdges="1240001#1 -1240001#1">
        <lane id=":1240004_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="73.23,142.06 73.33,135.66" outlineShape="71.23,142.03 71.33,135.63 75.33,135.69 75.38,132.69 71.38,132.63 71.33,135.53 75.33,135.69 75.23,142.09 75.20,144.09 75.23,142.09"/>
    </edge>
    <edge id=":1240004_w0" function="walkingarea">
        <lane id=":1240004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="75.23,142.09 71.23,142.03 71.18,145.03 75.18,145.09 75.23,142.09 71.23,142.03"/>
    </edge>
    <edge id=":1240004_w1" function="walkingarea">
        <lane id=":1240004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="71.33,135.63 75.33,135.69 75.38,132.69 71.38,132.63 71.33,135.63 75.33,135.69"/>
    </edge>
    <edge id=":1240005_w0" function="walkingarea">
        <lane id=":1240005_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,134.50 0.10,131.50 -0.10,143.90 -0.05,140.90"/>
    </edge>
    <edge id=":1240007_0" function="internal">
        <lane id=":1240007_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.57,230.68 140.51,234.68"/>
    </edge>
    <edge id=":1240007_1" function="internal">
        <lane id=":1240007_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="137.31,234.62 137.37,230.62"/>
    </edge>
    <edge id=":1240007_c0" function="crossing" crossingEdges="-1240002#0 1240002#0">
        <lane id=":1240007_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.74,232.60 142.14,232.70" outlineShape="135.77,230.60 142.17,230.70 142.11,234.70 145.11,234.75 145.17,230.75 142.27,230.70 142.11,234.70 135.71,234.60 135.77,230.60 132.77,230.55 132.71,234.55 135.71,234.60"/>
    </edge>
    <edge id=":1240007_c1" function="crossing" crossingEdges="1240002#1 -1240002#1">
        <lane id=":1240007_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="142.14,232.70 135.74,232.60" outlineShape="142.11,234.70 135.71,234.60 135.77,230.60 135.71,234.60 135.77,230.60 142.17,230.70"/>
    </edge>
    <edge id=":1240007_w0" function="walkingarea">
        <lane id=":1240007_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="142.17,230.70 142.11,234.70 145.11,234.75 145.17,230.75 142.17,230.70 142.11,234.70"/>
    </edge>
    <edge id=":1240007_w1" function="walkingarea">
        <lane id=":1240007_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="135.71,234.60 135.77,230.60 132.77,230.55 132.71,234.55 135.71,234.60 135.77,230.60"/>
    </edge>
    <edge id=":1240008_w0" function="walkingarea">
        <lane id=":1240008_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="134.98,279.83 131.98,279.78 144.38,279.98 141.38,279.93"/>
    </edge>
    <edge id=":1240010_w0" function="walkingarea">
        <lane id=":1240010_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="145.84,0.05 148.84,0.10 136.44,-0.10 139.44,-0.05"/>
    </edge>

    <edge id="-1240000#0" from="1240001" to="1240000" name="Via crossroad 09 1" priority="10" type="highway.tertiary">
        <lane id="-1240000#0_0" index="0" allow="pedestrian" speed="13.89" length="4.33" width="3.00" shape="152.37,144.83 148.04,144.76"/>
        <lane id="-1240000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.33" shape="152.42,141.73 148.09,141.66"/>
    </edge>
    <edge id="-1240000#1" from="1240002" to="1240001" name="Via crossroad 09 1" priority="10" type="highway.tertiary">
        <lane id="-1240000#1_0" index="0" allow="pedestrian" speed="13.89" length="37.34" width="3.00" shape="193.71,145.48 156.38,144.89"/>
        <lane id="-1240000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.34" shape="193.76,142.38 156.42,141.79"/>
    </edge>
    <edge id="-1240000#2" from="1240003" to="1240002" name="Via crossroad 09 1" priority="10" type="highway.tertiary">
        <lane id="-1240000#2_0" index="0" allow="pedestrian" speed="13.89" length="83.06" width="3.00" shape="280.75,146.87 197.70,145.54"/>
        <lane id="-1240000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.06" shape="280.80,143.77 197.75,142.44"/>
    </edge>
    <edge id="-1240001#0" from="1240004" to="1240000" name="Via crossroad 09 2" priority="10" type="highway.tertiary">
        <lane id="-1240001#0_0" index="0" allow="pedestrian" speed="13.89" length="57.44" width="3.00" shape="75.35,134.19 132.79,135.11"/>
        <lane id="-1240001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.44" shape="75.31,137.29 132.74,138.21"/>
    </edge>
    <edge id="-1240001#1" from="1240005" to="1240004" name="Via crossroad 09 2" priority="10" type="highway.tertiary">
        <lane id="-1240001#1_0" index="0" allow="pedestrian" speed="13.89" length="71.29" width="3.00" shape="0.07,133.00 71.35,134.13"/>
        <lane id="-1240001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.29" shape="0.03,136.10 71.31,137.23"/>
    </edge>
    <edge id="-1240002#0" from="1240007" to="1240000" name="Via crossroad 09 3" priority="10" type="highway.tertiary" shape="138.94,232.65 140.32,145.93 140.41,139.93">
        <lane id="-1240002#0_0" index="0" allow="pedestrian" speed="13.89" length="83.02" width="3.00" shape="134.27,230.58 135.59,147.57"/>
        <lane id="-1240002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.02" shape="137.37,230.62 138.69,147.61"/>
    </edge>
    <edge id="-1240002#1" from="1240008" to="1240007" name="Via crossroad 09 3" priority="10" type="highway.tertiary">
        <lane id="-1240002#1_0" index="0" allow="pedestrian" speed="13.89" length="45.24" width="3.00" shape="133.48,279.80 134.21,234.57"/>
        <lane id="-1240002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.24" shape="136.58,279.85 137.31,234.62"/>
    </edge>
    <edge id="-1240003" from="1240010" to="1240000" name="Via crossroad 09 4" priority="10" type="highway.tertiary" shape="142.64,0.00 140.51,133.93 140.41,139.93">
        <lane id="-1240003_0" index="0" allow="pedestrian" speed="13.89" length="132.25" width="3.00" shape="147.34,0.07 145.24,132.31"/>
        <lane id="-1240003_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.25" shape="144.24,0.03 142.14,132.26"/>
    </edge>
    <edge id="1240000#0" from="1240000" to="1240001" name="Via crossroad 09 1" priority="10" type="highway.tertiary">
        <lane id="1240000#0_0" index="0" allow="pedestrian" speed="13.89" length="4.33" width="3.00" shape="148.19,135.36 152.53,135.43"/>
        <lane id="1240000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.33" shape="148.14,138.46 152.48,138.53"/>
    </edge>
    <edge id="1240000#1" from="1240001" to="1240002" name="Via crossroad 09 1" priority="10" type="highway.tertiary">
        <lane id="1240000#1_0" index="0" allow="pedestrian" speed="13.89" length="37.34" width="3.00" shape="156.52,135.49 193.85,136.08"/>
        <lane id="1240000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.34" shape="156.47,138.59 193.81,139.18"/>
    </edge>
    <edge id="1240000#2" from="1240002" to="1240003" name="Via crossroad 09 1" priority="10" type="highway.tertiary">
        <lane id="1240000#2_0" index="0" allow="pedestrian" speed="13.89" length="83.06" width="3.00" shape="197.85,136.14 280.91,137.47"/>
        <lane id="1240000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.06" shape="197.81,139.24 280.86,140.57"/>
    </edge>
    <edge id="1240001#0" from="1240000" to="1240004" name="Via crossroad 09 2" priority="10" type="highway.tertiary">
        <lane id="1240001#0_0" index="0" allow="pedestrian" speed="13.89" length="57.44" width="3.00" shape="132.64,144.51 75.20,143.59"/>
        <lane id="1240001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.44" shape="132.69,141.41 75.25,140.49"/>
    </edge>
    <edge id="1240001#1" from="1240004" to="1240005" name="Via crossroad 09 2" priority="10" type="highway.tertiary">
        <lane id="1240001#1_0" index="0" allow="pedestrian" speed="13.89" length="71.29" width="3.00" shape="71.21,143.53 -0.07,142.40"/>
        <lane id="1240001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.29" shape="71.25,140.43 -0.03,139.30"/>
    </edge>
    <edge id="1240002#0" from="1240000" to="1240007" name="Via crossroad 09 3" priority="10" type="highway.tertiary" shape="140.41,139.93 140.32,145.93 138.94,232.65">
        <lane id="1240002#0_0" index="0" allow="pedestrian" speed="13.89" length="83.03" width="3.00" shape="144.99,147.71 143.67,230.73"/>
        <lane id="1240002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.03" shape="141.89,147.66 140.57,230.68"/>
    </edge>
    <edge id="1240002#1" from="1240007" to="1240008" name="Via crossroad 09 3" priority="10" type="highway.tertiary">
        <lane id="1240002#1_0" index="0" allow="pedestrian" speed="13.89" length="45.24" width="3.00" shape="143.61,234.73 142.88,279.96"/>
        <lane id="1240002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.24" shape="140.51,234.68 139.78,279.91"/>
    </edge>
    <edge id="1240003" from="1240000" to="1240010" name="Via crossroad 09 4" priority="10" type="highway.tertiary" shape="140.41,139.93 140.51,133.93 142.64,0.00">
        <lane id="1240003_0" index="0" allow="pedestrian" speed="13.89" length="132.24" width="3.00" shape="135.84,132.15 137.94,-0.07"/>
        <lane id="1240003_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="132.24" shape="138.94,132.20 141.04,-0.03"/>
    </edge>

    <junction id="1240000" type="priority" x="140.41" y="139.93" incLanes="-1240000#0_0 -1240000#0_1 -1240003_0 -1240003_1 -1240001#0_0 -1240001#0_1 -1240002#0_0 -1240002#0_1 :1240000_w1_0 :1240000_w2_0 :1240000_w3_0 :1240000_w0_0" intLanes=":1240000_12_0 :1240000_1_0 :1240000_13_0 :1240000_3_0 :1240000_4_0 :1240000_5_0 :1240000_14_0 :1240000_7_0 :1240000_15_0 :1240000_9_0 :1240000_10_0 :1240000_11_0 :1240000_c0_0 :1240000_c1_0 :1240000_c2_0 :1240000_c3_0" shape="148.02,146.26 148.22,133.86 147.38,133.68 147.09,133.46 146.89,133.17 146.77,132.79 146.74,132.33 134.34,132.13 134.16,132.96 133.94,133.25 133.65,133.45 133.27,133.57 132.81,133.61 132.62,146.01 133.45,146.19 133.74,146.40 133.94,146.70 134.06,147.08 134.09,147.54 146.49,147.73 146.67,146.90 146.88,146.61 147.18,146.41 147.56,146.29">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000111000000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="1240001" type="priority" x="154.45" y="140.16" incLanes="-1240000#1_0 -1240000#1_1 1240000#0_0 1240000#0_1 :1240001_w1_0 :1240001_w0_0" intLanes=":1240001_0_0 :1240001_1_0 :1240001_c0_0 :1240001_c1_0" shape="156.35,146.39 156.55,133.99 152.55,133.93 152.35,146.33">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1240002" type="priority" x="195.78" y="140.81" incLanes="-1240000#2_0 -1240000#2_1 1240000#1_0 1240000#1_1 :1240002_w1_0 :1240002_w0_0" intLanes=":1240002_0_0 :1240002_1_0 :1240002_c0_0 :1240002_c1_0" shape="197.68,147.04 197.88,134.64 193.88,134.58 193.68,146.98">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1240003" type="dead_end" x="280.83" y="142.17" incLanes="1240000#2_0 1240000#2_1" intLanes="" shape="280.83,142.17 280.93,135.97 280.83,142.17"/>
    <junction id="1240004" type="priority" x="73.28" y="138.86" incLanes="1240001#0_0 1240001#0_1 -1240001#1_0 -1240001#1_1 :1240004_w1_0 :1240004_w0_0" intLanes=":1240004_0_0 :1240004_1_0 :1240004_c0_0 :1240004_c1_0" shape="75.18,145.09 75.38,132.69 71.38,132.63 71.18,145.03">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1240005" type="dead_end" x="0.00" y="137.70" incLanes="1240001#1_0 1240001#1_1" intLanes="" shape="-0.00,137.70 -0.10,143.90 -0.00,137.70"/>
    <junction id="1240007" type="priority" x="138.94" y="232.65" incLanes="1240002#0_0 1240002#0_1 -1240002#1_0 -1240002#1_1 :1240007_w1_0 :1240007_w0_0" intLanes=":1240007_0_0 :1240007_1_0 :1240007_c0_0 :1240007_c1_0" shape="145.17,230.75 132.77,230.55 132.71,234.55 145.11,234.75">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1240008" type="dead_end" x="138.18" y="279.88" incLanes="1240002#1_0 1240002#1_1" intLanes="" shape="138.18,279.88 144.38,279.98 138.18,279.88"/>
    <junction id="1240010" type="dead_end" x="142.64" y="0.00" incLanes="1240003_0 1240003_1" intLanes="" shape="142.64,-0.00 136.44,-0.10 142.64,0.00"/>

    <junction id=":1240000_12_0" type="internal" x="143.13" y="143.68" incLanes=":1240000_0_0" intLanes=":1240000_4_0 :1240000_8_0 :1240000_c0_0 :1240000_c3_0"/>
    <junction id=":1240000_13_0" type="internal" x="143.93" y="140.95" incLanes=":1240000_2_0 -1240001#0_1" intLanes=":1240000_4_0 :1240000_5_0 :1240000_6_0 :1240000_7_0 :1240000_10_0 :1240000_11_0 :1240000_c0_0 :1240000_c1_0"/>
    <junction id=":1240000_14_0" type="internal" x="137.69" y="136.18" incLanes=":1240000_6_0" intLanes=":1240000_2_0 :1240000_10_0 :1240000_c1_0 :1240000_c2_0"/>
    <junction id=":1240000_15_0" type="internal" x="136.90" y="138.92" incLanes=":1240000_8_0 -1240000#0_1" intLanes=":1240000_0_0 :1240000_1_0 :1240000_4_0 :1240000_5_0 :1240000_10_0 :1240000_11_0 :1240000_c2_0 :1240000_c3_0"/>

    <connection from="-1240000#0" to="1240002#0" fromLane="1" toLane="1" via=":1240000_0_0" dir="r" state="m"/>
    <connection from="-1240000#0" to="1240001#0" fromLane="1" toLane="1" via=":1240000_1_0" dir="s" state="M"/>
    <connection from="-1240000#0" to="1240003" fromLane="1" toLane="1" via=":1240000_2_0" dir="l" state="m"/>
    <connection from="-1240000#1" to="-1240000#0" fromLane="1" toLane="1" via=":1240001_0_0" dir="s" state="M"/>
    <connection from="-1240000#2" to="-1240000#1" fromLane="1" toLane="1" via=":1240002_0_0" dir="s" state="M"/>
    <connection from="-1240001#0" to="1240003" fromLane="1" toLane="1" via=":1240000_6_0" dir="r" state="m"/>
    <connection from="-1240001#0" to="1240000#0" fromLane="1" toLane="1" via=":1240000_7_0" dir="s" state="M"/>
    <connection from="-1240001#0" to="1240002#0" fromLane="1" toLane="1" via=":1240000_8_0" dir="l" state="m"/>
    <connection from="-1240001#1" to="-1240001#0" fromLane="1" toLane="1" via=":1240004_1_0" dir="s" state="M"/>
    <connection from="-1240002#0" to="1240001#0" fromLane="1" toLane="1" via=":1240000_9_0" dir="r" state="m"/>
    <connection from="-1240002#0" to="1240003" fromLane="1" toLane="1" via=":1240000_10_0" dir="s" state="m"/>
    <connection from="-1240002#0" to="1240000#0" fromLane="1" toLane="1" via=":1240000_11_0" dir="l" state="m"/>
    <connection from="-1240002#1" to="-1240002#0" fromLane="1" toLane="1" via=":1240007_1_0" dir="s" state="M"/>
    <connection from="-1240003" to="1240000#0" fromLane="1" toLane="1" via=":1240000_3_0" dir="r" state="m"/>
    <connection from="-1240003" to="1240002#0" fromLane="1" toLane="1" via=":1240000_4_0" dir="s" state="m"/>
    <connection from="-1240003" to="1240001#0" fromLane="1" toLane="1" via=":1240000_5_0" dir="l" state="m"/>
    <connection from="1240000#0" to="1240000#1" fromLane="1" toLane="1" via=":1240001_1_0" dir="s" state="M"/>
    <connection from="1240000#1" to="1240000#2" fromLane="1" toLane="1" via=":1240002_1_0" dir="s" state="M"/>
    <connection from="1240001#0" to="1240001#1" fromLane="1" toLane="1" via=":1240004_0_0" dir="s" state="M"/>
    <connection from="1240002#0" to="1240002#1" fromLane="1" toLane="1" via=":1240007_0_0" dir="s" state="M"/>

    <connection from=":1240000_0" to="1240002#0" fromLane="0" toLane="1" via=":1240000_12_0" dir="r" state="m"/>
    <connection from=":1240000_12" to="1240002#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1240000_1" to="1240001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240000_2" to="1240003" fromLane="0" toLane="1" via=":1240000_13_0" dir="l" state="m"/>
    <connection from=":1240000_13" to="1240003" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1240000_3" to="1240000#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1240000_4" to="1240002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240000_5" to="1240001#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1240000_6" to="1240003" fromLane="0" toLane="1" via=":1240000_14_0" dir="r" state="m"/>
    <connection from=":1240000_14" to="1240003" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1240000_7" to="1240000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240000_8" to="1240002#0" fromLane="0" toLane="1" via=":1240000_15_0" dir="l" state="m"/>
    <connection from=":1240000_15" to="1240002#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1240000_9" to="1240001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1240000_10" to="1240003" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240000_11" to="1240000#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1240001_0" to="-1240000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240001_1" to="1240000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240002_0" to="-1240000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240002_1" to="1240000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240004_0" to="1240001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240004_1" to="-1240001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240007_0" to="1240002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1240007_1" to="-1240002#0" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1240000_c0" to=":1240000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240000_c1" to=":1240000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240000_c2" to=":1240000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240000_c3" to=":1240000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240000_w0" to=":1240000_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240000_w0" to="1240002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1240000#0" to=":1240000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240000_w1" to=":1240000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240000_w1" to="1240000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1240003" to=":1240000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240000_w2" to=":1240000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240000_w2" to="1240003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1240001#0" to=":1240000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240000_w3" to=":1240000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240000_w3" to="1240001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1240002#0" to=":1240000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240001_c0" to=":1240001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240001_c1" to=":1240001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240001_w0" to=":1240001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240001_w0" to="-1240000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1240000#1" to=":1240001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240001_w1" to=":1240001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240001_w1" to="1240000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1240000#0" to=":1240001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240002_c0" to=":1240002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240002_c1" to=":1240002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240002_w0" to=":1240002_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240002_w0" to="-1240000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1240000#2" to=":1240002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240002_w1" to=":1240002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240002_w1" to="1240000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1240000#1" to=":1240002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240003_w0" to="-1240000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1240000#2" to=":1240003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240004_c0" to=":1240004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240004_c1" to=":1240004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240004_w0" to=":1240004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240004_w0" to="1240001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1240001#0" to=":1240004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240004_w1" to=":1240004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240004_w1" to="-1240001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1240001#1" to=":1240004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240005_w0" to="-1240001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1240001#1" to=":1240005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240007_c0" to=":1240007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240007_c1" to=":1240007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240007_w0" to=":1240007_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240007_w0" to="1240002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1240002#0" to=":1240007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240007_w1" to=":1240007_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1240007_w1" to="-1240002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1240002#1" to=":1240007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240008_w0" to="-1240002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1240002#1" to=":1240008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1240010_w0" to="-1240003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1240003" to=":1240010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
