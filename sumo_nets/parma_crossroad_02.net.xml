<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_02, osm/parma.osm cropped to bbox 10.2994250,44.8030920,10.3032300,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602772.44,-4961910.40" convBoundary="0.00,0.00,280.82,279.88" origBoundary="10.299552,44.803182,10.303103,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1170000_0" function="internal">
        <lane id=":1170000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="147.04,144.85 144.80,145.19 143.19,146.31 142.89,146.89"/>
    </edge>
    <edge id=":1170000_1" function="internal">
        <lane id=":1170000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="147.04,144.85 133.64,144.63"/>
        <lane id=":1170000_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="147.09,141.65 133.69,141.43"/>
    </edge>
    <edge id=":1170000_3" function="internal">
        <lane id=":1170000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="3.42" shape="147.09,141.65 143.76,140.88"/>
    </edge>
    <edge id=":1170000_14" function="internal">
        <lane id=":1170000_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="142.89,146.89 142.20,148.20 141.84,150.87"/>
    </edge>
    <edge id=":1170000_15" function="internal">
        <lane id=":1170000_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="13.49" shape="143.76,140.88 143.47,140.81 140.91,138.42 139.42,134.49 138.99,129.01"/>
    </edge>
    <edge id=":1170000_4" function="internal">
        <lane id=":1170000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="9.05" shape="142.19,129.07 142.46,131.74 143.39,133.66 144.97,134.83 147.20,135.25"/>
    </edge>
    <edge id=":1170000_5" function="internal">
        <lane id=":1170000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.81" shape="142.19,129.07 141.84,150.87"/>
    </edge>
    <edge id=":1170000_6" function="internal">
        <lane id=":1170000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="16.91" shape="142.19,129.07 141.58,134.53 139.96,138.41 137.33,140.71 133.69,141.43"/>
    </edge>
    <edge id=":1170000_7" function="internal">
        <lane id=":1170000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="133.79,135.03 136.03,134.69 137.64,133.57 137.94,133.00"/>
    </edge>
    <edge id=":1170000_8" function="internal">
        <lane id=":1170000_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.41" shape="133.79,135.03 147.20,135.25"/>
        <lane id=":1170000_8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.41" shape="133.74,138.23 147.14,138.45"/>
    </edge>
    <edge id=":1170000_10" function="internal">
        <lane id=":1170000_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="3.43" shape="133.74,138.23 137.08,139.01"/>
    </edge>
    <edge id=":1170000_16" function="internal">
        <lane id=":1170000_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="137.94,133.00 138.63,131.68 138.99,129.01"/>
    </edge>
    <edge id=":1170000_17" function="internal">
        <lane id=":1170000_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="13.49" shape="137.08,139.01 137.36,139.07 139.92,141.46 141.41,145.39 141.84,150.87"/>
    </edge>
    <edge id=":1170000_11" function="internal">
        <lane id=":1170000_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.05" shape="138.64,150.82 138.37,148.14 137.44,146.22 135.86,145.05 133.64,144.63"/>
    </edge>
    <edge id=":1170000_12" function="internal">
        <lane id=":1170000_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.81" shape="138.64,150.82 138.99,129.01"/>
    </edge>
    <edge id=":1170000_13" function="internal">
        <lane id=":1170000_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="16.92" shape="138.64,150.82 139.25,145.36 140.87,141.48 143.50,139.17 147.14,138.45"/>
    </edge>
    <edge id=":1170000_c0" function="crossing" crossingEdges="1170000#0 -1170000#0">
        <lane id=":1170000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="145.22,133.62 145.01,146.42" outlineShape="147.22,133.65 147.01,146.45 147.01,146.55 145.94,146.56 145.06,146.92 144.37,147.53 143.87,148.40 143.81,148.61 143.01,146.38 143.22,133.59 144.09,131.38 144.14,131.60 144.61,132.48 145.28,133.12 146.15,133.51"/>
    </edge>
    <edge id=":1170000_c1" function="crossing" crossingEdges="1170003#0 -1170003#0">
        <lane id=":1170000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.36,130.99 143.76,131.09" outlineShape="137.39,128.99 143.79,129.09 143.89,129.10 143.79,129.09 143.86,130.47 144.14,131.60 144.61,132.48 145.28,133.12 135.77,132.96 136.46,132.35 136.96,131.48 137.27,130.36"/>
    </edge>
    <edge id=":1170000_c2" function="crossing" crossingEdges="1170001#0 -1170001#0">
        <lane id=":1170000_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="135.61,146.26 135.82,133.47" outlineShape="133.61,146.23 133.82,133.43 133.82,133.33 133.82,133.43 134.89,133.33 135.77,132.96 136.46,132.35 136.96,131.48 137.02,131.27 137.82,133.50 137.61,146.30 136.74,148.50 136.69,148.29 136.22,147.40 135.55,146.76 134.68,146.37"/>
    </edge>
    <edge id=":1170000_c3" function="crossing" crossingEdges="1170002#0 -1170002#0">
        <lane id=":1170000_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.47,148.90 137.07,148.80" outlineShape="143.44,150.90 137.04,150.80 136.97,149.42 136.69,148.29 136.22,147.40 135.56,146.77 145.06,146.92 144.37,147.53 143.87,148.40 143.56,149.52"/>
    </edge>
    <edge id=":1170000_w0" function="walkingarea">
        <lane id=":1170000_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="143.44,150.89 145.44,150.93 146.96,149.45 147.01,146.45 145.94,146.56 145.06,146.92 144.37,147.53 143.87,148.40 143.56,149.52"/>
    </edge>
    <edge id=":1170000_w1" function="walkingarea">
        <lane id=":1170000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="147.22,133.65 147.27,130.65 145.79,129.13 143.79,129.09 143.86,130.47 144.14,131.60 144.61,132.48 145.28,133.12 146.15,133.51"/>
    </edge>
    <edge id=":1170000_w2" function="walkingarea">
        <lane id=":1170000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="137.39,128.99 135.39,128.95 133.86,130.43 133.82,133.43 134.89,133.33 135.77,132.96 136.46,132.35 136.96,131.48 137.27,130.36"/>
    </edge>
    <edge id=":1170000_w3" function="walkingarea">
        <lane id=":1170000_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="133.61,146.23 133.57,149.23 135.04,150.77 137.04,150.80 136.97,149.42 136.69,148.29 136.22,147.40 135.55,146.76 134.68,146.37"/>
    </edge>
    <edge id=":1170001_0" function="internal">
        <lane id=":1170001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="156.38,145.00 152.38,144.94"/>
        <lane id=":1170001_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="156.43,141.80 152.43,141.74"/>
    </edge>
    <edge id=":1170001_2" function="internal">
        <lane id=":1170001_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="152.54,135.34 156.54,135.40"/>
        <lane id=":1170001_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="152.49,138.54 156.49,138.60"/>
    </edge>
    <edge id=":1170001_c0" function="crossing" crossingEdges="1170000#1 -1170000#1">
        <lane id=":1170001_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="154.56,133.77 154.36,146.57" outlineShape="156.56,133.80 156.36,146.60 152.36,146.54 152.31,149.54 156.31,149.60 156.36,146.60 152.36,146.54 152.56,133.74 156.56,133.80 156.61,130.80 152.61,130.74 152.57,133.74"/>
    </edge>
    <edge id=":1170001_c1" function="crossing" crossingEdges="-1170000#0 1170000#0">
        <lane id=":1170001_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="154.36,146.57 154.56,133.77" outlineShape="152.36,146.54 152.57,133.74 156.59,131.80 156.61,130.80 152.61,130.74 152.57,133.74 156.56,133.80 152.56,133.74 156.56,133.80 156.35,146.60 152.36,146.54 152.31,149.54 156.31,149.60 156.36,146.60"/>
    </edge>
    <edge id=":1170001_w0" function="walkingarea">
        <lane id=":1170001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.35,146.60 152.36,146.54 152.31,149.54 156.31,149.60 156.36,146.60 152.36,146.54"/>
    </edge>
    <edge id=":1170001_w1" function="walkingarea">
        <lane id=":1170001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="152.56,133.74 156.56,133.80 156.61,130.80 152.61,130.74 152.57,133.74 156.56,133.80"/>
    </edge>
    <edge id=":1170002_0" function="internal">
        <lane id=":1170002_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="251.89,146.53 247.89,146.47"/>
        <lane id=":1170002_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="251.94,143.33 247.94,143.27"/>
    </edge>
    <edge id=":1170002_2" function="internal">
        <lane id=":1170002_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="248.05,136.87 252.05,136.93"/>
        <lane id=":1170002_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="248.00,140.07 252.00,140.13"/>
    </edge>
    <edge id=":1170002_c0" function="crossing" crossingEdges="1170000#2 -1170000#2">
        <lane id=":1170002_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="250.07,135.30 249.87,148.10" outlineShape="252.07,135.33 251.87,148.13 247.87,148.07 247.82,151.07 251.82,151.13 251.87,148.23 247.87,148.07 248.07,135.27 248.10,133.27 248.07,135.27"/>
    </edge>
    <edge id=":1170002_c1" function="crossing" crossingEdges="-1170000#1 1170000#1">
        <lane id=":1170002_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="249.87,148.10 250.07,135.30" outlineShape="247.87,148.07 248.07,135.27 252.07,135.23 252.12,132.33 248.12,132.27 248.07,135.27 252.07,135.33 248.07,135.27 252.07,135.33 251.87,148.13 247.87,148.17 247.82,151.07 251.82,151.13 251.87,148.13"/>
    </edge>
    <edge id=":1170002_w0" function="walkingarea">
        <lane id=":1170002_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="251.87,148.13 247.87,148.07 247.82,151.07 251.82,151.13 251.87,148.13 247.87,148.07"/>
    </edge>
    <edge id=":1170002_w1" function="walkingarea">
        <lane id=":1170002_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="248.07,135.27 252.07,135.33 252.12,132.33 248.12,132.27 248.07,135.27 252.07,135.33"/>
    </edge>
    <edge id=":1170003_w0" function="walkingarea">
        <lane id=":1170003_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.72,148.59 280.67,151.59 280.97,132.79 280.92,135.79"/>
    </edge>
    <edge id=":1170004_0" function="internal">
        <lane id=":1170004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="110.94,144.27 106.94,144.21"/>
        <lane id=":1170004_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="110.99,141.07 106.99,141.01"/>
    </edge>
    <edge id=":1170004_2" function="internal">
        <lane id=":1170004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="107.10,134.61 111.10,134.67"/>
        <lane id=":1170004_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="107.05,137.81 111.05,137.87"/>
    </edge>
    <edge id=":1170004_c0" function="crossing" crossingEdges="-1170001#0 1170001#0">
        <lane id=":1170004_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="109.12,133.04 108.92,145.84" outlineShape="111.12,133.07 110.92,145.87 106.92,145.81 106.87,148.81 110.87,148.87 110.92,145.97 106.92,145.81 107.12,133.01 107.12,132.91"/>
    </edge>
    <edge id=":1170004_c1" function="crossing" crossingEdges="1170001#1 -1170001#1">
        <lane id=":1170004_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="108.92,145.84 109.12,133.04" outlineShape="106.92,145.81 107.12,133.01 111.12,133.07 107.12,133.01 111.12,133.07 110.92,145.87 106.92,145.81 106.87,148.81 110.87,148.87 110.92,145.87"/>
    </edge>
    <edge id=":1170004_w0" function="walkingarea">
        <lane id=":1170004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="110.92,145.87 106.92,145.81 106.87,148.81 110.87,148.87 110.92,145.87 106.92,145.81"/>
    </edge>
    <edge id=":1170004_w1" function="walkingarea">
        <lane id=":1170004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="107.12,133.01 111.12,133.07 111.17,130.07 107.17,130.01 107.12,133.01 111.12,133.07"/>
    </edge>
    <edge id=":1170005_w0" function="walkingarea">
        <lane id=":1170005_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,131.30 0.15,128.30 -0.15,147.10 -0.10,144.10"/>
    </edge>
    <edge id=":1170007_0" function="internal">
        <lane id=":1170007_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="141.44,175.42 141.38,179.42"/>
    </edge>
    <edge id=":1170007_1" function="internal">
        <lane id=":1170007_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="138.18,179.36 138.24,175.36"/>
    </edge>
    <edge id=":1170007_c0" function="crossing" crossingEdges="-1170002#0 1170002#0">
        <lane id=":1170007_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="136.61,177.34 143.01,177.44" outlineShape="136.64,175.34 143.04,175.44 144.98,179.47 145.04,175.47 143.04,175.44 142.98,179.44 143.04,175.44 142.98,179.44 136.58,179.34 136.64,175.34 134.64,175.31 134.58,179.31"/>
    </edge>
    <edge id=":1170007_c1" function="crossing" crossingEdges="1170002#1 -1170002#1">
        <lane id=":1170007_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.01,177.44 136.61,177.34" outlineShape="142.98,179.44 136.48,179.34 134.64,175.31 134.58,179.31 136.58,179.34 136.64,175.34 143.04,175.44 142.98,179.44 144.98,179.47 145.04,175.47 143.04,175.44"/>
    </edge>
    <edge id=":1170007_w0" function="walkingarea">
        <lane id=":1170007_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="143.04,175.44 142.98,179.44 144.98,179.47 145.04,175.47 143.04,175.44 142.98,179.44"/>
    </edge>
    <edge id=":1170007_w1" function="walkingarea">
        <lane id=":1170007_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="136.58,179.34 136.64,175.34 134.64,175.31 134.58,179.31 136.58,179.34 136.64,175.34"/>
    </edge>
    <edge id=":1170008_w0" function="walkingarea">
        <lane id=":1170008_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="134.97,279.83 132.97,279.80 143.37,279.96 141.37,279.93"/>
    </edge>
    <edge id=":1170010_0" function="internal">
        <lane id=":1170010_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="143.40,52.85 143.34,56.85"/>
    </edge>
    <edge id=":1170010_1" function="internal">
        <lane id=":1170010_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="140.14,56.79 140.20,52.79"/>
    </edge>
    <edge id=":1170010_c0" function="crossing" crossingEdges="1170003#1 -1170003#1">
        <lane id=":1170010_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.57,54.77 144.97,54.87" outlineShape="138.60,52.77 145.00,52.87 146.94,56.90 147.00,52.90 145.00,52.87 144.94,56.87 145.00,52.87 144.94,56.87 138.54,56.77 138.60,52.77 136.60,52.74 136.54,56.74"/>
    </edge>
    <edge id=":1170010_c1" function="crossing" crossingEdges="-1170003#0 1170003#0">
        <lane id=":1170010_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.97,54.87 138.57,54.77" outlineShape="144.94,56.87 138.54,56.77 136.60,52.74 136.54,56.74 138.44,56.77 138.60,52.77 145.00,52.87 147.00,52.90 145.00,52.87"/>
    </edge>
    <edge id=":1170010_w0" function="walkingarea">
        <lane id=":1170010_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="145.00,52.87 144.94,56.87 146.94,56.90 147.00,52.90 145.00,52.87 144.94,56.87"/>
    </edge>
    <edge id=":1170010_w1" function="walkingarea">
        <lane id=":1170010_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="138.54,56.77 138.60,52.77 136.60,52.74 136.54,56.74 138.54,56.77 138.60,52.77"/>
    </edge>
    <edge id=":1170011_w0" function="walkingarea">
        <lane id=":1170011_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="145.85,0.05 147.85,0.08 137.45,-0.08 139.45,-0.05"/>
    </edge>

    <edge id="-1170000#0" from="1170001" to="1170000" name="Via crossroad 02 1" priority="11" type="highway.secondary">
        <lane id="-1170000#0_0" index="0" allow="pedestrian" speed="13.89" length="5.34" width="3.00" shape="152.33,148.04 146.99,147.95"/>
        <lane id="-1170000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.34" shape="152.38,144.94 147.04,144.85"/>
        <lane id="-1170000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.34" shape="152.43,141.74 147.09,141.65"/>
    </edge>
    <edge id="-1170000#1" from="1170002" to="1170001" name="Via crossroad 02 1" priority="11" type="highway.secondary">
        <lane id="-1170000#1_0" index="0" allow="pedestrian" speed="13.89" length="91.52" width="3.00" shape="247.84,149.57 156.33,148.10"/>
        <lane id="-1170000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.52" shape="247.89,146.47 156.38,145.00"/>
        <lane id="-1170000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.52" shape="247.94,143.27 156.43,141.80"/>
    </edge>
    <edge id="-1170000#2" from="1170003" to="1170002" name="Via crossroad 02 1" priority="11" type="highway.secondary">
        <lane id="-1170000#2_0" index="0" allow="pedestrian" speed="13.89" length="28.85" width="3.00" shape="280.69,150.09 251.84,149.63"/>
        <lane id="-1170000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.85" shape="280.74,146.99 251.89,146.53"/>
        <lane id="-1170000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.85" shape="280.79,143.79 251.94,143.33"/>
    </edge>
    <edge id="-1170001#0" from="1170004" to="1170000" name="Via crossroad 02 2" priority="11" type="highway.secondary">
        <lane id="-1170001#0_0" index="0" allow="pedestrian" speed="13.89" length="22.70" width="3.00" shape="111.15,131.57 133.84,131.93"/>
        <lane id="-1170001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.70" shape="111.10,134.67 133.79,135.03"/>
        <lane id="-1170001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.70" shape="111.05,137.87 133.74,138.23"/>
    </edge>
    <edge id="-1170001#1" from="1170005" to="1170004" name="Via crossroad 02 2" priority="11" type="highway.secondary">
        <lane id="-1170001#1_0" index="0" allow="pedestrian" speed="13.89" length="107.03" width="3.00" shape="0.13,129.80 107.15,131.51"/>
        <lane id="-1170001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="107.03" shape="0.08,132.90 107.10,134.61"/>
        <lane id="-1170001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="107.03" shape="0.03,136.10 107.05,137.81"/>
    </edge>
    <edge id="-1170002#0" from="1170007" to="1170000" name="Via crossroad 02 3" priority="3" type="highway.residential" shape="139.81,177.39 140.32,145.94 140.41,139.94">
        <lane id="-1170002#0_0" index="0" allow="pedestrian" speed="8.33" length="24.54" width="2.00" shape="135.64,175.32 136.04,150.78"/>
        <lane id="-1170002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.54" shape="138.24,175.36 138.64,150.82"/>
    </edge>
    <edge id="-1170002#1" from="1170008" to="1170007" name="Via crossroad 02 3" priority="3" type="highway.residential">
        <lane id="-1170002#1_0" index="0" allow="pedestrian" speed="8.33" length="100.50" width="2.00" shape="133.97,279.81 135.58,179.32"/>
        <lane id="-1170002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="100.50" shape="136.57,279.85 138.18,179.36"/>
    </edge>
    <edge id="-1170003#0" from="1170010" to="1170000" name="Via crossroad 02 4" priority="3" type="highway.residential" shape="141.77,54.82 140.51,133.94 140.41,139.94">
        <lane id="-1170003#0_0" index="0" allow="pedestrian" speed="8.33" length="72.23" width="2.00" shape="145.94,56.89 144.79,129.11"/>
        <lane id="-1170003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.23" shape="143.34,56.85 142.19,129.07"/>
    </edge>
    <edge id="-1170003#1" from="1170011" to="1170010" name="Via crossroad 02 4" priority="3" type="highway.residential">
        <lane id="-1170003#1_0" index="0" allow="pedestrian" speed="8.33" length="52.83" width="2.00" shape="146.85,0.07 146.00,52.89"/>
        <lane id="-1170003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="52.83" shape="144.25,0.03 143.40,52.85"/>
    </edge>
    <edge id="1170000#0" from="1170000" to="1170001" name="Via crossroad 02 1" priority="11" type="highway.secondary">
        <lane id="1170000#0_0" index="0" allow="pedestrian" speed="13.89" length="5.34" width="3.00" shape="147.25,132.15 152.59,132.24"/>
        <lane id="1170000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.34" shape="147.20,135.25 152.54,135.34"/>
        <lane id="1170000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.34" shape="147.14,138.45 152.49,138.54"/>
    </edge>
    <edge id="1170000#1" from="1170001" to="1170002" name="Via crossroad 02 1" priority="11" type="highway.secondary">
        <lane id="1170000#1_0" index="0" allow="pedestrian" speed="13.89" length="91.52" width="3.00" shape="156.59,132.30 248.10,133.77"/>
        <lane id="1170000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.52" shape="156.54,135.40 248.05,136.87"/>
        <lane id="1170000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.52" shape="156.49,138.60 248.00,140.07"/>
    </edge>
    <edge id="1170000#2" from="1170002" to="1170003" name="Via crossroad 02 1" priority="11" type="highway.secondary">
        <lane id="1170000#2_0" index="0" allow="pedestrian" speed="13.89" length="28.85" width="3.00" shape="252.10,133.83 280.95,134.29"/>
        <lane id="1170000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.85" shape="252.05,136.93 280.90,137.39"/>
        <lane id="1170000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.85" shape="252.00,140.13 280.85,140.59"/>
    </edge>
    <edge id="1170001#0" from="1170000" to="1170004" name="Via crossroad 02 2" priority="11" type="highway.secondary">
        <lane id="1170001#0_0" index="0" allow="pedestrian" speed="13.89" length="22.70" width="3.00" shape="133.59,147.73 110.89,147.37"/>
        <lane id="1170001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.70" shape="133.64,144.63 110.94,144.27"/>
        <lane id="1170001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.70" shape="133.69,141.43 110.99,141.07"/>
    </edge>
    <edge id="1170001#1" from="1170004" to="1170005" name="Via crossroad 02 2" priority="11" type="highway.secondary">
        <lane id="1170001#1_0" index="0" allow="pedestrian" speed="13.89" length="107.03" width="3.00" shape="106.89,147.31 -0.13,145.60"/>
        <lane id="1170001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="107.03" shape="106.94,144.21 -0.08,142.50"/>
        <lane id="1170001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="107.03" shape="106.99,141.01 -0.03,139.30"/>
    </edge>
    <edge id="1170002#0" from="1170000" to="1170007" name="Via crossroad 02 3" priority="3" type="highway.residential" shape="140.41,139.94 140.32,145.94 139.81,177.39">
        <lane id="1170002#0_0" index="0" allow="pedestrian" speed="8.33" length="24.55" width="2.00" shape="144.44,150.91 144.04,175.46"/>
        <lane id="1170002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.55" shape="141.84,150.87 141.44,175.42"/>
    </edge>
    <edge id="1170002#1" from="1170007" to="1170008" name="Via crossroad 02 3" priority="3" type="highway.residential">
        <lane id="1170002#1_0" index="0" allow="pedestrian" speed="8.33" length="100.50" width="2.00" shape="143.98,179.46 142.37,279.95"/>
        <lane id="1170002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="100.50" shape="141.38,179.42 139.77,279.91"/>
    </edge>
    <edge id="1170003#0" from="1170000" to="1170010" name="Via crossroad 02 4" priority="3" type="highway.residential" shape="140.41,139.94 140.51,133.94 141.77,54.82">
        <lane id="1170003#0_0" index="0" allow="pedestrian" speed="8.33" length="72.23" width="2.00" shape="136.39,128.97 137.54,56.75"/>
        <lane id="1170003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.23" shape="138.99,129.01 140.14,56.79"/>
    </edge>
    <edge id="1170003#1" from="1170010" to="1170011" name="Via crossroad 02 4" priority="3" type="highway.residential">
        <lane id="1170003#1_0" index="0" allow="pedestrian" speed="8.33" length="52.83" width="2.00" shape="137.60,52.75 138.45,-0.07"/>
        <lane id="1170003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="52.83" shape="140.20,52.79 141.05,-0.03"/>
    </edge>

    <junction id="1170000" type="priority" x="140.41" y="139.94" incLanes="-1170000#0_0 -1170000#0_1 -1170000#0_2 -1170003#0_0 -1170003#0_1 -1170001#0_0 -1170001#0_1 -1170001#0_2 -1170002#0_0 -1170002#0_1 :1170000_w1_0 :1170000_w2_0 :1170000_w3_0 :1170000_w0_0" intLanes=":1170000_14_0 :1170000_1_0 :1170000_1_1 :1170000_15_0 :1170000_4_0 :1170000_5_0 :1170000_6_0 :1170000_16_0 :1170000_8_0 :1170000_8_1 :1170000_17_0 :1170000_11_0 :1170000_12_0 :1170000_13_0 :1170000_c0_0 :1170000_c1_0 :1170000_c2_0 :1170000_c3_0" shape="146.96,149.45 147.27,130.65 146.44,130.47 146.15,130.26 145.94,129.96 145.82,129.59 145.79,129.13 135.39,128.95 135.21,129.79 135.00,130.08 134.70,130.28 134.32,130.40 133.86,130.43 133.57,149.23 134.40,149.41 134.68,149.63 134.89,149.93 135.01,150.31 135.04,150.77 145.44,150.92 145.62,150.09 145.83,149.81 146.13,149.60 146.51,149.48">
        <request index="0"  response="100000000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="000000000000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="000000000000000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001000001110000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="000100001100000000" foes="001100001100000000" cont="0"/>
        <request index="5"  response="000000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="010001011100001110" foes="011001011100001110" cont="0"/>
        <request index="7"  response="001000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="000000000000000000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="000000000000000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="100000000000000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="010000000000000110" foes="110000000000000110" cont="0"/>
        <request index="12" response="000000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="000100011100101110" foes="100100011100101110" cont="0"/>
        <request index="14" response="000000001100001111" foes="000010001100011111" cont="0"/>
        <request index="15" response="000001000001110000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000011110000110" foes="000000111111000110" cont="0"/>
        <request index="17" response="000011100000100000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="1170001" type="priority" x="154.46" y="140.17" incLanes="-1170000#1_0 -1170000#1_1 -1170000#1_2 1170000#0_0 1170000#0_1 1170000#0_2 :1170001_w1_0 :1170001_w0_0" intLanes=":1170001_0_0 :1170001_0_1 :1170001_2_0 :1170001_2_1 :1170001_c0_0 :1170001_c1_0" shape="156.31,149.60 156.61,130.80 152.61,130.74 152.31,149.54">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1170002" type="priority" x="249.97" y="141.70" incLanes="-1170000#2_0 -1170000#2_1 -1170000#2_2 1170000#1_0 1170000#1_1 1170000#1_2 :1170002_w1_0 :1170002_w0_0" intLanes=":1170002_0_0 :1170002_0_1 :1170002_2_0 :1170002_2_1 :1170002_c0_0 :1170002_c1_0" shape="251.82,151.13 252.12,132.33 248.12,132.27 247.82,151.07">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1170003" type="dead_end" x="280.82" y="142.19" incLanes="1170000#2_0 1170000#2_1 1170000#2_2" intLanes="" shape="280.82,142.19 280.97,132.79 280.82,142.19"/>
    <junction id="1170004" type="priority" x="109.02" y="139.44" incLanes="1170001#0_0 1170001#0_1 1170001#0_2 -1170001#1_0 -1170001#1_1 -1170001#1_2 :1170004_w1_0 :1170004_w0_0" intLanes=":1170004_0_0 :1170004_0_1 :1170004_2_0 :1170004_2_1 :1170004_c0_0 :1170004_c1_0" shape="110.87,148.87 111.17,130.07 107.17,130.01 106.87,148.81">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1170005" type="dead_end" x="0.00" y="137.70" incLanes="1170001#1_0 1170001#1_1 1170001#1_2" intLanes="" shape="-0.00,137.70 -0.15,147.10 -0.00,137.70"/>
    <junction id="1170007" type="priority" x="139.81" y="177.39" incLanes="1170002#0_0 1170002#0_1 -1170002#1_0 -1170002#1_1 :1170007_w1_0 :1170007_w0_0" intLanes=":1170007_0_0 :1170007_1_0 :1170007_c0_0 :1170007_c1_0" shape="145.04,175.47 134.64,175.31 134.58,179.31 144.98,179.47">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1170008" type="dead_end" x="138.17" y="279.88" incLanes="1170002#1_0 1170002#1_1" intLanes="" shape="138.17,279.88 143.37,279.96 138.17,279.88"/>
    <junction id="1170010" type="priority" x="141.77" y="54.82" incLanes="-1170003#1_0 -1170003#1_1 1170003#0_0 1170003#0_1 :1170010_w1_0 :1170010_w0_0" intLanes=":1170010_0_0 :1170010_1_0 :1170010_c0_0 :1170010_c1_0" shape="147.00,52.90 136.60,52.74 136.54,56.74 146.94,56.90">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1170011" type="dead_end" x="142.65" y="0.00" incLanes="1170003#1_0 1170003#1_1" intLanes="" shape="142.65,0.00 137.45,-0.08 142.65,0.00"/>

    <junction id=":1170000_14_0" type="internal" x="142.89" y="146.89" incLanes=":1170000_0_0" intLanes=":1170000_5_0 :1170000_10_0 :1170000_c0_0 :1170000_c3_0"/>
    <junction id=":1170000_15_0" type="internal" x="143.76" y="140.88" incLanes=":1170000_3_0 -1170001#0_1 -1170001#0_2" intLanes=":1170000_5_0 :1170000_6_0 :1170000_7_0 :1170000_8_0 :1170000_8_1 :1170000_12_0 :1170000_13_0 :1170000_c0_0 :1170000_c1_0"/>
    <junction id=":1170000_16_0" type="internal" x="137.94" y="133.00" incLanes=":1170000_7_0" intLanes=":1170000_3_0 :1170000_12_0 :1170000_c1_0 :1170000_c2_0"/>
    <junction id=":1170000_17_0" type="internal" x="137.08" y="139.01" incLanes=":1170000_10_0 -1170000#0_1 -1170000#0_2" intLanes=":1170000_0_0 :1170000_1_0 :1170000_1_1 :1170000_5_0 :1170000_6_0 :1170000_12_0 :1170000_13_0 :1170000_c2_0 :1170000_c3_0"/>

    <connection from="-1170000#0" to="1170002#0" fromLane="1" toLane="1" via=":1170000_0_0" dir="r" state="m"/>
    <connection from="-1170000#0" to="1170001#0" fromLane="1" toLane="1" via=":1170000_1_0" dir="s" state="M"/>
    <connection from="-1170000#0" to="1170001#0" fromLane="2" toLane="2" via=":1170000_1_1" dir="s" state="M"/>
    <connection from="-1170000#0" to="1170003#0" fromLane="2" toLane="1" via=":1170000_3_0" dir="l" state="m"/>
    <connection from="-1170000#1" to="-1170000#0" fromLane="1" toLane="1" via=":1170001_0_0" dir="s" state="M"/>
    <connection from="-1170000#1" to="-1170000#0" fromLane="2" toLane="2" via=":1170001_0_1" dir="s" state="M"/>
    <connection from="-1170000#2" to="-1170000#1" fromLane="1" toLane="1" via=":1170002_0_0" dir="s" state="M"/>
    <connection from="-1170000#2" to="-1170000#1" fromLane="2" toLane="2" via=":1170002_0_1" dir="s" state="M"/>
    <connection from="-1170001#0" to="1170003#0" fromLane="1" toLane="1" via=":1170000_7_0" dir="r" state="m"/>
    <connection from="-1170001#0" to="1170000#0" fromLane="1" toLane="1" via=":1170000_8_0" dir="s" state="M"/>
    <connection from="-1170001#0" to="1170000#0" fromLane="2" toLane="2" via=":1170000_8_1" dir="s" state="M"/>
    <connection from="-1170001#0" to="1170002#0" fromLane="2" toLane="1" via=":1170000_10_0" dir="l" state="m"/>
    <connection from="-1170001#1" to="-1170001#0" fromLane="1" toLane="1" via=":1170004_2_0" dir="s" state="M"/>
    <connection from="-1170001#1" to="-1170001#0" fromLane="2" toLane="2" via=":1170004_2_1" dir="s" state="M"/>
    <connection from="-1170002#0" to="1170001#0" fromLane="1" toLane="1" via=":1170000_11_0" dir="r" state="m"/>
    <connection from="-1170002#0" to="1170003#0" fromLane="1" toLane="1" via=":1170000_12_0" dir="s" state="m"/>
    <connection from="-1170002#0" to="1170000#0" fromLane="1" toLane="2" via=":1170000_13_0" dir="l" state="m"/>
    <connection from="-1170002#1" to="-1170002#0" fromLane="1" toLane="1" via=":1170007_1_0" dir="s" state="M"/>
    <connection from="-1170003#0" to="1170000#0" fromLane="1" toLane="1" via=":1170000_4_0" dir="r" state="m"/>
    <connection from="-1170003#0" to="1170002#0" fromLane="1" toLane="1" via=":1170000_5_0" dir="s" state="m"/>
    <connection from="-1170003#0" to="1170001#0" fromLane="1" toLane="2" via=":1170000_6_0" dir="l" state="m"/>
    <connection from="-1170003#1" to="-1170003#0" fromLane="1" toLane="1" via=":1170010_0_0" dir="s" state="M"/>
    <connection from="1170000#0" to="1170000#1" fromLane="1" toLane="1" via=":1170001_2_0" dir="s" state="M"/>
    <connection from="1170000#0" to="1170000#1" fromLane="2" toLane="2" via=":1170001_2_1" dir="s" state="M"/>
    <connection from="1170000#1" to="1170000#2" fromLane="1" toLane="1" via=":1170002_2_0" dir="s" state="M"/>
    <connection from="1170000#1" to="1170000#2" fromLane="2" toLane="2" via=":1170002_2_1" dir="s" state="M"/>
    <connection from="1170001#0" to="1170001#1" fromLane="1" toLane="1" via=":1170004_0_0" dir="s" state="M"/>
    <connection from="1170001#0" to="1170001#1" fromLane="2" toLane="2" via=":1170004_0_1" dir="s" state="M"/>
    <connection from="1170002#0" to="1170002#1" fromLane="1" toLane="1" via=":1170007_0_0" dir="s" state="M"/>
    <connection from="1170003#0" to="1170003#1" fromLane="1" toLane="1" via=":1170010_1_0" dir="s" state="M"/>

    <connection from=":1170000_0" to="1170002#0" fromLane="0" toLane="1" via=":1170000_14_0" dir="r" state="m"/>
    <connection from=":1170000_14" to="1170002#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1170000_1" to="1170001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170000_1" to="1170001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1170000_3" to="1170003#0" fromLane="0" toLane="1" via=":1170000_15_0" dir="l" state="m"/>
    <connection from=":1170000_15" to="1170003#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1170000_4" to="1170000#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1170000_5" to="1170002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170000_6" to="1170001#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1170000_7" to="1170003#0" fromLane="0" toLane="1" via=":1170000_16_0" dir="r" state="m"/>
    <connection from=":1170000_16" to="1170003#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1170000_8" to="1170000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170000_8" to="1170000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1170000_10" to="1170002#0" fromLane="0" toLane="1" via=":1170000_17_0" dir="l" state="m"/>
    <connection from=":1170000_17" to="1170002#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1170000_11" to="1170001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1170000_12" to="1170003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170000_13" to="1170000#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1170001_0" to="-1170000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170001_0" to="-1170000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1170001_2" to="1170000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170001_2" to="1170000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1170002_0" to="-1170000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170002_0" to="-1170000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1170002_2" to="1170000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170002_2" to="1170000#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1170004_0" to="1170001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170004_0" to="1170001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1170004_2" to="-1170001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170004_2" to="-1170001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1170007_0" to="1170002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170007_1" to="-1170002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170010_0" to="-1170003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1170010_1" to="1170003#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1170000_c0" to=":1170000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170000_c1" to=":1170000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170000_c2" to=":1170000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170000_c3" to=":1170000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170000_w0" to=":1170000_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170000_w0" to="1170002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1170000#0" to=":1170000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170000_w1" to=":1170000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170000_w1" to="1170000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1170003#0" to=":1170000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170000_w2" to=":1170000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170000_w2" to="1170003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1170001#0" to=":1170000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170000_w3" to=":1170000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170000_w3" to="1170001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1170002#0" to=":1170000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170001_c0" to=":1170001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170001_c1" to=":1170001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170001_w0" to=":1170001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170001_w0" to="-1170000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1170000#1" to=":1170001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170001_w1" to=":1170001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170001_w1" to="1170000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1170000#0" to=":1170001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170002_c0" to=":1170002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170002_c1" to=":1170002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170002_w0" to=":1170002_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170002_w0" to="-1170000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1170000#2" to=":1170002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170002_w1" to=":1170002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170002_w1" to="1170000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1170000#1" to=":1170002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170003_w0" to="-1170000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1170000#2" to=":1170003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170004_c0" to=":1170004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170004_c1" to=":1170004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170004_w0" to=":1170004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170004_w0" to="1170001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1170001#0" to=":1170004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170004_w1" to=":1170004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170004_w1" to="-1170001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1170001#1" to=":1170004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170005_w0" to="-1170001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1170001#1" to=":1170005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170007_c0" to=":1170007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170007_c1" to=":1170007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170007_w0" to=":1170007_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170007_w0" to="1170002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1170002#0" to=":1170007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170007_w1" to=":1170007_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170007_w1" to="-1170002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1170002#1" to=":1170007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170008_w0" to="-1170002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1170002#1" to=":1170008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170010_c0" to=":1170010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170010_c1" to=":1170010_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170010_w0" to=":1170010_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170010_w0" to="-1170003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1170003#1" to=":1170010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170010_w1" to=":1170010_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1170010_w1" to="1170003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1170003#0" to=":1170010_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1170011_w0" to="-1170003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1170003#1" to=":1170011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
