<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_heldout_01, osm/parma.osm cropped to bbox 10.3754220,44.7648710,10.3792240,44.7675700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-608854.52,-4957764.27" convBoundary="0.00,0.00,280.68,279.02" origBoundary="10.375549,44.764961,10.379098,44.767480" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1460000_0" function="internal">
        <lane id=":1460000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.85" length="6.99" shape="192.18,141.88 191.46,142.23 190.59,143.29 189.55,145.07 188.35,147.56"/>
    </edge>
    <edge id=":1460000_1" function="internal">
        <lane id=":1460000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.85" length="6.99" shape="188.60,132.88 189.71,135.41 190.68,137.22 191.52,138.31 192.23,138.68"/>
    </edge>
    <edge id=":1460000_2" function="internal">
        <lane id=":1460000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.09" shape="188.60,132.88 189.71,136.57 190.04,140.25 189.59,143.91 188.35,147.56"/>
    </edge>
    <edge id=":1460000_c0" function="crossing" crossingEdges="1460001#0 -1460001#0">
        <lane id=":1460000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.26,137.05 190.15,143.45" outlineShape="192.26,137.08 192.15,143.48 192.15,143.58 192.15,143.48 191.66,143.76 191.19,144.50 190.76,145.50 190.49,146.25 188.15,143.41 188.26,137.01 190.69,134.25 190.94,135.02 191.33,136.03 191.77,136.78"/>
    </edge>
    <edge id=":1460000_w0" function="walkingarea">
        <lane id=":1460000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="192.10,146.48 192.15,143.48 191.66,143.76 191.19,144.50 190.76,145.50 190.38,146.58 190.06,147.54"/>
    </edge>
    <edge id=":1460000_w1" function="walkingarea">
        <lane id=":1460000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="192.26,137.08 192.31,134.08 190.30,132.95 190.59,133.93 190.94,135.02 191.33,136.03 191.77,136.78"/>
    </edge>
    <edge id=":1460011_0" function="internal">
        <lane id=":1460011_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.30" length="7.78" shape="141.62,166.90 138.98,167.01 137.04,167.55 135.78,168.53 135.22,169.95"/>
    </edge>
    <edge id=":1460011_1" function="internal">
        <lane id=":1460011_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.29" shape="141.62,166.90 137.82,166.77 133.97,166.60 130.14,166.27 126.40,165.65"/>
    </edge>
    <edge id=":1460011_2" function="internal">
        <lane id=":1460011_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.13" length="7.41" shape="132.05,169.53 131.82,168.32 130.81,167.27 129.00,166.38 126.40,165.65"/>
    </edge>
    <edge id=":1460011_c0" function="crossing" crossingEdges="1460002#0 -1460002#0">
        <lane id=":1460011_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.07,168.18 130.73,167.34" outlineShape="136.81,170.16 130.46,169.32 130.36,169.31 130.46,169.32 130.38,168.95 130.04,168.59 129.44,168.23 128.57,167.89 128.20,167.77 130.99,165.36 137.33,166.20 139.52,168.56 139.03,168.61 138.12,168.83 137.44,169.16 137.01,169.61"/>
    </edge>
    <edge id=":1460011_w0" function="walkingarea">
        <lane id=":1460011_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="127.49,168.92 130.46,169.32 130.38,168.95 130.04,168.59 129.44,168.23 128.57,167.89 127.45,167.55"/>
    </edge>
    <edge id=":1460011_w1" function="walkingarea">
        <lane id=":1460011_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="136.81,170.16 139.78,170.56 140.18,168.50 139.03,168.61 138.12,168.83 137.44,169.16 137.01,169.61"/>
    </edge>
    <edge id=":1460021_0" function="internal">
        <lane id=":1460021_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.16" length="7.37" shape="88.30,134.66 89.26,134.39 90.41,133.44 91.73,131.80 93.24,129.47"/>
    </edge>
    <edge id=":1460021_1" function="internal">
        <lane id=":1460021_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.73" length="7.13" shape="91.11,144.04 90.32,141.38 89.53,139.46 88.76,138.28 88.00,137.84"/>
    </edge>
    <edge id=":1460021_2" function="internal">
        <lane id=":1460021_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.12" shape="91.11,144.04 90.49,140.27 90.64,136.58 91.55,132.98 93.24,129.47"/>
    </edge>
    <edge id=":1460021_c0" function="crossing" crossingEdges="1460003#0 -1460003#0">
        <lane id=":1460021_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="89.84,139.62 90.44,133.25" outlineShape="87.85,139.44 88.45,133.06 88.46,132.96 88.45,133.06 89.01,132.83 89.66,132.15 90.34,131.21 90.87,130.36 92.43,133.43 91.83,139.81 89.14,142.34 88.98,141.61 88.68,140.56 88.31,139.77"/>
    </edge>
    <edge id=":1460021_w0" function="walkingarea">
        <lane id=":1460021_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="88.72,130.08 88.45,133.06 89.01,132.83 89.66,132.15 90.34,131.21 90.97,130.20 91.50,129.28"/>
    </edge>
    <edge id=":1460021_w1" function="walkingarea">
        <lane id=":1460021_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="87.85,139.44 87.57,142.42 89.42,143.74 89.23,142.74 88.98,141.61 88.68,140.56 88.31,139.77"/>
    </edge>
    <edge id=":1460032_0" function="internal">
        <lane id=":1460032_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.09" length="7.50" shape="152.53,109.62 152.65,110.90 153.59,112.04 155.35,113.04 157.93,113.89"/>
    </edge>
    <edge id=":1460032_1" function="internal">
        <lane id=":1460032_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.61" length="1.17" shape="142.75,111.98 143.92,111.89"/>
    </edge>
    <edge id=":1460032_2" function="internal">
        <lane id=":1460032_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.34" shape="142.75,111.98 146.55,112.09 150.40,112.45 154.22,113.05 157.93,113.89"/>
    </edge>
    <edge id=":1460032_3" function="internal">
        <lane id=":1460032_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.61" length="6.68" shape="143.92,111.89 145.42,111.78 147.42,111.22 148.75,110.27 149.40,108.96"/>
    </edge>
    <edge id=":1460032_c0" function="crossing" crossingEdges="1460004#0 -1460004#0">
        <lane id=":1460032_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="147.42,110.59 153.68,111.91" outlineShape="147.83,108.63 154.10,109.95 154.19,109.97 154.10,109.95 154.14,110.36 154.45,110.76 155.03,111.16 155.87,111.55 156.17,111.66 153.27,113.87 147.01,112.54 144.82,110.25 145.41,110.18 146.38,109.93 147.11,109.60 147.59,109.16"/>
    </edge>
    <edge id=":1460032_w0" function="walkingarea">
        <lane id=":1460032_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="157.03,110.57 154.10,109.95 154.14,110.36 154.45,110.76 155.03,111.16 155.87,111.55 156.97,111.95"/>
    </edge>
    <edge id=":1460032_w1" function="walkingarea">
        <lane id=":1460032_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="147.83,108.63 144.90,108.01 144.20,110.33 145.41,110.18 146.38,109.93 147.11,109.60 147.59,109.16"/>
    </edge>
    <edge id=":1460042_0" function="internal">
        <lane id=":1460042_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="206.42,142.11 202.42,142.05"/>
    </edge>
    <edge id=":1460042_1" function="internal">
        <lane id=":1460042_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="202.48,138.85 206.48,138.91"/>
    </edge>
    <edge id=":1460042_c0" function="crossing" crossingEdges="1460001#1 -1460001#1">
        <lane id=":1460042_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="204.50,137.28 204.40,143.68" outlineShape="206.50,137.31 206.40,143.71 202.40,143.65 206.40,143.71 202.40,143.65 202.50,137.25 206.50,137.31 206.56,134.32 202.55,134.25 202.50,137.25"/>
    </edge>
    <edge id=":1460042_c1" function="crossing" crossingEdges="-1460001#0 1460001#0">
        <lane id=":1460042_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="204.40,143.68 204.50,137.28" outlineShape="202.40,143.65 202.50,137.25 206.50,137.31 206.56,134.32 202.55,134.25 202.50,137.15 206.50,137.31 206.40,143.71 206.36,145.71 206.40,143.71"/>
    </edge>
    <edge id=":1460042_w0" function="walkingarea">
        <lane id=":1460042_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="206.40,143.71 202.40,143.65 202.35,146.65 206.34,146.71 206.40,143.71 202.40,143.65"/>
    </edge>
    <edge id=":1460042_w1" function="walkingarea">
        <lane id=":1460042_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="202.50,137.25 206.50,137.31 206.56,134.32 202.55,134.25 202.50,137.25 206.50,137.31"/>
    </edge>
    <edge id=":1460043_0" function="internal">
        <lane id=":1460043_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="251.50,142.88 247.50,142.82"/>
    </edge>
    <edge id=":1460043_1" function="internal">
        <lane id=":1460043_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="247.56,139.62 251.56,139.68"/>
    </edge>
    <edge id=":1460043_c0" function="crossing" crossingEdges="1460001#2 -1460001#2">
        <lane id=":1460043_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="249.58,138.05 249.48,144.45" outlineShape="251.58,138.08 251.48,144.48 247.48,144.42 247.42,147.41 251.42,147.48 251.47,144.58 247.48,144.42 247.58,138.02 247.62,136.02 247.58,138.02"/>
    </edge>
    <edge id=":1460043_c1" function="crossing" crossingEdges="-1460001#1 1460001#1">
        <lane id=":1460043_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="249.48,144.45 249.58,138.05" outlineShape="247.48,144.42 247.58,138.02 251.58,138.08 247.58,138.02 251.58,138.08 251.48,144.48 247.48,144.42 247.47,144.52"/>
    </edge>
    <edge id=":1460043_w0" function="walkingarea">
        <lane id=":1460043_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="251.48,144.48 247.48,144.42 247.42,147.41 251.42,147.48 251.48,144.48 247.48,144.42"/>
    </edge>
    <edge id=":1460043_w1" function="walkingarea">
        <lane id=":1460043_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="247.58,138.02 251.58,138.08 251.64,135.08 247.64,135.02 247.58,138.02 251.58,138.08"/>
    </edge>
    <edge id=":1460044_w0" function="walkingarea">
        <lane id=":1460044_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.63,144.98 280.57,147.98 280.79,135.58 280.73,138.58"/>
    </edge>
    <edge id=":1460046_0" function="internal">
        <lane id=":1460046_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="134.05,178.71 133.52,182.67"/>
    </edge>
    <edge id=":1460046_1" function="internal">
        <lane id=":1460046_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="130.35,182.25 130.88,178.29"/>
    </edge>
    <edge id=":1460046_c0" function="crossing" crossingEdges="-1460002#0 1460002#0">
        <lane id=":1460046_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="129.03,180.06 135.37,180.90" outlineShape="129.29,178.07 135.64,178.92 135.11,182.89 135.64,178.92 135.11,182.89 128.76,182.04"/>
    </edge>
    <edge id=":1460046_c1" function="crossing" crossingEdges="1460002#1 -1460002#1">
        <lane id=":1460046_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.37,180.90 129.03,180.06" outlineShape="135.11,182.88 128.67,182.03 129.29,178.08 126.32,177.68 125.79,181.64 128.76,182.04 129.29,178.08 135.64,178.92 135.11,182.88 138.08,183.28 138.61,179.32 135.64,178.92"/>
    </edge>
    <edge id=":1460046_w0" function="walkingarea">
        <lane id=":1460046_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="135.64,178.92 135.11,182.88 138.08,183.28 138.61,179.32 135.64,178.92 135.11,182.89"/>
    </edge>
    <edge id=":1460046_w1" function="walkingarea">
        <lane id=":1460046_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="128.76,182.04 129.29,178.07 126.32,177.68 125.79,181.64 128.76,182.04 129.29,178.08"/>
    </edge>
    <edge id=":1460047_0" function="internal">
        <lane id=":1460047_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="127.19,230.28 126.66,234.24"/>
    </edge>
    <edge id=":1460047_1" function="internal">
        <lane id=":1460047_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="123.49,233.82 124.02,229.86"/>
    </edge>
    <edge id=":1460047_c0" function="crossing" crossingEdges="-1460002#1 1460002#1">
        <lane id=":1460047_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="122.17,231.63 128.51,232.47" outlineShape="122.43,229.65 128.78,230.49 128.25,234.45 131.22,234.85 131.75,230.89 128.87,230.50 128.25,234.45 121.90,233.61 122.43,229.65 119.46,229.25 118.93,233.21 121.90,233.61"/>
    </edge>
    <edge id=":1460047_c1" function="crossing" crossingEdges="1460002#2 -1460002#2">
        <lane id=":1460047_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="128.51,232.47 122.17,231.63" outlineShape="128.25,234.45 121.90,233.61 122.43,229.65 121.90,233.61 122.43,229.65 128.78,230.49"/>
    </edge>
    <edge id=":1460047_w0" function="walkingarea">
        <lane id=":1460047_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="128.78,230.49 128.25,234.45 131.22,234.85 131.75,230.89 128.78,230.49 128.25,234.45"/>
    </edge>
    <edge id=":1460047_w1" function="walkingarea">
        <lane id=":1460047_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="121.90,233.61 122.43,229.65 119.46,229.25 118.93,233.21 121.90,233.61 122.43,229.65"/>
    </edge>
    <edge id=":1460048_w0" function="walkingarea">
        <lane id=":1460048_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="115.92,278.60 112.94,278.20 125.24,279.84 122.26,279.44"/>
    </edge>
    <edge id=":1460050_0" function="internal">
        <lane id=":1460050_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="78.15,136.93 74.17,136.56"/>
    </edge>
    <edge id=":1460050_1" function="internal">
        <lane id=":1460050_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="74.47,133.37 78.45,133.74"/>
    </edge>
    <edge id=":1460050_c0" function="crossing" crossingEdges="-1460003#0 1460003#0">
        <lane id=":1460050_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="76.61,131.96 76.01,138.34" outlineShape="78.60,132.15 78.01,138.52 74.02,138.15 73.74,141.14 77.73,141.51 78.00,138.62 74.02,138.15 74.61,131.78 74.80,129.79 74.62,131.78"/>
    </edge>
    <edge id=":1460050_c1" function="crossing" crossingEdges="1460003#1 -1460003#1">
        <lane id=":1460050_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="76.01,138.34 76.61,131.96" outlineShape="74.02,138.15 74.62,131.78 78.78,130.16 78.87,129.16 74.90,128.79 74.62,131.78 78.60,132.15 74.61,131.78 78.60,132.15 78.00,138.52 74.02,138.15 73.74,141.14 77.73,141.51 78.01,138.52"/>
    </edge>
    <edge id=":1460050_w0" function="walkingarea">
        <lane id=":1460050_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="78.00,138.52 74.02,138.15 73.74,141.14 77.73,141.51 78.01,138.52 74.02,138.15"/>
    </edge>
    <edge id=":1460050_w1" function="walkingarea">
        <lane id=":1460050_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="74.61,131.78 78.60,132.15 78.87,129.16 74.90,128.79 74.62,131.78 78.60,132.15"/>
    </edge>
    <edge id=":1460051_0" function="internal">
        <lane id=":1460051_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="32.13,132.62 28.15,132.25"/>
    </edge>
    <edge id=":1460051_1" function="internal">
        <lane id=":1460051_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="28.45,129.06 32.43,129.43"/>
    </edge>
    <edge id=":1460051_c0" function="crossing" crossingEdges="-1460003#1 1460003#1">
        <lane id=":1460051_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="30.59,127.65 29.99,134.03" outlineShape="32.58,127.84 31.98,134.21 28.00,133.84 27.72,136.83 31.70,137.20 31.97,134.31 28.00,133.84 28.60,127.47 32.58,127.84 32.86,124.85 28.88,124.48 28.60,127.47"/>
    </edge>
    <edge id=":1460051_c1" function="crossing" crossingEdges="1460003#2 -1460003#2">
        <lane id=":1460051_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="29.99,134.03 30.59,127.65" outlineShape="27.99,133.94 28.60,127.47 32.58,127.84 28.60,127.47 32.58,127.84 31.98,134.21 28.00,133.84 27.72,136.83 31.70,137.20 31.98,134.21"/>
    </edge>
    <edge id=":1460051_w0" function="walkingarea">
        <lane id=":1460051_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="31.98,134.21 28.00,133.84 27.72,136.83 31.70,137.20 31.98,134.21 28.00,133.84"/>
    </edge>
    <edge id=":1460051_w1" function="walkingarea">
        <lane id=":1460051_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="28.60,127.47 32.58,127.84 32.86,124.85 28.88,124.48 28.60,127.47 32.58,127.84"/>
    </edge>
    <edge id=":1460052_w0" function="walkingarea">
        <lane id=":1460052_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.30,124.81 0.58,121.83 -0.58,134.17 -0.30,131.19"/>
    </edge>
    <edge id=":1460054_0" function="internal">
        <lane id=":1460054_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="155.15,97.26 154.32,101.17"/>
    </edge>
    <edge id=":1460054_1" function="internal">
        <lane id=":1460054_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="151.19,100.50 152.02,96.59"/>
    </edge>
    <edge id=":1460054_c0" function="crossing" crossingEdges="1460004#1 -1460004#1">
        <lane id=":1460054_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="150.04,98.22 156.30,99.54" outlineShape="150.45,96.26 156.72,97.59 157.84,101.91 158.82,102.12 159.65,98.21 156.72,97.59 155.89,101.50 156.72,97.59 155.89,101.50 149.62,100.17 150.36,96.24 147.52,95.64 146.69,99.55 149.62,100.17"/>
    </edge>
    <edge id=":1460054_c1" function="crossing" crossingEdges="-1460004#0 1460004#0">
        <lane id=":1460054_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="156.30,99.54 150.04,98.22" outlineShape="155.89,101.50 149.62,100.17 150.45,96.26 147.52,95.64 146.69,99.55 149.53,100.15 150.45,96.26 156.72,97.59 155.89,101.50 158.82,102.12 159.65,98.21 156.72,97.59"/>
    </edge>
    <edge id=":1460054_w0" function="walkingarea">
        <lane id=":1460054_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.72,97.59 155.89,101.50 158.82,102.12 159.65,98.21 156.72,97.59 155.89,101.50"/>
    </edge>
    <edge id=":1460054_w1" function="walkingarea">
        <lane id=":1460054_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="149.62,100.17 150.45,96.26 147.52,95.64 146.69,99.55 149.62,100.17 150.45,96.26"/>
    </edge>
    <edge id=":1460055_0" function="internal">
        <lane id=":1460055_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="161.54,67.14 160.71,71.05"/>
    </edge>
    <edge id=":1460055_1" function="internal">
        <lane id=":1460055_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="157.58,70.38 158.41,66.47"/>
    </edge>
    <edge id=":1460055_c0" function="crossing" crossingEdges="1460004#2 -1460004#2">
        <lane id=":1460055_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="156.43,68.10 162.69,69.42" outlineShape="156.75,66.12 163.11,67.47 162.27,71.38 163.11,67.47 162.27,71.38 156.01,70.05"/>
    </edge>
    <edge id=":1460055_c1" function="crossing" crossingEdges="-1460004#1 1460004#1">
        <lane id=":1460055_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="162.69,69.42 156.43,68.10" outlineShape="162.27,71.38 155.92,70.03 156.85,66.14 153.91,65.52 153.08,69.43 156.01,70.05 156.84,66.14 163.11,67.47 165.06,67.88 163.11,67.47"/>
    </edge>
    <edge id=":1460055_w0" function="walkingarea">
        <lane id=":1460055_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="163.11,67.47 162.28,71.38 165.21,72.00 166.04,68.09 163.11,67.47 162.27,71.38"/>
    </edge>
    <edge id=":1460055_w1" function="walkingarea">
        <lane id=":1460055_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.01,70.05 156.85,66.14 153.91,65.52 153.08,69.43 156.01,70.05 156.84,66.14"/>
    </edge>
    <edge id=":1460056_w0" function="walkingarea">
        <lane id=":1460056_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="177.29,0.66 180.22,1.29 168.10,-1.29 171.03,-0.66"/>
    </edge>

    <edge id="-1460001#0" from="1460042" to="1460000" name="Via heldout 01 2" priority="10" type="highway.tertiary" shape="204.45,140.48 196.43,140.35 190.41,140.25">
        <lane id="-1460001#0_0" index="0" allow="pedestrian" speed="13.89" length="10.25" width="3.00" shape="202.37,145.15 196.35,145.05 192.13,144.98"/>
        <lane id="-1460001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.25" shape="202.42,142.05 196.40,141.95 192.18,141.88"/>
    </edge>
    <edge id="-1460001#1" from="1460043" to="1460042" name="Via heldout 01 2" priority="10" type="highway.tertiary">
        <lane id="-1460001#1_0" index="0" allow="pedestrian" speed="13.89" length="41.09" width="3.00" shape="247.45,145.92 206.37,145.21"/>
        <lane id="-1460001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.09" shape="247.50,142.82 206.42,142.11"/>
    </edge>
    <edge id="-1460001#2" from="1460044" to="1460043" name="Via heldout 01 2" priority="10" type="highway.tertiary">
        <lane id="-1460001#2_0" index="0" allow="pedestrian" speed="13.89" length="29.15" width="3.00" shape="280.60,146.48 251.45,145.98"/>
        <lane id="-1460001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.15" shape="280.65,143.38 251.50,142.88"/>
    </edge>
    <edge id="-1460002#0" from="1460046" to="1460011" name="Via heldout 01 3" priority="10" type="highway.tertiary" shape="132.20,180.48 133.26,172.56 134.05,166.62">
        <lane id="-1460002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.83" width="3.00" shape="127.81,177.87 128.60,171.94 128.98,169.12"/>
        <lane id="-1460002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.83" shape="130.88,178.29 131.67,172.35 132.05,169.53"/>
    </edge>
    <edge id="-1460002#1" from="1460047" to="1460046" name="Via heldout 01 3" priority="10" type="highway.tertiary">
        <lane id="-1460002#1_0" index="0" allow="pedestrian" speed="13.89" length="48.02" width="3.00" shape="120.94,229.45 127.28,181.84"/>
        <lane id="-1460002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.02" shape="124.02,229.86 130.35,182.25"/>
    </edge>
    <edge id="-1460002#2" from="1460048" to="1460047" name="Via heldout 01 3" priority="10" type="highway.tertiary">
        <lane id="-1460002#2_0" index="0" allow="pedestrian" speed="13.89" length="45.38" width="3.00" shape="114.43,278.40 120.42,233.41"/>
        <lane id="-1460002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.38" shape="117.50,278.81 123.49,233.82"/>
    </edge>
    <edge id="-1460003#0" from="1460050" to="1460021" name="Via heldout 01 4" priority="10" type="highway.tertiary" shape="76.31,135.15 84.30,135.89 90.30,136.45">
        <lane id="-1460003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.89" width="3.00" shape="78.73,130.65 84.73,131.21 88.59,131.57"/>
        <lane id="-1460003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.89" shape="78.45,133.74 84.45,134.30 88.30,134.66"/>
    </edge>
    <edge id="-1460003#1" from="1460051" to="1460050" name="Via heldout 01 4" priority="10" type="highway.tertiary">
        <lane id="-1460003#1_0" index="0" allow="pedestrian" speed="13.89" length="42.22" width="3.00" shape="32.72,126.35 74.76,130.28"/>
        <lane id="-1460003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.22" shape="32.43,129.43 74.47,133.37"/>
    </edge>
    <edge id="-1460003#2" from="1460052" to="1460051" name="Via heldout 01 4" priority="10" type="highway.tertiary">
        <lane id="-1460003#2_0" index="0" allow="pedestrian" speed="13.89" length="28.42" width="3.00" shape="0.44,123.32 28.74,125.97"/>
        <lane id="-1460003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.42" shape="0.15,126.41 28.45,129.06"/>
    </edge>
    <edge id="-1460004#0" from="1460054" to="1460032" name="Via heldout 01 5" priority="10" type="highway.tertiary" shape="153.17,98.88 151.51,106.71 150.27,112.58">
        <lane id="-1460004#0_0" index="0" allow="pedestrian" speed="13.89" length="8.64" width="3.00" shape="157.35,101.81 156.11,107.68 155.56,110.26"/>
        <lane id="-1460004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.64" shape="154.32,101.17 153.08,107.04 152.53,109.62"/>
    </edge>
    <edge id="-1460004#1" from="1460055" to="1460054" name="Via heldout 01 5" priority="10" type="highway.tertiary">
        <lane id="-1460004#1_0" index="0" allow="pedestrian" speed="13.89" length="26.79" width="3.00" shape="163.74,71.69 158.18,97.90"/>
        <lane id="-1460004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.79" shape="160.71,71.05 155.15,97.26"/>
    </edge>
    <edge id="-1460004#2" from="1460056" to="1460055" name="Via heldout 01 5" priority="10" type="highway.tertiary">
        <lane id="-1460004#2_0" index="0" allow="pedestrian" speed="13.89" length="68.29" width="3.00" shape="178.76,0.98 164.57,67.78"/>
        <lane id="-1460004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.29" shape="175.73,0.33 161.54,67.14"/>
    </edge>
    <edge id="1460000#0" from="1460000" to="1460011" name="Rotatoria Via heldout 01 1" priority="10" type="highway.tertiary" spreadType="center" shape="190.41,140.25 189.75,144.44 187.93,148.50 184.99,152.36 181.01,155.91 176.07,159.07 170.29,161.77 163.81,163.95 156.77,165.56 149.35,166.55 141.72,166.90 134.05,166.62">
        <lane id="1460000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="52.74" shape="188.35,147.56 187.93,148.50 184.99,152.36 181.01,155.91 176.07,159.07 170.29,161.77 163.81,163.95 156.77,165.56 149.35,166.55 141.72,166.90 141.62,166.90"/>
    </edge>
    <edge id="1460000#1" from="1460011" to="1460021" name="Rotatoria Via heldout 01 1" priority="10" type="highway.tertiary" spreadType="center" shape="134.05,166.62 126.52,165.68 119.32,164.13 112.61,162.01 106.55,159.36 101.28,156.24 96.91,152.72 93.58,148.89 91.32,144.84 90.22,140.66 90.30,136.45">
        <lane id="1460000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="43.17" shape="126.40,165.65 119.32,164.13 112.61,162.01 106.55,159.36 101.28,156.24 96.91,152.72 93.58,148.89 91.32,144.84 91.11,144.04"/>
    </edge>
    <edge id="1460000#2" from="1460021" to="1460032" name="Rotatoria Via heldout 01 1" priority="10" type="highway.tertiary" spreadType="center" shape="90.30,136.45 91.54,132.32 93.92,128.33 97.39,124.63 101.87,121.26 107.24,118.32 113.39,115.86 120.17,113.97 127.42,112.67 134.97,112.00 142.65,111.97 150.27,112.58">
        <lane id="1460000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="54.51" shape="93.24,129.47 93.92,128.33 97.39,124.63 101.87,121.26 107.24,118.32 113.39,115.86 120.17,113.97 127.42,112.67 134.97,112.00 142.75,111.98"/>
    </edge>
    <edge id="1460000#3" from="1460032" to="1460000" name="Rotatoria Via heldout 01 1" priority="10" type="highway.tertiary" spreadType="center" shape="150.27,112.58 157.65,113.82 164.63,115.66 171.03,118.05 176.71,120.96 181.55,124.28 185.40,127.96 188.21,131.92 189.89,136.05 190.41,140.25">
        <lane id="1460000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="37.23" shape="157.93,113.89 164.63,115.66 171.03,118.05 176.71,120.96 181.55,124.28 185.40,127.96 188.21,131.92 188.60,132.88"/>
    </edge>
    <edge id="1460001#0" from="1460000" to="1460042" name="Via heldout 01 2" priority="10" type="highway.tertiary" shape="190.41,140.25 196.43,140.35 204.45,140.48">
        <lane id="1460001#0_0" index="0" allow="pedestrian" speed="13.89" length="10.25" width="3.00" shape="192.28,135.58 196.51,135.65 202.53,135.75"/>
        <lane id="1460001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.25" shape="192.23,138.68 196.46,138.75 202.48,138.85"/>
    </edge>
    <edge id="1460001#1" from="1460042" to="1460043" name="Via heldout 01 2" priority="10" type="highway.tertiary">
        <lane id="1460001#1_0" index="0" allow="pedestrian" speed="13.89" length="41.09" width="3.00" shape="206.53,135.81 247.61,136.52"/>
        <lane id="1460001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.09" shape="206.48,138.91 247.56,139.62"/>
    </edge>
    <edge id="1460001#2" from="1460043" to="1460044" name="Via heldout 01 2" priority="10" type="highway.tertiary">
        <lane id="1460001#2_0" index="0" allow="pedestrian" speed="13.89" length="29.15" width="3.00" shape="251.61,136.58 280.76,137.08"/>
        <lane id="1460001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.15" shape="251.56,139.68 280.71,140.18"/>
    </edge>
    <edge id="1460002#0" from="1460011" to="1460046" name="Via heldout 01 3" priority="10" type="highway.tertiary" shape="134.05,166.62 133.26,172.56 132.20,180.48">
        <lane id="1460002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.84" width="3.00" shape="138.29,170.36 137.92,173.18 137.12,179.12"/>
        <lane id="1460002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.84" shape="135.22,169.95 134.85,172.77 134.05,178.71"/>
    </edge>
    <edge id="1460002#1" from="1460046" to="1460047" name="Via heldout 01 3" priority="10" type="highway.tertiary">
        <lane id="1460002#1_0" index="0" allow="pedestrian" speed="13.89" length="48.02" width="3.00" shape="136.60,183.08 130.26,230.69"/>
        <lane id="1460002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.02" shape="133.52,182.67 127.19,230.28"/>
    </edge>
    <edge id="1460002#2" from="1460047" to="1460048" name="Via heldout 01 3" priority="10" type="highway.tertiary">
        <lane id="1460002#2_0" index="0" allow="pedestrian" speed="13.89" length="45.38" width="3.00" shape="129.74,234.65 123.75,279.64"/>
        <lane id="1460002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.38" shape="126.66,234.24 120.68,279.23"/>
    </edge>
    <edge id="1460003#0" from="1460021" to="1460050" name="Via heldout 01 4" priority="10" type="highway.tertiary" shape="90.30,136.45 84.30,135.89 76.31,135.15">
        <lane id="1460003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.89" width="3.00" shape="87.71,140.93 83.87,140.57 77.87,140.01"/>
        <lane id="1460003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.89" shape="88.00,137.84 84.15,137.48 78.15,136.93"/>
    </edge>
    <edge id="1460003#1" from="1460050" to="1460051" name="Via heldout 01 4" priority="10" type="highway.tertiary">
        <lane id="1460003#1_0" index="0" allow="pedestrian" speed="13.89" length="42.22" width="3.00" shape="73.88,139.64 31.84,135.71"/>
        <lane id="1460003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.22" shape="74.17,136.56 32.13,132.62"/>
    </edge>
    <edge id="1460003#2" from="1460051" to="1460052" name="Via heldout 01 4" priority="10" type="highway.tertiary">
        <lane id="1460003#2_0" index="0" allow="pedestrian" speed="13.89" length="28.42" width="3.00" shape="27.86,135.33 -0.44,132.68"/>
        <lane id="1460003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.42" shape="28.15,132.25 -0.15,129.59"/>
    </edge>
    <edge id="1460004#0" from="1460032" to="1460054" name="Via heldout 01 5" priority="10" type="highway.tertiary" shape="150.27,112.58 151.51,106.71 153.17,98.88">
        <lane id="1460004#0_0" index="0" allow="pedestrian" speed="13.89" length="8.65" width="3.00" shape="146.37,108.32 146.91,105.74 148.16,99.86"/>
        <lane id="1460004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.65" shape="149.40,108.96 149.94,106.38 151.19,100.50"/>
    </edge>
    <edge id="1460004#1" from="1460054" to="1460055" name="Via heldout 01 5" priority="10" type="highway.tertiary">
        <lane id="1460004#1_0" index="0" allow="pedestrian" speed="13.89" length="26.79" width="3.00" shape="148.99,95.95 154.55,69.74"/>
        <lane id="1460004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.79" shape="152.02,96.59 157.58,70.38"/>
    </edge>
    <edge id="1460004#2" from="1460055" to="1460056" name="Via heldout 01 5" priority="10" type="highway.tertiary">
        <lane id="1460004#2_0" index="0" allow="pedestrian" speed="13.89" length="68.29" width="3.00" shape="155.38,65.83 169.56,-0.98"/>
        <lane id="1460004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.29" shape="158.41,66.47 172.59,-0.33"/>
    </edge>

    <junction id="1460000" type="priority" x="190.41" y="140.25" incLanes="-1460001#0_0 -1460001#0_1 1460000#3_0 :1460000_w1_0" intLanes=":1460000_0_0 :1460000_1_0 :1460000_2_0 :1460000_c0_0" shape="192.10,146.48 192.31,134.08 191.41,133.91 191.04,133.71 190.72,133.44 190.46,133.09 190.24,132.67 186.96,133.09 187.76,135.47 188.23,137.85 188.36,140.22 188.15,142.59 187.60,144.94 186.72,147.29 189.99,147.82 190.49,147.07 190.82,146.80 191.20,146.62 191.63,146.51">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1460011" type="priority" x="134.05" y="166.62" incLanes="1460000#0_0 -1460002#0_0 -1460002#0_1 :1460011_w1_0" intLanes=":1460011_0_0 :1460011_1_0 :1460011_2_0 :1460011_c0_0" shape="141.56,168.50 141.68,165.30 138.48,165.44 136.07,165.49 134.09,165.41 132.13,165.17 129.76,164.73 126.60,164.06 126.20,167.25 127.02,167.58 127.27,167.83 127.43,168.14 127.50,168.50 127.49,168.92 139.78,170.56 140.10,169.39 140.37,168.98 140.70,168.70 141.10,168.54">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1460021" type="priority" x="90.30" y="136.45" incLanes="-1460003#0_0 -1460003#0_1 1460000#1_0 :1460021_w1_0" intLanes=":1460021_0_0 :1460021_1_0 :1460021_2_0 :1460021_c0_0" shape="94.82,129.95 91.66,128.99 91.00,129.68 90.54,129.91 90.02,130.05 89.41,130.10 88.72,130.08 87.57,142.42 88.44,142.66 88.79,142.89 89.07,143.19 89.29,143.57 89.45,144.01 92.77,144.06 92.28,141.61 92.13,139.20 92.31,136.83 92.81,134.50 93.65,132.20">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1460032" type="priority" x="150.27" y="112.58" incLanes="-1460004#0_0 -1460004#0_1 1460000#2_0 :1460032_w1_0" intLanes=":1460032_0_0 :1460032_3_0 :1460032_2_0 :1460032_c0_0" shape="157.66,115.48 158.20,112.31 157.42,111.95 157.18,111.68 157.03,111.37 156.98,111.00 157.03,110.57 144.90,108.01 144.44,109.38 144.13,109.85 143.77,110.17 143.35,110.35 142.88,110.38 142.62,113.57 145.83,113.57 148.24,113.62 150.22,113.79 152.18,114.12 154.52,114.66">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1460042" type="priority" x="204.45" y="140.48" incLanes="-1460001#1_0 -1460001#1_1 1460001#0_0 1460001#0_1 :1460042_w1_0 :1460042_w0_0" intLanes=":1460042_0_0 :1460042_1_0 :1460042_c0_0 :1460042_c1_0" shape="206.34,146.71 206.56,134.32 202.55,134.25 202.35,146.65">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1460043" type="priority" x="249.53" y="141.25" incLanes="-1460001#2_0 -1460001#2_1 1460001#1_0 1460001#1_1 :1460043_w1_0 :1460043_w0_0" intLanes=":1460043_0_0 :1460043_1_0 :1460043_c0_0 :1460043_c1_0" shape="251.42,147.48 251.64,135.08 247.64,135.02 247.42,147.41">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1460044" type="dead_end" x="280.68" y="141.78" incLanes="1460001#2_0 1460001#2_1" intLanes="" shape="280.68,141.78 280.79,135.58 280.68,141.78"/>
    <junction id="1460046" type="priority" x="132.20" y="180.48" incLanes="1460002#0_0 1460002#0_1 -1460002#1_0 -1460002#1_1 :1460046_w1_0 :1460046_w0_0" intLanes=":1460046_0_0 :1460046_1_0 :1460046_c0_0 :1460046_c1_0" shape="138.61,179.32 126.32,177.68 125.79,181.64 138.08,183.28">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1460047" type="priority" x="125.34" y="232.05" incLanes="1460002#1_0 1460002#1_1 -1460002#2_0 -1460002#2_1 :1460047_w1_0 :1460047_w0_0" intLanes=":1460047_0_0 :1460047_1_0 :1460047_c0_0 :1460047_c1_0" shape="131.75,230.89 119.46,229.25 118.93,233.21 131.22,234.85">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1460048" type="dead_end" x="119.09" y="279.02" incLanes="1460002#2_0 1460002#2_1" intLanes="" shape="119.09,279.02 125.24,279.84 119.09,279.02"/>
    <junction id="1460050" type="priority" x="76.31" y="135.15" incLanes="1460003#0_0 1460003#0_1 -1460003#1_0 -1460003#1_1 :1460050_w1_0 :1460050_w0_0" intLanes=":1460050_0_0 :1460050_1_0 :1460050_c0_0 :1460050_c1_0" shape="77.73,141.51 78.87,129.16 74.90,128.79 73.74,141.14">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1460051" type="priority" x="30.29" y="130.84" incLanes="1460003#1_0 1460003#1_1 -1460003#2_0 -1460003#2_1 :1460051_w1_0 :1460051_w0_0" intLanes=":1460051_0_0 :1460051_1_0 :1460051_c0_0 :1460051_c1_0" shape="31.70,137.20 32.86,124.85 28.88,124.48 27.72,136.83">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1460052" type="dead_end" x="0.00" y="128.00" incLanes="1460003#2_0 1460003#2_1" intLanes="" shape="-0.00,128.00 -0.58,134.17 -0.00,128.00"/>
    <junction id="1460054" type="priority" x="153.17" y="98.88" incLanes="-1460004#1_0 -1460004#1_1 1460004#0_0 1460004#0_1 :1460054_w1_0 :1460054_w0_0" intLanes=":1460054_0_0 :1460054_1_0 :1460054_c0_0 :1460054_c1_0" shape="159.65,98.21 147.52,95.64 146.69,99.55 158.82,102.12">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1460055" type="priority" x="159.56" y="68.76" incLanes="-1460004#2_0 -1460004#2_1 1460004#1_0 1460004#1_1 :1460055_w1_0 :1460055_w0_0" intLanes=":1460055_0_0 :1460055_1_0 :1460055_c0_0 :1460055_c1_0" shape="166.04,68.09 153.91,65.52 153.08,69.43 165.21,72.00">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1460056" type="dead_end" x="174.16" y="0.00" incLanes="1460004#2_0 1460004#2_1" intLanes="" shape="174.16,0.00 168.10,-1.29 174.16,0.00"/>

    <junction id=":1460032_3_0" type="internal" x="143.92" y="111.89" incLanes=":1460032_1_0" intLanes=":1460032_c0_0"/>

    <connection from="-1460001#0" to="1460000#0" fromLane="1" toLane="0" via=":1460000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460001#1" to="-1460001#0" fromLane="1" toLane="1" via=":1460042_0_0" dir="s" state="M"/>
    <connection from="-1460001#2" to="-1460001#1" fromLane="1" toLane="1" via=":1460043_0_0" dir="s" state="M"/>
    <connection from="-1460002#0" to="1460000#1" fromLane="1" toLane="0" via=":1460011_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460002#1" to="-1460002#0" fromLane="1" toLane="1" via=":1460046_1_0" dir="s" state="M"/>
    <connection from="-1460002#2" to="-1460002#1" fromLane="1" toLane="1" via=":1460047_1_0" dir="s" state="M"/>
    <connection from="-1460003#0" to="1460000#2" fromLane="1" toLane="0" via=":1460021_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460003#1" to="-1460003#0" fromLane="1" toLane="1" via=":1460050_1_0" dir="s" state="M"/>
    <connection from="-1460003#2" to="-1460003#1" fromLane="1" toLane="1" via=":1460051_1_0" dir="s" state="M"/>
    <connection from="-1460004#0" to="1460000#3" fromLane="1" toLane="0" via=":1460032_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1460004#1" to="-1460004#0" fromLane="1" toLane="1" via=":1460054_0_0" dir="s" state="M"/>
    <connection from="-1460004#2" to="-1460004#1" fromLane="1" toLane="1" via=":1460055_0_0" dir="s" state="M"/>
    <connection from="1460000#0" to="1460002#0" fromLane="0" toLane="1" via=":1460011_0_0" dir="r" state="m"/>
    <connection from="1460000#0" to="1460000#1" fromLane="0" toLane="0" via=":1460011_1_0" dir="s" state="M"/>
    <connection from="1460000#1" to="1460003#0" fromLane="0" toLane="1" via=":1460021_1_0" dir="r" state="m"/>
    <connection from="1460000#1" to="1460000#2" fromLane="0" toLane="0" via=":1460021_2_0" dir="s" state="M"/>
    <connection from="1460000#2" to="1460004#0" fromLane="0" toLane="1" via=":1460032_1_0" dir="r" state="m"/>
    <connection from="1460000#2" to="1460000#3" fromLane="0" toLane="0" via=":1460032_2_0" dir="s" state="M"/>
    <connection from="1460000#3" to="1460001#0" fromLane="0" toLane="1" via=":1460000_1_0" dir="r" state="m"/>
    <connection from="1460000#3" to="1460000#0" fromLane="0" toLane="0" via=":1460000_2_0" dir="s" state="M"/>
    <connection from="1460001#0" to="1460001#1" fromLane="1" toLane="1" via=":1460042_1_0" dir="s" state="M"/>
    <connection from="1460001#1" to="1460001#2" fromLane="1" toLane="1" via=":1460043_1_0" dir="s" state="M"/>
    <connection from="1460002#0" to="1460002#1" fromLane="1" toLane="1" via=":1460046_0_0" dir="s" state="M"/>
    <connection from="1460002#1" to="1460002#2" fromLane="1" toLane="1" via=":1460047_0_0" dir="s" state="M"/>
    <connection from="1460003#0" to="1460003#1" fromLane="1" toLane="1" via=":1460050_0_0" dir="s" state="M"/>
    <connection from="1460003#1" to="1460003#2" fromLane="1" toLane="1" via=":1460051_0_0" dir="s" state="M"/>
    <connection from="1460004#0" to="1460004#1" fromLane="1" toLane="1" via=":1460054_1_0" dir="s" state="M"/>
    <connection from="1460004#1" to="1460004#2" fromLane="1" toLane="1" via=":1460055_1_0" dir="s" state="M"/>

    <connection from=":1460000_0" to="1460000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1460000_1" to="1460001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1460000_2" to="1460000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460011_0" to="1460002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1460011_1" to="1460000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460011_2" to="1460000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1460021_0" to="1460000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1460021_1" to="1460003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1460021_2" to="1460000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460032_0" to="1460000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1460032_1" to="1460004#0" fromLane="0" toLane="1" via=":1460032_3_0" dir="r" state="m"/>
    <connection from=":1460032_3" to="1460004#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1460032_2" to="1460000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460042_0" to="-1460001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460042_1" to="1460001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460043_0" to="-1460001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460043_1" to="1460001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460046_0" to="1460002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460046_1" to="-1460002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460047_0" to="1460002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460047_1" to="-1460002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460050_0" to="1460003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460050_1" to="-1460003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460051_0" to="1460003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460051_1" to="-1460003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460054_0" to="-1460004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460054_1" to="1460004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460055_0" to="-1460004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1460055_1" to="1460004#2" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1460000_c0" to=":1460000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460001#0" to=":1460000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460000_w1" to=":1460000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460000_w1" to="1460001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460011_c0" to=":1460011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460002#0" to=":1460011_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460011_w1" to=":1460011_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460011_w1" to="1460002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460021_c0" to=":1460021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460003#0" to=":1460021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460021_w1" to=":1460021_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460021_w1" to="1460003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460032_c0" to=":1460032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460004#0" to=":1460032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460032_w1" to=":1460032_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460032_w1" to="1460004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460042_c0" to=":1460042_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460042_c1" to=":1460042_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460042_w0" to=":1460042_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460042_w0" to="-1460001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460001#1" to=":1460042_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460042_w1" to=":1460042_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460042_w1" to="1460001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460001#0" to=":1460042_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460043_c0" to=":1460043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460043_c1" to=":1460043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460043_w0" to=":1460043_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460043_w0" to="-1460001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460001#2" to=":1460043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460043_w1" to=":1460043_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460043_w1" to="1460001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460001#1" to=":1460043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460044_w0" to="-1460001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460001#2" to=":1460044_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460046_c0" to=":1460046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460046_c1" to=":1460046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460046_w0" to=":1460046_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460046_w0" to="1460002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460002#0" to=":1460046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460046_w1" to=":1460046_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460046_w1" to="-1460002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460002#1" to=":1460046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460047_c0" to=":1460047_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460047_c1" to=":1460047_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460047_w0" to=":1460047_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460047_w0" to="1460002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460002#1" to=":1460047_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460047_w1" to=":1460047_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460047_w1" to="-1460002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460002#2" to=":1460047_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460048_w0" to="-1460002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460002#2" to=":1460048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460050_c0" to=":1460050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460050_c1" to=":1460050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460050_w0" to=":1460050_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460050_w0" to="1460003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460003#0" to=":1460050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460050_w1" to=":1460050_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460050_w1" to="-1460003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460003#1" to=":1460050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460051_c0" to=":1460051_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460051_c1" to=":1460051_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460051_w0" to=":1460051_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460051_w0" to="1460003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460003#1" to=":1460051_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460051_w1" to=":1460051_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460051_w1" to="-1460003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460003#2" to=":1460051_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460052_w0" to="-1460003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460003#2" to=":1460052_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460054_c0" to=":1460054_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460054_c1" to=":1460054_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460054_w0" to=":1460054_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460054_w0" to="-1460004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460004#1" to=":1460054_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460054_w1" to=":1460054_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460054_w1" to="1460004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460004#0" to=":1460054_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460055_c0" to=":1460055_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460055_c1" to=":1460055_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460055_w0" to=":1460055_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460055_w0" to="-1460004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1460004#2" to=":1460055_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460055_w1" to=":1460055_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1460055_w1" to="1460004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460004#1" to=":1460055_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1460056_w0" to="-1460004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1460004#2" to=":1460056_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1460000 1460011 1460021 1460032" edges="1460000#0 1460000#1 1460000#2 1460000#3"/>

</net>
