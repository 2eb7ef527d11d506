<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_heldout_01, osm/parma.osm cropped to bbox 10.3754220,44.7648710,10.3792240,44.7675700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.join tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-608852.81,-4957764.76" convBoundary="0.00,0.00,282.38,279.87" origBoundary="10.375549,44.764961,10.379098,44.767480" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1460000_0" function="internal">
        <lane id=":1460000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.71" length="7.07" shape="170.93,144.20 170.12,144.55 169.23,145.62 168.24,147.42 167.18,149.95"/>
        <lane id=":1460000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.43" length="11.60" shape="170.98,141.00 169.13,141.51 167.34,143.09 165.60,145.75 163.92,149.50"/>
    </edge>
    <edge id=":1460000_2" function="internal">
        <lane id=":1460000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.70" length="7.07" shape="167.54,128.73 168.52,131.29 169.44,133.12 170.30,134.22 171.09,134.60"/>
        <lane id=":1460000_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.78" length="9.79" shape="167.54,128.73 168.08,130.54 169.04,133.61 170.11,136.51 171.04,137.80"/>
    </edge>
    <edge id=":1460000_4" function="internal">
        <lane id=":1460000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="167.54,128.73 169.37,134.72 169.94,139.38 169.21,144.02 167.18,149.95"/>
        <lane id=":1460000_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="164.27,129.06 166.10,134.93 166.67,139.32 165.95,143.70 163.92,149.50"/>
    </edge>
    <edge id=":1460000_c0" function="crossing" crossingEdges="1460001#0 -1460001#0">
        <lane id=":1460000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="169.12,132.97 168.90,145.77" outlineShape="171.12,133.00 170.90,145.80 170.90,145.90 170.90,145.80 170.42,146.08 169.96,146.81 169.55,147.80 169.30,148.55 166.90,145.73 167.12,132.93 169.61,130.21 169.83,130.95 170.21,131.96 170.64,132.70"/>
    </edge>
    <edge id=":1460000_w0" function="walkingarea">
        <lane id=":1460000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="170.85,148.80 170.90,145.80 170.42,146.08 169.96,146.81 169.55,147.80 169.19,148.88 168.89,149.85"/>
    </edge>
    <edge id=":1460000_w1" function="walkingarea">
        <lane id=":1460000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="171.12,133.00 171.17,130.00 169.25,128.89 169.51,129.86 169.83,130.95 170.21,131.96 170.64,132.70"/>
    </edge>
    <edge id=":1460005_0" function="internal">
        <lane id=":1460005_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.72" length="7.09" shape="148.61,167.55 147.96,166.93 146.61,166.53 144.57,166.34 141.83,166.36"/>
        <lane id=":1460005_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.43" length="11.62" shape="151.56,166.33 150.36,164.81 148.19,163.79 145.05,163.24 140.95,163.19"/>
    </edge>
    <edge id=":1460005_2" function="internal">
        <lane id=":1460005_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.69" length="7.07" shape="161.47,158.30 159.50,160.20 158.18,161.77 157.51,163.00 157.48,163.88"/>
        <lane id=":1460005_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.76" length="9.79" shape="161.47,158.30 160.02,159.51 157.57,161.61 155.34,163.75 154.52,165.10"/>
    </edge>
    <edge id=":1460005_4" function="internal">
        <lane id=":1460005_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="161.47,158.30 156.68,162.33 152.62,164.69 148.07,165.87 141.83,166.36"/>
        <lane id=":1460005_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="159.87,155.43 155.19,159.42 151.38,161.68 147.08,162.75 140.95,163.19"/>
    </edge>
    <edge id=":1460005_c0" function="crossing" crossingEdges="1460002#0 -1460002#0">
        <lane id=":1460005_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="158.19,161.42 146.36,166.31" outlineShape="158.96,163.27 147.13,168.16 147.04,168.20 147.13,168.16 146.68,167.82 145.82,167.69 144.74,167.70 143.95,167.76 145.60,164.46 157.43,159.57 160.92,160.79 160.33,161.28 159.55,162.03 159.04,162.72"/>
    </edge>
    <edge id=":1460005_w0" function="walkingarea">
        <lane id=":1460005_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="144.36,169.31 147.13,168.16 146.68,167.82 145.82,167.69 144.74,167.70 143.61,167.78 142.60,167.89"/>
    </edge>
    <edge id=":1460005_w1" function="walkingarea">
        <lane id=":1460005_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="158.96,163.27 161.73,162.13 161.99,159.93 161.20,160.56 160.33,161.28 159.55,162.03 159.04,162.72"/>
    </edge>
    <edge id=":1460011_0" function="internal">
        <lane id=":1460011_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.71" length="7.08" shape="126.20,161.41 123.98,159.82 122.20,158.79 120.87,158.34 120.00,158.47"/>
        <lane id=":1460011_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.78" length="9.79" shape="126.20,161.41 124.75,160.20 122.26,158.16 119.77,156.33 118.29,155.76"/>
    </edge>
    <edge id=":1460011_2" function="internal">
        <lane id=":1460011_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="126.20,161.41 121.38,157.42 118.35,153.83 116.39,149.56 114.82,143.49"/>
        <lane id=":1460011_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="128.75,159.33 123.99,155.44 121.10,152.08 119.29,148.03 117.79,142.08"/>
    </edge>
    <edge id=":1460011_4" function="internal">
        <lane id=":1460011_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.70" length="7.07" shape="114.86,150.36 115.34,149.62 115.50,148.23 115.32,146.19 114.82,143.49"/>
        <lane id=":1460011_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.41" length="11.60" shape="116.57,153.06 117.84,151.62 118.47,149.30 118.45,146.12 117.79,142.08"/>
    </edge>
    <edge id=":1460011_c0" function="crossing" crossingEdges="1460003#0 -1460003#0">
        <lane id=":1460011_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="122.55,158.75 115.69,147.93" outlineShape="120.86,159.82 114.00,149.01 113.95,148.92 114.00,149.01 114.26,148.50 114.23,147.65 114.03,146.59 113.83,145.84 117.38,146.86 124.23,157.68 123.66,161.32 123.06,160.82 122.19,160.19 121.42,159.80"/>
    </edge>
    <edge id=":1460011_w0" function="walkingarea">
        <lane id=":1460011_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="112.40,146.47 114.00,149.01 114.26,148.50 114.23,147.65 114.03,146.59 113.74,145.49 113.45,144.52"/>
    </edge>
    <edge id=":1460011_w1" function="walkingarea">
        <lane id=":1460011_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="120.86,159.82 122.46,162.35 124.69,162.22 123.93,161.55 123.06,160.82 122.19,160.19 121.42,159.80"/>
    </edge>
    <edge id=":1460016_0" function="internal">
        <lane id=":1460016_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.72" length="7.09" shape="120.65,118.61 121.53,118.77 122.88,118.37 124.69,117.41 126.97,115.89"/>
        <lane id=":1460016_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.43" length="11.61" shape="118.85,121.26 120.69,121.86 123.07,121.53 125.99,120.26 129.44,118.06"/>
    </edge>
    <edge id=":1460016_2" function="internal">
        <lane id=":1460016_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.69" length="7.07" shape="114.99,133.41 115.58,130.73 115.83,128.70 115.72,127.30 115.25,126.55"/>
        <lane id=":1460016_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.77" length="9.79" shape="114.99,133.41 115.54,131.60 116.43,128.51 117.12,125.49 117.05,123.91"/>
    </edge>
    <edge id=":1460016_4" function="internal">
        <lane id=":1460016_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="114.99,133.41 116.77,127.41 118.87,123.20 122.02,119.72 126.97,115.89"/>
        <lane id=":1460016_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="117.91,134.93 119.61,129.02 121.56,125.04 124.56,121.79 129.44,118.06"/>
    </edge>
    <edge id=":1460016_c0" function="crossing" crossingEdges="1460004#0 -1460004#0">
        <lane id=":1460016_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="116.01,129.00 123.21,118.42" outlineShape="114.35,127.87 121.55,117.29 121.61,117.21 121.55,117.29 122.12,117.33 122.90,116.97 123.80,116.37 124.43,115.88 124.86,119.54 117.66,130.12 114.08,131.03 114.30,130.29 114.54,129.24 114.59,128.38"/>
    </edge>
    <edge id=":1460016_w0" function="walkingarea">
        <lane id=":1460016_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="123.24,114.81 121.55,117.29 122.12,117.33 122.90,116.97 123.80,116.37 124.70,115.67 125.48,115.03"/>
    </edge>
    <edge id=":1460016_w1" function="walkingarea">
        <lane id=":1460016_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="114.35,127.87 112.67,130.36 113.65,132.34 113.97,131.38 114.30,130.29 114.54,129.24 114.59,128.38"/>
    </edge>
    <edge id=":1460022_0" function="internal">
        <lane id=":1460022_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.69" length="7.07" shape="158.31,114.49 158.31,115.37 158.94,116.62 160.21,118.23 162.11,120.20"/>
        <lane id=":1460022_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.41" length="11.60" shape="155.39,113.17 155.12,115.08 155.87,117.35 157.63,120.00 160.41,123.01"/>
    </edge>
    <edge id=":1460022_2" function="internal">
        <lane id=":1460022_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.70" length="7.07" shape="142.76,111.47 145.50,111.59 147.54,111.47 148.90,111.12 149.56,110.54"/>
        <lane id=":1460022_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.78" length="9.79" shape="142.76,111.47 144.64,111.69 147.84,112.03 150.92,112.19 152.47,111.85"/>
    </edge>
    <edge id=":1460022_4" function="internal">
        <lane id=":1460022_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="142.76,111.47 148.98,112.17 153.48,113.50 157.46,116.00 162.11,120.20"/>
        <lane id=":1460022_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="141.78,114.61 147.89,115.26 152.14,116.48 155.88,118.86 160.41,123.01"/>
    </edge>
    <edge id=":1460022_c0" function="crossing" crossingEdges="1460005#0 -1460005#0">
        <lane id=":1460022_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="147.28,111.70 158.94,116.97" outlineShape="148.10,109.88 159.77,115.15 159.86,115.19 159.77,115.15 159.83,115.70 160.32,116.41 161.07,117.18 161.65,117.70 158.12,118.79 146.45,113.52 144.93,110.16 145.71,110.25 146.78,110.30 147.64,110.20"/>
    </edge>
    <edge id=":1460022_w0" function="walkingarea">
        <lane id=":1460022_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="162.50,116.38 159.77,115.15 159.83,115.70 160.32,116.41 161.07,117.18 161.92,117.93 162.69,118.58"/>
    </edge>
    <edge id=":1460022_w1" function="walkingarea">
        <lane id=":1460022_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="148.10,109.88 145.37,108.64 143.58,109.97 144.58,110.11 145.71,110.25 146.78,110.30 147.64,110.20"/>
    </edge>
    <edge id=":1460028_0" function="internal">
        <lane id=":1460028_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="184.01,144.41 180.01,144.35"/>
        <lane id=":1460028_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="184.06,141.21 180.06,141.15"/>
    </edge>
    <edge id=":1460028_2" function="internal">
        <lane id=":1460028_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="180.17,134.75 184.17,134.81"/>
        <lane id=":1460028_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="180.12,137.95 184.12,138.01"/>
    </edge>
    <edge id=":1460028_c0" function="crossing" crossingEdges="1460001#1 -1460001#1">
        <lane id=":1460028_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="182.20,133.18 181.98,145.98" outlineShape="184.20,133.21 183.98,146.01 179.95,147.95 179.94,148.95 183.93,149.01 183.98,146.01 179.98,145.95 183.99,146.01 179.98,145.95 180.20,133.15 184.20,133.11 184.25,130.22 180.24,130.15 180.19,133.15"/>
    </edge>
    <edge id=":1460028_c1" function="crossing" crossingEdges="-1460001#0 1460001#0">
        <lane id=":1460028_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="181.99,145.98 182.19,133.18" outlineShape="179.99,145.95 180.19,133.15 184.19,133.21 184.25,130.22 180.24,130.15 180.20,133.05 184.19,133.21 183.99,146.01 183.95,148.01 183.98,146.01"/>
    </edge>
    <edge id=":1460028_w0" function="walkingarea">
        <lane id=":1460028_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="183.99,146.01 179.99,145.95 179.94,148.95 183.93,149.01 183.98,146.01 179.98,145.95"/>
    </edge>
    <edge id=":1460028_w1" function="walkingarea">
        <lane id=":1460028_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="180.20,133.15 184.20,133.21 184.25,130.22 180.24,130.15 180.19,133.15 184.19,133.21"/>
    </edge>
    <edge id=":1460029_w0" function="walkingarea">
        <lane id=":1460029_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="282.27,147.68 282.22,150.68 282.54,131.88 282.49,134.88"/>
    </edge>
    <edge id=":1460031_0" function="internal">
        <lane id=":1460031_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="153.57,179.57 152.04,175.87"/>
        <lane id=":1460031_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="156.52,178.35 155.00,174.65"/>
    </edge>
    <edge id=":1460031_2" function="internal">
        <lane id=":1460031_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="160.92,172.21 162.44,175.91"/>
        <lane id=":1460031_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="157.96,173.43 159.48,177.13"/>
    </edge>
    <edge id=":1460031_c0" function="crossing" crossingEdges="1460002#1 -1460002#1">
        <lane id=":1460031_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="163.16,173.45 151.32,178.33" outlineShape="163.92,175.30 152.09,180.18 150.56,176.48 147.79,177.62 149.31,181.33 152.00,180.22 150.56,176.48 162.39,171.60 163.92,175.30 166.69,174.15 165.17,170.46 162.39,171.60"/>
    </edge>
    <edge id=":1460031_c1" function="crossing" crossingEdges="-1460002#0 1460002#0">
        <lane id=":1460031_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="151.32,178.33 163.16,173.45" outlineShape="150.56,176.48 162.39,171.60 164.01,175.26 166.69,174.15 165.17,170.46 162.39,171.60 163.92,175.30 162.39,171.60 163.92,175.30 152.09,180.18"/>
    </edge>
    <edge id=":1460031_w0" function="walkingarea">
        <lane id=":1460031_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="152.09,180.18 150.56,176.48 147.79,177.62 149.31,181.33 152.09,180.18 150.56,176.48"/>
    </edge>
    <edge id=":1460031_w1" function="walkingarea">
        <lane id=":1460031_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="162.39,171.60 163.92,175.30 166.69,174.15 165.17,170.46 162.39,171.60 163.92,175.30"/>
    </edge>
    <edge id=":1460032_w0" function="walkingarea">
        <lane id=":1460032_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="194.25,282.31 191.48,283.46 208.86,276.28 206.09,277.43"/>
    </edge>
    <edge id=":1460034_0" function="internal">
        <lane id=":1460034_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="112.33,163.31 108.95,165.44"/>
        <lane id=":1460034_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="110.62,160.60 107.24,162.73"/>
    </edge>
    <edge id=":1460034_2" function="internal">
        <lane id=":1460034_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="103.83,157.32 107.21,155.18"/>
        <lane id=":1460034_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="105.53,160.03 108.92,157.89"/>
    </edge>
    <edge id=":1460034_c0" function="crossing" crossingEdges="-1460003#0 1460003#0">
        <lane id=":1460034_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="104.67,154.89 111.49,165.73" outlineShape="106.36,153.83 113.18,164.66 109.86,166.87 111.41,169.33 114.78,167.20 113.18,164.66 109.80,166.79 113.19,164.65 109.80,166.79 102.98,155.96"/>
    </edge>
    <edge id=":1460034_c1" function="crossing" crossingEdges="1460003#1 -1460003#1">
        <lane id=":1460034_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="111.50,165.72 104.66,154.90" outlineShape="109.81,166.79 102.97,155.97 106.35,153.83 104.76,151.29 101.37,153.43 102.92,155.88 106.35,153.83 113.19,164.65 113.23,164.74"/>
    </edge>
    <edge id=":1460034_w0" function="walkingarea">
        <lane id=":1460034_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="113.19,164.65 109.81,166.79 111.41,169.33 114.78,167.20 113.18,164.66 109.80,166.79"/>
    </edge>
    <edge id=":1460034_w1" function="walkingarea">
        <lane id=":1460034_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="102.98,155.96 106.36,153.83 104.76,151.29 101.37,153.43 102.97,155.97 106.35,153.83"/>
    </edge>
    <edge id=":1460035_w0" function="walkingarea">
        <lane id=":1460035_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="-3.42,223.16 -5.02,220.62 5.02,236.52 3.42,233.98"/>
    </edge>
    <edge id=":1460037_0" function="internal">
        <lane id=":1460037_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="107.78,121.47 104.47,119.22"/>
        <lane id=":1460037_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="109.58,118.83 106.27,116.58"/>
    </edge>
    <edge id=":1460037_2" function="internal">
        <lane id=":1460037_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="109.87,111.29 113.17,113.53"/>
        <lane id=":1460037_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="108.07,113.93 111.37,116.18"/>
    </edge>
    <edge id=":1460037_c0" function="crossing" crossingEdges="-1460004#0 1460004#0">
        <lane id=":1460037_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="112.41,111.08 105.23,121.68" outlineShape="114.07,112.21 106.88,122.80 103.57,120.55 101.88,123.03 105.20,125.28 106.82,122.88 103.57,120.55 110.76,109.96 111.89,108.31 110.76,109.96"/>
    </edge>
    <edge id=":1460037_c1" function="crossing" crossingEdges="1460004#1 -1460004#1">
        <lane id=":1460037_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="105.22,121.67 112.42,111.09" outlineShape="103.57,120.55 110.76,109.96 114.07,112.21 110.76,109.96 114.07,112.21 106.88,122.80 103.57,120.55 103.51,120.63"/>
    </edge>
    <edge id=":1460037_w0" function="walkingarea">
        <lane id=":1460037_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="106.88,122.80 103.57,120.55 101.88,123.03 105.20,125.28 106.88,122.80 103.57,120.55"/>
    </edge>
    <edge id=":1460037_w1" function="walkingarea">
        <lane id=":1460037_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="110.76,109.96 114.07,112.21 115.75,109.73 112.45,107.48 110.76,109.96 114.07,112.21"/>
    </edge>
    <edge id=":1460038_w0" function="walkingarea">
        <lane id=":1460038_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="6.71,39.21 8.40,36.73 -2.18,52.27 -0.49,49.79"/>
    </edge>
    <edge id=":1460040_0" function="internal">
        <lane id=":1460040_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="163.68,102.63 162.03,106.27"/>
        <lane id=":1460040_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="160.76,101.31 159.11,104.95"/>
    </edge>
    <edge id=":1460040_2" function="internal">
        <lane id=":1460040_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="153.28,102.31 154.93,98.67"/>
        <lane id=":1460040_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="156.20,103.63 157.85,99.99"/>
    </edge>
    <edge id=":1460040_c0" function="crossing" crossingEdges="1460005#1 -1460005#1">
        <lane id=":1460040_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="152.65,99.83 164.31,105.11" outlineShape="153.48,98.01 165.13,103.29 163.48,106.93 166.22,108.17 167.87,104.53 165.23,103.33 163.48,106.93 151.83,101.65 150.00,100.82 151.83,101.65"/>
    </edge>
    <edge id=":1460040_c1" function="crossing" crossingEdges="-1460005#0 1460005#0">
        <lane id=":1460040_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="164.31,105.11 152.65,99.83" outlineShape="163.48,106.93 151.83,101.65 153.39,97.97 150.74,96.77 149.09,100.41 151.83,101.65 153.48,98.01 151.83,101.65 153.48,98.01 165.13,103.29 163.48,106.93 166.22,108.17 167.87,104.53 165.13,103.29"/>
    </edge>
    <edge id=":1460040_w0" function="walkingarea">
        <lane id=":1460040_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="165.13,103.29 163.48,106.93 166.22,108.17 167.87,104.53 165.13,103.29 163.48,106.93"/>
    </edge>
    <edge id=":1460040_w1" function="walkingarea">
        <lane id=":1460040_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="151.83,101.65 153.48,98.01 150.74,96.77 149.09,100.41 151.83,101.65 153.48,98.01"/>
    </edge>
    <edge id=":1460041_w0" function="walkingarea">
        <lane id=":1460041_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="210.74,2.64 213.47,3.88 196.35,-3.88 199.08,-2.64"/>
    </edge>

    <edge id="-1460001#0" from="1460028" to="1460000" name="Via heldout 01 2" priority="12" type="highway.primary" shape="182.09,139.58 174.06,139.45 168.05,139.35">
        <lane id="-1460001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.08" width="3.00" shape="179.96,147.45 173.93,147.35 170.88,147.30"/>
        <lane id="-1460001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.08" shape="180.01,144.35 173.98,144.25 170.93,144.20"/>
        <lane id="-1460001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.08" shape="180.06,141.15 174.03,141.05 170.98,141.00"/>
    </edge>
    <edge id="-1460001#1" from="1460029" to="1460028" name="Via heldout 01 2" priority="12" type="highway.primary">
        <lane id="-1460001#1_0" index="0" allow="pedestrian" speed="13.89" length="98.30" width="3.00" shape="282.25,149.18 183.96,147.51"/>
        <lane id="-1460001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="98.30" shape="282.30,146.08 184.01,144.41"/>
        <lane id="-1460001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="98.30" shape="282.35,142.88 184.06,141.21"/>
    </edge>
    <edge id="-1460002#0" from="1460031" to="1460005" name="Via heldout 01 3" priority="12" type="highway.primary" shape="157.24,175.89 154.19,168.49 151.90,162.95">
        <lane id="-1460002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.00" width="3.00" shape="149.17,177.05 146.89,171.50 145.74,168.73"/>
        <lane id="-1460002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.00" shape="152.04,175.87 149.75,170.32 148.61,167.55"/>
        <lane id="-1460002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.00" shape="155.00,174.65 152.71,169.10 151.56,166.33"/>
    </edge>
    <edge id="-1460002#1" from="1460032" to="1460031" name="Via heldout 01 3" priority="12" type="highway.primary">
        <lane id="-1460002#1_0" index="0" allow="pedestrian" speed="13.89" length="110.49" width="3.00" shape="192.87,282.88 150.70,180.75"/>
        <lane id="-1460002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.49" shape="195.73,281.70 153.57,179.57"/>
        <lane id="-1460002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.49" shape="198.69,280.48 156.52,178.35"/>
    </edge>
    <edge id="-1460003#0" from="1460034" to="1460011" name="Via heldout 01 4" priority="12" type="highway.primary" shape="108.08,160.31 114.86,156.04 119.94,152.82">
        <lane id="-1460003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.04" width="3.00" shape="105.56,152.56 110.64,149.36 113.20,147.74"/>
        <lane id="-1460003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.04" shape="107.21,155.18 112.30,151.98 114.86,150.36"/>
        <lane id="-1460003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.04" shape="108.92,157.89 114.01,154.69 116.57,153.06"/>
    </edge>
    <edge id="-1460003#1" from="1460035" to="1460034" name="Via heldout 01 4" priority="12" type="highway.primary">
        <lane id="-1460003#1_0" index="0" allow="pedestrian" speed="13.89" length="125.83" width="3.00" shape="-4.22,221.89 102.17,154.70"/>
        <lane id="-1460003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.83" shape="-2.56,224.51 103.83,157.32"/>
        <lane id="-1460003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.83" shape="-0.85,227.22 105.53,160.03"/>
    </edge>
    <edge id="-1460004#0" from="1460037" to="1460016" name="Via heldout 01 5" priority="12" type="highway.primary" shape="108.82,116.38 115.45,120.88 120.42,124.26">
        <lane id="-1460004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.04" width="3.00" shape="114.91,110.97 119.89,114.35 122.40,116.05"/>
        <lane id="-1460004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.04" shape="113.17,113.53 118.15,116.91 120.65,118.61"/>
        <lane id="-1460004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.04" shape="111.37,116.18 116.35,119.56 118.85,121.26"/>
    </edge>
    <edge id="-1460004#1" from="1460038" to="1460037" name="Via heldout 01 5" priority="12" type="highway.primary">
        <lane id="-1460004#1_0" index="0" allow="pedestrian" speed="13.89" length="125.83" width="3.00" shape="7.55,37.97 111.61,108.72"/>
        <lane id="-1460004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.83" shape="5.81,40.53 109.87,111.29"/>
        <lane id="-1460004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.83" shape="4.01,43.18 108.07,113.93"/>
    </edge>
    <edge id="-1460005#0" from="1460040" to="1460022" name="Via heldout 01 6" priority="12" type="highway.primary" shape="158.48,102.47 155.18,109.75 152.71,115.22">
        <lane id="-1460005#0_0" index="0" allow="pedestrian" speed="13.89" length="9.02" width="3.00" shape="164.85,107.55 162.38,113.01 161.13,115.76"/>
        <lane id="-1460005#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.02" shape="162.03,106.27 159.55,111.73 158.31,114.49"/>
        <lane id="-1460005#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.02" shape="159.11,104.95 156.64,110.41 155.39,113.17"/>
    </edge>
    <edge id="-1460005#1" from="1460041" to="1460040" name="Via heldout 01 6" priority="12" type="highway.primary">
        <lane id="-1460005#1_0" index="0" allow="pedestrian" speed="13.89" length="110.50" width="3.00" shape="212.11,3.26 166.50,103.91"/>
        <lane id="-1460005#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.50" shape="209.28,1.98 163.68,102.63"/>
        <lane id="-1460005#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.50" shape="206.37,0.66 160.76,101.31"/>
    </edge>
    <edge id="1460000#0" from="1460000" to="1460005" name="Rotatoria Via heldout 01 1" priority="11" type="highway.secondary" spreadType="center" shape="168.05,139.35 167.24,145.33 165.07,150.96 161.67,155.95 157.19,160.02 151.90,162.95">
        <lane id="1460000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.72" shape="167.18,149.95 166.50,151.71 162.89,157.01 161.47,158.30"/>
        <lane id="1460000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.72" shape="163.92,149.50 163.64,150.21 160.45,154.89 159.87,155.43"/>
    </edge>
    <edge id="1460000#1" from="1460005" to="1460011" name="Rotatoria Via heldout 01 1" priority="11" type="highway.secondary" spreadType="center" shape="151.90,162.95 146.07,164.58 140.02,164.83 134.07,163.68 128.55,161.20 123.75,157.51 119.94,152.82">
        <lane id="1460000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.84" shape="141.83,166.36 139.90,166.44 133.58,165.22 127.72,162.58 126.20,161.41"/>
        <lane id="1460000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.84" shape="140.95,163.19 140.14,163.22 134.56,162.14 129.38,159.82 128.75,159.33"/>
    </edge>
    <edge id="1460000#2" from="1460011" to="1460016" name="Rotatoria Via heldout 01 1" priority="11" type="highway.secondary" spreadType="center" shape="119.94,152.82 117.32,147.39 116.02,141.49 116.12,135.46 117.62,129.60 120.42,124.26">
        <lane id="1460000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.69" shape="114.82,143.49 114.42,141.65 114.52,135.25 114.99,133.41"/>
        <lane id="1460000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.69" shape="117.79,142.08 117.62,141.33 117.72,135.67 117.91,134.93"/>
    </edge>
    <edge id="1460000#3" from="1460016" to="1460022" name="Rotatoria Via heldout 01 1" priority="11" type="highway.secondary" spreadType="center" shape="120.42,124.26 124.39,119.71 129.31,116.18 134.91,113.89 140.89,112.94 146.93,113.39 152.71,115.22">
        <lane id="1460000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.84" shape="126.97,115.89 128.53,114.77 134.48,112.34 140.82,111.33 142.76,111.47"/>
        <lane id="1460000#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.84" shape="129.44,118.06 130.09,117.59 135.34,115.44 140.96,114.55 141.78,114.61"/>
    </edge>
    <edge id="1460000#4" from="1460022" to="1460000" name="Rotatoria Via heldout 01 1" priority="11" type="highway.secondary" spreadType="center" shape="152.71,115.22 157.89,118.33 162.23,122.55 165.47,127.64 167.45,133.35 168.05,139.35">
        <lane id="1460000#4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.72" shape="162.11,120.20 163.48,121.53 166.92,126.94 167.54,128.73"/>
        <lane id="1460000#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.72" shape="160.41,123.01 160.98,123.57 164.02,128.34 164.27,129.06"/>
    </edge>
    <edge id="1460001#0" from="1460000" to="1460028" name="Via heldout 01 2" priority="12" type="highway.primary" shape="168.05,139.35 174.06,139.45 182.09,139.58">
        <lane id="1460001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.08" width="3.00" shape="171.14,131.50 174.19,131.55 180.22,131.65"/>
        <lane id="1460001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.08" shape="171.09,134.60 174.14,134.65 180.17,134.75"/>
        <lane id="1460001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.08" shape="171.04,137.80 174.09,137.85 180.12,137.95"/>
    </edge>
    <edge id="1460001#1" from="1460028" to="1460029" name="Via heldout 01 2" priority="12" type="highway.primary">
        <lane id="1460001#1_0" index="0" allow="pedestrian" speed="13.89" length="98.30" width="3.00" shape="184.22,131.72 282.51,133.38"/>
        <lane id="1460001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="98.30" shape="184.17,134.81 282.46,136.48"/>
        <lane id="1460001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="98.30" shape="184.12,138.01 282.41,139.68"/>
    </edge>
    <edge id="1460002#0" from="1460005" to="1460031" name="Via heldout 01 3" priority="12" type="highway.primary" shape="151.90,162.95 154.19,168.49 157.24,175.89">
        <lane id="1460002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.01" width="3.00" shape="160.34,162.70 161.49,165.48 163.78,171.03"/>
        <lane id="1460002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.01" shape="157.48,163.88 158.63,166.66 160.92,172.21"/>
        <lane id="1460002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.01" shape="154.52,165.10 155.67,167.88 157.96,173.43"/>
    </edge>
    <edge id="1460002#1" from="1460031" to="1460032" name="Via heldout 01 3" priority="12" type="highway.primary">
        <lane id="1460002#1_0" index="0" allow="pedestrian" speed="13.89" length="110.49" width="3.00" shape="165.31,174.72 207.47,276.86"/>
        <lane id="1460002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.49" shape="162.44,175.91 204.61,278.04"/>
        <lane id="1460002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.49" shape="159.48,177.13 201.65,279.26"/>
    </edge>
    <edge id="1460003#0" from="1460011" to="1460034" name="Via heldout 01 4" priority="12" type="highway.primary" shape="119.94,152.82 114.86,156.04 108.08,160.31">
        <lane id="1460003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.07" width="3.00" shape="121.66,161.08 119.08,162.72 113.98,165.93"/>
        <lane id="1460003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.07" shape="120.00,158.47 117.42,160.10 112.33,163.31"/>
        <lane id="1460003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.07" shape="118.29,155.76 115.71,157.39 110.62,160.60"/>
    </edge>
    <edge id="1460003#1" from="1460034" to="1460035" name="Via heldout 01 4" priority="12" type="highway.primary">
        <lane id="1460003#1_0" index="0" allow="pedestrian" speed="13.89" length="125.83" width="3.00" shape="110.61,168.06 4.22,235.25"/>
        <lane id="1460003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.83" shape="108.95,165.44 2.56,232.63"/>
        <lane id="1460003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.83" shape="107.24,162.73 0.85,229.92"/>
    </edge>
    <edge id="1460004#0" from="1460016" to="1460037" name="Via heldout 01 5" priority="12" type="highway.primary" shape="120.42,124.26 115.45,120.88 108.82,116.38">
        <lane id="1460004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.04" width="3.00" shape="113.51,129.11 111.01,127.41 106.04,124.04"/>
        <lane id="1460004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.04" shape="115.25,126.55 112.75,124.85 107.78,121.47"/>
        <lane id="1460004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.04" shape="117.05,123.91 114.55,122.20 109.58,118.83"/>
    </edge>
    <edge id="1460004#1" from="1460037" to="1460038" name="Via heldout 01 5" priority="12" type="highway.primary">
        <lane id="1460004#1_0" index="0" allow="pedestrian" speed="13.89" length="125.83" width="3.00" shape="102.72,121.79 -1.33,51.03"/>
        <lane id="1460004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.83" shape="104.47,119.22 0.41,48.47"/>
        <lane id="1460004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="125.83" shape="106.27,116.58 2.21,45.82"/>
    </edge>
    <edge id="1460005#0" from="1460022" to="1460040" name="Via heldout 01 6" priority="12" type="highway.primary" shape="152.71,115.22 155.18,109.75 158.48,102.47">
        <lane id="1460005#0_0" index="0" allow="pedestrian" speed="13.89" length="9.03" width="3.00" shape="146.73,109.26 147.98,106.49 150.46,101.03"/>
        <lane id="1460005#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.03" shape="149.56,110.54 150.81,107.77 153.28,102.31"/>
        <lane id="1460005#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.03" shape="152.47,111.85 153.72,109.09 156.20,103.63"/>
    </edge>
    <edge id="1460005#1" from="1460040" to="1460041" name="Via heldout 01 6" priority="12" type="highway.primary">
        <lane id="1460005#1_0" index="0" allow="pedestrian" speed="13.89" length="110.50" width="3.00" shape="152.11,97.39 197.71,-3.26"/>
        <lane id="1460005#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.50" shape="154.93,98.67 200.54,-1.98"/>
        <lane id="1460005#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.50" shape="157.85,99.99 203.45,-0.66"/>
    </edge>

    <junction id="1460000" type="priority" x="168.05" y="139.35" incLanes="-1460001#0_0 -1460001#0_1 -1460001#0_2 1460000#4_0 1460000#4_1 :1460000_w1_0" intLanes=":1460000_0_0 :1460000_0_1 :1460000_2_0 :1460000_2_1 :1460000_4_0 :1460000_4_1 :1460000_c0_0" shape="170.85,148.80 171.17,130.00 170.28,129.83 169.92,129.63 169.62,129.35 169.37,128.99 169.18,128.56 162.64,129.23 164.00,133.36 164.81,136.56 165.05,139.30 164.71,142.02 163.80,145.20 162.29,149.27 168.80,150.17 169.27,149.40 169.59,149.13 169.95,148.94 170.38,148.83">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1460005" type="priority" x="151.90" y="162.95" incLanes="-1460002#0_0 -1460002#0_1 -1460002#0_2 1460000#0_0 1460000#0_1 :1460005_w1_0" intLanes=":1460005_0_0 :1460005_0_1 :1460005_2_0 :1460005_2_1 :1460005_4_0 :1460005_4_1 :1460005_c0_0" shape="144.36,169.31 161.73,162.13 161.54,161.24 161.58,160.83 161.71,160.44 161.94,160.08 162.27,159.73 159.07,153.99 155.81,156.87 153.19,158.87 150.77,160.17 148.13,160.95 144.85,161.37 140.52,161.61 142.27,167.94 143.17,168.06 143.54,168.25 143.86,168.52 144.13,168.87">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1460011" type="priority" x="119.94" y="152.82" incLanes="1460000#1_0 1460000#1_1 -1460003#0_0 -1460003#0_1 -1460003#0_2 :1460011_w1_0" intLanes=":1460011_0_0 :1460011_0_1 :1460011_2_0 :1460011_2_1 :1460011_4_0 :1460011_4_1 :1460011_c0_0" shape="124.93,162.45 130.02,158.29 126.61,155.60 124.18,153.36 122.47,151.21 121.25,148.75 120.26,145.60 119.27,141.37 113.34,144.20 113.38,145.11 113.27,145.50 113.07,145.86 112.78,146.19 112.40,146.47 122.46,162.35 123.30,162.00 123.72,161.97 124.13,162.04 124.53,162.20">
        <request index="0" response="1000000" foes="1000000" cont="0"/>
        <request index="1" response="1000000" foes="1000000" cont="0"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="0000000" foes="0100000" cont="0"/>
        <request index="4" response="1000100" foes="1000100" cont="0"/>
        <request index="5" response="1001100" foes="1001100" cont="0"/>
        <request index="6" response="0000000" foes="0110011" cont="0"/>
    </junction>
    <junction id="1460016" type="priority" x="120.42" y="124.26" incLanes="-1460004#0_0 -1460004#0_1 -1460004#0_2 1460000#2_0 1460000#2_1 :1460016_w1_0" intLanes=":1460016_0_0 :1460016_0_1 :1460016_2_0 :1460016_2_1 :1460016_4_0 :1460016_4_1 :1460016_c0_0" shape="130.67,119.14 125.74,114.80 124.92,115.19 124.50,115.24 124.09,115.20 123.66,115.05 123.24,114.81 112.67,130.36 113.31,130.99 113.50,131.35 113.60,131.75 113.61,132.18 113.54,132.65 119.37,135.69 120.50,131.50 121.59,128.38 122.90,125.96 124.68,123.87 127.18,121.72">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1460022" type="priority" x="152.71" y="115.22" incLanes="-1460005#0_0 -1460005#0_1 -1460005#0_2 1460000#3_0 1460000#3_1 :1460022_w1_0" intLanes=":1460022_0_0 :1460022_0_1 :1460022_2_0 :1460022_2_1 :1460022_4_0 :1460022_4_1 :1460022_c0_0" shape="159.56,124.42 162.96,118.79 162.43,118.06 162.31,117.67 162.28,117.26 162.34,116.83 162.50,116.38 145.37,108.64 144.85,109.40 144.53,109.65 144.15,109.82 143.72,109.90 143.25,109.91 141.28,116.18 145.61,116.56 148.87,117.09 151.48,117.96 153.85,119.34 156.40,121.43">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1460028" type="priority" x="182.09" y="139.58" incLanes="-1460001#1_0 -1460001#1_1 -1460001#1_2 1460001#0_0 1460001#0_1 1460001#0_2 :1460028_w1_0 :1460028_w0_0" intLanes=":1460028_0_0 :1460028_0_1 :1460028_2_0 :1460028_2_1 :1460028_c0_0 :1460028_c1_0" shape="183.93,149.01 184.25,130.22 180.24,130.15 179.94,148.95">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1460029" type="dead_end" x="282.38" y="141.28" incLanes="1460001#1_0 1460001#1_1 1460001#1_2" intLanes="" shape="282.38,141.28 282.54,131.88 282.38,141.28"/>
    <junction id="1460031" type="priority" x="157.24" y="175.89" incLanes="-1460002#1_0 -1460002#1_1 -1460002#1_2 1460002#0_0 1460002#0_1 1460002#0_2 :1460031_w1_0 :1460031_w0_0" intLanes=":1460031_0_0 :1460031_0_1 :1460031_2_0 :1460031_2_1 :1460031_c0_0 :1460031_c1_0" shape="149.31,181.33 166.69,174.15 165.17,170.46 147.79,177.62">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1460032" type="dead_end" x="200.17" y="279.87" incLanes="1460002#1_0 1460002#1_1 1460002#1_2" intLanes="" shape="200.17,279.87 208.86,276.28 200.17,279.87"/>
    <junction id="1460034" type="priority" x="108.08" y="160.31" incLanes="1460003#0_0 1460003#0_1 1460003#0_2 -1460003#1_0 -1460003#1_1 -1460003#1_2 :1460034_w1_0 :1460034_w0_0" intLanes=":1460034_0_0 :1460034_0_1 :1460034_2_0 :1460034_2_1 :1460034_c0_0 :1460034_c1_0" shape="114.78,167.20 104.76,151.29 101.37,153.43 111.41,169.33">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1460035" type="dead_end" x="0.00" y="228.57" incLanes="1460003#1_0 1460003#1_1 1460003#1_2" intLanes="" shape="0.00,228.57 5.02,236.52 0.00,228.57"/>
    <junction id="1460037" type="priority" x="108.82" y="116.38" incLanes="1460004#0_0 1460004#0_1 1460004#0_2 -1460004#1_0 -1460004#1_1 -1460004#1_2 :1460037_w1_0 :1460037_w0_0" intLanes=":1460037_0_0 :1460037_0_1 :1460037_2_0 :1460037_2_1 :1460037_c0_0 :1460037_c1_0" shape="105.20,125.28 115.75,109.73 112.45,107.48 101.88,123.03">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1460038" type="dead_end" x="3.11" y="44.50" incLanes="1460004#1_0 1460004#1_1 1460004#1_2" intLanes="" shape="3.11,44.50 -2.18,52.27 3.11,44.50"/>
    <junction id="1460040" type="priority" x="158.48" y="102.47" incLanes="-1460005#1_0 -1460005#1_1 -1460005#1_2 1460005#0_0 1460005#0_1 1460005#0_2 :1460040_w1_0 :1460040_w0_0" intLanes=":1460040_0_0 :1460040_0_1 :1460040_2_0 :1460040_2_1 :1460040_c0_0 :1460040_c1_0" shape="167.87,104.53 150.74,96.77 149.09,100.41 166.22,108.17">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1460041" type="dead_end" x="204.91" y="0.00" incLanes="1460005#1_0 1460005#1_1 1460005#1_2" intLanes="" shape="204.91,-0.00 196.35,-3.88 204.91,-0.00"/>

    <connection from="-1460001#0" to="1460000#0" fromLane="1" toLane="0" via=":1460000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460001#0" to="1460000#0" fromLane="2" toLane="1" via=":1460000_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460001#1" to="-1460001#0" fromLane="1" toLane="1" via=":1460028_0_0" dir="s" state="M"/>
    <connection from="-1460001#1" to="-1460001#0" fromLane="2" toLane="2" via=":1460028_0_1" dir="s" state="M"/>
    <connection from="-1460002#0" to="1460000#1" fromLane="1" toLane="0" via=":1460005_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460002#0" to="1460000#1" fromLane="2" toLane="1" via=":1460005_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460002#1" to="-1460002#0" fromLane="1" toLane="1" via=":1460031_0_0" dir="s" state="M"/>
    <connection from="-1460002#1" to="-1460002#0" fromLane="2" toLane="2" via=":1460031_0_1" dir="s" state="M"/>
    <connection from="-1460003#0" to="1460000#2" fromLane="1" toLane="0" via=":1460011_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460003#0" to="1460000#2" fromLane="2" toLane="1" via=":1460011_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460003#1" to="-1460003#0" fromLane="1" toLane="1" via=":1460034_2_0" dir="s" state="M"/>
    <connection from="-1460003#1" to="-1460003#0" fromLane="2" toLane="2" via=":1460034_2_1" dir="s" state="M"/>
    <connection from="-1460004#0" to="1460000#3" fromLane="1" toLane="0" via=":1460016_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460004#0" to="1460000#3" fromLane="2" toLane="1" via=":1460016_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460004#1" to="-1460004#0" fromLane="1" toLane="1" via=":1460037_2_0" dir="s" state="M"/>
    <connection from="-1460004#1" to="-1460004#0" fromLane="2" toLane="2" via=":1460037_2_1" dir="s" state="M"/>
    <connection from="-1460005#0" to="1460000#4" fromLane="1" toLane="0" via=":1460022_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460005#0" to="1460000#4" fromLane="2" toLane="1" via=":1460022_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460005#1" to="-1460005#0" fromLane="1" toLane="1" via=":1460040_0_0" dir="s" state="M"/>
    <connection from="-1460005#1" to="-1460005#0" fromLane="2" toLane="2" via=":1460040_0_1" dir="s" state="M"/>
    <connection from="1460000#0" to="1460002#0" fromLane="0" toLane="1" via=":1460005_2_0" dir="r" state="m"/>
    <connection from="1460000#0" to="1460002#0" fromLane="0" toLane="2" via=":1460005_2_1" dir="r" state="m"/>
    <connection from="1460000#0" to="1460000#1" fromLane="0" toLane="0" via=":1460005_4_0" dir="s" state="M"/>
    <connection from="1460000#0" to="1460000#1" fromLane="1" toLane="1" via=":1460005_4_1" dir="s" state="M"/>
    <connection from="1460000#1" to="1460003#0" fromLane="0" toLane="1" via=":1460011_0_0" dir="r" state="m"/>
    <connection from="1460000#1" to="1460003#0" fromLane="0" toLane="2" via=":1460011_0_1" dir="r" state="m"/>
    <connection from="1460000#1" to="1460000#2" fromLane="0" toLane="0" via=":1460011_2_0" dir="s" state="M"/>
    <connection from="1460000#1" to="1460000#2" fromLane="1" toLane="1" via=":1460011_2_1" dir="s" state="M"/>
    <connection from="1460000#2" to="1460004#0" fromLane="0" toLane="1" via=":1460016_2_0" dir="r" state="m"/>
    <connection from="1460000#2" to="1460004#0" fromLane="0" toLane="2" via=":1460016_2_1" dir="r" state="m"/>
    <connection from="1460000#2" to="1460000#3" fromLane="0" toLane="0" via=":1460016_4_0" dir="s" state="M"/>
    <connection from="1460000#2" to="1460000#3" fromLane="1" toLane="1" via=":1460016_4_1" dir="s" state="M"/>
    <connection from="1460000#3" to="1460005#0" fromLane="0" toLane="1" via=":1460022_2_0" dir="r" state="m"/>
    <connection from="1460000#3" to="1460005#0" fromLane="0" toLane="2" via=":1460022_2_1" dir="r" state="m"/>
    <connection from="1460000#3" to="1460000#4" fromLane="0" toLane="0" via=":1460022_4_0" dir="s" state="M"/>
    <connection from="1460000#3" to="1460000#4" fromLane="1" toLane="1" via=":1460022_4_1" dir="s" state="M"/>
    <connection from="1460000#4" to="1460001#0" fromLane="0" toLane="1" via=":1460000_2_0" dir="r" state="m"/>
    <connection from="1460000#4" to="1460001#0" fromLane="0" toLane="2" via=":1460000_2_1" dir="r" state="m"/>
    <connection from="1460000#4" to="1460000#0" fromLane="0" toLane="0" via=":1460000_4_0" dir="s" state="M"/>
    <connection from="1460000#4" to="1460000#0" fromLane="1" toLane="1" via=":1460000_4_1" dir="s" state="M"/>
    <connection from="1460001#0" to="1460001#1" fromLane="1" toLane="1" via=":1460028_2_0" dir="s" state="M"/>
    <connection from="1460001#0" to="1460001#1" fromLane="2" toLane="2" via=":1460028_2_1" dir="s" state="M"/>
    <connection from="1460002#0" to="1460002#1" fromLane="1" toLane="1" via=":1460031_2_0" dir="s" state="M"/>
    <connection from="1460002#0" to="1460002#1" fromLane="2" toLane="2" via=":1460031_2_1" dir="s" state="M"/>
    <connection from="1460003#0" to="1460003#1" fromLane="1" toLane="1" via=":1460034_0_0" dir="s" state="M"/>
    <connection from="1460003#0" to="1460003#1" fromLane="2" toLane="2" via=":1460034_0_1" dir="s" state="M"/>
    <connection from="1460004#0" to="1460004#1" fromLane="1" toLane="1" via=":1460037_0_0" dir="s" state="M"/>
    <connection from="1460004#0" to="1460004#1" fromLane="2" toLane="2" via=":1460037_0_1" dir="s" state="M"/>
    <connection from="1460005#0" to="1460005#1" fromLane="1" toLane="1" via=":1460040_2_0" dir="s" state="M"/>
    <connection from="1460005#0" to="1460005#1" fromLane="2" toLane="2" via=":1460040_2_1" dir="s" state="M"/>

    <connection from=":1460000_0" to="1460000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1460000_0" to="1460000#0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1460000_2" to="1460001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1460000_2" to="1460001#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1460000_4" to="1460000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460000_4" to="1460000#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1460005_0" to="1460000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1460005_0" to="1460000#1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1460005_2" to="1460002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1460005_2" to="1460002#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1460005_4" to="1460000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460005_4" to="1460000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1460011_0" to="1460003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1460011_0" to="1460003#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1460011_2" to="1460000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460011_2" to="1460000#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1460011_4" to="1460000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1460011_4" to="1460000#2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1460016_0" to="1460000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1460016_0" to="1460000#3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1460016_2" to="1460004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1460016_2" to="1460004#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1460016_4" to="1460000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460016_4" to="1460000#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1460022_0" to="1460000#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1460022_0" to="1460000#4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1460022_2" to="1460005#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1460022_2" to="1460005#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1460022_4" to="1460000#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460022_4" to="1460000#4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1460028_0" to="-1460001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460028_0" to="-1460001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1460028_2" to="1460001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460028_2" to="1460001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1460031_0" to="-1460002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460031_0" to="-1460002#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1460031_2" to="1460002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460031_2" to="1460002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1460034_0" to="1460003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460034_0" to="1460003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1460034_2" to="-1460003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460034_2" to="-1460003#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1460037_0" to="1460004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460037_0" to="1460004#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1460037_2" to="-1460004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460037_2" to="-1460004#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1460040_0" to="-1460005#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460040_0" to="-1460005#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1460040_2" to="1460005#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460040_2" to="1460005#1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1460000_c0" to=":1460000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460001#0" to=":1460000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460000_w1" to=":1460000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460000_w1" to="1460001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460005_c0" to=":1460005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460002#0" to=":1460005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460005_w1" to=":1460005_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460005_w1" to="1460002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460011_c0" to=":1460011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460003#0" to=":1460011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460011_w1" to=":1460011_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460011_w1" to="1460003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460016_c0" to=":1460016_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460004#0" to=":1460016_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460016_w1" to=":1460016_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460016_w1" to="1460004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460022_c0" to=":1460022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460005#0" to=":1460022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460022_w1" to=":1460022_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460022_w1" to="1460005#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460028_c0" to=":1460028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460028_c1" to=":1460028_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460028_w0" to=":1460028_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460028_w0" to="-1460001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460001#1" to=":1460028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460028_w1" to=":1460028_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460028_w1" to="1460001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460001#0" to=":1460028_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460029_w0" to="-1460001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460001#1" to=":1460029_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460031_c0" to=":1460031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460031_c1" to=":1460031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460031_w0" to=":1460031_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460031_w0" to="-1460002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460002#1" to=":1460031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460031_w1" to=":1460031_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460031_w1" to="1460002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460002#0" to=":1460031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460032_w0" to="-1460002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460002#1" to=":1460032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460034_c0" to=":1460034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460034_c1" to=":1460034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460034_w0" to=":1460034_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460034_w0" to="1460003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460003#0" to=":1460034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460034_w1" to=":1460034_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460034_w1" to="-1460003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460003#1" to=":1460034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460035_w0" to="-1460003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460003#1" to=":1460035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460037_c0" to=":1460037_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460037_c1" to=":1460037_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460037_w0" to=":1460037_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460037_w0" to="1460004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460004#0" to=":1460037_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460037_w1" to=":1460037_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460037_w1" to="-1460004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460004#1" to=":1460037_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460038_w0" to="-1460004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460004#1" to=":1460038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460040_c0" to=":1460040_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460040_c1" to=":1460040_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460040_w0" to=":1460040_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460040_w0" to="-1460005#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460005#1" to=":1460040_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460040_w1" to=":1460040_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460040_w1" to="1460005#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460005#0" to=":1460040_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460041_w0" to="-1460005#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460005#1" to=":1460041_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1460000 1460005 1460011 1460016 1460022" edges="1460000#0 1460000#1 1460000#2 1460000#3 1460000#4"/>

</net>
