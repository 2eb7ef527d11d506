<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_04, osm/parma.osm cropped to bbox 10.3100790,44.8030920,10.3138840,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603615.03,-4961923.95" convBoundary="0.00,0.00,280.82,279.88" origBoundary="10.310206,44.803182,10.313757,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>

    <edge id=":1190000_0" function="internal">
        <lane id=":1190000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.04" shape="147.59,141.66 145.14,141.97 143.37,142.99 142.29,144.73 141.90,147.17"/>
    </edge>
    <edge id=":1190000_1" function="internal">
        <lane id=":1190000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.41" shape="147.59,141.66 133.19,141.43"/>
    </edge>
    <edge id=":1190000_2" function="internal">
        <lane id=":1190000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="14.20" shape="147.59,141.66 143.75,141.05 141.02,139.35 139.42,136.57 138.93,132.71"/>
    </edge>
    <edge id=":1190000_3" function="internal">
        <lane id=":1190000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.04" shape="142.13,132.77 142.44,135.22 143.46,136.99 145.20,138.07 147.64,138.46"/>
    </edge>
    <edge id=":1190000_4" function="internal">
        <lane id=":1190000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.41" shape="142.13,132.77 141.90,147.17"/>
    </edge>
    <edge id=":1190000_5" function="internal">
        <lane id=":1190000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="14.20" shape="142.13,132.77 141.52,136.61 139.82,139.34 137.05,140.94 133.19,141.43"/>
    </edge>
    <edge id=":1190000_6" function="internal">
        <lane id=":1190000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.04" shape="133.23,138.23 135.69,137.92 137.46,136.90 138.54,135.16 138.93,132.71"/>
    </edge>
    <edge id=":1190000_7" function="internal">
        <lane id=":1190000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.41" shape="133.23,138.23 147.64,138.46"/>
    </edge>
    <edge id=":1190000_8" function="internal">
        <lane id=":1190000_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="14.20" shape="133.23,138.23 137.08,138.84 139.81,140.54 141.41,143.31 141.90,147.17"/>
    </edge>
    <edge id=":1190000_9" function="internal">
        <lane id=":1190000_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.04" shape="138.70,147.12 138.39,144.67 137.37,142.90 135.63,141.82 133.19,141.43"/>
    </edge>
    <edge id=":1190000_10" function="internal">
        <lane id=":1190000_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.41" shape="138.70,147.12 138.93,132.71"/>
    </edge>
    <edge id=":1190000_11" function="internal">
        <lane id=":1190000_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="14.20" shape="138.70,147.12 139.31,143.28 141.01,140.55 143.78,138.95 147.64,138.46"/>
    </edge>
    <edge id=":1190000_c0" function="crossing" crossingEdges="1190000#0 -1190000#0">
        <lane id=":1190000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.67,136.83 145.57,143.23" outlineShape="147.67,136.86 147.56,143.26 147.56,143.36 147.56,143.26 146.34,143.35 145.34,143.67 144.55,144.21 143.98,144.98 143.86,145.31 143.57,143.19 143.67,136.79 144.03,134.69 144.14,135.02 144.68,135.81 145.45,136.38 146.45,136.73"/>
    </edge>
    <edge id=":1190000_c1" function="crossing" crossingEdges="1190003#0 -1190003#0">
        <lane id=":1190000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.30,134.69 143.70,134.79" outlineShape="137.33,132.69 143.73,132.79 147.67,136.86 147.70,134.86 145.73,132.83 143.83,132.80 147.66,136.86 133.27,136.62 134.49,136.54 135.49,136.22 136.28,135.68 136.85,134.91 137.20,133.91"/>
    </edge>
    <edge id=":1190000_c2" function="crossing" crossingEdges="1190001#0 -1190001#0">
        <lane id=":1190000_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.16,143.06 135.26,136.66" outlineShape="133.16,143.03 133.26,136.63 137.33,132.69 135.33,132.65 133.29,134.63 133.26,136.63 137.32,132.70 137.10,147.09 137.01,145.87 136.69,144.87 136.15,144.08 135.38,143.51 134.38,143.16"/>
    </edge>
    <edge id=":1190000_c3" function="crossing" crossingEdges="1190002#0 -1190002#0">
        <lane id=":1190000_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.53,145.20 137.13,145.10" outlineShape="143.50,147.20 137.10,147.10 133.16,143.03 133.13,145.03 135.10,147.07 137.10,147.10 133.16,143.04 147.56,143.26 146.34,143.35 145.34,143.67 144.55,144.21 143.98,144.98 143.63,145.98"/>
    </edge>
    <edge id=":1190000_w0" function="walkingarea">
        <lane id=":1190000_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="143.50,147.19 145.50,147.23 147.53,145.26 147.56,143.26 146.34,143.35 145.34,143.67 144.55,144.21 143.98,144.98 143.63,145.98"/>
    </edge>
    <edge id=":1190000_w1" function="walkingarea">
        <lane id=":1190000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="147.67,136.86 147.70,134.86 145.73,132.83 143.73,132.79 143.82,134.02 144.14,135.02 144.68,135.81 145.45,136.38 146.45,136.73"/>
    </edge>
    <edge id=":1190000_w2" function="walkingarea">
        <lane id=":1190000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="137.33,132.69 135.33,132.65 133.29,134.63 133.26,136.63 134.49,136.54 135.49,136.22 136.28,135.68 136.85,134.91 137.20,133.91"/>
    </edge>
    <edge id=":1190000_w3" function="walkingarea">
        <lane id=":1190000_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="133.16,143.03 133.13,145.03 135.10,147.07 137.10,147.10 137.01,145.87 136.69,144.87 136.15,144.08 135.38,143.51 134.38,143.16"/>
    </edge>
    <edge id=":1190002_0" function="internal">
        <lane id=":1190002_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="156.42,141.80 152.42,141.74"/>
    </edge>
    <edge id=":1190002_1" function="internal">
        <lane id=":1190002_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="152.48,138.54 156.48,138.60"/>
    </edge>
    <edge id=":1190002_c0" function="crossing" crossingEdges="1190000#1 -1190000#1">
        <lane id=":1190002_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.50,136.97 154.40,143.37" outlineShape="156.50,137.00 156.40,143.40 152.40,143.34 152.37,145.34 156.37,145.40 156.40,143.50 152.40,143.34 152.50,136.94 156.50,137.00 156.53,135.00 152.53,134.94 152.50,136.94"/>
    </edge>
    <edge id=":1190002_c1" function="crossing" crossingEdges="-1190000#0 1190000#0">
        <lane id=":1190002_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="154.40,143.37 154.50,136.97" outlineShape="152.40,143.34 152.50,136.94 156.50,136.90 156.53,135.00 152.53,134.94 152.50,136.94 156.50,137.00 152.50,136.94 156.50,137.00 156.40,143.40"/>
    </edge>
    <edge id=":1190002_w0" function="walkingarea">
        <lane id=":1190002_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="156.40,143.40 152.40,143.34 152.37,145.34 156.37,145.40 156.40,143.40 152.40,143.34"/>
    </edge>
    <edge id=":1190002_w1" function="walkingarea">
        <lane id=":1190002_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="152.50,136.94 156.50,137.00 156.53,135.00 152.53,134.94 152.50,136.94 156.50,137.00"/>
    </edge>
    <edge id=":1190003_0" function="internal">
        <lane id=":1190003_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="191.29,142.36 187.29,142.30"/>
    </edge>
    <edge id=":1190003_1" function="internal">
        <lane id=":1190003_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="187.35,139.10 191.35,139.16"/>
    </edge>
    <edge id=":1190003_c0" function="crossing" crossingEdges="1190000#2 -1190000#2">
        <lane id=":1190003_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="189.37,137.53 189.27,143.93" outlineShape="191.37,137.56 191.27,143.96 187.24,145.90 191.24,145.96 191.27,143.96 187.27,143.90 191.27,143.96 187.27,143.90 187.37,137.50 191.37,137.56 191.40,135.56 187.40,135.50"/>
    </edge>
    <edge id=":1190003_c1" function="crossing" crossingEdges="-1190000#1 1190000#1">
        <lane id=":1190003_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="189.27,143.93 189.37,137.53" outlineShape="187.27,143.90 187.37,137.40 191.37,137.56 191.40,135.56 187.40,135.50 187.37,137.50 191.37,137.56 191.27,143.96 187.27,143.90 187.24,145.90 191.24,145.96 191.27,143.96"/>
    </edge>
    <edge id=":1190003_w0" function="walkingarea">
        <lane id=":1190003_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="191.27,143.96 187.27,143.90 187.24,145.90 191.24,145.96 191.27,143.96 187.27,143.90"/>
    </edge>
    <edge id=":1190003_w1" function="walkingarea">
        <lane id=":1190003_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="187.37,137.50 191.37,137.56 191.40,135.56 187.40,135.50 187.37,137.50 191.37,137.56"/>
    </edge>
    <edge id=":1190004_w0" function="walkingarea">
        <lane id=":1190004_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="280.77,145.41 280.74,147.41 280.90,137.01 280.87,139.01"/>
    </edge>
    <edge id=":1190006_0" function="internal">
        <lane id=":1190006_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="104.28,140.96 100.28,140.90"/>
    </edge>
    <edge id=":1190006_1" function="internal">
        <lane id=":1190006_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="100.34,137.70 104.34,137.76"/>
    </edge>
    <edge id=":1190006_c0" function="crossing" crossingEdges="-1190001#0 1190001#0">
        <lane id=":1190006_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="102.36,136.13 102.26,142.53" outlineShape="104.36,136.16 104.26,142.56 100.23,144.50 104.23,144.56 104.26,142.56 100.26,142.50 104.26,142.56 100.26,142.50 100.36,136.10 104.36,136.16 104.39,134.16 100.39,134.10"/>
    </edge>
    <edge id=":1190006_c1" function="crossing" crossingEdges="1190001#1 -1190001#1">
        <lane id=":1190006_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="102.26,142.53 102.36,136.13" outlineShape="100.26,142.50 100.36,136.10 104.36,136.16 104.39,134.16 100.39,134.10 100.36,136.00 104.36,136.16 104.26,142.56 104.26,142.66"/>
    </edge>
    <edge id=":1190006_w0" function="walkingarea">
        <lane id=":1190006_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="104.26,142.56 100.26,142.50 100.23,144.50 104.23,144.56 104.26,142.56 100.26,142.50"/>
    </edge>
    <edge id=":1190006_w1" function="walkingarea">
        <lane id=":1190006_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="100.36,136.10 104.36,136.16 104.39,134.16 100.39,134.10 100.36,136.10 104.36,136.16"/>
    </edge>
    <edge id=":1190007_w0" function="walkingarea">
        <lane id=":1190007_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="0.05,134.48 0.08,132.48 -0.08,142.88 -0.05,140.88"/>
    </edge>
    <edge id=":1190009_0" function="internal">
        <lane id=":1190009_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="140.66,223.52 140.60,227.52"/>
    </edge>
    <edge id=":1190009_1" function="internal">
        <lane id=":1190009_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="137.40,227.46 137.46,223.46"/>
    </edge>
    <edge id=":1190009_c0" function="crossing" crossingEdges="-1190002#0 1190002#0">
        <lane id=":1190009_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.83,225.44 142.23,225.54" outlineShape="135.86,223.44 142.26,223.54 142.20,227.54 142.26,223.54 142.20,227.54 135.80,227.44"/>
    </edge>
    <edge id=":1190009_c1" function="crossing" crossingEdges="1190002#1 -1190002#1">
        <lane id=":1190009_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="142.23,225.54 135.83,225.44" outlineShape="142.20,227.54 135.80,227.44 135.86,223.44 133.86,223.41 133.80,227.41 135.70,227.44 135.86,223.44 142.26,223.54 142.20,227.54 144.20,227.57 144.26,223.57 142.26,223.54"/>
    </edge>
    <edge id=":1190009_w0" function="walkingarea">
        <lane id=":1190009_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="142.26,223.54 142.20,227.54 144.20,227.57 144.26,223.57 142.26,223.54 142.20,227.54"/>
    </edge>
    <edge id=":1190009_w1" function="walkingarea">
        <lane id=":1190009_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="135.80,227.44 135.86,223.44 133.86,223.41 133.80,227.41 135.80,227.44 135.86,223.44"/>
    </edge>
    <edge id=":1190010_w0" function="walkingarea">
        <lane id=":1190010_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="134.95,279.83 132.95,279.80 143.35,279.96 141.35,279.93"/>
    </edge>
    <edge id=":1190012_0" function="internal">
        <lane id=":1190012_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="143.47,49.20 143.41,53.20"/>
    </edge>
    <edge id=":1190012_1" function="internal">
        <lane id=":1190012_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="140.21,53.14 140.27,49.14"/>
    </edge>
    <edge id=":1190012_c0" function="crossing" crossingEdges="1190003#1 -1190003#1">
        <lane id=":1190012_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.64,51.12 145.04,51.22" outlineShape="138.57,49.12 145.07,49.22 145.01,53.22 145.07,49.22 145.01,53.22 138.61,53.12"/>
    </edge>
    <edge id=":1190012_c1" function="crossing" crossingEdges="-1190003#0 1190003#0">
        <lane id=":1190012_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.04,51.22 138.64,51.12" outlineShape="145.01,53.22 138.61,53.12 138.67,49.12 136.67,49.09 136.61,53.09 138.51,53.12 138.67,49.12 145.07,49.22 145.17,49.22"/>
    </edge>
    <edge id=":1190012_w0" function="walkingarea">
        <lane id=":1190012_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="145.07,49.22 145.01,53.22 147.01,53.25 147.07,49.25 145.07,49.22 145.01,53.22"/>
    </edge>
    <edge id=":1190012_w1" function="walkingarea">
        <lane id=":1190012_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="138.61,53.12 138.67,49.12 136.67,49.09 136.61,53.09 138.61,53.12 138.67,49.12"/>
    </edge>
    <edge id=":1190013_w0" function="walkingarea">
        <lane id=":1190013_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="145.87,0.05 147.87,0.08 137.47,-0.08 139.47,-0.05"/>
    </edge>

    <edge id="-1190000#0" from="1190002" to="1190000" name="Via crossroad 04 1" priority="3" type="highway.residential" shape="154.45,140.17 146.43,140.04 140.41,139.94">
        <lane id="-1190000#0_0" index="0" allow="pedestrian" speed="8.33" length="4.83" width="2.00" shape="152.38,144.34 147.55,144.26"/>
        <lane id="-1190000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.83" shape="152.42,141.74 147.59,141.66"/>
    </edge>
    <edge id="-1190000#1" from="1190003" to="1190002" name="Via crossroad 04 1" priority="3" type="highway.residential">
        <lane id="-1190000#1_0" index="0" allow="pedestrian" speed="8.33" length="30.87" width="2.00" shape="187.25,144.90 156.38,144.40"/>
        <lane id="-1190000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.87" shape="187.29,142.30 156.42,141.80"/>
    </edge>
    <edge id="-1190000#2" from="1190004" to="1190003" name="Via crossroad 04 1" priority="3" type="highway.residential">
        <lane id="-1190000#2_0" index="0" allow="pedestrian" speed="8.33" length="89.51" width="2.00" shape="280.75,146.41 191.25,144.96"/>
        <lane id="-1190000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="89.51" shape="280.79,143.81 191.29,142.36"/>
    </edge>
    <edge id="-1190001#0" from="1190006" to="1190000" name="Via crossroad 04 2" priority="3" type="highway.residential" shape="102.31,139.33 134.39,139.85 140.41,139.94">
        <lane id="-1190001#0_0" index="0" allow="pedestrian" speed="8.33" length="28.90" width="2.00" shape="104.38,135.16 133.27,135.63"/>
        <lane id="-1190001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.90" shape="104.34,137.76 133.23,138.23"/>
    </edge>
    <edge id="-1190001#1" from="1190007" to="1190006" name="Via crossroad 04 2" priority="3" type="highway.residential">
        <lane id="-1190001#1_0" index="0" allow="pedestrian" speed="8.33" length="100.32" width="2.00" shape="0.07,133.48 100.38,135.10"/>
        <lane id="-1190001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="100.32" shape="0.03,136.08 100.34,137.70"/>
    </edge>
    <edge id="-1190002#0" from="1190009" to="1190000" name="Via crossroad 04 3" priority="3" type="highway.residential" shape="139.03,225.49 140.32,145.94 140.41,139.94">
        <lane id="-1190002#0_0" index="0" allow="pedestrian" speed="8.33" length="76.35" width="2.00" shape="134.86,223.42 136.10,147.08"/>
        <lane id="-1190002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="76.35" shape="137.46,223.46 138.70,147.12"/>
    </edge>
    <edge id="-1190002#1" from="1190010" to="1190009" name="Via crossroad 04 3" priority="3" type="highway.residential">
        <lane id="-1190002#1_0" index="0" allow="pedestrian" speed="8.33" length="52.40" width="2.00" shape="133.95,279.81 134.80,227.42"/>
        <lane id="-1190002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="52.40" shape="136.55,279.85 137.40,227.46"/>
    </edge>
    <edge id="-1190003#0" from="1190012" to="1190000" name="Via crossroad 04 4" priority="3" type="highway.residential" shape="141.84,51.17 140.51,133.94 140.41,139.94">
        <lane id="-1190003#0_0" index="0" allow="pedestrian" speed="8.33" length="79.58" width="2.00" shape="146.01,53.24 144.73,132.81"/>
        <lane id="-1190003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.58" shape="143.41,53.20 142.13,132.77"/>
    </edge>
    <edge id="-1190003#1" from="1190013" to="1190012" name="Via crossroad 04 4" priority="3" type="highway.residential">
        <lane id="-1190003#1_0" index="0" allow="pedestrian" speed="8.33" length="49.18" width="2.00" shape="146.87,0.07 146.07,49.24"/>
        <lane id="-1190003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="49.18" shape="144.27,0.03 143.47,49.20"/>
    </edge>
    <edge id="1190000#0" from="1190000" to="1190002" name="Via crossroad 04 1" priority="3" type="highway.residential" shape="140.41,139.94 146.43,140.04 154.45,140.17">
        <lane id="1190000#0_0" index="0" allow="pedestrian" speed="8.33" length="4.83" width="2.00" shape="147.69,135.86 152.52,135.94"/>
        <lane id="1190000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.83" shape="147.64,138.46 152.48,138.54"/>
    </edge>
    <edge id="1190000#1" from="1190002" to="1190003" name="Via crossroad 04 1" priority="3" type="highway.residential">
        <lane id="1190000#1_0" index="0" allow="pedestrian" speed="8.33" length="30.87" width="2.00" shape="156.52,136.00 187.39,136.50"/>
        <lane id="1190000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.87" shape="156.48,138.60 187.35,139.10"/>
    </edge>
    <edge id="1190000#2" from="1190003" to="1190004" name="Via crossroad 04 1" priority="3" type="highway.residential">
        <lane id="1190000#2_0" index="0" allow="pedestrian" speed="8.33" length="89.51" width="2.00" shape="191.39,136.56 280.89,138.01"/>
        <lane id="1190000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="89.51" shape="191.35,139.16 280.85,140.61"/>
    </edge>
    <edge id="1190001#0" from="1190000" to="1190006" name="Via crossroad 04 2" priority="3" type="highway.residential" shape="140.41,139.94 134.39,139.85 102.31,139.33">
        <lane id="1190001#0_0" index="0" allow="pedestrian" speed="8.33" length="28.91" width="2.00" shape="133.15,144.03 104.24,143.56"/>
        <lane id="1190001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="28.91" shape="133.19,141.43 104.28,140.96"/>
    </edge>
    <edge id="1190001#1" from="1190006" to="1190007" name="Via crossroad 04 2" priority="3" type="highway.residential">
        <lane id="1190001#1_0" index="0" allow="pedestrian" speed="8.33" length="100.32" width="2.00" shape="100.24,143.50 -0.07,141.88"/>
        <lane id="1190001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="100.32" shape="100.28,140.90 -0.03,139.28"/>
    </edge>
    <edge id="1190002#0" from="1190000" to="1190009" name="Via crossroad 04 3" priority="3" type="highway.residential" shape="140.41,139.94 140.32,145.94 139.03,225.49">
        <lane id="1190002#0_0" index="0" allow="pedestrian" speed="8.33" length="76.36" width="2.00" shape="144.50,147.21 143.26,223.56"/>
        <lane id="1190002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="76.36" shape="141.90,147.17 140.66,223.52"/>
    </edge>
    <edge id="1190002#1" from="1190009" to="1190010" name="Via crossroad 04 3" priority="3" type="highway.residential">
        <lane id="1190002#1_0" index="0" allow="pedestrian" speed="8.33" length="52.40" width="2.00" shape="143.20,227.56 142.35,279.95"/>
        <lane id="1190002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="52.40" shape="140.60,227.52 139.75,279.91"/>
    </edge>
    <edge id="1190003#0" from="1190000" to="1190012" name="Via crossroad 04 4" priority="3" type="highway.residential" shape="140.41,139.94 140.51,133.94 141.84,51.17">
        <lane id="1190003#0_0" index="0" allow="pedestrian" speed="8.33" length="79.58" width="2.00" shape="136.33,132.67 137.61,53.10"/>
        <lane id="1190003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.58" shape="138.93,132.71 140.21,53.14"/>
    </edge>
    <edge id="1190003#1" from="1190012" to="1190013" name="Via crossroad 04 4" priority="3" type="highway.residential">
        <lane id="1190003#1_0" index="0" allow="pedestrian" speed="8.33" length="49.18" width="2.00" shape="137.67,49.10 138.47,-0.07"/>
        <lane id="1190003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="49.18" shape="140.27,49.14 141.07,-0.03"/>
    </edge>

    <junction id="1190000" type="allway_stop" x="140.41" y="139.94" incLanes="-1190000#0_0 -1190000#0_1 -1190003#0_0 -1190003#0_1 -1190001#0_0 -1190001#0_1 -1190002#0_0 -1190002#0_1 :1190000_w1_0 :1190000_w2_0 :1190000_w3_0 :1190000_w0_0" intLanes=":1190000_0_0 :1190000_1_0 :1190000_2_0 :1190000_3_0 :1190000_4_0 :1190000_5_0 :1190000_6_0 :1190000_7_0 :1190000_8_0 :1190000_9_0 :1190000_10_0 :1190000_11_0 :1190000_c0_0 :1190000_c1_0 :1190000_c2_0 :1190000_c3_0" shape="147.53,145.26 147.70,134.86 146.59,134.62 146.21,134.34 145.93,133.94 145.77,133.44 145.73,132.83 135.33,132.65 135.09,133.77 134.80,134.15 134.41,134.43 133.90,134.59 133.29,134.63 133.13,145.03 134.24,145.27 134.63,145.56 134.90,145.95 135.06,146.46 135.10,147.07 145.50,147.23 145.74,146.12 146.02,145.73 146.42,145.46 146.92,145.30">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110111110000" foes="0011110111110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110111" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="1190002" type="priority" x="154.45" y="140.17" incLanes="-1190000#1_0 -1190000#1_1 1190000#0_0 1190000#0_1 :1190002_w1_0 :1190002_w0_0" intLanes=":1190002_0_0 :1190002_1_0 :1190002_c0_0 :1190002_c1_0" shape="156.37,145.40 156.53,135.00 152.53,134.94 152.37,145.34">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1190003" type="priority" x="189.32" y="140.73" incLanes="-1190000#2_0 -1190000#2_1 1190000#1_0 1190000#1_1 :1190003_w1_0 :1190003_w0_0" intLanes=":1190003_0_0 :1190003_1_0 :1190003_c0_0 :1190003_c1_0" shape="191.24,145.96 191.40,135.56 187.40,135.50 187.24,145.90">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1190004" type="dead_end" x="280.82" y="142.21" incLanes="1190000#2_0 1190000#2_1" intLanes="" shape="280.82,142.21 280.90,137.01 280.82,142.21"/>
    <junction id="1190006" type="priority" x="102.31" y="139.33" incLanes="1190001#0_0 1190001#0_1 -1190001#1_0 -1190001#1_1 :1190006_w1_0 :1190006_w0_0" intLanes=":1190006_0_0 :1190006_1_0 :1190006_c0_0 :1190006_c1_0" shape="104.23,144.56 104.39,134.16 100.39,134.10 100.23,144.50">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1190007" type="dead_end" x="0.00" y="137.68" incLanes="1190001#1_0 1190001#1_1" intLanes="" shape="0.00,137.68 -0.08,142.88 0.00,137.68"/>
    <junction id="1190009" type="priority" x="139.03" y="225.49" incLanes="1190002#0_0 1190002#0_1 -1190002#1_0 -1190002#1_1 :1190009_w1_0 :1190009_w0_0" intLanes=":1190009_0_0 :1190009_1_0 :1190009_c0_0 :1190009_c1_0" shape="144.26,223.57 133.86,223.41 133.80,227.41 144.20,227.57">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1190010" type="dead_end" x="138.15" y="279.88" incLanes="1190002#1_0 1190002#1_1" intLanes="" shape="138.15,279.88 143.35,279.96 138.15,279.88"/>
    <junction id="1190012" type="priority" x="141.84" y="51.17" incLanes="-1190003#1_0 -1190003#1_1 1190003#0_0 1190003#0_1 :1190012_w1_0 :1190012_w0_0" intLanes=":1190012_0_0 :1190012_1_0 :1190012_c0_0 :1190012_c1_0" shape="147.07,49.25 136.67,49.09 136.61,53.09 147.01,53.25">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1190013" type="dead_end" x="142.67" y="0.00" incLanes="1190003#1_0 1190003#1_1" intLanes="" shape="142.67,-0.00 137.47,-0.08 142.67,-0.00"/>

    <connection from="-1190000#0" to="1190002#0" fromLane="1" toLane="1" via=":1190000_0_0" dir="r" state="w"/>
    <connection from="-1190000#0" to="1190001#0" fromLane="1" toLane="1" via=":1190000_1_0" dir="s" state="w"/>
    <connection from="-1190000#0" to="1190003#0" fromLane="1" toLane="1" via=":1190000_2_0" dir="l" state="w"/>
    <connection from="-1190000#1" to="-1190000#0" fromLane="1" toLane="1" via=":1190002_0_0" dir="s" state="M"/>
    <connection from="-1190000#2" to="-1190000#1" fromLane="1" toLane="1" via=":1190003_0_0" dir="s" state="M"/>
    <connection from="-1190001#0" to="1190003#0" fromLane="1" toLane="1" via=":1190000_6_0" dir="r" state="w"/>
    <connection from="-1190001#0" to="1190000#0" fromLane="1" toLane="1" via=":1190000_7_0" dir="s" state="w"/>
    <connection from="-1190001#0" to="1190002#0" fromLane="1" toLane="1" via=":1190000_8_0" dir="l" state="w"/>
    <connection from="-1190001#1" to="-1190001#0" fromLane="1" toLane="1" via=":1190006_1_0" dir="s" state="M"/>
    <connection from="-1190002#0" to="1190001#0" fromLane="1" toLane="1" via=":1190000_9_0" dir="r" state="w"/>
    <connection from="-1190002#0" to="1190003#0" fromLane="1" toLane="1" via=":1190000_10_0" dir="s" state="w"/>
    <connection from="-1190002#0" to="1190000#0" fromLane="1" toLane="1" via=":1190000_11_0" dir="l" state="w"/>
    <connection from="-1190002#1" to="-1190002#0" fromLane="1" toLane="1" via=":1190009_1_0" dir="s" state="M"/>
    <connection from="-1190003#0" to="1190000#0" fromLane="1" toLane="1" via=":1190000_3_0" dir="r" state="w"/>
    <connection from="-1190003#0" to="1190002#0" fromLane="1" toLane="1" via=":1190000_4_0" dir="s" state="w"/>
    <connection from="-1190003#0" to="1190001#0" fromLane="1" toLane="1" via=":1190000_5_0" dir="l" state="w"/>
    <connection from="-1190003#1" to="-1190003#0" fromLane="1" toLane="1" via=":1190012_0_0" dir="s" state="M"/>
    <connection from="1190000#0" to="1190000#1" fromLane="1" toLane="1" via=":1190002_1_0" dir="s" state="M"/>
    <connection from="1190000#1" to="1190000#2" fromLane="1" toLane="1" via=":1190003_1_0" dir="s" state="M"/>
    <connection from="1190001#0" to="1190001#1" fromLane="1" toLane="1" via=":1190006_0_0" dir="s" state="M"/>
    <connection from="1190002#0" to="1190002#1" fromLane="1" toLane="1" via=":1190009_0_0" dir="s" state="M"/>
    <connection from="1190003#0" to="1190003#1" fromLane="1" toLane="1" via=":1190012_1_0" dir="s" state="M"/>

    <connection from=":1190000_0" to="1190002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1190000_1" to="1190001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190000_2" to="1190003#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1190000_3" to="1190000#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1190000_4" to="1190002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190000_5" to="1190001#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1190000_6" to="1190003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1190000_7" to="1190000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190000_8" to="1190002#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1190000_9" to="1190001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1190000_10" to="1190003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190000_11" to="1190000#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1190002_0" to="-1190000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190002_1" to="1190000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190003_0" to="-1190000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190003_1" to="1190000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190006_0" to="1190001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190006_1" to="-1190001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190009_0" to="1190002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190009_1" to="-1190002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190012_0" to="-1190003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1190012_1" to="1190003#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1190000_c0" to=":1190000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190000_c1" to=":1190000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190000_c2" to=":1190000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190000_c3" to=":1190000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190000_w0" to=":1190000_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190000_w0" to="1190002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1190000#0" to=":1190000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190000_w1" to=":1190000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190000_w1" to="1190000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1190003#0" to=":1190000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190000_w2" to=":1190000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190000_w2" to="1190003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1190001#0" to=":1190000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190000_w3" to=":1190000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190000_w3" to="1190001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1190002#0" to=":1190000_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190002_c0" to=":1190002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190002_c1" to=":1190002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190002_w0" to=":1190002_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190002_w0" to="-1190000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1190000#1" to=":1190002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190002_w1" to=":1190002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190002_w1" to="1190000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1190000#0" to=":1190002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190003_c0" to=":1190003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190003_c1" to=":1190003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190003_w0" to=":1190003_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190003_w0" to="-1190000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1190000#2" to=":1190003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190003_w1" to=":1190003_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190003_w1" to="1190000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1190000#1" to=":1190003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190004_w0" to="-1190000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1190000#2" to=":1190004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190006_c0" to=":1190006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190006_c1" to=":1190006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190006_w0" to=":1190006_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190006_w0" to="1190001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1190001#0" to=":1190006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190006_w1" to=":1190006_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190006_w1" to="-1190001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1190001#1" to=":1190006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190007_w0" to="-1190001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1190001#1" to=":1190007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190009_c0" to=":1190009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190009_c1" to=":1190009_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190009_w0" to=":1190009_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190009_w0" to="1190002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1190002#0" to=":1190009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190009_w1" to=":1190009_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190009_w1" to="-1190002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1190002#1" to=":1190009_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190010_w0" to="-1190002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1190002#1" to=":1190010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190012_c0" to=":1190012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190012_c1" to=":1190012_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190012_w0" to=":1190012_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190012_w0" to="-1190003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1190003#1" to=":1190012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190012_w1" to=":1190012_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1190012_w1" to="1190003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1190003#0" to=":1190012_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1190013_w0" to="-1190003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1190003#1" to=":1190013_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
