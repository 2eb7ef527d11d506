<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_tjunction_02, osm/parma.osm cropped to bbox 10.2994250,44.8068710,10.3032300,44.8095700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602765.72,-4962330.22" convBoundary="0.00,0.00,280.83,142.18" origBoundary="10.299552,44.806961,10.303103,44.808221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1090000_0" function="internal">
        <lane id=":1090000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="147.09,141.64 133.69,141.42"/>
    </edge>
    <edge id=":1090000_1" function="internal">
        <lane id=":1090000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="3.68" shape="147.09,141.64 143.47,141.00"/>
    </edge>
    <edge id=":1090000_6" function="internal">
        <lane id=":1090000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.01" length="10.53" shape="143.47,141.00 140.90,139.21 139.39,136.28 138.94,132.20"/>
    </edge>
    <edge id=":1090000_2" function="internal">
        <lane id=":1090000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.05" shape="142.14,132.25 142.41,134.93 143.34,136.85 144.91,138.02 147.14,138.44"/>
    </edge>
    <edge id=":1090000_3" function="internal">
        <lane id=":1090000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.00" length="14.20" shape="142.14,132.25 141.55,136.32 139.95,139.20 137.33,140.90 133.69,141.42"/>
    </edge>
    <edge id=":1090000_4" function="internal">
        <lane id=":1090000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="133.74,138.22 135.98,137.88 137.59,136.76 137.89,136.18"/>
    </edge>
    <edge id=":1090000_5" function="internal">
        <lane id=":1090000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="133.74,138.22 147.14,138.44"/>
    </edge>
    <edge id=":1090000_7" function="internal">
        <lane id=":1090000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="137.89,136.18 138.58,134.87 138.94,132.20"/>
    </edge>
    <edge id=":1090000_c0" function="crossing" crossingEdges="1090000#1 -1090000#1">
        <lane id=":1090000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.16,136.81 145.06,143.20" outlineShape="147.16,136.84 147.06,143.24 147.06,143.34 147.06,143.24 143.06,143.17 143.17,136.77 144.03,134.57 144.09,134.79 144.56,135.67 145.23,136.31 146.10,136.70"/>
    </edge>
    <edge id=":1090000_c1" function="crossing" crossingEdges="1090001#0 -1090001#0">
        <lane id=":1090000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.31,134.17 143.70,134.28" outlineShape="137.34,132.18 143.74,132.28 143.84,132.28 143.74,132.28 143.81,133.66 144.09,134.79 144.56,135.67 145.23,136.30 135.72,136.15 136.41,135.54 136.91,134.67 137.22,133.55"/>
    </edge>
    <edge id=":1090000_c2" function="crossing" crossingEdges="-1090000#0 1090000#0">
        <lane id=":1090000_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.66,143.05 135.77,136.66" outlineShape="133.66,143.02 133.77,136.62 134.84,136.52 135.72,136.15 136.41,135.54 136.91,134.67 136.97,134.46 137.77,136.69 137.66,143.09 133.66,143.12 133.62,146.02 147.01,146.24 147.06,143.24 143.06,143.17 137.66,143.09"/>
    </edge>
    <edge id=":1090000_w0" function="walkingarea">
        <lane id=":1090000_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.47" width="4.00" shape="137.66,143.09 133.66,143.02 133.62,146.02 147.01,146.24 147.06,143.24 143.06,143.17"/>
    </edge>
    <edge id=":1090000_w1" function="walkingarea">
        <lane id=":1090000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="147.16,136.84 147.21,133.84 145.74,132.31 143.74,132.28 143.81,133.66 144.09,134.79 144.56,135.67 145.23,136.31 146.10,136.70"/>
    </edge>
    <edge id=":1090000_w2" function="walkingarea">
        <lane id=":1090000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="137.34,132.17 135.34,132.14 133.81,133.62 133.77,136.62 134.84,136.52 135.72,136.15 136.41,135.54 136.91,134.67 137.22,133.55"/>
    </edge>
    <edge id=":1090001_0" function="internal">
        <lane id=":1090001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="192.41,142.36 188.41,142.30"/>
    </edge>
    <edge id=":1090001_1" function="internal">
        <lane id=":1090001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="188.47,139.10 192.47,139.16"/>
    </edge>
    <edge id=":1090001_c0" function="crossing" crossingEdges="1090000#2 -1090000#2">
        <lane id=":1090001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.49,137.53 190.39,143.93" outlineShape="192.49,137.56 192.39,143.96 188.36,145.90 188.34,146.90 192.34,146.96 192.39,143.96 188.39,143.90 192.39,143.96 188.39,143.90 188.49,137.50"/>
    </edge>
    <edge id=":1090001_c1" function="crossing" crossingEdges="-1090000#1 1090000#1">
        <lane id=":1090001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.39,143.93 190.49,137.53" outlineShape="188.39,143.90 188.49,137.50 192.49,137.56 192.54,134.56 188.54,134.50 188.49,137.40 192.49,137.56 192.39,143.96 192.39,144.06"/>
    </edge>
    <edge id=":1090001_w0" function="walkingarea">
        <lane id=":1090001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="192.39,143.96 188.39,143.90 188.34,146.90 192.34,146.96 192.39,143.96 188.39,143.90"/>
    </edge>
    <edge id=":1090001_w1" function="walkingarea">
        <lane id=":1090001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="188.49,137.50 192.49,137.56 192.54,134.56 188.54,134.50 188.49,137.50 192.49,137.56"/>
    </edge>
    <edge id=":1090002_w0" function="walkingarea">
        <lane id=":1090002_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,134.49 0.10,131.49 -0.10,143.89 -0.05,140.89"/>
    </edge>
    <edge id=":1090003_w0" function="walkingarea">
        <lane id=":1090003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.78,145.38 280.73,148.38 280.93,135.98 280.88,138.98"/>
    </edge>
    <edge id=":1090005_0" function="internal">
        <lane id=":1090005_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="143.49,47.41 143.43,51.41"/>
    </edge>
    <edge id=":1090005_1" function="internal">
        <lane id=":1090005_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="140.23,51.35 140.29,47.35"/>
    </edge>
    <edge id=":1090005_c0" function="crossing" crossingEdges="1090001#1 -1090001#1">
        <lane id=":1090005_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.66,49.33 145.06,49.43" outlineShape="138.59,47.33 145.09,47.43 147.03,51.46 147.09,47.46 145.09,47.43 145.03,51.43 145.09,47.43 145.03,51.43 138.63,51.33 138.69,47.33 136.69,47.30 136.63,51.30"/>
    </edge>
    <edge id=":1090005_c1" function="crossing" crossingEdges="-1090001#0 1090001#0">
        <lane id=":1090005_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="145.06,49.43 138.66,49.33" outlineShape="145.03,51.43 138.63,51.33 136.69,47.30 136.63,51.30 138.53,51.33 138.69,47.33 145.09,47.43 147.09,47.46 145.09,47.43"/>
    </edge>
    <edge id=":1090005_w0" function="walkingarea">
        <lane id=":1090005_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="145.09,47.43 145.03,51.43 147.03,51.46 147.09,47.46 145.09,47.43 145.03,51.43"/>
    </edge>
    <edge id=":1090005_w1" function="walkingarea">
        <lane id=":1090005_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="138.63,51.33 138.69,47.33 136.69,47.30 136.63,51.30 138.63,51.33 138.69,47.33"/>
    </edge>
    <edge id=":1090006_w0" function="walkingarea">
        <lane id=":1090006_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="145.85,0.05 147.85,0.08 137.45,-0.08 139.45,-0.05"/>
    </edge>

    <edge id="-1090000#0" from="1090000" to="1090002" name="Via tjunction 02 1" priority="10" type="highway.tertiary">
        <lane id="-1090000#0_0" index="0" allow="pedestrian" speed="13.89" length="133.73" width="3.00" shape="133.64,144.52 -0.07,142.39"/>
        <lane id="-1090000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="133.69,141.42 -0.03,139.29"/>
    </edge>
    <edge id="-1090000#1" from="1090001" to="1090000" name="Via tjunction 02 1" priority="10" type="highway.tertiary">
        <lane id="-1090000#1_0" index="0" allow="pedestrian" speed="13.89" length="41.33" width="3.00" shape="188.37,145.40 147.04,144.74"/>
        <lane id="-1090000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.33" shape="188.41,142.30 147.09,141.64"/>
    </edge>
    <edge id="-1090000#2" from="1090003" to="1090001" name="Via tjunction 02 1" priority="10" type="highway.tertiary">
        <lane id="-1090000#2_0" index="0" allow="pedestrian" speed="13.89" length="88.40" width="3.00" shape="280.75,146.88 192.36,145.46"/>
        <lane id="-1090000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="88.40" shape="280.80,143.78 192.41,142.36"/>
    </edge>
    <edge id="-1090001#0" from="1090005" to="1090000" name="Via tjunction 02 2" priority="3" type="highway.residential" shape="141.86,49.38 140.51,133.94 140.41,139.93">
        <lane id="-1090001#0_0" index="0" allow="pedestrian" speed="8.33" length="80.86" width="2.00" shape="146.03,51.45 144.74,132.30"/>
        <lane id="-1090001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="80.86" shape="143.43,51.41 142.14,132.25"/>
    </edge>
    <edge id="-1090001#1" from="1090006" to="1090005" name="Via tjunction 02 2" priority="3" type="highway.residential">
        <lane id="-1090001#1_0" index="0" allow="pedestrian" speed="8.33" length="47.39" width="2.00" shape="146.85,0.07 146.09,47.45"/>
        <lane id="-1090001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="47.39" shape="144.25,0.03 143.49,47.41"/>
    </edge>
    <edge id="1090000#0" from="1090002" to="1090000" name="Via tjunction 02 1" priority="10" type="highway.tertiary">
        <lane id="1090000#0_0" index="0" allow="pedestrian" speed="13.89" length="133.73" width="3.00" shape="0.07,132.99 133.79,135.12"/>
        <lane id="1090000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="0.03,136.09 133.74,138.22"/>
    </edge>
    <edge id="1090000#1" from="1090000" to="1090001" name="Via tjunction 02 1" priority="10" type="highway.tertiary">
        <lane id="1090000#1_0" index="0" allow="pedestrian" speed="13.89" length="41.33" width="3.00" shape="147.19,135.34 188.52,136.00"/>
        <lane id="1090000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="41.33" shape="147.14,138.44 188.47,139.10"/>
    </edge>
    <edge id="1090000#2" from="1090001" to="1090003" name="Via tjunction 02 1" priority="10" type="highway.tertiary">
        <lane id="1090000#2_0" index="0" allow="pedestrian" speed="13.89" length="88.40" width="3.00" shape="192.52,136.06 280.91,137.48"/>
        <lane id="1090000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="88.40" shape="192.47,139.16 280.86,140.58"/>
    </edge>
    <edge id="1090001#0" from="1090000" to="1090005" name="Via tjunction 02 2" priority="3" type="highway.residential" shape="140.41,139.93 140.51,133.94 141.86,49.38">
        <lane id="1090001#0_0" index="0" allow="pedestrian" speed="8.33" length="80.86" width="2.00" shape="136.34,132.16 137.63,51.31"/>
        <lane id="1090001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="80.86" shape="138.94,132.20 140.23,51.35"/>
    </edge>
    <edge id="1090001#1" from="1090005" to="1090006" name="Via tjunction 02 2" priority="3" type="highway.residential">
        <lane id="1090001#1_0" index="0" allow="pedestrian" speed="8.33" length="47.39" width="2.00" shape="137.69,47.31 138.45,-0.07"/>
        <lane id="1090001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="47.39" shape="140.29,47.35 141.05,-0.03"/>
    </edge>

    <junction id="1090000" type="priority_stop" x="140.41" y="139.93" incLanes="-1090000#1_0 -1090000#1_1 -1090001#0_0 -1090001#0_1 1090000#0_0 1090000#0_1 :1090000_w1_0 :1090000_w2_0 :1090000_w0_0" intLanes=":1090000_0_0 :1090000_6_0 :1090000_2_0 :1090000_3_0 :1090000_7_0 :1090000_5_0 :1090000_c0_0 :1090000_c1_0 :1090000_c2_0" shape="147.01,146.24 147.21,133.84 146.38,133.66 146.09,133.45 145.89,133.15 145.77,132.77 145.74,132.31 135.34,132.14 135.16,132.98 134.95,133.27 134.65,133.47 134.27,133.59 133.81,133.62 133.62,146.02">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="1090001" type="priority" x="190.44" y="140.73" incLanes="-1090000#2_0 -1090000#2_1 1090000#1_0 1090000#1_1 :1090001_w1_0 :1090001_w0_0" intLanes=":1090001_0_0 :1090001_1_0 :1090001_c0_0 :1090001_c1_0" shape="192.34,146.96 192.54,134.56 188.54,134.50 188.34,146.90">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1090002" type="dead_end" x="0.00" y="137.69" incLanes="-1090000#0_0 -1090000#0_1" intLanes="" shape="-0.00,137.69 -0.10,143.89 -0.00,137.69"/>
    <junction id="1090003" type="dead_end" x="280.83" y="142.18" incLanes="1090000#2_0 1090000#2_1" intLanes="" shape="280.83,142.18 280.93,135.98 280.83,142.18"/>
    <junction id="1090005" type="priority" x="141.86" y="49.38" incLanes="-1090001#1_0 -1090001#1_1 1090001#0_0 1090001#0_1 :1090005_w1_0 :1090005_w0_0" intLanes=":1090005_0_0 :1090005_1_0 :1090005_c0_0 :1090005_c1_0" shape="147.09,47.46 136.69,47.30 136.63,51.30 147.03,51.46">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1090006" type="dead_end" x="142.65" y="0.00" incLanes="1090001#1_0 1090001#1_1" intLanes="" shape="142.65,0.00 137.45,-0.08 142.65,0.00"/>

    <junction id=":1090000_6_0" type="internal" x="143.47" y="141.00" incLanes=":1090000_1_0 1090000#0_1" intLanes=":1090000_3_0 :1090000_4_0 :1090000_5_0 :1090000_c0_0 :1090000_c1_0"/>
    <junction id=":1090000_7_0" type="internal" x="137.89" y="136.18" incLanes=":1090000_4_0" intLanes=":1090000_1_0 :1090000_c1_0 :1090000_c2_0"/>

    <connection from="-1090000#1" to="-1090000#0" fromLane="1" toLane="1" via=":1090000_0_0" dir="s" state="M"/>
    <connection from="-1090000#1" to="1090001#0" fromLane="1" toLane="1" via=":1090000_1_0" dir="l" state="m"/>
    <connection from="-1090000#2" to="-1090000#1" fromLane="1" toLane="1" via=":1090001_0_0" dir="s" state="M"/>
    <connection from="-1090001#0" to="1090000#1" fromLane="1" toLane="1" via=":1090000_2_0" dir="r" state="s"/>
    <connection from="-1090001#0" to="-1090000#0" fromLane="1" toLane="1" via=":1090000_3_0" dir="l" state="s"/>
    <connection from="-1090001#1" to="-1090001#0" fromLane="1" toLane="1" via=":1090005_0_0" dir="s" state="M"/>
    <connection from="1090000#0" to="1090001#0" fromLane="1" toLane="1" via=":1090000_4_0" dir="r" state="m"/>
    <connection from="1090000#0" to="1090000#1" fromLane="1" toLane="1" via=":1090000_5_0" dir="s" state="M"/>
    <connection from="1090000#1" to="1090000#2" fromLane="1" toLane="1" via=":1090001_1_0" dir="s" state="M"/>
    <connection from="1090001#0" to="1090001#1" fromLane="1" toLane="1" via=":1090005_1_0" dir="s" state="M"/>

    <connection from=":1090000_0" to="-1090000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1090000_1" to="1090001#0" fromLane="0" toLane="1" via=":1090000_6_0" dir="l" state="m"/>
    <connection from=":1090000_6" to="1090001#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1090000_2" to="1090000#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1090000_3" to="-1090000#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1090000_4" to="1090001#0" fromLane="0" toLane="1" via=":1090000_7_0" dir="r" state="m"/>
    <connection from=":1090000_7" to="1090001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1090000_5" to="1090000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1090001_0" to="-1090000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1090001_1" to="1090000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1090005_0" to="-1090001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1090005_1" to="1090001#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1090000_c0" to=":1090000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090000_c1" to=":1090000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090000_c2" to=":1090000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090000_w0" to=":1090000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1090000_w0" to="-1090000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1090000#1" to=":1090000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090000_w1" to=":1090000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1090000_w1" to="1090000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1090001#0" to=":1090000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090000_w2" to=":1090000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1090000_w2" to="1090001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1090000#0" to=":1090000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090001_c0" to=":1090001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090001_c1" to=":1090001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090001_w0" to=":1090001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1090001_w0" to="-1090000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1090000#2" to=":1090001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090001_w1" to=":1090001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1090001_w1" to="1090000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1090000#1" to=":1090001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090002_w0" to="1090000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1090000#0" to=":1090002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090003_w0" to="-1090000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1090000#2" to=":1090003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090005_c0" to=":1090005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090005_c1" to=":1090005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090005_w0" to=":1090005_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1090005_w0" to="-1090001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1090001#1" to=":1090005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090005_w1" to=":1090005_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1090005_w1" to="1090001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1090001#0" to=":1090005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1090006_w0" to="-1090001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1090001#1" to=":1090006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
