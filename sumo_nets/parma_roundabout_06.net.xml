<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_06, osm/parma.osm cropped to bbox 10.3260610,44.7993120,10.3298660,44.8020120, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604886.08,-4961524.50" convBoundary="0.00,0.00,280.51,279.88" origBoundary="10.326188,44.799402,10.329739,44.801922" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1300000_0" function="internal">
        <lane id=":1300000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.87" length="6.99" shape="164.75,145.29 164.04,145.64 163.17,146.70 162.12,148.48 160.91,150.97"/>
        <lane id=":1300000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.63" length="11.44" shape="164.80,142.09 163.10,142.60 161.34,144.15 159.52,146.77 157.63,150.44"/>
    </edge>
    <edge id=":1300000_2" function="internal">
        <lane id=":1300000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.88" length="7.00" shape="161.25,129.90 162.38,132.43 163.37,134.24 164.21,135.32 164.91,135.69"/>
        <lane id=":1300000_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.02" length="9.75" shape="161.25,129.90 161.83,131.69 162.82,134.74 163.92,137.61 164.85,138.89"/>
    </edge>
    <edge id=":1300000_4" function="internal">
        <lane id=":1300000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.20" shape="161.25,129.90 162.89,135.19 163.38,140.47 162.72,145.73 160.91,150.97"/>
        <lane id=":1300000_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.20" shape="157.96,130.32 159.52,135.37 159.99,140.41 159.36,145.44 157.63,150.44"/>
    </edge>
    <edge id=":1300000_c0" function="crossing" crossingEdges="1300001#0 -1300001#0">
        <lane id=":1300000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="162.93,134.06 162.72,146.86" outlineShape="164.93,134.10 164.72,146.89 164.72,146.99 164.72,146.89 164.23,147.18 163.76,147.91 163.32,148.92 163.06,149.67 160.72,146.83 160.93,134.03 163.35,131.26 163.60,132.03 164.00,133.04 164.45,133.80"/>
    </edge>
    <edge id=":1300000_w0" function="walkingarea">
        <lane id=":1300000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="164.67,149.89 164.72,146.89 164.23,147.18 163.76,147.91 163.32,148.92 162.94,150.00 162.62,150.97"/>
    </edge>
    <edge id=":1300000_w1" function="walkingarea">
        <lane id=":1300000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="164.93,134.10 164.98,131.10 162.95,129.96 163.25,130.93 163.60,132.03 164.00,133.04 164.45,133.80"/>
    </edge>
    <edge id=":1300006_0" function="internal">
        <lane id=":1300006_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.87" length="7.01" shape="148.82,161.84 146.22,162.79 144.35,163.65 143.20,164.41 142.78,165.09"/>
        <lane id=":1300006_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="9.76" shape="148.82,161.84 146.99,162.30 143.89,163.07 140.94,163.98 139.60,164.82"/>
    </edge>
    <edge id=":1300006_2" function="internal">
        <lane id=":1300006_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.21" shape="148.82,161.84 143.41,163.10 138.11,163.22 132.91,162.21 127.81,160.06"/>
        <lane id=":1300006_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.21" shape="148.63,158.53 143.47,159.73 138.40,159.85 133.42,158.88 128.55,156.83"/>
    </edge>
    <edge id=":1300006_4" function="internal">
        <lane id=":1300006_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.87" length="7.00" shape="133.22,164.28 132.92,163.55 131.92,162.60 130.22,161.44 127.81,160.06"/>
        <lane id=":1300006_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.63" length="11.46" shape="136.41,164.55 136.02,162.81 134.59,160.95 132.09,158.95 128.55,156.83"/>
    </edge>
    <edge id=":1300006_c0" function="crossing" crossingEdges="1300002#0 -1300002#0">
        <lane id=":1300006_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="144.55,163.24 131.79,162.15" outlineShape="144.38,165.23 131.62,164.14 131.52,164.13 131.62,164.14 131.38,163.63 130.67,163.11 129.70,162.61 128.97,162.29 131.96,160.16 144.72,161.24 147.31,163.84 146.53,164.04 145.49,164.37 144.71,164.77"/>
    </edge>
    <edge id=":1300006_w0" function="walkingarea">
        <lane id=":1300006_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="128.64,163.89 131.62,164.14 131.38,163.63 130.67,163.11 129.70,162.61 128.65,162.15 127.70,161.76"/>
    </edge>
    <edge id=":1300006_w1" function="walkingarea">
        <lane id=":1300006_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="144.38,165.23 147.37,165.48 148.64,163.54 147.64,163.76 146.53,164.04 145.49,164.37 144.71,164.77"/>
    </edge>
    <edge id=":1300012_0" function="internal">
        <lane id=":1300012_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.87" length="6.99" shape="116.39,131.59 117.14,131.34 118.15,130.41 119.42,128.79 120.96,126.49"/>
        <lane id=":1300012_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.62" length="11.44" shape="115.90,134.75 117.66,134.49 119.61,133.18 121.77,130.84 124.13,127.46"/>
    </edge>
    <edge id=":1300012_2" function="internal">
        <lane id=":1300012_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.88" length="6.99" shape="117.75,147.32 116.97,144.66 116.24,142.73 115.56,141.54 114.92,141.08"/>
        <lane id=":1300012_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="9.75" shape="117.75,147.32 117.41,145.46 116.85,142.31 116.16,139.31 115.41,137.91"/>
    </edge>
    <edge id=":1300012_4" function="internal">
        <lane id=":1300012_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.20" shape="117.75,147.32 116.85,141.86 117.09,136.56 118.46,131.44 120.96,126.49"/>
        <lane id=":1300012_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.20" shape="121.07,147.35 120.21,142.13 120.43,137.08 121.74,132.19 124.13,127.46"/>
    </edge>
    <edge id=":1300012_c0" function="crossing" crossingEdges="1300003#0 -1300003#0">
        <lane id=":1300012_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="116.65,142.96 118.61,130.31" outlineShape="114.68,142.66 116.63,130.01 116.65,129.91 116.63,130.01 117.16,129.80 117.73,129.13 118.29,128.20 118.66,127.48 120.59,130.62 118.63,143.27 115.85,145.68 115.71,144.89 115.46,143.83 115.12,143.02"/>
    </edge>
    <edge id=":1300012_w0" function="walkingarea">
        <lane id=":1300012_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="117.09,127.04 116.63,130.01 117.16,129.80 117.73,129.13 118.29,128.20 118.82,127.18 119.27,126.26"/>
    </edge>
    <edge id=":1300012_w1" function="walkingarea">
        <lane id=":1300012_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="114.68,142.66 114.22,145.62 116.07,147.03 115.91,146.02 115.71,144.89 115.46,143.83 115.12,143.02"/>
    </edge>
    <edge id=":1300017_0" function="internal">
        <lane id=":1300017_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.88" length="7.01" shape="143.60,115.18 144.00,115.87 145.12,116.68 146.96,117.60 149.53,118.64"/>
        <lane id=":1300017_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.64" length="11.46" shape="140.40,115.35 141.02,117.02 142.70,118.68 145.44,120.32 149.24,121.95"/>
    </edge>
    <edge id=":1300017_2" function="internal">
        <lane id=":1300017_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.86" length="7.00" shape="128.48,119.73 130.92,118.44 132.66,117.33 133.69,116.42 134.01,115.69"/>
        <lane id=":1300017_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="9.75" shape="128.48,119.73 130.23,119.03 133.20,117.84 135.99,116.54 137.21,115.52"/>
    </edge>
    <edge id=":1300017_4" function="internal">
        <lane id=":1300017_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.21" shape="128.48,119.73 133.65,117.74 138.89,116.90 144.18,117.20 149.53,118.64"/>
        <lane id=":1300017_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.21" shape="129.11,122.99 134.06,121.09 139.06,120.28 144.12,120.57 149.24,121.95"/>
    </edge>
    <edge id=":1300017_c0" function="crossing" crossingEdges="1300004#0 -1300004#0">
        <lane id=":1300017_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="132.52,117.78 145.30,117.09" outlineShape="132.42,115.78 145.20,115.10 145.30,115.09 145.20,115.10 145.51,115.57 146.28,115.99 147.31,116.36 148.09,116.59 145.41,119.09 132.63,119.77 129.70,117.54 130.44,117.25 131.43,116.78 132.15,116.28"/>
    </edge>
    <edge id=":1300017_w0" function="walkingarea">
        <lane id=":1300017_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="148.19,114.94 145.20,115.10 145.51,115.57 146.28,115.99 147.31,116.36 148.42,116.68 149.41,116.94"/>
    </edge>
    <edge id=":1300017_w1" function="walkingarea">
        <lane id=":1300017_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="132.42,115.78 129.42,115.94 128.42,118.03 129.38,117.67 130.44,117.25 131.43,116.78 132.15,116.28"/>
    </edge>
    <edge id=":1300024_0" function="internal">
        <lane id=":1300024_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="178.12,145.51 174.12,145.45"/>
        <lane id=":1300024_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="178.17,142.31 174.17,142.25"/>
    </edge>
    <edge id=":1300024_2" function="internal">
        <lane id=":1300024_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="174.28,135.85 178.28,135.91"/>
        <lane id=":1300024_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="174.23,139.05 178.23,139.11"/>
    </edge>
    <edge id=":1300024_c0" function="crossing" crossingEdges="1300001#1 -1300001#1">
        <lane id=":1300024_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="176.31,134.28 176.09,147.08" outlineShape="178.31,134.21 178.09,147.11 174.09,147.05 178.10,147.11 174.09,147.05 174.31,134.25 178.31,134.31 178.35,131.31 174.35,131.25 174.30,134.25"/>
    </edge>
    <edge id=":1300024_c1" function="crossing" crossingEdges="-1300001#0 1300001#0">
        <lane id=":1300024_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="176.10,147.08 176.30,134.28" outlineShape="174.10,147.05 174.30,134.25 178.30,134.31 178.35,131.31 174.35,131.25 174.31,134.15 178.30,134.31 178.10,147.11 174.10,147.05 174.05,150.05 178.04,150.11 178.09,147.11"/>
    </edge>
    <edge id=":1300024_w0" function="walkingarea">
        <lane id=":1300024_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="178.10,147.11 174.10,147.05 174.05,150.05 178.04,150.11 178.09,147.11 174.09,147.05"/>
    </edge>
    <edge id=":1300024_w1" function="walkingarea">
        <lane id=":1300024_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="174.31,134.25 178.31,134.31 178.35,131.31 174.35,131.25 174.30,134.25 178.30,134.31"/>
    </edge>
    <edge id=":1300025_0" function="internal">
        <lane id=":1300025_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="208.49,146.01 204.49,145.95"/>
        <lane id=":1300025_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="208.54,142.81 204.54,142.75"/>
    </edge>
    <edge id=":1300025_2" function="internal">
        <lane id=":1300025_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="204.65,136.35 208.65,136.41"/>
        <lane id=":1300025_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="204.60,139.55 208.60,139.61"/>
    </edge>
    <edge id=":1300025_c0" function="crossing" crossingEdges="1300001#2 -1300001#2">
        <lane id=":1300025_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="206.67,134.78 206.47,147.58" outlineShape="208.67,134.81 208.47,147.61 204.47,147.55 204.42,150.55 208.42,150.61 208.46,147.71 204.47,147.55 204.67,134.75 208.67,134.81 208.72,131.81 204.73,131.75 204.68,134.75"/>
    </edge>
    <edge id=":1300025_c1" function="crossing" crossingEdges="-1300001#1 1300001#1">
        <lane id=":1300025_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="206.46,147.58 206.68,134.78" outlineShape="204.46,147.65 204.68,134.75 208.68,134.81 204.67,134.75 208.68,134.81 208.46,147.61 204.46,147.55 204.42,150.55 208.42,150.61 208.47,147.61"/>
    </edge>
    <edge id=":1300025_w0" function="walkingarea">
        <lane id=":1300025_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="208.46,147.61 204.46,147.55 204.42,150.55 208.42,150.61 208.47,147.61 204.47,147.55"/>
    </edge>
    <edge id=":1300025_w1" function="walkingarea">
        <lane id=":1300025_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="204.67,134.75 208.67,134.81 208.72,131.81 204.73,131.75 204.68,134.75 208.68,134.81"/>
    </edge>
    <edge id=":1300026_w0" function="walkingarea">
        <lane id=":1300026_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.41,148.78 280.36,151.78 280.66,132.98 280.61,135.98"/>
    </edge>
    <edge id=":1300028_0" function="internal">
        <lane id=":1300028_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="142.00,174.36 141.66,178.35"/>
        <lane id=":1300028_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="138.81,174.09 138.47,178.08"/>
    </edge>
    <edge id=":1300028_2" function="internal">
        <lane id=":1300028_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="132.10,177.54 132.43,173.55"/>
        <lane id=":1300028_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="135.29,177.81 135.62,173.82"/>
    </edge>
    <edge id=":1300028_c0" function="crossing" crossingEdges="-1300002#0 1300002#0">
        <lane id=":1300028_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="130.67,175.41 143.43,176.49" outlineShape="130.84,173.42 143.60,174.49 143.26,178.48 146.25,178.74 146.58,174.74 143.69,174.50 143.26,178.48 130.50,177.41 130.84,173.42 127.85,173.17 127.51,177.15 130.50,177.40"/>
    </edge>
    <edge id=":1300028_c1" function="crossing" crossingEdges="1300002#1 -1300002#1">
        <lane id=":1300028_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="143.43,176.49 130.67,175.41" outlineShape="143.26,178.49 130.51,177.40 130.84,173.41 130.50,177.41 130.84,173.41 143.59,174.50 143.26,178.49 146.25,178.74 146.58,174.74 143.60,174.49"/>
    </edge>
    <edge id=":1300028_w0" function="walkingarea">
        <lane id=":1300028_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="143.60,174.50 143.26,178.49 146.25,178.74 146.58,174.74 143.60,174.49 143.26,178.48"/>
    </edge>
    <edge id=":1300028_w1" function="walkingarea">
        <lane id=":1300028_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="130.50,177.41 130.84,173.42 127.85,173.17 127.51,177.15 130.50,177.40 130.84,173.41"/>
    </edge>
    <edge id=":1300029_0" function="internal">
        <lane id=":1300029_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="136.72,236.38 136.38,240.37"/>
        <lane id=":1300029_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="133.53,236.11 133.19,240.10"/>
    </edge>
    <edge id=":1300029_2" function="internal">
        <lane id=":1300029_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="126.82,239.56 127.16,235.57"/>
        <lane id=":1300029_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="130.01,239.83 130.35,235.84"/>
    </edge>
    <edge id=":1300029_c0" function="crossing" crossingEdges="-1300002#1 1300002#1">
        <lane id=":1300029_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="125.39,237.43 138.15,238.51" outlineShape="125.56,235.43 138.32,236.52 137.98,240.51 140.97,240.76 141.31,236.77 138.42,236.53 137.98,240.51 125.22,239.42 125.12,239.41"/>
    </edge>
    <edge id=":1300029_c1" function="crossing" crossingEdges="1300002#2 -1300002#2">
        <lane id=":1300029_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="138.15,238.51 125.39,237.43" outlineShape="137.98,240.51 125.22,239.42 123.57,235.26 122.57,235.18 122.23,239.16 125.22,239.42 125.56,235.43 125.22,239.42 125.56,235.43 138.32,236.52 138.08,240.51 140.97,240.76 141.31,236.77 138.32,236.52"/>
    </edge>
    <edge id=":1300029_w0" function="walkingarea">
        <lane id=":1300029_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="138.32,236.52 137.98,240.51 140.97,240.76 141.31,236.77 138.32,236.52 137.98,240.51"/>
    </edge>
    <edge id=":1300029_w1" function="walkingarea">
        <lane id=":1300029_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="125.22,239.42 125.56,235.43 122.57,235.18 122.23,239.16 125.22,239.42 125.56,235.43"/>
    </edge>
    <edge id=":1300030_w0" function="walkingarea">
        <lane id=":1300030_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="121.82,279.34 118.83,279.08 137.57,280.68 134.58,280.42"/>
    </edge>
    <edge id=":1300032_0" function="internal">
        <lane id=":1300032_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="105.66,139.66 101.70,139.05"/>
        <lane id=":1300032_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="106.15,136.49 102.19,135.89"/>
    </edge>
    <edge id=":1300032_2" function="internal">
        <lane id=":1300032_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="103.16,129.56 107.11,130.17"/>
        <lane id=":1300032_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="102.68,132.72 106.63,133.33"/>
    </edge>
    <edge id=":1300032_c0" function="crossing" crossingEdges="-1300003#0 1300003#0">
        <lane id=":1300032_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="105.38,128.28 103.44,140.94" outlineShape="107.35,128.58 105.42,141.24 101.47,140.63 101.00,143.60 104.97,144.20 105.41,141.34 101.47,140.64 103.40,127.98 103.71,126.01 103.41,127.98"/>
    </edge>
    <edge id=":1300032_c1" function="crossing" crossingEdges="1300003#1 -1300003#1">
        <lane id=":1300032_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="103.44,140.94 105.38,128.28" outlineShape="101.45,140.73 103.41,127.98 107.65,126.61 107.80,125.62 103.86,125.02 103.41,127.98 107.36,128.59 103.40,127.98 107.36,128.59 105.41,141.24 101.46,140.63 101.00,143.60 104.97,144.20 105.42,141.24"/>
    </edge>
    <edge id=":1300032_w0" function="walkingarea">
        <lane id=":1300032_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="105.41,141.24 101.46,140.63 101.00,143.60 104.97,144.20 105.42,141.24 101.47,140.64"/>
    </edge>
    <edge id=":1300032_w1" function="walkingarea">
        <lane id=":1300032_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="103.40,127.98 107.35,128.58 107.80,125.62 103.86,125.02 103.41,127.98 107.36,128.59"/>
    </edge>
    <edge id=":1300033_0" function="internal">
        <lane id=":1300033_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="60.98,132.79 57.02,132.18"/>
        <lane id=":1300033_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="61.46,129.63 57.51,129.02"/>
    </edge>
    <edge id=":1300033_2" function="internal">
        <lane id=":1300033_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="58.48,122.69 62.44,123.30"/>
        <lane id=":1300033_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="58.00,125.86 61.95,126.46"/>
    </edge>
    <edge id=":1300033_c0" function="crossing" crossingEdges="-1300003#1 1300003#1">
        <lane id=":1300033_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="60.70,121.41 58.76,134.07" outlineShape="62.68,121.72 60.73,134.37 56.78,133.76 60.74,134.37 56.78,133.76 58.73,121.11 62.69,121.62 63.14,118.75 59.18,118.15 58.72,121.11"/>
    </edge>
    <edge id=":1300033_c1" function="crossing" crossingEdges="1300003#2 -1300003#2">
        <lane id=":1300033_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="58.76,134.07 60.70,121.41" outlineShape="56.78,133.76 58.72,121.11 62.68,121.72 63.14,118.75 59.18,118.15 58.74,121.01 62.68,121.72 60.74,134.37 56.78,133.76 56.33,136.73 60.28,137.33 60.73,134.37"/>
    </edge>
    <edge id=":1300033_w0" function="walkingarea">
        <lane id=":1300033_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="60.74,134.37 56.78,133.76 56.33,136.73 60.28,137.33 60.73,134.37 56.78,133.76"/>
    </edge>
    <edge id=":1300033_w1" function="walkingarea">
        <lane id=":1300033_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="58.73,121.11 62.68,121.72 63.14,118.75 59.18,118.15 58.72,121.11 62.68,121.72"/>
    </edge>
    <edge id=":1300034_w0" function="walkingarea">
        <lane id=":1300034_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.97,112.24 1.43,109.28 -1.43,127.86 -0.97,124.90"/>
    </edge>
    <edge id=":1300036_0" function="internal">
        <lane id=":1300036_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="133.53,106.39 133.32,102.40"/>
        <lane id=":1300036_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="136.72,106.23 136.52,102.24"/>
    </edge>
    <edge id=":1300036_2" function="internal">
        <lane id=":1300036_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="142.91,101.90 143.12,105.90"/>
        <lane id=":1300036_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="139.71,102.07 139.92,106.07"/>
    </edge>
    <edge id=":1300036_c0" function="crossing" crossingEdges="-1300004#0 1300004#0">
        <lane id=":1300036_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="144.61,103.82 131.83,104.48" outlineShape="144.71,105.82 131.93,106.48 131.63,102.49 128.73,102.64 128.93,106.63 131.93,106.48 131.73,102.48 131.93,106.48 131.73,102.48 144.51,101.82"/>
    </edge>
    <edge id=":1300036_c1" function="crossing" crossingEdges="1300004#1 -1300004#1">
        <lane id=":1300036_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="131.83,104.48 144.61,103.82" outlineShape="131.72,102.49 144.51,101.82 144.71,105.81 147.71,105.67 147.50,101.66 144.61,101.81 144.72,105.81 131.93,106.48 129.94,106.58 131.93,106.48"/>
    </edge>
    <edge id=":1300036_w0" function="walkingarea">
        <lane id=":1300036_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="131.93,106.48 131.72,102.49 128.73,102.64 128.93,106.63 131.93,106.48 131.73,102.48"/>
    </edge>
    <edge id=":1300036_w1" function="walkingarea">
        <lane id=":1300036_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="144.51,101.82 144.71,105.82 147.71,105.67 147.50,101.66 144.51,101.82 144.72,105.81"/>
    </edge>
    <edge id=":1300037_0" function="internal">
        <lane id=":1300037_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="131.67,70.75 131.46,66.75"/>
        <lane id=":1300037_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="134.87,70.58 134.66,66.59"/>
    </edge>
    <edge id=":1300037_2" function="internal">
        <lane id=":1300037_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="141.05,66.25 141.26,70.25"/>
        <lane id=":1300037_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="137.85,66.42 138.06,70.41"/>
    </edge>
    <edge id=":1300037_c0" function="crossing" crossingEdges="-1300004#1 1300004#1">
        <lane id=":1300037_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="142.75,68.17 129.97,68.83" outlineShape="142.86,70.16 130.07,70.83 127.87,66.94 126.87,66.99 127.08,70.99 130.07,70.83 129.86,66.84 130.07,70.83 129.86,66.84 142.65,66.17 142.96,70.16 145.85,70.01 145.64,66.01 142.65,66.17"/>
    </edge>
    <edge id=":1300037_c1" function="crossing" crossingEdges="1300004#2 -1300004#2">
        <lane id=":1300037_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="129.97,68.83 142.75,68.17" outlineShape="129.86,66.84 142.65,66.17 142.86,70.16 145.85,70.01 145.64,66.01 142.75,66.16 142.86,70.16 130.07,70.83 128.08,70.93 130.07,70.83"/>
    </edge>
    <edge id=":1300037_w0" function="walkingarea">
        <lane id=":1300037_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="130.07,70.83 129.86,66.84 126.87,66.99 127.08,70.99 130.07,70.83 129.86,66.84"/>
    </edge>
    <edge id=":1300037_w1" function="walkingarea">
        <lane id=":1300037_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="142.65,66.17 142.86,70.16 145.85,70.01 145.64,66.01 142.65,66.17 142.86,70.16"/>
    </edge>
    <edge id=":1300038_w0" function="walkingarea">
        <lane id=":1300038_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="139.17,-0.33 142.17,-0.49 123.39,0.49 126.39,0.33"/>
    </edge>

    <edge id="-1300001#0" from="1300024" to="1300000" name="Via roundabout 06 2" priority="11" type="highway.secondary" shape="176.20,140.68 168.18,140.55 162.16,140.45">
        <lane id="-1300001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.38" width="3.00" shape="174.07,148.55 168.05,148.45 164.70,148.39"/>
        <lane id="-1300001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.38" shape="174.12,145.45 168.10,145.35 164.75,145.29"/>
        <lane id="-1300001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.38" shape="174.17,142.25 168.15,142.15 164.80,142.09"/>
    </edge>
    <edge id="-1300001#1" from="1300025" to="1300024" name="Via roundabout 06 2" priority="11" type="highway.secondary">
        <lane id="-1300001#1_0" index="0" allow="pedestrian" speed="13.89" length="26.37" width="3.00" shape="204.44,149.05 178.07,148.61"/>
        <lane id="-1300001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.37" shape="204.49,145.95 178.12,145.51"/>
        <lane id="-1300001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.37" shape="204.54,142.75 178.17,142.31"/>
    </edge>
    <edge id="-1300001#2" from="1300026" to="1300025" name="Via roundabout 06 2" priority="11" type="highway.secondary">
        <lane id="-1300001#2_0" index="0" allow="pedestrian" speed="13.89" length="71.95" width="3.00" shape="280.38,150.28 208.44,149.11"/>
        <lane id="-1300001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.95" shape="280.43,147.18 208.49,146.01"/>
        <lane id="-1300001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.95" shape="280.48,143.98 208.54,142.81"/>
    </edge>
    <edge id="-1300002#0" from="1300028" to="1300006" name="Via roundabout 06 3" priority="11" type="highway.secondary" shape="137.05,175.95 137.72,167.98 138.23,162.00">
        <lane id="-1300002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.31" width="3.00" shape="129.35,173.30 129.85,167.31 130.13,164.01"/>
        <lane id="-1300002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.31" shape="132.43,173.55 132.94,167.58 133.22,164.28"/>
        <lane id="-1300002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.31" shape="135.62,173.82 136.13,167.85 136.41,164.55"/>
    </edge>
    <edge id="-1300002#1" from="1300029" to="1300028" name="Via roundabout 06 3" priority="11" type="highway.secondary">
        <lane id="-1300002#1_0" index="0" allow="pedestrian" speed="13.89" length="58.24" width="3.00" shape="124.07,235.31 129.01,177.27"/>
        <lane id="-1300002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.24" shape="127.16,235.57 132.10,177.54"/>
        <lane id="-1300002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.24" shape="130.35,235.84 135.29,177.81"/>
    </edge>
    <edge id="-1300002#2" from="1300030" to="1300029" name="Via roundabout 06 3" priority="11" type="highway.secondary">
        <lane id="-1300002#2_0" index="0" allow="pedestrian" speed="13.89" length="40.06" width="3.00" shape="120.33,279.21 123.73,239.29"/>
        <lane id="-1300002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.06" shape="123.42,279.47 126.82,239.56"/>
        <lane id="-1300002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.06" shape="126.61,279.74 130.01,239.83"/>
    </edge>
    <edge id="-1300003#0" from="1300032" to="1300012" name="Via roundabout 06 4" priority="11" type="highway.secondary" shape="104.41,134.61 112.34,135.82 118.29,136.74">
        <lane id="-1300003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.39" width="3.00" shape="107.58,127.10 113.54,128.01 116.86,128.53"/>
        <lane id="-1300003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.39" shape="107.11,130.17 113.07,131.08 116.39,131.59"/>
        <lane id="-1300003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.39" shape="106.63,133.33 112.58,134.24 115.90,134.75"/>
    </edge>
    <edge id="-1300003#1" from="1300033" to="1300032" name="Via roundabout 06 4" priority="11" type="highway.secondary">
        <lane id="-1300003#1_0" index="0" allow="pedestrian" speed="13.89" length="41.21" width="3.00" shape="62.91,120.24 103.63,126.50"/>
        <lane id="-1300003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.21" shape="62.44,123.30 103.16,129.56"/>
        <lane id="-1300003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.21" shape="61.95,126.46 102.68,132.72"/>
    </edge>
    <edge id="-1300003#2" from="1300034" to="1300033" name="Via roundabout 06 4" priority="11" type="highway.secondary">
        <lane id="-1300003#2_0" index="0" allow="pedestrian" speed="13.89" length="58.43" width="3.00" shape="1.20,110.76 58.95,119.63"/>
        <lane id="-1300003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.43" shape="0.73,113.83 58.48,122.69"/>
        <lane id="-1300003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.43" shape="0.24,116.99 58.00,125.86"/>
    </edge>
    <edge id="-1300004#0" from="1300036" to="1300017" name="Via roundabout 06 5" priority="11" type="highway.secondary" shape="138.22,104.15 138.63,112.14 138.95,118.13">
        <lane id="-1300004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.29" width="3.00" shape="146.21,105.74 146.52,111.73 146.69,115.02"/>
        <lane id="-1300004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.29" shape="143.12,105.90 143.42,111.89 143.60,115.18"/>
        <lane id="-1300004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.29" shape="139.92,106.07 140.23,112.06 140.40,115.35"/>
    </edge>
    <edge id="-1300004#1" from="1300037" to="1300036" name="Via roundabout 06 5" priority="11" type="highway.secondary">
        <lane id="-1300004#1_0" index="0" allow="pedestrian" speed="13.89" length="31.70" width="3.00" shape="144.35,70.09 146.01,101.74"/>
        <lane id="-1300004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.70" shape="141.26,70.25 142.91,101.90"/>
        <lane id="-1300004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.70" shape="138.06,70.41 139.71,102.07"/>
    </edge>
    <edge id="-1300004#2" from="1300038" to="1300037" name="Via roundabout 06 5" priority="11" type="highway.secondary">
        <lane id="-1300004#2_0" index="0" allow="pedestrian" speed="13.89" length="66.59" width="3.00" shape="140.67,-0.41 144.14,66.09"/>
        <lane id="-1300004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.59" shape="137.57,-0.25 141.05,66.25"/>
        <lane id="-1300004#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.59" shape="134.38,-0.08 137.85,66.42"/>
    </edge>
    <edge id="1300000#0" from="1300000" to="1300006" name="Rotatoria Via roundabout 06 1" priority="11" type="highway.secondary" spreadType="center" shape="162.16,140.45 161.25,146.37 158.76,151.83 154.90,156.41 149.93,159.78 144.23,161.69 138.23,162.00">
        <lane id="1300000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.50" shape="160.91,150.97 160.12,152.69 155.98,157.61 150.65,161.23 148.82,161.84"/>
        <lane id="1300000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.50" shape="157.63,150.44 157.40,150.97 153.82,155.21 149.21,158.33 148.63,158.53"/>
    </edge>
    <edge id="1300000#1" from="1300006" to="1300012" name="Rotatoria Via roundabout 06 1" priority="11" type="highway.secondary" spreadType="center" shape="138.23,162.00 132.37,160.70 127.08,157.85 122.75,153.69 119.72,148.52 118.19,142.73 118.29,136.74">
        <lane id="1300000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.47" shape="127.81,160.06 126.13,159.16 121.48,154.69 118.23,149.14 117.75,147.32"/>
        <lane id="1300000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.47" shape="128.55,156.83 128.03,156.54 124.02,152.69 121.21,147.90 121.07,147.35"/>
    </edge>
    <edge id="1300000#2" from="1300012" to="1300017" name="Rotatoria Via roundabout 06 1" priority="11" type="highway.secondary" spreadType="center" shape="118.29,136.74 120.00,131.01 123.20,125.94 127.67,121.92 133.04,119.25 138.95,118.13">
        <lane id="1300000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.49" shape="120.96,126.49 121.97,124.90 126.76,120.58 128.48,119.73"/>
        <lane id="1300000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.49" shape="124.13,127.46 124.43,126.98 128.58,123.26 129.11,122.99"/>
    </edge>
    <edge id="1300000#3" from="1300017" to="1300000" name="Rotatoria Via roundabout 06 1" priority="11" type="highway.secondary" spreadType="center" shape="138.95,118.13 144.94,118.63 150.57,120.74 155.42,124.27 159.13,128.98 161.44,134.50 162.16,140.45">
        <lane id="1300000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.48" shape="149.53,118.64 151.34,119.32 156.54,123.11 160.52,128.16 161.25,129.90"/>
        <lane id="1300000#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.48" shape="149.24,121.95 149.80,122.16 154.30,125.43 157.74,129.80 157.96,130.32"/>
    </edge>
    <edge id="1300001#0" from="1300000" to="1300024" name="Via roundabout 06 2" priority="11" type="highway.secondary" shape="162.16,140.45 168.18,140.55 176.20,140.68">
        <lane id="1300001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.37" width="3.00" shape="164.96,132.60 168.31,132.65 174.33,132.75"/>
        <lane id="1300001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.37" shape="164.91,135.69 168.26,135.75 174.28,135.85"/>
        <lane id="1300001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.37" shape="164.85,138.89 168.21,138.95 174.23,139.05"/>
    </edge>
    <edge id="1300001#1" from="1300024" to="1300025" name="Via roundabout 06 2" priority="11" type="highway.secondary">
        <lane id="1300001#1_0" index="0" allow="pedestrian" speed="13.89" length="26.37" width="3.00" shape="178.33,132.81 204.70,133.25"/>
        <lane id="1300001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.37" shape="178.28,135.91 204.65,136.35"/>
        <lane id="1300001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.37" shape="178.23,139.11 204.60,139.55"/>
    </edge>
    <edge id="1300001#2" from="1300025" to="1300026" name="Via roundabout 06 2" priority="11" type="highway.secondary">
        <lane id="1300001#2_0" index="0" allow="pedestrian" speed="13.89" length="71.95" width="3.00" shape="208.70,133.31 280.64,134.48"/>
        <lane id="1300001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.95" shape="208.65,136.41 280.59,137.58"/>
        <lane id="1300001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.95" shape="208.60,139.61 280.54,140.78"/>
    </edge>
    <edge id="1300002#0" from="1300006" to="1300028" name="Via roundabout 06 3" priority="11" type="highway.secondary" shape="138.23,162.00 137.72,167.98 137.05,175.95">
        <lane id="1300002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.30" width="3.00" shape="145.87,165.36 145.59,168.65 145.09,174.62"/>
        <lane id="1300002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.30" shape="142.78,165.09 142.50,168.38 142.00,174.36"/>
        <lane id="1300002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.30" shape="139.60,164.82 139.31,168.11 138.81,174.09"/>
    </edge>
    <edge id="1300002#1" from="1300028" to="1300029" name="Via roundabout 06 3" priority="11" type="highway.secondary">
        <lane id="1300002#1_0" index="0" allow="pedestrian" speed="13.89" length="58.24" width="3.00" shape="144.75,178.61 139.81,236.65"/>
        <lane id="1300002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.24" shape="141.66,178.35 136.72,236.38"/>
        <lane id="1300002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.24" shape="138.47,178.08 133.53,236.11"/>
    </edge>
    <edge id="1300002#2" from="1300029" to="1300030" name="Via roundabout 06 3" priority="11" type="highway.secondary">
        <lane id="1300002#2_0" index="0" allow="pedestrian" speed="13.89" length="40.06" width="3.00" shape="139.47,240.63 136.07,280.55"/>
        <lane id="1300002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.06" shape="136.38,240.37 132.98,280.29"/>
        <lane id="1300002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.06" shape="133.19,240.10 129.79,280.02"/>
    </edge>
    <edge id="1300003#0" from="1300012" to="1300032" name="Via roundabout 06 4" priority="11" type="highway.secondary" shape="118.29,136.74 112.34,135.82 104.41,134.61">
        <lane id="1300003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.37" width="3.00" shape="114.45,144.14 111.14,143.63 105.20,142.72"/>
        <lane id="1300003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.37" shape="114.92,141.08 111.61,140.56 105.66,139.66"/>
        <lane id="1300003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.37" shape="115.41,137.91 112.10,137.40 106.15,136.49"/>
    </edge>
    <edge id="1300003#1" from="1300032" to="1300033" name="Via roundabout 06 4" priority="11" type="highway.secondary">
        <lane id="1300003#1_0" index="0" allow="pedestrian" speed="13.89" length="41.21" width="3.00" shape="101.23,142.11 60.51,135.85"/>
        <lane id="1300003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.21" shape="101.70,139.05 60.98,132.79"/>
        <lane id="1300003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.21" shape="102.19,135.89 61.46,129.63"/>
    </edge>
    <edge id="1300003#2" from="1300033" to="1300034" name="Via roundabout 06 4" priority="11" type="highway.secondary">
        <lane id="1300003#2_0" index="0" allow="pedestrian" speed="13.89" length="58.43" width="3.00" shape="56.55,135.25 -1.20,126.38"/>
        <lane id="1300003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.43" shape="57.02,132.18 -0.73,123.31"/>
        <lane id="1300003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.43" shape="57.51,129.02 -0.24,120.15"/>
    </edge>
    <edge id="1300004#0" from="1300017" to="1300036" name="Via roundabout 06 5" priority="11" type="highway.secondary" shape="138.95,118.13 138.63,112.14 138.22,104.15">
        <lane id="1300004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.31" width="3.00" shape="130.92,115.86 130.74,112.55 130.43,106.55"/>
        <lane id="1300004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.31" shape="134.01,115.69 133.84,112.39 133.53,106.39"/>
        <lane id="1300004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.31" shape="137.21,115.52 137.03,112.22 136.72,106.23"/>
    </edge>
    <edge id="1300004#1" from="1300036" to="1300037" name="Via roundabout 06 5" priority="11" type="highway.secondary">
        <lane id="1300004#1_0" index="0" allow="pedestrian" speed="13.89" length="31.70" width="3.00" shape="130.23,102.56 128.57,70.91"/>
        <lane id="1300004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.70" shape="133.32,102.40 131.67,70.75"/>
        <lane id="1300004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.70" shape="136.52,102.24 134.87,70.58"/>
    </edge>
    <edge id="1300004#2" from="1300037" to="1300038" name="Via roundabout 06 5" priority="11" type="highway.secondary">
        <lane id="1300004#2_0" index="0" allow="pedestrian" speed="13.89" length="66.59" width="3.00" shape="128.37,66.92 124.89,0.41"/>
        <lane id="1300004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.59" shape="131.46,66.75 127.99,0.25"/>
        <lane id="1300004#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.59" shape="134.66,66.59 131.18,0.08"/>
    </edge>

    <junction id="1300000" type="priority" x="162.16" y="140.45" incLanes="-1300001#0_0 -1300001#0_1 -1300001#0_2 1300000#3_0 1300000#3_1 :1300000_w1_0" intLanes=":1300000_0_0 :1300000_0_1 :1300000_2_0 :1300000_2_1 :1300000_4_0 :1300000_4_1 :1300000_c0_0" shape="164.67,149.89 164.98,131.10 164.08,130.93 163.71,130.73 163.38,130.46 163.11,130.11 162.89,129.69 156.28,130.53 158.45,133.84 159.74,137.14 160.14,140.41 159.66,143.66 158.29,146.89 155.97,150.18 162.55,151.23 163.06,150.48 163.39,150.22 163.77,150.03 164.20,149.92">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1300006" type="priority" x="138.23" y="162.00" incLanes="1300000#0_0 1300000#0_1 -1300002#0_0 -1300002#0_1 -1300002#0_2 :1300006_w1_0" intLanes=":1300006_0_0 :1300006_0_1 :1300006_2_0 :1300006_2_1 :1300006_4_0 :1300006_4_1 :1300006_c0_0" shape="148.92,163.49 148.54,156.86 145.06,158.81 141.69,159.85 138.40,160.01 135.19,159.30 132.05,157.71 128.93,155.19 127.44,161.68 128.16,162.24 128.40,162.59 128.56,162.98 128.64,163.41 128.64,163.89 147.37,165.48 147.60,164.59 147.82,164.23 148.11,163.93 148.48,163.68">
        <request index="0" response="1000000" foes="1000000" cont="0"/>
        <request index="1" response="1000000" foes="1000000" cont="0"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="0000000" foes="0100000" cont="0"/>
        <request index="4" response="1000100" foes="1000100" cont="0"/>
        <request index="5" response="1001100" foes="1001100" cont="0"/>
        <request index="6" response="0000000" foes="0110011" cont="0"/>
    </junction>
    <junction id="1300012" type="priority" x="118.29" y="136.74" incLanes="-1300003#0_0 -1300003#0_1 -1300003#0_2 1300000#1_0 1300000#1_1 :1300012_w1_0" intLanes=":1300012_0_0 :1300012_0_1 :1300012_2_0 :1300012_2_1 :1300012_4_0 :1300012_4_1 :1300012_c0_0" shape="125.75,127.95 119.38,126.00 118.77,126.68 118.40,126.90 118.01,127.03 117.57,127.08 117.09,127.04 114.22,145.62 115.09,145.91 115.43,146.16 115.71,146.47 115.93,146.85 116.09,147.30 122.75,147.37 121.05,143.79 120.23,140.34 120.29,137.04 121.23,133.87 123.05,130.84">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1300017" type="priority" x="138.95" y="118.13" incLanes="-1300004#0_0 -1300004#0_1 -1300004#0_2 1300000#2_0 1300000#2_1 :1300017_w1_0" intLanes=":1300017_0_0 :1300017_0_1 :1300017_2_0 :1300017_2_1 :1300017_4_0 :1300017_4_1 :1300017_c0_0" shape="149.09,123.62 149.68,116.99 148.89,116.53 148.61,116.21 148.39,115.84 148.26,115.42 148.19,114.94 129.42,115.94 129.31,116.85 129.14,117.23 128.89,117.57 128.56,117.86 128.16,118.10 129.44,124.64 132.63,122.22 135.82,120.74 139.06,120.13 142.34,120.40 145.67,121.55">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1300024" type="priority" x="176.20" y="140.68" incLanes="-1300001#1_0 -1300001#1_1 -1300001#1_2 1300001#0_0 1300001#0_1 1300001#0_2 :1300024_w1_0 :1300024_w0_0" intLanes=":1300024_0_0 :1300024_0_1 :1300024_2_0 :1300024_2_1 :1300024_c0_0 :1300024_c1_0" shape="178.04,150.11 178.35,131.31 174.35,131.25 174.05,150.05">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1300025" type="priority" x="206.57" y="141.18" incLanes="-1300001#2_0 -1300001#2_1 -1300001#2_2 1300001#1_0 1300001#1_1 1300001#1_2 :1300025_w1_0 :1300025_w0_0" intLanes=":1300025_0_0 :1300025_0_1 :1300025_2_0 :1300025_2_1 :1300025_c0_0 :1300025_c1_0" shape="208.42,150.61 208.72,131.81 204.73,131.75 204.42,150.55">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1300026" type="dead_end" x="280.51" y="142.38" incLanes="1300001#2_0 1300001#2_1 1300001#2_2" intLanes="" shape="280.51,142.38 280.66,132.98 280.51,142.38"/>
    <junction id="1300028" type="priority" x="137.05" y="175.95" incLanes="1300002#0_0 1300002#0_1 1300002#0_2 -1300002#1_0 -1300002#1_1 -1300002#1_2 :1300028_w1_0 :1300028_w0_0" intLanes=":1300028_0_0 :1300028_0_1 :1300028_2_0 :1300028_2_1 :1300028_c0_0 :1300028_c1_0" shape="146.58,174.74 127.85,173.17 127.51,177.15 146.25,178.74">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1300029" type="priority" x="131.77" y="237.97" incLanes="1300002#1_0 1300002#1_1 1300002#1_2 -1300002#2_0 -1300002#2_1 -1300002#2_2 :1300029_w1_0 :1300029_w0_0" intLanes=":1300029_0_0 :1300029_0_1 :1300029_2_0 :1300029_2_1 :1300029_c0_0 :1300029_c1_0" shape="141.31,236.77 122.57,235.18 122.23,239.16 140.97,240.76">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1300030" type="dead_end" x="128.20" y="279.88" incLanes="1300002#2_0 1300002#2_1 1300002#2_2" intLanes="" shape="128.20,279.88 137.57,280.68 128.20,279.88"/>
    <junction id="1300032" type="priority" x="104.41" y="134.61" incLanes="1300003#0_0 1300003#0_1 1300003#0_2 -1300003#1_0 -1300003#1_1 -1300003#1_2 :1300032_w1_0 :1300032_w0_0" intLanes=":1300032_0_0 :1300032_0_1 :1300032_2_0 :1300032_2_1 :1300032_c0_0 :1300032_c1_0" shape="104.97,144.20 107.80,125.62 103.86,125.02 101.00,143.60">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1300033" type="priority" x="59.73" y="127.74" incLanes="1300003#1_0 1300003#1_1 1300003#1_2 -1300003#2_0 -1300003#2_1 -1300003#2_2 :1300033_w1_0 :1300033_w0_0" intLanes=":1300033_0_0 :1300033_0_1 :1300033_2_0 :1300033_2_1 :1300033_c0_0 :1300033_c1_0" shape="60.28,137.33 63.14,118.75 59.18,118.15 56.33,136.73">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1300034" type="dead_end" x="0.00" y="118.57" incLanes="1300003#2_0 1300003#2_1 1300003#2_2" intLanes="" shape="0.00,118.57 -1.43,127.86 0.00,118.57"/>
    <junction id="1300036" type="priority" x="138.22" y="104.15" incLanes="1300004#0_0 1300004#0_1 1300004#0_2 -1300004#1_0 -1300004#1_1 -1300004#1_2 :1300036_w1_0 :1300036_w0_0" intLanes=":1300036_0_0 :1300036_0_1 :1300036_2_0 :1300036_2_1 :1300036_c0_0 :1300036_c1_0" shape="128.93,106.63 147.71,105.67 147.50,101.66 128.73,102.64">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1300037" type="priority" x="136.36" y="68.50" incLanes="1300004#1_0 1300004#1_1 1300004#1_2 -1300004#2_0 -1300004#2_1 -1300004#2_2 :1300037_w1_0 :1300037_w0_0" intLanes=":1300037_0_0 :1300037_0_1 :1300037_2_0 :1300037_2_1 :1300037_c0_0 :1300037_c1_0" shape="127.08,70.99 145.85,70.01 145.64,66.01 126.87,66.99">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1300038" type="dead_end" x="132.78" y="0.00" incLanes="1300004#2_0 1300004#2_1 1300004#2_2" intLanes="" shape="132.78,-0.00 123.39,0.49 132.78,-0.00"/>

    <connection from="-1300001#0" to="1300000#0" fromLane="1" toLane="0" via=":1300000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1300001#0" to="1300000#0" fromLane="2" toLane="1" via=":1300000_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1300001#1" to="-1300001#0" fromLane="1" toLane="1" via=":1300024_0_0" dir="s" state="M"/>
    <connection from="-1300001#1" to="-1300001#0" fromLane="2" toLane="2" via=":1300024_0_1" dir="s" state="M"/>
    <connection from="-1300001#2" to="-1300001#1" fromLane="1" toLane="1" via=":1300025_0_0" dir="s" state="M"/>
    <connection from="-1300001#2" to="-1300001#1" fromLane="2" toLane="2" via=":1300025_0_1" dir="s" state="M"/>
    <connection from="-1300002#0" to="1300000#1" fromLane="1" toLane="0" via=":1300006_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1300002#0" to="1300000#1" fromLane="2" toLane="1" via=":1300006_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1300002#1" to="-1300002#0" fromLane="1" toLane="1" via=":1300028_2_0" dir="s" state="M"/>
    <connection from="-1300002#1" to="-1300002#0" fromLane="2" toLane="2" via=":1300028_2_1" dir="s" state="M"/>
    <connection from="-1300002#2" to="-1300002#1" fromLane="1" toLane="1" via=":1300029_2_0" dir="s" state="M"/>
    <connection from="-1300002#2" to="-1300002#1" fromLane="2" toLane="2" via=":1300029_2_1" dir="s" state="M"/>
    <connection from="-1300003#0" to="1300000#2" fromLane="1" toLane="0" via=":1300012_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1300003#0" to="1300000#2" fromLane="2" toLane="1" via=":1300012_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1300003#1" to="-1300003#0" fromLane="1" toLane="1" via=":1300032_2_0" dir="s" state="M"/>
    <connection from="-1300003#1" to="-1300003#0" fromLane="2" toLane="2" via=":1300032_2_1" dir="s" state="M"/>
    <connection from="-1300003#2" to="-1300003#1" fromLane="1" toLane="1" via=":1300033_2_0" dir="s" state="M"/>
    <connection from="-1300003#2" to="-1300003#1" fromLane="2" toLane="2" via=":1300033_2_1" dir="s" state="M"/>
    <connection from="-1300004#0" to="1300000#3" fromLane="1" toLane="0" via=":1300017_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1300004#0" to="1300000#3" fromLane="2" toLane="1" via=":1300017_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1300004#1" to="-1300004#0" fromLane="1" toLane="1" via=":1300036_2_0" dir="s" state="M"/>
    <connection from="-1300004#1" to="-1300004#0" fromLane="2" toLane="2" via=":1300036_2_1" dir="s" state="M"/>
    <connection from="-1300004#2" to="-1300004#1" fromLane="1" toLane="1" via=":1300037_2_0" dir="s" state="M"/>
    <connection from="-1300004#2" to="-1300004#1" fromLane="2" toLane="2" via=":1300037_2_1" dir="s" state="M"/>
    <connection from="1300000#0" to="1300002#0" fromLane="0" toLane="1" via=":1300006_0_0" dir="r" state="m"/>
    <connection from="1300000#0" to="1300002#0" fromLane="0" toLane="2" via=":1300006_0_1" dir="r" state="m"/>
    <connection from="1300000#0" to="1300000#1" fromLane="0" toLane="0" via=":1300006_2_0" dir="s" state="M"/>
    <connection from="1300000#0" to="1300000#1" fromLane="1" toLane="1" via=":1300006_2_1" dir="s" state="M"/>
    <connection from="1300000#1" to="1300003#0" fromLane="0" toLane="1" via=":1300012_2_0" dir="r" state="m"/>
    <connection from="1300000#1" to="1300003#0" fromLane="0" toLane="2" via=":1300012_2_1" dir="r" state="m"/>
    <connection from="1300000#1" to="1300000#2" fromLane="0" toLane="0" via=":1300012_4_0" dir="s" state="M"/>
    <connection from="1300000#1" to="1300000#2" fromLane="1" toLane="1" via=":1300012_4_1" dir="s" state="M"/>
    <connection from="1300000#2" to="1300004#0" fromLane="0" toLane="1" via=":1300017_2_0" dir="r" state="m"/>
    <connection from="1300000#2" to="1300004#0" fromLane="0" toLane="2" via=":1300017_2_1" dir="r" state="m"/>
    <connection from="1300000#2" to="1300000#3" fromLane="0" toLane="0" via=":1300017_4_0" dir="s" state="M"/>
    <connection from="1300000#2" to="1300000#3" fromLane="1" toLane="1" via=":1300017_4_1" dir="s" state="M"/>
    <connection from="1300000#3" to="1300001#0" fromLane="0" toLane="1" via=":1300000_2_0" dir="r" state="m"/>
    <connection from="1300000#3" to="1300001#0" fromLane="0" toLane="2" via=":1300000_2_1" dir="r" state="m"/>
    <connection from="1300000#3" to="1300000#0" fromLane="0" toLane="0" via=":1300000_4_0" dir="s" state="M"/>
    <connection from="1300000#3" to="1300000#0" fromLane="1" toLane="1" via=":1300000_4_1" dir="s" state="M"/>
    <connection from="1300001#0" to="1300001#1" fromLane="1" toLane="1" via=":1300024_2_0" dir="s" state="M"/>
    <connection from="1300001#0" to="1300001#1" fromLane="2" toLane="2" via=":1300024_2_1" dir="s" state="M"/>
    <connection from="1300001#1" to="1300001#2" fromLane="1" toLane="1" via=":1300025_2_0" dir="s" state="M"/>
    <connection from="1300001#1" to="1300001#2" fromLane="2" toLane="2" via=":1300025_2_1" dir="s" state="M"/>
    <connection from="1300002#0" to="1300002#1" fromLane="1" toLane="1" via=":1300028_0_0" dir="s" state="M"/>
    <connection from="1300002#0" to="1300002#1" fromLane="2" toLane="2" via=":1300028_0_1" dir="s" state="M"/>
    <connection from="1300002#1" to="1300002#2" fromLane="1" toLane="1" via=":1300029_0_0" dir="s" state="M"/>
    <connection from="1300002#1" to="1300002#2" fromLane="2" toLane="2" via=":1300029_0_1" dir="s" state="M"/>
    <connection from="1300003#0" to="1300003#1" fromLane="1" toLane="1" via=":1300032_0_0" dir="s" state="M"/>
    <connection from="1300003#0" to="1300003#1" fromLane="2" toLane="2" via=":1300032_0_1" dir="s" state="M"/>
    <connection from="1300003#1" to="1300003#2" fromLane="1" toLane="1" via=":1300033_0_0" dir="s" state="M"/>
    <connection from="1300003#1" to="1300003#2" fromLane="2" toLane="2" via=":1300033_0_1" dir="s" state="M"/>
    <connection from="1300004#0" to="1300004#1" fromLane="1" toLane="1" via=":1300036_0_0" dir="s" state="M"/>
    <connection from="1300004#0" to="1300004#1" fromLane="2" toLane="2" via=":1300036_0_1" dir="s" state="M"/>
    <connection from="1300004#1" to="1300004#2" fromLane="1" toLane="1" via=":1300037_0_0" dir="s" state="M"/>
    <connection from="1300004#1" to="1300004#2" fromLane="2" toLane="2" via=":1300037_0_1" dir="s" state="M"/>

    <connection from=":1300000_0" to="1300000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1300000_0" to="1300000#0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1300000_2" to="1300001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1300000_2" to="1300001#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1300000_4" to="1300000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300000_4" to="1300000#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1300006_0" to="1300002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1300006_0" to="1300002#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1300006_2" to="1300000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300006_2" to="1300000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1300006_4" to="1300000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1300006_4" to="1300000#1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1300012_0" to="1300000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1300012_0" to="1300000#2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1300012_2" to="1300003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1300012_2" to="1300003#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1300012_4" to="1300000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300012_4" to="1300000#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1300017_0" to="1300000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1300017_0" to="1300000#3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1300017_2" to="1300004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1300017_2" to="1300004#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1300017_4" to="1300000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300017_4" to="1300000#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1300024_0" to="-1300001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300024_0" to="-1300001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300024_2" to="1300001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300024_2" to="1300001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300025_0" to="-1300001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300025_0" to="-1300001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300025_2" to="1300001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300025_2" to="1300001#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300028_0" to="1300002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300028_0" to="1300002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300028_2" to="-1300002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300028_2" to="-1300002#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300029_0" to="1300002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300029_0" to="1300002#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300029_2" to="-1300002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300029_2" to="-1300002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300032_0" to="1300003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300032_0" to="1300003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300032_2" to="-1300003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300032_2" to="-1300003#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300033_0" to="1300003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300033_0" to="1300003#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300033_2" to="-1300003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300033_2" to="-1300003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300036_0" to="1300004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300036_0" to="1300004#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300036_2" to="-1300004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300036_2" to="-1300004#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300037_0" to="1300004#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300037_0" to="1300004#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1300037_2" to="-1300004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1300037_2" to="-1300004#1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1300000_c0" to=":1300000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300001#0" to=":1300000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300000_w1" to=":1300000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300000_w1" to="1300001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300006_c0" to=":1300006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300002#0" to=":1300006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300006_w1" to=":1300006_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300006_w1" to="1300002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300012_c0" to=":1300012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300003#0" to=":1300012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300012_w1" to=":1300012_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300012_w1" to="1300003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300017_c0" to=":1300017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300004#0" to=":1300017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300017_w1" to=":1300017_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300017_w1" to="1300004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300024_c0" to=":1300024_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300024_c1" to=":1300024_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300024_w0" to=":1300024_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300024_w0" to="-1300001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300001#1" to=":1300024_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300024_w1" to=":1300024_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300024_w1" to="1300001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300001#0" to=":1300024_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300025_c0" to=":1300025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300025_c1" to=":1300025_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300025_w0" to=":1300025_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300025_w0" to="-1300001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300001#2" to=":1300025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300025_w1" to=":1300025_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300025_w1" to="1300001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300001#1" to=":1300025_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300026_w0" to="-1300001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300001#2" to=":1300026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300028_c0" to=":1300028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300028_c1" to=":1300028_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300028_w0" to=":1300028_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300028_w0" to="1300002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300002#0" to=":1300028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300028_w1" to=":1300028_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300028_w1" to="-1300002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300002#1" to=":1300028_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300029_c0" to=":1300029_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300029_c1" to=":1300029_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300029_w0" to=":1300029_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300029_w0" to="1300002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300002#1" to=":1300029_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300029_w1" to=":1300029_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300029_w1" to="-1300002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300002#2" to=":1300029_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300030_w0" to="-1300002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300002#2" to=":1300030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300032_c0" to=":1300032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300032_c1" to=":1300032_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300032_w0" to=":1300032_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300032_w0" to="1300003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300003#0" to=":1300032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300032_w1" to=":1300032_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300032_w1" to="-1300003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300003#1" to=":1300032_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300033_c0" to=":1300033_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300033_c1" to=":1300033_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300033_w0" to=":1300033_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300033_w0" to="1300003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300003#1" to=":1300033_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300033_w1" to=":1300033_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300033_w1" to="-1300003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300003#2" to=":1300033_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300034_w0" to="-1300003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300003#2" to=":1300034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300036_c0" to=":1300036_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300036_c1" to=":1300036_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300036_w0" to=":1300036_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300036_w0" to="1300004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300004#0" to=":1300036_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300036_w1" to=":1300036_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300036_w1" to="-1300004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300004#1" to=":1300036_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300037_c0" to=":1300037_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300037_c1" to=":1300037_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300037_w0" to=":1300037_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300037_w0" to="1300004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300004#1" to=":1300037_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300037_w1" to=":1300037_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1300037_w1" to="-1300004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1300004#2" to=":1300037_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1300038_w0" to="-1300004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1300004#2" to=":1300038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1300000 1300006 1300012 1300017" edges="1300000#0 1300000#1 1300000#2 1300000#3"/>

</net>
