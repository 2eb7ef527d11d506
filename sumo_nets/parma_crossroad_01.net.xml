<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_01, osm/parma.osm cropped to bbox 10.2940980,44.8030920,10.2979020,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602351.15,-4961903.67" convBoundary="0.00,0.00,280.82,279.88" origBoundary="10.294225,44.803182,10.297776,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1160000_0" function="internal">
        <lane id=":1160000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="147.09,141.65 144.85,141.99 143.24,143.11 142.94,143.69"/>
    </edge>
    <edge id=":1160000_1" function="internal">
        <lane id=":1160000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="147.09,141.65 133.69,141.43"/>
    </edge>
    <edge id=":1160000_2" function="internal">
        <lane id=":1160000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="3.68" shape="147.09,141.65 143.47,141.01"/>
    </edge>
    <edge id=":1160000_12" function="internal">
        <lane id=":1160000_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="142.94,143.69 142.25,145.00 141.89,147.67"/>
    </edge>
    <edge id=":1160000_13" function="internal">
        <lane id=":1160000_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="10.53" shape="143.47,141.01 140.90,139.22 139.39,136.29 138.94,132.21"/>
    </edge>
    <edge id=":1160000_3" function="internal">
        <lane id=":1160000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.05" shape="142.14,132.27 142.41,134.94 143.34,136.86 144.92,138.03 147.14,138.45"/>
    </edge>
    <edge id=":1160000_4" function="internal">
        <lane id=":1160000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.41" shape="142.14,132.27 141.89,147.67"/>
    </edge>
    <edge id=":1160000_5" function="internal">
        <lane id=":1160000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="14.20" shape="142.14,132.27 141.55,136.33 139.95,139.21 137.33,140.91 133.69,141.43"/>
    </edge>
    <edge id=":1160000_6" function="internal">
        <lane id=":1160000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="133.74,138.23 135.98,137.89 137.59,136.77 137.89,136.20"/>
    </edge>
    <edge id=":1160000_7" function="internal">
        <lane id=":1160000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="133.74,138.23 147.14,138.45"/>
    </edge>
    <edge id=":1160000_8" function="internal">
        <lane id=":1160000_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="3.68" shape="133.74,138.23 137.36,138.87"/>
    </edge>
    <edge id=":1160000_14" function="internal">
        <lane id=":1160000_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="137.89,136.20 138.58,134.88 138.94,132.21"/>
    </edge>
    <edge id=":1160000_15" function="internal">
        <lane id=":1160000_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="10.53" shape="137.36,138.87 139.93,140.66 141.44,143.59 141.89,147.67"/>
    </edge>
    <edge id=":1160000_9" function="internal">
        <lane id=":1160000_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.05" shape="138.69,147.62 138.42,144.95 137.49,143.02 135.92,141.85 133.69,141.43"/>
    </edge>
    <edge id=":1160000_10" function="internal">
        <lane id=":1160000_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="15.41" shape="138.69,147.62 138.94,132.21"/>
    </edge>
    <edge id=":1160000_11" function="internal">
        <lane id=":1160000_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="14.21" shape="138.69,147.62 139.28,143.56 140.88,140.68 143.50,138.97 147.14,138.45"/>
    </edge>
    <edge id=":1160000_c0" function="crossing" crossingEdges="1160000#0 -1160000#0">
        <lane id=":1160000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.17,136.82 145.07,143.22" outlineShape="147.17,136.85 147.06,143.25 145.99,143.36 145.11,143.72 144.42,144.33 143.92,145.20 143.86,145.41 143.07,143.18 143.17,136.78 144.03,134.58 144.09,134.80 144.56,135.68 145.23,136.32 146.10,136.71"/>
    </edge>
    <edge id=":1160000_c1" function="crossing" crossingEdges="1160003#0 -1160003#0">
        <lane id=":1160000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.31,134.19 143.70,134.29" outlineShape="137.34,132.19 143.74,132.29 143.84,132.30 143.74,132.29 143.81,133.67 144.09,134.80 144.56,135.68 145.23,136.32 135.72,136.16 136.41,135.55 136.91,134.68 137.22,133.56"/>
    </edge>
    <edge id=":1160000_c2" function="crossing" crossingEdges="1160001#0 -1160001#0">
        <lane id=":1160000_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.66,143.06 135.77,136.67" outlineShape="133.66,143.03 133.77,136.63 134.84,136.53 135.72,136.16 136.41,135.55 136.91,134.68 136.97,134.47 137.77,136.70 137.66,143.10 136.80,145.30 136.74,145.09 136.27,144.20 135.60,143.56 134.73,143.18"/>
    </edge>
    <edge id=":1160000_c3" function="crossing" crossingEdges="1160002#0 -1160002#0">
        <lane id=":1160000_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.52,145.70 137.13,145.60" outlineShape="143.49,147.70 137.09,147.60 137.02,146.22 136.74,145.09 136.27,144.20 135.61,143.57 145.11,143.72 144.42,144.33 143.92,145.20 143.61,146.32"/>
    </edge>
    <edge id=":1160000_w0" function="walkingarea">
        <lane id=":1160000_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="143.49,147.69 145.49,147.73 147.02,146.25 147.06,143.25 145.99,143.36 145.11,143.72 144.42,144.33 143.92,145.20 143.61,146.32"/>
    </edge>
    <edge id=":1160000_w1" function="walkingarea">
        <lane id=":1160000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="147.17,136.85 147.22,133.85 145.74,132.33 143.74,132.29 143.81,133.67 144.09,134.80 144.56,135.68 145.23,136.32 146.10,136.71"/>
    </edge>
    <edge id=":1160000_w2" function="walkingarea">
        <lane id=":1160000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="137.34,132.19 135.34,132.15 133.81,133.63 133.77,136.63 134.84,136.53 135.72,136.16 136.41,135.55 136.91,134.68 137.22,133.56"/>
    </edge>
    <edge id=":1160000_w3" function="walkingarea">
        <lane id=":1160000_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="133.66,143.03 133.62,146.03 135.09,147.57 137.09,147.60 137.02,146.22 136.74,145.09 136.27,144.20 135.60,143.56 134.73,143.18"/>
    </edge>
    <edge id=":1160001_0" function="internal">
        <lane id=":1160001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="156.43,141.80 152.43,141.74"/>
    </edge>
    <edge id=":1160001_1" function="internal">
        <lane id=":1160001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="152.49,138.54 156.49,138.60"/>
    </edge>
    <edge id=":1160001_c0" function="crossing" crossingEdges="1160000#1 -1160000#1">
        <lane id=":1160001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.51,136.97 154.41,143.37" outlineShape="156.51,137.00 156.41,143.40 152.41,143.34 152.36,146.34 156.36,146.40 156.41,143.40 152.41,143.34 152.51,136.94 152.55,134.94 152.51,136.94"/>
    </edge>
    <edge id=":1160001_c1" function="crossing" crossingEdges="-1160000#0 1160000#0">
        <lane id=":1160001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.41,143.37 154.51,136.97" outlineShape="152.41,143.34 152.51,136.94 156.54,135.00 156.56,134.00 152.56,133.94 152.51,136.94 156.51,137.00 152.51,136.94 156.51,137.00 156.41,143.40 152.41,143.44 152.36,146.34 156.36,146.40 156.41,143.40"/>
    </edge>
    <edge id=":1160001_w0" function="walkingarea">
        <lane id=":1160001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.41,143.40 152.41,143.34 152.36,146.34 156.36,146.40 156.41,143.40 152.41,143.34"/>
    </edge>
    <edge id=":1160001_w1" function="walkingarea">
        <lane id=":1160001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="152.51,136.94 156.51,137.00 156.56,134.00 152.56,133.94 152.51,136.94 156.51,137.00"/>
    </edge>
    <edge id=":1160002_0" function="internal">
        <lane id=":1160002_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="199.81,142.49 195.81,142.43"/>
    </edge>
    <edge id=":1160002_1" function="internal">
        <lane id=":1160002_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="195.87,139.23 199.87,139.29"/>
    </edge>
    <edge id=":1160002_c0" function="crossing" crossingEdges="1160000#2 -1160000#2">
        <lane id=":1160002_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="197.89,137.66 197.79,144.06" outlineShape="199.89,137.69 199.79,144.09 195.76,146.03 195.74,147.03 199.74,147.09 199.79,144.09 195.79,144.03 199.79,144.09 195.79,144.03 195.89,137.63 199.89,137.59 199.94,134.69 195.94,134.63 195.89,137.63"/>
    </edge>
    <edge id=":1160002_c1" function="crossing" crossingEdges="-1160000#1 1160000#1">
        <lane id=":1160002_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="197.79,144.06 197.89,137.66" outlineShape="195.79,144.03 195.89,137.63 199.89,137.69 199.94,134.69 195.94,134.63 195.89,137.63 199.89,137.69 199.79,144.09 199.76,146.09 199.79,144.09"/>
    </edge>
    <edge id=":1160002_w0" function="walkingarea">
        <lane id=":1160002_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="199.79,144.09 195.79,144.03 195.74,147.03 199.74,147.09 199.79,144.09 195.79,144.03"/>
    </edge>
    <edge id=":1160002_w1" function="walkingarea">
        <lane id=":1160002_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="195.89,137.63 199.89,137.69 199.94,134.69 195.94,134.63 195.89,137.63 199.89,137.69"/>
    </edge>
    <edge id=":1160003_w0" function="walkingarea">
        <lane id=":1160003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.77,145.38 280.72,148.38 280.92,135.98 280.87,138.98"/>
    </edge>
    <edge id=":1160004_0" function="internal">
        <lane id=":1160004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="100.26,140.90 96.26,140.84"/>
    </edge>
    <edge id=":1160004_1" function="internal">
        <lane id=":1160004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="96.32,137.64 100.32,137.70"/>
    </edge>
    <edge id=":1160004_c0" function="crossing" crossingEdges="-1160001#0 1160001#0">
        <lane id=":1160004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="98.34,136.07 98.24,142.47" outlineShape="100.34,136.10 100.24,142.50 96.24,142.44 100.24,142.50 96.24,142.44 96.34,136.04 100.34,136.10 100.39,133.10 96.39,133.04 96.34,136.04"/>
    </edge>
    <edge id=":1160004_c1" function="crossing" crossingEdges="1160001#1 -1160001#1">
        <lane id=":1160004_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="98.24,142.47 98.34,136.07" outlineShape="96.24,142.44 96.34,136.04 100.34,136.10 100.39,133.10 96.39,133.04 96.34,135.94 100.34,136.10 100.24,142.50 100.21,144.50 100.24,142.50"/>
    </edge>
    <edge id=":1160004_w0" function="walkingarea">
        <lane id=":1160004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="100.24,142.50 96.24,142.44 96.19,145.44 100.19,145.50 100.24,142.50 96.24,142.44"/>
    </edge>
    <edge id=":1160004_w1" function="walkingarea">
        <lane id=":1160004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="96.34,136.04 100.34,136.10 100.39,133.10 96.39,133.04 96.34,136.04 100.34,136.10"/>
    </edge>
    <edge id=":1160005_w0" function="walkingarea">
        <lane id=":1160005_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,134.51 0.10,131.51 -0.10,143.91 -0.05,140.91"/>
    </edge>
    <edge id=":1160007_0" function="internal">
        <lane id=":1160007_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="141.38,179.33 141.32,183.33"/>
    </edge>
    <edge id=":1160007_1" function="internal">
        <lane id=":1160007_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="138.12,183.27 138.18,179.27"/>
    </edge>
    <edge id=":1160007_c0" function="crossing" crossingEdges="-1160002#0 1160002#0">
        <lane id=":1160007_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="136.55,181.25 142.95,181.35" outlineShape="136.58,179.25 142.98,179.35 144.92,183.38 144.98,179.38 142.98,179.35 142.92,183.35 142.98,179.35 142.92,183.35 136.52,183.25 136.58,179.25 134.58,179.22 134.52,183.22"/>
    </edge>
    <edge id=":1160007_c1" function="crossing" crossingEdges="1160002#1 -1160002#1">
        <lane id=":1160007_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="142.95,181.35 136.55,181.25" outlineShape="142.92,183.35 136.42,183.25 134.58,179.22 134.52,183.22 136.52,183.25 136.58,179.25 142.98,179.35 142.92,183.35 144.92,183.38 144.98,179.38 142.98,179.35"/>
    </edge>
    <edge id=":1160007_w0" function="walkingarea">
        <lane id=":1160007_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="142.98,179.35 142.92,183.35 144.92,183.38 144.98,179.38 142.98,179.35 142.92,183.35"/>
    </edge>
    <edge id=":1160007_w1" function="walkingarea">
        <lane id=":1160007_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="136.52,183.25 136.58,179.25 134.58,179.22 134.52,183.22 136.52,183.25 136.58,179.25"/>
    </edge>
    <edge id=":1160008_w0" function="walkingarea">
        <lane id=":1160008_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="134.98,279.83 132.98,279.80 143.38,279.96 141.38,279.93"/>
    </edge>
    <edge id=":1160010_0" function="internal">
        <lane id=":1160010_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="143.31,58.18 143.25,62.18"/>
    </edge>
    <edge id=":1160010_1" function="internal">
        <lane id=":1160010_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="140.05,62.12 140.11,58.12"/>
    </edge>
    <edge id=":1160010_c0" function="crossing" crossingEdges="1160003#1 -1160003#1">
        <lane id=":1160010_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.48,60.10 144.88,60.20" outlineShape="138.41,58.10 144.91,58.20 144.85,62.20 144.91,58.20 144.85,62.20 138.45,62.10"/>
    </edge>
    <edge id=":1160010_c1" function="crossing" crossingEdges="-1160003#0 1160003#0">
        <lane id=":1160010_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.88,60.20 138.48,60.10" outlineShape="144.85,62.20 138.45,62.10 138.51,58.10 136.51,58.07 136.45,62.07 138.35,62.10 138.51,58.10 144.91,58.20 144.85,62.20 146.85,62.23 146.91,58.23 144.91,58.20"/>
    </edge>
    <edge id=":1160010_w0" function="walkingarea">
        <lane id=":1160010_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="144.91,58.20 144.85,62.20 146.85,62.23 146.91,58.23 144.91,58.20 144.85,62.20"/>
    </edge>
    <edge id=":1160010_w1" function="walkingarea">
        <lane id=":1160010_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="138.45,62.10 138.51,58.10 136.51,58.07 136.45,62.07 138.45,62.10 138.51,58.10"/>
    </edge>
    <edge id=":1160011_w0" function="walkingarea">
        <lane id=":1160011_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="145.84,0.05 147.84,0.08 137.44,-0.08 139.44,-0.05"/>
    </edge>

    <edge id="-1160000#0" from="1160001" to="1160000" name="Via crossroad 01 1" priority="10" type="highway.tertiary">
        <lane id="-1160000#0_0" index="0" allow="pedestrian" speed="13.89" length="5.34" width="3.00" shape="152.38,144.84 147.04,144.75"/>
        <lane id="-1160000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.34" shape="152.43,141.74 147.09,141.65"/>
    </edge>
    <edge id="-1160000#1" from="1160002" to="1160001" name="Via crossroad 01 1" priority="10" type="highway.tertiary">
        <lane id="-1160000#1_0" index="0" allow="pedestrian" speed="13.89" length="39.39" width="3.00" shape="195.77,145.53 156.38,144.90"/>
        <lane id="-1160000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.39" shape="195.81,142.43 156.43,141.80"/>
    </edge>
    <edge id="-1160000#2" from="1160003" to="1160002" name="Via crossroad 01 1" priority="10" type="highway.tertiary">
        <lane id="-1160000#2_0" index="0" allow="pedestrian" speed="13.89" length="80.99" width="3.00" shape="280.75,146.88 199.76,145.59"/>
        <lane id="-1160000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="80.99" shape="280.79,143.78 199.81,142.49"/>
    </edge>
    <edge id="-1160001#0" from="1160004" to="1160000" name="Via crossroad 01 2" priority="10" type="highway.tertiary">
        <lane id="-1160001#0_0" index="0" allow="pedestrian" speed="13.89" length="33.43" width="3.00" shape="100.36,134.60 133.79,135.13"/>
        <lane id="-1160001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.43" shape="100.32,137.70 133.74,138.23"/>
    </edge>
    <edge id="-1160001#1" from="1160005" to="1160004" name="Via crossroad 01 2" priority="10" type="highway.tertiary">
        <lane id="-1160001#1_0" index="0" allow="pedestrian" speed="13.89" length="96.30" width="3.00" shape="0.07,133.01 96.36,134.54"/>
        <lane id="-1160001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="96.30" shape="0.03,136.11 96.32,137.64"/>
    </edge>
    <edge id="-1160002#0" from="1160007" to="1160000" name="Via crossroad 01 3" priority="3" type="highway.residential" shape="139.75,181.30 140.32,145.94 140.41,139.94">
        <lane id="-1160002#0_0" index="0" allow="pedestrian" speed="8.33" length="31.65" width="2.00" shape="135.58,179.23 136.09,147.58"/>
        <lane id="-1160002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="31.65" shape="138.18,179.27 138.69,147.62"/>
    </edge>
    <edge id="-1160002#1" from="1160008" to="1160007" name="Via crossroad 01 3" priority="3" type="highway.residential">
        <lane id="-1160002#1_0" index="0" allow="pedestrian" speed="8.33" length="96.59" width="2.00" shape="133.98,279.81 135.52,183.23"/>
        <lane id="-1160002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="96.59" shape="136.58,279.85 138.12,183.27"/>
    </edge>
    <edge id="-1160003#0" from="1160010" to="1160000" name="Via crossroad 01 4" priority="3" type="highway.residential" shape="141.68,60.15 140.51,133.94 140.41,139.94">
        <lane id="-1160003#0_0" index="0" allow="pedestrian" speed="8.33" length="70.10" width="2.00" shape="145.85,62.22 144.74,132.31"/>
        <lane id="-1160003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="70.10" shape="143.25,62.18 142.14,132.27"/>
    </edge>
    <edge id="-1160003#1" from="1160011" to="1160010" name="Via crossroad 01 4" priority="3" type="highway.residential">
        <lane id="-1160003#1_0" index="0" allow="pedestrian" speed="8.33" length="58.16" width="2.00" shape="146.84,0.07 145.91,58.22"/>
        <lane id="-1160003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="58.16" shape="144.24,0.03 143.31,58.18"/>
    </edge>
    <edge id="1160000#0" from="1160000" to="1160001" name="Via crossroad 01 1" priority="10" type="highway.tertiary">
        <lane id="1160000#0_0" index="0" allow="pedestrian" speed="13.89" length="5.34" width="3.00" shape="147.19,135.35 152.54,135.44"/>
        <lane id="1160000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.34" shape="147.14,138.45 152.49,138.54"/>
    </edge>
    <edge id="1160000#1" from="1160001" to="1160002" name="Via crossroad 01 1" priority="10" type="highway.tertiary">
        <lane id="1160000#1_0" index="0" allow="pedestrian" speed="13.89" length="39.39" width="3.00" shape="156.53,135.50 195.92,136.13"/>
        <lane id="1160000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.39" shape="156.49,138.60 195.87,139.23"/>
    </edge>
    <edge id="1160000#2" from="1160002" to="1160003" name="Via crossroad 01 1" priority="10" type="highway.tertiary">
        <lane id="1160000#2_0" index="0" allow="pedestrian" speed="13.89" length="80.99" width="3.00" shape="199.91,136.19 280.89,137.48"/>
        <lane id="1160000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="80.99" shape="199.87,139.29 280.85,140.58"/>
    </edge>
    <edge id="1160001#0" from="1160000" to="1160004" name="Via crossroad 01 2" priority="10" type="highway.tertiary">
        <lane id="1160001#0_0" index="0" allow="pedestrian" speed="13.89" length="33.43" width="3.00" shape="133.64,144.53 100.21,144.00"/>
        <lane id="1160001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.43" shape="133.69,141.43 100.26,140.90"/>
    </edge>
    <edge id="1160001#1" from="1160004" to="1160005" name="Via crossroad 01 2" priority="10" type="highway.tertiary">
        <lane id="1160001#1_0" index="0" allow="pedestrian" speed="13.89" length="96.30" width="3.00" shape="96.22,143.94 -0.07,142.41"/>
        <lane id="1160001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="96.30" shape="96.26,140.84 -0.03,139.31"/>
    </edge>
    <edge id="1160002#0" from="1160000" to="1160007" name="Via crossroad 01 3" priority="3" type="highway.residential" shape="140.41,139.94 140.32,145.94 139.75,181.30">
        <lane id="1160002#0_0" index="0" allow="pedestrian" speed="8.33" length="31.66" width="2.00" shape="144.49,147.71 143.98,179.37"/>
        <lane id="1160002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="31.66" shape="141.89,147.67 141.38,179.33"/>
    </edge>
    <edge id="1160002#1" from="1160007" to="1160008" name="Via crossroad 01 3" priority="3" type="highway.residential">
        <lane id="1160002#1_0" index="0" allow="pedestrian" speed="8.33" length="96.59" width="2.00" shape="143.92,183.37 142.38,279.95"/>
        <lane id="1160002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="96.59" shape="141.32,183.33 139.78,279.91"/>
    </edge>
    <edge id="1160003#0" from="1160000" to="1160010" name="Via crossroad 01 4" priority="3" type="highway.residential" shape="140.41,139.94 140.51,133.94 141.68,60.15">
        <lane id="1160003#0_0" index="0" allow="pedestrian" speed="8.33" length="70.10" width="2.00" shape="136.34,132.17 137.45,62.08"/>
        <lane id="1160003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="70.10" shape="138.94,132.21 140.05,62.12"/>
    </edge>
    <edge id="1160003#1" from="1160010" to="1160011" name="Via crossroad 01 4" priority="3" type="highway.residential">
        <lane id="1160003#1_0" index="0" allow="pedestrian" speed="8.33" length="58.16" width="2.00" shape="137.51,58.08 138.44,-0.07"/>
        <lane id="1160003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="58.16" shape="140.11,58.12 141.04,-0.03"/>
    </edge>

    <junction id="1160000" type="priority" x="140.41" y="139.94" incLanes="-1160000#0_0 -1160000#0_1 -1160003#0_0 -1160003#0_1 -1160001#0_0 -1160001#0_1 -1160002#0_0 -1160002#0_1 :1160000_w1_0 :1160000_w2_0 :1160000_w3_0 :1160000_w0_0" intLanes=":1160000_12_0 :1160000_1_0 :1160000_13_0 :1160000_3_0 :1160000_4_0 :1160000_5_0 :1160000_14_0 :1160000_7_0 :1160000_15_0 :1160000_9_0 :1160000_10_0 :1160000_11_0 :1160000_c0_0 :1160000_c1_0 :1160000_c2_0 :1160000_c3_0" shape="147.02,146.25 147.22,133.85 146.38,133.67 146.10,133.46 145.89,133.16 145.77,132.79 145.74,132.33 135.34,132.15 135.16,132.99 134.94,133.28 134.65,133.48 134.27,133.60 133.81,133.63 133.62,146.03 134.45,146.21 134.74,146.43 134.94,146.73 135.06,147.11 135.09,147.57 145.49,147.72 145.67,146.89 145.88,146.61 146.18,146.40 146.56,146.28">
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
    <junction id="1160001" type="priority" x="154.46" y="140.17" incLanes="-1160000#1_0 -1160000#1_1 1160000#0_0 1160000#0_1 :1160001_w1_0 :1160001_w0_0" intLanes=":1160001_0_0 :1160001_1_0 :1160001_c0_0 :1160001_c1_0" shape="156.36,146.40 156.56,134.00 152.56,133.94 152.36,146.34">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1160002" type="priority" x="197.84" y="140.86" incLanes="-1160000#2_0 -1160000#2_1 1160000#1_0 1160000#1_1 :1160002_w1_0 :1160002_w0_0" intLanes=":1160002_0_0 :1160002_1_0 :1160002_c0_0 :1160002_c1_0" shape="199.74,147.09 199.94,134.69 195.94,134.63 195.74,147.03">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1160003" type="dead_end" x="280.82" y="142.18" incLanes="1160000#2_0 1160000#2_1" intLanes="" shape="280.82,142.18 280.92,135.98 280.82,142.18"/>
    <junction id="1160004" type="priority" x="98.29" y="139.27" incLanes="1160001#0_0 1160001#0_1 -1160001#1_0 -1160001#1_1 :1160004_w1_0 :1160004_w0_0" intLanes=":1160004_0_0 :1160004_1_0 :1160004_c0_0 :1160004_c1_0" shape="100.19,145.50 100.39,133.10 96.39,133.04 96.19,145.44">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1160005" type="dead_end" x="0.00" y="137.71" incLanes="1160001#1_0 1160001#1_1" intLanes="" shape="0.00,137.71 -0.10,143.91 0.00,137.71"/>
    <junction id="1160007" type="priority" x="139.75" y="181.30" incLanes="1160002#0_0 1160002#0_1 -1160002#1_0 -1160002#1_1 :1160007_w1_0 :1160007_w0_0" intLanes=":1160007_0_0 :1160007_1_0 :1160007_c0_0 :1160007_c1_0" shape="144.98,179.38 134.58,179.22 134.52,183.22 144.92,183.38">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1160008" type="dead_end" x="138.18" y="279.88" incLanes="1160002#1_0 1160002#1_1" intLanes="" shape="138.18,279.88 143.38,279.96 138.18,279.88"/>
    <junction id="1160010" type="priority" x="141.68" y="60.15" incLanes="-1160003#1_0 -1160003#1_1 1160003#0_0 1160003#0_1 :1160010_w1_0 :1160010_w0_0" intLanes=":1160010_0_0 :1160010_1_0 :1160010_c0_0 :1160010_c1_0" shape="146.91,58.23 136.51,58.07 136.45,62.07 146.85,62.23">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1160011" type="dead_end" x="142.64" y="0.00" incLanes="1160003#1_0 1160003#1_1" intLanes="" shape="142.64,0.00 137.44,-0.08 142.64,0.00"/>

    <junction id=":1160000_12_0" type="internal" x="142.94" y="143.69" incLanes=":1160000_0_0" intLanes=":1160000_4_0 :1160000_8_0 :1160000_c0_0 :1160000_c3_0"/>
    <junction id=":1160000_13_0" type="internal" x="143.47" y="141.01" incLanes=":1160000_2_0 -1160001#0_1" intLanes=":1160000_4_0 :1160000_5_0 :1160000_6_0 :1160000_7_0 :1160000_10_0 :1160000_11_0 :1160000_c0_0 :1160000_c1_0"/>
    <junction id=":1160000_14_0" type="internal" x="137.89" y="136.20" incLanes=":1160000_6_0" intLanes=":1160000_2_0 :1160000_10_0 :1160000_c1_0 :1160000_c2_0"/>
    <junction id=":1160000_15_0" type="internal" x="137.36" y="138.87" incLanes=":1160000_8_0 -1160000#0_1" intLanes=":1160000_0_0 :1160000_1_0 :1160000_4_0 :1160000_5_0 :1160000_10_0 :1160000_11_0 :1160000_c2_0 :1160000_c3_0"/>

    <connection from="-1160000#0" to="1160002#0" fromLane="1" toLane="1" via=":1160000_0_0" dir="r" state="m"/>
    <connection from="-1160000#0" to="1160001#0" fromLane="1" toLane="1" via=":1160000_1_0" dir="s" state="M"/>
    <connection from="-1160000#0" to="1160003#0" fromLane="1" toLane="1" via=":1160000_2_0" dir="l" state="m"/>
    <connection from="-1160000#1" to="-1160000#0" fromLane="1" toLane="1" via=":1160001_0_0" dir="s" state="M"/>
    <connection from="-1160000#2" to="-1160000#1" fromLane="1" toLane="1" via=":1160002_0_0" dir="s" state="M"/>
    <connection from="-1160001#0" to="1160003#0" fromLane="1" toLane="1" via=":1160000_6_0" dir="r" state="m"/>
    <connection from="-1160001#0" to="1160000#0" fromLane="1" toLane="1" via=":1160000_7_0" dir="s" state="M"/>
    <connection from="-1160001#0" to="1160002#0" fromLane="1" toLane="1" via=":1160000_8_0" dir="l" state="m"/>
    <connection from="-1160001#1" to="-1160001#0" fromLane="1" toLane="1" via=":1160004_1_0" dir="s" state="M"/>
    <connection from="-1160002#0" to="1160001#0" fromLane="1" toLane="1" via=":1160000_9_0" dir="r" state="m"/>
    <connection from="-1160002#0" to="1160003#0" fromLane="1" toLane="1" via=":1160000_10_0" dir="s" state="m"/>
    <connection from="-1160002#0" to="1160000#0" fromLane="1" toLane="1" via=":1160000_11_0" dir="l" state="m"/>
    <connection from="-1160002#1" to="-1160002#0" fromLane="1" toLane="1" via=":1160007_1_0" dir="s" state="M"/>
    <connection from="-1160003#0" to="1160000#0" fromLane="1" toLane="1" via=":1160000_3_0" dir="r" state="m"/>
    <connection from="-1160003#0" to="1160002#0" fromLane="1" toLane="1" via=":1160000_4_0" dir="s" state="m"/>
    <connection from="-1160003#0" to="1160001#0" fromLane="1" toLane="1" via=":1160000_5_0" dir="l" state="m"/>
    <connection from="-1160003#1" to="-1160003#0" fromLane="1" toLane="1" via=":1160010_0_0" dir="s" state="M"/>
    <connection from="1160000#0" to="1160000#1" fromLane="1" toLane="1" via=":1160001_1_0" dir="s" state="M"/>
    <connection from="1160000#1" to="1160000#2" fromLane="1" toLane="1" via=":1160002_1_0" dir="s" state="M"/>
    <connection from="1160001#0" to="1160001#1" fromLane="1" toLane="1" via=":1160004_0_0" dir="s" state="M"/>
    <connection from="1160002#0" to="1160002#1" fromLane="1" toLane="1" via=":1160007_0_0" dir="s" state="M"/>
    <connection from="1160003#0" to="1160003#1" fromLane="1" toLane="1" via=":1160010_1_0" dir="s" state="M"/>

    <connection from=":1160000_0" to="1160002#0" fromLane="0" toLane="1" via=":1160000_12_0" dir="r" state="m"/>
    <connection from=":1160000_12" to="1160002#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1160000_1" to="1160001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160000_2" to="1160003#0" fromLane="0" toLane="1" via=":1160000_13_0" dir="l" state="m"/>
    <connection from=":1160000_13" to="1160003#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1160000_3" to="1160000#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1160000_4" to="1160002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160000_5" to="1160001#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1160000_6" to="1160003#0" fromLane="0" toLane="1" via=":1160000_14_0" dir="r" state="m"/>
    <connection from=":1160000_14" to="1160003#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1160000_7" to="1160000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160000_8" to="1160002#0" fromLane="0" toLane="1" via=":1160000_15_0" dir="l" state="m"/>
    <connection from=":1160000_15" to="1160002#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1160000_9" to="1160001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1160000_10" to="1160003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160000_11" to="1160000#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1160001_0" to="-1160000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160001_1" to="1160000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160002_0" to="-1160000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160002_1" to="1160000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160004_0" to="1160001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160004_1" to="-1160001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160007_0" to="1160002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160007_1" to="-1160002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160010_0" to="-1160003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1160010_1" to="1160003#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1160000_c0" to=":1160000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160000_c1" to=":1160000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160000_c2" to=":1160000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160000_c3" to=":1160000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160000_w0" to=":1160000_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160000_w0" to="1160002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160000#0" to=":1160000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160000_w1" to=":1160000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160000_w1" to="1160000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160003#0" to=":1160000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160000_w2" to=":1160000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160000_w2" to="1160003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160001#0" to=":1160000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160000_w3" to=":1160000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160000_w3" to="1160001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160002#0" to=":1160000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160001_c0" to=":1160001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160001_c1" to=":1160001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160001_w0" to=":1160001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160001_w0" to="-1160000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160000#1" to=":1160001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160001_w1" to=":1160001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160001_w1" to="1160000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160000#0" to=":1160001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160002_c0" to=":1160002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160002_c1" to=":1160002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160002_w0" to=":1160002_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160002_w0" to="-1160000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160000#2" to=":1160002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160002_w1" to=":1160002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160002_w1" to="1160000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160000#1" to=":1160002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160003_w0" to="-1160000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160000#2" to=":1160003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160004_c0" to=":1160004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160004_c1" to=":1160004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160004_w0" to=":1160004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160004_w0" to="1160001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160001#0" to=":1160004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160004_w1" to=":1160004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160004_w1" to="-1160001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160001#1" to=":1160004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160005_w0" to="-1160001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160001#1" to=":1160005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160007_c0" to=":1160007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160007_c1" to=":1160007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160007_w0" to=":1160007_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160007_w0" to="1160002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160002#0" to=":1160007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160007_w1" to=":1160007_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160007_w1" to="-1160002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160002#1" to=":1160007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160008_w0" to="-1160002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160002#1" to=":1160008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160010_c0" to=":1160010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160010_c1" to=":1160010_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160010_w0" to=":1160010_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160010_w0" to="-1160003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1160003#1" to=":1160010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160010_w1" to=":1160010_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1160010_w1" to="1160003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160003#0" to=":1160010_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1160011_w0" to="-1160003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1160003#1" to=":1160011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
