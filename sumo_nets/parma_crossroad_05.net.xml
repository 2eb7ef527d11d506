<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_05, osm/parma.osm cropped to bbox 10.3154070,44.8030920,10.3192110,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604036.32,-4961930.76" convBoundary="0.00,0.00,280.82,279.88" origBoundary="10.315533,44.803182,10.319084,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1200002_0" function="internal">
        <lane id=":1200002_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="197.79,142.47 193.79,142.41"/>
    </edge>
    <edge id=":1200002_1" function="internal">
        <lane id=":1200002_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="193.85,139.21 197.85,139.27"/>
    </edge>
    <edge id=":1200002_c0" function="crossing" crossingEdges="1200000#2 -1200000#2">
        <lane id=":1200002_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="195.87,137.64 195.77,144.04" outlineShape="197.87,137.67 197.77,144.07 193.74,146.01 193.72,147.01 197.72,147.07 197.77,144.07 193.77,144.01 197.77,144.07 193.77,144.01 193.87,137.61 197.87,137.67 197.92,134.67 193.92,134.61 193.87,137.61"/>
    </edge>
    <edge id=":1200002_c1" function="crossing" crossingEdges="-1200000#1 1200000#1">
        <lane id=":1200002_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="195.77,144.04 195.87,137.64" outlineShape="193.77,144.01 193.87,137.51 197.87,137.67 197.92,134.67 193.92,134.61 193.87,137.61 197.87,137.67 197.77,144.07 193.77,144.01 193.72,147.01 197.72,147.07 197.77,144.07"/>
    </edge>
    <edge id=":1200002_w0" function="walkingarea">
        <lane id=":1200002_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="197.77,144.07 193.77,144.01 193.72,147.01 197.72,147.07 197.77,144.07 193.77,144.01"/>
    </edge>
    <edge id=":1200002_w1" function="walkingarea">
        <lane id=":1200002_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="193.87,137.61 197.87,137.67 197.92,134.67 193.92,134.61 193.87,137.61 197.87,137.67"/>
    </edge>
    <edge id=":1200003_w0" function="walkingarea">
        <lane id=":1200003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.77,145.42 280.72,148.42 280.92,136.02 280.87,139.02"/>
    </edge>
    <edge id=":1200004_0" function="internal">
        <lane id=":1200004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="73.98,140.47 69.98,140.41"/>
    </edge>
    <edge id=":1200004_1" function="internal">
        <lane id=":1200004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="70.04,137.21 74.04,137.27"/>
    </edge>
    <edge id=":1200004_c0" function="crossing" crossingEdges="-1200001#0 1200001#0">
        <lane id=":1200004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="72.06,135.64 71.96,142.04" outlineShape="74.06,135.67 73.96,142.07 69.96,142.01 69.91,145.01 73.91,145.07 73.96,142.17 69.96,142.01 70.06,135.61 70.09,133.61 70.06,135.61"/>
    </edge>
    <edge id=":1200004_c1" function="crossing" crossingEdges="1200001#1 -1200001#1">
        <lane id=":1200004_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="71.96,142.04 72.06,135.64" outlineShape="69.96,142.01 70.06,135.61 74.09,133.67 74.11,132.67 70.11,132.61 70.06,135.61 74.06,135.67 70.06,135.61 74.06,135.67 73.96,142.07"/>
    </edge>
    <edge id=":1200004_w0" function="walkingarea">
        <lane id=":1200004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="73.96,142.07 69.96,142.01 69.91,145.01 73.91,145.07 73.96,142.07 69.96,142.01"/>
    </edge>
    <edge id=":1200004_w1" function="walkingarea">
        <lane id=":1200004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="70.06,135.61 74.06,135.67 74.11,132.67 70.11,132.61 70.06,135.61 74.06,135.67"/>
    </edge>
    <edge id=":1200005_w0" function="walkingarea">
        <lane id=":1200005_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,134.47 0.10,131.47 -0.10,143.87 -0.05,140.87"/>
    </edge>
    <edge id=":1200006_0" function="internal">
        <lane id=":1200006_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="141.45,174.63 141.39,178.63"/>
    </edge>
    <edge id=":1200006_1" function="internal">
        <lane id=":1200006_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="138.19,178.57 138.25,174.57"/>
    </edge>
    <edge id=":1200006_c0" function="crossing" crossingEdges="-1200002#0 1200002#0">
        <lane id=":1200006_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="136.62,176.55 143.02,176.65" outlineShape="136.65,174.55 143.05,174.65 142.99,178.65 145.99,178.70 146.05,174.70 143.05,174.65 142.99,178.65 136.59,178.55 134.59,178.52 136.59,178.55"/>
    </edge>
    <edge id=":1200006_c1" function="crossing" crossingEdges="1200002#1 -1200002#1">
        <lane id=":1200006_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.02,176.65 136.62,176.55" outlineShape="142.99,178.65 136.59,178.55 134.65,174.52 133.65,174.50 133.59,178.50 136.59,178.55 136.65,174.55 136.59,178.55 136.65,174.55 143.05,174.65 143.09,178.65 145.99,178.70 146.05,174.70 143.05,174.65"/>
    </edge>
    <edge id=":1200006_w0" function="walkingarea">
        <lane id=":1200006_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="143.05,174.65 142.99,178.65 145.99,178.70 146.05,174.70 143.05,174.65 142.99,178.65"/>
    </edge>
    <edge id=":1200006_w1" function="walkingarea">
        <lane id=":1200006_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="136.59,178.55 136.65,174.55 133.65,174.50 133.59,178.50 136.59,178.55 136.65,174.55"/>
    </edge>
    <edge id=":1200007_w0" function="walkingarea">
        <lane id=":1200007_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="134.94,279.83 131.94,279.78 144.34,279.98 141.34,279.93"/>
    </edge>
    <edge id=":1200008_0" function="internal">
        <lane id=":1200008_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="143.75,32.58 143.69,36.58"/>
    </edge>
    <edge id=":1200008_1" function="internal">
        <lane id=":1200008_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.49,36.52 140.55,32.52"/>
    </edge>
    <edge id=":1200008_c0" function="crossing" crossingEdges="1200003#1 -1200003#1">
        <lane id=":1200008_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.92,34.50 145.32,34.60" outlineShape="138.95,32.50 145.45,32.60 145.29,36.60 148.29,36.65 148.35,32.65 145.35,32.60 145.29,36.60 138.89,36.50 138.95,32.50 135.95,32.45 135.89,36.45 138.89,36.50"/>
    </edge>
    <edge id=":1200008_c1" function="crossing" crossingEdges="-1200003#0 1200003#0">
        <lane id=":1200008_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.32,34.60 138.92,34.50" outlineShape="145.39,36.60 138.89,36.50 136.95,32.47 135.95,32.45 135.89,36.45 138.89,36.50 138.95,32.50 138.89,36.50 138.95,32.50 145.35,32.60"/>
    </edge>
    <edge id=":1200008_w0" function="walkingarea">
        <lane id=":1200008_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="145.35,32.60 145.29,36.60 148.29,36.65 148.35,32.65 145.35,32.60 145.29,36.60"/>
    </edge>
    <edge id=":1200008_w1" function="walkingarea">
        <lane id=":1200008_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="138.89,36.50 138.95,32.50 135.95,32.45 135.89,36.45 138.89,36.50 138.95,32.50"/>
    </edge>
    <edge id=":1200009_w0" function="walkingarea">
        <lane id=":1200009_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="145.88,0.05 148.88,0.10 136.48,-0.10 139.48,-0.05"/>
    </edge>
    <edge id=":cluster_1200000_1200001_0" function="internal">
        <lane id=":cluster_1200000_1200001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="10.43" shape="154.43,141.77 148.98,142.06 145.07,143.14 144.36,143.71"/>
    </edge>
    <edge id=":cluster_1200000_1200001_1" function="internal">
        <lane id=":cluster_1200000_1200001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="154.43,141.77 132.69,141.42"/>
    </edge>
    <edge id=":cluster_1200000_1200001_2" function="internal">
        <lane id=":cluster_1200000_1200001_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.49" length="7.15" shape="154.43,141.77 147.60,141.08 147.34,140.98"/>
    </edge>
    <edge id=":cluster_1200000_1200001_12" function="internal">
        <lane id=":cluster_1200000_1200001_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="4.88" shape="144.36,143.71 142.71,145.01 141.89,147.67"/>
    </edge>
    <edge id=":cluster_1200000_1200001_13" function="internal">
        <lane id=":cluster_1200000_1200001_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.49" length="13.23" shape="147.34,140.98 142.73,139.25 139.85,136.30 138.94,132.22"/>
    </edge>
    <edge id=":cluster_1200000_1200001_3" function="internal">
        <lane id=":cluster_1200000_1200001_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="11.30" shape="142.13,132.27 142.87,134.95 145.17,136.89 149.05,138.10 150.49,138.23"/>
    </edge>
    <edge id=":cluster_1200000_1200001_4" function="internal">
        <lane id=":cluster_1200000_1200001_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="142.13,132.27 141.89,147.67"/>
    </edge>
    <edge id=":cluster_1200000_1200001_5" function="internal">
        <lane id=":cluster_1200000_1200001_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="4.23" shape="142.13,132.27 141.49,136.33 141.43,136.42"/>
    </edge>
    <edge id=":cluster_1200000_1200001_14" function="internal">
        <lane id=":cluster_1200000_1200001_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="4.01" shape="150.49,138.23 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1200000_1200001_15" function="internal">
        <lane id=":cluster_1200000_1200001_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="10.77" shape="141.43,136.42 139.70,139.20 136.76,140.90 132.69,141.42"/>
    </edge>
    <edge id=":cluster_1200000_1200001_6" function="internal">
        <lane id=":cluster_1200000_1200001_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="132.74,138.22 135.41,137.88 137.34,136.77 137.69,136.20"/>
    </edge>
    <edge id=":cluster_1200000_1200001_7" function="internal">
        <lane id=":cluster_1200000_1200001_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="132.74,138.22 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1200000_1200001_8" function="internal">
        <lane id=":cluster_1200000_1200001_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="4.23" shape="132.74,138.22 136.80,138.86 136.90,138.93"/>
    </edge>
    <edge id=":cluster_1200000_1200001_16" function="internal">
        <lane id=":cluster_1200000_1200001_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="137.69,136.20 138.51,134.88 138.94,132.22"/>
    </edge>
    <edge id=":cluster_1200000_1200001_17" function="internal">
        <lane id=":cluster_1200000_1200001_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.21" length="10.77" shape="136.90,138.93 139.67,140.65 141.37,143.59 141.89,147.67"/>
    </edge>
    <edge id=":cluster_1200000_1200001_9" function="internal">
        <lane id=":cluster_1200000_1200001_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="138.69,147.62 138.35,144.94 137.24,143.02 136.67,142.66"/>
    </edge>
    <edge id=":cluster_1200000_1200001_10" function="internal">
        <lane id=":cluster_1200000_1200001_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.40" shape="138.69,147.62 138.94,132.22"/>
    </edge>
    <edge id=":cluster_1200000_1200001_11" function="internal">
        <lane id=":cluster_1200000_1200001_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.49" length="3.10" shape="138.69,147.62 139.46,144.61"/>
    </edge>
    <edge id=":cluster_1200000_1200001_18" function="internal">
        <lane id=":cluster_1200000_1200001_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="136.67,142.66 135.35,141.84 132.69,141.42"/>
    </edge>
    <edge id=":cluster_1200000_1200001_19" function="internal">
        <lane id=":cluster_1200000_1200001_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.49" length="17.28" shape="139.46,144.61 139.73,143.56 142.71,140.70 147.63,139.04 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1200000_1200001_c0" function="crossing" crossingEdges="1200000#1 -1200000#1">
        <lane id=":cluster_1200000_1200001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="152.51,136.94 152.41,143.34" outlineShape="154.51,136.97 154.41,143.37 151.09,143.44 150.41,143.52 150.52,136.69 151.20,136.79"/>
    </edge>
    <edge id=":cluster_1200000_1200001_c1" function="crossing" crossingEdges="1200003#0 -1200003#0">
        <lane id=":cluster_1200000_1200001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.30,134.19 143.70,134.29" outlineShape="137.24,132.19 143.83,132.30 144.01,133.67 144.90,134.81 146.13,135.56 143.67,136.29 137.27,136.19 135.27,136.16 136.16,135.55 136.79,134.68 137.19,133.56"/>
    </edge>
    <edge id=":cluster_1200000_1200001_c2" function="crossing" crossingEdges="1200001#0 -1200001#0">
        <lane id=":cluster_1200000_1200001_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="134.66,143.05 134.76,136.65" outlineShape="132.66,143.02 132.76,136.62 134.14,136.51 135.27,136.16 136.16,135.55 136.79,134.68 136.63,145.08 136.02,144.20 135.15,143.56 134.03,143.16"/>
    </edge>
    <edge id=":cluster_1200000_1200001_c3" function="crossing" crossingEdges="1200002#0 -1200002#0">
        <lane id=":cluster_1200000_1200001_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.52,145.69 137.12,145.59" outlineShape="143.49,147.69 137.09,147.59 136.98,146.21 136.63,145.08 136.02,144.20 135.15,143.56 137.15,143.59 143.55,143.69 145.99,144.51 144.73,145.21 143.81,146.32"/>
    </edge>
    <edge id=":cluster_1200000_1200001_w0" function="walkingarea">
        <lane id=":cluster_1200000_1200001_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.26" width="4.00" shape="143.49,147.69 146.49,147.74 154.36,146.37 154.41,143.37 151.09,143.44 148.37,143.77 146.25,144.36 144.73,145.21 143.81,146.32"/>
    </edge>
    <edge id=":cluster_1200000_1200001_w1" function="walkingarea">
        <lane id=":cluster_1200000_1200001_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.26" width="4.00" shape="154.51,136.97 154.56,133.97 146.73,132.34 143.73,132.29 144.01,133.67 144.90,134.81 146.39,135.71 148.49,136.37 151.20,136.79"/>
    </edge>
    <edge id=":cluster_1200000_1200001_w2" function="walkingarea">
        <lane id=":cluster_1200000_1200001_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="137.34,132.19 134.34,132.14 132.81,133.62 132.76,136.62 134.14,136.51 135.27,136.16 136.16,135.55 136.79,134.68 137.19,133.56"/>
    </edge>
    <edge id=":cluster_1200000_1200001_w3" function="walkingarea">
        <lane id=":cluster_1200000_1200001_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="132.66,143.02 132.61,146.02 134.09,147.54 137.09,147.59 136.98,146.21 136.63,145.08 136.02,144.20 135.15,143.56 134.03,143.16"/>
    </edge>

    <edge id="-1200000#1" from="1200002" to="cluster_1200000_1200001" name="Via crossroad 05 1" priority="10" type="highway.tertiary" shape="195.82,140.84 154.46,140.17">
        <lane id="-1200000#1_0" index="0" allow="pedestrian" speed="13.89" length="39.37" width="3.00" shape="193.74,145.51 154.38,144.87"/>
        <lane id="-1200000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.37" shape="193.79,142.41 154.43,141.77"/>
    </edge>
    <edge id="-1200000#2" from="1200003" to="1200002" name="Via crossroad 05 1" priority="10" type="highway.tertiary">
        <lane id="-1200000#2_0" index="0" allow="pedestrian" speed="13.89" length="83.01" width="3.00" shape="280.74,146.92 197.74,145.57"/>
        <lane id="-1200000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.01" shape="280.79,143.82 197.79,142.47"/>
    </edge>
    <edge id="-1200001#0" from="1200004" to="cluster_1200000_1200001" name="Via crossroad 05 2" priority="10" type="highway.tertiary" shape="72.01,138.84 140.41,139.94">
        <lane id="-1200001#0_0" index="0" allow="pedestrian" speed="13.89" length="58.71" width="3.00" shape="74.09,134.17 132.79,135.12"/>
        <lane id="-1200001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.71" shape="74.04,137.27 132.74,138.22"/>
    </edge>
    <edge id="-1200001#1" from="1200005" to="1200004" name="Via crossroad 05 2" priority="10" type="highway.tertiary">
        <lane id="-1200001#1_0" index="0" allow="pedestrian" speed="13.89" length="70.02" width="3.00" shape="0.08,132.97 70.09,134.11"/>
        <lane id="-1200001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="70.02" shape="0.03,136.07 70.04,137.21"/>
    </edge>
    <edge id="-1200002#0" from="1200006" to="cluster_1200000_1200001" name="Via crossroad 05 3" priority="10" type="highway.tertiary" shape="139.82,176.60 140.41,139.94">
        <lane id="-1200002#0_0" index="0" allow="pedestrian" speed="13.89" length="26.96" width="3.00" shape="135.15,174.52 135.59,147.57"/>
        <lane id="-1200002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.96" shape="138.25,174.57 138.69,147.62"/>
    </edge>
    <edge id="-1200002#1" from="1200007" to="1200006" name="Via crossroad 05 3" priority="10" type="highway.tertiary">
        <lane id="-1200002#1_0" index="0" allow="pedestrian" speed="13.89" length="101.29" width="3.00" shape="133.44,279.80 135.09,178.52"/>
        <lane id="-1200002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="101.29" shape="136.54,279.85 138.19,178.57"/>
    </edge>
    <edge id="-1200003#0" from="1200008" to="cluster_1200000_1200001" name="Via crossroad 05 4" priority="10" type="highway.tertiary" shape="142.12,34.55 140.41,139.94">
        <lane id="-1200003#0_0" index="0" allow="pedestrian" speed="13.89" length="95.70" width="3.00" shape="146.79,36.63 145.23,132.32"/>
        <lane id="-1200003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="95.70" shape="143.69,36.58 142.13,132.27"/>
    </edge>
    <edge id="-1200003#1" from="1200009" to="1200008" name="Via crossroad 05 4" priority="10" type="highway.tertiary">
        <lane id="-1200003#1_0" index="0" allow="pedestrian" speed="13.89" length="32.55" width="3.00" shape="147.38,0.08 146.85,32.63"/>
        <lane id="-1200003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.55" shape="144.28,0.03 143.75,32.58"/>
    </edge>
    <edge id="1200000#1" from="cluster_1200000_1200001" to="1200002" name="Via crossroad 05 1" priority="10" type="highway.tertiary" shape="154.46,140.17 195.82,140.84">
        <lane id="1200000#1_0" index="0" allow="pedestrian" speed="13.89" length="39.37" width="3.00" shape="154.54,135.47 193.90,136.11"/>
        <lane id="1200000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.37" shape="154.49,138.57 193.85,139.21"/>
    </edge>
    <edge id="1200000#2" from="1200002" to="1200003" name="Via crossroad 05 1" priority="10" type="highway.tertiary">
        <lane id="1200000#2_0" index="0" allow="pedestrian" speed="13.89" length="83.01" width="3.00" shape="197.90,136.17 280.90,137.52"/>
        <lane id="1200000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.01" shape="197.85,139.27 280.85,140.62"/>
    </edge>
    <edge id="1200001#0" from="cluster_1200000_1200001" to="1200004" name="Via crossroad 05 2" priority="10" type="highway.tertiary" shape="140.41,139.94 72.01,138.84">
        <lane id="1200001#0_0" index="0" allow="pedestrian" speed="13.89" length="58.71" width="3.00" shape="132.64,144.52 73.93,143.57"/>
        <lane id="1200001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.71" shape="132.69,141.42 73.98,140.47"/>
    </edge>
    <edge id="1200001#1" from="1200004" to="1200005" name="Via crossroad 05 2" priority="10" type="highway.tertiary">
        <lane id="1200001#1_0" index="0" allow="pedestrian" speed="13.89" length="70.02" width="3.00" shape="69.93,143.51 -0.08,142.37"/>
        <lane id="1200001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="70.02" shape="69.98,140.41 -0.03,139.27"/>
    </edge>
    <edge id="1200002#0" from="cluster_1200000_1200001" to="1200006" name="Via crossroad 05 3" priority="10" type="highway.tertiary" shape="140.41,139.94 139.82,176.60">
        <lane id="1200002#0_0" index="0" allow="pedestrian" speed="13.89" length="26.96" width="3.00" shape="144.99,147.72 144.55,174.68"/>
        <lane id="1200002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.96" shape="141.89,147.67 141.45,174.63"/>
    </edge>
    <edge id="1200002#1" from="1200006" to="1200007" name="Via crossroad 05 3" priority="10" type="highway.tertiary">
        <lane id="1200002#1_0" index="0" allow="pedestrian" speed="13.89" length="101.29" width="3.00" shape="144.49,178.68 142.84,279.96"/>
        <lane id="1200002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="101.29" shape="141.39,178.63 139.74,279.91"/>
    </edge>
    <edge id="1200003#0" from="cluster_1200000_1200001" to="1200008" name="Via crossroad 05 4" priority="10" type="highway.tertiary" shape="140.41,139.94 142.12,34.55">
        <lane id="1200003#0_0" index="0" allow="pedestrian" speed="13.89" length="95.70" width="3.00" shape="135.84,132.17 137.39,36.47"/>
        <lane id="1200003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="95.70" shape="138.94,132.22 140.49,36.52"/>
    </edge>
    <edge id="1200003#1" from="1200008" to="1200009" name="Via crossroad 05 4" priority="10" type="highway.tertiary">
        <lane id="1200003#1_0" index="0" allow="pedestrian" speed="13.89" length="32.55" width="3.00" shape="137.45,32.47 137.98,-0.08"/>
        <lane id="1200003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.55" shape="140.55,32.52 141.08,-0.03"/>
    </edge>

    <tlLogic id="cluster_1200000_1200001" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>

    <junction id="1200002" type="priority" x="195.82" y="140.84" incLanes="-1200000#2_0 -1200000#2_1 1200000#1_0 1200000#1_1 :1200002_w1_0 :1200002_w0_0" intLanes=":1200002_0_0 :1200002_1_0 :1200002_c0_0 :1200002_c1_0" shape="197.72,147.07 197.92,134.67 193.92,134.61 193.72,147.01">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1200003" type="dead_end" x="280.82" y="142.22" incLanes="1200000#2_0 1200000#2_1" intLanes="" shape="280.82,142.22 280.92,136.02 280.82,142.22"/>
    <junction id="1200004" type="priority" x="72.01" y="138.84" incLanes="1200001#0_0 1200001#0_1 -1200001#1_0 -1200001#1_1 :1200004_w1_0 :1200004_w0_0" intLanes=":1200004_0_0 :1200004_1_0 :1200004_c0_0 :1200004_c1_0" shape="73.91,145.07 74.11,132.67 70.11,132.61 69.91,145.01">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1200005" type="dead_end" x="0.00" y="137.67" incLanes="1200001#1_0 1200001#1_1" intLanes="" shape="0.00,137.67 -0.10,143.87 0.00,137.67"/>
    <junction id="1200006" type="priority" x="139.82" y="176.60" incLanes="1200002#0_0 1200002#0_1 -1200002#1_0 -1200002#1_1 :1200006_w1_0 :1200006_w0_0" intLanes=":1200006_0_0 :1200006_1_0 :1200006_c0_0 :1200006_c1_0" shape="146.05,174.70 133.65,174.50 133.59,178.50 145.99,178.70">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1200007" type="dead_end" x="138.14" y="279.88" incLanes="1200002#1_0 1200002#1_1" intLanes="" shape="138.14,279.88 144.34,279.98 138.14,279.88"/>
    <junction id="1200008" type="priority" x="142.12" y="34.55" incLanes="-1200003#1_0 -1200003#1_1 1200003#0_0 1200003#0_1 :1200008_w1_0 :1200008_w0_0" intLanes=":1200008_0_0 :1200008_1_0 :1200008_c0_0 :1200008_c1_0" shape="148.35,32.65 135.95,32.45 135.89,36.45 148.29,36.65">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1200009" type="dead_end" x="142.68" y="0.00" incLanes="1200003#1_0 1200003#1_1" intLanes="" shape="142.68,0.00 136.48,-0.10 142.68,0.00"/>
    <junction id="cluster_1200000_1200001" type="traffic_light" x="147.43" y="140.06" incLanes="-1200000#1_0 -1200000#1_1 -1200003#0_0 -1200003#0_1 -1200001#0_0 -1200001#0_1 -1200002#0_0 -1200002#0_1 :cluster_1200000_1200001_w1_0 :cluster_1200000_1200001_w2_0 :cluster_1200000_1200001_w3_0 :cluster_1200000_1200001_w0_0" intLanes=":cluster_1200000_1200001_12_0 :cluster_1200000_1200001_1_0 :cluster_1200000_1200001_13_0 :cluster_1200000_1200001_14_0 :cluster_1200000_1200001_4_0 :cluster_1200000_1200001_15_0 :cluster_1200000_1200001_16_0 :cluster_1200000_1200001_7_0 :cluster_1200000_1200001_17_0 :cluster_1200000_1200001_18_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_19_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c1_0 :cluster_1200000_1200001_c2_0 :cluster_1200000_1200001_c3_0" shape="154.36,146.37 154.56,133.97 152.16,133.89 150.20,133.73 148.68,133.50 147.59,133.19 146.94,132.80 146.73,132.34 134.34,132.14 134.16,132.97 133.94,133.26 133.65,133.46 133.27,133.58 132.81,133.62 132.61,146.02 133.44,146.20 133.73,146.41 133.93,146.70 134.05,147.08 134.09,147.54 146.49,147.74 147.37,146.92 148.47,146.65 150.00,146.47 151.96,146.37">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>

    <junction id=":cluster_1200000_1200001_12_0" type="internal" x="144.36" y="143.71" incLanes=":cluster_1200000_1200001_0_0" intLanes=":cluster_1200000_1200001_4_0 :cluster_1200000_1200001_8_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c3_0"/>
    <junction id=":cluster_1200000_1200001_13_0" type="internal" x="147.34" y="140.98" incLanes=":cluster_1200000_1200001_2_0 -1200001#0_1" intLanes=":cluster_1200000_1200001_4_0 :cluster_1200000_1200001_5_0 :cluster_1200000_1200001_6_0 :cluster_1200000_1200001_7_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_11_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c1_0"/>
    <junction id=":cluster_1200000_1200001_14_0" type="internal" x="150.49" y="138.23" incLanes=":cluster_1200000_1200001_3_0" intLanes=":cluster_1200000_1200001_7_0 :cluster_1200000_1200001_11_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c1_0"/>
    <junction id=":cluster_1200000_1200001_15_0" type="internal" x="141.43" y="136.42" incLanes=":cluster_1200000_1200001_5_0 -1200002#0_1" intLanes=":cluster_1200000_1200001_1_0 :cluster_1200000_1200001_2_0 :cluster_1200000_1200001_7_0 :cluster_1200000_1200001_8_0 :cluster_1200000_1200001_9_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_c1_0 :cluster_1200000_1200001_c2_0"/>
    <junction id=":cluster_1200000_1200001_16_0" type="internal" x="137.69" y="136.20" incLanes=":cluster_1200000_1200001_6_0" intLanes=":cluster_1200000_1200001_2_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_c1_0 :cluster_1200000_1200001_c2_0"/>
    <junction id=":cluster_1200000_1200001_17_0" type="internal" x="136.90" y="138.93" incLanes=":cluster_1200000_1200001_8_0 -1200000#1_1" intLanes=":cluster_1200000_1200001_0_0 :cluster_1200000_1200001_1_0 :cluster_1200000_1200001_4_0 :cluster_1200000_1200001_5_0 :cluster_1200000_1200001_10_0 :cluster_1200000_1200001_11_0 :cluster_1200000_1200001_c2_0 :cluster_1200000_1200001_c3_0"/>
    <junction id=":cluster_1200000_1200001_18_0" type="internal" x="136.67" y="142.66" incLanes=":cluster_1200000_1200001_9_0" intLanes=":cluster_1200000_1200001_1_0 :cluster_1200000_1200001_5_0 :cluster_1200000_1200001_c2_0 :cluster_1200000_1200001_c3_0"/>
    <junction id=":cluster_1200000_1200001_19_0" type="internal" x="139.46" y="144.61" incLanes=":cluster_1200000_1200001_11_0 -1200003#0_1" intLanes=":cluster_1200000_1200001_1_0 :cluster_1200000_1200001_2_0 :cluster_1200000_1200001_3_0 :cluster_1200000_1200001_4_0 :cluster_1200000_1200001_7_0 :cluster_1200000_1200001_8_0 :cluster_1200000_1200001_c0_0 :cluster_1200000_1200001_c3_0"/>

    <connection from="-1200000#1" to="1200002#0" fromLane="1" toLane="1" via=":cluster_1200000_1200001_0_0" tl="cluster_1200000_1200001" linkIndex="0" dir="r" state="o"/>
    <connection from="-1200000#1" to="1200001#0" fromLane="1" toLane="1" via=":cluster_1200000_1200001_1_0" tl="cluster_1200000_1200001" linkIndex="1" dir="s" state="o"/>
    <connection from="-1200000#1" to="1200003#0" fromLane="1" toLane="1" via=":cluster_1200000_1200001_2_0" tl="cluster_1200000_1200001" linkIndex="2" dir="l" state="o"/>
    <connection from="-1200000#2" to="-1200000#1" fromLane="1" toLane="1" via=":1200002_0_0" dir="s" state="M"/>
    <connection from="-1200001#0" to="1200003#0" fromLane="1" toLane="1" via=":cluster_1200000_1200001_6_0" tl="cluster_1200000_1200001" linkIndex="6" dir="r" state="o"/>
    <connection from="-1200001#0" to="1200000#1" fromLane="1" toLane="1" via=":cluster_1200000_1200001_7_0" tl="cluster_1200000_1200001" linkIndex="7" dir="s" state="o"/>
    <connection from="-1200001#0" to="1200002#0" fromLane="1" toLane="1" via=":cluster_1200000_1200001_8_0" tl="cluster_1200000_1200001" linkIndex="8" dir="l" state="o"/>
    <connection from="-1200001#1" to="-1200001#0" fromLane="1" toLane="1" via=":1200004_1_0" dir="s" state="M"/>
    <connection from="-1200002#0" to="1200001#0" fromLane="1" toLane="1" via=":cluster_1200000_1200001_9_0" tl="cluster_1200000_1200001" linkIndex="9" dir="r" state="o"/>
    <connection from="-1200002#0" to="1200003#0" fromLane="1" toLane="1" via=":cluster_1200000_1200001_10_0" tl="cluster_1200000_1200001" linkIndex="10" dir="s" state="o"/>
    <connection from="-1200002#0" to="1200000#1" fromLane="1" toLane="1" via=":cluster_1200000_1200001_11_0" tl="cluster_1200000_1200001" linkIndex="11" dir="l" state="o"/>
    <connection from="-1200002#1" to="-1200002#0" fromLane="1" toLane="1" via=":1200006_1_0" dir="s" state="M"/>
    <connection from="-1200003#0" to="1200000#1" fromLane="1" toLane="1" via=":cluster_1200000_1200001_3_0" tl="cluster_1200000_1200001" linkIndex="3" dir="r" state="o"/>
    <connection from="-1200003#0" to="1200002#0" fromLane="1" toLane="1" via=":cluster_1200000_1200001_4_0" tl="cluster_1200000_1200001" linkIndex="4" dir="s" state="o"/>
    <connection from="-1200003#0" to="1200001#0" fromLane="1" toLane="1" via=":cluster_1200000_1200001_5_0" tl="cluster_1200000_1200001" linkIndex="5" dir="l" state="o"/>
    <connection from="-1200003#1" to="-1200003#0" fromLane="1" toLane="1" via=":1200008_0_0" dir="s" state="M"/>
    <connection from="1200000#1" to="1200000#2" fromLane="1" toLane="1" via=":1200002_1_0" dir="s" state="M"/>
    <connection from="1200001#0" to="1200001#1" fromLane="1" toLane="1" via=":1200004_0_0" dir="s" state="M"/>
    <connection from="1200002#0" to="1200002#1" fromLane="1" toLane="1" via=":1200006_0_0" dir="s" state="M"/>
    <connection from="1200003#0" to="1200003#1" fromLane="1" toLane="1" via=":1200008_1_0" dir="s" state="M"/>

    <connection from=":1200002_0" to="-1200000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200002_1" to="1200000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200004_0" to="1200001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200004_1" to="-1200001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200006_0" to="1200002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200006_1" to="-1200002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200008_0" to="-1200003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1200008_1" to="1200003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_0" to="1200002#0" fromLane="0" toLane="1" via=":cluster_1200000_1200001_12_0" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_12" to="1200002#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_1" to="1200001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_2" to="1200003#0" fromLane="0" toLane="1" via=":cluster_1200000_1200001_13_0" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_13" to="1200003#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_3" to="1200000#1" fromLane="0" toLane="1" via=":cluster_1200000_1200001_14_0" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_14" to="1200000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_4" to="1200002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_5" to="1200001#0" fromLane="0" toLane="1" via=":cluster_1200000_1200001_15_0" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_15" to="1200001#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_6" to="1200003#0" fromLane="0" toLane="1" via=":cluster_1200000_1200001_16_0" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_16" to="1200003#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_7" to="1200000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_8" to="1200002#0" fromLane="0" toLane="1" via=":cluster_1200000_1200001_17_0" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_17" to="1200002#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_9" to="1200001#0" fromLane="0" toLane="1" via=":cluster_1200000_1200001_18_0" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_18" to="1200001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1200000_1200001_10" to="1200003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_11" to="1200000#1" fromLane="0" toLane="1" via=":cluster_1200000_1200001_19_0" dir="l" state="m"/>
    <connection from=":cluster_1200000_1200001_19" to="1200000#1" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":1200002_c0" to=":1200002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200002_c1" to=":1200002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200002_w0" to=":1200002_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1200002_w0" to="-1200000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200000#2" to=":1200002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200002_w1" to=":1200002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1200002_w1" to="1200000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200000#1" to=":1200002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200003_w0" to="-1200000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200000#2" to=":1200003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200004_c0" to=":1200004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200004_c1" to=":1200004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200004_w0" to=":1200004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1200004_w0" to="1200001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200001#0" to=":1200004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200004_w1" to=":1200004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1200004_w1" to="-1200001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200001#1" to=":1200004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200005_w0" to="-1200001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200001#1" to=":1200005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200006_c0" to=":1200006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200006_c1" to=":1200006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200006_w0" to=":1200006_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1200006_w0" to="1200002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200002#0" to=":1200006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200006_w1" to=":1200006_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1200006_w1" to="-1200002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200002#1" to=":1200006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200007_w0" to="-1200002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200002#1" to=":1200007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200008_c0" to=":1200008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200008_c1" to=":1200008_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200008_w0" to=":1200008_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1200008_w0" to="-1200003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200003#1" to=":1200008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200008_w1" to=":1200008_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1200008_w1" to="1200003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200003#0" to=":1200008_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1200009_w0" to="-1200003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1200003#1" to=":1200009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_c0" to=":cluster_1200000_1200001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_c1" to=":cluster_1200000_1200001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_c2" to=":cluster_1200000_1200001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_c3" to=":cluster_1200000_1200001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w0" to=":cluster_1200000_1200001_c3" fromLane="0" toLane="0" tl="cluster_1200000_1200001" linkIndex="15" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w0" to="1200002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200000#1" to=":cluster_1200000_1200001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w1" to=":cluster_1200000_1200001_c0" fromLane="0" toLane="0" tl="cluster_1200000_1200001" linkIndex="12" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w1" to="1200000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200003#0" to=":cluster_1200000_1200001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w2" to=":cluster_1200000_1200001_c1" fromLane="0" toLane="0" tl="cluster_1200000_1200001" linkIndex="13" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w2" to="1200003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200001#0" to=":cluster_1200000_1200001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w3" to=":cluster_1200000_1200001_c2" fromLane="0" toLane="0" tl="cluster_1200000_1200001" linkIndex="14" dir="s" state="M"/>
    <connection from=":cluster_1200000_1200001_w3" to="1200001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1200002#0" to=":cluster_1200000_1200001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
