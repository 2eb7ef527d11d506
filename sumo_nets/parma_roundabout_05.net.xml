<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_05, osm/parma.osm cropped to bbox 10.3207340,44.7993120,10.3245380,44.8020120, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604462.33,-4961518.69" convBoundary="0.00,0.00,282.94,279.88" origBoundary="10.320861,44.799402,10.324412,44.801922" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1290000_0" function="internal">
        <lane id=":1290000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.97" length="6.91" shape="164.74,141.00 163.79,141.75 162.62,143.48 161.55,145.38 160.90,146.64"/>
    </edge>
    <edge id=":1290000_1" function="internal">
        <lane id=":1290000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.99" length="6.93" shape="161.13,132.03 162.36,134.55 163.38,136.35 164.19,137.43 164.80,137.80"/>
    </edge>
    <edge id=":1290000_2" function="internal">
        <lane id=":1290000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.13" shape="161.13,132.03 162.40,135.71 162.78,139.37 162.28,143.01 160.90,146.64"/>
    </edge>
    <edge id=":1290000_c0" function="crossing" crossingEdges="1290001#0 -1290001#0">
        <lane id=":1290000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="162.83,136.16 162.72,142.56" outlineShape="164.82,136.20 164.72,142.60 164.72,142.70 164.72,142.60 164.23,142.88 163.75,143.63 163.32,144.64 163.05,145.38 160.72,142.53 160.83,136.13 163.24,133.35 163.48,134.11 163.89,135.14 164.34,135.90"/>
    </edge>
    <edge id=":1290000_w0" function="walkingarea">
        <lane id=":1290000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="164.67,145.60 164.72,142.60 164.23,142.88 163.75,143.63 163.32,144.64 162.93,145.72 162.59,146.70"/>
    </edge>
    <edge id=":1290000_w1" function="walkingarea">
        <lane id=":1290000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="164.82,136.20 164.87,133.20 162.82,132.03 163.13,133.01 163.48,134.11 163.89,135.14 164.34,135.90"/>
    </edge>
    <edge id=":1290004_0" function="internal">
        <lane id=":1290004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.99" length="6.95" shape="148.83,160.39 148.28,159.94 146.98,159.53 144.94,159.17 142.16,158.86"/>
    </edge>
    <edge id=":1290004_1" function="internal">
        <lane id=":1290004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.97" length="6.93" shape="155.86,153.75 153.96,155.81 152.65,157.41 151.94,158.57 151.82,159.27"/>
    </edge>
    <edge id=":1290004_2" function="internal">
        <lane id=":1290004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.13" shape="155.86,153.75 152.89,156.26 149.62,157.95 146.04,158.82 142.16,158.86"/>
    </edge>
    <edge id=":1290004_c0" function="crossing" crossingEdges="1290002#0 -1290002#0">
        <lane id=":1290004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="152.62,156.83 146.63,159.09" outlineShape="153.32,158.70 147.33,160.96 147.24,160.99 147.33,160.96 146.88,160.60 146.02,160.43 144.91,160.39 144.11,160.41 145.92,157.21 151.91,154.96 155.38,156.20 154.77,156.70 153.97,157.45 153.42,158.15"/>
    </edge>
    <edge id=":1290004_w0" function="walkingarea">
        <lane id=":1290004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="144.52,162.01 147.33,160.96 146.88,160.60 146.02,160.43 144.91,160.39 143.76,160.42 142.73,160.46"/>
    </edge>
    <edge id=":1290004_w1" function="walkingarea">
        <lane id=":1290004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="153.32,158.70 156.13,157.65 156.47,155.33 155.67,155.97 154.77,156.70 153.97,157.45 153.42,158.15"/>
    </edge>
    <edge id=":1290008_0" function="internal">
        <lane id=":1290008_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.99" length="6.94" shape="133.65,156.78 131.03,155.77 129.06,155.15 127.73,154.91 127.03,155.05"/>
    </edge>
    <edge id=":1290008_1" function="internal">
        <lane id=":1290008_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.13" shape="133.65,156.78 130.22,154.95 127.45,152.53 125.33,149.51 123.87,145.91"/>
    </edge>
    <edge id=":1290008_2" function="internal">
        <lane id=":1290008_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.98" length="6.93" shape="124.89,152.67 125.11,151.99 125.01,150.64 124.60,148.62 123.87,145.91"/>
    </edge>
    <edge id=":1290008_c0" function="crossing" crossingEdges="1290003#0 -1290003#0">
        <lane id=":1290008_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="129.59,154.91 125.31,150.14" outlineShape="128.10,156.24 123.82,151.48 123.76,151.40 123.82,151.48 123.99,150.93 123.83,150.07 123.46,149.03 123.15,148.30 126.80,148.81 131.08,153.57 131.20,157.24 130.50,156.86 129.51,156.38 128.66,156.13"/>
    </edge>
    <edge id=":1290008_w0" function="walkingarea">
        <lane id=":1290008_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="121.82,149.25 123.82,151.48 123.99,150.93 123.83,150.07 123.46,149.03 123.01,147.97 122.59,147.03"/>
    </edge>
    <edge id=":1290008_w1" function="walkingarea">
        <lane id=":1290008_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="128.10,156.24 130.10,158.48 132.41,157.93 131.51,157.42 130.50,156.86 129.51,156.38 128.66,156.13"/>
    </edge>
    <edge id=":1290013_0" function="internal">
        <lane id=":1290013_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.00" length="6.96" shape="127.55,122.52 128.25,122.70 129.60,122.51 131.59,121.95 134.24,121.03"/>
    </edge>
    <edge id=":1290013_1" function="internal">
        <lane id=":1290013_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.97" length="6.94" shape="124.11,131.56 124.92,128.88 125.40,126.86 125.54,125.52 125.34,124.83"/>
    </edge>
    <edge id=":1290013_2" function="internal">
        <lane id=":1290013_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.13" shape="124.11,131.56 125.68,128.02 127.89,125.08 130.74,122.75 134.24,121.03"/>
    </edge>
    <edge id=":1290013_c0" function="crossing" crossingEdges="1290004#0 -1290004#0">
        <lane id=":1290013_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="125.68,127.37 130.10,122.74" outlineShape="124.23,125.99 128.65,121.36 128.72,121.29 128.65,121.36 129.21,121.49 130.07,121.27 131.08,120.83 131.81,120.47 131.55,124.12 127.13,128.75 123.47,129.14 123.80,128.43 124.20,127.40 124.38,126.54"/>
    </edge>
    <edge id=":1290013_w0" function="walkingarea">
        <lane id=":1290013_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="130.72,119.19 128.65,121.36 129.21,121.49 130.07,121.27 131.08,120.83 132.12,120.31 133.03,119.83"/>
    </edge>
    <edge id=":1290013_w1" function="walkingarea">
        <lane id=":1290013_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="124.23,125.99 122.16,128.16 122.86,130.40 123.31,129.48 123.80,128.43 124.20,127.40 124.38,126.54"/>
    </edge>
    <edge id=":1290017_0" function="internal">
        <lane id=":1290017_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.98" length="6.93" shape="152.48,119.12 152.58,119.83 153.25,121.00 154.50,122.65 156.33,124.77"/>
    </edge>
    <edge id=":1290017_1" function="internal">
        <lane id=":1290017_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.99" length="6.94" shape="142.81,119.22 145.60,119.00 147.65,118.71 148.95,118.34 149.52,117.90"/>
    </edge>
    <edge id=":1290017_2" function="internal">
        <lane id=":1290017_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.13" shape="142.81,119.22 146.69,119.39 150.24,120.37 153.46,122.16 156.33,124.77"/>
    </edge>
    <edge id=":1290017_c0" function="crossing" crossingEdges="1290005#0 -1290005#0">
        <lane id=":1290017_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="147.28,119.14 153.20,121.58" outlineShape="148.04,117.29 153.96,119.73 154.05,119.77 153.96,119.73 154.04,120.30 154.56,121.01 155.35,121.78 155.94,122.30 152.43,123.43 146.52,120.99 144.81,117.74 145.61,117.78 146.71,117.78 147.58,117.63"/>
    </edge>
    <edge id=":1290017_w0" function="walkingarea">
        <lane id=":1290017_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="156.73,120.88 153.96,119.73 154.04,120.30 154.56,121.01 155.35,121.78 156.22,122.55 157.00,123.21"/>
    </edge>
    <edge id=":1290017_w1" function="walkingarea">
        <lane id=":1290017_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="148.04,117.29 145.27,116.15 143.43,117.64 144.45,117.72 145.61,117.78 146.71,117.78 147.58,117.63"/>
    </edge>
    <edge id=":1290022_0" function="internal">
        <lane id=":1290022_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="178.60,141.22 174.60,141.16"/>
    </edge>
    <edge id=":1290022_1" function="internal">
        <lane id=":1290022_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="174.66,137.96 178.66,138.02"/>
    </edge>
    <edge id=":1290022_c0" function="crossing" crossingEdges="1290001#1 -1290001#1">
        <lane id=":1290022_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="176.68,136.39 176.58,142.79" outlineShape="178.68,136.42 178.58,142.82 174.55,144.76 174.53,145.76 178.53,145.82 178.58,142.82 174.58,142.76 178.58,142.82 174.58,142.76 174.68,136.36 178.68,136.42"/>
    </edge>
    <edge id=":1290022_c1" function="crossing" crossingEdges="-1290001#0 1290001#0">
        <lane id=":1290022_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="176.58,142.79 176.68,136.39" outlineShape="174.58,142.76 174.68,136.36 178.68,136.42 178.73,133.42 174.73,133.36 174.68,136.26 178.68,136.42 178.58,142.82 178.55,144.82 178.58,142.82"/>
    </edge>
    <edge id=":1290022_w0" function="walkingarea">
        <lane id=":1290022_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="178.58,142.82 174.58,142.76 174.53,145.76 178.53,145.82 178.58,142.82 174.58,142.76"/>
    </edge>
    <edge id=":1290022_w1" function="walkingarea">
        <lane id=":1290022_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="174.68,136.36 178.68,136.42 178.73,133.42 174.73,133.36 174.68,136.36 178.68,136.42"/>
    </edge>
    <edge id=":1290023_0" function="internal">
        <lane id=":1290023_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="234.54,142.13 230.54,142.07"/>
    </edge>
    <edge id=":1290023_1" function="internal">
        <lane id=":1290023_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="230.60,138.87 234.60,138.93"/>
    </edge>
    <edge id=":1290023_c0" function="crossing" crossingEdges="1290001#2 -1290001#2">
        <lane id=":1290023_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="232.62,137.30 232.52,143.70" outlineShape="234.62,137.33 234.52,143.73 230.52,143.67 234.52,143.73 230.52,143.67 230.62,137.27 234.62,137.23 234.67,134.33 230.67,134.27 230.62,137.27"/>
    </edge>
    <edge id=":1290023_c1" function="crossing" crossingEdges="-1290001#1 1290001#1">
        <lane id=":1290023_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="232.52,143.70 232.62,137.30" outlineShape="230.52,143.67 230.62,137.17 234.62,137.33 234.67,134.33 230.67,134.27 230.62,137.27 234.62,137.33 234.52,143.73 230.52,143.67 230.47,146.67 234.47,146.73 234.52,143.73"/>
    </edge>
    <edge id=":1290023_w0" function="walkingarea">
        <lane id=":1290023_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="234.52,143.73 230.52,143.67 230.47,146.67 234.47,146.73 234.52,143.73 230.52,143.67"/>
    </edge>
    <edge id=":1290023_w1" function="walkingarea">
        <lane id=":1290023_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="230.62,137.27 234.62,137.33 234.67,134.33 230.67,134.27 230.62,137.27 234.62,137.33"/>
    </edge>
    <edge id=":1290024_w0" function="walkingarea">
        <lane id=":1290024_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="282.89,144.52 282.84,147.52 283.04,135.12 282.99,138.12"/>
    </edge>
    <edge id=":1290026_0" function="internal">
        <lane id=":1290026_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="153.67,173.30 152.27,169.56"/>
    </edge>
    <edge id=":1290026_1" function="internal">
        <lane id=":1290026_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="155.27,168.44 156.67,172.18"/>
    </edge>
    <edge id=":1290026_c0" function="crossing" crossingEdges="1290002#1 -1290002#1">
        <lane id=":1290026_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="157.47,169.75 151.47,171.99" outlineShape="158.26,171.58 152.18,173.87 150.68,170.16 147.96,171.18 149.37,174.92 152.18,173.87 150.77,170.12 152.18,173.87 150.77,170.12 156.76,167.87"/>
    </edge>
    <edge id=":1290026_c1" function="crossing" crossingEdges="-1290002#0 1290002#0">
        <lane id=":1290026_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="151.47,171.99 157.47,169.75" outlineShape="150.77,170.12 156.76,167.87 158.17,171.62 160.98,170.57 159.57,166.82 156.86,167.84 158.17,171.62 152.18,173.87 150.30,174.57 152.18,173.87"/>
    </edge>
    <edge id=":1290026_w0" function="walkingarea">
        <lane id=":1290026_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="152.18,173.87 150.77,170.12 147.96,171.18 149.37,174.92 152.18,173.87 150.77,170.12"/>
    </edge>
    <edge id=":1290026_w1" function="walkingarea">
        <lane id=":1290026_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.76,167.87 158.17,171.62 160.98,170.57 159.57,166.82 156.76,167.87 158.17,171.62"/>
    </edge>
    <edge id=":1290027_0" function="internal">
        <lane id=":1290027_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="172.40,223.24 171.00,219.50"/>
    </edge>
    <edge id=":1290027_1" function="internal">
        <lane id=":1290027_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="174.00,218.38 175.40,222.12"/>
    </edge>
    <edge id=":1290027_c0" function="crossing" crossingEdges="1290002#2 -1290002#2">
        <lane id=":1290027_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="176.20,219.69 170.20,221.93" outlineShape="176.99,221.52 170.91,223.81 167.63,220.76 166.69,221.11 168.10,224.86 170.91,223.81 169.50,220.06 170.91,223.81 169.50,220.06 175.49,217.81 176.90,221.56 177.09,221.49"/>
    </edge>
    <edge id=":1290027_c1" function="crossing" crossingEdges="-1290002#1 1290002#1">
        <lane id=":1290027_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="170.20,221.93 176.20,219.69" outlineShape="169.50,220.06 175.49,217.81 176.90,221.56 179.71,220.51 178.30,216.76 175.49,217.81 176.90,221.56 170.91,223.81 169.50,220.06 166.69,221.11 168.10,224.86 170.91,223.81"/>
    </edge>
    <edge id=":1290027_w0" function="walkingarea">
        <lane id=":1290027_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="170.91,223.81 169.50,220.06 166.69,221.11 168.10,224.86 170.91,223.81 169.50,220.06"/>
    </edge>
    <edge id=":1290027_w1" function="walkingarea">
        <lane id=":1290027_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="175.49,217.81 176.90,221.56 179.71,220.51 178.30,216.76 175.49,217.81 176.90,221.56"/>
    </edge>
    <edge id=":1290028_w0" function="walkingarea">
        <lane id=":1290028_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="192.35,281.00 189.54,282.06 201.16,277.70 198.35,278.76"/>
    </edge>
    <edge id=":1290030_0" function="internal">
        <lane id=":1290030_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="119.72,161.61 116.74,164.28"/>
    </edge>
    <edge id=":1290030_1" function="internal">
        <lane id=":1290030_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="114.60,161.89 117.58,159.22"/>
    </edge>
    <edge id=":1290030_c0" function="crossing" crossingEdges="-1290003#0 1290003#0">
        <lane id=":1290030_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="115.02,159.37 119.30,164.13" outlineShape="116.51,158.03 120.78,162.80 117.81,165.47 119.80,167.70 122.79,165.03 120.85,162.87 117.81,165.47 113.54,160.70 112.20,159.21 113.54,160.70"/>
    </edge>
    <edge id=":1290030_c1" function="crossing" crossingEdges="1290003#1 -1290003#1">
        <lane id=":1290030_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="119.29,164.13 115.03,159.37" outlineShape="117.80,165.47 113.54,160.70 116.45,157.96 114.51,155.80 111.54,158.46 113.54,160.70 116.52,158.03 113.54,160.70 116.52,158.03 120.78,162.80 117.80,165.47 117.87,165.54"/>
    </edge>
    <edge id=":1290030_w0" function="walkingarea">
        <lane id=":1290030_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="120.78,162.80 117.80,165.47 119.80,167.70 122.79,165.03 120.78,162.80 117.81,165.47"/>
    </edge>
    <edge id=":1290030_w1" function="walkingarea">
        <lane id=":1290030_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="113.54,160.70 116.51,158.03 114.51,155.80 111.54,158.46 113.54,160.70 116.52,158.03"/>
    </edge>
    <edge id=":1290031_w0" function="walkingarea">
        <lane id=":1290031_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="-2.13,264.22 -4.13,261.98 4.13,271.22 2.13,268.98"/>
    </edge>
    <edge id=":1290033_0" function="internal">
        <lane id=":1290033_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="118.25,118.05 115.36,115.29"/>
    </edge>
    <edge id=":1290033_1" function="internal">
        <lane id=":1290033_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="117.57,112.97 120.46,115.74"/>
    </edge>
    <edge id=":1290033_c0" function="crossing" crossingEdges="-1290004#0 1290004#0">
        <lane id=":1290033_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="120.12,113.20 115.70,117.82" outlineShape="121.57,114.58 117.14,119.20 112.87,117.89 112.18,118.61 115.06,121.37 117.14,119.20 114.25,116.44 117.15,119.21 114.25,116.44 118.68,111.82 121.57,114.58 123.64,112.42 120.75,109.65 118.67,111.81"/>
    </edge>
    <edge id=":1290033_c1" function="crossing" crossingEdges="1290004#1 -1290004#1">
        <lane id=":1290033_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="115.70,117.82 120.12,113.20" outlineShape="114.25,116.44 118.67,111.81 121.56,114.58 123.64,112.42 120.75,109.65 118.74,111.74 121.57,114.58 117.15,119.21 115.76,120.65 117.14,119.20"/>
    </edge>
    <edge id=":1290033_w0" function="walkingarea">
        <lane id=":1290033_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="117.15,119.21 114.25,116.44 112.18,118.61 115.06,121.37 117.14,119.20 114.25,116.44"/>
    </edge>
    <edge id=":1290033_w1" function="walkingarea">
        <lane id=":1290033_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="118.68,111.82 121.57,114.58 123.64,112.42 120.75,109.65 118.67,111.81 121.57,114.58"/>
    </edge>
    <edge id=":1290034_0" function="internal">
        <lane id=":1290034_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="32.81,36.44 29.92,33.68"/>
    </edge>
    <edge id=":1290034_1" function="internal">
        <lane id=":1290034_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="32.13,31.36 35.02,34.12"/>
    </edge>
    <edge id=":1290034_c0" function="crossing" crossingEdges="-1290004#1 1290004#1">
        <lane id=":1290034_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="34.68,31.59 30.26,36.21" outlineShape="36.13,32.97 31.71,37.60 28.81,34.83 26.74,37.00 29.63,39.76 31.64,37.67 28.81,34.83 33.23,30.20 36.13,32.97 38.20,30.80 35.31,28.04 33.23,30.20"/>
    </edge>
    <edge id=":1290034_c1" function="crossing" crossingEdges="1290004#2 -1290004#2">
        <lane id=":1290034_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="30.26,36.21 34.68,31.59" outlineShape="28.81,34.83 33.23,30.20 36.13,32.97 33.23,30.20 36.13,32.97 31.71,37.60 28.74,34.90 26.74,37.00 29.63,39.76 31.71,37.60"/>
    </edge>
    <edge id=":1290034_w0" function="walkingarea">
        <lane id=":1290034_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="31.71,37.60 28.81,34.83 26.74,37.00 29.63,39.76 31.71,37.60 28.81,34.83"/>
    </edge>
    <edge id=":1290034_w1" function="walkingarea">
        <lane id=":1290034_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="33.23,30.20 36.13,32.97 38.20,30.80 35.31,28.04 33.23,30.20 36.13,32.97"/>
    </edge>
    <edge id=":1290035_w0" function="walkingarea">
        <lane id=":1290035_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="6.43,4.60 8.50,2.43 -0.06,11.39 2.01,9.22"/>
    </edge>
    <edge id=":1290037_0" function="internal">
        <lane id=":1290037_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="157.74,106.36 156.22,110.06"/>
    </edge>
    <edge id=":1290037_1" function="internal">
        <lane id=":1290037_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="153.26,108.84 154.78,105.14"/>
    </edge>
    <edge id=":1290037_c0" function="crossing" crossingEdges="1290005#1 -1290005#1">
        <lane id=":1290037_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="152.54,106.38 158.46,108.82" outlineShape="153.30,104.53 159.22,106.97 157.70,110.67 159.22,106.97 157.70,110.67 151.78,108.23"/>
    </edge>
    <edge id=":1290037_c1" function="crossing" crossingEdges="-1290005#0 1290005#0">
        <lane id=":1290037_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="158.46,108.82 152.54,106.38" outlineShape="157.70,110.67 151.78,108.23 153.30,104.53 150.53,103.39 149.01,107.09 151.69,108.19 153.30,104.53 159.22,106.97 161.07,107.73 159.22,106.97"/>
    </edge>
    <edge id=":1290037_w0" function="walkingarea">
        <lane id=":1290037_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="159.22,106.97 157.70,110.67 160.47,111.81 161.99,108.12 159.22,106.97 157.70,110.67"/>
    </edge>
    <edge id=":1290037_w1" function="walkingarea">
        <lane id=":1290037_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="151.78,108.23 153.30,104.53 150.53,103.39 149.01,107.09 151.78,108.23 153.30,104.53"/>
    </edge>
    <edge id=":1290038_0" function="internal">
        <lane id=":1290038_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="172.62,70.29 171.10,73.99"/>
    </edge>
    <edge id=":1290038_1" function="internal">
        <lane id=":1290038_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="168.14,72.77 169.66,69.07"/>
    </edge>
    <edge id=":1290038_c0" function="crossing" crossingEdges="1290005#2 -1290005#2">
        <lane id=":1290038_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="167.42,70.31 173.34,72.75" outlineShape="168.19,68.46 174.10,70.90 174.42,75.36 175.35,75.74 176.87,72.05 174.10,70.90 172.57,74.60 174.10,70.90 172.57,74.60 166.66,72.16 168.09,68.42 165.41,67.32 163.89,71.01 166.66,72.16"/>
    </edge>
    <edge id=":1290038_c1" function="crossing" crossingEdges="-1290005#1 1290005#1">
        <lane id=":1290038_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.34,72.75 167.42,70.31" outlineShape="172.58,74.60 166.66,72.16 168.19,68.46 165.41,67.32 163.89,71.01 166.57,72.12 168.19,68.46 174.10,70.90 174.19,70.94"/>
    </edge>
    <edge id=":1290038_w0" function="walkingarea">
        <lane id=":1290038_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="174.10,70.90 172.58,74.60 175.35,75.74 176.87,72.05 174.10,70.90 172.57,74.60"/>
    </edge>
    <edge id=":1290038_w1" function="walkingarea">
        <lane id=":1290038_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="166.66,72.16 168.19,68.46 165.41,67.32 163.89,71.01 166.66,72.16 168.18,68.46"/>
    </edge>
    <edge id=":1290039_w0" function="walkingarea">
        <lane id=":1290039_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="202.87,1.22 205.64,2.37 194.18,-2.37 196.95,-1.22"/>
    </edge>

    <edge id="-1290001#0" from="1290022" to="1290000" name="Via roundabout 05 2" priority="10" type="highway.tertiary" shape="176.63,139.59 168.60,139.46 162.59,139.36">
        <lane id="-1290001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.86" width="3.00" shape="174.55,144.26 168.52,144.16 164.69,144.10"/>
        <lane id="-1290001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.86" shape="174.60,141.16 168.57,141.06 164.74,141.00"/>
    </edge>
    <edge id="-1290001#1" from="1290023" to="1290022" name="Via roundabout 05 2" priority="10" type="highway.tertiary">
        <lane id="-1290001#1_0" index="0" allow="pedestrian" speed="13.89" length="51.95" width="3.00" shape="230.49,145.17 178.55,144.32"/>
        <lane id="-1290001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.95" shape="230.54,142.07 178.60,141.22"/>
    </edge>
    <edge id="-1290001#2" from="1290024" to="1290023" name="Via roundabout 05 2" priority="10" type="highway.tertiary">
        <lane id="-1290001#2_0" index="0" allow="pedestrian" speed="13.89" length="48.38" width="3.00" shape="282.86,146.02 234.49,145.23"/>
        <lane id="-1290001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.38" shape="282.91,142.92 234.54,142.13"/>
    </edge>
    <edge id="-1290002#0" from="1290026" to="1290004" name="Via roundabout 05 3" priority="10" type="highway.tertiary" shape="154.47,170.87 151.66,163.38 149.55,157.77">
        <lane id="-1290002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.79" width="3.00" shape="149.37,170.65 147.26,165.03 145.93,161.49"/>
        <lane id="-1290002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.79" shape="152.27,169.56 150.16,163.94 148.83,160.39"/>
    </edge>
    <edge id="-1290002#1" from="1290027" to="1290026" name="Via roundabout 05 3" priority="10" type="highway.tertiary">
        <lane id="-1290002#1_0" index="0" allow="pedestrian" speed="13.89" length="49.34" width="3.00" shape="168.10,220.59 150.77,174.39"/>
        <lane id="-1290002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.34" shape="171.00,219.50 153.67,173.30"/>
    </edge>
    <edge id="-1290002#2" from="1290028" to="1290027" name="Via roundabout 05 3" priority="10" type="highway.tertiary">
        <lane id="-1290002#2_0" index="0" allow="pedestrian" speed="13.89" length="61.09" width="3.00" shape="190.95,281.53 169.50,224.33"/>
        <lane id="-1290002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="61.09" shape="193.85,280.44 172.40,223.24"/>
    </edge>
    <edge id="-1290003#0" from="1290030" to="1290008" name="Via roundabout 05 4" priority="10" type="highway.tertiary" shape="117.16,161.75 123.12,156.41 127.60,152.39">
        <lane id="-1290003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.82" width="3.00" shape="115.51,156.91 119.98,152.91 122.82,150.36"/>
        <lane id="-1290003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.82" shape="117.58,159.22 122.05,155.22 124.89,152.67"/>
    </edge>
    <edge id="-1290003#1" from="1290031" to="1290030" name="Via roundabout 05 4" priority="10" type="highway.tertiary">
        <lane id="-1290003#1_0" index="0" allow="pedestrian" speed="13.89" length="155.23" width="3.00" shape="-3.13,263.10 112.54,159.58"/>
        <lane id="-1290003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="155.23" shape="-1.07,265.41 114.60,161.89"/>
    </edge>
    <edge id="-1290004#0" from="1290033" to="1290013" name="Via roundabout 05 5" priority="10" type="highway.tertiary" shape="117.91,115.51 123.69,121.05 128.04,125.20">
        <lane id="-1290004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.80" width="3.00" shape="122.61,113.50 126.94,117.65 129.69,120.27"/>
        <lane id="-1290004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.80" shape="120.46,115.74 124.80,119.89 127.55,122.52"/>
    </edge>
    <edge id="-1290004#1" from="1290034" to="1290033" name="Via roundabout 05 5" priority="10" type="highway.tertiary">
        <lane id="-1290004#1_0" index="0" allow="pedestrian" speed="13.89" length="114.15" width="3.00" shape="37.16,31.88 119.71,110.73"/>
        <lane id="-1290004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="114.15" shape="35.02,34.12 117.57,112.97"/>
    </edge>
    <edge id="-1290004#2" from="1290035" to="1290034" name="Via roundabout 05 5" priority="10" type="highway.tertiary">
        <lane id="-1290004#2_0" index="0" allow="pedestrian" speed="13.89" length="37.07" width="3.00" shape="7.47,3.51 34.27,29.12"/>
        <lane id="-1290004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.07" shape="5.33,5.75 32.13,31.36"/>
    </edge>
    <edge id="-1290005#0" from="1290037" to="1290017" name="Via roundabout 05 6" priority="10" type="highway.tertiary" shape="155.50,107.60 152.45,115.00 150.16,120.55">
        <lane id="-1290005#0_0" index="0" allow="pedestrian" speed="13.89" length="9.81" width="3.00" shape="159.08,111.24 156.80,116.79 155.34,120.31"/>
        <lane id="-1290005#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.81" shape="156.22,110.06 153.93,115.61 152.48,119.12"/>
    </edge>
    <edge id="-1290005#1" from="1290038" to="1290037" name="Via roundabout 05 6" priority="10" type="highway.tertiary">
        <lane id="-1290005#1_0" index="0" allow="pedestrian" speed="13.89" length="35.02" width="3.00" shape="173.96,75.17 160.61,107.54"/>
        <lane id="-1290005#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.02" shape="171.10,73.99 157.74,106.36"/>
    </edge>
    <edge id="-1290005#2" from="1290039" to="1290038" name="Via roundabout 05 6" priority="10" type="highway.tertiary">
        <lane id="-1290005#2_0" index="0" allow="pedestrian" speed="13.89" length="75.39" width="3.00" shape="204.25,1.79 175.49,71.47"/>
        <lane id="-1290005#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="75.39" shape="201.39,0.61 172.62,70.29"/>
    </edge>
    <edge id="1290000#0" from="1290000" to="1290004" name="Rotatoria Via roundabout 05 1" priority="10" type="highway.tertiary" spreadType="center" shape="162.59,139.36 161.60,145.25 158.92,150.57 154.78,154.87 149.55,157.77">
        <lane id="1290000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.82" shape="160.90,146.64 158.92,150.57 155.86,153.75"/>
    </edge>
    <edge id="1290000#1" from="1290004" to="1290008" name="Rotatoria Via roundabout 05 1" priority="10" type="highway.tertiary" spreadType="center" shape="149.55,157.77 143.70,159.00 137.75,158.46 132.21,156.19 127.60,152.39">
        <lane id="1290000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.86" shape="142.16,158.86 137.75,158.46 133.65,156.78"/>
    </edge>
    <edge id="1290000#2" from="1290008" to="1290013" name="Rotatoria Via roundabout 05 1" priority="10" type="highway.tertiary" spreadType="center" shape="127.60,152.39 124.31,147.42 122.64,141.70 122.74,135.74 124.59,130.07 128.04,125.20">
        <lane id="1290000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.75" shape="123.87,145.91 122.64,141.70 122.74,135.74 124.11,131.56"/>
    </edge>
    <edge id="1290000#3" from="1290013" to="1290017" name="Rotatoria Via roundabout 05 1" priority="10" type="highway.tertiary" spreadType="center" shape="128.04,125.20 132.78,121.57 138.38,119.48 144.35,119.13 150.16,120.55">
        <lane id="1290000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.86" shape="134.24,121.03 138.38,119.48 142.81,119.22"/>
    </edge>
    <edge id="1290000#4" from="1290017" to="1290000" name="Rotatoria Via roundabout 05 1" priority="10" type="highway.tertiary" spreadType="center" shape="150.16,120.55 155.29,123.61 159.28,128.05 161.79,133.46 162.59,139.36">
        <lane id="1290000#4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.80" shape="156.33,124.77 159.28,128.05 161.13,132.03"/>
    </edge>
    <edge id="1290001#0" from="1290000" to="1290022" name="Via roundabout 05 2" priority="10" type="highway.tertiary" shape="162.59,139.36 168.60,139.46 176.63,139.59">
        <lane id="1290001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.86" width="3.00" shape="164.85,134.70 168.68,134.76 174.71,134.86"/>
        <lane id="1290001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.86" shape="164.80,137.80 168.63,137.86 174.66,137.96"/>
    </edge>
    <edge id="1290001#1" from="1290022" to="1290023" name="Via roundabout 05 2" priority="10" type="highway.tertiary">
        <lane id="1290001#1_0" index="0" allow="pedestrian" speed="13.89" length="51.95" width="3.00" shape="178.71,134.92 230.65,135.77"/>
        <lane id="1290001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.95" shape="178.66,138.02 230.60,138.87"/>
    </edge>
    <edge id="1290001#2" from="1290023" to="1290024" name="Via roundabout 05 2" priority="10" type="highway.tertiary">
        <lane id="1290001#2_0" index="0" allow="pedestrian" speed="13.89" length="48.38" width="3.00" shape="234.65,135.83 283.02,136.62"/>
        <lane id="1290001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.38" shape="234.60,138.93 282.97,139.72"/>
    </edge>
    <edge id="1290002#0" from="1290004" to="1290026" name="Via roundabout 05 3" priority="10" type="highway.tertiary" shape="149.55,157.77 151.66,163.38 154.47,170.87">
        <lane id="1290002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.79" width="3.00" shape="154.72,158.18 156.06,161.73 158.17,167.35"/>
        <lane id="1290002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.79" shape="151.82,159.27 153.16,162.82 155.27,168.44"/>
    </edge>
    <edge id="1290002#1" from="1290026" to="1290027" name="Via roundabout 05 3" priority="10" type="highway.tertiary">
        <lane id="1290002#1_0" index="0" allow="pedestrian" speed="13.89" length="49.34" width="3.00" shape="159.57,171.09 176.90,217.29"/>
        <lane id="1290002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.34" shape="156.67,172.18 174.00,218.38"/>
    </edge>
    <edge id="1290002#2" from="1290027" to="1290028" name="Via roundabout 05 3" priority="10" type="highway.tertiary">
        <lane id="1290002#2_0" index="0" allow="pedestrian" speed="13.89" length="61.09" width="3.00" shape="178.30,221.03 199.75,278.23"/>
        <lane id="1290002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="61.09" shape="175.40,222.12 196.85,279.32"/>
    </edge>
    <edge id="1290003#0" from="1290008" to="1290030" name="Via roundabout 05 4" priority="10" type="highway.tertiary" shape="127.60,152.39 123.12,156.41 117.16,161.75">
        <lane id="1290003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.82" width="3.00" shape="129.10,157.36 126.26,159.91 121.79,163.92"/>
        <lane id="1290003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.82" shape="127.03,155.05 124.19,157.60 119.72,161.61"/>
    </edge>
    <edge id="1290003#1" from="1290030" to="1290031" name="Via roundabout 05 4" priority="10" type="highway.tertiary">
        <lane id="1290003#1_0" index="0" allow="pedestrian" speed="13.89" length="155.23" width="3.00" shape="118.80,166.59 3.13,270.10"/>
        <lane id="1290003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="155.23" shape="116.74,164.28 1.07,267.79"/>
    </edge>
    <edge id="1290004#0" from="1290013" to="1290033" name="Via roundabout 05 5" priority="10" type="highway.tertiary" shape="128.04,125.20 123.69,121.05 117.91,115.51">
        <lane id="1290004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.82" width="3.00" shape="123.20,127.08 120.44,124.45 116.10,120.29"/>
        <lane id="1290004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.82" shape="125.34,124.83 122.58,122.21 118.25,118.05"/>
    </edge>
    <edge id="1290004#1" from="1290033" to="1290034" name="Via roundabout 05 5" priority="10" type="highway.tertiary">
        <lane id="1290004#1_0" index="0" allow="pedestrian" speed="13.89" length="114.15" width="3.00" shape="113.22,117.53 30.67,38.68"/>
        <lane id="1290004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="114.15" shape="115.36,115.29 32.81,36.44"/>
    </edge>
    <edge id="1290004#2" from="1290034" to="1290035" name="Via roundabout 05 5" priority="10" type="highway.tertiary">
        <lane id="1290004#2_0" index="0" allow="pedestrian" speed="13.89" length="37.07" width="3.00" shape="27.78,35.92 0.97,10.31"/>
        <lane id="1290004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.07" shape="29.92,33.68 3.11,8.07"/>
    </edge>
    <edge id="1290005#0" from="1290017" to="1290037" name="Via roundabout 05 6" priority="10" type="highway.tertiary" shape="150.16,120.55 152.45,115.00 155.50,107.60">
        <lane id="1290005#0_0" index="0" allow="pedestrian" speed="13.89" length="9.80" width="3.00" shape="146.66,116.72 148.10,113.21 150.39,107.66"/>
        <lane id="1290005#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.80" shape="149.52,117.90 150.97,114.39 153.26,108.84"/>
    </edge>
    <edge id="1290005#1" from="1290037" to="1290038" name="Via roundabout 05 6" priority="10" type="highway.tertiary">
        <lane id="1290005#1_0" index="0" allow="pedestrian" speed="13.89" length="35.02" width="3.00" shape="151.92,103.96 165.27,71.59"/>
        <lane id="1290005#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.02" shape="154.78,105.14 168.14,72.77"/>
    </edge>
    <edge id="1290005#2" from="1290038" to="1290039" name="Via roundabout 05 6" priority="10" type="highway.tertiary">
        <lane id="1290005#2_0" index="0" allow="pedestrian" speed="13.89" length="75.39" width="3.00" shape="166.80,67.89 195.57,-1.79"/>
        <lane id="1290005#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="75.39" shape="169.66,69.07 198.43,-0.61"/>
    </edge>

    <junction id="1290000" type="priority" x="162.59" y="139.36" incLanes="-1290001#0_0 -1290001#0_1 1290000#4_0 :1290000_w1_0" intLanes=":1290000_0_0 :1290000_1_0 :1290000_2_0 :1290000_c0_0" shape="164.67,145.60 164.87,133.20 164.00,133.03 163.62,132.84 163.30,132.56 163.02,132.22 162.78,131.80 159.47,132.27 160.38,134.63 160.91,136.99 161.07,139.34 160.84,141.69 160.24,144.02 159.25,146.35 162.55,146.93 163.09,146.18 163.42,145.92 163.79,145.73 164.21,145.63">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1290004" type="priority" x="149.55" y="157.77" incLanes="-1290002#0_0 -1290002#0_1 1290000#0_0 :1290004_w1_0" intLanes=":1290004_0_0 :1290004_1_0 :1290004_2_0 :1290004_c0_0" shape="144.52,162.01 156.13,157.65 155.96,156.78 156.01,156.37 156.15,155.97 156.37,155.58 156.67,155.21 155.04,152.30 153.16,154.00 151.16,155.35 149.02,156.35 146.75,156.99 144.35,157.28 141.82,157.22 142.49,160.50 143.39,160.73 143.75,160.94 144.07,161.23 144.32,161.59">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1290008" type="priority" x="127.60" y="152.39" incLanes="1290000#1_0 -1290003#0_0 -1290003#0_1 :1290008_w1_0" intLanes=":1290008_0_0 :1290008_1_0 :1290008_2_0 :1290008_c0_0" shape="132.59,158.08 134.70,155.48 132.43,154.37 130.44,153.00 128.73,151.38 127.29,149.50 126.14,147.38 125.27,145.00 122.47,146.83 122.59,147.74 122.52,148.16 122.37,148.55 122.14,148.91 121.82,149.25 130.10,158.48 130.86,158.00 131.27,157.89 131.69,157.86 132.13,157.93">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1290013" type="priority" x="128.04" y="125.20" incLanes="-1290004#0_0 -1290004#0_1 1290000#2_0 :1290013_w1_0" intLanes=":1290013_0_0 :1290013_1_0 :1290013_2_0 :1290013_c0_0" shape="135.24,122.36 133.23,119.69 132.32,119.87 131.89,119.83 131.48,119.71 131.09,119.49 130.72,119.19 122.16,128.16 122.69,128.87 122.83,129.27 122.88,129.69 122.85,130.13 122.73,130.60 125.48,132.51 126.42,130.17 127.64,128.09 129.13,126.27 130.89,124.71 132.93,123.40">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1290017" type="priority" x="150.16" y="120.55" incLanes="-1290005#0_0 -1290005#0_1 1290000#3_0 :1290017_w1_0" intLanes=":1290017_0_0 :1290017_1_0 :1290017_2_0 :1290017_c0_0" shape="155.47,126.20 157.20,123.34 156.69,122.56 156.57,122.16 156.54,121.74 156.59,121.32 156.73,120.88 145.27,116.15 144.79,116.91 144.47,117.19 144.10,117.39 143.67,117.53 143.19,117.60 142.42,120.85 144.96,120.87 147.35,121.24 149.59,121.95 151.69,123.02 153.65,124.44">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1290022" type="priority" x="176.63" y="139.59" incLanes="-1290001#1_0 -1290001#1_1 1290001#0_0 1290001#0_1 :1290022_w1_0 :1290022_w0_0" intLanes=":1290022_0_0 :1290022_1_0 :1290022_c0_0 :1290022_c1_0" shape="178.53,145.82 178.73,133.42 174.73,133.36 174.53,145.76">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1290023" type="priority" x="232.57" y="140.50" incLanes="-1290001#2_0 -1290001#2_1 1290001#1_0 1290001#1_1 :1290023_w1_0 :1290023_w0_0" intLanes=":1290023_0_0 :1290023_1_0 :1290023_c0_0 :1290023_c1_0" shape="234.47,146.73 234.67,134.33 230.67,134.27 230.47,146.67">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1290024" type="dead_end" x="282.94" y="141.32" incLanes="1290001#2_0 1290001#2_1" intLanes="" shape="282.94,141.32 283.04,135.12 282.94,141.32"/>
    <junction id="1290026" type="priority" x="154.47" y="170.87" incLanes="-1290002#1_0 -1290002#1_1 1290002#0_0 1290002#0_1 :1290026_w1_0 :1290026_w0_0" intLanes=":1290026_0_0 :1290026_1_0 :1290026_c0_0 :1290026_c1_0" shape="149.37,174.92 160.98,170.57 159.57,166.82 147.96,171.18">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1290027" type="priority" x="173.20" y="220.81" incLanes="-1290002#2_0 -1290002#2_1 1290002#1_0 1290002#1_1 :1290027_w1_0 :1290027_w0_0" intLanes=":1290027_0_0 :1290027_1_0 :1290027_c0_0 :1290027_c1_0" shape="168.10,224.86 179.71,220.51 178.30,216.76 166.69,221.11">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1290028" type="dead_end" x="195.35" y="279.88" incLanes="1290002#2_0 1290002#2_1" intLanes="" shape="195.35,279.88 201.16,277.70 195.35,279.88"/>
    <junction id="1290030" type="priority" x="117.16" y="161.75" incLanes="1290003#0_0 1290003#0_1 -1290003#1_0 -1290003#1_1 :1290030_w1_0 :1290030_w0_0" intLanes=":1290030_0_0 :1290030_1_0 :1290030_c0_0 :1290030_c1_0" shape="122.79,165.03 114.51,155.80 111.54,158.46 119.80,167.70">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1290031" type="dead_end" x="0.00" y="266.60" incLanes="1290003#1_0 1290003#1_1" intLanes="" shape="0.00,266.60 4.13,271.22 0.00,266.60"/>
    <junction id="1290033" type="priority" x="117.91" y="115.51" incLanes="1290004#0_0 1290004#0_1 -1290004#1_0 -1290004#1_1 :1290033_w1_0 :1290033_w0_0" intLanes=":1290033_0_0 :1290033_1_0 :1290033_c0_0 :1290033_c1_0" shape="115.06,121.37 123.64,112.42 120.75,109.65 112.18,118.61">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1290034" type="priority" x="32.47" y="33.90" incLanes="1290004#1_0 1290004#1_1 -1290004#2_0 -1290004#2_1 :1290034_w1_0 :1290034_w0_0" intLanes=":1290034_0_0 :1290034_1_0 :1290034_c0_0 :1290034_c1_0" shape="29.63,39.76 38.20,30.80 35.31,28.04 26.74,37.00">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1290035" type="dead_end" x="4.22" y="6.91" incLanes="1290004#2_0 1290004#2_1" intLanes="" shape="4.22,6.91 -0.06,11.39 4.22,6.91"/>
    <junction id="1290037" type="priority" x="155.50" y="107.60" incLanes="-1290005#1_0 -1290005#1_1 1290005#0_0 1290005#0_1 :1290037_w1_0 :1290037_w0_0" intLanes=":1290037_0_0 :1290037_1_0 :1290037_c0_0 :1290037_c1_0" shape="161.99,108.12 150.53,103.39 149.01,107.09 160.47,111.81">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1290038" type="priority" x="170.38" y="71.53" incLanes="-1290005#2_0 -1290005#2_1 1290005#1_0 1290005#1_1 :1290038_w1_0 :1290038_w0_0" intLanes=":1290038_0_0 :1290038_1_0 :1290038_c0_0 :1290038_c1_0" shape="176.87,72.05 165.41,67.32 163.89,71.01 175.35,75.74">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1290039" type="dead_end" x="199.91" y="0.00" incLanes="1290005#2_0 1290005#2_1" intLanes="" shape="199.91,0.00 194.18,-2.37 199.91,0.00"/>

    <connection from="-1290001#0" to="1290000#0" fromLane="1" toLane="0" via=":1290000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1290001#1" to="-1290001#0" fromLane="1" toLane="1" via=":1290022_0_0" dir="s" state="M"/>
    <connection from="-1290001#2" to="-1290001#1" fromLane="1" toLane="1" via=":1290023_0_0" dir="s" state="M"/>
    <connection from="-1290002#0" to="1290000#1" fromLane="1" toLane="0" via=":1290004_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1290002#1" to="-1290002#0" fromLane="1" toLane="1" via=":1290026_0_0" dir="s" state="M"/>
    <connection from="-1290002#2" to="-1290002#1" fromLane="1" toLane="1" via=":1290027_0_0" dir="s" state="M"/>
    <connection from="-1290003#0" to="1290000#2" fromLane="1" toLane="0" via=":1290008_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1290003#1" to="-1290003#0" fromLane="1" toLane="1" via=":1290030_1_0" dir="s" state="M"/>
    <connection from="-1290004#0" to="1290000#3" fromLane="1" toLane="0" via=":1290013_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1290004#1" to="-1290004#0" fromLane="1" toLane="1" via=":1290033_1_0" dir="s" state="M"/>
    <connection from="-1290004#2" to="-1290004#1" fromLane="1" toLane="1" via=":1290034_1_0" dir="s" state="M"/>
    <connection from="-1290005#0" to="1290000#4" fromLane="1" toLane="0" via=":1290017_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1290005#1" to="-1290005#0" fromLane="1" toLane="1" via=":1290037_0_0" dir="s" state="M"/>
    <connection from="-1290005#2" to="-1290005#1" fromLane="1" toLane="1" via=":1290038_0_0" dir="s" state="M"/>
    <connection from="1290000#0" to="1290002#0" fromLane="0" toLane="1" via=":1290004_1_0" dir="r" state="m"/>
    <connection from="1290000#0" to="1290000#1" fromLane="0" toLane="0" via=":1290004_2_0" dir="s" state="M"/>
    <connection from="1290000#1" to="1290003#0" fromLane="0" toLane="1" via=":1290008_0_0" dir="r" state="m"/>
    <connection from="1290000#1" to="1290000#2" fromLane="0" toLane="0" via=":1290008_1_0" dir="s" state="M"/>
    <connection from="1290000#2" to="1290004#0" fromLane="0" toLane="1" via=":1290013_1_0" dir="r" state="m"/>
    <connection from="1290000#2" to="1290000#3" fromLane="0" toLane="0" via=":1290013_2_0" dir="s" state="M"/>
    <connection from="1290000#3" to="1290005#0" fromLane="0" toLane="1" via=":1290017_1_0" dir="r" state="m"/>
    <connection from="1290000#3" to="1290000#4" fromLane="0" toLane="0" via=":1290017_2_0" dir="s" state="M"/>
    <connection from="1290000#4" to="1290001#0" fromLane="0" toLane="1" via=":1290000_1_0" dir="r" state="m"/>
    <connection from="1290000#4" to="1290000#0" fromLane="0" toLane="0" via=":1290000_2_0" dir="s" state="M"/>
    <connection from="1290001#0" to="1290001#1" fromLane="1" toLane="1" via=":1290022_1_0" dir="s" state="M"/>
    <connection from="1290001#1" to="1290001#2" fromLane="1" toLane="1" via=":1290023_1_0" dir="s" state="M"/>
    <connection from="1290002#0" to="1290002#1" fromLane="1" toLane="1" via=":1290026_1_0" dir="s" state="M"/>
    <connection from="1290002#1" to="1290002#2" fromLane="1" toLane="1" via=":1290027_1_0" dir="s" state="M"/>
    <connection from="1290003#0" to="1290003#1" fromLane="1" toLane="1" via=":1290030_0_0" dir="s" state="M"/>
    <connection from="1290004#0" to="1290004#1" fromLane="1" toLane="1" via=":1290033_0_0" dir="s" state="M"/>
    <connection from="1290004#1" to="1290004#2" fromLane="1" toLane="1" via=":1290034_0_0" dir="s" state="M"/>
    <connection from="1290005#0" to="1290005#1" fromLane="1" toLane="1" via=":1290037_1_0" dir="s" state="M"/>
    <connection from="1290005#1" to="1290005#2" fromLane="1" toLane="1" via=":1290038_1_0" dir="s" state="M"/>

    <connection from=":1290000_0" to="1290000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1290000_1" to="1290001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1290000_2" to="1290000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290004_0" to="1290000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1290004_1" to="1290002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1290004_2" to="1290000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290008_0" to="1290003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1290008_1" to="1290000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290008_2" to="1290000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1290013_0" to="1290000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1290013_1" to="1290004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1290013_2" to="1290000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290017_0" to="1290000#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1290017_1" to="1290005#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1290017_2" to="1290000#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290022_0" to="-1290001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290022_1" to="1290001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290023_0" to="-1290001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290023_1" to="1290001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290026_0" to="-1290002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290026_1" to="1290002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290027_0" to="-1290002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290027_1" to="1290002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290030_0" to="1290003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290030_1" to="-1290003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290033_0" to="1290004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290033_1" to="-1290004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290034_0" to="1290004#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290034_1" to="-1290004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290037_0" to="-1290005#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290037_1" to="1290005#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290038_0" to="-1290005#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1290038_1" to="1290005#2" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1290000_c0" to=":1290000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290001#0" to=":1290000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290000_w1" to=":1290000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290000_w1" to="1290001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290004_c0" to=":1290004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290002#0" to=":1290004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290004_w1" to=":1290004_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290004_w1" to="1290002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290008_c0" to=":1290008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290003#0" to=":1290008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290008_w1" to=":1290008_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290008_w1" to="1290003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290013_c0" to=":1290013_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290004#0" to=":1290013_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290013_w1" to=":1290013_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290013_w1" to="1290004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290017_c0" to=":1290017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290005#0" to=":1290017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290017_w1" to=":1290017_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290017_w1" to="1290005#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290022_c0" to=":1290022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290022_c1" to=":1290022_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290022_w0" to=":1290022_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290022_w0" to="-1290001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290001#1" to=":1290022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290022_w1" to=":1290022_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290022_w1" to="1290001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290001#0" to=":1290022_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290023_c0" to=":1290023_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290023_c1" to=":1290023_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290023_w0" to=":1290023_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290023_w0" to="-1290001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290001#2" to=":1290023_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290023_w1" to=":1290023_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290023_w1" to="1290001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290001#1" to=":1290023_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290024_w0" to="-1290001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290001#2" to=":1290024_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290026_c0" to=":1290026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290026_c1" to=":1290026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290026_w0" to=":1290026_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290026_w0" to="-1290002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290002#1" to=":1290026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290026_w1" to=":1290026_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290026_w1" to="1290002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290002#0" to=":1290026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290027_c0" to=":1290027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290027_c1" to=":1290027_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290027_w0" to=":1290027_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290027_w0" to="-1290002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290002#2" to=":1290027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290027_w1" to=":1290027_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290027_w1" to="1290002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290002#1" to=":1290027_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290028_w0" to="-1290002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290002#2" to=":1290028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290030_c0" to=":1290030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290030_c1" to=":1290030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290030_w0" to=":1290030_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290030_w0" to="1290003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290003#0" to=":1290030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290030_w1" to=":1290030_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290030_w1" to="-1290003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290003#1" to=":1290030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290031_w0" to="-1290003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290003#1" to=":1290031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290033_c0" to=":1290033_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290033_c1" to=":1290033_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290033_w0" to=":1290033_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290033_w0" to="1290004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290004#0" to=":1290033_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290033_w1" to=":1290033_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290033_w1" to="-1290004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290004#1" to=":1290033_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290034_c0" to=":1290034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290034_c1" to=":1290034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290034_w0" to=":1290034_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290034_w0" to="1290004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290004#1" to=":1290034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290034_w1" to=":1290034_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290034_w1" to="-1290004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290004#2" to=":1290034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290035_w0" to="-1290004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290004#2" to=":1290035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290037_c0" to=":1290037_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290037_c1" to=":1290037_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290037_w0" to=":1290037_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290037_w0" to="-1290005#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290005#1" to=":1290037_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290037_w1" to=":1290037_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290037_w1" to="1290005#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290005#0" to=":1290037_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290038_c0" to=":1290038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290038_c1" to=":1290038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290038_w0" to=":1290038_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290038_w0" to="-1290005#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1290005#2" to=":1290038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290038_w1" to=":1290038_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1290038_w1" to="1290005#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290005#1" to=":1290038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1290039_w0" to="-1290005#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1290005#2" to=":1290039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1290000 1290004 1290008 1290013 1290017" edges="1290000#0 1290000#1 1290000#2 1290000#3 1290000#4"/>

</net>
