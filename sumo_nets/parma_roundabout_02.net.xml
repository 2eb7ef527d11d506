<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_02, osm/parma.osm cropped to bbox 10.3047520,44.7993120,10.3085570,44.8020120, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603201.04,-4961497.63" convBoundary="0.00,0.00,280.27,279.88" origBoundary="10.304879,44.799402,10.308430,44.801922" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1260000_0" function="internal">
        <lane id=":1260000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.76" length="5.91" shape="153.73,141.48 152.81,142.07 151.71,143.42 150.68,144.92 149.94,145.93"/>
    </edge>
    <edge id=":1260000_1" function="internal">
        <lane id=":1260000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.77" length="5.91" shape="150.13,133.71 150.84,134.74 151.83,136.27 152.88,137.67 153.78,138.28"/>
    </edge>
    <edge id=":1260000_2" function="internal">
        <lane id=":1260000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.19" length="13.61" shape="150.13,133.71 152.13,136.80 152.76,139.87 152.03,142.91 149.94,145.93"/>
    </edge>
    <edge id=":1260000_c0" function="crossing" crossingEdges="1260001#0 -1260001#0">
        <lane id=":1260000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="151.81,136.65 151.70,143.05" outlineShape="153.81,136.68 153.70,143.08 153.91,143.19 153.87,143.53 153.56,144.07 153.01,144.84 152.19,145.82 149.70,143.01 149.81,136.61 152.38,133.90 153.16,134.90 153.70,135.69 153.99,136.24 154.02,136.57"/>
    </edge>
    <edge id=":1260000_w0" function="walkingarea">
        <lane id=":1260000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="153.67,145.08 153.70,143.08 153.91,143.19 153.87,143.53 153.56,144.07 153.01,144.84 152.19,145.82"/>
    </edge>
    <edge id=":1260000_w1" function="walkingarea">
        <lane id=":1260000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="153.81,136.68 153.84,134.68 152.38,133.90 153.16,134.90 153.70,135.69 153.99,136.24 154.02,136.57"/>
    </edge>
    <edge id=":1260003_0" function="internal">
        <lane id=":1260003_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.74" length="5.91" shape="139.73,153.62 139.03,152.78 137.55,151.86 135.93,151.01 134.84,150.40"/>
    </edge>
    <edge id=":1260003_1" function="internal">
        <lane id=":1260003_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.73" length="5.91" shape="147.01,149.12 146.07,149.94 144.67,151.10 143.41,152.32 142.91,153.28"/>
    </edge>
    <edge id=":1260003_2" function="internal">
        <lane id=":1260003_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.22" length="13.60" shape="147.01,149.12 144.18,151.45 141.20,152.45 138.09,152.10 134.84,150.40"/>
    </edge>
    <edge id=":1260003_c0" function="crossing" crossingEdges="1260002#0 -1260002#0">
        <lane id=":1260003_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.29,151.13 137.92,151.80" outlineShape="144.50,153.11 138.13,153.79 138.05,154.01 137.71,154.00 137.13,153.77 136.30,153.31 135.23,152.62 137.71,149.81 144.08,149.14 147.23,150.87 146.91,151.06 146.05,151.56 145.26,152.08 144.69,152.60"/>
    </edge>
    <edge id=":1260003_w0" function="walkingarea">
        <lane id=":1260003_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="136.15,154.00 138.13,153.79 138.05,154.01 137.71,154.00 137.13,153.77 136.30,153.31 135.23,152.62"/>
    </edge>
    <edge id=":1260003_w1" function="walkingarea">
        <lane id=":1260003_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="144.50,153.11 146.49,152.90 147.67,150.60 146.91,151.06 146.05,151.56 145.26,152.08 144.69,152.60"/>
    </edge>
    <edge id=":1260007_0" function="internal">
        <lane id=":1260007_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.79" length="5.93" shape="126.80,134.58 127.83,134.23 129.23,133.17 130.61,131.96 131.57,131.16"/>
    </edge>
    <edge id=":1260007_1" function="internal">
        <lane id=":1260007_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.75" length="5.91" shape="128.44,142.98 128.00,141.81 127.41,140.09 126.72,138.48 125.99,137.67"/>
    </edge>
    <edge id=":1260007_2" function="internal">
        <lane id=":1260007_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.19" length="13.62" shape="128.44,142.98 127.25,139.51 127.37,136.38 128.81,133.60 131.57,131.16"/>
    </edge>
    <edge id=":1260007_c0" function="crossing" crossingEdges="1260003#0 -1260003#0">
        <lane id=":1260007_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="127.52,139.73 129.14,133.53" outlineShape="125.59,139.22 127.20,133.03 127.23,132.93 127.20,133.03 127.74,132.92 128.35,132.43 128.99,131.73 129.63,130.96 129.88,130.66 131.07,134.04 129.46,140.23 126.31,142.27 125.79,141.10 125.45,140.21 125.31,139.61 125.35,139.27"/>
    </edge>
    <edge id=":1260007_w0" function="walkingarea">
        <lane id=":1260007_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="127.71,131.09 127.20,133.03 127.74,132.92 128.35,132.43 128.99,131.73 129.63,130.96 130.21,130.28"/>
    </edge>
    <edge id=":1260007_w1" function="walkingarea">
        <lane id=":1260007_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="125.59,139.22 125.08,141.16 126.31,142.27 125.79,141.10 125.45,140.21 125.31,139.61 125.35,139.27"/>
    </edge>
    <edge id=":1260010_0" function="internal">
        <lane id=":1260010_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.73" length="5.91" shape="143.34,126.14 143.81,127.12 145.03,128.37 146.39,129.58 147.31,130.43"/>
    </edge>
    <edge id=":1260010_1" function="internal">
        <lane id=":1260010_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.73" length="5.91" shape="135.19,128.77 136.30,128.19 137.94,127.40 139.45,126.52 140.17,125.70"/>
    </edge>
    <edge id=":1260010_2" function="internal">
        <lane id=":1260010_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.22" length="13.60" shape="135.19,128.77 138.50,127.18 141.62,126.93 144.56,128.01 147.31,130.43"/>
    </edge>
    <edge id=":1260010_c0" function="crossing" crossingEdges="1260004#0 -1260004#0">
        <lane id=":1260010_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.31,127.47 144.65,128.34" outlineShape="138.59,125.48 144.93,126.36 145.02,126.37 144.93,126.36 145.10,126.87 145.65,127.42 146.43,127.96 147.27,128.49 147.59,128.69 144.38,130.32 138.04,129.45 135.39,127.01 135.75,126.90 136.71,126.62 137.60,126.31 138.28,125.93"/>
    </edge>
    <edge id=":1260010_w0" function="walkingarea">
        <lane id=":1260010_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="146.91,126.63 144.93,126.36 145.10,126.87 145.65,127.42 146.43,127.96 147.27,128.49 148.02,128.97"/>
    </edge>
    <edge id=":1260010_w1" function="walkingarea">
        <lane id=":1260010_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="138.59,125.48 136.60,125.21 134.90,127.16 135.75,126.90 136.71,126.62 137.60,126.31 138.28,125.93"/>
    </edge>
    <edge id=":1260014_0" function="internal">
        <lane id=":1260014_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="167.91,141.71 163.91,141.65"/>
    </edge>
    <edge id=":1260014_1" function="internal">
        <lane id=":1260014_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="163.97,138.45 167.97,138.51"/>
    </edge>
    <edge id=":1260014_c0" function="crossing" crossingEdges="1260001#1 -1260001#1">
        <lane id=":1260014_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="165.99,136.88 165.89,143.28" outlineShape="167.99,136.91 167.89,143.41 163.89,143.25 163.86,145.25 167.86,145.31 167.89,143.31 163.89,143.25 163.99,136.85 167.99,136.91 168.02,134.91 164.02,134.85 163.99,136.85"/>
    </edge>
    <edge id=":1260014_c1" function="crossing" crossingEdges="-1260001#0 1260001#0">
        <lane id=":1260014_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="165.89,143.28 165.99,136.88" outlineShape="163.89,143.25 163.99,136.85 167.99,136.91 163.99,136.85 167.99,136.91 167.89,143.31 163.89,143.25 163.86,145.25 167.86,145.31"/>
    </edge>
    <edge id=":1260014_w0" function="walkingarea">
        <lane id=":1260014_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="167.89,143.31 163.89,143.25 163.86,145.25 167.86,145.31 167.89,143.31 163.89,143.25"/>
    </edge>
    <edge id=":1260014_w1" function="walkingarea">
        <lane id=":1260014_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="163.99,136.85 167.99,136.91 168.02,134.91 164.02,134.85 163.99,136.85 167.99,136.91"/>
    </edge>
    <edge id=":1260015_w0" function="walkingarea">
        <lane id=":1260015_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="280.22,145.12 280.19,147.12 280.35,136.72 280.32,138.72"/>
    </edge>
    <edge id=":1260017_0" function="internal">
        <lane id=":1260017_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="141.20,167.67 140.78,163.69"/>
    </edge>
    <edge id=":1260017_1" function="internal">
        <lane id=":1260017_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="143.96,163.35 144.38,167.33"/>
    </edge>
    <edge id=":1260017_c0" function="crossing" crossingEdges="1260002#1 -1260002#1">
        <lane id=":1260017_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.76,165.17 139.40,165.85" outlineShape="145.97,167.16 139.51,167.85 137.20,164.07 137.62,168.04 139.61,167.83 139.19,163.86 145.55,163.19 145.97,167.16 147.96,166.95 147.54,162.98 145.56,163.19"/>
    </edge>
    <edge id=":1260017_c1" function="crossing" crossingEdges="-1260002#0 1260002#0">
        <lane id=":1260017_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="139.40,165.84 145.76,165.18" outlineShape="139.19,163.85 145.55,163.19 145.97,167.17 145.55,163.19 145.97,167.17 139.61,167.83"/>
    </edge>
    <edge id=":1260017_w0" function="walkingarea">
        <lane id=":1260017_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="139.60,167.83 139.19,163.85 137.20,164.06 137.62,168.04 139.61,167.83 139.19,163.86"/>
    </edge>
    <edge id=":1260017_w1" function="walkingarea">
        <lane id=":1260017_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="145.55,163.19 145.97,167.16 147.96,166.95 147.54,162.98 145.56,163.19 145.97,167.17"/>
    </edge>
    <edge id=":1260018_0" function="internal">
        <lane id=":1260018_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="145.42,207.64 145.00,203.66"/>
    </edge>
    <edge id=":1260018_1" function="internal">
        <lane id=":1260018_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="148.18,203.32 148.60,207.30"/>
    </edge>
    <edge id=":1260018_c0" function="crossing" crossingEdges="1260002#2 -1260002#2">
        <lane id=":1260018_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="149.98,205.14 143.62,205.82" outlineShape="150.19,207.13 143.83,207.80 143.41,203.83 143.83,207.80 143.41,203.83 149.77,203.16 150.19,207.13 152.18,206.92 151.76,202.95"/>
    </edge>
    <edge id=":1260018_c1" function="crossing" crossingEdges="-1260002#1 1260002#1">
        <lane id=":1260018_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.62,205.82 149.98,205.14" outlineShape="143.41,203.83 149.87,203.14 152.18,206.92 151.76,202.95 149.77,203.16 150.19,207.13 143.83,207.80 143.41,203.83 141.42,204.04 141.84,208.01 143.83,207.80"/>
    </edge>
    <edge id=":1260018_w0" function="walkingarea">
        <lane id=":1260018_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="143.83,207.80 143.41,203.83 141.42,204.04 141.84,208.01 143.83,207.80 143.41,203.83"/>
    </edge>
    <edge id=":1260018_w1" function="walkingarea">
        <lane id=":1260018_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="149.77,203.16 150.19,207.13 152.18,206.92 151.76,202.95 149.77,203.16 150.19,207.13"/>
    </edge>
    <edge id=":1260019_w0" function="walkingarea">
        <lane id=":1260019_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="151.47,280.22 149.48,280.43 159.82,279.33 157.83,279.54"/>
    </edge>
    <edge id=":1260021_0" function="internal">
        <lane id=":1260021_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="116.16,135.09 112.30,134.07"/>
    </edge>
    <edge id=":1260021_1" function="internal">
        <lane id=":1260021_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="113.11,130.97 116.98,131.99"/>
    </edge>
    <edge id=":1260021_c0" function="crossing" crossingEdges="-1260003#0 1260003#0">
        <lane id=":1260021_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="115.46,129.94 113.82,136.12" outlineShape="117.39,130.45 115.76,136.63 111.89,135.61 115.76,136.63 111.89,135.61 113.52,129.43"/>
    </edge>
    <edge id=":1260021_c1" function="crossing" crossingEdges="1260003#1 -1260003#1">
        <lane id=":1260021_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="113.83,136.13 115.45,129.93" outlineShape="111.89,135.61 113.54,129.33 117.39,130.45 117.90,128.51 114.03,127.49 113.52,129.43 117.39,130.45 115.76,136.63 115.73,136.73"/>
    </edge>
    <edge id=":1260021_w0" function="walkingarea">
        <lane id=":1260021_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="115.76,136.63 111.89,135.62 111.39,137.55 115.24,138.57 115.76,136.64 111.89,135.61"/>
    </edge>
    <edge id=":1260021_w1" function="walkingarea">
        <lane id=":1260021_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="113.52,129.42 117.39,130.45 117.90,128.51 114.03,127.49 113.52,129.43 117.39,130.44"/>
    </edge>
    <edge id=":1260022_0" function="internal">
        <lane id=":1260022_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="39.47,114.95 35.60,113.93"/>
    </edge>
    <edge id=":1260022_1" function="internal">
        <lane id=":1260022_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="36.41,110.83 40.28,111.85"/>
    </edge>
    <edge id=":1260022_c0" function="crossing" crossingEdges="-1260003#1 1260003#1">
        <lane id=":1260022_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="38.75,109.79 37.13,115.99" outlineShape="40.69,110.30 39.06,116.49 35.19,115.48 34.68,117.41 38.55,118.43 39.04,116.59 35.19,115.48 36.82,109.29 37.33,107.35 36.82,109.29"/>
    </edge>
    <edge id=":1260022_c1" function="crossing" crossingEdges="1260003#2 -1260003#2">
        <lane id=":1260022_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="37.13,115.98 38.75,109.80" outlineShape="35.19,115.48 36.82,109.29 40.69,110.30 36.82,109.29 40.69,110.30 39.06,116.49 35.19,115.48 35.17,115.57"/>
    </edge>
    <edge id=":1260022_w0" function="walkingarea">
        <lane id=":1260022_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="39.06,116.49 35.19,115.48 34.68,117.41 38.55,118.43 39.06,116.49 35.19,115.48"/>
    </edge>
    <edge id=":1260022_w1" function="walkingarea">
        <lane id=":1260022_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="36.82,109.29 40.69,110.30 41.20,108.37 37.33,107.35 36.82,109.29 40.69,110.30"/>
    </edge>
    <edge id=":1260023_w0" function="walkingarea">
        <lane id=":1260023_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="0.81,99.82 1.32,97.88 -1.32,107.94 -0.81,106.00"/>
    </edge>
    <edge id=":1260025_0" function="internal">
        <lane id=":1260025_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="145.27,112.15 144.72,116.11"/>
    </edge>
    <edge id=":1260025_1" function="internal">
        <lane id=":1260025_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="141.55,115.67 142.10,111.71"/>
    </edge>
    <edge id=":1260025_c0" function="crossing" crossingEdges="1260004#1 -1260004#1">
        <lane id=":1260025_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="140.24,113.47 146.58,114.35" outlineShape="140.51,111.49 146.85,112.37 148.29,116.60 148.83,112.64 146.85,112.37 146.31,116.33 146.85,112.36 146.31,116.33 139.97,115.45 140.51,111.49 140.41,111.48"/>
    </edge>
    <edge id=":1260025_c1" function="crossing" crossingEdges="-1260004#0 1260004#0">
        <lane id=":1260025_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.58,114.35 140.24,113.47" outlineShape="146.31,116.33 139.97,115.46 140.51,111.49 138.53,111.22 137.99,115.18 139.87,115.44 140.51,111.49 146.85,112.36 146.31,116.33 148.29,116.60 148.83,112.64 146.85,112.37"/>
    </edge>
    <edge id=":1260025_w0" function="walkingarea">
        <lane id=":1260025_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="146.85,112.36 146.31,116.33 148.29,116.60 148.83,112.64 146.85,112.37 146.31,116.33"/>
    </edge>
    <edge id=":1260025_w1" function="walkingarea">
        <lane id=":1260025_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="139.97,115.45 140.51,111.49 138.53,111.22 137.99,115.18 139.97,115.46 140.51,111.49"/>
    </edge>
    <edge id=":1260026_0" function="internal">
        <lane id=":1260026_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="150.60,73.58 150.05,77.54"/>
    </edge>
    <edge id=":1260026_1" function="internal">
        <lane id=":1260026_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="146.88,77.10 147.43,73.14"/>
    </edge>
    <edge id=":1260026_c0" function="crossing" crossingEdges="1260004#2 -1260004#2">
        <lane id=":1260026_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.57,74.90 151.91,75.78" outlineShape="145.84,72.92 152.18,73.80 151.64,77.76 153.62,78.03 154.16,74.07 152.28,73.81 151.64,77.76 145.30,76.88 145.84,72.92 143.86,72.65 143.32,76.61 145.30,76.88"/>
    </edge>
    <edge id=":1260026_c1" function="crossing" crossingEdges="-1260004#1 1260004#1">
        <lane id=":1260026_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="151.91,75.78 145.57,74.90" outlineShape="151.64,77.76 145.30,76.88 145.74,72.91 143.86,72.65 143.32,76.61 145.30,76.88 145.84,72.92 145.30,76.88 145.84,72.92 152.18,73.80 151.64,77.76 151.74,77.77"/>
    </edge>
    <edge id=":1260026_w0" function="walkingarea">
        <lane id=":1260026_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="152.18,73.80 151.64,77.76 153.62,78.03 154.16,74.07 152.18,73.80 151.64,77.76"/>
    </edge>
    <edge id=":1260026_w1" function="walkingarea">
        <lane id=":1260026_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="145.30,76.88 145.84,72.92 143.86,72.65 143.32,76.61 145.30,76.88 145.84,72.92"/>
    </edge>
    <edge id=":1260027_w0" function="walkingarea">
        <lane id=":1260027_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="162.32,0.44 164.30,0.71 154.00,-0.71 155.98,-0.44"/>
    </edge>

    <edge id="-1260001#0" from="1260014" to="1260000" name="Via roundabout 02 2" priority="3" type="highway.residential" shape="165.94,140.08 157.91,139.95 151.89,139.85">
        <lane id="-1260001#0_0" index="0" allow="pedestrian" speed="8.33" length="10.19" width="2.00" shape="163.87,144.25 157.84,144.15 153.69,144.08"/>
        <lane id="-1260001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.19" shape="163.91,141.65 157.88,141.55 153.73,141.48"/>
    </edge>
    <edge id="-1260001#1" from="1260015" to="1260014" name="Via roundabout 02 2" priority="3" type="highway.residential">
        <lane id="-1260001#1_0" index="0" allow="pedestrian" speed="8.33" length="112.34" width="2.00" shape="280.20,146.12 167.87,144.31"/>
        <lane id="-1260001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="112.34" shape="280.24,143.52 167.91,141.71"/>
    </edge>
    <edge id="-1260002#0" from="1260017" to="1260003" name="Via roundabout 02 3" priority="3" type="highway.residential" shape="142.58,165.51 141.75,157.56 141.12,151.59">
        <lane id="-1260002#0_0" index="0" allow="pedestrian" speed="8.33" length="10.12" width="2.00" shape="138.20,163.96 137.57,158.00 137.14,153.89"/>
        <lane id="-1260002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.12" shape="140.78,163.69 140.16,157.73 139.73,153.62"/>
    </edge>
    <edge id="-1260002#1" from="1260018" to="1260017" name="Via roundabout 02 3" priority="3" type="highway.residential">
        <lane id="-1260002#1_0" index="0" allow="pedestrian" speed="8.33" length="36.19" width="2.00" shape="142.41,203.93 138.61,167.94"/>
        <lane id="-1260002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="36.19" shape="145.00,203.66 141.20,167.67"/>
    </edge>
    <edge id="-1260002#2" from="1260019" to="1260018" name="Via roundabout 02 3" priority="3" type="highway.residential">
        <lane id="-1260002#2_0" index="0" allow="pedestrian" speed="8.33" length="72.81" width="2.00" shape="150.47,280.32 142.83,207.91"/>
        <lane id="-1260002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.81" shape="153.06,280.05 145.42,207.64"/>
    </edge>
    <edge id="-1260003#0" from="1260021" to="1260007" name="Via roundabout 02 4" priority="3" type="highway.residential" shape="114.64,133.03 122.39,135.08 128.22,136.60">
        <lane id="-1260003#0_0" index="0" allow="pedestrian" speed="8.33" length="10.14" width="2.00" shape="117.65,129.48 123.46,131.02 127.45,132.06"/>
        <lane id="-1260003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.14" shape="116.98,131.99 122.80,133.53 126.80,134.58"/>
    </edge>
    <edge id="-1260003#1" from="1260022" to="1260021" name="Via roundabout 02 4" priority="3" type="highway.residential">
        <lane id="-1260003#1_0" index="0" allow="pedestrian" speed="8.33" length="75.30" width="2.00" shape="40.94,109.34 113.77,128.46"/>
        <lane id="-1260003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.30" shape="40.28,111.85 113.11,130.97"/>
    </edge>
    <edge id="-1260003#2" from="1260023" to="1260022" name="Via roundabout 02 4" priority="3" type="highway.residential">
        <lane id="-1260003#2_0" index="0" allow="pedestrian" speed="8.33" length="37.23" width="2.00" shape="1.07,98.85 37.07,108.32"/>
        <lane id="-1260003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="37.23" shape="0.41,101.36 36.41,110.83"/>
    </edge>
    <edge id="-1260004#0" from="1260025" to="1260010" name="Via roundabout 02 5" priority="3" type="highway.residential" shape="143.41,113.91 142.32,121.83 141.50,127.77">
        <lane id="-1260004#0_0" index="0" allow="pedestrian" speed="8.33" length="10.13" width="2.00" shape="147.30,116.46 146.48,122.40 145.92,126.50"/>
        <lane id="-1260004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.13" shape="144.72,116.11 143.91,122.05 143.34,126.14"/>
    </edge>
    <edge id="-1260004#1" from="1260026" to="1260025" name="Via roundabout 02 5" priority="3" type="highway.residential">
        <lane id="-1260004#1_0" index="0" allow="pedestrian" speed="8.33" length="34.94" width="2.00" shape="152.63,77.90 147.84,112.50"/>
        <lane id="-1260004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="34.94" shape="150.05,77.54 145.27,112.15"/>
    </edge>
    <edge id="-1260004#2" from="1260027" to="1260026" name="Via roundabout 02 5" priority="3" type="highway.residential">
        <lane id="-1260004#2_0" index="0" allow="pedestrian" speed="8.33" length="74.06" width="2.00" shape="163.31,0.57 153.17,73.93"/>
        <lane id="-1260004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.06" shape="160.73,0.22 150.60,73.58"/>
    </edge>
    <edge id="1260000#0" from="1260000" to="1260003" name="Rotatoria Via roundabout 02 1" priority="10" type="highway.tertiary" spreadType="center" shape="151.89,139.85 150.42,145.41 146.53,149.64 141.12,151.59">
        <lane id="1260000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.33" shape="149.94,145.93 147.01,149.12"/>
    </edge>
    <edge id="1260000#1" from="1260003" to="1260007" name="Rotatoria Via roundabout 02 1" priority="10" type="highway.tertiary" spreadType="center" shape="141.12,151.59 135.41,150.81 130.72,147.47 128.12,142.35 128.22,136.60">
        <lane id="1260000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.09" shape="134.84,150.40 130.72,147.47 128.44,142.98"/>
    </edge>
    <edge id="1260000#2" from="1260007" to="1260010" name="Rotatoria Via roundabout 02 1" priority="10" type="highway.tertiary" spreadType="center" shape="128.22,136.60 130.97,131.56 135.77,128.38 141.50,127.77">
        <lane id="1260000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.34" shape="131.57,131.16 135.19,128.77"/>
    </edge>
    <edge id="1260000#3" from="1260010" to="1260000" name="Rotatoria Via roundabout 02 1" priority="10" type="highway.tertiary" spreadType="center" shape="141.50,127.77 146.85,129.90 150.60,134.25 151.89,139.85">
        <lane id="1260000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.33" shape="147.31,130.43 150.13,133.71"/>
    </edge>
    <edge id="1260001#0" from="1260000" to="1260014" name="Via roundabout 02 2" priority="3" type="highway.residential" shape="151.89,139.85 157.91,139.95 165.94,140.08">
        <lane id="1260001#0_0" index="0" allow="pedestrian" speed="8.33" length="10.19" width="2.00" shape="153.82,135.68 157.98,135.75 164.01,135.85"/>
        <lane id="1260001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.19" shape="153.78,138.28 157.94,138.35 163.97,138.45"/>
    </edge>
    <edge id="1260001#1" from="1260014" to="1260015" name="Via roundabout 02 2" priority="3" type="highway.residential">
        <lane id="1260001#1_0" index="0" allow="pedestrian" speed="8.33" length="112.34" width="2.00" shape="168.01,135.91 280.34,137.72"/>
        <lane id="1260001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="112.34" shape="167.97,138.51 280.30,140.32"/>
    </edge>
    <edge id="1260002#0" from="1260003" to="1260017" name="Via roundabout 02 3" priority="3" type="highway.residential" shape="141.12,151.59 141.75,157.56 142.58,165.51">
        <lane id="1260002#0_0" index="0" allow="pedestrian" speed="8.33" length="10.13" width="2.00" shape="145.49,153.01 145.93,157.12 146.55,163.08"/>
        <lane id="1260002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.13" shape="142.91,153.28 143.34,157.39 143.96,163.35"/>
    </edge>
    <edge id="1260002#1" from="1260017" to="1260018" name="Via roundabout 02 3" priority="3" type="highway.residential">
        <lane id="1260002#1_0" index="0" allow="pedestrian" speed="8.33" length="36.19" width="2.00" shape="146.97,167.06 150.77,203.05"/>
        <lane id="1260002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="36.19" shape="144.38,167.33 148.18,203.32"/>
    </edge>
    <edge id="1260002#2" from="1260018" to="1260019" name="Via roundabout 02 3" priority="3" type="highway.residential">
        <lane id="1260002#2_0" index="0" allow="pedestrian" speed="8.33" length="72.81" width="2.00" shape="151.19,207.03 158.83,279.44"/>
        <lane id="1260002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.81" shape="148.60,207.30 156.24,279.71"/>
    </edge>
    <edge id="1260003#0" from="1260007" to="1260021" name="Via roundabout 02 4" priority="3" type="highway.residential" shape="128.22,136.60 122.39,135.08 114.64,133.03">
        <lane id="1260003#0_0" index="0" allow="pedestrian" speed="8.33" length="10.17" width="2.00" shape="125.33,140.19 121.32,139.14 115.50,137.60"/>
        <lane id="1260003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.17" shape="125.99,137.67 121.98,136.63 116.16,135.09"/>
    </edge>
    <edge id="1260003#1" from="1260021" to="1260022" name="Via roundabout 02 4" priority="3" type="highway.residential">
        <lane id="1260003#1_0" index="0" allow="pedestrian" speed="8.33" length="75.30" width="2.00" shape="111.64,136.58 38.81,117.46"/>
        <lane id="1260003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.30" shape="112.30,134.07 39.47,114.95"/>
    </edge>
    <edge id="1260003#2" from="1260022" to="1260023" name="Via roundabout 02 4" priority="3" type="highway.residential">
        <lane id="1260003#2_0" index="0" allow="pedestrian" speed="8.33" length="37.23" width="2.00" shape="34.94,116.44 -1.07,106.97"/>
        <lane id="1260003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="37.23" shape="35.60,113.93 -0.41,104.46"/>
    </edge>
    <edge id="1260004#0" from="1260010" to="1260025" name="Via roundabout 02 5" priority="3" type="highway.residential" shape="141.50,127.77 142.32,121.83 143.41,113.91">
        <lane id="1260004#0_0" index="0" allow="pedestrian" speed="8.33" length="10.12" width="2.00" shape="137.59,125.35 138.16,121.26 138.98,115.32"/>
        <lane id="1260004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.12" shape="140.17,125.70 140.73,121.61 141.55,115.67"/>
    </edge>
    <edge id="1260004#1" from="1260025" to="1260026" name="Via roundabout 02 5" priority="3" type="highway.residential">
        <lane id="1260004#1_0" index="0" allow="pedestrian" speed="8.33" length="34.94" width="2.00" shape="139.52,111.35 144.31,76.75"/>
        <lane id="1260004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="34.94" shape="142.10,111.71 146.88,77.10"/>
    </edge>
    <edge id="1260004#2" from="1260026" to="1260027" name="Via roundabout 02 5" priority="3" type="highway.residential">
        <lane id="1260004#2_0" index="0" allow="pedestrian" speed="8.33" length="74.06" width="2.00" shape="144.85,72.78 154.99,-0.57"/>
        <lane id="1260004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="74.06" shape="147.43,73.14 157.57,-0.22"/>
    </edge>

    <junction id="1260000" type="priority" x="151.89" y="139.85" incLanes="-1260001#0_0 -1260001#0_1 1260000#3_0 :1260000_w1_0" intLanes=":1260000_0_0 :1260000_1_0 :1260000_2_0 :1260000_c0_0" shape="153.67,145.08 153.84,134.68 153.03,134.48 152.72,134.25 152.44,133.96 151.86,133.26 148.40,134.15 149.77,136.06 150.58,137.95 150.83,139.83 150.52,141.71 149.65,143.58 148.23,145.43 151.65,146.43 152.25,145.75 152.54,145.47 152.85,145.26 153.22,145.12">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1260003" type="priority" x="141.12" y="151.59" incLanes="-1260002#0_0 -1260002#0_1 1260000#0_0 :1260003_w1_0" intLanes=":1260003_0_0 :1260003_1_0 :1260003_2_0 :1260003_c0_0" shape="136.15,154.00 146.49,152.90 146.59,152.07 146.78,151.74 147.03,151.44 147.66,150.78 146.37,147.46 144.63,149.03 142.85,150.06 141.00,150.53 139.10,150.45 137.14,149.82 135.13,148.64 134.55,152.17 135.31,152.68 135.62,152.93 135.87,153.21 136.05,153.56">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1260007" type="priority" x="128.22" y="136.60" incLanes="-1260003#0_0 -1260003#0_1 1260000#1_0 :1260007_w1_0" intLanes=":1260007_0_0 :1260007_1_0 :1260007_2_0 :1260007_c0_0" shape="133.11,132.06 130.02,130.27 129.27,130.78 128.92,130.98 128.55,131.11 128.16,131.16 127.71,131.09 125.08,141.16 125.82,141.55 126.06,141.84 126.26,142.18 126.66,143.00 130.23,142.97 129.36,140.80 129.03,138.76 129.24,136.87 129.99,135.13 131.28,133.52">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1260010" type="priority" x="141.50" y="127.77" incLanes="-1260004#0_0 -1260004#0_1 1260000#2_0 :1260010_w1_0" intLanes=":1260010_0_0 :1260010_1_0 :1260010_2_0 :1260010_c0_0" shape="146.61,132.07 148.01,128.79 147.40,128.12 147.16,127.80 146.99,127.46 146.90,127.08 146.91,126.63 136.60,125.21 136.30,125.99 136.04,126.27 135.72,126.51 134.96,127.00 135.42,130.53 137.47,129.42 139.45,128.85 141.36,128.84 143.18,129.37 144.93,130.45">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1260014" type="priority" x="165.94" y="140.08" incLanes="-1260001#1_0 -1260001#1_1 1260001#0_0 1260001#0_1 :1260014_w1_0 :1260014_w0_0" intLanes=":1260014_0_0 :1260014_1_0 :1260014_c0_0 :1260014_c1_0" shape="167.86,145.31 168.02,134.91 164.02,134.85 163.86,145.25">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1260015" type="dead_end" x="280.27" y="141.92" incLanes="1260001#1_0 1260001#1_1" intLanes="" shape="280.27,141.92 280.35,136.72 280.27,141.92"/>
    <junction id="1260017" type="priority" x="142.58" y="165.51" incLanes="-1260002#1_0 -1260002#1_1 1260002#0_0 1260002#0_1 :1260017_w1_0 :1260017_w0_0" intLanes=":1260017_0_0 :1260017_1_0 :1260017_c0_0 :1260017_c1_0" shape="137.62,168.04 147.96,166.95 147.54,162.98 137.20,164.06">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1260018" type="priority" x="146.80" y="205.48" incLanes="-1260002#2_0 -1260002#2_1 1260002#1_0 1260002#1_1 :1260018_w1_0 :1260018_w0_0" intLanes=":1260018_0_0 :1260018_1_0 :1260018_c0_0 :1260018_c1_0" shape="141.84,208.01 152.18,206.92 151.76,202.95 141.42,204.04">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1260019" type="dead_end" x="154.65" y="279.88" incLanes="1260002#2_0 1260002#2_1" intLanes="" shape="154.65,279.88 159.82,279.33 154.65,279.88"/>
    <junction id="1260021" type="priority" x="114.64" y="133.03" incLanes="1260003#0_0 1260003#0_1 -1260003#1_0 -1260003#1_1 :1260021_w1_0 :1260021_w0_0" intLanes=":1260021_0_0 :1260021_1_0 :1260021_c0_0 :1260021_c1_0" shape="115.24,138.57 117.90,128.51 114.03,127.49 111.39,137.55">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1260022" type="priority" x="37.94" y="112.89" incLanes="1260003#1_0 1260003#1_1 -1260003#2_0 -1260003#2_1 :1260022_w1_0 :1260022_w0_0" intLanes=":1260022_0_0 :1260022_1_0 :1260022_c0_0 :1260022_c1_0" shape="38.55,118.43 41.20,108.37 37.33,107.35 34.68,117.41">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1260023" type="dead_end" x="0.00" y="102.91" incLanes="1260003#2_0 1260003#2_1" intLanes="" shape="0.00,102.91 -1.32,107.94 0.00,102.91"/>
    <junction id="1260025" type="priority" x="143.41" y="113.91" incLanes="-1260004#1_0 -1260004#1_1 1260004#0_0 1260004#0_1 :1260025_w1_0 :1260025_w0_0" intLanes=":1260025_0_0 :1260025_1_0 :1260025_c0_0 :1260025_c1_0" shape="148.83,112.64 138.53,111.22 137.99,115.18 148.29,116.60">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1260026" type="priority" x="148.74" y="75.34" incLanes="-1260004#2_0 -1260004#2_1 1260004#1_0 1260004#1_1 :1260026_w1_0 :1260026_w0_0" intLanes=":1260026_0_0 :1260026_1_0 :1260026_c0_0 :1260026_c1_0" shape="154.16,74.07 143.86,72.65 143.32,76.61 153.62,78.03">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1260027" type="dead_end" x="159.15" y="0.00" incLanes="1260004#2_0 1260004#2_1" intLanes="" shape="159.15,-0.00 154.00,-0.71 159.15,-0.00"/>

    <connection from="-1260001#0" to="1260000#0" fromLane="1" toLane="0" via=":1260000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1260001#1" to="-1260001#0" fromLane="1" toLane="1" via=":1260014_0_0" dir="s" state="M"/>
    <connection from="-1260002#0" to="1260000#1" fromLane="1" toLane="0" via=":1260003_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1260002#1" to="-1260002#0" fromLane="1" toLane="1" via=":1260017_0_0" dir="s" state="M"/>
    <connection from="-1260002#2" to="-1260002#1" fromLane="1" toLane="1" via=":1260018_0_0" dir="s" state="M"/>
    <connection from="-1260003#0" to="1260000#2" fromLane="1" toLane="0" via=":1260007_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1260003#1" to="-1260003#0" fromLane="1" toLane="1" via=":1260021_1_0" dir="s" state="M"/>
    <connection from="-1260003#2" to="-1260003#1" fromLane="1" toLane="1" via=":1260022_1_0" dir="s" state="M"/>
    <connection from="-1260004#0" to="1260000#3" fromLane="1" toLane="0" via=":1260010_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1260004#1" to="-1260004#0" fromLane="1" toLane="1" via=":1260025_0_0" dir="s" state="M"/>
    <connection from="-1260004#2" to="-1260004#1" fromLane="1" toLane="1" via=":1260026_0_0" dir="s" state="M"/>
    <connection from="1260000#0" to="1260002#0" fromLane="0" toLane="1" via=":1260003_1_0" dir="r" state="m"/>
    <connection from="1260000#0" to="1260000#1" fromLane="0" toLane="0" via=":1260003_2_0" dir="s" state="M"/>
    <connection from="1260000#1" to="1260003#0" fromLane="0" toLane="1" via=":1260007_1_0" dir="r" state="m"/>
    <connection from="1260000#1" to="1260000#2" fromLane="0" toLane="0" via=":1260007_2_0" dir="s" state="M"/>
    <connection from="1260000#2" to="1260004#0" fromLane="0" toLane="1" via=":1260010_1_0" dir="r" state="m"/>
    <connection from="1260000#2" to="1260000#3" fromLane="0" toLane="0" via=":1260010_2_0" dir="s" state="M"/>
    <connection from="1260000#3" to="1260001#0" fromLane="0" toLane="1" via=":1260000_1_0" dir="r" state="m"/>
    <connection from="1260000#3" to="1260000#0" fromLane="0" toLane="0" via=":1260000_2_0" dir="s" state="M"/>
    <connection from="1260001#0" to="1260001#1" fromLane="1" toLane="1" via=":1260014_1_0" dir="s" state="M"/>
    <connection from="1260002#0" to="1260002#1" fromLane="1" toLane="1" via=":1260017_1_0" dir="s" state="M"/>
    <connection from="1260002#1" to="1260002#2" fromLane="1" toLane="1" via=":1260018_1_0" dir="s" state="M"/>
    <connection from="1260003#0" to="1260003#1" fromLane="1" toLane="1" via=":1260021_0_0" dir="s" state="M"/>
    <connection from="1260003#1" to="1260003#2" fromLane="1" toLane="1" via=":1260022_0_0" dir="s" state="M"/>
    <connection from="1260004#0" to="1260004#1" fromLane="1" toLane="1" via=":1260025_1_0" dir="s" state="M"/>
    <connection from="1260004#1" to="1260004#2" fromLane="1" toLane="1" via=":1260026_1_0" dir="s" state="M"/>

    <connection from=":1260000_0" to="1260000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1260000_1" to="1260001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1260000_2" to="1260000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260003_0" to="1260000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1260003_1" to="1260002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1260003_2" to="1260000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260007_0" to="1260000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1260007_1" to="1260003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1260007_2" to="1260000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260010_0" to="1260000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1260010_1" to="1260004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1260010_2" to="1260000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260014_0" to="-1260001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260014_1" to="1260001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260017_0" to="-1260002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260017_1" to="1260002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260018_0" to="-1260002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260018_1" to="1260002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260021_0" to="1260003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260021_1" to="-1260003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260022_0" to="1260003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260022_1" to="-1260003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260025_0" to="-1260004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260025_1" to="1260004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260026_0" to="-1260004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1260026_1" to="1260004#2" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1260000_c0" to=":1260000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260001#0" to=":1260000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260000_w1" to=":1260000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260000_w1" to="1260001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260003_c0" to=":1260003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260002#0" to=":1260003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260003_w1" to=":1260003_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260003_w1" to="1260002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260007_c0" to=":1260007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260003#0" to=":1260007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260007_w1" to=":1260007_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260007_w1" to="1260003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260010_c0" to=":1260010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260004#0" to=":1260010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260010_w1" to=":1260010_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260010_w1" to="1260004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260014_c0" to=":1260014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260014_c1" to=":1260014_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260014_w0" to=":1260014_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260014_w0" to="-1260001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260001#1" to=":1260014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260014_w1" to=":1260014_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260014_w1" to="1260001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260001#0" to=":1260014_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260015_w0" to="-1260001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260001#1" to=":1260015_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260017_c0" to=":1260017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260017_c1" to=":1260017_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260017_w0" to=":1260017_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260017_w0" to="-1260002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260002#1" to=":1260017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260017_w1" to=":1260017_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260017_w1" to="1260002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260002#0" to=":1260017_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260018_c0" to=":1260018_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260018_c1" to=":1260018_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260018_w0" to=":1260018_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260018_w0" to="-1260002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260002#2" to=":1260018_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260018_w1" to=":1260018_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260018_w1" to="1260002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260002#1" to=":1260018_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260019_w0" to="-1260002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260002#2" to=":1260019_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260021_c0" to=":1260021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260021_c1" to=":1260021_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260021_w0" to=":1260021_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260021_w0" to="1260003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260003#0" to=":1260021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260021_w1" to=":1260021_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260021_w1" to="-1260003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260003#1" to=":1260021_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260022_c0" to=":1260022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260022_c1" to=":1260022_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260022_w0" to=":1260022_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260022_w0" to="1260003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260003#1" to=":1260022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260022_w1" to=":1260022_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260022_w1" to="-1260003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260003#2" to=":1260022_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260023_w0" to="-1260003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260003#2" to=":1260023_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260025_c0" to=":1260025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260025_c1" to=":1260025_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260025_w0" to=":1260025_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260025_w0" to="-1260004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260004#1" to=":1260025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260025_w1" to=":1260025_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260025_w1" to="1260004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260004#0" to=":1260025_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260026_c0" to=":1260026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260026_c1" to=":1260026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260026_w0" to=":1260026_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260026_w0" to="-1260004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1260004#2" to=":1260026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260026_w1" to=":1260026_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1260026_w1" to="1260004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260004#1" to=":1260026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1260027_w0" to="-1260004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1260004#2" to=":1260027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1260000 1260003 1260007 1260010" edges="1260000#0 1260000#1 1260000#2 1260000#3"/>

</net>
