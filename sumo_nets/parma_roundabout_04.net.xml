<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_04, osm/parma.osm cropped to bbox 10.3154070,44.7993120,10.3192110,44.8020120, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604042.19,-4961510.95" convBoundary="0.00,0.00,280.82,200.17" origBoundary="10.315534,44.799402,10.319084,44.801184" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1280001_0" function="internal">
        <lane id=":1280001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.56" length="6.87" shape="156.28,148.13 155.10,148.43 153.33,149.51 151.57,150.78 150.43,151.60"/>
    </edge>
    <edge id=":1280001_1" function="internal">
        <lane id=":1280001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.53" length="6.86" shape="156.09,138.56 156.27,139.95 156.54,142.09 156.96,144.12 157.55,145.19"/>
    </edge>
    <edge id=":1280001_2" function="internal">
        <lane id=":1280001_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.76" length="15.17" shape="156.09,138.56 156.32,142.53 155.45,146.03 153.48,149.05 150.43,151.60"/>
    </edge>
    <edge id=":1280001_c0" function="crossing" crossingEdges="1280001#0 -1280001#0">
        <lane id=":1280001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="156.34,142.93 153.81,148.81" outlineShape="158.18,143.72 155.65,149.60 155.61,149.69 155.65,149.60 155.06,149.67 154.30,150.17 153.44,150.92 152.82,151.53 151.97,148.02 154.50,142.14 157.67,140.36 157.65,141.21 157.68,142.35 157.83,143.25"/>
    </edge>
    <edge id=":1280001_w0" function="walkingarea">
        <lane id=":1280001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="154.46,152.35 155.65,149.60 155.06,149.67 154.30,150.17 153.44,150.92 152.59,151.75 151.84,152.49"/>
    </edge>
    <edge id=":1280001_w1" function="walkingarea">
        <lane id=":1280001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="158.18,143.72 159.36,140.96 157.70,138.99 157.68,140.03 157.65,141.21 157.68,142.35 157.83,143.25"/>
    </edge>
    <edge id=":1280007_0" function="internal">
        <lane id=":1280007_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.56" length="6.86" shape="131.89,151.30 130.78,150.44 129.07,149.12 127.34,147.98 126.17,147.64"/>
    </edge>
    <edge id=":1280007_1" function="internal">
        <lane id=":1280007_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.75" length="15.17" shape="131.89,151.30 128.92,148.66 127.06,145.57 126.31,142.05 126.66,138.08"/>
    </edge>
    <edge id=":1280007_2" function="internal">
        <lane id=":1280007_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.53" length="6.85" shape="125.00,144.66 125.62,143.61 126.10,141.60 126.44,139.47 126.66,138.08"/>
    </edge>
    <edge id=":1280007_c0" function="crossing" crossingEdges="1280002#0 -1280002#0">
        <lane id=":1280007_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="128.62,148.39 126.27,142.44" outlineShape="126.76,149.13 124.41,143.17 124.38,143.08 124.41,143.17 124.77,142.71 124.96,141.82 125.02,140.68 125.03,139.83 128.13,141.71 130.48,147.66 129.51,151.15 128.91,150.52 128.08,149.74 127.34,149.22"/>
    </edge>
    <edge id=":1280007_w0" function="walkingarea">
        <lane id=":1280007_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="123.31,140.38 124.41,143.17 124.77,142.71 124.96,141.82 125.02,140.68 125.03,139.50 125.04,138.46"/>
    </edge>
    <edge id=":1280007_w1" function="walkingarea">
        <lane id=":1280007_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="126.76,149.13 127.85,151.92 130.45,152.14 129.73,151.38 128.91,150.52 128.08,149.74 127.34,149.22"/>
    </edge>
    <edge id=":1280012_0" function="internal">
        <lane id=":1280012_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.53" length="6.85" shape="143.22,123.06 143.95,124.03 145.63,125.24 147.47,126.37 148.68,127.10"/>
    </edge>
    <edge id=":1280012_1" function="internal">
        <lane id=":1280012_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.53" length="6.86" shape="134.44,126.88 135.66,126.18 137.54,125.11 139.26,123.95 140.02,123.00"/>
    </edge>
    <edge id=":1280012_2" function="internal">
        <lane id=":1280012_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.78" length="15.18" shape="134.44,126.88 138.03,125.15 141.60,124.62 145.15,125.26 148.68,127.10"/>
    </edge>
    <edge id=":1280012_c0" function="crossing" crossingEdges="1280003#0 -1280003#0">
        <lane id=":1280012_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.39,124.98 144.79,125.08" outlineShape="138.42,122.98 144.82,123.08 144.92,123.09 144.82,123.08 145.11,123.59 145.87,124.10 146.89,124.60 147.67,124.92 144.75,127.08 138.36,126.98 135.51,124.73 136.31,124.43 137.35,123.96 138.12,123.48"/>
    </edge>
    <edge id=":1280012_w0" function="walkingarea">
        <lane id=":1280012_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="147.82,123.13 144.82,123.08 145.11,123.59 145.87,124.10 146.89,124.60 147.98,125.05 148.95,125.46"/>
    </edge>
    <edge id=":1280012_w1" function="walkingarea">
        <lane id=":1280012_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="138.42,122.98 135.42,122.93 134.22,125.22 135.20,124.85 136.31,124.43 137.35,123.96 138.12,123.48"/>
    </edge>
    <edge id=":1280017_0" function="internal">
        <lane id=":1280017_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="169.25,153.72 165.58,152.14"/>
    </edge>
    <edge id=":1280017_1" function="internal">
        <lane id=":1280017_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="166.85,149.20 170.52,150.78"/>
    </edge>
    <edge id=":1280017_c0" function="crossing" crossingEdges="1280001#1 -1280001#1">
        <lane id=":1280017_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="169.32,148.52 166.78,154.40" outlineShape="171.16,149.32 168.62,155.19 164.15,155.44 163.76,156.36 167.43,157.94 168.62,155.19 164.94,153.60 168.62,155.19 164.94,153.60 167.48,147.73 171.20,149.22 172.35,146.56 168.67,144.97 167.48,147.73"/>
    </edge>
    <edge id=":1280017_c1" function="crossing" crossingEdges="-1280001#0 1280001#0">
        <lane id=":1280017_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.78,154.40 169.32,148.52" outlineShape="164.95,153.61 167.48,147.73 171.15,149.32 172.35,146.56 168.67,144.97 167.52,147.64 171.15,149.31 168.62,155.19 167.82,157.03 168.62,155.19"/>
    </edge>
    <edge id=":1280017_w0" function="walkingarea">
        <lane id=":1280017_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="168.62,155.19 164.95,153.61 163.76,156.36 167.43,157.94 168.62,155.19 164.94,153.60"/>
    </edge>
    <edge id=":1280017_w1" function="walkingarea">
        <lane id=":1280017_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="167.48,147.73 171.16,149.32 172.35,146.56 168.67,144.97 167.48,147.73 171.15,149.31"/>
    </edge>
    <edge id=":1280018_0" function="internal">
        <lane id=":1280018_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="212.77,172.53 209.10,170.95"/>
    </edge>
    <edge id=":1280018_1" function="internal">
        <lane id=":1280018_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="210.37,168.01 214.04,169.59"/>
    </edge>
    <edge id=":1280018_c0" function="crossing" crossingEdges="1280001#2 -1280001#2">
        <lane id=":1280018_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="212.84,167.33 210.30,173.21" outlineShape="214.67,168.12 212.14,174.00 208.47,172.41 207.27,175.17 210.95,176.75 212.10,174.09 208.47,172.42 211.00,166.54 211.80,164.70 211.00,166.54"/>
    </edge>
    <edge id=":1280018_c1" function="crossing" crossingEdges="-1280001#1 1280001#1">
        <lane id=":1280018_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="210.30,173.21 212.84,167.33" outlineShape="208.46,172.41 211.00,166.54 215.47,166.29 215.86,165.37 212.19,163.79 211.00,166.54 214.68,168.13 211.00,166.54 214.68,168.13 212.14,174.00 208.42,172.51 207.27,175.17 210.95,176.75 212.14,174.00"/>
    </edge>
    <edge id=":1280018_w0" function="walkingarea">
        <lane id=":1280018_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="212.14,174.00 208.46,172.41 207.27,175.17 210.95,176.75 212.14,174.00 208.47,172.42"/>
    </edge>
    <edge id=":1280018_w1" function="walkingarea">
        <lane id=":1280018_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="211.00,166.54 214.67,168.12 215.86,165.37 212.19,163.79 211.00,166.54 214.68,168.13"/>
    </edge>
    <edge id=":1280019_w0" function="walkingarea">
        <lane id=":1280019_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="279.55,203.11 278.36,205.86 283.28,194.48 282.09,197.23"/>
    </edge>
    <edge id=":1280021_0" function="internal">
        <lane id=":1280021_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="116.75,151.35 113.03,152.81"/>
    </edge>
    <edge id=":1280021_1" function="internal">
        <lane id=":1280021_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="111.85,149.83 115.58,148.37"/>
    </edge>
    <edge id=":1280021_c0" function="crossing" crossingEdges="-1280002#0 1280002#0">
        <lane id=":1280021_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="113.13,147.61 115.47,153.57" outlineShape="114.99,146.88 117.33,152.83 113.65,154.39 114.71,157.09 118.43,155.63 117.33,152.84 113.61,154.30 117.33,152.83 113.61,154.30 111.27,148.35 114.99,146.88 113.89,144.09 110.17,145.55 111.27,148.35"/>
    </edge>
    <edge id=":1280021_c1" function="crossing" crossingEdges="1280002#1 -1280002#1">
        <lane id=":1280021_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="115.47,153.57 113.13,147.61" outlineShape="113.61,154.30 111.27,148.35 114.99,146.88 113.89,144.09 110.17,145.55 111.23,148.25 114.99,146.88 117.33,152.83 118.07,154.70 117.33,152.84"/>
    </edge>
    <edge id=":1280021_w0" function="walkingarea">
        <lane id=":1280021_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="117.33,152.83 113.61,154.30 114.71,157.09 118.43,155.63 117.33,152.84 113.61,154.30"/>
    </edge>
    <edge id=":1280021_w1" function="walkingarea">
        <lane id=":1280021_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="111.27,148.34 114.99,146.88 113.89,144.09 110.17,145.55 111.27,148.35 114.99,146.88"/>
    </edge>
    <edge id=":1280022_0" function="internal">
        <lane id=":1280022_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="72.03,168.97 68.31,170.43"/>
    </edge>
    <edge id=":1280022_1" function="internal">
        <lane id=":1280022_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="67.13,167.45 70.85,165.99"/>
    </edge>
    <edge id=":1280022_c0" function="crossing" crossingEdges="-1280002#1 1280002#1">
        <lane id=":1280022_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="68.41,165.23 70.75,171.19" outlineShape="70.27,164.50 72.61,170.45 68.89,171.92 69.99,174.71 73.71,173.25 72.61,170.45 68.89,171.92 66.55,165.97 65.81,164.11 66.55,165.97"/>
    </edge>
    <edge id=":1280022_c1" function="crossing" crossingEdges="1280002#2 -1280002#2">
        <lane id=":1280022_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="70.75,171.19 68.41,165.23" outlineShape="68.93,172.01 66.55,165.97 70.27,164.50 66.55,165.97 70.27,164.50 72.61,170.45 68.89,171.92 69.99,174.71 73.71,173.25 72.61,170.45"/>
    </edge>
    <edge id=":1280022_w0" function="walkingarea">
        <lane id=":1280022_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="72.61,170.45 68.89,171.92 69.99,174.71 73.71,173.25 72.61,170.45 68.89,171.92"/>
    </edge>
    <edge id=":1280022_w1" function="walkingarea">
        <lane id=":1280022_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="66.55,165.97 70.27,164.50 69.17,161.71 65.45,163.17 66.55,165.97 70.27,164.50"/>
    </edge>
    <edge id=":1280023_w0" function="walkingarea">
        <lane id=":1280023_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="-1.17,192.64 -2.27,189.85 2.27,201.39 1.17,198.60"/>
    </edge>
    <edge id=":1280025_0" function="internal">
        <lane id=":1280025_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="143.45,108.98 143.39,112.98"/>
    </edge>
    <edge id=":1280025_1" function="internal">
        <lane id=":1280025_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.19,112.92 140.25,108.92"/>
    </edge>
    <edge id=":1280025_c0" function="crossing" crossingEdges="1280003#1 -1280003#1">
        <lane id=":1280025_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.62,110.90 145.02,111.00" outlineShape="138.65,108.90 145.15,109.00 144.99,113.00 147.99,113.05 148.05,109.05 145.05,109.00 144.99,113.00 138.59,112.90 138.65,108.90 135.65,108.85 135.59,112.85 138.59,112.90"/>
    </edge>
    <edge id=":1280025_c1" function="crossing" crossingEdges="-1280003#0 1280003#0">
        <lane id=":1280025_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.02,111.00 138.62,110.90" outlineShape="144.99,113.00 138.59,112.90 138.65,108.90 138.59,112.90 138.65,108.90 145.05,109.00"/>
    </edge>
    <edge id=":1280025_w0" function="walkingarea">
        <lane id=":1280025_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="145.05,109.00 144.99,113.00 147.99,113.05 148.05,109.05 145.05,109.00 144.99,113.00"/>
    </edge>
    <edge id=":1280025_w1" function="walkingarea">
        <lane id=":1280025_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="138.59,112.90 138.65,108.90 135.65,108.85 135.59,112.85 138.59,112.90 138.65,108.90"/>
    </edge>
    <edge id=":1280026_w0" function="walkingarea">
        <lane id=":1280026_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="146.82,0.05 149.82,0.10 137.42,-0.10 140.42,-0.05"/>
    </edge>

    <edge id="-1280001#0" from="1280017" to="1280001" name="Via roundabout 04 2" priority="10" type="highway.tertiary" shape="168.05,151.46 160.68,148.28 155.15,145.90">
        <lane id="-1280001#0_0" index="0" allow="pedestrian" speed="13.89" length="10.13" width="3.00" shape="164.35,154.98 158.82,152.60 155.05,150.98"/>
        <lane id="-1280001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.13" shape="165.58,152.14 160.05,149.75 156.28,148.13"/>
    </edge>
    <edge id="-1280001#1" from="1280018" to="1280017" name="Via roundabout 04 2" priority="10" type="highway.tertiary">
        <lane id="-1280001#1_0" index="0" allow="pedestrian" speed="13.89" length="43.41" width="3.00" shape="207.87,173.79 168.02,156.57"/>
        <lane id="-1280001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.41" shape="209.10,170.95 169.25,153.72"/>
    </edge>
    <edge id="-1280001#2" from="1280019" to="1280018" name="Via roundabout 04 2" priority="10" type="highway.tertiary">
        <lane id="-1280001#2_0" index="0" allow="pedestrian" speed="13.89" length="73.43" width="3.00" shape="278.96,204.48 211.54,175.38"/>
        <lane id="-1280001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.43" shape="280.19,201.64 212.77,172.53"/>
    </edge>
    <edge id="-1280002#0" from="1280021" to="1280007" name="Via roundabout 04 3" priority="10" type="highway.tertiary" shape="114.30,150.59 121.77,147.65 127.36,145.45">
        <lane id="-1280002#0_0" index="0" allow="pedestrian" speed="13.89" length="10.13" width="3.00" shape="114.44,145.48 120.05,143.28 123.86,141.78"/>
        <lane id="-1280002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.13" shape="115.58,148.37 121.18,146.16 125.00,144.66"/>
    </edge>
    <edge id="-1280002#1" from="1280022" to="1280021" name="Via roundabout 04 3" priority="10" type="highway.tertiary">
        <lane id="-1280002#1_0" index="0" allow="pedestrian" speed="13.89" length="44.07" width="3.00" shape="69.72,163.10 110.72,146.95"/>
        <lane id="-1280002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.07" shape="70.85,165.99 111.85,149.83"/>
    </edge>
    <edge id="-1280002#2" from="1280023" to="1280022" name="Via roundabout 04 3" priority="10" type="highway.tertiary">
        <lane id="-1280002#2_0" index="0" allow="pedestrian" speed="13.89" length="72.78" width="3.00" shape="-1.72,191.25 66.00,164.57"/>
        <lane id="-1280002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.78" shape="-0.59,194.13 67.13,167.45"/>
    </edge>
    <edge id="-1280003#0" from="1280025" to="1280012" name="Via roundabout 04 4" priority="10" type="highway.tertiary" shape="141.82,110.95 141.69,118.95 141.59,124.95">
        <lane id="-1280003#0_0" index="0" allow="pedestrian" speed="13.89" length="10.08" width="3.00" shape="146.49,113.03 146.39,119.03 146.32,123.11"/>
        <lane id="-1280003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.08" shape="143.39,112.98 143.29,118.98 143.22,123.06"/>
    </edge>
    <edge id="-1280003#1" from="1280026" to="1280025" name="Via roundabout 04 4" priority="10" type="highway.tertiary">
        <lane id="-1280003#1_0" index="0" allow="pedestrian" speed="13.89" length="108.96" width="3.00" shape="148.32,0.08 146.55,109.03"/>
        <lane id="-1280003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.96" shape="145.22,0.03 143.45,108.98"/>
    </edge>
    <edge id="1280000#1" from="1280001" to="1280007" name="Rotatoria Via roundabout 04 1" priority="10" type="highway.tertiary" spreadType="center" shape="155.15,145.90 151.82,150.71 146.88,153.88 141.11,154.93 135.37,153.69 130.54,150.37 127.36,145.45">
        <lane id="1280000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="20.17" shape="150.43,151.60 146.88,153.88 141.11,154.93 135.37,153.69 131.89,151.30"/>
    </edge>
    <edge id="1280000#2" from="1280007" to="1280012" name="Rotatoria Via roundabout 04 1" priority="10" type="highway.tertiary" spreadType="center" shape="127.36,145.45 126.31,139.69 127.55,133.98 130.89,129.16 135.82,125.99 141.59,124.95">
        <lane id="1280000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.28" shape="126.66,138.08 127.55,133.98 130.89,129.16 134.44,126.88"/>
    </edge>
    <edge id="1280000#3" from="1280012" to="1280001" name="Rotatoria Via roundabout 04 1" priority="10" type="highway.tertiary" spreadType="center" shape="141.59,124.95 147.33,126.17 152.16,129.51 155.34,134.43 156.39,140.18 155.15,145.90">
        <lane id="1280000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.29" shape="148.68,127.10 152.16,129.51 155.34,134.43 156.09,138.56"/>
    </edge>
    <edge id="1280001#0" from="1280001" to="1280017" name="Via roundabout 04 2" priority="10" type="highway.tertiary" shape="155.15,145.90 160.68,148.28 168.05,151.46">
        <lane id="1280001#0_0" index="0" allow="pedestrian" speed="13.89" length="10.13" width="3.00" shape="158.77,142.34 162.54,143.96 168.08,146.35"/>
        <lane id="1280001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.13" shape="157.55,145.19 161.31,146.81 166.85,149.20"/>
    </edge>
    <edge id="1280001#1" from="1280017" to="1280018" name="Via roundabout 04 2" priority="10" type="highway.tertiary">
        <lane id="1280001#1_0" index="0" allow="pedestrian" speed="13.89" length="43.41" width="3.00" shape="171.75,147.94 211.60,165.16"/>
        <lane id="1280001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="43.41" shape="170.52,150.78 210.37,168.01"/>
    </edge>
    <edge id="1280001#2" from="1280018" to="1280019" name="Via roundabout 04 2" priority="10" type="highway.tertiary">
        <lane id="1280001#2_0" index="0" allow="pedestrian" speed="13.89" length="73.43" width="3.00" shape="215.27,166.75 282.68,195.86"/>
        <lane id="1280001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.43" shape="214.04,169.59 281.45,198.70"/>
    </edge>
    <edge id="1280002#0" from="1280007" to="1280021" name="Via roundabout 04 3" priority="10" type="highway.tertiary" shape="127.36,145.45 121.77,147.65 114.30,150.59">
        <lane id="1280002#0_0" index="0" allow="pedestrian" speed="13.89" length="10.13" width="3.00" shape="127.31,150.52 123.49,152.02 117.88,154.23"/>
        <lane id="1280002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.13" shape="126.17,147.64 122.36,149.14 116.75,151.35"/>
    </edge>
    <edge id="1280002#1" from="1280021" to="1280022" name="Via roundabout 04 3" priority="10" type="highway.tertiary">
        <lane id="1280002#1_0" index="0" allow="pedestrian" speed="13.89" length="44.07" width="3.00" shape="114.16,155.70 73.16,171.85"/>
        <lane id="1280002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.07" shape="113.03,152.81 72.03,168.97"/>
    </edge>
    <edge id="1280002#2" from="1280022" to="1280023" name="Via roundabout 04 3" priority="10" type="highway.tertiary">
        <lane id="1280002#2_0" index="0" allow="pedestrian" speed="13.89" length="72.78" width="3.00" shape="69.44,173.32 1.72,199.99"/>
        <lane id="1280002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="72.78" shape="68.31,170.43 0.59,197.11"/>
    </edge>
    <edge id="1280003#0" from="1280012" to="1280025" name="Via roundabout 04 4" priority="10" type="highway.tertiary" shape="141.59,124.95 141.69,118.95 141.82,110.95">
        <lane id="1280003#0_0" index="0" allow="pedestrian" speed="13.89" length="10.08" width="3.00" shape="136.92,122.95 136.99,118.87 137.09,112.87"/>
        <lane id="1280003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.08" shape="140.02,123.00 140.09,118.92 140.19,112.92"/>
    </edge>
    <edge id="1280003#1" from="1280025" to="1280026" name="Via roundabout 04 4" priority="10" type="highway.tertiary">
        <lane id="1280003#1_0" index="0" allow="pedestrian" speed="13.89" length="108.96" width="3.00" shape="137.15,108.87 138.92,-0.08"/>
        <lane id="1280003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="108.96" shape="140.25,108.92 142.02,-0.03"/>
    </edge>

    <junction id="1280001" type="priority" x="155.15" y="145.90" incLanes="-1280001#0_0 -1280001#0_1 1280000#3_0 :1280001_w1_0" intLanes=":1280001_0_0 :1280001_1_0 :1280001_2_0 :1280001_c0_0" shape="154.46,152.35 159.36,140.96 158.61,140.48 158.31,140.17 158.08,139.79 157.90,139.37 157.78,138.90 154.40,138.21 154.66,140.78 154.46,143.15 153.79,145.31 152.66,147.27 151.08,149.04 149.03,150.60 151.83,152.60 152.70,152.21 153.13,152.13 153.57,152.12 154.02,152.20">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1280007" type="priority" x="127.36" y="145.45" incLanes="1280000#1_0 -1280002#0_0 -1280002#0_1 :1280007_w1_0" intLanes=":1280007_0_0 :1280007_1_0 :1280007_2_0 :1280007_c0_0" shape="130.46,152.26 133.33,150.35 131.33,148.72 129.80,146.91 128.74,144.91 128.14,142.72 128.02,140.35 128.36,137.79 124.96,138.36 124.63,139.25 124.39,139.62 124.08,139.92 123.73,140.18 123.31,140.38 127.85,151.92 128.74,151.72 129.18,151.74 129.61,151.83 130.04,152.01">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1280012" type="priority" x="141.59" y="124.95" incLanes="-1280003#0_0 -1280003#0_1 1280000#2_0 :1280012_w1_0" intLanes=":1280012_0_0 :1280012_1_0 :1280012_2_0 :1280012_c0_0" shape="148.29,128.78 149.06,125.42 148.36,124.78 148.12,124.41 147.95,124.02 147.85,123.59 147.82,123.13 135.42,122.93 135.27,123.81 135.08,124.21 134.83,124.57 134.50,124.89 134.11,125.19 134.77,128.57 137.05,127.35 139.32,126.63 141.57,126.42 143.82,126.71 146.06,127.49">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1280017" type="priority" x="168.05" y="151.46" incLanes="-1280001#1_0 -1280001#1_1 1280001#0_0 1280001#0_1 :1280017_w1_0 :1280017_w0_0" intLanes=":1280017_0_0 :1280017_1_0 :1280017_c0_0 :1280017_c1_0" shape="167.43,157.94 172.35,146.56 168.67,144.97 163.76,156.36">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1280018" type="priority" x="211.57" y="170.27" incLanes="-1280001#2_0 -1280001#2_1 1280001#1_0 1280001#1_1 :1280018_w1_0 :1280018_w0_0" intLanes=":1280018_0_0 :1280018_1_0 :1280018_c0_0 :1280018_c1_0" shape="210.95,176.75 215.86,165.37 212.19,163.79 207.27,175.17">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1280019" type="dead_end" x="280.82" y="200.17" incLanes="1280001#2_0 1280001#2_1" intLanes="" shape="280.82,200.17 283.28,194.48 280.82,200.17"/>
    <junction id="1280021" type="priority" x="114.30" y="150.59" incLanes="1280002#0_0 1280002#0_1 -1280002#1_0 -1280002#1_1 :1280021_w1_0 :1280021_w0_0" intLanes=":1280021_0_0 :1280021_1_0 :1280021_c0_0 :1280021_c1_0" shape="118.43,155.63 113.89,144.09 110.17,145.55 114.71,157.09">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1280022" type="priority" x="69.58" y="168.21" incLanes="1280002#1_0 1280002#1_1 -1280002#2_0 -1280002#2_1 :1280022_w1_0 :1280022_w0_0" intLanes=":1280022_0_0 :1280022_1_0 :1280022_c0_0 :1280022_c1_0" shape="73.71,173.25 69.17,161.71 65.45,163.17 69.99,174.71">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1280023" type="dead_end" x="0.00" y="195.62" incLanes="1280002#2_0 1280002#2_1" intLanes="" shape="0.00,195.62 2.27,201.39 -0.00,195.62"/>
    <junction id="1280025" type="priority" x="141.82" y="110.95" incLanes="-1280003#1_0 -1280003#1_1 1280003#0_0 1280003#0_1 :1280025_w1_0 :1280025_w0_0" intLanes=":1280025_0_0 :1280025_1_0 :1280025_c0_0 :1280025_c1_0" shape="148.05,109.05 135.65,108.85 135.59,112.85 147.99,113.05">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1280026" type="dead_end" x="143.62" y="0.00" incLanes="1280003#1_0 1280003#1_1" intLanes="" shape="143.62,-0.00 137.42,-0.10 143.62,-0.00"/>

    <connection from="-1280001#0" to="1280000#1" fromLane="1" toLane="0" via=":1280001_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1280001#1" to="-1280001#0" fromLane="1" toLane="1" via=":1280017_0_0" dir="s" state="M"/>
    <connection from="-1280001#2" to="-1280001#1" fromLane="1" toLane="1" via=":1280018_0_0" dir="s" state="M"/>
    <connection from="-1280002#0" to="1280000#2" fromLane="1" toLane="0" via=":1280007_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1280002#1" to="-1280002#0" fromLane="1" toLane="1" via=":1280021_1_0" dir="s" state="M"/>
    <connection from="-1280002#2" to="-1280002#1" fromLane="1" toLane="1" via=":1280022_1_0" dir="s" state="M"/>
    <connection from="-1280003#0" to="1280000#3" fromLane="1" toLane="0" via=":1280012_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1280003#1" to="-1280003#0" fromLane="1" toLane="1" via=":1280025_0_0" dir="s" state="M"/>
    <connection from="1280000#1" to="1280002#0" fromLane="0" toLane="1" via=":1280007_0_0" dir="r" state="m"/>
    <connection from="1280000#1" to="1280000#2" fromLane="0" toLane="0" via=":1280007_1_0" dir="s" state="M"/>
    <connection from="1280000#2" to="1280003#0" fromLane="0" toLane="1" via=":1280012_1_0" dir="r" state="m"/>
    <connection from="1280000#2" to="1280000#3" fromLane="0" toLane="0" via=":1280012_2_0" dir="s" state="M"/>
    <connection from="1280000#3" to="1280001#0" fromLane="0" toLane="1" via=":1280001_1_0" dir="r" state="m"/>
    <connection from="1280000#3" to="1280000#1" fromLane="0" toLane="0" via=":1280001_2_0" dir="s" state="M"/>
    <connection from="1280001#0" to="1280001#1" fromLane="1" toLane="1" via=":1280017_1_0" dir="s" state="M"/>
    <connection from="1280001#1" to="1280001#2" fromLane="1" toLane="1" via=":1280018_1_0" dir="s" state="M"/>
    <connection from="1280002#0" to="1280002#1" fromLane="1" toLane="1" via=":1280021_0_0" dir="s" state="M"/>
    <connection from="1280002#1" to="1280002#2" fromLane="1" toLane="1" via=":1280022_0_0" dir="s" state="M"/>
    <connection from="1280003#0" to="1280003#1" fromLane="1" toLane="1" via=":1280025_1_0" dir="s" state="M"/>

    <connection from=":1280001_0" to="1280000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1280001_1" to="1280001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1280001_2" to="1280000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280007_0" to="1280002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1280007_1" to="1280000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280007_2" to="1280000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1280012_0" to="1280000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1280012_1" to="1280003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1280012_2" to="1280000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280017_0" to="-1280001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1280017_1" to="1280001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1280018_0" to="-1280001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1280018_1" to="1280001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1280021_0" to="1280002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1280021_1" to="-1280002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1280022_0" to="1280002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1280022_1" to="-1280002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1280025_0" to="-1280003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1280025_1" to="1280003#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1280001_c0" to=":1280001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1280001#0" to=":1280001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280001_w1" to=":1280001_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280001_w1" to="1280001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280007_c0" to=":1280007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1280002#0" to=":1280007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280007_w1" to=":1280007_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280007_w1" to="1280002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280012_c0" to=":1280012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1280003#0" to=":1280012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280012_w1" to=":1280012_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280012_w1" to="1280003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280017_c0" to=":1280017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280017_c1" to=":1280017_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280017_w0" to=":1280017_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280017_w0" to="-1280001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1280001#1" to=":1280017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280017_w1" to=":1280017_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280017_w1" to="1280001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1280001#0" to=":1280017_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280018_c0" to=":1280018_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280018_c1" to=":1280018_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280018_w0" to=":1280018_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280018_w0" to="-1280001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1280001#2" to=":1280018_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280018_w1" to=":1280018_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280018_w1" to="1280001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1280001#1" to=":1280018_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280019_w0" to="-1280001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1280001#2" to=":1280019_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280021_c0" to=":1280021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280021_c1" to=":1280021_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280021_w0" to=":1280021_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280021_w0" to="1280002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1280002#0" to=":1280021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280021_w1" to=":1280021_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280021_w1" to="-1280002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1280002#1" to=":1280021_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280022_c0" to=":1280022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280022_c1" to=":1280022_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280022_w0" to=":1280022_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280022_w0" to="1280002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1280002#1" to=":1280022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280022_w1" to=":1280022_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280022_w1" to="-1280002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1280002#2" to=":1280022_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280023_w0" to="-1280002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1280002#2" to=":1280023_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280025_c0" to=":1280025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280025_c1" to=":1280025_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280025_w0" to=":1280025_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280025_w0" to="-1280003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1280003#1" to=":1280025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280025_w1" to=":1280025_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1280025_w1" to="1280003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1280003#0" to=":1280025_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1280026_w0" to="-1280003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1280003#1" to=":1280026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1280001 1280007 1280012" edges="1280000#1 1280000#2 1280000#3"/>

</net>
