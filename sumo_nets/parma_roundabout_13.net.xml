<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_13, osm/parma.osm cropped to bbox 10.3207340,44.7955330,10.3245380,44.7982330, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604471.76,-4961098.72" convBoundary="0.00,0.00,280.34,278.89" origBoundary="10.320861,44.795623,10.324411,44.798143" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1370000_0" function="internal">
        <lane id=":1370000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.25" length="5.95" shape="155.97,141.06 155.05,141.66 153.97,143.04 152.96,144.57 152.26,145.62"/>
    </edge>
    <edge id=":1370000_1" function="internal">
        <lane id=":1370000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.26" length="5.94" shape="152.48,133.18 153.13,134.26 154.09,135.82 155.13,137.24 156.02,137.86"/>
    </edge>
    <edge id=":1370000_2" function="internal">
        <lane id=":1370000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.84" length="13.42" shape="152.48,133.18 154.13,136.31 154.64,139.43 154.02,142.53 152.26,145.62"/>
    </edge>
    <edge id=":1370000_c0" function="crossing" crossingEdges="1370001#0 -1370001#0">
        <lane id=":1370000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.05,136.23 153.94,142.63" outlineShape="156.05,136.26 155.94,142.66 155.94,142.76 155.94,142.66 155.46,142.89 155.01,143.50 154.59,144.32 154.21,145.21 154.07,145.53 151.94,142.60 152.05,136.20 154.28,133.33 154.40,133.66 154.76,134.56 155.15,135.40 155.58,136.02"/>
    </edge>
    <edge id=":1370000_w0" function="walkingarea">
        <lane id=":1370000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="155.91,144.66 155.94,142.66 155.46,142.89 155.01,143.50 154.59,144.32 154.21,145.21 153.86,146.02"/>
    </edge>
    <edge id=":1370000_w1" function="walkingarea">
        <lane id=":1370000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="156.05,136.26 156.08,134.26 154.08,132.84 154.40,133.66 154.76,134.56 155.15,135.40 155.58,136.02"/>
    </edge>
    <edge id=":1370004_0" function="internal">
        <lane id=":1370004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.25" length="5.95" shape="144.60,152.27 143.46,152.81 141.80,153.61 140.28,154.49 139.57,155.32"/>
    </edge>
    <edge id=":1370004_1" function="internal">
        <lane id=":1370004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.87" length="13.42" shape="144.60,152.27 141.31,153.58 138.15,153.76 135.13,152.83 132.24,150.77"/>
    </edge>
    <edge id=":1370004_2" function="internal">
        <lane id=":1370004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.23" length="5.95" shape="136.39,154.93 135.90,153.96 134.64,152.73 133.21,151.57 132.24,150.77"/>
    </edge>
    <edge id=":1370004_c0" function="crossing" crossingEdges="1370002#0 -1370002#0">
        <lane id=":1370004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="141.40,153.53 135.05,152.75" outlineShape="141.16,155.51 134.81,154.73 134.71,154.72 134.81,154.73 134.63,154.23 134.08,153.72 133.30,153.22 132.45,152.75 132.15,152.58 135.29,150.76 141.65,151.54 144.26,154.05 143.92,154.14 142.99,154.40 142.11,154.70 141.45,155.07"/>
    </edge>
    <edge id=":1370004_w0" function="walkingarea">
        <lane id=":1370004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="132.82,154.49 134.81,154.73 134.63,154.23 134.08,153.72 133.30,153.22 132.45,152.75 131.68,152.32"/>
    </edge>
    <edge id=":1370004_w1" function="walkingarea">
        <lane id=":1370004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="141.16,155.51 143.14,155.76 144.77,153.91 143.92,154.14 142.99,154.40 142.11,154.70 141.45,155.07"/>
    </edge>
    <edge id=":1370008_0" function="internal">
        <lane id=":1370008_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.26" length="5.95" shape="124.62,134.06 125.64,133.67 126.98,132.54 128.29,131.25 129.18,130.36"/>
    </edge>
    <edge id=":1370008_1" function="internal">
        <lane id=":1370008_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.24" length="5.95" shape="126.41,142.49 125.99,141.31 125.37,139.57 124.65,137.97 123.90,137.18"/>
    </edge>
    <edge id=":1370008_2" function="internal">
        <lane id=":1370008_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.85" length="13.42" shape="126.41,142.49 125.45,139.07 125.59,135.91 126.83,133.00 129.18,130.36"/>
    </edge>
    <edge id=":1370008_c0" function="crossing" crossingEdges="1370003#0 -1370003#0">
        <lane id=":1370008_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="125.50,139.18 126.92,132.94" outlineShape="123.55,138.74 124.97,132.50 125.00,132.40 124.97,132.50 125.49,132.37 126.06,131.87 126.64,131.15 127.20,130.36 127.40,130.07 128.87,133.39 127.45,139.63 124.68,141.97 124.62,141.62 124.46,140.67 124.25,139.77 123.96,139.07"/>
    </edge>
    <edge id=":1370008_w0" function="walkingarea">
        <lane id=":1370008_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="125.42,130.55 124.97,132.50 125.49,132.37 126.06,131.87 126.64,131.15 127.20,130.36 127.71,129.64"/>
    </edge>
    <edge id=":1370008_w1" function="walkingarea">
        <lane id=":1370008_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="123.55,138.74 123.10,140.69 124.76,142.49 124.62,141.62 124.46,140.67 124.25,139.77 123.96,139.07"/>
    </edge>
    <edge id=":1370012_0" function="internal">
        <lane id=":1370012_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.22" length="5.94" shape="146.65,124.56 146.94,125.61 147.92,127.07 149.07,128.50 149.86,129.48"/>
    </edge>
    <edge id=":1370012_1" function="internal">
        <lane id=":1370012_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.24" length="5.95" shape="138.07,125.45 139.30,125.16 141.09,124.73 142.76,124.18 143.63,123.52"/>
    </edge>
    <edge id=":1370012_2" function="internal">
        <lane id=":1370012_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.88" length="13.41" shape="138.07,125.45 141.56,124.86 144.69,125.33 147.46,126.87 149.86,129.48"/>
    </edge>
    <edge id=":1370012_c0" function="crossing" crossingEdges="1370004#0 -1370004#0">
        <lane id=":1370012_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="141.46,124.89 147.52,126.97" outlineShape="142.11,123.00 148.17,125.08 148.26,125.11 148.17,125.08 148.24,125.61 148.67,126.22 149.33,126.86 150.06,127.50 150.32,127.73 146.87,128.86 140.81,126.78 138.78,123.78 139.13,123.76 140.10,123.70 141.01,123.59 141.73,123.37"/>
    </edge>
    <edge id=":1370012_w0" function="walkingarea">
        <lane id=":1370012_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="150.06,125.73 148.17,125.08 148.24,125.61 148.67,126.22 149.33,126.86 150.06,127.50 150.72,128.08"/>
    </edge>
    <edge id=":1370012_w1" function="walkingarea">
        <lane id=":1370012_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="142.11,123.00 140.22,122.35 138.25,123.81 139.13,123.76 140.10,123.70 141.01,123.59 141.73,123.37"/>
    </edge>
    <edge id=":1370016_0" function="internal">
        <lane id=":1370016_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="169.98,141.29 165.98,141.23"/>
    </edge>
    <edge id=":1370016_1" function="internal">
        <lane id=":1370016_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="166.04,138.03 170.04,138.09"/>
    </edge>
    <edge id=":1370016_c0" function="crossing" crossingEdges="1370001#1 -1370001#1">
        <lane id=":1370016_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="168.06,136.46 167.96,142.86" outlineShape="170.06,136.49 169.96,142.89 165.93,144.83 169.93,144.89 169.96,142.89 165.96,142.83 169.96,142.89 165.96,142.83 166.06,136.43 170.06,136.49 170.09,134.49 166.09,134.43"/>
    </edge>
    <edge id=":1370016_c1" function="crossing" crossingEdges="-1370001#0 1370001#0">
        <lane id=":1370016_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="167.96,142.86 168.06,136.46" outlineShape="165.96,142.83 166.06,136.43 170.06,136.49 170.09,134.49 166.09,134.43 166.06,136.33 170.06,136.49 169.96,142.89 165.96,142.83 165.93,144.83 169.93,144.89 169.96,142.89"/>
    </edge>
    <edge id=":1370016_w0" function="walkingarea">
        <lane id=":1370016_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="169.96,142.89 165.96,142.83 165.93,144.83 169.93,144.89 169.96,142.89 165.96,142.83"/>
    </edge>
    <edge id=":1370016_w1" function="walkingarea">
        <lane id=":1370016_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="166.06,136.43 170.06,136.49 170.09,134.49 166.09,134.43 166.06,136.43 170.06,136.49"/>
    </edge>
    <edge id=":1370017_0" function="internal">
        <lane id=":1370017_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="219.70,142.10 215.70,142.04"/>
    </edge>
    <edge id=":1370017_1" function="internal">
        <lane id=":1370017_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="215.76,138.84 219.76,138.90"/>
    </edge>
    <edge id=":1370017_c0" function="crossing" crossingEdges="1370001#2 -1370001#2">
        <lane id=":1370017_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="217.78,137.27 217.68,143.67" outlineShape="219.78,137.20 219.68,143.70 215.68,143.64 219.68,143.70 215.68,143.64 215.78,137.24 219.78,137.30 219.81,135.30 215.81,135.24"/>
    </edge>
    <edge id=":1370017_c1" function="crossing" crossingEdges="-1370001#1 1370001#1">
        <lane id=":1370017_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="217.68,143.67 217.78,137.27" outlineShape="215.68,143.64 215.78,137.24 219.81,135.30 215.81,135.24 215.78,137.24 219.78,137.30 219.68,143.70 219.65,145.70 219.68,143.70"/>
    </edge>
    <edge id=":1370017_w0" function="walkingarea">
        <lane id=":1370017_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="219.68,143.70 215.68,143.64 215.65,145.64 219.65,145.70 219.68,143.70 215.68,143.64"/>
    </edge>
    <edge id=":1370017_w1" function="walkingarea">
        <lane id=":1370017_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="215.78,137.24 219.78,137.30 219.81,135.30 215.81,135.24 215.78,137.24 219.78,137.30"/>
    </edge>
    <edge id=":1370018_w0" function="walkingarea">
        <lane id=":1370018_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="280.29,144.69 280.26,146.69 280.42,136.29 280.39,138.29"/>
    </edge>
    <edge id=":1370020_0" function="internal">
        <lane id=":1370020_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="138.37,165.19 137.89,169.16"/>
    </edge>
    <edge id=":1370020_1" function="internal">
        <lane id=":1370020_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="134.71,168.77 135.19,164.80"/>
    </edge>
    <edge id=":1370020_c0" function="crossing" crossingEdges="-1370002#0 1370002#0">
        <lane id=":1370020_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="133.36,166.60 139.72,167.36" outlineShape="133.60,164.61 139.96,165.38 139.47,169.35 141.46,169.60 141.94,165.62 140.06,165.39 139.47,169.35 133.12,168.58 133.60,164.61 131.62,164.37 131.14,168.34 133.12,168.58"/>
    </edge>
    <edge id=":1370020_c1" function="crossing" crossingEdges="1370002#1 -1370002#1">
        <lane id=":1370020_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="139.72,167.37 133.36,166.59" outlineShape="139.47,169.35 133.12,168.58 131.62,164.37 131.14,168.34 133.12,168.58 133.61,164.61 133.12,168.58 133.61,164.61 139.96,165.38 139.57,169.37 141.46,169.60 141.94,165.62"/>
    </edge>
    <edge id=":1370020_w0" function="walkingarea">
        <lane id=":1370020_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="139.96,165.38 139.47,169.35 141.46,169.60 141.94,165.62 139.96,165.38 139.48,169.35"/>
    </edge>
    <edge id=":1370020_w1" function="walkingarea">
        <lane id=":1370020_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="133.12,168.58 133.60,164.61 131.62,164.37 131.14,168.34 133.12,168.58 133.61,164.61"/>
    </edge>
    <edge id=":1370021_0" function="internal">
        <lane id=":1370021_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="133.06,208.69 132.58,212.66"/>
    </edge>
    <edge id=":1370021_1" function="internal">
        <lane id=":1370021_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="129.40,212.27 129.88,208.30"/>
    </edge>
    <edge id=":1370021_c0" function="crossing" crossingEdges="-1370002#1 1370002#1">
        <lane id=":1370021_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="128.05,210.09 134.41,210.87" outlineShape="128.30,208.11 134.65,208.88 136.15,213.09 136.63,209.12 134.65,208.88 134.16,212.85 134.65,208.88 134.16,212.85 127.81,212.08 128.20,208.09 126.31,207.86 125.83,211.84"/>
    </edge>
    <edge id=":1370021_c1" function="crossing" crossingEdges="1370002#2 -1370002#2">
        <lane id=":1370021_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="134.41,210.87 128.05,210.09" outlineShape="134.16,212.85 127.81,212.08 128.30,208.11 126.31,207.86 125.83,211.84 127.81,212.08 128.30,208.11 134.65,208.88 134.16,212.85 136.15,213.09 136.63,209.12 134.65,208.88"/>
    </edge>
    <edge id=":1370021_w0" function="walkingarea">
        <lane id=":1370021_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="134.65,208.88 134.16,212.85 136.15,213.09 136.63,209.12 134.65,208.88 134.16,212.85"/>
    </edge>
    <edge id=":1370021_w1" function="walkingarea">
        <lane id=":1370021_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="127.81,212.08 128.30,208.11 126.31,207.86 125.83,211.84 127.81,212.08 128.30,208.11"/>
    </edge>
    <edge id=":1370022_w0" function="walkingarea">
        <lane id=":1370022_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="119.71,278.50 117.73,278.26 128.05,279.52 126.07,279.28"/>
    </edge>
    <edge id=":1370024_0" function="internal">
        <lane id=":1370024_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="114.14,134.94 110.24,134.04"/>
    </edge>
    <edge id=":1370024_1" function="internal">
        <lane id=":1370024_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="110.96,130.92 114.86,131.82"/>
    </edge>
    <edge id=":1370024_c0" function="crossing" crossingEdges="-1370003#0 1370003#0">
        <lane id=":1370024_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="113.27,129.81 111.83,136.05" outlineShape="115.22,130.26 113.78,136.49 109.86,135.70 109.44,137.55 113.33,138.45 113.78,136.50 109.88,135.60 113.79,136.50 109.88,135.60 111.32,129.37"/>
    </edge>
    <edge id=":1370024_c1" function="crossing" crossingEdges="1370003#1 -1370003#1">
        <lane id=":1370024_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="111.84,136.05 113.26,129.81" outlineShape="109.89,135.60 111.34,129.27 115.21,130.26 115.66,128.31 111.76,127.41 111.31,129.36 115.21,130.26 113.79,136.50 109.89,135.60 109.44,137.55 113.33,138.45 113.78,136.50"/>
    </edge>
    <edge id=":1370024_w0" function="walkingarea">
        <lane id=":1370024_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="113.79,136.50 109.89,135.60 109.44,137.55 113.33,138.45 113.78,136.50 109.88,135.60"/>
    </edge>
    <edge id=":1370024_w1" function="walkingarea">
        <lane id=":1370024_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="111.32,129.36 115.22,130.26 115.66,128.31 111.76,127.41 111.31,129.36 115.21,130.26"/>
    </edge>
    <edge id=":1370025_0" function="internal">
        <lane id=":1370025_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="32.42,116.24 28.52,115.34"/>
    </edge>
    <edge id=":1370025_1" function="internal">
        <lane id=":1370025_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="29.24,112.22 33.14,113.12"/>
    </edge>
    <edge id=":1370025_c0" function="crossing" crossingEdges="-1370003#1 1370003#1">
        <lane id=":1370025_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="31.54,111.11 30.12,117.35" outlineShape="33.49,111.56 32.04,117.89 28.17,116.90 27.72,118.85 31.62,119.75 32.07,117.80 28.17,116.90 29.59,110.66 33.49,111.56 33.94,109.61 30.04,108.71 29.59,110.66"/>
    </edge>
    <edge id=":1370025_c1" function="crossing" crossingEdges="1370003#2 -1370003#2">
        <lane id=":1370025_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="30.12,117.35 31.54,111.11" outlineShape="28.14,117.00 29.59,110.66 33.49,111.56 29.59,110.66 33.49,111.56 32.07,117.80"/>
    </edge>
    <edge id=":1370025_w0" function="walkingarea">
        <lane id=":1370025_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="32.07,117.80 28.17,116.90 27.72,118.85 31.62,119.75 32.07,117.80 28.17,116.90"/>
    </edge>
    <edge id=":1370025_w1" function="walkingarea">
        <lane id=":1370025_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="29.59,110.66 33.49,111.56 33.94,109.61 30.04,108.71 29.59,110.66 33.49,111.56"/>
    </edge>
    <edge id=":1370026_w0" function="walkingarea">
        <lane id=":1370026_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="0.71,104.05 1.16,102.10 -1.16,112.24 -0.71,110.29"/>
    </edge>
    <edge id=":1370028_0" function="internal">
        <lane id=":1370028_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="151.19,111.36 149.89,115.14"/>
    </edge>
    <edge id=":1370028_1" function="internal">
        <lane id=":1370028_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="146.87,114.10 148.17,110.32"/>
    </edge>
    <edge id=":1370028_c0" function="crossing" crossingEdges="1370004#1 -1370004#1">
        <lane id=":1370028_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.00,111.69 152.06,113.77" outlineShape="146.66,109.80 152.71,111.88 151.40,115.66 153.30,116.31 154.60,112.53 152.71,111.88 151.40,115.66 145.35,113.58 146.66,109.80 144.76,109.15 143.46,112.93 145.35,113.58"/>
    </edge>
    <edge id=":1370028_c1" function="crossing" crossingEdges="-1370004#0 1370004#0">
        <lane id=":1370028_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="152.06,113.77 146.00,111.69" outlineShape="151.40,115.66 145.35,113.58 146.66,109.80 145.35,113.58 146.66,109.80 152.71,111.88"/>
    </edge>
    <edge id=":1370028_w0" function="walkingarea">
        <lane id=":1370028_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="152.71,111.88 151.40,115.66 153.30,116.31 154.60,112.53 152.71,111.88 151.40,115.66"/>
    </edge>
    <edge id=":1370028_w1" function="walkingarea">
        <lane id=":1370028_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="145.35,113.58 146.66,109.80 144.76,109.15 143.46,112.93 145.35,113.58 146.66,109.80"/>
    </edge>
    <edge id=":1370029_0" function="internal">
        <lane id=":1370029_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="176.21,38.67 174.91,42.45"/>
    </edge>
    <edge id=":1370029_1" function="internal">
        <lane id=":1370029_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="171.89,41.41 173.19,37.63"/>
    </edge>
    <edge id=":1370029_c0" function="crossing" crossingEdges="1370004#2 -1370004#2">
        <lane id=":1370029_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="171.02,39.00 177.08,41.08" outlineShape="171.67,37.11 177.82,39.22 176.43,42.97 178.32,43.62 179.62,39.84 177.73,39.19 176.43,42.97 170.37,40.89 171.67,37.11 169.78,36.46 168.48,40.24 170.37,40.89"/>
    </edge>
    <edge id=":1370029_c1" function="crossing" crossingEdges="-1370004#1 1370004#1">
        <lane id=":1370029_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="177.08,41.08 171.02,39.00" outlineShape="176.42,42.97 170.37,40.89 169.78,36.46 168.48,40.24 170.37,40.89 171.68,37.11 170.37,40.89 171.68,37.11 177.73,39.19 176.42,42.97 178.32,43.62 179.62,39.84"/>
    </edge>
    <edge id=":1370029_w0" function="walkingarea">
        <lane id=":1370029_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="177.73,39.19 176.42,42.97 178.32,43.62 179.62,39.84 177.73,39.19 176.43,42.97"/>
    </edge>
    <edge id=":1370029_w1" function="walkingarea">
        <lane id=":1370029_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="170.37,40.89 171.67,37.11 169.78,36.46 168.48,40.24 170.37,40.89 171.68,37.11"/>
    </edge>
    <edge id=":1370030_w0" function="walkingarea">
        <lane id=":1370030_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="190.85,1.04 192.74,1.69 182.90,-1.69 184.79,-1.04"/>
    </edge>

    <edge id="-1370001#0" from="1370016" to="1370000" name="Via roundabout 13 2" priority="3" type="highway.residential" shape="168.01,139.66 159.98,139.53 153.97,139.43">
        <lane id="-1370001#0_0" index="0" allow="pedestrian" speed="8.33" length="10.02" width="2.00" shape="165.94,143.83 159.91,143.73 155.93,143.66"/>
        <lane id="-1370001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.02" shape="165.98,141.23 159.95,141.13 155.97,141.06"/>
    </edge>
    <edge id="-1370001#1" from="1370017" to="1370016" name="Via roundabout 13 2" priority="3" type="highway.residential">
        <lane id="-1370001#1_0" index="0" allow="pedestrian" speed="8.33" length="45.73" width="2.00" shape="215.66,144.64 169.94,143.89"/>
        <lane id="-1370001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="45.73" shape="215.70,142.04 169.98,141.29"/>
    </edge>
    <edge id="-1370001#2" from="1370018" to="1370017" name="Via roundabout 13 2" priority="3" type="highway.residential">
        <lane id="-1370001#2_0" index="0" allow="pedestrian" speed="8.33" length="60.62" width="2.00" shape="280.27,145.69 219.66,144.70"/>
        <lane id="-1370001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="60.62" shape="280.31,143.09 219.70,142.10"/>
    </edge>
    <edge id="-1370002#0" from="1370020" to="1370004" name="Via roundabout 13 3" priority="3" type="highway.residential" shape="136.54,166.98 137.50,159.05 138.23,153.10">
        <lane id="-1370002#0_0" index="0" allow="pedestrian" speed="8.33" length="9.95" width="2.00" shape="132.61,164.49 133.33,158.54 133.81,154.61"/>
        <lane id="-1370002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.95" shape="135.19,164.80 135.91,158.86 136.39,154.93"/>
    </edge>
    <edge id="-1370002#1" from="1370021" to="1370020" name="Via roundabout 13 3" priority="3" type="highway.residential">
        <lane id="-1370002#1_0" index="0" allow="pedestrian" speed="8.33" length="39.82" width="2.00" shape="127.30,207.99 132.13,168.46"/>
        <lane id="-1370002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="39.82" shape="129.88,208.30 134.71,168.77"/>
    </edge>
    <edge id="-1370002#2" from="1370022" to="1370021" name="Via roundabout 13 3" priority="3" type="highway.residential">
        <lane id="-1370002#2_0" index="0" allow="pedestrian" speed="8.33" length="66.92" width="2.00" shape="118.72,278.38 126.82,211.96"/>
        <lane id="-1370002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="66.92" shape="121.30,278.70 129.40,212.27"/>
    </edge>
    <edge id="-1370003#0" from="1370024" to="1370008" name="Via roundabout 13 4" priority="3" type="highway.residential" shape="112.55,132.93 120.38,134.73 126.24,136.07">
        <lane id="-1370003#0_0" index="0" allow="pedestrian" speed="8.33" length="10.01" width="2.00" shape="115.44,129.28 121.32,130.64 125.20,131.52"/>
        <lane id="-1370003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.01" shape="114.86,131.82 120.74,133.17 124.62,134.06"/>
    </edge>
    <edge id="-1370003#1" from="1370025" to="1370024" name="Via roundabout 13 4" priority="3" type="highway.residential">
        <lane id="-1370003#1_0" index="0" allow="pedestrian" speed="8.33" length="79.83" width="2.00" shape="33.72,110.58 111.54,128.39"/>
        <lane id="-1370003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.83" shape="33.14,113.12 110.96,130.92"/>
    </edge>
    <edge id="-1370003#2" from="1370026" to="1370025" name="Via roundabout 13 4" priority="3" type="highway.residential">
        <lane id="-1370003#2_0" index="0" allow="pedestrian" speed="8.33" length="29.63" width="2.00" shape="0.94,103.08 29.82,109.69"/>
        <lane id="-1370003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="29.63" shape="0.36,105.61 29.24,112.22"/>
    </edge>
    <edge id="-1370004#0" from="1370028" to="1370012" name="Via roundabout 13 5" priority="3" type="highway.residential" shape="149.03,112.73 146.43,120.28 144.48,125.96">
        <lane id="-1370004#0_0" index="0" allow="pedestrian" speed="8.33" length="9.95" width="2.00" shape="152.35,115.99 150.40,121.65 149.11,125.40"/>
        <lane id="-1370004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.95" shape="149.89,115.14 147.94,120.80 146.65,124.56"/>
    </edge>
    <edge id="-1370004#1" from="1370029" to="1370028" name="Via roundabout 13 5" priority="3" type="highway.residential">
        <lane id="-1370004#1_0" index="0" allow="pedestrian" speed="8.33" length="72.88" width="2.00" shape="177.37,43.30 153.65,112.21"/>
        <lane id="-1370004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.88" shape="174.91,42.45 151.19,111.36"/>
    </edge>
    <edge id="-1370004#2" from="1370030" to="1370029" name="Via roundabout 13 5" priority="3" type="highway.residential">
        <lane id="-1370004#2_0" index="0" allow="pedestrian" speed="8.33" length="40.34" width="2.00" shape="191.79,1.37 178.67,39.51"/>
        <lane id="-1370004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="40.34" shape="189.33,0.52 176.21,38.67"/>
    </edge>
    <edge id="1370000#0" from="1370000" to="1370004" name="Rotatoria Via roundabout 13 1" priority="10" type="highway.tertiary" spreadType="center" shape="153.97,139.43 152.66,145.10 149.15,149.75 144.05,152.58 138.23,153.10">
        <lane id="1370000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.37" shape="152.26,145.62 149.15,149.75 144.60,152.27"/>
    </edge>
    <edge id="1370000#1" from="1370004" to="1370008" name="Rotatoria Via roundabout 13 1" priority="10" type="highway.tertiary" spreadType="center" shape="138.23,153.10 132.71,151.21 128.43,147.24 126.15,141.89 126.24,136.07">
        <lane id="1370000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.36" shape="132.24,150.77 128.43,147.24 126.41,142.49"/>
    </edge>
    <edge id="1370000#2" from="1370008" to="1370012" name="Rotatoria Via roundabout 13 1" priority="10" type="highway.tertiary" spreadType="center" shape="126.24,136.07 128.70,130.78 133.10,126.97 138.69,125.26 144.48,125.96">
        <lane id="1370000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.38" shape="129.18,130.36 133.10,126.97 138.07,125.45"/>
    </edge>
    <edge id="1370000#3" from="1370012" to="1370000" name="Rotatoria Via roundabout 13 1" priority="10" type="highway.tertiary" spreadType="center" shape="144.48,125.96 149.49,128.96 152.85,133.71 153.97,139.43">
        <lane id="1370000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.53" shape="149.86,129.48 152.48,133.18"/>
    </edge>
    <edge id="1370001#0" from="1370000" to="1370016" name="Via roundabout 13 2" priority="3" type="highway.residential" shape="153.97,139.43 159.98,139.53 168.01,139.66">
        <lane id="1370001#0_0" index="0" allow="pedestrian" speed="8.33" length="10.01" width="2.00" shape="156.07,135.26 160.05,135.33 166.08,135.43"/>
        <lane id="1370001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.01" shape="156.02,137.86 160.01,137.93 166.04,138.03"/>
    </edge>
    <edge id="1370001#1" from="1370016" to="1370017" name="Via roundabout 13 2" priority="3" type="highway.residential">
        <lane id="1370001#1_0" index="0" allow="pedestrian" speed="8.33" length="45.73" width="2.00" shape="170.08,135.49 215.80,136.24"/>
        <lane id="1370001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="45.73" shape="170.04,138.09 215.76,138.84"/>
    </edge>
    <edge id="1370001#2" from="1370017" to="1370018" name="Via roundabout 13 2" priority="3" type="highway.residential">
        <lane id="1370001#2_0" index="0" allow="pedestrian" speed="8.33" length="60.62" width="2.00" shape="219.80,136.30 280.41,137.29"/>
        <lane id="1370001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="60.62" shape="219.76,138.90 280.37,139.89"/>
    </edge>
    <edge id="1370002#0" from="1370004" to="1370020" name="Via roundabout 13 3" priority="3" type="highway.residential" shape="138.23,153.10 137.50,159.05 136.54,166.98">
        <lane id="1370002#0_0" index="0" allow="pedestrian" speed="8.33" length="9.94" width="2.00" shape="142.15,155.64 141.67,159.56 140.95,165.50"/>
        <lane id="1370002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.94" shape="139.57,155.32 139.09,159.24 138.37,165.19"/>
    </edge>
    <edge id="1370002#1" from="1370020" to="1370021" name="Via roundabout 13 3" priority="3" type="highway.residential">
        <lane id="1370002#1_0" index="0" allow="pedestrian" speed="8.33" length="39.82" width="2.00" shape="140.47,169.47 135.64,209.00"/>
        <lane id="1370002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="39.82" shape="137.89,169.16 133.06,208.69"/>
    </edge>
    <edge id="1370002#2" from="1370021" to="1370022" name="Via roundabout 13 3" priority="3" type="highway.residential">
        <lane id="1370002#2_0" index="0" allow="pedestrian" speed="8.33" length="66.92" width="2.00" shape="135.16,212.97 127.06,279.40"/>
        <lane id="1370002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="66.92" shape="132.58,212.66 124.48,279.08"/>
    </edge>
    <edge id="1370003#0" from="1370008" to="1370024" name="Via roundabout 13 4" priority="3" type="highway.residential" shape="126.24,136.07 120.38,134.73 112.55,132.93">
        <lane id="1370003#0_0" index="0" allow="pedestrian" speed="8.33" length="10.02" width="2.00" shape="123.32,139.71 119.44,138.82 113.56,137.47"/>
        <lane id="1370003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.02" shape="123.90,137.18 120.02,136.29 114.14,134.94"/>
    </edge>
    <edge id="1370003#1" from="1370024" to="1370025" name="Via roundabout 13 4" priority="3" type="highway.residential">
        <lane id="1370003#1_0" index="0" allow="pedestrian" speed="8.33" length="79.83" width="2.00" shape="109.66,136.58 31.84,118.77"/>
        <lane id="1370003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.83" shape="110.24,134.04 32.42,116.24"/>
    </edge>
    <edge id="1370003#2" from="1370025" to="1370026" name="Via roundabout 13 4" priority="3" type="highway.residential">
        <lane id="1370003#2_0" index="0" allow="pedestrian" speed="8.33" length="29.63" width="2.00" shape="27.94,117.88 -0.94,111.26"/>
        <lane id="1370003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="29.63" shape="28.52,115.34 -0.36,108.73"/>
    </edge>
    <edge id="1370004#0" from="1370012" to="1370028" name="Via roundabout 13 5" priority="3" type="highway.residential" shape="144.48,125.96 146.43,120.28 149.03,112.73">
        <lane id="1370004#0_0" index="0" allow="pedestrian" speed="8.33" length="9.96" width="2.00" shape="141.17,122.67 142.46,118.91 144.41,113.25"/>
        <lane id="1370004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.96" shape="143.63,123.52 144.92,119.76 146.87,114.10"/>
    </edge>
    <edge id="1370004#1" from="1370028" to="1370029" name="Via roundabout 13 5" priority="3" type="highway.residential">
        <lane id="1370004#1_0" index="0" allow="pedestrian" speed="8.33" length="72.88" width="2.00" shape="145.71,109.47 169.43,40.56"/>
        <lane id="1370004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.88" shape="148.17,110.32 171.89,41.41"/>
    </edge>
    <edge id="1370004#2" from="1370029" to="1370030" name="Via roundabout 13 5" priority="3" type="highway.residential">
        <lane id="1370004#2_0" index="0" allow="pedestrian" speed="8.33" length="40.34" width="2.00" shape="170.73,36.78 183.85,-1.37"/>
        <lane id="1370004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="40.34" shape="173.19,37.63 186.31,-0.52"/>
    </edge>

    <junction id="1370000" type="priority" x="153.97" y="139.43" incLanes="-1370001#0_0 -1370001#0_1 1370000#3_0 :1370000_w1_0" intLanes=":1370000_0_0 :1370000_1_0 :1370000_2_0 :1370000_c0_0" shape="155.91,144.66 156.08,134.26 155.27,134.06 154.97,133.84 154.71,133.55 154.45,133.21 154.18,132.82 150.77,133.55 151.92,135.50 152.60,137.46 152.81,139.40 152.54,141.34 151.79,143.28 150.58,145.20 153.95,146.04 154.51,145.33 154.78,145.05 155.09,144.84 155.46,144.70">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1370004" type="priority" x="138.23" y="153.10" incLanes="1370000#0_0 -1370002#0_0 -1370002#0_1 :1370004_w1_0" intLanes=":1370004_0_0 :1370004_1_0 :1370004_2_0 :1370004_c0_0" shape="144.79,154.00 144.42,150.55 142.35,151.48 140.33,151.94 138.37,151.94 136.47,151.47 134.62,150.54 132.83,149.14 131.65,152.41 132.31,153.03 132.56,153.33 132.73,153.66 132.83,154.04 132.82,154.49 143.14,155.76 143.43,154.97 143.68,154.69 144.00,154.45 144.37,154.23">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1370008" type="priority" x="126.24" y="136.07" incLanes="-1370003#0_0 -1370003#0_1 1370000#1_0 :1370008_w1_0" intLanes=":1370008_0_0 :1370008_1_0 :1370008_2_0 :1370008_c0_0" shape="130.75,131.12 127.62,129.60 126.93,130.19 126.60,130.40 126.26,130.55 125.87,130.60 125.42,130.55 123.10,140.69 123.85,141.05 124.10,141.33 124.30,141.67 124.48,142.06 124.67,142.50 128.15,142.49 127.43,140.33 127.17,138.27 127.38,136.32 128.04,134.48 129.17,132.75">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1370012" type="priority" x="144.48" y="125.96" incLanes="-1370004#0_0 -1370004#0_1 1370000#2_0 :1370012_w1_0" intLanes=":1370012_0_0 :1370012_1_0 :1370012_2_0 :1370012_c0_0" shape="148.94,130.95 150.77,128.01 150.26,127.26 150.08,126.91 149.97,126.56 149.96,126.17 150.06,125.73 140.22,122.35 139.78,123.06 139.48,123.28 139.12,123.44 138.71,123.58 138.25,123.72 137.90,127.18 140.11,126.70 142.18,126.66 144.10,127.07 145.86,127.92 147.48,129.22">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1370016" type="priority" x="168.01" y="139.66" incLanes="-1370001#1_0 -1370001#1_1 1370001#0_0 1370001#0_1 :1370016_w1_0 :1370016_w0_0" intLanes=":1370016_0_0 :1370016_1_0 :1370016_c0_0 :1370016_c1_0" shape="169.93,144.89 170.09,134.49 166.09,134.43 165.93,144.83">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1370017" type="priority" x="217.73" y="140.47" incLanes="-1370001#2_0 -1370001#2_1 1370001#1_0 1370001#1_1 :1370017_w1_0 :1370017_w0_0" intLanes=":1370017_0_0 :1370017_1_0 :1370017_c0_0 :1370017_c1_0" shape="219.65,145.70 219.81,135.30 215.81,135.24 215.65,145.64">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1370018" type="dead_end" x="280.34" y="141.49" incLanes="1370001#2_0 1370001#2_1" intLanes="" shape="280.34,141.49 280.42,136.29 280.34,141.49"/>
    <junction id="1370020" type="priority" x="136.54" y="166.98" incLanes="1370002#0_0 1370002#0_1 -1370002#1_0 -1370002#1_1 :1370020_w1_0 :1370020_w0_0" intLanes=":1370020_0_0 :1370020_1_0 :1370020_c0_0 :1370020_c1_0" shape="141.94,165.62 131.62,164.37 131.14,168.34 141.46,169.60">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1370021" type="priority" x="131.23" y="210.48" incLanes="1370002#1_0 1370002#1_1 -1370002#2_0 -1370002#2_1 :1370021_w1_0 :1370021_w0_0" intLanes=":1370021_0_0 :1370021_1_0 :1370021_c0_0 :1370021_c1_0" shape="136.63,209.12 126.31,207.86 125.83,211.84 136.15,213.09">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1370022" type="dead_end" x="122.89" y="278.89" incLanes="1370002#2_0 1370002#2_1" intLanes="" shape="122.89,278.89 128.05,279.52 122.89,278.89"/>
    <junction id="1370024" type="priority" x="112.55" y="132.93" incLanes="1370003#0_0 1370003#0_1 -1370003#1_0 -1370003#1_1 :1370024_w1_0 :1370024_w0_0" intLanes=":1370024_0_0 :1370024_1_0 :1370024_c0_0 :1370024_c1_0" shape="113.33,138.45 115.66,128.31 111.76,127.41 109.44,137.55">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1370025" type="priority" x="30.83" y="114.23" incLanes="1370003#1_0 1370003#1_1 -1370003#2_0 -1370003#2_1 :1370025_w1_0 :1370025_w0_0" intLanes=":1370025_0_0 :1370025_1_0 :1370025_c0_0 :1370025_c1_0" shape="31.62,119.75 33.94,109.61 30.04,108.71 27.72,118.85">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1370026" type="dead_end" x="0.00" y="107.17" incLanes="1370003#2_0 1370003#2_1" intLanes="" shape="-0.00,107.17 -1.16,112.24 -0.00,107.17"/>
    <junction id="1370028" type="priority" x="149.03" y="112.73" incLanes="-1370004#1_0 -1370004#1_1 1370004#0_0 1370004#0_1 :1370028_w1_0 :1370028_w0_0" intLanes=":1370028_0_0 :1370028_1_0 :1370028_c0_0 :1370028_c1_0" shape="154.60,112.53 144.76,109.15 143.46,112.93 153.30,116.31">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1370029" type="priority" x="174.05" y="40.04" incLanes="-1370004#2_0 -1370004#2_1 1370004#1_0 1370004#1_1 :1370029_w1_0 :1370029_w0_0" intLanes=":1370029_0_0 :1370029_1_0 :1370029_c0_0 :1370029_c1_0" shape="179.62,39.84 169.78,36.46 168.48,40.24 178.32,43.62">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1370030" type="dead_end" x="187.82" y="0.00" incLanes="1370004#2_0 1370004#2_1" intLanes="" shape="187.82,-0.00 182.90,-1.69 187.82,-0.00"/>

    <connection from="-1370001#0" to="1370000#0" fromLane="1" toLane="0" via=":1370000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1370001#1" to="-1370001#0" fromLane="1" toLane="1" via=":1370016_0_0" dir="s" state="M"/>
    <connection from="-1370001#2" to="-1370001#1" fromLane="1" toLane="1" via=":1370017_0_0" dir="s" state="M"/>
    <connection from="-1370002#0" to="1370000#1" fromLane="1" toLane="0" via=":1370004_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1370002#1" to="-1370002#0" fromLane="1" toLane="1" via=":1370020_1_0" dir="s" state="M"/>
    <connection from="-1370002#2" to="-1370002#1" fromLane="1" toLane="1" via=":1370021_1_0" dir="s" state="M"/>
    <connection from="-1370003#0" to="1370000#2" fromLane="1" toLane="0" via=":1370008_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1370003#1" to="-1370003#0" fromLane="1" toLane="1" via=":1370024_1_0" dir="s" state="M"/>
    <connection from="-1370003#2" to="-1370003#1" fromLane="1" toLane="1" via=":1370025_1_0" dir="s" state="M"/>
    <connection from="-1370004#0" to="1370000#3" fromLane="1" toLane="0" via=":1370012_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1370004#1" to="-1370004#0" fromLane="1" toLane="1" via=":1370028_0_0" dir="s" state="M"/>
    <connection from="-1370004#2" to="-1370004#1" fromLane="1" toLane="1" via=":1370029_0_0" dir="s" state="M"/>
    <connection from="1370000#0" to="1370002#0" fromLane="0" toLane="1" via=":1370004_0_0" dir="r" state="m"/>
    <connection from="1370000#0" to="1370000#1" fromLane="0" toLane="0" via=":1370004_1_0" dir="s" state="M"/>
    <connection from="1370000#1" to="1370003#0" fromLane="0" toLane="1" via=":1370008_1_0" dir="r" state="m"/>
    <connection from="1370000#1" to="1370000#2" fromLane="0" toLane="0" via=":1370008_2_0" dir="s" state="M"/>
    <connection from="1370000#2" to="1370004#0" fromLane="0" toLane="1" via=":1370012_1_0" dir="r" state="m"/>
    <connection from="1370000#2" to="1370000#3" fromLane="0" toLane="0" via=":1370012_2_0" dir="s" state="M"/>
    <connection from="1370000#3" to="1370001#0" fromLane="0" toLane="1" via=":1370000_1_0" dir="r" state="m"/>
    <connection from="1370000#3" to="1370000#0" fromLane="0" toLane="0" via=":1370000_2_0" dir="s" state="M"/>
    <connection from="1370001#0" to="1370001#1" fromLane="1" toLane="1" via=":1370016_1_0" dir="s" state="M"/>
    <connection from="1370001#1" to="1370001#2" fromLane="1" toLane="1" via=":1370017_1_0" dir="s" state="M"/>
    <connection from="1370002#0" to="1370002#1" fromLane="1" toLane="1" via=":1370020_0_0" dir="s" state="M"/>
    <connection from="1370002#1" to="1370002#2" fromLane="1" toLane="1" via=":1370021_0_0" dir="s" state="M"/>
    <connection from="1370003#0" to="1370003#1" fromLane="1" toLane="1" via=":1370024_0_0" dir="s" state="M"/>
    <connection from="1370003#1" to="1370003#2" fromLane="1" toLane="1" via=":1370025_0_0" dir="s" state="M"/>
    <connection from="1370004#0" to="1370004#1" fromLane="1" toLane="1" via=":1370028_1_0" dir="s" state="M"/>
    <connection from="1370004#1" to="1370004#2" fromLane="1" toLane="1" via=":1370029_1_0" dir="s" state="M"/>

    <connection from=":1370000_0" to="1370000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1370000_1" to="1370001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1370000_2" to="1370000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370004_0" to="1370002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1370004_1" to="1370000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370004_2" to="1370000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1370008_0" to="1370000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1370008_1" to="1370003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1370008_2" to="1370000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370012_0" to="1370000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1370012_1" to="1370004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1370012_2" to="1370000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370016_0" to="-1370001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370016_1" to="1370001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370017_0" to="-1370001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370017_1" to="1370001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370020_0" to="1370002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370020_1" to="-1370002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370021_0" to="1370002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370021_1" to="-1370002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370024_0" to="1370003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370024_1" to="-1370003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370025_0" to="1370003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370025_1" to="-1370003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370028_0" to="-1370004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370028_1" to="1370004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370029_0" to="-1370004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1370029_1" to="1370004#2" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1370000_c0" to=":1370000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370001#0" to=":1370000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370000_w1" to=":1370000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370000_w1" to="1370001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370004_c0" to=":1370004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370002#0" to=":1370004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370004_w1" to=":1370004_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370004_w1" to="1370002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370008_c0" to=":1370008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370003#0" to=":1370008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370008_w1" to=":1370008_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370008_w1" to="1370003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370012_c0" to=":1370012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370004#0" to=":1370012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370012_w1" to=":1370012_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370012_w1" to="1370004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370016_c0" to=":1370016_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370016_c1" to=":1370016_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370016_w0" to=":1370016_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370016_w0" to="-1370001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370001#1" to=":1370016_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370016_w1" to=":1370016_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370016_w1" to="1370001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370001#0" to=":1370016_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370017_c0" to=":1370017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370017_c1" to=":1370017_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370017_w0" to=":1370017_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370017_w0" to="-1370001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370001#2" to=":1370017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370017_w1" to=":1370017_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370017_w1" to="1370001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370001#1" to=":1370017_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370018_w0" to="-1370001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370001#2" to=":1370018_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370020_c0" to=":1370020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370020_c1" to=":1370020_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370020_w0" to=":1370020_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370020_w0" to="1370002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370002#0" to=":1370020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370020_w1" to=":1370020_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370020_w1" to="-1370002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370002#1" to=":1370020_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370021_c0" to=":1370021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370021_c1" to=":1370021_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370021_w0" to=":1370021_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370021_w0" to="1370002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370002#1" to=":1370021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370021_w1" to=":1370021_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370021_w1" to="-1370002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370002#2" to=":1370021_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370022_w0" to="-1370002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370002#2" to=":1370022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370024_c0" to=":1370024_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370024_c1" to=":1370024_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370024_w0" to=":1370024_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370024_w0" to="1370003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370003#0" to=":1370024_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370024_w1" to=":1370024_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370024_w1" to="-1370003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370003#1" to=":1370024_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370025_c0" to=":1370025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370025_c1" to=":1370025_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370025_w0" to=":1370025_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370025_w0" to="1370003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370003#1" to=":1370025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370025_w1" to=":1370025_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370025_w1" to="-1370003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370003#2" to=":1370025_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370026_w0" to="-1370003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370003#2" to=":1370026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370028_c0" to=":1370028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370028_c1" to=":1370028_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370028_w0" to=":1370028_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370028_w0" to="-1370004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370004#1" to=":1370028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370028_w1" to=":1370028_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370028_w1" to="1370004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370004#0" to=":1370028_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370029_c0" to=":1370029_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370029_c1" to=":1370029_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370029_w0" to=":1370029_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370029_w0" to="-1370004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1370004#2" to=":1370029_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370029_w1" to=":1370029_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1370029_w1" to="1370004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370004#1" to=":1370029_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1370030_w0" to="-1370004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1370004#2" to=":1370030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1370000 1370004 1370008 1370012" edges="1370000#0 1370000#1 1370000#2 1370000#3"/>

</net>
