<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_08, osm/parma.osm cropped to bbox 10.3313880,44.8030920,10.3351930,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-605300.21,-4961951.77" convBoundary="0.00,0.00,280.82,279.06" origBoundary="10.331515,44.803182,10.335066,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1230002_w0" function="walkingarea">
        <lane id=":1230002_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.72,148.24 280.67,151.24 280.97,132.44 280.92,135.44"/>
    </edge>
    <edge id=":1230003_0" function="internal">
        <lane id=":1230003_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="34.62,142.60 30.62,142.54"/>
        <lane id=":1230003_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="34.67,139.40 30.67,139.34"/>
    </edge>
    <edge id=":1230003_2" function="internal">
        <lane id=":1230003_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="30.78,132.94 34.78,133.00"/>
        <lane id=":1230003_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="30.73,136.14 34.73,136.20"/>
    </edge>
    <edge id=":1230003_c0" function="crossing" crossingEdges="-1230001#0 1230001#0">
        <lane id=":1230003_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="32.81,131.37 32.59,144.17" outlineShape="34.81,131.30 34.59,144.20 30.56,146.14 30.55,147.14 34.55,147.20 34.59,144.20 30.60,144.14 34.60,144.20 30.60,144.14 30.81,131.34"/>
    </edge>
    <edge id=":1230003_c1" function="crossing" crossingEdges="1230001#1 -1230001#1">
        <lane id=":1230003_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="32.60,144.17 32.80,131.37" outlineShape="30.60,144.14 30.80,131.34 34.80,131.40 34.85,128.40 30.85,128.34 30.80,131.34 34.80,131.40 34.60,144.20 34.59,144.30"/>
    </edge>
    <edge id=":1230003_w0" function="walkingarea">
        <lane id=":1230003_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="34.60,144.20 30.60,144.14 30.55,147.14 34.55,147.20 34.59,144.20 30.60,144.14"/>
    </edge>
    <edge id=":1230003_w1" function="walkingarea">
        <lane id=":1230003_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="30.81,131.34 34.80,131.40 34.85,128.40 30.85,128.34 30.80,131.34 34.80,131.40"/>
    </edge>
    <edge id=":1230004_w0" function="walkingarea">
        <lane id=":1230004_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,130.84 0.15,127.84 -0.15,146.64 -0.10,143.64"/>
    </edge>
    <edge id=":1230005_0" function="internal">
        <lane id=":1230005_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="136.65,167.33 135.89,171.26"/>
    </edge>
    <edge id=":1230005_1" function="internal">
        <lane id=":1230005_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="132.75,170.65 133.51,166.72"/>
    </edge>
    <edge id=":1230005_c0" function="crossing" crossingEdges="-1230002#0 1230002#0">
        <lane id=":1230005_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="131.56,168.38 137.84,169.60" outlineShape="131.94,166.42 138.22,167.64 137.46,171.56 138.22,167.64 137.46,171.56 131.18,170.34"/>
    </edge>
    <edge id=":1230005_c1" function="crossing" crossingEdges="1230002#1 -1230002#1">
        <lane id=":1230005_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.84,169.60 131.56,168.38" outlineShape="137.46,171.56 131.18,170.34 131.94,166.42 128.99,165.85 128.23,169.77 131.08,170.33 131.94,166.42 138.22,167.64 140.19,168.02 138.22,167.64"/>
    </edge>
    <edge id=":1230005_w0" function="walkingarea">
        <lane id=":1230005_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="138.22,167.64 137.46,171.56 140.41,172.13 141.17,168.21 138.22,167.64 137.46,171.56"/>
    </edge>
    <edge id=":1230005_w1" function="walkingarea">
        <lane id=":1230005_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="131.18,170.34 131.94,166.42 128.99,165.85 128.23,169.77 131.18,170.34 131.94,166.42"/>
    </edge>
    <edge id=":1230006_w0" function="walkingarea">
        <lane id=":1230006_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="110.22,278.45 107.27,277.88 119.45,280.24 116.50,279.67"/>
    </edge>
    <edge id=":1230007_0" function="internal">
        <lane id=":1230007_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="154.75,74.01 153.99,77.94"/>
    </edge>
    <edge id=":1230007_1" function="internal">
        <lane id=":1230007_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="150.85,77.33 151.61,73.40"/>
    </edge>
    <edge id=":1230007_c0" function="crossing" crossingEdges="1230003#1 -1230003#1">
        <lane id=":1230007_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="149.66,75.06 155.94,76.28" outlineShape="150.04,73.10 156.32,74.32 155.56,78.24 158.51,78.81 159.27,74.89 156.32,74.32 155.56,78.24 149.28,77.02 147.31,76.64 149.28,77.02"/>
    </edge>
    <edge id=":1230007_c1" function="crossing" crossingEdges="-1230003#0 1230003#0">
        <lane id=":1230007_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="155.94,76.28 149.66,75.06" outlineShape="155.56,78.24 149.28,77.02 150.04,73.10 149.28,77.02 150.04,73.10 156.32,74.32 155.66,78.26 158.51,78.81 159.27,74.89 156.32,74.32"/>
    </edge>
    <edge id=":1230007_w0" function="walkingarea">
        <lane id=":1230007_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="156.32,74.32 155.56,78.24 158.51,78.81 159.27,74.89 156.32,74.32 155.56,78.24"/>
    </edge>
    <edge id=":1230007_w1" function="walkingarea">
        <lane id=":1230007_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="149.28,77.02 150.04,73.10 147.09,72.53 146.33,76.45 149.28,77.02 150.04,73.10"/>
    </edge>
    <edge id=":1230008_w0" function="walkingarea">
        <lane id=":1230008_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="170.60,0.61 173.55,1.18 161.37,-1.18 164.32,-0.61"/>
    </edge>
    <edge id=":cluster_1230000_1230001_0" function="internal">
        <lane id=":cluster_1230000_1230001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.52" length="13.49" shape="154.37,144.57 148.48,144.94 144.06,146.26 141.71,148.09"/>
    </edge>
    <edge id=":cluster_1230000_1230001_1" function="internal">
        <lane id=":cluster_1230000_1230001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.50" shape="154.37,144.57 130.87,144.18"/>
        <lane id=":cluster_1230000_1230001_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.50" shape="154.42,141.37 130.93,140.98"/>
    </edge>
    <edge id=":cluster_1230000_1230001_3" function="internal">
        <lane id=":cluster_1230000_1230001_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.47" length="5.63" shape="154.42,141.37 148.85,140.57"/>
    </edge>
    <edge id=":cluster_1230000_1230001_14" function="internal">
        <lane id=":cluster_1230000_1230001_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.52" length="4.28" shape="141.71,148.09 141.13,148.54 139.67,151.77"/>
    </edge>
    <edge id=":cluster_1230000_1230001_15" function="internal">
        <lane id=":cluster_1230000_1230001_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.47" length="17.39" shape="148.85,140.57 147.61,140.39 143.13,137.73 140.98,133.37 141.15,127.31"/>
    </edge>
    <edge id=":cluster_1230000_1230001_4" function="internal">
        <lane id=":cluster_1230000_1230001_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.61" length="10.42" shape="144.29,127.92 144.43,130.94 146.19,133.11 149.55,134.46 150.53,134.56"/>
    </edge>
    <edge id=":cluster_1230000_1230001_5" function="internal">
        <lane id=":cluster_1230000_1230001_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.29" shape="144.29,127.92 139.67,151.77"/>
    </edge>
    <edge id=":cluster_1230000_1230001_6" function="internal">
        <lane id=":cluster_1230000_1230001_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.20" length="6.05" shape="144.29,127.92 142.49,133.70"/>
    </edge>
    <edge id=":cluster_1230000_1230001_16" function="internal">
        <lane id=":cluster_1230000_1230001_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.61" length="4.01" shape="150.53,134.56 154.53,134.97"/>
    </edge>
    <edge id=":cluster_1230000_1230001_17" function="internal">
        <lane id=":cluster_1230000_1230001_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.20" length="14.48" shape="142.49,133.70 139.67,137.81 135.81,140.23 130.93,140.98"/>
    </edge>
    <edge id=":cluster_1230000_1230001_7" function="internal">
        <lane id=":cluster_1230000_1230001_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.42" length="9.57" shape="131.03,134.59 134.92,134.18 137.90,132.84 139.51,131.07"/>
    </edge>
    <edge id=":cluster_1230000_1230001_8" function="internal">
        <lane id=":cluster_1230000_1230001_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.50" shape="131.03,134.59 154.53,134.97"/>
        <lane id=":cluster_1230000_1230001_8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.50" shape="130.98,137.78 154.48,138.17"/>
    </edge>
    <edge id=":cluster_1230000_1230001_10" function="internal">
        <lane id=":cluster_1230000_1230001_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.76" length="4.04" shape="130.98,137.78 134.95,138.56"/>
    </edge>
    <edge id=":cluster_1230000_1230001_18" function="internal">
        <lane id=":cluster_1230000_1230001_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.42" length="4.14" shape="139.51,131.07 139.98,130.55 141.15,127.31"/>
    </edge>
    <edge id=":cluster_1230000_1230001_19" function="internal">
        <lane id=":cluster_1230000_1230001_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.76" length="15.49" shape="134.95,138.56 135.78,138.73 138.83,141.37 140.13,145.72 139.67,151.77"/>
    </edge>
    <edge id=":cluster_1230000_1230001_11" function="internal">
        <lane id=":cluster_1230000_1230001_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.64" length="6.47" shape="136.53,151.16 136.67,148.15 135.78,145.98 134.85,145.35"/>
    </edge>
    <edge id=":cluster_1230000_1230001_12" function="internal">
        <lane id=":cluster_1230000_1230001_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.29" shape="136.53,151.16 141.15,127.31"/>
    </edge>
    <edge id=":cluster_1230000_1230001_13" function="internal">
        <lane id=":cluster_1230000_1230001_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.08" length="4.61" shape="136.53,151.16 138.09,146.82"/>
    </edge>
    <edge id=":cluster_1230000_1230001_20" function="internal">
        <lane id=":cluster_1230000_1230001_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.64" length="4.23" shape="134.85,145.35 133.85,144.66 130.87,144.18"/>
    </edge>
    <edge id=":cluster_1230000_1230001_21" function="internal">
        <lane id=":cluster_1230000_1230001_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.08" length="19.77" shape="138.09,146.82 138.61,145.38 142.30,141.29 147.59,138.89 154.48,138.17"/>
    </edge>
    <edge id=":cluster_1230000_1230001_c0" function="crossing" crossingEdges="1230000#1 -1230000#1">
        <lane id=":cluster_1230000_1230001_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="152.56,133.34 152.35,146.14" outlineShape="154.55,133.37 154.35,146.17 154.34,146.27 150.67,146.28 150.34,146.33 150.56,132.98 151.63,133.18"/>
    </edge>
    <edge id=":cluster_1230000_1230001_c1" function="crossing" crossingEdges="1230003#0 -1230003#0">
        <lane id=":cluster_1230000_1230001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="139.20,128.97 145.48,130.19" outlineShape="139.58,127.01 145.86,128.23 145.96,128.25 145.86,128.23 145.84,129.76 146.40,131.01 147.53,131.99 145.10,132.15 138.82,130.94 137.74,130.73 138.11,130.38 139.02,128.87"/>
    </edge>
    <edge id=":cluster_1230000_1230001_c2" function="crossing" crossingEdges="1230001#0 -1230001#0">
        <lane id=":cluster_1230000_1230001_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="132.85,145.82 133.06,133.02" outlineShape="130.85,145.78 131.06,132.99 131.06,132.89 133.33,132.85 135.07,132.42 134.81,147.85 134.41,147.09 133.56,146.38 132.37,145.95"/>
    </edge>
    <edge id=":cluster_1230000_1230001_c3" function="crossing" crossingEdges="1230002#0 -1230002#0">
        <lane id=":cluster_1230000_1230001_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="141.62,150.11 135.34,148.89" outlineShape="141.24,152.07 134.96,150.85 135.11,149.33 134.93,148.07 134.41,147.09 133.75,146.54 143.62,148.46 143.22,148.70 141.93,150.21"/>
    </edge>
    <edge id=":cluster_1230000_1230001_w0" function="walkingarea">
        <lane id=":cluster_1230000_1230001_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.89" width="4.00" shape="141.24,152.07 144.19,152.64 154.30,149.17 154.35,146.17 150.67,146.28 147.59,146.74 145.11,147.55 143.22,148.70 141.93,150.21"/>
    </edge>
    <edge id=":cluster_1230000_1230001_w1" function="walkingarea">
        <lane id=":cluster_1230000_1230001_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.18" width="4.00" shape="154.55,133.37 154.60,130.37 148.81,128.80 145.86,128.23 145.84,129.76 146.40,131.01 147.55,132.01 149.30,132.73 151.63,133.18"/>
    </edge>
    <edge id=":cluster_1230000_1230001_w2" function="walkingarea">
        <lane id=":cluster_1230000_1230001_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.24" width="4.00" shape="139.58,127.01 136.64,126.44 131.11,129.99 131.06,132.99 133.33,132.85 135.27,132.38 136.86,131.55 138.11,130.38 139.02,128.87"/>
    </edge>
    <edge id=":cluster_1230000_1230001_w3" function="walkingarea">
        <lane id=":cluster_1230000_1230001_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.79" width="4.00" shape="130.85,145.78 130.80,148.78 132.01,150.28 134.96,150.85 135.11,149.33 134.93,148.07 134.41,147.09 133.56,146.38 132.37,145.95"/>
    </edge>

    <edge id="-1230000#1" from="1230002" to="cluster_1230000_1230001" name="Via crossroad 08 1" priority="12" type="highway.primary" shape="280.82,141.84 154.45,139.77">
        <lane id="-1230000#1_0" index="0" allow="pedestrian" speed="13.89" length="126.39" width="3.00" shape="280.69,149.74 154.32,147.67"/>
        <lane id="-1230000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.39" shape="280.74,146.64 154.37,144.57"/>
        <lane id="-1230000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.39" shape="280.79,143.44 154.42,141.37"/>
    </edge>
    <edge id="-1230001#0" from="1230003" to="cluster_1230000_1230001" name="Via crossroad 08 2" priority="12" type="highway.primary" shape="32.70,137.77 140.41,139.54">
        <lane id="-1230001#0_0" index="0" allow="pedestrian" speed="13.89" length="96.27" width="3.00" shape="34.83,129.90 131.08,131.49"/>
        <lane id="-1230001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="96.27" shape="34.78,133.00 131.03,134.59"/>
        <lane id="-1230001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="96.27" shape="34.73,136.20 130.98,137.78"/>
    </edge>
    <edge id="-1230001#1" from="1230004" to="1230003" name="Via crossroad 08 2" priority="12" type="highway.primary">
        <lane id="-1230001#1_0" index="0" allow="pedestrian" speed="13.89" length="30.70" width="3.00" shape="0.13,129.34 30.83,129.84"/>
        <lane id="-1230001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.70" shape="0.08,132.44 30.78,132.94"/>
        <lane id="-1230001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.70" shape="0.03,135.64 30.73,136.14"/>
    </edge>
    <edge id="-1230002#0" from="1230005" to="cluster_1230000_1230001" name="Via crossroad 08 3" priority="10" type="highway.tertiary" shape="134.70,168.99 140.41,139.54">
        <lane id="-1230002#0_0" index="0" allow="pedestrian" speed="13.89" length="15.86" width="3.00" shape="130.47,166.13 133.48,150.57"/>
        <lane id="-1230002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.86" shape="133.51,166.72 136.53,151.16"/>
    </edge>
    <edge id="-1230002#1" from="1230006" to="1230005" name="Via crossroad 08 3" priority="10" type="highway.tertiary">
        <lane id="-1230002#1_0" index="0" allow="pedestrian" speed="13.89" length="110.12" width="3.00" shape="108.75,278.17 129.71,170.06"/>
        <lane id="-1230002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.12" shape="111.79,278.76 132.75,170.65"/>
    </edge>
    <edge id="-1230003#0" from="1230007" to="cluster_1230000_1230001" name="Via crossroad 08 4" priority="10" type="highway.tertiary" shape="152.80,75.67 140.41,139.54">
        <lane id="-1230003#0_0" index="0" allow="pedestrian" speed="13.89" length="50.92" width="3.00" shape="157.03,78.53 147.34,128.51"/>
        <lane id="-1230003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.92" shape="153.99,77.94 144.29,127.92"/>
    </edge>
    <edge id="-1230003#1" from="1230008" to="1230007" name="Via crossroad 08 4" priority="10" type="highway.tertiary">
        <lane id="-1230003#1_0" index="0" allow="pedestrian" speed="13.89" length="75.08" width="3.00" shape="172.07,0.89 157.79,74.60"/>
        <lane id="-1230003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="75.08" shape="169.03,0.30 154.75,74.01"/>
    </edge>
    <edge id="1230000#1" from="cluster_1230000_1230001" to="1230002" name="Via crossroad 08 1" priority="12" type="highway.primary" shape="154.45,139.77 280.82,141.84">
        <lane id="1230000#1_0" index="0" allow="pedestrian" speed="13.89" length="126.39" width="3.00" shape="154.58,131.87 280.95,133.94"/>
        <lane id="1230000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.39" shape="154.53,134.97 280.90,137.04"/>
        <lane id="1230000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="126.39" shape="154.48,138.17 280.85,140.24"/>
    </edge>
    <edge id="1230001#0" from="cluster_1230000_1230001" to="1230003" name="Via crossroad 08 2" priority="12" type="highway.primary" shape="140.41,139.54 32.70,137.77">
        <lane id="1230001#0_0" index="0" allow="pedestrian" speed="13.89" length="96.27" width="3.00" shape="130.82,147.28 34.57,145.70"/>
        <lane id="1230001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="96.27" shape="130.87,144.18 34.62,142.60"/>
        <lane id="1230001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="96.27" shape="130.93,140.98 34.67,139.40"/>
    </edge>
    <edge id="1230001#1" from="1230003" to="1230004" name="Via crossroad 08 2" priority="12" type="highway.primary">
        <lane id="1230001#1_0" index="0" allow="pedestrian" speed="13.89" length="30.70" width="3.00" shape="30.57,145.64 -0.13,145.14"/>
        <lane id="1230001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.70" shape="30.62,142.54 -0.08,142.04"/>
        <lane id="1230001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.70" shape="30.67,139.34 -0.03,138.84"/>
    </edge>
    <edge id="1230002#0" from="cluster_1230000_1230001" to="1230005" name="Via crossroad 08 3" priority="10" type="highway.tertiary" shape="140.41,139.54 134.70,168.99">
        <lane id="1230002#0_0" index="0" allow="pedestrian" speed="13.89" length="15.86" width="3.00" shape="142.71,152.36 139.69,167.92"/>
        <lane id="1230002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.86" shape="139.67,151.77 136.65,167.33"/>
    </edge>
    <edge id="1230002#1" from="1230005" to="1230006" name="Via crossroad 08 3" priority="10" type="highway.tertiary">
        <lane id="1230002#1_0" index="0" allow="pedestrian" speed="13.89" length="110.12" width="3.00" shape="138.93,171.85 117.97,279.95"/>
        <lane id="1230002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="110.12" shape="135.89,171.26 114.93,279.36"/>
    </edge>
    <edge id="1230003#0" from="cluster_1230000_1230001" to="1230007" name="Via crossroad 08 4" priority="10" type="highway.tertiary" shape="140.41,139.54 152.80,75.67">
        <lane id="1230003#0_0" index="0" allow="pedestrian" speed="13.89" length="50.92" width="3.00" shape="138.11,126.72 147.81,76.74"/>
        <lane id="1230003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.92" shape="141.15,127.31 150.85,77.33"/>
    </edge>
    <edge id="1230003#1" from="1230007" to="1230008" name="Via crossroad 08 4" priority="10" type="highway.tertiary">
        <lane id="1230003#1_0" index="0" allow="pedestrian" speed="13.89" length="75.08" width="3.00" shape="148.57,72.81 162.85,-0.89"/>
        <lane id="1230003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="75.08" shape="151.61,73.40 165.89,-0.30"/>
    </edge>

    <tlLogic id="cluster_1230000_1230001" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="1230002" type="dead_end" x="280.82" y="141.84" incLanes="1230000#1_0 1230000#1_1 1230000#1_2" intLanes="" shape="280.82,141.84 280.97,132.44 280.82,141.84"/>
    <junction id="1230003" type="priority" x="32.70" y="137.77" incLanes="1230001#0_0 1230001#0_1 1230001#0_2 -1230001#1_0 -1230001#1_1 -1230001#1_2 :1230003_w1_0 :1230003_w0_0" intLanes=":1230003_0_0 :1230003_0_1 :1230003_2_0 :1230003_2_1 :1230003_c0_0 :1230003_c1_0" shape="34.55,147.20 34.85,128.40 30.85,128.34 30.55,147.14">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1230004" type="dead_end" x="0.00" y="137.24" incLanes="1230001#1_0 1230001#1_1 1230001#1_2" intLanes="" shape="-0.00,137.24 -0.15,146.64 -0.00,137.24"/>
    <junction id="1230005" type="priority" x="134.70" y="168.99" incLanes="1230002#0_0 1230002#0_1 -1230002#1_0 -1230002#1_1 :1230005_w1_0 :1230005_w0_0" intLanes=":1230005_0_0 :1230005_1_0 :1230005_c0_0 :1230005_c1_0" shape="141.17,168.21 128.99,165.85 128.23,169.77 140.41,172.13">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1230006" type="dead_end" x="113.36" y="279.06" incLanes="1230002#1_0 1230002#1_1" intLanes="" shape="113.36,279.06 119.45,280.24 113.36,279.06"/>
    <junction id="1230007" type="priority" x="152.80" y="75.67" incLanes="-1230003#1_0 -1230003#1_1 1230003#0_0 1230003#0_1 :1230007_w1_0 :1230007_w0_0" intLanes=":1230007_0_0 :1230007_1_0 :1230007_c0_0 :1230007_c1_0" shape="159.27,74.89 147.09,72.53 146.33,76.45 158.51,78.81">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1230008" type="dead_end" x="167.46" y="0.00" incLanes="1230003#1_0 1230003#1_1" intLanes="" shape="167.46,-0.00 161.37,-1.18 167.46,-0.00"/>
    <junction id="cluster_1230000_1230001" type="traffic_light" x="147.43" y="139.65" incLanes="-1230000#1_0 -1230000#1_1 -1230000#1_2 -1230003#0_0 -1230003#0_1 -1230001#0_0 -1230001#0_1 -1230001#0_2 -1230002#0_0 -1230002#0_1 :cluster_1230000_1230001_w1_0 :cluster_1230000_1230001_w2_0 :cluster_1230000_1230001_w3_0 :cluster_1230000_1230001_w0_0" intLanes=":cluster_1230000_1230001_14_0 :cluster_1230000_1230001_1_0 :cluster_1230000_1230001_1_1 :cluster_1230000_1230001_15_0 :cluster_1230000_1230001_16_0 :cluster_1230000_1230001_5_0 :cluster_1230000_1230001_17_0 :cluster_1230000_1230001_18_0 :cluster_1230000_1230001_8_0 :cluster_1230000_1230001_8_1 :cluster_1230000_1230001_19_0 :cluster_1230000_1230001_20_0 :cluster_1230000_1230001_12_0 :cluster_1230000_1230001_21_0 :cluster_1230000_1230001_c0_0 :cluster_1230000_1230001_c1_0 :cluster_1230000_1230001_c2_0 :cluster_1230000_1230001_c3_0" shape="154.30,149.17 154.60,130.37 151.26,130.15 150.12,129.93 149.33,129.63 148.89,129.25 148.81,128.80 136.64,126.44 135.71,128.44 134.90,129.14 133.87,129.63 132.60,129.91 131.11,129.99 130.80,148.78 131.60,148.96 131.85,149.17 132.00,149.46 132.06,149.83 132.01,150.28 144.19,152.64 145.62,150.64 147.06,149.96 148.99,149.49 151.40,149.22">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>

    <junction id=":cluster_1230000_1230001_14_0" type="internal" x="141.71" y="148.09" incLanes=":cluster_1230000_1230001_0_0" intLanes=":cluster_1230000_1230001_5_0 :cluster_1230000_1230001_10_0 :cluster_1230000_1230001_c0_0 :cluster_1230000_1230001_c3_0"/>
    <junction id=":cluster_1230000_1230001_15_0" type="internal" x="148.85" y="140.57" incLanes=":cluster_1230000_1230001_3_0 -1230001#0_1 -1230001#0_2" intLanes=":cluster_1230000_1230001_5_0 :cluster_1230000_1230001_6_0 :cluster_1230000_1230001_7_0 :cluster_1230000_1230001_8_0 :cluster_1230000_1230001_8_1 :cluster_1230000_1230001_12_0 :cluster_1230000_1230001_13_0 :cluster_1230000_1230001_c0_0 :cluster_1230000_1230001_c1_0"/>
    <junction id=":cluster_1230000_1230001_16_0" type="internal" x="150.53" y="134.56" incLanes=":cluster_1230000_1230001_4_0" intLanes=":cluster_1230000_1230001_8_0 :cluster_1230000_1230001_8_1 :cluster_1230000_1230001_13_0 :cluster_1230000_1230001_c0_0 :cluster_1230000_1230001_c1_0"/>
    <junction id=":cluster_1230000_1230001_17_0" type="internal" x="142.49" y="133.70" incLanes=":cluster_1230000_1230001_6_0 -1230002#0_1" intLanes=":cluster_1230000_1230001_1_0 :cluster_1230000_1230001_1_1 :cluster_1230000_1230001_3_0 :cluster_1230000_1230001_8_0 :cluster_1230000_1230001_8_1 :cluster_1230000_1230001_10_0 :cluster_1230000_1230001_11_0 :cluster_1230000_1230001_12_0 :cluster_1230000_1230001_c1_0 :cluster_1230000_1230001_c2_0"/>
    <junction id=":cluster_1230000_1230001_18_0" type="internal" x="139.51" y="131.07" incLanes=":cluster_1230000_1230001_7_0" intLanes=":cluster_1230000_1230001_3_0 :cluster_1230000_1230001_12_0 :cluster_1230000_1230001_c1_0 :cluster_1230000_1230001_c2_0"/>
    <junction id=":cluster_1230000_1230001_19_0" type="internal" x="134.95" y="138.56" incLanes=":cluster_1230000_1230001_10_0 -1230000#1_1 -1230000#1_2" intLanes=":cluster_1230000_1230001_0_0 :cluster_1230000_1230001_1_0 :cluster_1230000_1230001_1_1 :cluster_1230000_1230001_5_0 :cluster_1230000_1230001_6_0 :cluster_1230000_1230001_12_0 :cluster_1230000_1230001_13_0 :cluster_1230000_1230001_c2_0 :cluster_1230000_1230001_c3_0"/>
    <junction id=":cluster_1230000_1230001_20_0" type="internal" x="134.85" y="145.35" incLanes=":cluster_1230000_1230001_11_0" intLanes=":cluster_1230000_1230001_1_0 :cluster_1230000_1230001_1_1 :cluster_1230000_1230001_6_0 :cluster_1230000_1230001_c2_0 :cluster_1230000_1230001_c3_0"/>
    <junction id=":cluster_1230000_1230001_21_0" type="internal" x="138.09" y="146.82" incLanes=":cluster_1230000_1230001_13_0 -1230003#0_1" intLanes=":cluster_1230000_1230001_1_0 :cluster_1230000_1230001_1_1 :cluster_1230000_1230001_3_0 :cluster_1230000_1230001_4_0 :cluster_1230000_1230001_5_0 :cluster_1230000_1230001_8_0 :cluster_1230000_1230001_8_1 :cluster_1230000_1230001_10_0 :cluster_1230000_1230001_c0_0 :cluster_1230000_1230001_c3_0"/>

    <connection from="-1230000#1" to="1230002#0" fromLane="1" toLane="1" via=":cluster_1230000_1230001_0_0" tl="cluster_1230000_1230001" linkIndex="0" dir="r" state="o"/>
    <connection from="-1230000#1" to="1230001#0" fromLane="1" toLane="1" via=":cluster_1230000_1230001_1_0" tl="cluster_1230000_1230001" linkIndex="1" dir="s" state="o"/>
    <connection from="-1230000#1" to="1230001#0" fromLane="2" toLane="2" via=":cluster_1230000_1230001_1_1" tl="cluster_1230000_1230001" linkIndex="2" dir="s" state="o"/>
    <connection from="-1230000#1" to="1230003#0" fromLane="2" toLane="1" via=":cluster_1230000_1230001_3_0" tl="cluster_1230000_1230001" linkIndex="3" dir="l" state="o"/>
    <connection from="-1230001#0" to="1230003#0" fromLane="1" toLane="1" via=":cluster_1230000_1230001_7_0" tl="cluster_1230000_1230001" linkIndex="7" dir="r" state="o"/>
    <connection from="-1230001#0" to="1230000#1" fromLane="1" toLane="1" via=":cluster_1230000_1230001_8_0" tl="cluster_1230000_1230001" linkIndex="8" dir="s" state="o"/>
    <connection from="-1230001#0" to="1230000#1" fromLane="2" toLane="2" via=":cluster_1230000_1230001_8_1" tl="cluster_1230000_1230001" linkIndex="9" dir="s" state="o"/>
    <connection from="-1230001#0" to="1230002#0" fromLane="2" toLane="1" via=":cluster_1230000_1230001_10_0" tl="cluster_1230000_1230001" linkIndex="10" dir="l" state="o"/>
    <connection from="-1230001#1" to="-1230001#0" fromLane="1" toLane="1" via=":1230003_2_0" dir="s" state="M"/>
    <connection from="-1230001#1" to="-1230001#0" fromLane="2" toLane="2" via=":1230003_2_1" dir="s" state="M"/>
    <connection from="-1230002#0" to="1230001#0" fromLane="1" toLane="1" via=":cluster_1230000_1230001_11_0" tl="cluster_1230000_1230001" linkIndex="11" dir="r" state="o"/>
    <connection from="-1230002#0" to="1230003#0" fromLane="1" toLane="1" via=":cluster_1230000_1230001_12_0" tl="cluster_1230000_1230001" linkIndex="12" dir="s" state="o"/>
    <connection from="-1230002#0" to="1230000#1" fromLane="1" toLane="2" via=":cluster_1230000_1230001_13_0" tl="cluster_1230000_1230001" linkIndex="13" dir="l" state="o"/>
    <connection from="-1230002#1" to="-1230002#0" fromLane="1" toLane="1" via=":1230005_1_0" dir="s" state="M"/>
    <connection from="-1230003#0" to="1230000#1" fromLane="1" toLane="1" via=":cluster_1230000_1230001_4_0" tl="cluster_1230000_1230001" linkIndex="4" dir="r" state="o"/>
    <connection from="-1230003#0" to="1230002#0" fromLane="1" toLane="1" via=":cluster_1230000_1230001_5_0" tl="cluster_1230000_1230001" linkIndex="5" dir="s" state="o"/>
    <connection from="-1230003#0" to="1230001#0" fromLane="1" toLane="2" via=":cluster_1230000_1230001_6_0" tl="cluster_1230000_1230001" linkIndex="6" dir="l" state="o"/>
    <connection from="-1230003#1" to="-1230003#0" fromLane="1" toLane="1" via=":1230007_0_0" dir="s" state="M"/>
    <connection from="1230001#0" to="1230001#1" fromLane="1" toLane="1" via=":1230003_0_0" dir="s" state="M"/>
    <connection from="1230001#0" to="1230001#1" fromLane="2" toLane="2" via=":1230003_0_1" dir="s" state="M"/>
    <connection from="1230002#0" to="1230002#1" fromLane="1" toLane="1" via=":1230005_0_0" dir="s" state="M"/>
    <connection from="1230003#0" to="1230003#1" fromLane="1" toLane="1" via=":1230007_1_0" dir="s" state="M"/>

    <connection from=":1230003_0" to="1230001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1230003_0" to="1230001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1230003_2" to="-1230001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1230003_2" to="-1230001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1230005_0" to="1230002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1230005_1" to="-1230002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1230007_0" to="-1230003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1230007_1" to="1230003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_0" to="1230002#0" fromLane="0" toLane="1" via=":cluster_1230000_1230001_14_0" dir="r" state="m"/>
    <connection from=":cluster_1230000_1230001_14" to="1230002#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1230000_1230001_1" to="1230001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_1" to="1230001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_3" to="1230003#0" fromLane="0" toLane="1" via=":cluster_1230000_1230001_15_0" dir="l" state="m"/>
    <connection from=":cluster_1230000_1230001_15" to="1230003#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1230000_1230001_4" to="1230000#1" fromLane="0" toLane="1" via=":cluster_1230000_1230001_16_0" dir="r" state="m"/>
    <connection from=":cluster_1230000_1230001_16" to="1230000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1230000_1230001_5" to="1230002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_6" to="1230001#0" fromLane="0" toLane="2" via=":cluster_1230000_1230001_17_0" dir="l" state="m"/>
    <connection from=":cluster_1230000_1230001_17" to="1230001#0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1230000_1230001_7" to="1230003#0" fromLane="0" toLane="1" via=":cluster_1230000_1230001_18_0" dir="r" state="m"/>
    <connection from=":cluster_1230000_1230001_18" to="1230003#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1230000_1230001_8" to="1230000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_8" to="1230000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_10" to="1230002#0" fromLane="0" toLane="1" via=":cluster_1230000_1230001_19_0" dir="l" state="m"/>
    <connection from=":cluster_1230000_1230001_19" to="1230002#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1230000_1230001_11" to="1230001#0" fromLane="0" toLane="1" via=":cluster_1230000_1230001_20_0" dir="r" state="m"/>
    <connection from=":cluster_1230000_1230001_20" to="1230001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1230000_1230001_12" to="1230003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_13" to="1230000#1" fromLane="0" toLane="2" via=":cluster_1230000_1230001_21_0" dir="l" state="m"/>
    <connection from=":cluster_1230000_1230001_21" to="1230000#1" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":1230002_w0" to="-1230000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1230000#1" to=":1230002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230003_c0" to=":1230003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230003_c1" to=":1230003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230003_w0" to=":1230003_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1230003_w0" to="1230001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1230001#0" to=":1230003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230003_w1" to=":1230003_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1230003_w1" to="-1230001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1230001#1" to=":1230003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230004_w0" to="-1230001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1230001#1" to=":1230004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230005_c0" to=":1230005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230005_c1" to=":1230005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230005_w0" to=":1230005_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1230005_w0" to="1230002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1230002#0" to=":1230005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230005_w1" to=":1230005_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1230005_w1" to="-1230002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1230002#1" to=":1230005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230006_w0" to="-1230002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1230002#1" to=":1230006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230007_c0" to=":1230007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230007_c1" to=":1230007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230007_w0" to=":1230007_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1230007_w0" to="-1230003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1230003#1" to=":1230007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230007_w1" to=":1230007_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1230007_w1" to="1230003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1230003#0" to=":1230007_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1230008_w0" to="-1230003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1230003#1" to=":1230008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_c0" to=":cluster_1230000_1230001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_c1" to=":cluster_1230000_1230001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_c2" to=":cluster_1230000_1230001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_c3" to=":cluster_1230000_1230001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_w0" to=":cluster_1230000_1230001_c3" fromLane="0" toLane="0" tl="cluster_1230000_1230001" linkIndex="17" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_w0" to="1230002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1230000#1" to=":cluster_1230000_1230001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_w1" to=":cluster_1230000_1230001_c0" fromLane="0" toLane="0" tl="cluster_1230000_1230001" linkIndex="14" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_w1" to="1230000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1230003#0" to=":cluster_1230000_1230001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_w2" to=":cluster_1230000_1230001_c1" fromLane="0" toLane="0" tl="cluster_1230000_1230001" linkIndex="15" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_w2" to="1230003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1230001#0" to=":cluster_1230000_1230001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_w3" to=":cluster_1230000_1230001_c2" fromLane="0" toLane="0" tl="cluster_1230000_1230001" linkIndex="16" dir="s" state="M"/>
    <connection from=":cluster_1230000_1230001_w3" to="1230001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1230002#0" to=":cluster_1230000_1230001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
