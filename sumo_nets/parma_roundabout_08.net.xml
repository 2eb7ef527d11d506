<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_08, osm/parma.osm cropped to bbox 10.2940980,44.7955330,10.2979020,44.7982330, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602407.51,-4961062.53" convBoundary="0.00,0.00,237.85,279.88" origBoundary="10.294796,44.795623,10.297775,44.798143" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1320000_0" function="internal">
        <lane id=":1320000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.65" length="7.10" shape="128.53,146.76 127.68,147.11 126.78,148.19 125.83,150.00 124.82,152.54"/>
        <lane id=":1320000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.35" length="11.66" shape="128.58,143.56 126.67,144.07 124.86,145.67 123.16,148.35 121.57,152.12"/>
    </edge>
    <edge id=":1320000_2" function="internal">
        <lane id=":1320000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.64" length="7.10" shape="125.15,131.26 126.08,133.83 126.98,135.67 127.84,136.78 128.67,137.16"/>
        <lane id=":1320000_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.70" length="9.80" shape="125.15,131.26 125.68,133.08 126.63,136.16 127.71,139.06 128.63,140.36"/>
    </edge>
    <edge id=":1320000_4" function="internal">
        <lane id=":1320000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="125.15,131.26 126.87,137.28 127.40,141.94 126.72,146.58 124.82,152.54"/>
        <lane id=":1320000_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="121.89,131.57 123.61,137.48 124.14,141.89 123.47,146.28 121.57,152.12"/>
    </edge>
    <edge id=":1320000_c0" function="crossing" crossingEdges="1320001#0 -1320001#0">
        <lane id=":1320000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="126.70,135.53 126.51,148.33" outlineShape="128.70,135.56 128.51,148.36 128.51,148.46 128.51,148.36 128.02,148.63 127.57,149.36 127.17,150.36 126.93,151.09 124.51,148.30 124.70,135.50 127.21,132.78 127.43,133.52 127.80,134.52 128.22,135.26"/>
    </edge>
    <edge id=":1320000_w0" function="walkingarea">
        <lane id=":1320000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="128.46,151.36 128.51,148.36 128.02,148.63 127.57,149.36 127.17,150.36 126.82,151.43 126.53,152.40"/>
    </edge>
    <edge id=":1320000_w1" function="walkingarea">
        <lane id=":1320000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="128.70,135.56 128.74,132.56 126.86,131.46 127.11,132.43 127.43,133.52 127.80,134.52 128.22,135.26"/>
    </edge>
    <edge id=":1320010_0" function="internal">
        <lane id=":1320010_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.65" length="7.12" shape="90.31,170.04 87.67,169.37 85.64,169.08 84.23,169.18 83.44,169.67"/>
        <lane id=":1320010_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.70" length="9.81" shape="90.31,170.04 88.51,169.46 85.43,168.52 82.42,167.79 80.83,167.83"/>
    </edge>
    <edge id=":1320010_2" function="internal">
        <lane id=":1320010_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="90.31,170.04 84.38,168.07 80.23,165.90 76.76,162.74 72.88,157.84"/>
        <lane id=":1320010_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="91.88,167.16 86.04,165.27 82.09,163.23 78.83,160.22 75.04,155.39"/>
    </edge>
    <edge id=":1320010_4" function="internal">
        <lane id=":1320010_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.63" length="7.10" shape="75.59,164.15 75.78,163.25 75.39,161.89 74.42,160.09 72.88,157.84"/>
        <lane id=":1320010_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="11.67" shape="78.21,165.99 78.87,164.11 78.56,161.72 77.28,158.81 75.04,155.39"/>
    </edge>
    <edge id=":1320010_c0" function="crossing" crossingEdges="1320002#0 -1320002#0">
        <lane id=":1320010_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="85.90,168.95 75.43,161.59" outlineShape="84.75,170.59 74.28,163.23 74.20,163.17 74.28,163.23 74.32,162.67 73.97,161.89 73.37,161.01 72.90,160.40 76.58,159.96 87.05,167.31 87.91,170.91 87.16,170.67 86.12,170.42 85.26,170.36"/>
    </edge>
    <edge id=":1320010_w0" function="walkingarea">
        <lane id=":1320010_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="71.83,161.50 74.28,163.23 74.32,162.67 73.97,161.89 73.37,161.01 72.68,160.12 72.04,159.35"/>
    </edge>
    <edge id=":1320010_w1" function="walkingarea">
        <lane id=":1320010_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="84.75,170.59 87.21,172.31 89.19,171.35 88.24,171.01 87.16,170.67 86.12,170.42 85.26,170.36"/>
    </edge>
    <edge id=":1320019_0" function="internal">
        <lane id=":1320019_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.65" length="7.11" shape="84.35,112.82 85.13,113.33 86.53,113.47 88.56,113.25 91.23,112.65"/>
        <lane id=":1320019_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.35" length="11.67" shape="81.68,114.57 83.18,115.87 85.52,116.48 88.69,116.38 92.71,115.58"/>
    </edge>
    <edge id=":1320019_2" function="internal">
        <lane id=":1320019_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.64" length="7.10" shape="73.41,124.30 75.03,122.09 76.05,120.32 76.48,118.98 76.33,118.08"/>
        <lane id=":1320019_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.69" length="9.80" shape="73.41,124.30 74.63,122.84 76.65,120.33 78.45,117.81 79.00,116.32"/>
    </edge>
    <edge id=":1320019_4" function="internal">
        <lane id=":1320019_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="73.41,124.30 77.44,119.52 81.01,116.47 85.23,114.43 91.23,112.65"/>
        <lane id=":1320019_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="75.50,126.83 79.43,122.11 82.79,119.20 86.80,117.29 92.71,115.58"/>
    </edge>
    <edge id=":1320019_c0" function="crossing" crossingEdges="1320003#0 -1320003#0">
        <lane id=":1320019_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="76.08,120.63 86.79,113.61" outlineShape="74.99,118.95 85.69,111.94 85.78,111.88 85.69,111.94 86.20,112.18 87.05,112.15 88.10,111.93 88.85,111.72 87.89,115.28 77.18,122.30 73.52,121.74 74.01,121.15 74.63,120.28 75.01,119.51"/>
    </edge>
    <edge id=":1320019_w0" function="walkingarea">
        <lane id=":1320019_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="88.20,110.29 85.69,111.94 86.20,112.18 87.05,112.15 88.10,111.93 89.19,111.62 90.15,111.31"/>
    </edge>
    <edge id=":1320019_w1" function="walkingarea">
        <lane id=":1320019_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="74.99,118.95 72.48,120.60 72.62,122.77 73.29,122.02 74.01,121.15 74.63,120.28 75.01,119.51"/>
    </edge>
    <edge id=":1320030_0" function="internal">
        <lane id=":1320030_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="141.48,146.96 137.48,146.90"/>
        <lane id=":1320030_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="141.53,143.76 137.53,143.70"/>
    </edge>
    <edge id=":1320030_2" function="internal">
        <lane id=":1320030_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="137.64,137.30 141.64,137.36"/>
        <lane id=":1320030_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="137.59,140.50 141.59,140.56"/>
    </edge>
    <edge id=":1320030_c0" function="crossing" crossingEdges="1320001#1 -1320001#1">
        <lane id=":1320030_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="139.66,135.73 139.46,148.53" outlineShape="141.66,135.76 141.46,148.66 137.46,148.50 137.41,151.50 141.41,151.56 141.46,148.56 137.46,148.50 137.66,135.70 137.70,133.70 137.66,135.70"/>
    </edge>
    <edge id=":1320030_c1" function="crossing" crossingEdges="-1320001#0 1320001#0">
        <lane id=":1320030_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="139.46,148.53 139.66,135.73" outlineShape="137.46,148.50 137.66,135.70 141.69,133.76 141.71,132.76 137.71,132.70 137.66,135.70 141.66,135.76 137.66,135.70 141.66,135.76 141.46,148.56 137.46,148.50 137.41,151.50 141.41,151.56 141.46,148.56"/>
    </edge>
    <edge id=":1320030_w0" function="walkingarea">
        <lane id=":1320030_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="141.46,148.56 137.46,148.50 137.41,151.50 141.41,151.56 141.46,148.56 137.46,148.50"/>
    </edge>
    <edge id=":1320030_w1" function="walkingarea">
        <lane id=":1320030_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="137.66,135.70 141.66,135.76 141.71,132.76 137.71,132.70 137.66,135.70 141.66,135.76"/>
    </edge>
    <edge id=":1320031_0" function="internal">
        <lane id=":1320031_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="181.18,147.59 177.18,147.53"/>
        <lane id=":1320031_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="181.23,144.39 177.23,144.33"/>
    </edge>
    <edge id=":1320031_2" function="internal">
        <lane id=":1320031_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="177.34,137.93 181.34,137.99"/>
        <lane id=":1320031_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="177.29,141.13 181.29,141.19"/>
    </edge>
    <edge id=":1320031_c0" function="crossing" crossingEdges="1320001#2 -1320001#2">
        <lane id=":1320031_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="179.36,136.36 179.16,149.16" outlineShape="181.36,136.29 181.16,149.19 177.13,151.13 177.11,152.13 181.11,152.19 181.16,149.19 177.16,149.13 181.16,149.19 177.16,149.13 177.36,136.33 181.36,136.39 181.41,133.39 177.41,133.33 177.36,136.33"/>
    </edge>
    <edge id=":1320031_c1" function="crossing" crossingEdges="-1320001#1 1320001#1">
        <lane id=":1320031_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="179.16,149.16 179.36,136.36" outlineShape="177.16,149.13 177.36,136.23 181.36,136.39 181.41,133.39 177.41,133.33 177.36,136.33 181.36,136.39 181.16,149.19 181.12,151.19 181.16,149.19"/>
    </edge>
    <edge id=":1320031_w0" function="walkingarea">
        <lane id=":1320031_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="181.16,149.19 177.16,149.13 177.11,152.13 181.11,152.19 181.16,149.19 177.16,149.13"/>
    </edge>
    <edge id=":1320031_w1" function="walkingarea">
        <lane id=":1320031_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="177.36,136.33 181.36,136.39 181.41,133.39 177.41,133.33 177.36,136.33 181.36,136.39"/>
    </edge>
    <edge id=":1320032_w0" function="walkingarea">
        <lane id=":1320032_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="237.75,150.10 237.70,153.10 238.00,134.30 237.95,137.30"/>
    </edge>
    <edge id=":1320034_0" function="internal">
        <lane id=":1320034_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="78.32,176.96 76.01,180.23"/>
        <lane id=":1320034_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="75.70,175.12 73.40,178.39"/>
    </edge>
    <edge id=":1320034_2" function="internal">
        <lane id=":1320034_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="68.16,174.70 70.47,171.43"/>
        <lane id=":1320034_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="70.78,176.54 73.08,173.27"/>
    </edge>
    <edge id=":1320034_c0" function="crossing" crossingEdges="-1320002#0 1320002#0">
        <lane id=":1320034_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="68.01,172.15 78.47,179.51" outlineShape="69.16,170.51 79.62,177.88 77.32,181.15 79.78,182.88 82.08,179.60 79.71,177.94 77.32,181.15 66.86,173.78 69.16,170.51 66.70,168.78 64.40,172.05 66.86,173.78"/>
    </edge>
    <edge id=":1320034_c1" function="crossing" crossingEdges="1320002#1 -1320002#1">
        <lane id=":1320034_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="78.47,179.51 68.01,172.15" outlineShape="77.32,181.15 66.86,173.78 67.52,169.36 66.70,168.78 64.40,172.05 66.86,173.78 69.16,170.51 66.86,173.78 69.16,170.51 79.62,177.88"/>
    </edge>
    <edge id=":1320034_w0" function="walkingarea">
        <lane id=":1320034_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="79.62,177.88 77.32,181.15 79.78,182.88 82.08,179.60 79.62,177.88 77.32,181.15"/>
    </edge>
    <edge id=":1320034_w1" function="walkingarea">
        <lane id=":1320034_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="66.86,173.78 69.16,170.51 66.70,168.78 64.40,172.05 66.86,173.78 69.16,170.51"/>
    </edge>
    <edge id=":1320035_0" function="internal">
        <lane id=":1320035_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="47.51,220.73 45.20,224.00"/>
        <lane id=":1320035_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="44.89,218.89 42.59,222.16"/>
    </edge>
    <edge id=":1320035_2" function="internal">
        <lane id=":1320035_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="37.35,218.47 39.66,215.20"/>
        <lane id=":1320035_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="39.97,220.31 42.27,217.04"/>
    </edge>
    <edge id=":1320035_c0" function="crossing" crossingEdges="-1320002#1 1320002#1">
        <lane id=":1320035_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="37.20,215.92 47.66,223.28" outlineShape="38.35,214.28 48.81,221.65 46.51,224.92 48.81,221.65 46.51,224.92 36.05,217.55 38.35,214.28"/>
    </edge>
    <edge id=":1320035_c1" function="crossing" crossingEdges="1320002#2 -1320002#2">
        <lane id=":1320035_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="47.66,223.28 37.20,215.92" outlineShape="46.51,224.92 36.05,217.55 38.35,214.28 35.89,212.55 33.59,215.82 35.96,217.49 38.35,214.28 48.81,221.65 46.51,224.92 48.97,226.65 51.27,223.38 48.81,221.65"/>
    </edge>
    <edge id=":1320035_w0" function="walkingarea">
        <lane id=":1320035_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="48.81,221.65 46.51,224.92 48.97,226.65 51.27,223.38 48.81,221.65 46.51,224.92"/>
    </edge>
    <edge id=":1320035_w1" function="walkingarea">
        <lane id=":1320035_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="36.05,217.55 38.35,214.28 35.89,212.55 33.59,215.82 36.05,217.55 38.35,214.28"/>
    </edge>
    <edge id=":1320036_w0" function="walkingarea">
        <lane id=":1320036_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="-5.23,276.20 -7.69,274.47 7.69,285.29 5.23,283.56"/>
    </edge>
    <edge id=":1320038_0" function="internal">
        <lane id=":1320038_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="71.44,110.65 69.24,107.30"/>
        <lane id=":1320038_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="74.11,108.89 71.91,105.55"/>
    </edge>
    <edge id=":1320038_2" function="internal">
        <lane id=":1320038_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="77.26,102.03 79.46,105.37"/>
        <lane id=":1320038_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="74.59,103.79 76.79,107.13"/>
    </edge>
    <edge id=":1320038_c0" function="crossing" crossingEdges="-1320003#0 1320003#0">
        <lane id=":1320038_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="79.69,102.82 69.01,109.86" outlineShape="80.79,104.49 70.11,111.53 67.91,108.19 65.40,109.83 67.60,113.18 70.02,111.59 67.91,108.19 78.59,101.15 78.68,101.10"/>
    </edge>
    <edge id=":1320038_c1" function="crossing" crossingEdges="1320003#1 -1320003#1">
        <lane id=":1320038_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="69.00,109.86 79.70,102.82" outlineShape="67.90,108.18 78.60,101.15 82.46,103.39 83.30,102.84 81.11,99.51 78.60,101.15 80.80,104.50 78.59,101.15 80.80,104.50 70.10,111.53"/>
    </edge>
    <edge id=":1320038_w0" function="walkingarea">
        <lane id=":1320038_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="70.10,111.53 67.90,108.18 65.40,109.83 67.60,113.18 70.11,111.53 67.91,108.19"/>
    </edge>
    <edge id=":1320038_w1" function="walkingarea">
        <lane id=":1320038_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="78.59,101.15 80.79,104.49 83.30,102.84 81.11,99.51 78.60,101.15 80.80,104.50"/>
    </edge>
    <edge id=":1320039_w0" function="walkingarea">
        <lane id=":1320039_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="9.81,-3.52 12.32,-5.16 -3.40,5.16 -0.89,3.52"/>
    </edge>

    <edge id="-1320001#0" from="1320030" to="1320000" name="Via roundabout 08 2" priority="11" type="highway.secondary" shape="139.56,142.13 131.53,142.00 125.52,141.91">
        <lane id="-1320001#0_0" index="0" allow="pedestrian" speed="13.89" length="8.95" width="3.00" shape="137.43,150.00 131.41,149.90 128.48,149.86"/>
        <lane id="-1320001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.95" shape="137.48,146.90 131.45,146.80 128.53,146.76"/>
        <lane id="-1320001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.95" shape="137.53,143.70 131.50,143.60 128.58,143.56"/>
    </edge>
    <edge id="-1320001#1" from="1320031" to="1320030" name="Via roundabout 08 2" priority="11" type="highway.secondary">
        <lane id="-1320001#1_0" index="0" allow="pedestrian" speed="13.89" length="35.71" width="3.00" shape="177.13,150.63 141.43,150.06"/>
        <lane id="-1320001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.71" shape="177.18,147.53 141.48,146.96"/>
        <lane id="-1320001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.71" shape="177.23,144.33 141.53,143.76"/>
    </edge>
    <edge id="-1320001#2" from="1320032" to="1320031" name="Via roundabout 08 2" priority="11" type="highway.secondary">
        <lane id="-1320001#2_0" index="0" allow="pedestrian" speed="13.89" length="56.60" width="3.00" shape="237.72,151.60 181.13,150.69"/>
        <lane id="-1320001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="56.60" shape="237.77,148.50 181.18,147.59"/>
        <lane id="-1320001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="56.60" shape="237.82,145.30 181.23,144.39"/>
    </edge>
    <edge id="-1320002#0" from="1320034" to="1320010" name="Via roundabout 08 3" priority="11" type="highway.secondary" shape="73.24,175.83 77.85,169.28 81.30,164.37">
        <lane id="-1320002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.91" width="3.00" shape="67.93,169.65 71.39,164.74 73.05,162.37"/>
        <lane id="-1320002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.91" shape="70.47,171.43 73.92,166.52 75.59,164.15"/>
        <lane id="-1320002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.91" shape="73.08,173.27 76.54,168.36 78.21,165.99"/>
    </edge>
    <edge id="-1320002#1" from="1320035" to="1320034" name="Via roundabout 08 3" priority="11" type="highway.secondary">
        <lane id="-1320002#1_0" index="0" allow="pedestrian" speed="13.89" length="49.53" width="3.00" shape="37.12,213.42 65.63,172.92"/>
        <lane id="-1320002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.53" shape="39.66,215.20 68.16,174.70"/>
        <lane id="-1320002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.53" shape="42.27,217.04 70.78,176.54"/>
    </edge>
    <edge id="-1320002#2" from="1320036" to="1320035" name="Via roundabout 08 3" priority="11" type="highway.secondary">
        <lane id="-1320002#2_0" index="0" allow="pedestrian" speed="13.89" length="71.72" width="3.00" shape="-6.46,275.33 34.82,216.69"/>
        <lane id="-1320002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.72" shape="-3.93,277.12 37.35,218.47"/>
        <lane id="-1320002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.72" shape="-1.31,278.96 39.97,220.31"/>
    </edge>
    <edge id="-1320003#0" from="1320038" to="1320019" name="Via roundabout 08 4" priority="11" type="highway.secondary" shape="74.35,106.34 78.75,113.02 82.04,118.04">
        <lane id="-1320003#0_0" index="0" allow="pedestrian" speed="13.89" length="8.91" width="3.00" shape="82.05,103.66 85.35,108.68 86.95,111.12"/>
        <lane id="-1320003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.91" shape="79.46,105.37 82.76,110.38 84.35,112.82"/>
        <lane id="-1320003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.91" shape="76.79,107.13 80.09,112.14 81.68,114.57"/>
    </edge>
    <edge id="-1320003#1" from="1320039" to="1320038" name="Via roundabout 08 4" priority="11" type="highway.secondary">
        <lane id="-1320003#1_0" index="0" allow="pedestrian" speed="13.89" length="125.25" width="3.00" shape="11.06,-4.34 79.85,100.33"/>
        <lane id="-1320003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.25" shape="8.47,-2.64 77.26,102.03"/>
        <lane id="-1320003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.25" shape="5.80,-0.88 74.59,103.79"/>
    </edge>
    <edge id="1320000#0" from="1320000" to="1320010" name="Rotatoria Via roundabout 08 1" priority="11" type="highway.secondary" spreadType="center" shape="125.52,141.91 124.77,147.91 122.73,153.62 119.52,158.75 115.28,163.08 110.19,166.40 104.52,168.54 98.51,169.43 92.45,169.00 86.63,167.29 81.30,164.37">
        <lane id="1320000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="39.18" shape="124.82,152.54 124.18,154.32 120.78,159.75 116.30,164.32 110.92,167.84 104.92,170.10 98.57,171.04 92.16,170.58 90.31,170.04"/>
        <lane id="1320000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="39.18" shape="121.57,152.12 121.28,152.92 118.26,157.75 114.26,161.84 109.46,164.96 104.12,166.98 98.45,167.82 92.74,167.42 91.88,167.16"/>
    </edge>
    <edge id="1320000#1" from="1320010" to="1320019" name="Rotatoria Via roundabout 08 1" priority="11" type="highway.secondary" spreadType="center" shape="81.30,164.37 76.74,160.37 73.14,155.51 70.68,149.97 69.47,144.04 69.56,137.98 70.96,132.09 73.60,126.65 77.35,121.88 82.04,118.04">
        <lane id="1320000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="33.04" shape="72.88,157.84 71.75,156.32 69.15,150.46 67.87,144.19 67.96,137.78 69.44,131.55 72.24,125.80 73.41,124.30"/>
        <lane id="1320000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="33.04" shape="75.04,155.39 74.53,154.70 72.21,149.48 71.07,143.89 71.16,138.18 72.48,132.63 74.96,127.50 75.50,126.83"/>
    </edge>
    <edge id="1320000#2" from="1320019" to="1320000" name="Rotatoria Via roundabout 08 1" priority="11" type="highway.secondary" spreadType="center" shape="82.04,118.04 87.45,115.29 93.33,113.76 99.40,113.54 105.38,114.61 110.98,116.94 115.96,120.41 120.06,124.88 123.10,130.11 124.96,135.88 125.52,141.91">
        <lane id="1320000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="39.18" shape="91.23,112.65 93.10,112.17 99.51,111.93 105.83,113.07 111.75,115.53 117.02,119.20 121.36,123.93 124.57,129.46 125.15,131.26"/>
        <lane id="1320000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="39.18" shape="92.71,115.58 93.56,115.35 99.29,115.15 104.93,116.15 110.21,118.35 114.90,121.62 118.76,125.83 121.63,130.76 121.89,131.57"/>
    </edge>
    <edge id="1320001#0" from="1320000" to="1320030" name="Via roundabout 08 2" priority="11" type="highway.secondary" shape="125.52,141.91 131.53,142.00 139.56,142.13">
        <lane id="1320001#0_0" index="0" allow="pedestrian" speed="13.89" length="8.96" width="3.00" shape="128.72,134.06 131.65,134.10 137.69,134.20"/>
        <lane id="1320001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.96" shape="128.67,137.16 131.61,137.20 137.64,137.30"/>
        <lane id="1320001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.96" shape="128.63,140.36 131.56,140.40 137.59,140.50"/>
    </edge>
    <edge id="1320001#1" from="1320030" to="1320031" name="Via roundabout 08 2" priority="11" type="highway.secondary">
        <lane id="1320001#1_0" index="0" allow="pedestrian" speed="13.89" length="35.71" width="3.00" shape="141.69,134.26 177.39,134.83"/>
        <lane id="1320001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.71" shape="141.64,137.36 177.34,137.93"/>
        <lane id="1320001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.71" shape="141.59,140.56 177.29,141.13"/>
    </edge>
    <edge id="1320001#2" from="1320031" to="1320032" name="Via roundabout 08 2" priority="11" type="highway.secondary">
        <lane id="1320001#2_0" index="0" allow="pedestrian" speed="13.89" length="56.60" width="3.00" shape="181.39,134.89 237.98,135.80"/>
        <lane id="1320001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="56.60" shape="181.34,137.99 237.93,138.90"/>
        <lane id="1320001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="56.60" shape="181.29,141.19 237.88,142.10"/>
    </edge>
    <edge id="1320002#0" from="1320010" to="1320034" name="Via roundabout 08 3" priority="11" type="highway.secondary" shape="81.30,164.37 77.85,169.28 73.24,175.83">
        <lane id="1320002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.91" width="3.00" shape="85.98,171.45 84.31,173.82 80.85,178.74"/>
        <lane id="1320002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.91" shape="83.44,169.67 81.78,172.04 78.32,176.96"/>
        <lane id="1320002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.91" shape="80.83,167.83 79.16,170.20 75.70,175.12"/>
    </edge>
    <edge id="1320002#1" from="1320034" to="1320035" name="Via roundabout 08 3" priority="11" type="highway.secondary">
        <lane id="1320002#1_0" index="0" allow="pedestrian" speed="13.89" length="49.53" width="3.00" shape="78.55,182.01 50.04,222.51"/>
        <lane id="1320002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.53" shape="76.01,180.23 47.51,220.73"/>
        <lane id="1320002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.53" shape="73.40,178.39 44.89,218.89"/>
    </edge>
    <edge id="1320002#2" from="1320035" to="1320036" name="Via roundabout 08 3" priority="11" type="highway.secondary">
        <lane id="1320002#2_0" index="0" allow="pedestrian" speed="13.89" length="71.72" width="3.00" shape="47.74,225.78 6.46,284.43"/>
        <lane id="1320002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.72" shape="45.20,224.00 3.93,282.64"/>
        <lane id="1320002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.72" shape="42.59,222.16 1.31,280.80"/>
    </edge>
    <edge id="1320003#0" from="1320019" to="1320038" name="Via roundabout 08 4" priority="11" type="highway.secondary" shape="82.04,118.04 78.75,113.02 74.35,106.34">
        <lane id="1320003#0_0" index="0" allow="pedestrian" speed="13.89" length="8.89" width="3.00" shape="73.73,119.78 72.15,117.36 68.85,112.36"/>
        <lane id="1320003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.89" shape="76.33,118.08 74.74,115.66 71.44,110.65"/>
        <lane id="1320003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.89" shape="79.00,116.32 77.41,113.90 74.11,108.89"/>
    </edge>
    <edge id="1320003#1" from="1320038" to="1320039" name="Via roundabout 08 4" priority="11" type="highway.secondary">
        <lane id="1320003#1_0" index="0" allow="pedestrian" speed="13.89" length="125.25" width="3.00" shape="66.65,109.01 -2.14,4.34"/>
        <lane id="1320003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.25" shape="69.24,107.30 0.45,2.64"/>
        <lane id="1320003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.25" shape="71.91,105.55 3.12,0.88"/>
    </edge>

    <junction id="1320000" type="priority" x="125.52" y="141.91" incLanes="-1320001#0_0 -1320001#0_1 -1320001#0_2 1320000#2_0 1320000#2_1 :1320000_w1_0" intLanes=":1320000_0_0 :1320000_0_1 :1320000_2_0 :1320000_2_1 :1320000_4_0 :1320000_4_1 :1320000_c0_0" shape="128.46,151.36 128.74,132.56 127.86,132.39 127.50,132.18 127.21,131.90 126.97,131.54 126.78,131.11 120.26,131.73 121.55,135.90 122.31,139.12 122.54,141.86 122.22,144.59 121.36,147.79 119.94,151.92 126.44,152.74 126.89,151.96 127.20,151.69 127.56,151.50 127.98,151.39">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1320010" type="priority" x="81.30" y="164.37" incLanes="1320000#0_0 1320000#0_1 -1320002#0_0 -1320002#0_1 -1320002#0_2 :1320010_w1_0" intLanes=":1320010_0_0 :1320010_0_1 :1320010_2_0 :1320010_2_1 :1320010_4_0 :1320010_4_1 :1320010_c0_0" shape="89.53,171.48 92.66,165.73 88.49,164.45 85.41,163.27 83.01,161.92 80.93,160.13 78.76,157.64 76.12,154.16 71.80,159.07 72.20,159.88 72.25,160.28 72.21,160.69 72.06,161.09 71.83,161.50 87.21,172.31 87.86,171.66 88.23,171.47 88.63,171.38 89.07,171.38">
        <request index="0" response="1000000" foes="1000000" cont="0"/>
        <request index="1" response="1000000" foes="1000000" cont="0"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="0000000" foes="0100000" cont="0"/>
        <request index="4" response="1000100" foes="1000100" cont="0"/>
        <request index="5" response="1001100" foes="1001100" cont="0"/>
        <request index="6" response="0000000" foes="0110011" cont="0"/>
    </junction>
    <junction id="1320019" type="priority" x="82.04" y="118.04" incLanes="-1320003#0_0 -1320003#0_1 -1320003#0_2 1320000#1_0 1320000#1_1 :1320019_w1_0" intLanes=":1320019_0_0 :1320019_0_1 :1320019_2_0 :1320019_2_1 :1320019_4_0 :1320019_4_1 :1320019_c0_0" shape="93.44,117.04 90.49,111.19 89.59,111.26 89.19,111.16 88.83,110.96 88.50,110.67 88.20,110.29 72.48,120.60 72.83,121.43 72.86,121.83 72.80,122.24 72.63,122.64 72.37,123.03 76.54,128.09 79.28,124.69 81.52,122.26 83.67,120.54 86.10,119.27 89.23,118.19">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1320030" type="priority" x="139.56" y="142.13" incLanes="-1320001#1_0 -1320001#1_1 -1320001#1_2 1320001#0_0 1320001#0_1 1320001#0_2 :1320030_w1_0 :1320030_w0_0" intLanes=":1320030_0_0 :1320030_0_1 :1320030_2_0 :1320030_2_1 :1320030_c0_0 :1320030_c1_0" shape="141.41,151.56 141.71,132.76 137.71,132.70 137.41,151.50">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1320031" type="priority" x="179.26" y="142.76" incLanes="-1320001#2_0 -1320001#2_1 -1320001#2_2 1320001#1_0 1320001#1_1 1320001#1_2 :1320031_w1_0 :1320031_w0_0" intLanes=":1320031_0_0 :1320031_0_1 :1320031_2_0 :1320031_2_1 :1320031_c0_0 :1320031_c1_0" shape="181.11,152.19 181.41,133.39 177.41,133.33 177.11,152.13">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1320032" type="dead_end" x="237.85" y="143.70" incLanes="1320001#2_0 1320001#2_1 1320001#2_2" intLanes="" shape="237.85,143.70 238.00,134.30 237.85,143.70"/>
    <junction id="1320034" type="priority" x="73.24" y="175.83" incLanes="1320002#0_0 1320002#0_1 1320002#0_2 -1320002#1_0 -1320002#1_1 -1320002#1_2 :1320034_w1_0 :1320034_w0_0" intLanes=":1320034_0_0 :1320034_0_1 :1320034_2_0 :1320034_2_1 :1320034_c0_0 :1320034_c1_0" shape="82.08,179.60 66.70,168.78 64.40,172.05 79.78,182.88">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1320035" type="priority" x="42.43" y="219.60" incLanes="1320002#1_0 1320002#1_1 1320002#1_2 -1320002#2_0 -1320002#2_1 -1320002#2_2 :1320035_w1_0 :1320035_w0_0" intLanes=":1320035_0_0 :1320035_0_1 :1320035_2_0 :1320035_2_1 :1320035_c0_0 :1320035_c1_0" shape="51.27,223.38 35.89,212.55 33.59,215.82 48.97,226.65">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1320036" type="dead_end" x="0.00" y="279.88" incLanes="1320002#2_0 1320002#2_1 1320002#2_2" intLanes="" shape="0.00,279.88 7.69,285.29 -0.00,279.88"/>
    <junction id="1320038" type="priority" x="74.35" y="106.34" incLanes="1320003#0_0 1320003#0_1 1320003#0_2 -1320003#1_0 -1320003#1_1 -1320003#1_2 :1320038_w1_0 :1320038_w0_0" intLanes=":1320038_0_0 :1320038_0_1 :1320038_2_0 :1320038_2_1 :1320038_c0_0 :1320038_c1_0" shape="67.60,113.18 83.30,102.84 81.11,99.51 65.40,109.83">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1320039" type="dead_end" x="4.46" y="0.00" incLanes="1320003#1_0 1320003#1_1 1320003#1_2" intLanes="" shape="4.46,0.00 -3.40,5.16 4.46,0.00"/>

    <connection from="-1320001#0" to="1320000#0" fromLane="1" toLane="0" via=":1320000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1320001#0" to="1320000#0" fromLane="2" toLane="1" via=":1320000_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1320001#1" to="-1320001#0" fromLane="1" toLane="1" via=":1320030_0_0" dir="s" state="M"/>
    <connection from="-1320001#1" to="-1320001#0" fromLane="2" toLane="2" via=":1320030_0_1" dir="s" state="M"/>
    <connection from="-1320001#2" to="-1320001#1" fromLane="1" toLane="1" via=":1320031_0_0" dir="s" state="M"/>
    <connection from="-1320001#2" to="-1320001#1" fromLane="2" toLane="2" via=":1320031_0_1" dir="s" state="M"/>
    <connection from="-1320002#0" to="1320000#1" fromLane="1" toLane="0" via=":1320010_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1320002#0" to="1320000#1" fromLane="2" toLane="1" via=":1320010_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1320002#1" to="-1320002#0" fromLane="1" toLane="1" via=":1320034_2_0" dir="s" state="M"/>
    <connection from="-1320002#1" to="-1320002#0" fromLane="2" toLane="2" via=":1320034_2_1" dir="s" state="M"/>
    <connection from="-1320002#2" to="-1320002#1" fromLane="1" toLane="1" via=":1320035_2_0" dir="s" state="M"/>
    <connection from="-1320002#2" to="-1320002#1" fromLane="2" toLane="2" via=":1320035_2_1" dir="s" state="M"/>
    <connection from="-1320003#0" to="1320000#2" fromLane="1" toLane="0" via=":1320019_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1320003#0" to="1320000#2" fromLane="2" toLane="1" via=":1320019_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1320003#1" to="-1320003#0" fromLane="1" toLane="1" via=":1320038_2_0" dir="s" state="M"/>
    <connection from="-1320003#1" to="-1320003#0" fromLane="2" toLane="2" via=":1320038_2_1" dir="s" state="M"/>
    <connection from="1320000#0" to="1320002#0" fromLane="0" toLane="1" via=":1320010_0_0" dir="r" state="m"/>
    <connection from="1320000#0" to="1320002#0" fromLane="0" toLane="2" via=":1320010_0_1" dir="r" state="m"/>
    <connection from="1320000#0" to="1320000#1" fromLane="0" toLane="0" via=":1320010_2_0" dir="s" state="M"/>
    <connection from="1320000#0" to="1320000#1" fromLane="1" toLane="1" via=":1320010_2_1" dir="s" state="M"/>
    <connection from="1320000#1" to="1320003#0" fromLane="0" toLane="1" via=":1320019_2_0" dir="r" state="m"/>
    <connection from="1320000#1" to="1320003#0" fromLane="0" toLane="2" via=":1320019_2_1" dir="r" state="m"/>
    <connection from="1320000#1" to="1320000#2" fromLane="0" toLane="0" via=":1320019_4_0" dir="s" state="M"/>
    <connection from="1320000#1" to="1320000#2" fromLane="1" toLane="1" via=":1320019_4_1" dir="s" state="M"/>
    <connection from="1320000#2" to="1320001#0" fromLane="0" toLane="1" via=":1320000_2_0" dir="r" state="m"/>
    <connection from="1320000#2" to="1320001#0" fromLane="0" toLane="2" via=":1320000_2_1" dir="r" state="m"/>
    <connection from="1320000#2" to="1320000#0" fromLane="0" toLane="0" via=":1320000_4_0" dir="s" state="M"/>
    <connection from="1320000#2" to="1320000#0" fromLane="1" toLane="1" via=":1320000_4_1" dir="s" state="M"/>
    <connection from="1320001#0" to="1320001#1" fromLane="1" toLane="1" via=":1320030_2_0" dir="s" state="M"/>
    <connection from="1320001#0" to="1320001#1" fromLane="2" toLane="2" via=":1320030_2_1" dir="s" state="M"/>
    <connection from="1320001#1" to="1320001#2" fromLane="1" toLane="1" via=":1320031_2_0" dir="s" state="M"/>
    <connection from="1320001#1" to="1320001#2" fromLane="2" toLane="2" via=":1320031_2_1" dir="s" state="M"/>
    <connection from="1320002#0" to="1320002#1" fromLane="1" toLane="1" via=":1320034_0_0" dir="s" state="M"/>
    <connection from="1320002#0" to="1320002#1" fromLane="2" toLane="2" via=":1320034_0_1" dir="s" state="M"/>
    <connection from="1320002#1" to="1320002#2" fromLane="1" toLane="1" via=":1320035_0_0" dir="s" state="M"/>
    <connection from="1320002#1" to="1320002#2" fromLane="2" toLane="2" via=":1320035_0_1" dir="s" state="M"/>
    <connection from="1320003#0" to="1320003#1" fromLane="1" toLane="1" via=":1320038_0_0" dir="s" state="M"/>
    <connection from="1320003#0" to="1320003#1" fromLane="2" toLane="2" via=":1320038_0_1" dir="s" state="M"/>

    <connection from=":1320000_0" to="1320000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1320000_0" to="1320000#0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1320000_2" to="1320001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1320000_2" to="1320001#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1320000_4" to="1320000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320000_4" to="1320000#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1320010_0" to="1320002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1320010_0" to="1320002#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1320010_2" to="1320000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320010_2" to="1320000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1320010_4" to="1320000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1320010_4" to="1320000#1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1320019_0" to="1320000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1320019_0" to="1320000#2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1320019_2" to="1320003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1320019_2" to="1320003#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1320019_4" to="1320000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320019_4" to="1320000#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1320030_0" to="-1320001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320030_0" to="-1320001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1320030_2" to="1320001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320030_2" to="1320001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1320031_0" to="-1320001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320031_0" to="-1320001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1320031_2" to="1320001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320031_2" to="1320001#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1320034_0" to="1320002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320034_0" to="1320002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1320034_2" to="-1320002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320034_2" to="-1320002#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1320035_0" to="1320002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320035_0" to="1320002#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1320035_2" to="-1320002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320035_2" to="-1320002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1320038_0" to="1320003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320038_0" to="1320003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1320038_2" to="-1320003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1320038_2" to="-1320003#0" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1320000_c0" to=":1320000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1320001#0" to=":1320000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320000_w1" to=":1320000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320000_w1" to="1320001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320010_c0" to=":1320010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1320002#0" to=":1320010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320010_w1" to=":1320010_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320010_w1" to="1320002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320019_c0" to=":1320019_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1320003#0" to=":1320019_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320019_w1" to=":1320019_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320019_w1" to="1320003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320030_c0" to=":1320030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320030_c1" to=":1320030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320030_w0" to=":1320030_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320030_w0" to="-1320001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1320001#1" to=":1320030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320030_w1" to=":1320030_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320030_w1" to="1320001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1320001#0" to=":1320030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320031_c0" to=":1320031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320031_c1" to=":1320031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320031_w0" to=":1320031_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320031_w0" to="-1320001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1320001#2" to=":1320031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320031_w1" to=":1320031_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320031_w1" to="1320001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1320001#1" to=":1320031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320032_w0" to="-1320001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1320001#2" to=":1320032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320034_c0" to=":1320034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320034_c1" to=":1320034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320034_w0" to=":1320034_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320034_w0" to="1320002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1320002#0" to=":1320034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320034_w1" to=":1320034_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320034_w1" to="-1320002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1320002#1" to=":1320034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320035_c0" to=":1320035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320035_c1" to=":1320035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320035_w0" to=":1320035_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320035_w0" to="1320002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1320002#1" to=":1320035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320035_w1" to=":1320035_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320035_w1" to="-1320002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1320002#2" to=":1320035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320036_w0" to="-1320002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1320002#2" to=":1320036_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320038_c0" to=":1320038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320038_c1" to=":1320038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320038_w0" to=":1320038_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320038_w0" to="1320003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1320003#0" to=":1320038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320038_w1" to=":1320038_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1320038_w1" to="-1320003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1320003#1" to=":1320038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1320039_w0" to="-1320003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1320003#1" to=":1320039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1320000 1320010 1320019" edges="1320000#0 1320000#1 1320000#2"/>

</net>
