<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_15, osm/parma.osm cropped to bbox 10.3313880,44.7955330,10.3351930,44.7982330, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-605314.88,-4961112.49" convBoundary="0.00,0.00,279.33,278.04" origBoundary="10.331515,44.795623,10.335066,44.798143" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1390001_0" function="internal">
        <lane id=":1390001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.39" length="6.17" shape="164.70,147.74 163.86,147.83 162.81,148.49 161.55,149.72 160.08,151.53"/>
    </edge>
    <edge id=":1390001_1" function="internal">
        <lane id=":1390001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.39" length="6.17" shape="163.52,139.04 163.86,141.35 164.31,143.05 164.87,144.15 165.54,144.65"/>
    </edge>
    <edge id=":1390001_2" function="internal">
        <lane id=":1390001_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="13.31" shape="163.52,139.04 163.64,142.53 163.14,145.65 161.97,148.59 160.08,151.53"/>
    </edge>
    <edge id=":1390001_c0" function="crossing" crossingEdges="1390001#0 -1390001#0">
        <lane id=":1390001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="164.04,142.58 162.34,148.75" outlineShape="165.97,143.11 164.27,149.28 164.25,149.38 164.27,149.28 163.76,149.37 163.22,149.82 162.68,150.49 162.17,151.24 162.01,151.50 160.42,148.22 162.11,142.05 165.16,140.06 165.17,140.35 165.22,141.26 165.34,142.11 165.58,142.77"/>
    </edge>
    <edge id=":1390001_w0" function="walkingarea">
        <lane id=":1390001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="163.74,151.21 164.27,149.28 163.76,149.37 163.22,149.82 162.68,150.49 162.17,151.24 161.72,151.96"/>
    </edge>
    <edge id=":1390001_w1" function="walkingarea">
        <lane id=":1390001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="165.97,143.11 166.50,141.18 165.14,139.51 165.17,140.35 165.22,141.26 165.34,142.11 165.58,142.77"/>
    </edge>
    <edge id=":1390008_0" function="internal">
        <lane id=":1390008_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.41" length="6.21" shape="135.15,162.72 132.81,162.63 131.05,162.76 129.85,163.11 129.22,163.69"/>
    </edge>
    <edge id=":1390008_1" function="internal">
        <lane id=":1390008_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="13.34" shape="135.15,162.72 131.70,162.18 128.71,161.11 126.03,159.41 123.48,157.02"/>
    </edge>
    <edge id=":1390008_2" function="internal">
        <lane id=":1390008_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.39" length="6.20" shape="126.35,162.28 126.43,161.44 125.97,160.28 124.99,158.81 123.48,157.02"/>
    </edge>
    <edge id=":1390008_c0" function="crossing" crossingEdges="1390002#0 -1390002#0">
        <lane id=":1390008_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="131.54,162.60 125.80,159.78" outlineShape="130.66,164.40 124.92,161.57 124.92,161.05 124.59,160.44 124.03,159.77 123.38,159.13 123.17,158.93 126.69,157.98 132.43,160.81 133.84,164.15 133.55,164.10 132.63,163.99 131.77,163.96 131.07,164.08"/>
    </edge>
    <edge id=":1390008_w0" function="walkingarea">
        <lane id=":1390008_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="123.12,160.69 124.92,161.57 124.92,161.05 124.59,160.44 124.03,159.77 123.38,159.13 122.76,158.55"/>
    </edge>
    <edge id=":1390008_w1" function="walkingarea">
        <lane id=":1390008_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="130.66,164.40 132.45,165.28 134.38,164.23 133.55,164.10 132.63,163.99 131.77,163.96 131.07,164.08"/>
    </edge>
    <edge id=":1390014_0" function="internal">
        <lane id=":1390014_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.40" length="6.19" shape="115.58,127.57 116.42,127.58 117.55,127.06 118.96,125.99 120.65,124.38"/>
    </edge>
    <edge id=":1390014_1" function="internal">
        <lane id=":1390014_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.39" length="6.18" shape="115.66,136.36 115.61,134.02 115.38,132.27 114.96,131.10 114.35,130.52"/>
    </edge>
    <edge id=":1390014_2" function="internal">
        <lane id=":1390014_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="13.32" shape="115.66,136.36 115.98,132.88 116.88,129.84 118.41,127.06 120.65,124.38"/>
    </edge>
    <edge id=":1390014_c0" function="crossing" crossingEdges="1390003#0 -1390003#0">
        <lane id=":1390014_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="115.58,132.77 118.04,126.85" outlineShape="113.74,132.00 116.19,126.09 116.23,126.00 116.19,126.09 116.71,126.06 117.31,125.69 117.93,125.09 118.54,124.40 118.73,124.18 119.89,127.62 117.43,133.53 114.16,135.13 114.19,134.85 114.25,133.93 114.24,133.07 114.08,132.38"/>
    </edge>
    <edge id=":1390014_w0" function="walkingarea">
        <lane id=":1390014_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="116.96,124.24 116.19,126.09 116.71,126.06 117.31,125.69 117.93,125.09 118.54,124.40 119.08,123.75"/>
    </edge>
    <edge id=":1390014_w1" function="walkingarea">
        <lane id=":1390014_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="113.74,132.00 112.97,133.84 114.11,135.69 114.19,134.85 114.25,133.93 114.24,133.07 114.08,132.38"/>
    </edge>
    <edge id=":1390020_0" function="internal">
        <lane id=":1390020_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.39" length="6.19" shape="149.65,114.65 149.68,115.50 150.28,116.58 151.43,117.92 153.15,119.50"/>
    </edge>
    <edge id=":1390020_1" function="internal">
        <lane id=":1390020_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.40" length="6.19" shape="140.87,115.29 143.20,115.10 144.94,114.75 146.08,114.26 146.62,113.61"/>
    </edge>
    <edge id=":1390020_2" function="internal">
        <lane id=":1390020_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="13.33" shape="140.87,115.29 144.36,115.40 147.46,116.09 150.33,117.44 153.15,119.50"/>
    </edge>
    <edge id=":1390020_c0" function="crossing" crossingEdges="1390004#0 -1390004#0">
        <lane id=":1390020_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.46,114.99 150.51,117.06" outlineShape="145.11,113.09 151.16,115.17 151.25,115.20 151.16,115.17 151.22,115.69 151.63,116.25 152.27,116.84 152.99,117.40 153.23,117.56 149.86,118.96 143.81,116.88 142.00,113.72 142.29,113.73 143.21,113.73 144.07,113.66 144.74,113.46"/>
    </edge>
    <edge id=":1390020_w0" function="walkingarea">
        <lane id=":1390020_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="153.05,115.82 151.16,115.17 151.22,115.69 151.63,116.25 152.27,116.84 152.99,117.40 153.68,117.89"/>
    </edge>
    <edge id=":1390020_w1" function="walkingarea">
        <lane id=":1390020_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="145.11,113.09 143.21,112.44 141.44,113.70 142.29,113.73 143.21,113.73 144.07,113.66 144.74,113.46"/>
    </edge>
    <edge id=":1390026_0" function="internal">
        <lane id=":1390026_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="177.78,151.31 173.92,150.26"/>
    </edge>
    <edge id=":1390026_1" function="internal">
        <lane id=":1390026_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="174.76,147.17 178.62,148.22"/>
    </edge>
    <edge id=":1390026_c0" function="crossing" crossingEdges="1390001#1 -1390001#1">
        <lane id=":1390026_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="177.11,146.15 175.43,152.33" outlineShape="179.04,146.68 177.36,152.85 173.47,151.90 172.97,153.73 176.83,154.78 177.36,152.85 173.50,151.80 177.36,152.85 173.50,151.80 175.18,145.63"/>
    </edge>
    <edge id=":1390026_c1" function="crossing" crossingEdges="-1390001#0 1390001#0">
        <lane id=":1390026_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="175.43,152.33 177.11,146.15" outlineShape="173.50,151.80 175.18,145.63 179.04,146.68 179.57,144.75 175.71,143.70 175.21,145.53 179.04,146.68 177.36,152.85 177.33,152.95"/>
    </edge>
    <edge id=":1390026_w0" function="walkingarea">
        <lane id=":1390026_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="177.36,152.85 173.50,151.80 172.97,153.73 176.83,154.78 177.36,152.85 173.50,151.80"/>
    </edge>
    <edge id=":1390026_w1" function="walkingarea">
        <lane id=":1390026_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="175.18,145.63 179.04,146.68 179.57,144.75 175.71,143.70 175.18,145.63 179.04,146.68"/>
    </edge>
    <edge id=":1390027_0" function="internal">
        <lane id=":1390027_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="215.31,161.57 211.45,160.52"/>
    </edge>
    <edge id=":1390027_1" function="internal">
        <lane id=":1390027_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="212.29,157.43 216.15,158.48"/>
    </edge>
    <edge id=":1390027_c0" function="crossing" crossingEdges="1390001#2 -1390001#2">
        <lane id=":1390027_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="214.64,156.41 212.96,162.59" outlineShape="216.57,156.94 214.89,163.11 210.50,163.99 214.36,165.04 214.89,163.11 211.03,162.06 214.89,163.11 211.03,162.06 212.71,155.89 216.60,156.84 217.10,155.01 213.24,153.96"/>
    </edge>
    <edge id=":1390027_c1" function="crossing" crossingEdges="-1390001#1 1390001#1">
        <lane id=":1390027_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="212.96,162.59 214.64,156.41" outlineShape="211.03,162.06 212.74,155.79 216.57,156.94 217.10,155.01 213.24,153.96 212.71,155.89 216.57,156.94 214.89,163.11 214.36,165.04 214.89,163.11"/>
    </edge>
    <edge id=":1390027_w0" function="walkingarea">
        <lane id=":1390027_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="214.89,163.11 211.03,162.06 210.50,163.99 214.36,165.04 214.89,163.11 211.03,162.06"/>
    </edge>
    <edge id=":1390027_w1" function="walkingarea">
        <lane id=":1390027_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="212.71,155.89 216.57,156.94 217.10,155.01 213.24,153.96 212.71,155.89 216.57,156.94"/>
    </edge>
    <edge id=":1390028_w0" function="walkingarea">
        <lane id=":1390028_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="278.49,180.51 277.96,182.44 280.70,172.40 280.17,174.33"/>
    </edge>
    <edge id=":1390030_0" function="internal">
        <lane id=":1390030_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="125.03,172.21 123.26,175.80"/>
    </edge>
    <edge id=":1390030_1" function="internal">
        <lane id=":1390030_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="120.39,174.39 122.16,170.80"/>
    </edge>
    <edge id=":1390030_c0" function="crossing" crossingEdges="-1390002#0 1390002#0">
        <lane id=":1390030_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="119.84,171.89 125.58,174.71" outlineShape="120.72,170.09 126.46,172.92 126.49,177.39 128.26,173.80 126.46,172.92 124.70,176.51 126.46,172.92 124.70,176.51 118.96,173.68 120.72,170.09 118.93,169.21 117.16,172.80"/>
    </edge>
    <edge id=":1390030_c1" function="crossing" crossingEdges="1390002#1 -1390002#1">
        <lane id=":1390030_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="125.58,174.71 119.84,171.89" outlineShape="124.70,176.51 118.87,173.64 118.93,169.21 117.16,172.80 118.96,173.68 120.72,170.09 126.46,172.92 128.26,173.80 126.46,172.92"/>
    </edge>
    <edge id=":1390030_w0" function="walkingarea">
        <lane id=":1390030_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="126.46,172.92 124.70,176.51 126.49,177.39 128.26,173.80 126.46,172.92 124.70,176.51"/>
    </edge>
    <edge id=":1390030_w1" function="walkingarea">
        <lane id=":1390030_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="118.96,173.68 120.72,170.09 118.93,169.21 117.16,172.80 118.96,173.68 120.72,170.09"/>
    </edge>
    <edge id=":1390031_0" function="internal">
        <lane id=":1390031_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="106.34,210.18 104.57,213.77"/>
    </edge>
    <edge id=":1390031_1" function="internal">
        <lane id=":1390031_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="101.70,212.36 103.47,208.77"/>
    </edge>
    <edge id=":1390031_c0" function="crossing" crossingEdges="-1390002#1 1390002#1">
        <lane id=":1390031_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="101.15,209.86 106.89,212.68" outlineShape="102.03,208.06 107.86,210.93 107.80,215.36 109.57,211.77 107.77,210.89 106.01,214.48 100.27,211.65 98.47,210.77 100.27,211.65"/>
    </edge>
    <edge id=":1390031_c1" function="crossing" crossingEdges="1390002#2 -1390002#2">
        <lane id=":1390031_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="106.89,212.68 101.15,209.86" outlineShape="106.01,214.48 100.27,211.65 102.03,208.06 100.27,211.65 102.03,208.06 107.77,210.89 106.01,214.48 106.10,214.52"/>
    </edge>
    <edge id=":1390031_w0" function="walkingarea">
        <lane id=":1390031_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="107.77,210.89 106.01,214.48 107.80,215.36 109.57,211.77 107.77,210.89 106.01,214.48"/>
    </edge>
    <edge id=":1390031_w1" function="walkingarea">
        <lane id=":1390031_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="100.27,211.65 102.03,208.06 100.24,207.18 98.47,210.77 100.27,211.65 102.03,208.06"/>
    </edge>
    <edge id=":1390032_w0" function="walkingarea">
        <lane id=":1390032_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="68.27,276.63 66.47,275.74 75.81,280.34 74.01,279.45"/>
    </edge>
    <edge id=":1390034_0" function="internal">
        <lane id=":1390034_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="105.54,126.87 101.84,125.34"/>
    </edge>
    <edge id=":1390034_1" function="internal">
        <lane id=":1390034_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="103.06,122.39 106.76,123.91"/>
    </edge>
    <edge id=":1390034_c0" function="crossing" crossingEdges="-1390003#0 1390003#0">
        <lane id=":1390034_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="105.52,121.67 103.08,127.59" outlineShape="107.37,122.44 104.93,128.35 100.47,128.67 104.16,130.20 104.89,128.44 101.23,126.82 103.67,120.91 104.44,119.06 103.68,120.91"/>
    </edge>
    <edge id=":1390034_c1" function="crossing" crossingEdges="1390003#1 -1390003#1">
        <lane id=":1390034_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.08,127.59 105.52,121.67" outlineShape="101.23,126.82 103.68,120.91 108.13,120.59 104.44,119.06 103.68,120.91 107.37,122.44 103.67,120.91 107.37,122.44 104.92,128.35"/>
    </edge>
    <edge id=":1390034_w0" function="walkingarea">
        <lane id=":1390034_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="104.92,128.35 101.23,126.82 100.46,128.67 104.16,130.20 104.93,128.35 101.23,126.82"/>
    </edge>
    <edge id=":1390034_w1" function="walkingarea">
        <lane id=":1390034_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="103.67,120.91 107.37,122.44 108.13,120.59 104.44,119.06 103.68,120.91 107.37,122.44"/>
    </edge>
    <edge id=":1390035_0" function="internal">
        <lane id=":1390035_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="65.51,110.31 61.81,108.78"/>
    </edge>
    <edge id=":1390035_1" function="internal">
        <lane id=":1390035_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="63.03,105.83 66.73,107.36"/>
    </edge>
    <edge id=":1390035_c0" function="crossing" crossingEdges="-1390003#1 1390003#1">
        <lane id=":1390035_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="65.49,105.11 63.05,111.03" outlineShape="67.34,105.88 64.89,111.79 61.20,110.26 64.90,111.79 61.20,110.26 63.65,104.35 67.38,105.79 68.11,104.03 64.41,102.50 63.64,104.35"/>
    </edge>
    <edge id=":1390035_c1" function="crossing" crossingEdges="1390003#2 -1390003#2">
        <lane id=":1390035_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="63.05,111.03 65.49,105.11" outlineShape="61.20,110.26 63.64,104.35 68.11,104.03 64.41,102.50 63.68,104.26 67.34,105.88 64.90,111.79 64.13,113.64 64.89,111.79"/>
    </edge>
    <edge id=":1390035_w0" function="walkingarea">
        <lane id=":1390035_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="64.90,111.79 61.20,110.26 60.43,112.11 64.13,113.64 64.89,111.79 61.20,110.26"/>
    </edge>
    <edge id=":1390035_w1" function="walkingarea">
        <lane id=":1390035_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="63.65,104.35 67.34,105.88 68.11,104.03 64.41,102.50 63.64,104.35 67.34,105.88"/>
    </edge>
    <edge id=":1390036_w0" function="walkingarea">
        <lane id=":1390036_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1.22,78.53 1.99,76.68 -1.99,86.30 -1.22,84.45"/>
    </edge>
    <edge id=":1390038_0" function="internal">
        <lane id=":1390038_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="154.04,101.89 152.74,105.67"/>
    </edge>
    <edge id=":1390038_1" function="internal">
        <lane id=":1390038_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="149.71,104.63 151.02,100.85"/>
    </edge>
    <edge id=":1390038_c0" function="crossing" crossingEdges="1390004#1 -1390004#1">
        <lane id=":1390038_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="148.85,102.22 154.91,104.30" outlineShape="149.51,100.33 155.56,102.41 154.25,106.19 156.14,106.85 157.45,103.06 155.65,102.44 154.25,106.19 148.20,104.11 149.51,100.33 147.61,99.68 146.31,103.45 148.20,104.11"/>
    </edge>
    <edge id=":1390038_c1" function="crossing" crossingEdges="-1390004#0 1390004#0">
        <lane id=":1390038_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.90,104.30 148.86,102.22" outlineShape="154.25,106.19 148.20,104.11 149.51,100.33 148.20,104.11 149.51,100.33 155.56,102.41"/>
    </edge>
    <edge id=":1390038_w0" function="walkingarea">
        <lane id=":1390038_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="155.56,102.41 154.25,106.19 156.14,106.85 157.45,103.06 155.56,102.41 154.25,106.19"/>
    </edge>
    <edge id=":1390038_w1" function="walkingarea">
        <lane id=":1390038_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="148.20,104.11 149.51,100.33 147.61,99.68 146.31,103.45 148.20,104.11 149.51,100.33"/>
    </edge>
    <edge id=":1390039_0" function="internal">
        <lane id=":1390039_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="179.07,29.17 177.77,32.95"/>
    </edge>
    <edge id=":1390039_1" function="internal">
        <lane id=":1390039_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="174.75,31.91 176.05,28.13"/>
    </edge>
    <edge id=":1390039_c0" function="crossing" crossingEdges="1390004#2 -1390004#2">
        <lane id=":1390039_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.88,29.50 179.94,31.58" outlineShape="174.53,27.61 180.59,29.69 179.28,33.47 181.18,34.12 182.48,30.34 180.68,29.72 179.28,33.47 173.23,31.39 174.53,27.61 172.64,26.96 171.34,30.74 173.23,31.39"/>
    </edge>
    <edge id=":1390039_c1" function="crossing" crossingEdges="-1390004#1 1390004#1">
        <lane id=":1390039_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="179.94,31.58 173.88,29.50" outlineShape="179.28,33.47 173.23,31.39 172.64,26.96 171.34,30.74 173.23,31.39 174.54,27.61 173.23,31.39 174.54,27.61 180.59,29.69 179.38,33.51 181.18,34.12 182.48,30.34"/>
    </edge>
    <edge id=":1390039_w0" function="walkingarea">
        <lane id=":1390039_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="180.59,29.69 179.28,33.47 181.18,34.12 182.48,30.34 180.59,29.69 179.29,33.47"/>
    </edge>
    <edge id=":1390039_w1" function="walkingarea">
        <lane id=":1390039_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="173.23,31.39 174.53,27.61 172.64,26.96 171.34,30.74 173.23,31.39 174.54,27.61"/>
    </edge>
    <edge id=":1390040_w0" function="walkingarea">
        <lane id=":1390040_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="190.45,1.04 192.34,1.69 182.50,-1.69 184.39,-1.04"/>
    </edge>

    <edge id="-1390001#0" from="1390026" to="1390001" name="Via roundabout 15 2" priority="3" type="highway.residential" shape="176.27,149.24 168.52,147.13 162.73,145.54">
        <lane id="-1390001#0_0" index="0" allow="pedestrian" speed="8.33" length="9.56" width="2.00" shape="173.24,152.77 167.41,151.18 164.01,150.25"/>
        <lane id="-1390001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.56" shape="173.92,150.26 168.10,148.67 164.70,147.74"/>
    </edge>
    <edge id="-1390001#1" from="1390027" to="1390026" name="Via roundabout 15 2" priority="3" type="highway.residential">
        <lane id="-1390001#1_0" index="0" allow="pedestrian" speed="8.33" length="34.91" width="2.00" shape="210.76,163.02 177.09,153.82"/>
        <lane id="-1390001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="34.91" shape="211.45,160.52 177.78,151.31"/>
    </edge>
    <edge id="-1390001#2" from="1390028" to="1390027" name="Via roundabout 15 2" priority="3" type="highway.residential">
        <lane id="-1390001#2_0" index="0" allow="pedestrian" speed="8.33" length="65.94" width="2.00" shape="278.22,181.47 214.62,164.08"/>
        <lane id="-1390001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.94" shape="278.91,178.96 215.31,161.57"/>
    </edge>
    <edge id="-1390002#0" from="1390030" to="1390008" name="Via roundabout 15 3" priority="3" type="highway.residential" shape="122.71,173.30 126.25,166.11 128.90,160.73">
        <lane id="-1390002#0_0" index="0" allow="pedestrian" speed="8.33" length="9.50" width="2.00" shape="119.83,169.65 122.48,164.25 124.02,161.13"/>
        <lane id="-1390002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.50" shape="122.16,170.80 124.81,165.40 126.35,162.28"/>
    </edge>
    <edge id="-1390002#1" from="1390031" to="1390030" name="Via roundabout 15 3" priority="3" type="highway.residential">
        <lane id="-1390002#1_0" index="0" allow="pedestrian" speed="8.33" length="38.32" width="2.00" shape="101.14,207.62 118.06,173.24"/>
        <lane id="-1390002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="38.32" shape="103.47,208.77 120.39,174.39"/>
    </edge>
    <edge id="-1390002#2" from="1390032" to="1390031" name="Via roundabout 15 3" priority="3" type="highway.residential">
        <lane id="-1390002#2_0" index="0" allow="pedestrian" speed="8.33" length="72.43" width="2.00" shape="67.37,276.18 99.37,211.21"/>
        <lane id="-1390002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.43" shape="69.70,277.33 101.70,212.36"/>
    </edge>
    <edge id="-1390003#0" from="1390034" to="1390014" name="Via roundabout 15 4" priority="3" type="highway.residential" shape="104.30,124.63 111.71,127.69 117.27,130.00">
        <lane id="-1390003#0_0" index="0" allow="pedestrian" speed="8.33" length="9.55" width="2.00" shape="107.75,121.51 113.32,123.81 116.58,125.16"/>
        <lane id="-1390003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.55" shape="106.76,123.91 112.32,126.21 115.58,127.57"/>
    </edge>
    <edge id="-1390003#1" from="1390035" to="1390034" name="Via roundabout 15 4" priority="3" type="highway.residential">
        <lane id="-1390003#1_0" index="0" allow="pedestrian" speed="8.33" length="39.32" width="2.00" shape="67.72,104.95 104.06,119.98"/>
        <lane id="-1390003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="39.32" shape="66.73,107.36 103.06,122.39"/>
    </edge>
    <edge id="-1390003#2" from="1390036" to="1390035" name="Via roundabout 15 4" priority="3" type="highway.residential">
        <lane id="-1390003#2_0" index="0" allow="pedestrian" speed="8.33" length="67.55" width="2.00" shape="1.61,77.61 64.03,103.42"/>
        <lane id="-1390003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.55" shape="0.61,80.01 63.03,105.83"/>
    </edge>
    <edge id="-1390004#0" from="1390038" to="1390020" name="Via roundabout 15 5" priority="3" type="highway.residential" shape="151.88,103.26 149.27,110.82 147.32,116.50">
        <lane id="-1390004#0_0" index="0" allow="pedestrian" speed="8.33" length="9.50" width="2.00" shape="155.20,106.52 153.24,112.19 152.11,115.50"/>
        <lane id="-1390004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.50" shape="152.74,105.67 150.78,111.34 149.65,114.65"/>
    </edge>
    <edge id="-1390004#1" from="1390039" to="1390038" name="Via roundabout 15 5" priority="3" type="highway.residential">
        <lane id="-1390004#1_0" index="0" allow="pedestrian" speed="8.33" length="72.91" width="2.00" shape="180.23,33.80 156.50,102.74"/>
        <lane id="-1390004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.91" shape="177.77,32.95 154.04,101.89"/>
    </edge>
    <edge id="-1390004#2" from="1390040" to="1390039" name="Via roundabout 15 5" priority="3" type="highway.residential">
        <lane id="-1390004#2_0" index="0" allow="pedestrian" speed="8.33" length="30.30" width="2.00" shape="191.39,1.37 181.53,30.02"/>
        <lane id="-1390004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.30" shape="188.93,0.52 179.07,29.17"/>
    </edge>
    <edge id="1390000#1" from="1390001" to="1390008" name="Rotatoria Via roundabout 15 1" priority="10" type="highway.tertiary" spreadType="center" shape="162.73,145.54 160.41,151.09 156.78,155.90 152.07,159.66 146.57,162.13 140.63,163.16 134.61,162.68 128.90,160.73">
        <lane id="1390000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="29.06" shape="160.08,151.53 156.78,155.90 152.07,159.66 146.57,162.13 140.63,163.16 135.15,162.72"/>
    </edge>
    <edge id="1390000#2" from="1390008" to="1390014" name="Rotatoria Via roundabout 15 1" priority="10" type="highway.tertiary" spreadType="center" shape="128.90,160.73 123.86,157.43 119.80,152.97 116.98,147.66 115.57,141.80 115.67,135.79 117.27,130.00">
        <lane id="1390000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="22.96" shape="123.48,157.02 119.80,152.97 116.98,147.66 115.57,141.80 115.66,136.36"/>
    </edge>
    <edge id="1390000#3" from="1390014" to="1390020" name="Rotatoria Via roundabout 15 1" priority="10" type="highway.tertiary" spreadType="center" shape="117.27,130.00 120.27,124.77 124.47,120.46 129.61,117.32 135.39,115.55 141.41,115.27 147.32,116.50">
        <lane id="1390000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="23.03" shape="120.65,124.38 124.47,120.46 129.61,117.32 135.39,115.55 140.87,115.29"/>
    </edge>
    <edge id="1390000#4" from="1390020" to="1390001" name="Rotatoria Via roundabout 15 1" priority="10" type="highway.tertiary" spreadType="center" shape="147.32,116.50 152.73,119.14 157.32,123.05 160.79,127.98 162.92,133.61 163.58,139.59 162.73,145.54">
        <lane id="1390000#4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="22.98" shape="153.15,119.50 157.32,123.05 160.79,127.98 162.92,133.61 163.52,139.04"/>
    </edge>
    <edge id="1390001#0" from="1390001" to="1390026" name="Via roundabout 15 2" priority="3" type="highway.residential" shape="162.73,145.54 168.52,147.13 176.27,149.24">
        <lane id="1390001#0_0" index="0" allow="pedestrian" speed="8.33" length="9.55" width="2.00" shape="166.23,142.15 169.63,143.08 175.44,144.66"/>
        <lane id="1390001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.55" shape="165.54,144.65 168.94,145.59 174.76,147.17"/>
    </edge>
    <edge id="1390001#1" from="1390026" to="1390027" name="Via roundabout 15 2" priority="3" type="highway.residential">
        <lane id="1390001#1_0" index="0" allow="pedestrian" speed="8.33" length="34.91" width="2.00" shape="179.31,145.72 212.98,154.92"/>
        <lane id="1390001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="34.91" shape="178.62,148.22 212.29,157.43"/>
    </edge>
    <edge id="1390001#2" from="1390027" to="1390028" name="Via roundabout 15 2" priority="3" type="highway.residential">
        <lane id="1390001#2_0" index="0" allow="pedestrian" speed="8.33" length="65.94" width="2.00" shape="216.84,155.98 280.44,173.37"/>
        <lane id="1390001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="65.94" shape="216.15,158.48 279.75,175.88"/>
    </edge>
    <edge id="1390002#0" from="1390008" to="1390030" name="Via roundabout 15 3" priority="3" type="highway.residential" shape="128.90,160.73 126.25,166.11 122.71,173.30">
        <lane id="1390002#0_0" index="0" allow="pedestrian" speed="8.33" length="9.50" width="2.00" shape="131.56,164.84 130.02,167.97 127.36,173.36"/>
        <lane id="1390002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.50" shape="129.22,163.69 127.69,166.82 125.03,172.21"/>
    </edge>
    <edge id="1390002#1" from="1390030" to="1390031" name="Via roundabout 15 3" priority="3" type="highway.residential">
        <lane id="1390002#1_0" index="0" allow="pedestrian" speed="8.33" length="38.32" width="2.00" shape="125.59,176.95 108.67,211.33"/>
        <lane id="1390002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="38.32" shape="123.26,175.80 106.34,210.18"/>
    </edge>
    <edge id="1390002#2" from="1390031" to="1390032" name="Via roundabout 15 3" priority="3" type="highway.residential">
        <lane id="1390002#2_0" index="0" allow="pedestrian" speed="8.33" length="72.43" width="2.00" shape="106.90,214.92 74.91,279.90"/>
        <lane id="1390002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.43" shape="104.57,213.77 72.58,278.75"/>
    </edge>
    <edge id="1390003#0" from="1390014" to="1390034" name="Via roundabout 15 4" priority="3" type="highway.residential" shape="117.27,130.00 111.71,127.69 104.30,124.63">
        <lane id="1390003#0_0" index="0" allow="pedestrian" speed="8.33" length="9.54" width="2.00" shape="113.35,132.92 110.10,131.57 104.55,129.28"/>
        <lane id="1390003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.54" shape="114.35,130.52 111.10,129.17 105.54,126.87"/>
    </edge>
    <edge id="1390003#1" from="1390034" to="1390035" name="Via roundabout 15 4" priority="3" type="highway.residential">
        <lane id="1390003#1_0" index="0" allow="pedestrian" speed="8.33" length="39.32" width="2.00" shape="100.85,127.75 64.51,112.72"/>
        <lane id="1390003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="39.32" shape="101.84,125.34 65.51,110.31"/>
    </edge>
    <edge id="1390003#2" from="1390035" to="1390036" name="Via roundabout 15 4" priority="3" type="highway.residential">
        <lane id="1390003#2_0" index="0" allow="pedestrian" speed="8.33" length="67.55" width="2.00" shape="60.82,111.19 -1.61,85.37"/>
        <lane id="1390003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="67.55" shape="61.81,108.78 -0.61,82.97"/>
    </edge>
    <edge id="1390004#0" from="1390020" to="1390038" name="Via roundabout 15 5" priority="3" type="highway.residential" shape="147.32,116.50 149.27,110.82 151.88,103.26">
        <lane id="1390004#0_0" index="0" allow="pedestrian" speed="8.33" length="9.51" width="2.00" shape="144.16,112.77 145.30,109.45 147.26,103.78"/>
        <lane id="1390004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="9.51" shape="146.62,113.61 147.76,110.30 149.71,104.63"/>
    </edge>
    <edge id="1390004#1" from="1390038" to="1390039" name="Via roundabout 15 5" priority="3" type="highway.residential">
        <lane id="1390004#1_0" index="0" allow="pedestrian" speed="8.33" length="72.91" width="2.00" shape="148.56,100.00 172.29,31.06"/>
        <lane id="1390004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="72.91" shape="151.02,100.85 174.75,31.91"/>
    </edge>
    <edge id="1390004#2" from="1390039" to="1390040" name="Via roundabout 15 5" priority="3" type="highway.residential">
        <lane id="1390004#2_0" index="0" allow="pedestrian" speed="8.33" length="30.30" width="2.00" shape="173.59,27.28 183.45,-1.37"/>
        <lane id="1390004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.30" shape="176.05,28.13 185.91,-0.52"/>
    </edge>

    <junction id="1390001" type="priority" x="162.73" y="145.54" incLanes="-1390001#0_0 -1390001#0_1 1390000#4_0 :1390001_w1_0" intLanes=":1390001_0_0 :1390001_1_0 :1390001_2_0 :1390001_c0_0" shape="163.74,151.21 166.50,141.18 165.83,140.83 165.58,140.54 165.38,140.19 165.24,139.76 165.15,139.27 161.88,138.81 162.14,141.52 162.17,143.60 161.89,145.31 161.25,146.92 160.16,148.69 158.56,150.88 161.60,152.17 162.27,151.49 162.62,151.29 162.98,151.17 163.36,151.15">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1390008" type="priority" x="128.90" y="160.73" incLanes="1390000#1_0 -1390002#0_0 -1390002#0_1 :1390008_w1_0" intLanes=":1390008_0_0 :1390008_1_0 :1390008_2_0 :1390008_c0_0" shape="134.62,164.29 135.68,161.16 132.96,160.90 130.91,160.54 129.27,159.95 127.81,159.02 126.26,157.63 124.39,155.64 122.57,158.39 123.12,159.18 123.26,159.57 123.30,159.95 123.26,160.32 123.12,160.69 132.45,165.28 132.94,164.67 133.27,164.47 133.66,164.34 134.11,164.28">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1390014" type="priority" x="117.27" y="130.00" incLanes="-1390003#0_0 -1390003#0_1 1390000#2_0 :1390014_w1_0" intLanes=":1390014_0_0 :1390014_1_0 :1390014_2_0 :1390014_c0_0" shape="122.08,125.21 119.22,123.56 118.47,124.15 118.09,124.30 117.72,124.37 117.34,124.35 116.96,124.24 112.97,133.84 113.59,134.28 113.81,134.60 113.96,134.98 114.04,135.42 114.07,135.92 117.25,136.79 117.34,134.07 117.58,132.00 118.06,130.33 118.90,128.81 120.21,127.19">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1390020" type="priority" x="147.32" y="116.50" incLanes="-1390004#0_0 -1390004#0_1 1390000#3_0 :1390020_w1_0" intLanes=":1390020_0_0 :1390020_1_0 :1390020_2_0 :1390020_c0_0" shape="152.42,120.98 153.88,118.02 153.24,117.31 153.06,116.95 152.97,116.58 152.96,116.20 153.05,115.82 143.21,112.44 142.81,113.10 142.51,113.33 142.14,113.51 141.71,113.62 141.20,113.68 140.54,116.91 143.27,116.83 145.35,116.93 147.04,117.31 148.61,118.05 150.32,119.25">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1390026" type="priority" x="176.27" y="149.24" incLanes="-1390001#1_0 -1390001#1_1 1390001#0_0 1390001#0_1 :1390026_w1_0 :1390026_w0_0" intLanes=":1390026_0_0 :1390026_1_0 :1390026_c0_0 :1390026_c1_0" shape="176.83,154.78 179.57,144.75 175.71,143.70 172.97,153.73">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1390027" type="priority" x="213.80" y="159.50" incLanes="-1390001#2_0 -1390001#2_1 1390001#1_0 1390001#1_1 :1390027_w1_0 :1390027_w0_0" intLanes=":1390027_0_0 :1390027_1_0 :1390027_c0_0 :1390027_c1_0" shape="214.36,165.04 217.10,155.01 213.24,153.96 210.50,163.99">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1390028" type="dead_end" x="279.33" y="177.42" incLanes="1390001#2_0 1390001#2_1" intLanes="" shape="279.33,177.42 280.70,172.40 279.33,177.42"/>
    <junction id="1390030" type="priority" x="122.71" y="173.30" incLanes="1390002#0_0 1390002#0_1 -1390002#1_0 -1390002#1_1 :1390030_w1_0 :1390030_w0_0" intLanes=":1390030_0_0 :1390030_1_0 :1390030_c0_0 :1390030_c1_0" shape="128.26,173.80 118.93,169.21 117.16,172.80 126.49,177.39">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1390031" type="priority" x="104.02" y="211.27" incLanes="1390002#1_0 1390002#1_1 -1390002#2_0 -1390002#2_1 :1390031_w1_0 :1390031_w0_0" intLanes=":1390031_0_0 :1390031_1_0 :1390031_c0_0 :1390031_c1_0" shape="109.57,211.77 100.24,207.18 98.47,210.77 107.80,215.36">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1390032" type="dead_end" x="71.14" y="278.04" incLanes="1390002#2_0 1390002#2_1" intLanes="" shape="71.14,278.04 75.81,280.34 71.14,278.04"/>
    <junction id="1390034" type="priority" x="104.30" y="124.63" incLanes="1390003#0_0 1390003#0_1 -1390003#1_0 -1390003#1_1 :1390034_w1_0 :1390034_w0_0" intLanes=":1390034_0_0 :1390034_1_0 :1390034_c0_0 :1390034_c1_0" shape="104.16,130.20 108.13,120.59 104.44,119.06 100.46,128.67">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1390035" type="priority" x="64.27" y="108.07" incLanes="1390003#1_0 1390003#1_1 -1390003#2_0 -1390003#2_1 :1390035_w1_0 :1390035_w0_0" intLanes=":1390035_0_0 :1390035_1_0 :1390035_c0_0 :1390035_c1_0" shape="64.13,113.64 68.11,104.03 64.41,102.50 60.43,112.11">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1390036" type="dead_end" x="0.00" y="81.49" incLanes="1390003#2_0 1390003#2_1" intLanes="" shape="-0.00,81.49 -1.99,86.30 -0.00,81.49"/>
    <junction id="1390038" type="priority" x="151.88" y="103.26" incLanes="-1390004#1_0 -1390004#1_1 1390004#0_0 1390004#0_1 :1390038_w1_0 :1390038_w0_0" intLanes=":1390038_0_0 :1390038_1_0 :1390038_c0_0 :1390038_c1_0" shape="157.45,103.06 147.61,99.68 146.31,103.45 156.14,106.85">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1390039" type="priority" x="176.91" y="30.54" incLanes="-1390004#2_0 -1390004#2_1 1390004#1_0 1390004#1_1 :1390039_w1_0 :1390039_w0_0" intLanes=":1390039_0_0 :1390039_1_0 :1390039_c0_0 :1390039_c1_0" shape="182.48,30.34 172.64,26.96 171.34,30.74 181.18,34.12">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1390040" type="dead_end" x="187.42" y="0.00" incLanes="1390004#2_0 1390004#2_1" intLanes="" shape="187.42,0.00 182.50,-1.69 187.42,0.00"/>

    <connection from="-1390001#0" to="1390000#1" fromLane="1" toLane="0" via=":1390001_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1390001#1" to="-1390001#0" fromLane="1" toLane="1" via=":1390026_0_0" dir="s" state="M"/>
    <connection from="-1390001#2" to="-1390001#1" fromLane="1" toLane="1" via=":1390027_0_0" dir="s" state="M"/>
    <connection from="-1390002#0" to="1390000#2" fromLane="1" toLane="0" via=":1390008_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1390002#1" to="-1390002#0" fromLane="1" toLane="1" via=":1390030_1_0" dir="s" state="M"/>
    <connection from="-1390002#2" to="-1390002#1" fromLane="1" toLane="1" via=":1390031_1_0" dir="s" state="M"/>
    <connection from="-1390003#0" to="1390000#3" fromLane="1" toLane="0" via=":1390014_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1390003#1" to="-1390003#0" fromLane="1" toLane="1" via=":1390034_1_0" dir="s" state="M"/>
    <connection from="-1390003#2" to="-1390003#1" fromLane="1" toLane="1" via=":1390035_1_0" dir="s" state="M"/>
    <connection from="-1390004#0" to="1390000#4" fromLane="1" toLane="0" via=":1390020_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1390004#1" to="-1390004#0" fromLane="1" toLane="1" via=":1390038_0_0" dir="s" state="M"/>
    <connection from="-1390004#2" to="-1390004#1" fromLane="1" toLane="1" via=":1390039_0_0" dir="s" state="M"/>
    <connection from="1390000#1" to="1390002#0" fromLane="0" toLane="1" via=":1390008_0_0" dir="r" state="m"/>
    <connection from="1390000#1" to="1390000#2" fromLane="0" toLane="0" via=":1390008_1_0" dir="s" state="M"/>
    <connection from="1390000#2" to="1390003#0" fromLane="0" toLane="1" via=":1390014_1_0" dir="r" state="m"/>
    <connection from="1390000#2" to="1390000#3" fromLane="0" toLane="0" via=":1390014_2_0" dir="s" state="M"/>
    <connection from="1390000#3" to="1390004#0" fromLane="0" toLane="1" via=":1390020_1_0" dir="r" state="m"/>
    <connection from="1390000#3" to="1390000#4" fromLane="0" toLane="0" via=":1390020_2_0" dir="s" state="M"/>
    <connection from="1390000#4" to="1390001#0" fromLane="0" toLane="1" via=":1390001_1_0" dir="r" state="m"/>
    <connection from="1390000#4" to="1390000#1" fromLane="0" toLane="0" via=":1390001_2_0" dir="s" state="M"/>
    <connection from="1390001#0" to="1390001#1" fromLane="1" toLane="1" via=":1390026_1_0" dir="s" state="M"/>
    <connection from="1390001#1" to="1390001#2" fromLane="1" toLane="1" via=":1390027_1_0" dir="s" state="M"/>
    <connection from="1390002#0" to="1390002#1" fromLane="1" toLane="1" via=":1390030_0_0" dir="s" state="M"/>
    <connection from="1390002#1" to="1390002#2" fromLane="1" toLane="1" via=":1390031_0_0" dir="s" state="M"/>
    <connection from="1390003#0" to="1390003#1" fromLane="1" toLane="1" via=":1390034_0_0" dir="s" state="M"/>
    <connection from="1390003#1" to="1390003#2" fromLane="1" toLane="1" via=":1390035_0_0" dir="s" state="M"/>
    <connection from="1390004#0" to="1390004#1" fromLane="1" toLane="1" via=":1390038_1_0" dir="s" state="M"/>
    <connection from="1390004#1" to="1390004#2" fromLane="1" toLane="1" via=":1390039_1_0" dir="s" state="M"/>

    <connection from=":1390001_0" to="1390000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1390001_1" to="1390001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1390001_2" to="1390000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390008_0" to="1390002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1390008_1" to="1390000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390008_2" to="1390000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1390014_0" to="1390000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1390014_1" to="1390003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1390014_2" to="1390000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390020_0" to="1390000#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1390020_1" to="1390004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1390020_2" to="1390000#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390026_0" to="-1390001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390026_1" to="1390001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390027_0" to="-1390001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390027_1" to="1390001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390030_0" to="1390002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390030_1" to="-1390002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390031_0" to="1390002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390031_1" to="-1390002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390034_0" to="1390003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390034_1" to="-1390003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390035_0" to="1390003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390035_1" to="-1390003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390038_0" to="-1390004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390038_1" to="1390004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390039_0" to="-1390004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1390039_1" to="1390004#2" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1390001_c0" to=":1390001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390001#0" to=":1390001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390001_w1" to=":1390001_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390001_w1" to="1390001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390008_c0" to=":1390008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390002#0" to=":1390008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390008_w1" to=":1390008_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390008_w1" to="1390002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390014_c0" to=":1390014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390003#0" to=":1390014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390014_w1" to=":1390014_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390014_w1" to="1390003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390020_c0" to=":1390020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390004#0" to=":1390020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390020_w1" to=":1390020_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390020_w1" to="1390004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390026_c0" to=":1390026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390026_c1" to=":1390026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390026_w0" to=":1390026_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390026_w0" to="-1390001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390001#1" to=":1390026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390026_w1" to=":1390026_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390026_w1" to="1390001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390001#0" to=":1390026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390027_c0" to=":1390027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390027_c1" to=":1390027_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390027_w0" to=":1390027_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390027_w0" to="-1390001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390001#2" to=":1390027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390027_w1" to=":1390027_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390027_w1" to="1390001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390001#1" to=":1390027_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390028_w0" to="-1390001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390001#2" to=":1390028_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390030_c0" to=":1390030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390030_c1" to=":1390030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390030_w0" to=":1390030_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390030_w0" to="1390002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390002#0" to=":1390030_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390030_w1" to=":1390030_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390030_w1" to="-1390002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390002#1" to=":1390030_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390031_c0" to=":1390031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390031_c1" to=":1390031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390031_w0" to=":1390031_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390031_w0" to="1390002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390002#1" to=":1390031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390031_w1" to=":1390031_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390031_w1" to="-1390002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390002#2" to=":1390031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390032_w0" to="-1390002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390002#2" to=":1390032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390034_c0" to=":1390034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390034_c1" to=":1390034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390034_w0" to=":1390034_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390034_w0" to="1390003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390003#0" to=":1390034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390034_w1" to=":1390034_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390034_w1" to="-1390003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390003#1" to=":1390034_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390035_c0" to=":1390035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390035_c1" to=":1390035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390035_w0" to=":1390035_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390035_w0" to="1390003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390003#1" to=":1390035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390035_w1" to=":1390035_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390035_w1" to="-1390003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390003#2" to=":1390035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390036_w0" to="-1390003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390003#2" to=":1390036_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390038_c0" to=":1390038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390038_c1" to=":1390038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390038_w0" to=":1390038_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390038_w0" to="-1390004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390004#1" to=":1390038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390038_w1" to=":1390038_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390038_w1" to="1390004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390004#0" to=":1390038_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390039_c0" to=":1390039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390039_c1" to=":1390039_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390039_w0" to=":1390039_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390039_w0" to="-1390004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1390004#2" to=":1390039_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390039_w1" to=":1390039_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1390039_w1" to="1390004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390004#1" to=":1390039_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1390040_w0" to="-1390004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1390004#2" to=":1390040_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1390001 1390008 1390014 1390020" edges="1390000#1 1390000#2 1390000#3 1390000#4"/>

</net>
