<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_03, osm/parma.osm cropped to bbox 10.3100790,44.7993120,10.3138840,44.8020120, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603622.18,-4961503.95" convBoundary="0.00,0.00,280.45,279.88" origBoundary="10.310206,44.799402,10.313757,44.801922" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1270000_0" function="internal">
        <lane id=":1270000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.15" length="6.89" shape="160.15,142.04 159.19,142.79 158.00,144.50 156.91,146.39 156.23,147.63"/>
    </edge>
    <edge id=":1270000_1" function="internal">
        <lane id=":1270000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.16" length="6.90" shape="156.47,133.14 157.11,134.40 158.14,136.32 159.27,138.07 160.21,138.85"/>
    </edge>
    <edge id=":1270000_2" function="internal">
        <lane id=":1270000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.84" length="15.14" shape="156.47,133.14 157.89,136.78 158.33,140.41 157.77,144.03 156.23,147.63"/>
    </edge>
    <edge id=":1270000_c0" function="crossing" crossingEdges="1270001#0 -1270001#0">
        <lane id=":1270000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="158.23,137.21 158.13,143.61" outlineShape="160.23,137.25 160.13,143.64 160.13,143.74 160.13,143.64 159.63,143.93 159.14,144.68 158.69,145.70 158.40,146.45 156.13,143.58 156.23,137.18 158.59,134.38 158.86,135.15 159.28,136.18 159.74,136.94"/>
    </edge>
    <edge id=":1270000_w0" function="walkingarea">
        <lane id=":1270000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="160.08,146.64 160.13,143.64 159.63,143.93 159.14,144.68 158.69,145.70 158.27,146.79 157.91,147.76"/>
    </edge>
    <edge id=":1270000_w1" function="walkingarea">
        <lane id=":1270000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="160.23,137.25 160.28,134.25 158.15,133.06 158.48,134.04 158.86,135.15 159.28,136.18 159.74,136.94"/>
    </edge>
    <edge id=":1270005_0" function="internal">
        <lane id=":1270005_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.14" length="6.90" shape="145.63,157.02 144.32,157.55 142.33,158.42 140.48,159.40 139.64,160.27"/>
    </edge>
    <edge id=":1270005_1" function="internal">
        <lane id=":1270005_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.89" length="15.14" shape="145.63,157.02 141.87,158.13 138.22,158.26 134.66,157.42 131.20,155.60"/>
    </edge>
    <edge id=":1270005_2" function="internal">
        <lane id=":1270005_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.15" length="6.89" shape="136.45,159.96 135.79,158.94 134.17,157.62 132.39,156.38 131.20,155.60"/>
    </edge>
    <edge id=":1270005_c0" function="crossing" crossingEdges="1270002#0 -1270002#0">
        <lane id=":1270005_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="141.42,158.44 135.06,157.81" outlineShape="141.23,160.43 134.86,159.80 134.76,159.79 134.86,159.80 134.61,159.28 133.91,158.74 132.93,158.20 132.20,157.85 135.25,155.82 141.62,156.45 144.22,159.04 143.43,159.24 142.37,159.57 141.57,159.97"/>
    </edge>
    <edge id=":1270005_w0" function="walkingarea">
        <lane id=":1270005_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="131.87,159.51 134.86,159.80 134.61,159.28 133.91,158.74 132.93,158.20 131.88,157.70 130.94,157.26"/>
    </edge>
    <edge id=":1270005_w1" function="walkingarea">
        <lane id=":1270005_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="141.23,160.43 144.21,160.72 145.57,158.71 144.56,158.95 143.43,159.24 142.37,159.57 141.57,159.97"/>
    </edge>
    <edge id=":1270010_0" function="internal">
        <lane id=":1270010_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.15" length="6.89" shape="120.50,134.93 121.58,134.35 123.03,132.86 124.41,131.18 125.29,130.07"/>
    </edge>
    <edge id=":1270010_1" function="internal">
        <lane id=":1270010_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.15" length="6.90" shape="122.68,144.32 122.25,142.97 121.55,140.91 120.73,138.99 119.92,138.07"/>
    </edge>
    <edge id=":1270010_2" function="internal">
        <lane id=":1270010_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.85" length="15.13" shape="122.68,144.32 121.88,140.48 122.05,136.83 123.18,133.36 125.29,130.07"/>
    </edge>
    <edge id=":1270010_c0" function="crossing" crossingEdges="1270003#0 -1270003#0">
        <lane id=":1270010_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="121.60,140.01 122.76,133.72" outlineShape="119.63,139.65 120.80,133.35 120.81,133.26 120.80,133.35 121.33,133.15 121.93,132.49 122.55,131.57 122.96,130.87 124.73,134.08 123.57,140.37 120.78,142.75 120.65,141.94 120.40,140.86 120.07,140.03"/>
    </edge>
    <edge id=":1270010_w0" function="walkingarea">
        <lane id=":1270010_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="121.34,130.40 120.80,133.35 121.33,133.15 121.93,132.49 122.55,131.57 123.14,130.56 123.65,129.66"/>
    </edge>
    <edge id=":1270010_w1" function="walkingarea">
        <lane id=":1270010_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="119.63,139.65 119.09,142.60 121.00,144.11 120.84,143.09 120.65,141.94 120.40,140.86 120.07,140.03"/>
    </edge>
    <edge id=":1270014_0" function="internal">
        <lane id=":1270014_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.14" length="6.89" shape="140.29,119.97 141.11,120.87 142.92,121.91 144.88,122.83 146.18,123.40"/>
    </edge>
    <edge id=":1270014_1" function="internal">
        <lane id=":1270014_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.14" length="6.89" shape="131.71,124.37 132.92,123.63 134.74,122.45 136.40,121.19 137.09,120.19"/>
    </edge>
    <edge id=":1270014_2" function="internal">
        <lane id=":1270014_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.90" length="15.14" shape="131.71,124.37 135.24,122.66 138.82,121.93 142.47,122.18 146.18,123.40"/>
    </edge>
    <edge id=":1270014_c0" function="crossing" crossingEdges="1270004#0 -1270004#0">
        <lane id=":1270014_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.63,122.29 142.02,121.86" outlineShape="135.50,120.29 141.88,119.87 141.98,119.86 141.88,119.87 142.21,120.34 143.00,120.76 144.05,121.13 144.82,121.35 142.15,123.86 135.76,124.29 132.78,122.15 133.52,121.83 134.51,121.33 135.24,120.81"/>
    </edge>
    <edge id=":1270014_w0" function="walkingarea">
        <lane id=":1270014_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="144.88,119.67 141.88,119.87 142.21,120.34 143.00,120.76 144.05,121.13 145.17,121.45 146.17,121.72"/>
    </edge>
    <edge id=":1270014_w1" function="walkingarea">
        <lane id=":1270014_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="135.50,120.29 132.50,120.49 131.50,122.70 132.45,122.30 133.52,121.83 134.51,121.33 135.24,120.81"/>
    </edge>
    <edge id=":1270020_0" function="internal">
        <lane id=":1270020_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="174.10,142.27 170.10,142.21"/>
    </edge>
    <edge id=":1270020_1" function="internal">
        <lane id=":1270020_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="170.16,139.01 174.16,139.07"/>
    </edge>
    <edge id=":1270020_c0" function="crossing" crossingEdges="1270001#1 -1270001#1">
        <lane id=":1270020_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="172.18,137.44 172.08,143.84" outlineShape="174.18,137.47 174.08,143.87 170.08,143.81 170.03,146.81 174.03,146.87 174.08,143.87 170.08,143.81 170.18,137.41 170.21,135.41 170.18,137.41"/>
    </edge>
    <edge id=":1270020_c1" function="crossing" crossingEdges="-1270001#0 1270001#0">
        <lane id=":1270020_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="172.08,143.84 172.18,137.44" outlineShape="170.08,143.81 170.18,137.41 174.21,135.47 174.23,134.47 170.23,134.41 170.18,137.41 174.18,137.47 170.18,137.41 174.18,137.47 174.08,143.87"/>
    </edge>
    <edge id=":1270020_w0" function="walkingarea">
        <lane id=":1270020_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="174.08,143.87 170.08,143.81 170.03,146.81 174.03,146.87 174.08,143.87 170.08,143.81"/>
    </edge>
    <edge id=":1270020_w1" function="walkingarea">
        <lane id=":1270020_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="170.18,137.41 174.18,137.47 174.23,134.47 170.23,134.41 170.18,137.41 174.18,137.47"/>
    </edge>
    <edge id=":1270021_w0" function="walkingarea">
        <lane id=":1270021_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.40,145.59 280.35,148.59 280.55,136.19 280.50,139.19"/>
    </edge>
    <edge id=":1270023_0" function="internal">
        <lane id=":1270023_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="138.66,170.13 138.26,174.11"/>
    </edge>
    <edge id=":1270023_1" function="internal">
        <lane id=":1270023_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="135.08,173.79 135.48,169.81"/>
    </edge>
    <edge id=":1270023_c0" function="crossing" crossingEdges="-1270002#0 1270002#0">
        <lane id=":1270023_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="133.69,171.64 140.05,172.28" outlineShape="133.88,169.65 140.25,170.29 139.86,174.27 142.84,174.56 143.24,170.58 140.35,170.30 139.86,174.27 133.49,173.63 133.88,169.65 130.90,169.36 130.50,173.34 133.49,173.63"/>
    </edge>
    <edge id=":1270023_c1" function="crossing" crossingEdges="1270002#1 -1270002#1">
        <lane id=":1270023_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="140.05,172.28 133.69,171.64" outlineShape="139.86,174.27 133.49,173.63 133.88,169.65 133.49,173.63 133.88,169.65 140.25,170.29"/>
    </edge>
    <edge id=":1270023_w0" function="walkingarea">
        <lane id=":1270023_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="140.25,170.29 139.86,174.27 142.84,174.56 143.24,170.58 140.25,170.29 139.86,174.27"/>
    </edge>
    <edge id=":1270023_w1" function="walkingarea">
        <lane id=":1270023_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="133.49,173.63 133.88,169.65 130.90,169.36 130.50,173.34 133.49,173.63 133.88,169.65"/>
    </edge>
    <edge id=":1270024_0" function="internal">
        <lane id=":1270024_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="133.88,218.20 133.48,222.18"/>
    </edge>
    <edge id=":1270024_1" function="internal">
        <lane id=":1270024_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="130.30,221.86 130.70,217.88"/>
    </edge>
    <edge id=":1270024_c0" function="crossing" crossingEdges="-1270002#1 1270002#1">
        <lane id=":1270024_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="128.91,219.71 135.27,220.35" outlineShape="129.00,217.71 135.47,218.36 135.08,222.34 135.47,218.36 135.08,222.34 128.71,221.70"/>
    </edge>
    <edge id=":1270024_c1" function="crossing" crossingEdges="1270002#2 -1270002#2">
        <lane id=":1270024_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.27,220.35 128.91,219.71" outlineShape="135.08,222.34 128.71,221.70 129.10,217.72 126.12,217.43 125.72,221.41 128.71,221.70 129.10,217.72 135.47,218.36 135.08,222.34 138.06,222.63 138.46,218.65 135.47,218.36"/>
    </edge>
    <edge id=":1270024_w0" function="walkingarea">
        <lane id=":1270024_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="135.47,218.36 135.08,222.34 138.06,222.63 138.46,218.65 135.47,218.36 135.08,222.34"/>
    </edge>
    <edge id=":1270024_w1" function="walkingarea">
        <lane id=":1270024_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="128.71,221.70 129.10,217.72 126.12,217.43 125.72,221.41 128.71,221.70 129.10,217.72"/>
    </edge>
    <edge id=":1270025_w0" function="walkingarea">
        <lane id=":1270025_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="122.96,279.56 119.97,279.27 132.31,280.49 129.32,280.20"/>
    </edge>
    <edge id=":1270027_0" function="internal">
        <lane id=":1270027_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="110.14,136.27 106.20,135.55"/>
    </edge>
    <edge id=":1270027_1" function="internal">
        <lane id=":1270027_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="106.78,132.41 110.72,133.13"/>
    </edge>
    <edge id=":1270027_c0" function="crossing" crossingEdges="-1270003#0 1270003#0">
        <lane id=":1270027_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.04,131.19 107.88,137.49" outlineShape="111.00,131.55 109.85,137.85 105.56,139.09 105.38,140.08 109.31,140.80 109.85,137.85 105.92,137.13 109.85,137.85 105.92,137.13 107.07,130.83 111.00,131.55 111.55,128.60 107.61,127.88 107.07,130.83"/>
    </edge>
    <edge id=":1270027_c1" function="crossing" crossingEdges="1270003#1 -1270003#1">
        <lane id=":1270027_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="107.88,137.49 109.04,131.19" outlineShape="105.92,137.13 107.07,130.83 111.00,131.55 111.55,128.60 107.61,127.88 107.09,130.73 111.00,131.55 109.85,137.85 105.92,137.13 105.38,140.08 109.31,140.80 109.85,137.85"/>
    </edge>
    <edge id=":1270027_w0" function="walkingarea">
        <lane id=":1270027_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="109.85,137.85 105.92,137.13 105.38,140.08 109.31,140.80 109.85,137.85 105.92,137.13"/>
    </edge>
    <edge id=":1270027_w1" function="walkingarea">
        <lane id=":1270027_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="107.07,130.83 111.00,131.55 111.55,128.60 107.61,127.88 107.07,130.83 111.00,131.55"/>
    </edge>
    <edge id=":1270028_w0" function="walkingarea">
        <lane id=":1270028_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.58,111.36 1.12,108.41 -1.12,120.61 -0.58,117.66"/>
    </edge>
    <edge id=":1270030_0" function="internal">
        <lane id=":1270030_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="136.44,110.31 136.17,106.32"/>
    </edge>
    <edge id=":1270030_1" function="internal">
        <lane id=":1270030_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="139.36,106.11 139.63,110.10"/>
    </edge>
    <edge id=":1270030_c0" function="crossing" crossingEdges="-1270004#0 1270004#0">
        <lane id=":1270030_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="141.09,108.00 134.71,108.42" outlineShape="141.23,109.99 134.84,110.42 134.57,106.43 134.84,110.42 134.57,106.43 140.96,106.00 141.23,109.99 144.22,109.79 143.95,105.80 140.96,106.00"/>
    </edge>
    <edge id=":1270030_c1" function="crossing" crossingEdges="1270004#1 -1270004#1">
        <lane id=":1270030_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="134.71,108.42 141.09,108.00" outlineShape="134.57,106.43 140.96,106.00 141.23,109.99 144.22,109.79 143.95,105.80 141.06,105.99 141.23,109.99 134.84,110.42 132.84,110.55 134.84,110.42"/>
    </edge>
    <edge id=":1270030_w0" function="walkingarea">
        <lane id=":1270030_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="134.84,110.42 134.57,106.43 131.58,106.63 131.85,110.62 134.84,110.42 134.57,106.43"/>
    </edge>
    <edge id=":1270030_w1" function="walkingarea">
        <lane id=":1270030_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="140.96,106.00 141.23,109.99 144.22,109.79 143.95,105.80 140.96,106.00 141.23,109.99"/>
    </edge>
    <edge id=":1270031_0" function="internal">
        <lane id=":1270031_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="133.01,59.02 132.74,55.03"/>
    </edge>
    <edge id=":1270031_1" function="internal">
        <lane id=":1270031_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="135.93,54.82 136.20,58.81"/>
    </edge>
    <edge id=":1270031_c0" function="crossing" crossingEdges="-1270004#1 1270004#1">
        <lane id=":1270031_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.66,56.71 131.28,57.13" outlineShape="137.80,58.70 131.41,59.13 129.15,55.27 128.15,55.34 128.42,59.33 131.41,59.13 131.14,55.14 131.41,59.13 131.14,55.14 137.53,54.71"/>
    </edge>
    <edge id=":1270031_c1" function="crossing" crossingEdges="1270004#2 -1270004#2">
        <lane id=":1270031_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="131.28,57.13 137.66,56.71" outlineShape="131.14,55.14 137.53,54.71 137.80,58.70 140.79,58.50 140.52,54.51 137.63,54.70 137.80,58.70 131.41,59.13 131.14,55.14 128.15,55.34 128.42,59.33 131.41,59.13"/>
    </edge>
    <edge id=":1270031_w0" function="walkingarea">
        <lane id=":1270031_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="131.41,59.13 131.14,55.14 128.15,55.34 128.42,59.33 131.41,59.13 131.14,55.14"/>
    </edge>
    <edge id=":1270031_w1" function="walkingarea">
        <lane id=":1270031_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="137.53,54.71 137.80,58.70 140.79,58.50 140.52,54.51 137.53,54.71 137.80,58.70"/>
    </edge>
    <edge id=":1270032_w0" function="walkingarea">
        <lane id=":1270032_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="133.85,-0.21 136.85,-0.41 124.47,0.41 127.47,0.21"/>
    </edge>

    <edge id="-1270001#0" from="1270020" to="1270000" name="Via roundabout 03 2" priority="10" type="highway.tertiary" shape="172.13,140.64 164.10,140.51 158.08,140.41">
        <lane id="-1270001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.95" width="3.00" shape="170.05,145.31 164.02,145.21 160.10,145.14"/>
        <lane id="-1270001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.95" shape="170.10,142.21 164.07,142.11 160.15,142.04"/>
    </edge>
    <edge id="-1270001#1" from="1270021" to="1270020" name="Via roundabout 03 2" priority="10" type="highway.tertiary">
        <lane id="-1270001#1_0" index="0" allow="pedestrian" speed="13.89" length="106.33" width="3.00" shape="280.37,147.09 174.05,145.37"/>
        <lane id="-1270001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="106.33" shape="280.42,143.99 174.10,142.27"/>
    </edge>
    <edge id="-1270002#0" from="1270023" to="1270005" name="Via roundabout 03 3" priority="10" type="highway.tertiary" shape="136.87,171.96 137.66,163.99 138.25,158.02">
        <lane id="-1270002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.90" width="3.00" shape="132.39,169.51 132.98,163.53 133.37,159.65"/>
        <lane id="-1270002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.90" shape="135.48,169.81 136.07,163.83 136.45,159.96"/>
    </edge>
    <edge id="-1270002#1" from="1270024" to="1270023" name="Via roundabout 03 3" priority="10" type="highway.tertiary">
        <lane id="-1270002#1_0" index="0" allow="pedestrian" speed="13.89" length="44.31" width="3.00" shape="127.61,217.57 132.00,173.49"/>
        <lane id="-1270002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.31" shape="130.70,217.88 135.08,173.79"/>
    </edge>
    <edge id="-1270002#2" from="1270025" to="1270024" name="Via roundabout 03 3" priority="10" type="highway.tertiary">
        <lane id="-1270002#2_0" index="0" allow="pedestrian" speed="13.89" length="58.15" width="3.00" shape="121.46,279.42 127.22,221.56"/>
        <lane id="-1270002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.15" shape="124.55,279.72 130.30,221.86"/>
    </edge>
    <edge id="-1270003#0" from="1270027" to="1270010" name="Via roundabout 03 4" priority="10" type="highway.tertiary" shape="108.46,134.34 116.36,135.79 122.27,136.88">
        <lane id="-1270003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.95" width="3.00" shape="111.28,130.08 117.21,131.17 121.07,131.88"/>
        <lane id="-1270003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.95" shape="110.72,133.13 116.65,134.22 120.50,134.93"/>
    </edge>
    <edge id="-1270003#1" from="1270028" to="1270027" name="Via roundabout 03 4" priority="10" type="highway.tertiary">
        <lane id="-1270003#1_0" index="0" allow="pedestrian" speed="13.89" length="108.26" width="3.00" shape="0.85,109.89 107.34,129.36"/>
        <lane id="-1270003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.26" shape="0.29,112.94 106.78,132.41"/>
    </edge>
    <edge id="-1270004#0" from="1270030" to="1270014" name="Via roundabout 03 5" priority="10" type="highway.tertiary" shape="137.90,108.21 138.43,116.18 138.83,122.17">
        <lane id="-1270004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.90" width="3.00" shape="142.72,109.89 143.12,115.87 143.38,119.77"/>
        <lane id="-1270004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.90" shape="139.63,110.10 140.03,116.07 140.29,119.97"/>
    </edge>
    <edge id="-1270004#1" from="1270031" to="1270030" name="Via roundabout 03 5" priority="10" type="highway.tertiary">
        <lane id="-1270004#1_0" index="0" allow="pedestrian" speed="13.89" length="47.40" width="3.00" shape="139.29,58.60 142.46,105.90"/>
        <lane id="-1270004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.40" shape="136.20,58.81 139.36,106.11"/>
    </edge>
    <edge id="-1270004#2" from="1270032" to="1270031" name="Via roundabout 03 5" priority="10" type="highway.tertiary">
        <lane id="-1270004#2_0" index="0" allow="pedestrian" speed="13.89" length="55.05" width="3.00" shape="135.35,-0.31 139.03,54.61"/>
        <lane id="-1270004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.05" shape="132.26,-0.11 135.93,54.82"/>
    </edge>
    <edge id="1270000#0" from="1270000" to="1270005" name="Rotatoria Via roundabout 03 1" priority="10" type="highway.tertiary" spreadType="center" shape="158.08,140.41 157.02,146.24 154.10,151.40 149.66,155.34 144.18,157.63 138.25,158.02">
        <lane id="1270000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.63" shape="156.23,147.63 154.10,151.40 149.66,155.34 145.63,157.02"/>
    </edge>
    <edge id="1270000#1" from="1270005" to="1270010" name="Rotatoria Via roundabout 03 1" priority="10" type="highway.tertiary" spreadType="center" shape="138.25,158.02 132.52,156.49 127.60,153.16 124.02,148.43 122.18,142.80 122.27,136.88">
        <lane id="1270000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.61" shape="131.20,155.60 127.60,153.16 124.02,148.43 122.68,144.32"/>
    </edge>
    <edge id="1270000#2" from="1270010" to="1270014" name="Rotatoria Via roundabout 03 1" priority="10" type="highway.tertiary" spreadType="center" shape="122.27,136.88 124.29,131.30 128.02,126.69 133.05,123.53 138.83,122.17">
        <lane id="1270000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.70" shape="125.29,130.07 128.02,126.69 131.71,124.37"/>
    </edge>
    <edge id="1270000#3" from="1270014" to="1270000" name="Rotatoria Via roundabout 03 1" priority="10" type="highway.tertiary" spreadType="center" shape="138.83,122.17 144.75,122.75 150.15,125.22 154.46,129.30 157.21,134.55 158.08,140.41">
        <lane id="1270000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.63" shape="146.18,123.40 150.15,125.22 154.46,129.30 156.47,133.14"/>
    </edge>
    <edge id="1270001#0" from="1270000" to="1270020" name="Via roundabout 03 2" priority="10" type="highway.tertiary" shape="158.08,140.41 164.10,140.51 172.13,140.64">
        <lane id="1270001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.95" width="3.00" shape="160.26,135.75 164.18,135.81 170.21,135.91"/>
        <lane id="1270001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.95" shape="160.21,138.85 164.13,138.91 170.16,139.01"/>
    </edge>
    <edge id="1270001#1" from="1270020" to="1270021" name="Via roundabout 03 2" priority="10" type="highway.tertiary">
        <lane id="1270001#1_0" index="0" allow="pedestrian" speed="13.89" length="106.33" width="3.00" shape="174.21,135.97 280.53,137.69"/>
        <lane id="1270001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="106.33" shape="174.16,139.07 280.48,140.79"/>
    </edge>
    <edge id="1270002#0" from="1270005" to="1270023" name="Via roundabout 03 3" priority="10" type="highway.tertiary" shape="138.25,158.02 137.66,163.99 136.87,171.96">
        <lane id="1270002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.90" width="3.00" shape="142.72,160.58 142.34,164.45 141.74,170.43"/>
        <lane id="1270002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.90" shape="139.64,160.27 139.25,164.15 138.66,170.13"/>
    </edge>
    <edge id="1270002#1" from="1270023" to="1270024" name="Via roundabout 03 3" priority="10" type="highway.tertiary">
        <lane id="1270002#1_0" index="0" allow="pedestrian" speed="13.89" length="44.31" width="3.00" shape="141.35,174.42 136.96,218.50"/>
        <lane id="1270002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.31" shape="138.26,174.11 133.88,218.20"/>
    </edge>
    <edge id="1270002#2" from="1270024" to="1270025" name="Via roundabout 03 3" priority="10" type="highway.tertiary">
        <lane id="1270002#2_0" index="0" allow="pedestrian" speed="13.89" length="58.15" width="3.00" shape="136.57,222.49 130.82,280.34"/>
        <lane id="1270002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.15" shape="133.48,222.18 127.73,280.04"/>
    </edge>
    <edge id="1270003#0" from="1270010" to="1270027" name="Via roundabout 03 4" priority="10" type="highway.tertiary" shape="122.27,136.88 116.36,135.79 108.46,134.34">
        <lane id="1270003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.95" width="3.00" shape="119.36,141.12 115.51,140.41 109.58,139.32"/>
        <lane id="1270003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.95" shape="119.92,138.07 116.07,137.36 110.14,136.27"/>
    </edge>
    <edge id="1270003#1" from="1270027" to="1270028" name="Via roundabout 03 4" priority="10" type="highway.tertiary">
        <lane id="1270003#1_0" index="0" allow="pedestrian" speed="13.89" length="108.26" width="3.00" shape="105.65,138.60 -0.85,119.13"/>
        <lane id="1270003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.26" shape="106.20,135.55 -0.29,116.08"/>
    </edge>
    <edge id="1270004#0" from="1270014" to="1270030" name="Via roundabout 03 5" priority="10" type="highway.tertiary" shape="138.83,122.17 138.43,116.18 137.90,108.21">
        <lane id="1270004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.90" width="3.00" shape="134.00,120.39 133.74,116.49 133.34,110.52"/>
        <lane id="1270004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.90" shape="137.09,120.19 136.83,116.29 136.44,110.31"/>
    </edge>
    <edge id="1270004#1" from="1270030" to="1270031" name="Via roundabout 03 5" priority="10" type="highway.tertiary">
        <lane id="1270004#1_0" index="0" allow="pedestrian" speed="13.89" length="47.40" width="3.00" shape="133.08,106.53 129.91,59.23"/>
        <lane id="1270004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.40" shape="136.17,106.32 133.01,59.02"/>
    </edge>
    <edge id="1270004#2" from="1270031" to="1270032" name="Via roundabout 03 5" priority="10" type="highway.tertiary">
        <lane id="1270004#2_0" index="0" allow="pedestrian" speed="13.89" length="55.05" width="3.00" shape="129.65,55.24 125.97,0.31"/>
        <lane id="1270004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="55.05" shape="132.74,55.03 129.06,0.11"/>
    </edge>

    <junction id="1270000" type="priority" x="158.08" y="140.41" incLanes="-1270001#0_0 -1270001#0_1 1270000#3_0 :1270000_w1_0" intLanes=":1270000_0_0 :1270000_1_0 :1270000_2_0 :1270000_c0_0" shape="160.08,146.64 160.28,134.25 159.41,134.08 159.03,133.89 158.69,133.63 158.39,133.29 158.14,132.87 154.80,133.40 155.82,135.74 156.41,138.06 156.58,140.39 156.33,142.70 155.67,145.01 154.58,147.31 157.89,147.94 158.47,147.21 158.81,146.96 159.20,146.78 159.62,146.67">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1270005" type="priority" x="138.25" y="158.02" incLanes="1270000#0_0 -1270002#0_0 -1270002#0_1 :1270005_w1_0" intLanes=":1270005_0_0 :1270005_1_0 :1270005_2_0 :1270005_c0_0" shape="145.76,158.70 145.51,155.34 143.09,156.15 140.72,156.55 138.39,156.53 136.10,156.09 133.85,155.24 131.65,153.97 130.75,157.23 131.44,157.86 131.66,158.22 131.81,158.62 131.88,159.05 131.87,159.51 144.21,160.72 144.45,159.86 144.67,159.50 144.96,159.19 145.33,158.92">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1270010" type="priority" x="122.27" y="136.88" incLanes="-1270003#0_0 -1270003#0_1 1270000#1_0 :1270010_w1_0" intLanes=":1270010_0_0 :1270010_1_0 :1270010_2_0 :1270010_c0_0" shape="126.87,130.66 123.70,129.48 123.02,130.11 122.63,130.30 122.23,130.42 121.80,130.45 121.34,130.40 119.09,142.60 119.94,142.90 120.28,143.16 120.57,143.47 120.81,143.86 120.99,144.31 124.36,144.33 123.75,141.86 123.55,139.46 123.76,137.14 124.38,134.90 125.42,132.74">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1270014" type="priority" x="138.83" y="122.17" incLanes="-1270004#0_0 -1270004#0_1 1270000#2_0 :1270014_w1_0" intLanes=":1270014_0_0 :1270014_1_0 :1270014_2_0 :1270014_c0_0" shape="146.00,125.08 146.36,121.73 145.58,121.22 145.29,120.89 145.08,120.53 144.94,120.12 144.88,119.67 132.50,120.49 132.41,121.38 132.25,121.77 132.02,122.12 131.70,122.45 131.31,122.73 132.11,126.01 134.36,124.81 136.64,124.03 138.94,123.67 141.26,123.72 143.62,124.19">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1270020" type="priority" x="172.13" y="140.64" incLanes="-1270001#1_0 -1270001#1_1 1270001#0_0 1270001#0_1 :1270020_w1_0 :1270020_w0_0" intLanes=":1270020_0_0 :1270020_1_0 :1270020_c0_0 :1270020_c1_0" shape="174.03,146.87 174.23,134.47 170.23,134.41 170.03,146.81">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1270021" type="dead_end" x="280.45" y="142.39" incLanes="1270001#1_0 1270001#1_1" intLanes="" shape="280.45,142.39 280.55,136.19 280.45,142.39"/>
    <junction id="1270023" type="priority" x="136.87" y="171.96" incLanes="1270002#0_0 1270002#0_1 -1270002#1_0 -1270002#1_1 :1270023_w1_0 :1270023_w0_0" intLanes=":1270023_0_0 :1270023_1_0 :1270023_c0_0 :1270023_c1_0" shape="143.24,170.58 130.90,169.36 130.50,173.34 142.84,174.56">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1270024" type="priority" x="132.09" y="220.03" incLanes="1270002#1_0 1270002#1_1 -1270002#2_0 -1270002#2_1 :1270024_w1_0 :1270024_w0_0" intLanes=":1270024_0_0 :1270024_1_0 :1270024_c0_0 :1270024_c1_0" shape="138.46,218.65 126.12,217.43 125.72,221.41 138.06,222.63">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1270025" type="dead_end" x="126.14" y="279.88" incLanes="1270002#2_0 1270002#2_1" intLanes="" shape="126.14,279.88 132.31,280.49 126.14,279.88"/>
    <junction id="1270027" type="priority" x="108.46" y="134.34" incLanes="1270003#0_0 1270003#0_1 -1270003#1_0 -1270003#1_1 :1270027_w1_0 :1270027_w0_0" intLanes=":1270027_0_0 :1270027_1_0 :1270027_c0_0 :1270027_c1_0" shape="109.31,140.80 111.55,128.60 107.61,127.88 105.38,140.08">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1270028" type="dead_end" x="0.00" y="114.51" incLanes="1270003#1_0 1270003#1_1" intLanes="" shape="0.00,114.51 -1.12,120.61 0.00,114.51"/>
    <junction id="1270030" type="priority" x="137.90" y="108.21" incLanes="1270004#0_0 1270004#0_1 -1270004#1_0 -1270004#1_1 :1270030_w1_0 :1270030_w0_0" intLanes=":1270030_0_0 :1270030_1_0 :1270030_c0_0 :1270030_c1_0" shape="131.85,110.62 144.22,109.79 143.95,105.80 131.58,106.63">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1270031" type="priority" x="134.47" y="56.92" incLanes="1270004#1_0 1270004#1_1 -1270004#2_0 -1270004#2_1 :1270031_w1_0 :1270031_w0_0" intLanes=":1270031_0_0 :1270031_1_0 :1270031_c0_0 :1270031_c1_0" shape="128.42,59.33 140.79,58.50 140.52,54.51 128.15,55.34">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1270032" type="dead_end" x="130.66" y="0.00" incLanes="1270004#2_0 1270004#2_1" intLanes="" shape="130.66,-0.00 124.47,0.41 130.66,-0.00"/>

    <connection from="-1270001#0" to="1270000#0" fromLane="1" toLane="0" via=":1270000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1270001#1" to="-1270001#0" fromLane="1" toLane="1" via=":1270020_0_0" dir="s" state="M"/>
    <connection from="-1270002#0" to="1270000#1" fromLane="1" toLane="0" via=":1270005_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1270002#1" to="-1270002#0" fromLane="1" toLane="1" via=":1270023_1_0" dir="s" state="M"/>
    <connection from="-1270002#2" to="-1270002#1" fromLane="1" toLane="1" via=":1270024_1_0" dir="s" state="M"/>
    <connection from="-1270003#0" to="1270000#2" fromLane="1" toLane="0" via=":1270010_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1270003#1" to="-1270003#0" fromLane="1" toLane="1" via=":1270027_1_0" dir="s" state="M"/>
    <connection from="-1270004#0" to="1270000#3" fromLane="1" toLane="0" via=":1270014_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1270004#1" to="-1270004#0" fromLane="1" toLane="1" via=":1270030_1_0" dir="s" state="M"/>
    <connection from="-1270004#2" to="-1270004#1" fromLane="1" toLane="1" via=":1270031_1_0" dir="s" state="M"/>
    <connection from="1270000#0" to="1270002#0" fromLane="0" toLane="1" via=":1270005_0_0" dir="r" state="m"/>
    <connection from="1270000#0" to="1270000#1" fromLane="0" toLane="0" via=":1270005_1_0" dir="s" state="M"/>
    <connection from="1270000#1" to="1270003#0" fromLane="0" toLane="1" via=":1270010_1_0" dir="r" state="m"/>
    <connection from="1270000#1" to="1270000#2" fromLane="0" toLane="0" via=":1270010_2_0" dir="s" state="M"/>
    <connection from="1270000#2" to="1270004#0" fromLane="0" toLane="1" via=":1270014_1_0" dir="r" state="m"/>
    <connection from="1270000#2" to="1270000#3" fromLane="0" toLane="0" via=":1270014_2_0" dir="s" state="M"/>
    <connection from="1270000#3" to="1270001#0" fromLane="0" toLane="1" via=":1270000_1_0" dir="r" state="m"/>
    <connection from="1270000#3" to="1270000#0" fromLane="0" toLane="0" via=":1270000_2_0" dir="s" state="M"/>
    <connection from="1270001#0" to="1270001#1" fromLane="1" toLane="1" via=":1270020_1_0" dir="s" state="M"/>
    <connection from="1270002#0" to="1270002#1" fromLane="1" toLane="1" via=":1270023_0_0" dir="s" state="M"/>
    <connection from="1270002#1" to="1270002#2" fromLane="1" toLane="1" via=":1270024_0_0" dir="s" state="M"/>
    <connection from="1270003#0" to="1270003#1" fromLane="1" toLane="1" via=":1270027_0_0" dir="s" state="M"/>
    <connection from="1270004#0" to="1270004#1" fromLane="1" toLane="1" via=":1270030_0_0" dir="s" state="M"/>
    <connection from="1270004#1" to="1270004#2" fromLane="1" toLane="1" via=":1270031_0_0" dir="s" state="M"/>

    <connection from=":1270000_0" to="1270000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1270000_1" to="1270001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1270000_2" to="1270000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270005_0" to="1270002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1270005_1" to="1270000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270005_2" to="1270000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1270010_0" to="1270000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1270010_1" to="1270003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1270010_2" to="1270000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270014_0" to="1270000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1270014_1" to="1270004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1270014_2" to="1270000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270020_0" to="-1270001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270020_1" to="1270001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270023_0" to="1270002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270023_1" to="-1270002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270024_0" to="1270002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270024_1" to="-1270002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270027_0" to="1270003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270027_1" to="-1270003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270030_0" to="1270004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270030_1" to="-1270004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270031_0" to="1270004#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1270031_1" to="-1270004#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1270000_c0" to=":1270000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270001#0" to=":1270000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270000_w1" to=":1270000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270000_w1" to="1270001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270005_c0" to=":1270005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270002#0" to=":1270005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270005_w1" to=":1270005_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270005_w1" to="1270002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270010_c0" to=":1270010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270003#0" to=":1270010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270010_w1" to=":1270010_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270010_w1" to="1270003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270014_c0" to=":1270014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270004#0" to=":1270014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270014_w1" to=":1270014_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270014_w1" to="1270004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270020_c0" to=":1270020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270020_c1" to=":1270020_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270020_w0" to=":1270020_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270020_w0" to="-1270001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270001#1" to=":1270020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270020_w1" to=":1270020_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270020_w1" to="1270001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270001#0" to=":1270020_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270021_w0" to="-1270001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270001#1" to=":1270021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270023_c0" to=":1270023_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270023_c1" to=":1270023_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270023_w0" to=":1270023_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270023_w0" to="1270002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270002#0" to=":1270023_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270023_w1" to=":1270023_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270023_w1" to="-1270002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270002#1" to=":1270023_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270024_c0" to=":1270024_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270024_c1" to=":1270024_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270024_w0" to=":1270024_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270024_w0" to="1270002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270002#1" to=":1270024_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270024_w1" to=":1270024_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270024_w1" to="-1270002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270002#2" to=":1270024_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270025_w0" to="-1270002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270002#2" to=":1270025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270027_c0" to=":1270027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270027_c1" to=":1270027_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270027_w0" to=":1270027_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270027_w0" to="1270003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270003#0" to=":1270027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270027_w1" to=":1270027_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270027_w1" to="-1270003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270003#1" to=":1270027_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270028_w0" to="-1270003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270003#1" to=":1270028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270030_c0" to=":1270030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270030_c1" to=":1270030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270030_w0" to=":1270030_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270030_w0" to="1270004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270004#0" to=":1270030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270030_w1" to=":1270030_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270030_w1" to="-1270004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270004#1" to=":1270030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270031_c0" to=":1270031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270031_c1" to=":1270031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270031_w0" to=":1270031_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270031_w0" to="1270004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270004#1" to=":1270031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270031_w1" to=":1270031_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1270031_w1" to="-1270004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1270004#2" to=":1270031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1270032_w0" to="-1270004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1270004#2" to=":1270032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1270000 1270005 1270010 1270014" edges="1270000#0 1270000#1 1270000#2 1270000#3"/>

</net>
