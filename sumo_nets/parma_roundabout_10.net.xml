<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_10, osm/parma.osm cropped to bbox 10.3047520,44.7955330,10.3085570,44.7982330, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603205.19,-4961087.65" convBoundary="0.00,0.00,284.92,259.65" origBoundary="10.304879,44.795735,10.308430,44.798031" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1340004_0" function="internal">
        <lane id=":1340004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.55" length="7.18" shape="166.60,154.66 165.67,154.30 164.26,154.48 162.35,155.22 159.96,156.51"/>
    </edge>
    <edge id=":1340004_1" function="internal">
        <lane id=":1340004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="7.17" shape="170.25,145.61 169.09,148.07 168.47,150.01 168.36,151.43 168.79,152.33"/>
    </edge>
    <edge id=":1340004_2" function="internal">
        <lane id=":1340004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.16" shape="170.25,145.61 168.27,148.83 165.85,151.76 163.06,154.35 159.96,156.51"/>
    </edge>
    <edge id=":1340004_c0" function="crossing" crossingEdges="1340001#0 -1340001#0">
        <lane id=":1340004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="168.42,149.79 164.05,154.46" outlineShape="169.88,151.16 165.51,155.83 165.44,155.90 165.51,155.83 164.96,155.71 164.15,155.94 163.19,156.41 162.52,156.80 162.59,153.10 166.96,148.42 170.67,148.17 170.33,148.83 169.92,149.80 169.73,150.63"/>
    </edge>
    <edge id=":1340004_w0" function="walkingarea">
        <lane id=":1340004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="163.46,158.02 165.51,155.83 164.96,155.71 164.15,155.94 163.19,156.41 162.23,156.97 161.38,157.51"/>
    </edge>
    <edge id=":1340004_w1" function="walkingarea">
        <lane id=":1340004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="169.88,151.16 171.93,148.97 171.32,146.97 170.83,147.84 170.33,148.83 169.92,149.80 169.73,150.63"/>
    </edge>
    <edge id=":1340013_0" function="internal">
        <lane id=":1340013_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.55" length="7.19" shape="124.11,155.93 121.76,154.57 119.88,153.77 118.47,153.54 117.53,153.88"/>
    </edge>
    <edge id=":1340013_1" function="internal">
        <lane id=":1340013_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.16" shape="124.11,155.93 121.08,153.68 118.37,151.01 116.05,147.99 114.18,144.72"/>
    </edge>
    <edge id=":1340013_2" function="internal">
        <lane id=":1340013_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="7.17" shape="115.42,151.48 115.87,150.59 115.81,149.17 115.25,147.21 114.18,144.72"/>
    </edge>
    <edge id=":1340013_c0" function="crossing" crossingEdges="1340002#0 -1340002#0">
        <lane id=":1340013_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="120.09,153.77 115.87,148.96" outlineShape="118.59,155.09 114.36,150.28 114.30,150.20 114.36,150.28 114.53,149.75 114.37,148.92 113.99,147.93 113.67,147.26 117.37,147.64 121.59,152.45 121.54,156.15 120.88,155.73 119.94,155.24 119.13,154.98"/>
    </edge>
    <edge id=":1340013_w0" function="walkingarea">
        <lane id=":1340013_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="112.38,148.02 114.36,150.28 114.53,149.75 114.37,148.92 113.99,147.93 113.51,146.92 113.06,146.04"/>
    </edge>
    <edge id=":1340013_w1" function="walkingarea">
        <lane id=":1340013_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="118.59,155.09 120.56,157.34 122.66,156.89 121.83,156.33 120.88,155.73 119.94,155.24 119.13,154.98"/>
    </edge>
    <edge id=":1340021_0" function="internal">
        <lane id=":1340021_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.54" length="7.18" shape="118.33,104.98 119.26,105.35 120.67,105.17 122.57,104.43 124.96,103.14"/>
    </edge>
    <edge id=":1340021_1" function="internal">
        <lane id=":1340021_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="7.16" shape="114.68,114.03 115.83,111.57 116.45,109.63 116.56,108.21 116.14,107.32"/>
    </edge>
    <edge id=":1340021_2" function="internal">
        <lane id=":1340021_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.15" shape="114.68,114.03 116.65,110.81 119.07,107.88 121.87,105.30 124.96,103.14"/>
    </edge>
    <edge id=":1340021_c0" function="crossing" crossingEdges="1340003#0 -1340003#0">
        <lane id=":1340021_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="116.50,109.85 120.88,105.18" outlineShape="115.04,108.48 119.42,103.81 119.49,103.74 119.42,103.81 119.97,103.94 120.78,103.70 121.73,103.24 122.40,102.85 122.34,106.55 117.96,111.22 114.25,111.48 114.60,110.81 115.01,109.84 115.20,109.01"/>
    </edge>
    <edge id=":1340021_w0" function="walkingarea">
        <lane id=":1340021_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="121.48,101.63 119.42,103.81 119.97,103.94 120.78,103.70 121.73,103.24 122.70,102.67 123.54,102.14"/>
    </edge>
    <edge id=":1340021_w1" function="walkingarea">
        <lane id=":1340021_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="115.04,108.48 112.99,110.67 113.60,112.67 114.09,111.80 114.60,110.81 115.01,109.84 115.20,109.01"/>
    </edge>
    <edge id=":1340030_0" function="internal">
        <lane id=":1340030_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="7.17" shape="169.49,108.17 169.04,109.06 169.10,110.48 169.66,112.43 170.73,114.93"/>
    </edge>
    <edge id=":1340030_1" function="internal">
        <lane id=":1340030_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.54" length="7.18" shape="160.81,103.71 163.15,105.08 165.03,105.87 166.44,106.10 167.38,105.77"/>
    </edge>
    <edge id=":1340030_2" function="internal">
        <lane id=":1340030_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.15" shape="160.81,103.71 163.83,105.97 166.54,108.64 168.86,111.65 170.73,114.93"/>
    </edge>
    <edge id=":1340030_c0" function="crossing" crossingEdges="1340004#0 -1340004#0">
        <lane id=":1340030_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="164.82,105.88 169.04,110.69" outlineShape="166.32,104.56 170.55,109.37 170.61,109.45 170.55,109.37 170.38,109.90 170.54,110.73 170.92,111.71 171.24,112.39 167.54,112.01 163.32,107.20 163.37,103.50 164.03,103.91 164.97,104.41 165.78,104.67"/>
    </edge>
    <edge id=":1340030_w0" function="walkingarea">
        <lane id=":1340030_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="172.53,111.63 170.55,109.37 170.38,109.90 170.54,110.73 170.92,111.71 171.39,112.72 171.85,113.61"/>
    </edge>
    <edge id=":1340030_w1" function="walkingarea">
        <lane id=":1340030_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="166.32,104.56 164.34,102.31 162.25,102.76 163.08,103.32 164.03,103.91 164.97,104.41 165.78,104.67"/>
    </edge>
    <edge id=":1340035_0" function="internal">
        <lane id=":1340035_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="176.41,163.88 173.50,161.14"/>
    </edge>
    <edge id=":1340035_1" function="internal">
        <lane id=":1340035_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="175.69,158.80 178.60,161.54"/>
    </edge>
    <edge id=":1340035_c0" function="crossing" crossingEdges="1340001#1 -1340001#1">
        <lane id=":1340035_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="178.24,159.01 173.86,163.67" outlineShape="179.70,160.38 175.32,165.04 172.40,162.30 170.35,164.49 173.27,167.23 175.25,165.11 172.40,162.30 176.78,157.64 178.15,156.18 176.78,157.64"/>
    </edge>
    <edge id=":1340035_c1" function="crossing" crossingEdges="-1340001#0 1340001#0">
        <lane id=":1340035_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.86,163.67 178.24,159.01" outlineShape="172.40,162.30 176.78,157.64 179.70,160.38 176.78,157.64 179.70,160.38 175.32,165.04"/>
    </edge>
    <edge id=":1340035_w0" function="walkingarea">
        <lane id=":1340035_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="175.32,165.04 172.40,162.30 170.35,164.49 173.27,167.23 175.32,165.04 172.40,162.30"/>
    </edge>
    <edge id=":1340035_w1" function="walkingarea">
        <lane id=":1340035_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="176.78,157.64 179.70,160.38 181.75,158.19 178.84,155.45 176.78,157.64 179.70,160.38"/>
    </edge>
    <edge id=":1340036_0" function="internal">
        <lane id=":1340036_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="257.44,239.92 254.53,237.18"/>
    </edge>
    <edge id=":1340036_1" function="internal">
        <lane id=":1340036_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="256.72,234.84 259.63,237.58"/>
    </edge>
    <edge id=":1340036_c0" function="crossing" crossingEdges="1340001#2 -1340001#2">
        <lane id=":1340036_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="259.27,235.05 254.89,239.71" outlineShape="260.73,236.41 256.35,241.08 253.43,238.35 251.38,240.53 254.30,243.27 256.35,241.08 253.43,238.35 257.81,233.68 260.73,236.41 262.78,234.23 259.86,231.49 257.81,233.68"/>
    </edge>
    <edge id=":1340036_c1" function="crossing" crossingEdges="-1340001#1 1340001#1">
        <lane id=":1340036_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="254.89,239.71 259.27,235.05" outlineShape="253.36,238.42 257.81,233.68 260.73,236.42 257.81,233.68 260.73,236.42 256.35,241.08"/>
    </edge>
    <edge id=":1340036_w0" function="walkingarea">
        <lane id=":1340036_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="256.35,241.08 253.43,238.34 251.38,240.53 254.30,243.27 256.35,241.08 253.43,238.35"/>
    </edge>
    <edge id=":1340036_w1" function="walkingarea">
        <lane id=":1340036_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="257.81,233.68 260.73,236.41 262.78,234.23 259.86,231.49 257.81,233.68 260.73,236.42"/>
    </edge>
    <edge id=":1340037_w0" function="walkingarea">
        <lane id=":1340037_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="278.63,261.98 276.58,264.17 285.06,255.13 283.01,257.32"/>
    </edge>
    <edge id=":1340039_0" function="internal">
        <lane id=":1340039_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="110.43,160.13 107.42,162.77"/>
    </edge>
    <edge id=":1340039_1" function="internal">
        <lane id=":1340039_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="105.31,160.37 108.31,157.73"/>
    </edge>
    <edge id=":1340039_c0" function="crossing" crossingEdges="-1340002#0 1340002#0">
        <lane id=":1340039_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.76,157.85 109.98,162.65" outlineShape="107.26,156.53 111.49,161.33 108.48,163.97 110.46,166.23 113.47,163.58 111.55,161.41 108.48,163.97 104.25,159.17 107.26,156.53 105.27,154.27 102.27,156.91 104.25,159.17"/>
    </edge>
    <edge id=":1340039_c1" function="crossing" crossingEdges="1340002#1 -1340002#1">
        <lane id=":1340039_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.98,162.65 105.76,157.85" outlineShape="108.48,163.97 104.26,159.17 105.94,155.03 105.27,154.27 102.27,156.91 104.25,159.17 107.26,156.53 104.25,159.17 107.26,156.53 111.49,161.33 108.55,164.05 110.46,166.23 113.47,163.58 111.49,161.33"/>
    </edge>
    <edge id=":1340039_w0" function="walkingarea">
        <lane id=":1340039_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="111.49,161.33 108.48,163.97 110.46,166.23 113.47,163.58 111.49,161.33 108.48,163.97"/>
    </edge>
    <edge id=":1340039_w1" function="walkingarea">
        <lane id=":1340039_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="104.25,159.17 107.26,156.53 105.27,154.27 102.27,156.91 104.25,159.17 107.26,156.53"/>
    </edge>
    <edge id=":1340040_0" function="internal">
        <lane id=":1340040_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="64.60,200.43 61.60,203.07"/>
    </edge>
    <edge id=":1340040_1" function="internal">
        <lane id=":1340040_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="59.48,200.67 62.49,198.03"/>
    </edge>
    <edge id=":1340040_c0" function="crossing" crossingEdges="-1340002#1 1340002#1">
        <lane id=":1340040_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="59.93,198.15 64.15,202.95" outlineShape="61.43,196.83 65.66,201.63 63.97,205.77 64.63,206.53 67.64,203.89 65.66,201.63 62.65,204.27 65.66,201.63 62.65,204.27 58.42,199.47 61.36,196.75 59.45,194.57 56.44,197.22 58.42,199.47"/>
    </edge>
    <edge id=":1340040_c1" function="crossing" crossingEdges="1340002#2 -1340002#2">
        <lane id=":1340040_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="64.15,202.95 59.93,198.15" outlineShape="62.65,204.27 58.42,199.47 61.43,196.83 59.45,194.57 56.44,197.22 58.36,199.39 61.43,196.83 65.66,201.63 62.65,204.27 64.63,206.53 67.64,203.89 65.66,201.63"/>
    </edge>
    <edge id=":1340040_w0" function="walkingarea">
        <lane id=":1340040_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="65.66,201.63 62.65,204.27 64.63,206.53 67.64,203.89 65.66,201.63 62.65,204.27"/>
    </edge>
    <edge id=":1340040_w1" function="walkingarea">
        <lane id=":1340040_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="58.42,199.47 61.43,196.83 59.45,194.57 56.44,197.22 58.42,199.47 61.43,196.83"/>
    </edge>
    <edge id=":1340041_w0" function="walkingarea">
        <lane id=":1340041_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="-2.11,252.74 -4.10,250.49 4.10,259.79 2.11,257.54"/>
    </edge>
    <edge id=":1340043_0" function="internal">
        <lane id=":1340043_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="109.22,100.83 106.31,98.09"/>
    </edge>
    <edge id=":1340043_1" function="internal">
        <lane id=":1340043_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="108.50,95.75 111.41,98.49"/>
    </edge>
    <edge id=":1340043_c0" function="crossing" crossingEdges="-1340003#0 1340003#0">
        <lane id=":1340043_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="111.05,95.96 106.67,100.62" outlineShape="112.51,97.33 108.13,101.99 105.21,99.25 108.13,101.99 105.21,99.25 109.59,94.59 112.51,97.33 114.56,95.14 111.64,92.40 109.59,94.59"/>
    </edge>
    <edge id=":1340043_c1" function="crossing" crossingEdges="1340003#1 -1340003#1">
        <lane id=":1340043_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="106.67,100.62 111.05,95.96" outlineShape="105.21,99.26 109.59,94.59 112.51,97.32 114.56,95.14 111.64,92.40 109.66,94.51 112.51,97.32 108.13,101.99 105.21,99.26 103.16,101.44 106.08,104.18 108.13,101.99"/>
    </edge>
    <edge id=":1340043_w0" function="walkingarea">
        <lane id=":1340043_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="108.13,101.99 105.21,99.26 103.16,101.44 106.08,104.18 108.13,101.99 105.21,99.25"/>
    </edge>
    <edge id=":1340043_w1" function="walkingarea">
        <lane id=":1340043_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="109.59,94.59 112.51,97.33 114.56,95.14 111.64,92.40 109.59,94.59 112.51,97.32"/>
    </edge>
    <edge id=":1340044_w0" function="walkingarea">
        <lane id=":1340044_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="6.28,-2.33 8.33,-4.52 -0.15,4.52 1.90,2.33"/>
    </edge>
    <edge id=":1340046_0" function="internal">
        <lane id=":1340046_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="179.61,99.27 176.61,101.91"/>
    </edge>
    <edge id=":1340046_1" function="internal">
        <lane id=":1340046_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="174.49,99.51 177.50,96.87"/>
    </edge>
    <edge id=":1340046_c0" function="crossing" crossingEdges="1340004#1 -1340004#1">
        <lane id=":1340046_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="174.94,96.99 179.16,101.79" outlineShape="176.44,95.67 180.67,100.47 177.66,103.11 180.67,100.47 177.66,103.11 173.44,98.31"/>
    </edge>
    <edge id=":1340046_c1" function="crossing" crossingEdges="-1340004#0 1340004#0">
        <lane id=":1340046_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="179.16,101.79 174.94,96.99" outlineShape="177.66,103.11 173.43,98.31 176.44,95.67 174.46,93.41 171.45,96.06 173.37,98.23 176.44,95.67 180.67,100.47 177.66,103.11 179.65,105.37 182.65,102.72 180.67,100.47"/>
    </edge>
    <edge id=":1340046_w0" function="walkingarea">
        <lane id=":1340046_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="180.67,100.47 177.66,103.11 179.65,105.37 182.65,102.72 180.67,100.47 177.66,103.11"/>
    </edge>
    <edge id=":1340046_w1" function="walkingarea">
        <lane id=":1340046_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="173.43,98.31 176.44,95.67 174.46,93.41 171.45,96.06 173.43,98.31 176.44,95.67"/>
    </edge>
    <edge id=":1340047_0" function="internal">
        <lane id=":1340047_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="234.36,51.12 231.35,53.76"/>
    </edge>
    <edge id=":1340047_1" function="internal">
        <lane id=":1340047_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="229.24,51.36 232.24,48.72"/>
    </edge>
    <edge id=":1340047_c0" function="crossing" crossingEdges="1340004#2 -1340004#2">
        <lane id=":1340047_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="229.69,48.84 233.91,53.64" outlineShape="231.19,47.52 235.27,52.16 232.41,54.96 234.39,57.22 237.40,54.57 235.42,52.32 232.41,54.96 228.18,50.16 226.86,48.66 228.18,50.16"/>
    </edge>
    <edge id=":1340047_c1" function="crossing" crossingEdges="-1340004#1 1340004#1">
        <lane id=":1340047_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="233.91,53.64 229.69,48.84" outlineShape="232.41,54.96 228.18,50.16 229.87,46.01 229.21,45.26 226.20,47.91 228.18,50.16 231.19,47.52 228.18,50.16 231.19,47.52 235.42,52.32"/>
    </edge>
    <edge id=":1340047_w0" function="walkingarea">
        <lane id=":1340047_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="235.42,52.32 232.41,54.96 234.39,57.22 237.40,54.57 235.42,52.32 232.41,54.96"/>
    </edge>
    <edge id=":1340047_w1" function="walkingarea">
        <lane id=":1340047_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="228.18,50.16 231.19,47.52 229.21,45.26 226.20,47.91 228.18,50.16 231.19,47.52"/>
    </edge>
    <edge id=":1340048_w0" function="walkingarea">
        <lane id=":1340048_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="287.03,6.91 289.02,9.17 280.82,-0.15 282.81,2.11"/>
    </edge>

    <edge id="-1340001#0" from="1340035" to="1340004" name="Via roundabout 10 2" priority="10" type="highway.tertiary" shape="176.05,161.34 170.22,155.86 165.83,151.75">
        <lane id="-1340001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.46" width="3.00" shape="171.37,163.39 167.00,159.29 164.48,156.92"/>
        <lane id="-1340001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.46" shape="173.50,161.14 169.13,157.03 166.60,154.66"/>
    </edge>
    <edge id="-1340001#1" from="1340036" to="1340035" name="Via roundabout 10 2" priority="10" type="highway.tertiary">
        <lane id="-1340001#1_0" index="0" allow="pedestrian" speed="13.89" length="107.12" width="3.00" shape="252.41,239.44 174.29,166.14"/>
        <lane id="-1340001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="107.12" shape="254.53,237.18 176.41,163.88"/>
    </edge>
    <edge id="-1340001#2" from="1340037" to="1340036" name="Via roundabout 10 2" priority="10" type="highway.tertiary">
        <lane id="-1340001#2_0" index="0" allow="pedestrian" speed="13.89" length="30.55" width="3.00" shape="277.60,263.08 255.32,242.18"/>
        <lane id="-1340001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.55" shape="279.73,260.82 257.44,239.92"/>
    </edge>
    <edge id="-1340002#0" from="1340039" to="1340013" name="Via roundabout 10 3" priority="10" type="highway.tertiary" shape="107.87,160.25 113.89,154.95 118.40,150.99">
        <lane id="-1340002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.46" width="3.00" shape="106.27,155.40 110.79,151.42 113.37,149.15"/>
        <lane id="-1340002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.46" shape="108.31,157.73 112.83,153.75 115.42,151.48"/>
    </edge>
    <edge id="-1340002#1" from="1340040" to="1340039" name="Via roundabout 10 3" priority="10" type="highway.tertiary">
        <lane id="-1340002#1_0" index="0" allow="pedestrian" speed="13.89" length="57.03" width="3.00" shape="60.44,195.70 103.26,158.04"/>
        <lane id="-1340002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.03" shape="62.49,198.03 105.31,160.37"/>
    </edge>
    <edge id="-1340002#2" from="1340041" to="1340040" name="Via roundabout 10 3" priority="10" type="highway.tertiary">
        <lane id="-1340002#2_0" index="0" allow="pedestrian" speed="13.89" length="80.64" width="3.00" shape="-3.10,251.61 57.43,198.34"/>
        <lane id="-1340002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="80.64" shape="-1.06,253.94 59.48,200.67"/>
    </edge>
    <edge id="-1340003#0" from="1340043" to="1340021" name="Via roundabout 10 4" priority="10" type="highway.tertiary" shape="108.86,98.29 114.71,103.78 119.09,107.89">
        <lane id="-1340003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.48" width="3.00" shape="113.53,96.23 117.93,100.35 120.45,102.72"/>
        <lane id="-1340003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.48" shape="111.41,98.49 115.80,102.61 118.33,104.98"/>
    </edge>
    <edge id="-1340003#1" from="1340044" to="1340043" name="Via roundabout 10 4" priority="10" type="highway.tertiary">
        <lane id="-1340003#1_0" index="0" allow="pedestrian" speed="13.89" length="141.66" width="3.00" shape="7.31,-3.43 110.62,93.49"/>
        <lane id="-1340003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="141.66" shape="5.18,-1.17 108.50,95.75"/>
    </edge>
    <edge id="-1340004#0" from="1340046" to="1340030" name="Via roundabout 10 5" priority="10" type="highway.tertiary" shape="177.05,99.39 171.04,104.68 166.52,108.65">
        <lane id="-1340004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.48" width="3.00" shape="178.65,104.24 174.14,108.21 171.54,110.50"/>
        <lane id="-1340004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.48" shape="176.61,101.91 172.10,105.88 169.49,108.17"/>
    </edge>
    <edge id="-1340004#1" from="1340047" to="1340046" name="Via roundabout 10 5" priority="10" type="highway.tertiary">
        <lane id="-1340004#1_0" index="0" allow="pedestrian" speed="13.89" length="68.91" width="3.00" shape="233.40,56.09 181.66,101.60"/>
        <lane id="-1340004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.91" shape="231.35,53.76 179.61,99.27"/>
    </edge>
    <edge id="-1340004#2" from="1340048" to="1340047" name="Via roundabout 10 5" priority="10" type="highway.tertiary">
        <lane id="-1340004#2_0" index="0" allow="pedestrian" speed="13.89" length="68.75" width="3.00" shape="288.02,8.04 236.41,53.45"/>
        <lane id="-1340004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.75" shape="285.98,5.71 234.36,51.12"/>
    </edge>
    <edge id="1340000#1" from="1340004" to="1340013" name="Rotatoria Via roundabout 10 1" priority="10" type="highway.tertiary" spreadType="center" shape="165.83,151.75 161.39,155.66 156.30,158.68 150.75,160.72 144.91,161.72 138.98,161.62 133.18,160.44 127.69,158.22 122.71,155.04 118.40,150.99">
        <lane id="1340000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="38.12" shape="159.96,156.51 156.30,158.68 150.75,160.72 144.91,161.72 138.98,161.62 133.18,160.44 127.69,158.22 124.11,155.93"/>
    </edge>
    <edge id="1340000#2" from="1340013" to="1340021" name="Rotatoria Via roundabout 10 1" priority="10" type="highway.tertiary" spreadType="center" shape="118.40,150.99 114.90,146.23 112.35,140.90 110.82,135.19 110.37,129.31 111.01,123.44 112.72,117.79 115.45,112.54 119.09,107.89">
        <lane id="1340000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.09" shape="114.18,144.72 112.35,140.90 110.82,135.19 110.37,129.31 111.01,123.44 112.72,117.79 114.68,114.03"/>
    </edge>
    <edge id="1340000#3" from="1340021" to="1340030" name="Rotatoria Via roundabout 10 1" priority="10" type="highway.tertiary" spreadType="center" shape="119.09,107.89 123.53,103.99 128.61,100.96 134.17,98.91 140.01,97.93 145.93,98.02 151.74,99.19 157.22,101.42 162.21,104.61 166.52,108.65">
        <lane id="1340000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="38.12" shape="124.96,103.14 128.61,100.96 134.17,98.91 140.01,97.93 145.93,98.02 151.74,99.19 157.22,101.42 160.81,103.71"/>
    </edge>
    <edge id="1340000#4" from="1340030" to="1340004" name="Rotatoria Via roundabout 10 1" priority="10" type="highway.tertiary" spreadType="center" shape="166.52,108.65 170.01,113.42 172.57,118.75 174.10,124.45 174.55,130.34 173.91,136.21 172.20,141.86 169.47,147.10 165.83,151.75">
        <lane id="1340000#4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.09" shape="170.73,114.93 172.57,118.75 174.10,124.45 174.55,130.34 173.91,136.21 172.20,141.86 170.25,145.61"/>
    </edge>
    <edge id="1340001#0" from="1340004" to="1340035" name="Via roundabout 10 2" priority="10" type="highway.tertiary" shape="165.83,151.75 170.22,155.86 176.05,161.34">
        <lane id="1340001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.47" width="3.00" shape="170.90,150.06 173.44,152.43 177.81,156.55"/>
        <lane id="1340001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.47" shape="168.79,152.33 171.31,154.69 175.69,158.80"/>
    </edge>
    <edge id="1340001#1" from="1340035" to="1340036" name="Via roundabout 10 2" priority="10" type="highway.tertiary">
        <lane id="1340001#1_0" index="0" allow="pedestrian" speed="13.89" length="107.12" width="3.00" shape="180.72,159.28 258.84,232.58"/>
        <lane id="1340001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="107.12" shape="178.60,161.54 256.72,234.84"/>
    </edge>
    <edge id="1340001#2" from="1340036" to="1340037" name="Via roundabout 10 2" priority="10" type="highway.tertiary">
        <lane id="1340001#2_0" index="0" allow="pedestrian" speed="13.89" length="30.55" width="3.00" shape="261.75,235.32 284.04,256.22"/>
        <lane id="1340001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.55" shape="259.63,237.58 281.91,258.48"/>
    </edge>
    <edge id="1340002#0" from="1340013" to="1340039" name="Via roundabout 10 3" priority="10" type="highway.tertiary" shape="118.40,150.99 113.89,154.95 107.87,160.25">
        <lane id="1340002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.46" width="3.00" shape="119.57,156.21 116.99,158.48 112.48,162.46"/>
        <lane id="1340002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.46" shape="117.53,153.88 114.95,156.15 110.43,160.13"/>
    </edge>
    <edge id="1340002#1" from="1340039" to="1340040" name="Via roundabout 10 3" priority="10" type="highway.tertiary">
        <lane id="1340002#1_0" index="0" allow="pedestrian" speed="13.89" length="57.03" width="3.00" shape="109.47,165.10 66.65,202.76"/>
        <lane id="1340002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.03" shape="107.42,162.77 64.60,200.43"/>
    </edge>
    <edge id="1340002#2" from="1340040" to="1340041" name="Via roundabout 10 3" priority="10" type="highway.tertiary">
        <lane id="1340002#2_0" index="0" allow="pedestrian" speed="13.89" length="80.64" width="3.00" shape="63.64,205.40 3.10,258.67"/>
        <lane id="1340002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="80.64" shape="61.60,203.07 1.06,256.34"/>
    </edge>
    <edge id="1340003#0" from="1340021" to="1340043" name="Via roundabout 10 4" priority="10" type="highway.tertiary" shape="119.09,107.89 114.71,103.78 108.86,98.29">
        <lane id="1340003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.48" width="3.00" shape="114.02,109.58 111.49,107.21 107.10,103.09"/>
        <lane id="1340003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.48" shape="116.14,107.32 113.62,104.95 109.22,100.83"/>
    </edge>
    <edge id="1340003#1" from="1340043" to="1340044" name="Via roundabout 10 4" priority="10" type="highway.tertiary">
        <lane id="1340003#1_0" index="0" allow="pedestrian" speed="13.89" length="141.66" width="3.00" shape="104.19,100.35 0.87,3.43"/>
        <lane id="1340003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="141.66" shape="106.31,98.09 3.00,1.17"/>
    </edge>
    <edge id="1340004#0" from="1340030" to="1340046" name="Via roundabout 10 5" priority="10" type="highway.tertiary" shape="166.52,108.65 171.04,104.68 177.05,99.39">
        <lane id="1340004#0_0" index="0" allow="pedestrian" speed="13.89" length="9.47" width="3.00" shape="165.33,103.44 167.94,101.15 172.44,97.18"/>
        <lane id="1340004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.47" shape="167.38,105.77 169.98,103.48 174.49,99.51"/>
    </edge>
    <edge id="1340004#1" from="1340046" to="1340047" name="Via roundabout 10 5" priority="10" type="highway.tertiary">
        <lane id="1340004#1_0" index="0" allow="pedestrian" speed="13.89" length="68.91" width="3.00" shape="175.45,94.54 227.19,49.03"/>
        <lane id="1340004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.91" shape="177.50,96.87 229.24,51.36"/>
    </edge>
    <edge id="1340004#2" from="1340047" to="1340048" name="Via roundabout 10 5" priority="10" type="highway.tertiary">
        <lane id="1340004#2_0" index="0" allow="pedestrian" speed="13.89" length="68.75" width="3.00" shape="230.20,46.39 281.82,0.98"/>
        <lane id="1340004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="68.75" shape="232.24,48.72 283.86,3.31"/>
    </edge>

    <junction id="1340004" type="priority" x="165.83" y="151.75" incLanes="-1340001#0_0 -1340001#0_1 1340000#4_0 :1340004_w1_0" intLanes=":1340004_0_0 :1340004_1_0 :1340004_2_0 :1340004_c0_0" shape="163.46,158.02 171.93,148.97 171.40,148.25 171.28,147.87 171.26,147.47 171.35,147.05 171.53,146.61 168.96,144.61 167.48,147.40 166.25,149.44 165.02,150.98 163.55,152.30 161.59,153.64 158.89,155.28 161.04,157.73 161.88,157.42 162.29,157.42 162.69,157.52 163.07,157.72">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1340013" type="priority" x="118.40" y="150.99" incLanes="1340000#1_0 -1340002#0_0 -1340002#0_1 :1340013_w1_0" intLanes=":1340013_0_0 :1340013_1_0 :1340013_2_0 :1340013_c0_0" shape="123.00,157.12 125.22,154.75 122.57,153.02 120.65,151.61 119.22,150.25 118.05,148.67 116.88,146.59 115.49,143.75 112.86,145.68 113.10,146.54 113.07,146.94 112.94,147.32 112.71,147.68 112.38,148.02 120.56,157.34 121.35,156.86 121.76,156.77 122.16,156.79 122.58,156.90">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1340021" type="priority" x="119.09" y="107.89" incLanes="-1340003#0_0 -1340003#0_1 1340000#2_0 :1340021_w1_0" intLanes=":1340021_0_0 :1340021_1_0 :1340021_2_0 :1340021_c0_0" shape="126.03,104.36 123.89,101.91 123.05,102.22 122.64,102.23 122.24,102.13 121.86,101.93 121.48,101.63 112.99,110.67 113.52,111.39 113.64,111.77 113.66,112.17 113.57,112.59 113.39,113.03 115.96,115.03 117.44,112.24 118.67,110.21 119.90,108.66 121.37,107.35 123.33,106.00">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1340030" type="priority" x="166.52" y="108.65" incLanes="-1340004#0_0 -1340004#0_1 1340000#3_0 :1340030_w1_0" intLanes=":1340030_0_0 :1340030_1_0 :1340030_2_0 :1340030_c0_0" shape="169.42,115.89 172.05,113.97 171.81,113.11 171.84,112.71 171.97,112.33 172.20,111.97 172.53,111.63 164.34,102.31 163.56,102.79 163.16,102.87 162.75,102.86 162.34,102.74 161.92,102.52 159.69,104.90 162.34,106.63 164.26,108.04 165.68,109.40 166.86,110.98 168.03,113.05">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1340035" type="priority" x="176.05" y="161.34" incLanes="-1340001#1_0 -1340001#1_1 1340001#0_0 1340001#0_1 :1340035_w1_0 :1340035_w0_0" intLanes=":1340035_0_0 :1340035_1_0 :1340035_c0_0 :1340035_c1_0" shape="173.27,167.23 181.75,158.19 178.84,155.45 170.35,164.49">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1340036" type="priority" x="257.08" y="237.38" incLanes="-1340001#2_0 -1340001#2_1 1340001#1_0 1340001#1_1 :1340036_w1_0 :1340036_w0_0" intLanes=":1340036_0_0 :1340036_1_0 :1340036_c0_0 :1340036_c1_0" shape="254.30,243.27 262.78,234.23 259.86,231.49 251.38,240.53">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1340037" type="dead_end" x="280.82" y="259.65" incLanes="1340001#2_0 1340001#2_1" intLanes="" shape="280.82,259.65 285.06,255.13 280.82,259.65"/>
    <junction id="1340039" type="priority" x="107.87" y="160.25" incLanes="1340002#0_0 1340002#0_1 -1340002#1_0 -1340002#1_1 :1340039_w1_0 :1340039_w0_0" intLanes=":1340039_0_0 :1340039_1_0 :1340039_c0_0 :1340039_c1_0" shape="113.47,163.58 105.27,154.27 102.27,156.91 110.46,166.23">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1340040" type="priority" x="62.04" y="200.55" incLanes="1340002#1_0 1340002#1_1 -1340002#2_0 -1340002#2_1 :1340040_w1_0 :1340040_w0_0" intLanes=":1340040_0_0 :1340040_1_0 :1340040_c0_0 :1340040_c1_0" shape="67.64,203.89 59.45,194.57 56.44,197.22 64.63,206.53">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1340041" type="dead_end" x="0.00" y="255.14" incLanes="1340002#2_0 1340002#2_1" intLanes="" shape="-0.00,255.14 4.10,259.79 0.00,255.14"/>
    <junction id="1340043" type="priority" x="108.86" y="98.29" incLanes="1340003#0_0 1340003#0_1 -1340003#1_0 -1340003#1_1 :1340043_w1_0 :1340043_w0_0" intLanes=":1340043_0_0 :1340043_1_0 :1340043_c0_0 :1340043_c1_0" shape="106.08,104.18 114.56,95.14 111.64,92.40 103.16,101.44">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1340044" type="dead_end" x="4.09" y="0.00" incLanes="1340003#1_0 1340003#1_1" intLanes="" shape="4.09,0.00 -0.15,4.52 4.09,0.00"/>
    <junction id="1340046" type="priority" x="177.05" y="99.39" incLanes="-1340004#1_0 -1340004#1_1 1340004#0_0 1340004#0_1 :1340046_w1_0 :1340046_w0_0" intLanes=":1340046_0_0 :1340046_1_0 :1340046_c0_0 :1340046_c1_0" shape="182.65,102.72 174.46,93.41 171.45,96.06 179.65,105.37">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1340047" type="priority" x="231.80" y="51.24" incLanes="-1340004#2_0 -1340004#2_1 1340004#1_0 1340004#1_1 :1340047_w1_0 :1340047_w0_0" intLanes=":1340047_0_0 :1340047_1_0 :1340047_c0_0 :1340047_c1_0" shape="237.40,54.57 229.21,45.26 226.20,47.91 234.39,57.22">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1340048" type="dead_end" x="284.92" y="4.51" incLanes="1340004#2_0 1340004#2_1" intLanes="" shape="284.92,4.51 280.82,-0.15 284.92,4.51"/>

    <connection from="-1340001#0" to="1340000#1" fromLane="1" toLane="0" via=":1340004_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1340001#1" to="-1340001#0" fromLane="1" toLane="1" via=":1340035_0_0" dir="s" state="M"/>
    <connection from="-1340001#2" to="-1340001#1" fromLane="1" toLane="1" via=":1340036_0_0" dir="s" state="M"/>
    <connection from="-1340002#0" to="1340000#2" fromLane="1" toLane="0" via=":1340013_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1340002#1" to="-1340002#0" fromLane="1" toLane="1" via=":1340039_1_0" dir="s" state="M"/>
    <connection from="-1340002#2" to="-1340002#1" fromLane="1" toLane="1" via=":1340040_1_0" dir="s" state="M"/>
    <connection from="-1340003#0" to="1340000#3" fromLane="1" toLane="0" via=":1340021_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1340003#1" to="-1340003#0" fromLane="1" toLane="1" via=":1340043_1_0" dir="s" state="M"/>
    <connection from="-1340004#0" to="1340000#4" fromLane="1" toLane="0" via=":1340030_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1340004#1" to="-1340004#0" fromLane="1" toLane="1" via=":1340046_0_0" dir="s" state="M"/>
    <connection from="-1340004#2" to="-1340004#1" fromLane="1" toLane="1" via=":1340047_0_0" dir="s" state="M"/>
    <connection from="1340000#1" to="1340002#0" fromLane="0" toLane="1" via=":1340013_0_0" dir="r" state="m"/>
    <connection from="1340000#1" to="1340000#2" fromLane="0" toLane="0" via=":1340013_1_0" dir="s" state="M"/>
    <connection from="1340000#2" to="1340003#0" fromLane="0" toLane="1" via=":1340021_1_0" dir="r" state="m"/>
    <connection from="1340000#2" to="1340000#3" fromLane="0" toLane="0" via=":1340021_2_0" dir="s" state="M"/>
    <connection from="1340000#3" to="1340004#0" fromLane="0" toLane="1" via=":1340030_1_0" dir="r" state="m"/>
    <connection from="1340000#3" to="1340000#4" fromLane="0" toLane="0" via=":1340030_2_0" dir="s" state="M"/>
    <connection from="1340000#4" to="1340001#0" fromLane="0" toLane="1" via=":1340004_1_0" dir="r" state="m"/>
    <connection from="1340000#4" to="1340000#1" fromLane="0" toLane="0" via=":1340004_2_0" dir="s" state="M"/>
    <connection from="1340001#0" to="1340001#1" fromLane="1" toLane="1" via=":1340035_1_0" dir="s" state="M"/>
    <connection from="1340001#1" to="1340001#2" fromLane="1" toLane="1" via=":1340036_1_0" dir="s" state="M"/>
    <connection from="1340002#0" to="1340002#1" fromLane="1" toLane="1" via=":1340039_0_0" dir="s" state="M"/>
    <connection from="1340002#1" to="1340002#2" fromLane="1" toLane="1" via=":1340040_0_0" dir="s" state="M"/>
    <connection from="1340003#0" to="1340003#1" fromLane="1" toLane="1" via=":1340043_0_0" dir="s" state="M"/>
    <connection from="1340004#0" to="1340004#1" fromLane="1" toLane="1" via=":1340046_1_0" dir="s" state="M"/>
    <connection from="1340004#1" to="1340004#2" fromLane="1" toLane="1" via=":1340047_1_0" dir="s" state="M"/>

    <connection from=":1340004_0" to="1340000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1340004_1" to="1340001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1340004_2" to="1340000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340013_0" to="1340002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1340013_1" to="1340000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340013_2" to="1340000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1340021_0" to="1340000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1340021_1" to="1340003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1340021_2" to="1340000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340030_0" to="1340000#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1340030_1" to="1340004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1340030_2" to="1340000#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340035_0" to="-1340001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340035_1" to="1340001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340036_0" to="-1340001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340036_1" to="1340001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340039_0" to="1340002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340039_1" to="-1340002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340040_0" to="1340002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340040_1" to="-1340002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340043_0" to="1340003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340043_1" to="-1340003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340046_0" to="-1340004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340046_1" to="1340004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340047_0" to="-1340004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1340047_1" to="1340004#2" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1340004_c0" to=":1340004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340001#0" to=":1340004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340004_w1" to=":1340004_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340004_w1" to="1340001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340013_c0" to=":1340013_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340002#0" to=":1340013_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340013_w1" to=":1340013_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340013_w1" to="1340002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340021_c0" to=":1340021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340003#0" to=":1340021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340021_w1" to=":1340021_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340021_w1" to="1340003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340030_c0" to=":1340030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340004#0" to=":1340030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340030_w1" to=":1340030_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340030_w1" to="1340004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340035_c0" to=":1340035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340035_c1" to=":1340035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340035_w0" to=":1340035_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340035_w0" to="-1340001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340001#1" to=":1340035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340035_w1" to=":1340035_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340035_w1" to="1340001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340001#0" to=":1340035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340036_c0" to=":1340036_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340036_c1" to=":1340036_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340036_w0" to=":1340036_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340036_w0" to="-1340001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340001#2" to=":1340036_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340036_w1" to=":1340036_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340036_w1" to="1340001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340001#1" to=":1340036_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340037_w0" to="-1340001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340001#2" to=":1340037_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340039_c0" to=":1340039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340039_c1" to=":1340039_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340039_w0" to=":1340039_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340039_w0" to="1340002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340002#0" to=":1340039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340039_w1" to=":1340039_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340039_w1" to="-1340002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340002#1" to=":1340039_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340040_c0" to=":1340040_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340040_c1" to=":1340040_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340040_w0" to=":1340040_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340040_w0" to="1340002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340002#1" to=":1340040_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340040_w1" to=":1340040_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340040_w1" to="-1340002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340002#2" to=":1340040_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340041_w0" to="-1340002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340002#2" to=":1340041_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340043_c0" to=":1340043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340043_c1" to=":1340043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340043_w0" to=":1340043_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340043_w0" to="1340003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340003#0" to=":1340043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340043_w1" to=":1340043_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340043_w1" to="-1340003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340003#1" to=":1340043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340044_w0" to="-1340003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340003#1" to=":1340044_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340046_c0" to=":1340046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340046_c1" to=":1340046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340046_w0" to=":1340046_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340046_w0" to="-1340004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340004#1" to=":1340046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340046_w1" to=":1340046_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340046_w1" to="1340004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340004#0" to=":1340046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340047_c0" to=":1340047_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340047_c1" to=":1340047_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340047_w0" to=":1340047_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340047_w0" to="-1340004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1340004#2" to=":1340047_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340047_w1" to=":1340047_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1340047_w1" to="1340004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340004#1" to=":1340047_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1340048_w0" to="-1340004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1340004#2" to=":1340048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1340004 1340013 1340021 1340030" edges="1340000#1 1340000#2 1340000#3 1340000#4"/>

</net>
