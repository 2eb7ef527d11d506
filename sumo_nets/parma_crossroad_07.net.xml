<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_07, osm/parma.osm cropped to bbox 10.3260610,44.8030920,10.3298660,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604878.91,-4961944.47" convBoundary="0.00,0.00,280.83,279.88" origBoundary="10.326188,44.803182,10.329739,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1220002_0" function="internal">
        <lane id=":1220002_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="208.53,145.85 204.53,145.79"/>
        <lane id=":1220002_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="208.58,142.65 204.58,142.59"/>
    </edge>
    <edge id=":1220002_2" function="internal">
        <lane id=":1220002_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="204.69,136.19 208.69,136.25"/>
        <lane id=":1220002_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="204.64,139.39 208.64,139.45"/>
    </edge>
    <edge id=":1220002_c0" function="crossing" crossingEdges="1220000#2 -1220000#2">
        <lane id=":1220002_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="206.72,134.62 206.50,147.42" outlineShape="208.72,134.55 208.50,147.45 204.51,147.39 208.51,147.45 204.51,147.39 204.72,134.59"/>
    </edge>
    <edge id=":1220002_c1" function="crossing" crossingEdges="-1220000#1 1220000#1">
        <lane id=":1220002_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="206.51,147.42 206.71,134.62" outlineShape="204.51,147.39 204.71,134.59 208.71,134.65 208.76,131.65 204.76,131.59 204.71,134.59 208.71,134.65 208.51,147.45 204.51,147.39 204.46,150.39 208.46,150.45 208.50,147.45"/>
    </edge>
    <edge id=":1220002_w0" function="walkingarea">
        <lane id=":1220002_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="208.51,147.45 204.51,147.39 204.46,150.39 208.46,150.45 208.50,147.45 204.51,147.39"/>
    </edge>
    <edge id=":1220002_w1" function="walkingarea">
        <lane id=":1220002_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="204.72,134.59 208.71,134.65 208.76,131.65 204.76,131.59 204.71,134.59 208.71,134.65"/>
    </edge>
    <edge id=":1220003_w0" function="walkingarea">
        <lane id=":1220003_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.72,148.64 280.68,151.64 280.98,132.84 280.94,135.84"/>
    </edge>
    <edge id=":1220004_0" function="internal">
        <lane id=":1220004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="45.80,143.20 41.80,143.14"/>
        <lane id=":1220004_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="45.85,140.00 41.85,139.94"/>
    </edge>
    <edge id=":1220004_2" function="internal">
        <lane id=":1220004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="41.96,133.54 45.96,133.60"/>
        <lane id=":1220004_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="41.91,136.74 45.91,136.80"/>
    </edge>
    <edge id=":1220004_c0" function="crossing" crossingEdges="-1220001#0 1220001#0">
        <lane id=":1220004_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="43.98,131.97 43.78,144.77" outlineShape="45.98,132.00 45.77,144.90 41.78,144.74 41.73,147.74 45.73,147.80 45.78,144.80 41.78,144.74 41.98,131.94 41.99,131.84"/>
    </edge>
    <edge id=":1220004_c1" function="crossing" crossingEdges="1220001#1 -1220001#1">
        <lane id=":1220004_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="43.78,144.77 43.99,131.97" outlineShape="41.78,144.74 41.99,131.94 45.98,132.00 41.98,131.94 45.98,132.00 45.77,144.80 41.78,144.74 41.77,144.84"/>
    </edge>
    <edge id=":1220004_w0" function="walkingarea">
        <lane id=":1220004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="45.77,144.80 41.78,144.74 41.73,147.74 45.73,147.80 45.78,144.80 41.78,144.74"/>
    </edge>
    <edge id=":1220004_w1" function="walkingarea">
        <lane id=":1220004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="41.98,131.94 45.98,132.00 46.03,129.00 42.03,128.94 41.99,131.94 45.98,132.00"/>
    </edge>
    <edge id=":1220005_w0" function="walkingarea">
        <lane id=":1220005_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,131.25 0.15,128.25 -0.15,147.05 -0.10,144.05"/>
    </edge>
    <edge id=":1220006_0" function="internal">
        <lane id=":1220006_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="144.26,198.38 144.20,202.38"/>
        <lane id=":1220006_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="141.06,198.33 141.00,202.33"/>
    </edge>
    <edge id=":1220006_2" function="internal">
        <lane id=":1220006_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="134.60,202.22 134.66,198.22"/>
        <lane id=":1220006_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="137.80,202.27 137.86,198.27"/>
    </edge>
    <edge id=":1220006_c0" function="crossing" crossingEdges="-1220002#0 1220002#0">
        <lane id=":1220006_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="133.03,200.20 145.83,200.40" outlineShape="133.06,198.20 145.86,198.41 145.90,202.41 148.80,202.45 148.86,198.45 145.86,198.41 145.80,202.40 145.86,198.40 145.80,202.40 133.00,202.19"/>
    </edge>
    <edge id=":1220006_c1" function="crossing" crossingEdges="1220002#1 -1220002#1">
        <lane id=":1220006_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="145.83,200.40 133.03,200.20" outlineShape="145.80,202.40 133.00,202.20 133.06,198.20 130.06,198.15 130.00,202.15 132.90,202.19 133.06,198.20 145.86,198.40 147.86,198.44 145.86,198.41"/>
    </edge>
    <edge id=":1220006_w0" function="walkingarea">
        <lane id=":1220006_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="145.86,198.40 145.80,202.40 148.80,202.45 148.86,198.45 145.86,198.41 145.80,202.40"/>
    </edge>
    <edge id=":1220006_w1" function="walkingarea">
        <lane id=":1220006_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="133.00,202.19 133.06,198.20 130.06,198.15 130.00,202.15 133.00,202.20 133.06,198.20"/>
    </edge>
    <edge id=":1220007_w0" function="walkingarea">
        <lane id=":1220007_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="131.73,279.78 128.73,279.73 147.53,280.03 144.53,279.98"/>
    </edge>
    <edge id=":1220008_0" function="internal">
        <lane id=":1220008_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="146.03,90.11 145.97,94.11"/>
        <lane id=":1220008_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="142.83,90.06 142.77,94.06"/>
    </edge>
    <edge id=":1220008_2" function="internal">
        <lane id=":1220008_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="136.37,93.95 136.43,89.95"/>
        <lane id=":1220008_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="139.57,94.00 139.63,90.00"/>
    </edge>
    <edge id=":1220008_c0" function="crossing" crossingEdges="1220003#1 -1220003#1">
        <lane id=":1220008_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="134.80,91.93 147.60,92.13" outlineShape="134.83,89.93 147.63,90.14 147.57,94.13 147.63,90.13 147.57,94.13 134.77,93.92 134.83,89.93 131.83,89.88 131.77,93.88 134.77,93.93"/>
    </edge>
    <edge id=":1220008_c1" function="crossing" crossingEdges="-1220003#0 1220003#0">
        <lane id=":1220008_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="147.60,92.13 134.80,91.93" outlineShape="147.57,94.13 134.67,93.92 134.83,89.93 131.83,89.88 131.77,93.88 134.77,93.93 134.83,89.93 147.63,90.13 147.57,94.13 150.57,94.18 150.63,90.18 147.63,90.14"/>
    </edge>
    <edge id=":1220008_w0" function="walkingarea">
        <lane id=":1220008_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="147.63,90.13 147.57,94.13 150.57,94.18 150.63,90.18 147.63,90.14 147.57,94.13"/>
    </edge>
    <edge id=":1220008_w1" function="walkingarea">
        <lane id=":1220008_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="134.77,93.92 134.83,89.93 131.83,89.88 131.77,93.88 134.77,93.93 134.83,89.93"/>
    </edge>
    <edge id=":1220009_w0" function="walkingarea">
        <lane id=":1220009_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="149.11,0.10 152.11,0.15 133.31,-0.15 136.31,-0.10"/>
    </edge>
    <edge id=":cluster_1220000_1220001_0" function="internal">
        <lane id=":cluster_1220000_1220001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.54" length="7.95" shape="154.38,144.97 150.33,145.28 147.43,146.38 146.89,146.95"/>
    </edge>
    <edge id=":cluster_1220000_1220001_1" function="internal">
        <lane id=":cluster_1220000_1220001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.94" shape="154.38,144.97 129.44,144.56"/>
        <lane id=":cluster_1220000_1220001_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.94" shape="154.43,141.77 129.49,141.36"/>
    </edge>
    <edge id=":cluster_1220000_1220001_3" function="internal">
        <lane id=":cluster_1220000_1220001_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="6.22" shape="154.43,141.77 148.26,140.96"/>
    </edge>
    <edge id=":cluster_1220000_1220001_16" function="internal">
        <lane id=":cluster_1220000_1220001_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.54" length="4.53" shape="146.89,146.95 145.66,148.26 145.04,150.92"/>
    </edge>
    <edge id=":cluster_1220000_1220001_17" function="internal">
        <lane id=":cluster_1220000_1220001_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="16.53" shape="148.26,140.96 147.60,140.88 142.75,138.45 139.89,134.50 139.00,129.02"/>
    </edge>
    <edge id=":cluster_1220000_1220001_4" function="internal">
        <lane id=":cluster_1220000_1220001_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.54" length="8.41" shape="145.40,129.12 145.93,131.80 147.63,133.73 150.50,134.92"/>
    </edge>
    <edge id=":cluster_1220000_1220001_5" function="internal">
        <lane id=":cluster_1220000_1220001_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="145.40,129.12 145.04,150.92"/>
        <lane id=":cluster_1220000_1220001_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="142.20,129.07 141.84,150.87"/>
    </edge>
    <edge id=":cluster_1220000_1220001_7" function="internal">
        <lane id=":cluster_1220000_1220001_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.44" length="5.02" shape="142.20,129.07 141.41,134.02"/>
    </edge>
    <edge id=":cluster_1220000_1220001_18" function="internal">
        <lane id=":cluster_1220000_1220001_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.54" length="4.06" shape="150.50,134.92 154.54,135.37"/>
    </edge>
    <edge id=":cluster_1220000_1220001_19" function="internal">
        <lane id=":cluster_1220000_1220001_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.44" length="15.15" shape="141.41,134.02 141.33,134.52 138.92,138.39 134.98,140.67 129.49,141.36"/>
    </edge>
    <edge id=":cluster_1220000_1220001_8" function="internal">
        <lane id=":cluster_1220000_1220001_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="129.60,134.96 132.27,134.63 134.20,133.51 134.55,132.94"/>
    </edge>
    <edge id=":cluster_1220000_1220001_9" function="internal">
        <lane id=":cluster_1220000_1220001_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.94" shape="129.60,134.96 154.54,135.37"/>
        <lane id=":cluster_1220000_1220001_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.94" shape="129.55,138.16 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1220000_1220001_11" function="internal">
        <lane id=":cluster_1220000_1220001_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.44" length="5.02" shape="129.55,138.16 134.50,138.95"/>
    </edge>
    <edge id=":cluster_1220000_1220001_20" function="internal">
        <lane id=":cluster_1220000_1220001_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="134.55,132.94 135.37,131.63 135.80,128.96"/>
    </edge>
    <edge id=":cluster_1220000_1220001_21" function="internal">
        <lane id=":cluster_1220000_1220001_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.44" length="15.15" shape="134.50,138.95 135.00,139.03 138.87,141.44 141.15,145.38 141.84,150.87"/>
    </edge>
    <edge id=":cluster_1220000_1220001_12" function="internal">
        <lane id=":cluster_1220000_1220001_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="135.44,150.76 135.10,148.09 133.99,146.16 133.42,145.81"/>
    </edge>
    <edge id=":cluster_1220000_1220001_13" function="internal">
        <lane id=":cluster_1220000_1220001_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="135.44,150.76 135.80,128.96"/>
        <lane id=":cluster_1220000_1220001_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="138.64,150.81 139.00,129.02"/>
    </edge>
    <edge id=":cluster_1220000_1220001_15" function="internal">
        <lane id=":cluster_1220000_1220001_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="4.06" shape="138.64,150.81 139.42,146.83"/>
    </edge>
    <edge id=":cluster_1220000_1220001_22" function="internal">
        <lane id=":cluster_1220000_1220001_22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="133.42,145.81 132.10,144.99 129.44,144.56"/>
    </edge>
    <edge id=":cluster_1220000_1220001_23" function="internal">
        <lane id=":cluster_1220000_1220001_23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="18.69" shape="139.42,146.83 139.71,145.36 142.71,141.50 147.63,139.24 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1220000_1220001_c0" function="crossing" crossingEdges="1220000#1 -1220000#1">
        <lane id=":cluster_1220000_1220001_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="152.56,133.74 152.36,146.54" outlineShape="154.56,133.77 154.36,146.57 152.02,146.66 150.35,146.96 150.57,133.25 152.23,133.61"/>
    </edge>
    <edge id=":cluster_1220000_1220001_c1" function="crossing" crossingEdges="1220003#0 -1220003#0">
        <lane id=":cluster_1220000_1220001_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="134.17,130.94 146.96,131.15" outlineShape="134.20,128.94 147.00,129.15 147.19,130.52 147.80,131.66 148.85,132.55 150.32,133.20 132.13,132.90 133.02,132.29 133.66,131.43 134.05,130.31"/>
    </edge>
    <edge id=":cluster_1220000_1220001_c2" function="crossing" crossingEdges="1220001#0 -1220001#0">
        <lane id=":cluster_1220000_1220001_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="131.42,146.19 131.62,133.40" outlineShape="129.42,146.16 129.62,133.36 131.00,133.26 132.13,132.90 133.02,132.29 133.66,131.43 133.38,148.23 132.77,147.34 131.91,146.70 130.79,146.31"/>
    </edge>
    <edge id=":cluster_1220000_1220001_c3" function="crossing" crossingEdges="1220002#0 -1220002#0">
        <lane id=":cluster_1220000_1220001_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="146.67,148.95 133.87,148.74" outlineShape="146.64,150.94 133.84,150.73 133.74,149.36 133.38,148.23 132.77,147.34 131.91,146.70 150.10,147.00 148.61,147.60 147.53,148.46 146.88,149.57"/>
    </edge>
    <edge id=":cluster_1220000_1220001_w0" function="walkingarea">
        <lane id=":cluster_1220000_1220001_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.31" width="4.00" shape="146.64,150.94 149.64,150.99 154.31,149.57 154.36,146.57 152.02,146.66 150.10,147.00 148.61,147.60 147.53,148.46 146.88,149.57"/>
    </edge>
    <edge id=":cluster_1220000_1220001_w1" function="walkingarea">
        <lane id=":cluster_1220000_1220001_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.31" width="4.00" shape="154.56,133.77 154.61,130.77 150.00,129.19 147.00,129.15 147.19,130.52 147.80,131.66 148.85,132.55 150.33,133.20 152.23,133.61"/>
    </edge>
    <edge id=":cluster_1220000_1220001_w2" function="walkingarea">
        <lane id=":cluster_1220000_1220001_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="134.20,128.94 131.20,128.89 129.67,130.36 129.62,133.36 131.00,133.26 132.13,132.90 133.02,132.29 133.66,131.43 134.05,130.31"/>
    </edge>
    <edge id=":cluster_1220000_1220001_w3" function="walkingarea">
        <lane id=":cluster_1220000_1220001_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="129.42,146.16 129.37,149.16 130.84,150.69 133.84,150.73 133.74,149.36 133.38,148.23 132.77,147.34 131.91,146.70 130.79,146.31"/>
    </edge>

    <edge id="-1220000#1" from="1220002" to="cluster_1220000_1220001" name="Via crossroad 07 1" priority="11" type="highway.secondary" shape="206.61,141.02 154.46,140.17">
        <lane id="-1220000#1_0" index="0" allow="pedestrian" speed="13.89" length="50.16" width="3.00" shape="204.48,148.89 154.33,148.07"/>
        <lane id="-1220000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.16" shape="204.53,145.79 154.38,144.97"/>
        <lane id="-1220000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.16" shape="204.58,142.59 154.43,141.77"/>
    </edge>
    <edge id="-1220000#2" from="1220003" to="1220002" name="Via crossroad 07 1" priority="11" type="highway.secondary">
        <lane id="-1220000#2_0" index="0" allow="pedestrian" speed="13.89" length="72.23" width="3.00" shape="280.70,150.14 208.48,148.95"/>
        <lane id="-1220000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.23" shape="280.75,147.04 208.53,145.85"/>
        <lane id="-1220000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.23" shape="280.80,143.84 208.58,142.65"/>
    </edge>
    <edge id="-1220001#0" from="1220004" to="cluster_1220000_1220001" name="Via crossroad 07 2" priority="11" type="highway.secondary" shape="43.88,138.37 140.42,139.94">
        <lane id="-1220001#0_0" index="0" allow="pedestrian" speed="13.89" length="83.65" width="3.00" shape="46.01,130.50 129.65,131.86"/>
        <lane id="-1220001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.65" shape="45.96,133.60 129.60,134.96"/>
        <lane id="-1220001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.65" shape="45.91,136.80 129.55,138.16"/>
    </edge>
    <edge id="-1220001#1" from="1220005" to="1220004" name="Via crossroad 07 2" priority="11" type="highway.secondary">
        <lane id="-1220001#1_0" index="0" allow="pedestrian" speed="13.89" length="41.89" width="3.00" shape="0.13,129.75 42.01,130.44"/>
        <lane id="-1220001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.89" shape="0.08,132.85 41.96,133.54"/>
        <lane id="-1220001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.89" shape="0.03,136.05 41.91,136.74"/>
    </edge>
    <edge id="-1220002#0" from="1220006" to="cluster_1220000_1220001" name="Via crossroad 07 3" priority="11" type="highway.secondary" shape="139.43,200.30 140.42,139.94">
        <lane id="-1220002#0_0" index="0" allow="pedestrian" speed="13.89" length="47.47" width="3.00" shape="131.56,198.17 132.34,150.71"/>
        <lane id="-1220002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.47" shape="134.66,198.22 135.44,150.76"/>
        <lane id="-1220002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.47" shape="137.86,198.27 138.64,150.81"/>
    </edge>
    <edge id="-1220002#1" from="1220007" to="1220006" name="Via crossroad 07 3" priority="11" type="highway.secondary">
        <lane id="-1220002#1_0" index="0" allow="pedestrian" speed="13.89" length="77.59" width="3.00" shape="130.23,279.75 131.50,202.17"/>
        <lane id="-1220002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="77.59" shape="133.33,279.80 134.60,202.22"/>
        <lane id="-1220002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="77.59" shape="136.53,279.85 137.80,202.27"/>
    </edge>
    <edge id="-1220003#0" from="1220008" to="cluster_1220000_1220001" name="Via crossroad 07 4" priority="11" type="highway.secondary" shape="141.20,92.03 140.42,139.94">
        <lane id="-1220003#0_0" index="0" allow="pedestrian" speed="13.89" length="35.02" width="3.00" shape="149.07,94.16 148.50,129.17"/>
        <lane id="-1220003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.02" shape="145.97,94.11 145.40,129.12"/>
        <lane id="-1220003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.02" shape="142.77,94.06 142.20,129.07"/>
    </edge>
    <edge id="-1220003#1" from="1220009" to="1220008" name="Via crossroad 07 4" priority="11" type="highway.secondary">
        <lane id="-1220003#1_0" index="0" allow="pedestrian" speed="13.89" length="90.04" width="3.00" shape="150.61,0.13 149.13,90.16"/>
        <lane id="-1220003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="90.04" shape="147.51,0.08 146.03,90.11"/>
        <lane id="-1220003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="90.04" shape="144.31,0.03 142.83,90.06"/>
    </edge>
    <edge id="1220000#1" from="cluster_1220000_1220001" to="1220002" name="Via crossroad 07 1" priority="11" type="highway.secondary" shape="154.46,140.17 206.61,141.02">
        <lane id="1220000#1_0" index="0" allow="pedestrian" speed="13.89" length="50.16" width="3.00" shape="154.59,132.27 204.74,133.09"/>
        <lane id="1220000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.16" shape="154.54,135.37 204.69,136.19"/>
        <lane id="1220000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.16" shape="154.49,138.57 204.64,139.39"/>
    </edge>
    <edge id="1220000#2" from="1220002" to="1220003" name="Via crossroad 07 1" priority="11" type="highway.secondary">
        <lane id="1220000#2_0" index="0" allow="pedestrian" speed="13.89" length="72.23" width="3.00" shape="208.74,133.15 280.96,134.34"/>
        <lane id="1220000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.23" shape="208.69,136.25 280.91,137.44"/>
        <lane id="1220000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.23" shape="208.64,139.45 280.86,140.64"/>
    </edge>
    <edge id="1220001#0" from="cluster_1220000_1220001" to="1220004" name="Via crossroad 07 2" priority="11" type="highway.secondary" shape="140.42,139.94 43.88,138.37">
        <lane id="1220001#0_0" index="0" allow="pedestrian" speed="13.89" length="83.65" width="3.00" shape="129.39,147.66 45.75,146.30"/>
        <lane id="1220001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.65" shape="129.44,144.56 45.80,143.20"/>
        <lane id="1220001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="83.65" shape="129.49,141.36 45.85,140.00"/>
    </edge>
    <edge id="1220001#1" from="1220004" to="1220005" name="Via crossroad 07 2" priority="11" type="highway.secondary">
        <lane id="1220001#1_0" index="0" allow="pedestrian" speed="13.89" length="41.89" width="3.00" shape="41.75,146.24 -0.13,145.55"/>
        <lane id="1220001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.89" shape="41.80,143.14 -0.08,142.45"/>
        <lane id="1220001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.89" shape="41.85,139.94 -0.03,139.25"/>
    </edge>
    <edge id="1220002#0" from="cluster_1220000_1220001" to="1220006" name="Via crossroad 07 3" priority="11" type="highway.secondary" shape="140.42,139.94 139.43,200.30">
        <lane id="1220002#0_0" index="0" allow="pedestrian" speed="13.89" length="47.47" width="3.00" shape="148.14,150.97 147.36,198.43"/>
        <lane id="1220002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.47" shape="145.04,150.92 144.26,198.38"/>
        <lane id="1220002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.47" shape="141.84,150.87 141.06,198.33"/>
    </edge>
    <edge id="1220002#1" from="1220006" to="1220007" name="Via crossroad 07 3" priority="11" type="highway.secondary">
        <lane id="1220002#1_0" index="0" allow="pedestrian" speed="13.89" length="77.59" width="3.00" shape="147.30,202.43 146.03,280.01"/>
        <lane id="1220002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="77.59" shape="144.20,202.38 142.93,279.96"/>
        <lane id="1220002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="77.59" shape="141.00,202.33 139.73,279.91"/>
    </edge>
    <edge id="1220003#0" from="cluster_1220000_1220001" to="1220008" name="Via crossroad 07 4" priority="11" type="highway.secondary" shape="140.42,139.94 141.20,92.03">
        <lane id="1220003#0_0" index="0" allow="pedestrian" speed="13.89" length="35.02" width="3.00" shape="132.70,128.91 133.27,93.90"/>
        <lane id="1220003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.02" shape="135.80,128.96 136.37,93.95"/>
        <lane id="1220003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.02" shape="139.00,129.02 139.57,94.00"/>
    </edge>
    <edge id="1220003#1" from="1220008" to="1220009" name="Via crossroad 07 4" priority="11" type="highway.secondary">
        <lane id="1220003#1_0" index="0" allow="pedestrian" speed="13.89" length="90.04" width="3.00" shape="133.33,89.90 134.81,-0.13"/>
        <lane id="1220003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="90.04" shape="136.43,89.95 137.91,-0.08"/>
        <lane id="1220003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="90.04" shape="139.63,90.00 141.11,-0.03"/>
    </edge>

    <tlLogic id="cluster_1220000_1220001" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>

    <junction id="1220002" type="priority" x="206.61" y="141.02" incLanes="-1220000#2_0 -1220000#2_1 -1220000#2_2 1220000#1_0 1220000#1_1 1220000#1_2 :1220002_w1_0 :1220002_w0_0" intLanes=":1220002_0_0 :1220002_0_1 :1220002_2_0 :1220002_2_1 :1220002_c0_0 :1220002_c1_0" shape="208.46,150.45 208.76,131.65 204.76,131.59 204.46,150.39">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1220003" type="dead_end" x="280.83" y="142.24" incLanes="1220000#2_0 1220000#2_1 1220000#2_2" intLanes="" shape="280.83,142.24 280.98,132.84 280.83,142.24"/>
    <junction id="1220004" type="priority" x="43.88" y="138.37" incLanes="1220001#0_0 1220001#0_1 1220001#0_2 -1220001#1_0 -1220001#1_1 -1220001#1_2 :1220004_w1_0 :1220004_w0_0" intLanes=":1220004_0_0 :1220004_0_1 :1220004_2_0 :1220004_2_1 :1220004_c0_0 :1220004_c1_0" shape="45.73,147.80 46.03,129.00 42.03,128.94 41.73,147.74">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1220005" type="dead_end" x="0.00" y="137.65" incLanes="1220001#1_0 1220001#1_1 1220001#1_2" intLanes="" shape="0.00,137.65 -0.15,147.05 0.00,137.65"/>
    <junction id="1220006" type="priority" x="139.43" y="200.30" incLanes="1220002#0_0 1220002#0_1 1220002#0_2 -1220002#1_0 -1220002#1_1 -1220002#1_2 :1220006_w1_0 :1220006_w0_0" intLanes=":1220006_0_0 :1220006_0_1 :1220006_2_0 :1220006_2_1 :1220006_c0_0 :1220006_c1_0" shape="148.86,198.45 130.06,198.15 130.00,202.15 148.80,202.45">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1220007" type="dead_end" x="138.13" y="279.88" incLanes="1220002#1_0 1220002#1_1 1220002#1_2" intLanes="" shape="138.13,279.88 147.53,280.03 138.13,279.88"/>
    <junction id="1220008" type="priority" x="141.20" y="92.03" incLanes="-1220003#1_0 -1220003#1_1 -1220003#1_2 1220003#0_0 1220003#0_1 1220003#0_2 :1220008_w1_0 :1220008_w0_0" intLanes=":1220008_0_0 :1220008_0_1 :1220008_2_0 :1220008_2_1 :1220008_c0_0 :1220008_c1_0" shape="150.63,90.18 131.83,89.88 131.77,93.88 150.57,94.18">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1220009" type="dead_end" x="142.71" y="0.00" incLanes="1220003#1_0 1220003#1_1 1220003#1_2" intLanes="" shape="142.71,0.00 133.31,-0.15 142.71,0.00"/>
    <junction id="cluster_1220000_1220001" type="traffic_light" x="147.44" y="140.06" incLanes="-1220000#1_0 -1220000#1_1 -1220000#1_2 -1220003#0_0 -1220003#0_1 -1220003#0_2 -1220001#0_0 -1220001#0_1 -1220001#0_2 -1220002#0_0 -1220002#0_1 -1220002#0_2 :cluster_1220000_1220001_w1_0 :cluster_1220000_1220001_w2_0 :cluster_1220000_1220001_w3_0 :cluster_1220000_1220001_w0_0" intLanes=":cluster_1220000_1220001_16_0 :cluster_1220000_1220001_1_0 :cluster_1220000_1220001_1_1 :cluster_1220000_1220001_17_0 :cluster_1220000_1220001_18_0 :cluster_1220000_1220001_5_0 :cluster_1220000_1220001_5_1 :cluster_1220000_1220001_19_0 :cluster_1220000_1220001_20_0 :cluster_1220000_1220001_9_0 :cluster_1220000_1220001_9_1 :cluster_1220000_1220001_21_0 :cluster_1220000_1220001_22_0 :cluster_1220000_1220001_13_0 :cluster_1220000_1220001_13_1 :cluster_1220000_1220001_23_0 :cluster_1220000_1220001_c0_0 :cluster_1220000_1220001_c1_0 :cluster_1220000_1220001_c2_0 :cluster_1220000_1220001_c3_0" shape="154.31,149.57 154.61,130.77 152.04,130.56 151.14,130.34 150.50,130.04 150.12,129.66 150.00,129.19 131.20,128.89 131.02,129.72 130.81,130.01 130.51,130.21 130.13,130.33 129.67,130.36 129.37,149.16 130.20,149.34 130.49,149.55 130.69,149.85 130.81,150.23 130.84,150.69 149.64,150.99 150.17,150.17 150.82,149.89 151.73,149.69 152.89,149.59">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>

    <junction id=":cluster_1220000_1220001_16_0" type="internal" x="146.89" y="146.95" incLanes=":cluster_1220000_1220001_0_0" intLanes=":cluster_1220000_1220001_5_0 :cluster_1220000_1220001_5_1 :cluster_1220000_1220001_11_0 :cluster_1220000_1220001_c0_0 :cluster_1220000_1220001_c3_0"/>
    <junction id=":cluster_1220000_1220001_17_0" type="internal" x="148.26" y="140.96" incLanes=":cluster_1220000_1220001_3_0 -1220001#0_1 -1220001#0_2" intLanes=":cluster_1220000_1220001_5_0 :cluster_1220000_1220001_5_1 :cluster_1220000_1220001_7_0 :cluster_1220000_1220001_8_0 :cluster_1220000_1220001_9_0 :cluster_1220000_1220001_9_1 :cluster_1220000_1220001_13_0 :cluster_1220000_1220001_13_1 :cluster_1220000_1220001_15_0 :cluster_1220000_1220001_c0_0 :cluster_1220000_1220001_c1_0"/>
    <junction id=":cluster_1220000_1220001_18_0" type="internal" x="150.50" y="134.92" incLanes=":cluster_1220000_1220001_4_0" intLanes=":cluster_1220000_1220001_9_0 :cluster_1220000_1220001_9_1 :cluster_1220000_1220001_15_0 :cluster_1220000_1220001_c0_0 :cluster_1220000_1220001_c1_0"/>
    <junction id=":cluster_1220000_1220001_19_0" type="internal" x="141.41" y="134.02" incLanes=":cluster_1220000_1220001_7_0 -1220002#0_1 -1220002#0_2" intLanes=":cluster_1220000_1220001_1_0 :cluster_1220000_1220001_1_1 :cluster_1220000_1220001_3_0 :cluster_1220000_1220001_9_0 :cluster_1220000_1220001_9_1 :cluster_1220000_1220001_11_0 :cluster_1220000_1220001_12_0 :cluster_1220000_1220001_13_0 :cluster_1220000_1220001_13_1 :cluster_1220000_1220001_c1_0 :cluster_1220000_1220001_c2_0"/>
    <junction id=":cluster_1220000_1220001_20_0" type="internal" x="134.55" y="132.94" incLanes=":cluster_1220000_1220001_8_0" intLanes=":cluster_1220000_1220001_3_0 :cluster_1220000_1220001_13_0 :cluster_1220000_1220001_13_1 :cluster_1220000_1220001_c1_0 :cluster_1220000_1220001_c2_0"/>
    <junction id=":cluster_1220000_1220001_21_0" type="internal" x="134.50" y="138.95" incLanes=":cluster_1220000_1220001_11_0 -1220000#1_1 -1220000#1_2" intLanes=":cluster_1220000_1220001_0_0 :cluster_1220000_1220001_1_0 :cluster_1220000_1220001_1_1 :cluster_1220000_1220001_5_0 :cluster_1220000_1220001_5_1 :cluster_1220000_1220001_7_0 :cluster_1220000_1220001_13_0 :cluster_1220000_1220001_13_1 :cluster_1220000_1220001_15_0 :cluster_1220000_1220001_c2_0 :cluster_1220000_1220001_c3_0"/>
    <junction id=":cluster_1220000_1220001_22_0" type="internal" x="133.42" y="145.81" incLanes=":cluster_1220000_1220001_12_0" intLanes=":cluster_1220000_1220001_1_0 :cluster_1220000_1220001_1_1 :cluster_1220000_1220001_7_0 :cluster_1220000_1220001_c2_0 :cluster_1220000_1220001_c3_0"/>
    <junction id=":cluster_1220000_1220001_23_0" type="internal" x="139.42" y="146.83" incLanes=":cluster_1220000_1220001_15_0 -1220003#0_1 -1220003#0_2" intLanes=":cluster_1220000_1220001_1_0 :cluster_1220000_1220001_1_1 :cluster_1220000_1220001_3_0 :cluster_1220000_1220001_4_0 :cluster_1220000_1220001_5_0 :cluster_1220000_1220001_5_1 :cluster_1220000_1220001_9_0 :cluster_1220000_1220001_9_1 :cluster_1220000_1220001_11_0 :cluster_1220000_1220001_c0_0 :cluster_1220000_1220001_c3_0"/>

    <connection from="-1220000#1" to="1220002#0" fromLane="1" toLane="1" via=":cluster_1220000_1220001_0_0" tl="cluster_1220000_1220001" linkIndex="0" dir="r" state="o"/>
    <connection from="-1220000#1" to="1220001#0" fromLane="1" toLane="1" via=":cluster_1220000_1220001_1_0" tl="cluster_1220000_1220001" linkIndex="1" dir="s" state="o"/>
    <connection from="-1220000#1" to="1220001#0" fromLane="2" toLane="2" via=":cluster_1220000_1220001_1_1" tl="cluster_1220000_1220001" linkIndex="2" dir="s" state="o"/>
    <connection from="-1220000#1" to="1220003#0" fromLane="2" toLane="2" via=":cluster_1220000_1220001_3_0" tl="cluster_1220000_1220001" linkIndex="3" dir="l" state="o"/>
    <connection from="-1220000#2" to="-1220000#1" fromLane="1" toLane="1" via=":1220002_0_0" dir="s" state="M"/>
    <connection from="-1220000#2" to="-1220000#1" fromLane="2" toLane="2" via=":1220002_0_1" dir="s" state="M"/>
    <connection from="-1220001#0" to="1220003#0" fromLane="1" toLane="1" via=":cluster_1220000_1220001_8_0" tl="cluster_1220000_1220001" linkIndex="8" dir="r" state="o"/>
    <connection from="-1220001#0" to="1220000#1" fromLane="1" toLane="1" via=":cluster_1220000_1220001_9_0" tl="cluster_1220000_1220001" linkIndex="9" dir="s" state="o"/>
    <connection from="-1220001#0" to="1220000#1" fromLane="2" toLane="2" via=":cluster_1220000_1220001_9_1" tl="cluster_1220000_1220001" linkIndex="10" dir="s" state="o"/>
    <connection from="-1220001#0" to="1220002#0" fromLane="2" toLane="2" via=":cluster_1220000_1220001_11_0" tl="cluster_1220000_1220001" linkIndex="11" dir="l" state="o"/>
    <connection from="-1220001#1" to="-1220001#0" fromLane="1" toLane="1" via=":1220004_2_0" dir="s" state="M"/>
    <connection from="-1220001#1" to="-1220001#0" fromLane="2" toLane="2" via=":1220004_2_1" dir="s" state="M"/>
    <connection from="-1220002#0" to="1220001#0" fromLane="1" toLane="1" via=":cluster_1220000_1220001_12_0" tl="cluster_1220000_1220001" linkIndex="12" dir="r" state="o"/>
    <connection from="-1220002#0" to="1220003#0" fromLane="1" toLane="1" via=":cluster_1220000_1220001_13_0" tl="cluster_1220000_1220001" linkIndex="13" dir="s" state="o"/>
    <connection from="-1220002#0" to="1220003#0" fromLane="2" toLane="2" via=":cluster_1220000_1220001_13_1" tl="cluster_1220000_1220001" linkIndex="14" dir="s" state="o"/>
    <connection from="-1220002#0" to="1220000#1" fromLane="2" toLane="2" via=":cluster_1220000_1220001_15_0" tl="cluster_1220000_1220001" linkIndex="15" dir="l" state="o"/>
    <connection from="-1220002#1" to="-1220002#0" fromLane="1" toLane="1" via=":1220006_2_0" dir="s" state="M"/>
    <connection from="-1220002#1" to="-1220002#0" fromLane="2" toLane="2" via=":1220006_2_1" dir="s" state="M"/>
    <connection from="-1220003#0" to="1220000#1" fromLane="1" toLane="1" via=":cluster_1220000_1220001_4_0" tl="cluster_1220000_1220001" linkIndex="4" dir="r" state="o"/>
    <connection from="-1220003#0" to="1220002#0" fromLane="1" toLane="1" via=":cluster_1220000_1220001_5_0" tl="cluster_1220000_1220001" linkIndex="5" dir="s" state="o"/>
    <connection from="-1220003#0" to="1220002#0" fromLane="2" toLane="2" via=":cluster_1220000_1220001_5_1" tl="cluster_1220000_1220001" linkIndex="6" dir="s" state="o"/>
    <connection from="-1220003#0" to="1220001#0" fromLane="2" toLane="2" via=":cluster_1220000_1220001_7_0" tl="cluster_1220000_1220001" linkIndex="7" dir="l" state="o"/>
    <connection from="-1220003#1" to="-1220003#0" fromLane="1" toLane="1" via=":1220008_0_0" dir="s" state="M"/>
    <connection from="-1220003#1" to="-1220003#0" fromLane="2" toLane="2" via=":1220008_0_1" dir="s" state="M"/>
    <connection from="1220000#1" to="1220000#2" fromLane="1" toLane="1" via=":1220002_2_0" dir="s" state="M"/>
    <connection from="1220000#1" to="1220000#2" fromLane="2" toLane="2" via=":1220002_2_1" dir="s" state="M"/>
    <connection from="1220001#0" to="1220001#1" fromLane="1" toLane="1" via=":1220004_0_0" dir="s" state="M"/>
    <connection from="1220001#0" to="1220001#1" fromLane="2" toLane="2" via=":1220004_0_1" dir="s" state="M"/>
    <connection from="1220002#0" to="1220002#1" fromLane="1" toLane="1" via=":1220006_0_0" dir="s" state="M"/>
    <connection from="1220002#0" to="1220002#1" fromLane="2" toLane="2" via=":1220006_0_1" dir="s" state="M"/>
    <connection from="1220003#0" to="1220003#1" fromLane="1" toLane="1" via=":1220008_2_0" dir="s" state="M"/>
    <connection from="1220003#0" to="1220003#1" fromLane="2" toLane="2" via=":1220008_2_1" dir="s" state="M"/>

    <connection from=":1220002_0" to="-1220000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1220002_0" to="-1220000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1220002_2" to="1220000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1220002_2" to="1220000#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1220004_0" to="1220001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1220004_0" to="1220001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1220004_2" to="-1220001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1220004_2" to="-1220001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1220006_0" to="1220002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1220006_0" to="1220002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1220006_2" to="-1220002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1220006_2" to="-1220002#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1220008_0" to="-1220003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1220008_0" to="-1220003#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1220008_2" to="1220003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1220008_2" to="1220003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_0" to="1220002#0" fromLane="0" toLane="1" via=":cluster_1220000_1220001_16_0" dir="r" state="m"/>
    <connection from=":cluster_1220000_1220001_16" to="1220002#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1220000_1220001_1" to="1220001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_1" to="1220001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_3" to="1220003#0" fromLane="0" toLane="2" via=":cluster_1220000_1220001_17_0" dir="l" state="m"/>
    <connection from=":cluster_1220000_1220001_17" to="1220003#0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1220000_1220001_4" to="1220000#1" fromLane="0" toLane="1" via=":cluster_1220000_1220001_18_0" dir="r" state="m"/>
    <connection from=":cluster_1220000_1220001_18" to="1220000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1220000_1220001_5" to="1220002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_5" to="1220002#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_7" to="1220001#0" fromLane="0" toLane="2" via=":cluster_1220000_1220001_19_0" dir="l" state="m"/>
    <connection from=":cluster_1220000_1220001_19" to="1220001#0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1220000_1220001_8" to="1220003#0" fromLane="0" toLane="1" via=":cluster_1220000_1220001_20_0" dir="r" state="m"/>
    <connection from=":cluster_1220000_1220001_20" to="1220003#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1220000_1220001_9" to="1220000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_9" to="1220000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_11" to="1220002#0" fromLane="0" toLane="2" via=":cluster_1220000_1220001_21_0" dir="l" state="m"/>
    <connection from=":cluster_1220000_1220001_21" to="1220002#0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1220000_1220001_12" to="1220001#0" fromLane="0" toLane="1" via=":cluster_1220000_1220001_22_0" dir="r" state="m"/>
    <connection from=":cluster_1220000_1220001_22" to="1220001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1220000_1220001_13" to="1220003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_13" to="1220003#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_15" to="1220000#1" fromLane="0" toLane="2" via=":cluster_1220000_1220001_23_0" dir="l" state="m"/>
    <connection from=":cluster_1220000_1220001_23" to="1220000#1" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":1220002_c0" to=":1220002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220002_c1" to=":1220002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220002_w0" to=":1220002_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1220002_w0" to="-1220000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220000#2" to=":1220002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220002_w1" to=":1220002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1220002_w1" to="1220000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220000#1" to=":1220002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220003_w0" to="-1220000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220000#2" to=":1220003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220004_c0" to=":1220004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220004_c1" to=":1220004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220004_w0" to=":1220004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1220004_w0" to="1220001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220001#0" to=":1220004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220004_w1" to=":1220004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1220004_w1" to="-1220001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220001#1" to=":1220004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220005_w0" to="-1220001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220001#1" to=":1220005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220006_c0" to=":1220006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220006_c1" to=":1220006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220006_w0" to=":1220006_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1220006_w0" to="1220002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220002#0" to=":1220006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220006_w1" to=":1220006_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1220006_w1" to="-1220002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220002#1" to=":1220006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220007_w0" to="-1220002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220002#1" to=":1220007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220008_c0" to=":1220008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220008_c1" to=":1220008_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220008_w0" to=":1220008_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1220008_w0" to="-1220003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220003#1" to=":1220008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220008_w1" to=":1220008_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1220008_w1" to="1220003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220003#0" to=":1220008_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1220009_w0" to="-1220003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1220003#1" to=":1220009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_c0" to=":cluster_1220000_1220001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_c1" to=":cluster_1220000_1220001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_c2" to=":cluster_1220000_1220001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_c3" to=":cluster_1220000_1220001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_w0" to=":cluster_1220000_1220001_c3" fromLane="0" toLane="0" tl="cluster_1220000_1220001" linkIndex="19" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_w0" to="1220002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220000#1" to=":cluster_1220000_1220001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_w1" to=":cluster_1220000_1220001_c0" fromLane="0" toLane="0" tl="cluster_1220000_1220001" linkIndex="16" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_w1" to="1220000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220003#0" to=":cluster_1220000_1220001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_w2" to=":cluster_1220000_1220001_c1" fromLane="0" toLane="0" tl="cluster_1220000_1220001" linkIndex="17" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_w2" to="1220003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220001#0" to=":cluster_1220000_1220001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_w3" to=":cluster_1220000_1220001_c2" fromLane="0" toLane="0" tl="cluster_1220000_1220001" linkIndex="18" dir="s" state="M"/>
    <connection from=":cluster_1220000_1220001_w3" to="1220001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1220002#0" to=":cluster_1220000_1220001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
