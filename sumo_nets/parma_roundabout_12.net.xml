<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_12, osm/parma.osm cropped to bbox 10.3154070,44.7955330,10.3192110,44.7982330, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604049.93,-4961091.30" convBoundary="0.00,0.00,280.83,279.53" origBoundary="10.315534,44.795623,10.319084,44.798143" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1360000_0" function="internal">
        <lane id=":1360000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.41" length="7.23" shape="184.00,145.28 183.00,145.63 182.07,146.73 181.23,148.57 180.46,151.16"/>
        <lane id=":1360000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.06" length="11.94" shape="184.06,142.08 181.89,142.60 180.03,144.24 178.48,146.99 177.24,150.87"/>
    </edge>
    <edge id=":1360000_2" function="internal">
        <lane id=":1360000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.41" length="7.23" shape="180.80,129.68 181.49,132.29 182.28,134.16 183.17,135.29 184.16,135.68"/>
        <lane id=":1360000_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.41" length="9.94" shape="180.80,129.68 181.74,133.70 182.60,136.57 183.39,138.30 184.11,138.88"/>
    </edge>
    <edge id=":1360000_4" function="internal">
        <lane id=":1360000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="180.80,129.68 181.96,135.80 182.31,140.45 181.81,145.08 180.46,151.16"/>
        <lane id=":1360000_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="177.57,129.88 178.73,135.92 179.08,140.40 178.59,144.87 177.24,150.87"/>
    </edge>
    <edge id=":1360000_c0" function="crossing" crossingEdges="1360001#0 -1360001#0">
        <lane id=":1360000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="182.19,134.05 181.98,146.84" outlineShape="184.19,134.08 183.98,146.88 183.98,146.98 183.98,146.88 183.50,147.15 183.08,147.86 182.71,148.84 182.51,149.55 179.98,146.81 180.19,134.01 182.80,131.36 182.98,132.08 183.32,133.06 183.72,133.79"/>
    </edge>
    <edge id=":1360000_w0" function="walkingarea">
        <lane id=":1360000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="183.93,149.88 183.98,146.88 183.50,147.15 183.08,147.86 182.71,148.84 182.41,149.90 182.17,150.86"/>
    </edge>
    <edge id=":1360000_w1" function="walkingarea">
        <lane id=":1360000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="184.19,134.08 184.24,131.08 182.51,130.04 182.71,131.01 182.98,132.08 183.32,133.06 183.72,133.79"/>
    </edge>
    <edge id=":1360011_0" function="internal">
        <lane id=":1360011_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.41" length="7.24" shape="147.45,180.68 144.80,181.16 142.88,181.81 141.68,182.62 141.22,183.59"/>
        <lane id=":1360011_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.41" length="9.95" shape="147.45,180.68 143.38,181.31 140.45,181.95 138.67,182.61 138.04,183.29"/>
    </edge>
    <edge id=":1360011_2" function="internal">
        <lane id=":1360011_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="147.45,180.68 141.27,181.37 136.60,181.36 132.02,180.53 126.06,178.73"/>
        <lane id=":1360011_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="147.51,177.45 141.39,178.14 136.90,178.15 132.47,177.33 126.59,175.53"/>
    </edge>
    <edge id=":1360011_4" function="internal">
        <lane id=":1360011_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.41" length="7.23" shape="131.66,182.71 131.38,181.68 130.36,180.67 128.58,179.69 126.06,178.73"/>
        <lane id=":1360011_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.06" length="11.95" shape="134.85,183.00 134.49,180.80 133.00,178.82 130.36,177.07 126.59,175.53"/>
    </edge>
    <edge id=":1360011_c0" function="crossing" crossingEdges="1360002#0 -1360002#0">
        <lane id=":1360011_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="143.00,181.74 130.25,180.57" outlineShape="142.82,183.73 130.07,182.56 129.97,182.55 130.07,182.56 129.83,182.06 129.15,181.59 128.21,181.15 127.52,180.89 130.44,178.58 143.18,179.75 145.64,182.55 144.90,182.68 143.89,182.94 143.14,183.29"/>
    </edge>
    <edge id=":1360011_w0" function="walkingarea">
        <lane id=":1360011_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="127.08,182.28 130.07,182.56 129.83,182.06 129.15,181.59 128.21,181.15 127.17,180.76 126.23,180.46"/>
    </edge>
    <edge id=":1360011_w1" function="walkingarea">
        <lane id=":1360011_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="142.82,183.73 145.80,184.01 146.97,182.35 145.99,182.48 144.90,182.68 143.89,182.94 143.14,183.29"/>
    </edge>
    <edge id=":1360021_0" function="internal">
        <lane id=":1360021_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.41" length="7.23" shape="100.02,149.86 99.34,147.25 98.55,145.38 97.66,144.25 96.66,143.87"/>
        <lane id=":1360021_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.41" length="9.94" shape="100.02,149.86 99.08,145.85 98.22,142.98 97.43,141.25 96.71,140.67"/>
    </edge>
    <edge id=":1360021_2" function="internal">
        <lane id=":1360021_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="100.02,149.86 98.86,143.74 98.52,139.09 99.01,134.46 100.37,128.38"/>
        <lane id=":1360021_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="103.26,149.67 102.09,143.63 101.74,139.15 102.24,134.68 103.60,128.68"/>
    </edge>
    <edge id=":1360021_4" function="internal">
        <lane id=":1360021_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.42" length="7.24" shape="96.81,134.27 97.82,133.91 98.75,132.81 99.60,130.97 100.37,128.38"/>
        <lane id=":1360021_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.07" length="11.95" shape="96.76,137.47 98.93,136.94 100.79,135.30 102.35,132.55 103.60,128.68"/>
    </edge>
    <edge id=":1360021_c0" function="crossing" crossingEdges="1360003#0 -1360003#0">
        <lane id=":1360021_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="98.64,145.50 98.83,132.70" outlineShape="96.64,145.47 96.83,132.67 96.83,132.57 96.83,132.67 97.31,132.39 97.74,131.68 98.11,130.70 98.32,129.99 100.83,132.73 100.64,145.53 98.03,148.18 97.85,147.47 97.51,146.48 97.11,145.75"/>
    </edge>
    <edge id=":1360021_w0" function="walkingarea">
        <lane id=":1360021_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="96.88,129.67 96.83,132.67 97.31,132.39 97.74,131.68 98.11,130.70 98.42,129.64 98.66,128.68"/>
    </edge>
    <edge id=":1360021_w1" function="walkingarea">
        <lane id=":1360021_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="96.64,145.47 96.60,148.47 98.32,149.51 98.12,148.54 97.85,147.47 97.51,146.48 97.11,145.75"/>
    </edge>
    <edge id=":1360032_0" function="internal">
        <lane id=":1360032_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.40" length="7.23" shape="149.17,96.84 149.44,97.87 150.47,98.88 152.24,99.86 154.76,100.81"/>
        <lane id=":1360032_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.05" length="11.93" shape="145.98,96.55 146.33,98.75 147.83,100.73 150.46,102.48 154.22,104.00"/>
    </edge>
    <edge id=":1360032_2" function="internal">
        <lane id=":1360032_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.41" length="7.24" shape="133.38,98.87 136.03,98.38 137.95,97.73 139.14,96.93 139.61,95.96"/>
        <lane id=":1360032_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.41" length="9.94" shape="133.38,98.87 137.45,98.23 140.38,97.59 142.16,96.93 142.79,96.25"/>
    </edge>
    <edge id=":1360032_4" function="internal">
        <lane id=":1360032_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="133.38,98.87 139.56,98.17 144.22,98.18 148.80,99.02 154.76,100.81"/>
        <lane id=":1360032_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="133.33,102.10 139.44,101.40 143.93,101.39 148.34,102.21 154.22,104.00"/>
    </edge>
    <edge id=":1360032_c0" function="crossing" crossingEdges="1360004#0 -1360004#0">
        <lane id=":1360032_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="137.83,97.80 150.58,98.98" outlineShape="138.01,95.81 150.76,96.99 150.86,97.00 150.76,96.99 150.99,97.48 151.67,97.96 152.62,98.40 153.31,98.65 150.39,100.97 137.65,99.79 135.19,97.00 135.93,96.87 136.94,96.61 137.69,96.26"/>
    </edge>
    <edge id=":1360032_w0" function="walkingarea">
        <lane id=":1360032_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="153.75,97.26 150.76,96.99 150.99,97.48 151.67,97.96 152.62,98.40 153.65,98.78 154.59,99.08"/>
    </edge>
    <edge id=":1360032_w1" function="walkingarea">
        <lane id=":1360032_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="138.01,95.81 135.03,95.54 133.86,97.19 134.84,97.06 135.93,96.87 136.94,96.61 137.69,96.26"/>
    </edge>
    <edge id=":1360043_0" function="internal">
        <lane id=":1360043_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="196.50,145.48 192.50,145.42"/>
        <lane id=":1360043_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="196.55,142.28 192.55,142.22"/>
    </edge>
    <edge id=":1360043_2" function="internal">
        <lane id=":1360043_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="192.66,135.82 196.66,135.88"/>
        <lane id=":1360043_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="192.61,139.02 196.61,139.08"/>
    </edge>
    <edge id=":1360043_c0" function="crossing" crossingEdges="1360001#1 -1360001#1">
        <lane id=":1360043_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="194.68,134.25 194.48,147.05" outlineShape="196.68,134.28 196.48,147.08 192.44,149.02 192.43,150.02 196.43,150.08 196.48,147.08 192.48,147.02 196.48,147.08 192.48,147.02 192.68,134.22 196.68,134.28 196.73,131.28 192.73,131.22 192.68,134.22"/>
    </edge>
    <edge id=":1360043_c1" function="crossing" crossingEdges="-1360001#0 1360001#0">
        <lane id=":1360043_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="194.48,147.05 194.68,134.25" outlineShape="192.48,147.02 192.68,134.22 196.68,134.28 196.73,131.28 192.73,131.22 192.69,134.12 196.68,134.28 196.48,147.08 196.44,149.08 196.48,147.08"/>
    </edge>
    <edge id=":1360043_w0" function="walkingarea">
        <lane id=":1360043_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="196.48,147.08 192.48,147.02 192.43,150.02 196.43,150.08 196.48,147.08 192.48,147.02"/>
    </edge>
    <edge id=":1360043_w1" function="walkingarea">
        <lane id=":1360043_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="192.68,134.22 196.68,134.28 196.73,131.28 192.73,131.22 192.68,134.22 196.68,134.28"/>
    </edge>
    <edge id=":1360044_0" function="internal">
        <lane id=":1360044_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="251.16,146.37 247.16,146.31"/>
        <lane id=":1360044_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="251.21,143.17 247.21,143.11"/>
    </edge>
    <edge id=":1360044_2" function="internal">
        <lane id=":1360044_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="247.32,136.71 251.32,136.77"/>
        <lane id=":1360044_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="247.27,139.91 251.27,139.97"/>
    </edge>
    <edge id=":1360044_c0" function="crossing" crossingEdges="1360001#2 -1360001#2">
        <lane id=":1360044_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="249.34,135.14 249.14,147.94" outlineShape="251.34,135.17 251.14,147.97 247.14,147.91 247.09,150.91 251.09,150.97 251.13,148.07 247.14,147.91 247.34,135.11 247.38,133.11 247.34,135.11"/>
    </edge>
    <edge id=":1360044_c1" function="crossing" crossingEdges="-1360001#1 1360001#1">
        <lane id=":1360044_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="249.14,147.94 249.34,135.14" outlineShape="247.14,147.91 247.34,135.11 251.38,133.17 251.39,132.17 247.39,132.11 247.34,135.11 251.34,135.17 247.34,135.11 251.34,135.17 251.14,147.97 247.14,147.91 247.09,150.91 251.09,150.97 251.14,147.97"/>
    </edge>
    <edge id=":1360044_w0" function="walkingarea">
        <lane id=":1360044_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="251.14,147.97 247.14,147.91 247.09,150.91 251.09,150.97 251.14,147.97 247.14,147.91"/>
    </edge>
    <edge id=":1360044_w1" function="walkingarea">
        <lane id=":1360044_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="247.34,135.11 251.34,135.17 251.39,132.17 247.39,132.11 247.34,135.11 251.34,135.17"/>
    </edge>
    <edge id=":1360045_w0" function="walkingarea">
        <lane id=":1360045_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.73,148.45 280.68,151.45 280.98,132.65 280.93,135.65"/>
    </edge>
    <edge id=":1360047_0" function="internal">
        <lane id=":1360047_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.45,191.98 140.09,195.96"/>
        <lane id=":1360047_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="137.27,191.68 136.90,195.67"/>
    </edge>
    <edge id=":1360047_2" function="internal">
        <lane id=":1360047_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="130.53,195.08 130.89,191.10"/>
        <lane id=":1360047_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="133.71,195.38 134.08,191.39"/>
    </edge>
    <edge id=":1360047_c0" function="crossing" crossingEdges="-1360002#0 1360002#0">
        <lane id=":1360047_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="129.12,192.95 141.86,194.11" outlineShape="129.30,190.95 142.05,192.12 143.67,196.29 144.67,196.38 145.03,192.40 142.05,192.12 141.68,196.11 142.05,192.12 141.68,196.11 128.93,194.94"/>
    </edge>
    <edge id=":1360047_c1" function="crossing" crossingEdges="1360002#1 -1360002#1">
        <lane id=":1360047_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="141.86,194.11 129.12,192.95" outlineShape="141.68,196.10 128.83,194.93 129.30,190.96 126.31,190.68 125.95,194.67 128.93,194.94 129.30,190.96 142.05,192.12 144.04,192.30 142.05,192.12"/>
    </edge>
    <edge id=":1360047_w0" function="walkingarea">
        <lane id=":1360047_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="142.05,192.12 141.68,196.10 144.67,196.38 145.03,192.40 142.05,192.12 141.68,196.11"/>
    </edge>
    <edge id=":1360047_w1" function="walkingarea">
        <lane id=":1360047_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="128.93,194.94 129.30,190.95 126.31,190.68 125.95,194.67 128.93,194.94 129.30,190.96"/>
    </edge>
    <edge id=":1360048_0" function="internal">
        <lane id=":1360048_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="135.74,243.49 135.38,247.47"/>
        <lane id=":1360048_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="132.56,243.19 132.19,247.18"/>
    </edge>
    <edge id=":1360048_2" function="internal">
        <lane id=":1360048_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="125.82,246.60 126.18,242.61"/>
        <lane id=":1360048_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="129.00,246.89 129.37,242.90"/>
    </edge>
    <edge id=":1360048_c0" function="crossing" crossingEdges="-1360002#1 1360002#1">
        <lane id=":1360048_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="124.41,244.46 137.15,245.62" outlineShape="124.49,242.46 137.34,243.63 138.96,247.80 139.96,247.89 140.32,243.90 137.34,243.63 136.97,247.61 137.34,243.63 136.97,247.61 124.22,246.45 124.59,242.47 121.60,242.19 121.24,246.18 124.22,246.45"/>
    </edge>
    <edge id=":1360048_c1" function="crossing" crossingEdges="1360002#2 -1360002#2">
        <lane id=":1360048_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="137.15,245.62 124.41,244.46" outlineShape="136.97,247.61 124.22,246.45 124.59,242.47 121.60,242.19 121.24,246.18 124.13,246.44 124.59,242.47 137.34,243.63 136.97,247.61 139.96,247.89 140.32,243.90 137.34,243.63"/>
    </edge>
    <edge id=":1360048_w0" function="walkingarea">
        <lane id=":1360048_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="137.34,243.63 136.97,247.61 139.96,247.89 140.32,243.90 137.34,243.63 136.97,247.61"/>
    </edge>
    <edge id=":1360048_w1" function="walkingarea">
        <lane id=":1360048_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="124.22,246.45 124.59,242.47 121.60,242.19 121.24,246.18 124.22,246.45 124.59,242.47"/>
    </edge>
    <edge id=":1360049_w0" function="walkingarea">
        <lane id=":1360049_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="121.26,278.95 118.27,278.68 136.99,280.38 134.00,280.11"/>
    </edge>
    <edge id=":1360051_0" function="internal">
        <lane id=":1360051_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="88.18,143.73 84.18,143.67"/>
        <lane id=":1360051_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="88.23,140.53 84.23,140.47"/>
    </edge>
    <edge id=":1360051_2" function="internal">
        <lane id=":1360051_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="84.34,134.07 88.34,134.13"/>
        <lane id=":1360051_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="84.29,137.27 88.29,137.33"/>
    </edge>
    <edge id=":1360051_c0" function="crossing" crossingEdges="-1360003#0 1360003#0">
        <lane id=":1360051_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="86.36,132.50 86.16,145.30" outlineShape="88.36,132.53 88.16,145.33 84.12,147.27 84.11,148.27 88.11,148.33 88.16,145.33 84.16,145.27 88.16,145.33 84.16,145.27 84.36,132.47"/>
    </edge>
    <edge id=":1360051_c1" function="crossing" crossingEdges="1360003#1 -1360003#1">
        <lane id=":1360051_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="86.16,145.30 86.36,132.50" outlineShape="84.16,145.27 84.37,132.37 88.36,132.53 88.41,129.53 84.41,129.47 84.36,132.47 88.36,132.53 88.16,145.33 88.12,147.33 88.16,145.33"/>
    </edge>
    <edge id=":1360051_w0" function="walkingarea">
        <lane id=":1360051_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="88.16,145.33 84.16,145.27 84.11,148.27 88.11,148.33 88.16,145.33 84.16,145.27"/>
    </edge>
    <edge id=":1360051_w1" function="walkingarea">
        <lane id=":1360051_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="84.36,132.47 88.36,132.53 88.41,129.53 84.41,129.47 84.36,132.47 88.36,132.53"/>
    </edge>
    <edge id=":1360052_0" function="internal">
        <lane id=":1360052_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="35.65,142.88 31.65,142.82"/>
        <lane id=":1360052_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="35.70,139.68 31.70,139.62"/>
    </edge>
    <edge id=":1360052_2" function="internal">
        <lane id=":1360052_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="31.81,133.22 35.81,133.28"/>
        <lane id=":1360052_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="31.76,136.42 35.76,136.48"/>
    </edge>
    <edge id=":1360052_c0" function="crossing" crossingEdges="-1360003#1 1360003#1">
        <lane id=":1360052_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="33.83,131.65 33.63,144.45" outlineShape="35.83,131.68 35.62,144.58 31.63,144.42 31.58,147.42 35.58,147.48 35.63,144.48 31.63,144.42 31.83,131.62 31.87,129.62 31.83,131.62"/>
    </edge>
    <edge id=":1360052_c1" function="crossing" crossingEdges="1360003#2 -1360003#2">
        <lane id=":1360052_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="33.63,144.45 33.83,131.65" outlineShape="31.63,144.42 31.83,131.62 35.83,131.58 35.88,128.68 31.88,128.62 31.83,131.62 35.83,131.68 31.83,131.62 35.83,131.68 35.63,144.48 31.63,144.42 31.58,147.42 35.58,147.48 35.63,144.48"/>
    </edge>
    <edge id=":1360052_w0" function="walkingarea">
        <lane id=":1360052_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="35.63,144.48 31.63,144.42 31.58,147.42 35.58,147.48 35.63,144.48 31.63,144.42"/>
    </edge>
    <edge id=":1360052_w1" function="walkingarea">
        <lane id=":1360052_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="31.83,131.62 35.83,131.68 35.88,128.68 31.88,128.62 31.83,131.62 35.83,131.68"/>
    </edge>
    <edge id=":1360053_w0" function="walkingarea">
        <lane id=":1360053_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,131.10 0.15,128.10 -0.15,146.90 -0.10,143.90"/>
    </edge>
    <edge id=":1360055_0" function="internal">
        <lane id=":1360055_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="150.30,84.46 149.94,88.44"/>
        <lane id=":1360055_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="147.12,84.16 146.75,88.15"/>
    </edge>
    <edge id=":1360055_2" function="internal">
        <lane id=":1360055_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.38,87.56 140.74,83.58"/>
        <lane id=":1360055_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="143.56,87.86 143.93,83.87"/>
    </edge>
    <edge id=":1360055_c0" function="crossing" crossingEdges="1360004#1 -1360004#1">
        <lane id=":1360055_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="138.97,85.43 151.71,86.59" outlineShape="139.15,83.44 152.00,84.61 151.53,88.58 154.52,88.86 154.88,84.87 151.90,84.60 151.53,88.58 138.78,87.42 139.15,83.44 136.16,83.16 135.80,87.14 138.78,87.42"/>
    </edge>
    <edge id=":1360055_c1" function="crossing" crossingEdges="-1360004#0 1360004#0">
        <lane id=":1360055_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="151.71,86.59 138.97,85.43" outlineShape="151.53,88.59 138.78,87.42 139.15,83.43 138.78,87.42 139.15,83.43 151.90,84.60"/>
    </edge>
    <edge id=":1360055_w0" function="walkingarea">
        <lane id=":1360055_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="151.90,84.60 151.53,88.59 154.52,88.86 154.88,84.87 151.90,84.60 151.53,88.58"/>
    </edge>
    <edge id=":1360055_w1" function="walkingarea">
        <lane id=":1360055_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="138.78,87.42 139.15,83.44 136.16,83.16 135.80,87.14 138.78,87.42 139.15,83.43"/>
    </edge>
    <edge id=":1360056_0" function="internal">
        <lane id=":1360056_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="154.81,35.13 154.45,39.12"/>
        <lane id=":1360056_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="151.63,34.84 151.26,38.83"/>
    </edge>
    <edge id=":1360056_2" function="internal">
        <lane id=":1360056_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="144.89,38.24 145.25,34.26"/>
        <lane id=":1360056_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="148.07,38.54 148.44,34.55"/>
    </edge>
    <edge id=":1360056_c0" function="crossing" crossingEdges="1360004#2 -1360004#2">
        <lane id=":1360056_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="143.48,36.11 156.22,37.27" outlineShape="143.66,34.12 156.41,35.28 156.04,39.26 159.03,39.54 159.39,35.55 156.41,35.28 156.04,39.26 143.29,38.10 143.66,34.12 140.67,33.84 140.31,37.83 143.29,38.10"/>
    </edge>
    <edge id=":1360056_c1" function="crossing" crossingEdges="-1360004#1 1360004#1">
        <lane id=":1360056_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="156.22,37.27 143.48,36.11" outlineShape="156.04,39.26 143.29,38.10 141.67,33.93 140.67,33.84 140.31,37.83 143.29,38.10 143.66,34.12 143.29,38.10 143.66,34.12 156.41,35.28 156.04,39.26 159.03,39.54 159.39,35.55 156.41,35.28"/>
    </edge>
    <edge id=":1360056_w0" function="walkingarea">
        <lane id=":1360056_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.41,35.28 156.04,39.26 159.03,39.54 159.39,35.55 156.41,35.28 156.04,39.26"/>
    </edge>
    <edge id=":1360056_w1" function="walkingarea">
        <lane id=":1360056_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="143.29,38.10 143.66,34.12 140.67,33.84 140.31,37.83 143.29,38.10 143.66,34.12"/>
    </edge>
    <edge id=":1360057_w0" function="walkingarea">
        <lane id=":1360057_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="159.57,0.58 162.56,0.85 143.84,-0.85 146.83,-0.58"/>
    </edge>

    <edge id="-1360001#0" from="1360043" to="1360000" name="Via roundabout 12 2" priority="12" type="highway.primary" shape="194.58,140.65 186.55,140.52 180.53,140.42">
        <lane id="-1360001#0_0" index="0" allow="pedestrian" speed="13.89" length="8.50" width="3.00" shape="192.45,148.52 186.42,148.42 183.95,148.38"/>
        <lane id="-1360001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.50" shape="192.50,145.42 186.47,145.32 184.00,145.28"/>
        <lane id="-1360001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.50" shape="192.55,142.22 186.52,142.12 184.06,142.08"/>
    </edge>
    <edge id="-1360001#1" from="1360044" to="1360043" name="Via roundabout 12 2" priority="12" type="highway.primary">
        <lane id="-1360001#1_0" index="0" allow="pedestrian" speed="13.89" length="50.67" width="3.00" shape="247.11,149.41 196.45,148.58"/>
        <lane id="-1360001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.67" shape="247.16,146.31 196.50,145.48"/>
        <lane id="-1360001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.67" shape="247.21,143.11 196.55,142.28"/>
    </edge>
    <edge id="-1360001#2" from="1360045" to="1360044" name="Via roundabout 12 2" priority="12" type="highway.primary">
        <lane id="-1360001#2_0" index="0" allow="pedestrian" speed="13.89" length="29.59" width="3.00" shape="280.70,149.95 251.11,149.47"/>
        <lane id="-1360001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.59" shape="280.75,146.85 251.16,146.37"/>
        <lane id="-1360001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.59" shape="280.80,143.65 251.21,143.17"/>
    </edge>
    <edge id="-1360002#0" from="1360047" to="1360011" name="Via roundabout 12 3" priority="12" type="highway.primary" shape="135.49,193.53 136.22,185.56 136.77,179.59">
        <lane id="-1360002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.43" width="3.00" shape="127.81,190.82 128.35,184.84 128.58,182.42"/>
        <lane id="-1360002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.43" shape="130.89,191.10 131.44,185.12 131.66,182.71"/>
        <lane id="-1360002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.43" shape="134.08,191.39 134.63,185.41 134.85,183.00"/>
    </edge>
    <edge id="-1360002#1" from="1360048" to="1360047" name="Via roundabout 12 3" priority="12" type="highway.primary">
        <lane id="-1360002#1_0" index="0" allow="pedestrian" speed="13.89" length="47.72" width="3.00" shape="123.09,242.33 127.44,194.80"/>
        <lane id="-1360002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.72" shape="126.18,242.61 130.53,195.08"/>
        <lane id="-1360002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.72" shape="129.37,242.90 133.71,195.38"/>
    </edge>
    <edge id="-1360002#2" from="1360049" to="1360048" name="Via roundabout 12 3" priority="12" type="highway.primary">
        <lane id="-1360002#2_0" index="0" allow="pedestrian" speed="13.89" length="32.63" width="3.00" shape="119.76,278.81 122.73,246.31"/>
        <lane id="-1360002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.63" shape="122.85,279.09 125.82,246.60"/>
        <lane id="-1360002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.63" shape="126.04,279.38 129.00,246.89"/>
    </edge>
    <edge id="-1360003#0" from="1360051" to="1360021" name="Via roundabout 12 4" priority="12" type="highway.primary" shape="86.26,138.90 94.28,139.03 100.30,139.12">
        <lane id="-1360003#0_0" index="0" allow="pedestrian" speed="13.89" length="8.47" width="3.00" shape="88.39,131.03 94.40,131.13 96.85,131.17"/>
        <lane id="-1360003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.47" shape="88.34,134.13 94.36,134.23 96.81,134.27"/>
        <lane id="-1360003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.47" shape="88.29,137.33 94.31,137.43 96.76,137.47"/>
    </edge>
    <edge id="-1360003#1" from="1360052" to="1360051" name="Via roundabout 12 4" priority="12" type="highway.primary">
        <lane id="-1360003#1_0" index="0" allow="pedestrian" speed="13.89" length="48.54" width="3.00" shape="35.86,130.18 84.39,130.97"/>
        <lane id="-1360003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.54" shape="35.81,133.28 84.34,134.07"/>
        <lane id="-1360003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.54" shape="35.76,136.48 84.29,137.27"/>
    </edge>
    <edge id="-1360003#2" from="1360053" to="1360052" name="Via roundabout 12 4" priority="12" type="highway.primary">
        <lane id="-1360003#2_0" index="0" allow="pedestrian" speed="13.89" length="31.73" width="3.00" shape="0.13,129.60 31.86,130.12"/>
        <lane id="-1360003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.73" shape="0.08,132.70 31.81,133.22"/>
        <lane id="-1360003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.73" shape="0.03,135.90 31.76,136.42"/>
    </edge>
    <edge id="-1360004#0" from="1360055" to="1360032" name="Via roundabout 12 5" priority="12" type="highway.primary" shape="145.34,86.01 144.61,93.97 144.06,99.94">
        <lane id="-1360004#0_0" index="0" allow="pedestrian" speed="13.89" length="8.43" width="3.00" shape="153.02,88.72 152.48,94.69 152.25,97.12"/>
        <lane id="-1360004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.43" shape="149.94,88.44 149.39,94.41 149.17,96.84"/>
        <lane id="-1360004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.43" shape="146.75,88.15 146.20,94.12 145.98,96.55"/>
    </edge>
    <edge id="-1360004#1" from="1360056" to="1360055" name="Via roundabout 12 5" priority="12" type="highway.primary">
        <lane id="-1360004#1_0" index="0" allow="pedestrian" speed="13.89" length="45.53" width="3.00" shape="157.54,39.40 153.39,84.74"/>
        <lane id="-1360004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.53" shape="154.45,39.12 150.30,84.46"/>
        <lane id="-1360004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.53" shape="151.26,38.83 147.12,84.16"/>
    </edge>
    <edge id="-1360004#2" from="1360057" to="1360056" name="Via roundabout 12 5" priority="12" type="highway.primary">
        <lane id="-1360004#2_0" index="0" allow="pedestrian" speed="13.89" length="34.84" width="3.00" shape="161.07,0.72 157.90,35.42"/>
        <lane id="-1360004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.84" shape="157.98,0.44 154.81,35.13"/>
        <lane id="-1360004#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.84" shape="154.79,0.15 151.63,34.84"/>
    </edge>
    <edge id="1360000#0" from="1360000" to="1360011" name="Rotatoria Via roundabout 12 1" priority="11" type="highway.secondary" spreadType="center" shape="180.53,140.42 179.99,146.37 178.56,152.18 176.28,157.70 173.20,162.83 169.38,167.44 164.92,171.44 159.91,174.72 154.47,177.22 148.71,178.90 142.77,179.69 136.77,179.59">
        <lane id="1360000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="44.35" shape="180.46,151.16 180.08,152.68 177.71,158.42 174.51,163.76 170.54,168.55 165.90,172.71 160.69,176.12 155.03,178.72 149.04,180.47 147.45,180.68"/>
        <lane id="1360000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="44.35" shape="177.24,150.87 177.04,151.68 174.85,156.98 171.89,161.90 168.22,166.33 163.94,170.17 159.13,173.32 153.91,175.72 148.38,177.33 147.51,177.45"/>
    </edge>
    <edge id="1360000#1" from="1360011" to="1360021" name="Rotatoria Via roundabout 12 1" priority="11" type="highway.secondary" spreadType="center" shape="136.77,179.59 130.85,178.61 125.16,176.75 119.80,174.07 114.90,170.63 110.57,166.49 106.90,161.75 103.99,156.53 101.89,150.94 100.64,145.08 100.30,139.12">
        <lane id="1360000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="38.34" shape="126.06,178.73 124.55,178.23 118.98,175.45 113.88,171.87 109.38,167.56 105.56,162.63 102.53,157.20 100.35,151.39 100.02,149.86"/>
        <lane id="1360000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="38.34" shape="126.59,175.53 125.77,175.27 120.62,172.69 115.92,169.39 111.76,165.42 108.24,160.87 105.45,155.86 103.43,150.49 103.26,149.67"/>
    </edge>
    <edge id="1360000#2" from="1360021" to="1360032" name="Rotatoria Via roundabout 12 1" priority="11" type="highway.secondary" spreadType="center" shape="100.30,139.12 100.84,133.16 102.27,127.37 104.55,121.84 107.63,116.71 111.45,112.10 115.91,108.11 120.92,104.82 126.36,102.31 132.12,100.65 138.06,99.85 144.06,99.94">
        <lane id="1360000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="44.35" shape="100.37,128.38 100.75,126.87 103.12,121.12 106.32,115.78 110.29,110.99 114.93,106.84 120.14,103.42 125.80,100.81 131.79,99.08 133.38,98.87"/>
        <lane id="1360000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="44.35" shape="103.60,128.68 103.79,127.87 105.98,122.56 108.94,117.64 112.61,113.21 116.89,109.38 121.70,106.22 126.92,103.81 132.45,102.22 133.33,102.10"/>
    </edge>
    <edge id="1360000#3" from="1360032" to="1360000" name="Rotatoria Via roundabout 12 1" priority="11" type="highway.secondary" spreadType="center" shape="144.06,99.94 149.98,100.94 155.67,102.79 161.03,105.47 165.93,108.92 170.26,113.06 173.93,117.78 176.84,123.01 178.94,128.61 180.18,134.45 180.53,140.42">
        <lane id="1360000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="38.35" shape="154.76,100.81 156.28,101.31 161.85,104.09 166.95,107.68 171.45,111.98 175.27,116.89 178.30,122.34 180.48,128.16 180.80,129.68"/>
        <lane id="1360000#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="38.35" shape="154.22,104.00 155.06,104.27 160.21,106.85 164.91,110.16 169.07,114.14 172.59,118.67 175.38,123.68 177.40,129.06 177.57,129.88"/>
    </edge>
    <edge id="1360001#0" from="1360000" to="1360043" name="Via roundabout 12 2" priority="12" type="highway.primary" shape="180.53,140.42 186.55,140.52 194.58,140.65">
        <lane id="1360001#0_0" index="0" allow="pedestrian" speed="13.89" length="8.50" width="3.00" shape="184.22,132.58 186.68,132.62 192.71,132.72"/>
        <lane id="1360001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.50" shape="184.16,135.68 186.63,135.72 192.66,135.82"/>
        <lane id="1360001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.50" shape="184.11,138.88 186.58,138.92 192.61,139.02"/>
    </edge>
    <edge id="1360001#1" from="1360043" to="1360044" name="Via roundabout 12 2" priority="12" type="highway.primary">
        <lane id="1360001#1_0" index="0" allow="pedestrian" speed="13.89" length="50.67" width="3.00" shape="196.71,132.78 247.37,133.61"/>
        <lane id="1360001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.67" shape="196.66,135.88 247.32,136.71"/>
        <lane id="1360001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.67" shape="196.61,139.08 247.27,139.91"/>
    </edge>
    <edge id="1360001#2" from="1360044" to="1360045" name="Via roundabout 12 2" priority="12" type="highway.primary">
        <lane id="1360001#2_0" index="0" allow="pedestrian" speed="13.89" length="29.59" width="3.00" shape="251.37,133.67 280.96,134.15"/>
        <lane id="1360001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.59" shape="251.32,136.77 280.91,137.25"/>
        <lane id="1360001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.59" shape="251.27,139.97 280.86,140.45"/>
    </edge>
    <edge id="1360002#0" from="1360011" to="1360047" name="Via roundabout 12 3" priority="12" type="highway.primary" shape="136.77,179.59 136.22,185.56 135.49,193.53">
        <lane id="1360002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.43" width="3.00" shape="144.31,183.87 144.09,186.28 143.54,192.26"/>
        <lane id="1360002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.43" shape="141.22,183.59 141.00,186.00 140.45,191.98"/>
        <lane id="1360002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.43" shape="138.04,183.29 137.81,185.71 137.27,191.68"/>
    </edge>
    <edge id="1360002#1" from="1360047" to="1360048" name="Via roundabout 12 3" priority="12" type="highway.primary">
        <lane id="1360002#1_0" index="0" allow="pedestrian" speed="13.89" length="47.72" width="3.00" shape="143.18,196.24 138.83,243.77"/>
        <lane id="1360002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.72" shape="140.09,195.96 135.74,243.49"/>
        <lane id="1360002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.72" shape="136.90,195.67 132.56,243.19"/>
    </edge>
    <edge id="1360002#2" from="1360048" to="1360049" name="Via roundabout 12 3" priority="12" type="highway.primary">
        <lane id="1360002#2_0" index="0" allow="pedestrian" speed="13.89" length="32.63" width="3.00" shape="138.47,247.75 135.50,280.25"/>
        <lane id="1360002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.63" shape="135.38,247.47 132.41,279.97"/>
        <lane id="1360002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.63" shape="132.19,247.18 129.22,279.68"/>
    </edge>
    <edge id="1360003#0" from="1360021" to="1360051" name="Via roundabout 12 4" priority="12" type="highway.primary" shape="100.30,139.12 94.28,139.03 86.26,138.90">
        <lane id="1360003#0_0" index="0" allow="pedestrian" speed="13.89" length="8.48" width="3.00" shape="96.62,146.97 94.16,146.93 88.13,146.83"/>
        <lane id="1360003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.48" shape="96.66,143.87 94.20,143.83 88.18,143.73"/>
        <lane id="1360003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.48" shape="96.71,140.67 94.25,140.63 88.23,140.53"/>
    </edge>
    <edge id="1360003#1" from="1360051" to="1360052" name="Via roundabout 12 4" priority="12" type="highway.primary">
        <lane id="1360003#1_0" index="0" allow="pedestrian" speed="13.89" length="48.54" width="3.00" shape="84.13,146.77 35.60,145.98"/>
        <lane id="1360003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.54" shape="84.18,143.67 35.65,142.88"/>
        <lane id="1360003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.54" shape="84.23,140.47 35.70,139.68"/>
    </edge>
    <edge id="1360003#2" from="1360052" to="1360053" name="Via roundabout 12 4" priority="12" type="highway.primary">
        <lane id="1360003#2_0" index="0" allow="pedestrian" speed="13.89" length="31.73" width="3.00" shape="31.60,145.92 -0.13,145.40"/>
        <lane id="1360003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.73" shape="31.65,142.82 -0.08,142.30"/>
        <lane id="1360003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.73" shape="31.70,139.62 -0.03,139.10"/>
    </edge>
    <edge id="1360004#0" from="1360032" to="1360055" name="Via roundabout 12 5" priority="12" type="highway.primary" shape="144.06,99.94 144.61,93.97 145.34,86.01">
        <lane id="1360004#0_0" index="0" allow="pedestrian" speed="13.89" length="8.43" width="3.00" shape="136.52,95.67 136.74,93.25 137.29,87.28"/>
        <lane id="1360004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.43" shape="139.61,95.96 139.83,93.53 140.38,87.56"/>
        <lane id="1360004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.43" shape="142.79,96.25 143.02,93.82 143.56,87.86"/>
    </edge>
    <edge id="1360004#1" from="1360055" to="1360056" name="Via roundabout 12 5" priority="12" type="highway.primary">
        <lane id="1360004#1_0" index="0" allow="pedestrian" speed="13.89" length="45.53" width="3.00" shape="137.65,83.30 141.80,37.96"/>
        <lane id="1360004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.53" shape="140.74,83.58 144.89,38.24"/>
        <lane id="1360004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.53" shape="143.93,83.87 148.07,38.54"/>
    </edge>
    <edge id="1360004#2" from="1360056" to="1360057" name="Via roundabout 12 5" priority="12" type="highway.primary">
        <lane id="1360004#2_0" index="0" allow="pedestrian" speed="13.89" length="34.84" width="3.00" shape="142.16,33.98 145.33,-0.72"/>
        <lane id="1360004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.84" shape="145.25,34.26 148.42,-0.44"/>
        <lane id="1360004#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.84" shape="148.44,34.55 151.61,-0.15"/>
    </edge>

    <junction id="1360000" type="priority" x="180.53" y="140.42" incLanes="-1360001#0_0 -1360001#0_1 -1360001#0_2 1360000#3_0 1360000#3_1 :1360000_w1_0" intLanes=":1360000_0_0 :1360000_0_1 :1360000_2_0 :1360000_2_1 :1360000_4_0 :1360000_4_1 :1360000_c0_0" shape="183.93,149.88 184.24,131.08 183.37,130.90 183.03,130.69 182.76,130.41 182.56,130.04 182.42,129.59 175.96,129.97 176.85,134.33 177.38,137.62 177.53,140.37 177.29,143.12 176.66,146.39 175.62,150.72 182.07,151.31 182.44,150.50 182.71,150.22 183.06,150.03 183.46,149.91">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1360011" type="priority" x="136.77" y="179.59" incLanes="1360000#0_0 1360000#0_1 -1360002#0_0 -1360002#0_1 -1360002#0_2 :1360011_w1_0" intLanes=":1360011_0_0 :1360011_0_1 :1360011_2_0 :1360011_2_1 :1360011_4_0 :1360011_4_1 :1360011_c0_0" shape="147.43,182.30 147.53,175.83 143.11,176.39 139.79,176.66 137.04,176.61 134.32,176.17 131.10,175.29 126.86,173.94 125.79,180.32 126.57,180.75 126.83,181.05 127.00,181.40 127.08,181.81 127.08,182.28 145.80,184.01 146.05,183.15 146.28,182.82 146.59,182.58 146.97,182.40">
        <request index="0" response="1000000" foes="1000000" cont="0"/>
        <request index="1" response="1000000" foes="1000000" cont="0"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="0000000" foes="0100000" cont="0"/>
        <request index="4" response="1000100" foes="1000100" cont="0"/>
        <request index="5" response="1001100" foes="1001100" cont="0"/>
        <request index="6" response="0000000" foes="0110011" cont="0"/>
    </junction>
    <junction id="1360021" type="priority" x="100.30" y="139.12" incLanes="1360000#1_0 1360000#1_1 -1360003#0_0 -1360003#0_1 -1360003#0_2 :1360021_w1_0" intLanes=":1360021_0_0 :1360021_0_1 :1360021_2_0 :1360021_2_1 :1360021_4_0 :1360021_4_1 :1360021_c0_0" shape="98.41,149.96 104.87,149.58 103.97,145.22 103.44,141.93 103.29,139.17 103.53,136.43 104.17,133.16 105.21,128.82 98.76,128.23 98.39,129.04 98.11,129.32 97.76,129.52 97.35,129.63 96.88,129.67 96.60,148.47 97.46,148.64 97.80,148.85 98.07,149.14 98.27,149.51">
        <request index="0" response="1000000" foes="1000000" cont="0"/>
        <request index="1" response="1000000" foes="1000000" cont="0"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="0000000" foes="0100000" cont="0"/>
        <request index="4" response="1000100" foes="1000100" cont="0"/>
        <request index="5" response="1001100" foes="1001100" cont="0"/>
        <request index="6" response="0000000" foes="0110011" cont="0"/>
    </junction>
    <junction id="1360032" type="priority" x="144.06" y="99.94" incLanes="-1360004#0_0 -1360004#0_1 -1360004#0_2 1360000#2_0 1360000#2_1 :1360032_w1_0" intLanes=":1360032_0_0 :1360032_0_1 :1360032_2_0 :1360032_2_1 :1360032_4_0 :1360032_4_1 :1360032_c0_0" shape="153.95,105.60 155.04,99.22 154.26,98.80 154.00,98.50 153.83,98.14 153.74,97.73 153.75,97.26 135.03,95.54 134.78,96.40 134.55,96.72 134.24,96.97 133.86,97.15 133.40,97.25 133.31,103.72 137.72,103.16 141.04,102.88 143.79,102.94 146.50,103.38 149.71,104.25">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1360043" type="priority" x="194.58" y="140.65" incLanes="-1360001#1_0 -1360001#1_1 -1360001#1_2 1360001#0_0 1360001#0_1 1360001#0_2 :1360043_w1_0 :1360043_w0_0" intLanes=":1360043_0_0 :1360043_0_1 :1360043_2_0 :1360043_2_1 :1360043_c0_0 :1360043_c1_0" shape="196.43,150.08 196.73,131.28 192.73,131.22 192.43,150.02">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1360044" type="priority" x="249.24" y="141.54" incLanes="-1360001#2_0 -1360001#2_1 -1360001#2_2 1360001#1_0 1360001#1_1 1360001#1_2 :1360044_w1_0 :1360044_w0_0" intLanes=":1360044_0_0 :1360044_0_1 :1360044_2_0 :1360044_2_1 :1360044_c0_0 :1360044_c1_0" shape="251.09,150.97 251.39,132.17 247.39,132.11 247.09,150.91">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1360045" type="dead_end" x="280.83" y="142.05" incLanes="1360001#2_0 1360001#2_1 1360001#2_2" intLanes="" shape="280.83,142.05 280.98,132.65 280.83,142.05"/>
    <junction id="1360047" type="priority" x="135.49" y="193.53" incLanes="1360002#0_0 1360002#0_1 1360002#0_2 -1360002#1_0 -1360002#1_1 -1360002#1_2 :1360047_w1_0 :1360047_w0_0" intLanes=":1360047_0_0 :1360047_0_1 :1360047_2_0 :1360047_2_1 :1360047_c0_0 :1360047_c1_0" shape="145.03,192.40 126.31,190.68 125.95,194.67 144.67,196.38">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1360048" type="priority" x="130.78" y="245.04" incLanes="1360002#1_0 1360002#1_1 1360002#1_2 -1360002#2_0 -1360002#2_1 -1360002#2_2 :1360048_w1_0 :1360048_w0_0" intLanes=":1360048_0_0 :1360048_0_1 :1360048_2_0 :1360048_2_1 :1360048_c0_0 :1360048_c1_0" shape="140.32,243.90 121.60,242.19 121.24,246.18 139.96,247.89">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1360049" type="dead_end" x="127.63" y="279.53" incLanes="1360002#2_0 1360002#2_1 1360002#2_2" intLanes="" shape="127.63,279.53 136.99,280.38 127.63,279.53"/>
    <junction id="1360051" type="priority" x="86.26" y="138.90" incLanes="1360003#0_0 1360003#0_1 1360003#0_2 -1360003#1_0 -1360003#1_1 -1360003#1_2 :1360051_w1_0 :1360051_w0_0" intLanes=":1360051_0_0 :1360051_0_1 :1360051_2_0 :1360051_2_1 :1360051_c0_0 :1360051_c1_0" shape="88.11,148.33 88.41,129.53 84.41,129.47 84.11,148.27">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1360052" type="priority" x="33.73" y="138.05" incLanes="1360003#1_0 1360003#1_1 1360003#1_2 -1360003#2_0 -1360003#2_1 -1360003#2_2 :1360052_w1_0 :1360052_w0_0" intLanes=":1360052_0_0 :1360052_0_1 :1360052_2_0 :1360052_2_1 :1360052_c0_0 :1360052_c1_0" shape="35.58,147.48 35.88,128.68 31.88,128.62 31.58,147.42">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1360053" type="dead_end" x="0.00" y="137.50" incLanes="1360003#2_0 1360003#2_1 1360003#2_2" intLanes="" shape="-0.00,137.50 -0.15,146.90 -0.00,137.50"/>
    <junction id="1360055" type="priority" x="145.34" y="86.01" incLanes="-1360004#1_0 -1360004#1_1 -1360004#1_2 1360004#0_0 1360004#0_1 1360004#0_2 :1360055_w1_0 :1360055_w0_0" intLanes=":1360055_0_0 :1360055_0_1 :1360055_2_0 :1360055_2_1 :1360055_c0_0 :1360055_c1_0" shape="154.88,84.87 136.16,83.16 135.80,87.14 154.52,88.86">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1360056" type="priority" x="149.85" y="36.69" incLanes="-1360004#2_0 -1360004#2_1 -1360004#2_2 1360004#1_0 1360004#1_1 1360004#1_2 :1360056_w1_0 :1360056_w0_0" intLanes=":1360056_0_0 :1360056_0_1 :1360056_2_0 :1360056_2_1 :1360056_c0_0 :1360056_c1_0" shape="159.39,35.55 140.67,33.84 140.31,37.83 159.03,39.54">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1360057" type="dead_end" x="153.20" y="0.00" incLanes="1360004#2_0 1360004#2_1 1360004#2_2" intLanes="" shape="153.20,0.00 143.84,-0.85 153.20,0.00"/>

    <connection from="-1360001#0" to="1360000#0" fromLane="1" toLane="0" via=":1360000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1360001#0" to="1360000#0" fromLane="2" toLane="1" via=":1360000_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1360001#1" to="-1360001#0" fromLane="1" toLane="1" via=":1360043_0_0" dir="s" state="M"/>
    <connection from="-1360001#1" to="-1360001#0" fromLane="2" toLane="2" via=":1360043_0_1" dir="s" state="M"/>
    <connection from="-1360001#2" to="-1360001#1" fromLane="1" toLane="1" via=":1360044_0_0" dir="s" state="M"/>
    <connection from="-1360001#2" to="-1360001#1" fromLane="2" toLane="2" via=":1360044_0_1" dir="s" state="M"/>
    <connection from="-1360002#0" to="1360000#1" fromLane="1" toLane="0" via=":1360011_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1360002#0" to="1360000#1" fromLane="2" toLane="1" via=":1360011_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1360002#1" to="-1360002#0" fromLane="1" toLane="1" via=":1360047_2_0" dir="s" state="M"/>
    <connection from="-1360002#1" to="-1360002#0" fromLane="2" toLane="2" via=":1360047_2_1" dir="s" state="M"/>
    <connection from="-1360002#2" to="-1360002#1" fromLane="1" toLane="1" via=":1360048_2_0" dir="s" state="M"/>
    <connection from="-1360002#2" to="-1360002#1" fromLane="2" toLane="2" via=":1360048_2_1" dir="s" state="M"/>
    <connection from="-1360003#0" to="1360000#2" fromLane="1" toLane="0" via=":1360021_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1360003#0" to="1360000#2" fromLane="2" toLane="1" via=":1360021_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1360003#1" to="-1360003#0" fromLane="1" toLane="1" via=":1360051_2_0" dir="s" state="M"/>
    <connection from="-1360003#1" to="-1360003#0" fromLane="2" toLane="2" via=":1360051_2_1" dir="s" state="M"/>
    <connection from="-1360003#2" to="-1360003#1" fromLane="1" toLane="1" via=":1360052_2_0" dir="s" state="M"/>
    <connection from="-1360003#2" to="-1360003#1" fromLane="2" toLane="2" via=":1360052_2_1" dir="s" state="M"/>
    <connection from="-1360004#0" to="1360000#3" fromLane="1" toLane="0" via=":1360032_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1360004#0" to="1360000#3" fromLane="2" toLane="1" via=":1360032_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1360004#1" to="-1360004#0" fromLane="1" toLane="1" via=":1360055_0_0" dir="s" state="M"/>
    <connection from="-1360004#1" to="-1360004#0" fromLane="2" toLane="2" via=":1360055_0_1" dir="s" state="M"/>
    <connection from="-1360004#2" to="-1360004#1" fromLane="1" toLane="1" via=":1360056_0_0" dir="s" state="M"/>
    <connection from="-1360004#2" to="-1360004#1" fromLane="2" toLane="2" via=":1360056_0_1" dir="s" state="M"/>
    <connection from="1360000#0" to="1360002#0" fromLane="0" toLane="1" via=":1360011_0_0" dir="r" state="m"/>
    <connection from="1360000#0" to="1360002#0" fromLane="0" toLane="2" via=":1360011_0_1" dir="r" state="m"/>
    <connection from="1360000#0" to="1360000#1" fromLane="0" toLane="0" via=":1360011_2_0" dir="s" state="M"/>
    <connection from="1360000#0" to="1360000#1" fromLane="1" toLane="1" via=":1360011_2_1" dir="s" state="M"/>
    <connection from="1360000#1" to="1360003#0" fromLane="0" toLane="1" via=":1360021_0_0" dir="r" state="m"/>
    <connection from="1360000#1" to="1360003#0" fromLane="0" toLane="2" via=":1360021_0_1" dir="r" state="m"/>
    <connection from="1360000#1" to="1360000#2" fromLane="0" toLane="0" via=":1360021_2_0" dir="s" state="M"/>
    <connection from="1360000#1" to="1360000#2" fromLane="1" toLane="1" via=":1360021_2_1" dir="s" state="M"/>
    <connection from="1360000#2" to="1360004#0" fromLane="0" toLane="1" via=":1360032_2_0" dir="r" state="m"/>
    <connection from="1360000#2" to="1360004#0" fromLane="0" toLane="2" via=":1360032_2_1" dir="r" state="m"/>
    <connection from="1360000#2" to="1360000#3" fromLane="0" toLane="0" via=":1360032_4_0" dir="s" state="M"/>
    <connection from="1360000#2" to="1360000#3" fromLane="1" toLane="1" via=":1360032_4_1" dir="s" state="M"/>
    <connection from="1360000#3" to="1360001#0" fromLane="0" toLane="1" via=":1360000_2_0" dir="r" state="m"/>
    <connection from="1360000#3" to="1360001#0" fromLane="0" toLane="2" via=":1360000_2_1" dir="r" state="m"/>
    <connection from="1360000#3" to="1360000#0" fromLane="0" toLane="0" via=":1360000_4_0" dir="s" state="M"/>
    <connection from="1360000#3" to="1360000#0" fromLane="1" toLane="1" via=":1360000_4_1" dir="s" state="M"/>
    <connection from="1360001#0" to="1360001#1" fromLane="1" toLane="1" via=":1360043_2_0" dir="s" state="M"/>
    <connection from="1360001#0" to="1360001#1" fromLane="2" toLane="2" via=":1360043_2_1" dir="s" state="M"/>
    <connection from="1360001#1" to="1360001#2" fromLane="1" toLane="1" via=":1360044_2_0" dir="s" state="M"/>
    <connection from="1360001#1" to="1360001#2" fromLane="2" toLane="2" via=":1360044_2_1" dir="s" state="M"/>
    <connection from="1360002#0" to="1360002#1" fromLane="1" toLane="1" via=":1360047_0_0" dir="s" state="M"/>
    <connection from="1360002#0" to="1360002#1" fromLane="2" toLane="2" via=":1360047_0_1" dir="s" state="M"/>
    <connection from="1360002#1" to="1360002#2" fromLane="1" toLane="1" via=":1360048_0_0" dir="s" state="M"/>
    <connection from="1360002#1" to="1360002#2" fromLane="2" toLane="2" via=":1360048_0_1" dir="s" state="M"/>
    <connection from="1360003#0" to="1360003#1" fromLane="1" toLane="1" via=":1360051_0_0" dir="s" state="M"/>
    <connection from="1360003#0" to="1360003#1" fromLane="2" toLane="2" via=":1360051_0_1" dir="s" state="M"/>
    <connection from="1360003#1" to="1360003#2" fromLane="1" toLane="1" via=":1360052_0_0" dir="s" state="M"/>
    <connection from="1360003#1" to="1360003#2" fromLane="2" toLane="2" via=":1360052_0_1" dir="s" state="M"/>
    <connection from="1360004#0" to="1360004#1" fromLane="1" toLane="1" via=":1360055_2_0" dir="s" state="M"/>
    <connection from="1360004#0" to="1360004#1" fromLane="2" toLane="2" via=":1360055_2_1" dir="s" state="M"/>
    <connection from="1360004#1" to="1360004#2" fromLane="1" toLane="1" via=":1360056_2_0" dir="s" state="M"/>
    <connection from="1360004#1" to="1360004#2" fromLane="2" toLane="2" via=":1360056_2_1" dir="s" state="M"/>

    <connection from=":1360000_0" to="1360000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1360000_0" to="1360000#0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1360000_2" to="1360001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1360000_2" to="1360001#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1360000_4" to="1360000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360000_4" to="1360000#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1360011_0" to="1360002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1360011_0" to="1360002#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1360011_2" to="1360000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360011_2" to="1360000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1360011_4" to="1360000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1360011_4" to="1360000#1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1360021_0" to="1360003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1360021_0" to="1360003#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1360021_2" to="1360000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360021_2" to="1360000#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1360021_4" to="1360000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1360021_4" to="1360000#2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1360032_0" to="1360000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1360032_0" to="1360000#3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1360032_2" to="1360004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1360032_2" to="1360004#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1360032_4" to="1360000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360032_4" to="1360000#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1360043_0" to="-1360001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360043_0" to="-1360001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360043_2" to="1360001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360043_2" to="1360001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360044_0" to="-1360001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360044_0" to="-1360001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360044_2" to="1360001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360044_2" to="1360001#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360047_0" to="1360002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360047_0" to="1360002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360047_2" to="-1360002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360047_2" to="-1360002#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360048_0" to="1360002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360048_0" to="1360002#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360048_2" to="-1360002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360048_2" to="-1360002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360051_0" to="1360003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360051_0" to="1360003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360051_2" to="-1360003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360051_2" to="-1360003#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360052_0" to="1360003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360052_0" to="1360003#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360052_2" to="-1360003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360052_2" to="-1360003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360055_0" to="-1360004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360055_0" to="-1360004#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360055_2" to="1360004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360055_2" to="1360004#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360056_0" to="-1360004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360056_0" to="-1360004#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1360056_2" to="1360004#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1360056_2" to="1360004#2" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1360000_c0" to=":1360000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360001#0" to=":1360000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360000_w1" to=":1360000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360000_w1" to="1360001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360011_c0" to=":1360011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360002#0" to=":1360011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360011_w1" to=":1360011_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360011_w1" to="1360002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360021_c0" to=":1360021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360003#0" to=":1360021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360021_w1" to=":1360021_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360021_w1" to="1360003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360032_c0" to=":1360032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360004#0" to=":1360032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360032_w1" to=":1360032_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360032_w1" to="1360004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360043_c0" to=":1360043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360043_c1" to=":1360043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360043_w0" to=":1360043_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360043_w0" to="-1360001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360001#1" to=":1360043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360043_w1" to=":1360043_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360043_w1" to="1360001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360001#0" to=":1360043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360044_c0" to=":1360044_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360044_c1" to=":1360044_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360044_w0" to=":1360044_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360044_w0" to="-1360001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360001#2" to=":1360044_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360044_w1" to=":1360044_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360044_w1" to="1360001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360001#1" to=":1360044_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360045_w0" to="-1360001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360001#2" to=":1360045_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360047_c0" to=":1360047_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360047_c1" to=":1360047_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360047_w0" to=":1360047_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360047_w0" to="1360002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360002#0" to=":1360047_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360047_w1" to=":1360047_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360047_w1" to="-1360002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360002#1" to=":1360047_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360048_c0" to=":1360048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360048_c1" to=":1360048_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360048_w0" to=":1360048_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360048_w0" to="1360002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360002#1" to=":1360048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360048_w1" to=":1360048_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360048_w1" to="-1360002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360002#2" to=":1360048_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360049_w0" to="-1360002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360002#2" to=":1360049_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360051_c0" to=":1360051_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360051_c1" to=":1360051_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360051_w0" to=":1360051_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360051_w0" to="1360003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360003#0" to=":1360051_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360051_w1" to=":1360051_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360051_w1" to="-1360003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360003#1" to=":1360051_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360052_c0" to=":1360052_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360052_c1" to=":1360052_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360052_w0" to=":1360052_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360052_w0" to="1360003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360003#1" to=":1360052_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360052_w1" to=":1360052_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360052_w1" to="-1360003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360003#2" to=":1360052_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360053_w0" to="-1360003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360003#2" to=":1360053_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360055_c0" to=":1360055_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360055_c1" to=":1360055_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360055_w0" to=":1360055_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360055_w0" to="-1360004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360004#1" to=":1360055_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360055_w1" to=":1360055_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360055_w1" to="1360004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360004#0" to=":1360055_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360056_c0" to=":1360056_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360056_c1" to=":1360056_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360056_w0" to=":1360056_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360056_w0" to="-1360004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1360004#2" to=":1360056_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360056_w1" to=":1360056_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1360056_w1" to="1360004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360004#1" to=":1360056_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1360057_w0" to="-1360004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1360004#2" to=":1360057_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1360000 1360011 1360021 1360032" edges="1360000#0 1360000#1 1360000#2 1360000#3"/>

</net>
