<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_07, osm/parma.osm cropped to bbox 10.3313880,44.7993120,10.3351930,44.8020120, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-605307.66,-4961531.84" convBoundary="0.00,0.00,279.70,279.32" origBoundary="10.331515,44.799402,10.335066,44.801922" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1310001_0" function="internal">
        <lane id=":1310001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.74" length="7.04" shape="165.97,148.19 165.15,148.35 164.04,149.18 162.65,150.69 160.97,152.88"/>
    </edge>
    <edge id=":1310001_1" function="internal">
        <lane id=":1310001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.73" length="7.03" shape="164.76,138.55 165.13,141.28 165.59,143.28 166.15,144.55 166.79,145.09"/>
    </edge>
    <edge id=":1310001_2" function="internal">
        <lane id=":1310001_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.12" shape="164.76,138.55 164.80,142.32 164.16,146.06 162.87,149.63 160.97,152.88"/>
    </edge>
    <edge id=":1310001_c0" function="crossing" crossingEdges="1310001#0 -1310001#0">
        <lane id=":1310001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="165.26,143.04 163.63,149.23" outlineShape="167.22,143.45 165.57,149.74 165.03,149.89 164.41,150.50 163.77,151.37 163.37,152.02 161.70,148.72 163.33,142.53 166.42,140.49 166.45,141.24 166.57,142.32 166.80,143.15"/>
    </edge>
    <edge id=":1310001_w0" function="walkingarea">
        <lane id=":1310001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="164.80,152.64 165.57,149.74 165.03,149.89 164.41,150.50 163.77,151.37 163.17,152.34 162.65,153.21"/>
    </edge>
    <edge id=":1310001_w1" function="walkingarea">
        <lane id=":1310001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="167.19,143.55 167.96,140.65 166.38,139.10 166.40,140.11 166.45,141.24 166.57,142.32 166.80,143.15"/>
    </edge>
    <edge id=":1310007_0" function="internal">
        <lane id=":1310007_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.72" length="7.04" shape="143.93,164.17 141.27,164.87 139.34,165.56 138.15,166.27 137.68,166.98"/>
    </edge>
    <edge id=":1310007_1" function="internal">
        <lane id=":1310007_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.12" shape="143.93,164.17 140.20,164.66 136.41,164.48 132.71,163.64 129.25,162.16"/>
    </edge>
    <edge id=":1310007_2" function="internal">
        <lane id=":1310007_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.72" length="7.03" shape="134.51,166.54 134.26,165.73 133.29,164.74 131.62,163.54 129.25,162.16"/>
    </edge>
    <edge id=":1310007_c0" function="crossing" crossingEdges="1310002#0 -1310002#0">
        <lane id=":1310007_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="139.54,165.21 133.20,164.34" outlineShape="139.27,167.20 132.93,166.32 132.83,166.31 132.93,166.32 132.71,165.80 132.03,165.27 131.09,164.75 130.40,164.43 133.47,162.36 139.81,163.23 142.21,166.05 141.46,166.18 140.41,166.43 139.62,166.76"/>
    </edge>
    <edge id=":1310007_w0" function="walkingarea">
        <lane id=":1310007_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="129.95,165.91 132.93,166.32 132.71,165.80 132.03,165.27 131.09,164.75 130.06,164.27 129.13,163.86"/>
    </edge>
    <edge id=":1310007_w1" function="walkingarea">
        <lane id=":1310007_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="139.27,167.20 142.24,167.61 143.59,165.85 142.58,165.99 141.46,166.18 140.41,166.43 139.62,166.76"/>
    </edge>
    <edge id=":1310014_0" function="internal">
        <lane id=":1310014_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.74" length="7.04" shape="113.71,131.13 114.55,130.97 115.66,130.14 117.05,128.63 118.72,126.45"/>
    </edge>
    <edge id=":1310014_1" function="internal">
        <lane id=":1310014_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.73" length="7.03" shape="114.93,140.77 114.56,138.04 114.09,136.04 113.54,134.77 112.90,134.22"/>
    </edge>
    <edge id=":1310014_2" function="internal">
        <lane id=":1310014_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.11" shape="114.93,140.77 114.89,137.00 115.54,133.27 116.83,129.70 118.72,126.45"/>
    </edge>
    <edge id=":1310014_c0" function="crossing" crossingEdges="1310003#0 -1310003#0">
        <lane id=":1310014_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="114.43,136.28 116.05,130.09" outlineShape="112.49,135.77 114.12,129.58 114.15,129.49 114.12,129.58 114.66,129.43 115.28,128.82 115.92,127.95 116.33,127.30 117.99,130.60 116.36,136.79 113.27,138.84 113.24,138.08 113.12,137.00 112.88,136.17"/>
    </edge>
    <edge id=":1310014_w0" function="walkingarea">
        <lane id=":1310014_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="114.88,126.68 114.12,129.58 114.66,129.43 115.28,128.82 115.92,127.95 116.52,126.99 117.04,126.12"/>
    </edge>
    <edge id=":1310014_w1" function="walkingarea">
        <lane id=":1310014_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="112.49,135.77 111.73,138.67 113.31,140.23 113.29,139.21 113.24,138.08 113.12,137.00 112.88,136.17"/>
    </edge>
    <edge id=":1310020_0" function="internal">
        <lane id=":1310020_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.72" length="7.03" shape="145.19,112.78 145.44,113.59 146.40,114.59 148.07,115.78 150.45,117.16"/>
    </edge>
    <edge id=":1310020_1" function="internal">
        <lane id=":1310020_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.73" length="7.03" shape="135.77,115.14 138.43,114.44 140.36,113.74 141.55,113.04 142.02,112.34"/>
    </edge>
    <edge id=":1310020_2" function="internal">
        <lane id=":1310020_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.12" shape="135.77,115.14 139.50,114.65 143.29,114.84 146.99,115.68 150.45,117.16"/>
    </edge>
    <edge id=":1310020_c0" function="crossing" crossingEdges="1310004#0 -1310004#0">
        <lane id=":1310020_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="140.16,114.11 146.50,114.98" outlineShape="140.43,112.12 146.77,113.00 146.87,113.01 146.77,113.00 146.99,113.51 147.67,114.05 148.61,114.57 149.30,114.89 146.23,116.96 139.89,116.09 137.49,113.26 138.24,113.14 139.29,112.89 140.08,112.56"/>
    </edge>
    <edge id=":1310020_w0" function="walkingarea">
        <lane id=":1310020_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="149.74,113.41 146.77,113.00 146.99,113.51 147.67,114.05 148.61,114.57 149.64,115.05 150.57,115.45"/>
    </edge>
    <edge id=":1310020_w1" function="walkingarea">
        <lane id=":1310020_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="140.43,112.12 137.46,111.71 136.11,113.46 137.11,113.32 138.24,113.14 139.29,112.89 140.08,112.56"/>
    </edge>
    <edge id=":1310027_0" function="internal">
        <lane id=":1310027_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="179.20,151.67 175.33,150.65"/>
    </edge>
    <edge id=":1310027_1" function="internal">
        <lane id=":1310027_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="176.14,147.55 180.01,148.57"/>
    </edge>
    <edge id=":1310027_c0" function="crossing" crossingEdges="1310001#1 -1310001#1">
        <lane id=":1310027_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="178.48,146.52 176.86,152.70" outlineShape="180.44,146.93 178.79,153.21 174.41,154.13 174.16,155.10 178.03,156.11 178.79,153.21 174.92,152.20 178.79,153.21 174.92,152.20 176.55,146.01"/>
    </edge>
    <edge id=":1310027_c1" function="crossing" crossingEdges="-1310001#0 1310001#0">
        <lane id=":1310027_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="176.86,152.70 178.48,146.52" outlineShape="174.92,152.20 176.55,146.01 180.42,147.02 181.18,144.12 177.31,143.11 176.57,145.91 180.42,147.02 178.79,153.21 178.28,155.15 178.79,153.21"/>
    </edge>
    <edge id=":1310027_w0" function="walkingarea">
        <lane id=":1310027_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="178.79,153.21 174.92,152.20 174.16,155.10 178.03,156.11 178.79,153.21 174.92,152.20"/>
    </edge>
    <edge id=":1310027_w1" function="walkingarea">
        <lane id=":1310027_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="176.55,146.01 180.42,147.02 181.18,144.12 177.31,143.11 176.55,146.01 180.42,147.02"/>
    </edge>
    <edge id=":1310028_0" function="internal">
        <lane id=":1310028_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="226.61,164.14 222.74,163.12"/>
    </edge>
    <edge id=":1310028_1" function="internal">
        <lane id=":1310028_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="223.55,160.02 227.42,161.04"/>
    </edge>
    <edge id=":1310028_c0" function="crossing" crossingEdges="1310001#2 -1310001#2">
        <lane id=":1310028_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="225.89,158.99 224.27,165.17" outlineShape="227.83,159.49 226.20,165.68 222.31,164.76 221.57,167.57 225.44,168.58 226.20,165.68 222.33,164.67 226.20,165.68 222.33,164.67 223.96,158.48"/>
    </edge>
    <edge id=":1310028_c1" function="crossing" crossingEdges="-1310001#1 1310001#1">
        <lane id=":1310028_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="224.27,165.17 225.89,158.99" outlineShape="222.33,164.67 223.96,158.48 227.83,159.49 228.59,156.59 224.72,155.58 223.99,158.38 227.83,159.49 226.20,165.68 225.69,167.62 226.20,165.68"/>
    </edge>
    <edge id=":1310028_w0" function="walkingarea">
        <lane id=":1310028_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="226.20,165.68 222.33,164.67 221.57,167.57 225.44,168.58 226.20,165.68 222.33,164.67"/>
    </edge>
    <edge id=":1310028_w1" function="walkingarea">
        <lane id=":1310028_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="223.96,158.48 227.83,159.49 228.59,156.59 224.72,155.58 223.96,158.48 227.83,159.49"/>
    </edge>
    <edge id=":1310029_w0" function="walkingarea">
        <lane id=":1310029_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="278.89,179.54 278.12,182.45 281.28,170.45 280.51,173.36"/>
    </edge>
    <edge id=":1310031_0" function="internal">
        <lane id=":1310031_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="136.36,176.52 135.81,180.48"/>
    </edge>
    <edge id=":1310031_1" function="internal">
        <lane id=":1310031_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="132.64,180.04 133.19,176.08"/>
    </edge>
    <edge id=":1310031_c0" function="crossing" crossingEdges="-1310002#0 1310002#0">
        <lane id=":1310031_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="131.33,177.84 137.67,178.72" outlineShape="131.61,175.86 137.94,176.74 139.38,180.97 140.37,181.11 140.92,177.15 137.94,176.74 137.39,180.70 137.94,176.74 137.39,180.70 131.06,179.82 131.61,175.86 128.63,175.45 128.08,179.41 131.06,179.82"/>
    </edge>
    <edge id=":1310031_c1" function="crossing" crossingEdges="1310002#1 -1310002#1">
        <lane id=":1310031_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.67,178.72 131.33,177.84" outlineShape="137.40,180.70 131.06,179.82 131.61,175.86 128.63,175.45 128.08,179.41 130.96,179.81 131.61,175.86 137.94,176.74 137.40,180.70 140.37,181.11 140.92,177.15 137.94,176.74"/>
    </edge>
    <edge id=":1310031_w0" function="walkingarea">
        <lane id=":1310031_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="137.94,176.74 137.40,180.70 140.37,181.11 140.92,177.15 137.94,176.74 137.39,180.70"/>
    </edge>
    <edge id=":1310031_w1" function="walkingarea">
        <lane id=":1310031_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="131.06,179.82 131.61,175.86 128.63,175.45 128.08,179.41 131.06,179.82 131.60,175.86"/>
    </edge>
    <edge id=":1310032_w0" function="walkingarea">
        <lane id=":1310032_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="117.33,278.88 114.36,278.47 126.64,280.17 123.67,279.76"/>
    </edge>
    <edge id=":1310034_0" function="internal">
        <lane id=":1310034_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="103.54,131.76 99.68,130.74"/>
    </edge>
    <edge id=":1310034_1" function="internal">
        <lane id=":1310034_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="100.49,127.64 104.36,128.66"/>
    </edge>
    <edge id=":1310034_c0" function="crossing" crossingEdges="-1310003#0 1310003#0">
        <lane id=":1310034_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="102.84,126.61 101.20,132.79" outlineShape="104.77,127.12 103.14,133.30 99.27,132.28 103.14,133.30 99.27,132.28 100.90,126.10"/>
    </edge>
    <edge id=":1310034_c1" function="crossing" crossingEdges="1310003#1 -1310003#1">
        <lane id=":1310034_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="101.21,132.79 102.83,126.61" outlineShape="99.27,132.29 100.90,126.10 104.77,127.12 105.54,124.22 101.66,123.20 100.93,126.00 104.77,127.11 103.14,133.30 102.63,135.24 103.14,133.30"/>
    </edge>
    <edge id=":1310034_w0" function="walkingarea">
        <lane id=":1310034_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="103.14,133.30 99.27,132.29 98.51,135.19 102.37,136.21 103.14,133.30 99.27,132.28"/>
    </edge>
    <edge id=":1310034_w1" function="walkingarea">
        <lane id=":1310034_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="100.90,126.10 104.77,127.12 105.54,124.22 101.66,123.20 100.90,126.10 104.77,127.11"/>
    </edge>
    <edge id=":1310035_0" function="internal">
        <lane id=":1310035_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="64.67,121.53 60.80,120.51"/>
    </edge>
    <edge id=":1310035_1" function="internal">
        <lane id=":1310035_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="61.61,117.41 65.48,118.43"/>
    </edge>
    <edge id=":1310035_c0" function="crossing" crossingEdges="-1310003#1 1310003#1">
        <lane id=":1310035_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="63.95,116.38 62.33,122.56" outlineShape="65.89,116.88 64.26,123.07 60.39,122.06 64.26,123.07 60.39,122.06 62.02,115.87"/>
    </edge>
    <edge id=":1310035_c1" function="crossing" crossingEdges="1310003#2 -1310003#2">
        <lane id=":1310035_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="62.33,122.56 63.95,116.38" outlineShape="60.39,122.06 62.02,115.87 65.89,116.88 66.65,113.98 62.78,112.97 62.05,115.77 65.89,116.88 64.26,123.07 60.39,122.06 59.63,124.96 63.50,125.97 64.26,123.07"/>
    </edge>
    <edge id=":1310035_w0" function="walkingarea">
        <lane id=":1310035_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="64.26,123.07 60.39,122.06 59.63,124.96 63.50,125.97 64.26,123.07 60.39,122.06"/>
    </edge>
    <edge id=":1310035_w1" function="walkingarea">
        <lane id=":1310035_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="62.02,115.87 65.89,116.88 66.65,113.98 62.78,112.97 62.02,115.87 65.89,116.88"/>
    </edge>
    <edge id=":1310036_w0" function="walkingarea">
        <lane id=":1310036_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.81,99.77 1.58,96.86 -1.58,108.86 -0.81,105.95"/>
    </edge>
    <edge id=":1310038_0" function="internal">
        <lane id=":1310038_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="147.06,99.28 146.51,103.24"/>
    </edge>
    <edge id=":1310038_1" function="internal">
        <lane id=":1310038_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="143.34,102.80 143.89,98.84"/>
    </edge>
    <edge id=":1310038_c0" function="crossing" crossingEdges="1310004#1 -1310004#1">
        <lane id=":1310038_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="142.03,100.60 148.37,101.48" outlineShape="142.31,98.62 148.64,99.50 148.09,103.46 151.07,103.87 151.62,99.91 148.64,99.50 148.09,103.46 141.76,102.58 142.30,98.62 139.33,98.21 138.78,102.17 141.76,102.58"/>
    </edge>
    <edge id=":1310038_c1" function="crossing" crossingEdges="-1310004#0 1310004#0">
        <lane id=":1310038_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="148.37,101.48 142.03,100.60" outlineShape="148.09,103.46 141.76,102.58 142.31,98.62 141.76,102.58 142.31,98.62 148.64,99.50 148.09,103.46 151.07,103.87 151.62,99.91 148.64,99.50"/>
    </edge>
    <edge id=":1310038_w0" function="walkingarea">
        <lane id=":1310038_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="148.64,99.50 148.09,103.46 151.07,103.87 151.62,99.91 148.64,99.50 148.10,103.46"/>
    </edge>
    <edge id=":1310038_w1" function="walkingarea">
        <lane id=":1310038_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="141.76,102.58 142.30,98.62 139.33,98.21 138.78,102.17 141.76,102.58 142.31,98.62"/>
    </edge>
    <edge id=":1310039_0" function="internal">
        <lane id=":1310039_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="154.81,43.29 154.26,47.25"/>
    </edge>
    <edge id=":1310039_1" function="internal">
        <lane id=":1310039_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="151.09,46.81 151.64,42.85"/>
    </edge>
    <edge id=":1310039_c0" function="crossing" crossingEdges="1310004#2 -1310004#2">
        <lane id=":1310039_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="149.78,44.61 156.12,45.49" outlineShape="150.06,42.63 156.39,43.51 155.94,47.48 158.82,47.88 159.37,43.92 156.39,43.51 155.84,47.47 156.39,43.51 155.84,47.47 149.51,46.59 150.06,42.63"/>
    </edge>
    <edge id=":1310039_c1" function="crossing" crossingEdges="-1310004#1 1310004#1">
        <lane id=":1310039_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="156.12,45.49 149.78,44.61" outlineShape="155.85,47.47 149.51,46.59 150.06,42.63 147.08,42.22 146.53,46.18 149.41,46.58 150.06,42.63 156.39,43.51 155.85,47.47 158.82,47.88 159.37,43.92 156.39,43.51"/>
    </edge>
    <edge id=":1310039_w0" function="walkingarea">
        <lane id=":1310039_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.39,43.51 155.85,47.47 158.82,47.88 159.37,43.92 156.39,43.51 155.84,47.47"/>
    </edge>
    <edge id=":1310039_w1" function="walkingarea">
        <lane id=":1310039_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="149.51,46.59 150.06,42.63 147.08,42.22 146.53,46.18 149.51,46.59 150.05,42.63"/>
    </edge>
    <edge id=":1310040_w0" function="walkingarea">
        <lane id=":1310040_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="162.37,0.44 165.34,0.85 153.06,-0.85 156.03,-0.44"/>
    </edge>

    <edge id="-1310001#0" from="1310027" to="1310001" name="Via roundabout 07 2" priority="10" type="highway.tertiary" shape="177.67,149.61 169.91,147.57 164.09,146.04">
        <lane id="-1310001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.67" width="3.00" shape="174.54,153.65 168.72,152.12 165.19,151.19"/>
        <lane id="-1310001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.67" shape="175.33,150.65 169.50,149.12 165.97,148.19"/>
    </edge>
    <edge id="-1310001#1" from="1310028" to="1310027" name="Via roundabout 07 2" priority="10" type="highway.tertiary">
        <lane id="-1310001#1_0" index="0" allow="pedestrian" speed="13.89" length="45.02" width="3.00" shape="221.95,166.12 178.41,154.66"/>
        <lane id="-1310001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.02" shape="222.74,163.12 179.20,151.67"/>
    </edge>
    <edge id="-1310001#2" from="1310029" to="1310028" name="Via roundabout 07 2" priority="10" type="highway.tertiary">
        <lane id="-1310001#2_0" index="0" allow="pedestrian" speed="13.89" length="54.48" width="3.00" shape="278.50,181.00 225.82,167.13"/>
        <lane id="-1310001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="54.48" shape="279.29,178.00 226.61,164.14"/>
    </edge>
    <edge id="-1310002#0" from="1310031" to="1310007" name="Via roundabout 07 3" priority="10" type="highway.tertiary" shape="134.50,178.28 135.60,170.35 136.42,164.41">
        <lane id="-1310002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.63" width="3.00" shape="130.12,175.65 130.94,169.71 131.44,166.11"/>
        <lane id="-1310002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.63" shape="133.19,176.08 134.02,170.13 134.51,166.54"/>
    </edge>
    <edge id="-1310002#1" from="1310032" to="1310031" name="Via roundabout 07 3" priority="10" type="highway.tertiary">
        <lane id="-1310002#1_0" index="0" allow="pedestrian" speed="13.89" length="100.01" width="3.00" shape="115.84,278.67 129.57,179.62"/>
        <lane id="-1310002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="100.01" shape="118.92,279.10 132.64,180.04"/>
    </edge>
    <edge id="-1310003#0" from="1310034" to="1310014" name="Via roundabout 07 4" priority="10" type="highway.tertiary" shape="102.02,129.70 109.78,131.75 115.60,133.28">
        <lane id="-1310003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.67" width="3.00" shape="105.15,125.67 110.98,127.21 114.50,128.13"/>
        <lane id="-1310003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.67" shape="104.36,128.66 110.19,130.20 113.71,131.13"/>
    </edge>
    <edge id="-1310003#1" from="1310035" to="1310034" name="Via roundabout 07 4" priority="10" type="highway.tertiary">
        <lane id="-1310003#1_0" index="0" allow="pedestrian" speed="13.89" length="36.20" width="3.00" shape="66.27,115.43 101.28,124.65"/>
        <lane id="-1310003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.20" shape="65.48,118.43 100.49,127.64"/>
    </edge>
    <edge id="-1310003#2" from="1310036" to="1310035" name="Via roundabout 07 4" priority="10" type="highway.tertiary">
        <lane id="-1310003#2_0" index="0" allow="pedestrian" speed="13.89" length="63.29" width="3.00" shape="1.20,98.31 62.40,114.42"/>
        <lane id="-1310003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.29" shape="0.41,101.31 61.61,117.41"/>
    </edge>
    <edge id="-1310004#0" from="1310038" to="1310020" name="Via roundabout 07 5" priority="10" type="highway.tertiary" shape="145.20,101.04 144.10,108.95 143.28,114.90">
        <lane id="-1310004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.63" width="3.00" shape="149.58,103.67 148.76,109.59 148.26,113.20"/>
        <lane id="-1310004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.63" shape="146.51,103.24 145.68,109.17 145.19,112.78"/>
    </edge>
    <edge id="-1310004#1" from="1310039" to="1310038" name="Via roundabout 07 5" priority="10" type="highway.tertiary">
        <lane id="-1310004#1_0" index="0" allow="pedestrian" speed="13.89" length="52.52" width="3.00" shape="157.33,47.68 150.13,99.70"/>
        <lane id="-1310004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.52" shape="154.26,47.25 147.06,99.28"/>
    </edge>
    <edge id="-1310004#2" from="1310040" to="1310039" name="Via roundabout 07 5" priority="10" type="highway.tertiary">
        <lane id="-1310004#2_0" index="0" allow="pedestrian" speed="13.89" length="43.48" width="3.00" shape="163.86,0.65 157.88,43.71"/>
        <lane id="-1310004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.48" shape="160.78,0.22 154.81,43.29"/>
    </edge>
    <edge id="1310000#1" from="1310001" to="1310007" name="Rotatoria Via roundabout 07 1" priority="10" type="highway.tertiary" spreadType="center" shape="164.09,146.04 161.86,151.64 158.34,156.53 153.75,160.46 148.35,163.17 142.46,164.51 136.42,164.41">
        <lane id="1310000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.12" shape="160.97,152.88 158.34,156.53 153.75,160.46 148.35,163.17 143.93,164.17"/>
    </edge>
    <edge id="1310000#2" from="1310007" to="1310014" name="Rotatoria Via roundabout 07 1" priority="10" type="highway.tertiary" spreadType="center" shape="136.42,164.41 130.58,162.88 125.27,159.99 120.81,155.92 117.46,150.91 115.41,145.24 114.77,139.24 115.60,133.28">
        <lane id="1310000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="27.12" shape="129.25,162.16 125.27,159.99 120.81,155.92 117.46,150.91 115.41,145.24 114.93,140.77"/>
    </edge>
    <edge id="1310000#3" from="1310014" to="1310020" name="Rotatoria Via roundabout 07 1" priority="10" type="highway.tertiary" spreadType="center" shape="115.60,133.28 117.84,127.68 121.35,122.78 125.94,118.86 131.34,116.15 137.23,114.80 143.28,114.90">
        <lane id="1310000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.13" shape="118.72,126.45 121.35,122.78 125.94,118.86 131.34,116.15 135.77,115.14"/>
    </edge>
    <edge id="1310000#4" from="1310020" to="1310001" name="Rotatoria Via roundabout 07 1" priority="10" type="highway.tertiary" spreadType="center" shape="143.28,114.90 149.12,116.44 154.43,119.32 158.89,123.40 162.24,128.41 164.29,134.08 164.92,140.06 164.09,146.04">
        <lane id="1310000#4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="27.13" shape="150.45,117.16 154.43,119.32 158.89,123.40 162.24,128.41 164.29,134.08 164.76,138.55"/>
    </edge>
    <edge id="1310001#0" from="1310001" to="1310027" name="Via roundabout 07 2" priority="10" type="highway.tertiary" shape="164.09,146.04 169.91,147.57 177.67,149.61">
        <lane id="1310001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.67" width="3.00" shape="167.58,142.10 171.10,143.02 176.93,144.56"/>
        <lane id="1310001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.67" shape="166.79,145.09 170.32,146.02 176.14,147.55"/>
    </edge>
    <edge id="1310001#1" from="1310027" to="1310028" name="Via roundabout 07 2" priority="10" type="highway.tertiary">
        <lane id="1310001#1_0" index="0" allow="pedestrian" speed="13.89" length="45.02" width="3.00" shape="180.80,145.57 224.34,157.03"/>
        <lane id="1310001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.02" shape="180.01,148.57 223.55,160.02"/>
    </edge>
    <edge id="1310001#2" from="1310028" to="1310029" name="Via roundabout 07 2" priority="10" type="highway.tertiary">
        <lane id="1310001#2_0" index="0" allow="pedestrian" speed="13.89" length="54.48" width="3.00" shape="228.21,158.04 280.90,171.90"/>
        <lane id="1310001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="54.48" shape="227.42,161.04 280.11,174.90"/>
    </edge>
    <edge id="1310002#0" from="1310007" to="1310031" name="Via roundabout 07 3" priority="10" type="highway.tertiary" shape="136.42,164.41 135.60,170.35 134.50,178.28">
        <lane id="1310002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.63" width="3.00" shape="140.75,167.40 140.26,170.99 139.43,176.94"/>
        <lane id="1310002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.63" shape="137.68,166.98 137.18,170.57 136.36,176.52"/>
    </edge>
    <edge id="1310002#1" from="1310031" to="1310032" name="Via roundabout 07 3" priority="10" type="highway.tertiary">
        <lane id="1310002#1_0" index="0" allow="pedestrian" speed="13.89" length="100.01" width="3.00" shape="138.88,180.91 125.16,279.97"/>
        <lane id="1310002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="100.01" shape="135.81,180.48 122.08,279.54"/>
    </edge>
    <edge id="1310003#0" from="1310014" to="1310034" name="Via roundabout 07 4" priority="10" type="highway.tertiary" shape="115.60,133.28 109.78,131.75 102.02,129.70">
        <lane id="1310003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.68" width="3.00" shape="112.11,137.22 108.58,136.29 102.75,134.75"/>
        <lane id="1310003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.68" shape="112.90,134.22 109.37,133.30 103.54,131.76"/>
    </edge>
    <edge id="1310003#1" from="1310034" to="1310035" name="Via roundabout 07 4" priority="10" type="highway.tertiary">
        <lane id="1310003#1_0" index="0" allow="pedestrian" speed="13.89" length="36.20" width="3.00" shape="98.89,133.74 63.88,124.52"/>
        <lane id="1310003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.20" shape="99.68,130.74 64.67,121.53"/>
    </edge>
    <edge id="1310003#2" from="1310035" to="1310036" name="Via roundabout 07 4" priority="10" type="highway.tertiary">
        <lane id="1310003#2_0" index="0" allow="pedestrian" speed="13.89" length="63.29" width="3.00" shape="60.01,123.51 -1.20,107.41"/>
        <lane id="1310003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.29" shape="60.80,120.51 -0.41,104.41"/>
    </edge>
    <edge id="1310004#0" from="1310020" to="1310038" name="Via roundabout 07 5" priority="10" type="highway.tertiary" shape="143.28,114.90 144.10,108.95 145.20,101.04">
        <lane id="1310004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.63" width="3.00" shape="138.95,111.92 139.44,108.31 140.27,102.37"/>
        <lane id="1310004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.63" shape="142.02,112.34 142.52,108.73 143.34,102.80"/>
    </edge>
    <edge id="1310004#1" from="1310038" to="1310039" name="Via roundabout 07 5" priority="10" type="highway.tertiary">
        <lane id="1310004#1_0" index="0" allow="pedestrian" speed="13.89" length="52.52" width="3.00" shape="140.82,98.41 148.02,46.39"/>
        <lane id="1310004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.52" shape="143.89,98.84 151.09,46.81"/>
    </edge>
    <edge id="1310004#2" from="1310039" to="1310040" name="Via roundabout 07 5" priority="10" type="highway.tertiary">
        <lane id="1310004#2_0" index="0" allow="pedestrian" speed="13.89" length="43.48" width="3.00" shape="148.57,42.42 154.54,-0.65"/>
        <lane id="1310004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.48" shape="151.64,42.85 157.62,-0.22"/>
    </edge>

    <junction id="1310001" type="priority" x="164.09" y="146.04" incLanes="-1310001#0_0 -1310001#0_1 1310000#4_0 :1310001_w1_0" intLanes=":1310001_0_0 :1310001_1_0 :1310001_2_0 :1310001_c0_0" shape="164.80,152.64 167.96,140.65 167.16,140.27 166.86,139.99 166.64,139.65 166.48,139.24 166.39,138.77 163.13,138.33 163.41,141.45 163.44,143.83 163.15,145.79 162.44,147.64 161.23,149.70 159.44,152.26 162.50,153.49 163.15,152.85 163.52,152.66 163.92,152.57 164.35,152.56">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1310007" type="priority" x="136.42" y="164.41" incLanes="1310000#1_0 -1310002#0_0 -1310002#0_1 :1310007_w1_0" intLanes=":1310007_0_0 :1310007_1_0 :1310007_2_0 :1310007_c0_0" shape="143.91,165.82 143.95,162.53 140.90,163.18 138.53,163.50 136.55,163.44 134.63,162.96 132.44,162.02 129.67,160.56 128.83,163.75 129.54,164.31 129.77,164.65 129.92,165.03 129.98,165.45 129.95,165.91 142.24,167.61 142.51,166.76 142.76,166.43 143.07,166.17 143.46,165.96">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1310014" type="priority" x="115.60" y="133.28" incLanes="-1310003#0_0 -1310003#0_1 1310000#2_0 :1310014_w1_0" intLanes=":1310014_0_0 :1310014_1_0 :1310014_2_0 :1310014_c0_0" shape="120.25,127.06 117.20,125.83 116.55,126.47 116.18,126.66 115.78,126.75 115.35,126.76 114.88,126.68 111.73,138.67 112.53,139.05 112.83,139.33 113.05,139.67 113.21,140.08 113.30,140.55 116.57,140.99 116.28,137.88 116.25,135.50 116.55,133.54 117.26,131.68 118.47,129.63">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1310020" type="priority" x="143.28" y="114.90" incLanes="-1310004#0_0 -1310004#0_1 1310000#3_0 :1310020_w1_0" intLanes=":1310020_0_0 :1310020_1_0 :1310020_2_0 :1310020_c0_0" shape="150.02,118.75 150.87,115.57 150.16,115.01 149.93,114.67 149.78,114.29 149.72,113.87 149.74,113.41 137.46,111.71 137.19,112.55 136.94,112.88 136.63,113.14 136.24,113.35 135.79,113.49 135.75,116.78 138.80,116.13 141.16,115.81 143.14,115.87 145.07,116.36 147.25,117.30">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1310027" type="priority" x="177.67" y="149.61" incLanes="-1310001#1_0 -1310001#1_1 1310001#0_0 1310001#0_1 :1310027_w1_0 :1310027_w0_0" intLanes=":1310027_0_0 :1310027_1_0 :1310027_c0_0 :1310027_c1_0" shape="178.03,156.11 181.18,144.12 177.31,143.11 174.16,155.10">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1310028" type="priority" x="225.08" y="162.08" incLanes="-1310001#2_0 -1310001#2_1 1310001#1_0 1310001#1_1 :1310028_w1_0 :1310028_w0_0" intLanes=":1310028_0_0 :1310028_1_0 :1310028_c0_0 :1310028_c1_0" shape="225.44,168.58 228.59,156.59 224.72,155.58 221.57,167.57">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1310029" type="dead_end" x="279.70" y="176.45" incLanes="1310001#2_0 1310001#2_1" intLanes="" shape="279.70,176.45 281.28,170.45 279.70,176.45"/>
    <junction id="1310031" type="priority" x="134.50" y="178.28" incLanes="1310002#0_0 1310002#0_1 -1310002#1_0 -1310002#1_1 :1310031_w1_0 :1310031_w0_0" intLanes=":1310031_0_0 :1310031_1_0 :1310031_c0_0 :1310031_c1_0" shape="140.92,177.15 128.63,175.45 128.08,179.41 140.37,181.11">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1310032" type="dead_end" x="120.50" y="279.32" incLanes="1310002#1_0 1310002#1_1" intLanes="" shape="120.50,279.32 126.64,280.17 120.50,279.32"/>
    <junction id="1310034" type="priority" x="102.02" y="129.70" incLanes="1310003#0_0 1310003#0_1 -1310003#1_0 -1310003#1_1 :1310034_w1_0 :1310034_w0_0" intLanes=":1310034_0_0 :1310034_1_0 :1310034_c0_0 :1310034_c1_0" shape="102.37,136.21 105.54,124.22 101.66,123.20 98.51,135.19">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1310035" type="priority" x="63.14" y="119.47" incLanes="1310003#1_0 1310003#1_1 -1310003#2_0 -1310003#2_1 :1310035_w1_0 :1310035_w0_0" intLanes=":1310035_0_0 :1310035_1_0 :1310035_c0_0 :1310035_c1_0" shape="63.50,125.97 66.65,113.98 62.78,112.97 59.63,124.96">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1310036" type="dead_end" x="0.00" y="102.86" incLanes="1310003#2_0 1310003#2_1" intLanes="" shape="-0.00,102.86 -1.58,108.86 -0.00,102.86"/>
    <junction id="1310038" type="priority" x="145.20" y="101.04" incLanes="-1310004#1_0 -1310004#1_1 1310004#0_0 1310004#0_1 :1310038_w1_0 :1310038_w0_0" intLanes=":1310038_0_0 :1310038_1_0 :1310038_c0_0 :1310038_c1_0" shape="151.62,99.91 139.33,98.21 138.78,102.17 151.07,103.87">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1310039" type="priority" x="152.95" y="45.05" incLanes="-1310004#2_0 -1310004#2_1 1310004#1_0 1310004#1_1 :1310039_w1_0 :1310039_w0_0" intLanes=":1310039_0_0 :1310039_1_0 :1310039_c0_0 :1310039_c1_0" shape="159.37,43.92 147.08,42.22 146.53,46.18 158.82,47.88">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1310040" type="dead_end" x="159.20" y="0.00" incLanes="1310004#2_0 1310004#2_1" intLanes="" shape="159.20,0.00 153.06,-0.85 159.20,0.00"/>

    <connection from="-1310001#0" to="1310000#1" fromLane="1" toLane="0" via=":1310001_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1310001#1" to="-1310001#0" fromLane="1" toLane="1" via=":1310027_0_0" dir="s" state="M"/>
    <connection from="-1310001#2" to="-1310001#1" fromLane="1" toLane="1" via=":1310028_0_0" dir="s" state="M"/>
    <connection from="-1310002#0" to="1310000#2" fromLane="1" toLane="0" via=":1310007_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1310002#1" to="-1310002#0" fromLane="1" toLane="1" via=":1310031_1_0" dir="s" state="M"/>
    <connection from="-1310003#0" to="1310000#3" fromLane="1" toLane="0" via=":1310014_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1310003#1" to="-1310003#0" fromLane="1" toLane="1" via=":1310034_1_0" dir="s" state="M"/>
    <connection from="-1310003#2" to="-1310003#1" fromLane="1" toLane="1" via=":1310035_1_0" dir="s" state="M"/>
    <connection from="-1310004#0" to="1310000#4" fromLane="1" toLane="0" via=":1310020_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1310004#1" to="-1310004#0" fromLane="1" toLane="1" via=":1310038_0_0" dir="s" state="M"/>
    <connection from="-1310004#2" to="-1310004#1" fromLane="1" toLane="1" via=":1310039_0_0" dir="s" state="M"/>
    <connection from="1310000#1" to="1310002#0" fromLane="0" toLane="1" via=":1310007_0_0" dir="r" state="m"/>
    <connection from="1310000#1" to="1310000#2" fromLane="0" toLane="0" via=":1310007_1_0" dir="s" state="M"/>
    <connection from="1310000#2" to="1310003#0" fromLane="0" toLane="1" via=":1310014_1_0" dir="r" state="m"/>
    <connection from="1310000#2" to="1310000#3" fromLane="0" toLane="0" via=":1310014_2_0" dir="s" state="M"/>
    <connection from="1310000#3" to="1310004#0" fromLane="0" toLane="1" via=":1310020_1_0" dir="r" state="m"/>
    <connection from="1310000#3" to="1310000#4" fromLane="0" toLane="0" via=":1310020_2_0" dir="s" state="M"/>
    <connection from="1310000#4" to="1310001#0" fromLane="0" toLane="1" via=":1310001_1_0" dir="r" state="m"/>
    <connection from="1310000#4" to="1310000#1" fromLane="0" toLane="0" via=":1310001_2_0" dir="s" state="M"/>
    <connection from="1310001#0" to="1310001#1" fromLane="1" toLane="1" via=":1310027_1_0" dir="s" state="M"/>
    <connection from="1310001#1" to="1310001#2" fromLane="1" toLane="1" via=":1310028_1_0" dir="s" state="M"/>
    <connection from="1310002#0" to="1310002#1" fromLane="1" toLane="1" via=":1310031_0_0" dir="s" state="M"/>
    <connection from="1310003#0" to="1310003#1" fromLane="1" toLane="1" via=":1310034_0_0" dir="s" state="M"/>
    <connection from="1310003#1" to="1310003#2" fromLane="1" toLane="1" via=":1310035_0_0" dir="s" state="M"/>
    <connection from="1310004#0" to="1310004#1" fromLane="1" toLane="1" via=":1310038_1_0" dir="s" state="M"/>
    <connection from="1310004#1" to="1310004#2" fromLane="1" toLane="1" via=":1310039_1_0" dir="s" state="M"/>

    <connection from=":1310001_0" to="1310000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1310001_1" to="1310001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1310001_2" to="1310000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310007_0" to="1310002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1310007_1" to="1310000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310007_2" to="1310000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1310014_0" to="1310000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1310014_1" to="1310003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1310014_2" to="1310000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310020_0" to="1310000#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1310020_1" to="1310004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1310020_2" to="1310000#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310027_0" to="-1310001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310027_1" to="1310001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310028_0" to="-1310001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310028_1" to="1310001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310031_0" to="1310002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310031_1" to="-1310002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310034_0" to="1310003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310034_1" to="-1310003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310035_0" to="1310003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310035_1" to="-1310003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310038_0" to="-1310004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310038_1" to="1310004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310039_0" to="-1310004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1310039_1" to="1310004#2" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1310001_c0" to=":1310001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310001#0" to=":1310001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310001_w1" to=":1310001_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310001_w1" to="1310001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310007_c0" to=":1310007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310002#0" to=":1310007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310007_w1" to=":1310007_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310007_w1" to="1310002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310014_c0" to=":1310014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310003#0" to=":1310014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310014_w1" to=":1310014_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310014_w1" to="1310003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310020_c0" to=":1310020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310004#0" to=":1310020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310020_w1" to=":1310020_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310020_w1" to="1310004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310027_c0" to=":1310027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310027_c1" to=":1310027_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310027_w0" to=":1310027_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310027_w0" to="-1310001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310001#1" to=":1310027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310027_w1" to=":1310027_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310027_w1" to="1310001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310001#0" to=":1310027_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310028_c0" to=":1310028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310028_c1" to=":1310028_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310028_w0" to=":1310028_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310028_w0" to="-1310001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310001#2" to=":1310028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310028_w1" to=":1310028_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310028_w1" to="1310001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310001#1" to=":1310028_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310029_w0" to="-1310001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310001#2" to=":1310029_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310031_c0" to=":1310031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310031_c1" to=":1310031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310031_w0" to=":1310031_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310031_w0" to="1310002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310002#0" to=":1310031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310031_w1" to=":1310031_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310031_w1" to="-1310002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310002#1" to=":1310031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310032_w0" to="-1310002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310002#1" to=":1310032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310034_c0" to=":1310034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310034_c1" to=":1310034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310034_w0" to=":1310034_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310034_w0" to="1310003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310003#0" to=":1310034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310034_w1" to=":1310034_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310034_w1" to="-1310003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310003#1" to=":1310034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310035_c0" to=":1310035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310035_c1" to=":1310035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310035_w0" to=":1310035_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310035_w0" to="1310003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310003#1" to=":1310035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310035_w1" to=":1310035_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310035_w1" to="-1310003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310003#2" to=":1310035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310036_w0" to="-1310003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310003#2" to=":1310036_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310038_c0" to=":1310038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310038_c1" to=":1310038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310038_w0" to=":1310038_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310038_w0" to="-1310004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310004#1" to=":1310038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310038_w1" to=":1310038_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310038_w1" to="1310004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310004#0" to=":1310038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310039_c0" to=":1310039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310039_c1" to=":1310039_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310039_w0" to=":1310039_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310039_w0" to="-1310004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1310004#2" to=":1310039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310039_w1" to=":1310039_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1310039_w1" to="1310004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310004#1" to=":1310039_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1310040_w0" to="-1310004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1310004#2" to=":1310040_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1310001 1310007 1310014 1310020" edges="1310000#1 1310000#2 1310000#3 1310000#4"/>

</net>
