<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_tjunction_06, osm/parma.osm cropped to bbox 10.3207340,44.8068710,10.3245390,44.8095700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604450.79,-4962357.42" convBoundary="0.00,0.00,280.83,142.22" origBoundary="10.320861,44.806961,10.324412,44.808221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1130000_0" function="internal">
        <lane id=":1130000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="151.23,144.91 129.44,144.55"/>
        <lane id=":1130000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="151.28,141.71 129.49,141.35"/>
    </edge>
    <edge id=":1130000_2" function="internal">
        <lane id=":1130000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.44" length="5.01" shape="151.28,141.71 146.34,140.92"/>
    </edge>
    <edge id=":1130000_8" function="internal">
        <lane id=":1130000_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.44" length="15.15" shape="146.34,140.92 145.83,140.84 141.96,138.43 139.68,134.48 138.99,129.00"/>
    </edge>
    <edge id=":1130000_3" function="internal">
        <lane id=":1130000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="9.84" shape="145.39,129.11 145.73,131.78 146.84,133.71 148.73,134.88 151.39,135.31"/>
    </edge>
    <edge id=":1130000_4" function="internal">
        <lane id=":1130000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.44" length="20.16" shape="142.19,129.05 141.32,134.51 138.91,138.38 134.97,140.66 129.49,141.35"/>
    </edge>
    <edge id=":1130000_5" function="internal">
        <lane id=":1130000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="129.59,134.95 132.27,134.62 134.19,133.50 134.55,132.93"/>
    </edge>
    <edge id=":1130000_6" function="internal">
        <lane id=":1130000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="129.59,134.95 151.39,135.31"/>
        <lane id=":1130000_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="129.54,138.15 151.34,138.51"/>
    </edge>
    <edge id=":1130000_9" function="internal">
        <lane id=":1130000_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="134.55,132.93 135.37,131.61 135.79,128.95"/>
    </edge>
    <edge id=":1130000_c0" function="crossing" crossingEdges="1130000#1 -1130000#1">
        <lane id=":1130000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="149.42,133.68 149.21,146.47" outlineShape="151.41,133.71 151.21,146.51 147.21,146.44 147.45,131.64 148.06,132.53 148.92,133.17 150.04,133.56"/>
    </edge>
    <edge id=":1130000_c1" function="crossing" crossingEdges="1130001#0 -1130001#0">
        <lane id=":1130000_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="134.16,130.92 146.96,131.13" outlineShape="134.19,128.92 146.99,129.13 147.09,129.14 146.99,129.14 147.09,130.51 147.45,131.64 148.06,132.53 148.92,133.17 132.13,132.89 133.01,132.28 133.65,131.42 134.04,130.30"/>
    </edge>
    <edge id=":1130000_c2" function="crossing" crossingEdges="-1130000#0 1130000#0">
        <lane id=":1130000_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="131.41,146.18 131.62,133.39" outlineShape="129.41,146.15 129.62,133.35 130.99,133.25 132.13,132.89 133.01,132.28 133.65,131.42 133.41,146.22"/>
    </edge>
    <edge id=":1130000_w0" function="walkingarea">
        <lane id=":1130000_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.05" width="4.00" shape="133.41,146.22 129.41,146.15 129.36,149.15 151.16,149.51 151.21,146.51 147.21,146.44"/>
    </edge>
    <edge id=":1130000_w1" function="walkingarea">
        <lane id=":1130000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="151.41,133.71 151.46,130.71 149.99,129.18 146.99,129.14 147.09,130.51 147.45,131.64 148.06,132.53 148.92,133.17 150.04,133.56"/>
    </edge>
    <edge id=":1130000_w2" function="walkingarea">
        <lane id=":1130000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="134.19,128.92 131.19,128.87 129.67,130.35 129.62,133.35 130.99,133.25 132.13,132.89 133.01,132.28 133.65,131.42 134.04,130.30"/>
    </edge>
    <edge id=":1130001_w0" function="walkingarea">
        <lane id=":1130001_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,131.25 0.15,128.25 -0.15,147.05 -0.10,144.05"/>
    </edge>
    <edge id=":1130002_w0" function="walkingarea">
        <lane id=":1130002_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.73,148.62 280.68,151.62 280.98,132.82 280.93,135.82"/>
    </edge>
    <edge id=":1130004_0" function="internal">
        <lane id=":1130004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="146.29,73.45 146.23,77.45"/>
        <lane id=":1130004_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="143.09,73.40 143.03,77.40"/>
    </edge>
    <edge id=":1130004_2" function="internal">
        <lane id=":1130004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="136.63,77.29 136.69,73.29"/>
        <lane id=":1130004_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="139.83,77.34 139.89,73.34"/>
    </edge>
    <edge id=":1130004_c0" function="crossing" crossingEdges="1130001#1 -1130001#1">
        <lane id=":1130004_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="135.06,75.27 147.86,75.47" outlineShape="135.09,73.27 147.89,73.47 147.83,77.47 147.89,73.47 147.83,77.47 135.03,77.27 135.09,73.27 132.09,73.22 132.03,77.22 135.03,77.27"/>
    </edge>
    <edge id=":1130004_c1" function="crossing" crossingEdges="-1130001#0 1130001#0">
        <lane id=":1130004_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="147.86,75.47 135.06,75.27" outlineShape="147.83,77.47 135.03,77.27 135.09,73.27 132.09,73.22 132.03,77.22 134.93,77.26 135.09,73.27 147.89,73.47 149.89,73.51 147.89,73.47"/>
    </edge>
    <edge id=":1130004_w0" function="walkingarea">
        <lane id=":1130004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="147.89,73.47 147.83,77.47 150.83,77.52 150.89,73.52 147.89,73.47 147.83,77.47"/>
    </edge>
    <edge id=":1130004_w1" function="walkingarea">
        <lane id=":1130004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="135.03,77.27 135.09,73.27 132.09,73.22 132.03,77.22 135.03,77.27 135.09,73.27"/>
    </edge>
    <edge id=":1130005_w0" function="walkingarea">
        <lane id=":1130005_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="149.09,0.10 152.09,0.15 133.29,-0.15 136.29,-0.10"/>
    </edge>

    <edge id="-1130000#0" from="1130000" to="1130001" name="Via tjunction 06 1" priority="11" type="highway.secondary">
        <lane id="-1130000#0_0" index="0" allow="pedestrian" speed="13.89" length="129.53" width="3.00" shape="129.39,147.65 -0.13,145.55"/>
        <lane id="-1130000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.53" shape="129.44,144.55 -0.08,142.45"/>
        <lane id="-1130000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.53" shape="129.49,141.35 -0.03,139.25"/>
    </edge>
    <edge id="-1130000#1" from="1130002" to="1130000" name="Via tjunction 06 1" priority="11" type="highway.secondary">
        <lane id="-1130000#1_0" index="0" allow="pedestrian" speed="13.89" length="129.54" width="3.00" shape="280.70,150.12 151.18,148.01"/>
        <lane id="-1130000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.54" shape="280.75,147.02 151.23,144.91"/>
        <lane id="-1130000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.54" shape="280.80,143.82 151.28,141.71"/>
    </edge>
    <edge id="-1130001#0" from="1130004" to="1130000" name="Via tjunction 06 2" priority="11" type="highway.secondary" shape="141.46,75.37 140.51,133.94 140.41,139.93">
        <lane id="-1130001#0_0" index="0" allow="pedestrian" speed="13.89" length="51.67" width="3.00" shape="149.33,77.50 148.49,129.16"/>
        <lane id="-1130001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.67" shape="146.23,77.45 145.39,129.11"/>
        <lane id="-1130001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.67" shape="143.03,77.40 142.19,129.05"/>
    </edge>
    <edge id="-1130001#1" from="1130005" to="1130004" name="Via tjunction 06 2" priority="11" type="highway.secondary">
        <lane id="-1130001#1_0" index="0" allow="pedestrian" speed="13.89" length="73.38" width="3.00" shape="150.59,0.13 149.39,73.50"/>
        <lane id="-1130001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.38" shape="147.49,0.08 146.29,73.45"/>
        <lane id="-1130001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.38" shape="144.29,0.03 143.09,73.40"/>
    </edge>
    <edge id="1130000#0" from="1130001" to="1130000" name="Via tjunction 06 1" priority="11" type="highway.secondary">
        <lane id="1130000#0_0" index="0" allow="pedestrian" speed="13.89" length="129.53" width="3.00" shape="0.13,129.75 129.64,131.85"/>
        <lane id="1130000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.53" shape="0.08,132.85 129.59,134.95"/>
        <lane id="1130000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.53" shape="0.03,136.05 129.54,138.15"/>
    </edge>
    <edge id="1130000#1" from="1130000" to="1130002" name="Via tjunction 06 1" priority="11" type="highway.secondary">
        <lane id="1130000#1_0" index="0" allow="pedestrian" speed="13.89" length="129.54" width="3.00" shape="151.44,132.21 280.96,134.32"/>
        <lane id="1130000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.54" shape="151.39,135.31 280.91,137.42"/>
        <lane id="1130000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="129.54" shape="151.34,138.51 280.86,140.62"/>
    </edge>
    <edge id="1130001#0" from="1130000" to="1130004" name="Via tjunction 06 2" priority="11" type="highway.secondary" shape="140.41,139.93 140.51,133.94 141.46,75.37">
        <lane id="1130001#0_0" index="0" allow="pedestrian" speed="13.89" length="51.66" width="3.00" shape="132.69,128.90 133.53,77.24"/>
        <lane id="1130001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.66" shape="135.79,128.95 136.63,77.29"/>
        <lane id="1130001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.66" shape="138.99,129.00 139.83,77.34"/>
    </edge>
    <edge id="1130001#1" from="1130004" to="1130005" name="Via tjunction 06 2" priority="11" type="highway.secondary">
        <lane id="1130001#1_0" index="0" allow="pedestrian" speed="13.89" length="73.38" width="3.00" shape="133.59,73.24 134.79,-0.13"/>
        <lane id="1130001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.38" shape="136.69,73.29 137.89,-0.08"/>
        <lane id="1130001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.38" shape="139.89,73.34 141.09,-0.03"/>
    </edge>

    <junction id="1130000" type="priority" x="140.41" y="139.93" incLanes="-1130000#1_0 -1130000#1_1 -1130000#1_2 -1130001#0_0 -1130001#0_1 -1130001#0_2 1130000#0_0 1130000#0_1 1130000#0_2 :1130000_w1_0 :1130000_w2_0 :1130000_w0_0" intLanes=":1130000_0_0 :1130000_0_1 :1130000_8_0 :1130000_3_0 :1130000_4_0 :1130000_9_0 :1130000_6_0 :1130000_6_1 :1130000_c0_0 :1130000_c1_0 :1130000_c2_0" shape="151.16,149.51 151.46,130.71 150.63,130.53 150.35,130.32 150.14,130.02 150.02,129.64 149.99,129.18 131.19,128.87 131.01,129.71 130.80,130.00 130.50,130.20 130.13,130.32 129.67,130.35 129.36,149.15">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011000000" foes="01111010000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="1130001" type="dead_end" x="0.00" y="137.65" incLanes="-1130000#0_0 -1130000#0_1 -1130000#0_2" intLanes="" shape="0.00,137.65 -0.15,147.05 0.00,137.65"/>
    <junction id="1130002" type="dead_end" x="280.83" y="142.22" incLanes="1130000#1_0 1130000#1_1 1130000#1_2" intLanes="" shape="280.83,142.22 280.98,132.82 280.83,142.22"/>
    <junction id="1130004" type="priority" x="141.46" y="75.37" incLanes="-1130001#1_0 -1130001#1_1 -1130001#1_2 1130001#0_0 1130001#0_1 1130001#0_2 :1130004_w1_0 :1130004_w0_0" intLanes=":1130004_0_0 :1130004_0_1 :1130004_2_0 :1130004_2_1 :1130004_c0_0 :1130004_c1_0" shape="150.89,73.52 132.09,73.22 132.03,77.22 150.83,77.52">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1130005" type="dead_end" x="142.69" y="0.00" incLanes="1130001#1_0 1130001#1_1 1130001#1_2" intLanes="" shape="142.69,0.00 133.29,-0.15 142.69,0.00"/>

    <junction id=":1130000_8_0" type="internal" x="146.34" y="140.92" incLanes=":1130000_2_0 1130000#0_1 1130000#0_2" intLanes=":1130000_4_0 :1130000_6_0 :1130000_6_1 :1130000_c0_0 :1130000_c1_0"/>
    <junction id=":1130000_9_0" type="internal" x="134.55" y="132.93" incLanes=":1130000_5_0" intLanes=":1130000_c1_0 :1130000_c2_0"/>

    <connection from="-1130000#1" to="-1130000#0" fromLane="1" toLane="1" via=":1130000_0_0" dir="s" state="M"/>
    <connection from="-1130000#1" to="-1130000#0" fromLane="2" toLane="2" via=":1130000_0_1" dir="s" state="M"/>
    <connection from="-1130000#1" to="1130001#0" fromLane="2" toLane="2" via=":1130000_2_0" dir="l" state="m"/>
    <connection from="-1130001#0" to="1130000#1" fromLane="1" toLane="1" via=":1130000_3_0" dir="r" state="m"/>
    <connection from="-1130001#0" to="-1130000#0" fromLane="2" toLane="2" via=":1130000_4_0" dir="l" state="m"/>
    <connection from="-1130001#1" to="-1130001#0" fromLane="1" toLane="1" via=":1130004_0_0" dir="s" state="M"/>
    <connection from="-1130001#1" to="-1130001#0" fromLane="2" toLane="2" via=":1130004_0_1" dir="s" state="M"/>
    <connection from="1130000#0" to="1130001#0" fromLane="1" toLane="1" via=":1130000_5_0" dir="r" state="m"/>
    <connection from="1130000#0" to="1130000#1" fromLane="1" toLane="1" via=":1130000_6_0" dir="s" state="M"/>
    <connection from="1130000#0" to="1130000#1" fromLane="2" toLane="2" via=":1130000_6_1" dir="s" state="M"/>
    <connection from="1130001#0" to="1130001#1" fromLane="1" toLane="1" via=":1130004_2_0" dir="s" state="M"/>
    <connection from="1130001#0" to="1130001#1" fromLane="2" toLane="2" via=":1130004_2_1" dir="s" state="M"/>

    <connection from=":1130000_0" to="-1130000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1130000_0" to="-1130000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1130000_2" to="1130001#0" fromLane="0" toLane="2" via=":1130000_8_0" dir="l" state="m"/>
    <connection from=":1130000_8" to="1130001#0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1130000_3" to="1130000#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1130000_4" to="-1130000#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1130000_5" to="1130001#0" fromLane="0" toLane="1" via=":1130000_9_0" dir="r" state="m"/>
    <connection from=":1130000_9" to="1130001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1130000_6" to="1130000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1130000_6" to="1130000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1130004_0" to="-1130001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1130004_0" to="-1130001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1130004_2" to="1130001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1130004_2" to="1130001#1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1130000_c0" to=":1130000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130000_c1" to=":1130000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130000_c2" to=":1130000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130000_w0" to=":1130000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1130000_w0" to="-1130000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1130000#1" to=":1130000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130000_w1" to=":1130000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1130000_w1" to="1130000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1130001#0" to=":1130000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130000_w2" to=":1130000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1130000_w2" to="1130001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1130000#0" to=":1130000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130001_w0" to="1130000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1130000#0" to=":1130001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130002_w0" to="-1130000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1130000#1" to=":1130002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130004_c0" to=":1130004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130004_c1" to=":1130004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130004_w0" to=":1130004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1130004_w0" to="-1130001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1130001#1" to=":1130004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130004_w1" to=":1130004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1130004_w1" to="1130001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1130001#0" to=":1130004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1130005_w0" to="-1130001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1130001#1" to=":1130005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
